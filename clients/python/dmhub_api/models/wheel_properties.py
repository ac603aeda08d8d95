from __future__ import annotations

from collections.abc import Mapping
from typing import (
    TYPE_CHECKING,
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.bearing import Bearing


T = TypeVar("T", bound="WheelProperties")


@_attrs_define
class WheelProperties:
    """
    Attributes:
        speed_min_rpm (float): lowest operating speed [rpm] (negative for reverse)
        speed_max_rpm (float): highest operating speed [rpm]
        kind (Literal['wheel'] | Unset):  Default: 'wheel'.
        rotor_izz_kgm2 (float | None | Unset): rotor spin-axis inertia I_zz [kg m²]
        rotor_irr_kgm2 (float | None | Unset): rotor radial inertia I_rr [kg m²]
        angular_momentum_nms (float | None | Unset): nominal angular momentum [N m s]
        bearing (Bearing | None | Unset):
    """

    speed_min_rpm: float
    speed_max_rpm: float
    kind: Literal["wheel"] | Unset = "wheel"
    rotor_izz_kgm2: float | None | Unset = UNSET
    rotor_irr_kgm2: float | None | Unset = UNSET
    angular_momentum_nms: float | None | Unset = UNSET
    bearing: Bearing | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.bearing import Bearing

        speed_min_rpm = self.speed_min_rpm

        speed_max_rpm = self.speed_max_rpm

        kind = self.kind

        rotor_izz_kgm2: float | None | Unset
        if isinstance(self.rotor_izz_kgm2, Unset):
            rotor_izz_kgm2 = UNSET
        else:
            rotor_izz_kgm2 = self.rotor_izz_kgm2

        rotor_irr_kgm2: float | None | Unset
        if isinstance(self.rotor_irr_kgm2, Unset):
            rotor_irr_kgm2 = UNSET
        else:
            rotor_irr_kgm2 = self.rotor_irr_kgm2

        angular_momentum_nms: float | None | Unset
        if isinstance(self.angular_momentum_nms, Unset):
            angular_momentum_nms = UNSET
        else:
            angular_momentum_nms = self.angular_momentum_nms

        bearing: dict[str, Any] | None | Unset
        if isinstance(self.bearing, Unset):
            bearing = UNSET
        elif isinstance(self.bearing, Bearing):
            bearing = self.bearing.to_dict()
        else:
            bearing = self.bearing

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "speed_min_rpm": speed_min_rpm,
                "speed_max_rpm": speed_max_rpm,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if rotor_izz_kgm2 is not UNSET:
            field_dict["rotor_izz_kgm2"] = rotor_izz_kgm2
        if rotor_irr_kgm2 is not UNSET:
            field_dict["rotor_irr_kgm2"] = rotor_irr_kgm2
        if angular_momentum_nms is not UNSET:
            field_dict["angular_momentum_nms"] = angular_momentum_nms
        if bearing is not UNSET:
            field_dict["bearing"] = bearing

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.bearing import Bearing

        d = dict(src_dict)
        speed_min_rpm = d.pop("speed_min_rpm")

        speed_max_rpm = d.pop("speed_max_rpm")

        kind = cast(Literal["wheel"] | Unset, d.pop("kind", UNSET))
        if kind != "wheel" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'wheel', got '{kind}'")

        def _parse_rotor_izz_kgm2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rotor_izz_kgm2 = _parse_rotor_izz_kgm2(d.pop("rotor_izz_kgm2", UNSET))

        def _parse_rotor_irr_kgm2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rotor_irr_kgm2 = _parse_rotor_irr_kgm2(d.pop("rotor_irr_kgm2", UNSET))

        def _parse_angular_momentum_nms(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        angular_momentum_nms = _parse_angular_momentum_nms(
            d.pop("angular_momentum_nms", UNSET)
        )

        def _parse_bearing(data: object) -> Bearing | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                bearing_type_0 = Bearing.from_dict(data)

                return bearing_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Bearing | None | Unset, data)

        bearing = _parse_bearing(d.pop("bearing", UNSET))

        wheel_properties = cls(
            speed_min_rpm=speed_min_rpm,
            speed_max_rpm=speed_max_rpm,
            kind=kind,
            rotor_izz_kgm2=rotor_izz_kgm2,
            rotor_irr_kgm2=rotor_irr_kgm2,
            angular_momentum_nms=angular_momentum_nms,
            bearing=bearing,
        )

        return wheel_properties
