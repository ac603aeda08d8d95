"""Time-frequency analysis: STFT spectrogram, waterfalls against speed, computed order tracking.

Table 8.1-1 sends transient / non-stationary signals to time-frequency analysis (STFT); §10.1.3.1 and
fig. 9.2-2 stack spectra against wheel speed (a *waterfall*) — from constant-speed steps or from one
coast-down with the speed from the tachometer — to show the 1N line growing as Ω², harmonics and bearing
lines along rays ``f = h·Ω`` and speed-independent structural resonances.

* :func:`spectrogram` — ``scipy.signal.ShortTimeFFT`` with ``scale_to="psd"`` and
  ``fft_mode="onesided2X"`` on exactly the segment grid of :func:`dmhub.science.spectra.psd_welch`
  (App. VI.2), so each column is the one-sided periodogram ``c_k |X_k|² / (fs Σw²)`` [unit²/Hz] of one
  segment and the time average of the columns *is* the Welch PSD.
* :func:`waterfall_from_runs` — one :func:`psd_welch` per constant-speed run with identical parameters,
  sorted by speed.
* :func:`speed_binned_waterfall` — one record with varying speed: segment periodograms (the
  spectrogram), each segment's mean speed from a speed channel or tach pulse times, averaged per speed bin.
* :func:`order_spectrum` — computed order tracking: the shaft angle ``θ(t)`` (integrated speed or
  interpolated pulse times), the signal resampled uniformly in angle with ``N`` samples/rev, then a Welch
  PSD over the angle axis, whose "frequency" is the order (cycles per revolution).
* :func:`order_lines` — the rays ``f = h·Ω/(2π)`` for plotting (h = 1, 2, … and the non-integer bearing
  orders of :func:`dmhub.science.lines.bearing_frequencies`).

Speeds are in rad/s inside (ARCHITECTURE convention 3); results also give rpm for display.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_callable
from dmhub.science.spectra import AverageName, make_segment_grid, psd_welch
from dmhub.science.units import RPM_PER_RAD_S
from dmhub.science.validate import as_signal, check_fs
from dmhub.science.windows import WindowName

cumulative_trapezoid = lazy_callable("scipy.integrate", "cumulative_trapezoid")
PchipInterpolator = lazy_callable("scipy.interpolate", "PchipInterpolator")
make_interp_spline = lazy_callable("scipy.interpolate", "make_interp_spline")
ShortTimeFFT = lazy_callable("scipy.signal", "ShortTimeFFT")

SpeedUnit = Literal["rad/s", "rpm"]


FloatArray = NDArray[np.float64]


def _require_segment(segment_samples: int | None, segment_s: float | None) -> None:
    if segment_samples is None and segment_s is None:
        raise ValueError("give segment_samples or segment_s: the segment length sets the frequency grid")


# ------------------------------------------------------------------------------------------- spectrogram


@dataclass(frozen=True)
class SpectrogramResult:
    """Short-time PSD (table 8.1-1, STFT), one-sided, [unit²/Hz].

    Attributes
    ----------
    time_s : NDArray[np.float64]
        ``(n_segments,)`` centre of each segment, ``(start + segment_samples/2) / fs`` [s] with sample 0
        at t = 0.
    freq_hz : NDArray[np.float64]
        ``(n_freq,)`` = ``rfftfreq(nfft, 1/fs)`` [Hz].
    psd : NDArray[np.float64]
        ``(..., n_freq, n_segments)`` periodogram of each segment [unit²/Hz] (leading axes: channels).
        ``psd.mean(axis=-1)`` equals :func:`psd_welch` with the same parameters.
    df_hz, fs_hz, window, periodic, segment_samples, step_samples, overlap, nfft, unit
        Parameters used (``step_samples = segment_samples - ⌊overlap·segment_samples⌋``).
    """

    time_s: FloatArray
    freq_hz: FloatArray
    psd: FloatArray
    df_hz: float
    fs_hz: float
    window: str
    periodic: bool
    segment_samples: int
    step_samples: int
    overlap: float
    nfft: int
    unit: str


def spectrogram(
    x: ArrayLike,
    fs: float,
    *,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
    unit: str = "",
) -> SpectrogramResult:
    """STFT spectrogram scaled as a one-sided PSD (``scipy.signal.ShortTimeFFT``, ``scale_to="psd"``).

    The segments are those of :func:`dmhub.science.spectra.psd_welch` (App. VI.2 segment grid: step
    ``n - ⌊r·n⌋``, ``⌊(n_sig - ⌊r·n⌋)/step⌋`` segments, all inside the record — no padding at the
    ends), so a stationary signal's spectrogram averaged over time is the Welch PSD and
    ``Σ_k psd[k, j]·Δf`` is the windowed mean square of segment ``j`` (Parseval).

    Parameters
    ----------
    x : array_like, shape (..., n)
        Signal [unit]; leading axes are channels.
    fs : float
        Sampling frequency [Hz].
    segment_samples, segment_s : optional
        Segment length in samples or seconds (one of them is required).
    overlap, nfft, window, periodic, unit
        As for :func:`psd_welch`.

    Returns
    -------
    SpectrogramResult
    """
    fs_hz = check_fs(fs)
    signal = as_signal(x, "x")
    _require_segment(segment_samples, segment_s)
    grid = make_segment_grid(
        signal.shape[-1],
        fs_hz,
        segment_samples=segment_samples,
        segment_s=segment_s,
        overlap=overlap,
        nfft=nfft,
        window=window,
        periodic=periodic,
    )
    stft = ShortTimeFFT(
        grid.window_samples(),
        hop=grid.step_samples,
        fs=fs_hz,
        fft_mode="onesided2X",
        mfft=grid.nfft,
        scale_to="psd",
        # Only |X|² is used, so the phase convention does not matter; phase_shift=None also avoids
        # scipy 1.17's zero padding with np.hstack, which fails for multi-channel input when mfft > m.
        phase_shift=None,
    )
    # k_offset = m_num_mid puts the start of slice p at sample p·step: the psd_welch segment grid.
    psd = stft.spectrogram(signal, p0=0, p1=grid.n_segments, k_offset=stft.m_num_mid, axis=-1)
    starts = np.arange(grid.n_segments, dtype=np.float64) * grid.step_samples
    return SpectrogramResult(
        time_s=(starts + grid.segment_samples / 2.0) / fs_hz,
        freq_hz=grid.freq_hz,
        psd=np.asarray(psd, dtype=np.float64),
        df_hz=grid.df_hz,
        fs_hz=fs_hz,
        window=grid.window,
        periodic=grid.periodic,
        segment_samples=grid.segment_samples,
        step_samples=grid.step_samples,
        overlap=grid.overlap,
        nfft=grid.nfft,
        unit=unit,
    )


# --------------------------------------------------------------------------------------------- waterfall


@dataclass(frozen=True)
class WaterfallResult:
    """Spectra stacked against speed (§10.1.3.1, fig. 9.2-2).

    Attributes
    ----------
    speed_rad_s : NDArray[np.float64]
        ``(n_speeds,)`` increasing speed of each row [rad/s].
    freq_hz : NDArray[np.float64]
        ``(n_freq,)`` [Hz].
    psd : NDArray[np.float64]
        ``(..., n_speeds, n_freq)`` one-sided PSD [unit²/Hz]; leading axes are channels, so
        ``psd[channel]`` is the speed × frequency matrix.
    n_segments : NDArray[np.int64]
        ``(n_speeds,)`` segments averaged in each row.
    source_index : NDArray[np.int64]
        ``(n_speeds,)`` for runs: index of the run in the input list; for a speed-binned record: index of
        the speed bin in ``speed_bin_edges_rad_s``.
    method : str
        ``"constant-speed runs"`` or ``"speed-binned"``.
    speed_bin_edges_rad_s : NDArray[np.float64] | None
        Bin edges for the speed-binned waterfall (``speed_rad_s`` is then the mean speed of the segments
        in each bin, not the bin centre).
    speed_source : str
        ``"given"`` (runs), ``"speed channel"`` or ``"tach pulses"``.
    n_segments_unused : int
        Segments left out (outside the tach pulse span or outside the speed bins).
    df_hz, fs_hz, window, periodic, segment_samples, nfft, overlap, average, unit
        Spectral parameters, identical for every row.
    """

    speed_rad_s: FloatArray
    freq_hz: FloatArray
    psd: FloatArray
    n_segments: NDArray[np.int64]
    source_index: NDArray[np.int64]
    method: str
    speed_bin_edges_rad_s: FloatArray | None
    speed_source: str
    n_segments_unused: int
    df_hz: float
    fs_hz: float
    window: str
    periodic: bool
    segment_samples: int
    nfft: int
    overlap: float
    average: str
    unit: str

    @property
    def speed_rpm(self) -> FloatArray:
        """Speeds for display [rpm]."""
        return self.speed_rad_s * RPM_PER_RAD_S

    @property
    def speed_hz(self) -> FloatArray:
        """Rotation frequencies ``Ω/(2π)`` [Hz] (the 1N line)."""
        return self.speed_rad_s / (2.0 * math.pi)

    @property
    def narrowband_rms(self) -> FloatArray:
        """``sqrt(PSD·Δf)`` per bin [unit rms] (the manual's narrowband power)."""
        return np.sqrt(self.psd * self.df_hz)


def _speed_to_rad_s(value: float, speed_unit: str, name: str) -> float:
    if speed_unit not in ("rad/s", "rpm"):
        raise ValueError(f"speed_unit={speed_unit!r} must be 'rad/s' or 'rpm'")
    if isinstance(value, bool) or not (
        isinstance(value, (int, float, np.integer, np.floating))
        and math.isfinite(float(value))
        and value >= 0
    ):
        raise ValueError(f"{name}={value!r} must be a finite speed >= 0 [{speed_unit}]")
    return float(value) / RPM_PER_RAD_S if speed_unit == "rpm" else float(value)


def waterfall_from_runs(
    runs: Sequence[tuple[float, ArrayLike]],
    fs: float,
    *,
    speed_unit: SpeedUnit = "rad/s",
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
    average: AverageName = "mean",
    unit: str = "",
) -> WaterfallResult:
    """Waterfall from constant-speed runs: one :func:`psd_welch` per run, identical parameters.

    Parameters
    ----------
    runs : sequence of (speed, x)
        Speed of each run (in ``speed_unit``, ≥ 0) and its record ``x`` of shape ``(..., n_run)``; the
        channel shape must be the same for every run, the lengths may differ (each at least one segment).
    fs : float
        Sampling frequency [Hz], common to all runs.
    speed_unit : {"rad/s", "rpm"}
        Unit of the given speeds (stored in rad/s).
    segment_samples, segment_s : optional
        Segment length (one of them is required, so that every run has the same frequency grid).
    overlap, nfft, window, periodic, average, unit
        As for :func:`psd_welch`.

    Returns
    -------
    WaterfallResult
        Rows sorted by increasing speed (stable for equal speeds); ``source_index`` maps rows to runs.
    """
    fs_hz = check_fs(fs)
    _require_segment(segment_samples, segment_s)
    if len(runs) == 0:
        raise ValueError("runs is empty: give at least one (speed, x) pair")
    speeds = np.empty(len(runs), dtype=np.float64)
    channel_shape: tuple[int, ...] | None = None
    for i, run in enumerate(runs):
        if not (isinstance(run, (tuple, list)) and len(run) == 2):
            raise ValueError(f"runs[{i}] must be a (speed, x) pair")
        speeds[i] = _speed_to_rad_s(run[0], speed_unit, f"runs[{i}] speed")
        shape = np.shape(run[1])
        if len(shape) == 0:
            raise ValueError(f"runs[{i}] x must have samples along its last axis (got a scalar)")
        if channel_shape is None:
            channel_shape = tuple(shape[:-1])
        elif tuple(shape[:-1]) != channel_shape:
            raise ValueError(
                f"runs[{i}] x has channel shape {tuple(shape[:-1])}, runs[0] has {channel_shape}: "
                "every run must have the same channels"
            )
    assert channel_shape is not None
    order = np.argsort(speeds, kind="stable")
    psd_out: FloatArray | None = None
    n_segments = np.empty(len(runs), dtype=np.int64)
    first = None
    for row, index in enumerate(order):
        try:
            result = psd_welch(
                runs[int(index)][1],
                fs_hz,
                segment_samples=segment_samples,
                segment_s=segment_s,
                overlap=overlap,
                nfft=nfft,
                window=window,
                periodic=periodic,
                average=average,
                unit=unit,
            )
        except ValueError as error:
            raise ValueError(f"runs[{int(index)}]: {error}") from None
        if psd_out is None:
            first = result
            psd_out = np.empty((*channel_shape, len(runs), result.freq_hz.size), dtype=np.float64)
        psd_out[..., row, :] = result.psd
        n_segments[row] = result.n_segments
    assert psd_out is not None and first is not None
    return WaterfallResult(
        speed_rad_s=speeds[order],
        freq_hz=first.freq_hz,
        psd=psd_out,
        n_segments=n_segments,
        source_index=order.astype(np.int64),
        method="constant-speed runs",
        speed_bin_edges_rad_s=None,
        speed_source="given",
        n_segments_unused=0,
        df_hz=first.df_hz,
        fs_hz=fs_hz,
        window=first.window,
        periodic=first.periodic,
        segment_samples=first.segment_samples,
        nfft=first.nfft,
        overlap=first.overlap,
        average=average,
        unit=unit,
    )


# ------------------------------------------------------------------------------------- shaft angle


def _angle_from_speed(speed_rad_s: ArrayLike, n: int, fs_hz: float) -> FloatArray:
    speed = as_signal(speed_rad_s, "speed_rad_s")
    if speed.ndim != 1 or speed.size != n:
        raise ValueError(f"speed_rad_s must be one speed per sample of x ({n}), got shape {speed.shape}")
    if np.any(speed <= 0):
        raise ValueError(
            f"speed_rad_s must be > 0 at every sample (min {float(speed.min()):g} rad/s): the angle must "
            "increase; pass the magnitude for reverse rotation and cut the record before standstill"
        )
    return np.asarray(cumulative_trapezoid(speed, dx=1.0 / fs_hz, initial=0.0), dtype=np.float64)


def _pulse_angle_map(pulse_times_s: ArrayLike, pulses_per_rev: int) -> tuple[FloatArray, FloatArray]:
    times = as_signal(pulse_times_s, "pulse_times_s")
    if times.ndim != 1 or times.size < 3:
        raise ValueError(
            f"pulse_times_s must be a 1-D array of at least 3 pulse times, got shape {times.shape}"
        )
    if np.any(np.diff(times) <= 0):
        raise ValueError("pulse_times_s must be strictly increasing")
    if isinstance(pulses_per_rev, bool) or not (
        isinstance(pulses_per_rev, (int, np.integer)) and pulses_per_rev >= 1
    ):
        raise ValueError(f"pulses_per_rev={pulses_per_rev!r} must be a positive integer")
    angles = 2.0 * math.pi * np.arange(times.size, dtype=np.float64) / int(pulses_per_rev)
    return times, angles


def _validate_speed_source(speed_rad_s: ArrayLike | None, pulse_times_s: ArrayLike | None) -> str:
    if (speed_rad_s is None) == (pulse_times_s is None):
        raise ValueError("give exactly one of speed_rad_s (one speed per sample) or pulse_times_s (tach)")
    return "speed channel" if speed_rad_s is not None else "tach pulses"


# ------------------------------------------------------------------------------- speed-binned waterfall


def speed_binned_waterfall(
    x: ArrayLike,
    fs: float,
    *,
    speed_rad_s: ArrayLike | None = None,
    pulse_times_s: ArrayLike | None = None,
    pulses_per_rev: int = 1,
    speed_bin_width_rad_s: float | None = None,
    speed_bin_edges_rad_s: ArrayLike | None = None,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
    unit: str = "",
) -> WaterfallResult:
    """Waterfall from one run-up / coast-down record: segment PSDs averaged per speed bin (§10.1.3.1).

    The record is cut into the :func:`spectrogram` segments; each segment's speed is its mean speed —
    the mean of the speed channel over the segment's samples, or (tach) the angle turned during the
    segment divided by its duration, the angle being piecewise linear between pulses (``2π/pulses_per_rev``
    per pulse). Segments are binned by speed and the periodograms in a bin are averaged. The speed must
    change little within one segment for a line to stay in its bins (choose the segment accordingly).

    Parameters
    ----------
    x : array_like, shape (..., n)
        Signal [unit]; leading axes are channels.
    fs : float
        Sampling frequency [Hz].
    speed_rad_s : array_like, shape (n,), optional
        Speed at every sample [rad/s].
    pulse_times_s : array_like, optional
        Tach pulse times [s] (sample 0 at t = 0); segments not inside the pulse span are left out.
    pulses_per_rev : int
        Tach pulses per revolution.
    speed_bin_width_rad_s : float, optional
        Bin width [rad/s]; edges at multiples of the width covering the segment speeds.
    speed_bin_edges_rad_s : array_like, optional
        Explicit increasing bin edges [rad/s] (instead of the width); segments outside are left out.
    segment_samples, segment_s, overlap, nfft, window, periodic, unit
        As for :func:`spectrogram` (a segment length is required).

    Returns
    -------
    WaterfallResult
        Non-empty bins only, by increasing speed; ``speed_rad_s`` is the mean segment speed per bin.
    """
    fs_hz = check_fs(fs)
    signal = as_signal(x, "x")
    source = _validate_speed_source(speed_rad_s, pulse_times_s)
    if (speed_bin_width_rad_s is None) == (speed_bin_edges_rad_s is None):
        raise ValueError("give exactly one of speed_bin_width_rad_s or speed_bin_edges_rad_s")
    spec = spectrogram(
        signal,
        fs_hz,
        segment_samples=segment_samples,
        segment_s=segment_s,
        overlap=overlap,
        nfft=nfft,
        window=window,
        periodic=periodic,
        unit=unit,
    )
    n = signal.shape[-1]
    n_seg = spec.time_s.size
    starts = np.arange(n_seg, dtype=np.int64) * spec.step_samples
    stops = starts + spec.segment_samples  # exclusive
    if speed_rad_s is not None:
        speed = as_signal(speed_rad_s, "speed_rad_s")
        if speed.ndim != 1 or speed.size != n:
            raise ValueError(f"speed_rad_s must be one speed per sample of x ({n}), got shape {speed.shape}")
        cumulative = np.concatenate(([0.0], np.cumsum(speed)))
        seg_speed = (cumulative[stops] - cumulative[starts]) / spec.segment_samples
    else:
        assert pulse_times_s is not None
        times, angles = _pulse_angle_map(pulse_times_s, pulses_per_rev)
        t_start = starts / fs_hz
        t_stop = (stops - 1) / fs_hz
        inside = (t_start >= times[0]) & (t_stop <= times[-1])
        turned = np.interp(t_stop, times, angles) - np.interp(t_start, times, angles)
        with np.errstate(invalid="ignore", divide="ignore"):
            seg_speed = np.where(inside, turned / np.maximum(t_stop - t_start, 1.0 / fs_hz), np.nan)
    if speed_bin_edges_rad_s is not None:
        edges = as_signal(speed_bin_edges_rad_s, "speed_bin_edges_rad_s")
        if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0):
            raise ValueError("speed_bin_edges_rad_s must be a 1-D increasing array of at least 2 edges")
    else:
        width = float(speed_bin_width_rad_s)  # type: ignore[arg-type]
        if not (math.isfinite(width) and width > 0):
            raise ValueError(
                f"speed_bin_width_rad_s={speed_bin_width_rad_s!r} must be a positive width [rad/s]"
            )
        finite = seg_speed[np.isfinite(seg_speed)]
        if finite.size == 0:
            raise ValueError("pulse_times_s does not cover any whole segment of the record")
        lo = math.floor(float(finite.min()) / width)
        hi = math.floor(float(finite.max()) / width) + 1
        edges = width * np.arange(lo, hi + 1, dtype=np.float64)
    bin_of = np.digitize(seg_speed, edges) - 1  # NaN → len(edges), i.e. out of range
    valid = np.isfinite(seg_speed) & (bin_of >= 0) & (bin_of < edges.size - 1)
    used_bins = np.unique(bin_of[valid])
    if used_bins.size == 0:
        raise ValueError("no segment speed falls inside speed_bin_edges_rad_s")
    lead = signal.shape[:-1]
    n_freq = spec.freq_hz.size
    psd = np.empty((*lead, used_bins.size, n_freq), dtype=np.float64)
    counts = np.empty(used_bins.size, dtype=np.int64)
    mean_speed = np.empty(used_bins.size, dtype=np.float64)
    for row, b in enumerate(used_bins):
        members = np.flatnonzero(valid & (bin_of == b))
        psd[..., row, :] = spec.psd[..., members].mean(axis=-1)
        counts[row] = members.size
        mean_speed[row] = float(seg_speed[members].mean())
    return WaterfallResult(
        speed_rad_s=mean_speed,
        freq_hz=spec.freq_hz,
        psd=psd,
        n_segments=counts,
        source_index=used_bins.astype(np.int64),
        method="speed-binned",
        speed_bin_edges_rad_s=edges,
        speed_source=source,
        n_segments_unused=int(n_seg - np.count_nonzero(valid)),
        df_hz=spec.df_hz,
        fs_hz=fs_hz,
        window=spec.window,
        periodic=spec.periodic,
        segment_samples=spec.segment_samples,
        nfft=spec.nfft,
        overlap=spec.overlap,
        average="mean",
        unit=unit,
    )


