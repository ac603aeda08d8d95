"""IRU (mechanical gyro) shock isolator and gyro-line sums (manual §10.2.2.2).

The gyro's rotor-imbalance line (100–200 Hz, ~155 Hz for the Hinode IRU, §10.2.3.1) reaches the IRU
housing through the shock isolator, a spring–mass–damper system (fig. 10.2.2.2-2) with the force
transmissibility (eq. 10.2.2.2-5; the OCR lost the 2ζ of the numerator)::

    T(ω) = sqrt((1 + (2ζr)²) / ((1 − r²)² + (2ζr)²)),   r = ω/ω_n,
    ω_n = sqrt(k/m) (10.2.2.2-6),   ζ = c/(2·sqrt(km)) (10.2.2.2-8),

the modulus of the complex ratio T(jω) = (k + jωc)/(k − mω² + jωc) = (1 + 2jζr)/(1 − r² + 2jζr).

Resonance peak. The manual's eq. 10.2.2.2-7, ω_p = ω_n·sqrt(1 − 2ζ²), is the peak of the displacement
(compliance) response |1/(1 − r² + 2jζr)|, not of T. Setting d(T²)/d(r²) = 0 gives
4ζ²r⁴ + 2r² − 2 = 0, so the transmissibility peaks at::

    r_p² = (sqrt(1 + 8ζ²) − 1) / (4ζ²) = 1 − 2ζ² + 8ζ⁴ − …

i.e. below ω_n but above ω_n·sqrt(1 − 2ζ²), and T_max = T(r_p). Both are reported
(:func:`isolator_parameters`); for ζ = 0.1 they differ by 0.04 % (r_p = 0.99033 against
sqrt(1 − 2ζ²) = 0.98995), for ζ = 0.3 by 2.7 % (0.93018 against 0.90554) — use the true peak when ζ is
identified from a measured maximum. The manual also defines ω_n by a −90° phase between input and base
force; for T(jω) the phase at ω_n is −atan(1/(2ζ)), −90° only as ζ → 0 (it is the displacement that lags
by exactly 90° at ω_n).

Several gyros. Each gyro's imbalance force is a vector of amplitude A_i rotating at its spin frequency in
the plane normal to its spin axis. Gyros at slightly different speeds beat: along one axis the envelope
of Σ A_i cos(ω_i t + φ_i) swings between |A_1 − A_2 …| and Σ A_i (N× one gyro when all are in phase).
For the vector magnitude of three orthogonal gyros the supremum over phases is
max_d Σ A_i·sqrt(1 − (a_i·d)²) (a_i the spin axes, d the direction of the sum) = √6·A ≈ 2.45·A for equal
amplitudes, reached in the direction (1, 1, 1)/√3; any single axis sees at most 2·A (the two gyros
whose planes contain it). DOMAIN.md's "up to ~2× one gyro for three orthogonal gyros" is therefore the
per-axis figure; the vector magnitude reaches ≈ 2.45×.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_module
from dmhub.science.validate import check_positive

optimize = lazy_module("scipy.optimize")

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


def _damping(value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value < 0.0:
        raise ValueError(f"damping_ratio={value!r} must be a finite number >= 0")
    return value


def transmissibility_complex(
    freq_hz: ArrayLike, *, natural_freq_hz: float, damping_ratio: float
) -> ComplexArray:
    """T(jω) = (1 + 2jζr)/(1 − r² + 2jζr), r = f/f_n: base force per force on the isolated mass."""
    fn = check_positive("natural_freq_hz", natural_freq_hz)
    zeta = _damping(damping_ratio)
    r = np.asarray(freq_hz, dtype=np.float64) / fn
    return np.asarray((1.0 + 2j * zeta * r) / (1.0 - r**2 + 2j * zeta * r), dtype=np.complex128)


def transmissibility(freq_hz: ArrayLike, *, natural_freq_hz: float, damping_ratio: float) -> FloatArray:
    """|T| = sqrt((1 + (2ζr)²)/((1 − r²)² + (2ζr)²)) (eq. 10.2.2.2-5, corrected numerator)."""
    fn = check_positive("natural_freq_hz", natural_freq_hz)
    zeta = _damping(damping_ratio)
    r = np.asarray(freq_hz, dtype=np.float64) / fn
    two_zr = 2.0 * zeta * r
    # hypot instead of squares: (2ζr)² underflows to 0 for tiny ζ at r = 1, hypot does not
    with np.errstate(divide="ignore"):
        return np.asarray(np.hypot(1.0, two_zr) / np.hypot(1.0 - r**2, two_zr), dtype=np.float64)


def transmissibility_peak_ratio(damping_ratio: float) -> float:
    """r_p = ω_p/ω_n of the maximum of |T|: r_p² = (sqrt(1 + 8ζ²) − 1)/(4ζ²) (1 for ζ = 0)."""
    zeta = _damping(damping_ratio)
    if zeta == 0.0:
        return 1.0
    z2 = zeta * zeta
    # (sqrt(1 + 8z²) − 1)/(4z²) written without cancellation: 2/(sqrt(1 + 8z²) + 1)
    return math.sqrt(2.0 / (math.sqrt(1.0 + 8.0 * z2) + 1.0))


@dataclass(frozen=True)
class IsolatorParameters:
    """Spring–mass–damper isolator (eqs. 10.2.2.2-6 … -8) with both peak definitions."""

    mass_kg: float
    stiffness_n_m: float
    damping_n_s_m: float
    natural_freq_hz: float
    damping_ratio: float
    peak_freq_hz: float
    peak_transmissibility: float
    displacement_peak_freq_hz: float


def isolator_parameters(*, mass_kg: float, stiffness_n_m: float, damping_n_s_m: float) -> IsolatorParameters:
    """ω_n = sqrt(k/m), ζ = c/(2·sqrt(km)), the true peak of |T| and the manual's ω_n·sqrt(1 − 2ζ²).

    ``displacement_peak_freq_hz`` is NaN when 2ζ² >= 1 (no displacement resonance).
    """
    m = check_positive("mass_kg", mass_kg)
    k = check_positive("stiffness_n_m", stiffness_n_m)
    c = float(damping_n_s_m)
    if not math.isfinite(c) or c < 0.0:
        raise ValueError(f"damping_n_s_m={damping_n_s_m!r} must be >= 0")
    fn = math.sqrt(k / m) / (2.0 * math.pi)
    zeta = c / (2.0 * math.sqrt(k * m))
    rp = transmissibility_peak_ratio(zeta)
    peak = float(transmissibility(rp * fn, natural_freq_hz=fn, damping_ratio=zeta)) if zeta > 0 else math.inf
    disp = fn * math.sqrt(1.0 - 2.0 * zeta**2) if 2.0 * zeta**2 < 1.0 else math.nan
    return IsolatorParameters(
        mass_kg=m,
        stiffness_n_m=k,
        damping_n_s_m=c,
        natural_freq_hz=fn,
        damping_ratio=zeta,
        peak_freq_hz=rp * fn,
        peak_transmissibility=peak,
        displacement_peak_freq_hz=disp,
    )


def isolator_from_modal(
    *, mass_kg: float, natural_freq_hz: float, damping_ratio: float
) -> IsolatorParameters:
    """k = m·ω_n² (eq. 10.2.2.2-6) and c = 2ζ·sqrt(km) (eq. 10.2.2.2-8) from identified ω_n, ζ."""
    m = check_positive("mass_kg", mass_kg)
    wn = 2.0 * math.pi * check_positive("natural_freq_hz", natural_freq_hz)
    k = m * wn * wn
    return isolator_parameters(
        mass_kg=m, stiffness_n_m=k, damping_n_s_m=2.0 * _damping(damping_ratio) * math.sqrt(k * m)
    )


@dataclass(frozen=True)
class IsolatorFit:
    """Identified natural frequency and damping ratio of an isolator, with the method used."""

    natural_freq_hz: float
    damping_ratio: float
    peak_freq_hz: float
    peak_transmissibility: float
    method: str
    kind: str
    relative_rms_residual: float
    half_power_natural_freq_hz: float
    half_power_damping_ratio: float
    n_points: int


def _half_power(freq: FloatArray, magnitude: FloatArray) -> tuple[float, float]:
    """Quick (f_n, ζ) from the peak and its −3 dB points: ζ ≈ (f₂ − f₁)/(2 f_p), f_n = f_p / r_p(ζ)."""
    k = int(np.argmax(magnitude))
    if k == 0 or k == magnitude.size - 1:
        raise ValueError(
            "the response maximum is at the edge of the frequency range: the resonance is not covered"
        )
    level = magnitude[k] / math.sqrt(2.0)
    left = np.flatnonzero(magnitude[:k] < level)
    right = np.flatnonzero(magnitude[k:] < level)
    if left.size == 0 or right.size == 0:
        raise ValueError("the −3 dB points of the resonance are outside the frequency range")
    i, j = int(left[-1]), k + int(right[0])

    def cross(a: int, b: int) -> float:
        # linear interpolation of the −3 dB crossing between bins a and b
        ma, mb = magnitude[a], magnitude[b]
        return float(freq[a] + (level - ma) * (freq[b] - freq[a]) / (mb - ma))

    f1, f2 = cross(i, i + 1), cross(j - 1, j)
    fp = float(freq[k])
    if 0 < k < magnitude.size - 1:
        # parabolic refinement of the peak on the log magnitude
        y0, y1, y2 = np.log(magnitude[k - 1 : k + 2])
        denom = y0 - 2.0 * y1 + y2
        if denom < 0.0:
            fp = float(freq[k] + 0.5 * (y0 - y2) / denom * (freq[k + 1] - freq[k - 1]) / 2.0)
    zeta = (f2 - f1) / (2.0 * fp)
    return fp / transmissibility_peak_ratio(zeta), zeta


def identify_isolator(
    freq_hz: ArrayLike,
    response: ArrayLike,
    *,
    kind: Literal["magnitude", "complex"] = "magnitude",
    method: Literal["least_squares", "half_power"] = "least_squares",
) -> IsolatorFit:
    """Identify ω_n and ζ from a measured transmissibility |T| or complex FRF T(jω) (§10.2.2.2).

    ``method="half_power"`` is the quick estimate from the peak and its −3 dB bandwidth;
    ``"least_squares"`` starts there and fits the model with ``scipy.optimize.least_squares`` on
    log|T| (``kind="magnitude"``: relative errors, so the isolation range counts as much as the peak) or
    on (T_model − T)/|T| (``kind="complex"``).

    Parameters
    ----------
    freq_hz : array_like, shape (n,)
        Increasing frequencies [Hz] covering the resonance and its −3 dB points.
    response : array_like, shape (n,)
        |T| (real, > 0) or T(jω) (complex) at ``freq_hz``.
    """
    freq = np.asarray(freq_hz, dtype=np.float64)
    if freq.ndim != 1 or freq.size < 5:
        raise ValueError(f"freq_hz must be one-dimensional with at least 5 points, got shape {freq.shape}")
    if np.any(np.diff(freq) <= 0.0) or freq[0] < 0.0:
        raise ValueError("freq_hz must be >= 0 and strictly increasing")
    if kind not in ("magnitude", "complex"):
        raise ValueError(f"kind={kind!r} must be 'magnitude' or 'complex'")
    if method not in ("least_squares", "half_power"):
        raise ValueError(f"method={method!r} must be 'least_squares' or 'half_power'")
    values = np.asarray(response)
    if values.shape != freq.shape:
        raise ValueError(f"response has shape {values.shape} but freq_hz has {freq.shape}")
    if kind == "complex":
        measured_c = values.astype(np.complex128)
        magnitude = np.abs(measured_c)
    else:
        if np.iscomplexobj(values):
            raise ValueError("kind='magnitude' needs a real |T|; pass kind='complex' for an FRF")
        magnitude = values.astype(np.float64)
        measured_c = magnitude.astype(np.complex128)
    if not np.all(np.isfinite(magnitude)) or np.any(magnitude <= 0.0):
        raise ValueError("response magnitudes must be finite and > 0")
    fn0, zeta0 = _half_power(freq, magnitude)
    fn, zeta = fn0, zeta0
    if method == "least_squares":
        log_mag = np.log(magnitude)

        def residual(params: FloatArray) -> FloatArray:
            f_n, z = math.exp(params[0]), math.exp(params[1])
            if kind == "magnitude":
                model = transmissibility(freq, natural_freq_hz=f_n, damping_ratio=z)
                return np.asarray(np.log(model) - log_mag, dtype=np.float64)
            model_c = transmissibility_complex(freq, natural_freq_hz=f_n, damping_ratio=z)
            err = (model_c - measured_c) / magnitude
            return np.concatenate([err.real, err.imag])

        solution = optimize.least_squares(
            residual, x0=np.log([fn0, max(zeta0, 1e-4)]), method="lm", xtol=1e-14, ftol=1e-14
        )
        fn, zeta = math.exp(float(solution.x[0])), math.exp(float(solution.x[1]))
    if kind == "magnitude":
        rel = np.log(transmissibility(freq, natural_freq_hz=fn, damping_ratio=zeta)) - np.log(magnitude)
    else:
        rel = (
            np.abs(transmissibility_complex(freq, natural_freq_hz=fn, damping_ratio=zeta) - measured_c)
            / magnitude
        )
    rp = transmissibility_peak_ratio(zeta)
    return IsolatorFit(
        natural_freq_hz=fn,
        damping_ratio=zeta,
        peak_freq_hz=rp * fn,
        peak_transmissibility=float(transmissibility(rp * fn, natural_freq_hz=fn, damping_ratio=zeta)),
        method=method,
        kind=kind,
        relative_rms_residual=float(np.sqrt(np.mean(rel**2))),
        half_power_natural_freq_hz=fn0,
        half_power_damping_ratio=zeta0,
        n_points=int(freq.size),
    )


@dataclass(frozen=True)
class IsolatedLine:
    """A gyro-speed line before and after the isolator (0-p amplitude, sine phase)."""

    freq_hz: float
    input_amplitude: float
    output_amplitude: float
    gain: float
    phase_shift_rad: float
    natural_freq_hz: float
    damping_ratio: float


def isolated_line(
    freq_hz: float, amplitude: float, *, natural_freq_hz: float, damping_ratio: float
) -> IsolatedLine:
    """Carry a line A·sin(2πft + φ) through the isolator: |T(f)|·A·sin(2πft + φ + arg T(f))."""
    f = check_positive("freq_hz", freq_hz)
    a = float(amplitude)
    if not math.isfinite(a) or a < 0.0:
        raise ValueError(f"amplitude={amplitude!r} must be >= 0")
    t = complex(transmissibility_complex(f, natural_freq_hz=natural_freq_hz, damping_ratio=damping_ratio))
    return IsolatedLine(
        freq_hz=f,
        input_amplitude=a,
        output_amplitude=abs(t) * a,
        gain=abs(t),
        phase_shift_rad=math.atan2(t.imag, t.real),
        natural_freq_hz=float(natural_freq_hz),
        damping_ratio=float(damping_ratio),
    )


def _plane_basis(axis: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Unit vectors e1, e2 with (e1, e2, axis) right-handed: the rotation plane of a gyro."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = np.cross(helper, axis)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    return e1, e2


def vector_sum_bound(amplitudes: ArrayLike, spin_axes: ArrayLike) -> tuple[float, FloatArray, FloatArray]:
    """Supremum over phases of |Σ F_i| and of each axis component, for gyros rotating in the planes
    normal to ``spin_axes``.

    |Σ F_i| = max_d (Σ F_i)·d and each F_i·d can be maximised by its own phase, so
    sup |Σ F_i| = max_{|d|=1} Σ A_i·sqrt(1 − (a_i·d)²) (maximised numerically over d, several starts);
    along axis e the bound is Σ A_i·sqrt(1 − (a_i·e)²). Returns (bound, direction d, per-axis bounds (3,)).
    """
    amp = np.asarray(amplitudes, dtype=np.float64).reshape(-1)
    axes = np.asarray(spin_axes, dtype=np.float64).reshape(-1, 3)
    if axes.shape[0] != amp.size:
        raise ValueError(f"{amp.size} amplitudes but {axes.shape[0]} spin axes")
    axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)

    def projection(d: FloatArray) -> FloatArray:
        dots = axes @ d
        return np.asarray(amp * np.sqrt(np.clip(1.0 - dots**2, 0.0, None)), dtype=np.float64)

    def negative(angles: FloatArray) -> float:
        th, ph = float(angles[0]), float(angles[1])
        d = np.array([math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)])
        return -float(np.sum(projection(d)))

    best_value, best_angles = math.inf, np.zeros(2)
    for th0 in np.linspace(0.2, math.pi - 0.2, 5):
        for ph0 in np.linspace(0.0, 2.0 * math.pi, 8, endpoint=False):
            result = optimize.minimize(
                negative,
                x0=np.array([th0, ph0]),
                method="Nelder-Mead",
                options={"xatol": 1e-10, "fatol": 1e-13, "maxiter": 2000},
            )
            if result.fun < best_value:
                best_value, best_angles = float(result.fun), np.asarray(result.x, dtype=np.float64)
    th, ph = best_angles
    direction = np.array([math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)])
    per_axis = np.array([float(np.sum(projection(e))) for e in np.eye(3)])
    return -best_value, direction, per_axis


@dataclass(frozen=True)
class GyroSum:
    """Vector sum of several gyro imbalance forces and its beat envelope."""

    time_s: FloatArray
    force_n: FloatArray
    magnitude_n: FloatArray
    envelope_n: FloatArray
    axis_envelope_n: FloatArray
    max_magnitude_n: float
    max_axis_n: FloatArray
    single_amplitude_n: float
    max_ratio: float
    bound_n: float
    bound_direction: FloatArray
    bound_axis_n: FloatArray
    beat_freq_hz: FloatArray
    amplitudes_n: FloatArray
    spin_freq_hz: FloatArray
    spin_axes: FloatArray
    phase_rad: FloatArray
    fs_hz: float


def gyro_vector_sum(
    fs_hz: float,
    duration_s: float,
    *,
    amplitudes_n: Sequence[float],
    spin_freq_hz: Sequence[float],
    spin_axes: ArrayLike,
    phase_rad: Sequence[float] | None = None,
    seed: int | None = None,
) -> GyroSum:
    """Sum the rotating imbalance forces of several gyros and follow the beat envelope (§10.2).

    Gyro i contributes F_i(t) = A_i·(cos(ω_i t + φ_i)·e1_i + sin(ω_i t + φ_i)·e2_i), rotating at its spin
    frequency in the plane normal to its spin axis ((e1, e2, a_i) right-handed). With the mean spin
    frequency ω̄, F(t) = Re(W(t)·e^{jω̄t}) with a slowly varying complex 3-vector W; ``envelope_n`` is the
    largest |F| over one fast cycle, the major semi-axis of the ellipse traced by Re(W e^{jψ}), and
    ``axis_envelope_n`` (3, n) = |W_k| per axis. ``bound_n`` is the supremum over all phases
    (:func:`vector_sum_bound`), which a long enough record of incommensurate beats approaches.

    Parameters
    ----------
    fs_hz, duration_s : float
        Sampling of the output time series.
    amplitudes_n, spin_freq_hz : sequence of float
        Per-gyro force amplitude [N] (through the isolator already, if wanted) and spin frequency [Hz].
    spin_axes : array_like, shape (n_gyros, 3)
        Spin axis of each gyro (normalised here).
    phase_rad : sequence of float, optional
        Initial phases; drawn uniformly from ``seed`` when omitted.
    """
    fs = check_positive("fs_hz", fs_hz)
    duration = check_positive("duration_s", duration_s)
    amp = np.asarray(amplitudes_n, dtype=np.float64).reshape(-1)
    freq = np.asarray(spin_freq_hz, dtype=np.float64).reshape(-1)
    axes = np.asarray(spin_axes, dtype=np.float64).reshape(-1, 3)
    if not (amp.size == freq.size == axes.shape[0]) or amp.size == 0:
        raise ValueError(
            f"amplitudes_n ({amp.size}), spin_freq_hz ({freq.size}) and spin_axes ({axes.shape[0]}) "
            "must describe the same, non-zero number of gyros"
        )
    if np.any(amp < 0.0) or np.any(freq <= 0.0):
        raise ValueError("amplitudes_n must be >= 0 and spin_freq_hz > 0")
    norms = np.linalg.norm(axes, axis=1)
    if np.any(norms == 0.0):
        raise ValueError("spin_axes contains a zero vector")
    axes = axes / norms[:, np.newaxis]
    if np.any(freq >= fs / 2.0):
        raise ValueError(f"spin frequencies must be below fs/2 = {fs / 2.0} Hz")
    if phase_rad is None:
        if seed is None:
            raise ValueError("give phase_rad or a seed for random phases")
        phases = np.random.default_rng(seed).uniform(0.0, 2.0 * math.pi, size=amp.size)
    else:
        phases = np.asarray(phase_rad, dtype=np.float64).reshape(-1)
        if phases.size != amp.size:
            raise ValueError(f"phase_rad has {phases.size} values for {amp.size} gyros")
    n = round(duration * fs)
    t = np.arange(n, dtype=np.float64) / fs
    mean_freq = float(np.mean(freq))
    # complex vector of each gyro: F_i = Re(V_i e^{j(ω_i t + φ_i)}), V_i = e1 − j·e2
    w_slow = np.zeros((3, n), dtype=np.complex128)
    for a, f, axis, p in zip(amp, freq, axes, phases, strict=True):
        e1, e2 = _plane_basis(axis)
        v = a * (e1 - 1j * e2)
        w_slow += v[:, np.newaxis] * np.exp(1j * (2.0 * math.pi * (f - mean_freq) * t + p))[np.newaxis, :]
    fast = np.exp(1j * 2.0 * math.pi * mean_freq * t)
    force = np.real(w_slow * fast[np.newaxis, :])
    magnitude = np.linalg.norm(force, axis=0)
    wr, wi = w_slow.real, w_slow.imag
    rr = np.sum(wr * wr, axis=0)
    ii = np.sum(wi * wi, axis=0)
    ri = np.sum(wr * wi, axis=0)
    envelope = np.sqrt((rr + ii) / 2.0 + np.sqrt(((rr - ii) / 2.0) ** 2 + ri**2))
    bound, direction, bound_axis = vector_sum_bound(amp, axes)
    beats = np.abs(freq[:, np.newaxis] - freq[np.newaxis, :])[np.triu_indices(freq.size, k=1)]
    single = float(np.max(amp))
    return GyroSum(
        time_s=t,
        force_n=force,
        magnitude_n=magnitude,
        envelope_n=envelope,
        axis_envelope_n=np.abs(w_slow),
        max_magnitude_n=float(np.max(envelope)),
        max_axis_n=np.max(np.abs(w_slow), axis=1),
        single_amplitude_n=single,
        max_ratio=float(np.max(envelope)) / single if single > 0.0 else math.nan,
        bound_n=bound,
        bound_direction=direction,
        bound_axis_n=bound_axis,
        beat_freq_hz=np.asarray(beats, dtype=np.float64),
        amplitudes_n=amp,
        spin_freq_hz=freq,
        spin_axes=axes,
        phase_rad=phases,
        fs_hz=fs,
    )
