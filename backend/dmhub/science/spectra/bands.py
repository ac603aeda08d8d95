"""Band power, 1/n-octave bands, cumulative RMS and smoothing of a PSD (§6.3.1.1)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from dmhub.science.spectra.auto_spectra import PsdResult
from dmhub.science.spectra.segments import _INTEGER_TOLERANCE, BandEdges, FloatArray, OctaveBase
from dmhub.science.validate import is_integer


def _bin_cells(psd: PsdResult) -> tuple[FloatArray, FloatArray]:
    """Cell ``[f_k - Δf/2, f_k + Δf/2]`` of each bin, clipped to ``[0, fs/2]``."""
    half = 0.5 * psd.df_hz
    lower = np.maximum(psd.freq_hz - half, 0.0)
    upper = np.minimum(psd.freq_hz + half, 0.5 * psd.fs_hz)
    return lower, upper


def band_weights(
    psd: PsdResult, f1_hz: float, f2_hz: float, *, edges: BandEdges = "fractional"
) -> FloatArray:
    """Weight of each bin in the band ``[f1, f2]`` (see :func:`band_power`)."""
    nyquist = 0.5 * psd.fs_hz
    for name, value in (("f1_hz", f1_hz), ("f2_hz", f2_hz)):
        if not math.isfinite(float(value)):
            raise ValueError(f"{name}={value!r} must be finite")
        if float(value) < 0:
            raise ValueError(f"{name}={value!r} must be >= 0 Hz")
        if float(value) > nyquist * (1 + _INTEGER_TOLERANCE):
            raise ValueError(f"{name}={value!r} is above the Nyquist frequency ({nyquist:g} Hz)")
    f1, f2 = float(f1_hz), float(f2_hz)
    if not f1 < f2:
        raise ValueError(f"f1_hz={f1_hz!r} must be below f2_hz={f2_hz!r}")
    if edges == "fractional":
        lower, upper = _bin_cells(psd)
        covered = np.clip(np.minimum(upper, f2) - np.maximum(lower, f1), 0.0, None)
        return np.asarray(covered / (upper - lower), dtype=np.float64)
    if edges == "whole":
        tol = _INTEGER_TOLERANCE * psd.df_hz
        inside = (psd.freq_hz >= f1 - tol) & (psd.freq_hz <= f2 + tol)
        return inside.astype(np.float64)
    raise ValueError(f"edges={edges!r} is not one of fractional, whole")


@dataclass(frozen=True)
class BandPowerResult:
    """Band power ``P_s(f1 < f < f2)`` (eq. 6.3.1.1-11) or band RMS ``sqrt(P_s)`` (§6.3.1.1 (5)).

    Attributes
    ----------
    value : float | NDArray[np.float64]
        Band power [unit²] (``quantity="power"``) or band RMS [unit rms] (``quantity="rms"``); a float
        for a single-channel PSD, else an array of the PSD's leading (channel) shape.
    quantity : str
        ``"power"`` or ``"rms"``.
    unit : str
        Unit of the signal (the PSD is in unit²/Hz); :attr:`value_unit` is the unit of ``value``.
    f1_hz, f2_hz : float
        Band limits used [Hz].
    edges : str
        ``"fractional"`` or ``"whole"`` (see :func:`band_power`).
    bins : NDArray[np.int64]
        ``(n_bins,)`` indices of the bins that contributed (non-zero weight).
    weights : NDArray[np.float64]
        ``(n_bins,)`` their weights: the fraction of each bin's cell inside the band (``"fractional"``)
        or 1 (``"whole"``).
    df_hz : float
        Bin width ``fs / Nfft`` [Hz]; ``P_s = Δf · Σ_k weight_k · PSD_k``.
    """

    value: float | FloatArray
    quantity: str
    unit: str
    f1_hz: float
    f2_hz: float
    edges: str
    bins: NDArray[np.int64]
    weights: FloatArray
    df_hz: float

    @property
    def value_unit(self) -> str:
        """Unit of :attr:`value`: ``"unit^2"`` for power, ``"unit rms"`` for rms (``""`` if unitless)."""
        if not self.unit:
            return ""
        u = self.unit if " " not in self.unit else f"({self.unit})"
        return f"{u}^2" if self.quantity == "power" else f"{self.unit} rms"


def _band_power(psd: PsdResult, f1_hz: float, f2_hz: float, edges: BandEdges) -> BandPowerResult:
    weights = band_weights(psd, f1_hz, f2_hz, edges=edges)
    power = np.asarray(psd.psd @ weights, dtype=np.float64) * psd.df_hz
    bins = np.flatnonzero(weights > 0).astype(np.int64)
    return BandPowerResult(
        value=float(power) if power.ndim == 0 else power,
        quantity="power",
        unit=psd.unit,
        f1_hz=float(f1_hz),
        f2_hz=float(f2_hz),
        edges=str(edges),
        bins=bins,
        weights=np.asarray(weights[bins], dtype=np.float64),
        df_hz=psd.df_hz,
    )


def band_power(
    psd: PsdResult, f1_hz: float, f2_hz: float, *, edges: BandEdges = "fractional"
) -> BandPowerResult:
    """Band power ``P_s(f1 < f < f2) = ∫ E(f) df`` over ``[f1, f2]`` (eq. 6.3.1.1-11) [unit²].

    Each bin ``k`` stands for the cell ``[f_k - Δf/2, f_k + Δf/2]`` clipped to ``[0, fs/2]`` and
    carries the power ``PSD_k·Δf`` (the DC and Nyquist bins keep their full ``PSD·Δf``: their one-sided
    density was not doubled, so this is what sums to the variance).

    * ``edges="fractional"`` (default): a bin contributes ``PSD_k·Δf`` times the fraction of its cell
      inside ``[f1, f2]``. Adjacent bands add up exactly, ``[0, fs/2]`` gives the whole power
      (Parseval), and the result is continuous in ``f1`` and ``f2``.
    * ``edges="whole"``: bins with ``f1 <= f_k <= f2`` contribute fully, the others not at all.

    Parameters
    ----------
    psd : PsdResult
    f1_hz, f2_hz : float
        Band limits, ``0 <= f1 < f2 <= fs/2`` [Hz].
    edges : {"fractional", "whole"}

    Returns
    -------
    BandPowerResult
        ``value`` [unit²]: a float for a single-channel PSD, else an array of the leading (channel)
        shape; with the band, the bins and weights used and ``Δf``.
    """
    return _band_power(psd, f1_hz, f2_hz, edges)


def band_rms(
    psd: PsdResult, f1_hz: float, f2_hz: float, *, edges: BandEdges = "fractional"
) -> BandPowerResult:
    """Band RMS ``sqrt(P_s(f1, f2))`` [unit rms] (§6.3.1.1 (5), eq. 6.3.1.1-11); bins as in
    :func:`band_power`. Returns a :class:`BandPowerResult` with ``quantity="rms"``."""
    power = _band_power(psd, f1_hz, f2_hz, edges)
    value = power.value
    rms: float | FloatArray = math.sqrt(value) if isinstance(value, float) else np.sqrt(value)
    return replace(power, value=rms, quantity="rms")


@dataclass(frozen=True)
class OctaveBandResult:
    """Power per 1/b-octave band.

    Attributes
    ----------
    centre_hz, lower_hz, upper_hz : NDArray[np.float64]
        ``(n_bands,)`` exact mid-band and edge frequencies [Hz] (IEC 61260-1 formulas, not the rounded
        nominal labels such as 31.5 Hz).
    power : NDArray[np.float64]
        ``(..., n_bands)`` band power [unit²] (fractional edges, :func:`band_power`).
    rms : NDArray[np.float64]
        ``sqrt(power)`` [unit rms].
    fraction : int
        ``b`` of 1/b octave.
    base : int
        10: octave ratio ``G = 10^(3/10)`` (IEC 61260-1 recommended); 2: ``G = 2``.
    unit : str
        Unit of ``rms`` (``power`` is in unit²).
    f_min_hz, f_max_hz : float | None
        The range the bands were chosen in [Hz] (only bands entirely inside it are returned).
    df_hz : float | None
        Bin width of the PSD [Hz].
    edges : str
        Always ``"fractional"`` (:func:`band_power`).
    """

    centre_hz: FloatArray
    lower_hz: FloatArray
    upper_hz: FloatArray
    power: FloatArray
    rms: FloatArray
    fraction: int
    base: int
    unit: str
    f_min_hz: float | None = None
    f_max_hz: float | None = None
    df_hz: float | None = None
    edges: str = "fractional"


def octave_band_edges(
    f_min_hz: float, f_max_hz: float, *, fraction: int = 3, base: OctaveBase = 10
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Centre, lower and upper frequencies of the 1/b-octave bands lying entirely in ``[f_min, f_max]``.

    IEC 61260-1 (reference 1000 Hz): ``f_m = 1000·G^(x/b)`` for odd ``b``, ``1000·G^((2x+1)/(2b))`` for
    even ``b``; edges ``f_m·G^(∓1/(2b))``; ``G = 10^(3/10)`` (base 10) or 2 (base 2).
    """
    if not is_integer(fraction) or fraction < 1:
        raise ValueError(f"fraction={fraction!r} must be a positive integer (1 = octave, 3 = third-octave)")
    if base not in (10, 2):
        raise ValueError(f"base={base!r} must be 10 or 2")
    if not (math.isfinite(f_min_hz) and f_min_hz > 0):
        raise ValueError(f"f_min_hz={f_min_hz!r} must be a positive frequency")
    if not (math.isfinite(f_max_hz) and f_max_hz > f_min_hz):
        raise ValueError(f"f_max_hz={f_max_hz!r} must be above f_min_hz={f_min_hz!r}")
    ratio = 10.0**0.3 if base == 10 else 2.0
    b = int(fraction)
    # exponent of G for the band centre: e(x) = x/b (odd b) or (2x+1)/(2b) (even b)
    offset = 0.0 if b % 2 == 1 else 0.5
    lo_exp = math.log(f_min_hz / 1000.0, ratio)
    hi_exp = math.log(f_max_hz / 1000.0, ratio)
    # need (x + offset)/b - 1/(2b) >= lo_exp and (x + offset)/b + 1/(2b) <= hi_exp
    x_first = math.ceil(b * lo_exp + 0.5 - offset - _INTEGER_TOLERANCE)
    x_last = math.floor(b * hi_exp - 0.5 - offset + _INTEGER_TOLERANCE)
    if x_last < x_first:
        raise ValueError(
            f"no complete 1/{b}-octave band fits between f_min_hz={f_min_hz:g} and f_max_hz={f_max_hz:g}"
        )
    x = np.arange(x_first, x_last + 1, dtype=np.float64)
    centre = 1000.0 * ratio ** ((x + offset) / b)
    half = ratio ** (1.0 / (2 * b))
    return centre, centre / half, centre * half


