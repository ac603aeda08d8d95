"""Common types of the ingest layer: errors, channel descriptions, mappings and the recording.

Every reader turns a file into a :class:`RawLayout` (the raw channels it found, what it could infer
about them, the sample rate the file states, and a :class:`BlockSource` that streams the raw samples)
and hands it to :func:`.resolve.resolve_layout`, which applies the user's :class:`ChannelMapping`, looks up the
units, checks names, lengths and sample rates, and returns a :class:`RecordingData`.

Data returned by :meth:`RecordingData.iter_blocks` and :meth:`RecordingData.to_array` are **always in
SI** (N, N m, m/s², m, m/s, V, rad/s, rad …). Each :class:`ChannelInfo` records the unit found in the
file (``unit``) and the factor that was applied (``scale_to_si``), so the original values are
``si / scale_to_si``.

Validation is split in two:

* :func:`.resolve.resolve_layout` (called by every reader's ``open``) checks everything that the header tells
  cheaply: format, channel names, units, duplicates, lengths known from the header, sample rate.
* :meth:`RecordingData.iter_blocks` checks the samples while they stream: time column uniform
  (raised at the first bad block), NaN/Inf counts and positions, short channels, early end of file
  (raised after the last block, so that the counts are complete). A consumer must treat the data as
  valid only when the iteration finished without an exception; :meth:`RecordingData.validate` runs
  that pass without keeping anything.

Nothing here imports a web framework or an ORM: the web layer catches :class:`IngestError` and turns
its ``code``/``detail``/``channel``/``file`` into a problem response.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime
from typing import Any, Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from .naming import infer_from_name

Axis = Literal["x", "y", "z", "rx", "ry", "rz"]
AXES: tuple[str, ...] = ("x", "y", "z", "rx", "ry", "rz")

MetadataValue = str | float | int

DEFAULT_BLOCK_SAMPLES = 65536
"""Samples per block when a caller does not say (also the chunk length of the canonical HDF5)."""

JITTER_RTOL = 1e-6
"""A time stamp may deviate from the uniform grid t0 + k·dt by at most ``JITTER_RTOL · dt`` plus half
the resolution of the stored value (its last printed decimal for text, one ulp for binary floats)."""

FS_RTOL = 1e-4
"""Two sample rates (time column vs stated, file vs parameter) that differ by more than this relative
amount (plus what the time column's resolution allows) are contradictory."""

MAX_CHANNEL_NAME = 128

MAX_CHANNELS = 10_000
"""Raw channels of one file at most (as :attr:`IngestLimits.max_variables`): checked before any sample is read."""

MIN_FS_HZ = 1e-3
MAX_FS_HZ = 1e9
"""Sample rates outside [MIN_FS_HZ, MAX_FS_HZ] are refused: slower than a sample every 1000 s or faster than
1 GHz is no micro-vibration recording (and 5e-324 Hz would make every time stamp overflow)."""

ERROR_CODES: dict[str, str] = {
    "unsupported_format": "The file format is not supported",
    "format_mismatch": "The file's extension does not match its content",
    "corrupt_file": "The file is damaged or not what its format requires",
    "truncated_file": "The file ends too early",
    "unsafe_filename": "The file name is not safe to store",
    "unsafe_file": "The file refers to other files or holds content that is refused",
    "too_large": "The file or its data exceed the configured size limit",
    "decompression_bomb": "The file declares far more data than it stores (compressed or unwritten data)",
    "needs_mapping": "The file does not describe its channels; a channel mapping is needed",
    "bad_mapping": "The channel mapping does not fit the file",
    "no_channels": "No data channel to store",
    "empty_channel": "A channel has no samples",
    "unequal_lengths": "Channels have different numbers of samples",
    "duplicate_channel": "Two channels have the same name",
    "bad_channel_name": "A channel name is empty or not allowed",
    "unknown_unit": "A unit is not in the unit table",
    "unit_mismatch": "A unit does not measure the channel's quantity",
    "missing_sample_rate": "The sample rate is neither stated nor derivable from a time column",
    "contradictory_sample_rate": "Sample rates stated in different places disagree",
    "non_uniform_time": "The time column is not uniformly spaced",
    "nan_values": "A channel holds NaN values",
    "inf_values": "A channel holds infinite values",
    "missing_values": "A channel has empty fields",
    "bad_number": "A value cannot be read as a number",
    "bad_header": "The header row cannot be read",
    "not_time_data": "The file holds spectra, FRFs or geometry, not time series",
}
"""Every :attr:`IngestError.code` with a one-line title (the web layer's problem ``title``)."""


class IngestError(Exception):
    """A file that cannot be ingested, with a reason a person can act on.

    Attributes
    ----------
    code : short slug from :data:`ERROR_CODES` (``nan_values``, ``unequal_lengths`` …).
    detail : a sentence naming the file, the channel and the problem, and how to fix it.
    file : the file's display name (the name it was uploaded under), if known.
    channel : the channel concerned, if one is.
    """

    def __init__(self, code: str, detail: str, *, file: str | None = None, channel: str | None = None):
        if code not in ERROR_CODES:
            raise ValueError(f"unknown ingest error code {code!r}")
        super().__init__(detail)
        self.code = code
        self.detail = detail
        self.file = file
        self.channel = channel

    @property
    def title(self) -> str:
        return ERROR_CODES[self.code]

    def to_dict(self) -> dict[str, str | None]:
        return {
            "code": self.code,
            "title": self.title,
            "detail": self.detail,
            "file": self.file,
            "channel": self.channel,
        }

    def __str__(self) -> str:
        return f"[{self.code}] {self.detail}"


@dataclass(frozen=True)
class RawChannel:
    """A channel as found in the file, with what the reader could infer about it.

    ``key`` is how a :class:`ChannelMapping` refers to it: the CSV column header as written, the HDF5
    dataset path (``/grp/fx`` or ``/data[2]`` for a row of a 2-D dataset), the TDMS ``group/channel``,
    the MAT/NPZ variable name, the UFF ``id1`` or response name.
    """

    key: str
    name: str | None
    unit: str | None
    quantity: str | None = None
    axis: str | None = None
    sensor: str | None = None
    n_samples: int | None = None
    dtype: str = "float64"
    is_time: bool = False
    fs_hz: float | None = None
    """Sample rate stated for this channel alone (TDMS wf_increment, an HDF5 attribute), if any."""

    def to_dict(self) -> dict[str, Any]:
        return {
            "key": self.key,
            "name": self.name,
            "unit": self.unit,
            "quantity": self.quantity,
            "axis": self.axis,
            "sensor": self.sensor,
            "n_samples": self.n_samples,
            "dtype": self.dtype,
            "is_time": self.is_time,
            "fs_hz": self.fs_hz,
        }


@dataclass(frozen=True)
class ChannelMapping:
    """The user's description of one raw channel (by :attr:`RawChannel.key`).

    Fields left None keep what the reader inferred. ``skip=True`` drops the channel. A mapping is a
    partial override: raw channels it does not mention keep their inferred description and must be
    complete (name and unit), else :class:`NeedsMappingError` lists them.
    """

    raw: str
    name: str | None = None
    quantity: str | None = None
    unit: str | None = None
    axis: str | None = None
    sensor: str | None = None
    skip: bool = False


@dataclass(frozen=True)
class ChannelInfo:
    """A stored channel.

    Attributes
    ----------
    name : unique channel name (``Fx``, ``Fz3``, ``Mic 01``).
    quantity : one of force, torque, acceleration, displacement, velocity, voltage, speed, tach_pulse,
        angle, other.
    unit : unit as given in the file (or the mapping), e.g. ``mN``.
    si_unit : unit of the data as returned (``N``).
    scale_to_si : factor already applied to the file's values (``1e-3`` for mN).
    sensor : sensor identifier if known (``"1"`` for ``Fx1``, a UFF node).
    axis : x, y, z, rx, ry, rz or None.
    raw : the raw channel key in the source file (provenance).
    """

    name: str
    quantity: str
    unit: str
    si_unit: str
    scale_to_si: float
    sensor: str | None = None
    axis: str | None = None
    raw: str | None = None


class NeedsMappingError(IngestError):
    """The file does not describe some channels; ``raw_channels`` lists every raw channel (what could be
    inferred about each) and ``unresolved`` the keys that need a mapping entry."""

    def __init__(
        self, detail: str, *, file: str | None, raw_channels: Sequence[RawChannel], unresolved: Sequence[str]
    ):
        super().__init__("needs_mapping", detail, file=file, channel=unresolved[0] if unresolved else None)
        self.raw_channels = tuple(raw_channels)
        self.unresolved = tuple(unresolved)


class BlockSource(Protocol):
    """Streams raw samples of a file.

    ``iter_raw(rows, max_samples, start, stop)`` yields float arrays of shape ``(len(rows), b)`` with
    ``1 <= b <= max_samples``, covering samples ``start … stop-1`` of the raw channels ``rows`` (indices
    into :attr:`RawLayout.raw_channels`) in order, in the file's units. It may raise
    :class:`IngestError` (also after its last block, for checks that need the whole pass).
    """

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]: ...


