"""Pre-processing of §8.2 [3] and recolouring of §8.2 [5]; zero-phase filters and decimation.

Steps of the manual (§8.2 [3]): ① remove the mean, ② remove the trend (least squares preferred),
③ pre-whiten (flatten the spectrum with a known filter), ④ window (done inside the spectral estimate,
:mod:`dmhub.science.spectra`). After the spectral analysis, [5] undoes ③: the PSD of the whitened
signal is divided by the filter's power response ``|H(f)|²`` (:func:`recolour`).

Every function works along the last axis of ``x`` (all channels at once where the operation allows)
and returns a frozen dataclass holding the processed samples, the parameters used and the unit of ``x``
(given as ``unit=``, recorded only: ``""`` when not given), for provenance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_module
from dmhub.science.spectra import PsdResult
from dmhub.science.validate import as_signal, check_fs

sp_linalg = lazy_module("scipy.linalg")
sp_signal = lazy_module("scipy.signal")

FloatArray = NDArray[np.float64]


def _validate_order(order: int, name: str = "order", minimum: int = 0) -> int:
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < minimum:
        raise ValueError(f"{name}={order!r} must be an integer >= {minimum}")
    return int(order)


# --------------------------------------------------------------------------------------------------
# ① mean, ② trend
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MeanRemovalResult:
    """Signal with its mean removed (§8.2 [3] ①, ``x_n - x̄``, ``x̄ = (1/N) Σ x_k``).

    Attributes
    ----------
    x : NDArray[np.float64]
        ``(..., n_samples)`` zero-mean signal.
    mean : NDArray[np.float64]
        ``(...)`` removed mean per channel (0-d array for a single channel) [unit].
    unit : str
        Unit of ``x`` and ``mean``.
    """

    x: FloatArray
    mean: FloatArray
    unit: str = ""


def remove_mean(x: ArrayLike, *, unit: str = "") -> MeanRemovalResult:
    """Remove the mean along the last axis (§8.2 [3] ①); ``unit`` is the unit of ``x`` (recorded)."""
    signal = as_signal(x)
    mean = signal.mean(axis=-1)
    return MeanRemovalResult(
        x=signal - mean[..., np.newaxis], mean=np.asarray(mean, dtype=np.float64), unit=unit
    )


@dataclass(frozen=True)
class DetrendResult:
    """Signal with a least-squares polynomial trend removed (§8.2 [3] ②).

    Attributes
    ----------
    x : NDArray[np.float64]
        ``(..., n_samples)`` residual ``x - trend``.
    trend : NDArray[np.float64]
        ``(..., n_samples)`` the fitted polynomial.
    coefficients : NDArray[np.float64]
        ``(..., order + 1)`` coefficients in ascending powers of the normalised time
        ``u = 2 t / t_span - 1 ∈ [-1, 1]``, ``t = n/fs``, ``t_span = (N - 1)/fs`` (``u = 0`` for
        ``N = 1``): trend = ``Σ_j c_j u^j``. Independent of ``fs``.
    order : int
        Polynomial order ``p`` (0 = mean removal, 1 = linear).
    fs_hz : float
        Sampling frequency [Hz].
    unit : str
        Unit of ``x``, ``trend`` and the coefficients.
    """

    x: FloatArray
    trend: FloatArray
    coefficients: FloatArray
    order: int
    fs_hz: float
    unit: str = ""


def detrend(x: ArrayLike, fs: float, *, order: int = 1, unit: str = "") -> DetrendResult:
    """Least-squares removal of a polynomial trend of order ``p`` (§8.2 [3] ②, least squares preferred).

    The fit uses a Legendre basis in the normalised time ``u ∈ [-1, 1]`` (well conditioned for any
    record length); ``order=1`` equals ``scipy.signal.detrend(x, type='linear')``.

    Parameters
    ----------
    x : array_like
        ``(..., n_samples)`` signal.
    fs : float
        Sampling frequency [Hz] (recorded; the fit is in sample time).
    order : int
        Polynomial order ``p >= 0``; must be below the number of samples.
    unit : str
        Unit of ``x`` (recorded).

    Returns
    -------
    DetrendResult
    """
    fs_value = check_fs(fs)
    signal = as_signal(x)
    p = _validate_order(order)
    n = signal.shape[-1]
    if p >= n:
        raise ValueError(f"order={p} needs more than {p} samples (x has {n})")
    u = np.linspace(-1.0, 1.0, n) if n > 1 else np.zeros(1)
    basis = np.polynomial.legendre.legvander(u, p)  # (n, p+1)
    flat = signal.reshape(-1, n)
    legendre_coefficients, *_ = np.linalg.lstsq(basis, flat.T, rcond=None)  # (p+1, channels)
    trend = (basis @ legendre_coefficients).T.reshape(signal.shape)
    power_coefficients = np.stack(
        [np.polynomial.legendre.leg2poly(c) for c in legendre_coefficients.T]
    )  # (channels, <= p+1)
    padded = np.zeros((flat.shape[0], p + 1))
    padded[:, : power_coefficients.shape[1]] = power_coefficients
    return DetrendResult(
        x=signal - trend,
        trend=np.asarray(trend, dtype=np.float64),
        coefficients=padded.reshape((*signal.shape[:-1], p + 1)),
        order=p,
        fs_hz=fs_value,
        unit=unit,
    )


# --------------------------------------------------------------------------------------------------
# ③ pre-whitening and [5] recolouring
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WhiteningFilter:
    """FIR pre-whitening filter ``y[n] = Σ_k b_k x[n - k]`` (§8.2 [3] ③).

    Attributes
    ----------
    b : NDArray[np.float64]
        ``(..., p + 1)`` coefficients, ``b_0 = 1``; one row per channel for a fitted AR filter, a
        single row (shared) for the first-order difference.
    method : str
        ``"difference"`` (``b = [1, -a]``), ``"ar-yule-walker"`` or ``"ar-least-squares"``
        (``b = [1, -φ_1, …, -φ_p]`` of the fitted AR(p) model).
    order : int
        ``p``.
    fs_hz : float
        Sampling frequency the filter runs at [Hz].
    """

    b: FloatArray
    method: str
    order: int
    fs_hz: float

    def power_response(self, freq_hz: ArrayLike) -> FloatArray:
        """``|H(f)|² = |Σ_k b_k e^{-i2πfk/fs}|²`` at ``freq_hz``, shape ``b.shape[:-1] + f.shape``."""
        f = np.asarray(freq_hz, dtype=np.float64)
        k = np.arange(self.b.shape[-1], dtype=np.float64)
        phase = np.exp(-2j * np.pi * np.multiply.outer(f, k) / self.fs_hz)  # f.shape + (p+1,)
        response = np.tensordot(self.b, phase, axes=([-1], [-1]))
        return np.asarray(np.abs(response) ** 2, dtype=np.float64)


@dataclass(frozen=True)
class WhiteningResult:
    """Pre-whitened signal.

    Attributes
    ----------
    x : NDArray[np.float64]
        ``(..., n_samples - p)``: the filter output without its start-up transient (the first ``p``
        outputs, which would need samples before the record, are dropped).
    filter : WhiteningFilter
        The filter applied; pass it (or this result) to :func:`recolour`.
    dropped_samples : int
        ``p``.
    unit : str
        Unit of ``x`` (the FIR filter has ``b_0 = 1``: the output keeps the input's unit).
    """

    x: FloatArray
    filter: WhiteningFilter
    dropped_samples: int
    unit: str = ""


def _apply_fir(signal: FloatArray, b: FloatArray) -> FloatArray:
    """Valid part of ``Σ_k b_k x[n-k]``; ``b`` is ``(p+1,)`` or per-channel ``(..., p+1)``."""
    p = b.shape[-1] - 1
    n = signal.shape[-1]
    out = np.zeros((*signal.shape[:-1], n - p), dtype=np.float64)
    for k in range(p + 1):
        out += b[..., k : k + 1] * signal[..., p - k : n - k]
    return out


def prewhiten_difference(
    x: ArrayLike, fs: float, *, coefficient: float = 0.95, unit: str = ""
) -> WhiteningResult:
    """First-order difference pre-whitening ``y[n] = x[n] - a·x[n-1]`` (§8.2 [3] ③).

    ``|H(f)|² = 1 - 2a cos(2πf/fs) + a²``; flattens spectra falling like ``1/f²`` (a ≈ 1).

    Parameters
    ----------
    x : array_like
        ``(..., n_samples)``, at least 2 samples.
    fs : float
        Sampling frequency [Hz].
    coefficient : float
        ``a``, finite, ``|a| <= 1`` (``a = 1`` is the plain difference, whose response is 0 at DC);
        recorded as ``filter.b = [1, -a]``.
    unit : str
        Unit of ``x`` (recorded).
    """
    fs_value = check_fs(fs)
    signal = as_signal(x)
    a = float(coefficient)
    if not (math.isfinite(a) and abs(a) <= 1.0):
        raise ValueError(f"coefficient={coefficient!r} must be finite with |a| <= 1")
    if signal.shape[-1] < 2:
        raise ValueError(f"x needs at least 2 samples for a first-order difference (has {signal.shape[-1]})")
    b = np.array([1.0, -a])
    whitening = WhiteningFilter(b=b, method="difference", order=1, fs_hz=fs_value)
    return WhiteningResult(x=_apply_fir(signal, b), filter=whitening, dropped_samples=1, unit=unit)


def fit_ar(
    x: ArrayLike, *, order: int, method: Literal["yule-walker", "least-squares"] = "yule-walker"
) -> FloatArray:
    """AR(p) coefficients ``φ_1 … φ_p`` of ``x[n] = Σ φ_k x[n-k] + e[n]`` per channel.

    * ``"yule-walker"``: solves the Toeplitz system of the biased autocorrelation
      ``r_k = (1/N) Σ (x_n - x̄)(x_{n+k} - x̄)`` (Levinson, ``scipy.linalg.solve_toeplitz``); the
      resulting filter is minimum phase.
    * ``"least-squares"``: ordinary least squares of ``x[n]`` on ``x[n-1] … x[n-p]`` for ``n = p … N-1``
      (the covariance method, mean removed first).

    Returns
    -------
    NDArray[np.float64]
        ``(..., p)``.
    """
    signal = as_signal(x)
    p = _validate_order(order, minimum=1)
    n = signal.shape[-1]
    if n <= 2 * p:
        raise ValueError(f"order={p} needs more than {2 * p} samples (x has {n})")
    flat = signal.reshape(-1, n)
    centred = flat - flat.mean(axis=-1, keepdims=True)
    phi = np.empty((flat.shape[0], p))
    if method == "yule-walker":
        n_fft = 1 << (2 * n - 1).bit_length()
        spectrum = np.fft.rfft(centred, n_fft, axis=-1)
        autocorrelation = np.fft.irfft(np.abs(spectrum) ** 2, n_fft, axis=-1)[:, : p + 1] / n
        for row in range(flat.shape[0]):
            r = autocorrelation[row]
            if r[0] <= 0:
                raise ValueError("x is constant in a channel; an AR model cannot be fitted")
            phi[row] = sp_linalg.solve_toeplitz(r[:p], r[1 : p + 1])
    elif method == "least-squares":
        for row in range(flat.shape[0]):
            c = centred[row]
            design = np.stack([c[p - k : n - k] for k in range(1, p + 1)], axis=-1)
            solution, _, rank, _ = np.linalg.lstsq(design, c[p:], rcond=None)
            if rank < p:
                raise ValueError("x is degenerate in a channel; the AR least-squares problem is singular")
            phi[row] = solution
    else:
        raise ValueError(f"method={method!r} is not one of yule-walker, least-squares")
    return phi.reshape((*signal.shape[:-1], p))


def prewhiten_ar(
    x: ArrayLike,
    fs: float,
    *,
    order: int,
    method: Literal["yule-walker", "least-squares"] = "yule-walker",
    unit: str = "",
) -> WhiteningResult:
    """Pre-whitening with a fitted AR(p) filter ``y[n] = x[n] - Σ_k φ_k x[n-k]`` (§8.2 [3] ③).

    The AR model is fitted per channel (:func:`fit_ar`); its inverse filter ``b = [1, -φ]`` turns an
    AR(p) process into its white innovation. Recolour the PSD of ``y`` with :func:`recolour`.
    ``unit`` is the unit of ``x`` (recorded).
    """
    fs_value = check_fs(fs)
    signal = as_signal(x)
    phi = fit_ar(signal, order=order, method=method)
    b = np.concatenate([np.ones((*phi.shape[:-1], 1)), -phi], axis=-1)
    whitening = WhiteningFilter(b=b, method=f"ar-{method}", order=int(order), fs_hz=fs_value)
    return WhiteningResult(x=_apply_fir(signal, b), filter=whitening, dropped_samples=int(order), unit=unit)


def recolour(psd: PsdResult, whitening: WhiteningFilter | WhiteningResult) -> PsdResult:
    """Undo pre-whitening (§8.2 [5]): ``PSD_x(f) = PSD_y(f) / |H(f)|²``.

    Bins where ``|H(f)|² = 0`` (e.g. DC for the plain difference ``a = 1``) are undefined and set to
    NaN. The filter's sampling frequency must equal the PSD's, and its per-channel coefficients must
    broadcast against the PSD's channel shape.

    Returns
    -------
    PsdResult
        Same grid; ``processing`` extended with ``"recolour(<method>, p=…)"``.
    """
    filt = whitening.filter if isinstance(whitening, WhiteningResult) else whitening
    if not math.isclose(filt.fs_hz, psd.fs_hz, rel_tol=1e-12):
        raise ValueError(f"whitening fs_hz={filt.fs_hz:g} differs from the PSD's fs_hz={psd.fs_hz:g}")
    response = filt.power_response(psd.freq_hz)
    try:
        np.broadcast_shapes(response.shape, psd.psd.shape)
    except ValueError as error:
        raise ValueError(
            f"whitening filter for channels {filt.b.shape[:-1]} does not match PSD channels "
            f"{psd.psd.shape[:-1]}"
        ) from error
    with np.errstate(divide="ignore", invalid="ignore"):
        recoloured = np.where(response > 0, psd.psd / np.where(response > 0, response, 1.0), np.nan)
    return replace(
        psd,
        psd=np.asarray(recoloured, dtype=np.float64),
        processing=(*psd.processing, f"recolour({filt.method}, p={filt.order})"),
    )


# --------------------------------------------------------------------------------------------------
# Zero-phase filters and decimation
# --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class FilterResult:
    """Zero-phase Butterworth-filtered signal (forward-backward, ``scipy.signal.sosfiltfilt``).

    Attributes
    ----------
    x : NDArray[np.float64]
        ``(..., n_samples)`` filtered signal.
    sos : NDArray[np.float64]
        Second-order sections of the *single-pass* Butterworth design.
    kind : str
        ``"lowpass"``, ``"highpass"`` or ``"bandpass"``.
    cutoff_hz : tuple[float, ...]
        Design cut-off(s) [Hz] — where the single pass is -3 dB; after the forward-backward pass the
        magnitude is squared (-6 dB at the cut-off) and the phase is zero.
    order : int
        Butterworth design order ``N`` (bandpass: ``2N`` poles); the zero-phase result has twice the
        attenuation slope.
    fs_hz : float
    zero_phase : bool
        Always ``True``.
    unit : str
        Unit of ``x``.
    """

    x: FloatArray
    sos: FloatArray
    kind: str
    cutoff_hz: tuple[float, ...]
    order: int
    fs_hz: float
    zero_phase: bool = True
    unit: str = ""


def _butterworth(
    x: ArrayLike,
    fs: float,
    cutoffs: tuple[float, ...],
    names: tuple[str, ...],
    kind: str,
    order: int,
    unit: str,
) -> FilterResult:
    fs_value = check_fs(fs)
    signal = as_signal(x)
    n_order = _validate_order(order, minimum=1)
    nyquist = 0.5 * fs_value
    for name, value in zip(names, cutoffs, strict=True):
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name}={value!r} must be a positive frequency [Hz]")
        if value >= nyquist:
            raise ValueError(f"{name}={value!r} must be below the Nyquist frequency ({nyquist:g} Hz)")
    if len(cutoffs) == 2 and not cutoffs[0] < cutoffs[1]:
        raise ValueError(f"{names[0]}={cutoffs[0]!r} must be below {names[1]}={cutoffs[1]!r}")
    wn = cutoffs[0] if len(cutoffs) == 1 else list(cutoffs)
    sos = np.asarray(sp_signal.butter(n_order, wn, btype=kind, fs=fs_value, output="sos"), dtype=np.float64)
    padlen = 3 * (2 * len(sos) + 1 - min(int((sos[:, 2] == 0).sum()), int((sos[:, 5] == 0).sum())))
    if signal.shape[-1] <= padlen:
        raise ValueError(
            f"x has {signal.shape[-1]} samples; the zero-phase {kind} of order {n_order} needs more than "
            f"{padlen}"
        )
    filtered = np.asarray(sp_signal.sosfiltfilt(sos, signal, axis=-1), dtype=np.float64)
    return FilterResult(
        x=filtered,
        sos=sos,
        kind=kind,
        cutoff_hz=tuple(float(c) for c in cutoffs),
        order=n_order,
        fs_hz=fs_value,
        unit=unit,
    )


def lowpass(x: ArrayLike, fs: float, *, cutoff_hz: float, order: int = 8, unit: str = "") -> FilterResult:
    """Zero-phase Butterworth low-pass (e.g. the 250 Hz low-pass of the paddle case, §10.4.3.3).

    Parameters
    ----------
    x : array_like
        ``(..., n_samples)``.
    fs : float
        Sampling frequency [Hz].
    cutoff_hz : float
        Design cut-off, ``0 < f_c < fs/2`` [Hz].
    order : int
        Butterworth order of the single pass.
    unit : str
        Unit of ``x`` (recorded).
    """
    return _butterworth(x, fs, (float(cutoff_hz),), ("cutoff_hz",), "lowpass", order, unit)


def highpass(x: ArrayLike, fs: float, *, cutoff_hz: float, order: int = 4, unit: str = "") -> FilterResult:
    """Zero-phase Butterworth high-pass; parameters as :func:`lowpass`."""
    return _butterworth(x, fs, (float(cutoff_hz),), ("cutoff_hz",), "highpass", order, unit)


def bandpass(
    x: ArrayLike, fs: float, *, low_hz: float, high_hz: float, order: int = 4, unit: str = ""
) -> FilterResult:
    """Zero-phase Butterworth band-pass between ``low_hz`` and ``high_hz`` (``0 < low < high < fs/2``);
    ``unit`` as for :func:`lowpass`."""
    return _butterworth(
        x, fs, (float(low_hz), float(high_hz)), ("low_hz", "high_hz"), "bandpass", order, unit
    )


@dataclass(frozen=True)
class DecimationResult:
    """Signal decimated with anti-alias filtering (``scipy.signal.decimate``, zero phase).

    Attributes
    ----------
    x : NDArray[np.float64]
        ``(..., ceil(n / factor))`` decimated signal.
    fs_hz : float
        New sampling frequency ``fs / factor`` [Hz].
    fs_in_hz : float
        Original sampling frequency [Hz].
    factor : int
        Total decimation factor.
    stages : tuple[int, ...]
        Factors of the successive stages (each <= 13 for the IIR filter, as scipy recommends).
    ftype : str
        ``"iir"`` (order-8 Chebyshev I, cut-off 0.8·new Nyquist) or ``"fir"`` (Hamming FIR,
        ``20·q + 1`` taps, applied by ``resample_poly``).
    zero_phase : bool
        Always ``True``.
    unit : str
        Unit of ``x``.
    """

    x: FloatArray
    fs_hz: float
    fs_in_hz: float
    factor: int
    stages: tuple[int, ...]
    ftype: str
    zero_phase: bool = True
    unit: str = ""


def _stages(factor: int, largest: int) -> tuple[int, ...]:
    stages: list[int] = []
    remaining = factor
    while remaining > 1:
        divisor = next((d for d in range(min(largest, remaining), 1, -1) if remaining % d == 0), None)
        if divisor is None:
            raise ValueError(
                f"factor={factor} has a prime factor above {largest}; decimate in stages of at most "
                f"{largest} (choose a factor whose prime factors are all <= {largest})"
            )
        stages.append(divisor)
        remaining //= divisor
    return tuple(stages)


def decimate(
    x: ArrayLike, fs: float, *, factor: int, ftype: Literal["iir", "fir"] = "iir", unit: str = ""
) -> DecimationResult:
    """Decimate by an integer ``factor`` with zero-phase anti-alias filtering.

    Large IIR factors are split into stages of at most 13 (scipy's advice for its order-8 Chebyshev
    filter); each stage is ``scipy.signal.decimate(x, q, ftype=ftype, zero_phase=True)``. ``unit`` is
    the unit of ``x`` (recorded).
    """
    fs_value = check_fs(fs)
    signal = as_signal(x)
    q = _validate_order(factor, "factor", minimum=1)
    if ftype not in ("iir", "fir"):
        raise ValueError(f"ftype={ftype!r} is not one of iir, fir")
    stages = _stages(q, 13) if ftype == "iir" else ((q,) if q > 1 else ())
    out = signal
    for stage in stages:
        # sosfiltfilt of the order-8 Chebyshev (4 sections) pads 27 samples; the FIR path
        # (resample_poly) needs no padding
        if ftype == "iir" and out.shape[-1] <= 27:
            raise ValueError(
                f"x is too short ({signal.shape[-1]} samples) to decimate by factor={q} with ftype={ftype!r}"
            )
        out = np.asarray(
            sp_signal.decimate(out, stage, ftype=ftype, axis=-1, zero_phase=True), dtype=np.float64
        )
    return DecimationResult(
        x=np.ascontiguousarray(out),
        fs_hz=fs_value / q,
        fs_in_hz=fs_value,
        factor=q,
        stages=stages,
        ftype=ftype,
        unit=unit,
    )