# -------------------------------------------------------------------------------------- order tracking


@dataclass(frozen=True)
class AngleResampled:
    """A signal resampled uniformly in shaft angle (computed order tracking).

    Attributes
    ----------
    angle_rad : NDArray[np.float64]
        ``(m,)`` uniform angles ``θ_0 + j·2π/samples_per_rev`` [rad].
    time_s : NDArray[np.float64]
        ``(m,)`` times at which the shaft reaches those angles [s].
    x : NDArray[np.float64]
        ``(..., m)`` the signal at those times (cubic-spline interpolation of the samples).
    samples_per_rev : int
    speed_source : str
        ``"speed channel"`` or ``"tach pulses"``.
    unit : str
        Unit of ``x``.
    fs_hz : float | None
        Sampling frequency of the original record [Hz].
    pulses_per_rev : int | None
        Tach pulses per revolution (``None`` with a speed channel).
    """

    angle_rad: FloatArray
    time_s: FloatArray
    x: FloatArray
    samples_per_rev: int
    speed_source: str
    unit: str = ""
    fs_hz: float | None = None
    pulses_per_rev: int | None = None


def resample_to_angle(
    x: ArrayLike,
    fs: float,
    *,
    speed_rad_s: ArrayLike | None = None,
    pulse_times_s: ArrayLike | None = None,
    pulses_per_rev: int = 1,
    samples_per_rev: int = 64,
    unit: str = "",
) -> AngleResampled:
    """Resample ``x`` uniformly in shaft angle (computed order tracking).

    The angle is ``θ(t) = ∫ Ω dt`` (trapezoidal) from a speed channel, or a monotone cubic (PCHIP)
    through the pulse angles ``2πk/pulses_per_rev`` at the pulse times (only between the first and last
    pulse). The times ``t_j`` of the uniform angles ``θ_j`` come from inverting that map (linear between
    samples for a speed channel, PCHIP through (angle, time) for pulses) and ``x(t_j)`` from a cubic
    interpolating spline through the samples.

    No tracking anti-alias filter is applied: content above ``samples_per_rev/2`` orders at the lowest
    speed aliases in the order domain. Choose ``samples_per_rev`` so that ``samples_per_rev/2 · Ω_min/(2π)``
    is above the signal's band (or low-pass ``x`` first). ``unit`` is the unit of ``x`` (recorded).
    """
    fs_hz = check_fs(fs)
    signal = as_signal(x, "x")
    source = _validate_speed_source(speed_rad_s, pulse_times_s)
    if isinstance(samples_per_rev, bool) or not (
        isinstance(samples_per_rev, (int, np.integer)) and samples_per_rev >= 4
    ):
        raise ValueError(f"samples_per_rev={samples_per_rev!r} must be an integer >= 4")
    n = signal.shape[-1]
    if n < 4:
        raise ValueError(f"x has {n} samples; at least 4 are needed for cubic interpolation")
    t = np.arange(n, dtype=np.float64) / fs_hz
    d_angle = 2.0 * math.pi / int(samples_per_rev)
    if speed_rad_s is not None:
        theta = _angle_from_speed(speed_rad_s, n, fs_hz)
        count = math.floor(float(theta[-1]) / d_angle + 1e-9) + 1
        angle = np.arange(count, dtype=np.float64) * d_angle
        times = np.interp(angle, theta, t)
    else:
        pulse_t, pulse_angle = _pulse_angle_map(pulse_times_s, pulses_per_rev)  # type: ignore[arg-type]
        t_lo = max(float(pulse_t[0]), 0.0)
        t_hi = min(float(pulse_t[-1]), float(t[-1]))
        if t_hi <= t_lo:
            raise ValueError("pulse_times_s do not overlap the record of x")
        angle_of_time = PchipInterpolator(pulse_t, pulse_angle)
        time_of_angle = PchipInterpolator(pulse_angle, pulse_t)
        a_lo = float(angle_of_time(t_lo))
        a_hi = float(angle_of_time(t_hi))
        first = math.ceil(a_lo / d_angle - 1e-9)
        last = math.floor(a_hi / d_angle + 1e-9)
        angle = np.arange(first, last + 1, dtype=np.float64) * d_angle
        times = np.clip(np.asarray(time_of_angle(angle), dtype=np.float64), t_lo, t_hi)
    spline = make_interp_spline(t, signal, k=3, axis=-1)
    resampled = np.asarray(spline(times), dtype=np.float64)
    return AngleResampled(
        angle_rad=angle,
        time_s=np.asarray(times, dtype=np.float64),
        x=resampled,
        samples_per_rev=int(samples_per_rev),
        speed_source=source,
        unit=unit,
        fs_hz=fs_hz,
        pulses_per_rev=None if speed_rad_s is not None else int(pulses_per_rev),
    )


