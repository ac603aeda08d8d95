from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.variation_spec_method import VariationSpecMethod
from ..models.variation_spec_nominal_type_0 import VariationSpecNominalType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="VariationSpec")


@_attrs_define
class VariationSpec:
    """Table 6.3.5-1: worst-case, margin (nominal × factor or + percent %) or statistical (mean + kσ, RMS).

    Attributes:
        method (VariationSpecMethod):
        k_sigma (float | None | Unset): k of mean + k·σ
        factor (float | None | Unset): margin: nominal × factor
        percent (float | None | Unset): margin: nominal + percent %
        nominal (int | None | Unset | VariationSpecNominalType0): margin: the nominal (a statistic, or the index of the
            nominal input)
    """

    method: VariationSpecMethod
    k_sigma: float | None | Unset = UNSET
    factor: float | None | Unset = UNSET
    percent: float | None | Unset = UNSET
    nominal: int | None | Unset | VariationSpecNominalType0 = UNSET

    def to_dict(self) -> dict[str, Any]:
        method = self.method.value

        k_sigma: float | None | Unset
        if isinstance(self.k_sigma, Unset):
            k_sigma = UNSET
        else:
            k_sigma = self.k_sigma

        factor: float | None | Unset
        if isinstance(self.factor, Unset):
            factor = UNSET
        else:
            factor = self.factor

        percent: float | None | Unset
        if isinstance(self.percent, Unset):
            percent = UNSET
        else:
            percent = self.percent

        nominal: int | None | str | Unset
        if isinstance(self.nominal, Unset):
            nominal = UNSET
        elif isinstance(self.nominal, VariationSpecNominalType0):
            nominal = self.nominal.value
        else:
            nominal = self.nominal

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "method": method,
            }
        )
        if k_sigma is not UNSET:
            field_dict["k_sigma"] = k_sigma
        if factor is not UNSET:
            field_dict["factor"] = factor
        if percent is not UNSET:
            field_dict["percent"] = percent
        if nominal is not UNSET:
            field_dict["nominal"] = nominal

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        method = VariationSpecMethod(d.pop("method"))

        def _parse_k_sigma(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        k_sigma = _parse_k_sigma(d.pop("k_sigma", UNSET))

        def _parse_factor(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        factor = _parse_factor(d.pop("factor", UNSET))

        def _parse_percent(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        percent = _parse_percent(d.pop("percent", UNSET))

        def _parse_nominal(
            data: object,
        ) -> int | None | Unset | VariationSpecNominalType0:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                nominal_type_0 = VariationSpecNominalType0(data)

                return nominal_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(int | None | Unset | VariationSpecNominalType0, data)

        nominal = _parse_nominal(d.pop("nominal", UNSET))

        variation_spec = cls(
            method=method,
            k_sigma=k_sigma,
            factor=factor,
            percent=percent,
            nominal=nominal,
        )

        return variation_spec
