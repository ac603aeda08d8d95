"""Empirical wheel harmonic model that holds near structural modes (manual §10.1, App. V; issue #20).

The empirical model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (App. V, Masterson 1999) assumes that every line
grows as Ω². A wheel's own modes (radial translation ω_r, fixed; rocking whirl ω_f,b(Ω), moving with
speed) multiply every line that passes near them by a second-order gain, so the measured 0-p amplitude of
harmonic i at speed Ω_k is modelled as::

    A_ik = C_i · Ω_k² · Π_m |G_m(h_i·Ω_k, Ω_k)|                                           (1)

with, for a fixed mode (natural frequency f_n, damping ratio ζ, r = f/f_n; eq. V-1/V-2 normalised by the
static stiffness, the rotor force transmitted by the spring only as in eq. V-17)::

    G(f)  = 1 / (1 − r² + 2jζr)                              gain="compliance" (default)
    G(f)  = (1 + 2jζr) / (1 − r² + 2jζr)                     gain="transmissibility" (eq. 10.2.2.2-5)

and for a rocking whirl branch (eq. V-5 for a rotating torque, normalised by k_θ; ω₀ = sqrt(k_θ/I_rr),
ρ = I_zz/I_rr, ω = 2πf, upper sign forward, lower backward)::

    G(ω, Ω) = 1 / (1 − (ω/ω₀)² ± Ω·ρ·ω/ω₀² + 2jζ·ω/ω₀)

whose undamped zero is the branch of eq. V-9, ω_f,b = ±Ω·ρ/2 + sqrt((Ω·ρ/2)² + ω₀²). At Ω = 0 a whirl
branch is the fixed mode at f₀ = ω₀/2π.

Estimator
---------
Given the mode parameters θ, (1) is linear in C_i: with g_ik(θ) = Ω_k²·Π_m|G_m| and one weight s_i per
harmonic, C_i = Σ_k A_ik g_ik / Σ_k g_ik² (least squares through the origin; with no mode g = Ω² and this
is exactly C_i = Σ A_ik Ω_k² / Σ Ω_k⁴, the fit of :func:`dmhub.science.dynamics.wheel.fit_harmonic_model`).
The mode parameters (log f_n, log ζ, and log ρ for a whirl branch) are found by variable projection:
``scipy.optimize.least_squares`` minimises Σ_ik ((A_ik − C_i(θ)·g_ik(θ))/s_i)² over θ only, started from
the best point of a grid in (f_n, ζ) around the detected amplification (the cost is multi-modal in f_n
when the speed steps are coarse against the resonance width). The weights are two-pass: s_i = rms(A_i)
first (harmonics of different size count alike), then the rms residual of harmonic i of that pass (each
harmonic weighted by its own noise level, so the reduced χ² is ≈ 1 and a harmonic that does not follow
the model loses its weight).

Uncertainty: the covariance of all parameters (C_i, θ) is s²·(JᵀJ)⁻¹ with J the Jacobian of the
weighted residuals at the solution (analytic in C_i, central differences in θ) and s² = RSS/(N − p)
(N points, p parameters); standard uncertainties are the square roots of its diagonal (f_n and ζ through
their logarithms: u(f) = f·u(log f)). They are the linearised uncertainties of the noise actually seen —
a model error (a mode of another shape) is not in them.

Detection
---------
With the robust start C_i⁰ = median_k(A_ik/Ω_k²), the ratio R_ik = A_ik/(C_i⁰·Ω_k²) is the measured
amplification of harmonic i at f_ik = h_i·Ω_k/2π. A mode is proposed at the frequency of the largest
R_ik when it exceeds ``detection_ratio``; after fitting it the ratio is recomputed against the fitted
model and the search repeats (up to ``max_modes``). A proposed mode is kept only when it lowers the
weighted cost by at least ``min_cost_reduction``. For a fixed mode the harmonics of different order peak
at the same frequency; for each detected fixed mode the two whirl branches (with ρ from
``whirl_inertia_ratios``) are tried as well and chosen when they fit clearly better (cost lower by the
same factor) — a ridge that moves with speed.

Flags
-----
A harmonic is flagged when its amplitudes do not follow (1): its relative rms residual
sqrt(Σ(A − Ĉg)²/ΣA²) exceeds ``flag_relative_residual`` (default 0.10), or its speed exponent n in
A/Π|G| ∝ Ω^n (least squares in log–log) differs from 2 by more than max(``flag_exponent_tolerance``,
3·u(n)). Flagged harmonics do not take part in the mode fit; their C_i is still reported (the fit of
(1) with the final modes).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_module

optimize = lazy_module("scipy.optimize")

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

GainKind = Literal["compliance", "transmissibility"]

MAX_DETECTED_DAMPING = 0.3
"""A detected mode whose fitted damping ratio exceeds this is dropped (and the fit redone without it): no
wheel or table mode is damped like that, and such a 'mode' only bends the fit to the noise."""
ModeKind = Literal["fixed", "forward_whirl", "backward_whirl"]
MODE_KINDS: tuple[str, ...] = ("fixed", "forward_whirl", "backward_whirl")
GAIN_KINDS: tuple[str, ...] = ("compliance", "transmissibility")

_DAMPING_BOUNDS = (1e-4, 0.7)
_RATIO_BOUNDS = (1e-2, 10.0)
_FD_STEP = 1e-6  # relative step of the central differences in log parameters


# ---------------------------------------------------------------------------------------------------
# modes
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ModeStart:
    """A structural mode to fit, with start values.

    ``freq_hz`` is f_n for a fixed mode and f₀ = ω₀/2π (the rocking frequency at rest) for a whirl
    branch; ``inertia_ratio`` ρ = I_zz/I_rr is for whirl branches only (default 1.0), held at its value
    when ``fix_inertia_ratio``.
    """

    kind: ModeKind = "fixed"
    freq_hz: float = 100.0
    damping_ratio: float = 0.03
    inertia_ratio: float | None = None
    fix_inertia_ratio: bool = False

    def __post_init__(self) -> None:
        if self.kind not in MODE_KINDS:
            raise ValueError(f"kind={self.kind!r} must be one of {MODE_KINDS}")
        if not math.isfinite(self.freq_hz) or self.freq_hz <= 0.0:
            raise ValueError(f"freq_hz={self.freq_hz!r} must be a finite positive number")
        lo, hi = _DAMPING_BOUNDS
        if not math.isfinite(self.damping_ratio) or not lo <= self.damping_ratio <= hi:
            raise ValueError(f"damping_ratio={self.damping_ratio!r} must be in [{lo}, {hi}]")
        if self.kind == "fixed":
            if self.inertia_ratio is not None:
                raise ValueError("inertia_ratio applies to whirl modes only")
        else:
            ratio = 1.0 if self.inertia_ratio is None else float(self.inertia_ratio)
            if not math.isfinite(ratio) or not _RATIO_BOUNDS[0] <= ratio <= _RATIO_BOUNDS[1]:
                raise ValueError(f"inertia_ratio={self.inertia_ratio!r} must be in {_RATIO_BOUNDS}")
            object.__setattr__(self, "inertia_ratio", ratio)

    @property
    def n_free(self) -> int:
        return 2 if self.kind == "fixed" or self.fix_inertia_ratio else 3


def natural_frequency_hz(
    kind: str, freq_hz: float, inertia_ratio: float | None, speed_rad_s: ArrayLike
) -> FloatArray:
    """Undamped natural frequency [Hz] of a mode at wheel speed(s) Ω [rad/s] (eq. V-9 for whirl)."""
    speed = np.asarray(speed_rad_s, dtype=np.float64)
    if kind == "fixed":
        return np.full(speed.shape, float(freq_hz))
    rho = 1.0 if inertia_ratio is None else float(inertia_ratio)
    w0 = 2.0 * math.pi * float(freq_hz)
    half = speed * rho / 2.0
    root = np.sqrt(half**2 + w0**2)
    omega = root + half if kind == "forward_whirl" else root - half
    return np.asarray(omega / (2.0 * math.pi), dtype=np.float64)


def mode_gain(
    kind: str,
    freq_hz: float,
    damping_ratio: float,
    inertia_ratio: float | None,
    line_freq_hz: ArrayLike,
    speed_rad_s: ArrayLike,
    *,
    gain: GainKind = "compliance",
) -> FloatArray:
    """|G| of one mode for lines at ``line_freq_hz`` [Hz] and wheel speeds ``speed_rad_s`` (broadcast).

    Fixed: |1/(1 − r² + 2jζr)| (``"compliance"``) or |(1 + 2jζr)/(1 − r² + 2jζr)|
    (``"transmissibility"``, eq. 10.2.2.2-5), r = f/f_n. Whirl: |1/(1 − (ω/ω₀)² ± Ωρω/ω₀² + 2jζω/ω₀)|
    (eq. V-5 normalised by k_θ; the numerator is that of ``gain``).
    """
    f = np.asarray(line_freq_hz, dtype=np.float64)
    speed = np.asarray(speed_rad_s, dtype=np.float64)
    r = f / float(freq_hz)
    zeta = float(damping_ratio)
    if kind == "fixed":
        real = 1.0 - r**2
    else:
        rho = 1.0 if inertia_ratio is None else float(inertia_ratio)
        w0 = 2.0 * math.pi * float(freq_hz)
        gyro = speed * rho * (2.0 * math.pi * f) / w0**2
        real = 1.0 - r**2 + (gyro if kind == "forward_whirl" else -gyro)
    denominator = np.hypot(real, 2.0 * zeta * r)
    numerator = np.hypot(1.0, 2.0 * zeta * r) if gain == "transmissibility" else 1.0
    return np.asarray(numerator / denominator, dtype=np.float64)


@dataclass(frozen=True)
class FittedMode:
    """One fitted structural mode with standard uncertainties (``nan`` where not estimable).

    ``freq_hz`` is f_n (fixed) or f₀ = ω₀/2π at rest (whirl); :meth:`natural_freq_hz` gives the branch
    against speed (eq. V-9).
    """

    kind: str
    freq_hz: float
    freq_standard_uncertainty_hz: float
    damping_ratio: float
    damping_standard_uncertainty: float
    inertia_ratio: float | None
    inertia_ratio_standard_uncertainty: float | None
    gain: str
    detected: bool

    def natural_freq_hz(self, speed_rad_s: ArrayLike) -> FloatArray:
        """The mode's natural frequency [Hz] at wheel speed(s) Ω [rad/s]."""
        return natural_frequency_hz(self.kind, self.freq_hz, self.inertia_ratio, speed_rad_s)

    def gain_at(self, line_freq_hz: ArrayLike, speed_rad_s: ArrayLike) -> FloatArray:
        """|G| of this mode at line frequencies [Hz] and speeds [rad/s]."""
        return mode_gain(
            self.kind,
            self.freq_hz,
            self.damping_ratio,
            self.inertia_ratio,
            line_freq_hz,
            speed_rad_s,
            gain="transmissibility" if self.gain == "transmissibility" else "compliance",
        )


