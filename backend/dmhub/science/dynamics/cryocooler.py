"""Cryocooler residual force of two opposed drive mechanisms (manual §10.3.1.2, fig. 10.3.1.2-2).

Each drive mechanism (a compressor piston, or the displacer against its active balancer) is
m_e·ẍ + c_e·ẋ + k_e·x = F·sin(ωt) along its own axis, x measured from the housing. The forces that the
mechanism puts on the housing (spring, damper and the coil reaction) add up to k_e·x + c_e·ẋ − F·sin ωt,
which by its own equation of motion is −m_e·ẍ: with the housing blocked (the force-plate measurement,
§10.3.3) each mechanism transmits its inertial force. The two mechanisms move in opposite directions,
so the residual axial force on the base is::

    F_res(t) = −m_a·ẍ_a(t) + m_b·ẍ_b(t)          (x_a, x_b each along its own axis)

and, in complex amplitudes of e^{jωt} for the linear mechanism, X = F̂/(k − mω² + jωc),
F̂_res = ω²·(m_a·X_a − m_b·X_b) — zero for identical mechanisms, and to first order in the asymmetries
(Δm, Δc, Δk, ΔF) the sum of their sensitivities. This holds for any internal force law, so a nonlinear
spring (k₂x² + k₃x³) is handled the same way: the periodic steady state is found by harmonic balance
(alternating frequency–time, ``scipy.optimize.root``) or by time integration (``scipy.integrate.solve_ivp``)
and its harmonics n·ω give residual lines F̂_res,n = (nω)²·(m_a·X_a,n − m_b·X_b,n). A cubic spring alone
makes odd harmonics; the quadratic term also makes even ones and shifts the mean position (no DC force).

All amplitudes are 0-p; phases are sine phases of the drive, i.e. a line A·sin(nωt + φ).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from dmhub.science._lazy import lazy_module

integrate = lazy_module("scipy.integrate")
optimize = lazy_module("scipy.optimize")

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


@dataclass(frozen=True)
class DriveMechanism:
    """One reciprocating drive: m_e ẍ + c_e ẋ + k_e x + k₂ x² + k₃ x³ = F·sin(ωt + φ).

    ``mass_kg`` is the equivalent moving mass (piston/displacer plus spring mass), ``damping_n_s_m``
    mostly the gas compression work, ``stiffness_n_m`` mechanical plus gas spring, ``force_amplitude_n``
    the coil force (0-p) and ``force_phase_rad`` its phase against the common drive.
    """

    mass_kg: float
    damping_n_s_m: float
    stiffness_n_m: float
    force_amplitude_n: float
    force_phase_rad: float = 0.0
    quadratic_stiffness_n_m2: float = 0.0
    cubic_stiffness_n_m3: float = 0.0

    def __post_init__(self) -> None:
        for name in ("mass_kg", "stiffness_n_m"):
            value = float(getattr(self, name))
            if not math.isfinite(value) or value <= 0.0:
                raise ValueError(f"{name}={value!r} must be a finite positive number")
        for name in ("damping_n_s_m", "force_amplitude_n"):
            value = float(getattr(self, name))
            if not math.isfinite(value) or value < 0.0:
                raise ValueError(f"{name}={value!r} must be a finite number >= 0")
        for name in ("force_phase_rad", "quadratic_stiffness_n_m2", "cubic_stiffness_n_m3"):
            if not math.isfinite(float(getattr(self, name))):
                raise ValueError(f"{name} must be finite")

    @property
    def is_linear(self) -> bool:
        return self.quadratic_stiffness_n_m2 == 0.0 and self.cubic_stiffness_n_m3 == 0.0


def opposed_pair(
    nominal: DriveMechanism,
    *,
    delta_mass_kg: float = 0.0,
    delta_damping_n_s_m: float = 0.0,
    delta_stiffness_n_m: float = 0.0,
    delta_force_n: float = 0.0,
    delta_phase_rad: float = 0.0,
) -> tuple[DriveMechanism, DriveMechanism]:
    """Two mechanisms split symmetrically about ``nominal``: a = nominal + Δ/2, b = nominal − Δ/2."""

    def shifted(sign: float) -> DriveMechanism:
        return replace(
            nominal,
            mass_kg=nominal.mass_kg + sign * delta_mass_kg / 2.0,
            damping_n_s_m=nominal.damping_n_s_m + sign * delta_damping_n_s_m / 2.0,
            stiffness_n_m=nominal.stiffness_n_m + sign * delta_stiffness_n_m / 2.0,
            force_amplitude_n=nominal.force_amplitude_n + sign * delta_force_n / 2.0,
            force_phase_rad=nominal.force_phase_rad + sign * delta_phase_rad / 2.0,
        )

    return shifted(+1.0), shifted(-1.0)


def _drive_omega(drive_freq_hz: float) -> float:
    f = float(drive_freq_hz)
    if not math.isfinite(f) or f <= 0.0:
        raise ValueError(f"drive_freq_hz={drive_freq_hz!r} must be positive")
    return 2.0 * math.pi * f


def _linear_displacement(mech: DriveMechanism, omega: float) -> complex:
    """Phasor X of x = Re(X e^{jωt}) for the drive F sin(ωt + φ) = Re(−jF e^{jφ} e^{jωt})."""
    force = (
        -1j * mech.force_amplitude_n * complex(math.cos(mech.force_phase_rad), math.sin(mech.force_phase_rad))
    )
    return force / (mech.stiffness_n_m - mech.mass_kg * omega**2 + 1j * omega * mech.damping_n_s_m)


@dataclass(frozen=True)
class ResidualForce:
    """Residual axial force at the drive frequency of a linear opposed pair (0-p, sine phase)."""

    drive_freq_hz: float
    residual_amplitude_n: float
    residual_phase_rad: float
    base_force_a_n: float
    base_force_b_n: float
    stroke_a_m: float
    stroke_b_m: float
    cancellation_ratio: float


def residual_force(mech_a: DriveMechanism, mech_b: DriveMechanism, drive_freq_hz: float) -> ResidualForce:
    """Closed-form residual force of two opposed linear mechanisms at ω (fig. 10.3.1.2-2).

    F̂_res = ω²·(m_a X_a − m_b X_b), X = F̂/(k − mω² + jωc). ``cancellation_ratio`` = |F̂_res| divided by
    the base force of mechanism a alone. Nonlinear stiffness terms are ignored here (see
    :func:`residual_force_harmonics`).
    """
    omega = _drive_omega(drive_freq_hz)
    xa, xb = _linear_displacement(mech_a, omega), _linear_displacement(mech_b, omega)
    fa, fb = omega**2 * mech_a.mass_kg * xa, omega**2 * mech_b.mass_kg * xb
    res = fa - fb
    return ResidualForce(
        drive_freq_hz=float(drive_freq_hz),
        residual_amplitude_n=abs(res),
        residual_phase_rad=math.atan2(res.imag, res.real) + math.pi / 2.0,
        base_force_a_n=abs(fa),
        base_force_b_n=abs(fb),
        stroke_a_m=abs(xa),
        stroke_b_m=abs(xb),
        cancellation_ratio=abs(res) / abs(fa) if abs(fa) > 0.0 else math.nan,
    )


@dataclass(frozen=True)
class MechanismHarmonics:
    """Periodic steady state of one mechanism: displacement phasors X_n (x = Re Σ X_n e^{jnωt})."""

    displacement_m: ComplexArray
    mean_displacement_m: float
    base_force_n: ComplexArray


@dataclass(frozen=True)
class ResidualHarmonics:
    """Residual force lines at n·f_drive, n = 1 … n_harmonics (0-p, sine phase)."""

    drive_freq_hz: float
    harmonic: NDArray[np.int64]
    freq_hz: FloatArray
    amplitude_n: FloatArray
    phase_rad: FloatArray
    mechanism_a: MechanismHarmonics
    mechanism_b: MechanismHarmonics
    method: str
    n_harmonics: int


def _harmonic_balance(mech: DriveMechanism, omega: float, n_harmonics: int) -> MechanismHarmonics:
    """Alternating frequency–time harmonic balance with x = a0 + Σ a_n cos nτ + b_n sin nτ, τ = ωt."""
    n = n_harmonics
    n_time = 8 * (n + 1)
    tau = 2.0 * math.pi * np.arange(n_time) / n_time
    orders = np.arange(1, n + 1)
    cos_m = np.cos(np.outer(orders, tau))
    sin_m = np.sin(np.outer(orders, tau))
    linear = _linear_displacement(mech, omega)
    scale = max(abs(linear), 1e-30)
    m, c, k = mech.mass_kg, mech.damping_n_s_m, mech.stiffness_n_m
    k2, k3 = mech.quadratic_stiffness_n_m2, mech.cubic_stiffness_n_m3
    drive = mech.force_amplitude_n * np.sin(tau + mech.force_phase_rad)
    force_scale = max(mech.force_amplitude_n, k * scale, 1e-30)

    def residual(z: FloatArray) -> FloatArray:
        a0, a, b = z[0] * scale, z[1 : n + 1] * scale, z[n + 1 :] * scale
        x = a0 + a @ cos_m + b @ sin_m
        xd = omega * ((orders * b) @ cos_m - (orders * a) @ sin_m)
        xdd = -(omega**2) * ((orders**2 * a) @ cos_m + (orders**2 * b) @ sin_m)
        r = (m * xdd + c * xd + k * x + k2 * x**2 + k3 * x**3 - drive) / force_scale
        return np.concatenate([[np.mean(r)], 2.0 * (cos_m @ r) / n_time, 2.0 * (sin_m @ r) / n_time]).astype(
            np.float64
        )

    z0 = np.zeros(2 * n + 1)
    z0[1] = linear.real / scale
    z0[n + 1] = -linear.imag / scale
    solution = optimize.root(residual, z0, method="hybr", options={"xtol": 1e-13})
    if not solution.success or float(np.max(np.abs(residual(solution.x)))) > 1e-9:
        raise ValueError(
            f"harmonic balance did not converge ({solution.message}); the nonlinearity may be too strong "
            "for a periodic response at the drive frequency — try method='time_integration'"
        )
    z = np.asarray(solution.x, dtype=np.float64) * scale
    a, b = z[1 : n + 1], z[n + 1 :]
    displacement = (a - 1j * b).astype(np.complex128)
    return MechanismHarmonics(
        displacement_m=displacement,
        mean_displacement_m=float(z[0]),
        base_force_n=(m * (orders * omega) ** 2 * displacement).astype(np.complex128),
    )


def _time_integration(
    mech: DriveMechanism, omega: float, n_harmonics: int, settle_periods: int | None
) -> MechanismHarmonics:
    """solve_ivp (DOP853) until transients decay, then Fourier coefficients over 4 whole periods."""
    m, c, k = mech.mass_kg, mech.damping_n_s_m, mech.stiffness_n_m
    k2, k3 = mech.quadratic_stiffness_n_m2, mech.cubic_stiffness_n_m3
    if c <= 0.0 and settle_periods is None:
        raise ValueError("an undamped mechanism never settles: give settle_periods explicitly")
    period = 2.0 * math.pi / omega
    if settle_periods is None:
        decay_time = 2.0 * m / c
        settle_periods = math.ceil(30.0 * decay_time / period) + 2
    n_record = 4
    per_period = 16 * (n_harmonics + 1)

    def rhs(t: float, y: FloatArray) -> FloatArray:
        x, v = y
        force = mech.force_amplitude_n * math.sin(omega * t + mech.force_phase_rad)
        return np.array([v, (force - c * v - k * x - k2 * x * x - k3 * x**3) / m])

    start = _linear_displacement(mech, omega)
    y0 = np.array([start.real, -omega * start.imag])  # the linear steady state at t = 0
    t_end = (settle_periods + n_record) * period
    t_eval = settle_periods * period + np.arange(n_record * per_period) * period / per_period
    amp = max(abs(start), 1e-30)
    sol = integrate.solve_ivp(
        rhs,
        (0.0, t_end),
        y0,
        method="DOP853",
        t_eval=t_eval,
        rtol=1e-11,
        atol=[1e-13 * amp, 1e-13 * amp * omega],
    )
    if not sol.success:
        raise ValueError(f"time integration failed: {sol.message}")
    x = sol.y[0]
    spectrum = np.fft.rfft(x) / x.size
    idx = n_record * np.arange(1, n_harmonics + 1)
    displacement = (2.0 * spectrum[idx]).astype(np.complex128)
    orders = np.arange(1, n_harmonics + 1)
    return MechanismHarmonics(
        displacement_m=displacement,
        mean_displacement_m=float(spectrum[0].real),
        base_force_n=(m * (orders * omega) ** 2 * displacement).astype(np.complex128),
    )


def residual_force_harmonics(
    mech_a: DriveMechanism,
    mech_b: DriveMechanism,
    drive_freq_hz: float,
    *,
    n_harmonics: int = 5,
    method: Literal["harmonic_balance", "time_integration"] = "harmonic_balance",
    settle_periods: int | None = None,
) -> ResidualHarmonics:
    """Residual force lines at n·f_drive of two opposed, possibly nonlinear mechanisms.

    Parameters
    ----------
    mech_a, mech_b : DriveMechanism
        The two mechanisms, each described along its own axis (they move in opposite directions).
    drive_freq_hz : float
        Drive frequency [Hz].
    n_harmonics : int
        Highest harmonic kept (harmonic balance truncation; lines reported for n = 1 … n_harmonics).
    method : {"harmonic_balance", "time_integration"}
        AFT harmonic balance solved with ``scipy.optimize.root``, or ``scipy.integrate.solve_ivp`` until
        the transient has decayed (30 time constants 2m/c unless ``settle_periods`` is given) followed by
        an FFT over 4 whole drive periods.
    """
    omega = _drive_omega(drive_freq_hz)
    if int(n_harmonics) != n_harmonics or n_harmonics < 1:
        raise ValueError(f"n_harmonics={n_harmonics} must be a positive integer")
    if method not in ("harmonic_balance", "time_integration"):
        raise ValueError(f"method={method!r} must be 'harmonic_balance' or 'time_integration'")
    n = int(n_harmonics)
    if method == "harmonic_balance":
        ha, hb = _harmonic_balance(mech_a, omega, n), _harmonic_balance(mech_b, omega, n)
    else:
        ha = _time_integration(mech_a, omega, n, settle_periods)
        hb = _time_integration(mech_b, omega, n, settle_periods)
    res = ha.base_force_n - hb.base_force_n
    orders = np.arange(1, n + 1, dtype=np.int64)
    return ResidualHarmonics(
        drive_freq_hz=float(drive_freq_hz),
        harmonic=orders,
        freq_hz=(orders * float(drive_freq_hz)).astype(np.float64),
        amplitude_n=np.abs(res).astype(np.float64),
        phase_rad=(np.angle(res) + math.pi / 2.0).astype(np.float64),
        mechanism_a=ha,
        mechanism_b=hb,
        method=method,
        n_harmonics=n,
    )
