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
    from ..models.isolator import Isolator


T = TypeVar("T", bound="GyroProperties")


@_attrs_define
class GyroProperties:
    """
    Attributes:
        gyro_count (int):
        spin_rate_hz (float): rotor spin frequency [Hz] (e.g. ~155 Hz)
        kind (Literal['gyro'] | Unset):  Default: 'gyro'.
        isolator (Isolator | None | Unset):
    """

    gyro_count: int
    spin_rate_hz: float
    kind: Literal["gyro"] | Unset = "gyro"
    isolator: Isolator | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.isolator import Isolator

        gyro_count = self.gyro_count

        spin_rate_hz = self.spin_rate_hz

        kind = self.kind

        isolator: dict[str, Any] | None | Unset
        if isinstance(self.isolator, Unset):
            isolator = UNSET
        elif isinstance(self.isolator, Isolator):
            isolator = self.isolator.to_dict()
        else:
            isolator = self.isolator

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "gyro_count": gyro_count,
                "spin_rate_hz": spin_rate_hz,
            }
        )
        if kind is not UNSET:
            field_dict["kind"] = kind
        if isolator is not UNSET:
            field_dict["isolator"] = isolator

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.isolator import Isolator

        d = dict(src_dict)
        gyro_count = d.pop("gyro_count")

        spin_rate_hz = d.pop("spin_rate_hz")

        kind = cast(Literal["gyro"] | Unset, d.pop("kind", UNSET))
        if kind != "gyro" and not isinstance(kind, Unset):
            raise ValueError(f"kind must match const 'gyro', got '{kind}'")

        def _parse_isolator(data: object) -> Isolator | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                isolator_type_0 = Isolator.from_dict(data)

                return isolator_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Isolator | None | Unset, data)

        isolator = _parse_isolator(d.pop("isolator", UNSET))

        gyro_properties = cls(
            gyro_count=gyro_count,
            spin_rate_hz=spin_rate_hz,
            kind=kind,
            isolator=isolator,
        )

        return gyro_properties