@dataclass(frozen=True)
class HarmonicModeFit:
    """One harmonic of the joint fit: C_i [unit/(rad/s)²] with its standard uncertainty, residual, flag.

    ``measured_amplification`` = A_ik/(C_i·Ω_k²) is the measured ratio plotted against the fitted
    Π|G| (``model_amplification``) in the amplification figure.
    """

    h: float
    coefficient: float
    coefficient_standard_uncertainty: float
    relative_residual: float
    speed_exponent: float
    speed_exponent_standard_uncertainty: float
    flagged: bool
    flag_reason: str
    speed_rad_s: FloatArray
    line_freq_hz: FloatArray
    amplitude: FloatArray
    model_amplitude: FloatArray
    measured_amplification: FloatArray
    model_amplification: FloatArray


@dataclass(frozen=True)
class HarmonicModesFit:
    """Result of :func:`fit_harmonics_with_modes`."""

    harmonics: tuple[HarmonicModeFit, ...]
    modes: tuple[FittedMode, ...]
    gain: str
    relative_residual: float
    reduced_chi_square: float
    n_points: int
    n_parameters: int
    detection_ratio: float
    max_modes: int
    flag_relative_residual: float
    flag_exponent_tolerance: float
    detected_peak_freq_hz: tuple[float, ...]

    def amplification(self, line_freq_hz: ArrayLike, speed_rad_s: ArrayLike) -> FloatArray:
        """Π_m |G_m| of the fitted modes at line frequencies [Hz] and speeds [rad/s] (broadcast)."""
        f, s = np.broadcast_arrays(np.asarray(line_freq_hz, float), np.asarray(speed_rad_s, float))
        out = np.ones(f.shape)
        for mode in self.modes:
            out = out * mode.gain_at(f, s)
        return np.asarray(out, dtype=np.float64)


