"""Stepping-motor paddle / antenna drive disturbance (manual §6.3.2, §6.3.3 fig. 6.3.3-2, §10.4).

Two representations:

* **Dynamics model** (fig. 6.3.3-2: "the stepping motor as a drive profile of the motor shaft, the
  harmonic-drive gear as a spring–damper"): a pulse train (pulse rate, pulse width, direction) drives a
  motor inertia J_m connected through a gear of ratio N, torsional stiffness k_g and damping c_g (output
  side) to a load inertia J_L. The motor torque is either the magnetic spring of a stepping motor pulling
  the rotor to the commanded step position while a pulse is applied (k_e, and a detent stiffness between
  pulses) or prescribed torque pulses. The equations, with θ_m the motor and θ_L the output angle::

      J_m θ̈_m = T_em − c_m θ̇_m − τ_g/N,      J_L θ̈_L = τ_g − c_L θ̇_L,
      τ_g = k_g (θ_m/N − θ_L) + c_g (θ̇_m/N − θ̇_L),   T_em = k(t)·(θ_cmd(t) − θ_m)  or  ±T_p

  are linear with piecewise-constant inputs; they are integrated exactly (zero-order hold, matrix
  exponential, ``scipy.linalg.expm``) with sub-steps at every pulse edge, so pulse times need not fall on
  samples. All internal torques cancel on the blocked housing, so the torque the mechanism exerts on the
  structure about the drive axis is minus the rate of the moving parts' angular momentum,
  τ_I = −d/dt(J_m θ̇_m + J_L θ̇_L). Consecutive pulses every 15.6 ms (the slew case of table 10.4.3.2-2,
  3 pulses / 46.8 ms) give lines at 64.1 Hz and its harmonics (64/128/193 Hz in table 10.4.3.3-1).

* **Ideal waveform** (§6.3.2, fig. 9.2-3): the disturbance angular momentum h_D is a rectangle
  (h_M for 0 <= t <= τ_M, period T) or a trapezoid (rise τ_0, plateau h_M, fall τ_0 from τ_M to
  τ_M + τ_0, period T; the OCR of fig. 9.2-3 garbles the intervals, this is the consistent reading), and
  the disturbance torque is its derivative dh_D/dt: two impulses ±h_M for the rectangle, two rectangular
  torque pulses ±T_M = ±h_M/τ_0 of width τ_0 for the trapezoid. Closed-form Fourier coefficients in
  the convention of eq. 6.3.2-2, f(t) = a_0/2 + Σ (a_n cos ω_n t + b_n sin ω_n t), ω_n = 2πn/T,
  a_n = (2/T)∫f cos ω_n t dt (the seed prints T/2, a typo): with c_n = (1/T)∫ f e^{−jω_n t} dt,
  rectangle c_n^h = h_M (1 − e^{−jω_n τ_M})/(jω_n T); trapezoid
  c_n^h = c_n^h,rect · (1 − e^{−jω_n τ_0})/(jω_n τ_0) (the trapezoid is the rectangle smoothed by a τ_0
  box); torque c_n^τ = jω_n c_n^h; a_n = 2 Re c_n,
  b_n = −2 Im c_n. With h_D the momentum given to the structure, h_D = −(J_m θ̇_m + J_L θ̇_L) and both
  representations use the same sign.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from dmhub.science._lazy import lazy_module
from dmhub.science.validate import check_non_negative, check_positive

linalg = lazy_module("scipy.linalg")

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
Direction = Literal["cw", "ccw"]
MotorModel = Literal["magnetic_spring", "torque_pulse", "torque_doublet"]
WaveformKind = Literal["rectangular", "trapezoidal"]


@dataclass(frozen=True)
class GearTrain:
    """Motor inertia, gear (ratio N = motor turns per output turn, output-side k_g, c_g) and load."""

    motor_inertia_kg_m2: float
    load_inertia_kg_m2: float
    gear_stiffness_n_m_rad: float
    gear_damping_n_m_s_rad: float
    gear_ratio: float = 1.0
    motor_damping_n_m_s_rad: float = 0.0
    load_damping_n_m_s_rad: float = 0.0

    def __post_init__(self) -> None:
        check_positive("motor_inertia_kg_m2", self.motor_inertia_kg_m2)
        check_positive("load_inertia_kg_m2", self.load_inertia_kg_m2)
        check_positive("gear_stiffness_n_m_rad", self.gear_stiffness_n_m_rad)
        check_non_negative("gear_damping_n_m_s_rad", self.gear_damping_n_m_s_rad)
        check_positive("gear_ratio", self.gear_ratio)
        check_non_negative("motor_damping_n_m_s_rad", self.motor_damping_n_m_s_rad)
        check_non_negative("load_damping_n_m_s_rad", self.load_damping_n_m_s_rad)

    def torsion_freq_hz(self) -> float:
        """Natural frequency of the gear torsion mode with the motor held: sqrt(k_g/J_L)/(2π)."""
        return math.sqrt(self.gear_stiffness_n_m_rad / self.load_inertia_kg_m2) / (2.0 * math.pi)


@dataclass(frozen=True)
class StepperMotor:
    """Motor torque model.

    ``magnetic_spring``: T_em = k·(θ_cmd − θ_m), k = ``energized_stiffness_n_m_rad`` while a pulse is
    applied and ``detent_stiffness_n_m_rad`` otherwise; θ_cmd advances by ``step_angle_rad`` (motor
    side) at every pulse. ``torque_pulse``: T_em = ±``pulse_torque_n_m`` during each pulse (the
    energy-equivalent rectangle of §6.3.2). ``torque_doublet``: +T_p for the first half of the pulse,
    −T_p for the second (accelerate, then brake: no net momentum per step for a rigid train).
    """

    model: MotorModel
    step_angle_rad: float = 0.0
    energized_stiffness_n_m_rad: float = 0.0
    detent_stiffness_n_m_rad: float = 0.0
    pulse_torque_n_m: float = 0.0

    def __post_init__(self) -> None:
        if self.model not in ("magnetic_spring", "torque_pulse", "torque_doublet"):
            raise ValueError(
                f"model={self.model!r} must be 'magnetic_spring', 'torque_pulse' or 'torque_doublet'"
            )
        if self.model == "magnetic_spring":
            check_positive("step_angle_rad", self.step_angle_rad)
            check_positive("energized_stiffness_n_m_rad", self.energized_stiffness_n_m_rad)
            check_non_negative("detent_stiffness_n_m_rad", self.detent_stiffness_n_m_rad)
        else:
            check_positive("pulse_torque_n_m", self.pulse_torque_n_m)


@dataclass(frozen=True)
class PulseTrain:
    """Drive pulses: start times, width and direction, with the record's sampling."""

    pulse_times_s: FloatArray
    pulse_width_s: float
    pulse_rate_hz: float
    direction: str
    fs_hz: float
    duration_s: float

    @property
    def sign(self) -> float:
        return 1.0 if self.direction == "cw" else -1.0

    @property
    def n_samples(self) -> int:
        return round(self.duration_s * self.fs_hz)

    def time_s(self) -> FloatArray:
        return np.arange(self.n_samples, dtype=np.float64) / self.fs_hz


