"""The harmonic wheel model (Masterson; App. V, §10.1): lines at h_i·Ω/2π of 0-p amplitude C_i·Ω²."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, ClassVar

import numpy as np

from dmhub.science.dynamics.wheel import HarmonicTable, SpeedUnit
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedTimeSeries,
    convert_lines,
)
from dmhub.science.representations.line_based import (
    LineBased,
    _check_below_nyquist,
    _n_samples,
    _phases,
)
from dmhub.science.representations.quantities import LineQuantityKind, SpectralQuantity
from dmhub.science.representations.schema import (
    SCHEMA_VERSION,
    JsonFields,
    _list_or_none,
    speed_in_range,
)
from dmhub.science.validate import (
    check_name,
    check_non_negative,
    check_optional_positive,
    float_tuple,
    optional_float_tuple,
)


@dataclass(frozen=True)
class HarmonicModel(LineBased, JsonFields):
    """Speed-dependent wheel model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (Masterson; App. V, §10.1).

    Wraps :class:`dmhub.science.dynamics.wheel.HarmonicTable`: ``coefficient`` C_i in
    ``coefficient_unit`` for Ω in ``speed_unit`` (rad/s: kg m / kg m²; Hz: N/Hz² / N m/Hz²), ``h`` the
    harmonic numbers, ``phase_rad`` optional. ``speed_min_rad_s`` / ``speed_max_rad_s`` bound the speeds
    the model may be evaluated at (conditions of use); every evaluation needs ``speed_rad_s``.
    """

    kind: ClassVar[str] = "harmonic_model"

    axis: str
    unit: str
    h: tuple[float, ...]
    coefficient: tuple[float, ...]
    speed_unit: SpeedUnit = "rad/s"
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()
    speed_min_rad_s: float | None = None
    speed_max_rad_s: float | None = None

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        object.__setattr__(self, "h", float_tuple("h", self.h, positive=True))
        object.__setattr__(
            self, "coefficient", float_tuple("coefficient", self.coefficient, non_negative=True)
        )
        object.__setattr__(self, "phase_rad", optional_float_tuple("phase_rad", self.phase_rad, len(self.h)))
        object.__setattr__(self, "labels", tuple(str(s) for s in self.labels))
        lo = (
            None
            if self.speed_min_rad_s is None
            else check_non_negative("speed_min_rad_s", self.speed_min_rad_s)
        )
        hi = check_optional_positive("speed_max_rad_s", self.speed_max_rad_s)
        if lo is not None and hi is not None and lo >= hi:
            raise ValueError(f"speed_min_rad_s={lo!r} must be below speed_max_rad_s={hi!r}")
        object.__setattr__(self, "speed_min_rad_s", lo)
        object.__setattr__(self, "speed_max_rad_s", hi)
        self.table()  # validates shapes and the speed unit

    @classmethod
    def from_table(
        cls,
        table: HarmonicTable,
        *,
        speed_min_rad_s: float | None = None,
        speed_max_rad_s: float | None = None,
    ) -> HarmonicModel:
        return cls(
            axis=table.component,
            unit=table.unit,
            h=tuple(float(v) for v in table.h),
            coefficient=tuple(float(v) for v in table.coefficient),
            speed_unit=table.speed_unit,
            phase_rad=None if table.phase_rad is None else tuple(float(v) for v in table.phase_rad),
            labels=table.labels,
            speed_min_rad_s=speed_min_rad_s,
            speed_max_rad_s=speed_max_rad_s,
        )

    def table(self) -> HarmonicTable:
        return HarmonicTable(
            component=self.axis,
            unit=self.unit,
            h=np.array(self.h, dtype=np.float64),
            coefficient=np.array(self.coefficient, dtype=np.float64),
            speed_unit=self.speed_unit,
            phase_rad=None if self.phase_rad is None else np.array(self.phase_rad, dtype=np.float64),
            labels=self.labels,
        )

    @property
    def coefficient_unit(self) -> str:
        return self.table().coefficient_unit

    def _speed(self, speed_rad_s: float | None) -> float:
        return speed_in_range(
            speed_rad_s, self.speed_min_rad_s, self.speed_max_rad_s, model="a harmonic model"
        )

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Lines at h_i·Ω/(2π) of 0-p amplitude C_i·Ω² (``HarmonicTable.line_spectrum``); zero lines dropped."""
        speed = self._speed(speed_rad_s)
        spec = self.table().line_spectrum(speed)
        keep = (spec.amplitude > 0.0) & (spec.freq_hz > 0.0)
        phase = None if self.phase_rad is None else spec.phase_rad[keep]
        labels = tuple(label for label, k in zip(self.labels, keep, strict=True) if k) if self.labels else ()
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=spec.freq_hz[keep],
            amplitude=spec.amplitude[keep],
            phase_rad=phase,
            amplitude_meaning="0-p",
            labels=labels,
            speed_rad_s=speed,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """``HarmonicTable.time_series`` at the speed (random phases from ``phase_seed`` when the table has
        none, or when a seed is given)."""
        speed = self._speed(speed_rad_s)
        fs, n = _n_samples(fs_hz, duration_s)
        freq = np.asarray(self.h) * speed / (2.0 * math.pi)
        _check_below_nyquist(freq[np.asarray(self.coefficient) > 0.0], fs)
        phase, source, seed = _phases(self.phase_rad, len(self.h), phase_seed)
        table = replace(self.table(), phase_rad=phase)
        series = table.time_series(speed, fs_hz=fs, n_samples=n)
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=series.data,
            phase_source=source,
            phase_seed=seed,
            phase_rad=phase,
            speed_rad_s=speed,
            source_kind=self.kind,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "h": list(self.h),
            "coefficient": list(self.coefficient),
            "coefficient_unit": self.coefficient_unit,
            "speed_unit": self.speed_unit,
            "phase_rad": _list_or_none(self.phase_rad),
            "labels": list(self.labels),
            "speed_min_rad_s": self.speed_min_rad_s,
            "speed_max_rad_s": self.speed_max_rad_s,
        }
