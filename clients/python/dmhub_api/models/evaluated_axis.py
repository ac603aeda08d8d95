from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.evaluated_axis_basis import EvaluatedAxisBasis
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.evaluated_axis_quantity import EvaluatedAxisQuantity


T = TypeVar("T", bound="EvaluatedAxis")


@_attrs_define
class EvaluatedAxis:
    """
    Attributes:
        axis (str):
        unit (str):
        quantity (EvaluatedAxisQuantity): kind, unit, delta_f_hz, band of the values
        basis (EvaluatedAxisBasis):
        freq_hz (list[float]):
        value (list[float | None]): bins: value per bin (null where undefined); lines: amplitude
        source_kind (str):
        conversions (list[str]):
        phase_rad (list[float | None] | None | Unset):
        labels (list[str] | Unset):
        speed_rad_s (float | None | Unset):
    """

    axis: str
    unit: str
    quantity: EvaluatedAxisQuantity
    basis: EvaluatedAxisBasis
    freq_hz: list[float]
    value: list[float | None]
    source_kind: str
    conversions: list[str]
    phase_rad: list[float | None] | None | Unset = UNSET
    labels: list[str] | Unset = UNSET
    speed_rad_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis

        unit = self.unit

        quantity = self.quantity.to_dict()

        basis = self.basis.value

        freq_hz = self.freq_hz

        value = []
        for value_item_data in self.value:
            value_item: float | None
            value_item = value_item_data
            value.append(value_item)

        source_kind = self.source_kind

        conversions = self.conversions

        phase_rad: list[float | None] | None | Unset
        if isinstance(self.phase_rad, Unset):
            phase_rad = UNSET
        elif isinstance(self.phase_rad, list):
            phase_rad = []
            for phase_rad_type_0_item_data in self.phase_rad:
                phase_rad_type_0_item: float | None
                phase_rad_type_0_item = phase_rad_type_0_item_data
                phase_rad.append(phase_rad_type_0_item)

        else:
            phase_rad = self.phase_rad

        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels

        speed_rad_s: float | None | Unset
        if isinstance(self.speed_rad_s, Unset):
            speed_rad_s = UNSET
        else:
            speed_rad_s = self.speed_rad_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "unit": unit,
                "quantity": quantity,
                "basis": basis,
                "freq_hz": freq_hz,
                "value": value,
                "source_kind": source_kind,
                "conversions": conversions,
            }
        )
        if phase_rad is not UNSET:
            field_dict["phase_rad"] = phase_rad
        if labels is not UNSET:
            field_dict["labels"] = labels
        if speed_rad_s is not UNSET:
            field_dict["speed_rad_s"] = speed_rad_s

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.evaluated_axis_quantity import EvaluatedAxisQuantity

        d = dict(src_dict)
        axis = d.pop("axis")

        unit = d.pop("unit")

        quantity = EvaluatedAxisQuantity.from_dict(d.pop("quantity"))

        basis = EvaluatedAxisBasis(d.pop("basis"))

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

        source_kind = d.pop("source_kind")

        conversions = cast(list[str], d.pop("conversions"))

        def _parse_phase_rad(data: object) -> list[float | None] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = []
                _phase_rad_type_0 = data
                for phase_rad_type_0_item_data in _phase_rad_type_0:

                    def _parse_phase_rad_type_0_item(data: object) -> float | None:
                        if data is None:
                            return data
                        return cast(float | None, data)

                    phase_rad_type_0_item = _parse_phase_rad_type_0_item(
                        phase_rad_type_0_item_data
                    )

                    phase_rad_type_0.append(phase_rad_type_0_item)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float | None] | None | Unset, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad", UNSET))

        labels = cast(list[str], d.pop("labels", UNSET))

        def _parse_speed_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_rad_s = _parse_speed_rad_s(d.pop("speed_rad_s", UNSET))

        evaluated_axis = cls(
            axis=axis,
            unit=unit,
            quantity=quantity,
            basis=basis,
            freq_hz=freq_hz,
            value=value,
            source_kind=source_kind,
            conversions=conversions,
            phase_rad=phase_rad,
            labels=labels,
            speed_rad_s=speed_rad_s,
        )

        evaluated_axis.additional_properties = d
        return evaluated_axis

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