def pulse_train(
    fs_hz: float,
    duration_s: float,
    *,
    pulse_rate_hz: float,
    pulse_width_s: float,
    direction: Direction = "cw",
    start_s: float = 0.0,
    n_pulses: int | None = None,
) -> PulseTrain:
    """Pulses at ``start_s + k/pulse_rate_hz`` within the record (table 10.4.3.2-2: 15.6 ms wide,
    one every 15.6 ms in slew, one every 720 ms in clock mode).

    The width may equal the spacing (consecutive pulses, the slew case) but not exceed it.
    """
    fs = check_positive("fs_hz", fs_hz)
    duration = check_positive("duration_s", duration_s)
    rate = check_positive("pulse_rate_hz", pulse_rate_hz)
    width = check_positive("pulse_width_s", pulse_width_s)
    if width > 1.0 / rate * (1.0 + 1e-12):
        raise ValueError(f"pulse_width_s={width} exceeds the pulse spacing 1/pulse_rate_hz = {1.0 / rate}")
    if direction not in ("cw", "ccw"):
        raise ValueError(f"direction={direction!r} must be 'cw' or 'ccw'")
    start = check_non_negative("start_s", start_s)
    times = start + np.arange(math.floor((duration - start) * rate) + 1) / rate
    times = times[times < duration]
    if n_pulses is not None:
        if n_pulses < 0:
            raise ValueError(f"n_pulses={n_pulses} must be >= 0")
        times = times[: int(n_pulses)]
    return PulseTrain(
        pulse_times_s=np.asarray(times, dtype=np.float64),
        pulse_width_s=width,
        pulse_rate_hz=rate,
        direction=direction,
        fs_hz=fs,
        duration_s=duration,
    )


@dataclass(frozen=True)
class StepperResponse:
    """Simulated drive: interface torque on the structure and the internal states, sampled at fs."""

    time_s: FloatArray
    interface_torque_n_m: FloatArray
    angular_momentum_n_m_s: FloatArray
    motor_torque_n_m: FloatArray
    motor_angle_rad: FloatArray
    load_angle_rad: FloatArray
    gear_torque_n_m: FloatArray
    fs_hz: float
    pulses: PulseTrain
    gear: GearTrain
    motor: StepperMotor


