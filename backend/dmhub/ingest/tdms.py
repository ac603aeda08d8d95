"""NI TDMS → :class:`~dmhub.ingest.base.RecordingData` (npTDMS, streaming mode).

* Raw channels: every channel of every group (key ``group/channel``). The name is the channel name,
  or ``group/channel`` when the same channel name occurs in several groups.
* Units from the ``unit_string`` property (DAQmx, LabVIEW waveforms), also ``NI_UnitDescription``/``unit``,
  passed on as written (``Volts``, ``°C``, ``m/s^2`` …; only surrounding blanks are dropped): the unit
  table decides, and a unit it does not know is the mapping-fixable ``unknown_unit`` naming the channel.
* Sample rate and relative start from the waveform properties ``wf_increment`` (dt, s) and
  ``wf_start_offset`` (s); channels of one recording must share them. The file/group properties go to
  the metadata.
* Absolute start time (:attr:`RawLayout.start_time`, UTC): the first data channel's ``wf_start_time``,
  else ``NI_ExpStartTimeStamp`` of that channel, its group or the file; ``wf_start_time`` =
  1904-01-01 00:00:00 (the TDMS epoch: LabVIEW's "relative time") counts as not set.
  ``tdms.start_time_origin`` says which property it came from.
* A channel with unit ``s`` named ``time`` is a time column.
* Truncated files: before anything else the segment chain is walked (28-byte lead-ins only) and a
  segment running past the end of the file is ``truncated_file`` (npTDMS would silently read a short
  last chunk).
* Streaming: samples are read with ``channel.read_data(offset, length)`` per block.
"""

from __future__ import annotations

import builtins
import os
import struct
from collections.abc import Iterator, Mapping, Sequence
from datetime import UTC, datetime
from typing import Any

import numpy as np
from nptdms import TdmsFile
from numpy.typing import NDArray

from .base import IngestError, MetadataValue, RawChannel, RawLayout, TimeAxis, named_channel, time_column
from .naming import looks_like_time
from .resolve import reader_open
from .safety import IngestLimits, check_decoded, check_file, resolve_limits
from .start_time import from_datetime64
from .units import lookup_unit

_LEAD_IN = struct.Struct("<4sI")
_TOC_BIG_ENDIAN = 1 << 6
_INCOMPLETE = 0xFFFFFFFFFFFFFFFF


