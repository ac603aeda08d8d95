from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.air_bearing_axis_axis import AirBearingAxisAxis
from ..types import UNSET, Unset

T = TypeVar("T", bound="AirBearingAxis")


@_attrs_define
class AirBearingAxis:
    """One axis of the air-bearing table (§7.2.2.2): the displacement channel measuring it and the masses,
    damping and stiffness of eq. 7.2.2.2-3 along it (translation: kg, N s/m, N/m; rotation: kg m²,
    N m s/rad, N m/rad).

        Attributes:
            axis (AirBearingAxisAxis): x, y, z (force Fx, Fy, Fz) or rx, ry, rz (torque Mx, My, Mz)
            channel (str): displacement channel [m] for x/y/z, angle channel [rad] for rx/ry/rz
            slider_mass (float): ᴬM: slider mass [kg] (x/y/z) or its inertia about the axis [kg m²] (rx/ry/rz)
            source_mass (float | None | Unset): ᴰM [kg or kg m²]; default: from the equipment's mass properties, m for x/y/z
                and the diagonal of the inertia about the interface reference point for rx/ry/rz
            damping (float | Unset): C [N s/m or N m s/rad] Default: 0.0.
            stiffness (float | Unset): K [N/m or N m/rad] Default: 0.0.
    """

    axis: AirBearingAxisAxis
    channel: str
    slider_mass: float
    source_mass: float | None | Unset = UNSET
    damping: float | Unset = 0.0
    stiffness: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis.value

        channel = self.channel

        slider_mass = self.slider_mass

        source_mass: float | None | Unset
        if isinstance(self.source_mass, Unset):
            source_mass = UNSET
        else:
            source_mass = self.source_mass

        damping = self.damping

        stiffness = self.stiffness

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "axis": axis,
                "channel": channel,
                "slider_mass": slider_mass,
            }
        )
        if source_mass is not UNSET:
            field_dict["source_mass"] = source_mass
        if damping is not UNSET:
            field_dict["damping"] = damping
        if stiffness is not UNSET:
            field_dict["stiffness"] = stiffness

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        axis = AirBearingAxisAxis(d.pop("axis"))

        channel = d.pop("channel")

        slider_mass = d.pop("slider_mass")

        def _parse_source_mass(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        source_mass = _parse_source_mass(d.pop("source_mass", UNSET))

        damping = d.pop("damping", UNSET)

        stiffness = d.pop("stiffness", UNSET)

        air_bearing_axis = cls(
            axis=axis,
            channel=channel,
            slider_mass=slider_mass,
            source_mass=source_mass,
            damping=damping,
            stiffness=stiffness,
        )

        return air_bearing_axis
