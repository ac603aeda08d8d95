"""Lines from a PSD (App. VI): detection above the noise floor, floor-subtracted band power, amplitude
``A = sqrt(2 P)``, centroid or log-parabola frequency, and the uncertainty ``σ_P`` of each line.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from dmhub.science.lines._common import (
    MAIN_LOBE_HALF_WIDTH_BINS,
    FloorEstimator,
    PsdLike,
    RefineMethod,
    find_peaks,
    median_filter,
    uniform_filter1d,
)
from dmhub.science.lines.references import ReferenceFrequency
from dmhub.science.validate import check_positive
from dmhub.science.windows import get_window


@dataclass(frozen=True)
class SpectralLine:
    """One line of a line table.

    Attributes
    ----------
    frequency_hz : float
        Refined line frequency [Hz].
    rms : float
        ``sqrt(Σ PSD·Δf − N̂·B)`` over bins ``first_bin … last_bin`` (floor subtracted, the default), or
        ``sqrt(Σ PSD·Δf)`` [unit rms]; with ``method="lsq"`` ``A/√2`` of the time-domain fit.
    amplitude_0p : float
        ``√2 · rms`` [unit, 0-p] — the amplitude of the equivalent sine.
    prominence_db : float
        Peak bin above the running-median (detection) floor, ``10·log10(PSD_k0 / median_k0)`` [dB].
    peak_bin, first_bin, last_bin : int
        Peak bin and the bins summed for ``rms``.
    label, order_h, reference_hz
        Matched reference (``None`` until labelled or when nothing matched within tolerance).
    snr_db : float
        Line S/N in its band, ``10·log10(P / (N̂·B))`` with ``B = (2h + 1)·Δf`` and ``N̂`` the (mean) floor
        [dB]; ``-inf`` when the floor-subtracted power is 0.
    rms_std, amplitude_0p_std : float
        One standard deviation of ``rms`` and ``amplitude_0p`` (:func:`line_power_variance`; for ``lsq`` the
        Cramér-Rao bound ``σ_A = sqrt(N̂/T)``) [unit]; ``nan`` when the segment grid is unknown or the PSD
        was not a mean of segments.
    frequency_std_hz : float
        Standard deviation of ``frequency_hz`` (``lsq`` only: ``sqrt(3·N̂ / (π²·A²·T³))``) [Hz], else ``nan``.
    phase_rad, phase_std_rad : float | None
        Sine phase ``φ`` of ``A·sin(2π f t + φ)`` with ``t = 0`` at the first sample, and its standard
        deviation ``2·σ_A / A`` [rad] (``lsq`` only; ``None`` from a PSD, which has no phase).
    """

    frequency_hz: float
    rms: float
    amplitude_0p: float
    prominence_db: float
    peak_bin: int
    first_bin: int
    last_bin: int
    label: str | None = None
    order_h: float | None = None
    reference_hz: float | None = None
    snr_db: float = math.nan
    rms_std: float = math.nan
    amplitude_0p_std: float = math.nan
    frequency_std_hz: float = math.nan
    phase_rad: float | None = None
    phase_std_rad: float | None = None


@dataclass(frozen=True)
class LineTable:
    """Lines of one channel, by increasing frequency. ``channel`` indexes the PSD's leading axes."""

    channel: tuple[int, ...]
    lines: tuple[SpectralLine, ...]

    @property
    def frequency_hz(self) -> NDArray[np.float64]:
        return np.array([line.frequency_hz for line in self.lines], dtype=np.float64)

    @property
    def rms(self) -> NDArray[np.float64]:
        return np.array([line.rms for line in self.lines], dtype=np.float64)

    @property
    def amplitude_0p(self) -> NDArray[np.float64]:
        return np.array([line.amplitude_0p for line in self.lines], dtype=np.float64)

    @property
    def labels(self) -> tuple[str | None, ...]:
        return tuple(line.label for line in self.lines)

    def by_label(self, label: str) -> SpectralLine | None:
        """The strongest line labelled ``label``, or ``None``."""
        matches = [line for line in self.lines if line.label == label]
        return max(matches, key=lambda line: line.rms) if matches else None