class ArraySource:
    """A :class:`BlockSource` over 1-D arrays already in memory (UFF, MAT v5, NPZ)."""

    def __init__(self, arrays: Sequence[NDArray[Any]]):
        self._arrays = list(arrays)

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]:
        dtype = np.result_type(*[self._arrays[r].dtype for r in rows]) if rows else np.float64
        for s in range(start, stop, max_samples):
            e = min(stop, s + max_samples)
            block = np.empty((len(rows), e - s), dtype=dtype)
            for i, r in enumerate(rows):
                block[i] = self._arrays[r][s:e]
            yield block


@dataclass(frozen=True)
class TimeAxis:
    """A time column found in the file: its raw index, first and last values (s), and the resolution
    of the stored values (s) used in the uniformity tolerance."""

    index: int
    first_s: float
    last_s: float
    resolution_s: float = 0.0
    factor: float = 1.0
    """Multiply the raw time values by this to get seconds (1e-3 for a column in ms)."""


def unit_from_lists(name: str, names: Sequence[str] | None, units: Sequence[str] | None) -> str | None:
    """The unit of channel ``name`` from a file's parallel lists of channel names and units (``channel_names``
    and ``units`` variables), or None when they are missing, of unequal length or do not name it."""
    if names is None or units is None or name not in names or len(units) != len(names):
        return None
    return units[list(names).index(name)]