# ---------------------------------------------------------------------------------------------------
# the projected least-squares problem
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Problem:
    h: FloatArray  # (n_h,)
    speed: FloatArray  # (n_s,)
    amplitude: FloatArray  # (n_h, n_s), 0 where not measured
    mask: BoolArray  # (n_h, n_s) measured
    line_freq: FloatArray  # (n_h, n_s) [Hz]
    gain: GainKind


def _unpack(starts: Sequence[ModeStart], theta: FloatArray) -> list[tuple[str, float, float, float | None]]:
    out: list[tuple[str, float, float, float | None]] = []
    j = 0
    for start in starts:
        f, z = math.exp(theta[j]), math.exp(theta[j + 1])
        j += 2
        rho: float | None = None
        if start.kind != "fixed":
            if start.fix_inertia_ratio:
                rho = start.inertia_ratio
            else:
                rho = math.exp(theta[j])
                j += 1
        out.append((start.kind, f, z, rho))
    return out


def _pack(starts: Sequence[ModeStart]) -> FloatArray:
    values: list[float] = []
    for start in starts:
        values += [math.log(start.freq_hz), math.log(start.damping_ratio)]
        if start.kind != "fixed" and not start.fix_inertia_ratio:
            values.append(math.log(float(start.inertia_ratio or 1.0)))
    return np.asarray(values, dtype=np.float64)