@dataclass(frozen=True)
class LineExtraction:
    """Line tables of every channel and the parameters that produced them.

    Attributes
    ----------
    tables : tuple[LineTable, ...]
        One per channel, in C order of the leading axes (``channel_shape``).
    channel_shape : tuple[int, ...]
        Leading axes of the PSD.
    freq_hz : NDArray[np.float64]
        Frequency grid of the PSD.
    floor_psd : NDArray[np.float64]
        ``(..., n_freq)`` noise floor used for the line powers and S/N [unit²/Hz]: the running mean of the
        bins outside the detected lines' lobes (``floor_estimator="mean"``) or the running median.
    detection_floor_psd : NDArray[np.float64]
        ``(..., n_freq)`` running median that peaks are detected against (``prominence_db``).
    df_hz, window, half_width_bins, prominence_db, floor_window_hz, floor_window_bins, refine,
    subtract_floor, f_min_hz, f_max_hz, unit
        Parameters used. With ``subtract_floor`` (the default) the floor power ``floor_k0 · (2h+1) · Δf``
        was taken off each line's band power (clipped at 0).
    floor_estimator : str
        ``"mean"`` or ``"median"``.
    method : str
        ``"psd"`` (band power) or ``"lsq"`` (refined on the time data by :func:`refine_lines_lsq`).
    n_segments : int | None
        Segments averaged in the PSD (for the uncertainties), ``None`` if unknown.
    references : tuple[ReferenceFrequency, ...] | None
        References the lines were labelled against (including the sum/difference tones tried).
    tolerance_hz, tolerance_rel : float | None
        Labelling tolerance: a line matches when ``|f - f_ref| ≤ max(tolerance_hz, tolerance_rel·f_ref)``.
    """

    tables: tuple[LineTable, ...]
    channel_shape: tuple[int, ...]
    freq_hz: NDArray[np.float64]
    floor_psd: NDArray[np.float64]
    df_hz: float
    window: str
    half_width_bins: int
    prominence_db: float
    floor_window_hz: float
    floor_window_bins: int
    refine: str
    subtract_floor: bool
    f_min_hz: float
    f_max_hz: float
    unit: str
    references: tuple[ReferenceFrequency, ...] | None = None
    tolerance_hz: float | None = None
    tolerance_rel: float | None = None
    detection_floor_psd: NDArray[np.float64] | None = None
    floor_estimator: str = "mean"
    method: str = "psd"
    n_segments: int | None = None

    def table(self, channel: tuple[int, ...] | int = ()) -> LineTable:
        """Line table of one channel (index into the leading axes)."""
        index = (channel,) if isinstance(channel, int) else tuple(channel)
        for table in self.tables:
            if table.channel == index:
                return table
        raise ValueError(f"channel={channel!r} is not an index into channel_shape={self.channel_shape}")


