"""The empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (App. V, Masterson 1999): the table,
its evaluation at any speed and its identification from a waterfall of constant-speed PSDs
(App. V, "構造共振の一般的な扱い").
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.dynamics.wheel._common import (
    MODE_MODELS,
    FloatArray,
    ModeModel,
    SpeedUnit,
    _fit_through_origin,
    _float_1d,
    ndimage,
    signal,
)
from dmhub.science.dynamics.wheel_modes import (
    FittedMode,
    GainKind,
    HarmonicModesFit,
    ModeStart,
    fit_harmonics_with_modes,
)
from dmhub.science.validate import check_non_negative, check_positive


def coefficient_unit(unit: str, speed_unit: SpeedUnit) -> str:
    """Unit of C in A = C·Ω² for a disturbance in ``unit`` and Ω in ``speed_unit``."""
    if unit == "N":
        return "kg m" if speed_unit == "rad/s" else "N/Hz^2"
    if unit == "N m":
        return "kg m^2" if speed_unit == "rad/s" else "N m/Hz^2"
    return f"{unit}/({speed_unit})^2"


@dataclass(frozen=True)
class HarmonicLineSpectrum:
    """Lines of a harmonic table at one speed: f_i = h_i·Ω/(2π), 0-p amplitude C_i·Ω², sine phase φ_i."""

    component: str
    unit: str
    speed_rad_s: float
    h: FloatArray
    freq_hz: FloatArray
    amplitude: FloatArray
    phase_rad: FloatArray
    phase_seed: int | None
    amplitude_kind: str = "0-p"


@dataclass(frozen=True)
class HarmonicTimeSeries:
    """m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) sampled at ``fs_hz`` from ``t0_s``."""

    component: str
    unit: str
    speed_rad_s: float
    fs_hz: float
    t0_s: float
    data: FloatArray
    phase_rad: FloatArray
    phase_seed: int | None


@dataclass(frozen=True)
class HarmonicTable:
    """One component's empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i).

    ``coefficient`` is C_i for Ω expressed in ``speed_unit``: with Ω in rad/s C is in kg m (forces) or
    kg m² (torques) and C_1 is the imbalance itself; with the speed in Hz (Masterson's thesis) C is in
    N/Hz² or N m/Hz² and (2π)² larger (:meth:`in_speed_unit` converts). ``phase_rad`` may be ``None``
    (a model identified from PSDs has no phase); evaluation then draws uniform random phases from a
    recorded seed.
    """

    component: str
    unit: str
    h: FloatArray
    coefficient: FloatArray
    speed_unit: SpeedUnit = "rad/s"
    phase_rad: FloatArray | None = None
    labels: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        h = _float_1d("h", self.h, min_size=0)
        c = _float_1d("coefficient", self.coefficient, min_size=0)
        if h.shape != c.shape:
            raise ValueError(f"h has {h.size} entries but coefficient has {c.size}")
        if np.any(h <= 0.0):
            raise ValueError("harmonic numbers h must be positive")
        if np.any(c < 0.0):
            raise ValueError("coefficients C must be >= 0 (put the sign into the phase)")
        if self.speed_unit not in ("rad/s", "Hz"):
            raise ValueError(f"speed_unit={self.speed_unit!r} must be 'rad/s' or 'Hz'")
        object.__setattr__(self, "h", h)
        object.__setattr__(self, "coefficient", c)
        if self.phase_rad is not None:
            phase = _float_1d("phase_rad", self.phase_rad, min_size=0)
            if phase.shape != h.shape:
                raise ValueError(f"phase_rad has {phase.size} entries but h has {h.size}")
            object.__setattr__(self, "phase_rad", phase)
        labels = tuple(self.labels)
        if labels and len(labels) != h.size:
            raise ValueError(f"labels has {len(labels)} entries but h has {h.size}")
        object.__setattr__(self, "labels", labels)

    @property
    def coefficient_unit(self) -> str:
        return coefficient_unit(self.unit, self.speed_unit)

    def in_speed_unit(self, speed_unit: SpeedUnit) -> HarmonicTable:
        """The same model with C for Ω in ``speed_unit``: C_Hz = (2π)²·C_rad/s."""
        if speed_unit not in ("rad/s", "Hz"):
            raise ValueError(f"speed_unit={speed_unit!r} must be 'rad/s' or 'Hz'")
        if speed_unit == self.speed_unit:
            return self
        factor = (2.0 * math.pi) ** 2 if speed_unit == "Hz" else 1.0 / (2.0 * math.pi) ** 2
        return HarmonicTable(
            component=self.component,
            unit=self.unit,
            h=self.h,
            coefficient=self.coefficient * factor,
            speed_unit=speed_unit,
            phase_rad=self.phase_rad,
            labels=self.labels,
        )

    def amplitude(self, speed_rad_s: float) -> FloatArray:
        """0-p line amplitudes C_i·Ω² [unit] at wheel speed Ω [rad/s]."""
        omega = check_non_negative("speed_rad_s", speed_rad_s)
        speed = omega if self.speed_unit == "rad/s" else omega / (2.0 * math.pi)
        return np.asarray(self.coefficient * speed**2, dtype=np.float64)

    def _phases(self, phase_seed: int | None) -> tuple[FloatArray, int | None]:
        if self.phase_rad is not None:
            return self.phase_rad, None
        if phase_seed is None:
            raise ValueError("this table has no phases: give phase_seed to draw random phases")
        rng = np.random.default_rng(phase_seed)
        return rng.uniform(0.0, 2.0 * math.pi, size=self.h.size), int(phase_seed)

    def line_spectrum(self, speed_rad_s: float, *, phase_seed: int | None = None) -> HarmonicLineSpectrum:
        """The lines at speed Ω [rad/s]: frequencies h_i·Ω/(2π) [Hz], 0-p amplitudes and phases."""
        amplitude = self.amplitude(speed_rad_s)
        if self.phase_rad is None and phase_seed is None:
            phase, seed = np.full(self.h.size, np.nan), None  # unknown phases stay unknown
        else:
            phase, seed = self._phases(phase_seed)
        return HarmonicLineSpectrum(
            component=self.component,
            unit=self.unit,
            speed_rad_s=float(speed_rad_s),
            h=self.h,
            freq_hz=self.h * float(speed_rad_s) / (2.0 * math.pi),
            amplitude=amplitude,
            phase_rad=phase,
            phase_seed=seed,
        )

    def time_series(
        self,
        speed_rad_s: float,
        *,
        fs_hz: float,
        n_samples: int,
        phase_seed: int | None = None,
        t0_s: float = 0.0,
    ) -> HarmonicTimeSeries:
        """Evaluate m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) at t = t0 + k/fs, k = 0 … n_samples − 1."""
        fs = check_positive("fs_hz", fs_hz)
        if int(n_samples) != n_samples or n_samples < 1:
            raise ValueError(f"n_samples={n_samples} must be a positive integer")
        amplitude = self.amplitude(speed_rad_s)
        phase, seed = self._phases(phase_seed)
        t = float(t0_s) + np.arange(int(n_samples), dtype=np.float64) / fs
        data = np.zeros(int(n_samples), dtype=np.float64)
        omega = float(speed_rad_s)
        for a, h, p in zip(amplitude, self.h, phase, strict=True):
            if a != 0.0:
                data += a * np.sin(h * omega * t + p)
        return HarmonicTimeSeries(
            component=self.component,
            unit=self.unit,
            speed_rad_s=omega,
            fs_hz=fs,
            t0_s=float(t0_s),
            data=data,
            phase_rad=phase,
            phase_seed=seed,
        )


def line_band_power(
    freq_hz: FloatArray,
    psd: FloatArray,
    line_freq_hz: ArrayLike,
    *,
    df_hz: float,
    half_width_bins: int = 3,
    floor_half_width_bins: int | None = 25,
) -> FloatArray:
    """Power of lines from a one-sided PSD: Σ PSD·Δf over the bins within ±half_width_bins of each line.

    This is the line's band power (eq. 6.3.1.1 band power), not sqrt(PSD·Δf) at one bin, which
    under-reads a windowed line by sqrt(ENBW) (0.816 for Hanning). With ``floor_half_width_bins`` the
    median PSD of the surrounding bins (outside the band) times the band width is subtracted as the
    noise floor, and the result is clipped at 0. A sine of 0-p amplitude A has power A²/2.

    Parameters
    ----------
    freq_hz : ndarray, shape (n_freq,)
        Uniform frequency grid [Hz].
    psd : ndarray, shape (..., n_freq)
        One-sided PSD [unit²/Hz]; leading axes broadcast against ``line_freq_hz``.
    line_freq_hz : array_like
        Line frequencies [Hz]; lines whose band leaves the grid give NaN.
    """
    df = check_positive("df_hz", df_hz)
    freq = np.asarray(freq_hz, dtype=np.float64)
    spectrum = np.asarray(psd, dtype=np.float64)
    if spectrum.shape[-1] != freq.size:
        raise ValueError(f"psd has {spectrum.shape[-1]} frequency bins but freq_hz has {freq.size}")
    if half_width_bins < 0:
        raise ValueError(f"half_width_bins={half_width_bins} must be >= 0")
    lines = np.asarray(line_freq_hz, dtype=np.float64)
    shape = np.broadcast_shapes(spectrum.shape[:-1], lines.shape)
    spectrum_b = np.broadcast_to(spectrum, (*shape, freq.size)).reshape(-1, freq.size)
    lines_b = np.broadcast_to(lines, shape).reshape(-1)
    out = np.full(lines_b.size, np.nan)
    hw = int(half_width_bins)
    for i, (row, f_line) in enumerate(zip(spectrum_b, lines_b, strict=True)):
        k0 = round(float((f_line - freq[0]) / df))
        if k0 - hw < 0 or k0 + hw >= freq.size:
            continue
        power = float(np.sum(row[k0 - hw : k0 + hw + 1])) * df
        if floor_half_width_bins is not None:
            fw = int(floor_half_width_bins)
            lo, hi = max(0, k0 - fw), min(freq.size, k0 + fw + 1)
            around = np.concatenate([row[lo : max(lo, k0 - hw - 1)], row[min(hi, k0 + hw + 2) : hi]])
            if around.size:
                power -= float(np.median(around)) * (2 * hw + 1) * df
        out[i] = max(power, 0.0)
    return out.reshape(shape)


@dataclass(frozen=True)
class FittedHarmonic:
    """Diagnostics of one identified ridge (harmonic) of the waterfall."""

    h: float
    h_standard_error: float
    coefficient: float
    coefficient_standard_error: float
    detected_speed_rad_s: FloatArray
    detected_freq_hz: FloatArray
    fit_speed_rad_s: FloatArray
    fit_amplitude: FloatArray
    excluded_speed_rad_s: FloatArray
    relative_residual: float
    flagged: bool = False
    flag_reason: str = ""
    speed_exponent: float = math.nan
    model_amplitude: FloatArray | None = None
    measured_amplification: FloatArray | None = None
    model_amplification: FloatArray | None = None


@dataclass(frozen=True)
class HarmonicFitResult:
    """Empirical harmonic model identified from a waterfall, with the parameters used."""

    table: HarmonicTable
    harmonics: tuple[FittedHarmonic, ...]
    component: str
    unit: str
    speed_rad_s: FloatArray
    df_hz: float
    mode_freq_hz: tuple[float, ...]
    mode_tolerance: float
    detection_snr: float
    line_half_width_bins: int
    floor_half_width_bins: int
    cluster_tolerance: float
    min_runs: int
    h_min: float
    h_max: float
    noise_floor_correction: bool
    mode_model: str = "exclude"
    modes: tuple[FittedMode, ...] = ()
    mode_fit: HarmonicModesFit | None = None


def _refine_peaks(freq: FloatArray, row: FloatArray, peaks: NDArray[np.intp], hw: int) -> FloatArray:
    """Power-weighted centroid over ±hw bins: unbiased for a symmetric window's main lobe."""
    refined = np.empty(peaks.size)
    for i, k in enumerate(peaks):
        lo, hi = max(0, int(k) - hw), min(freq.size, int(k) + hw + 1)
        weights = row[lo:hi]
        refined[i] = float(weights @ freq[lo:hi]) / float(np.sum(weights))
    return refined


