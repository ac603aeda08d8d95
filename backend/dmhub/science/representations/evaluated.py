"""The three forms every representation evaluates to, and the conversions between quantities.

*Lines* (:class:`EvaluatedLines`, 0-p or rms, ``rms = 0-p / √2``, eq. 6.3.1.2-1), a *binned spectrum*
(:class:`EvaluatedSpectrum`: one-sided PSD [unit²/Hz] or narrowband RMS per bin of Δf, ``sqrt(PSD·Δf)``,
eq. 6.3.1.1-11; a line contributes its rms to the bin whose cell ``[f_i − Δf/2, f_i + Δf/2)`` holds it) and
a *time series* (:class:`EvaluatedTimeSeries`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.representations.quantities import (
    _SQRT2,
    GRID_RTOL,
    LINE_QUANTITY_KINDS,
    FloatArray,
    LineQuantityKind,
    SpectralQuantity,
    _same_df,
)
from dmhub.science.validate import check_choice, check_positive


def _grid(freq_hz: ArrayLike | None, name: str = "freq_hz") -> FloatArray:
    if freq_hz is None:
        raise ValueError(f"{name} is required: give the frequency grid [Hz] to evaluate on")
    arr = np.asarray(freq_hz, dtype=np.float64)
    if arr.ndim != 1 or arr.size == 0:
        raise ValueError(f"{name} must be a non-empty 1-D grid, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)) or np.any(arr < 0.0) or np.any(np.diff(arr) <= 0.0):
        raise ValueError(f"{name} must be finite, >= 0 and strictly increasing")
    return arr


def _uniform_spacing(freq: FloatArray) -> float | None:
    if freq.size < 2:
        return None
    steps = np.diff(freq)
    step = float(np.mean(steps))
    if np.all(np.abs(steps - step) <= GRID_RTOL * max(step, 1e-300) + 1e-12 * float(freq[-1])):
        return step
    return None


@dataclass(frozen=True)
class EvaluatedLines:
    """Lines of one axis in a stated quantity (``line_0p`` or ``line_rms``).

    Attributes
    ----------
    axis : str
        Component.
    quantity : SpectralQuantity
        ``line_0p`` [unit 0-p] or ``line_rms`` [unit rms].
    freq_hz : NDArray[np.float64]
        ``(n,)`` line frequencies [Hz], increasing.
    amplitude : NDArray[np.float64]
        ``(n,)`` amplitudes in ``quantity``.
    phase_rad : NDArray[np.float64] | None
        ``(n,)`` sine phases φ in ``A sin(2πft + φ)`` [rad] (NaN where unknown), or ``None``.
    amplitude_meaning : str | None
        What the source amplitude meant (``"0-p worst window"``, ``"3sigma"``, ``"rms"``, or a free
        description of a measurement).
    labels : tuple[str, ...]
        Per-line labels (empty when none).
    dc_value : float
        Constant part [unit] that the line list leaves out (a Fourier series' ``a_0/2``).
    speed_rad_s : float | None
        Speed the model was evaluated at.
    source_kind : str
        Representation or analysis it came from.
    conversions : tuple[str, ...]
        Conversions applied, in order (``"line_0p -> line_rms (÷√2)"``).
    """

    axis: str
    quantity: SpectralQuantity
    freq_hz: FloatArray
    amplitude: FloatArray
    phase_rad: FloatArray | None = None
    amplitude_meaning: str | None = None
    labels: tuple[str, ...] = ()
    dc_value: float = 0.0
    speed_rad_s: float | None = None
    source_kind: str = ""
    conversions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.quantity.is_line:
            raise ValueError(f"EvaluatedLines needs a line quantity, got {self.quantity.describe()}")
        freq = np.asarray(self.freq_hz, dtype=np.float64).ravel()
        amp = np.asarray(self.amplitude, dtype=np.float64).ravel()
        if freq.shape != amp.shape:
            raise ValueError(f"freq_hz has {freq.size} lines but amplitude has {amp.size}")
        if not np.all(np.isfinite(freq)) or np.any(freq <= 0.0):
            raise ValueError("line frequencies freq_hz must be finite and > 0")
        if np.any(amp < 0.0):
            raise ValueError("line amplitudes must be >= 0 (put the sign into the phase)")
        order = np.argsort(freq, kind="stable")
        object.__setattr__(self, "freq_hz", freq[order])
        object.__setattr__(self, "amplitude", amp[order])
        if self.phase_rad is not None:
            phase = np.asarray(self.phase_rad, dtype=np.float64).ravel()
            if phase.shape != freq.shape:
                raise ValueError(f"phase_rad has {phase.size} values but there are {freq.size} lines")
            object.__setattr__(self, "phase_rad", phase[order])
        labels = tuple(self.labels)
        if labels:
            if len(labels) != freq.size:
                raise ValueError(f"labels has {len(labels)} entries but there are {freq.size} lines")
            labels = tuple(labels[i] for i in order)
        object.__setattr__(self, "labels", labels)

    @property
    def rms(self) -> FloatArray:
        """Line rms [unit rms]."""
        return self.amplitude if self.quantity.kind == "line_rms" else self.amplitude / _SQRT2

    @property
    def amplitude_0p(self) -> FloatArray:
        """Line 0-p amplitude [unit]."""
        return self.amplitude if self.quantity.kind == "line_0p" else self.amplitude * _SQRT2


@dataclass(frozen=True)
class EvaluatedSpectrum:
    """A binned spectrum of one axis on a frequency grid.

    Attributes
    ----------
    axis : str
    quantity : SpectralQuantity
        ``psd``, ``narrowband_rms`` (with Δf), ``amplitude_0p`` (with Δf) or ``band_rms``.
    freq_hz : NDArray[np.float64]
        ``(n,)`` bin centres [Hz], strictly increasing.
    value : NDArray[np.float64]
        ``(n,)`` values in ``quantity`` (NaN where the source does not define the spectrum).
    resolution_hz : float | None
        Bin width of the estimate behind a PSD (Welch ``fs/nfft``); ``None`` for a model density.
    speed_rad_s, source_kind, conversions
        As for :class:`EvaluatedLines`.
    """

    axis: str
    quantity: SpectralQuantity
    freq_hz: FloatArray
    value: FloatArray
    resolution_hz: float | None = None
    speed_rad_s: float | None = None
    source_kind: str = ""
    conversions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.quantity.is_line:
            raise ValueError(
                f"EvaluatedSpectrum holds binned quantities, got {self.quantity.describe()}: use EvaluatedLines"
            )
        freq = _grid(self.freq_hz)
        value = np.asarray(self.value, dtype=np.float64).ravel()
        if value.shape != freq.shape:
            raise ValueError(f"value has {value.size} bins but freq_hz has {freq.size}")
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "value", value)
        if self.resolution_hz is not None:
            object.__setattr__(self, "resolution_hz", check_positive("resolution_hz", self.resolution_hz))


@dataclass(frozen=True)
class EvaluatedTimeSeries:
    """A representation sampled at ``fs_hz`` from ``t0_s``.

    ``phase_source`` is ``"given"`` (the model's phases), ``"random"`` (uniform in [0, 2π) from
    ``phase_seed``) or ``"none"`` (no phases involved); ``phase_rad`` the phases used (when there are any).
    """

    axis: str
    unit: str
    fs_hz: float
    t0_s: float
    data: FloatArray
    phase_source: str
    phase_seed: int | None = None
    phase_rad: FloatArray | None = None
    speed_rad_s: float | None = None
    source_kind: str = ""
    note: str = ""

    @property
    def time_s(self) -> FloatArray:
        return self.t0_s + np.arange(self.data.size, dtype=np.float64) / self.fs_hz

    @property
    def duration_s(self) -> float:
        return self.data.size / self.fs_hz


def convert_lines(lines: EvaluatedLines, kind: LineQuantityKind) -> EvaluatedLines:
    """Line amplitudes in ``kind``: ``rms = 0-p / √2`` (a sine); the identity when already there."""
    check_choice("kind", kind, LINE_QUANTITY_KINDS)
    if lines.quantity.kind == kind:
        return lines
    if kind == "line_rms":
        value, note = lines.amplitude / _SQRT2, "line_0p -> line_rms (÷√2)"
    else:
        value, note = lines.amplitude * _SQRT2, "line_rms -> line_0p (×√2)"
    return replace(
        lines,
        quantity=SpectralQuantity(kind, lines.quantity.unit),
        amplitude=value,
        conversions=(*lines.conversions, note),
    )


def lines_to_narrowband(
    lines: EvaluatedLines, *, freq_hz: ArrayLike, delta_f_hz: float | None = None
) -> EvaluatedSpectrum:
    """Narrowband RMS per bin of a line set: each bin holds the power sum of the rms of its lines.

    The bins are the cells ``[f_i − Δf/2, f_i + Δf/2)`` of a uniform grid of spacing Δf (``delta_f_hz``,
    default the grid spacing, which it must equal); lines outside every cell are not represented; bins
    without a line are 0.
    """
    freq = _grid(freq_hz)
    spacing = _uniform_spacing(freq)
    if delta_f_hz is None:
        if spacing is None:
            raise ValueError("freq_hz is not a uniform grid: give delta_f_hz and a grid of that spacing")
        df = spacing
    else:
        df = check_positive("delta_f_hz", delta_f_hz)
        if freq.size > 1 and (spacing is None or not _same_df(spacing, df, GRID_RTOL)):
            raise ValueError(
                f"delta_f_hz={df:g} must equal the spacing of freq_hz ({spacing!r} Hz): lines go into "
                "non-overlapping cells of width Δf"
            )
    rms = lines.rms
    index = np.floor((lines.freq_hz - (freq[0] - 0.5 * df)) / df + 1e-12).astype(np.int64)
    inside = (index >= 0) & (index < freq.size)
    power = np.zeros(freq.size, dtype=np.float64)
    np.add.at(power, index[inside], rms[inside] ** 2)
    return EvaluatedSpectrum(
        axis=lines.axis,
        quantity=SpectralQuantity("narrowband_rms", lines.quantity.unit, delta_f_hz=df),
        freq_hz=freq,
        value=np.sqrt(power),
        speed_rad_s=lines.speed_rad_s,
        source_kind=lines.source_kind,
        conversions=(*lines.conversions, f"{lines.quantity.kind} -> narrowband_rms (line rms into its bin)"),
    )


def convert_spectrum(
    spectrum: EvaluatedSpectrum,
    kind: Literal["psd", "narrowband_rms", "amplitude_0p"],
    *,
    delta_f_hz: float | None = None,
) -> EvaluatedSpectrum:
    """Convert a binned spectrum where the conversion is defined.

    * ``psd → narrowband_rms``: ``sqrt(PSD·Δf)`` with Δf the PSD's ``resolution_hz`` (an estimate: Δf must
      be that bin width) or, for a model density without resolution, the ``delta_f_hz`` given;
    * ``narrowband_rms → psd``: ``rms²/Δf``;
    * ``amplitude_0p ↔ narrowband_rms``: ``rms = A/√2`` per bin (same Δf); ``amplitude_0p → psd``:
      ``A²/(2Δf)``.

    Anything else (a band RMS, a change of Δf of an estimate) raises ``ValueError`` naming both quantities.
    """
    src = spectrum.quantity
    if src.kind == kind and delta_f_hz is None:
        return spectrum
    target_desc = f"{kind}" + ("" if delta_f_hz is None else f" (Δf = {delta_f_hz:g} Hz)")
    refuse = f"cannot convert {src.describe()} to {target_desc}"
    value = spectrum.value
    if src.kind == "psd" and kind == "narrowband_rms":
        if spectrum.resolution_hz is not None:
            if delta_f_hz is not None and not _same_df(delta_f_hz, spectrum.resolution_hz):
                raise ValueError(
                    f"{refuse}: the PSD was estimated with bins of {spectrum.resolution_hz:g} Hz; a narrowband "
                    "RMS of another Δf is not defined for an estimate (lines do not scale with Δf)"
                )
            df = spectrum.resolution_hz
        elif delta_f_hz is None:
            raise ValueError(f"{refuse}: give delta_f_hz, the bin width of the narrowband RMS")
        else:
            df = check_positive("delta_f_hz", delta_f_hz)
        return replace(
            spectrum,
            quantity=SpectralQuantity("narrowband_rms", src.unit, delta_f_hz=df),
            value=np.sqrt(value * df),
            conversions=(*spectrum.conversions, f"psd -> narrowband_rms (sqrt(PSD·Δf), Δf = {df:g} Hz)"),
        )
    if src.kind in ("narrowband_rms", "amplitude_0p") and src.delta_f_hz is not None:
        df = src.delta_f_hz
        if delta_f_hz is not None and not _same_df(delta_f_hz, df):
            raise ValueError(f"{refuse}: the bins are {df:g} Hz wide; re-binning is not defined here")
        rms = value if src.kind == "narrowband_rms" else value / _SQRT2
        if kind == "psd":
            out, q = rms**2 / df, SpectralQuantity("psd", src.unit)
            note = f"{src.kind} -> psd (rms²/Δf, Δf = {df:g} Hz)"
            return replace(
                spectrum, quantity=q, value=out, resolution_hz=df, conversions=(*spectrum.conversions, note)
            )
        if kind == "narrowband_rms":
            q = SpectralQuantity("narrowband_rms", src.unit, delta_f_hz=df)
            note = "amplitude_0p -> narrowband_rms (÷√2)"
            return replace(spectrum, quantity=q, value=rms, conversions=(*spectrum.conversions, note))
        if kind == "amplitude_0p":
            q = SpectralQuantity("amplitude_0p", src.unit, delta_f_hz=df)
            note = "narrowband_rms -> amplitude_0p (×√2)"
            return replace(
                spectrum, quantity=q, value=rms * _SQRT2, conversions=(*spectrum.conversions, note)
            )
    raise ValueError(f"{refuse}: the conversion is not defined")