def octave_band_power(
    psd: PsdResult,
    *,
    fraction: int = 3,
    base: OctaveBase = 10,
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
) -> OctaveBandResult:
    """Band power per 1/b-octave band (eq. 6.3.1.1-11 per band), IEC 61260-1 base-10 bands by default.

    Parameters
    ----------
    psd : PsdResult
    fraction : int
        ``b``: 1 octave, 3 third-octave, …
    base : {10, 2}
        Octave ratio ``10^(3/10)`` (default, IEC 61260-1) or exactly 2.
    f_min_hz, f_max_hz : float, optional
        Only bands entirely inside ``[f_min, f_max]`` are returned; defaults ``Δf`` (keeps the DC bin
        out) and ``fs/2``. Bands narrower than a few ``Δf`` are poorly resolved (fractional bins).

    Returns
    -------
    OctaveBandResult
    """
    f_min = psd.df_hz if f_min_hz is None else float(f_min_hz)
    f_max = 0.5 * psd.fs_hz if f_max_hz is None else float(f_max_hz)
    if f_max > 0.5 * psd.fs_hz * (1 + _INTEGER_TOLERANCE):
        raise ValueError(f"f_max_hz={f_max_hz!r} is above the Nyquist frequency ({0.5 * psd.fs_hz:g} Hz)")
    centre, lower, upper = octave_band_edges(f_min, f_max, fraction=fraction, base=base)
    weights = np.stack(
        [
            band_weights(psd, float(lo), min(float(hi), 0.5 * psd.fs_hz))
            for lo, hi in zip(lower, upper, strict=True)
        ]
    )
    power = np.asarray(psd.psd @ weights.T, dtype=np.float64) * psd.df_hz
    return OctaveBandResult(
        centre_hz=centre,
        lower_hz=lower,
        upper_hz=upper,
        power=power,
        rms=np.sqrt(power),
        fraction=int(fraction),
        base=int(base),
        unit=psd.unit,
        f_min_hz=f_min,
        f_max_hz=f_max,
        df_hz=psd.df_hz,
    )