@dataclass(frozen=True)
class OrderSpectrumResult:
    """Order spectrum by computed order tracking.

    Attributes
    ----------
    order : NDArray[np.float64]
        ``(n_orders,)`` order axis, cycles per revolution, spacing ``d_order = 1/revs_per_segment``.
    psd : NDArray[np.float64]
        ``(..., n_orders)`` one-sided PSD over orders [unit²/order]: a component ``A sin(hθ + φ)`` has
        band power ``A²/2`` around order ``h``.
    d_order : float
        Order resolution.
    samples_per_rev : int
        Angular sampling (orders up to ``samples_per_rev/2``).
    revs_per_segment : float
        Revolutions per FFT segment.
    n_segments : int
        Segments averaged.
    n_revolutions : float
        Revolutions analysed.
    speed_min_rad_s, speed_max_rad_s : float
        Range of the mean speed between consecutive angle samples [rad/s].
    window, overlap, speed_source, unit
        Parameters used.
    """

    order: FloatArray
    psd: FloatArray
    d_order: float
    samples_per_rev: int
    revs_per_segment: float
    n_segments: int
    n_revolutions: float
    speed_min_rad_s: float
    speed_max_rad_s: float
    window: str
    overlap: float
    speed_source: str
    unit: str

    @property
    def narrowband_rms(self) -> FloatArray:
        """``sqrt(PSD·Δorder)`` per order bin [unit rms]."""
        return np.sqrt(self.psd * self.d_order)


