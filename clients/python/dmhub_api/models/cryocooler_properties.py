from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..models.cryocooler_properties_drive_axis import CryocoolerPropertiesDriveAxis
from ..models.cryocooler_properties_unit import CryocoolerPropertiesUnit
from ..types import UNSET, Unset

T = TypeVar("T", bound="CryocoolerProperties")


@_attrs_define
class CryocoolerProperties:
    """
    Attributes:
        drive_frequency_hz (float):
        kind (Literal['cryocooler'] | Unset):  Default: 'cryocooler'.
        drive_axis (CryocoolerPropertiesDriveAxis | Unset):  Default: CryocoolerPropertiesDriveAxis.Z.
        unit (CryocoolerPropertiesUnit | Unset):  Default: CryocoolerPropertiesUnit.BOTH.
    """

    drive_frequency_hz: float
    kind: Literal["cryocooler"] | Unset = "cryocooler"
    drive_axis: CryocoolerPropertiesDriveAxis | Unset = CryocoolerPropertiesDriveAxis.Z
    unit: CryocoolerPropertiesUnit | Unset = CryocoolerPropertiesUnit.BOTH

    def to_dict(self) -> dict[str, Any]:
        drive_frequency_hz = self.drive_frequency_hz

        kind = self.kind

        drive_axis: str | Unset = UNSET
        if not isinstance(self.drive_axis, Unset):
            drive_axis = self.drive_axis.value

        unit: str | Unset = UNSET
        if not isinstance(self.unit, Unset):
            unit = self.unit.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "drive_frequency_hz": drive_frequency_hz,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if drive_axis is not UNSET:
            field_dict["drive_axis"] = drive_axis
        if unit is not UNSET:
            field_dict["unit"] = unit

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        drive_frequency_hz = d.pop("drive_frequency_hz")

        kind = cast(Literal["cryocooler"] | Unset, d.pop("kind", UNSET))
        if kind != "cryocooler" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'cryocooler', got '{kind}'")

        _drive_axis = d.pop("drive_axis", UNSET)
        drive_axis: CryocoolerPropertiesDriveAxis | Unset
        if isinstance(_drive_axis, Unset):
            drive_axis = UNSET
        else:
            drive_axis = CryocoolerPropertiesDriveAxis(_drive_axis)

        _unit = d.pop("unit", UNSET)
        unit: CryocoolerPropertiesUnit | Unset
        if isinstance(_unit, Unset):
            unit = UNSET
        else:
            unit = CryocoolerPropertiesUnit(_unit)

        cryocooler_properties = cls(
            drive_frequency_hz=drive_frequency_hz,
            kind=kind,
            drive_axis=drive_axis,
            unit=unit,
        )

        return cryocooler_properties
