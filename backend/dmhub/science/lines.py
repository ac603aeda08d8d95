"""Line spectra from a PSD: extraction, amplitude, refinement and labelling (§6.3.1.2(1), §10.1.2.2).

A *line* is a peak of a one-sided PSD that stands above the local noise floor by ``prominence_db``:

* local floor — running median of the PSD over ``floor_window_hz`` (``scipy.ndimage.median_filter``);
  the median ignores the few bins of a line, so it follows the continuous part of the spectrum;
* peaks — ``scipy.signal.find_peaks`` on ``10·log10 PSD`` with the height threshold
  ``10·log10 floor + prominence_db`` per bin and a minimum distance of one main lobe (``2h + 1`` bins),
  so that one line gives one peak;
* amplitude — band power over the line's main lobe, ``rms = sqrt(Σ_{k0-h}^{k0+h} PSD_k · Δf)``
  (§5 of the manual's spectral definitions: band power ``P_s = ∫ E df``), ``0-p = √2 · rms``. This does not
  depend on the window: the PSD is normalised by the window power ``Σw²`` (App. VI.2), so a sine of
  amplitude ``A`` has ``Σ_all PSD·Δf = A²/2`` and nearly all of it lies in the main lobe. The narrowband
  value ``sqrt(PSD·Δf)`` of the peak bin would under-read by ``sqrt(ENBW)`` (0.816 for Hanning);
* noise floor under the line — by default (``subtract_floor=True``) the floor power ``N̂·B`` over the
  line's band ``B = (2h + 1)·Δf`` is taken off the band power, ``A_0p² = 2·(P_band − N̂·B)`` (DOMAIN §6);
  without it the amplitude reads high by ``≈ ½·(N·B/P)`` relative. ``N̂`` is the *mean* of the bins of
  the floor window that are not in a detected line's lobes (``floor_estimator="mean"``): the bins of a
  Welch PSD are ``N·χ²_ν/ν`` distributed, so their mean is ``N`` whatever ``ν``, while their running
  median (used only to *detect* peaks) lies below it by the median of ``χ²_ν/ν`` (0.69 for ``ν = 2``,
  0.97 for ``ν = 64``);
* uncertainty — ``σ_P`` of the floor-subtracted band power from the noise floor, the window and the
  segment grid (:func:`line_power_variance`), ``σ_A/A = σ_P/(2P)``;
* frequency — power-weighted centroid ``Σ f_k P_k / Σ P_k`` over the same bins (unbiased for a sine on a
  white floor: the sampled ``|W(ν)|²`` of a length-``N`` window has an exact first moment), or a
  parabola through the log PSD of the peak bin and its two neighbours.

The main-lobe half width ``h`` defaults per window (rectangular 1, Hanning and Hamming 2, 3-term
Blackman-Harris 3, flattop 5 bins without zero padding) and is scaled by ``nfft / segment_samples`` when
the segments were zero padded.

For the estimator bound, :func:`refine_lines_lsq` fits ``Σ A_i sin(2π f_i t + φ_i)`` to the time data by
least squares (``scipy.optimize.least_squares``, seeded from the PSD lines) and gives frequency,
amplitude and phase per line with their Cramér-Rao standard deviations; :func:`harmonic_phases` fits
the harmonics ``h·f_1`` of a shaft speed and states their phases relative to a once-per-revolution
reference (a tach pulse, or the 1N line: ``φ_h − h·φ_1``).

Labelling matches each line to the nearest reference frequency within a tolerance: shaft harmonics
``hN`` (1N = imbalance), the bearing frequencies of :func:`bearing_frequencies` (eqs. 10.1.2-1 … 10.1.2-4),
drive-frequency and pulse-rate harmonics, and sum / difference tones ``f_a ± f_b`` of components that
were themselves found (the nonlinearities of §10.1.2.2 produce them).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Final, Literal, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_callable
from dmhub.science.windows import get_window

median_filter = lazy_callable("scipy.ndimage", "median_filter")
uniform_filter1d = lazy_callable("scipy.ndimage", "uniform_filter1d")
least_squares = lazy_callable("scipy.optimize", "least_squares")
find_peaks = lazy_callable("scipy.signal", "find_peaks")

RefineMethod = Literal["centroid", "parabolic-log"]
FloorEstimator = Literal["mean", "median"]
RotatingRing = Literal["inner", "outer"]

#: Main-lobe half width [bins, no zero padding] used for the band power of a line, per window of
#: table VI.1-1: the first null of the window's transform is at ±1 (rectangular), ±2 (Hanning, Hamming),
#: ±3 (3-term Blackman-Harris), ±5 bins (5-term flattop).
MAIN_LOBE_HALF_WIDTH_BINS: Final[dict[str, int]] = {
    "rectangular": 1,
    "hanning": 2,
    "hamming": 2,
    "blackman-harris": 3,
    "flattop": 5,
}


class PsdLike(Protocol):
    """What :func:`extract_lines` needs of a :class:`dmhub.science.spectra.PsdResult`."""

    @property
    def freq_hz(self) -> NDArray[np.float64]: ...

    @property
    def psd(self) -> NDArray[np.float64]: ...

    @property
    def df_hz(self) -> float: ...

    @property
    def window(self) -> str: ...

    @property
    def nfft(self) -> int: ...

    @property
    def segment_samples(self) -> int: ...

    @property
    def unit(self) -> str: ...


# ------------------------------------------------------------------------------------ bearing frequencies


@dataclass(frozen=True)
class BearingFrequencies:
    """Defect frequencies of a ball bearing (§10.1.2.2 (1), eqs. 10.1.2-1 … 10.1.2-4).

    Attributes
    ----------
    shaft_hz : float
        Rotation frequency ``n`` of the rotating ring relative to the fixed one [Hz].
    cage_hz : float
        Cage (retainer) rotation, FTF: ``(1 - γ)/2 · n`` (inner ring rotating, eq. 10.1.2-1) or
        ``(1 + γ)/2 · n`` (outer ring rotating).
    ball_spin_hz : float
        Ball spin, BSF: ``D_pw/(2 D_w) · (1 - γ²) · n``.
    ball_defect_hz : float
        Ball defect ``2 · BSF`` (eq. 10.1.2-2: a defect on a ball touches both races once per spin).
    outer_race_hz : float
        Ball pass on the outer race, BPFO: ``Z · |f_cage - f_outer|`` (``Z · FTF`` with the inner ring
        rotating, eq. 10.1.2-3).
    inner_race_hz : float
        Ball pass on the inner race, BPFI: ``Z · |f_inner - f_cage|`` (``Z · (n - FTF)``, eq. 10.1.2-4).
    gamma : float
        ``γ = D_w cos α / D_pw``.
    ball_diameter_m, pitch_diameter_m, contact_angle_rad, n_balls, rotating
        The geometry used.
    """

    shaft_hz: float
    cage_hz: float
    ball_spin_hz: float
    ball_defect_hz: float
    outer_race_hz: float
    inner_race_hz: float
    gamma: float
    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_rad: float
    n_balls: int
    rotating: str

    def orders(self) -> dict[str, float]:
        """The bearing frequencies as orders of the shaft speed (frequency / ``shaft_hz``), by label."""
        if self.shaft_hz == 0:
            raise ValueError("shaft_hz=0: orders are undefined at zero speed")
        return {label: f / self.shaft_hz for label, f in self.by_label().items()}

    def by_label(self) -> dict[str, float]:
        """``{"FTF": …, "BSF": …, "2BSF": …, "BPFO": …, "BPFI": …}`` [Hz]."""
        return {
            "FTF": self.cage_hz,
            "BSF": self.ball_spin_hz,
            "2BSF": self.ball_defect_hz,
            "BPFO": self.outer_race_hz,
            "BPFI": self.inner_race_hz,
        }


def _positive_finite(name: str, value: float) -> float:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float, np.integer, np.floating))
        or not (math.isfinite(float(value)) and value > 0)
    ):
        raise ValueError(f"{name}={value!r} must be a positive finite number")
    return float(value)


def bearing_frequencies(
    shaft_hz: float,
    *,
    ball_diameter_m: float,
    pitch_diameter_m: float,
    contact_angle_rad: float,
    n_balls: int,
    rotating: RotatingRing = "inner",
) -> BearingFrequencies:
    """Cage, ball-spin, ball-defect, outer- and inner-race frequencies (eqs. 10.1.2-1 … 10.1.2-4).

    With ``γ = D_w cos α / D_pw``, ring speeds ``f_i`` (inner) and ``f_o`` (outer), one of them
    ``shaft_hz`` and the other 0:

    * cage ``f_c = f_i (1 - γ)/2 + f_o (1 + γ)/2`` (eq. 10.1.2-1 for ``f_o = 0``);
    * ball spin ``BSF = D_pw/(2 D_w) (1 - γ²) |f_i - f_o|``; ball defect ``2 BSF`` (eq. 10.1.2-2, where the
      seed's ``(1/γ - γ) cos α · n/2 · 2`` is the same expression);
    * outer race ``BPFO = Z |f_c - f_o|``, inner race ``BPFI = Z |f_i - f_c|`` (eqs. 10.1.2-3/4; the OCR
      of the seed garbled these to ``S_o = ωZ`` and ``S_I = (1 - ω)Z``; these are the standard forms
      ``Z·FTF`` and ``Z·(n - FTF)`` the text describes).

    Parameters
    ----------
    shaft_hz : float
        Speed of the rotating ring [Hz] (≥ 0).
    ball_diameter_m, pitch_diameter_m : float
        Ball diameter ``D_w`` and pitch diameter ``D_pw`` [m] (only their ratio matters; ``D_w < D_pw``).
    contact_angle_rad : float
        Contact angle ``α`` [rad], ``0 ≤ α < π/2``.
    n_balls : int
        Number of balls ``Z`` (≥ 1).
    rotating : {"inner", "outer"}
        Which ring rotates (inner for a wheel on a fixed housing; with the outer ring rotating the cage
        runs at ``(1 + γ)/2 · n``, ≈ 0.6 n as in §7.2.2.2).

    Returns
    -------
    BearingFrequencies
    """
    if isinstance(shaft_hz, bool) or not (
        isinstance(shaft_hz, (int, float, np.integer, np.floating))
        and math.isfinite(float(shaft_hz))
        and shaft_hz >= 0
    ):
        raise ValueError(f"shaft_hz={shaft_hz!r} must be a finite speed >= 0 [Hz]")
    d_w = _positive_finite("ball_diameter_m", ball_diameter_m)
    d_pw = _positive_finite("pitch_diameter_m", pitch_diameter_m)
    if d_w >= d_pw:
        raise ValueError(
            f"ball_diameter_m={ball_diameter_m!r} must be smaller than pitch_diameter_m={pitch_diameter_m!r}"
        )
    if isinstance(contact_angle_rad, bool) or not (
        isinstance(contact_angle_rad, (int, float, np.integer, np.floating))
        and 0 <= contact_angle_rad < math.pi / 2
    ):
        raise ValueError(f"contact_angle_rad={contact_angle_rad!r} must be in [0, π/2) [rad]")
    if isinstance(n_balls, bool) or not (isinstance(n_balls, (int, np.integer)) and n_balls >= 1):
        raise ValueError(f"n_balls={n_balls!r} must be a positive integer")
    if rotating not in ("inner", "outer"):
        raise ValueError(f"rotating={rotating!r} must be 'inner' or 'outer'")
    n = float(shaft_hz)
    gamma = d_w * math.cos(float(contact_angle_rad)) / d_pw
    f_inner, f_outer = (n, 0.0) if rotating == "inner" else (0.0, n)
    f_cage = f_inner * (1 - gamma) / 2 + f_outer * (1 + gamma) / 2
    bsf = d_pw / (2 * d_w) * (1 - gamma**2) * abs(f_inner - f_outer)
    return BearingFrequencies(
        shaft_hz=n,
        cage_hz=f_cage,
        ball_spin_hz=bsf,
        ball_defect_hz=2 * bsf,
        outer_race_hz=int(n_balls) * abs(f_cage - f_outer),
        inner_race_hz=int(n_balls) * abs(f_inner - f_cage),
        gamma=gamma,
        ball_diameter_m=d_w,
        pitch_diameter_m=d_pw,
        contact_angle_rad=float(contact_angle_rad),
        n_balls=int(n_balls),
        rotating=rotating,
    )


# -------------------------------------------------------------------------------------- reference sets


@dataclass(frozen=True)
class ReferenceFrequency:
    """A frequency a line may be labelled with.

    Attributes
    ----------
    label : str
        E.g. ``"1N"``, ``"BPFO"``, ``"2fd"``, ``"1N+FTF"``.
    frequency_hz : float
        Reference frequency [Hz].
    order_h : float | None
        Frequency divided by the base frequency of its family (shaft speed for ``hN`` and bearing
        lines, drive frequency for drive harmonics …), ``None`` if it has none.
    kind : str
        ``"harmonic"``, ``"bearing"``, ``"sum"`` or ``"difference"``.
    """

    label: str
    frequency_hz: float
    order_h: float | None
    kind: str


def harmonic_series(
    base_hz: float, n_harmonics: int, *, name: str = "N", first: int = 1
) -> tuple[ReferenceFrequency, ...]:
    """Harmonics ``h · base_hz`` for ``h = first … n_harmonics``, labelled ``f"{h}{name}"``.

    ``name="N"`` gives the shaft harmonics 1N, 2N … of §10.1 (``base_hz`` = speed in Hz); use e.g.
    ``name="fd"`` for a cryocooler's drive frequency (§10.3) or ``name="fp"`` for a stepping motor's
    pulse rate (§10.4).
    """
    base = _positive_finite("base_hz", base_hz)
    if isinstance(n_harmonics, bool) or not (isinstance(n_harmonics, (int, np.integer)) and n_harmonics >= 1):
        raise ValueError(f"n_harmonics={n_harmonics!r} must be a positive integer")
    if isinstance(first, bool) or not (isinstance(first, (int, np.integer)) and 1 <= first <= n_harmonics):
        raise ValueError(f"first={first!r} must be an integer in [1, n_harmonics={n_harmonics}]")
    return tuple(
        ReferenceFrequency(label=f"{h}{name}", frequency_hz=h * base, order_h=float(h), kind="harmonic")
        for h in range(int(first), int(n_harmonics) + 1)
    )


def bearing_references(
    bearing: BearingFrequencies, *, harmonics: Sequence[int] = (1,)
) -> tuple[ReferenceFrequency, ...]:
    """FTF, BSF, 2BSF, BPFO and BPFI (and their harmonics ``m`` labelled ``"m·BPFO"`` …) as references.

    A harmonic that falls on an earlier reference's frequency (``2·BSF`` = ``2BSF``) is left out.
    """
    if not harmonics or any(
        isinstance(m, bool) or not (isinstance(m, (int, np.integer)) and m >= 1) for m in harmonics
    ):
        raise ValueError(f"harmonics={tuple(harmonics)!r} must be positive integers")
    refs: list[ReferenceFrequency] = []
    seen: list[float] = []
    for m in harmonics:
        for label, f in bearing.by_label().items():
            frequency = int(m) * f
            if any(math.isclose(frequency, s, rel_tol=1e-12) for s in seen):
                continue
            seen.append(frequency)
            refs.append(
                ReferenceFrequency(
                    label=label if m == 1 else f"{m}·{label}",
                    frequency_hz=frequency,
                    order_h=frequency / bearing.shaft_hz if bearing.shaft_hz > 0 else None,
                    kind="bearing",
                )
            )
    return tuple(refs)


def _base_hz(ref: ReferenceFrequency) -> float | None:
    """Base frequency ``f / h`` of a reference's family, ``None`` without a (non-zero) order."""
    if ref.order_h is None or ref.order_h == 0:
        return None
    return ref.frequency_hz / ref.order_h


def _same_base(a: ReferenceFrequency, b: ReferenceFrequency) -> bool:
    base_a, base_b = _base_hz(a), _base_hz(b)
    return base_a is not None and base_b is not None and math.isclose(base_a, base_b, rel_tol=1e-9)


def sum_difference_references(
    references: Sequence[ReferenceFrequency],
) -> tuple[ReferenceFrequency, ...]:
    """Sum and difference tones ``f_a + f_b`` and ``|f_a - f_b|`` of every pair of ``references``.

    Labels are ``"a+b"`` and ``"a-b"`` with ``a`` the higher frequency of the two. The order is the
    sum / difference of the orders when both are orders of the *same* base frequency
    (``f_a / h_a = f_b / h_b``, e.g. ``2N - FTF`` = ``2 - FTF/N``: shaft harmonics and bearing lines are
    both orders of the shaft speed); a tone mixing two families, such as ``1fp - 1fd`` of a stepper's
    pulse rate and a cryocooler's drive frequency, has no order (``None``) — adding the two orders
    would give a meaningless ``0``. Zero differences are left out.
    """
    out: list[ReferenceFrequency] = []
    refs = list(references)
    for i, a in enumerate(refs):
        for b in refs[i + 1 :]:
            hi, lo = (a, b) if a.frequency_hz >= b.frequency_hz else (b, a)
            sum_order = difference_order = None
            if _same_base(hi, lo) and hi.order_h is not None and lo.order_h is not None:
                sum_order = hi.order_h + lo.order_h
                difference_order = hi.order_h - lo.order_h
            out.append(
                ReferenceFrequency(
                    label=f"{hi.label}+{lo.label}",
                    frequency_hz=hi.frequency_hz + lo.frequency_hz,
                    order_h=sum_order,
                    kind="sum",
                )
            )
            difference = hi.frequency_hz - lo.frequency_hz
            if difference > 0:
                out.append(
                    ReferenceFrequency(
                        label=f"{hi.label}-{lo.label}",
                        frequency_hz=difference,
                        order_h=difference_order,
                        kind="difference",
                    )
                )
    return tuple(out)


# -------------------------------------------------------------------------------------------- extraction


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
    df = _positive_finite("df_hz", df_hz)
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
    prominence = _positive_finite("prominence_db", prominence_db)
    if floor_window_hz is None:
        floor_bins = 15 * line_bins
    else:
        floor_bins = round(_positive_finite("floor_window_hz", floor_window_hz) / df)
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


# -------------------------------------------------------------------------------------------- labelling


def _match(
    frequency: float,
    references: Sequence[ReferenceFrequency],
    tolerance_hz: float,
    tolerance_rel: float,
) -> ReferenceFrequency | None:
    best: ReferenceFrequency | None = None
    best_error = math.inf
    for ref in references:
        error = abs(frequency - ref.frequency_hz)
        if error <= max(tolerance_hz, tolerance_rel * ref.frequency_hz) and error < best_error:
            best, best_error = ref, error
    return best


def _labelled(line: SpectralLine, ref: ReferenceFrequency) -> SpectralLine:
    return dataclasses.replace(line, label=ref.label, order_h=ref.order_h, reference_hz=ref.frequency_hz)


def label_lines(
    extraction: LineExtraction,
    references: Sequence[ReferenceFrequency],
    *,
    tolerance_hz: float | None = None,
    tolerance_rel: float | None = None,
    sum_difference: bool = True,
) -> LineExtraction:
    """Label every line with the nearest reference frequency within tolerance (§10.1.2.2).

    Parameters
    ----------
    extraction : LineExtraction
        Result of :func:`extract_lines` (earlier labels are replaced).
    references : sequence of ReferenceFrequency
        E.g. ``harmonic_series(speed_hz, 6) + bearing_references(bearing)``. When two references are at
        the same distance, the earlier one wins.
    tolerance_hz, tolerance_rel : float, optional
        A line matches ``f_ref`` when ``|f - f_ref| ≤ max(tolerance_hz, tolerance_rel · f_ref)``. With
        neither given, one bin (``df_hz``).
    sum_difference : bool
        After the first pass, try the still unlabelled lines against the sum and difference tones of the
        references that were found in the same channel (:func:`sum_difference_references`).

    Returns
    -------
    LineExtraction
        A copy with labels, orders and reference frequencies filled in, and the tolerance recorded.
    """
    refs = tuple(references)
    if not refs:
        raise ValueError("references is empty: give at least one ReferenceFrequency")
    for ref in refs:
        if not (math.isfinite(ref.frequency_hz) and ref.frequency_hz >= 0):
            raise ValueError(f"references: {ref.label!r} has frequency_hz={ref.frequency_hz!r}")
    tol_hz = 0.0 if tolerance_hz is None else float(tolerance_hz)
    tol_rel = 0.0 if tolerance_rel is None else float(tolerance_rel)
    if not (math.isfinite(tol_hz) and tol_hz >= 0):
        raise ValueError(f"tolerance_hz={tolerance_hz!r} must be a finite tolerance >= 0 [Hz]")
    if not (math.isfinite(tol_rel) and 0 <= tol_rel < 1):
        raise ValueError(f"tolerance_rel={tolerance_rel!r} must be in [0, 1)")
    if tolerance_hz is None and tolerance_rel is None:
        tol_hz = extraction.df_hz
    tried: list[ReferenceFrequency] = list(refs)
    tables: list[LineTable] = []
    for table in extraction.tables:
        lines = [
            dataclasses.replace(line, label=None, order_h=None, reference_hz=None) for line in table.lines
        ]
        found: list[ReferenceFrequency] = []
        for i, line in enumerate(lines):
            match = _match(line.frequency_hz, refs, tol_hz, tol_rel)
            if match is not None:
                lines[i] = _labelled(line, match)
                if match not in found:
                    found.append(match)
        if sum_difference and len(found) >= 2:
            combos = sum_difference_references(found)
            tried.extend(c for c in combos if c not in tried)
            for i, line in enumerate(lines):
                if line.label is None:
                    combo = _match(line.frequency_hz, combos, tol_hz, tol_rel)
                    if combo is not None:
                        lines[i] = _labelled(line, combo)
        tables.append(LineTable(channel=table.channel, lines=tuple(lines)))
    return dataclasses.replace(
        extraction,
        tables=tuple(tables),
        references=tuple(tried),
        tolerance_hz=tol_hz,
        tolerance_rel=tol_rel,
    )


# ---------------------------------------------------------------------------------- least-squares lines


def _sine_fit(
    t: NDArray[np.float64],
    y: NDArray[np.float64],
    freq_hz: NDArray[np.float64],
    *,
    bound_hz: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Least squares ``y ≈ c + Σ a_i sin(2π f_i t) + b_i cos(2π f_i t)`` over ``f_i`` (within ``±bound_hz``
    of the seeds), ``a_i``, ``b_i`` and ``c``; returns ``(f, a, b)``. Seeds of ``a, b`` are the linear
    least-squares solution at the seed frequencies."""
    n_lines = freq_hz.size
    # the least-squares cost has local minima 1/T apart: seed each frequency at the peak of the
    # zero-padded periodogram of the whole record within ±bound_hz of the PSD line
    nfft = 1 << (8 * t.size - 1).bit_length()
    spectrum = np.abs(np.fft.rfft(y, nfft))
    grid = np.fft.rfftfreq(nfft, float(t[1] - t[0]))
    freq_hz = freq_hz.copy()
    for i, f in enumerate(freq_hz):
        near = np.flatnonzero(np.abs(grid - f) <= bound_hz)
        if near.size:
            freq_hz[i] = grid[near[np.argmax(spectrum[near])]]

    def design(f: NDArray[np.float64]) -> NDArray[np.float64]:
        arg = 2.0 * np.pi * np.outer(t, f)
        return np.hstack([np.sin(arg), np.cos(arg), np.ones((t.size, 1))])

    coefficients, *_ = np.linalg.lstsq(design(freq_hz), y, rcond=None)
    x0 = np.concatenate([freq_hz, coefficients])

    def unpack(theta: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
        return (
            theta[:n_lines],
            theta[n_lines : 2 * n_lines],
            theta[2 * n_lines : 3 * n_lines],
            theta[3 * n_lines :],
        )

    def residual(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        f, a, b, c = unpack(theta)
        arg = 2.0 * np.pi * np.outer(t, f)
        return np.sin(arg) @ a + np.cos(arg) @ b + c[0] - y  # type: ignore[no-any-return]

    def jacobian(theta: NDArray[np.float64]) -> NDArray[np.float64]:
        f, a, b, _ = unpack(theta)
        arg = 2.0 * np.pi * np.outer(t, f)
        s, c = np.sin(arg), np.cos(arg)
        d_f = 2.0 * np.pi * t[:, None] * (c * a - s * b)
        return np.hstack([d_f, s, c, np.ones((t.size, 1))])

    lower = np.full(x0.size, -np.inf)
    upper = np.full(x0.size, np.inf)
    lower[:n_lines] = freq_hz - bound_hz / 4
    upper[:n_lines] = freq_hz + bound_hz / 4
    solution = least_squares(residual, x0, jac=jacobian, bounds=(lower, upper), method="trf", x_scale="jac")
    f, a, b, _ = unpack(np.asarray(solution.x, dtype=np.float64))
    return f, a, b


#: Largest design matrix (samples × parameters) :func:`refine_lines_lsq` builds per channel.
MAX_LSQ_VALUES: Final[int] = 60_000_000


def _time_signal(x: ArrayLike, fs_hz: float) -> tuple[NDArray[np.float64], float]:
    samples = np.asarray(x, dtype=np.float64)
    fs = _positive_finite("fs_hz", fs_hz)
    if samples.ndim < 1 or samples.shape[-1] < 8:
        raise ValueError(f"x must have at least 8 samples on its last axis, got shape {samples.shape}")
    if not np.all(np.isfinite(samples)):
        raise ValueError("x must be finite")
    return samples, fs


def refine_lines_lsq(x: ArrayLike, fs_hz: float, extraction: LineExtraction) -> LineExtraction:
    """Frequency, amplitude and phase of every extracted line by least squares on the time data.

    Fits ``x(t) ≈ c + Σ_i A_i sin(2π f_i t + φ_i)`` (``t = 0`` at the first sample) to each channel with
    ``scipy.optimize.least_squares``, all lines of the channel together, seeded from the PSD lines
    (frequency within ±1 bin). This is the estimator bound for sines in white noise: with ``N̂`` the
    (mean) floor PSD at the line and ``T = n/fs`` the record length, the Cramér-Rao standard deviations
    ``σ_A = sqrt(N̂/T)`` (= ``sqrt(2σ²/n)``), ``σ_φ = 2·σ_A/A`` (the phase at ``t = 0``, the start of the
    record: twice the σ at its centre, because a frequency error turns the phase there) and ``σ_f = sqrt(3·N̂/(π²·A²·T³))`` are
    stored with each line (Kay 1993, §3.11, with ``σ² = N̂·fs/2``).

    Parameters
    ----------
    x : array_like, shape (..., n)
        The samples the PSD of ``extraction`` was computed from (same leading axes) [unit].
    fs_hz : float
        Sampling frequency [Hz].
    extraction : LineExtraction
        Lines from :func:`extract_lines` (labels are kept).

    Returns
    -------
    LineExtraction
        A copy with ``method="lsq"``; the band-power S/N, bins and labels are unchanged.
    """
    samples, fs = _time_signal(x, fs_hz)
    if samples.shape[:-1] != extraction.channel_shape:
        raise ValueError(
            f"x has leading shape {samples.shape[:-1]}, the extraction's channels {extraction.channel_shape}"
        )
    n = samples.shape[-1]
    duration = n / fs
    t = np.arange(n, dtype=np.float64) / fs
    flat = samples.reshape(-1, n)
    floor = extraction.floor_psd.reshape(-1, extraction.freq_hz.size)
    tables: list[LineTable] = []
    for row, table in enumerate(extraction.tables):
        if not table.lines:
            tables.append(table)
            continue
        if n * (3 * len(table.lines) + 1) > MAX_LSQ_VALUES:
            raise ValueError(
                f"a least-squares fit of {len(table.lines)} lines to {n} samples exceeds {MAX_LSQ_VALUES:.0e} "
                "values; shorten the record or narrow f_min_hz / f_max_hz"
            )
        seeds = table.frequency_hz
        f, a, b = _sine_fit(t, flat[row] - float(np.mean(flat[row])), seeds, bound_hz=extraction.df_hz)
        lines = []
        for i, line in enumerate(table.lines):
            amplitude = float(math.hypot(a[i], b[i]))
            n0 = float(floor[row, line.peak_bin])
            sigma_a = math.sqrt(n0 / duration)
            lines.append(
                dataclasses.replace(
                    line,
                    frequency_hz=float(f[i]),
                    amplitude_0p=amplitude,
                    rms=amplitude / math.sqrt(2.0),
                    amplitude_0p_std=sigma_a,
                    rms_std=sigma_a / math.sqrt(2.0),
                    frequency_std_hz=math.sqrt(3.0 * n0 / (math.pi**2 * amplitude**2 * duration**3))
                    if amplitude > 0
                    else math.inf,
                    phase_rad=float(math.atan2(b[i], a[i])),
                    phase_std_rad=2.0 * sigma_a / amplitude if amplitude > 0 else math.inf,
                )
            )
        tables.append(LineTable(channel=table.channel, lines=tuple(lines)))
    return dataclasses.replace(extraction, tables=tuple(tables), method="lsq")


# ------------------------------------------------------------------------------------- harmonic phases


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
    f1 = _positive_finite("fundamental_hz", fundamental_hz)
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
