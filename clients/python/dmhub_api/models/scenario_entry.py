from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ScenarioEntry")


@_attrs_define
class ScenarioEntry:
    """
    Attributes:
        installation_id (UUID):
        on (bool | Unset):  Default: True.
        speed_rpm (float | None | Unset): a constant speed
        speed_range_rpm (list[float] | None | Unset): a speed range swept from the first to the second speed
        speed_step_rpm (float | None | Unset): the step of the range's grid
        duty (float | Unset): fraction of the time the source runs (reported; a source that is on counts in full, the
            worst case over a window) Default: 1.0.
    """

    installation_id: UUID
    on: bool | Unset = True
    speed_rpm: float | None | Unset = UNSET
    speed_range_rpm: list[float] | None | Unset = UNSET
    speed_step_rpm: float | None | Unset = UNSET
    duty: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        installation_id = str(self.installation_id)

        on = self.on

        speed_rpm: float | None | Unset
        if isinstance(self.speed_rpm, Unset):
            speed_rpm = UNSET
        else:
            speed_rpm = self.speed_rpm

        speed_range_rpm: list[float] | None | Unset
        if isinstance(self.speed_range_rpm, Unset):
            speed_range_rpm = UNSET
        elif isinstance(self.speed_range_rpm, list):
            speed_range_rpm = []
            for speed_range_rpm_type_0_item_data in self.speed_range_rpm:
                speed_range_rpm_type_0_item: float
                speed_range_rpm_type_0_item = speed_range_rpm_type_0_item_data
                speed_range_rpm.append(speed_range_rpm_type_0_item)

        else:
            speed_range_rpm = self.speed_range_rpm

        speed_step_rpm: float | None | Unset
        if isinstance(self.speed_step_rpm, Unset):
            speed_step_rpm = UNSET
        else:
            speed_step_rpm = self.speed_step_rpm

        duty = self.duty

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "installation_id": installation_id,
            }
        )
        if on is not UNSET:
            field_dict["on"] = on
        if speed_rpm is not UNSET:
            field_dict["speed_rpm"] = speed_rpm
        if speed_range_rpm is not UNSET:
            field_dict["speed_range_rpm"] = speed_range_rpm
        if speed_step_rpm is not UNSET:
            field_dict["speed_step_rpm"] = speed_step_rpm
        if duty is not UNSET:
            field_dict["duty"] = duty

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        installation_id = UUID(d.pop("installation_id"))

        on = d.pop("on", UNSET)

        def _parse_speed_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm", UNSET))

        def _parse_speed_range_rpm(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                speed_range_rpm_type_0 = []
                _speed_range_rpm_type_0 = data
                for speed_range_rpm_type_0_item_data in _speed_range_rpm_type_0:

                    def _parse_speed_range_rpm_type_0_item(data: object) -> float:
                        return cast(float, data)

                    speed_range_rpm_type_0_item = _parse_speed_range_rpm_type_0_item(
                        speed_range_rpm_type_0_item_data
                    )

                    speed_range_rpm_type_0.append(speed_range_rpm_type_0_item)

                return speed_range_rpm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        speed_range_rpm = _parse_speed_range_rpm(d.pop("speed_range_rpm", UNSET))

        def _parse_speed_step_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_step_rpm = _parse_speed_step_rpm(d.pop("speed_step_rpm", UNSET))

        duty = d.pop("duty", UNSET)

        scenario_entry = cls(
            installation_id=installation_id,
            on=on,
            speed_rpm=speed_rpm,
            speed_range_rpm=speed_range_rpm,
            speed_step_rpm=speed_step_rpm,
            duty=duty,
        )

        return scenario_entry
