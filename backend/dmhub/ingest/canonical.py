"""The canonical recording blob: write, read back, window reads and min/max previews.

The layout is documented in :mod:`dmhub.ingest.hdf5` (``dmhub.recording`` version 1): one
``(n_channels, n_samples)`` dataset ``/data`` in SI units, chunked along time, with the channel
descriptions as attributes. Precision: float32 sources that need no unit scaling are stored as float32,
everything else as float64, so binary inputs (HDF5, TDMS, MAT, NPZ, UFF) round-trip bit for bit;
CSV/TSV decimal text is parsed to float64 (the nearest double to each printed value) and stored as such.

Writing streams: :func:`write_canonical` iterates the recording block by block (each block validated on
the way), so a file of any size is copied with one block in memory. If validation fails half-way the
exception propagates; a partial file written to a path is removed, a file object is left to its owner
(the blob store writes to a temporary name and renames only after success).
"""

from __future__ import annotations

import io
import json
import math
import os
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any, Literal

import h5py
import numpy as np
from numpy.typing import NDArray

from dmhub.science.extremes import fixed_starts, minmax_pairs

from .base import DEFAULT_BLOCK_SAMPLES, ChannelInfo, IngestError, RecordingData
from .hdf5 import CANONICAL_FORMAT, CANONICAL_VERSION, is_canonical, open_h5
from .hdf5 import probe as _probe_hdf5
from .resolve import resolve_layout
from .safety import TRUSTED_LIMITS

MAX_CHUNK_BYTES = 4 * 2**20
"""Chunks are (n_channels, 65536) unless that exceeds 4 MiB (many channels): then fewer samples."""

SINGLE_CHUNK_BYTES = 16 * 2**20
"""A recording of at most this many bytes (a constant-speed run: 6 channels × 80 s × 3 kHz in float64 is
11.5 MB) is one chunk, so each channel's samples lie in one run of bytes that an analysis can map instead
of copying (:func:`dmhub.analyses.inputs.map_channels`)."""

ALIGNMENT_BYTES = 4096
"""Raw data of at least 64 KiB starts on a page boundary (HDF5's file alignment)."""


@dataclass(frozen=True)
class CanonicalSummary:
    """What :func:`write_canonical` wrote: per-channel statistics computed on the way (SI units)."""

    n_channels: int
    n_samples: int
    dtype: str
    chunk_samples: int
    min: tuple[float, ...]
    max: tuple[float, ...]
    mean: tuple[float, ...]
    rms: tuple[float, ...]


