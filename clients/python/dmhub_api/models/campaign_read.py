from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar
from uuid import UUID

from attrs import define as _attrs_define

from ..models.campaign_read_method import CampaignReadMethod
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.campaign_setup import CampaignSetup


T = TypeVar("T", bound="CampaignRead")


@_attrs_define
class CampaignRead:
    """
    Attributes:
        name (str):
        date (datetime.date):
        method (CampaignReadMethod):
        id (UUID):
        equipment_id (UUID):
        created_at (datetime.datetime):
        updated_at (datetime.datetime):
        facility (str | Unset):  Default: ''.
        setup (CampaignSetup | Unset):
        notes (str | Unset):  Default: ''.
    """

    name: str
    date: datetime.date
    method: CampaignReadMethod
    id: UUID
    equipment_id: UUID
    created_at: datetime.datetime
    updated_at: datetime.datetime
    facility: str | Unset = ""
    setup: CampaignSetup | Unset = UNSET
    notes: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        date = self.date.isoformat()

        method = self.method.value

        id = str(self.id)

        equipment_id = str(self.equipment_id)

        created_at = self.created_at.isoformat()

        updated_at = self.updated_at.isoformat()

        facility = self.facility

        setup: dict[str, Any] | Unset = UNSET
        if not isinstance(self.setup, Unset):
            setup = self.setup.to_dict()

        notes = self.notes

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "date": date,
                "method": method,
                "id": id,
                "equipment_id": equipment_id,
                "created_at": created_at,
                "updated_at": updated_at,
            }
        )
        if facility is not UNSET:
            field_dict["facility"] = facility
        if setup is not UNSET:
            field_dict["setup"] = setup
        if notes is not UNSET:
            field_dict["notes"] = notes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.campaign_setup import CampaignSetup

        d = dict(src_dict)
        name = d.pop("name")

        date = datetime.date.fromisoformat(d.pop("date"))

        method = CampaignReadMethod(d.pop("method"))

        id = UUID(d.pop("id"))

        equipment_id = UUID(d.pop("equipment_id"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        updated_at = datetime.datetime.fromisoformat(d.pop("updated_at"))

        facility = d.pop("facility", UNSET)

        _setup = d.pop("setup", UNSET)
        setup: CampaignSetup | Unset
        if isinstance(_setup, Unset):
            setup = UNSET
        else:
            setup = CampaignSetup.from_dict(_setup)

        notes = d.pop("notes", UNSET)

        campaign_read = cls(
            name=name,
            date=date,
            method=method,
            id=id,
            equipment_id=equipment_id,
            created_at=created_at,
            updated_at=updated_at,
            facility=facility,
            setup=setup,
            notes=notes,
        )

        return campaign_read