def named_channel(
    *,
    key: str,
    name: str,
    unit: str | None,
    n_samples: int | None,
    dtype: Any,
    fs_hz: float | None = None,
    hint: str | None = None,
) -> RawChannel:
    """A raw data channel with the quantity, axis and sensor its name (or ``hint``) suggests
    (:func:`~.naming.infer_from_name`; only hints, the unit decides)."""
    quantity, axis, sensor = infer_from_name(name if hint is None else hint)
    return RawChannel(
        key=key,
        name=name,
        unit=unit,
        quantity=quantity,
        axis=axis,
        sensor=sensor,
        n_samples=n_samples,
        dtype=str(np.dtype(dtype)),
        fs_hz=fs_hz,
    )


def time_column(
    *,
    index: int,
    key: str,
    name: str | None,
    unit: str | None,
    first: float,
    last: float,
    n_samples: int | None,
    dtype: Any,
    factor: float = 1.0,
    resolution: float | None = None,
) -> tuple[TimeAxis, RawChannel]:
    """The :class:`TimeAxis` and the raw channel of a time column at raw index ``index``, from its first and
    last stored values (``factor`` converts them to seconds). ``resolution`` (stored units) defaults to the
    float spacing at the larger end, or 1 for an integer column."""
    kind = np.dtype(dtype)
    if resolution is None:
        resolution = (
            float(np.spacing(np.asarray(max(abs(first), abs(last)), dtype=kind))) if kind.kind == "f" else 1.0
        )
    axis = TimeAxis(
        index=index,
        first_s=first * factor,
        last_s=last * factor,
        resolution_s=resolution * factor,
        factor=factor,
    )
    raw = RawChannel(
        key=key, name=name, unit=unit, quantity="time", n_samples=n_samples, dtype=str(kind), is_time=True
    )
    return axis, raw


@dataclass(frozen=True)
class RawLayout:
    """What a reader found: the input of :func:`resolve_layout`."""

    file: str
    format: str
    raw_channels: tuple[RawChannel, ...]
    source: BlockSource
    n_samples: int | None = None
    fs_hz: float | None = None
    fs_origin: str = ""
    t0_s: float | None = None
    time: TimeAxis | None = None
    metadata: Mapping[str, MetadataValue] = field(default_factory=dict)
    position_hint: Callable[[int], str] | None = None
    channel_infos: tuple[ChannelInfo, ...] | None = None
    """Set by the canonical reader only: channels already resolved (data already in SI)."""
    start_time: datetime | None = None
    """Absolute time of the first sample (timezone-aware, UTC) when the file states it: UFF id3 / the
    record's date, TDMS ``wf_start_time`` / ``NI_ExpStartTimeStamp``, an HDF5 or MAT attribute, a CSV
    comment line ``# start_time = <ISO 8601>``. None when the file does not say."""
    time_axis_of: Callable[[int, float], TimeAxis] | None = field(default=None, compare=False)
    """The :class:`TimeAxis` of raw channel ``index`` read as time with ``factor`` (to seconds), for a column
    the user maps as time: readers of text give the resolution of the printed values (CSV); None reads the
    first and last values through :attr:`source` (resolution: the float spacing)."""


