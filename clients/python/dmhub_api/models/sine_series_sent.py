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

from ..types import UNSET, Unset

T = TypeVar("T", bound="SineSeriesSent")


@_attrs_define
class SineSeriesSent:
    """``sine_series``: Series sum f(t) = Σ A_i sin(ω_i t + φ_i) (eq. 6.3.2-1): A_i [unit, 0-p], ω_i [rad/s], φ_i [rad].

    Attributes:
        kind (Literal['sine_series']): the representation kind (the discriminator)
        axis (str): component
        unit (str): unit
        omega_rad_s (list[float]): list: ω_i [rad/s], increasing
        amplitude (list[float]): list: A_i [unit, 0-p]
        version (int | Unset): layout of the object Default: 1.
        phase_rad (list[float] | None | Unset): list or null: φ_i [rad] of A_i sin(ω_i t + φ_i)
    """

    kind: Literal["sine_series"]
    axis: str
    unit: str
    omega_rad_s: list[float]
    amplitude: list[float]
    version: int | Unset = 1
    phase_rad: list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        omega_rad_s = self.omega_rad_s

        amplitude = self.amplitude

        version = self.version

        phase_rad: list[float] | None | Unset
        if isinstance(self.phase_rad, Unset):
            phase_rad = UNSET
        elif isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "omega_rad_s": omega_rad_s,
                "amplitude": amplitude,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if phase_rad is not UNSET:
            field_dict["phase_rad"] = phase_rad

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["sine_series"], d.pop("kind"))
        if kind != "sine_series":
            raise ValueError(f"kind must match const 'sine_series', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        omega_rad_s = cast(list[float], d.pop("omega_rad_s"))

        amplitude = cast(list[float], d.pop("amplitude"))

        version = d.pop("version", UNSET)

        def _parse_phase_rad(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad", UNSET))

        sine_series_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            omega_rad_s=omega_rad_s,
            amplitude=amplitude,
            version=version,
            phase_rad=phase_rad,
        )

        return sine_series_sent
