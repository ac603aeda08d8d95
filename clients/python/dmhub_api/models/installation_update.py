from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.euler_angles import EulerAngles


T = TypeVar("T", bound="InstallationUpdate")


@_attrs_define
class InstallationUpdate:
    """
    Attributes:
        label (None | str | Unset):
        group (None | str | Unset):
        model_id (None | Unset | UUID):
        model_version_id (None | Unset | UUID):
        position_m (list[float] | None | Unset):
        rotation (list[list[float]] | None | Unset):
        euler_deg (EulerAngles | None | Unset):
        description (None | str | Unset):
    """

    label: None | str | Unset = UNSET
    group: None | str | Unset = UNSET
    model_id: None | Unset | UUID = UNSET
    model_version_id: None | Unset | UUID = UNSET
    position_m: list[float] | None | Unset = UNSET
    rotation: list[list[float]] | None | Unset = UNSET
    euler_deg: EulerAngles | None | Unset = UNSET
    description: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.euler_angles import EulerAngles

        label: None | str | Unset
        if isinstance(self.label, Unset):
            label = UNSET
        else:
            label = self.label

        group: None | str | Unset
        if isinstance(self.group, Unset):
            group = UNSET
        else:
            group = self.group

        model_id: None | str | Unset
        if isinstance(self.model_id, Unset):
            model_id = UNSET
        elif isinstance(self.model_id, UUID):
            model_id = str(self.model_id)
        else:
            model_id = self.model_id

        model_version_id: None | str | Unset
        if isinstance(self.model_version_id, Unset):
            model_version_id = UNSET
        elif isinstance(self.model_version_id, UUID):
            model_version_id = str(self.model_version_id)
        else:
            model_version_id = self.model_version_id

        position_m: list[float] | None | Unset
        if isinstance(self.position_m, Unset):
            position_m = UNSET
        elif isinstance(self.position_m, list):
            position_m = []
            for position_m_type_0_item_data in self.position_m:
                position_m_type_0_item: float
                position_m_type_0_item = position_m_type_0_item_data
                position_m.append(position_m_type_0_item)

        else:
            position_m = self.position_m

        rotation: list[list[float]] | None | Unset
        if isinstance(self.rotation, Unset):
            rotation = UNSET
        elif isinstance(self.rotation, list):
            rotation = []
            for rotation_type_0_item_data in self.rotation:
                rotation_type_0_item = rotation_type_0_item_data

                rotation.append(rotation_type_0_item)

        else:
            rotation = self.rotation

        euler_deg: dict[str, Any] | None | Unset
        if isinstance(self.euler_deg, Unset):
            euler_deg = UNSET
        elif isinstance(self.euler_deg, EulerAngles):
            euler_deg = self.euler_deg.to_dict()
        else:
            euler_deg = self.euler_deg

        description: None | str | Unset
        if isinstance(self.description, Unset):
            description = UNSET
        else:
            description = self.description

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if label is not UNSET:
            field_dict["label"] = label
        if group is not UNSET:
            field_dict["group"] = group
        if model_id is not UNSET:
            field_dict["model_id"] = model_id
        if model_version_id is not UNSET:
            field_dict["model_version_id"] = model_version_id
        if position_m is not UNSET:
            field_dict["position_m"] = position_m
        if rotation is not UNSET:
            field_dict["rotation"] = rotation
        if euler_deg is not UNSET:
            field_dict["euler_deg"] = euler_deg
        if description is not UNSET:
            field_dict["description"] = description

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.euler_angles import EulerAngles

        d = dict(src_dict)

        def _parse_label(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        label = _parse_label(d.pop("label", UNSET))

        def _parse_group(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        group = _parse_group(d.pop("group", UNSET))

        def _parse_model_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                model_id_type_0 = UUID(data)

                return model_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        model_id = _parse_model_id(d.pop("model_id", UNSET))

        def _parse_model_version_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                model_version_id_type_0 = UUID(data)

                return model_version_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        model_version_id = _parse_model_version_id(d.pop("model_version_id", UNSET))

        def _parse_position_m(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                position_m_type_0 = []
                _position_m_type_0 = data
                for position_m_type_0_item_data in _position_m_type_0:

                    def _parse_position_m_type_0_item(data: object) -> float:
                        return cast(float, data)

                    position_m_type_0_item = _parse_position_m_type_0_item(
                        position_m_type_0_item_data
                    )

                    position_m_type_0.append(position_m_type_0_item)

                return position_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        position_m = _parse_position_m(d.pop("position_m", UNSET))

        def _parse_rotation(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rotation_type_0 = []
                _rotation_type_0 = data
                for rotation_type_0_item_data in _rotation_type_0:
                    rotation_type_0_item = cast(list[float], rotation_type_0_item_data)

                    rotation_type_0.append(rotation_type_0_item)

                return rotation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        rotation = _parse_rotation(d.pop("rotation", UNSET))

        def _parse_euler_deg(data: object) -> EulerAngles | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                euler_deg_type_0 = EulerAngles.from_dict(data)

                return euler_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EulerAngles | None | Unset, data)

        euler_deg = _parse_euler_deg(d.pop("euler_deg", UNSET))

        def _parse_description(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        description = _parse_description(d.pop("description", UNSET))

        installation_update = cls(
            label=label,
            group=group,
            model_id=model_id,
            model_version_id=model_version_id,
            position_m=position_m,
            rotation=rotation,
            euler_deg=euler_deg,
            description=description,
        )

        return installation_update