@dataclass(frozen=True)
class ReadPlan:
    """How :meth:`RecordingData.iter_blocks` reads the raw rows: which, their SI factors, the time axis."""

    rows: tuple[int, ...]
    factors: tuple[float, ...]
    time_row: int | None
    time_first_s: float
    time_dt_s: float
    time_tolerance_s: float
    time_resolution_s: float
    time_factor: float
    dtype: str


@dataclass(frozen=True)
class RecordingData:
    """A validated recording: channel descriptions, sample rate, start time, length, metadata, and
    streaming access to the samples in SI units.

    Attributes
    ----------
    channels : one :class:`ChannelInfo` per stored channel, in storage order.
    fs_hz : sample rate [Hz].
    t0_s : time of the first sample [s].
    n_samples : samples per channel.
    metadata : source format (``format`` and ``source_format``), file name, vendor header fields (UFF
        id lines, dates, TDMS properties …), where the sample rate came from (``fs_origin``).
    start_time : absolute time of the first sample (UTC, timezone-aware) if the file states it.
    """

    channels: tuple[ChannelInfo, ...]
    fs_hz: float
    t0_s: float
    n_samples: int
    metadata: dict[str, MetadataValue]
    _source: BlockSource = field(repr=False, compare=False)
    _plan: ReadPlan = field(repr=False, compare=False)
    _file: str = field(default="", repr=False, compare=False)
    _position_hint: Callable[[int], str] | None = field(default=None, repr=False, compare=False)
    start_time: datetime | None = None

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.channels)

    @property
    def n_channels(self) -> int:
        return len(self.channels)

    @property
    def duration_s(self) -> float:
        return self.n_samples / self.fs_hz

    @property
    def dtype(self) -> np.dtype[Any]:
        """float32 when every source channel is float32 and needs no scaling, else float64."""
        return np.dtype(self._plan.dtype)

    def channel_index(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            raise KeyError(f"no channel {name!r}; channels are {', '.join(self.names)}") from None

    def select(self, names: Sequence[str]) -> RecordingData:
        """The same recording restricted to the channels ``names`` (in that order)."""
        idx = [self.channel_index(n) for n in names]
        if len(set(idx)) != len(idx):
            raise ValueError(f"channel names {list(names)} repeat a channel")
        plan = replace(
            self._plan,
            rows=tuple(self._plan.rows[i] for i in idx),
            factors=tuple(self._plan.factors[i] for i in idx),
        )
        return replace(self, channels=tuple(self.channels[i] for i in idx), _plan=plan)

    def iter_blocks(
        self, max_samples: int = DEFAULT_BLOCK_SAMPLES, *, start: int = 0, stop: int | None = None
    ) -> Iterator[NDArray[Any]]:
        """Yield ``(n_channels, b)`` arrays in SI, ``1 <= b <= max_samples``, for samples start … stop-1.

        Validates while streaming (see the module docstring); errors that need the full pass are raised
        after the last block.
        """
        if max_samples < 1:
            raise ValueError(f"max_samples={max_samples} must be at least 1")
        stop = self.n_samples if stop is None else stop
        if not 0 <= start <= stop <= self.n_samples:
            raise ValueError(
                f"start={start}, stop={stop} must satisfy 0 <= start <= stop <= {self.n_samples}"
            )
        plan = self._plan
        rows = plan.rows + ((plan.time_row,) if plan.time_row is not None else ())
        n_data = len(plan.rows)
        factors = np.asarray(plan.factors, dtype=np.float64)[:, None]
        scale = bool(np.any(factors != 1.0))
        out_dtype = np.dtype(plan.dtype)
        tracker = _FiniteTracker(self.names)
        time_check = _TimeCheck(plan, self._file, self._position_hint) if plan.time_row is not None else None
        position = start
        if stop == start:
            return
        for raw in self._source.iter_raw(rows, max_samples, start, stop):
            if raw.ndim != 2 or raw.shape[0] != len(rows) or not 1 <= raw.shape[1] <= max_samples:
                raise RuntimeError(f"block source returned a block of shape {raw.shape}")
            if position + raw.shape[1] > stop:
                raise IngestError(
                    "corrupt_file",
                    f"{self._file}: the file holds more samples than its header states ({self.n_samples})",
                    file=self._file,
                )
            if time_check is not None:
                time_check.check(np.asarray(raw[n_data], dtype=np.float64) * plan.time_factor, position)
            data = raw[:n_data]
            block = (
                (data * factors).astype(out_dtype, copy=False) if scale else data.astype(out_dtype, copy=True)
            )
            tracker.update(block, position)
            position += block.shape[1]
            yield block
        if position != stop:
            hint = self._hint(position)
            raise IngestError(
                "truncated_file",
                f"{self._file}: the file ends after {position} of {self.n_samples}"
                f" samples{hint}; upload the complete file",
                file=self._file,
            )
        if time_check is not None:
            time_check.finish()
        tracker.raise_if_any(self._file, self._position_hint)

    def _hint(self, sample: int) -> str:
        return f" ({self._position_hint(sample)})" if self._position_hint else ""

    def to_array(self, *, start: int = 0, stop: int | None = None) -> NDArray[Any]:
        """All samples (or a window) as one ``(n_channels, n)`` array in SI. For small files; large ones
        should use :meth:`iter_blocks`."""
        stop = self.n_samples if stop is None else stop
        out = np.empty((self.n_channels, max(0, stop - start)), dtype=self.dtype)
        pos = 0
        for block in self.iter_blocks(DEFAULT_BLOCK_SAMPLES, start=start, stop=stop):
            out[:, pos : pos + block.shape[1]] = block
            pos += block.shape[1]
        return out

    def validate(self, max_samples: int = DEFAULT_BLOCK_SAMPLES) -> None:
        """Run the full streaming validation without keeping the data; raises :class:`IngestError`."""
        for _ in self.iter_blocks(max_samples):
            pass


Recording = RecordingData
"""Alias: a reader's ``open`` returns a ``Recording``."""


class _FiniteTracker:
    """Counts NaN and ±Inf per channel and keeps the first positions, block by block."""

    KEEP = 3

    def __init__(self, names: Sequence[str]):
        self.names = list(names)
        self.nan_count = [0] * len(names)
        self.inf_count = [0] * len(names)
        self.nan_first: list[list[int]] = [[] for _ in names]
        self.inf_first: list[list[int]] = [[] for _ in names]

    def update(self, block: NDArray[Any], position: int) -> None:
        bad = ~np.isfinite(block)
        if not bad.any():
            return
        for row in np.flatnonzero(bad.any(axis=1)):
            values = block[row]
            nan_idx = np.flatnonzero(np.isnan(values))
            inf_idx = np.flatnonzero(np.isinf(values))
            self.nan_count[row] += nan_idx.size
            self.inf_count[row] += inf_idx.size
            need = self.KEEP - len(self.nan_first[row])
            self.nan_first[row].extend(int(i) + position for i in nan_idx[:need])
            need = self.KEEP - len(self.inf_first[row])
            self.inf_first[row].extend(int(i) + position for i in inf_idx[:need])

    def raise_if_any(self, file: str, hint: Callable[[int], str] | None) -> None:
        for kind, counts, firsts, code in (
            ("NaN", self.nan_count, self.nan_first, "nan_values"),
            ("infinite", self.inf_count, self.inf_first, "inf_values"),
        ):
            bad = [i for i, c in enumerate(counts) if c]
            if not bad:
                continue
            parts = []
            for i in bad:
                where = ", ".join(str(p) for p in firsts[i])
                plural = "s" if counts[i] > 1 else ""
                text = (
                    f"channel '{self.names[i]}' has {counts[i]} {kind} value{plural} "
                    f"(first at sample{plural} {where}"
                )
                if hint is not None:
                    text += "; " + ", ".join(hint(p) for p in firsts[i])
                parts.append(text + ")")
            raise IngestError(
                code,
                f"{file}: " + "; ".join(parts) + "; remove or interpolate them before uploading",
                file=file,
                channel=self.names[bad[0]],
            )


class _TimeCheck:
    def __init__(self, plan: ReadPlan, file: str, hint: Callable[[int], str] | None):
        self.plan = plan
        self.file = file
        self.hint = hint
        self.previous: float | None = None
        self.grid_error: IngestError | None = None
        self.reference_step: float | None = None
        self.pending: list[tuple[NDArray[np.float64], int, float]] = []

    def _where(self, sample: int) -> str:
        return f" ({self.hint(sample)})" if self.hint else ""

    def check(self, t: NDArray[np.float64], position: int) -> None:
        plan = self.plan
        if not np.all(np.isfinite(t)):
            k = position + int(np.flatnonzero(~np.isfinite(t))[0])
            raise IngestError(
                "non_uniform_time",
                f"{self.file}: the time column has a missing or non-finite value"
                f" at sample {k}{self._where(k)}; fill it or remove the row",
                file=self.file,
            )
        steps = np.diff(t, prepend=t[0] if self.previous is None else self.previous)
        if self.previous is None:
            steps = steps[1:]
            offset = 1
        else:
            offset = 0
        nonpos = np.flatnonzero(steps <= 0)
        if nonpos.size:
            k = position + int(nonpos[0]) + offset
            raise IngestError(
                "non_uniform_time",
                f"{self.file}: time does not increase at sample {k}{self._where(k)}"
                f" (t = {float(t[k - position]):.9g} s after"
                f" {float(t[k - position] - steps[nonpos[0]]):.9g} s);"
                " time stamps must be strictly increasing and uniformly spaced",
                file=self.file,
            )
        self._check_steps(steps, position + offset, t)
        k_idx = np.arange(position, position + t.size, dtype=np.float64)
        expected = plan.time_first_s + k_idx * plan.time_dt_s
        deviation = np.abs(t - expected)
        tolerance = plan.time_tolerance_s + 4.0 * np.spacing(np.maximum(np.abs(t), np.abs(expected)))
        over = np.flatnonzero(deviation > tolerance)
        if over.size and self.grid_error is None:
            # deferred to the end of the pass: a gap further on shifts the mean step and shows here as a
            # drift first; the step check above names the gap itself when the stream reaches it
            i = int(over[0])
            k = position + i
            self.grid_error = IngestError(
                "non_uniform_time",
                f"{self.file}: the time column is not uniform: sample {k}{self._where(k)} is at t = "
                f"{float(t[i]):.9g} s, {deviation[i]:.3g} s away from the uniform grid t0 + k·dt (dt = "
                f"{plan.time_dt_s:.9g} s from the first and last time stamps, tolerance "
                f"{plan.time_tolerance_s:.3g}"
                f" s = {JITTER_RTOL:g}·dt plus the time stamps' resolution): the clock drifts or samples are "
                "missing; resample the data to a uniform rate or split the record at the gap",
                file=self.file,
            )
        self.previous = float(t[-1])

    REFERENCE_STEPS = 64

    def _check_steps(self, steps: NDArray[np.float64], first: int, t: NDArray[np.float64]) -> None:
        """Each step must lie within (jitter + the resolution of two rounded values) of the typical step
        (median of the first 64): names a missing or repeated sample where it happens, even when it shifts
        the mean step of a short record."""
        if steps.size == 0:
            return
        magnitude = max(abs(float(t[0])), abs(float(t[-1])))
        if self.reference_step is None:
            self.pending.append((steps, first, magnitude))
            if sum(p[0].size for p in self.pending) < self.REFERENCE_STEPS:
                return
            self._settle()
            return
        self._compare(steps, first, magnitude)

    def _settle(self) -> None:
        if not self.pending:
            return
        self.reference_step = float(np.median(np.concatenate([p[0] for p in self.pending])))
        pending, self.pending = self.pending, []
        for steps, first, magnitude in pending:
            self._compare(steps, first, magnitude)

    def _compare(self, steps: NDArray[np.float64], first: int, magnitude: float) -> None:
        plan = self.plan
        assert self.reference_step is not None
        step_tol = (
            JITTER_RTOL * plan.time_dt_s + 2.0 * plan.time_resolution_s + 4.0 * float(np.spacing(magnitude))
        )
        bad = np.flatnonzero(np.abs(steps - self.reference_step) > step_tol)
        if bad.size:
            i = int(bad[0])
            k = first + i
            raise IngestError(
                "non_uniform_time",
                f"{self.file}: the time column is not uniform: the step before sample {k}{self._where(k)} is "
                f"{float(steps[i]):.9g} s while the typical step is {self.reference_step:.9g} s (tolerance "
                f"{step_tol:.3g} s): a sample is missing or repeated there; resample the data to a uniform "
                "rate or split the record at the gap",
                file=self.file,
            )

    def finish(self) -> None:
        self._settle()
        if self.grid_error is not None:
            raise self.grid_error
