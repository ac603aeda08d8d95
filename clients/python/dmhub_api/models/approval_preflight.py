from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.approval_preflight_verdict_type_0 import ApprovalPreflightVerdictType0

if TYPE_CHECKING:
    from ..models.verdict_read import VerdictRead


T = TypeVar("T", bound="ApprovalPreflight")


@_attrs_define
class ApprovalPreflight:
    """What a reviewer must know before approving: the version's latest compliance verdicts (the newest
    result per requirement set) and the worst of them.

        Attributes:
            verdict (ApprovalPreflightVerdictType0 | None): the worst latest verdict: fail, then not_assessable, then pass;
                null: never checked
            needs_acknowledgement (bool): approve needs acknowledge_verdict=true (the verdict is fail or not assessable)
            results (list[VerdictRead]):
    """

    verdict: ApprovalPreflightVerdictType0 | None
    needs_acknowledgement: bool
    results: list[VerdictRead]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        verdict: None | str
        if isinstance(self.verdict, ApprovalPreflightVerdictType0):
            verdict = self.verdict.value
        else:
            verdict = self.verdict

        needs_acknowledgement = self.needs_acknowledgement

        results = []
        for results_item_data in self.results:
            results_item = results_item_data.to_dict()
            results.append(results_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "verdict": verdict,
                "needs_acknowledgement": needs_acknowledgement,
                "results": results,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.verdict_read import VerdictRead

        d = dict(src_dict)

        def _parse_verdict(data: object) -> ApprovalPreflightVerdictType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                verdict_type_0 = ApprovalPreflightVerdictType0(data)

                return verdict_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ApprovalPreflightVerdictType0 | None, data)

        verdict = _parse_verdict(d.pop("verdict"))

        needs_acknowledgement = d.pop("needs_acknowledgement")

        results = []
        _results = d.pop("results")
        for results_item_data in _results:
            results_item = VerdictRead.from_dict(results_item_data)

            results.append(results_item)

        approval_preflight = cls(
            verdict=verdict,
            needs_acknowledgement=needs_acknowledgement,
            results=results,
        )

        approval_preflight.additional_properties = d
        return approval_preflight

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
