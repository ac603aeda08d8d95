"""Disturbance-model representations of §6.3 / §9.2 and their evaluation to spectra and time series.

Every representation is one component (axis: ``"Fx"`` … ``"Mz"``) of one requirement item, a frozen
dataclass holding only Python floats, ints, strings and tuples, with a ``kind`` string and a lossless
``to_dict()`` / ``from_dict()`` (JSON types only; a float goes through :mod:`json` unchanged because its
``repr`` is the shortest text that reads back to the same double). Non-finite numbers are refused so the
dicts stay standard JSON.

================================ ============================================= =========================
kind                             what it stores                                source
================================ ============================================= =========================
``line_spectrum``                f_k [Hz], A_k [unit], optional φ_k [rad] and  §6.3.1.2(1),
                                 what A means ("0-p worst window", "3sigma",   eq. 6.3.1.2-1
                                 "rms")
``continuous_spectrum``          f_i and one of: one-sided PSD [unit²/Hz];     §6.3.1.2(2), §9.2
                                 narrowband RMS per bin [unit rms] with its
                                 Δf; one-sided amplitude |Y(f_i)| [unit 0-p]
                                 per bin of Δf with optional phase ∠Y(f_i)
``sine_series``                  f(t) = Σ A_i sin(ω_i t + φ_i), ω_i [rad/s]    eq. 6.3.2-1
``fourier_series``               f(t) = a_0/2 + Σ a_n cos ω_n t + b_n sin ω_n t eq. 6.3.2-2
                                 with ω_n = 2πn/T
``ideal_waveform``               step a·h(t), impulse a·δ(t), ramp a·t;        §6.3.2, fig. 9.2-3
                                 rectangular / trapezoidal h_D with h_M, τ_M,
                                 τ_0, T (torque = dh_D/dt)
``measured_waveform``            samples + fs, with max and max rate of change §6.3.2 <擾乱時間波形>
``statistics``                   the values of table 6.3.4-1                   §6.3.4
``harmonic_model``               C_i, h_i (Masterson) of a wheel: lines at     App. V, §10.1
                                 h_i·Ω/2π of 0-p amplitude C_i·Ω²
``speed_spectrum``               measured speeds Ω_j [rad/s], one grid f_i and §6.3.1.2(2) at each
                                 per speed a PSD [unit²/Hz] or narrowband RMS  speed; §10.1.3.1,
                                 [unit rms per Δf] row; optional per-speed     fig. 9.2-2 (waterfall)
                                 source (run id)
================================ ============================================= =========================

**Evaluation.** Each representation evaluates to

* *lines* (:meth:`to_lines` → :class:`EvaluatedLines`): line amplitudes, 0-p or rms
  (``rms = 0-p / √2``, the rms of a sine);
* a *binned spectrum* on a frequency grid (:meth:`to_spectrum` → :class:`EvaluatedSpectrum`): the
  one-sided PSD [unit²/Hz] or the narrowband RMS per bin of a stated Δf [unit rms]
  (``sqrt(PSD·Δf)``, eq. 6.3.1.1-11); a line contributes its rms to the bin whose cell
  ``[f_i − Δf/2, f_i + Δf/2)`` holds it (lines in one bin add in power). Lines have no PSD (they are δ
  functions) and continuous spectra have no lines: those requests raise a ``ValueError`` that names both
  quantities;
* a *time series* at ``fs_hz`` for ``duration_s`` (:meth:`to_time_series` →
  :class:`EvaluatedTimeSeries`), with the phases as given or drawn uniformly in [0, 2π) from a recorded
  seed.

Speed-independent representations accept and ignore ``speed_rad_s`` (the result records ``None``); the
harmonic model and the speed spectrum need it (without one they raise a ``ValueError`` that says so). A
speed spectrum is defined at its measured speeds only — between two of them each bin is interpolated
linearly in the power quantity (PSD or rms²), outside them it is refused (:class:`SpeedSpectrum`).

Phase conventions: lines and series sums are sines, ``A sin(2πft + φ)`` (eq. 6.3.1.2-1, 6.3.2-1); the
continuous amplitude/phase series is the cosine form of the one-sided spectrum, ``A cos(2πft + θ)``
(eq. 6.3.1.1-3, θ = arg X(f)).

**Fourier coefficients.** The seed prints ``a_n = (T/2)∫_0^T f cos ω_n t dt``; the Fourier series of
eq. 6.3.2-2 needs ``a_n = (2/T)∫_0^T f cos ω_n t dt`` (and the same for ``b_n``) — an OCR/typesetting slip,
corrected here (:meth:`FourierSeries.from_samples`). §9.2's table writes the series as
``a_n sin + b_n cos``, swapping the names; eq. 6.3.2-2 (``a_n cos + b_n sin``) is followed.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields, replace
from typing import Any, ClassVar, Final, Literal, Protocol, TypeAlias, get_args

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_module
from dmhub.science.dynamics.stepper import ideal_waveform, ideal_waveform_fourier
from dmhub.science.dynamics.wheel import HarmonicTable, SpeedUnit
from dmhub.science.spectra import psd_welch
from dmhub.science.stats import SigmaForm, StatisticsResult, time_statistics

sp_fft = lazy_module("scipy.fft")

FloatArray = NDArray[np.float64]

#: Version of the dict layout written by ``to_dict`` (``"version"`` key).
SCHEMA_VERSION: Final[int] = 1

QuantityKind = Literal["psd", "narrowband_rms", "band_rms", "amplitude_0p", "line_0p", "line_rms"]
QUANTITY_KINDS: Final[tuple[str, ...]] = get_args(QuantityKind)
LineQuantityKind = Literal["line_0p", "line_rms"]
LINE_QUANTITY_KINDS: Final[tuple[str, ...]] = get_args(LineQuantityKind)
BinQuantityKind = Literal["psd", "narrowband_rms"]
BIN_QUANTITY_KINDS: Final[tuple[str, ...]] = get_args(BinQuantityKind)

AmplitudeMeaning = Literal["0-p worst window", "3sigma", "rms"]
AMPLITUDE_MEANINGS: Final[tuple[str, ...]] = get_args(AmplitudeMeaning)
ContinuousForm = Literal["psd", "narrowband_rms", "amplitude_phase"]
CONTINUOUS_FORMS: Final[tuple[str, ...]] = get_args(ContinuousForm)
Interpolation = Literal["linear", "log-log"]
IdealShape = Literal["step", "impulse", "ramp", "rectangular", "trapezoidal"]
IDEAL_SHAPES: Final[tuple[str, ...]] = get_args(IdealShape)
IdealOutput = Literal["torque", "angular_momentum"]
SpeedSpectrumForm = Literal["psd", "narrowband_rms"]
SPEED_SPECTRUM_FORMS: Final[tuple[str, ...]] = get_args(SpeedSpectrumForm)

#: Relative tolerance for "the same Δf" and "a uniform grid".
GRID_RTOL: Final[float] = 1e-9
#: Largest number of float64 elements a temporary (sinusoids × samples) block may hold.
_BLOCK_ELEMENTS: Final[int] = 2_000_000
_SQRT2: Final[float] = math.sqrt(2.0)
#: Relative distance under which an evaluation speed is the measured speed of a row (:class:`SpeedSpectrum`).
SPEED_RTOL: Final[float] = 1e-9
_RAD_S_TO_RPM: Final[float] = 60.0 / (2.0 * math.pi)


# ---------------------------------------------------------------------------------------------- validation


def _check_name(name: str, value: object) -> str:
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"{name}={value!r} must be a non-empty string")
    return value


def _finite(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ValueError(f"{name}={value!r} must be a finite number")
    out = float(value)
    if not math.isfinite(out):
        raise ValueError(f"{name}={value!r} must be a finite number")
    return out


def _positive(name: str, value: object) -> float:
    out = _finite(name, value)
    if out <= 0.0:
        raise ValueError(f"{name}={value!r} must be > 0")
    return out


def _non_negative(name: str, value: object) -> float:
    out = _finite(name, value)
    if out < 0.0:
        raise ValueError(f"{name}={value!r} must be >= 0")
    return out


def _optional_positive(name: str, value: object) -> float | None:
    return None if value is None else _positive(name, value)


def speed_in_range(
    speed_rad_s: float | None, speed_min_rad_s: float | None, speed_max_rad_s: float | None, *, model: str
) -> float:
    """The evaluation speed of a speed-dependent model, checked against the model's range of validity."""
    if speed_rad_s is None:
        raise ValueError(f"{model} depends on speed: give speed_rad_s")
    speed = _non_negative("speed_rad_s", speed_rad_s)
    if speed_min_rad_s is not None and speed < speed_min_rad_s * (1 - 1e-12):
        raise ValueError(f"speed_rad_s={speed:g} is below the model's range ({speed_min_rad_s:g} rad/s)")
    if speed_max_rad_s is not None and speed > speed_max_rad_s * (1 + 1e-12):
        raise ValueError(f"speed_rad_s={speed:g} is above the model's range ({speed_max_rad_s:g} rad/s)")
    return speed


def _float_tuple(
    name: str,
    values: object,
    *,
    min_size: int = 0,
    positive: bool = False,
    non_negative: bool = False,
    increasing: bool = False,
) -> tuple[float, ...]:
    arr = np.asarray(values, dtype=np.float64)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {arr.shape}")
    if arr.size < min_size:
        raise ValueError(f"{name} must hold at least {min_size} values, got {arr.size}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (NaN/inf cannot be stored)")
    if positive and np.any(arr <= 0.0):
        raise ValueError(f"{name} must be > 0, got min {float(arr.min())!r}")
    if non_negative and np.any(arr < 0.0):
        raise ValueError(f"{name} must be >= 0, got min {float(arr.min())!r}")
    if increasing and np.any(np.diff(arr) <= 0.0):
        raise ValueError(f"{name} must be strictly increasing")
    return tuple(float(v) for v in arr)


def _optional_float_tuple(name: str, values: object, size: int) -> tuple[float, ...] | None:
    if values is None:
        return None
    out = _float_tuple(name, values)
    if len(out) != size:
        raise ValueError(f"{name} has {len(out)} values but there are {size} frequencies")
    return out


def _choice(name: str, value: object, allowed: Sequence[str]) -> str:
    if value not in allowed:
        raise ValueError(f"{name}={value!r} is not one of {', '.join(map(repr, allowed))}")
    return str(value)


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


def _same_df(a: float, b: float, rtol: float = 1e-6) -> bool:
    return abs(a - b) <= rtol * max(abs(a), abs(b))


def _n_samples(fs_hz: float, duration_s: float) -> tuple[float, int]:
    fs = _positive("fs_hz", fs_hz)
    n = round(_positive("duration_s", duration_s) * fs)
    if n < 1:
        raise ValueError(f"duration_s={duration_s!r} is shorter than one sample at fs_hz={fs:g}")
    return fs, int(n)


def _check_version(cls_kind: str, data: Mapping[str, Any]) -> None:
    if data.get("kind") != cls_kind:
        raise ValueError(f"kind={data.get('kind')!r} in the dict, expected {cls_kind!r}")
    version = data.get("version", SCHEMA_VERSION)
    if not isinstance(version, int) or version > SCHEMA_VERSION or version < 1:
        raise ValueError(f"version={version!r} is not supported (this software reads 1 … {SCHEMA_VERSION})")