def _system(gear: GearTrain, k_e: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Continuous (A, B, C, D) for x = (θ_m, ω_m, θ_L, ω_L), u = (θ_cmd, T_ext).

    Outputs: interface torque −(J_m ω̇_m + J_L ω̇_L), motor torque, gear torque τ_g.
    """
    jm, jl = gear.motor_inertia_kg_m2, gear.load_inertia_kg_m2
    kg, cg, n = gear.gear_stiffness_n_m_rad, gear.gear_damping_n_m_s_rad, gear.gear_ratio
    cm, cl = gear.motor_damping_n_m_s_rad, gear.load_damping_n_m_s_rad
    # τ_g = g·x with g = (k_g/N, c_g/N, −k_g, −c_g); T_em = k_e(θ_cmd − θ_m) + T_ext
    g = np.array([kg / n, cg / n, -kg, -cg])
    t_em_x = np.array([-k_e, 0.0, 0.0, 0.0])
    t_em_u = np.array([k_e, 1.0])
    motor_acc_x = (t_em_x - np.array([0.0, cm, 0.0, 0.0]) - g / n) / jm
    motor_acc_u = t_em_u / jm
    load_acc_x = (g - np.array([0.0, 0.0, 0.0, cl])) / jl
    a = np.zeros((4, 4))
    a[0, 1] = 1.0
    a[1] = motor_acc_x
    a[2, 3] = 1.0
    a[3] = load_acc_x
    b = np.zeros((4, 2))
    b[1] = motor_acc_u
    c = np.vstack([-(jm * motor_acc_x + jl * load_acc_x), t_em_x, g])
    d = np.vstack([-(jm * motor_acc_u), t_em_u, np.zeros(2)])
    return a, b, c, d


def stepper_response(pulses: PulseTrain, gear: GearTrain, motor: StepperMotor) -> StepperResponse:
    """Interface torque time series of a pulse-driven stepping motor through a spring–damper gear.

    Starts at rest with the rotor on its commanded position. See the module docstring for the model.
    """
    fs = pulses.fs_hz
    dt = 1.0 / fs
    n = pulses.n_samples
    starts = pulses.pulse_times_s
    width = pulses.pulse_width_s
    sign = pulses.sign
    step = sign * motor.step_angle_rad if motor.model == "magnetic_spring" else 0.0

    # breakpoints where an input changes: pulse starts, ends (and doublet midpoints)
    edges = [starts, starts + width]
    if motor.model == "torque_doublet":
        edges.append(starts + width / 2.0)
    breaks = np.unique(np.concatenate(edges)) if starts.size else np.empty(0)

    def inputs_at(t: float) -> tuple[int, float, float]:
        """(mode, θ_cmd, T_ext) on the interval containing t; mode 1 = energized."""
        started = int(np.searchsorted(starts, t, side="right"))
        active = started > 0 and t < starts[started - 1] + width
        if motor.model == "magnetic_spring":
            return (1 if active else 0), step * started, 0.0
        if not active:
            return 0, 0.0, 0.0
        torque = sign * motor.pulse_torque_n_m
        if motor.model == "torque_doublet" and t >= starts[started - 1] + width / 2.0:
            torque = -torque
        return 0, 0.0, torque

    stiffness = (
        (motor.detent_stiffness_n_m_rad, motor.energized_stiffness_n_m_rad)
        if motor.model == "magnetic_spring"
        else (0.0, 0.0)
    )
    systems = [_system(gear, k) for k in stiffness]

    @lru_cache(maxsize=4096)
    def discrete(mode: int, tau_key: int) -> tuple[FloatArray, FloatArray]:
        tau = tau_key * 1e-12
        a, b, _, _ = systems[mode]
        aug = np.zeros((6, 6))
        aug[:4, :4] = a * tau
        aug[:4, 4:] = b * tau
        e = linalg.expm(aug)
        return np.asarray(e[:4, :4], dtype=np.float64), np.asarray(e[:4, 4:], dtype=np.float64)

    def propagate(x: FloatArray, t0: float, t1: float) -> FloatArray:
        mode, cmd, torque = inputs_at((t0 + t1) / 2.0)
        phi, gam = discrete(mode, round((t1 - t0) * 1e12))
        return np.asarray(phi @ x + gam @ np.array([cmd, torque]), dtype=np.float64)

    states = np.zeros((n, 4))
    modes = np.zeros(n, dtype=np.intp)
    u = np.zeros((n, 2))
    x = np.zeros(4)
    j = 0  # next breakpoint index
    dt_key = round(dt * 1e12)
    for i in range(n):
        t0 = i * dt
        states[i] = x
        mode, cmd, torque = inputs_at(t0)
        modes[i], u[i, 0], u[i, 1] = mode, cmd, torque
        t1 = t0 + dt
        while j < breaks.size and breaks[j] <= t0:
            j += 1
        if j < breaks.size and breaks[j] < t1:
            t = t0
            while j < breaks.size and breaks[j] < t1:
                if breaks[j] > t:
                    x = propagate(x, t, float(breaks[j]))
                    t = float(breaks[j])
                j += 1
            x = propagate(x, t, t1)
        else:
            phi, gam = discrete(mode, dt_key)
            x = phi @ x + gam @ u[i]
    outputs = np.zeros((n, 3))
    for mode, (_, _, c, d) in enumerate(systems):
        sel = modes == mode
        outputs[sel] = states[sel] @ c.T + u[sel] @ d.T
    momentum = gear.motor_inertia_kg_m2 * states[:, 1] + gear.load_inertia_kg_m2 * states[:, 3]
    return StepperResponse(
        time_s=np.arange(n, dtype=np.float64) * dt,
        interface_torque_n_m=outputs[:, 0].copy(),
        angular_momentum_n_m_s=momentum,
        motor_torque_n_m=outputs[:, 1].copy(),
        motor_angle_rad=states[:, 0].copy(),
        load_angle_rad=states[:, 2].copy(),
        gear_torque_n_m=outputs[:, 2].copy(),
        fs_hz=fs,
        pulses=pulses,
        gear=gear,
        motor=motor,
    )


# ---------------------------------------------------------------------------------------------------
# ideal waveforms (fig. 9.2-3)
# ---------------------------------------------------------------------------------------------------


def _check_waveform(kind: str, h_m: float, tau_m: float, period: float, tau_0: float) -> None:
    if kind not in ("rectangular", "trapezoidal"):
        raise ValueError(f"kind={kind!r} must be 'rectangular' or 'trapezoidal'")
    if not math.isfinite(h_m):
        raise ValueError(f"h_m_n_m_s={h_m!r} must be finite")
    check_positive("tau_m_s", tau_m)
    check_positive("period_s", period)
    if kind == "rectangular":
        if tau_m >= period:
            raise ValueError(f"tau_m_s={tau_m} must be shorter than period_s={period}")
    else:
        check_positive("tau_0_s", tau_0)
        if tau_0 > tau_m:
            raise ValueError(f"tau_0_s={tau_0} must not exceed tau_m_s={tau_m} (rise within the duration)")
        if tau_m + tau_0 > period:
            raise ValueError(f"tau_m_s + tau_0_s = {tau_m + tau_0} must not exceed period_s={period}")


@dataclass(frozen=True)
class IdealWaveform:
    """Sampled ideal waveform: h_D(t) and its derivative, the disturbance torque (fig. 9.2-3)."""

    kind: str
    time_s: FloatArray
    angular_momentum_n_m_s: FloatArray
    torque_n_m: FloatArray
    h_m_n_m_s: float
    tau_m_s: float
    tau_0_s: float
    period_s: float
    fs_hz: float
    peak_torque_n_m: float


def _momentum(kind: str, phase: FloatArray, h_m: float, tau_m: float, tau_0: float) -> FloatArray:
    if kind == "rectangular":
        return np.where(phase <= tau_m, h_m, 0.0).astype(np.float64)
    rise = h_m * phase / tau_0
    fall = h_m * (tau_m + tau_0 - phase) / tau_0
    out = np.where(
        phase < tau_0, rise, np.where(phase <= tau_m, h_m, np.where(phase < tau_m + tau_0, fall, 0.0))
    )
    return np.asarray(out, dtype=np.float64)


def ideal_waveform(
    kind: WaveformKind,
    fs_hz: float,
    duration_s: float,
    *,
    h_m_n_m_s: float,
    tau_m_s: float,
    period_s: float,
    tau_0_s: float = 0.0,
) -> IdealWaveform:
    """Sample the rectangular or trapezoidal disturbance momentum and torque of fig. 9.2-3.

    The trapezoid's torque is ±T_M = ±h_M/τ_0 on [0, τ_0) and [τ_M, τ_M + τ_0). The rectangle's torque is
    a pair of impulses ±h_M; sampled, each is one sample of height h_M·fs at the sample nearest the jump,
    so that Σ torque·Δt reproduces the momentum steps.
    """
    _check_waveform(kind, h_m_n_m_s, tau_m_s, period_s, tau_0_s)
    fs = check_positive("fs_hz", fs_hz)
    n = round(check_positive("duration_s", duration_s) * fs)
    t = np.arange(n, dtype=np.float64) / fs
    phase = np.mod(t, period_s)
    momentum = _momentum(kind, phase, h_m_n_m_s, tau_m_s, tau_0_s)
    if kind == "trapezoidal":
        peak = h_m_n_m_s / tau_0_s
        torque = np.where(phase < tau_0_s, peak, 0.0) - np.where(
            (phase >= tau_m_s) & (phase < tau_m_s + tau_0_s), peak, 0.0
        )
    else:
        # impulse areas: momentum at the sample midpoints differenced
        half = 0.5 / fs
        upper = _momentum(kind, np.mod(t + half, period_s), h_m_n_m_s, tau_m_s, tau_0_s)
        lower = _momentum(kind, np.mod(t - half, period_s), h_m_n_m_s, tau_m_s, tau_0_s)
        torque = (upper - lower) * fs
        peak = h_m_n_m_s * fs
    return IdealWaveform(
        kind=kind,
        time_s=t,
        angular_momentum_n_m_s=momentum,
        torque_n_m=np.asarray(torque, dtype=np.float64),
        h_m_n_m_s=float(h_m_n_m_s),
        tau_m_s=float(tau_m_s),
        tau_0_s=float(tau_0_s),
        period_s=float(period_s),
        fs_hz=fs,
        peak_torque_n_m=float(peak),
    )


@dataclass(frozen=True)
class IdealWaveformFourier:
    """Fourier series of h_D and of the torque, eq. 6.3.2-2 convention (lines 0-p at n/T)."""

    kind: str
    harmonic: NDArray[np.int64]
    freq_hz: FloatArray
    momentum_a0: float
    momentum_a_n: FloatArray
    momentum_b_n: FloatArray
    torque_a_n: FloatArray
    torque_b_n: FloatArray
    torque_amplitude_n_m: FloatArray
    torque_phase_rad: FloatArray
    h_m_n_m_s: float
    tau_m_s: float
    tau_0_s: float
    period_s: float


def ideal_waveform_fourier(
    kind: WaveformKind,
    *,
    h_m_n_m_s: float,
    tau_m_s: float,
    period_s: float,
    tau_0_s: float = 0.0,
    n_harmonics: int = 10,
) -> IdealWaveformFourier:
    """Closed-form Fourier coefficients of the ideal waveforms (fig. 9.2-3, eq. 6.3.2-2).

    ``torque_amplitude_n_m`` = sqrt(a_n² + b_n²) is the 0-p line at n/T and ``torque_phase_rad`` its
    sine phase (a_n cos + b_n sin = A sin(ω_n t + φ)); the rectangle's torque lines do not decay with n
    (impulses), the trapezoid's fall as 1/n beyond 1/τ_0.
    """
    _check_waveform(kind, h_m_n_m_s, tau_m_s, period_s, tau_0_s)
    if int(n_harmonics) != n_harmonics or n_harmonics < 1:
        raise ValueError(f"n_harmonics={n_harmonics} must be a positive integer")
    orders = np.arange(1, int(n_harmonics) + 1, dtype=np.int64)
    omega = 2.0 * math.pi * orders / period_s
    c_h = h_m_n_m_s * (1.0 - np.exp(-1j * omega * tau_m_s)) / (1j * omega * period_s)
    mean = h_m_n_m_s * tau_m_s / period_s
    if kind == "trapezoidal":
        c_h = c_h * (1.0 - np.exp(-1j * omega * tau_0_s)) / (1j * omega * tau_0_s)
    c_t = 1j * omega * c_h
    torque_a, torque_b = 2.0 * c_t.real, -2.0 * c_t.imag
    return IdealWaveformFourier(
        kind=kind,
        harmonic=orders,
        freq_hz=(orders / period_s).astype(np.float64),
        momentum_a0=2.0 * mean,
        momentum_a_n=(2.0 * c_h.real).astype(np.float64),
        momentum_b_n=(-2.0 * c_h.imag).astype(np.float64),
        torque_a_n=torque_a.astype(np.float64),
        torque_b_n=torque_b.astype(np.float64),
        torque_amplitude_n_m=np.hypot(torque_a, torque_b).astype(np.float64),
        torque_phase_rad=np.arctan2(torque_a, torque_b).astype(np.float64),
        h_m_n_m_s=float(h_m_n_m_s),
        tau_m_s=float(tau_m_s),
        tau_0_s=float(tau_0_s),
        period_s=float(period_s),
    )
