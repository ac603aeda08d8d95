"""Processing defaults per device kind and measurement method, from the case table of DOMAIN.md §4 and the
case studies of §6 (manual §10).

A parameter the caller leaves out (``None``) takes the default of the equipment's kind and the campaign's
method; :func:`resolve_processing` turns the request plus these defaults into explicit values (segment in
samples, FFT length, filters) for one sampling rate and record length, and says where each came from, so
the result records exactly what was computed.

=============================== ======== ============ ========= ======================================
case                             window   resolution   overlap   preprocessing
=============================== ======== ============ ========= ======================================
wheel on Kistler (§10.1.3.1)     Hanning  1 Hz         50 %      mean removal (band ≥ 10 Hz, LPF 1 kHz
                                                                 at acquisition, 3 kHz, ~80 s)
wheel on air table (§10.1.3.2)   Hanning  0.05 Hz      50 %      mean + linear trend (≤ 10 Hz, 400 s)
wheel tach period (§10.1.3.3)    Hanning  0.05 Hz      50 %      mean + linear trend (0.1–10 Hz)
wheel torque ripple (§10.1.3.4)  Hanning  0.5 Hz       50 %      mean removal, low-pass 2 × 50 Hz
IRU on Kistler (§10.2.3.1)       Hanning  0.5 Hz       50 %      mean removal (8 kHz, ~8 s, ~155 Hz line)
cryocooler (§10.3)               Hanning  0.5 Hz       50 %      mean removal (drive-frequency lines)
paddle / antenna drive (§10.4)   Hanning  2 s → 2¹³    50 %      mean removal, low-pass 250 Hz
other                            Hanning  1 Hz         50 %      mean removal
=============================== ======== ============ ========= ======================================

The paddle case reads "data length 2 s, number of points 2¹³ (8192), Hanning" at fs = 3 kHz, where 2 s is
6000 samples: the default takes 2 s segments zero-padded to the next power of two (8192 points at 3 kHz);
give ``segment_samples=8192`` instead for 8192-sample segments (2.73 s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, cast

from dmhub.science.design import next_power_of_two
from dmhub.science.spectra import AverageName
from dmhub.science.spectra.segments import BLOCK_BUDGET_BYTES
from dmhub.science.windows import WindowName


@dataclass(frozen=True)
class ProcessingDefaults:
    """Defaults of one measurement case (``key``: a short name for interfaces, ``case``: the text)."""

    key: str
    case: str
    window: str = "hanning"
    resolution_hz: float | None = 1.0
    segment_s: float | None = None
    overlap: float = 0.5
    zero_pad_pow2: bool = False
    remove_mean: bool = True
    detrend_order: int | None = None
    lowpass_hz: float | None = None
    highpass_hz: float | None = None
    band_hz: tuple[float | None, float | None] = (None, None)


WHEEL_KINDS = frozenset({"reaction_wheel", "momentum_wheel"})

_WHEEL_KISTLER = ProcessingDefaults(
    key="wheel_kistler",
    case="wheel on a 6-axis dynamometer (§10.1.3.1)",
    resolution_hz=1.0,
    band_hz=(10.0, None),
)
_WHEEL_AIR = ProcessingDefaults(
    key="wheel_air",
    case="wheel on an air-bearing table (§10.1.3.2)",
    resolution_hz=0.05,
    detrend_order=1,
    band_hz=(None, 10.0),
)
_WHEEL_TACH = ProcessingDefaults(
    key="wheel_tach",
    case="wheel tach-period measurement (§10.1.3.3)",
    resolution_hz=0.05,
    detrend_order=1,
    band_hz=(0.1, 10.0),
)
_WHEEL_RIPPLE = ProcessingDefaults(
    key="wheel_ripple",
    case="wheel torque-ripple meter (§10.1.3.4)",
    resolution_hz=0.5,
    lowpass_hz=100.0,
    band_hz=(None, 50.0),
)
_IRU = ProcessingDefaults(
    key="iru", case="IRU on a 6-axis dynamometer (§10.2.3.1)", resolution_hz=0.5, band_hz=(50.0, 500.0)
)
_CRYOCOOLER = ProcessingDefaults(
    key="cryocooler", case="cryocooler on force links (§10.3)", resolution_hz=0.5
)
_DRIVE = ProcessingDefaults(
    key="drive",
    case="paddle/antenna drive mechanism (§10.4.3.3)",
    resolution_hz=None,
    segment_s=2.0,
    zero_pad_pow2=True,
    lowpass_hz=250.0,
    band_hz=(None, 250.0),
)
_OTHER = ProcessingDefaults(key="other", case="general (table 8.1-1: Welch PSD, Hanning)")


def defaults_for(equipment_kind: str, method: str | None) -> ProcessingDefaults:
    """The defaults of the case that matches the equipment kind and the campaign's measurement method."""
    if equipment_kind in WHEEL_KINDS:
        if method in ("air_bearing_1d", "air_bearing_2d", "spring_table", "cross_spring_table"):
            return _WHEEL_AIR
        if method == "tach_period":
            return _WHEEL_TACH
        if method == "torque_ripple_meter":
            return _WHEEL_RIPPLE
        return _WHEEL_KISTLER
    if equipment_kind == "iru_gyro":
        return _IRU
    if equipment_kind == "cryocooler":
        return _CRYOCOOLER
    if equipment_kind in ("paddle_drive", "antenna_drive"):
        return _DRIVE
    return _OTHER


