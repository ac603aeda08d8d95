from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.run_create_role import RunCreateRole
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.acquisition import Acquisition
    from ..models.operating_condition import OperatingCondition


T = TypeVar("T", bound="RunCreate")


@_attrs_define
class RunCreate:
    """
    Attributes:
        name (str):
        role (RunCreateRole | Unset):  Default: RunCreateRole.OPERATING.
        condition (OperatingCondition | Unset): What the device was doing. Speeds in rpm at the API, rad/s inside.
        acquisition (Acquisition | Unset):
        background_before_id (None | Unset | UUID): background run recorded before
        background_after_id (None | Unset | UUID): background run recorded after
        notes (str | Unset):  Default: ''.
    """

    name: str
    role: RunCreateRole | Unset = RunCreateRole.OPERATING
    condition: OperatingCondition | Unset = UNSET
    acquisition: Acquisition | Unset = UNSET
    background_before_id: None | Unset | UUID = UNSET
    background_after_id: None | Unset | UUID = UNSET
    notes: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        role: str | Unset = UNSET
        if not isinstance(self.role, Unset):
            role = self.role.value

        condition: dict[str, Any] | Unset = UNSET
        if not isinstance(self.condition, Unset):
            condition = self.condition.to_dict()

        acquisition: dict[str, Any] | Unset = UNSET
        if not isinstance(self.acquisition, Unset):
            acquisition = self.acquisition.to_dict()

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

        notes = self.notes

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
            }
        )
        if role is not UNSET:
            field_dict["role"] = role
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
        name = d.pop("name")

        _role = d.pop("role", UNSET)
        role: RunCreateRole | Unset
        if isinstance(_role, Unset):
            role = UNSET
        else:
            role = RunCreateRole(_role)

        _condition = d.pop("condition", UNSET)
        condition: OperatingCondition | Unset
        if isinstance(_condition, Unset):
            condition = UNSET
        else:
            condition = OperatingCondition.from_dict(_condition)

        _acquisition = d.pop("acquisition", UNSET)
        acquisition: Acquisition | Unset
        if isinstance(_acquisition, Unset):
            acquisition = UNSET
        else:
            acquisition = Acquisition.from_dict(_acquisition)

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

        notes = d.pop("notes", UNSET)

        run_create = cls(
            name=name,
            role=role,
            condition=condition,
            acquisition=acquisition,
            background_before_id=background_before_id,
            background_after_id=background_after_id,
            notes=notes,
        )

        return run_create
