"""Dynamics models of rotors as representations (§6.3.3): :class:`WheelAnalyticalModel`, the App. V wheel — an
applied harmonic table (h_i, C_i) through the rotor's radial (M, k, c; eq. V-1) and rocking (I_rr, I_zz,
k_θ, c_θ; eq. V-5) support, evaluated by :func:`dmhub.science.dynamics.wheel.transmitted_lines` — and
:class:`IsolatedGyroLines`, each gyro's imbalance line through the IRU's shock isolator (§10.2.2.2,
§10.2.3, eq. 10.2.2.2-5).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar, Final, Literal

import numpy as np

from dmhub.science.dynamics.isolator import isolated_line, isolator_parameters, transmissibility_peak_ratio
from dmhub.science.dynamics.wheel import (
    ExcitationSense,
    HarmonicTable,
    SpeedUnit,
    Transmitted,
    WheelStructure,
    transmitted_lines,
)
from dmhub.science.representations._dynamics import (
    _floats,
    _labels,
    _nonzero,
    _optional_floats,
    _random_phases,
    _speed_range,
)
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedTimeSeries,
    convert_lines,
)
from dmhub.science.representations.harmonic import HarmonicModel
from dmhub.science.representations.line_based import (
    LineBased,
    _check_below_nyquist,
    _n_samples,
    _sum_sinusoids,
)
from dmhub.science.representations.quantities import (
    FloatArray,
    LineQuantityKind,
    SpectralQuantity,
)
from dmhub.science.representations.schema import (
    SCHEMA_VERSION,
    JsonFields,
    _list_or_none,
    speed_in_range,
)
from dmhub.science.validate import check_choice, check_name, check_non_negative, check_positive

#: The App. V modes behind each axis of the wheel model: (mode, member of the (x, y) pair, unit).
WHEEL_AXES: Final[dict[str, tuple[Literal["radial", "rocking"], Literal["x", "y"], str]]] = {
    "Fx": ("radial", "x", "N"),
    "Fy": ("radial", "y", "N"),
    "Mx": ("rocking", "x", "N m"),
    "My": ("rocking", "y", "N m"),
}
EXCITATION_SENSES: Final[tuple[str, ...]] = ("forward", "backward", "planar")
TRANSMITTED_FORMS: Final[tuple[str, ...]] = ("spring_and_damper", "spring_only")


@dataclass(frozen=True)
class WheelAnalyticalModel(LineBased, JsonFields):
    """The analytical wheel model of App. V: an applied harmonic table through the rotor's support.

    Radial translation M ẍ + c ẋ + k x = F(t) (eq. V-1) and rocking with gyroscopic coupling
    I_rr θ̈ + c_θ θ̇ ± Ω I_zz φ̇ + k_θ θ = T(t) (eq. V-5); the base receives k x + c ẋ (k_θ θ + c_θ θ̇),
    or only the spring term with ``transmitted="spring_only"`` (eqs. V-17, V-26). The applied lines are
    the harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) of the *x member* of the radial pair (Fx for a
    force, Mx for a torque), as if the rotor were rigidly held; the y member lags (``sense="forward"``,
    rotating with the spin, like the imbalance) or leads (``"backward"``) by π/2, or is zero
    (``"planar"``, the gyroscopic coupling then puts part of an Mx excitation on My). ``axis`` selects
    the transmitted component: Fx, Fy (radial mode) or Mx, My (rocking mode). Every line h_i is
    amplified by :func:`~dmhub.science.dynamics.wheel.harmonic_amplification` at h_i·Ω; crossings of
    the whirl branches are where the Campbell diagram shows them.

    Attributes
    ----------
    axis, unit : component and its unit ("N" for Fx/Fy, "N m" for Mx/My).
    rotor_mass_kg, radial_stiffness_n_m, radial_damping_n_s_m : M_t, k, c of eq. V-1.
    i_rr_kg_m2, i_zz_kg_m2 : transverse and polar rotor inertia.
    rocking_stiffness_n_m_rad, rocking_damping_n_m_s_rad : k_θ, c_θ (eq. V-11).
    h, coefficient : harmonic numbers and C_i for Ω in ``speed_unit`` (rad/s: kg m / kg m²; Hz:
        N/Hz² / N m/Hz²).
    phase_rad : optional sine phases of the applied lines.
    sense, transmitted : see above.
    speed_min_rad_s, speed_max_rad_s : conditions of use.
    """

    kind: ClassVar[str] = "wheel_analytical_model"

    axis: str
    unit: str
    rotor_mass_kg: float
    radial_stiffness_n_m: float
    radial_damping_n_s_m: float
    i_rr_kg_m2: float
    i_zz_kg_m2: float
    rocking_stiffness_n_m_rad: float
    rocking_damping_n_m_s_rad: float
    h: tuple[float, ...]
    coefficient: tuple[float, ...]
    speed_unit: SpeedUnit = "rad/s"
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()
    sense: ExcitationSense = "forward"
    transmitted: Transmitted = "spring_and_damper"
    speed_min_rad_s: float | None = None
    speed_max_rad_s: float | None = None

    def __post_init__(self) -> None:
        check_choice("axis", self.axis, tuple(WHEEL_AXES))
        expected_unit = WHEEL_AXES[self.axis][2]
        if self.unit != expected_unit:
            raise ValueError(f"unit={self.unit!r} must be {expected_unit!r} for axis {self.axis}")
        for name in (
            "rotor_mass_kg",
            "radial_stiffness_n_m",
            "i_rr_kg_m2",
            "i_zz_kg_m2",
            "rocking_stiffness_n_m_rad",
        ):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        for name in ("radial_damping_n_s_m", "rocking_damping_n_m_s_rad"):
            object.__setattr__(self, name, check_non_negative(name, getattr(self, name)))
        h = _floats("h", self.h, positive=True)
        c = _floats("coefficient", self.coefficient, non_negative=True)
        if len(c) != len(h):
            raise ValueError(f"coefficient has {len(c)} values but h has {len(h)}")
        object.__setattr__(self, "h", h)
        object.__setattr__(self, "coefficient", c)
        check_choice("speed_unit", self.speed_unit, ("rad/s", "Hz"))
        object.__setattr__(self, "phase_rad", _optional_floats("phase_rad", self.phase_rad, len(h), "h"))
        object.__setattr__(self, "labels", _labels(self.labels, len(h), "h"))
        check_choice("sense", self.sense, EXCITATION_SENSES)
        check_choice("transmitted", self.transmitted, TRANSMITTED_FORMS)
        lo, hi = _speed_range(self.speed_min_rad_s, self.speed_max_rad_s)
        object.__setattr__(self, "speed_min_rad_s", lo)
        object.__setattr__(self, "speed_max_rad_s", hi)

    @property
    def mode(self) -> Literal["radial", "rocking"]:
        return WHEEL_AXES[self.axis][0]

    def structure(self) -> WheelStructure:
        return WheelStructure(
            rotor_mass_kg=self.rotor_mass_kg,
            radial_stiffness_n_m=self.radial_stiffness_n_m,
            radial_damping_n_s_m=self.radial_damping_n_s_m,
            i_rr_kg_m2=self.i_rr_kg_m2,
            i_zz_kg_m2=self.i_zz_kg_m2,
            rocking_stiffness_n_m_rad=self.rocking_stiffness_n_m_rad,
            rocking_damping_n_m_s_rad=self.rocking_damping_n_m_s_rad,
        )

    def applied_model(self) -> HarmonicModel:
        """The applied (rigid-mount) lines of the x member as a :class:`HarmonicModel`."""
        x_axis = "Fx" if self.mode == "radial" else "Mx"
        return HarmonicModel(
            axis=x_axis,
            unit=self.unit,
            h=self.h,
            coefficient=self.coefficient,
            speed_unit=self.speed_unit,
            phase_rad=self.phase_rad,
            labels=self.labels,
            speed_min_rad_s=self.speed_min_rad_s,
            speed_max_rad_s=self.speed_max_rad_s,
        )

    def _speed(self, speed_rad_s: float | None) -> float:
        return speed_in_range(speed_rad_s, self.speed_min_rad_s, self.speed_max_rad_s, model="a wheel model")

    def _transmitted(
        self, speed: float, phase: FloatArray | None
    ) -> tuple[FloatArray, FloatArray, FloatArray, tuple[str, ...]]:
        """(freq, amplitude, sine phase, labels) of the transmitted component, zero lines removed."""
        table = HarmonicTable(
            component="Fx" if self.mode == "radial" else "Mx",
            unit=self.unit,
            h=np.array(self.h, dtype=np.float64),
            coefficient=np.array(self.coefficient, dtype=np.float64),
            speed_unit=self.speed_unit,
            # without phases the amplitudes do not depend on them: any phase gives the same |line|
            phase_rad=np.zeros(len(self.h)) if phase is None else phase,
            labels=self.labels,
        )
        out = transmitted_lines(
            self.structure(), table, speed, mode=self.mode, sense=self.sense, transmitted=self.transmitted
        )
        member = WHEEL_AXES[self.axis][1]
        amplitude = np.asarray(out.x_amplitude if member == "x" else out.y_amplitude, dtype=np.float64)
        line_phase = np.asarray(out.x_phase_rad if member == "x" else out.y_phase_rad, dtype=np.float64)
        keep = _nonzero(amplitude) & (out.freq_hz > 0.0)
        labels = tuple(label for label, k in zip(self.labels, keep, strict=True) if k) if self.labels else ()
        return out.freq_hz[keep], amplitude[keep], line_phase[keep], labels

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Transmitted lines at h_i·Ω/(2π) (``f_max_hz`` is not needed: the table is finite)."""
        speed = self._speed(speed_rad_s)
        given = None if self.phase_rad is None else np.array(self.phase_rad, dtype=np.float64)
        freq, amplitude, phase, labels = self._transmitted(speed, given)
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=freq,
            amplitude=amplitude,
            phase_rad=None if given is None else phase,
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
        """Σ of the transmitted lines; the applied phases are the table's, or uniform from ``phase_seed``."""
        speed = self._speed(speed_rad_s)
        fs, n = _n_samples(fs_hz, duration_s)
        drawn = _random_phases(len(self.h), phase_seed)
        if drawn is None and self.phase_rad is None:
            raise ValueError(
                "this model has no phases: give phase_seed to draw random phases (it is recorded)"
            )
        applied = drawn if drawn is not None else np.array(self.phase_rad, dtype=np.float64)
        freq, amplitude, phase, _ = self._transmitted(speed, applied)
        _check_below_nyquist(freq, fs)
        t = np.arange(n, dtype=np.float64) / fs
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=_sum_sinusoids(freq, amplitude, phase, t),
            phase_source="random" if drawn is not None else "given",
            phase_seed=None if drawn is None else int(phase_seed),  # type: ignore[arg-type]
            phase_rad=applied,
            speed_rad_s=speed,
            source_kind=self.kind,
            note="phase_rad are the applied phases; the transmitted ones add arg of the structure's gain",
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "rotor_mass_kg": self.rotor_mass_kg,
            "radial_stiffness_n_m": self.radial_stiffness_n_m,
            "radial_damping_n_s_m": self.radial_damping_n_s_m,
            "i_rr_kg_m2": self.i_rr_kg_m2,
            "i_zz_kg_m2": self.i_zz_kg_m2,
            "rocking_stiffness_n_m_rad": self.rocking_stiffness_n_m_rad,
            "rocking_damping_n_m_s_rad": self.rocking_damping_n_m_s_rad,
            "h": list(self.h),
            "coefficient": list(self.coefficient),
            "coefficient_unit": self.applied_model().coefficient_unit,
            "speed_unit": self.speed_unit,
            "phase_rad": _list_or_none(self.phase_rad),
            "labels": list(self.labels),
            "sense": self.sense,
            "transmitted": self.transmitted,
            "speed_min_rad_s": self.speed_min_rad_s,
            "speed_max_rad_s": self.speed_max_rad_s,
        }


