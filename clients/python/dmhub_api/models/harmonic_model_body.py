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

from ..models.harmonic_model_body_speed_unit import HarmonicModelBodySpeedUnit

T = TypeVar("T", bound="HarmonicModelBody")


@_attrs_define
class HarmonicModelBody:
    """``harmonic_model``: Speed-dependent wheel model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (Masterson; App. V, §10.1).

    Attributes:
        kind (Literal['harmonic_model']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component
        unit (str): unit of the disturbance
        h (list[float]): list: harmonic numbers h_i (> 0)
        coefficient (list[float]): list: C_i in coefficient_unit, lines of 0-p amplitude C_i Ω² at h_i Ω/2π
        speed_unit (HarmonicModelBodySpeedUnit): 'rad/s' or 'Hz': the Ω of C_i Ω² Default:
            HarmonicModelBodySpeedUnit.RADS.
        phase_rad (list[float] | None): list or null: φ_i [rad]
        labels (list[str]): list of strings
        speed_min_rad_s (float | None): lowest speed it may be evaluated at [rad/s] or null
        speed_max_rad_s (float | None): highest speed [rad/s] or null
        coefficient_unit (str): derived from unit and speed_unit (kg m, kg m², N/Hz² …)
    """

    kind: Literal["harmonic_model"]
    axis: str
    unit: str
    h: list[float]
    coefficient: list[float]
    phase_rad: list[float] | None
    labels: list[str]
    speed_min_rad_s: float | None
    speed_max_rad_s: float | None
    coefficient_unit: str
    version: int = 1
    speed_unit: HarmonicModelBodySpeedUnit = HarmonicModelBodySpeedUnit.RADS

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        h = self.h

        coefficient = self.coefficient

        speed_unit = self.speed_unit.value

        phase_rad: list[float] | None
        if isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels = self.labels

        speed_min_rad_s: float | None
        speed_min_rad_s = self.speed_min_rad_s

        speed_max_rad_s: float | None
        speed_max_rad_s = self.speed_max_rad_s

        coefficient_unit = self.coefficient_unit

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "h": h,
                "coefficient": coefficient,
                "speed_unit": speed_unit,
                "phase_rad": phase_rad,
                "labels": labels,
                "speed_min_rad_s": speed_min_rad_s,
                "speed_max_rad_s": speed_max_rad_s,
                "coefficient_unit": coefficient_unit,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["harmonic_model"], d.pop("kind"))
        if kind != "harmonic_model":
            raise ValueError(f"kind must match const 'harmonic_model', got '{kind}'")

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        h = cast(list[float], d.pop("h"))

        coefficient = cast(list[float], d.pop("coefficient"))

        speed_unit = HarmonicModelBodySpeedUnit(d.pop("speed_unit"))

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

        labels = cast(list[str], d.pop("labels"))

        def _parse_speed_min_rad_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_min_rad_s = _parse_speed_min_rad_s(d.pop("speed_min_rad_s"))

        def _parse_speed_max_rad_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        speed_max_rad_s = _parse_speed_max_rad_s(d.pop("speed_max_rad_s"))

        coefficient_unit = d.pop("coefficient_unit")

        harmonic_model_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            h=h,
            coefficient=coefficient,
            speed_unit=speed_unit,
            phase_rad=phase_rad,
            labels=labels,
            speed_min_rad_s=speed_min_rad_s,
            speed_max_rad_s=speed_max_rad_s,
            coefficient_unit=coefficient_unit,
        )

        return harmonic_model_body