def order_spectrum(
    x: ArrayLike,
    fs: float,
    *,
    speed_rad_s: ArrayLike | None = None,
    pulse_times_s: ArrayLike | None = None,
    pulses_per_rev: int = 1,
    samples_per_rev: int = 64,
    revs_per_segment: int = 16,
    overlap: float = 0.5,
    window: WindowName = "hanning",
    unit: str = "",
) -> OrderSpectrumResult:
    """Order spectrum of a run-up / coast-down by computed order tracking.

    :func:`resample_to_angle`, then :func:`psd_welch` over the angle samples with "sampling frequency"
    ``samples_per_rev`` (samples per revolution), segments of ``revs_per_segment`` revolutions: the
    frequency axis of that PSD is the order (cycles per revolution), its density unit²/order.

    Parameters
    ----------
    x : array_like, shape (..., n)
        Signal [unit]; leading axes are channels.
    fs : float
        Sampling frequency [Hz].
    speed_rad_s, pulse_times_s, pulses_per_rev, samples_per_rev
        As for :func:`resample_to_angle`.
    revs_per_segment : int
        Revolutions per segment (order resolution ``1/revs_per_segment``).
    overlap, window, unit
        As for :func:`psd_welch`.

    Returns
    -------
    OrderSpectrumResult
    """
    if isinstance(revs_per_segment, bool) or not (
        isinstance(revs_per_segment, (int, np.integer)) and revs_per_segment >= 1
    ):
        raise ValueError(f"revs_per_segment={revs_per_segment!r} must be a positive integer")
    resampled = resample_to_angle(
        x,
        fs,
        speed_rad_s=speed_rad_s,
        pulse_times_s=pulse_times_s,
        pulses_per_rev=pulses_per_rev,
        samples_per_rev=samples_per_rev,
        unit=unit,
    )
    segment = int(revs_per_segment) * resampled.samples_per_rev
    m = resampled.angle_rad.size
    if segment > m:
        raise ValueError(
            f"revs_per_segment={revs_per_segment} needs {segment} angle samples, the record gives {m} "
            f"({m / resampled.samples_per_rev:.3g} revolutions)"
        )
    result = psd_welch(
        resampled.x,
        float(resampled.samples_per_rev),
        segment_samples=segment,
        overlap=overlap,
        window=window,
        unit=unit,
    )
    d_angle = 2.0 * math.pi / resampled.samples_per_rev
    local_speed = d_angle / np.diff(resampled.time_s)
    return OrderSpectrumResult(
        order=result.freq_hz,
        psd=result.psd,
        d_order=result.df_hz,
        samples_per_rev=resampled.samples_per_rev,
        revs_per_segment=float(revs_per_segment),
        n_segments=result.n_segments,
        n_revolutions=(m - 1) / resampled.samples_per_rev,
        speed_min_rad_s=float(np.min(local_speed)),
        speed_max_rad_s=float(np.max(local_speed)),
        window=result.window,
        overlap=result.overlap,
        speed_source=resampled.speed_source,
        unit=unit,
    )


