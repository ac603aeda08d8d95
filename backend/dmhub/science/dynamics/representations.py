"""Dynamics models as disturbance-model representations (§6.3.3, App. V, §10.2–§10.4).

A dynamics model stores *physical parameters* and predicts the disturbance at conditions that were never
measured. Each class here is one axis of one requirement item, a frozen dataclass of Python floats, ints,
strings and tuples with a ``kind``, an exact ``to_dict()`` / ``from_dict()`` (JSON types only, units in the
field names) and the evaluation methods of :mod:`dmhub.science.representations` with the same signatures:
``to_lines``, ``to_spectrum`` and ``to_time_series``. They register themselves with
:func:`dmhub.science.representations.register_representation`, so ``representation_from_dict`` rebuilds
them like the kinds of §6.3.

=========================== ================================================= ==========================
kind                        parameters                                        evaluates through
=========================== ================================================= ==========================
``wheel_analytical_model``  radial M, k, c; rocking I_rr, I_zz, k_θ, c_θ;     :func:`~dmhub.science.
                            the applied harmonic table (h_i, C_i); the sense  dynamics.wheel.
                            of the excitation                                 transmitted_lines`
                                                                              (App. V, eq. V-5)
``isolated_gyro_lines``     spin rate and imbalance force of each gyro; the   :func:`~dmhub.science.
                            isolator's ω_n and ζ                              dynamics.isolator.
                                                                              isolated_line`
                                                                              (eq. 10.2.2.2-5)
``cryocooler_opposed_pair`` drive frequency; nominal m_e, c_e, k_e, F and the :func:`~dmhub.science.
                            asymmetries Δm, Δc, Δk, ΔF, Δφ; optional          dynamics.cryocooler.
                            quadratic / cubic spring                          residual_force(_harmonics)`
``stepper_drive``           pulse rate, width, direction; motor torque model; :func:`~dmhub.science.
                            motor inertia, gear (N, k_g, c_g), load inertia   dynamics.stepper.
                                                                              stepper_response`
=========================== ================================================= ==========================

Lines are 0-p sines ``A sin(2πft + φ)`` as in :mod:`dmhub.science.representations`; a narrowband RMS puts
each line's rms in its bin, and a PSD of lines is refused (lines are δ functions).

**Stepper lines.** The steady state of the pulse-driven drive is periodic with the pulse period T (the
momentum h = J_m θ̇_m + J_L θ̇_L may also drift by a constant mean torque). The lines are computed from the
exact samples of the momentum over ``record_periods`` whole periods after ``settle_s``, simulated at
``oversampling`` × the highest requested line (a whole number of samples per period, so that the DFT bins
fall on the harmonics n/T): the mean torque is the drift of h, and the torque line n is ω_n·|2c_n| with the
sine phase arg c_n, where c_n is the DFT coefficient of the drift-free momentum (the interface torque is
−dh/dt, §10.4). The momentum is continuous, so its aliasing error falls as (n/(M − n))² with M samples per
period: about 0.1 % at the top line for the default 32-fold oversampling.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar, Final, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.dynamics.cryocooler import (
    DriveMechanism,
    ResidualForce,
    opposed_pair,
    residual_force,
    residual_force_harmonics,
)
from dmhub.science.dynamics.isolator import isolated_line, isolator_parameters, transmissibility_peak_ratio
from dmhub.science.dynamics.stepper import (
    GearTrain,
    StepperMotor,
    StepperResponse,
    pulse_train,
    stepper_response,
)
from dmhub.science.dynamics.wheel import (
    ExcitationSense,
    HarmonicTable,
    SpeedUnit,
    Transmitted,
    WheelStructure,
    transmitted_lines,
)
from dmhub.science.representations import (
    SCHEMA_VERSION,
    BinQuantityKind,
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    HarmonicModel,
    LineQuantityKind,
    SpectralQuantity,
    convert_lines,
    lines_to_narrowband,
    register_representation,
    speed_in_range,
)
from dmhub.science.representations import _check_name as _core_check_name
from dmhub.science.representations import _finite as _core_finite
from dmhub.science.representations import _non_negative as _core_non_negative
from dmhub.science.representations import _positive as _core_positive

FloatArray = NDArray[np.float64]

#: The App. V modes behind each axis of the wheel model: (mode, member of the (x, y) pair, unit).
WHEEL_AXES: Final[dict[str, tuple[Literal["radial", "rocking"], Literal["x", "y"], str]]] = {
    "Fx": ("radial", "x", "N"),
    "Fy": ("radial", "y", "N"),
    "Mx": ("rocking", "x", "N m"),
    "My": ("rocking", "y", "N m"),
}
EXCITATION_SENSES: Final[tuple[str, ...]] = ("forward", "backward", "planar")
TRANSMITTED_FORMS: Final[tuple[str, ...]] = ("spring_and_damper", "spring_only")
CRYO_METHODS: Final[tuple[str, ...]] = ("harmonic_balance", "time_integration")
MOTOR_MODELS: Final[tuple[str, ...]] = ("magnetic_spring", "torque_pulse", "torque_doublet")
DIRECTIONS: Final[tuple[str, ...]] = ("cw", "ccw")
#: Line amplitudes at or below this fraction of the largest are numerical zeros and are not listed.
_ZERO_LINE: Final[float] = 1e-12
#: Largest stepper simulation (samples) a line evaluation may run.
MAX_STEPPER_SAMPLES: Final[int] = 1_000_000
_BLOCK_ELEMENTS: Final[int] = 2_000_000

#: Most harmonics of the pulse rate a stepper's steady state is resolved into (``steady_lines``).
MAX_STEADY_LINES = 100_000


# ---------------------------------------------------------------------------------------------- validation


# The scalar checks are those of the core representations (one definition for both modules).
_name = _core_check_name
_number = _core_finite
_positive = _core_positive
_non_negative = _core_non_negative


def _integer(name: str, value: object, *, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or int(value) < minimum:
        raise ValueError(f"{name}={value!r} must be an integer >= {minimum}")
    return int(value)


def _choice(name: str, value: object, allowed: Sequence[str]) -> str:
    if value not in allowed:
        raise ValueError(f"{name}={value!r} is not one of {', '.join(map(repr, allowed))}")
    return str(value)


def _floats(
    name: str,
    values: object,
    *,
    positive: bool = False,
    non_negative: bool = False,
    increasing: bool = False,
    min_size: int = 0,
) -> tuple[float, ...]:
    if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
        raise ValueError(f"{name} must be a list of numbers, got {values!r}")
    out = tuple(_number(f"{name}[{i}]", v) for i, v in enumerate(values))
    if len(out) < min_size:
        raise ValueError(f"{name} must hold at least {min_size} value(s), got {len(out)}")
    if positive and any(v <= 0.0 for v in out):
        raise ValueError(f"{name} must be > 0, got min {min(out)!r}")
    if non_negative and any(v < 0.0 for v in out):
        raise ValueError(f"{name} must be >= 0, got min {min(out)!r}")
    if increasing and any(b <= a for a, b in itertools.pairwise(out)):
        raise ValueError(f"{name} must be strictly increasing")
    return out


def _optional_floats(name: str, values: object, size: int, size_of: str) -> tuple[float, ...] | None:
    if values is None:
        return None
    out = _floats(name, values)
    if len(out) != size:
        raise ValueError(f"{name} has {len(out)} values but {size_of} has {size}")
    return out


def _labels(values: object, size: int, size_of: str) -> tuple[str, ...]:
    if isinstance(values, str) or not isinstance(values, Sequence):
        raise ValueError(f"labels must be a list of strings, got {values!r}")
    out = tuple(str(v) for v in values)
    if out and len(out) != size:
        raise ValueError(f"labels has {len(out)} entries but {size_of} has {size}")
    return out


def _speed_range(lo: object, hi: object) -> tuple[float | None, float | None]:
    low = None if lo is None else _non_negative("speed_min_rad_s", lo)
    high = None if hi is None else _positive("speed_max_rad_s", hi)
    if low is not None and high is not None and low >= high:
        raise ValueError(f"speed_min_rad_s={low!r} must be below speed_max_rad_s={high!r}")
    return low, high


def _check_version(kind: str, data: Mapping[str, Any]) -> None:
    if data.get("kind") != kind:
        raise ValueError(f"kind={data.get('kind')!r} in the dict, expected {kind!r}")
    version = data.get("version", SCHEMA_VERSION)
    if not isinstance(version, int) or isinstance(version, bool) or not 1 <= version <= SCHEMA_VERSION:
        raise ValueError(f"version={version!r} is not supported (this software reads 1 … {SCHEMA_VERSION})")


def _tuple_or_none(values: Any) -> tuple[float, ...] | None:
    return None if values is None else tuple(values)


def _list_or_none(values: tuple[float, ...] | None) -> list[float] | None:
    return None if values is None else list(values)


def _samples(fs_hz: float, duration_s: float) -> tuple[float, int]:
    fs = _positive("fs_hz", fs_hz)
    n = round(_positive("duration_s", duration_s) * fs)
    if n < 1:
        raise ValueError(f"duration_s={duration_s!r} is shorter than one sample at fs_hz={fs:g}")
    return fs, int(n)


def _below_nyquist(freq_hz: FloatArray, fs_hz: float) -> None:
    if freq_hz.size and float(np.max(freq_hz)) >= 0.5 * fs_hz:
        raise ValueError(
            f"a line at {float(np.max(freq_hz)):g} Hz is at or above the Nyquist frequency "
            f"{0.5 * fs_hz:g} Hz of fs_hz={fs_hz:g}: it would alias"
        )


def _random_phases(n: int, phase_seed: int | None) -> FloatArray | None:
    if phase_seed is None:
        return None
    if isinstance(phase_seed, bool) or not isinstance(phase_seed, (int, np.integer)):
        raise ValueError(f"phase_seed={phase_seed!r} must be an integer")
    return np.random.default_rng(int(phase_seed)).uniform(0.0, 2.0 * math.pi, size=n)


def _sum_sines(
    freq_hz: FloatArray, amplitude: FloatArray, phase_rad: FloatArray, t: FloatArray
) -> FloatArray:
    """Σ A_k sin(2π f_k t + φ_k) in blocks of bounded memory."""
    out = np.zeros(t.size, dtype=np.float64)
    keep = amplitude != 0.0
    f, a, p = freq_hz[keep], amplitude[keep], phase_rad[keep]
    block = max(1, _BLOCK_ELEMENTS // max(t.size, 1))
    for start in range(0, f.size, block):
        arg = 2.0 * math.pi * f[start : start + block, None] * t[None, :] + p[start : start + block, None]
        out += a[start : start + block] @ np.sin(arg)
    return out


def _narrowband(
    kind: str,
    lines: EvaluatedLines,
    *,
    quantity: str,
    freq_hz: ArrayLike | None,
    delta_f_hz: float | None,
) -> EvaluatedSpectrum:
    _choice("quantity", quantity, ("psd", "narrowband_rms"))
    if quantity == "psd":
        raise ValueError(
            f"a {kind} predicts lines (δ functions in frequency): it has no psd [unit²/Hz]; "
            "evaluate it as narrowband_rms with a Δf or as lines (line_0p / line_rms)"
        )
    if freq_hz is None:
        raise ValueError("freq_hz is required: give the frequency grid [Hz] to evaluate on")
    return lines_to_narrowband(lines, freq_hz=freq_hz, delta_f_hz=delta_f_hz)


def _nonzero(amplitude: FloatArray) -> NDArray[np.bool_]:
    top = float(np.max(amplitude)) if amplitude.size else 0.0
    return (
        np.asarray(amplitude > _ZERO_LINE * top, dtype=np.bool_)
        if top > 0.0
        else np.zeros(amplitude.shape, dtype=np.bool_)
    )


# ------------------------------------------------------------------------------- wheel analytical model


@dataclass(frozen=True)
class WheelAnalyticalModel:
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
        _choice("axis", self.axis, tuple(WHEEL_AXES))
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
            object.__setattr__(self, name, _positive(name, getattr(self, name)))
        for name in ("radial_damping_n_s_m", "rocking_damping_n_m_s_rad"):
            object.__setattr__(self, name, _non_negative(name, getattr(self, name)))
        h = _floats("h", self.h, positive=True)
        c = _floats("coefficient", self.coefficient, non_negative=True)
        if len(c) != len(h):
            raise ValueError(f"coefficient has {len(c)} values but h has {len(h)}")
        object.__setattr__(self, "h", h)
        object.__setattr__(self, "coefficient", c)
        _choice("speed_unit", self.speed_unit, ("rad/s", "Hz"))
        object.__setattr__(self, "phase_rad", _optional_floats("phase_rad", self.phase_rad, len(h), "h"))
        object.__setattr__(self, "labels", _labels(self.labels, len(h), "h"))
        _choice("sense", self.sense, EXCITATION_SENSES)
        _choice("transmitted", self.transmitted, TRANSMITTED_FORMS)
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

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin (each transmitted line's rms in its cell); ``psd`` is refused."""
        return _narrowband(
            self.kind,
            self.to_lines(quantity="line_rms", speed_rad_s=speed_rad_s),
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
        )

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
        fs, n = _samples(fs_hz, duration_s)
        drawn = _random_phases(len(self.h), phase_seed)
        if drawn is None and self.phase_rad is None:
            raise ValueError(
                "this model has no phases: give phase_seed to draw random phases (it is recorded)"
            )
        applied = drawn if drawn is not None else np.array(self.phase_rad, dtype=np.float64)
        freq, amplitude, phase, _ = self._transmitted(speed, applied)
        _below_nyquist(freq, fs)
        t = np.arange(n, dtype=np.float64) / fs
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=_sum_sines(freq, amplitude, phase, t),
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

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> WheelAnalyticalModel:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            rotor_mass_kg=data["rotor_mass_kg"],
            radial_stiffness_n_m=data["radial_stiffness_n_m"],
            radial_damping_n_s_m=data["radial_damping_n_s_m"],
            i_rr_kg_m2=data["i_rr_kg_m2"],
            i_zz_kg_m2=data["i_zz_kg_m2"],
            rocking_stiffness_n_m_rad=data["rocking_stiffness_n_m_rad"],
            rocking_damping_n_m_s_rad=data["rocking_damping_n_m_s_rad"],
            h=tuple(data["h"]),
            coefficient=tuple(data["coefficient"]),
            speed_unit=data.get("speed_unit", "rad/s"),
            phase_rad=_tuple_or_none(data.get("phase_rad")),
            labels=tuple(data.get("labels", ())),
            sense=data.get("sense", "forward"),
            transmitted=data.get("transmitted", "spring_and_damper"),
            speed_min_rad_s=data.get("speed_min_rad_s"),
            speed_max_rad_s=data.get("speed_max_rad_s"),
        )


