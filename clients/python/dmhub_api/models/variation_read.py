from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.variation_read_quantity import VariationReadQuantity
    from ..models.variation_read_record import VariationReadRecord
    from ..models.variation_read_unmatched_item import VariationReadUnmatchedItem


T = TypeVar("T", bound="VariationRead")


@_attrs_define
class VariationRead:
    """
    Attributes:
        basis (str):
        family (str): worst-case, margin or statistical (table 6.3.5-1)
        record (VariationReadRecord):
        quantity (VariationReadQuantity):
        freq_hz (list[float]):
        value (list[float | None]):
        mean (list[float | None] | None | Unset):
        sigma (list[float | None] | None | Unset):
        n_present (list[int] | None | Unset):
        unmatched (list[VariationReadUnmatchedItem] | Unset):
    """

    basis: str
    family: str
    record: VariationReadRecord
    quantity: VariationReadQuantity
    freq_hz: list[float]
    value: list[float | None]
    mean: list[float | None] | None | Unset = UNSET
    sigma: list[float | None] | None | Unset = UNSET
    n_present: list[int] | None | Unset = UNSET
    unmatched: list[VariationReadUnmatchedItem] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        basis = self.basis

        family = self.family

        record = self.record.to_dict()

        quantity = self.quantity.to_dict()

        freq_hz = self.freq_hz

        value = []
        for value_item_data in self.value:
            value_item: float | None
            value_item = value_item_data
            value.append(value_item)

        mean: list[float | None] | None | Unset
        if isinstance(self.mean, Unset):
            mean = UNSET
        elif isinstance(self.mean, list):
            mean = []
            for mean_type_0_item_data in self.mean:
                mean_type_0_item: float | None
                mean_type_0_item = mean_type_0_item_data
                mean.append(mean_type_0_item)

        else:
            mean = self.mean

        sigma: list[float | None] | None | Unset
        if isinstance(self.sigma, Unset):
            sigma = UNSET
        elif isinstance(self.sigma, list):
            sigma = []
            for sigma_type_0_item_data in self.sigma:
                sigma_type_0_item: float | None
                sigma_type_0_item = sigma_type_0_item_data
                sigma.append(sigma_type_0_item)

        else:
            sigma = self.sigma

        n_present: list[int] | None | Unset
        if isinstance(self.n_present, Unset):
            n_present = UNSET
        elif isinstance(self.n_present, list):
            n_present = self.n_present

        else:
            n_present = self.n_present

        unmatched: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.unmatched, Unset):
            unmatched = []
            for unmatched_item_data in self.unmatched:
                unmatched_item = unmatched_item_data.to_dict()
                unmatched.append(unmatched_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "basis": basis,
                "family": family,
                "record": record,
                "quantity": quantity,
                "freq_hz": freq_hz,
                "value": value,
            }
        )
        if mean is not UNSET:
            field_dict["mean"] = mean
        if sigma is not UNSET:
            field_dict["sigma"] = sigma
        if n_present is not UNSET:
            field_dict["n_present"] = n_present
        if unmatched is not UNSET:
            field_dict["unmatched"] = unmatched

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.variation_read_quantity import VariationReadQuantity
        from ..models.variation_read_record import VariationReadRecord
        from ..models.variation_read_unmatched_item import VariationReadUnmatchedItem

        d = dict(src_dict)
        basis = d.pop("basis")

        family = d.pop("family")

        record = VariationReadRecord.from_dict(d.pop("record"))

        quantity = VariationReadQuantity.from_dict(d.pop("quantity"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        value = []
        _value = d.pop("value")
        for value_item_data in _value:

            def _parse_value_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            value_item = _parse_value_item(value_item_data)

            value.append(value_item)

        def _parse_mean(data: object) -> list[float | None] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                mean_type_0 = []
                _mean_type_0 = data
                for mean_type_0_item_data in _mean_type_0:

                    def _parse_mean_type_0_item(data: object) -> float | None:
                        if data is None:
                            return data
                        return cast(float | None, data)

                    mean_type_0_item = _parse_mean_type_0_item(mean_type_0_item_data)

                    mean_type_0.append(mean_type_0_item)

                return mean_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | None] | None | Unset, data)

        mean = _parse_mean(d.pop("mean", UNSET))

        def _parse_sigma(data: object) -> list[float | None] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                sigma_type_0 = []
                _sigma_type_0 = data
                for sigma_type_0_item_data in _sigma_type_0:

                    def _parse_sigma_type_0_item(data: object) -> float | None:
                        if data is None:
                            return data
                        return cast(float | None, data)

                    sigma_type_0_item = _parse_sigma_type_0_item(sigma_type_0_item_data)

                    sigma_type_0.append(sigma_type_0_item)

                return sigma_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | None] | None | Unset, data)

        sigma = _parse_sigma(d.pop("sigma", UNSET))

        def _parse_n_present(data: object) -> list[int] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                n_present_type_0 = cast(list[int], data)

                return n_present_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[int] | None | Unset, data)

        n_present = _parse_n_present(d.pop("n_present", UNSET))

        _unmatched = d.pop("unmatched", UNSET)
        unmatched: list[VariationReadUnmatchedItem] | Unset = UNSET
        if _unmatched is not UNSET:
            unmatched = []
            for unmatched_item_data in _unmatched:
                unmatched_item = VariationReadUnmatchedItem.from_dict(
                    unmatched_item_data
                )

                unmatched.append(unmatched_item)

        variation_read = cls(
            basis=basis,
            family=family,
            record=record,
            quantity=quantity,
            freq_hz=freq_hz,
            value=value,
            mean=mean,
            sigma=sigma,
            n_present=n_present,
            unmatched=unmatched,
        )

        variation_read.additional_properties = d
        return variation_read

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
