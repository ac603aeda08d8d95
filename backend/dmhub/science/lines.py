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
* frequency — power-weighted centroid ``Σ f_k P_k / Σ P_k`` over the same bins (unbiased for a sine on a
  white floor: the sampled ``|W(ν)|²`` of a length-``N`` window has an exact first moment), or a
  parabola through the log PSD of the peak bin and its two neighbours.

The main-lobe half width ``h`` defaults per window (rectangular 1, Hanning and Hamming 2, 3-term
Blackman-Harris 3, flattop 5 bins without zero padding) and is scaled by ``nfft / segment_samples`` when
the segments were zero padded.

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
from numpy.typing import NDArray

from dmhub.core.lazy import lazy_callable

median_filter = lazy_callable("scipy.ndimage", "median_filter")
find_peaks = lazy_callable("scipy.signal", "find_peaks")

RefineMethod = Literal["centroid", "parabolic-log"]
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
        ``sqrt(Σ PSD·Δf)`` over bins ``first_bin … last_bin`` [unit rms].
    amplitude_0p : float
        ``√2 · rms`` [unit, 0-p] — the amplitude of the equivalent sine.
    prominence_db : float
        Peak bin above the local floor, ``10·log10(PSD_k0 / floor_k0)`` [dB].
    peak_bin, first_bin, last_bin : int
        Peak bin and the bins summed for ``rms``.
    label, order_h, reference_hz
        Matched reference (``None`` until labelled or when nothing matched within tolerance).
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
        ``(..., n_freq)`` running-median floor [unit²/Hz].
    df_hz, window, half_width_bins, prominence_db, floor_window_hz, floor_window_bins, refine,
    subtract_floor, f_min_hz, f_max_hz, unit
        Parameters used. With ``subtract_floor`` the floor power ``floor_k0 · (2h+1) · Δf`` was taken off
        each line's band power (clipped at 0).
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
    subtract_floor: bool = False,
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
) -> LineExtraction:
    """Lines of a one-sided PSD (a :class:`~dmhub.science.spectra.PsdResult`); see the module notes.

    Parameters
    ----------
    spectrum : PsdResult
        One-sided PSD ``(..., n_freq)`` [unit²/Hz] with its grid, bin width, window, ``nfft`` and
        ``segment_samples`` (for the main-lobe width under zero padding).
    prominence_db, floor_window_hz, half_width_bins, refine, subtract_floor, f_min_hz, f_max_hz
        As for :func:`extract_lines_from_arrays`.

    Returns
    -------
    LineExtraction
    """
    zero_padding = spectrum.nfft / spectrum.segment_samples if spectrum.segment_samples > 0 else 1.0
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
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        unit=spectrum.unit,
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
    subtract_floor: bool = False,
    f_min_hz: float | None = None,
    f_max_hz: float | None = None,
    unit: str = "",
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
        Minimum height of a line's peak bin above the local floor [dB] (> 0).
    floor_window_hz : float, optional
        Width of the running median giving the floor [Hz]; default ``15 · (2h + 1)`` bins. It must cover
        at least ``3 · (2h + 1)`` bins so that a line does not lift its own floor.
    half_width_bins : int, optional
        Main-lobe half width ``h`` [bins]; default from :data:`MAIN_LOBE_HALF_WIDTH_BINS` ×
        ``zero_padding``, rounded up.
    refine : {"centroid", "parabolic-log"}
        Frequency refinement: power-weighted centroid over the ``2h + 1`` bins, or the vertex of a
        parabola through ``ln PSD`` at the peak bin and its neighbours.
    subtract_floor : bool
        Take the floor power ``floor_k0 · Δf`` per bin off the line's band power (and centroid weights).
    f_min_hz, f_max_hz : float, optional
        Only peaks in ``[f_min_hz, f_max_hz]`` are reported (default: the whole grid).
    unit : str
        Unit of the quantity (the PSD is unit²/Hz).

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
    lo_f = float(freq[0]) if f_min_hz is None else float(f_min_hz)
    hi_f = float(freq[-1]) if f_max_hz is None else float(f_max_hz)
    if not (math.isfinite(lo_f) and math.isfinite(hi_f) and lo_f < hi_f):
        raise ValueError(f"f_min_hz={f_min_hz!r} and f_max_hz={f_max_hz!r} must give a non-empty band")

    lead = p.shape[:-1]
    n_freq = freq.size
    p2 = p.reshape(-1, n_freq)
    floor = median_filter(p2, size=(1, floor_bins), mode="nearest")
    tiny = np.finfo(np.float64).tiny
    level_db = 10.0 * np.log10(np.maximum(p2, tiny))
    floor_db = 10.0 * np.log10(np.maximum(floor, tiny))
    tables: list[LineTable] = []
    for row, channel in enumerate(np.ndindex(*lead) if lead else [()]):
        peaks, _ = find_peaks(level_db[row], height=floor_db[row] + prominence, distance=line_bins)
        lines: list[SpectralLine] = []
        for k0 in peaks:
            if not (lo_f <= freq[k0] <= hi_f):
                continue
            first = max(0, int(k0) - h)
            last = min(n_freq - 1, int(k0) + h)
            band = p2[row, first : last + 1]
            if subtract_floor:
                band = np.maximum(band - floor[row, k0], 0.0)
            power = float(np.sum(band)) * df
            if refine == "centroid" and power > 0:
                frequency = float(np.dot(freq[first : last + 1], band) / np.sum(band))
            else:
                a, b, c = np.log(np.maximum(p2[row, k0 - 1 : k0 + 2], tiny))
                curvature = a - 2 * b + c
                delta = 0.5 * (a - c) / curvature if curvature < 0 else 0.0
                frequency = float(freq[k0] + delta * df)
            rms = math.sqrt(power)
            lines.append(
                SpectralLine(
                    frequency_hz=frequency,
                    rms=rms,
                    amplitude_0p=math.sqrt(2.0) * rms,
                    prominence_db=float(level_db[row, k0] - floor_db[row, k0]),
                    peak_bin=int(k0),
                    first_bin=first,
                    last_bin=last,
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
