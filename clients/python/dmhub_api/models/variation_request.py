from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.variation_request_basis import VariationRequestBasis
from ..models.variation_request_missing import VariationRequestMissing
from ..models.variation_request_quantity import VariationRequestQuantity
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.variation_input import VariationInput
    from ..models.variation_spec import VariationSpec


T = TypeVar("T", bound="VariationRequest")


@_attrs_define
class VariationRequest:
    """Combine several units / runs of one axis (table 6.3.5-1) — per bin (same grid) or per line
    (matched by frequency).

        Attributes:
            basis (VariationRequestBasis):
            quantity (VariationRequestQuantity):
            unit (str):
            inputs (list[VariationInput]):
            variation (VariationSpec): Table 6.3.5-1: worst-case, margin (nominal × factor or + percent %) or statistical
                (mean + kσ, RMS).
            delta_f_hz (float | None | Unset): bin width of narrowband_rms / amplitude_0p
            axis (str | Unset):  Default: 'x'.
            tolerance_hz (float | Unset):  Default: 0.0.
            tolerance_rel (float | Unset):  Default: 0.0.
            missing (VariationRequestMissing | Unset):  Default: VariationRequestMissing.SKIP.
    """

    basis: VariationRequestBasis
    quantity: VariationRequestQuantity
    unit: str
    inputs: list[VariationInput]
    variation: VariationSpec
    delta_f_hz: float | None | Unset = UNSET
    axis: str | Unset = "x"
    tolerance_hz: float | Unset = 0.0
    tolerance_rel: float | Unset = 0.0
    missing: VariationRequestMissing | Unset = VariationRequestMissing.SKIP

    def to_dict(self) -> dict[str, Any]:
        basis = self.basis.value

        quantity = self.quantity.value

        unit = self.unit

        inputs = []
        for inputs_item_data in self.inputs:
            inputs_item = inputs_item_data.to_dict()
            inputs.append(inputs_item)

        variation = self.variation.to_dict()

        delta_f_hz: float | None | Unset
        if isinstance(self.delta_f_hz, Unset):
            delta_f_hz = UNSET
        else:
            delta_f_hz = self.delta_f_hz

        axis = self.axis

        tolerance_hz = self.tolerance_hz

        tolerance_rel = self.tolerance_rel

        missing: str | Unset = UNSET
        if not isinstance(self.missing, Unset):
            missing = self.missing.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "basis": basis,
                "quantity": quantity,
                "unit": unit,
                "inputs": inputs,
                "variation": variation,
            }
        )
        if delta_f_hz is not UNSET:
            field_dict["delta_f_hz"] = delta_f_hz
        if axis is not UNSET:
            field_dict["axis"] = axis
        if tolerance_hz is not UNSET:
            field_dict["tolerance_hz"] = tolerance_hz
        if tolerance_rel is not UNSET:
            field_dict["tolerance_rel"] = tolerance_rel
        if missing is not UNSET:
            field_dict["missing"] = missing

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.variation_input import VariationInput
        from ..models.variation_spec import VariationSpec

        d = dict(src_dict)
        basis = VariationRequestBasis(d.pop("basis"))

        quantity = VariationRequestQuantity(d.pop("quantity"))

        unit = d.pop("unit")

        inputs = []
        _inputs = d.pop("inputs")
        for inputs_item_data in _inputs:
            inputs_item = VariationInput.from_dict(inputs_item_data)

            inputs.append(inputs_item)

        variation = VariationSpec.from_dict(d.pop("variation"))

        def _parse_delta_f_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz", UNSET))

        axis = d.pop("axis", UNSET)

        tolerance_hz = d.pop("tolerance_hz", UNSET)

        tolerance_rel = d.pop("tolerance_rel", UNSET)

        _missing = d.pop("missing", UNSET)
        missing: VariationRequestMissing | Unset
        if isinstance(_missing, Unset):
            missing = UNSET
        else:
            missing = VariationRequestMissing(_missing)

        variation_request = cls(
            basis=basis,
            quantity=quantity,
            unit=unit,
            inputs=inputs,
            variation=variation,
            delta_f_hz=delta_f_hz,
            axis=axis,
            tolerance_hz=tolerance_hz,
            tolerance_rel=tolerance_rel,
            missing=missing,
        )

        return variation_request
