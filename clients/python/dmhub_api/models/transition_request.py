from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.transition_request_action import TransitionRequestAction
from ..types import UNSET, Unset

T = TypeVar("T", bound="TransitionRequest")


@_attrs_define
class TransitionRequest:
    """Move the version on: suppliers ``submit`` / ``withdraw``, reviewers ``start_review`` / ``approve`` /
    ``request_changes``. ``reason`` is the decision record, required (non-blank) for approve, request_changes
    and withdraw.

        Attributes:
            action (TransitionRequestAction):
            reason (str | Unset): why (the decision record) Default: ''.
            acknowledge_verdict (bool | Unset): approve only: the reviewer has seen that the latest compliance verdict of
                the version is fail or not assessable (without it such an approval answers 409 naming the verdict; see the
                approval preflight) Default: False.
    """

    action: TransitionRequestAction
    reason: str | Unset = ""
    acknowledge_verdict: bool | Unset = False

    def to_dict(self) -> dict[str, Any]:
        action = self.action.value

        reason = self.reason

        acknowledge_verdict = self.acknowledge_verdict

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "action": action,
            }
        )
        if reason is not UNSET:
            field_dict["reason"] = reason
        if acknowledge_verdict is not UNSET:
            field_dict["acknowledge_verdict"] = acknowledge_verdict

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        action = TransitionRequestAction(d.pop("action"))

        reason = d.pop("reason", UNSET)

        acknowledge_verdict = d.pop("acknowledge_verdict", UNSET)

        transition_request = cls(
            action=action,
            reason=reason,
            acknowledge_verdict=acknowledge_verdict,
        )

        return transition_request
