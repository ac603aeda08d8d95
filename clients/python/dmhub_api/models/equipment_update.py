from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.equipment_update_build_type_0 import EquipmentUpdateBuildType0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.cryocooler_properties import CryocoolerProperties
    from ..models.drive_properties import DriveProperties
    from ..models.gyro_properties import GyroProperties
    from ..models.interface_frame import InterfaceFrame
    from ..models.mass_properties import MassProperties
    from ..models.other_properties import OtherProperties
    from ..models.wheel_properties import WheelProperties


T = TypeVar("T", bound="EquipmentUpdate")


@_attrs_define
class EquipmentUpdate:
    """
    Attributes:
        name (None | str | Unset):
        type_designation (None | str | Unset):
        serial (None | str | Unset):
        build (EquipmentUpdateBuildType0 | None | Unset):
        mass_properties (MassProperties | None | Unset):
        interface (InterfaceFrame | None | Unset):
        properties (CryocoolerProperties | DriveProperties | GyroProperties | None | OtherProperties | Unset |
            WheelProperties):
    """

    name: None | str | Unset = UNSET
    type_designation: None | str | Unset = UNSET
    serial: None | str | Unset = UNSET
    build: EquipmentUpdateBuildType0 | None | Unset = UNSET
    mass_properties: MassProperties | None | Unset = UNSET
    interface: InterfaceFrame | None | Unset = UNSET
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
        from ..models.interface_frame import InterfaceFrame
        from ..models.mass_properties import MassProperties
        from ..models.other_properties import OtherProperties
        from ..models.wheel_properties import WheelProperties

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        type_designation: None | str | Unset
        if isinstance(self.type_designation, Unset):
            type_designation = UNSET
        else:
            type_designation = self.type_designation

        serial: None | str | Unset
        if isinstance(self.serial, Unset):
            serial = UNSET
        else:
            serial = self.serial

        build: None | str | Unset
        if isinstance(self.build, Unset):
            build = UNSET
        elif isinstance(self.build, EquipmentUpdateBuildType0):
            build = self.build.value
        else:
            build = self.build

        mass_properties: dict[str, Any] | None | Unset
        if isinstance(self.mass_properties, Unset):
            mass_properties = UNSET
        elif isinstance(self.mass_properties, MassProperties):
            mass_properties = self.mass_properties.to_dict()
        else:
            mass_properties = self.mass_properties

        interface: dict[str, Any] | None | Unset
        if isinstance(self.interface, Unset):
            interface = UNSET
        elif isinstance(self.interface, InterfaceFrame):
            interface = self.interface.to_dict()
        else:
            interface = self.interface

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

        field_dict.update({})
        if name is not UNSET:
            field_dict["name"] = name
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

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        def _parse_type_designation(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        type_designation = _parse_type_designation(d.pop("type_designation", UNSET))

        def _parse_serial(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        serial = _parse_serial(d.pop("serial", UNSET))

        def _parse_build(data: object) -> EquipmentUpdateBuildType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                build_type_0 = EquipmentUpdateBuildType0(data)

                return build_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EquipmentUpdateBuildType0 | None | Unset, data)

        build = _parse_build(d.pop("build", UNSET))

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

        def _parse_interface(data: object) -> InterfaceFrame | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                interface_type_0 = InterfaceFrame.from_dict(data)

                return interface_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(InterfaceFrame | None | Unset, data)

        interface = _parse_interface(d.pop("interface", UNSET))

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

        equipment_update = cls(
            name=name,
            type_designation=type_designation,
            serial=serial,
            build=build,
            mass_properties=mass_properties,
            interface=interface,
            properties=properties,
        )

        return equipment_update
