from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.campaign_update_method_type_0 import CampaignUpdateMethodType0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.campaign_setup import CampaignSetup


T = TypeVar("T", bound="CampaignUpdate")


@_attrs_define
class CampaignUpdate:
    """
    Attributes:
        name (None | str | Unset):
        date (datetime.date | None | Unset):
        facility (None | str | Unset):
        method (CampaignUpdateMethodType0 | None | Unset):
        setup (CampaignSetup | None | Unset):
        notes (None | str | Unset):
    """

    name: None | str | Unset = UNSET
    date: datetime.date | None | Unset = UNSET
    facility: None | str | Unset = UNSET
    method: CampaignUpdateMethodType0 | None | Unset = UNSET
    setup: CampaignSetup | None | Unset = UNSET
    notes: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.campaign_setup import CampaignSetup

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        date: None | str | Unset
        if isinstance(self.date, Unset):
            date = UNSET
        elif isinstance(self.date, datetime.date):
            date = self.date.isoformat()
        else:
            date = self.date

        facility: None | str | Unset
        if isinstance(self.facility, Unset):
            facility = UNSET
        else:
            facility = self.facility

        method: None | str | Unset
        if isinstance(self.method, Unset):
            method = UNSET
        elif isinstance(self.method, CampaignUpdateMethodType0):
            method = self.method.value
        else:
            method = self.method

        setup: dict[str, Any] | None | Unset
        if isinstance(self.setup, Unset):
            setup = UNSET
        elif isinstance(self.setup, CampaignSetup):
            setup = self.setup.to_dict()
        else:
            setup = self.setup

        notes: None | str | Unset
        if isinstance(self.notes, Unset):
            notes = UNSET
        else:
            notes = self.notes

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if name is not UNSET:
            field_dict["name"] = name
        if date is not UNSET:
            field_dict["date"] = date
        if facility is not UNSET:
            field_dict["facility"] = facility
        if method is not UNSET:
            field_dict["method"] = method
        if setup is not UNSET:
            field_dict["setup"] = setup
        if notes is not UNSET:
            field_dict["notes"] = notes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.campaign_setup import CampaignSetup

        d = dict(src_dict)

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        def _parse_date(data: object) -> datetime.date | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                date_type_0 = datetime.date.fromisoformat(data)

                return date_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.date | None | Unset, data)

        date = _parse_date(d.pop("date", UNSET))

        def _parse_facility(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        facility = _parse_facility(d.pop("facility", UNSET))

        def _parse_method(data: object) -> CampaignUpdateMethodType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                method_type_0 = CampaignUpdateMethodType0(data)

                return method_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CampaignUpdateMethodType0 | None | Unset, data)

        method = _parse_method(d.pop("method", UNSET))

        def _parse_setup(data: object) -> CampaignSetup | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                setup_type_0 = CampaignSetup.from_dict(data)

                return setup_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CampaignSetup | None | Unset, data)

        setup = _parse_setup(d.pop("setup", UNSET))

        def _parse_notes(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        notes = _parse_notes(d.pop("notes", UNSET))

        campaign_update = cls(
            name=name,
            date=date,
            facility=facility,
            method=method,
            setup=setup,
            notes=notes,
        )

        return campaign_update
