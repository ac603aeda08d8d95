from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.campbell_request_speed_unit import CampbellRequestSpeedUnit
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.wheel_structure_body import WheelStructureBody


T = TypeVar("T", bound="CampbellRequest")


@_attrs_define
class CampbellRequest:
    """
    Attributes:
        structure (WheelStructureBody): The App. V structure: radial translation (M, k, c) and rocking (I_rr, I_zz, k_θ,
            c_θ).
        speed_max_rpm (float): highest speed [rpm]
        speed_min_rpm (float | Unset): lowest speed [rpm] Default: 0.0.
        n_speeds (int | Unset): speeds on the grid Default: 201.
        harmonics (list[float] | Unset): rays h
        figure (bool | Unset): also return the plotly figure Default: True.
        speed_unit (CampbellRequestSpeedUnit | Unset): speed axis of the figure Default: CampbellRequestSpeedUnit.RPM.
        wheel_fit_id (None | Unset | UUID): a wheel_fit result of this project: draw the structural modes it found
            (dotted red: a fixed f_n, or a whirl branch of eq. V-9) over the diagram
        wheel_fit_component (None | str | Unset): which fitted component's modes (default the first with a fitted mode)
    """

    structure: WheelStructureBody
    speed_max_rpm: float
    speed_min_rpm: float | Unset = 0.0
    n_speeds: int | Unset = 201
    harmonics: list[float] | Unset = UNSET
    figure: bool | Unset = True
    speed_unit: CampbellRequestSpeedUnit | Unset = CampbellRequestSpeedUnit.RPM
    wheel_fit_id: None | Unset | UUID = UNSET
    wheel_fit_component: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        structure = self.structure.to_dict()

        speed_max_rpm = self.speed_max_rpm

        speed_min_rpm = self.speed_min_rpm

        n_speeds = self.n_speeds

        harmonics: list[float] | Unset = UNSET
        if not isinstance(self.harmonics, Unset):
            harmonics = self.harmonics

        figure = self.figure

        speed_unit: str | Unset = UNSET
        if not isinstance(self.speed_unit, Unset):
            speed_unit = self.speed_unit.value

        wheel_fit_id: None | str | Unset
        if isinstance(self.wheel_fit_id, Unset):
            wheel_fit_id = UNSET
        elif isinstance(self.wheel_fit_id, UUID):
            wheel_fit_id = str(self.wheel_fit_id)
        else:
            wheel_fit_id = self.wheel_fit_id

        wheel_fit_component: None | str | Unset
        if isinstance(self.wheel_fit_component, Unset):
            wheel_fit_component = UNSET
        else:
            wheel_fit_component = self.wheel_fit_component

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "structure": structure,
                "speed_max_rpm": speed_max_rpm,
            }
        )
        if speed_min_rpm is not UNSET:
            field_dict["speed_min_rpm"] = speed_min_rpm
        if n_speeds is not UNSET:
            field_dict["n_speeds"] = n_speeds
        if harmonics is not UNSET:
            field_dict["harmonics"] = harmonics
        if figure is not UNSET:
            field_dict["figure"] = figure
        if speed_unit is not UNSET:
            field_dict["speed_unit"] = speed_unit
        if wheel_fit_id is not UNSET:
            field_dict["wheel_fit_id"] = wheel_fit_id
        if wheel_fit_component is not UNSET:
            field_dict["wheel_fit_component"] = wheel_fit_component

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.wheel_structure_body import WheelStructureBody

        d = dict(src_dict)
        structure = WheelStructureBody.from_dict(d.pop("structure"))

        speed_max_rpm = d.pop("speed_max_rpm")

        speed_min_rpm = d.pop("speed_min_rpm", UNSET)

        n_speeds = d.pop("n_speeds", UNSET)

        harmonics = cast(list[float], d.pop("harmonics", UNSET))

        figure = d.pop("figure", UNSET)

        _speed_unit = d.pop("speed_unit", UNSET)
        speed_unit: CampbellRequestSpeedUnit | Unset
        if isinstance(_speed_unit, Unset):
            speed_unit = UNSET
        else:
            speed_unit = CampbellRequestSpeedUnit(_speed_unit)

        def _parse_wheel_fit_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                wheel_fit_id_type_0 = UUID(data)

                return wheel_fit_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        wheel_fit_id = _parse_wheel_fit_id(d.pop("wheel_fit_id", UNSET))

        def _parse_wheel_fit_component(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        wheel_fit_component = _parse_wheel_fit_component(
            d.pop("wheel_fit_component", UNSET)
        )

        campbell_request = cls(
            structure=structure,
            speed_max_rpm=speed_max_rpm,
            speed_min_rpm=speed_min_rpm,
            n_speeds=n_speeds,
            harmonics=harmonics,
            figure=figure,
            speed_unit=speed_unit,
            wheel_fit_id=wheel_fit_id,
            wheel_fit_component=wheel_fit_component,
        )

        return campbell_request