def extract_lines(
    spectrum: PsdLike,
    *,
    prominence_db: float = 10.0,
    floor_window_hz: float | None = None,
    half_width_bins: int | None = None,
    refine: RefineMethod = "centroid",
    subtract_floor: bool = True,
    floor_estimator: FloorEstimator = "mean",
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
) -> LineExtraction:
    """Lines of a one-sided PSD (a :class:`~dmhub.science.spectra.PsdResult`); see the module notes.

    Parameters
    ----------
    spectrum : PsdResult
        One-sided PSD ``(..., n_freq)`` [unit²/Hz] with its grid, bin width, window, ``nfft`` and
        ``segment_samples`` (for the main-lobe width under zero padding); its ``n_segments``, ``overlap``,
        ``periodic``, ``fs_hz`` and ``average``, when present, give the per-line uncertainties.
    prominence_db, floor_window_hz, half_width_bins, refine, subtract_floor, floor_estimator, f_min_hz, f_max_hz
        As for :func:`extract_lines_from_arrays`.

    Returns
    -------
    LineExtraction
    """
    zero_padding = spectrum.nfft / spectrum.segment_samples if spectrum.segment_samples > 0 else 1.0
    n_segments = getattr(spectrum, "n_segments", None)
    overlap = getattr(spectrum, "overlap", None)
    step = None
    if n_segments is not None and overlap is not None:
        shared = min(
            math.floor(float(overlap) * spectrum.segment_samples + 1e-9), spectrum.segment_samples - 1
        )
        step = spectrum.segment_samples - shared
    return extract_lines_from_arrays(
        spectrum.freq_hz,
        spectrum.psd,
        df_hz=spectrum.df_hz,
        window=spectrum.window,
        zero_padding=zero_padding,
        prominence_db=prominence_db,
        floor_window_hz=floor_window_hz,
        half_width_bins=half_width_bins,
        refine=refine,
        subtract_floor=subtract_floor,
        floor_estimator=floor_estimator,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        unit=spectrum.unit,
        segment_samples=spectrum.segment_samples if n_segments is not None else None,
        nfft=spectrum.nfft,
        n_segments=None if n_segments is None else int(n_segments),
        step_samples=step,
        periodic=bool(getattr(spectrum, "periodic", False)),
        average=str(getattr(spectrum, "average", "mean")),
    )


def _validate_grid(freq_hz: NDArray[np.float64], psd: NDArray[np.float64], df_hz: float) -> None:
    if freq_hz.ndim != 1 or freq_hz.size < 3:
        raise ValueError(f"freq_hz must be a 1-D grid of at least 3 bins, got shape {freq_hz.shape}")
    if psd.ndim < 1 or psd.shape[-1] != freq_hz.size:
        raise ValueError(f"psd has shape {psd.shape}; its last axis must match freq_hz ({freq_hz.size} bins)")
    if not np.all(np.isfinite(psd)) or np.any(psd < 0):
        raise ValueError("psd must be finite and non-negative")
    if not np.allclose(np.diff(freq_hz), df_hz, rtol=1e-9, atol=0.0):
        raise ValueError(f"df_hz={df_hz!r} does not match the spacing of freq_hz")


@dataclass(frozen=True)
class LineVarianceFactors:
    """Window and segment-grid factors of the variance of a line's floor-subtracted band power.

    With ``N`` the one-sided noise PSD [unit²/Hz] at the line, ``P`` the line power [unit²] and
    ``K`` segments (see :func:`line_power_variance`):

    ``var P̂ = 2·N·P·fs·cross / K_cross + (N·Δf)²·(band + B_bins²·all_lags / n_floor) / K_noise``.

    Attributes
    ----------
    cross : float
        ``Σw⁴ / (Σw²)²`` [1/sample] — the noise × line term (1/n for a rectangular window).
    band : float
        ``Σ_{k,l ∈ band} |ρ_{k−l}|²`` with the bin correlation ``ρ_d = Σ w_t² e^{−i2πdt/nfft} / Σw²``
        (``2h + 1`` for uncorrelated bins).
    all_lags : float
        ``Σ_d |ρ_d|²`` — variance factor of one floor bin of the mean floor.
    k_cross, k_noise : float
        Effective numbers of averages of the two terms: ``K / (1 + 2 Σ_{j≥1} (1 − j/K) c(jD))`` with
        ``c(D) = Σ w_t² w_{t+D}² / Σ w⁴`` (line term) and ``(Σ w_t w_{t+D} / Σ w²)²`` (noise term), ``D``
        the segment step.
    """

    cross: float
    band: float
    all_lags: float
    k_cross: float
    k_noise: float