@dataclass(frozen=True)
class CumulativeRmsResult:
    """Cumulative RMS ``sqrt(Σ_{j<=k} PSD_j Δf)`` against frequency.

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        Frequencies [Hz].
    rms : NDArray[np.float64]
        ``(..., n_freq)``: RMS of everything from DC up to and including bin ``k`` (whole bins), [unit
        rms]; the last value is the total RMS (Parseval).
    unit : str
    source : PsdResult
    """

    freq_hz: FloatArray
    rms: FloatArray
    unit: str
    source: PsdResult


def cumulative_rms(psd: PsdResult) -> CumulativeRmsResult:
    """Cumulative RMS vs frequency: ``sqrt(Δf Σ_{j=0}^{k} PSD_j)`` (eq. 6.3.1.1-10 up to ``f_k``)."""
    return CumulativeRmsResult(
        freq_hz=psd.freq_hz,
        rms=np.sqrt(np.cumsum(psd.psd, axis=-1) * psd.df_hz),
        unit=psd.unit,
        source=psd,
    )


def smooth_psd(psd: PsdResult, n: int) -> PsdResult:
    """Average each estimate with its ``n`` neighbours on each side (eq. 8.2-7).

    ``Ŝ(ω_k) = 1/(2n+1) Σ_{m=-n}^{n} S̃(ω_{k+m})``. At the ends of the spectrum the sum runs only over
    the bins that exist (``max(0, k-n) … min(K-1, k+n)``) and is divided by their number — a truncated,
    one-sided-shrunk average, no padding. Summation is direct (no running sums), so bins many decades
    below a peak keep full relative precision.

    Parameters
    ----------
    psd : PsdResult
    n : int
        Half-width (``2n + 1`` estimates averaged); 0 returns the PSD unchanged.

    Returns
    -------
    PsdResult
        Same grid, ``processing`` extended with ``"smooth(n=…)"``.
    """
    if not is_integer(n) or n < 0:
        raise ValueError(f"n={n!r} must be a non-negative integer (2n+1 bins averaged)")
    n_freq = psd.psd.shape[-1]
    half = min(int(n), n_freq - 1)
    total = psd.psd.copy()
    count = np.ones(n_freq, dtype=np.float64)
    for m in range(1, half + 1):
        total[..., m:] += psd.psd[..., :-m]
        total[..., :-m] += psd.psd[..., m:]
        count[m:] += 1.0
        count[:-m] += 1.0
    return replace(psd, psd=total / count, processing=(*psd.processing, f"smooth(n={int(n)})"))
