"""HDF5 → :class:`~dmhub.ingest.base.RecordingData`: the canonical layout and other layouts.

**Canonical layout** (``dmhub.recording`` version 1; what :mod:`dmhub.ingest.canonical` writes and the
blob store keeps)::

    /                     attrs: dmhub_format = "dmhub.recording", format_version = 1,
                                 fs_hz (float64), t0_s (float64), n_samples (int64),
                                 metadata_json (JSON object of str/float/int)
    /data                 float32 or float64, shape (n_channels, n_samples), values in SI units;
                          one chunk (n_channels, n_samples) up to 16 MiB, else chunks of
                          (n_channels, 65536) samples (fewer if that exceeds 4 MiB); raw data of
                          64 KiB or more starts on a 4096-byte boundary
    /data attrs           channel_names, quantities, units (as in the source file), si_units,
                          sensors, axes, raw_keys (UTF-8 string arrays, "" = none), scale_to_si (float64
                          array: the factor that was applied to the source values)

**Other layouts**: every numeric 1-D dataset is a raw channel (key = its path), every numeric 2-D
dataset gives one raw channel per row or column (the shorter dimension is the channel axis; key
``/path[i]``). Names come from a ``name`` attribute (1-D) or ``channel_names``/``names`` (2-D), else
the dataset's base name; units from ``unit``/``units``/``unit_string``; the sample rate from
``fs``/``fs_hz``/``sample_rate``/``sampling_rate`` (or ``dt``/``wf_increment`` as its inverse) on the
dataset or any parent group; a 1-D dataset named ``t``/``time`` is the time column. What cannot be
inferred is asked for through a :class:`~dmhub.ingest.base.ChannelMapping` (keys = the paths above)
plus ``fs_hz``.

Refused as ``unsafe_file``: external links, datasets stored in external raw files, virtual datasets —
an uploaded file must not make the server read other files.

Samples are read in slices of at most ``max_samples`` per channel, so memory stays at one block.

**Limits** (:class:`~dmhub.ingest.safety.IngestLimits`, checked on the declared shapes and the storage
HDF5 reports before any sample is read): at most ``max_variables`` objects; per channel dataset a chunk
of at most ``max_chunk_bytes``, and decoded bytes at most ``max_expansion`` × the bytes it stores
(``dsid.get_storage_size()``) unless below ``expansion_floor_bytes`` — a dataset of unwritten chunks
(read back as its fill value) or gzip of zeros is ``decompression_bomb``; all channel datasets together
at most ``max_chunks`` chunks and the file's decoded budget (``too_large`` / ``decompression_bomb``).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime
from typing import Any

import h5py
import numpy as np
from numpy.typing import NDArray

from .base import (
    ChannelInfo,
    IngestError,
    MetadataValue,
    RawChannel,
    RawLayout,
    TimeAxis,
    named_channel,
    time_column,
)
from .naming import looks_like_time
from .resolve import reader_open
from .safety import IngestLimits, check_decoded, check_file, resolve_limits, too_large_data
from .units import lookup_unit

CANONICAL_FORMAT = "dmhub.recording"
CANONICAL_VERSION = 1
MAX_RAW_CHANNELS = 4096
_FS_ATTRS = (
    "fs_hz",
    "fs",
    "sample_rate",
    "sampling_rate",
    "SampleRate",
    "samplerate",
    "sampling_frequency",
    "Fs",
)
_DT_ATTRS = ("dt", "wf_increment", "sample_interval", "dt_s")
_T0_ATTRS = ("t0_s", "t0", "wf_start_offset", "start_time_s")
_UNIT_ATTRS = ("unit", "units", "unit_string", "Unit", "Units")
_NAME_ATTRS = ("channel_names", "names", "channels")


def _display(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


def open_h5(path: str | os.PathLike[str], file: str) -> h5py.File:
    """Open read-only, turning HDF5 library errors into ``truncated_file`` / ``corrupt_file``."""
    try:
        return h5py.File(path, "r")
    except OSError as exc:
        text = str(exc)
        if "truncated" in text:
            raise IngestError(
                "truncated_file",
                f"{file}: the HDF5 file is truncated ({text.split('(')[-1].rstrip(')')});"
                " upload the complete file",
                file=file,
            ) from None
        raise IngestError(
            "corrupt_file",
            f"{file}: the HDF5 file cannot be opened ({text}); check that the upload is"
            " complete and the file is HDF5",
            file=file,
        ) from None


@contextmanager
def _read_errors(file: str, dataset: str) -> Iterator[None]:
    """HDF5 read failures (a missing compression filter, damaged chunks) as ``corrupt_file``."""
    try:
        yield
    except MemoryError:
        raise IngestError(
            "too_large",
            f"{file}: dataset '{dataset}' does not fit in the server's memory; split the record",
            file=file,
        ) from None
    except OSError as exc:
        raise IngestError(
            "corrupt_file",
            f"{file}: dataset '{dataset}' cannot be read ({exc}); it may use a compression filter that is "
            "not available here (use gzip or none) or be damaged",
            file=file,
        ) from None


def _text(value: Any) -> str:
    if isinstance(value, bytes):
        return value.decode("utf-8", errors="replace")
    if isinstance(value, np.ndarray) and value.shape == ():
        return _text(value[()])
    return str(value)


def _texts(value: Any, n: int) -> list[str] | None:
    if value is None:
        return None
    if isinstance(value, str | bytes):
        return [_text(value)] * n
    arr = np.asarray(value)
    if arr.ndim == 0:
        return [_text(arr[()])] * n
    items = [_text(v) for v in arr.ravel()]
    return items if len(items) == n else None


def _attr(obj: h5py.HLObject, names: Sequence[str]) -> Any:
    for name in names:
        if name in obj.attrs:
            return obj.attrs[name]
    return None


_START_ATTRS = ("start_time_utc", "start_time", "t0_utc", "datetime")


def _start_time_attrs(
    f: h5py.File, datasets: Sequence[tuple[str, h5py.Dataset]], metadata: dict[str, MetadataValue]
) -> datetime | None:
    """The absolute start time (UTC) from an attribute ``start_time_utc``/``start_time``/``t0_utc``/
    ``datetime`` of the root, else of the first channel dataset: ISO 8601 text (no zone = UTC, noted as
    ``hdf5.start_time_zone``) or a POSIX time (1980–2100). Other values are noted, not refused."""
    from .start_time import parse_start_time  # here: the rest of this module is the bombs work's

    for owner, obj in (("/", f), *((name, ds) for name, ds in datasets[:1])):
        for key in _START_ATTRS:
            if key not in obj.attrs:
                continue
            parsed = parse_start_time(obj.attrs[key], numbers="posix")
            if parsed is None:
                metadata["hdf5.start_time_note"] = (
                    f"attribute {key!r} of {owner} is neither ISO 8601 text nor a POSIX time; no start time"
                )
                continue
            if parsed[1]:
                metadata["hdf5.start_time_zone"] = parsed[1]
            return parsed[0]
    return None


def _number(value: Any) -> float | None:
    if value is None:
        return None
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        return None
    return float(arr.ravel()[0]) if arr.size == 1 else None


def check_links(f: h5py.File, file: str, limits: IngestLimits | None = None) -> None:
    """Refuse external links, external raw storage and virtual datasets (``unsafe_file``), and more
    than ``limits.max_variables`` links (``too_large``, counted while visiting: stops at the limit)."""
    problems: list[str] = []
    max_objects = (limits or IngestLimits.default()).max_variables
    count = 0

    def visit(name: str, link: Any) -> bool | None:
        nonlocal count
        count += 1
        if count > max_objects:
            return True  # stops the visit
        if isinstance(link, h5py.ExternalLink):
            problems.append(f"'/{name}' is an external link to {link.filename!r}")
        return None

    f.visititems_links(visit)
    if count > max_objects:
        raise IngestError(
            "too_large",
            f"{file}: the HDF5 file holds more than the limit of {max_objects:,} groups and datasets; "
            "store the recording in fewer, larger datasets",
            file=file,
        )
    if problems:
        raise IngestError(
            "unsafe_file",
            f"{file}: {problems[0]}; external links are refused — copy the data into the file",
            file=file,
        )

    def visit_ds(name: str, obj: Any) -> None:
        if isinstance(obj, h5py.Dataset):
            if obj.external:
                problems.append(f"dataset '/{name}' stores its data in external file(s)")
            elif obj.is_virtual:
                problems.append(f"dataset '/{name}' is a virtual dataset")

    f.visititems(visit_ds)
    if problems:
        raise IngestError(
            "unsafe_file",
            f"{file}: {problems[0]}; such datasets are refused — store the data in the file itself",
            file=file,
        )


def dataset_decoded_bytes(
    ds: h5py.Dataset, name: str, file: str, file_bytes: int, limits: IngestLimits
) -> tuple[int, int]:
    """Check one dataset's declared size against its storage; return (decoded bytes, chunk count).

    Refused before any read: a chunk larger than ``max_chunk_bytes`` or more than ``max_data_bytes``
    (``too_large``); more decoded bytes than the file's budget, or than ``max_expansion`` × the bytes
    the dataset stores (``decompression_bomb``: unwritten chunks read as the fill value, gzip of
    zeros) — naming the dataset, its written chunks and the limit.
    """
    shape = tuple(int(v) for v in ds.shape)
    itemsize = int(ds.dtype.itemsize)
    decoded = math.prod(shape) * itemsize
    what = f"dataset '{name}' ({' × '.join(str(v) for v in shape)} {ds.dtype})"
    n_chunks = 1
    if ds.chunks is not None:
        chunk_bytes = math.prod(int(c) for c in ds.chunks) * itemsize
        if chunk_bytes > limits.max_chunk_bytes:
            raise IngestError(
                "too_large",
                f"{file}: {what} has chunks of {chunk_bytes:,} bytes, more than the limit of "
                f"{limits.max_chunk_bytes:,} bytes per chunk; write it with smaller chunks",
                file=file,
                channel=name,
            )
        n_chunks = math.prod(-(-n // int(c)) for n, c in zip(shape, ds.chunks, strict=True))
    if decoded > limits.max_data_bytes:
        raise too_large_data(file, what, decoded, limits, name)
    stored = int(ds.id.get_storage_size())
    if decoded > limits.expansion_floor_bytes and decoded > limits.max_expansion * stored:
        if ds.chunks is not None:
            written = int(ds.id.get_num_chunks())
            what += (
                f" has only {written:,} of its {n_chunks:,} chunks written ({stored:,} bytes stored; "
                "the rest would read as the fill value)"
                if written < n_chunks
                else f" is compressed {decoded / max(stored, 1):,.0f}:1 ({stored:,} bytes stored)"
            )
        else:
            what += f" has {stored:,} bytes of storage allocated (its samples are the fill value)"
        what += f", more than the limit of {limits.max_expansion:g}× expansion"
        raise IngestError(
            "decompression_bomb",
            f"{file}: {what}; the file is refused before decoding it. Export the data again with the "
            "vendor software (a genuine measurement is stored in full and does not compress that well)",
            file=file,
            channel=name,
        )
    return decoded, n_chunks


def check_datasets(
    datasets: Sequence[tuple[str, h5py.Dataset]], file: str, file_bytes: int, limits: IngestLimits
) -> None:
    """:func:`dataset_decoded_bytes` for each dataset, then their sum against the file's decoded
    budget and their chunk count against ``max_chunks``."""
    total = 0
    chunks = 0
    for name, ds in datasets:
        decoded, n_chunks = dataset_decoded_bytes(ds, name, file, file_bytes, limits)
        total += decoded
        chunks += n_chunks
    if chunks > limits.max_chunks:
        raise IngestError(
            "too_large",
            f"{file}: the {len(datasets)} channel dataset(s) have {chunks:,} chunks together, more than "
            f"the limit of {limits.max_chunks:,}; write them with larger chunks",
            file=file,
        )
    check_decoded(file, f"the {len(datasets)} channel dataset(s) together", total, file_bytes, limits)


# ----------------------------------------------------------------------------------------------------
# canonical


class _CanonicalSource:
    def __init__(self, path: str | os.PathLike[str], file: str):
        self.path = path
        self.file = file

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]:
        with open_h5(self.path, self.file) as f:
            ds = f["data"]
            all_rows = list(rows) == list(range(ds.shape[0]))
            for s in range(start, stop, max_samples):
                e = min(stop, s + max_samples)
                with _read_errors(self.file, "/data"):
                    block = ds[:, s:e]
                yield block if all_rows else block[list(rows)]


def is_canonical(f: h5py.File) -> bool:
    return _text(f.attrs.get("dmhub_format", "")) == CANONICAL_FORMAT


def _probe_canonical(
    path: str | os.PathLike[str], f: h5py.File, file: str, file_bytes: int, limits: IngestLimits
) -> RawLayout:
    def corrupt(why: str) -> IngestError:
        return IngestError("corrupt_file", f"{file}: canonical recording is inconsistent: {why}", file=file)

    version = int(np.asarray(f.attrs.get("format_version", -1)).ravel()[0])
    if version != CANONICAL_VERSION:
        raise IngestError(
            "unsupported_format",
            f"{file}: canonical recording format version {version} is not "
            f"supported (this software reads version {CANONICAL_VERSION})",
            file=file,
        )
    if "data" not in f or not isinstance(f["data"], h5py.Dataset) or f["data"].ndim != 2:
        raise corrupt("no 2-D /data dataset")
    ds = f["data"]
    n_ch, n = (int(v) for v in ds.shape)
    if ds.dtype not in (np.dtype("float32"), np.dtype("float64")):
        raise corrupt(f"/data has dtype {ds.dtype}, expected float32 or float64")
    check_datasets([("/data", ds)], file, file_bytes, limits)
    try:
        fs = float(f.attrs["fs_hz"])
        t0 = float(f.attrs["t0_s"])
        n_attr = int(f.attrs["n_samples"])
        metadata = json.loads(_text(f.attrs.get("metadata_json", "{}")))
        start_text = f.attrs.get("start_time_utc")
        start_time = datetime.fromisoformat(_text(start_text)) if start_text is not None else None
    except (KeyError, ValueError, TypeError) as exc:
        raise corrupt(f"root attribute missing or unreadable ({exc})") from None
    if n_attr != n:
        raise corrupt(f"n_samples attribute is {n_attr} but /data has {n} samples")
    fields = {}
    for name in ("channel_names", "quantities", "units", "si_units", "sensors", "axes", "raw_keys"):
        values = _texts(ds.attrs.get(name), n_ch)
        if values is None:
            raise corrupt(f"/data attribute {name!r} is missing or does not have {n_ch} entries")
        fields[name] = values
    scale = np.asarray(ds.attrs.get("scale_to_si", []), dtype=np.float64)
    if scale.shape != (n_ch,):
        raise corrupt("/data attribute 'scale_to_si' does not have one entry per channel")
    infos = tuple(
        ChannelInfo(
            name=fields["channel_names"][i],
            quantity=fields["quantities"][i],
            unit=fields["units"][i],
            si_unit=fields["si_units"][i],
            scale_to_si=float(scale[i]),
            sensor=fields["sensors"][i] or None,
            axis=fields["axes"][i] or None,
            raw=fields["raw_keys"][i] or None,
        )
        for i in range(n_ch)
    )
    raws = tuple(
        RawChannel(
            key=info.name,
            name=info.name,
            unit=info.si_unit,
            quantity=info.quantity,
            axis=info.axis,
            sensor=info.sensor,
            n_samples=n,
            dtype=str(ds.dtype),
        )
        for info in infos
    )
    meta: dict[str, MetadataValue] = {
        str(k): v for k, v in metadata.items() if isinstance(v, str | int | float)
    }
    return RawLayout(
        file=file,
        format=str(meta.get("format", "hdf5")),
        raw_channels=raws,
        source=_CanonicalSource(path, file),
        n_samples=n,
        fs_hz=fs,
        fs_origin=str(meta.get("fs_origin", "canonical file")),
        t0_s=t0,
        metadata=meta,
        channel_infos=infos,
        start_time=start_time,
    )


# ----------------------------------------------------------------------------------------------------
# other layouts


@dataclass(frozen=True)
class _Column:
    path: str
    index: int | None  # row (channel-major) or column (sample-major) of a 2-D dataset
    sample_major: bool  # 2-D dataset stored (n_samples, n_channels)


class _GenericSource:
    def __init__(self, path: str | os.PathLike[str], file: str, columns: Sequence[_Column]):
        self.path = path
        self.file = file
        self.columns = list(columns)

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]:
        with open_h5(self.path, self.file) as f:
            datasets = {c.path: f[c.path] for c in (self.columns[r] for r in rows)}
            dtype = np.result_type(*[d.dtype for d in datasets.values()], np.float32)
            for s in range(start, stop, max_samples):
                e = min(stop, s + max_samples)
                cache: dict[str, NDArray[Any]] = {}
                block = np.empty((len(rows), e - s), dtype=dtype)
                for i, r in enumerate(rows):
                    col = self.columns[r]
                    ds = datasets[col.path]
                    with _read_errors(self.file, col.path):
                        if col.index is None:
                            block[i] = ds[s:e]
                        elif col.sample_major:
                            if col.path not in cache:
                                cache[col.path] = ds[s:e, :]
                            block[i] = cache[col.path][:, col.index]
                        else:
                            block[i] = ds[col.index, s:e]
                yield block


def _inherited(obj: h5py.HLObject, names: Sequence[str]) -> Any:
    node: Any = obj
    while True:
        value = _attr(node, names)
        if value is not None:
            return value
        if node.name == "/":
            return None
        node = node.parent


def _channel_fs(obj: h5py.HLObject) -> float | None:
    fs = _number(_inherited(obj, _FS_ATTRS))
    if fs is not None:
        return fs
    dt = _number(_inherited(obj, _DT_ATTRS))
    return 1.0 / dt if dt else None


def _probe_generic(
    path: str | os.PathLike[str], f: h5py.File, file: str, fmt: str, file_bytes: int, limits: IngestLimits
) -> RawLayout:
    datasets: list[tuple[str, h5py.Dataset]] = []
    complex_seen: list[str] = []

    def visit(name: str, obj: Any) -> None:
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind in "fiu" and obj.ndim in (1, 2) and obj.size > 0:
            datasets.append(("/" + name, obj))
        elif isinstance(obj, h5py.Dataset) and obj.dtype.kind == "c":
            complex_seen.append("/" + name)

    f.visititems(visit)
    if not datasets:
        if complex_seen:
            raise IngestError(
                "not_time_data",
                f"{file}: the file holds only complex datasets ({complex_seen[0]} …), "
                "i.e. spectra or FRFs, not time series",
                file=file,
            )
        raise IngestError(
            "no_channels", f"{file}: the HDF5 file has no numeric 1-D or 2-D dataset", file=file
        )
    check_datasets(datasets, file, file_bytes, limits)

    raws: list[RawChannel] = []
    columns: list[_Column] = []
    time: TimeAxis | None = None
    for path_name, ds in datasets:
        fs = _channel_fs(ds)
        base = path_name.rsplit("/", 1)[-1]
        if ds.ndim == 1:
            unit_attr = _attr(ds, _UNIT_ATTRS)
            unit = _text(unit_attr) if unit_attr is not None else None
            name_attr = _attr(ds, ("name",))
            name = _text(name_attr) if name_attr is not None else base
            n = int(ds.shape[0])
            if time is None and looks_like_time(name, unit):
                first = float(ds[0])
                last = float(ds[-1])
                info = lookup_unit(unit or "s")
                time, raw = time_column(
                    index=len(raws),
                    key=path_name,
                    name=name,
                    unit=unit or "s",
                    first=first,
                    last=last,
                    n_samples=n,
                    dtype=ds.dtype,
                    factor=info.factor if info is not None and info.quantity == "time" else 1.0,
                    # the spacing of the stored type, integer columns included (as before)
                    resolution=float(np.spacing(np.asarray(max(abs(first), abs(last)), dtype=ds.dtype))),
                )
                raws.append(raw)
                columns.append(_Column(path_name, None, False))
                continue
            raws.append(
                named_channel(key=path_name, name=name, unit=unit, n_samples=n, dtype=ds.dtype, fs_hz=fs)
            )
            columns.append(_Column(path_name, None, False))
        else:
            sample_major = ds.shape[0] > ds.shape[1]
            n_ch = int(ds.shape[1] if sample_major else ds.shape[0])
            n = int(ds.shape[0] if sample_major else ds.shape[1])
            names = _texts(_attr(ds, _NAME_ATTRS), n_ch)
            units = _texts(_attr(ds, _UNIT_ATTRS), n_ch)
            for i in range(n_ch):
                name = names[i] if names else f"{base}[{i}]"
                unit = units[i] if units else None
                raws.append(
                    named_channel(
                        key=f"{path_name}[{i}]", name=name, unit=unit, n_samples=n, dtype=ds.dtype, fs_hz=fs
                    )
                )
                columns.append(_Column(path_name, i, sample_major))
        if len(raws) > MAX_RAW_CHANNELS:
            raise IngestError(
                "too_large", f"{file}: more than {MAX_RAW_CHANNELS} raw channels; split the file", file=file
            )
    root_fs = _channel_fs(f)
    t0 = _number(_attr(f, _T0_ATTRS))
    metadata: dict[str, MetadataValue] = {}
    for key, value in list(f.attrs.items())[:50]:
        if isinstance(value, bytes | str):
            metadata[f"hdf5.{key}"] = _text(value)[:200]
        elif np.asarray(value).size == 1 and np.asarray(value).dtype.kind in "fiu":
            number = np.asarray(value).ravel()[0]
            metadata[f"hdf5.{key}"] = int(number) if np.asarray(value).dtype.kind in "iu" else float(number)
    return RawLayout(
        file=file,
        format=fmt,
        raw_channels=tuple(raws),
        source=_GenericSource(path, file, columns),
        n_samples=None,
        fs_hz=root_fs,
        fs_origin="a file attribute" if root_fs else "",
        t0_s=t0,
        time=time,
        metadata=metadata,
        start_time=_start_time_attrs(f, datasets, metadata),
    )


def probe(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    limits: IngestLimits | None = None,
) -> RawLayout:
    """Raw channels of an HDF5 file (canonical or other layout), after the safety checks and the
    size limits (``limits``; default derived from ``max_bytes``, see
    :func:`~dmhub.ingest.safety.resolve_limits`)."""
    file = _display(path, filename)
    file_bytes = check_file(path, max_bytes=max_bytes, file=file)
    limits = resolve_limits(limits, max_bytes=max_bytes)
    with open_h5(path, file) as f:
        check_links(f, file, limits)
        if is_canonical(f):
            return _probe_canonical(path, f, file, file_bytes, limits)
        return _probe_generic(path, f, file, "hdf5", file_bytes, limits)


open = reader_open(probe, "an HDF5 file")