def line_variance_factors(
    *,
    window: str,
    segment_samples: int,
    nfft: int,
    step_samples: int,
    n_segments: int,
    half_width_bins: int,
    periodic: bool = False,
) -> LineVarianceFactors:
    """Factors of :class:`LineVarianceFactors` for one window and segment grid.

    Derivation (a sine ``A sin(ωt + φ)`` in white noise of variance ``σ² = N·fs/2``): the band power of
    one segment is ``c·Σ_band |S_k + E_k|²`` with ``c = 2 / (nfft·Σw²)``. Its mean is ``P + N·B``; its
    fluctuation is the cross term ``2c·Re Σ S_k* E_k = (2/Σw²)·Σ_t w_t² s_t e_t`` (variance
    ``4σ²·P·Σw⁴/(Σw²)² = 2·N·P·fs·Σw⁴/(Σw²)²``, which for a rectangular window is the least-squares
    bound ``σ_A² = 2σ²/n``) plus the noise-only term ``c·Σ_band |E_k|²`` (variance
    ``(N·Δf)²·Σ_{k,l} |ρ_{k−l}|²``, complex Gaussian bins). Subtracting the floor ``N̂·B``, ``N̂`` the mean
    of ``n_floor`` bins, adds ``(N·B)²·Σ_d |ρ_d|² / n_floor``. Overlapping segments share samples:
    the line term of two segments ``D`` apart correlates by ``c(D)``, the noise term by
    ``(Σ w_t w_{t+D}/Σw²)²`` (Welch 1967).
    """
    m, n, d, k, h = int(segment_samples), int(nfft), int(step_samples), int(n_segments), int(half_width_bins)
    if m < 2 or n < m or d < 1 or k < 1 or h < 1:
        raise ValueError(
            f"segment_samples={segment_samples!r}, nfft={nfft!r}, step_samples={step_samples!r}, "
            f"n_segments={n_segments!r} and half_width_bins={half_width_bins!r} must describe a segment grid"
        )
    w = get_window(window, m, periodic=periodic)
    w2 = w * w
    s2 = float(np.sum(w2))
    s4 = float(np.sum(w2 * w2))
    rho2 = np.abs(np.fft.fft(w2, n=n) / s2) ** 2
    lags = np.arange(-2 * h, 2 * h + 1)
    band = float(np.sum((2 * h + 1 - np.abs(lags)) * rho2[lags % n]))
    all_lags = float(np.sum(rho2))

    def effective(correlation: NDArray[np.float64]) -> float:
        j = np.arange(1, k)
        return k / (1.0 + 2.0 * float(np.sum((1.0 - j / k) * correlation)))

    shifts = d * np.arange(1, k)
    c_cross = np.zeros(shifts.size)
    c_noise = np.zeros(shifts.size)
    for i, shift in enumerate(shifts):
        if shift >= m:
            break
        c_cross[i] = float(np.dot(w2[: m - shift], w2[shift:])) / s4
        c_noise[i] = (float(np.dot(w[: m - shift], w[shift:])) / s2) ** 2
    return LineVarianceFactors(
        cross=s4 / s2**2,
        band=band,
        all_lags=all_lags,
        k_cross=effective(c_cross),
        k_noise=effective(c_noise),
    )


def line_power_variance(
    power: float,
    floor_psd: float,
    *,
    fs_hz: float,
    df_hz: float,
    factors: LineVarianceFactors,
    n_floor_bins: int,
    half_width_bins: int,
) -> float:
    """Variance of a line's floor-subtracted band power ``P̂ = Σ_band PSD·Δf − N̂·B`` [unit⁴].

    ``var P̂ = 2·N·P·fs·Σw⁴/(Σw²)² / K_cross + (N·Δf)²·(Σ_band|ρ|² + (2h+1)²·Σ|ρ|²/n_floor) / K_noise``
    (:func:`line_variance_factors`). In terms of the band S/N ``= P/(N·B)`` and, for a rectangular
    window without overlap, ``σ_P/P ≈ sqrt(2 / ((2h+1)·S/N·K))`` at high S/N: the amplitude's
    ``σ_A/A = σ_P/(2P)`` falls as ``1/sqrt(S/N · K)``.
    """
    n_line = 2 * half_width_bins + 1
    cross = 2.0 * floor_psd * max(power, 0.0) * fs_hz * factors.cross / factors.k_cross
    noise = (
        (floor_psd * df_hz) ** 2
        * (factors.band + n_line**2 * factors.all_lags / max(n_floor_bins, 1))
        / factors.k_noise
    )
    return cross + noise


