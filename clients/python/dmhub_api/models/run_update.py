from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.acquisition import Acquisition
    from ..models.operating_condition import OperatingCondition


T = TypeVar("T", bound="RunUpdate")


@_attrs_define
class RunUpdate:
    """
    Attributes:
        name (None | str | Unset):
        condition (None | OperatingCondition | Unset):
        acquisition (Acquisition | None | Unset):
        background_before_id (None | Unset | UUID):
        background_after_id (None | Unset | UUID):
        notes (None | str | Unset):
    """

    name: None | str | Unset = UNSET
    condition: None | OperatingCondition | Unset = UNSET
    acquisition: Acquisition | None | Unset = UNSET
    background_before_id: None | Unset | UUID = UNSET
    background_after_id: None | Unset | UUID = UNSET
    notes: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.acquisition import Acquisition
        from ..models.operating_condition import OperatingCondition

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        condition: dict[str, Any] | None | Unset
        if isinstance(self.condition, Unset):
            condition = UNSET
        elif isinstance(self.condition, OperatingCondition):
            condition = self.condition.to_dict()
        else:
            condition = self.condition

        acquisition: dict[str, Any] | None | Unset
        if isinstance(self.acquisition, Unset):
            acquisition = UNSET
        elif isinstance(self.acquisition, Acquisition):
            acquisition = self.acquisition.to_dict()
        else:
            acquisition = self.acquisition

        background_before_id: None | str | Unset
        if isinstance(self.background_before_id, Unset):
            background_before_id = UNSET
        elif isinstance(self.background_before_id, UUID):
            background_before_id = str(self.background_before_id)
        else:
            background_before_id = self.background_before_id

        background_after_id: None | str | Unset
        if isinstance(self.background_after_id, Unset):
            background_after_id = UNSET
        elif isinstance(self.background_after_id, UUID):
            background_after_id = str(self.background_after_id)
        else:
            background_after_id = self.background_after_id

        notes: None | str | Unset
        if isinstance(self.notes, Unset):
            notes = UNSET
        else:
            notes = self.notes

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if name is not UNSET:
            field_dict["name"] = name
        if condition is not UNSET:
            field_dict["condition"] = condition
        if acquisition is not UNSET:
            field_dict["acquisition"] = acquisition
        if background_before_id is not UNSET:
            field_dict["background_before_id"] = background_before_id
        if background_after_id is not UNSET:
            field_dict["background_after_id"] = background_after_id
        if notes is not UNSET:
            field_dict["notes"] = notes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.acquisition import Acquisition
        from ..models.operating_condition import OperatingCondition

        d = dict(src_dict)

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        def _parse_condition(data: object) -> None | OperatingCondition | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                condition_type_0 = OperatingCondition.from_dict(data)

                return condition_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | OperatingCondition | Unset, data)

        condition = _parse_condition(d.pop("condition", UNSET))

        def _parse_acquisition(data: object) -> Acquisition | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                acquisition_type_0 = Acquisition.from_dict(data)

                return acquisition_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Acquisition | None | Unset, data)

        acquisition = _parse_acquisition(d.pop("acquisition", UNSET))

        def _parse_background_before_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                background_before_id_type_0 = UUID(data)

                return background_before_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        background_before_id = _parse_background_before_id(
            d.pop("background_before_id", UNSET)
        )

        def _parse_background_after_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                background_after_id_type_0 = UUID(data)

                return background_after_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        background_after_id = _parse_background_after_id(
            d.pop("background_after_id", UNSET)
        )

        def _parse_notes(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        notes = _parse_notes(d.pop("notes", UNSET))

        run_update = cls(
            name=name,
            condition=condition,
            acquisition=acquisition,
            background_before_id=background_before_id,
            background_after_id=background_after_id,
            notes=notes,
        )

        return run_update