def _bounds(starts: Sequence[ModeStart], f_lo: float, f_hi: float) -> tuple[FloatArray, FloatArray]:
    lo: list[float] = []
    hi: list[float] = []
    for start in starts:
        lo += [math.log(f_lo), math.log(_DAMPING_BOUNDS[0])]
        hi += [math.log(f_hi), math.log(_DAMPING_BOUNDS[1])]
        if start.kind != "fixed" and not start.fix_inertia_ratio:
            lo.append(math.log(_RATIO_BOUNDS[0]))
            hi.append(math.log(_RATIO_BOUNDS[1]))
    return np.asarray(lo), np.asarray(hi)


def _basis(problem: _Problem, starts: Sequence[ModeStart], theta: FloatArray) -> FloatArray:
    """g_ik = Ω_k²·Π_m |G_m(h_i Ω_k, Ω_k)|, zero where not measured."""
    g = np.broadcast_to(problem.speed**2, problem.amplitude.shape).copy()
    for kind, f, z, rho in _unpack(starts, theta):
        g *= mode_gain(kind, f, z, rho, problem.line_freq, problem.speed[np.newaxis, :], gain=problem.gain)
    return np.where(problem.mask, g, 0.0)


def _project(problem: _Problem, g: FloatArray, sigma: FloatArray) -> FloatArray:
    """C_i = Σ_k w_ik A_ik g_ik / Σ_k w_ik g_ik², w = 1/σ² (the linear part of the variable projection).

    σ_ik = s_i·a_ik is constant along a harmonic when there is no mode (a_ik = 1), where this is the
    plain C_i = Σ A_ik Ω_k² / Σ Ω_k⁴.
    """
    w = np.where(problem.mask, 1.0 / sigma**2, 0.0)
    num = np.sum(w * problem.amplitude * g, axis=1)
    den = np.sum(w * g * g, axis=1)
    return np.where(den > 0.0, num / np.where(den > 0.0, den, 1.0), 0.0)


def _residual(
    problem: _Problem, starts: Sequence[ModeStart], theta: FloatArray, scale: FloatArray, use: BoolArray
) -> FloatArray:
    g = _basis(problem, starts, theta)
    c = _project(problem, g, scale)
    r = (problem.amplitude - c[:, np.newaxis] * g) / scale
    return np.asarray(r[problem.mask & use[:, np.newaxis]], dtype=np.float64)


def _cost(
    problem: _Problem, starts: Sequence[ModeStart], theta: FloatArray, scale: FloatArray, use: BoolArray
) -> float:
    r = _residual(problem, starts, theta, scale, use)
    return float(r @ r)


def _solve(
    problem: _Problem,
    starts: Sequence[ModeStart],
    theta0: FloatArray,
    scale: FloatArray,
    use: BoolArray,
    f_range: tuple[float, float],
) -> tuple[FloatArray, float]:
    if theta0.size == 0:
        return theta0, _cost(problem, starts, theta0, scale, use)
    lo, hi = _bounds(starts, *f_range)
    x0 = np.clip(theta0, lo + 1e-9, hi - 1e-9)
    solution = optimize.least_squares(
        lambda th: _residual(problem, starts, th, scale, use),
        x0,
        bounds=(lo, hi),
        method="trf",
        x_scale=1.0,
        xtol=1e-12,
        ftol=1e-12,
        gtol=1e-12,
        max_nfev=2000,
    )
    theta = np.asarray(solution.x, dtype=np.float64)
    return theta, _cost(problem, starts, theta, scale, use)


def _grid_start(
    problem: _Problem,
    fixed: Sequence[ModeStart],
    fixed_theta: FloatArray,
    candidate: ModeStart,
    f_center: float,
    scale: FloatArray,
    use: BoolArray,
    f_range: tuple[float, float],
) -> tuple[FloatArray, float]:
    """Best (f, ζ) of a grid for the new mode (others held), then all parameters refined together."""
    starts = [*fixed, candidate]
    extra = (
        []
        if candidate.kind == "fixed" or candidate.fix_inertia_ratio
        else [math.log(float(candidate.inertia_ratio or 1.0))]
    )
    f_lo = max(f_range[0], f_center / 1.6)
    f_hi = min(f_range[1], f_center * 1.6)
    best: list[tuple[float, FloatArray]] = []
    for f in np.geomspace(f_lo, f_hi, 241):
        for z in (0.003, 0.01, 0.02, 0.04, 0.08, 0.15, 0.3):
            theta = np.concatenate([fixed_theta, [math.log(f), math.log(z)], extra])
            best.append((_cost(problem, starts, theta, scale, use), theta))
    best.sort(key=lambda item: item[0])
    results = [_solve(problem, starts, theta, scale, use, f_range) for _, theta in best[:4]]
    theta, cost = min(results, key=lambda item: item[1])
    return theta, cost