# ---------------------------------------------------------------------------------- isolated gyro lines


@dataclass(frozen=True)
class IsolatedGyroLines:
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
        _name("axis", self.axis)
        if self.unit != "N":
            raise ValueError(f"unit={self.unit!r} must be 'N' (an imbalance force)")
        rates = _floats("spin_rate_hz", self.spin_rate_hz, positive=True, increasing=True, min_size=1)
        force = _floats("imbalance_force_n", self.imbalance_force_n, non_negative=True)
        if len(force) != len(rates):
            raise ValueError(f"imbalance_force_n has {len(force)} values but spin_rate_hz has {len(rates)}")
        object.__setattr__(self, "spin_rate_hz", rates)
        object.__setattr__(self, "imbalance_force_n", force)
        object.__setattr__(self, "natural_freq_hz", _positive("natural_freq_hz", self.natural_freq_hz))
        zeta = _non_negative("damping_ratio", self.damping_ratio)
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

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin (each gyro line's rms in its cell); ``psd`` is refused."""
        return _narrowband(
            self.kind,
            self.to_lines(quantity="line_rms"),
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """The beating sum Σ |T|·A_k sin(2π f_k t + φ_k + arg T); phases given or uniform from the seed."""
        fs, n = _samples(fs_hz, duration_s)
        freq, amplitude, shift = self._isolated()
        _below_nyquist(freq, fs)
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
            data=_sum_sines(freq, amplitude, applied + shift, t),
            phase_source="random" if drawn is not None else "given",
            phase_seed=None if drawn is None else int(phase_seed),  # type: ignore[arg-type]
            phase_rad=applied,
            source_kind=self.kind,
            note="phase_rad are the phases before the isolator",
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "spin_rate_hz": list(self.spin_rate_hz),
            "imbalance_force_n": list(self.imbalance_force_n),
            "natural_freq_hz": self.natural_freq_hz,
            "damping_ratio": self.damping_ratio,
            "phase_rad": _list_or_none(self.phase_rad),
            "labels": list(self.labels),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> IsolatedGyroLines:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            spin_rate_hz=tuple(data["spin_rate_hz"]),
            imbalance_force_n=tuple(data["imbalance_force_n"]),
            natural_freq_hz=data["natural_freq_hz"],
            damping_ratio=data["damping_ratio"],
            phase_rad=_tuple_or_none(data.get("phase_rad")),
            labels=tuple(data.get("labels", ())),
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


# ----------------------------------------------------------------------------- cryocooler opposed pair


@dataclass(frozen=True)
class CryocoolerPairModel:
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
        _name("axis", self.axis)
        if self.unit != "N":
            raise ValueError(f"unit={self.unit!r} must be 'N' (the residual force)")
        object.__setattr__(self, "drive_freq_hz", _positive("drive_freq_hz", self.drive_freq_hz))
        for name in ("mass_kg", "stiffness_n_m"):
            object.__setattr__(self, name, _positive(name, getattr(self, name)))
        for name in ("damping_n_s_m", "force_amplitude_n"):
            object.__setattr__(self, name, _non_negative(name, getattr(self, name)))
        for name in (
            "delta_mass_kg",
            "delta_damping_n_s_m",
            "delta_stiffness_n_m",
            "delta_force_n",
            "delta_phase_rad",
            "quadratic_stiffness_n_m2",
            "cubic_stiffness_n_m3",
        ):
            object.__setattr__(self, name, _number(name, getattr(self, name)))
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
        object.__setattr__(self, "n_harmonics", _integer("n_harmonics", self.n_harmonics, minimum=1))
        if self.n_harmonics > 50:
            raise ValueError(f"n_harmonics={self.n_harmonics} must be at most 50")
        _choice("method", self.method, CRYO_METHODS)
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

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin (each residual line's rms in its cell); ``psd`` is refused."""
        return _narrowband(
            self.kind,
            self.to_lines(quantity="line_rms"),
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
        )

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
        fs, n = _samples(fs_hz, duration_s)
        freq, amplitude, phase = self._lines()
        _below_nyquist(freq, fs)
        t = np.arange(n, dtype=np.float64) / fs
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=_sum_sines(freq, amplitude, phase, t),
            phase_source="given",
            phase_rad=phase,
            source_kind=self.kind,
            note="phases relative to the drive F·sin(2π f_drive t)",
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "drive_freq_hz": self.drive_freq_hz,
            "mass_kg": self.mass_kg,
            "damping_n_s_m": self.damping_n_s_m,
            "stiffness_n_m": self.stiffness_n_m,
            "force_amplitude_n": self.force_amplitude_n,
            "delta_mass_kg": self.delta_mass_kg,
            "delta_damping_n_s_m": self.delta_damping_n_s_m,
            "delta_stiffness_n_m": self.delta_stiffness_n_m,
            "delta_force_n": self.delta_force_n,
            "delta_phase_rad": self.delta_phase_rad,
            "quadratic_stiffness_n_m2": self.quadratic_stiffness_n_m2,
            "cubic_stiffness_n_m3": self.cubic_stiffness_n_m3,
            "n_harmonics": self.n_harmonics,
            "method": self.method,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> CryocoolerPairModel:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            drive_freq_hz=data["drive_freq_hz"],
            mass_kg=data["mass_kg"],
            damping_n_s_m=data["damping_n_s_m"],
            stiffness_n_m=data["stiffness_n_m"],
            force_amplitude_n=data["force_amplitude_n"],
            delta_mass_kg=data.get("delta_mass_kg", 0.0),
            delta_damping_n_s_m=data.get("delta_damping_n_s_m", 0.0),
            delta_stiffness_n_m=data.get("delta_stiffness_n_m", 0.0),
            delta_force_n=data.get("delta_force_n", 0.0),
            delta_phase_rad=data.get("delta_phase_rad", 0.0),
            quadratic_stiffness_n_m2=data.get("quadratic_stiffness_n_m2", 0.0),
            cubic_stiffness_n_m3=data.get("cubic_stiffness_n_m3", 0.0),
            n_harmonics=data.get("n_harmonics", 1),
            method=data.get("method", "harmonic_balance"),
        )


# --------------------------------------------------------------------------------------- stepper drive


@dataclass(frozen=True)
class StepperDriveModel:
    """Stepping-motor paddle / antenna drive (§6.3.3 fig. 6.3.3-2, §10.4): pulse train → gear → torque.

    The drive profile (``pulse_rate_hz``, ``pulse_width_s``, ``direction``) drives the motor torque model
    (``motor_model``: ``magnetic_spring`` with ``step_angle_rad`` on the motor side and the energized /
    detent stiffness, or ``torque_pulse`` / ``torque_doublet`` of ``pulse_torque_n_m``) through the motor
    inertia, a gear of ratio N with output-side stiffness k_g and damping c_g, and the load inertia
    (:func:`~dmhub.science.dynamics.stepper.stepper_response`). The model's output is the interface
    torque on the structure about the drive axis, τ = −d/dt(J_m θ̇_m + J_L θ̇_L), from rest at t = 0
    with a pulse at every k/``pulse_rate_hz``.

    Lines (the steady state, module notes): n·pulse_rate up to ``f_max_hz``, after ``settle_s`` of
    simulated start-up, over ``record_periods`` periods at ``oversampling`` × ``f_max_hz``.
    """

    kind: ClassVar[str] = "stepper_drive"

    axis: str
    unit: str
    pulse_rate_hz: float
    pulse_width_s: float
    motor_model: Literal["magnetic_spring", "torque_pulse", "torque_doublet"]
    motor_inertia_kg_m2: float
    load_inertia_kg_m2: float
    gear_stiffness_n_m_rad: float
    gear_damping_n_m_s_rad: float
    gear_ratio: float = 1.0
    motor_damping_n_m_s_rad: float = 0.0
    load_damping_n_m_s_rad: float = 0.0
    direction: Literal["cw", "ccw"] = "cw"
    step_angle_rad: float = 0.0
    energized_stiffness_n_m_rad: float = 0.0
    detent_stiffness_n_m_rad: float = 0.0
    pulse_torque_n_m: float = 0.0
    settle_s: float = 5.0
    record_periods: int = 4
    oversampling: int = 32

    def __post_init__(self) -> None:
        _name("axis", self.axis)
        if self.unit != "N m":
            raise ValueError(f"unit={self.unit!r} must be 'N m' (the drive torque)")
        rate = _positive("pulse_rate_hz", self.pulse_rate_hz)
        width = _positive("pulse_width_s", self.pulse_width_s)
        if width > (1.0 / rate) * (1.0 + 1e-12):
            raise ValueError(
                f"pulse_width_s={width!r} exceeds the pulse spacing 1/pulse_rate_hz = {1.0 / rate!r} s"
            )
        object.__setattr__(self, "pulse_rate_hz", rate)
        object.__setattr__(self, "pulse_width_s", width)
        _choice("motor_model", self.motor_model, MOTOR_MODELS)
        _choice("direction", self.direction, DIRECTIONS)
        for name in ("motor_inertia_kg_m2", "load_inertia_kg_m2", "gear_stiffness_n_m_rad", "gear_ratio"):
            object.__setattr__(self, name, _positive(name, getattr(self, name)))
        for name in (
            "gear_damping_n_m_s_rad",
            "motor_damping_n_m_s_rad",
            "load_damping_n_m_s_rad",
            "step_angle_rad",
            "energized_stiffness_n_m_rad",
            "detent_stiffness_n_m_rad",
            "pulse_torque_n_m",
            "settle_s",
        ):
            object.__setattr__(self, name, _non_negative(name, getattr(self, name)))
        object.__setattr__(self, "record_periods", _integer("record_periods", self.record_periods, minimum=1))
        object.__setattr__(self, "oversampling", _integer("oversampling", self.oversampling, minimum=4))
        self.motor()  # the motor model's own checks (step angle and stiffness, or the pulse torque)

    def motor(self) -> StepperMotor:
        return StepperMotor(
            self.motor_model,
            step_angle_rad=self.step_angle_rad,
            energized_stiffness_n_m_rad=self.energized_stiffness_n_m_rad,
            detent_stiffness_n_m_rad=self.detent_stiffness_n_m_rad,
            pulse_torque_n_m=self.pulse_torque_n_m,
        )

    def gear(self) -> GearTrain:
        return GearTrain(
            motor_inertia_kg_m2=self.motor_inertia_kg_m2,
            load_inertia_kg_m2=self.load_inertia_kg_m2,
            gear_stiffness_n_m_rad=self.gear_stiffness_n_m_rad,
            gear_damping_n_m_s_rad=self.gear_damping_n_m_s_rad,
            gear_ratio=self.gear_ratio,
            motor_damping_n_m_s_rad=self.motor_damping_n_m_s_rad,
            load_damping_n_m_s_rad=self.load_damping_n_m_s_rad,
        )

    def response(self, *, fs_hz: float, duration_s: float) -> StepperResponse:
        """The simulated drive from rest (all internal states)."""
        pulses = pulse_train(
            fs_hz,
            duration_s,
            pulse_rate_hz=self.pulse_rate_hz,
            pulse_width_s=self.pulse_width_s,
            direction=self.direction,
        )
        return stepper_response(pulses, self.gear(), self.motor())

    def steady_lines(self, f_max_hz: float) -> tuple[FloatArray, FloatArray, FloatArray, float]:
        """(freq, 0-p torque amplitude, sine phase, mean torque) of the periodic steady state."""
        f_max = _positive("f_max_hz", f_max_hz)
        rate = self.pulse_rate_hz
        ratio = f_max / rate
        if not (math.isfinite(ratio) and ratio <= MAX_STEADY_LINES):
            raise ValueError(
                f"f_max_hz={f_max!r} is {ratio:.3g} times the pulse rate {rate:g} Hz: at most "
                f"{MAX_STEADY_LINES} lines"
            )
        n_lines = math.floor(ratio + 1e-9)
        if n_lines < 1:
            raise ValueError(f"f_max_hz={f_max!r} is below the first line at the pulse rate {rate:g} Hz")
        per_period = max(64, math.ceil(self.oversampling * f_max / rate))
        fs = rate * per_period
        settle_periods = math.ceil(self.settle_s * rate - 1e-9)
        total = settle_periods + self.record_periods
        n_samples = total * per_period + 1
        if n_samples > MAX_STEPPER_SAMPLES:
            raise ValueError(
                f"the steady-state simulation needs {n_samples} samples (settle_s={self.settle_s:g}, "
                f"f_max_hz={f_max:g}, oversampling={self.oversampling}); the limit is {MAX_STEPPER_SAMPLES}"
            )
        response = self.response(fs_hz=fs, duration_s=n_samples / fs)
        momentum = response.angular_momentum_n_m_s[settle_periods * per_period : total * per_period + 1]
        span_s = self.record_periods / rate
        drift = float(momentum[-1] - momentum[0]) / span_s  # dh/dt averaged: −(mean interface torque)
        t = np.arange(momentum.size - 1, dtype=np.float64) / fs
        periodic = momentum[:-1] - drift * t
        coefficients = np.fft.rfft(periodic) / periodic.size
        orders = np.arange(1, n_lines + 1)
        c_n = coefficients[orders * self.record_periods]
        omega = 2.0 * math.pi * orders * rate
        amplitude = 2.0 * omega * np.abs(c_n)
        phase = np.angle(c_n)
        return (
            (orders * rate).astype(np.float64),
            amplitude.astype(np.float64),
            phase.astype(np.float64),
            -drift,
        )

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Steady-state lines at n·pulse_rate ≤ ``f_max_hz`` (required; the pulse lines go on for ever)."""
        if f_max_hz is None:
            raise ValueError(
                "f_max_hz is required: a pulse train has lines at every multiple of the pulse rate"
            )
        freq, amplitude, phase, mean = self.steady_lines(f_max_hz)
        keep = _nonzero(amplitude)
        rate = self.pulse_rate_hz
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=freq[keep],
            amplitude=amplitude[keep],
            phase_rad=phase[keep],
            amplitude_meaning="0-p",
            labels=tuple(f"{round(f / rate)}×pulse rate" for f in freq[keep]),
            dc_value=mean,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of the steady-state lines up to the grid's top; ``psd`` is refused."""
        _choice("quantity", quantity, ("psd", "narrowband_rms"))
        if quantity == "psd" or freq_hz is None:
            return _narrowband(
                self.kind,
                EvaluatedLines(self.axis, SpectralQuantity("line_rms", self.unit), np.empty(0), np.empty(0)),
                quantity=quantity,
                freq_hz=freq_hz,
                delta_f_hz=delta_f_hz,
            )
        grid = np.asarray(freq_hz, dtype=np.float64)
        top = float(grid[-1]) if grid.size else 0.0
        if top < self.pulse_rate_hz:
            lines = EvaluatedLines(
                self.axis, SpectralQuantity("line_rms", self.unit), np.empty(0), np.empty(0)
            )
        else:
            lines = self.to_lines(quantity="line_rms", f_max_hz=top)
        return _narrowband(self.kind, lines, quantity=quantity, freq_hz=freq_hz, delta_f_hz=delta_f_hz)

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """Interface torque from rest, pulses at k/pulse_rate (no free phases: ``phase_seed`` must be None)."""
        if phase_seed is not None:
            raise ValueError("a pulse-driven drive has no free phases: phase_seed does not apply")
        fs, n = _samples(fs_hz, duration_s)
        response = self.response(fs_hz=fs, duration_s=n / fs)
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=np.asarray(response.interface_torque_n_m, dtype=np.float64),
            phase_source="none",
            source_kind=self.kind,
            note="from rest; the first pulse at t = 0",
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "pulse_rate_hz": self.pulse_rate_hz,
            "pulse_width_s": self.pulse_width_s,
            "motor_model": self.motor_model,
            "motor_inertia_kg_m2": self.motor_inertia_kg_m2,
            "load_inertia_kg_m2": self.load_inertia_kg_m2,
            "gear_stiffness_n_m_rad": self.gear_stiffness_n_m_rad,
            "gear_damping_n_m_s_rad": self.gear_damping_n_m_s_rad,
            "gear_ratio": self.gear_ratio,
            "motor_damping_n_m_s_rad": self.motor_damping_n_m_s_rad,
            "load_damping_n_m_s_rad": self.load_damping_n_m_s_rad,
            "direction": self.direction,
            "step_angle_rad": self.step_angle_rad,
            "energized_stiffness_n_m_rad": self.energized_stiffness_n_m_rad,
            "detent_stiffness_n_m_rad": self.detent_stiffness_n_m_rad,
            "pulse_torque_n_m": self.pulse_torque_n_m,
            "settle_s": self.settle_s,
            "record_periods": self.record_periods,
            "oversampling": self.oversampling,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> StepperDriveModel:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            pulse_rate_hz=data["pulse_rate_hz"],
            pulse_width_s=data["pulse_width_s"],
            motor_model=data["motor_model"],
            motor_inertia_kg_m2=data["motor_inertia_kg_m2"],
            load_inertia_kg_m2=data["load_inertia_kg_m2"],
            gear_stiffness_n_m_rad=data["gear_stiffness_n_m_rad"],
            gear_damping_n_m_s_rad=data["gear_damping_n_m_s_rad"],
            gear_ratio=data.get("gear_ratio", 1.0),
            motor_damping_n_m_s_rad=data.get("motor_damping_n_m_s_rad", 0.0),
            load_damping_n_m_s_rad=data.get("load_damping_n_m_s_rad", 0.0),
            direction=data.get("direction", "cw"),
            step_angle_rad=data.get("step_angle_rad", 0.0),
            energized_stiffness_n_m_rad=data.get("energized_stiffness_n_m_rad", 0.0),
            detent_stiffness_n_m_rad=data.get("detent_stiffness_n_m_rad", 0.0),
            pulse_torque_n_m=data.get("pulse_torque_n_m", 0.0),
            settle_s=data.get("settle_s", 5.0),
            record_periods=data.get("record_periods", 4),
            oversampling=data.get("oversampling", 32),
        )


# ----------------------------------------------------------------------------------------- registration

DynamicsRepresentation = WheelAnalyticalModel | IsolatedGyroLines | CryocoolerPairModel | StepperDriveModel
DYNAMICS_CLASSES: Final[tuple[type[Any], ...]] = (
    WheelAnalyticalModel,
    IsolatedGyroLines,
    CryocoolerPairModel,
    StepperDriveModel,
)
#: The kinds of this module, as written in ``to_dict()["kind"]``.
DYNAMICS_KINDS: Final[tuple[str, ...]] = tuple(str(cls.kind) for cls in DYNAMICS_CLASSES)

#: What each field of a dynamics representation means (for documents and field-by-field validation).
FIELD_DESCRIPTIONS: Final[dict[str, dict[str, str]]] = {
    "wheel_analytical_model": {
        "axis": "transmitted component: Fx, Fy (radial mode) or Mx, My (rocking mode)",
        "unit": "N for Fx/Fy, N m for Mx/My",
        "rotor_mass_kg": "rotor mass M_t [kg] (eq. V-1)",
        "radial_stiffness_n_m": "radial support stiffness k [N/m]",
        "radial_damping_n_s_m": "radial support damping c [N s/m]",
        "i_rr_kg_m2": "rotor transverse inertia I_rr [kg m²]",
        "i_zz_kg_m2": "rotor polar inertia I_zz [kg m²]",
        "rocking_stiffness_n_m_rad": "rocking stiffness k_θ [N m/rad] (eq. V-11)",
        "rocking_damping_n_m_s_rad": "rocking damping c_θ [N m s/rad]",
        "h": "list: harmonic numbers h_i of the applied lines (x member of the pair)",
        "coefficient": "list: C_i of the applied lines, A = C_i·Ω² (unit: coefficient_unit)",
        "coefficient_unit": "kg m / kg m² for Ω in rad/s, N/Hz² / N m/Hz² for Ω in Hz (derived)",
        "speed_unit": "'rad/s' or 'Hz': the unit of Ω in A = C·Ω²",
        "phase_rad": "list or null: sine phases of the applied lines [rad]",
        "labels": "list of strings (may be empty)",
        "sense": "'forward' (rotating with the spin), 'backward' or 'planar' excitation",
        "transmitted": "'spring_and_damper' (k x + c ẋ) or 'spring_only' (eqs. V-17, V-26)",
        "speed_min_rad_s": "lowest speed of use [rad/s] or null",
        "speed_max_rad_s": "highest speed of use [rad/s] or null",
    },
    "isolated_gyro_lines": {
        "axis": "component",
        "unit": "N",
        "spin_rate_hz": "list: spin frequency of each gyro [Hz], increasing",
        "imbalance_force_n": "list: imbalance force of each gyro along this axis before the isolator [N 0-p]",
        "natural_freq_hz": "isolator natural frequency f_n = sqrt(k/m)/2π [Hz]",
        "damping_ratio": "isolator damping ratio ζ = c/(2 sqrt(km)), 0 <= ζ < 1",
        "phase_rad": "list or null: sine phases before the isolator [rad]",
        "labels": "list of strings (may be empty)",
    },
    "cryocooler_opposed_pair": {
        "axis": "component (the drive axis for the residual force)",
        "unit": "N",
        "drive_freq_hz": "drive frequency [Hz]",
        "mass_kg": "nominal moving mass m_e [kg]",
        "damping_n_s_m": "nominal damping c_e [N s/m]",
        "stiffness_n_m": "nominal stiffness k_e [N/m]",
        "force_amplitude_n": "nominal drive force amplitude F [N 0-p]",
        "delta_mass_kg": "asymmetry Δm (a − b) [kg]",
        "delta_damping_n_s_m": "asymmetry Δc [N s/m]",
        "delta_stiffness_n_m": "asymmetry Δk [N/m]",
        "delta_force_n": "asymmetry ΔF [N]",
        "delta_phase_rad": "drive phase difference Δφ [rad]",
        "quadratic_stiffness_n_m2": "k₂ of the spring force k₂x² [N/m²]",
        "cubic_stiffness_n_m3": "k₃ of the spring force k₃x³ [N/m³]",
        "n_harmonics": "highest harmonic of the drive frequency computed (nonlinear springs)",
        "method": "'harmonic_balance' or 'time_integration'",
    },
    "stepper_drive": {
        "axis": "component (the drive axis torque, usually Mz)",
        "unit": "N m",
        "pulse_rate_hz": "drive pulses per second [Hz] (1/15.6 ms = 64.1 Hz in slew)",
        "pulse_width_s": "pulse width [s] (<= 1/pulse_rate_hz)",
        "motor_model": "'magnetic_spring', 'torque_pulse' or 'torque_doublet'",
        "motor_inertia_kg_m2": "motor rotor inertia J_m [kg m²]",
        "load_inertia_kg_m2": "load (paddle, antenna) inertia J_L [kg m²]",
        "gear_stiffness_n_m_rad": "gear torsional stiffness k_g, output side [N m/rad]",
        "gear_damping_n_m_s_rad": "gear damping c_g, output side [N m s/rad]",
        "gear_ratio": "N: motor turns per output turn",
        "motor_damping_n_m_s_rad": "motor damping to the housing [N m s/rad]",
        "load_damping_n_m_s_rad": "load damping to the housing [N m s/rad]",
        "direction": "'cw' or 'ccw'",
        "step_angle_rad": "motor-side step angle [rad] (magnetic_spring)",
        "energized_stiffness_n_m_rad": "magnetic stiffness while a pulse is applied [N m/rad]",
        "detent_stiffness_n_m_rad": "detent stiffness between pulses [N m/rad]",
        "pulse_torque_n_m": "torque of each pulse [N m] (torque_pulse, torque_doublet)",
        "settle_s": "simulated start-up discarded before the steady-state lines [s]",
        "record_periods": "pulse periods the lines are computed over",
        "oversampling": "simulation rate for lines, as a multiple of the highest line",
    },
}

for _cls in DYNAMICS_CLASSES:
    register_representation(_cls)

__all__ = [
    "DYNAMICS_CLASSES",
    "DYNAMICS_KINDS",
    "FIELD_DESCRIPTIONS",
    "WHEEL_AXES",
    "CryocoolerPairModel",
    "DynamicsRepresentation",
    "IsolatedGyroLines",
    "StepperDriveModel",
    "WheelAnalyticalModel",
]
