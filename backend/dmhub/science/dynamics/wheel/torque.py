"""Wheel torque from measurements: loss-torque variation from tachometer pulse times (§10.1.3.3) and the
zero-crossing torque step and ripple from a torque-ripple-meter record (§10.1.3.4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.dynamics.wheel._common import FloatArray, _float_1d, signal
from dmhub.science.validate import check_non_negative, check_positive


@dataclass(frozen=True)
class LossTorqueResult:
    """Loss-torque variation ΔT = I_zz·dω/dt from tachometer periods, band-filtered (§10.1.3.3)."""

    time_s: FloatArray
    speed_rad_s: FloatArray
    torque_n_m: FloatArray
    fs_hz: float
    max_minus_min_n_m: float
    freq_hz: FloatArray
    amplitude_n_m: FloatArray
    mean_speed_rad_s: float
    pulses_per_rev: int
    i_zz_kg_m2: float
    band_hz: tuple[float, float] | None
    filter_order: int
    edge_trim_s: float
    amplitude_kind: str = "0-p (Hann window, coherent gain compensated)"


def loss_torque_from_tach(
    pulse_times_s: ArrayLike,
    *,
    pulses_per_rev: int,
    i_zz_kg_m2: float,
    band_hz: tuple[float, float] | None = (0.1, 10.0),
    filter_order: int = 4,
    resample_hz: float | None = None,
    edge_trim_s: float = 0.0,
) -> LossTorqueResult:
    """Loss-torque variation from tachometer pulse times (§10.1.3.3).

    The per-revolution period T_k = t_{k+P} − t_k (P pulses/rev, one per pulse, sliding) removes the
    pulse-spacing errors of the encoder that repeat every revolution; ω_k = 2π/T_k is placed at the
    middle of its revolution, interpolated linearly onto a uniform grid (``resample_hz``, default the
    mean revolution rate — the manual's once-per-revolution sampling), differentiated,
    ΔT = I_zz·dω/dt, and filtered to ``band_hz`` with a zero-phase Butterworth band-pass
    (``scipy.signal.sosfiltfilt``, odd padding over three periods of the lower band edge; the filter
    still rings for about two periods of the lower edge at each end — trim them with ``edge_trim_s``).
    The variation is judged as max − min over the trimmed record and as a one-sided 0-p amplitude
    spectrum (Hann window, coherent gain compensated). The per-revolution average attenuates a
    variation at f by sinc(f·T_rev): < 0.2 % below a thirtieth of the revolution rate, 1.6 % at a tenth.

    Parameters
    ----------
    pulse_times_s : array_like
        Strictly increasing pulse times [s].
    pulses_per_rev : int
        Tachometer pulses per revolution P (48–96 in the manual).
    i_zz_kg_m2 : float
        Rotor polar inertia [kg m²].
    band_hz : (float, float) or None
        Pass band [Hz]; None keeps the unfiltered derivative (mean removed).
    """
    times = _float_1d("pulse_times_s", pulse_times_s, min_size=4)
    if np.any(np.diff(times) <= 0.0):
        raise ValueError("pulse_times_s must be strictly increasing")
    if int(pulses_per_rev) != pulses_per_rev or pulses_per_rev < 1:
        raise ValueError(f"pulses_per_rev={pulses_per_rev} must be a positive integer")
    p = int(pulses_per_rev)
    if times.size < 3 * p:
        raise ValueError(f"pulse_times_s has {times.size} pulses: need at least 3 revolutions ({3 * p})")
    inertia = check_positive("i_zz_kg_m2", i_zz_kg_m2)
    periods = times[p:] - times[:-p]
    mid = (times[p:] + times[:-p]) / 2.0
    omega = 2.0 * math.pi / periods
    rev_rate = float(1.0 / np.mean(periods))
    fs = rev_rate if resample_hz is None else check_positive("resample_hz", resample_hz)
    grid = mid[0] + np.arange(math.floor(float(mid[-1] - mid[0]) * fs) + 1) / fs
    speed = np.interp(grid, mid, omega)
    if speed.size < 16:
        raise ValueError(f"record too short: {speed.size} resampled points (need >= 16)")
    torque = inertia * np.gradient(speed, 1.0 / fs)
    if band_hz is not None:
        f_lo, f_hi = float(band_hz[0]), float(band_hz[1])
        if not 0.0 < f_lo < f_hi < fs / 2.0:
            raise ValueError(f"band_hz={band_hz} must satisfy 0 < low < high < fs/2 = {fs / 2.0:.6g} Hz")
        if filter_order < 1:
            raise ValueError(f"filter_order={filter_order} must be >= 1")
        sos = signal.butter(int(filter_order), [f_lo, f_hi], btype="bandpass", fs=fs, output="sos")
        # pad by a few periods of the low edge: the default padding leaves long edge transients
        torque = signal.sosfiltfilt(sos, torque, padlen=min(torque.size - 1, math.ceil(3.0 * fs / f_lo)))
    else:
        torque = torque - np.mean(torque)
    trim = round(check_non_negative("edge_trim_s", edge_trim_s) * fs)
    if 2 * trim >= torque.size - 8:
        raise ValueError(f"edge_trim_s={edge_trim_s} leaves too few samples of {torque.size}")
    sl = slice(trim, torque.size - trim)
    kept = np.asarray(torque[sl], dtype=np.float64)
    window = signal.get_window("hann", kept.size, fftbins=False)
    spectrum = np.abs(np.fft.rfft(kept * window)) * 2.0 / float(np.sum(window))
    spectrum[0] /= 2.0
    return LossTorqueResult(
        time_s=grid[sl],
        speed_rad_s=speed[sl],
        torque_n_m=kept,
        fs_hz=fs,
        max_minus_min_n_m=float(np.max(kept) - np.min(kept)),
        freq_hz=np.asarray(np.fft.rfftfreq(kept.size, 1.0 / fs), dtype=np.float64),
        amplitude_n_m=spectrum,
        mean_speed_rad_s=float(np.mean(omega)),
        pulses_per_rev=p,
        i_zz_kg_m2=inertia,
        band_hz=None if band_hz is None else (float(band_hz[0]), float(band_hz[1])),
        filter_order=int(filter_order),
        edge_trim_s=float(edge_trim_s),
    )


@dataclass(frozen=True)
class ZeroCrossingResult:
    """Zero-crossing friction step and ripple of a torque-vs-speed record (§10.1.3.4, fig. 10.1.3.4-2)."""

    crossing_time_s: float
    step_n_m: float
    torque_before_n_m: float
    torque_after_n_m: float
    ripple_before_p_p_n_m: float
    ripple_after_p_p_n_m: float
    max_minus_min_n_m: float
    window_rad_s: float
    exclude_rad_s: float
    lowpass_hz: float | None
    fs_hz: float


def zero_crossing_torque(
    torque_n_m: ArrayLike,
    speed_rad_s: ArrayLike,
    fs_hz: float,
    *,
    window_rad_s: float,
    exclude_rad_s: float = 0.0,
    lowpass_hz: float | None = None,
    filter_order: int = 4,
) -> ZeroCrossingResult:
    """Zero-crossing torque step and ripple max − min from a torque-ripple-meter record.

    The first sign change of the speed is the crossing. "Before" / "after" are the samples with
    ``exclude_rad_s`` < |Ω| <= ``window_rad_s`` on the side the wheel comes from / goes to (the
    exclusion leaves out the stiction transient itself, and the smearing of the step by a low-pass
    filter). The step is the difference of the mean torques after − before (the DC-level jump of
    fig. 10.1.3.4-2, the friction change); the ripple of each side is its max − min (the CW/CCW
    peak-to-peak); ``max_minus_min_n_m`` is the manual's max − min over the whole window (ripple and
    step together). ``lowpass_hz`` applies a zero-phase Butterworth low-pass first (the meter's 50 Hz
    band, §10.1.3.4).
    """
    torque = _float_1d("torque_n_m", torque_n_m, min_size=4)
    speed = _float_1d("speed_rad_s", speed_rad_s, min_size=4)
    if torque.shape != speed.shape:
        raise ValueError(f"torque_n_m has {torque.size} samples but speed_rad_s has {speed.size}")
    fs = check_positive("fs_hz", fs_hz)
    window = check_positive("window_rad_s", window_rad_s)
    exclude = check_non_negative("exclude_rad_s", exclude_rad_s)
    if exclude >= window:
        raise ValueError(f"exclude_rad_s={exclude} must be below window_rad_s={window}")
    if lowpass_hz is not None:
        f_c = check_positive("lowpass_hz", lowpass_hz)
        if f_c >= fs / 2.0:
            raise ValueError(f"lowpass_hz={f_c} must be below fs/2 = {fs / 2.0}")
        sos = signal.butter(int(filter_order), f_c, btype="lowpass", fs=fs, output="sos")
        torque = signal.sosfiltfilt(sos, torque)
    sign_change = np.flatnonzero((speed[:-1] < 0.0) != (speed[1:] < 0.0))
    if sign_change.size == 0:
        raise ValueError("speed_rad_s never crosses zero")
    i = int(sign_change[0])
    s0, s1 = speed[i], speed[i + 1]
    fraction = float(-s0 / (s1 - s0)) if s1 != s0 else 0.0
    crossing_time = (i + fraction) / fs
    index = np.arange(speed.size)
    near = (np.abs(speed) <= window) & (np.abs(speed) > exclude) & (speed != 0.0)
    coming_from_negative = s0 < 0.0
    before = near & (index <= i) & ((speed < 0.0) == coming_from_negative)
    after = near & (index > i) & ((speed < 0.0) != coming_from_negative)
    if np.count_nonzero(before) < 2 or np.count_nonzero(after) < 2:
        raise ValueError(f"window_rad_s={window} selects fewer than 2 samples on a side of the crossing")
    tb, ta = torque[before], torque[after]
    both = np.concatenate([tb, ta])
    return ZeroCrossingResult(
        crossing_time_s=crossing_time,
        step_n_m=float(np.mean(ta) - np.mean(tb)),
        torque_before_n_m=float(np.mean(tb)),
        torque_after_n_m=float(np.mean(ta)),
        ripple_before_p_p_n_m=float(np.ptp(tb)),
        ripple_after_p_p_n_m=float(np.ptp(ta)),
        max_minus_min_n_m=float(np.ptp(both)),
        window_rad_s=window,
        exclude_rad_s=exclude,
        lowpass_hz=None if lowpass_hz is None else float(lowpass_hz),
        fs_hz=fs,
    )