@dataclass(frozen=True)
class IsolatedGyroLines(LineBased, JsonFields):
    """Gyro-speed lines of one axis carried through the IRU's shock isolator (§10.2.2.2, §10.2.3).

    Gyro k spins at ``spin_rate_hz[k]`` and its rotor imbalance puts a line of 0-p amplitude
    ``imbalance_force_n[k]`` (the component along this axis, before the isolator) on the isolated
    mass; the housing receives |T(f_k)|·A_k with the phase shifted by arg T(f_k),
    T = (1 + 2jζr)/(1 − r² + 2jζr), r = f/f_n (eq. 10.2.2.2-5 with the numerator's 2ζ). Gyros at slightly
    different speeds beat: the time series shows the envelope, whose largest value along the axis is
    :attr:`peak_sum_n` = Σ |T(f_k)|·A_k (all in phase).
    """

    kind: ClassVar[str] = "isolated_gyro_lines"

    axis: str
    unit: str
    spin_rate_hz: tuple[float, ...]
    imbalance_force_n: tuple[float, ...]
    natural_freq_hz: float
    damping_ratio: float
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        if self.unit != "N":
            raise ValueError(f"unit={self.unit!r} must be 'N' (an imbalance force)")
        rates = _floats("spin_rate_hz", self.spin_rate_hz, positive=True, increasing=True, min_size=1)
        force = _floats("imbalance_force_n", self.imbalance_force_n, non_negative=True)
        if len(force) != len(rates):
            raise ValueError(f"imbalance_force_n has {len(force)} values but spin_rate_hz has {len(rates)}")
        object.__setattr__(self, "spin_rate_hz", rates)
        object.__setattr__(self, "imbalance_force_n", force)
        object.__setattr__(self, "natural_freq_hz", check_positive("natural_freq_hz", self.natural_freq_hz))
        zeta = check_non_negative("damping_ratio", self.damping_ratio)
        if zeta >= 1.0:
            raise ValueError(f"damping_ratio={zeta!r} must be below 1 (an under-damped isolator)")
        object.__setattr__(self, "damping_ratio", zeta)
        if zeta == 0.0 and any(abs(r - self.natural_freq_hz) <= 1e-12 * r for r in rates):
            raise ValueError(
                "an undamped isolator (damping_ratio=0) has infinite gain at spin_rate_hz = natural_freq_hz"
            )
        object.__setattr__(
            self, "phase_rad", _optional_floats("phase_rad", self.phase_rad, len(rates), "spin_rate_hz")
        )
        object.__setattr__(self, "labels", _labels(self.labels, len(rates), "spin_rate_hz"))

    def _isolated(self) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(freq, output amplitude, phase shift arg T) per gyro."""
        out = [
            isolated_line(f, a, natural_freq_hz=self.natural_freq_hz, damping_ratio=self.damping_ratio)
            for f, a in zip(self.spin_rate_hz, self.imbalance_force_n, strict=True)
        ]
        return (
            np.array([o.freq_hz for o in out], dtype=np.float64),
            np.array([o.output_amplitude for o in out], dtype=np.float64),
            np.array([o.phase_shift_rad for o in out], dtype=np.float64),
        )

    @property
    def gain(self) -> tuple[float, ...]:
        """|T(f_k)| of each gyro."""
        _, amplitude, _ = self._isolated()
        return tuple(
            float(o / a) if a > 0.0 else float("nan")
            for o, a in zip(amplitude, self.imbalance_force_n, strict=True)
        )

    @property
    def peak_sum_n(self) -> float:
        """Largest envelope of the sum along the axis, Σ |T(f_k)|·A_k [N 0-p]."""
        return float(np.sum(self._isolated()[1]))

    @property
    def resonance_freq_hz(self) -> float:
        """Frequency of the maximum of |T| (below f_n, see :mod:`~dmhub.science.dynamics.isolator`)."""
        return self.natural_freq_hz * transmissibility_peak_ratio(self.damping_ratio)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """One line per gyro at its spin rate, |T|·A, phase φ + arg T (``speed_rad_s`` is ignored)."""
        freq, amplitude, shift = self._isolated()
        phase = None if self.phase_rad is None else np.array(self.phase_rad) + shift
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=freq,
            amplitude=amplitude,
            phase_rad=phase,
            amplitude_meaning="0-p",
            labels=self.labels,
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
        """The beating sum Σ |T|·A_k sin(2π f_k t + φ_k + arg T); phases given or uniform from the seed."""
        fs, n = _n_samples(fs_hz, duration_s)
        freq, amplitude, shift = self._isolated()
        _check_below_nyquist(freq, fs)
        drawn = _random_phases(freq.size, phase_seed)
        if drawn is None and self.phase_rad is None:
            raise ValueError(
                "this model has no phases: give phase_seed to draw random phases (it is recorded)"
            )
        applied = drawn if drawn is not None else np.array(self.phase_rad, dtype=np.float64)
        t = np.arange(n, dtype=np.float64) / fs
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=_sum_sinusoids(freq, amplitude, applied + shift, t),
            phase_source="random" if drawn is not None else "given",
            phase_seed=None if drawn is None else int(phase_seed),  # type: ignore[arg-type]
            phase_rad=applied,
            source_kind=self.kind,
            note="phase_rad are the phases before the isolator",
        )

    @classmethod
    def from_isolator(
        cls,
        *,
        axis: str,
        spin_rate_hz: Sequence[float],
        imbalance_force_n: Sequence[float],
        mass_kg: float,
        stiffness_n_m: float,
        damping_n_s_m: float,
        phase_rad: Sequence[float] | None = None,
    ) -> IsolatedGyroLines:
        """The same from the isolator's m, k, c (ω_n = sqrt(k/m), ζ = c/(2 sqrt(km)), eqs. 10.2.2.2-6/-8)."""
        params = isolator_parameters(
            mass_kg=mass_kg, stiffness_n_m=stiffness_n_m, damping_n_s_m=damping_n_s_m
        )
        return cls(
            axis=axis,
            unit="N",
            spin_rate_hz=tuple(spin_rate_hz),
            imbalance_force_n=tuple(imbalance_force_n),
            natural_freq_hz=params.natural_freq_hz,
            damping_ratio=params.damping_ratio,
            phase_rad=None if phase_rad is None else tuple(phase_rad),
        )
