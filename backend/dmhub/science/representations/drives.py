"""Dynamics models of drive mechanisms as representations (§6.3.3): :class:`CryocoolerPairModel`, the residual
force of two nearly-equal opposed cryocooler drives (§10.3: nominal m_e, c_e, k_e, F and the asymmetries
Δm, Δc, Δk, ΔF, Δφ), and :class:`StepperDriveModel`, a stepping-motor drive (§10.4: pulse train, motor
torque model, gear train and load).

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

import math
from dataclasses import dataclass
from typing import ClassVar, Final, Literal

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.dynamics.cryocooler import (
    DriveMechanism,
    ResidualForce,
    opposed_pair,
    residual_force,
    residual_force_harmonics,
)
from dmhub.science.dynamics.stepper import (
    GearTrain,
    StepperMotor,
    StepperResponse,
    pulse_train,
    stepper_response,
)
from dmhub.science.representations._dynamics import _narrowband, _nonzero
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    convert_lines,
)
from dmhub.science.representations.line_based import (
    LineBased,
    _check_below_nyquist,
    _n_samples,
    _sum_sinusoids,
)
from dmhub.science.representations.quantities import (
    BinQuantityKind,
    FloatArray,
    LineQuantityKind,
    SpectralQuantity,
)
from dmhub.science.representations.schema import JsonFields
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


MOTOR_MODELS: Final[tuple[str, ...]] = ("magnetic_spring", "torque_pulse", "torque_doublet")
DIRECTIONS: Final[tuple[str, ...]] = ("cw", "ccw")
#: Largest stepper simulation (samples) a line evaluation may run.
MAX_STEPPER_SAMPLES: Final[int] = 1_000_000

#: Most harmonics of the pulse rate a stepper's steady state is resolved into (``steady_lines``).
MAX_STEADY_LINES = 100_000


@dataclass(frozen=True)
class StepperDriveModel(JsonFields):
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
        check_name("axis", self.axis)
        if self.unit != "N m":
            raise ValueError(f"unit={self.unit!r} must be 'N m' (the drive torque)")
        rate = check_positive("pulse_rate_hz", self.pulse_rate_hz)
        width = check_positive("pulse_width_s", self.pulse_width_s)
        if width > (1.0 / rate) * (1.0 + 1e-12):
            raise ValueError(
                f"pulse_width_s={width!r} exceeds the pulse spacing 1/pulse_rate_hz = {1.0 / rate!r} s"
            )
        object.__setattr__(self, "pulse_rate_hz", rate)
        object.__setattr__(self, "pulse_width_s", width)
        check_choice("motor_model", self.motor_model, MOTOR_MODELS)
        check_choice("direction", self.direction, DIRECTIONS)
        for name in ("motor_inertia_kg_m2", "load_inertia_kg_m2", "gear_stiffness_n_m_rad", "gear_ratio"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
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
            object.__setattr__(self, name, check_non_negative(name, getattr(self, name)))
        object.__setattr__(
            self, "record_periods", check_integer("record_periods", self.record_periods, minimum=1)
        )
        object.__setattr__(self, "oversampling", check_integer("oversampling", self.oversampling, minimum=4))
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
        f_max = check_positive("f_max_hz", f_max_hz)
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
        check_choice("quantity", quantity, ("psd", "narrowband_rms"))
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
        fs, n = _n_samples(fs_hz, duration_s)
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