def _covariance(
    problem: _Problem, starts: Sequence[ModeStart], theta: FloatArray, scale: FloatArray, use: BoolArray
) -> tuple[FloatArray, float, int, int]:
    """s²·(JᵀJ)⁻¹ over (C_used…, θ) of the full (not projected) weighted residuals; also s², N, p."""
    used = np.flatnonzero(use)
    mask = problem.mask[used]
    g = _basis(problem, starts, theta)[used]
    c = _project(problem, _basis(problem, starts, theta), scale)[used]
    sc = scale[used]
    n_points = int(np.count_nonzero(mask))
    columns: list[FloatArray] = []
    for i in range(used.size):
        col = np.zeros(g.shape)
        col[i] = -g[i] / sc[i]
        columns.append(col[mask])
    for j in range(theta.size):
        step = _FD_STEP * max(1.0, abs(float(theta[j])))
        up, down = theta.copy(), theta.copy()
        up[j] += step
        down[j] -= step
        dg = (_basis(problem, starts, up)[used] - _basis(problem, starts, down)[used]) / (2.0 * step)
        columns.append((-c[:, np.newaxis] * dg / sc)[mask])
    jac = np.column_stack(columns) if columns else np.zeros((n_points, 0))
    residual = ((problem.amplitude[used] - c[:, np.newaxis] * g) / sc)[mask]
    n_par = jac.shape[1]
    dof = max(n_points - n_par, 1)
    s2 = float(residual @ residual) / dof
    # columns normalised before the inversion: C and θ columns differ by many orders of magnitude
    norms = np.sqrt(np.sum(jac * jac, axis=0))
    norms = np.where(norms > 0.0, norms, 1.0)
    scaled = jac / norms
    cov = np.linalg.pinv(scaled.T @ scaled) / np.outer(norms, norms) * s2
    return np.asarray(cov, dtype=np.float64), s2, n_points, n_par


# ---------------------------------------------------------------------------------------------------
# public function
# ---------------------------------------------------------------------------------------------------


def _float_2d(name: str, values: ArrayLike, shape: tuple[int, int]) -> FloatArray:
    array = np.asarray(values, dtype=np.float64)
    if array.ndim == 1 and shape[0] == 1:
        array = array[np.newaxis, :]
    if array.shape != shape:
        raise ValueError(f"{name} has shape {array.shape}, expected (n_harmonic, n_speed) = {shape}")
    if np.any(np.isinf(array)) or np.any(array[np.isfinite(array)] < 0.0):
        raise ValueError(f"{name} must be >= 0 (NaN marks a speed where the line was not measured)")
    return array


def _speed_exponent(speed: FloatArray, amp: FloatArray) -> tuple[float, float]:
    """n and u(n) of log A = log C + n log Ω (ordinary least squares in log–log)."""
    good = amp > 0.0
    if np.count_nonzero(good) < 3:
        return math.nan, math.nan
    x = np.log(speed[good])
    y = np.log(amp[good])
    xm = x - x.mean()
    sxx = float(xm @ xm)
    if sxx <= 0.0:
        return math.nan, math.nan
    slope = float(xm @ (y - y.mean())) / sxx
    resid = y - y.mean() - slope * xm
    dof = x.size - 2
    u = math.sqrt(float(resid @ resid) / dof / sxx) if dof > 0 else math.nan
    return slope, u


