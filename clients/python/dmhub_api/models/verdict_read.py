from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.verdict_read_verdict import VerdictReadVerdict

T = TypeVar("T", bound="VerdictRead")


@_attrs_define
class VerdictRead:
    """The latest compliance result of the version against one requirement set.

    Attributes:
        compliance_id (UUID):
        requirement_set_id (None | UUID): null when the set was deleted since
        requirement_name (str):
        verdict (VerdictReadVerdict):
        created_at (datetime.datetime):
    """

    compliance_id: UUID
    requirement_set_id: None | UUID
    requirement_name: str
    verdict: VerdictReadVerdict
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        compliance_id = str(self.compliance_id)

        requirement_set_id: None | str
        if isinstance(self.requirement_set_id, UUID):
            requirement_set_id = str(self.requirement_set_id)
        else:
            requirement_set_id = self.requirement_set_id

        requirement_name = self.requirement_name

        verdict = self.verdict.value

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "compliance_id": compliance_id,
                "requirement_set_id": requirement_set_id,
                "requirement_name": requirement_name,
                "verdict": verdict,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        compliance_id = UUID(d.pop("compliance_id"))

        def _parse_requirement_set_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                requirement_set_id_type_0 = UUID(data)

                return requirement_set_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        requirement_set_id = _parse_requirement_set_id(d.pop("requirement_set_id"))

        requirement_name = d.pop("requirement_name")

        verdict = VerdictReadVerdict(d.pop("verdict"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        verdict_read = cls(
            compliance_id=compliance_id,
            requirement_set_id=requirement_set_id,
            requirement_name=requirement_name,
            verdict=verdict,
            created_at=created_at,
        )

        verdict_read.additional_properties = d
        return verdict_read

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