class ParameterError(ValueError):
    """A parameter that does not fit the recording; ``field`` names it (``"segment_s"``)."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class ResolvedPreprocessing:
    remove_mean: bool
    detrend_order: int | None
    highpass_hz: float | None
    lowpass_hz: float | None
    filter_order: int | None

    def as_dict(self) -> dict[str, Any]:
        return {
            "remove_mean": self.remove_mean,
            "detrend_order": self.detrend_order,
            "highpass_hz": self.highpass_hz,
            "lowpass_hz": self.lowpass_hz,
            "filter_order": self.filter_order,
        }


@dataclass(frozen=True)
class ResolvedSpectral:
    window: WindowName
    segment_samples: int
    nfft: int
    overlap: float
    average: AverageName

    def as_dict(self, fs_hz: float) -> dict[str, Any]:
        return {
            "window": self.window,
            "segment_samples": self.segment_samples,
            "segment_s": self.segment_samples / fs_hz,
            "nfft": self.nfft,
            "df_hz": fs_hz / self.nfft,
            "overlap": self.overlap,
            "average": self.average,
        }

    def kwargs(self) -> dict[str, Any]:
        """Keyword arguments of :func:`dmhub.science.spectra.psd_welch` and friends."""
        return {
            "segment_samples": self.segment_samples,
            "nfft": self.nfft,
            "overlap": self.overlap,
            "window": self.window,
        }


def _get(params: Any, name: str) -> Any:
    return getattr(params, name, None)


def resolve_preprocessing(
    params: Any, defaults: ProcessingDefaults | None, fs_hz: float, notes: list[str]
) -> ResolvedPreprocessing:
    """Explicit preprocessing; ``defaults=None`` means none unless asked for (statistics).

    Raises :class:`ParameterError` for a cut-off at or above Nyquist given by the caller; a default
    cut-off that does not fit the sampling rate is dropped with a note."""
    nyquist = fs_hz / 2.0
    remove_mean = _get(params, "remove_mean")
    detrend_order = _get(params, "detrend_order")
    highpass = _get(params, "highpass_hz")
    lowpass = _get(params, "lowpass_hz")
    for name, value in (("highpass_hz", highpass), ("lowpass_hz", lowpass)):
        if value is not None and value >= nyquist:
            raise ParameterError(
                name,
                f"{name}={value:g} Hz is not below the Nyquist frequency ({nyquist:g} Hz at fs={fs_hz:g} Hz)",
            )
    if highpass is not None and lowpass is not None and highpass >= lowpass:
        raise ParameterError("highpass_hz", f"highpass_hz={highpass:g} must be below lowpass_hz={lowpass:g}")
    if defaults is not None:
        if remove_mean is None:
            remove_mean = defaults.remove_mean
        if detrend_order is None:
            detrend_order = defaults.detrend_order
        if lowpass is None and defaults.lowpass_hz is not None:
            if defaults.lowpass_hz < nyquist and (highpass is None or highpass < defaults.lowpass_hz):
                lowpass = defaults.lowpass_hz
            else:
                notes.append(
                    f"default low-pass {defaults.lowpass_hz:g} Hz left out: not below Nyquist ({nyquist:g} Hz)"
                )
        if highpass is None and defaults.highpass_hz is not None and defaults.highpass_hz < nyquist:
            highpass = defaults.highpass_hz
    return ResolvedPreprocessing(
        remove_mean=bool(remove_mean),
        detrend_order=detrend_order,
        highpass_hz=highpass,
        lowpass_hz=lowpass,
        filter_order=_get(params, "filter_order"),
    )


def resolve_spectral(
    params: Any,
    defaults: ProcessingDefaults,
    fs_hz: float,
    n_samples: int,
    notes: list[str],
    *,
    max_memory_bytes: int,
    record_field: str = "recording_id",
) -> ResolvedSpectral:
    """Explicit segment grid for a record of ``n_samples`` at ``fs_hz``.

    Raises :class:`ParameterError` naming the field: more than one segment length given, a segment longer
    than the record, ``nfft`` shorter than the segment. A *default* segment longer than the record is
    shortened to the whole record (a periodogram), with a note."""
    given = [n for n in ("resolution_hz", "segment_s", "segment_samples") if _get(params, n) is not None]
    if len(given) > 1:
        raise ParameterError(
            given[1], f"give only one of resolution_hz, segment_s, segment_samples (got {given})"
        )
    window = _get(params, "window") or defaults.window
    overlap = _get(params, "overlap")
    overlap = defaults.overlap if overlap is None else float(overlap)
    record_s = n_samples / fs_hz
    if given:
        name = given[0]
        value = _get(params, name)
        if name == "segment_samples":
            segment = int(value)
        else:
            seconds = 1.0 / value if name == "resolution_hz" else float(value)
            segment = math.floor(seconds * fs_hz + 1e-9)
            if segment < 2:
                raise ParameterError(
                    name, f"{name}={value:g} gives a segment of {segment} sample(s) at fs={fs_hz:g} Hz"
                )
        if segment > n_samples:
            raise ParameterError(
                name,
                f"{name}={value:g} gives a segment of {segment} samples ({segment / fs_hz:g} s), longer than the "
                f"record ({n_samples} samples, {record_s:g} s)",
            )
    else:
        seconds = (
            defaults.segment_s if defaults.segment_s is not None else 1.0 / (defaults.resolution_hz or 1.0)
        )
        segment = math.floor(seconds * fs_hz + 1e-9)
        if segment > n_samples:
            notes.append(
                f"default segment {seconds:g} s is longer than the record ({record_s:g} s): the whole record is "
                "one segment (periodogram)"
            )
            segment = n_samples
    nfft = _get(params, "nfft")
    pad = _get(params, "zero_pad_pow2")
    if pad is None:
        pad = defaults.zero_pad_pow2 and not given and nfft is None
    if nfft is not None:
        if nfft < segment:
            raise ParameterError("nfft", f"nfft={nfft} is shorter than the segment ({segment} samples)")
        nfft_value = int(nfft)
    elif pad:
        nfft_value = next_power_of_two(segment)
    else:
        nfft_value = segment
    check_working_memory(
        "nfft" if nfft is not None else (given[0] if given else "recording_id"),
        spectral_working_bytes(n_samples=n_samples, segment=segment, nfft=nfft_value),
        f"nfft = {nfft_value}" if nfft is not None else f"a segment of {segment} samples",
        limit=max_memory_bytes,
    )
    average = _get(params, "average") or "mean"
    return ResolvedSpectral(
        window=cast(WindowName, window),
        segment_samples=segment,
        nfft=nfft_value,
        overlap=overlap,
        average=cast(AverageName, average),
    )


def spectral_working_bytes(*, n_samples: int, segment: int, nfft: int) -> int:
    """Working memory of a Welch-type estimate of one channel [bytes], an upper bound: the record and its
    preprocessed copy (float64), one block of windowed segments and their FFT (each at most
    ``BLOCK_BUDGET_BYTES``, and at most the overlapped record: 2 × 8 bytes a sample at up to 50 % overlap,
    twice that for the complex FFT), a segment and its window, and the complex FFT of one segment with
    scipy's work arrays (about four complex128 arrays of nfft)."""
    block = min(BLOCK_BUDGET_BYTES, 16 * n_samples) + min(BLOCK_BUDGET_BYTES, 32 * n_samples)
    return 16 * n_samples + block + 16 * segment + 4 * 16 * (nfft // 2 + 1) + 8 * nfft


def check_working_memory(
    field: str, estimate_bytes: int, what: str, *, limit: int, per_channel: bool = True
) -> None:
    """Refuse (:class:`ParameterError` naming ``field``) what needs more working memory than the jobs may
    use (``limit``: the app's ``Settings.job_max_memory_bytes``, ``DMHUB_JOB_MAX_MEMORY_BYTES``); checked
    in ``prepare``, before the job is queued, and again when the job resolves its inputs. ``per_channel``:
    the estimate is of one channel (the spectral kinds), else of the whole job."""
    if estimate_bytes > limit:
        raise ParameterError(
            field,
            f"{what} needs ≈ {format_bytes(estimate_bytes)} of working memory{' per channel' if per_channel else ''}; "
            f"the limit is {format_bytes(limit)} (DMHUB_JOB_MAX_MEMORY_BYTES)",
        )


def refuse_over_memory(loc: list[str | int], estimate_bytes: int, what: str, *, limit: int) -> None:
    """:func:`check_working_memory` of a whole job as the 422 problem naming ``loc`` (under
    ``body.params``) that ``prepare`` raises before the job is queued."""
    try:
        check_working_memory(str(loc[0]), estimate_bytes, what, limit=limit, per_channel=False)
    except ParameterError as exc:
        from .inputs import field_problem

        raise field_problem(loc, str(exc)) from None


def format_bytes(n: int) -> str:
    """``17592186044416`` → ``"16 TiB"`` (binary units, three significant digits)."""
    value = float(n)
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if value < 1024 or unit == "PiB":
            return f"{value:.3g} {unit}"
        value /= 1024
    raise AssertionError("unreachable")


def check_frequency(name: str, value: float | None, fs_hz: float, *, inclusive: bool = True) -> None:
    """A frequency parameter must not exceed Nyquist (``inclusive``: equal is allowed)."""
    if value is None:
        return
    nyquist = fs_hz / 2.0
    if value > nyquist * (1 + 1e-12) or (not inclusive and value >= nyquist):
        raise ParameterError(
            name, f"{name}={value:g} Hz is above the Nyquist frequency ({nyquist:g} Hz at fs={fs_hz:g} Hz)"
        )


# --- the plan of one job: the defaults applied to one sampling rate ----------------------------------------


@dataclass(frozen=True)
class Plan:
    """The effective processing for one sampling rate: preprocessing, segment grid, where they came from."""

    defaults: ProcessingDefaults
    pre: ResolvedPreprocessing
    spec: ResolvedSpectral | None
    notes: tuple[str, ...]

    def as_dict(self, fs_hz: float) -> dict[str, Any]:
        out: dict[str, Any] = {"defaults_case": self.defaults.case, "preprocessing": self.pre.as_dict()}
        if self.spec is not None:
            out["spectral"] = self.spec.as_dict(fs_hz)
        if self.notes:
            out["notes"] = list(self.notes)
        return out


def make_plan(
    params: Any,
    equipment_kind: str,
    method: str | None,
    fs_hz: float,
    n_samples: int,
    *,
    max_memory_bytes: int | None,
    spectral: bool = True,
    preprocessing_defaults: bool = True,
) -> Plan:
    """Raises :class:`ParameterError` naming the field. ``max_memory_bytes`` (the app's
    ``job_max_memory_bytes``) bounds the spectral estimate; it is needed when ``spectral``."""
    defaults = defaults_for(equipment_kind, method)
    notes: list[str] = []
    pre = resolve_preprocessing(params, defaults if preprocessing_defaults else None, fs_hz, notes)
    spec = None
    if spectral:
        if max_memory_bytes is None:
            raise TypeError("make_plan(spectral=True) needs max_memory_bytes")
        spec = resolve_spectral(params, defaults, fs_hz, n_samples, notes, max_memory_bytes=max_memory_bytes)
    return Plan(defaults, pre, spec, tuple(notes))