def fit_harmonic_model(
    speed_rad_s: ArrayLike,
    freq_hz: ArrayLike,
    psd: ArrayLike,
    *,
    df_hz: float,
    component: str,
    unit: str,
    mode_freq_hz: Sequence[float] = (),
    mode_tolerance: float = 0.1,
    detection_snr: float = 10.0,
    line_half_width_bins: int = 3,
    floor_half_width_bins: int = 25,
    cluster_tolerance: float = 0.01,
    min_runs: int = 3,
    h_min: float = 0.1,
    h_max: float | None = None,
    noise_floor_correction: bool = True,
    mode_model: ModeModel = "auto",
    mode_gain: GainKind = "compliance",
    max_modes: int = 2,
    whirl_inertia_ratios: Sequence[float] = (),
) -> HarmonicFitResult:
    """Identify m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) from a waterfall of constant-speed PSDs (App. V).

    Steps (DOMAIN §6, Masterson 1999):

    1. per run k, candidate peaks: local maxima (``scipy.signal.find_peaks``, at least 2·hw + 1 bins
       apart) higher than ``detection_snr`` × the running median of the PSD (the noise floor); each
       peak frequency is refined by the power-weighted centroid of its ±hw bins;
    2. ridges through the origin: the ratios h = f_peak/f_speed of all runs are sorted and split where
       consecutive ratios differ by more than ``cluster_tolerance`` (relative); a cluster seen in at
       least ``min_runs`` runs is a harmonic (one peak per run, the one closest to the cluster median).
       Speed-independent peaks (structural resonances, background lines) do not line up in h and drop
       out;
    3. h_i = least-squares slope of f_peak against f_speed through the origin;
    4. amplitudes A_ik = sqrt(2·P_ik) (0-p) from the band power P over the line's ±hw bins at h_i·f_k
       (:func:`line_band_power`, noise floor subtracted), for every run whose line h_i·f_k is not within
       ``mode_tolerance``·f_mode of a listed structural mode;
    5. C_i = Σ A_ik Ω_k² / Σ Ω_k⁴ (least squares through the origin against Ω², Ω in rad/s) — or, with
       structural amplification, C_i of A_ik = C_i·Ω_k²·Π_m|G_m(h_iΩ_k)| fitted jointly with the modes
       (:func:`dmhub.science.dynamics.wheel_modes.fit_harmonics_with_modes`): ``mode_model="auto"``
       (default) detects amplification shared by the harmonics and fits it when found (without it the
       result is exactly step 5), ``"fit"`` fits the declared ``mode_freq_hz`` as start values (or
       detects), ``"exclude"`` is the classic exclusion of crossings within ``mode_tolerance``
       (declared modes are excluded in ``"auto"`` too). Each harmonic gets a standard uncertainty,
       its relative residual and a flag when its amplitude does not follow the model.

    Parameters
    ----------
    speed_rad_s : array_like, shape (n_speed,)
        Wheel speed of each constant-speed run [rad/s].
    freq_hz : array_like, shape (n_freq,)
        Uniform frequency grid of the PSDs [Hz].
    psd : array_like, shape (n_speed, n_freq)
        One-sided PSD of the component for each run [unit²/Hz].
    df_hz : float
        Bin width [Hz] (fs/nfft).
    component, unit : str
        Name ("Fx" …) and unit ("N" or "N m") of the component, stored in the table.
    mode_freq_hz : sequence of float
        Structural-mode frequencies [Hz] whose crossings are excluded from the amplitude fit.
    mode_tolerance : float
        Relative half-width of the excluded band around each mode.
    h_min, h_max : float
        Range of harmonic numbers searched (h_max defaults to the grid's top frequency over the lowest
        speed).

    Returns
    -------
    HarmonicFitResult
        ``table`` (C for Ω in rad/s, no phases) and per-harmonic diagnostics, sorted by h.
    """
    speed = _float_1d("speed_rad_s", speed_rad_s, min_size=2)
    if np.any(speed <= 0.0):
        raise ValueError("speed_rad_s must be positive")
    freq = _float_1d("freq_hz", freq_hz, min_size=8)
    spectra = np.asarray(psd, dtype=np.float64)
    if spectra.shape != (speed.size, freq.size):
        raise ValueError(
            f"psd has shape {spectra.shape}, expected (n_speed, n_freq) = ({speed.size}, {freq.size})"
        )
    if not np.all(np.isfinite(spectra)) or np.any(spectra < 0.0):
        raise ValueError("psd must be finite and >= 0")
    df = check_positive("df_hz", df_hz)
    if not np.allclose(np.diff(freq), df, rtol=1e-6, atol=0.0):
        raise ValueError(f"freq_hz is not a uniform grid with spacing df_hz={df}")
    modes = tuple(check_positive("mode_freq_hz", f) for f in mode_freq_hz)
    if mode_model not in MODE_MODELS:
        raise ValueError(f"mode_model={mode_model!r} must be one of {MODE_MODELS}")
    exclude_declared = mode_model != "fit"
    check_non_negative("mode_tolerance", mode_tolerance)
    check_positive("detection_snr", detection_snr)
    check_positive("cluster_tolerance", cluster_tolerance)
    if line_half_width_bins < 1:
        raise ValueError(f"line_half_width_bins={line_half_width_bins} must be >= 1")
    if floor_half_width_bins <= line_half_width_bins:
        raise ValueError(
            f"floor_half_width_bins={floor_half_width_bins} must exceed "
            f"line_half_width_bins={line_half_width_bins}"
        )
    if min_runs < 2 or min_runs > speed.size:
        raise ValueError(f"min_runs={min_runs} must be between 2 and the number of runs ({speed.size})")
    h_lo = check_positive("h_min", h_min)
    f_speed = speed / (2.0 * math.pi)
    h_hi = float(freq[-1] / f_speed.min()) if h_max is None else check_positive("h_max", h_max)
    hw = int(line_half_width_bins)

    # 1. candidate peaks per run
    floor = ndimage.median_filter(spectra, size=(1, 2 * int(floor_half_width_bins) + 1), mode="nearest")
    run_index: list[NDArray[np.intp]] = []
    peak_freq: list[FloatArray] = []
    for k in range(speed.size):
        peaks, _ = signal.find_peaks(spectra[k], height=detection_snr * floor[k], distance=2 * hw + 1)
        peaks = peaks[(peaks >= hw) & (peaks < freq.size - hw)]
        refined = _refine_peaks(freq, spectra[k], peaks, hw)
        run_index.append(np.full(refined.size, k, dtype=np.intp))
        peak_freq.append(refined)
    runs = np.concatenate(run_index) if run_index else np.empty(0, dtype=np.intp)
    f_peaks = np.concatenate(peak_freq) if peak_freq else np.empty(0)
    ratios = f_peaks / f_speed[runs]
    keep = (ratios >= h_lo) & (ratios <= h_hi)
    runs, f_peaks, ratios = runs[keep], f_peaks[keep], ratios[keep]

    # 2. cluster the ratios
    order = np.argsort(ratios)
    runs, f_peaks, ratios = runs[order], f_peaks[order], ratios[order]
    breaks = np.flatnonzero(np.diff(ratios) > cluster_tolerance * ratios[:-1]) + 1
    ridges: list[dict[str, object]] = []
    for members in np.split(np.arange(ratios.size), breaks):
        if members.size == 0 or np.unique(runs[members]).size < min_runs:
            continue
        median_h = float(np.median(ratios[members]))
        chosen: dict[int, int] = {}
        for m in members:
            k = int(runs[m])
            if k not in chosen or abs(ratios[m] - median_h) < abs(ratios[chosen[k]] - median_h):
                chosen[k] = int(m)
        picked = np.array(sorted(chosen.values()), dtype=np.intp)
        det_runs = runs[picked]
        det_freq = f_peaks[picked]
        # 3. h through the origin
        h, h_err, _ = _fit_through_origin(f_speed[det_runs], det_freq)
        # 4. amplitudes from band power (away from the declared structural modes unless they are fitted)
        line_f = h * f_speed
        excluded = np.zeros(speed.size, dtype=bool)
        if exclude_declared:
            for f_mode in modes:
                excluded |= np.abs(line_f - f_mode) <= mode_tolerance * f_mode
        power = line_band_power(
            freq,
            spectra,
            line_f,
            df_hz=df,
            half_width_bins=hw,
            floor_half_width_bins=int(floor_half_width_bins) if noise_floor_correction else None,
        )
        usable = ~excluded & np.isfinite(power)
        if np.count_nonzero(usable) < 1:
            continue
        ridges.append(
            {
                "h": h,
                "h_err": h_err,
                "det_speed": speed[det_runs],
                "det_freq": det_freq,
                "usable": usable,
                "excluded": excluded,
                "amplitude": np.where(usable, np.sqrt(2.0 * np.where(usable, power, 0.0)), np.nan),
            }
        )
    # 5. C through the origin against Ω², jointly with the structural modes where they amplify
    mode_fit: HarmonicModesFit | None = None
    if ridges:
        starts: Sequence[ModeStart] | None
        if mode_model == "exclude":
            starts = ()
        elif mode_model == "fit" and modes:
            starts = [ModeStart("fixed", f, 0.03) for f in modes]
        else:
            starts = None
        mode_fit = fit_harmonics_with_modes(
            speed,
            np.array([float(r["h"]) for r in ridges]),  # type: ignore[arg-type]
            np.vstack([np.asarray(r["amplitude"]) for r in ridges]),
            modes=starts,
            max_modes=int(max_modes),
            gain=mode_gain,
            whirl_inertia_ratios=tuple(whirl_inertia_ratios),
        )
    harmonics: list[FittedHarmonic] = []
    for ridge, joint in zip(ridges, mode_fit.harmonics if mode_fit is not None else (), strict=True):
        usable_r = np.asarray(ridge["usable"], dtype=bool)
        harmonics.append(
            FittedHarmonic(
                h=float(ridge["h"]),  # type: ignore[arg-type]
                h_standard_error=float(ridge["h_err"]),  # type: ignore[arg-type]
                coefficient=max(joint.coefficient, 0.0),
                coefficient_standard_error=joint.coefficient_standard_uncertainty,
                detected_speed_rad_s=np.asarray(ridge["det_speed"], dtype=np.float64),
                detected_freq_hz=np.asarray(ridge["det_freq"], dtype=np.float64),
                fit_speed_rad_s=speed[usable_r],
                fit_amplitude=joint.amplitude,
                excluded_speed_rad_s=speed[np.asarray(ridge["excluded"], dtype=bool)],
                relative_residual=joint.relative_residual,
                flagged=joint.flagged,
                flag_reason=joint.flag_reason,
                speed_exponent=joint.speed_exponent,
                model_amplitude=joint.model_amplitude,
                measured_amplification=joint.measured_amplification,
                model_amplification=joint.model_amplification,
            )
        )
    harmonics.sort(key=lambda item: item.h)
    table = HarmonicTable(
        component=component,
        unit=unit,
        h=np.array([item.h for item in harmonics]),
        coefficient=np.array([item.coefficient for item in harmonics]),
        speed_unit="rad/s",
        phase_rad=None,
    )
    return HarmonicFitResult(
        table=table,
        harmonics=tuple(harmonics),
        component=component,
        unit=unit,
        speed_rad_s=speed,
        df_hz=df,
        mode_freq_hz=modes,
        mode_tolerance=float(mode_tolerance),
        detection_snr=float(detection_snr),
        line_half_width_bins=hw,
        floor_half_width_bins=int(floor_half_width_bins),
        cluster_tolerance=float(cluster_tolerance),
        min_runs=int(min_runs),
        h_min=h_lo,
        h_max=h_hi,
        noise_floor_correction=bool(noise_floor_correction),
        mode_model=mode_model,
        modes=mode_fit.modes if mode_fit is not None else (),
        mode_fit=mode_fit,
    )
