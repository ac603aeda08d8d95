"""An opposed pair of cryocooler drive mechanisms as a representation (§10.3): the residual force of two
nearly-equal opposed mechanisms (nominal m_e, c_e, k_e, F and the asymmetries Δm, Δc, Δk, ΔF, Δφ).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Final, Literal

import numpy as np

from dmhub.science.dynamics.cryocooler import (
    DriveMechanism,
    ResidualForce,
    opposed_pair,
    residual_force,
    residual_force_harmonics,
)
from dmhub.science.representations._dynamics import _nonzero
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedTimeSeries,
    convert_lines,
)
from dmhub.science.representations.line_based import LineBased
from dmhub.science.representations.quantities import (
    FloatArray,
    LineQuantityKind,
    SpectralQuantity,
)
from dmhub.science.representations.schema import JsonFields
from dmhub.science.representations.synthesis import _check_below_nyquist, _n_samples, _sum_sinusoids
from dmhub.science.validate import (
    check_choice,
    check_finite,
    check_integer,
    check_name,
    check_non_negative,
    check_positive,
)

CRYO_METHODS: Final[tuple[str, ...]] = ("harmonic_balance", "time_integration")


@dataclass(frozen=True)
class CryocoolerPairModel(LineBased, JsonFields):
    """Residual axial force of two opposed drive mechanisms (§10.3.1.2, fig. 10.3.1.2-2).

    Each mechanism is m_e ẍ + c_e ẋ + k_e x (+ k₂x² + k₃x³) = F sin(ωt + φ); the two are split
    symmetrically about the nominal one by the asymmetries: a = nominal + Δ/2, b = nominal − Δ/2
    (:func:`~dmhub.science.dynamics.cryocooler.opposed_pair`). The residual force on the blocked base is
    F_res = −m_a ẍ_a + m_b ẍ_b: for linear mechanisms one line at the drive frequency (closed form
    F̂ = ω²(m_a X_a − m_b X_b), X = F̂/(k − mω² + jωc)); with a quadratic or cubic spring lines at
    n·f_drive up to ``n_harmonics`` by harmonic balance or time integration.
    """

    kind: ClassVar[str] = "cryocooler_opposed_pair"

    axis: str
    unit: str
    drive_freq_hz: float
    mass_kg: float
    damping_n_s_m: float
    stiffness_n_m: float
    force_amplitude_n: float
    delta_mass_kg: float = 0.0
    delta_damping_n_s_m: float = 0.0
    delta_stiffness_n_m: float = 0.0
    delta_force_n: float = 0.0
    delta_phase_rad: float = 0.0
    quadratic_stiffness_n_m2: float = 0.0
    cubic_stiffness_n_m3: float = 0.0
    n_harmonics: int = 1
    method: Literal["harmonic_balance", "time_integration"] = "harmonic_balance"

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        if self.unit != "N":
            raise ValueError(f"unit={self.unit!r} must be 'N' (the residual force)")
        object.__setattr__(self, "drive_freq_hz", check_positive("drive_freq_hz", self.drive_freq_hz))
        for name in ("mass_kg", "stiffness_n_m"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        for name in ("damping_n_s_m", "force_amplitude_n"):
            object.__setattr__(self, name, check_non_negative(name, getattr(self, name)))
        for name in (
            "delta_mass_kg",
            "delta_damping_n_s_m",
            "delta_stiffness_n_m",
            "delta_force_n",
            "delta_phase_rad",
            "quadratic_stiffness_n_m2",
            "cubic_stiffness_n_m3",
        ):
            object.__setattr__(self, name, check_finite(name, getattr(self, name)))
        for delta, nominal, strict in (
            ("delta_mass_kg", "mass_kg", True),
            ("delta_stiffness_n_m", "stiffness_n_m", True),
            ("delta_damping_n_s_m", "damping_n_s_m", False),
            ("delta_force_n", "force_amplitude_n", False),
        ):
            d, x = abs(getattr(self, delta)), getattr(self, nominal)
            if (d >= 2.0 * x) if strict else (d > 2.0 * x):
                raise ValueError(
                    f"{delta}={getattr(self, delta)!r} leaves one mechanism with {nominal} <{'=' if strict else ''} 0 "
                    f"(each gets {nominal} ± {delta}/2, {nominal}={x!r})"
                )
        object.__setattr__(self, "n_harmonics", check_integer("n_harmonics", self.n_harmonics, minimum=1))
        if self.n_harmonics > 50:
            raise ValueError(f"n_harmonics={self.n_harmonics} must be at most 50")
        check_choice("method", self.method, CRYO_METHODS)
        if (
            self.method == "time_integration"
            and self.damping_n_s_m - abs(self.delta_damping_n_s_m) / 2 <= 0.0
        ):
            raise ValueError(
                "method='time_integration' needs damping_n_s_m > 0 for both mechanisms (it must settle)"
            )

    @property
    def is_linear(self) -> bool:
        return self.quadratic_stiffness_n_m2 == 0.0 and self.cubic_stiffness_n_m3 == 0.0

    def mechanisms(self) -> tuple[DriveMechanism, DriveMechanism]:
        nominal = DriveMechanism(
            mass_kg=self.mass_kg,
            damping_n_s_m=self.damping_n_s_m,
            stiffness_n_m=self.stiffness_n_m,
            force_amplitude_n=self.force_amplitude_n,
            quadratic_stiffness_n_m2=self.quadratic_stiffness_n_m2,
            cubic_stiffness_n_m3=self.cubic_stiffness_n_m3,
        )
        return opposed_pair(
            nominal,
            delta_mass_kg=self.delta_mass_kg,
            delta_damping_n_s_m=self.delta_damping_n_s_m,
            delta_stiffness_n_m=self.delta_stiffness_n_m,
            delta_force_n=self.delta_force_n,
            delta_phase_rad=self.delta_phase_rad,
        )

    def closed_form(self) -> ResidualForce:
        """The linear residual at the drive frequency (nonlinear springs ignored), with strokes and forces."""
        a, b = self.mechanisms()
        return residual_force(a, b, self.drive_freq_hz)

    def _lines(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        if self.is_linear:
            res = self.closed_form()
            freq = np.array([self.drive_freq_hz])
            amplitude = np.array([res.residual_amplitude_n])
            phase = np.array([res.residual_phase_rad])
        else:
            a, b = self.mechanisms()
            harmonics = residual_force_harmonics(
                a, b, self.drive_freq_hz, n_harmonics=self.n_harmonics, method=self.method
            )
            freq, amplitude, phase = harmonics.freq_hz, harmonics.amplitude_n, harmonics.phase_rad
        keep = _nonzero(amplitude)
        return freq[keep], amplitude[keep], phase[keep]

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Residual lines at n·f_drive (``speed_rad_s`` ignored); vanishing lines are not listed."""
        freq, amplitude, phase = self._lines()
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=freq,
            amplitude=amplitude,
            phase_rad=phase,
            amplitude_meaning="0-p",
            labels=tuple(f"{round(f / self.drive_freq_hz)}f" for f in freq),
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
        """The periodic residual force (phases fixed by the drive: ``phase_seed`` must be ``None``)."""
        if phase_seed is not None:
            raise ValueError("the residual force's phases follow from the drive: phase_seed does not apply")
        fs, n = _n_samples(fs_hz, duration_s)
        freq, amplitude, phase = self._lines()
        _check_below_nyquist(freq, fs)
        t = np.arange(n, dtype=np.float64) / fs
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=_sum_sinusoids(freq, amplitude, phase, t),
            phase_source="given",
            phase_rad=phase,
            source_kind=self.kind,
            note="phases relative to the drive F·sin(2π f_drive t)",
        )