def fit_harmonics_with_modes(
    speed_rad_s: ArrayLike,
    h: ArrayLike,
    amplitude: ArrayLike,
    *,
    modes: Sequence[ModeStart] | None = None,
    max_modes: int = 2,
    gain: GainKind = "compliance",
    detection_ratio: float = 1.5,
    min_cost_reduction: float = 0.5,
    whirl_inertia_ratios: Sequence[float] = (),
    flag_relative_residual: float = 0.10,
    flag_exponent_tolerance: float = 0.25,
    _detected: bool = False,
) -> HarmonicModesFit:
    """Fit C_i of A_ik = C_i·Ω_k²·Π_m|G_m(h_iΩ_k)| jointly with the structural modes (module docstring).

    Parameters
    ----------
    speed_rad_s : array_like, shape (n_speed,)
        Wheel speed Ω_k of each constant-speed run [rad/s], > 0.
    h : array_like, shape (n_harmonic,)
        Harmonic numbers h_i (line frequency h_i·Ω/2π), > 0.
    amplitude : array_like, shape (n_harmonic, n_speed)
        Measured 0-p line amplitudes A_ik [N or N m]; NaN where harmonic i was not measured at speed k.
    modes : sequence of ModeStart, optional
        Modes to fit from the given start values (no detection). ``None`` (default): detect up to
        ``max_modes`` from the data; ``()``: no mode, C_i = Σ A_ik Ω_k² / Σ Ω_k⁴.
    max_modes : int
        Most modes the detection proposes.
    gain : {"compliance", "transmissibility"}
        Shape of a mode's gain (module docstring).
    detection_ratio : float
        Smallest measured amplification A/(C⁰Ω²) that proposes a mode (> 1).
    min_cost_reduction : float
        A detected mode (or the whirl alternative to a fixed one) is kept only if it multiplies the
        weighted cost by less than this factor.
    whirl_inertia_ratios : sequence of float
        Start values of ρ = I_zz/I_rr tried as whirl alternatives of each detected mode (none: fixed only).
    flag_relative_residual, flag_exponent_tolerance : float
        Flag thresholds (module docstring).

    Returns
    -------
    HarmonicModesFit
        Per harmonic C_i [unit/(rad/s)², kg m or kg m²] and its standard uncertainty, residual, speed
        exponent and flag; per mode f_n [Hz] and ζ with standard uncertainties.
    """
    speed = np.asarray(speed_rad_s, dtype=np.float64).reshape(-1)
    if speed.size < 2 or not np.all(np.isfinite(speed)) or np.any(speed <= 0.0):
        raise ValueError("speed_rad_s needs at least 2 finite positive speeds")
    harmonics = np.asarray(h, dtype=np.float64).reshape(-1)
    if harmonics.size < 1 or not np.all(np.isfinite(harmonics)) or np.any(harmonics <= 0.0):
        raise ValueError("h needs at least one finite positive harmonic number")
    amp = _float_2d("amplitude", amplitude, (harmonics.size, speed.size))
    if gain not in GAIN_KINDS:
        raise ValueError(f"gain={gain!r} must be one of {GAIN_KINDS}")
    if int(max_modes) != max_modes or max_modes < 0:
        raise ValueError(f"max_modes={max_modes!r} must be an integer >= 0")
    if not math.isfinite(detection_ratio) or detection_ratio <= 1.0:
        raise ValueError(f"detection_ratio={detection_ratio!r} must be > 1")
    if not 0.0 < min_cost_reduction <= 1.0:
        raise ValueError(f"min_cost_reduction={min_cost_reduction!r} must be in (0, 1]")
    if flag_relative_residual <= 0.0 or flag_exponent_tolerance <= 0.0:
        raise ValueError("flag thresholds must be positive")
    mask = np.isfinite(amp)
    if np.any(np.count_nonzero(mask, axis=1) < 1):
        raise ValueError("every harmonic needs at least one measured amplitude")
    line_freq = np.outer(harmonics, speed) / (2.0 * math.pi)
    problem = _Problem(harmonics, speed, np.where(mask, amp, 0.0), mask, line_freq, gain)
    f_range = (float(np.min(line_freq)) / 3.0, float(np.max(line_freq)) * 3.0)
    rms = np.sqrt(np.sum(problem.amplitude**2, axis=1) / np.count_nonzero(mask, axis=1))
    scale = np.broadcast_to(np.where(rms > 0.0, rms, 1.0)[:, np.newaxis], amp.shape).copy()
    use = np.ones(harmonics.size, dtype=np.bool_)

    starts: list[ModeStart] = []
    theta = np.empty(0)
    peaks: list[float] = []
    if modes is not None:
        starts = list(modes)
        for i, m in enumerate(starts):
            if not isinstance(m, ModeStart):
                raise ValueError(f"modes[{i}] must be a ModeStart")
        theta, _ = _solve(problem, starts, _pack(starts), scale, use, f_range)
    else:
        starts, theta, peaks = _detect(
            problem, scale, use, f_range, max_modes, detection_ratio, min_cost_reduction, whirl_inertia_ratios
        )

    # re-weighting: each harmonic by its own noise level (a harmonic that does not follow the model
    # loses its weight softly), then the flagged ones are left out of the mode fit and the flags redone
    for _ in range(4):
        scale = _noise_scale(problem, starts, theta, scale)
        if starts:
            theta, _ = _solve(problem, starts, theta, scale, use, f_range)
    for _ in range(2):
        flags = _flags(problem, starts, theta, scale, flag_relative_residual, flag_exponent_tolerance)
        use = np.array([not f for f, _ in flags], dtype=np.bool_)
        if not np.any(use):
            use = np.ones(harmonics.size, dtype=np.bool_)
        if starts:
            theta, _ = _solve(problem, starts, theta, scale, use, f_range)
        scale = _noise_scale(problem, starts, theta, scale)
    flags = _flags(problem, starts, theta, scale, flag_relative_residual, flag_exponent_tolerance)
    if modes is None and starts:
        # a detected mode the fit drove out of physical reach (a damping no wheel structure has, or a
        # frequency outside the lines' range) explains nothing but the noise: fit again without it
        plausible = [
            ModeStart(kind, f, z, inertia_ratio=rho)  # type: ignore[arg-type]
            for kind, f, z, rho in _unpack(starts, theta)
            if z <= MAX_DETECTED_DAMPING and f_range[0] < f < f_range[1]
        ]
        if len(plausible) < len(starts):
            return fit_harmonics_with_modes(
                speed,
                harmonics,
                amp,
                modes=plausible,
                gain=gain,
                flag_relative_residual=flag_relative_residual,
                flag_exponent_tolerance=flag_exponent_tolerance,
                _detected=True,
            )
    cov, s2, n_points, n_par = _covariance(problem, starts, theta, scale, use)
    used = np.flatnonzero(use)
    g = _basis(problem, starts, theta)
    c = _project(problem, g, scale)
    unpacked = _unpack(starts, theta)

    # θ uncertainties (log parameters) sit after the C of the used harmonics
    var_theta = np.diag(cov)[used.size :]
    fitted_modes: list[FittedMode] = []
    j = 0
    for start, (kind, f, z, rho) in zip(starts, unpacked, strict=True):
        u_f = f * math.sqrt(max(float(var_theta[j]), 0.0))
        u_z = z * math.sqrt(max(float(var_theta[j + 1]), 0.0))
        j += 2
        u_rho: float | None = None
        if kind != "fixed":
            if start.fix_inertia_ratio:
                u_rho = 0.0
            else:
                assert rho is not None
                u_rho = rho * math.sqrt(max(float(var_theta[j]), 0.0))
                j += 1
        fitted_modes.append(FittedMode(kind, f, u_f, z, u_z, rho, u_rho, gain, modes is None or _detected))

    amplification = g / np.where(mask, speed**2, 1.0)
    results: list[HarmonicModeFit] = []
    for i in range(harmonics.size):
        m = mask[i]
        if use[i]:
            u_c = math.sqrt(
                max(float(cov[int(np.searchsorted(used, i)), int(np.searchsorted(used, i))]), 0.0)
            )
        else:  # a flagged harmonic: its own through-origin uncertainty given the modes
            resid = problem.amplitude[i, m] - c[i] * g[i, m]
            n_i = int(np.count_nonzero(m))
            sgg = float(g[i, m] @ g[i, m])
            u_c = math.sqrt(float(resid @ resid) / (n_i - 1) / sgg) if n_i > 1 and sgg > 0 else math.nan
        model_amp = c[i] * g[i, m]
        a = problem.amplitude[i, m]
        flagged, reason = flags[i]
        total = float(np.sqrt(np.sum(a**2)))
        rel = float(np.sqrt(np.sum((a - model_amp) ** 2))) / total if total > 0 else math.nan
        exponent, u_exponent = _speed_exponent(speed[m], a / amplification[i, m])
        c_i = float(c[i])
        results.append(
            HarmonicModeFit(
                h=float(harmonics[i]),
                coefficient=c_i,
                coefficient_standard_uncertainty=u_c,
                relative_residual=rel,
                speed_exponent=exponent,
                speed_exponent_standard_uncertainty=u_exponent,
                flagged=flagged,
                flag_reason=reason,
                speed_rad_s=speed[m].copy(),
                line_freq_hz=line_freq[i, m].copy(),
                amplitude=a.copy(),
                model_amplitude=np.asarray(model_amp, dtype=np.float64),
                measured_amplification=np.asarray(
                    a / (c_i * speed[m] ** 2) if c_i > 0 else np.full(a.size, np.nan)
                ),
                model_amplification=np.asarray(amplification[i, m], dtype=np.float64),
            )
        )
    a_used = problem.amplitude[use][mask[use]]
    r_used = (problem.amplitude - c[:, np.newaxis] * g)[use][mask[use]]
    overall = (
        float(np.sqrt(r_used @ r_used / (a_used @ a_used)))
        if a_used.size and a_used @ a_used > 0
        else math.nan
    )
    return HarmonicModesFit(
        harmonics=tuple(results),
        modes=tuple(fitted_modes),
        gain=gain,
        relative_residual=overall,
        reduced_chi_square=s2,
        n_points=n_points,
        n_parameters=n_par,
        detection_ratio=float(detection_ratio),
        max_modes=int(max_modes),
        flag_relative_residual=float(flag_relative_residual),
        flag_exponent_tolerance=float(flag_exponent_tolerance),
        detected_peak_freq_hz=tuple(peaks),
    )