def _display(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


def check_segments(path: str | os.PathLike[str], file: str) -> int:
    """Walk the TDMS segment chain; return the number of segments or raise truncated/corrupt."""
    size = os.path.getsize(path)
    pos = 0
    count = 0
    with builtins.open(path, "rb") as fh:
        while pos < size:
            fh.seek(pos)
            lead = fh.read(28)
            if len(lead) < 28:
                raise IngestError(
                    "truncated_file",
                    f"{file}: the TDMS file ends inside a segment header (byte {pos});"
                    " upload the complete file",
                    file=file,
                )
            tag, toc = _LEAD_IN.unpack_from(lead)
            if tag != b"TDSm":
                raise IngestError(
                    "corrupt_file",
                    f"{file}: no TDMS segment tag at byte {pos}; the file is damaged",
                    file=file,
                )
            endian = ">" if toc & _TOC_BIG_ENDIAN else "<"
            version, next_offset, _raw = struct.unpack_from(endian + "IQQ", lead, 8)
            if version not in (4712, 4713):
                raise IngestError(
                    "corrupt_file",
                    f"{file}: TDMS segment at byte {pos} has version {version} "
                    "(expected 4712 or 4713); the file is damaged",
                    file=file,
                )
            if next_offset == _INCOMPLETE:
                raise IngestError(
                    "truncated_file",
                    f"{file}: the last TDMS segment was never completed (the writer "
                    "stopped while recording); upload a complete file",
                    file=file,
                )
            end = pos + 28 + next_offset
            if end > size:
                raise IngestError(
                    "truncated_file",
                    f"{file}: TDMS segment {count + 1} needs {end:,} bytes but the "
                    f"file has {size:,}; the file is truncated, upload the complete file",
                    file=file,
                )
            count += 1
            pos = end
    return count


def _props(obj: Any) -> dict[str, Any]:
    return dict(obj.properties)


def _meta_value(value: Any) -> MetadataValue:
    if isinstance(value, bool | np.bool_):
        return int(value)
    if isinstance(value, int | np.integer):
        return int(value)
    if isinstance(value, float | np.floating):
        return float(value)
    return str(value)[:200]


class _TdmsSource:
    def __init__(self, path: str | os.PathLike[str], file: str, keys: Sequence[tuple[str, str]]):
        self.path = path
        self.file = file
        self.keys = list(keys)

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]:
        with TdmsFile.open(self.path) as f:
            chans = [f[self.keys[r][0]][self.keys[r][1]] for r in rows]
            dtype = np.result_type(*[np.dtype(c.dtype) for c in chans], np.float32)
            for s in range(start, stop, max_samples):
                e = min(stop, s + max_samples)
                block = np.empty((len(rows), e - s), dtype=dtype)
                for i, chan in enumerate(chans):
                    try:
                        values = chan.read_data(offset=s, length=e - s)
                    except Exception as exc:  # npTDMS raises ValueError/struct.error/OSError on damaged data
                        raise IngestError(
                            "corrupt_file",
                            f"{self.file}: channel '{self.keys[rows[i]][1]}' cannot be read "
                            f"({type(exc).__name__}: {exc}); the file is damaged",
                            file=self.file,
                        ) from None
                    if values.shape[0] != e - s:
                        raise IngestError(
                            "truncated_file",
                            f"{self.file}: channel '{self.keys[rows[i]][1]}' ends "
                            f"after {s + values.shape[0]} samples",
                            file=self.file,
                        )
                    block[i] = values
                yield block


def probe(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    limits: IngestLimits | None = None,
) -> RawLayout:
    """Raw channels of a TDMS file, after the segment check and :func:`check_declared_sizes`."""
    file = _display(path, filename)
    file_bytes = check_file(path, max_bytes=max_bytes, file=file)
    limits = resolve_limits(limits, max_bytes=max_bytes)
    check_segments(path, file)
    try:
        f = TdmsFile.open(path)
    except Exception as exc:  # npTDMS raises ValueError/struct.error/KeyError on damaged metadata
        raise IngestError(
            "corrupt_file",
            f"{file}: the TDMS metadata cannot be read ({type(exc).__name__}: {exc})",
            file=file,
        ) from None
    with f:
        metadata: dict[str, MetadataValue] = {}
        for key, value in list(_props(f).items())[:50]:
            metadata[f"tdms.{key}"] = _meta_value(value)
        entries: list[tuple[str, str, Any]] = []
        for group in f.groups():
            for key, value in list(_props(group).items())[:20]:
                metadata[f"tdms.{group.name}.{key}"] = _meta_value(value)
            for chan in group.channels():
                entries.append((group.name, chan.name, chan))
        if not entries:
            raise IngestError("no_channels", f"{file}: the TDMS file has no channels", file=file)
        check_declared_sizes(entries, file, file_bytes, limits)
        names = [c for _, c, _ in entries]
        raws: list[RawChannel] = []
        keys: list[tuple[str, str]] = []
        time: TimeAxis | None = None
        t0: float | None = None
        start_time: datetime | None = None
        start_origin = ""
        for group_name, chan_name, chan in entries:
            props = _props(chan)
            dtype = np.dtype(chan.dtype) if chan.dtype is not None else np.dtype("float64")
            if dtype.kind not in "fiu":
                metadata[f"tdms.skipped.{group_name}/{chan_name}"] = f"dtype {dtype}"
                continue
            unit_value = props.get("unit_string") or props.get("NI_UnitDescription") or props.get("unit")
            unit = str(unit_value).strip() if unit_value not in (None, "") else None
            name = chan_name if names.count(chan_name) == 1 else f"{group_name}/{chan_name}"
            n = len(chan)
            inc = props.get("wf_increment")
            fs = 1.0 / float(inc) if inc not in (None, 0, 0.0) else None
            if "wf_start_offset" in props and t0 is None:
                t0 = float(props["wf_start_offset"])
            if "wf_start_time" in props:
                metadata.setdefault("tdms.wf_start_time", str(props["wf_start_time"]))
            if start_time is None and not looks_like_time(name, unit):
                start_time, start_origin = _start_time(f, group_name, props)
            key = f"{group_name}/{chan_name}"
            if time is None and unit is not None and looks_like_time(name, unit) and n > 0:
                info = lookup_unit(unit)
                factor = info.factor if info is not None else 1.0
                ends = chan.read_data(offset=0, length=1), chan.read_data(offset=n - 1, length=1)
                time, raw = time_column(
                    index=len(raws),
                    key=key,
                    name=name,
                    unit=unit,
                    first=float(ends[0][0]),
                    last=float(ends[1][0]),
                    n_samples=n,
                    dtype=dtype,
                    factor=factor,
                )
                raws.append(raw)
                keys.append((group_name, chan_name))
                continue
            raws.append(
                named_channel(
                    key=key, name=name, unit=unit, n_samples=n, dtype=dtype, fs_hz=fs, hint=chan_name
                )
            )
            keys.append((group_name, chan_name))
    if start_time is not None:
        metadata["tdms.start_time_origin"] = start_origin
    return RawLayout(
        file=file,
        format="tdms",
        raw_channels=tuple(raws),
        source=_TdmsSource(path, file, keys),
        n_samples=None,
        fs_hz=None,
        fs_origin="the wf_increment property",
        t0_s=t0,
        time=time,
        metadata=metadata,
        start_time=start_time,
    )


