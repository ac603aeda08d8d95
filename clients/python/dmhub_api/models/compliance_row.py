from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.compliance_row_verdict import ComplianceRowVerdict
from ..types import UNSET, Unset

T = TypeVar("T", bound="ComplianceRow")


@_attrs_define
class ComplianceRow:
    """
    Attributes:
        line (str):
        axis (str):
        quantity (str):
        verdict (ComplianceRowVerdict):
        worst_margin_db (float | None):
        worst_freq_hz (float | None):
        n_pass (int):
        n_fail (int):
        n_not_assessable (int):
        exceedances (str): the exceeding ranges, 'f1–f2 Hz (margin dB)'
        model_flagged (int | None | Unset): points above the model (flight model vs model)
        model_worst_margin_db (float | None | Unset):
    """

    line: str
    axis: str
    quantity: str
    verdict: ComplianceRowVerdict
    worst_margin_db: float | None
    worst_freq_hz: float | None
    n_pass: int
    n_fail: int
    n_not_assessable: int
    exceedances: str
    model_flagged: int | None | Unset = UNSET
    model_worst_margin_db: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        line = self.line

        axis = self.axis

        quantity = self.quantity

        verdict = self.verdict.value

        worst_margin_db: float | None
        worst_margin_db = self.worst_margin_db

        worst_freq_hz: float | None
        worst_freq_hz = self.worst_freq_hz

        n_pass = self.n_pass

        n_fail = self.n_fail

        n_not_assessable = self.n_not_assessable

        exceedances = self.exceedances

        model_flagged: int | None | Unset
        if isinstance(self.model_flagged, Unset):
            model_flagged = UNSET
        else:
            model_flagged = self.model_flagged

        model_worst_margin_db: float | None | Unset
        if isinstance(self.model_worst_margin_db, Unset):
            model_worst_margin_db = UNSET
        else:
            model_worst_margin_db = self.model_worst_margin_db

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "line": line,
                "axis": axis,
                "quantity": quantity,
                "verdict": verdict,
                "worst_margin_db": worst_margin_db,
                "worst_freq_hz": worst_freq_hz,
                "n_pass": n_pass,
                "n_fail": n_fail,
                "n_not_assessable": n_not_assessable,
                "exceedances": exceedances,
            }
        )
        if model_flagged is not UNSET:
            field_dict["model_flagged"] = model_flagged
        if model_worst_margin_db is not UNSET:
            field_dict["model_worst_margin_db"] = model_worst_margin_db

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        line = d.pop("line")

        axis = d.pop("axis")

        quantity = d.pop("quantity")

        verdict = ComplianceRowVerdict(d.pop("verdict"))

        def _parse_worst_margin_db(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_margin_db = _parse_worst_margin_db(d.pop("worst_margin_db"))

        def _parse_worst_freq_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        worst_freq_hz = _parse_worst_freq_hz(d.pop("worst_freq_hz"))

        n_pass = d.pop("n_pass")

        n_fail = d.pop("n_fail")

        n_not_assessable = d.pop("n_not_assessable")

        exceedances = d.pop("exceedances")

        def _parse_model_flagged(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        model_flagged = _parse_model_flagged(d.pop("model_flagged", UNSET))

        def _parse_model_worst_margin_db(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        model_worst_margin_db = _parse_model_worst_margin_db(
            d.pop("model_worst_margin_db", UNSET)
        )

        compliance_row = cls(
            line=line,
            axis=axis,
            quantity=quantity,
            verdict=verdict,
            worst_margin_db=worst_margin_db,
            worst_freq_hz=worst_freq_hz,
            n_pass=n_pass,
            n_fail=n_fail,
            n_not_assessable=n_not_assessable,
            exceedances=exceedances,
            model_flagged=model_flagged,
            model_worst_margin_db=model_worst_margin_db,
        )

        compliance_row.additional_properties = d
        return compliance_row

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