def chunk_samples_for(n_channels: int, n_samples: int, itemsize: int) -> int:
    if n_channels * n_samples * itemsize <= SINGLE_CHUNK_BYTES:
        return max(1, n_samples)
    per = max(1024, MAX_CHUNK_BYTES // max(1, n_channels * itemsize))
    return max(1, min(DEFAULT_BLOCK_SAMPLES, per, n_samples))


@dataclass(frozen=True)
class PlainLayout:
    """Where the samples of a ``(n_channels, n_samples)`` dataset stored as plain bytes lie in its file:
    ``blocks`` of ``(byte offset, first sample, samples)`` — the chunks along time, or one block for a
    contiguous dataset — each holding channel ``r``'s samples at ``offset + r·row_samples·itemsize``."""

    blocks: tuple[tuple[int, int, int], ...]
    row_samples: int
    n_samples: int
    itemsize: int


def plain_blocks(ds: h5py.Dataset) -> PlainLayout | None:
    """The :class:`PlainLayout` of a dataset HDF5 would only copy (no filters, native byte order, every
    chunk allocated and spanning all channels), or None when HDF5 must do the reading."""
    if ds.ndim != 2 or ds.dtype.kind != "f" or not ds.dtype.isnative or ds.shape[1] == 0:
        return None
    n_ch, n = ds.shape
    itemsize = ds.dtype.itemsize
    plist = ds.id.get_create_plist()
    if plist.get_nfilters() != 0:
        return None
    layout = plist.get_layout()
    if layout == h5py.h5d.CONTIGUOUS:
        offset = ds.id.get_offset()
        if offset is None or ds.id.get_storage_size() != n_ch * n * itemsize:
            return None
        return PlainLayout(((int(offset), 0, n),), n, n, itemsize)
    if layout != h5py.h5d.CHUNKED or ds.chunks is None or ds.chunks[0] != n_ch:
        return None
    per = int(ds.chunks[1])
    count = -(-n // per)
    if ds.id.get_num_chunks() != count:  # an unwritten chunk reads as the fill value: let HDF5 do it
        return None
    blocks = []
    for i in range(count):
        info = ds.id.get_chunk_info(i)
        first = int(info.chunk_offset[1])
        if info.chunk_offset[0] != 0 or info.filter_mask != 0 or info.size != n_ch * per * itemsize:
            return None
        if info.byte_offset is None or first % per or first >= n:
            return None
        blocks.append((int(info.byte_offset), first, min(per, n - first)))
    blocks.sort(key=lambda b: b[1])
    if [b[1] for b in blocks] != [k * per for k in range(count)]:
        return None
    return PlainLayout(tuple(blocks), per, n, itemsize)


def sample_layout(path: str | os.PathLike[str]) -> dict[str, Any] | None:
    """Where the samples of a canonical blob lie when they are one block of plain bytes (one chunk, or a
    contiguous dataset; no filters, native byte order): ``{"dtype", "offset", "row_stride_bytes"}`` with
    channel ``r`` at ``offset + r·row_stride_bytes``. Recorded with the recording at ingest, so an
    analysis maps the samples without opening the file with HDF5 (:func:`dmhub.analyses.inputs.map_channels`);
    None for any other layout."""
    with h5py.File(path, "r") as f:
        ds = f["data"]
        layout = plain_blocks(ds)
        dtype = ds.dtype.str
    if layout is None or len(layout.blocks) != 1:
        return None
    return {
        "dtype": dtype,
        "offset": layout.blocks[0][0],
        "row_stride_bytes": layout.row_samples * layout.itemsize,
    }


def read_ahead(blocks: Iterator[NDArray[Any]], depth: int = 2) -> Iterator[NDArray[Any]]:
    """``blocks`` produced on a thread ``depth`` blocks ahead of the consumer: the next block is read and
    validated while this one is written and summed (the numpy work of both sides releases the GIL). An
    exception of the producer is raised here, at the block where it happened; a consumer that stops early
    stops the producer."""
    import queue
    import threading

    q: queue.Queue[tuple[str, Any]] = queue.Queue(maxsize=depth)
    stop = threading.Event()

    def produce() -> None:
        try:
            for block in blocks:
                while not stop.is_set():
                    try:
                        q.put(("block", block), timeout=0.1)
                        break
                    except queue.Full:
                        continue
                if stop.is_set():
                    return
            q.put(("end", None))
        except BaseException as exc:  # handed to the consumer
            q.put(("error", exc))

    thread = threading.Thread(target=produce, name="dmhub-read-ahead", daemon=True)
    thread.start()
    try:
        while True:
            kind, item = q.get()
            if kind == "end":
                return
            if kind == "error":
                raise item
            yield item
    finally:
        stop.set()
        while thread.is_alive():  # unblock a producer waiting on a full queue
            try:
                q.get_nowait()
            except queue.Empty:
                thread.join(0.05)


def _str_array(values: Sequence[str | None]) -> NDArray[Any]:
    return np.array([v or "" for v in values], dtype=h5py.string_dtype("utf-8"))


def _format_for(channels: Sequence[ChannelInfo]) -> dict[str, Any]:
    """The HDF5 file format version: the oldest (most widely readable) unless the channel attributes would
    not fit in an object header (64 KiB, a few thousand channels): then the 1.8 format, whose dense
    attribute storage has no such limit."""
    text = sum(
        len(x or "") + 8
        for c in channels
        for x in (c.name, c.quantity, c.unit, c.si_unit, c.sensor, c.axis, c.raw)
    )
    return {"libver": ("v108", "latest")} if text + 8 * len(channels) > 48 * 2**10 else {}


def write_canonical(
    recording: RecordingData,
    dest: str | os.PathLike[str] | IO[bytes],
    *,
    compression: Literal["gzip", "lzf"] | None = None,
) -> CanonicalSummary:
    """Stream ``recording`` into the canonical HDF5 layout at ``dest`` (a path, or a seekable binary file
    object open for reading and writing such as ``io.BytesIO`` or ``open(p, "w+b")``).

    Compression is lossless (``gzip`` with shuffle, or ``lzf``) and off by default.
    """
    n_ch, n = recording.n_channels, recording.n_samples
    dtype = recording.dtype
    chunk = chunk_samples_for(n_ch, n, dtype.itemsize)
    created: Path | None = None
    if isinstance(dest, str | os.PathLike):
        created = Path(dest)
        target: Any = created
    else:
        target = dest
    sums = np.zeros(n_ch)
    sumsq = np.zeros(n_ch)
    mins = np.full(n_ch, np.inf)
    maxs = np.full(n_ch, -np.inf)
    try:
        with h5py.File(
            target,
            "w",
            alignment_threshold=64 * 2**10,
            alignment_interval=ALIGNMENT_BYTES,
            **_format_for(recording.channels),
        ) as f:
            f.attrs["dmhub_format"] = CANONICAL_FORMAT
            f.attrs["format_version"] = np.int64(CANONICAL_VERSION)
            f.attrs["fs_hz"] = np.float64(recording.fs_hz)
            f.attrs["t0_s"] = np.float64(recording.t0_s)
            f.attrs["n_samples"] = np.int64(n)
            if recording.start_time is not None:
                f.attrs["start_time_utc"] = recording.start_time.isoformat()
            f.attrs["metadata_json"] = json.dumps(recording.metadata, sort_keys=True, allow_nan=True)
            kwargs: dict[str, Any] = {}
            if compression == "gzip":
                kwargs = {"compression": "gzip", "compression_opts": 4, "shuffle": True}
            elif compression == "lzf":
                kwargs = {"compression": "lzf", "shuffle": True}
            elif compression is not None:
                raise ValueError(f"compression={compression!r} must be 'gzip', 'lzf' or None")
            ds = f.create_dataset("data", shape=(n_ch, n), dtype=dtype, chunks=(n_ch, chunk), **kwargs)
            ch = recording.channels
            ds.attrs["channel_names"] = _str_array([c.name for c in ch])
            ds.attrs["quantities"] = _str_array([c.quantity for c in ch])
            ds.attrs["units"] = _str_array([c.unit for c in ch])
            ds.attrs["si_units"] = _str_array([c.si_unit for c in ch])
            ds.attrs["sensors"] = _str_array([c.sensor for c in ch])
            ds.attrs["axes"] = _str_array([c.axis for c in ch])
            ds.attrs["raw_keys"] = _str_array([c.raw for c in ch])
            ds.attrs["scale_to_si"] = np.array([c.scale_to_si for c in ch], dtype=np.float64)
            pos = 0
            direct = not kwargs  # uncompressed: a block of whole chunks is the chunk's bytes, in C order
            for block in read_ahead(recording.iter_blocks(chunk)):
                b = block.shape[1]
                if direct and block.dtype == ds.dtype and (b == chunk or pos + b == n):
                    # HDF5 only places the chunk (no conversion, no copy through its chunk cache); the
                    # last chunk is padded to full size as HDF5 stores it (the padding is never read)
                    data = np.ascontiguousarray(block)
                    if b < chunk:
                        data = np.concatenate([data, np.zeros((n_ch, chunk - b), dtype=data.dtype)], axis=1)
                    ds.id.write_direct_chunk((0, pos), data.data)
                else:
                    ds[:, pos : pos + b] = block
                # one conversion, then native float64 reductions (casting inside each reduction is
                # slower than converting once)
                wide = block if block.dtype == np.float64 else block.astype(np.float64)
                sums += wide.sum(axis=1)
                sumsq += np.einsum("ij,ij->i", wide, wide)
                mins = np.minimum(mins, block.min(axis=1))
                maxs = np.maximum(maxs, block.max(axis=1))
                pos += b
    except BaseException:
        if created is not None:
            created.unlink(missing_ok=True)
        raise
    mean = sums / n
    rms = np.sqrt(sumsq / n)
    return CanonicalSummary(
        n_channels=n_ch,
        n_samples=n,
        dtype=str(dtype),
        chunk_samples=chunk,
        min=tuple(map(float, mins)),
        max=tuple(map(float, maxs)),
        mean=tuple(map(float, mean)),
        rms=tuple(map(float, rms)),
    )


def read_canonical(path: str | os.PathLike[str], *, filename: str | None = None) -> RecordingData:
    """Open a canonical recording; channels, fs, t0 and metadata equal those that were written."""
    file = filename or os.path.basename(os.fspath(path))
    with open_h5(path, file) as f:
        if not is_canonical(f):
            raise IngestError(
                "unsupported_format",
                f"{file}: not a canonical dmhub recording (no dmhub_format attribute)",
                file=file,
            )
    # a stored blob was written by this server: the upload limits do not apply to it
    return resolve_layout(_probe_hdf5(path, filename=file, limits=TRUSTED_LIMITS))


@dataclass(frozen=True)
class RecordingWindow:
    """Samples ``start_sample … start_sample + n - 1`` of some channels (SI units)."""

    data: NDArray[Any]
    channel_names: tuple[str, ...]
    si_units: tuple[str, ...]
    fs_hz: float
    start_sample: int
    t_start_s: float
    """Time of the first returned sample (t0 + start_sample / fs)."""

    @property
    def time_s(self) -> NDArray[np.float64]:
        return self.t_start_s + np.arange(self.data.shape[1]) / self.fs_hz


def _sample_range(rec: RecordingData, t_start: float | None, t_end: float | None) -> tuple[int, int]:
    if t_start is not None and t_end is not None and t_end < t_start:
        raise ValueError(f"t_end={t_end} is before t_start={t_start}")
    i0 = 0 if t_start is None else math.ceil((t_start - rec.t0_s) * rec.fs_hz - 1e-9)
    i1 = rec.n_samples if t_end is None else math.floor((t_end - rec.t0_s) * rec.fs_hz + 1e-9) + 1
    i0 = min(max(i0, 0), rec.n_samples)
    i1 = min(max(i1, i0), rec.n_samples)
    return i0, i1


def read_window(
    path: str | os.PathLike[str],
    t_start: float | None = None,
    t_end: float | None = None,
    channels: Sequence[str] | None = None,
) -> RecordingWindow:
    """Samples with t_start ≤ t ≤ t_end (s, on the recording's time axis) of ``channels`` (all if None).
    Only the chunks covering the window are read."""
    rec = read_canonical(path)
    if channels is not None:
        rec = rec.select(channels)
    i0, i1 = _sample_range(rec, t_start, t_end)
    data = rec.to_array(start=i0, stop=i1)
    return RecordingWindow(
        data=data,
        channel_names=rec.names,
        si_units=tuple(c.si_unit for c in rec.channels),
        fs_hz=rec.fs_hz,
        start_sample=i0,
        t_start_s=rec.t0_s + i0 / rec.fs_hz,
    )


@dataclass(frozen=True)
class MinMaxEnvelope:
    """Min/max decimation: for every bucket of consecutive samples its minimum and maximum, in time order.

    ``index`` holds sample indices (into the decimated input), ``values`` the samples at them; both
    have shape ``(m,)`` for 1-D input or ``(n_channels, m)`` for 2-D input, ``m ≤ max_points``.
    """

    index: NDArray[np.int64]
    values: NDArray[Any]
    bucket_samples: int


def _minmax_fixed(x: NDArray[Any], bucket: int) -> tuple[NDArray[np.int64], NDArray[Any]]:
    """(index, values) of the min and max of each ``bucket`` samples along the last axis of 2-D ``x``, in
    time order (:func:`dmhub.science.extremes.minmax_pairs`, the figures' reduction too)."""
    index = minmax_pairs(x, fixed_starts(x.shape[1], bucket))
    return index, np.take_along_axis(x, index, axis=1)


def decimate_minmax(x: NDArray[Any], max_points: int) -> MinMaxEnvelope:
    """Reduce a long series to at most ``max_points`` points keeping every bucket's extremes (so peaks,
    spikes and the envelope survive, unlike plain subsampling). Input with ``n ≤ max_points`` samples is
    returned unchanged."""
    arr = np.asarray(x)
    if arr.ndim not in (1, 2):
        raise ValueError(f"x must be 1-D or 2-D (channels × samples), not {arr.ndim}-D")
    if max_points < 2:
        raise ValueError(f"max_points={max_points} must be at least 2")
    two_d = arr if arr.ndim == 2 else arr[None, :]
    n = two_d.shape[1]
    if n == 0:
        raise ValueError("x has no samples")
    if n <= max_points:
        index = np.broadcast_to(np.arange(n, dtype=np.int64), two_d.shape).copy()
        values = two_d.copy()
        bucket = 1
    else:
        bucket = -(-n // (max_points // 2))
        index, values = _minmax_fixed(two_d, bucket)
    if arr.ndim == 1:
        return MinMaxEnvelope(index=index[0], values=values[0], bucket_samples=bucket)
    return MinMaxEnvelope(index=index, values=values, bucket_samples=bucket)


@dataclass(frozen=True)
class Preview:
    """A min/max preview of a stored recording: times (s) and values (SI) per channel."""

    time_s: NDArray[np.float64]
    values: NDArray[Any]
    channel_names: tuple[str, ...]
    si_units: tuple[str, ...]
    bucket_samples: int


def preview_canonical(
    path: str | os.PathLike[str],
    *,
    max_points: int = 4000,
    channels: Sequence[str] | None = None,
    t_start: float | None = None,
    t_end: float | None = None,
) -> Preview:
    """Min/max preview of a canonical recording computed block by block (never the whole record in
    memory): the server-side decimation of ARCHITECTURE.md convention 10."""
    if max_points < 2:
        raise ValueError(f"max_points={max_points} must be at least 2")
    rec = read_canonical(path)
    if channels is not None:
        rec = rec.select(channels)
    i0, i1 = _sample_range(rec, t_start, t_end)
    n = i1 - i0
    if n == 0:
        raise ValueError(f"the window {t_start}..{t_end} s holds no sample")
    bucket = 1 if n <= max_points else -(-n // (max_points // 2))
    block = bucket * max(1, DEFAULT_BLOCK_SAMPLES // bucket)
    idx_parts: list[NDArray[np.int64]] = []
    val_parts: list[NDArray[Any]] = []
    pos = i0
    for data in rec.iter_blocks(block, start=i0, stop=i1):
        if bucket == 1:
            idx = np.broadcast_to(np.arange(data.shape[1], dtype=np.int64), data.shape).copy()
            vals = data
        else:
            idx, vals = _minmax_fixed(data, bucket)
        idx_parts.append(idx + pos)
        val_parts.append(vals)
        pos += data.shape[1]
    index = np.concatenate(idx_parts, axis=1)
    values = np.concatenate(val_parts, axis=1)
    return Preview(
        time_s=rec.t0_s + index / rec.fs_hz,
        values=values,
        channel_names=rec.names,
        si_units=tuple(c.si_unit for c in rec.channels),
        bucket_samples=bucket,
    )


def canonical_bytes(recording: RecordingData, *, compression: Literal["gzip", "lzf"] | None = None) -> bytes:
    """The canonical file as bytes (small recordings, tests)."""
    buffer = io.BytesIO()
    write_canonical(recording, buffer, compression=compression)
    return buffer.getvalue()