def _list_or_none(values: tuple[float, ...] | None) -> list[float] | None:
    return None if values is None else list(values)


# ------------------------------------------------------------------------------------------------ quantity


@dataclass(frozen=True)
class SpectralQuantity:
    """What a spectral number is: the bounded / compared quantity and its unit.

    Attributes
    ----------
    kind : str
        ``"psd"`` one-sided PSD [unit²/Hz]; ``"narrowband_rms"`` RMS in each bin of width ``delta_f_hz``
        [unit rms] (``sqrt(PSD·Δf)``); ``"band_rms"`` RMS over a stated band (``band``) [unit rms];
        ``"amplitude_0p"`` one-sided amplitude per bin of width ``delta_f_hz`` [unit 0-p];
        ``"line_0p"`` / ``"line_rms"`` line amplitudes [unit 0-p / unit rms].
    unit : str
        Unit of the disturbance itself (``"N"``, ``"N m"``).
    delta_f_hz : float | None
        Bin width Δf [Hz] for ``narrowband_rms`` and ``amplitude_0p`` (required there, ``None``
        elsewhere).
    band : str | None
        Band definition of ``band_rms`` (e.g. ``"1/3-octave, base 10"``; required there only).
    """

    kind: QuantityKind
    unit: str
    delta_f_hz: float | None = None
    band: str | None = None

    def __post_init__(self) -> None:
        _choice("quantity kind", self.kind, QUANTITY_KINDS)
        _check_name("unit", self.unit)
        if self.kind in ("narrowband_rms", "amplitude_0p"):
            if self.delta_f_hz is None:
                raise ValueError(f"a {self.kind} quantity needs delta_f_hz, the bin width [Hz]")
            object.__setattr__(self, "delta_f_hz", _positive("delta_f_hz", self.delta_f_hz))
        elif self.delta_f_hz is not None:
            raise ValueError(
                f"delta_f_hz={self.delta_f_hz!r} applies to narrowband_rms/amplitude_0p, not {self.kind}"
            )
        if self.kind == "band_rms":
            _check_name("band", self.band)
        elif self.band is not None:
            raise ValueError(f"band={self.band!r} applies to band_rms, not {self.kind}")

    @property
    def is_line(self) -> bool:
        return self.kind in LINE_QUANTITY_KINDS

    @property
    def is_power(self) -> bool:
        """True for a power quantity (PSD): margins in dB use 10·log10."""
        return self.kind == "psd"

    @property
    def display_unit(self) -> str:
        u = self.unit if " " not in self.unit else f"({self.unit})"
        if self.kind == "psd":
            return f"{u}^2/Hz"
        if self.kind in ("narrowband_rms", "band_rms", "line_rms"):
            return f"{self.unit} rms"
        return f"{self.unit} 0-p"

    @property
    def label(self) -> str:
        return {
            "psd": "PSD",
            "narrowband_rms": "Narrowband RMS",
            "band_rms": "Band RMS",
            "amplitude_0p": "Amplitude",
            "line_0p": "Line amplitude",
            "line_rms": "Line amplitude",
        }[self.kind]

    def describe(self) -> str:
        """E.g. ``"narrowband_rms (Δf = 1 Hz) [N rms]"``."""
        extra = ""
        if self.delta_f_hz is not None:
            extra = f" (Δf = {self.delta_f_hz:g} Hz)"
        elif self.band is not None:
            extra = f" ({self.band})"
        return f"{self.kind}{extra} [{self.display_unit}]"

    def matches(self, other: SpectralQuantity, *, rtol: float = 1e-6) -> bool:
        """Same kind, unit, band and (within ``rtol``) Δf."""
        if (self.kind, self.unit, self.band) != (other.kind, other.unit, other.band):
            return False
        if self.delta_f_hz is None or other.delta_f_hz is None:
            return self.delta_f_hz is None and other.delta_f_hz is None
        return _same_df(self.delta_f_hz, other.delta_f_hz, rtol)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "unit": self.unit, "delta_f_hz": self.delta_f_hz, "band": self.band}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SpectralQuantity:
        return cls(
            kind=data["kind"], unit=data["unit"], delta_f_hz=data.get("delta_f_hz"), band=data.get("band")
        )


def line_quantity(meaning: str, unit: str) -> SpectralQuantity:
    """Line quantity of an amplitude meaning: ``"rms"`` → ``line_rms``, ``"0-p worst window"`` and
    ``"3sigma"`` → ``line_0p`` (both are peak amplitudes of the sine; the statistic is kept apart)."""
    _choice("amplitude_meaning", meaning, AMPLITUDE_MEANINGS)
    return SpectralQuantity("line_rms" if meaning == "rms" else "line_0p", unit)


# ----------------------------------------------------------------------------------------- variation record


@dataclass(frozen=True)
class VariationRecord:
    """How a model's values cover the variation across units and runs (§6.3.5, table 6.3.5-1).

    ``method`` is ``"worst-case"`` (max), ``"margin"`` (nominal × ``factor`` or × (1 + ``percent``/100),
    ``nominal`` says what the nominal is), ``"mean+k-sigma"`` (mean + ``k_sigma``·σ, σ with 1/(N−1)) or
    ``"rms"`` (sqrt of the mean square). ``n_inputs`` units/runs were combined; line sets were matched by
    frequency within ``max(match_tolerance_hz, match_tolerance_rel·f)`` and lines missing in a set were
    treated by ``missing`` (``"skip"`` or ``"zero"``).
    """

    method: str
    n_inputs: int
    k_sigma: float | None = None
    factor: float | None = None
    percent: float | None = None
    nominal: str | None = None
    basis: str = "bins"
    match_tolerance_hz: float | None = None
    match_tolerance_rel: float | None = None
    missing: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "method": self.method,
            "n_inputs": self.n_inputs,
            "k_sigma": self.k_sigma,
            "factor": self.factor,
            "percent": self.percent,
            "nominal": self.nominal,
            "basis": self.basis,
            "match_tolerance_hz": self.match_tolerance_hz,
            "match_tolerance_rel": self.match_tolerance_rel,
            "missing": self.missing,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> VariationRecord:
        return cls(
            method=str(data["method"]),
            n_inputs=int(data["n_inputs"]),
            k_sigma=data.get("k_sigma"),
            factor=data.get("factor"),
            percent=data.get("percent"),
            nominal=data.get("nominal"),
            basis=str(data.get("basis", "bins")),
            match_tolerance_hz=data.get("match_tolerance_hz"),
            match_tolerance_rel=data.get("match_tolerance_rel"),
            missing=data.get("missing"),
        )


def _variation_dict(v: VariationRecord | None) -> dict[str, Any] | None:
    return None if v is None else v.to_dict()


def _variation_from(data: Mapping[str, Any]) -> VariationRecord | None:
    raw = data.get("variation")
    return None if raw is None else VariationRecord.from_dict(raw)


# ------------------------------------------------------------------------------------------ evaluated forms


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
            object.__setattr__(self, "resolution_hz", _positive("resolution_hz", self.resolution_hz))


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


# ------------------------------------------------------------------------------------------- conversions


def convert_lines(lines: EvaluatedLines, kind: LineQuantityKind) -> EvaluatedLines:
    """Line amplitudes in ``kind``: ``rms = 0-p / √2`` (a sine); the identity when already there."""
    _choice("kind", kind, LINE_QUANTITY_KINDS)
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
        df = _positive("delta_f_hz", delta_f_hz)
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
            df = _positive("delta_f_hz", delta_f_hz)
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


# -------------------------------------------------------------------------------- adapters from analyses


class _PsdLike(Protocol):
    @property
    def freq_hz(self) -> FloatArray: ...

    @property
    def psd(self) -> FloatArray: ...

    @property
    def df_hz(self) -> float: ...

    @property
    def unit(self) -> str: ...


def spectrum_from_psd(
    psd: _PsdLike,
    *,
    axis: str,
    channel: tuple[int, ...] | int = (),
    quantity: BinQuantityKind = "psd",
    unit: str | None = None,
) -> EvaluatedSpectrum:
    """One channel of a :class:`~dmhub.science.spectra.PsdResult` as a measured spectrum: the PSD, or
    the narrowband RMS ``sqrt(PSD·Δf)`` with Δf = ``df_hz`` (``narrowband_rms``, App. VI.2)."""
    _choice("quantity", quantity, BIN_QUANTITY_KINDS)
    values = np.asarray(psd.psd, dtype=np.float64)
    index = (channel,) if isinstance(channel, int) else tuple(channel)
    try:
        row = values[index]
    except IndexError as exc:
        raise ValueError(
            f"channel={channel!r} is not an index into the PSD's channels {values.shape[:-1]}"
        ) from exc
    if row.ndim != 1:
        raise ValueError(
            f"channel={channel!r} selects shape {row.shape}: index every leading axis of {values.shape}"
        )
    the_unit = _check_name("unit", unit if unit is not None else psd.unit)
    spectrum = EvaluatedSpectrum(
        axis=_check_name("axis", axis),
        quantity=SpectralQuantity("psd", the_unit),
        freq_hz=np.asarray(psd.freq_hz, dtype=np.float64),
        value=row,
        resolution_hz=float(psd.df_hz),
        source_kind="psd",
    )
    return spectrum if quantity == "psd" else convert_spectrum(spectrum, "narrowband_rms")


class _LineTableLike(Protocol):
    @property
    def frequency_hz(self) -> FloatArray: ...

    @property
    def rms(self) -> FloatArray: ...

    @property
    def labels(self) -> tuple[str | None, ...]: ...


def lines_from_table(
    table: _LineTableLike,
    *,
    axis: str,
    unit: str,
    quantity: LineQuantityKind = "line_rms",
    amplitude_meaning: str = "rms over the record (band power of an averaged PSD)",
) -> EvaluatedLines:
    """A :class:`~dmhub.science.lines.LineTable` (measured lines, band-power rms) as :class:`EvaluatedLines`."""
    _choice("quantity", quantity, LINE_QUANTITY_KINDS)
    labels = tuple("" if label is None else label for label in table.labels)
    lines = EvaluatedLines(
        axis=_check_name("axis", axis),
        quantity=SpectralQuantity("line_rms", _check_name("unit", unit)),
        freq_hz=np.asarray(table.frequency_hz, dtype=np.float64),
        amplitude=np.asarray(table.rms, dtype=np.float64),
        amplitude_meaning=amplitude_meaning,
        labels=labels if any(labels) else (),
        source_kind="line_table",
    )
    return convert_lines(lines, quantity)


# --------------------------------------------------------------------------------------------- synthesis