_TDMS_EPOCH = datetime(1904, 1, 1, tzinfo=UTC)


def _start_time(f: Any, group_name: str, props: Mapping[str, Any]) -> tuple[datetime | None, str]:
    """The absolute start of a channel: its ``wf_start_time``, else ``NI_ExpStartTimeStamp`` of the
    channel, its group or the file (npTDMS gives TDMS timestamps as UTC ``datetime64``). A
    ``wf_start_time`` at the TDMS epoch 1904-01-01 00:00:00 means "relative time, not set" (LabVIEW
    writes it so for relative waveforms) and is passed over."""
    candidates = (
        ("wf_start_time", props.get("wf_start_time")),
        ("NI_ExpStartTimeStamp", props.get("NI_ExpStartTimeStamp")),
        (f"group {group_name!r} NI_ExpStartTimeStamp", _props(f[group_name]).get("NI_ExpStartTimeStamp")),
        ("file NI_ExpStartTimeStamp", _props(f).get("NI_ExpStartTimeStamp")),
    )
    for origin, value in candidates:
        if value is None:
            continue
        converted = from_datetime64(value) if isinstance(value, np.datetime64) else None
        if converted is None and isinstance(value, datetime):
            converted = value if value.tzinfo else value.replace(tzinfo=UTC)
        if converted is not None and converted != _TDMS_EPOCH:
            return converted.astimezone(UTC), origin
    return None, ""


open = reader_open(probe, "a TDMS file")


def check_declared_sizes(
    entries: Sequence[tuple[str, str, Any]], file: str, file_bytes: int, limits: IngestLimits
) -> None:
    """At most ``max_variables`` channels (``too_large``), and the values npTDMS counts for the
    numeric channels (from the segments' declared raw data, which :func:`check_segments` has bounded
    by the file size) × itemsize against ``max_data_bytes`` and the file's decoded budget."""
    if len(entries) > limits.max_variables:
        raise IngestError(
            "too_large",
            f"{file}: the TDMS file has {len(entries):,} channels, more than the limit of "
            f"{limits.max_variables:,}",
            file=file,
        )
    total = 0
    for _, _, chan in entries:
        dtype = np.dtype(chan.dtype) if chan.dtype is not None else None
        if dtype is not None and dtype.kind in "fiu":
            total += len(chan) * dtype.itemsize
    check_decoded(file, f"the {len(entries)} channels together", total, file_bytes, limits)