# ----------------------------------------------------------------------------------------- order lines


@dataclass(frozen=True)
class OrderLines:
    """Rays ``f = h·Ω/(2π)`` for a waterfall or Campbell plot.

    Attributes
    ----------
    speed_rad_s : NDArray[np.float64]
        ``(n_speeds,)`` [rad/s].
    orders : NDArray[np.float64]
        ``(n_lines,)`` orders ``h`` (1, 2, … or non-integer bearing orders).
    labels : tuple[str, ...]
        One label per order (``"1N"``, ``"BPFO"`` …).
    freq_hz : NDArray[np.float64]
        ``(n_lines, n_speeds)`` line frequencies [Hz].
    """

    speed_rad_s: FloatArray
    orders: FloatArray
    labels: tuple[str, ...]
    freq_hz: FloatArray

    @property
    def speed_rpm(self) -> FloatArray:
        return self.speed_rad_s * RPM_PER_RAD_S


def order_lines(speed_rad_s: ArrayLike, orders: Mapping[str, float] | Sequence[float]) -> OrderLines:
    """Order lines ``f_h(Ω) = h·Ω/(2π)`` over the given speeds.

    Parameters
    ----------
    speed_rad_s : array_like
        Speeds [rad/s] (≥ 0), e.g. a waterfall's ``speed_rad_s``.
    orders : mapping label → h, or sequence of h
        E.g. ``{"1N": 1, "2N": 2, **bearing.orders()}``; a sequence is labelled ``"{h:g}N"``.

    Returns
    -------
    OrderLines
    """
    speed = as_signal(np.atleast_1d(np.asarray(speed_rad_s, dtype=np.float64)), "speed_rad_s")
    if speed.ndim != 1 or np.any(speed < 0):
        raise ValueError("speed_rad_s must be a 1-D array of speeds >= 0 [rad/s]")
    if isinstance(orders, Mapping):
        labels = tuple(str(k) for k in orders)
        values = [float(v) for v in orders.values()]
    else:
        values = [float(v) for v in orders]
        labels = tuple(f"{v:g}N" for v in values)
    h = np.asarray(values, dtype=np.float64)
    if h.size == 0 or not np.all(np.isfinite(h)) or np.any(h <= 0):
        raise ValueError(f"orders={orders!r} must be a non-empty set of positive finite orders")
    return OrderLines(
        speed_rad_s=speed,
        orders=h,
        labels=labels,
        freq_hz=np.outer(h, speed) / (2.0 * math.pi),
    )
