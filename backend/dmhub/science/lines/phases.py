"""Harmonic phases: the harmonics ``h·f_1`` of a shaft speed fitted to the time data and stated relative to
a once-per-revolution reference (a tach pulse, or the 1N line: ``φ_h − h·φ_1``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.lines._common import least_squares
from dmhub.science.lines.lsq import _time_signal
from dmhub.science.validate import check_positive


def wrap_phase(phase_rad: ArrayLike) -> NDArray[np.float64]:
    """Phase wrapped to ``(-π, π]`` [rad]."""
    p = np.asarray(phase_rad, dtype=np.float64)
    wrapped = np.atleast_1d(np.angle(np.exp(1j * p))).astype(np.float64)
    wrapped[wrapped <= -math.pi] += 2 * math.pi
    out: NDArray[np.float64] = wrapped.reshape(p.shape)
    return out


@dataclass(frozen=True)
class HarmonicPhases:
    """Harmonics ``h·f_1`` of a shaft speed fitted to the time data, with phases against a once-per-rev
    reference (§6.3.1.1 phase spectrum relative to a reference, eq. 6.3.1.1-5/6, applied to lines).

    Attributes
    ----------
    fundamental_hz : float
        Shaft frequency ``f_1`` used (tach: revolutions / time between the first and last pulse; else fitted).
    orders : NDArray[np.int64]
        ``(n_orders,)`` harmonic numbers ``h``.
    frequency_hz : NDArray[np.float64]
        ``h·f_1`` [Hz].
    amplitude_0p, amplitude_0p_std : NDArray[np.float64]
        ``(..., n_orders)`` 0-p amplitudes and their Cramér-Rao σ ``sqrt(N/T)`` [unit].
    phase_rad : NDArray[np.float64]
        ``(..., n_orders)`` sine phase ``φ_h`` of ``A_h·sin(2π h f_1 t + φ_h)``, ``t = 0`` at the first sample.
    relative_phase_rad, relative_phase_std_rad : NDArray[np.float64]
        ``(..., n_orders)`` phase against the reference, wrapped to ``(-π, π]``: ``φ_h + 2π h f_1 t_ref``
        (time counted from the tach pulse ``t_ref``), or ``φ_h − h·φ_1`` (the 1N line; 0 for h = 1). The σ
        is ``σ_A/A`` (tach) or ``sqrt((σ_h/A_h)² + h²·(σ_1/A_1)²)`` (1N).
    reference : str
        ``"tach"`` or ``"1N"``.
    reference_time_s : float | None
        Time of the tach pulse used [s].
    """

    fundamental_hz: float
    orders: NDArray[np.int64]
    frequency_hz: NDArray[np.float64]
    amplitude_0p: NDArray[np.float64]
    amplitude_0p_std: NDArray[np.float64]
    phase_rad: NDArray[np.float64]
    relative_phase_rad: NDArray[np.float64]
    relative_phase_std_rad: NDArray[np.float64]
    reference: str
    reference_time_s: float | None


def harmonic_phases(
    x: ArrayLike,
    fs_hz: float,
    *,
    fundamental_hz: float,
    n_harmonics: int,
    pulse_times_s: ArrayLike | None = None,
    pulses_per_rev: int = 1,
    noise_psd: ArrayLike | None = None,
    fundamental_search: Literal["lsq", "shared"] = "lsq",
) -> HarmonicPhases:
    """Amplitudes and phases of the shaft harmonics ``h = 1 … n_harmonics`` relative to a once-per-rev
    reference.

    Model per channel: ``x(t) ≈ c + Σ_h A_h sin(2π h f_1 t + φ_h)``. With ``pulse_times_s`` (a tach),
    ``f_1`` is the mean pulse rate / ``pulses_per_rev`` and the fit is linear; the phases are stated with
    time counted from the first pulse, ``φ_h + 2π h f_1 t_pulse``. Without a tach, ``f_1`` is fitted
    jointly with all harmonics (``scipy.optimize.least_squares``, seeded from ``fundamental_hz``, within
    ±1/T) per channel and the phases are stated relative to the 1N line, ``φ_h − h·φ_1`` — both forms are
    independent of where the record starts. Only integer harmonics are phase-locked to the rotation;
    bearing lines have no fixed phase and are not fitted here.

    Parameters
    ----------
    x : array_like, shape (..., n)
        Samples [unit]; leading axes are channels.
    fs_hz : float
        Sampling frequency [Hz].
    fundamental_hz : float
        Shaft speed [Hz] (the run's condition or the waterfall's speed).
    n_harmonics : int
        Highest harmonic ``h`` (``h·f_1`` below Nyquist).
    pulse_times_s : array_like, optional
        Tach pulse times [s] (≥ 2 pulses).
    pulses_per_rev : int
        Tach pulses per revolution.
    noise_psd : array_like, optional
        ``(..., n_orders)`` one-sided noise PSD at each harmonic [unit²/Hz] for the uncertainties; default
        the residual variance as white noise, ``2·var(r)/fs``.
    fundamental_search : {"lsq", "shared"}
        Without a tach: ``"lsq"`` fits ``f_1`` per channel jointly with the harmonics (nonlinear least
        squares); ``"shared"`` takes one ``f_1`` for all channels (one shaft), the maximum within ±1/T of
        ``Σ_channels Σ_h |X(h f)|²`` (the harmonics' periodogram at ``h·f``, a grid of 4·n_harmonics + 1
        points then a bounded Brent search), and fits the harmonics linearly at it — the least-squares
        estimate for well-separated lines, 10–100× faster on long records (the waterfall job uses it).

    Returns
    -------
    HarmonicPhases
    """
    samples, fs = _time_signal(x, fs_hz)
    f1 = check_positive("fundamental_hz", fundamental_hz)
    if isinstance(n_harmonics, bool) or not (isinstance(n_harmonics, (int, np.integer)) and n_harmonics >= 1):
        raise ValueError(f"n_harmonics={n_harmonics!r} must be a positive integer")
    if n_harmonics * f1 >= fs / 2:
        raise ValueError(f"n_harmonics={n_harmonics} × {f1:g} Hz reaches the Nyquist frequency {fs / 2:g} Hz")
    n = samples.shape[-1]
    duration = n / fs
    t = np.arange(n, dtype=np.float64) / fs
    orders = np.arange(1, int(n_harmonics) + 1, dtype=np.int64)
    flat = samples.reshape(-1, n)
    lead = samples.shape[:-1]
    reference_time: float | None = None
    if fundamental_search not in ("lsq", "shared"):
        raise ValueError(f"fundamental_search={fundamental_search!r} is not one of 'lsq', 'shared'")
    if pulse_times_s is None and fundamental_search == "shared":
        f1 = _shared_fundamental(t, samples.reshape(-1, n), f1, int(n_harmonics), bound_hz=1.0 / duration)
        if n_harmonics * f1 >= fs / 2:
            raise ValueError(
                f"n_harmonics={n_harmonics} × {f1:g} Hz reaches the Nyquist frequency {fs / 2:g} Hz"
            )
    shared = pulse_times_s is None and fundamental_search == "shared"
    if pulse_times_s is not None:
        pulses = np.asarray(pulse_times_s, dtype=np.float64).ravel()
        if pulses.size < 2 or not np.all(np.diff(pulses) > 0):
            raise ValueError("pulse_times_s needs at least 2 increasing pulse times")
        if isinstance(pulses_per_rev, bool) or not (isinstance(pulses_per_rev, int) and pulses_per_rev >= 1):
            raise ValueError(f"pulses_per_rev={pulses_per_rev!r} must be a positive integer")
        f1 = (pulses.size - 1) / pulses_per_rev / float(pulses[-1] - pulses[0])
        reference_time = float(pulses[0])
    amplitude = np.empty((flat.shape[0], orders.size))
    phase = np.empty_like(amplitude)
    residual_var = np.empty(flat.shape[0])
    fitted_f1 = np.empty(flat.shape[0])
    design: NDArray[np.float64] | None = None
    linear = np.zeros((0, 0))
    for row in range(flat.shape[0]):
        y = flat[row] - float(np.mean(flat[row]))
        if reference_time is None and not shared:
            f, a, b = _harmonic_fit(t, y, f1, orders, bound_hz=1.0 / duration)
        else:
            f = f1
            if design is None:  # one f_1 for every channel: one solve with a right-hand side per channel
                arg = 2.0 * np.pi * np.outer(t, f1 * orders)
                design = np.hstack([np.sin(arg), np.cos(arg), np.ones((n, 1))])
                centred = flat - np.mean(flat, axis=-1, keepdims=True)
                linear, *_ = np.linalg.lstsq(design, centred.T, rcond=None)
            a, b = linear[: orders.size, row], linear[orders.size : 2 * orders.size, row]
        fitted_f1[row] = f
        amplitude[row] = np.hypot(a, b)
        phase[row] = np.arctan2(b, a)
        arg = 2.0 * np.pi * np.outer(t, f * orders)
        residual_var[row] = float(np.var(y - np.sin(arg) @ a - np.cos(arg) @ b))
    if noise_psd is None:
        n0 = np.repeat((2.0 * residual_var / fs)[:, None], orders.size, axis=1)
    else:
        n0 = np.broadcast_to(np.asarray(noise_psd, dtype=np.float64), (*lead, orders.size)).reshape(
            -1, orders.size
        )
    sigma_a = np.sqrt(n0 / duration)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel_sigma = sigma_a / amplitude
    if reference_time is None:
        relative = wrap_phase(phase - orders[None, :] * phase[:, :1])
        relative_std = np.sqrt(rel_sigma**2 + (orders[None, :] * rel_sigma[:, :1]) ** 2)
        relative_std[:, 0] = 0.0
        reference = "1N"
        f1_out = float(np.mean(fitted_f1))
    else:
        relative = wrap_phase(phase + 2.0 * np.pi * orders[None, :] * f1 * reference_time)
        relative_std = rel_sigma
        reference = "tach"
        f1_out = f1
    shape = (*lead, orders.size)
    return HarmonicPhases(
        fundamental_hz=f1_out,
        orders=orders,
        frequency_hz=(orders * f1_out).astype(np.float64),
        amplitude_0p=amplitude.reshape(shape),
        amplitude_0p_std=sigma_a.reshape(shape),
        phase_rad=phase.reshape(shape),
        relative_phase_rad=relative.reshape(shape),
        relative_phase_std_rad=relative_std.reshape(shape),
        reference=reference,
        reference_time_s=reference_time,
    )


def _harmonic_fit(
    t: NDArray[np.float64],
    y: NDArray[np.float64],
    f1: float,
    orders: NDArray[np.int64],
    *,
    bound_hz: float,
) -> tuple[float, NDArray[np.float64], NDArray[np.float64]]:
    """Least squares ``y ≈ c + Σ_h a_h sin(2π h f_1 t) + b_h cos(2π h f_1 t)`` over ``f_1`` (within
    ``±bound_hz``), ``a_h``, ``b_h``, ``c``."""
    m = orders.size
    h = orders.astype(np.float64)

    def parts(f: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        arg = 2.0 * np.pi * np.outer(t, f * h)
        return np.sin(arg), np.cos(arg)

    s, c = parts(f1)
    coefficients, *_ = np.linalg.lstsq(np.hstack([s, c, np.ones((t.size, 1))]), y, rcond=None)
    x0 = np.concatenate([[f1], coefficients])

    def residual(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        s, c = parts(float(theta[0]))
        return s @ theta[1 : 1 + m] + c @ theta[1 + m : 1 + 2 * m] + theta[-1] - y  # type: ignore[no-any-return]

    def jacobian(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        s, c = parts(float(theta[0]))
        a, b = theta[1 : 1 + m], theta[1 + m : 1 + 2 * m]
        d_f = 2.0 * np.pi * t * ((c * h) @ a - (s * h) @ b)
        return np.hstack([d_f[:, None], s, c, np.ones((t.size, 1))])

    lower = np.full(x0.size, -np.inf)
    upper = np.full(x0.size, np.inf)
    lower[0], upper[0] = f1 - bound_hz, f1 + bound_hz
    solution = least_squares(residual, x0, jac=jacobian, bounds=(lower, upper), method="trf", x_scale="jac")
    theta = np.asarray(solution.x, dtype=np.float64)
    return float(theta[0]), theta[1 : 1 + m], theta[1 + m : 1 + 2 * m]


def harmonic_noise_floor(
    freq_hz: ArrayLike,
    psd: ArrayLike,
    line_freq_hz: ArrayLike,
    *,
    exclude_bins: int = 3,
    window_bins: int = 16,
) -> NDArray[np.float64]:
    """The noise PSD under each line, for the uncertainties of :func:`harmonic_phases` (``noise_psd``).

    Per channel and line the median of the PSD bins within ``±window_bins`` of the line's bin, leaving out
    the bins within ``±exclude_bins`` of **every** line of ``line_freq_hz`` (the main lobes). The median is
    robust to other lines in the window (bearing tones); for a Welch mean of K segments the bins are
    N·χ²_{2K}/(2K) distributed, whose median is N·(1 − 2/(9·2K))³ ≈ N (0.97 N for K = 8), so the σ it gives
    is ≤ 2 % low.

    Parameters
    ----------
    freq_hz : array_like
        ``(n_freq,)`` uniform grid of the PSD [Hz].
    psd : array_like
        ``(..., n_freq)`` one-sided PSD [unit²/Hz].
    line_freq_hz : array_like
        ``(n_lines,)`` line frequencies [Hz].
    exclude_bins, window_bins : int
        Half widths [bins] of the excluded main lobes and of the floor window.

    Returns
    -------
    NDArray[np.float64]
        ``(..., n_lines)`` noise PSD [unit²/Hz] (NaN where the window holds no bin outside the lines).
    """
    freq = np.asarray(freq_hz, dtype=np.float64)
    values = np.asarray(psd, dtype=np.float64)
    lines = np.atleast_1d(np.asarray(line_freq_hz, dtype=np.float64))
    if freq.ndim != 1 or freq.size < 2 or values.shape[-1] != freq.size:
        raise ValueError(f"psd has shape {values.shape}: its last axis must match freq_hz ({freq.size} bins)")
    if exclude_bins < 0 or window_bins <= exclude_bins:
        raise ValueError(
            f"window_bins={window_bins} must exceed exclude_bins={exclude_bins} (and exclude_bins >= 0)"
        )
    df = float(freq[1] - freq[0])
    k_lines = np.rint((lines - freq[0]) / df).astype(np.int64)
    k = np.arange(freq.size)
    near_any = np.zeros(freq.size, dtype=np.bool_)
    for k_line in k_lines:
        near_any |= np.abs(k - k_line) <= exclude_bins
    out = np.full((*values.shape[:-1], lines.size), np.nan)
    for j, k_line in enumerate(k_lines):
        use = (np.abs(k - k_line) <= window_bins) & ~near_any
        if np.any(use):
            out[..., j] = np.median(values[..., use], axis=-1)
    return out


@dataclass(frozen=True)
class CircularMean:
    """A weighted circular mean of phases.

    Attributes
    ----------
    mean_rad : float
        ``arg Σ w_k e^{iφ_k}`` in ``(-π, π]`` [rad] (NaN for no phases).
    resultant_length : float
        ``R = |Σ w_k e^{iφ_k}| / Σ w_k`` in [0, 1]: 1 when the phases agree.
    circular_std_rad : float
        ``sqrt(−2 ln R)`` [rad] (Mardia & Jupp 2000, eq. 2.3.11): the spread of the phases; it equals
        the ordinary standard deviation for small, wrapped-normal scatter.
    n : int
        Phases combined.
    """

    mean_rad: float
    resultant_length: float
    circular_std_rad: float
    n: int


def circular_mean(phase_rad: ArrayLike, weights: ArrayLike | None = None) -> CircularMean:
    """The weighted circular mean of ``phase_rad`` [rad] (:class:`CircularMean`); non-finite phases and
    their weights are left out. ``weights`` ≥ 0 (default 1), e.g. ``1/σ_k²`` (inverse variance)."""
    phase = np.atleast_1d(np.asarray(phase_rad, dtype=np.float64))
    w = np.ones_like(phase) if weights is None else np.atleast_1d(np.asarray(weights, dtype=np.float64))
    if w.shape != phase.shape:
        raise ValueError(f"weights has shape {w.shape}, phase_rad {phase.shape}")
    keep = np.isfinite(phase) & np.isfinite(w)
    if np.any(w[keep] < 0):
        raise ValueError("weights must be >= 0")
    phase, w = phase[keep], w[keep]
    if phase.size == 0 or float(np.sum(w)) <= 0.0:
        return CircularMean(math.nan, math.nan, math.nan, 0)
    resultant = complex(np.sum(w * np.exp(1j * phase))) / float(np.sum(w))
    length = min(abs(resultant), 1.0)
    std = math.sqrt(-2.0 * math.log(length)) if length > 0 else math.inf
    return CircularMean(float(wrap_phase(np.angle(resultant))), length, std, int(phase.size))


def phases_against_1n(fit: HarmonicPhases) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(φ_h − h·φ_1, σ)`` [rad] of a :func:`harmonic_phases` fit, whatever its reference.

    Against a tach the time shift to the pulse cancels: ``(φ_h + 2πhf_1t) − h(φ_1 + 2πf_1t) = φ_h − hφ_1``.
    σ = ``sqrt((σ_h/A_h)² + h²(σ_1/A_1)²)`` (0 for h = 1), the same for both references.

    Returns
    -------
    tuple of NDArray[np.float64]
        ``(..., n_orders)`` phases wrapped to ``(-π, π]`` and their σ.
    """
    orders = fit.orders.astype(np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel_sigma = fit.amplitude_0p_std / fit.amplitude_0p
    phase = wrap_phase(fit.phase_rad - orders * fit.phase_rad[..., :1])
    std = np.sqrt(rel_sigma**2 + (orders * rel_sigma[..., :1]) ** 2)
    std[..., 0] = 0.0
    return phase, np.asarray(std, dtype=np.float64)


def one_n_phase_std(fit: HarmonicPhases) -> NDArray[np.float64]:
    """``(...,)`` σ of the 1N line's own phase, ``σ_A1/A_1`` [rad]: small when the 1N line stands above the
    floor (the condition for using it as the reference)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.asarray(fit.amplitude_0p_std[..., 0] / fit.amplitude_0p[..., 0], dtype=np.float64)


def _shared_fundamental(
    t: NDArray[np.float64], rows: NDArray[np.float64], f1: float, n_harmonics: int, *, bound_hz: float
) -> float:
    """The ``f`` within ``f1 ± bound_hz`` maximising ``Σ_rows Σ_h |Σ_t y(t) e^{−i2πhft}|²`` (means removed)."""
    from scipy.optimize import minimize_scalar  # type: ignore[import-untyped]

    y = rows - np.mean(rows, axis=-1, keepdims=True)

    def energy(f: float) -> float:
        z = np.exp(-2j * np.pi * f * t)
        zh = np.ones_like(z)
        total = 0.0
        for _ in range(n_harmonics):
            zh = zh * z
            # einsum, not BLAS: a matrix-vector product is not worth threads (and they may be contended)
            total += float(
                np.sum(np.einsum("ij,j->i", y, zh.real) ** 2 + np.einsum("ij,j->i", y, zh.imag) ** 2)
            )
        return total

    lo, hi = max(f1 - bound_hz, 0.5 * f1), f1 + bound_hz
    # spacing 1/(2·n_harmonics·T): finer than the main lobe of the highest harmonic
    grid = np.linspace(lo, hi, 4 * n_harmonics + 1)
    values = np.array([energy(float(f)) for f in grid])
    k = int(np.argmax(values))
    a, b = float(grid[max(k - 1, 0)]), float(grid[min(k + 1, grid.size - 1)])
    found = minimize_scalar(
        lambda f: -energy(float(f)), bounds=(a, b), method="bounded", options={"xatol": 1e-6 * bound_hz}
    )
    best = float(found.x)
    return best if energy(best) >= values[k] else float(grid[k])
