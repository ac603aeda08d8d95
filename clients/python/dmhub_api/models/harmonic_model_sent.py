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

from ..models.harmonic_model_sent_speed_unit import HarmonicModelSentSpeedUnit
from ..types import UNSET, Unset

T = TypeVar("T", bound="HarmonicModelSent")


@_attrs_define
class HarmonicModelSent:
    """``harmonic_model``: Speed-dependent wheel model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (Masterson; App. V, §10.1).

    Attributes:
        kind (Literal['harmonic_model']): the representation kind (the discriminator)
        axis (str): component
        unit (str): unit of the disturbance
        h (list[float]): list: harmonic numbers h_i (> 0)
        coefficient (list[float]): list: C_i in coefficient_unit, lines of 0-p amplitude C_i Ω² at h_i Ω/2π
        version (int | Unset): layout of the object Default: 1.
        speed_unit (HarmonicModelSentSpeedUnit | Unset): 'rad/s' or 'Hz': the Ω of C_i Ω² Default:
            HarmonicModelSentSpeedUnit.RADS.
        phase_rad (list[float] | None | Unset): list or null: φ_i [rad]
        labels (list[str] | Unset): list of strings
        speed_min_rad_s (float | None | Unset): lowest speed it may be evaluated at [rad/s] or null
        speed_max_rad_s (float | None | Unset): highest speed [rad/s] or null
        coefficient_unit (None | str | Unset): derived from unit and speed_unit (kg m, kg m², N/Hz² …) (ignored when
            sent)
    """

    kind: Literal["harmonic_model"]
    axis: str
    unit: str
    h: list[float]
    coefficient: list[float]
    version: int | Unset = 1
    speed_unit: HarmonicModelSentSpeedUnit | Unset = HarmonicModelSentSpeedUnit.RADS
    phase_rad: list[float] | None | Unset = UNSET
    labels: list[str] | Unset = UNSET
    speed_min_rad_s: float | None | Unset = UNSET
    speed_max_rad_s: float | None | Unset = UNSET
    coefficient_unit: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        h = self.h

        coefficient = self.coefficient

        version = self.version

        speed_unit: str | Unset = UNSET
        if not isinstance(self.speed_unit, Unset):
            speed_unit = self.speed_unit.value

        phase_rad: list[float] | None | Unset
        if isinstance(self.phase_rad, Unset):
            phase_rad = UNSET
        elif isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels

        speed_min_rad_s: float | None | Unset
        if isinstance(self.speed_min_rad_s, Unset):
            speed_min_rad_s = UNSET
        else:
            speed_min_rad_s = self.speed_min_rad_s

        speed_max_rad_s: float | None | Unset
        if isinstance(self.speed_max_rad_s, Unset):
            speed_max_rad_s = UNSET
        else:
            speed_max_rad_s = self.speed_max_rad_s

        coefficient_unit: None | str | Unset
        if isinstance(self.coefficient_unit, Unset):
            coefficient_unit = UNSET
        else:
            coefficient_unit = self.coefficient_unit

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "h": h,
                "coefficient": coefficient,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if speed_unit is not UNSET:
            field_dict["speed_unit"] = speed_unit
        if phase_rad is not UNSET:
            field_dict["phase_rad"] = phase_rad
        if labels is not UNSET:
            field_dict["labels"] = labels
        if speed_min_rad_s is not UNSET:
            field_dict["speed_min_rad_s"] = speed_min_rad_s
        if speed_max_rad_s is not UNSET:
            field_dict["speed_max_rad_s"] = speed_max_rad_s
        if coefficient_unit is not UNSET:
            field_dict["coefficient_unit"] = coefficient_unit

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["harmonic_model"], d.pop("kind"))
        if kind != "harmonic_model":
            raise ValueError(f"kind must match const 'harmonic_model', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        h = cast(list[float], d.pop("h"))

        coefficient = cast(list[float], d.pop("coefficient"))

        version = d.pop("version", UNSET)

        _speed_unit = d.pop("speed_unit", UNSET)
        speed_unit: HarmonicModelSentSpeedUnit | Unset
        if isinstance(_speed_unit, Unset):
            speed_unit = UNSET
        else:
            speed_unit = HarmonicModelSentSpeedUnit(_speed_unit)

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

        labels = cast(list[str], d.pop("labels", UNSET))

        def _parse_speed_min_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_min_rad_s = _parse_speed_min_rad_s(d.pop("speed_min_rad_s", UNSET))

        def _parse_speed_max_rad_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_max_rad_s = _parse_speed_max_rad_s(d.pop("speed_max_rad_s", UNSET))

        def _parse_coefficient_unit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        coefficient_unit = _parse_coefficient_unit(d.pop("coefficient_unit", UNSET))

        harmonic_model_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            h=h,
            coefficient=coefficient,
            version=version,
            speed_unit=speed_unit,
            phase_rad=phase_rad,
            labels=labels,
            speed_min_rad_s=speed_min_rad_s,
            speed_max_rad_s=speed_max_rad_s,
            coefficient_unit=coefficient_unit,
        )

        return harmonic_model_sent
