from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..models.campaign_create_method import CampaignCreateMethod
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.campaign_setup import CampaignSetup


T = TypeVar("T", bound="CampaignCreate")


@_attrs_define
class CampaignCreate:
    """
    Attributes:
        name (str):
        date (datetime.date):
        method (CampaignCreateMethod):
        facility (str | Unset):  Default: ''.
        setup (CampaignSetup | Unset):
        notes (str | Unset):  Default: ''.
    """

    name: str
    date: datetime.date
    method: CampaignCreateMethod
    facility: str | Unset = ""
    setup: CampaignSetup | Unset = UNSET
    notes: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        date = self.date.isoformat()

        method = self.method.value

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

        method = CampaignCreateMethod(d.pop("method"))

        facility = d.pop("facility", UNSET)

        _setup = d.pop("setup", UNSET)
        setup: CampaignSetup | Unset
        if isinstance(_setup, Unset):
            setup = UNSET
        else:
            setup = CampaignSetup.from_dict(_setup)

        notes = d.pop("notes", UNSET)

        campaign_create = cls(
            name=name,
            date=date,
            method=method,
            facility=facility,
            setup=setup,
            notes=notes,
        )

        return campaign_create
