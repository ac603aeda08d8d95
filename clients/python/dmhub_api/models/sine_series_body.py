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

T = TypeVar("T", bound="SineSeriesBody")


@_attrs_define
class SineSeriesBody:
    """``sine_series``: Series sum f(t) = Σ A_i sin(ω_i t + φ_i) (eq. 6.3.2-1): A_i [unit, 0-p], ω_i [rad/s], φ_i [rad].

    Attributes:
        kind (Literal['sine_series']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component
        unit (str): unit
        omega_rad_s (list[float]): list: ω_i [rad/s], increasing
        amplitude (list[float]): list: A_i [unit, 0-p]
        phase_rad (list[float] | None): list or null: φ_i [rad] of A_i sin(ω_i t + φ_i)
    """

    kind: Literal["sine_series"]
    axis: str
    unit: str
    omega_rad_s: list[float]
    amplitude: list[float]
    phase_rad: list[float] | None
    version: int = 1

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        omega_rad_s = self.omega_rad_s

        amplitude = self.amplitude

        phase_rad: list[float] | None
        if isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "omega_rad_s": omega_rad_s,
                "amplitude": amplitude,
                "phase_rad": phase_rad,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["sine_series"], d.pop("kind"))
        if kind != "sine_series":
            raise ValueError(f"kind must match const 'sine_series', got '{kind}'")

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        omega_rad_s = cast(list[float], d.pop("omega_rad_s"))

        amplitude = cast(list[float], d.pop("amplitude"))

        def _parse_phase_rad(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad"))

        sine_series_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            omega_rad_s=omega_rad_s,
            amplitude=amplitude,
            phase_rad=phase_rad,
        )

        return sine_series_body
