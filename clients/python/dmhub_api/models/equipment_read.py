from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.equipment_read_build import EquipmentReadBuild
from ..models.equipment_read_kind import EquipmentReadKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.cryocooler_properties import CryocoolerProperties
    from ..models.drive_properties import DriveProperties
    from ..models.gyro_properties import GyroProperties
    from ..models.interface_frame import InterfaceFrame
    from ..models.mass_properties import MassProperties
    from ..models.other_properties import OtherProperties
    from ..models.wheel_properties import WheelProperties


T = TypeVar("T", bound="EquipmentRead")


@_attrs_define
class EquipmentRead:
    """
    Attributes:
        kind (EquipmentReadKind):
        name (str):
        id (UUID):
        project_id (UUID):
        organisation_id (UUID):
        created_at (datetime.datetime):
        updated_at (datetime.datetime):
        type_designation (str | Unset): type, e.g. TYPE-M Default: ''.
        serial (str | Unset):  Default: ''.
        build (EquipmentReadBuild | Unset):  Default: EquipmentReadBuild.EM.
        mass_properties (MassProperties | None | Unset):
        interface (InterfaceFrame | Unset): The interface frame: its origin (the reference point, where the 6 components
            and the mass properties
            refer to) and axes. The text fields describe them for people; the optional numbers place the frame in
            the unit's mechanical (drawing) frame for a system model: ``origin_m`` is the reference point and the
            rows of ``axes_in_mechanical_frame`` are the interface X, Y, Z unit vectors, both in the mechanical
            frame (a right-handed rotation, so ``v_mech = Rᵀ·v_if`` with R the matrix as given).
        properties (CryocoolerProperties | DriveProperties | GyroProperties | None | OtherProperties | Unset |
            WheelProperties):
    """

    kind: EquipmentReadKind
    name: str
    id: UUID
    project_id: UUID
    organisation_id: UUID
    created_at: datetime.datetime
    updated_at: datetime.datetime
    type_designation: str | Unset = ""
    serial: str | Unset = ""
    build: EquipmentReadBuild | Unset = EquipmentReadBuild.EM
    mass_properties: MassProperties | None | Unset = UNSET
    interface: InterfaceFrame | Unset = UNSET
    properties: (
        CryocoolerProperties
        | DriveProperties
        | GyroProperties
        | None
        | OtherProperties
        | Unset
        | WheelProperties
    ) = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.cryocooler_properties import CryocoolerProperties
        from ..models.drive_properties import DriveProperties
        from ..models.gyro_properties import GyroProperties
        from ..models.mass_properties import MassProperties
        from ..models.other_properties import OtherProperties
        from ..models.wheel_properties import WheelProperties

        kind = self.kind.value

        name = self.name

        id = str(self.id)

        project_id = str(self.project_id)

        organisation_id = str(self.organisation_id)

        created_at = self.created_at.isoformat()

        updated_at = self.updated_at.isoformat()

        type_designation = self.type_designation

        serial = self.serial

        build: str | Unset = UNSET
        if not isinstance(self.build, Unset):
            build = self.build.value

        mass_properties: dict[str, Any] | None | Unset
        if isinstance(self.mass_properties, Unset):
            mass_properties = UNSET
        elif isinstance(self.mass_properties, MassProperties):
            mass_properties = self.mass_properties.to_dict()
        else:
            mass_properties = self.mass_properties

        interface: dict[str, Any] | Unset = UNSET
        if not isinstance(self.interface, Unset):
            interface = self.interface.to_dict()

        properties: dict[str, Any] | None | Unset
        if isinstance(self.properties, Unset):
            properties = UNSET
        elif (
            isinstance(self.properties, WheelProperties)
            or isinstance(self.properties, GyroProperties)
            or isinstance(self.properties, CryocoolerProperties)
            or isinstance(self.properties, DriveProperties)
            or isinstance(self.properties, OtherProperties)
        ):
            properties = self.properties.to_dict()
        else:
            properties = self.properties

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "name": name,
                "id": id,
                "project_id": project_id,
                "organisation_id": organisation_id,
                "created_at": created_at,
                "updated_at": updated_at,
            }
        )
        if type_designation is not UNSET:
            field_dict["type_designation"] = type_designation
        if serial is not UNSET:
            field_dict["serial"] = serial
        if build is not UNSET:
            field_dict["build"] = build
        if mass_properties is not UNSET:
            field_dict["mass_properties"] = mass_properties
        if interface is not UNSET:
            field_dict["interface"] = interface
        if properties is not UNSET:
            field_dict["properties"] = properties

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.cryocooler_properties import CryocoolerProperties
        from ..models.drive_properties import DriveProperties
        from ..models.gyro_properties import GyroProperties
        from ..models.interface_frame import InterfaceFrame
        from ..models.mass_properties import MassProperties
        from ..models.other_properties import OtherProperties
        from ..models.wheel_properties import WheelProperties

        d = dict(src_dict)
        kind = EquipmentReadKind(d.pop("kind"))

        name = d.pop("name")

        id = UUID(d.pop("id"))

        project_id = UUID(d.pop("project_id"))

        organisation_id = UUID(d.pop("organisation_id"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        updated_at = datetime.datetime.fromisoformat(d.pop("updated_at"))

        type_designation = d.pop("type_designation", UNSET)

        serial = d.pop("serial", UNSET)

        _build = d.pop("build", UNSET)
        build: EquipmentReadBuild | Unset
        if isinstance(_build, Unset):
            build = UNSET
        else:
            build = EquipmentReadBuild(_build)

        def _parse_mass_properties(data: object) -> MassProperties | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                mass_properties_type_0 = MassProperties.from_dict(data)

                return mass_properties_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MassProperties | None | Unset, data)

        mass_properties = _parse_mass_properties(d.pop("mass_properties", UNSET))

        _interface = d.pop("interface", UNSET)
        interface: InterfaceFrame | Unset
        if isinstance(_interface, Unset):
            interface = UNSET
        else:
            interface = InterfaceFrame.from_dict(_interface)

        def _parse_properties(
            data: object,
        ) -> (
            CryocoolerProperties
            | DriveProperties
            | GyroProperties
            | None
            | OtherProperties
            | Unset
            | WheelProperties
        ):
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                properties_type_0_type_0 = WheelProperties.from_dict(data)

                return properties_type_0_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                properties_type_0_type_1 = GyroProperties.from_dict(data)

                return properties_type_0_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                properties_type_0_type_2 = CryocoolerProperties.from_dict(data)

                return properties_type_0_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                properties_type_0_type_3 = DriveProperties.from_dict(data)

                return properties_type_0_type_3
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                properties_type_0_type_4 = OtherProperties.from_dict(data)

                return properties_type_0_type_4
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(
                CryocoolerProperties
                | DriveProperties
                | GyroProperties
                | None
                | OtherProperties
                | Unset
                | WheelProperties,
                data,
            )

        properties = _parse_properties(d.pop("properties", UNSET))

        equipment_read = cls(
            kind=kind,
            name=name,
            id=id,
            project_id=project_id,
            organisation_id=organisation_id,
            created_at=created_at,
            updated_at=updated_at,
            type_designation=type_designation,
            serial=serial,
            build=build,
            mass_properties=mass_properties,
            interface=interface,
            properties=properties,
        )

        return equipment_read