def _noise_scale(
    problem: _Problem, starts: Sequence[ModeStart], theta: FloatArray, previous: FloatArray
) -> FloatArray:
    """σ_ik = s_i·a_ik: the rms of harmonic i's residual with the amplification a_ik = Π|G| divided out
    (n/(n − 1) corrected, floored at 1e-6 of the harmonic's rms) times a_ik. Near a mode the amplitude
    and its scatter grow together, so the amplified points do not dominate the fit; without a mode
    σ is constant along a harmonic."""
    g = _basis(problem, starts, theta)
    amplification = np.where(problem.mask, g / problem.speed**2, 1.0)
    c = _project(problem, g, previous)
    r = np.where(problem.mask, (problem.amplitude - c[:, np.newaxis] * g) / amplification, 0.0)
    n = np.count_nonzero(problem.mask, axis=1)
    rms = np.sqrt(np.sum(problem.amplitude**2, axis=1) / n)
    noise = np.sqrt(np.sum(r**2, axis=1) / np.maximum(n - 1, 1))
    floor = 1e-6 * np.where(rms > 0.0, rms, 1.0)
    s = np.maximum(noise, floor)[:, np.newaxis] * amplification
    out = np.where((n > 1)[:, np.newaxis], s, previous)
    return np.asarray(out, dtype=np.float64)