def _sum_sinusoids(
    freq_hz: FloatArray, amplitude: FloatArray, phase_rad: FloatArray, t: FloatArray, *, cosine: bool = False
) -> FloatArray:
    """Σ A_k sin(2π f_k t + φ_k) (or cos), in blocks of bounded memory."""
    out = np.zeros(t.size, dtype=np.float64)
    keep = amplitude != 0.0
    f, a, p = freq_hz[keep], amplitude[keep], phase_rad[keep]
    block = max(1, _BLOCK_ELEMENTS // max(t.size, 1))
    trig = np.cos if cosine else np.sin
    for start in range(0, f.size, block):
        arg = 2.0 * math.pi * f[start : start + block, None] * t[None, :] + p[start : start + block, None]
        out += a[start : start + block] @ trig(arg)
    return out


def _phases(
    given: tuple[float, ...] | FloatArray | None, n: int, phase_seed: int | None
) -> tuple[FloatArray, str, int | None]:
    """Phases to use: random from ``phase_seed`` if a seed is given, else the given ones (required)."""
    if phase_seed is not None:
        if isinstance(phase_seed, bool) or not isinstance(phase_seed, (int, np.integer)):
            raise ValueError(f"phase_seed={phase_seed!r} must be an integer")
        rng = np.random.default_rng(int(phase_seed))
        return rng.uniform(0.0, 2.0 * math.pi, size=n), "random", int(phase_seed)
    if given is None:
        raise ValueError("this model has no phases: give phase_seed to draw random phases (it is recorded)")
    phase = np.asarray(given, dtype=np.float64)
    if np.any(~np.isfinite(phase)):
        raise ValueError("some phases are unknown (NaN): give phase_seed to draw random phases")
    return phase, "given", None


def _check_below_nyquist(freq_hz: FloatArray, fs_hz: float) -> None:
    if freq_hz.size and float(np.max(freq_hz)) >= 0.5 * fs_hz:
        raise ValueError(
            f"a line at {float(np.max(freq_hz)):g} Hz is at or above the Nyquist frequency "
            f"{0.5 * fs_hz:g} Hz of fs_hz={fs_hz:g}: it would alias"
        )


def _lines_time_series(
    lines: EvaluatedLines,
    *,
    fs_hz: float,
    duration_s: float,
    given_phase: tuple[float, ...] | FloatArray | None,
    phase_seed: int | None,
    source_kind: str,
) -> EvaluatedTimeSeries:
    fs, n = _n_samples(fs_hz, duration_s)
    _check_below_nyquist(lines.freq_hz, fs)
    phase, source, seed = _phases(given_phase, lines.freq_hz.size, phase_seed)
    t = np.arange(n, dtype=np.float64) / fs
    data = _sum_sinusoids(lines.freq_hz, lines.amplitude_0p, phase, t)
    if lines.dc_value:
        data = data + lines.dc_value
    return EvaluatedTimeSeries(
        axis=lines.axis,
        unit=lines.quantity.unit,
        fs_hz=fs,
        t0_s=0.0,
        data=data,
        phase_source=source,
        phase_seed=seed,
        phase_rad=phase,
        speed_rad_s=lines.speed_rad_s,
        source_kind=source_kind,
    )


def _narrowband_from_lines(
    kind: str,
    to_lines: Any,
    *,
    quantity: str,
    freq_hz: ArrayLike | None,
    delta_f_hz: float | None,
    speed_rad_s: float | None,
) -> EvaluatedSpectrum:
    """Narrowband RMS per bin of a sum of sines (a line's rms in its bin); a PSD of lines is refused."""
    _choice("quantity", quantity, BIN_QUANTITY_KINDS)
    if quantity == "psd":
        raise ValueError(
            f"a {kind} is made of lines (δ functions in frequency): it has no psd [unit²/Hz]; "
            "evaluate it as narrowband_rms with a Δf or as lines (line_0p / line_rms)"
        )
    grid = _grid(freq_hz)
    df = delta_f_hz if delta_f_hz is not None else _uniform_spacing(grid)
    if df is None:
        raise ValueError("give delta_f_hz (or a uniform freq_hz grid) for a narrowband RMS")
    lines: EvaluatedLines = to_lines(
        quantity="line_rms",
        speed_rad_s=speed_rad_s,
        f_max_hz=float(grid[-1]) + 0.5 * _positive("delta_f_hz", df),
    )
    return lines_to_narrowband(lines, freq_hz=grid, delta_f_hz=df)


# ---------------------------------------------------------------------------------------- line spectrum


@dataclass(frozen=True)
class LineSpectrum:
    """Line spectrum of one axis, T_D(t) = Σ A_k sin(2π f_k t + φ_k) (§6.3.1.2(1), eq. 6.3.1.2-1).

    Attributes
    ----------
    axis : str
        Component (``"Fx"`` … ``"Mz"``).
    unit : str
        ``"N"`` or ``"N m"``.
    freq_hz : tuple[float, ...]
        Line frequencies f_k [Hz] (> 0, strictly increasing).
    amplitude : tuple[float, ...]
        A_k [unit] (≥ 0) in the sense of ``amplitude_meaning``.
    amplitude_meaning : str
        ``"0-p worst window"`` (0-p in the worst time window), ``"3sigma"`` (3σ of a fluctuating 0-p
        amplitude) or ``"rms"`` — §6.3.1.2(1) asks that this be explicit.
    phase_rad : tuple[float, ...] | None
        φ_k [rad], or ``None`` when the phases are not specified (often the case).
    labels : tuple[str, ...]
        Optional per-line labels (``"1N"``, ``"cage"``).
    variation : VariationRecord | None
        How unit/run variation was covered, if the model was built across several.
    """

    kind: ClassVar[str] = "line_spectrum"

    axis: str
    unit: str
    freq_hz: tuple[float, ...]
    amplitude: tuple[float, ...]
    amplitude_meaning: AmplitudeMeaning
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()
    variation: VariationRecord | None = None

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        freq = _float_tuple("freq_hz", self.freq_hz, positive=True, increasing=True)
        amp = _float_tuple("amplitude", self.amplitude, non_negative=True)
        if len(amp) != len(freq):
            raise ValueError(f"amplitude has {len(amp)} values but freq_hz has {len(freq)}")
        _choice("amplitude_meaning", self.amplitude_meaning, AMPLITUDE_MEANINGS)
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "phase_rad", _optional_float_tuple("phase_rad", self.phase_rad, len(freq)))
        labels = tuple(str(s) for s in self.labels)
        if labels and len(labels) != len(freq):
            raise ValueError(f"labels has {len(labels)} entries but there are {len(freq)} lines")
        object.__setattr__(self, "labels", labels)

    @property
    def quantity(self) -> SpectralQuantity:
        return line_quantity(self.amplitude_meaning, self.unit)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """The lines in ``quantity`` (0-p ↔ rms by √2). ``f_max_hz`` is not needed (the list is finite)."""
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=self.quantity,
            freq_hz=np.array(self.freq_hz),
            amplitude=np.array(self.amplitude),
            phase_rad=None if self.phase_rad is None else np.array(self.phase_rad),
            amplitude_meaning=self.amplitude_meaning,
            labels=self.labels,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of ``delta_f_hz`` (each line's rms in its cell); ``psd`` is refused."""
        return _narrowband_from_lines(
            self.kind,
            self.to_lines,
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
            speed_rad_s=speed_rad_s,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """Σ A_k sin(2π f_k t + φ_k) at t = k/fs; A_k as 0-p (rms × √2). Random phases if ``phase_seed``."""
        return _lines_time_series(
            self.to_lines(),
            fs_hz=fs_hz,
            duration_s=duration_s,
            given_phase=self.phase_rad,
            phase_seed=phase_seed,
            source_kind=self.kind,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "freq_hz": list(self.freq_hz),
            "amplitude": list(self.amplitude),
            "amplitude_meaning": self.amplitude_meaning,
            "phase_rad": _list_or_none(self.phase_rad),
            "labels": list(self.labels),
            "variation": _variation_dict(self.variation),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> LineSpectrum:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            freq_hz=tuple(data["freq_hz"]),
            amplitude=tuple(data["amplitude"]),
            amplitude_meaning=data["amplitude_meaning"],
            phase_rad=None if data.get("phase_rad") is None else tuple(data["phase_rad"]),
            labels=tuple(data.get("labels", ())),
            variation=_variation_from(data),
        )


# ----------------------------------------------------------------------------------- continuous spectrum


@dataclass(frozen=True)
class ContinuousSpectrum:
    """Continuous spectrum of one axis (§6.3.1.2(2), §9.2).

    ``form`` says what ``values`` are:

    * ``"psd"`` — one-sided PSD E(f_i) [unit²/Hz] (eq. 6.3.1.1-9);
    * ``"narrowband_rms"`` — RMS in each bin of width ``delta_f_hz`` [unit rms] (``sqrt(PSD·Δf)``);
    * ``"amplitude_phase"`` — one-sided amplitude |Y(f_i)| [unit 0-p] of the component in each bin of
      width ``delta_f_hz`` (``A_o = 2|X|·Δf`` in the terms of eq. 6.3.1.1-3/-4) with the optional phase
      ∠Y(f_i) [rad]: x(t) = Σ |Y_i| cos(2π f_i t + ∠Y_i).

    Between the given frequencies the spectrum is interpolated (``interpolation``: ``"linear"`` in the
    value, or ``"log-log"``); outside ``[f_1, f_n]`` it is not defined (NaN in a spectrum, 0 in a time
    series).

    Conversions on evaluation: PSD ↔ narrowband RMS by ``rms² = PSD·Δf`` (the PSD of a narrowband model is
    ``rms²/Δf_model``, its mean density over the bin); amplitude → PSD by ``A²/(2Δf)``.
    """

    kind: ClassVar[str] = "continuous_spectrum"

    axis: str
    unit: str
    form: ContinuousForm
    freq_hz: tuple[float, ...]
    values: tuple[float, ...]
    delta_f_hz: float | None = None
    phase_rad: tuple[float, ...] | None = None
    interpolation: Interpolation = "linear"
    variation: VariationRecord | None = None

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        _choice("form", self.form, CONTINUOUS_FORMS)
        _choice("interpolation", self.interpolation, ("linear", "log-log"))
        freq = _float_tuple("freq_hz", self.freq_hz, min_size=1, non_negative=True, increasing=True)
        values = _float_tuple("values", self.values, non_negative=True)
        if len(values) != len(freq):
            raise ValueError(f"values has {len(values)} entries but freq_hz has {len(freq)}")
        if self.interpolation == "log-log" and (freq[0] <= 0.0 or min(values) <= 0.0):
            raise ValueError("log-log interpolation needs frequencies and values > 0")
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "values", values)
        if self.form == "psd":
            if self.delta_f_hz is not None:
                raise ValueError("a PSD is a density: delta_f_hz does not apply to form='psd'")
        else:
            if self.delta_f_hz is None:
                raise ValueError(f"form={self.form!r} needs delta_f_hz, the bin width the values refer to")
            object.__setattr__(self, "delta_f_hz", _positive("delta_f_hz", self.delta_f_hz))
        if self.phase_rad is not None and self.form != "amplitude_phase":
            raise ValueError("phase_rad belongs to form='amplitude_phase'")
        object.__setattr__(self, "phase_rad", _optional_float_tuple("phase_rad", self.phase_rad, len(freq)))

    @property
    def quantity(self) -> SpectralQuantity:
        kind: QuantityKind = {
            "psd": "psd",
            "narrowband_rms": "narrowband_rms",
            "amplitude_phase": "amplitude_0p",
        }[self.form]  # type: ignore[assignment]
        return SpectralQuantity(kind, self.unit, delta_f_hz=self.delta_f_hz)

    def psd_values(self) -> FloatArray:
        """The model's values as a one-sided PSD [unit²/Hz] at its own frequencies."""
        v = np.asarray(self.values, dtype=np.float64)
        if self.form == "psd":
            return v
        assert self.delta_f_hz is not None
        rms = v if self.form == "narrowband_rms" else v / _SQRT2
        return rms**2 / self.delta_f_hz

    def psd_at(self, freq_hz: ArrayLike) -> FloatArray:
        """The PSD [unit²/Hz] interpolated at ``freq_hz``; NaN outside ``[f_1, f_n]``."""
        f = np.asarray(freq_hz, dtype=np.float64)
        model_f = np.asarray(self.freq_hz, dtype=np.float64)
        psd = self.psd_values()
        if model_f.size == 1:
            out = np.where(np.isclose(f, model_f[0], rtol=GRID_RTOL, atol=0.0), psd[0], np.nan)
            return np.asarray(out, dtype=np.float64)
        inside = (f >= model_f[0] * (1 - 1e-12)) & (f <= model_f[-1] * (1 + 1e-12))
        if self.interpolation == "linear":
            value = np.interp(f, model_f, psd)
        else:
            with np.errstate(divide="ignore"):
                value = np.exp(np.interp(np.log(np.maximum(f, 1e-300)), np.log(model_f), np.log(psd)))
        return np.asarray(np.where(inside, value, np.nan), dtype=np.float64)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(
            f"a continuous spectrum ({self.quantity.describe()}) has no lines: {quantity} is not defined; "
            "evaluate it as psd or narrowband_rms"
        )

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """PSD [unit²/Hz] or narrowband RMS per bin of ``delta_f_hz`` [unit rms] at ``freq_hz``.

        ``narrowband_rms = sqrt(PSD(f)·Δf)`` (eq. 6.3.1.1-11, midpoint rule); Δf defaults to the spacing of a
        uniform grid. NaN outside the model's frequency range.
        """
        _choice("quantity", quantity, BIN_QUANTITY_KINDS)
        grid = _grid(freq_hz)
        psd = self.psd_at(grid)
        if quantity == "psd":
            return EvaluatedSpectrum(
                axis=self.axis,
                quantity=SpectralQuantity("psd", self.unit),
                freq_hz=grid,
                value=psd,
                source_kind=self.kind,
                conversions=() if self.form == "psd" else (f"{self.quantity.kind} -> psd",),
            )
        df = delta_f_hz if delta_f_hz is not None else _uniform_spacing(grid)
        if df is None:
            raise ValueError("give delta_f_hz (or a uniform freq_hz grid) for a narrowband RMS")
        df = _positive("delta_f_hz", df)
        same = self.form == "narrowband_rms" and self.delta_f_hz is not None and _same_df(df, self.delta_f_hz)
        return EvaluatedSpectrum(
            axis=self.axis,
            quantity=SpectralQuantity("narrowband_rms", self.unit, delta_f_hz=df),
            freq_hz=grid,
            value=np.sqrt(psd * df),
            source_kind=self.kind,
            conversions=()
            if same
            else (f"{self.quantity.kind} -> narrowband_rms (sqrt(PSD·Δf), Δf = {df:g} Hz)",),
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """A record whose spectrum is the model's.

        PSD / narrowband forms (no phases): on the record's own FFT grid ``f_k = k·fs/N`` each bin gets a
        cosine of amplitude ``sqrt(2·PSD(f_k)·fs/N)`` and a random phase (``phase_seed`` required), summed
        by an inverse real FFT, so that ``mean(x²) = Σ PSD(f_k)·Δf`` exactly (DC and Nyquist left at 0,
        content above Nyquist dropped). Amplitude/phase form: ``Σ |Y_i| cos(2π f_i t + ∠Y_i)`` with the
        given phases (or random ones from ``phase_seed``).
        """
        fs, n = _n_samples(fs_hz, duration_s)
        if self.form == "amplitude_phase":
            f = np.asarray(self.freq_hz, dtype=np.float64)
            _check_below_nyquist(f, fs)
            phase, source, seed = _phases(self.phase_rad, f.size, phase_seed)
            t = np.arange(n, dtype=np.float64) / fs
            data = _sum_sinusoids(f, np.asarray(self.values, dtype=np.float64), phase, t, cosine=True)
            return EvaluatedTimeSeries(
                axis=self.axis,
                unit=self.unit,
                fs_hz=fs,
                t0_s=0.0,
                data=data,
                phase_source=source,
                phase_seed=seed,
                phase_rad=phase,
                source_kind=self.kind,
                note="x(t) = Σ |Y_i| cos(2π f_i t + ∠Y_i)",
            )
        if phase_seed is None:
            raise ValueError(f"a {self.form} model has no phases: give phase_seed to draw random phases")
        phase, source, seed = _phases(None, n // 2 + 1, phase_seed)
        df = fs / n
        grid = np.arange(n // 2 + 1, dtype=np.float64) * df
        psd = np.nan_to_num(self.psd_at(grid), nan=0.0)
        psd[0] = 0.0
        if n % 2 == 0:
            psd[-1] = 0.0
        amplitude = np.sqrt(2.0 * psd * df)
        spectrum = 0.5 * n * amplitude * np.exp(1j * phase)
        data = np.asarray(sp_fft.irfft(spectrum, n=n), dtype=np.float64)
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=data,
            phase_source=source,
            phase_seed=seed,
            phase_rad=phase,
            source_kind=self.kind,
            note=f"random-phase multisine on the record's FFT grid (Δf = {df:g} Hz)",
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "form": self.form,
            "freq_hz": list(self.freq_hz),
            "values": list(self.values),
            "delta_f_hz": self.delta_f_hz,
            "phase_rad": _list_or_none(self.phase_rad),
            "interpolation": self.interpolation,
            "variation": _variation_dict(self.variation),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> ContinuousSpectrum:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            form=data["form"],
            freq_hz=tuple(data["freq_hz"]),
            values=tuple(data["values"]),
            delta_f_hz=data.get("delta_f_hz"),
            phase_rad=None if data.get("phase_rad") is None else tuple(data["phase_rad"]),
            interpolation=data.get("interpolation", "linear"),
            variation=_variation_from(data),
        )


# -------------------------------------------------------------------------------------------- sine series


@dataclass(frozen=True)
class SineSeries:
    """Series sum f(t) = Σ A_i sin(ω_i t + φ_i) (eq. 6.3.2-1): A_i [unit, 0-p], ω_i [rad/s], φ_i [rad]."""

    kind: ClassVar[str] = "sine_series"

    axis: str
    unit: str
    omega_rad_s: tuple[float, ...]
    amplitude: tuple[float, ...]
    phase_rad: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        omega = _float_tuple("omega_rad_s", self.omega_rad_s, positive=True, increasing=True)
        amp = _float_tuple("amplitude", self.amplitude, non_negative=True)
        if len(amp) != len(omega):
            raise ValueError(f"amplitude has {len(amp)} values but omega_rad_s has {len(omega)}")
        object.__setattr__(self, "omega_rad_s", omega)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "phase_rad", _optional_float_tuple("phase_rad", self.phase_rad, len(omega)))

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Lines at f_i = ω_i/(2π) with 0-p amplitude A_i and phase φ_i."""
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=np.asarray(self.omega_rad_s) / (2.0 * math.pi),
            amplitude=np.array(self.amplitude),
            phase_rad=None if self.phase_rad is None else np.array(self.phase_rad),
            amplitude_meaning="0-p",
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of ``delta_f_hz`` (each line's rms in its cell); ``psd`` is refused."""
        return _narrowband_from_lines(
            self.kind,
            self.to_lines,
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
            speed_rad_s=speed_rad_s,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        return _lines_time_series(
            self.to_lines(),
            fs_hz=fs_hz,
            duration_s=duration_s,
            given_phase=self.phase_rad,
            phase_seed=phase_seed,
            source_kind=self.kind,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "omega_rad_s": list(self.omega_rad_s),
            "amplitude": list(self.amplitude),
            "phase_rad": _list_or_none(self.phase_rad),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SineSeries:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            omega_rad_s=tuple(data["omega_rad_s"]),
            amplitude=tuple(data["amplitude"]),
            phase_rad=None if data.get("phase_rad") is None else tuple(data["phase_rad"]),
        )


# ----------------------------------------------------------------------------------------- Fourier series


@dataclass(frozen=True)
class FourierSeries:
    """Fourier series f(t) = a_0/2 + Σ_{n=1}^{N} (a_n cos ω_n t + b_n sin ω_n t), ω_n = 2πn/T (eq. 6.3.2-2).

    ``a_n`` and ``b_n`` hold n = 1 … N (``a0`` apart), in ``unit``; ``period_s`` is T. The coefficients
    are ``a_n = (2/T)∫_0^T f cos ω_n t dt``, ``b_n = (2/T)∫_0^T f sin ω_n t dt`` (the seed's ``T/2`` is a
    slip: with it a unit cosine would get ``a_1 = T²/4`` instead of 1).
    """

    kind: ClassVar[str] = "fourier_series"

    axis: str
    unit: str
    period_s: float
    a0: float
    a_n: tuple[float, ...]
    b_n: tuple[float, ...]

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        object.__setattr__(self, "period_s", _positive("period_s", self.period_s))
        object.__setattr__(self, "a0", _finite("a0", self.a0))
        a = _float_tuple("a_n", self.a_n)
        b = _float_tuple("b_n", self.b_n)
        if len(a) != len(b):
            raise ValueError(f"a_n has {len(a)} coefficients but b_n has {len(b)}")
        object.__setattr__(self, "a_n", a)
        object.__setattr__(self, "b_n", b)

    @classmethod
    def from_samples(
        cls, x: ArrayLike, fs: float, *, n_harmonics: int, axis: str, unit: str
    ) -> FourierSeries:
        """Coefficients of one period sampled as ``x`` (N samples at ``fs``, T = N/fs).

        ``a_n = (2/N) Σ x_k cos(ω_n t_k)``, ``b_n = (2/N) Σ x_k sin(ω_n t_k)`` — the rectangle rule for
        ``(2/T)∫_0^T``, exact for a trigonometric polynomial of order < N/2 — via ``scipy.fft.rfft``.
        """
        arr = np.asarray(x, dtype=np.float64)
        if arr.ndim != 1 or arr.size < 3 or not np.all(np.isfinite(arr)):
            raise ValueError("x must be a finite 1-D record of one period (>= 3 samples)")
        fs_hz = _positive("fs", fs)
        if isinstance(n_harmonics, bool) or not isinstance(n_harmonics, (int, np.integer)) or n_harmonics < 1:
            raise ValueError(f"n_harmonics={n_harmonics!r} must be a positive integer")
        n = arr.size
        if n_harmonics >= n / 2:
            raise ValueError(f"n_harmonics={n_harmonics} must be below N/2 = {n / 2:g} for {n} samples")
        spectrum = np.asarray(sp_fft.rfft(arr), dtype=np.complex128)
        coeff = 2.0 * spectrum / n
        return cls(
            axis=axis,
            unit=unit,
            period_s=n / fs_hz,
            a0=float(coeff[0].real),
            a_n=tuple(float(v) for v in coeff[1 : n_harmonics + 1].real),
            b_n=tuple(float(-v) for v in coeff[1 : n_harmonics + 1].imag),
        )

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Lines at n/T: 0-p ``sqrt(a_n² + b_n²)``, phase ``atan2(a_n, b_n)`` (a cos + b sin = A sin(ωt + φ));
        ``a_0/2`` goes to ``dc_value``; zero harmonics are left out."""
        a = np.asarray(self.a_n, dtype=np.float64)
        b = np.asarray(self.b_n, dtype=np.float64)
        order = np.arange(1, a.size + 1, dtype=np.float64)
        amp = np.hypot(a, b)
        keep = amp > 0.0
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=order[keep] / self.period_s,
            amplitude=amp[keep],
            phase_rad=np.arctan2(a, b)[keep],
            amplitude_meaning="0-p",
            dc_value=0.5 * self.a0,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of ``delta_f_hz`` (each line's rms in its cell); ``psd`` is refused."""
        return _narrowband_from_lines(
            self.kind,
            self.to_lines,
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
            speed_rad_s=speed_rad_s,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """a_0/2 + Σ a_n cos ω_n t + b_n sin ω_n t (random phases per harmonic only if ``phase_seed``)."""
        lines = self.to_lines()
        return _lines_time_series(
            lines,
            fs_hz=fs_hz,
            duration_s=duration_s,
            given_phase=lines.phase_rad,
            phase_seed=phase_seed,
            source_kind=self.kind,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "period_s": self.period_s,
            "a0": self.a0,
            "a_n": list(self.a_n),
            "b_n": list(self.b_n),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> FourierSeries:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            period_s=data["period_s"],
            a0=data["a0"],
            a_n=tuple(data["a_n"]),
            b_n=tuple(data["b_n"]),
        )


# ----------------------------------------------------------------------------------------- ideal waveform


def _momentum_unit(unit: str) -> str:
    return f"{unit} s"


@dataclass(frozen=True)
class IdealWaveformModel:
    """Ideal waveform approximation (§6.3.2 <理想波形近似表現>, fig. 9.2-3).

    Transients (``amplitude`` = a, ``onset_s`` = t_0, ``unit`` the unit of f):

    * ``"step"`` f(t) = a·h(t − t_0) [a in unit], with h(0) = 1;
    * ``"impulse"`` f(t) = a·δ(t − t_0) [a in unit·s]; sampled as a pulse of ``pulse_width_s`` (rounded to
      whole samples, at least one; default one sample) and height a / width, so that Σ f·Δt = a exactly;
    * ``"ramp"`` f(t) = a·(t − t_0)·h(t − t_0) [a in unit/s].

    Periodic momentum profiles (fig. 9.2-3; ``unit`` is the torque/force unit, h_D is in unit·s):

    * ``"rectangular"`` h_D = h_M for 0 ≤ t ≤ τ_M, 0 for τ_M < t < T, period T;
    * ``"trapezoidal"`` rise h_M·t/τ_0 on [0, τ_0), plateau h_M to τ_M, fall h_M(τ_M + τ_0 − t)/τ_0 to
      τ_M + τ_0, then 0 to T (the OCR garbles the intervals of fig. 9.2-3; this is the consistent reading,
      as in :mod:`dmhub.science.dynamics.stepper`).

    ``output`` selects the torque dh_D/dt (default) or the angular momentum h_D for the periodic shapes;
    their spectra are the Fourier lines at n/T (closed form, eq. 6.3.2-2 convention). Transients have no
    line spectrum or PSD and refuse those evaluations.
    """

    kind: ClassVar[str] = "ideal_waveform"

    axis: str
    unit: str
    shape: IdealShape
    amplitude: float | None = None
    onset_s: float = 0.0
    pulse_width_s: float | None = None
    h_m: float | None = None
    tau_m_s: float | None = None
    tau_0_s: float | None = None
    period_s: float | None = None
    output: IdealOutput = "torque"

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        _choice("shape", self.shape, IDEAL_SHAPES)
        _choice("output", self.output, ("torque", "angular_momentum"))
        object.__setattr__(self, "onset_s", _non_negative("onset_s", self.onset_s))
        periodic_fields = {
            "h_m": self.h_m,
            "tau_m_s": self.tau_m_s,
            "tau_0_s": self.tau_0_s,
            "period_s": self.period_s,
        }
        if self.shape in ("step", "impulse", "ramp"):
            object.__setattr__(self, "amplitude", _finite("amplitude", self.amplitude))
            given = [k for k, v in periodic_fields.items() if v is not None]
            if given:
                raise ValueError(f"{given} belong to the rectangular/trapezoidal shapes, not {self.shape!r}")
            if self.output != "torque":
                raise ValueError(f"output={self.output!r} applies to rectangular/trapezoidal shapes only")
            if self.pulse_width_s is not None:
                if self.shape != "impulse":
                    raise ValueError("pulse_width_s applies to the impulse only")
                object.__setattr__(self, "pulse_width_s", _positive("pulse_width_s", self.pulse_width_s))
            return
        if self.amplitude is not None or self.pulse_width_s is not None:
            raise ValueError(
                f"amplitude / pulse_width_s do not apply to {self.shape!r}: give h_m, tau_m_s, period_s"
            )
        if self.onset_s != 0.0:
            raise ValueError(f"onset_s applies to transients; the {self.shape} profile starts at t = 0")
        for name in ("h_m", "tau_m_s", "period_s"):
            if periodic_fields[name] is None:
                raise ValueError(f"{name} is required for shape={self.shape!r}")
        object.__setattr__(self, "h_m", _finite("h_m", self.h_m))
        object.__setattr__(self, "tau_m_s", _positive("tau_m_s", self.tau_m_s))
        object.__setattr__(self, "period_s", _positive("period_s", self.period_s))
        if self.shape == "trapezoidal":
            if self.tau_0_s is None:
                raise ValueError("tau_0_s (rise/fall time) is required for shape='trapezoidal'")
            object.__setattr__(self, "tau_0_s", _positive("tau_0_s", self.tau_0_s))
        elif self.tau_0_s is not None:
            raise ValueError("tau_0_s applies to the trapezoidal shape only")
        ideal_waveform_fourier(self.shape, n_harmonics=1, **self._profile())  # type: ignore[arg-type]

    def _profile(self) -> dict[str, float]:
        assert self.h_m is not None and self.tau_m_s is not None and self.period_s is not None
        return {
            "h_m_n_m_s": self.h_m,
            "tau_m_s": self.tau_m_s,
            "period_s": self.period_s,
            "tau_0_s": 0.0 if self.tau_0_s is None else self.tau_0_s,
        }

    @property
    def periodic(self) -> bool:
        return self.shape in ("rectangular", "trapezoidal")

    @property
    def output_unit(self) -> str:
        return _momentum_unit(self.unit) if self.output == "angular_momentum" else self.unit

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Fourier lines n/T ≤ ``f_max_hz`` (required: the rectangle's torque lines do not decay)."""
        if not self.periodic:
            raise ValueError(
                f"a {self.shape} is a transient: it has no line spectrum ({quantity}) or PSD; "
                "evaluate it as a time series"
            )
        if f_max_hz is None:
            raise ValueError("f_max_hz is required: the ideal waveform has infinitely many Fourier lines")
        assert self.period_s is not None
        n_harm = math.floor(_positive("f_max_hz", f_max_hz) * self.period_s + 1e-9)
        if n_harm < 1:
            raise ValueError(f"f_max_hz={f_max_hz!r} is below the first line 1/T = {1 / self.period_s:g} Hz")
        fourier = ideal_waveform_fourier(self.shape, n_harmonics=n_harm, **self._profile())  # type: ignore[arg-type]
        if self.output == "torque":
            a, b, dc = fourier.torque_a_n, fourier.torque_b_n, 0.0
        else:
            a, b, dc = fourier.momentum_a_n, fourier.momentum_b_n, 0.5 * fourier.momentum_a0
        amp = np.hypot(a, b)
        keep = amp > 1e-12 * max(float(np.max(amp)), 1e-300)  # harmonics that vanish analytically
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.output_unit),
            freq_hz=fourier.freq_hz[keep],
            amplitude=amp[keep],
            phase_rad=np.arctan2(a, b)[keep],
            amplitude_meaning="0-p",
            dc_value=dc,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of ``delta_f_hz`` (each line's rms in its cell); ``psd`` is refused."""
        return _narrowband_from_lines(
            self.kind,
            self.to_lines,
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
            speed_rad_s=speed_rad_s,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """Sampled waveform; the phase is fixed by the shape (``phase_seed`` must be ``None``)."""
        if phase_seed is not None:
            raise ValueError("an ideal waveform has no free phases: phase_seed does not apply")
        fs, n = _n_samples(fs_hz, duration_s)
        t = np.arange(n, dtype=np.float64) / fs
        note = ""
        if self.periodic:
            wave = ideal_waveform(self.shape, fs, n / fs, **self._profile())  # type: ignore[arg-type]
            data = wave.torque_n_m if self.output == "torque" else wave.angular_momentum_n_m_s
            if self.shape == "rectangular" and self.output == "torque":
                note = "torque impulses ±h_M sampled as one sample of height h_M·fs"
        else:
            a = float(self.amplitude or 0.0)
            shifted = t - self.onset_s
            if self.shape == "step":
                data = np.where(shifted >= -1e-12 / fs, a, 0.0)
            elif self.shape == "ramp":
                data = np.where(shifted >= 0.0, a * shifted, 0.0)
            else:
                width = 1.0 / fs if self.pulse_width_s is None else self.pulse_width_s
                n_width = max(1, round(width * fs))
                first = math.ceil(self.onset_s * fs - 1e-9)
                data = np.zeros(n, dtype=np.float64)
                data[first : first + n_width] = a * fs / n_width
                note = f"impulse of area {a:g} as a pulse of {n_width} sample(s) = {n_width / fs:g} s"
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.output_unit,
            fs_hz=fs,
            t0_s=0.0,
            data=np.asarray(data, dtype=np.float64),
            phase_source="none",
            source_kind=self.kind,
            note=note,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "shape": self.shape,
            "amplitude": self.amplitude,
            "onset_s": self.onset_s,
            "pulse_width_s": self.pulse_width_s,
            "h_m": self.h_m,
            "tau_m_s": self.tau_m_s,
            "tau_0_s": self.tau_0_s,
            "period_s": self.period_s,
            "output": self.output,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> IdealWaveformModel:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            shape=data["shape"],
            amplitude=data.get("amplitude"),
            onset_s=data.get("onset_s", 0.0),
            pulse_width_s=data.get("pulse_width_s"),
            h_m=data.get("h_m"),
            tau_m_s=data.get("tau_m_s"),
            tau_0_s=data.get("tau_0_s"),
            period_s=data.get("period_s"),
            output=data.get("output", "torque"),
        )


# -------------------------------------------------------------------------------------- measured waveform


@dataclass(frozen=True)
class MeasuredWaveform:
    """Disturbance time waveform at the interface (§6.3.2 <擾乱時間波形>), with its max and max rate.

    Spectra are Welch estimates (Hanning, 50 % overlap, segments of ``fs/Δf`` samples, App. VI.2); the
    time series is the record itself (no resampling).
    """

    kind: ClassVar[str] = "measured_waveform"

    axis: str
    unit: str
    fs_hz: float
    samples: tuple[float, ...]
    t0_s: float = 0.0

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        object.__setattr__(self, "fs_hz", _positive("fs_hz", self.fs_hz))
        object.__setattr__(self, "t0_s", _finite("t0_s", self.t0_s))
        object.__setattr__(self, "samples", _float_tuple("samples", self.samples, min_size=2))

    @property
    def max_abs(self) -> float:
        """max |x| [unit]."""
        return float(np.max(np.abs(np.asarray(self.samples))))

    @property
    def max_rate_per_s(self) -> float:
        """max |Δx|·fs [unit/s] — the largest change between consecutive samples per second."""
        return float(np.max(np.abs(np.diff(np.asarray(self.samples))))) * self.fs_hz

    @property
    def duration_s(self) -> float:
        return len(self.samples) / self.fs_hz

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(
            f"a measured waveform does not state lines ({quantity}): extract a line table with "
            "dmhub.science.lines.extract_lines and build a LineSpectrum"
        )

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Welch PSD / narrowband RMS with bins of ``delta_f_hz`` (segments of ``fs/Δf`` samples, which
        must be a whole number). ``freq_hz``, if given, must pick bins of that grid."""
        _choice("quantity", quantity, BIN_QUANTITY_KINDS)
        if delta_f_hz is None:
            raise ValueError("a measured waveform's spectrum needs delta_f_hz, the Welch bin width [Hz]")
        df = _positive("delta_f_hz", delta_f_hz)
        segment = round(self.fs_hz / df)
        if segment < 2 or not _same_df(self.fs_hz / segment, df, GRID_RTOL):
            raise ValueError(
                f"delta_f_hz={df:g} does not divide fs_hz={self.fs_hz:g} into whole segments "
                f"(nearest: {self.fs_hz / max(segment, 1):g} Hz)"
            )
        psd = psd_welch(np.asarray(self.samples), self.fs_hz, segment_samples=segment, unit=self.unit)
        spectrum = spectrum_from_psd(psd, axis=self.axis, quantity=quantity)
        if freq_hz is not None:
            grid = _grid(freq_hz)
            index = np.rint(grid / psd.df_hz).astype(np.int64)
            if np.any(np.abs(index * psd.df_hz - grid) > 1e-6 * psd.df_hz) or np.any(
                index >= psd.freq_hz.size
            ):
                raise ValueError(f"freq_hz must be bins of the Welch grid k·{psd.df_hz:g} Hz up to Nyquist")
            spectrum = replace(spectrum, freq_hz=psd.freq_hz[index], value=spectrum.value[index])
        return replace(spectrum, source_kind=self.kind)

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """The first ``duration_s`` of the record; ``fs_hz`` must be the record's (no resampling)."""
        if phase_seed is not None:
            raise ValueError("a measured waveform has no free phases: phase_seed does not apply")
        fs, n = _n_samples(fs_hz, duration_s)
        if not _same_df(fs, self.fs_hz, 1e-12):
            raise ValueError(
                f"fs_hz={fs:g} differs from the record's {self.fs_hz:g} Hz; resample the record upstream "
                "(e.g. scipy.signal.resample_poly) and store that instead"
            )
        if n > len(self.samples):
            raise ValueError(f"duration_s={duration_s!r} is longer than the record ({self.duration_s:g} s)")
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=self.fs_hz,
            t0_s=self.t0_s,
            data=np.asarray(self.samples[:n], dtype=np.float64),
            phase_source="none",
            source_kind=self.kind,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "fs_hz": self.fs_hz,
            "t0_s": self.t0_s,
            "samples": list(self.samples),
            "max_abs": self.max_abs,
            "max_rate_per_s": self.max_rate_per_s,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> MeasuredWaveform:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            fs_hz=data["fs_hz"],
            samples=tuple(data["samples"]),
            t0_s=data.get("t0_s", 0.0),
        )


# --------------------------------------------------------------------------------------------- statistics


@dataclass(frozen=True)
class StatisticsModel:
    """Statistics representation (§6.3.4, table 6.3.4-1) of one axis.

    ``three_sigma`` must be 3 × ``sigma`` and ``peak_to_peak`` 2 × ``zero_to_peak`` (③ = 3×②, ⑦ = 2×⑥).
    ``sigma_form`` says whether σ is the set form (1/(N−1)) or the time-series form (1/N);
    ``spike_exclusion`` describes any exclusion applied to ⑥/⑦ (``"none"`` otherwise). A statistics model
    does not fix a spectrum or a waveform: those evaluations are refused.
    """

    kind: ClassVar[str] = "statistics"

    axis: str
    unit: str
    mean: float
    sigma: float
    three_sigma: float
    rms: float
    time_rate_value: float
    zero_to_peak: float
    peak_to_peak: float
    sigma_form: SigmaForm = "time-series"
    time_rate_fraction: float = 0.997
    n_samples: int | None = None
    spike_exclusion: str = "none"

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        _choice("sigma_form", self.sigma_form, ("time-series", "set"))
        object.__setattr__(self, "mean", _finite("mean", self.mean))
        for name in ("sigma", "three_sigma", "rms", "time_rate_value", "zero_to_peak", "peak_to_peak"):
            object.__setattr__(self, name, _non_negative(name, getattr(self, name)))
        if not math.isclose(self.three_sigma, 3.0 * self.sigma, rel_tol=1e-12, abs_tol=1e-300):
            raise ValueError(f"three_sigma={self.three_sigma!r} must be 3 × sigma = {3.0 * self.sigma!r}")
        if not math.isclose(self.peak_to_peak, 2.0 * self.zero_to_peak, rel_tol=1e-12, abs_tol=1e-300):
            raise ValueError(f"peak_to_peak={self.peak_to_peak!r} must be 2 × zero_to_peak")
        frac = _positive("time_rate_fraction", self.time_rate_fraction)
        if frac >= 1.0:
            raise ValueError(f"time_rate_fraction={frac!r} must be < 1")
        object.__setattr__(self, "time_rate_fraction", frac)
        if self.n_samples is not None and (
            isinstance(self.n_samples, bool) or not isinstance(self.n_samples, int) or self.n_samples < 1
        ):
            raise ValueError(f"n_samples={self.n_samples!r} must be a positive integer")
        _check_name("spike_exclusion", self.spike_exclusion)

    @classmethod
    def from_result(
        cls,
        result: StatisticsResult,
        *,
        axis: str,
        channel: tuple[int, ...] | int = (),
        unit: str | None = None,
    ) -> StatisticsModel:
        """One channel of a :class:`~dmhub.science.stats.StatisticsResult` (``unit`` defaults to its unit)."""
        index = (channel,) if isinstance(channel, int) else tuple(channel)
        sigma = result.sigma_time if result.sigma_form == "time-series" else result.sigma_set
        spikes = "none"
        if result.spikes is not None:
            s = result.spikes
            spikes = f"{s.method} (threshold {s.threshold_sigma:g} σ, scope {s.scope})"
        return cls(
            axis=axis,
            unit=unit if unit is not None else result.unit,
            mean=float(result.mean[index]),
            sigma=float(sigma[index]),
            three_sigma=float(result.three_sigma[index]),
            rms=float(result.rms[index]),
            time_rate_value=float(result.time_rate_value[index]),
            zero_to_peak=float(result.zero_to_peak[index]),
            peak_to_peak=float(result.peak_to_peak[index]),
            sigma_form=result.sigma_form,  # type: ignore[arg-type]
            time_rate_fraction=result.time_rate_fraction,
            n_samples=int(result.n_samples[index]),
            spike_exclusion=spikes,
        )

    @classmethod
    def from_samples(
        cls, x: ArrayLike, fs: float, *, axis: str, unit: str, sigma_form: SigmaForm = "time-series"
    ) -> StatisticsModel:
        """Table 6.3.4-1 of a record (:func:`dmhub.science.stats.time_statistics`, no spike exclusion)."""
        result = time_statistics(np.asarray(x, dtype=np.float64), fs, sigma_form=sigma_form, unit=unit)
        return cls.from_result(result, axis=axis)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(f"a statistics model has no spectrum: {quantity} is not defined")

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        raise ValueError(
            f"a statistics model has no spectrum: {quantity} is not defined (σ does not fix a PSD)"
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        raise ValueError(
            "a statistics model does not fix a waveform; for a stand-in record with its mean and σ call "
            "white_gaussian_series(seed=...), which states that assumption"
        )

    def white_gaussian_series(self, *, fs_hz: float, duration_s: float, seed: int) -> EvaluatedTimeSeries:
        """A stand-in record under an explicit assumption: white Gaussian noise with the model's mean and σ
        (band-limited to fs/2), from ``seed``. The other statistics are not imposed."""
        fs, n = _n_samples(fs_hz, duration_s)
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
            raise ValueError(f"seed={seed!r} must be an integer")
        rng = np.random.default_rng(int(seed))
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=self.mean + self.sigma * rng.standard_normal(n),
            phase_source="random",
            phase_seed=int(seed),
            source_kind=self.kind,
            note="assumption: white Gaussian noise with the stated mean and sigma",
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "mean": self.mean,
            "sigma": self.sigma,
            "three_sigma": self.three_sigma,
            "rms": self.rms,
            "time_rate_value": self.time_rate_value,
            "zero_to_peak": self.zero_to_peak,
            "peak_to_peak": self.peak_to_peak,
            "sigma_form": self.sigma_form,
            "time_rate_fraction": self.time_rate_fraction,
            "n_samples": self.n_samples,
            "spike_exclusion": self.spike_exclusion,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> StatisticsModel:
        _check_version(cls.kind, data)
        names = [f.name for f in fields(cls) if f.name in data]
        return cls(**{name: data[name] for name in names})


# ---------------------------------------------------------------------------------------- harmonic model


@dataclass(frozen=True)
class HarmonicModel:
    """Speed-dependent wheel model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (Masterson; App. V, §10.1).

    Wraps :class:`dmhub.science.dynamics.wheel.HarmonicTable`: ``coefficient`` C_i in
    ``coefficient_unit`` for Ω in ``speed_unit`` (rad/s: kg m / kg m²; Hz: N/Hz² / N m/Hz²), ``h`` the
    harmonic numbers, ``phase_rad`` optional. ``speed_min_rad_s`` / ``speed_max_rad_s`` bound the speeds
    the model may be evaluated at (conditions of use); every evaluation needs ``speed_rad_s``.
    """

    kind: ClassVar[str] = "harmonic_model"

    axis: str
    unit: str
    h: tuple[float, ...]
    coefficient: tuple[float, ...]
    speed_unit: SpeedUnit = "rad/s"
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()
    speed_min_rad_s: float | None = None
    speed_max_rad_s: float | None = None

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        object.__setattr__(self, "h", _float_tuple("h", self.h, positive=True))
        object.__setattr__(
            self, "coefficient", _float_tuple("coefficient", self.coefficient, non_negative=True)
        )
        object.__setattr__(self, "phase_rad", _optional_float_tuple("phase_rad", self.phase_rad, len(self.h)))
        object.__setattr__(self, "labels", tuple(str(s) for s in self.labels))
        lo = None if self.speed_min_rad_s is None else _non_negative("speed_min_rad_s", self.speed_min_rad_s)
        hi = _optional_positive("speed_max_rad_s", self.speed_max_rad_s)
        if lo is not None and hi is not None and lo >= hi:
            raise ValueError(f"speed_min_rad_s={lo!r} must be below speed_max_rad_s={hi!r}")
        object.__setattr__(self, "speed_min_rad_s", lo)
        object.__setattr__(self, "speed_max_rad_s", hi)
        self.table()  # validates shapes and the speed unit

    @classmethod
    def from_table(
        cls,
        table: HarmonicTable,
        *,
        speed_min_rad_s: float | None = None,
        speed_max_rad_s: float | None = None,
    ) -> HarmonicModel:
        return cls(
            axis=table.component,
            unit=table.unit,
            h=tuple(float(v) for v in table.h),
            coefficient=tuple(float(v) for v in table.coefficient),
            speed_unit=table.speed_unit,
            phase_rad=None if table.phase_rad is None else tuple(float(v) for v in table.phase_rad),
            labels=table.labels,
            speed_min_rad_s=speed_min_rad_s,
            speed_max_rad_s=speed_max_rad_s,
        )

    def table(self) -> HarmonicTable:
        return HarmonicTable(
            component=self.axis,
            unit=self.unit,
            h=np.array(self.h, dtype=np.float64),
            coefficient=np.array(self.coefficient, dtype=np.float64),
            speed_unit=self.speed_unit,
            phase_rad=None if self.phase_rad is None else np.array(self.phase_rad, dtype=np.float64),
            labels=self.labels,
        )

    @property
    def coefficient_unit(self) -> str:
        return self.table().coefficient_unit

    def _speed(self, speed_rad_s: float | None) -> float:
        return speed_in_range(
            speed_rad_s, self.speed_min_rad_s, self.speed_max_rad_s, model="a harmonic model"
        )

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """Lines at h_i·Ω/(2π) of 0-p amplitude C_i·Ω² (``HarmonicTable.line_spectrum``); zero lines dropped."""
        speed = self._speed(speed_rad_s)
        spec = self.table().line_spectrum(speed)
        keep = (spec.amplitude > 0.0) & (spec.freq_hz > 0.0)
        phase = None if self.phase_rad is None else spec.phase_rad[keep]
        labels = tuple(label for label, k in zip(self.labels, keep, strict=True) if k) if self.labels else ()
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=SpectralQuantity("line_0p", self.unit),
            freq_hz=spec.freq_hz[keep],
            amplitude=spec.amplitude[keep],
            phase_rad=phase,
            amplitude_meaning="0-p",
            labels=labels,
            speed_rad_s=speed,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of ``delta_f_hz`` (each line's rms in its cell); ``psd`` is refused."""
        return _narrowband_from_lines(
            self.kind,
            self.to_lines,
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
            speed_rad_s=speed_rad_s,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """``HarmonicTable.time_series`` at the speed (random phases from ``phase_seed`` when the table has
        none, or when a seed is given)."""
        speed = self._speed(speed_rad_s)
        fs, n = _n_samples(fs_hz, duration_s)
        freq = np.asarray(self.h) * speed / (2.0 * math.pi)
        _check_below_nyquist(freq[np.asarray(self.coefficient) > 0.0], fs)
        phase, source, seed = _phases(self.phase_rad, len(self.h), phase_seed)
        table = replace(self.table(), phase_rad=phase)
        series = table.time_series(speed, fs_hz=fs, n_samples=n)
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=series.data,
            phase_source=source,
            phase_seed=seed,
            phase_rad=phase,
            speed_rad_s=speed,
            source_kind=self.kind,
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "h": list(self.h),
            "coefficient": list(self.coefficient),
            "coefficient_unit": self.coefficient_unit,
            "speed_unit": self.speed_unit,
            "phase_rad": _list_or_none(self.phase_rad),
            "labels": list(self.labels),
            "speed_min_rad_s": self.speed_min_rad_s,
            "speed_max_rad_s": self.speed_max_rad_s,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> HarmonicModel:
        _check_version(cls.kind, data)
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            h=tuple(data["h"]),
            coefficient=tuple(data["coefficient"]),
            speed_unit=data.get("speed_unit", "rad/s"),
            phase_rad=None if data.get("phase_rad") is None else tuple(data["phase_rad"]),
            labels=tuple(data.get("labels", ())),
            speed_min_rad_s=data.get("speed_min_rad_s"),
            speed_max_rad_s=data.get("speed_max_rad_s"),
        )


# ---------------------------------------------------------------------------------------- speed spectrum


def _matrix(name: str, values: object, n_rows: int, n_cols: int) -> tuple[tuple[float, ...], ...]:
    """A ``(n_rows, n_cols)`` table of finite numbers ≥ 0 as a tuple of row tuples."""
    try:
        arr = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be a table of numbers, one row per speed and one column per frequency"
        ) from None
    if arr.ndim != 2 or arr.shape != (n_rows, n_cols):
        raise ValueError(
            f"{name} has shape {arr.shape} but there are {n_rows} speeds × {n_cols} frequencies "
            "(one row per speed)"
        )
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (NaN/inf cannot be stored)")
    if np.any(arr < 0.0):
        raise ValueError(f"{name} must be >= 0, got min {float(arr.min())!r}")
    return tuple(tuple(row) for row in arr.tolist())


def _linear_inside(f: FloatArray, model_f: FloatArray, y: FloatArray) -> FloatArray:
    """``y`` interpolated linearly at ``f`` between the ``model_f``; NaN outside ``[f_1, f_n]``."""
    if model_f.size == 1:
        out = np.where(np.isclose(f, model_f[0], rtol=GRID_RTOL, atol=0.0), y[0], np.nan)
        return np.asarray(out, dtype=np.float64)
    inside = (f >= model_f[0] * (1 - 1e-12)) & (f <= model_f[-1] * (1 + 1e-12))
    return np.asarray(np.where(inside, np.interp(f, model_f, y), np.nan), dtype=np.float64)


@dataclass(frozen=True)
class SpeedSpectrum:
    """Speed-dependent continuous spectrum of one axis: one spectrum per measured speed — the continuous
    spectrum of §6.3.1.2(2) / §9.2 at each speed of a waterfall (§10.1.3.1, fig. 9.2-2).

    Attributes
    ----------
    axis : str
        Component (``"Fx"`` … ``"Mz"``).
    unit : str
        Unit of the disturbance (``"N"``, ``"N m"``).
    form : {"psd", "narrowband_rms"}
        What ``values`` are: the one-sided PSD E(f_i) [unit²/Hz] (eq. 6.3.1.1-9) or the RMS in each bin of
        width ``delta_f_hz`` [unit rms] (``sqrt(PSD·Δf)``, eq. 6.3.1.1-11) — the vocabulary of
        :class:`ContinuousSpectrum`.
    speeds_rad_s : tuple[float, ...]
        ``(n_speed,)`` the measured speeds Ω_j [rad/s] (≥ 0, strictly increasing; the unit of
        :class:`HarmonicModel`'s speed range).
    freq_hz : tuple[float, ...]
        ``(n_freq,)`` the frequency grid f_i [Hz] shared by every speed (≥ 0, strictly increasing).
    values : tuple[tuple[float, ...], ...]
        ``(n_speed, n_freq)``: row j is the spectrum at ``speeds_rad_s[j]`` in ``form`` (≥ 0).
    delta_f_hz : float | None
        Bin width Δf [Hz] of a narrowband RMS (``None`` for a PSD).
    sources : tuple[str, ...]
        Per speed, where the row came from (a run id, a speed bin; several joined by ``"; "`` when the
        row combines units); empty when not stated.
    variation : VariationRecord | None
        How unit/run variation was covered (§6.3.5), per bin and speed, if the rows combine several.

    **Evaluation at a speed Ω** (every evaluation needs one: the model depends on speed):

    * outside ``[Ω_1, Ω_n]`` the model is not defined — a ``ValueError`` names the measured range (the
      conditions of use; the spectrum is not extrapolated);
    * at a measured speed (within a relative :data:`SPEED_RTOL`) the spectrum is that row, as stored;
    * between two measured speeds Ω_j < Ω < Ω_{j+1}, with ``w = (Ω − Ω_j)/(Ω_{j+1} − Ω_j)``, each bin is
      interpolated **linearly in the power quantity**: ``E(Ω, f_i) = (1 − w)·E_j(f_i) + w·E_{j+1}(f_i)``
      for a PSD (eq. 6.3.1.1-9), and ``rms(Ω, f_i)² = (1 − w)·rms_j(f_i)² + w·rms_{j+1}(f_i)²`` for a
      narrowband RMS (eq. 6.3.1.1-11; the same rule, since ``rms² = PSD·Δf`` with one Δf). Mean squares
      add, amplitudes do not: interpolating the rms itself would under-state the power between rows. It
      is an interpolation between measurements, not a model of how lines move with speed — a line at
      h·Ω/2π appears as two weighted lines at the neighbouring rows' frequencies; the speed-tracking form
      is the harmonic model (App. V, :class:`HarmonicModel`);
    * then in frequency as :class:`ContinuousSpectrum` with ``interpolation="linear"`` (linear in the
      PSD between the f_i, NaN outside ``[f_1, f_n]``); on the model's own grid in the model's own
      quantity the values are returned as they are;
    * a time series: the spectrum at Ω as a :class:`ContinuousSpectrum` (:meth:`at_speed`), synthesised as
      a random-phase multisine from a recorded ``phase_seed``.
    """

    kind: ClassVar[str] = "speed_spectrum"

    axis: str
    unit: str
    form: SpeedSpectrumForm
    speeds_rad_s: tuple[float, ...]
    freq_hz: tuple[float, ...]
    values: tuple[tuple[float, ...], ...]
    delta_f_hz: float | None = None
    sources: tuple[str, ...] = ()
    variation: VariationRecord | None = None

    def __post_init__(self) -> None:
        _check_name("axis", self.axis)
        _check_name("unit", self.unit)
        _choice("form", self.form, SPEED_SPECTRUM_FORMS)
        speeds = _float_tuple(
            "speeds_rad_s", self.speeds_rad_s, min_size=1, non_negative=True, increasing=True
        )
        freq = _float_tuple("freq_hz", self.freq_hz, min_size=1, non_negative=True, increasing=True)
        object.__setattr__(self, "speeds_rad_s", speeds)
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "values", _matrix("values", self.values, len(speeds), len(freq)))
        if self.form == "psd":
            if self.delta_f_hz is not None:
                raise ValueError("a PSD is a density: delta_f_hz does not apply to form='psd'")
        else:
            if self.delta_f_hz is None:
                raise ValueError(f"form={self.form!r} needs delta_f_hz, the bin width the values refer to")
            object.__setattr__(self, "delta_f_hz", _positive("delta_f_hz", self.delta_f_hz))
        if isinstance(self.sources, str):
            raise ValueError("sources must be a list of strings, one per speed")
        sources = tuple(str(s) for s in self.sources)
        if sources and len(sources) != len(speeds):
            raise ValueError(f"sources has {len(sources)} entries but there are {len(speeds)} speeds")
        object.__setattr__(self, "sources", sources)

    @property
    def quantity(self) -> SpectralQuantity:
        return SpectralQuantity(self.form, self.unit, delta_f_hz=self.delta_f_hz)

    @property
    def speed_min_rad_s(self) -> float:
        return self.speeds_rad_s[0]

    @property
    def speed_max_rad_s(self) -> float:
        return self.speeds_rad_s[-1]

    def _range_text(self) -> str:
        lo, hi = self.speed_min_rad_s, self.speed_max_rad_s
        return f"{lo:.6g} … {hi:.6g} rad/s ({lo * _RAD_S_TO_RPM:.6g} … {hi * _RAD_S_TO_RPM:.6g} rpm)"

    def bracket(self, speed_rad_s: float | None) -> tuple[float, int, float]:
        """``(Ω, j, w)``: the evaluation speed, the measured row at or below it and the weight
        ``w ∈ [0, 1)`` of row ``j + 1`` (``w = 0``: Ω is the measured speed Ω_j).

        Raises ``ValueError`` without a speed and outside the measured range."""
        if speed_rad_s is None:
            raise ValueError(
                f"a speed spectrum depends on speed: give speed_rad_s (measured at {self._range_text()})"
            )
        speed = _non_negative("speed_rad_s", speed_rad_s)
        s = np.asarray(self.speeds_rad_s, dtype=np.float64)
        near = np.abs(s - speed) <= SPEED_RTOL * np.maximum(s, speed) + 1e-12
        if np.any(near):
            return speed, int(np.argmin(np.abs(s - speed))), 0.0
        if speed < s[0] or speed > s[-1]:
            raise ValueError(
                f"speed_rad_s={speed:.6g} ({speed * _RAD_S_TO_RPM:.6g} rpm) is outside the measured speeds "
                f"{self._range_text()}: a speed spectrum is not extrapolated"
            )
        j = int(np.searchsorted(s, speed, side="right")) - 1
        return speed, j, float((speed - s[j]) / (s[j + 1] - s[j]))

    def _row(self, j: int) -> FloatArray:
        return np.asarray(self.values[j], dtype=np.float64)

    def _power(self, j: int, w: float) -> FloatArray:
        """The power quantity (PSD, or rms²) at the speed on the model's own frequencies."""
        lower = self._row(j) if self.form == "psd" else self._row(j) ** 2
        if w == 0.0:
            return lower
        upper = self._row(j + 1) if self.form == "psd" else self._row(j + 1) ** 2
        return np.asarray((1.0 - w) * lower + w * upper, dtype=np.float64)

    def _values_at(self, j: int, w: float) -> FloatArray:
        """The spectrum at the speed in the model's own quantity (the stored row itself when w = 0)."""
        if w == 0.0:
            return self._row(j)
        power = self._power(j, w)
        return power if self.form == "psd" else np.sqrt(power)

    def _speed_note(self, j: int, w: float) -> tuple[str, ...]:
        if w == 0.0:
            return ()
        power = "PSD" if self.form == "psd" else "rms²"
        a, b = self.speeds_rad_s[j], self.speeds_rad_s[j + 1]
        return (f"speed: linear in {power} between the rows at {a:.6g} and {b:.6g} rad/s (w = {w:.6g})",)

    def at_speed(self, speed_rad_s: float | None) -> ContinuousSpectrum:
        """The spectrum at one speed as a :class:`ContinuousSpectrum` of the same form and grid (a measured
        row as stored; between rows the power interpolation of the class docstring)."""
        _, j, w = self.bracket(speed_rad_s)
        return ContinuousSpectrum(
            axis=self.axis,
            unit=self.unit,
            form=self.form,
            freq_hz=self.freq_hz,
            values=tuple(self._values_at(j, w).tolist()),
            delta_f_hz=self.delta_f_hz,
            variation=self.variation,
        )

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(
            f"a speed spectrum ({self.quantity.describe()}) has no lines: {quantity} is not defined; "
            "evaluate it as psd or narrowband_rms at a speed"
        )

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """PSD [unit²/Hz] or narrowband RMS per bin of ``delta_f_hz`` [unit rms] at ``freq_hz`` and the
        speed (rules in the class docstring). ``narrowband_rms = sqrt(PSD(f)·Δf)`` (eq. 6.3.1.1-11) with Δf
        defaulting to the spacing of a uniform grid; NaN outside the model's frequency range."""
        _choice("quantity", quantity, BIN_QUANTITY_KINDS)
        speed, j, w = self.bracket(speed_rad_s)
        grid = _grid(freq_hz)
        model_f = np.asarray(self.freq_hz, dtype=np.float64)
        df: float | None = None
        if quantity == "narrowband_rms":
            spacing = delta_f_hz if delta_f_hz is not None else _uniform_spacing(grid)
            if spacing is None:
                raise ValueError("give delta_f_hz (or a uniform freq_hz grid) for a narrowband RMS")
            df = _positive("delta_f_hz", spacing)
        native = quantity == self.form and (
            self.form == "psd"
            or (df is not None and self.delta_f_hz is not None and _same_df(df, self.delta_f_hz))
        )
        same_grid = grid.shape == model_f.shape and bool(np.allclose(grid, model_f, rtol=GRID_RTOL, atol=0.0))
        conversions: tuple[str, ...] = ()
        if native and same_grid:
            value = self._values_at(j, w)
        else:
            power = _linear_inside(grid, model_f, self._power(j, w))
            if native:
                value = power if self.form == "psd" else np.sqrt(power)
            else:
                psd = power if self.form == "psd" else power / float(self.delta_f_hz)  # type: ignore[arg-type]
                if quantity == "psd":
                    value = psd
                    conversions = ("narrowband_rms -> psd (rms²/Δf)",)
                else:
                    assert df is not None
                    value = np.sqrt(psd * df)
                    conversions = (f"{self.form} -> narrowband_rms (sqrt(PSD·Δf), Δf = {df:g} Hz)",)
        return EvaluatedSpectrum(
            axis=self.axis,
            quantity=SpectralQuantity(quantity, self.unit, delta_f_hz=df),
            freq_hz=grid,
            value=value,
            speed_rad_s=speed,
            source_kind=self.kind,
            conversions=(*self._speed_note(j, w), *conversions),
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """A record whose spectrum is the model's at the speed: :meth:`at_speed` synthesised as
        :meth:`ContinuousSpectrum.to_time_series` does (a random-phase multisine on the record's FFT grid,
        ``phase_seed`` required and recorded)."""
        speed, _, _ = self.bracket(speed_rad_s)
        series = self.at_speed(speed).to_time_series(
            fs_hz=fs_hz, duration_s=duration_s, phase_seed=phase_seed
        )
        return replace(
            series,
            speed_rad_s=speed,
            source_kind=self.kind,
            note=f"{series.note}; spectrum at {speed:.6g} rad/s ({speed * _RAD_S_TO_RPM:.6g} rpm)",
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "axis": self.axis,
            "unit": self.unit,
            "form": self.form,
            "speeds_rad_s": list(self.speeds_rad_s),
            "freq_hz": list(self.freq_hz),
            "values": [list(row) for row in self.values],
            "delta_f_hz": self.delta_f_hz,
            "sources": list(self.sources),
            "variation": _variation_dict(self.variation),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SpeedSpectrum:
        _check_version(cls.kind, data)
        raw = data["values"]
        values = tuple(tuple(row) for row in raw) if isinstance(raw, (list, tuple)) else raw
        sources = data.get("sources") or ()
        return cls(
            axis=data["axis"],
            unit=data["unit"],
            form=data["form"],
            speeds_rad_s=tuple(data["speeds_rad_s"]),
            freq_hz=tuple(data["freq_hz"]),
            values=values,
            delta_f_hz=data.get("delta_f_hz"),
            sources=tuple(sources) if isinstance(sources, (list, tuple)) else sources,
            variation=_variation_from(data),
        )


# ------------------------------------------------------------------------------------------------ registry

Representation: TypeAlias = (
    LineSpectrum
    | ContinuousSpectrum
    | SineSeries
    | FourierSeries
    | IdealWaveformModel
    | MeasuredWaveform
    | StatisticsModel
    | HarmonicModel
    | SpeedSpectrum
)

_REGISTRY: Final[dict[str, Any]] = {
    cls.kind: cls
    for cls in (
        LineSpectrum,
        ContinuousSpectrum,
        SineSeries,
        FourierSeries,
        IdealWaveformModel,
        MeasuredWaveform,
        StatisticsModel,
        HarmonicModel,
        SpeedSpectrum,
    )
}
#: Every representation kind of this module, as written in ``to_dict()["kind"]``.
REPRESENTATION_KINDS: Final[tuple[str, ...]] = tuple(_REGISTRY)

#: Modules that register more kinds (the dynamics models of §6.3.3), imported on first use.
EXTENSION_MODULES: Final[tuple[str, ...]] = ("dmhub.science.dynamics.representations",)


def register_representation(cls: type[Any]) -> type[Any]:
    """Add a representation class (``kind`` class attribute, ``from_dict``, ``to_dict``, ``to_lines``,
    ``to_spectrum``, ``to_time_series`` with the signatures of this module) so that
    :func:`representation_from_dict` rebuilds it. Registering the same class again is harmless."""
    kind = getattr(cls, "kind", None)
    if not isinstance(kind, str) or not kind:
        raise ValueError(f"{cls!r} has no kind")
    existing = _REGISTRY.get(kind)
    same = existing is not None and (existing.__module__, existing.__qualname__) == (
        cls.__module__,
        cls.__qualname__,
    )
    if existing is not None and not same:
        raise ValueError(f"representation kind {kind!r} is already registered by {existing!r}")
    _REGISTRY[kind] = cls
    return cls


def _load_extensions() -> None:
    import importlib

    for name in EXTENSION_MODULES:
        importlib.import_module(name)


def representation_kinds() -> tuple[str, ...]:
    """Every registered kind: those of this module and of :data:`EXTENSION_MODULES`."""
    _load_extensions()
    return tuple(_REGISTRY)


def representation_from_dict(data: Mapping[str, Any]) -> Representation:
    """The representation a ``to_dict()`` came from, by its ``kind`` (extension kinds included; they
    share the evaluation interface of :data:`Representation`)."""
    kind = data.get("kind")
    if kind not in _REGISTRY:
        _load_extensions()
    if kind not in _REGISTRY:
        raise ValueError(f"kind={kind!r} is not one of {', '.join(_REGISTRY)}")
    out: Representation = _REGISTRY[str(kind)].from_dict(data)
    return out


__all__ = [
    "AMPLITUDE_MEANINGS",
    "EXTENSION_MODULES",
    "REPRESENTATION_KINDS",
    "SCHEMA_VERSION",
    "ContinuousSpectrum",
    "EvaluatedLines",
    "EvaluatedSpectrum",
    "EvaluatedTimeSeries",
    "FourierSeries",
    "HarmonicModel",
    "IdealWaveformModel",
    "LineSpectrum",
    "MeasuredWaveform",
    "Representation",
    "SineSeries",
    "SpectralQuantity",
    "SpeedSpectrum",
    "StatisticsModel",
    "VariationRecord",
    "convert_lines",
    "convert_spectrum",
    "line_quantity",
    "lines_from_table",
    "lines_to_narrowband",
    "register_representation",
    "representation_from_dict",
    "representation_kinds",
    "spectrum_from_psd",
]