def _amplitude_std(power: float, power_std: float) -> float:
    """σ of ``rms = sqrt(P)`` from σ of ``P``: ``σ_P / (2·sqrt(P))`` (linearised), ``sqrt(σ_P)`` near 0."""
    if not math.isfinite(power_std):
        return math.nan
    if power > power_std:
        return power_std / (2.0 * math.sqrt(power))
    return math.sqrt(power_std)


def _mean_floor(
    p2: NDArray[np.float64],
    median: NDArray[np.float64],
    peaks_per_row: Sequence[NDArray[np.intp]],
    exclude_half_width: int,
    floor_bins: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Running mean over ``floor_bins`` of the bins outside ``±exclude_half_width`` of every peak, and the
    number of bins it averaged (the running median where a window holds none)."""
    usable = np.ones_like(p2)
    n_freq = p2.shape[-1]
    for row, peaks in enumerate(peaks_per_row):
        for k0 in peaks:
            usable[
                row, max(0, int(k0) - exclude_half_width) : min(n_freq, int(k0) + exclude_half_width + 1)
            ] = 0.0
    total = uniform_filter1d(p2 * usable, size=floor_bins, axis=-1, mode="constant", cval=0.0)
    count = uniform_filter1d(usable, size=floor_bins, axis=-1, mode="constant", cval=0.0)
    n_bins = np.rint(count * floor_bins)
    mean = np.where(n_bins >= 1, total / np.maximum(count, 1e-300), median)
    return mean, n_bins


def extract_lines_from_arrays(
    freq_hz: NDArray[np.floating],
    psd: NDArray[np.floating],
    *,
    df_hz: float,
    window: str,
    zero_padding: float = 1.0,
    prominence_db: float = 10.0,
    floor_window_hz: float | None = None,
    half_width_bins: int | None = None,
    refine: RefineMethod = "centroid",
    subtract_floor: bool = True,
    floor_estimator: FloorEstimator = "mean",
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
    unit: str = "",
    segment_samples: int | None = None,
    nfft: int | None = None,
    n_segments: int | None = None,
    step_samples: int | None = None,
    periodic: bool = False,
    average: str = "mean",
) -> LineExtraction:
    """Lines of a one-sided PSD given as arrays.

    Parameters
    ----------
    freq_hz : array_like, shape (n_freq,)
        Uniform frequency grid [Hz], spacing ``df_hz``.
    psd : array_like, shape (..., n_freq)
        One-sided PSD [unit²/Hz]; leading axes are channels.
    df_hz : float
        Bin width [Hz].
    window : str
        Window the PSD was computed with (selects the default main-lobe width).
    zero_padding : float
        ``nfft / segment_samples`` (≥ 1): widens the default main lobe accordingly.
    prominence_db : float
        Minimum height of a line's peak bin above the running-median floor [dB] (> 0).
    floor_window_hz : float, optional
        Width of the running floor [Hz]; default ``15 · (2h + 1)`` bins. It must cover at least
        ``3 · (2h + 1)`` bins so that a line does not lift its own floor.
    half_width_bins : int, optional
        Main-lobe half width ``h`` [bins]; default from :data:`MAIN_LOBE_HALF_WIDTH_BINS` ×
        ``zero_padding``, rounded up.
    refine : {"centroid", "parabolic-log"}
        Frequency refinement: power-weighted centroid over the ``2h + 1`` bins, or the vertex of a
        parabola through ``ln PSD`` at the peak bin and its neighbours.
    subtract_floor : bool
        Take the floor power ``floor_k0 · Δf`` per bin off the line's band power (and centroid weights).
        Default ``True``: without it a line at band S/N ``ρ`` reads ``sqrt(1 + 1/ρ)`` high (+4.9 % at
        10 dB).
    floor_estimator : {"mean", "median"}
        ``"mean"`` (default): running mean of the bins outside ``±2h`` of every detected peak — unbiased
        for any number of averages. ``"median"``: the running median, which reads low by the median of
        ``χ²_ν/ν`` (``ν ≈ 2 K``; 0.69 for a single periodogram).
    f_min_hz, f_max_hz : float, optional
        Only peaks in ``[f_min_hz, f_max_hz]`` are reported (default: the whole grid).
    unit : str
        Unit of the quantity (the PSD is unit²/Hz).
    segment_samples, nfft, n_segments, step_samples, periodic, average
        Segment grid of the PSD. With ``segment_samples``, ``n_segments`` and ``step_samples`` given and
        ``average="mean"`` each line gets ``rms_std`` / ``amplitude_0p_std`` (:func:`line_power_variance`);
        otherwise they are ``nan``.

    Returns
    -------
    LineExtraction
    """
    freq = np.asarray(freq_hz, dtype=np.float64)
    p = np.asarray(psd, dtype=np.float64)
    df = check_positive("df_hz", df_hz)
    _validate_grid(freq, p, df)
    if window not in MAIN_LOBE_HALF_WIDTH_BINS and half_width_bins is None:
        raise ValueError(
            f"window={window!r} has no default main-lobe width; give half_width_bins "
            f"(known windows: {', '.join(MAIN_LOBE_HALF_WIDTH_BINS)})"
        )
    if not (isinstance(zero_padding, (int, float)) and math.isfinite(zero_padding) and zero_padding >= 1):
        raise ValueError(f"zero_padding={zero_padding!r} must be nfft / segment_samples >= 1")
    if half_width_bins is None:
        h = math.ceil(MAIN_LOBE_HALF_WIDTH_BINS[window] * zero_padding - 1e-9)
    else:
        if isinstance(half_width_bins, bool) or not (
            isinstance(half_width_bins, (int, np.integer)) and half_width_bins >= 1
        ):
            raise ValueError(f"half_width_bins={half_width_bins!r} must be a positive integer")
        h = int(half_width_bins)
    line_bins = 2 * h + 1
    prominence = check_positive("prominence_db", prominence_db)
    if floor_window_hz is None:
        floor_bins = 15 * line_bins
    else:
        floor_bins = round(check_positive("floor_window_hz", floor_window_hz) / df)
        if floor_bins < 3 * line_bins:
            raise ValueError(
                f"floor_window_hz={floor_window_hz!r} spans {floor_bins} bins, fewer than 3 line widths "
                f"(3 × {line_bins} bins = {3 * line_bins * df:.4g} Hz): a line would lift its own floor"
            )
    floor_bins += 1 - floor_bins % 2  # odd, centred
    if refine not in ("centroid", "parabolic-log"):
        raise ValueError(f"refine={refine!r} must be 'centroid' or 'parabolic-log'")
    if floor_estimator not in ("mean", "median"):
        raise ValueError(f"floor_estimator={floor_estimator!r} must be 'mean' or 'median'")
    lo_f = float(freq[0]) if f_min_hz is None else float(f_min_hz)
    hi_f = float(freq[-1]) if f_max_hz is None else float(f_max_hz)
    if not (math.isfinite(lo_f) and math.isfinite(hi_f) and lo_f < hi_f):
        raise ValueError(f"f_min_hz={f_min_hz!r} and f_max_hz={f_max_hz!r} must give a non-empty band")
    factors: LineVarianceFactors | None = None
    if (
        segment_samples is not None
        and n_segments is not None
        and step_samples is not None
        and average == "mean"
    ):
        factors = line_variance_factors(
            window=window,
            segment_samples=segment_samples,
            nfft=int(nfft) if nfft is not None else round(segment_samples * zero_padding),
            step_samples=step_samples,
            n_segments=n_segments,
            half_width_bins=h,
            periodic=periodic,
        )
    fs_hz = df * (int(nfft) if nfft is not None else round((segment_samples or 0) * zero_padding))

    lead = p.shape[:-1]
    n_freq = freq.size
    p2 = p.reshape(-1, n_freq)
    median = median_filter(p2, size=(1, floor_bins), mode="nearest")
    tiny = np.finfo(np.float64).tiny
    level_db = 10.0 * np.log10(np.maximum(p2, tiny))
    median_db = 10.0 * np.log10(np.maximum(median, tiny))
    rows = list(np.ndindex(*lead)) if lead else [()]
    peaks_per_row = [
        find_peaks(level_db[row], height=median_db[row] + prominence, distance=line_bins)[0]
        for row in range(len(rows))
    ]
    if floor_estimator == "mean":
        floor, n_floor = _mean_floor(p2, median, peaks_per_row, 2 * h, floor_bins)
    else:
        floor, n_floor = median, np.full(p2.shape, float(floor_bins))
    tables: list[LineTable] = []
    for row, channel in enumerate(rows):
        lines: list[SpectralLine] = []
        for k0 in peaks_per_row[row]:
            if not (lo_f <= freq[k0] <= hi_f):
                continue
            first = max(0, int(k0) - h)
            last = min(n_freq - 1, int(k0) + h)
            band = p2[row, first : last + 1]
            n0 = float(floor[row, k0])
            if subtract_floor:
                band = np.maximum(band - n0, 0.0)
            gross = float(np.sum(p2[row, first : last + 1])) * df
            net = gross - n0 * (last - first + 1) * df
            power = max(net, 0.0) if subtract_floor else gross
            if refine == "centroid" and float(np.sum(band)) > 0:
                frequency = float(np.dot(freq[first : last + 1], band) / np.sum(band))
            else:
                a, b, c = np.log(np.maximum(p2[row, max(k0 - 1, 0) : k0 + 2], tiny))[:3]
                curvature = a - 2 * b + c
                delta = 0.5 * (a - c) / curvature if curvature < 0 else 0.0
                frequency = float(freq[k0] + delta * df)
            noise_power = n0 * (last - first + 1) * df
            snr_db = (
                10.0 * math.log10(net / noise_power)
                if net > 0 and noise_power > 0
                else (math.inf if net > 0 else -math.inf)
            )
            rms_std = math.nan
            if factors is not None and fs_hz > 0:
                variance = line_power_variance(
                    max(net, 0.0),
                    n0,
                    fs_hz=fs_hz,
                    df_hz=df,
                    factors=factors,
                    n_floor_bins=int(n_floor[row, k0]),
                    half_width_bins=h,
                )
                if not subtract_floor:
                    variance -= (
                        (n0 * df) ** 2
                        * line_bins**2
                        * factors.all_lags
                        / max(int(n_floor[row, k0]), 1)
                        / factors.k_noise
                    )
                rms_std = _amplitude_std(power, math.sqrt(max(variance, 0.0)))
            rms = math.sqrt(power)
            lines.append(
                SpectralLine(
                    frequency_hz=frequency,
                    rms=rms,
                    amplitude_0p=math.sqrt(2.0) * rms,
                    prominence_db=float(level_db[row, k0] - median_db[row, k0]),
                    peak_bin=int(k0),
                    first_bin=first,
                    last_bin=last,
                    snr_db=snr_db,
                    rms_std=rms_std,
                    amplitude_0p_std=math.sqrt(2.0) * rms_std,
                )
            )
        tables.append(LineTable(channel=tuple(int(i) for i in channel), lines=tuple(lines)))
    return LineExtraction(
        tables=tuple(tables),
        channel_shape=tuple(lead),
        freq_hz=freq,
        floor_psd=floor.reshape(p.shape),
        df_hz=df,
        window=window,
        half_width_bins=h,
        prominence_db=prominence,
        floor_window_hz=floor_bins * df,
        floor_window_bins=floor_bins,
        refine=refine,
        subtract_floor=bool(subtract_floor),
        f_min_hz=lo_f,
        f_max_hz=hi_f,
        unit=unit,
        detection_floor_psd=median.reshape(p.shape),
        floor_estimator=floor_estimator,
        n_segments=n_segments,
    )