def _flags(
    problem: _Problem,
    starts: Sequence[ModeStart],
    theta: FloatArray,
    sigma: FloatArray,
    max_rel: float,
    exp_tol: float,
) -> list[tuple[bool, str]]:
    g = _basis(problem, starts, theta)
    c = _project(problem, g, sigma)
    out: list[tuple[bool, str]] = []
    for i in range(problem.h.size):
        m = problem.mask[i]
        a = problem.amplitude[i, m]
        total = float(np.sqrt(np.sum(a**2)))
        rel = float(np.sqrt(np.sum((a - c[i] * g[i, m]) ** 2))) / total if total > 0 else 0.0
        amplification = g[i, m] / problem.speed[m] ** 2
        n, u_n = _speed_exponent(problem.speed[m], a / amplification)
        reasons: list[str] = []
        if rel > max_rel:
            reasons.append(f"relative residual {rel:.3g} > {max_rel:g}")
        if math.isfinite(n) and abs(n - 2.0) > max(exp_tol, 3.0 * (u_n if math.isfinite(u_n) else 0.0)):
            reasons.append(f"amplitude grows as Ω^{n:.3g}, not Ω²")
        out.append((bool(reasons), "; ".join(reasons)))
    return out


def _detect(
    problem: _Problem,
    scale: FloatArray,
    use: BoolArray,
    f_range: tuple[float, float],
    max_modes: int,
    detection_ratio: float,
    min_cost_reduction: float,
    whirl_ratios: Sequence[float],
) -> tuple[list[ModeStart], FloatArray, list[float]]:
    """Propose modes where the measured amplification peaks; keep those that lower the cost enough."""
    starts: list[ModeStart] = []
    theta = np.empty(0)
    cost = _cost(problem, starts, theta, scale, use)
    peaks: list[float] = []
    omega2 = problem.speed**2
    for _ in range(int(max_modes)):
        g = _basis(problem, starts, theta) / omega2  # current amplification model
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio_raw = np.where(problem.mask & (g > 0), problem.amplitude / (omega2 * g), np.nan)
        c0 = np.nanmedian(ratio_raw, axis=1)
        ratio = ratio_raw / np.where(c0 > 0, c0, np.nan)[:, np.newaxis]
        if not np.any(np.isfinite(ratio)):
            break
        flat = int(np.nanargmax(ratio))
        peak = float(ratio.flat[flat])
        if peak < detection_ratio:
            break
        f_peak = float(problem.line_freq.flat[flat])
        candidates: list[ModeStart] = [ModeStart("fixed", f_peak, 0.03)]
        best_theta, best_cost = _grid_start(
            problem, starts, theta, candidates[0], f_peak, scale, use, f_range
        )
        best_start = candidates[0]
        speed_at_peak = float(problem.speed[flat % problem.speed.size])
        for rho in whirl_ratios:
            for kind in ("forward_whirl", "backward_whirl"):
                # f₀ such that the branch passes through the peak at its speed: ω₀² = ω(ω ∓ Ωρ)
                w = 2.0 * math.pi * f_peak
                w0_sq = (
                    w * (w - speed_at_peak * rho)
                    if kind == "forward_whirl"
                    else w * (w + speed_at_peak * rho)
                )
                if w0_sq <= 0.0:
                    continue
                cand = ModeStart(kind, math.sqrt(w0_sq) / (2.0 * math.pi), 0.03, inertia_ratio=float(rho))
                th, co = _grid_start(problem, starts, theta, cand, cand.freq_hz, scale, use, f_range)
                if co < min_cost_reduction * best_cost:
                    best_theta, best_cost, best_start = th, co, cand
        if best_cost >= min_cost_reduction * cost:
            break
        starts.append(best_start)
        theta, cost = best_theta, best_cost
        peaks.append(f_peak)
    return starts, theta, peaks
