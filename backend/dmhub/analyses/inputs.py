"""What an analysis reads: recordings (resolved and permission-checked when the job is requested, read
from their immutable blobs when it runs), the equipment context of the defaults, and field errors.

Reading goes straight to the canonical HDF5 dataset ``/data`` (layout of :mod:`dmhub.ingest.hdf5`): the
blob was validated when it was ingested and is immutable and content-addressed, so the streaming
re-validation of :meth:`dmhub.ingest.base.RecordingData.iter_blocks` (a copy and a finiteness pass per
block) is not repeated on every analysis (the science functions check finiteness themselves, and the
job checks that each blob is the one it was requested with, by its SHA-256 in the database). For the
canonical layout — uncompressed chunks of whole channels in native byte order — HDF5 only locates the
chunks and every channel's samples are read from the file into the final array with ``readinto``
(:func:`plain_blocks`, :func:`read_plain`): one copy, no per-chunk buffer, and the GIL released while
the kernel copies, so the :class:`Prefetcher`'s thread reads the next runs while the science computes
on this one. Compressed or otherwise unusual blobs are read by HDF5; the bytes are the same either way.

A recording stored as one chunk (a constant-speed run of up to 16 MiB, :mod:`dmhub.ingest.canonical`) in
float64 is not copied at all: :func:`map_channels` maps the file's bytes read-only and hands the science
an array over the page cache. A copy of 11.5 MB costs as much as the cache and memory bandwidth it takes
from the FFTs on the other core — measured, a concurrent copy slowed the PSD of a run by as long as the
copy itself — so reading ahead on another thread does not hide it; mapping does.
"""

from __future__ import annotations

import inspect
import math
import mmap
import os
import sys
import uuid
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass
from functools import lru_cache, partial
from typing import Any

import h5py
import numpy as np
from numpy.typing import NDArray
from sqlalchemy import select
from sqlalchemy.orm import Session, defer, lazyload

from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.equipment.models import Equipment
from dmhub.ingest.canonical import PlainLayout, plain_blocks, sample_layout
from dmhub.jobs.results import software_version as software_version  # re-exported: the provenance string
from dmhub.measurements.dependencies import visible_recording, visible_run
from dmhub.measurements.models import Campaign, JigCorrection, Recording, RecordingChannel, Run
from dmhub.measurements.spectra import SPECTRUM_RECORDING_KINDS
from dmhub.measurements.spectra import describe as describe_spectra
from dmhub.projects.access import ProjectAccess
from dmhub.science import preprocess

from .defaults import ResolvedPreprocessing

FloatArray = NDArray[np.float64]

#: Channels that describe the operating state rather than the disturbance: not analysed by default.
AUXILIARY_QUANTITIES = frozenset({"speed", "tach_pulse", "angle"})


# --- field errors -----------------------------------------------------------------------------------


class FieldErrors:
    """Collects ``{loc, msg}`` items for ``params`` and raises one 422 naming every bad field."""

    def __init__(self) -> None:
        self.items: list[dict[str, Any]] = []

    def add(self, loc: Sequence[str | int], msg: str) -> None:
        self.items.append({"loc": ["body", "params", *loc], "msg": msg})

    def raise_if_any(self) -> None:
        if self.items:
            raise problem(self.items)


def problem(items: list[dict[str, Any]]) -> ProblemError:
    fields = ", ".join(".".join(str(p) for p in i["loc"][1:]) for i in items)
    first = items[0]["msg"]
    return ProblemError(
        422, f"invalid parameter{'s' if len(items) > 1 else ''} {fields}: {first}", errors=items
    )


def field_problem(loc: Sequence[str | int], msg: str) -> ProblemError:
    return problem([{"loc": ["body", "params", *loc], "msg": msg}])


# --- what the job reads ------------------------------------------------------------------------------


@dataclass(frozen=True)
class RecordingInfo:
    id: uuid.UUID
    run_id: uuid.UUID
    sha256: str
    fs_hz: float
    n_samples: int
    channels: tuple[str, ...]
    units: tuple[str, ...]
    quantities: tuple[str, ...]
    #: :func:`dmhub.ingest.canonical.sample_layout` of the blob, when recorded at ingest.
    layout: dict[str, Any] | None = None
    #: The recording's kind: uploaded / interface (time series), spectrum / frf (measured spectra).
    kind: str = "uploaded"
    #: For measured spectra, what they are (``provenance["spectrum"]``); None for time series.
    spectrum: dict[str, Any] | None = None

    @property
    def is_spectrum(self) -> bool:
        return self.kind in SPECTRUM_RECORDING_KINDS

    @property
    def duration_s(self) -> float:
        return self.n_samples / self.fs_hz

    def unit_of(self, name: str) -> str:
        return self.units[self.channels.index(name)]

    def quantity_of(self, name: str) -> str:
        return self.quantities[self.channels.index(name)]

    def default_channels(self) -> tuple[str, ...]:
        chosen = tuple(
            c for c, q in zip(self.channels, self.quantities, strict=True) if q not in AUXILIARY_QUANTITIES
        )
        return chosen or self.channels


@dataclass(frozen=True)
class RunInfo:
    id: uuid.UUID
    name: str
    role: str
    speed_rad_s: float | None
    condition: dict[str, Any]
    background_ids: tuple[uuid.UUID, ...]


@dataclass(frozen=True)
class EquipmentInfo:
    id: uuid.UUID
    project_id: uuid.UUID
    organisation_id: uuid.UUID
    kind: str
    name: str
    properties_si: dict[str, Any]
    method: str | None


def recording_info(rec: Recording, channels: Sequence[tuple[str, str, str]] | None = None) -> RecordingInfo:
    """``channels``: (name, unit, quantity) in stored order, when already queried; else ``rec.channels``."""
    if channels is None:
        channels = [(c.name, c.unit, c.quantity) for c in rec.channels]
    return RecordingInfo(
        id=rec.id,
        run_id=rec.run_id,
        sha256=rec.content_sha256,
        fs_hz=float(rec.fs_hz),
        n_samples=int(rec.n_samples),
        channels=tuple(c[0] for c in channels),
        units=tuple(c[1] for c in channels),
        quantities=tuple(c[2] for c in channels),
        layout=rec.sample_layout,
        kind=rec.kind,
        spectrum=_spectrum_summary(rec),
    )


def _spectrum_summary(rec: Recording) -> dict[str, Any] | None:
    if rec.kind not in SPECTRUM_RECORDING_KINDS:
        return None
    info = (rec.provenance or {}).get("spectrum")
    return dict(info) if isinstance(info, dict) else {}


def time_series_only(rec: RecordingInfo, loc: Sequence[str | int], name: str | None = None) -> None:
    """A 422 naming ``loc`` when ``rec`` holds measured spectra: the analyses other than ``spectrum``
    (and ``spectrum`` itself unless it is a measured PSD) read time samples."""
    if rec.is_spectrum:
        what = describe_spectra(rec.kind, {"spectrum": rec.spectrum} if rec.spectrum else None)
        of = f" of run {name!r}" if name else ""
        raise field_problem(
            loc,
            f"recording {rec.id}{of} holds {what}, not time series; this analysis needs a time recording",
        )


def run_info(run: Run) -> RunInfo:
    backgrounds = tuple(i for i in (run.background_before_id, run.background_after_id) if i is not None)
    return RunInfo(run.id, run.name, run.role, run.speed_rad_s, dict(run.condition or {}), backgrounds)


def equipment_info(equipment: Equipment, campaign: Campaign | None) -> EquipmentInfo:
    return EquipmentInfo(
        id=equipment.id,
        project_id=equipment.project_id,
        organisation_id=equipment.organisation_id,
        kind=equipment.kind,
        name=equipment.name,
        properties_si=dict(equipment.properties_si or {}),
        method=campaign.method if campaign is not None else None,
    )


def latest_recording(session: Session, run_id: uuid.UUID) -> Recording | None:
    """The newest recording of a run (a run may be re-measured; the latest is the one analysed)."""
    return session.scalars(
        select(Recording)
        .where(Recording.run_id == run_id)
        .order_by(Recording.created_at.desc(), Recording.id)
    ).first()


@dataclass(frozen=True)
class Resolved:
    """A recording resolved for a job, with its run and equipment."""

    recording: RecordingInfo
    run: RunInfo
    equipment: EquipmentInfo


def _chain(session: Session, run_id: uuid.UUID) -> tuple[Run, Campaign, Equipment] | None:
    """A run with its campaign and equipment, without permission checks (inside a running job)."""
    run = session.get(Run, run_id)
    campaign = session.get(Campaign, run.campaign_id) if run is not None else None
    equipment = session.get(Equipment, campaign.equipment_id) if campaign is not None else None
    if run is None or campaign is None or equipment is None:
        return None
    return run, campaign, equipment


def resolve_recording(
    session: Session,
    access: ProjectAccess | None,
    recording_id: uuid.UUID,
    loc: Sequence[str | int],
    *,
    spectra: bool = False,
) -> Resolved:
    """A recording the caller may see (``access=None``: no permission check, inside a running job),
    else 422 naming ``loc`` — the same answer for one that does not exist and one of another
    organisation, so nothing is learnt about what one may not see. A recording of measured spectra is
    refused (:func:`time_series_only`) unless ``spectra``."""
    found: tuple[Run, Campaign, Equipment] | None = None
    if access is not None:
        rec = visible_recording(session, recording_id, access)
        found = visible_run(session, rec.run_id, access) if rec is not None else None
    else:
        rec = session.get(Recording, recording_id)
        if rec is not None:
            found = _chain(session, rec.run_id)
    if rec is None or found is None:
        raise field_problem(loc, f"there is no recording {recording_id} in this project")
    run, campaign, equipment = found
    info = recording_info(rec)
    if not spectra:
        time_series_only(info, loc)
    return Resolved(info, run_info(run), equipment_info(equipment, campaign))


def resolve_run(
    session: Session, access: ProjectAccess | None, run_id: uuid.UUID, loc: Sequence[str | int]
) -> Resolved:
    """A visible run and its latest recording, else 422 naming ``loc``."""
    if access is not None:
        found = visible_run(session, run_id, access)
    else:
        run = session.get(Run, run_id)
        campaign = session.get(Campaign, run.campaign_id) if run is not None else None
        equipment = session.get(Equipment, campaign.equipment_id) if campaign is not None else None
        found = (
            (run, campaign, equipment)
            if run is not None and campaign is not None and equipment is not None
            else None
        )
    if found is None:
        raise field_problem(loc, f"there is no run {run_id} in this project")
    run, campaign, equipment = found
    rec = latest_recording(session, run.id)
    if rec is None:
        raise field_problem(loc, f"run {run.name!r} has no recording yet; upload its data first")
    info = recording_info(rec)
    time_series_only(info, loc, run.name)
    return Resolved(info, run_info(run), equipment_info(equipment, campaign))


def resolve_runs(
    session: Session, access: ProjectAccess | None, run_ids: Sequence[uuid.UUID]
) -> dict[uuid.UUID, Resolved | str]:
    """Many runs at once (a waterfall over a campaign), each with its latest recording, in three queries;
    a run that does not exist, cannot be seen or has no recording maps to the reason."""
    wanted = list(dict.fromkeys(run_ids))
    runs = session.scalars(select(Run).where(Run.id.in_(wanted))).all()
    # the runs of a waterfall share one campaign and equipment: each is loaded (and its JSON parsed) once
    campaigns = {
        c.id: c
        for c in session.scalars(select(Campaign).where(Campaign.id.in_({r.campaign_id for r in runs})))
    }
    equipment_of = {
        e.id: e
        for e in session.scalars(
            select(Equipment).where(Equipment.id.in_({c.equipment_id for c in campaigns.values()}))
        )
    }
    found: dict[uuid.UUID, tuple[Run, Campaign, Equipment]] = {}
    for run in runs:
        campaign = campaigns.get(run.campaign_id)
        equipment = equipment_of.get(campaign.equipment_id) if campaign is not None else None
        if campaign is None or equipment is None:
            continue
        if access is not None and (
            equipment.project_id != access.project.id or not access.can_see(equipment.organisation_id)
        ):
            continue
        found[run.id] = (run, campaign, equipment)
    latest: dict[uuid.UUID, Recording] = {}
    if found:
        recordings = session.scalars(
            select(Recording)
            # neither the JSON nor the channel objects are needed: the channels come in one plain query
            .options(
                defer(Recording.provenance), defer(Recording.source_metadata), lazyload(Recording.channels)
            )
            .where(Recording.run_id.in_(list(found)))
            .order_by(Recording.run_id, Recording.created_at.desc(), Recording.id)
        ).all()
        for rec in recordings:
            latest.setdefault(rec.run_id, rec)
    channels: dict[uuid.UUID, list[tuple[str, str, str]]] = {rec.id: [] for rec in latest.values()}
    if channels:
        for rec_id, name, unit, quantity in session.execute(
            select(
                RecordingChannel.recording_id,
                RecordingChannel.name,
                RecordingChannel.unit,
                RecordingChannel.quantity,
            )
            .where(RecordingChannel.recording_id.in_(list(channels)))
            .order_by(RecordingChannel.recording_id, RecordingChannel.index)
        ):
            channels[rec_id].append((name, unit, quantity))
    out: dict[uuid.UUID, Resolved | str] = {}
    for run_id in wanted:
        if run_id not in found:
            out[run_id] = f"there is no run {run_id} in this project"
            continue
        run, campaign, equipment = found[run_id]
        newest = latest.get(run_id)
        if newest is None:
            out[run_id] = f"run {run.name!r} has no recording yet; upload its data first"
            continue
        if newest.kind in SPECTRUM_RECORDING_KINDS:
            out[run_id] = (
                f"the latest recording of run {run.name!r} ({newest.id}) holds measured spectra, not time "
                "series; this analysis needs a time recording"
            )
            continue
        out[run_id] = Resolved(
            recording_info(newest, channels[newest.id]), run_info(run), equipment_info(equipment, campaign)
        )
    return out


@dataclass(frozen=True)
class JigCorrectionInfo:
    """A stored jig correction Q(ω) (:class:`dmhub.measurements.models.JigCorrection`) for a job: the
    blob it reads (``q_sha256``, content-addressed) and its frequency range."""

    id: uuid.UUID
    name: str
    campaign_id: uuid.UUID
    q_sha256: str
    f_min_hz: float
    f_max_hz: float


def resolve_jig_correction(
    session: Session, jig_id: uuid.UUID, equipment: EquipmentInfo, loc: Sequence[str | int]
) -> JigCorrectionInfo:
    """A jig correction of a campaign of ``equipment`` (the equipment of a recording the caller may
    see, so no other check is needed), else 422 naming ``loc`` — the same answer for one that does not
    exist, one of another equipment and one of another organisation."""
    jig = session.get(JigCorrection, jig_id)
    campaign = session.get(Campaign, jig.campaign_id) if jig is not None else None
    if jig is None or campaign is None or campaign.equipment_id != equipment.id:
        raise field_problem(loc, f"there is no jig correction {jig_id} of equipment {equipment.name!r}")
    return JigCorrectionInfo(
        id=jig.id,
        name=jig.name,
        campaign_id=jig.campaign_id,
        q_sha256=jig.q_sha256,
        f_min_hz=float(jig.f_min_hz),
        f_max_hz=float(jig.f_max_hz),
    )


def check_channels(
    errors: FieldErrors, rec: RecordingInfo, names: Sequence[str] | None, loc: Sequence[str | int]
) -> tuple[str, ...]:
    """The channels to analyse: the requested ones (each must exist in the recording, and not repeat), or
    the default ones."""
    if names is None:
        return rec.default_channels()
    seen: set[str] = set()
    for i, name in enumerate(names):
        if name not in rec.channels:
            errors.add([*loc, i], f"unknown channel {name!r}; the recording has {', '.join(rec.channels)}")
        elif name in seen:
            errors.add([*loc, i], f"channel {name!r} is given twice")
        seen.add(name)
    return tuple(names)


# --- reading samples ---------------------------------------------------------------------------------


def read_channels(
    blobs: BlobStore, rec: RecordingInfo, names: Sequence[str], *, out: FloatArray | None = None
) -> FloatArray:
    """``(len(names), n_samples)`` float64 samples in SI of the named channels of a canonical blob.

    The samples go from the file straight into the returned array: for the canonical layout (unfiltered,
    native byte order, chunks of whole channels) each channel's run of samples in each chunk is one
    ``readinto`` of the final array's memory (:func:`plain_blocks`), with the GIL released during the
    copy, so a prefetching thread overlaps the FFTs of the previous run; anything else (a compressed
    blob, another byte order) is read by HDF5. The bytes are the same either way.

    ``out``, a float64 array of the right shape (C order), is filled and returned instead of a new array
    (a float32 blob is read first and converted into it)."""
    path = blobs.path_for(rec.sha256)
    with h5py.File(path, "r") as f:
        ds = f["data"]
        stored = [str(n) for n in ds.attrs["channel_names"].astype(str)]
        rows = [stored.index(n) for n in names]
        n = ds.shape[1]
        given = out
        if given is not None and (
            given.shape != (len(rows), n) or given.dtype != np.float64 or not given.flags.c_contiguous
        ):
            raise ValueError(
                f"out has shape {given.shape} and {given.dtype}, expected ({len(rows)}, {n}) float64"
            )
        out = (
            given
            if given is not None and ds.dtype == np.float64
            else np.empty((len(rows), n), dtype=ds.dtype)
        )
        layout = plain_blocks(ds)
        if layout is None:
            if rows == list(range(ds.shape[0])):
                ds.read_direct(out)
            else:
                for j, row in enumerate(rows):
                    ds.read_direct(out, source_sel=np.s_[row, :], dest_sel=np.s_[j, :])
    if layout is not None:
        read_plain(path, layout, rows, out)
    if out.dtype == np.float64:
        return out
    if given is not None:
        np.copyto(given, out)
        return given
    return out.astype(np.float64)


def read_plain(path: Any, layout: PlainLayout, rows: Sequence[int], out: NDArray[Any]) -> None:
    """Channels ``rows`` of a :class:`PlainLayout` into ``out`` (``(len(rows), n_samples)``, C order, the
    dataset's dtype): one ``readinto`` per channel and block, straight into ``out``'s memory. A short read
    (a truncated file) raises ``OSError``."""
    if out.shape != (len(rows), layout.n_samples) or not out.flags.c_contiguous:
        raise ValueError(f"out has shape {out.shape}, expected ({len(rows)}, {layout.n_samples}), C order")
    if out.dtype.itemsize != layout.itemsize:
        raise ValueError(f"out has {out.dtype}, the dataset {layout.itemsize}-byte samples")
    size = layout.itemsize
    with open(path, "rb", buffering=0) as fh:
        end = os.fstat(fh.fileno()).st_size
        for offset, first, count in layout.blocks:
            length = count * size
            for j, row in enumerate(rows):
                start = offset + row * layout.row_samples * size
                if start + length > end:
                    raise OSError(f"{path}: the samples end beyond the file ({start + length} > {end} bytes)")
                view = memoryview(out[j, first : first + count]).cast("B")
                fh.seek(start)
                done = 0
                while done < length:
                    got = fh.readinto(view[done:])
                    if not got:
                        raise OSError(f"{path}: short read at byte {start + done}")
                    done += got


def _consecutive_rows(rec: RecordingInfo, names: Sequence[str]) -> list[int] | None:
    """The rows of ``names`` in the blob when they are consecutive and ascending (mappable as one
    strided array), else None."""
    if not names or any(n not in rec.channels for n in names):
        return None
    rows = [rec.channels.index(n) for n in names]
    return rows if rows == list(range(rows[0], rows[0] + len(rows))) else None


def map_channels(blobs: BlobStore, rec: RecordingInfo, names: Sequence[str]) -> FloatArray | None:
    """The named channels as a read-only ``(len(names), n_samples)`` float64 array mapped from the blob
    file (no copy), or None when they cannot be mapped: stored as float32, in several chunks along time,
    compressed, in another byte order, or not consecutive rows in ascending order (then
    :func:`read_channels` copies them). The mapping lives as long as the array (its ``base``).

    Where the samples lie comes from the recording's ``layout`` (recorded at ingest), so HDF5 is not
    opened — opening it holds the GIL for about a millisecond, time taken from the science on the other
    thread; for a recording without one it is looked up in the file."""
    rows = _consecutive_rows(rec, names)
    if rows is None:
        return None
    path = blobs.path_for(rec.sha256)
    layout = rec.layout if rec.layout is not None else sample_layout(path)
    if layout is None or np.dtype(layout["dtype"]) != np.dtype("=f8"):
        return None
    stride = int(layout["row_stride_bytes"])
    offset = int(layout["offset"]) + rows[0] * stride
    length = (len(rows) - 1) * stride + rec.n_samples * 8
    start = offset - offset % mmap.ALLOCATIONGRANULARITY
    try:
        with open(path, "rb") as fh:
            if offset + length > os.fstat(fh.fileno()).st_size:
                raise OSError(f"{path}: the samples end beyond the file")
            flags = mmap.MAP_SHARED | getattr(mmap, "MAP_POPULATE", 0)  # page tables filled here, at once
            mapped = mmap.mmap(
                fh.fileno(), offset + length - start, flags=flags, prot=mmap.PROT_READ, offset=start
            )
    except (OSError, ValueError):
        return None
    return np.ndarray(
        (len(rows), rec.n_samples),
        dtype=np.float64,
        buffer=mapped,
        offset=offset - start,
        strides=(stride, 8),
    )


def map_blocks(blobs: BlobStore, rec: RecordingInfo, names: Sequence[str]) -> list[FloatArray] | None:
    """The named channels as read-only ``(len(names), k)`` float64 blocks mapped from the blob file, one
    per chunk along time, in order (no copy: a recording over 16 MiB is stored in several chunks, which
    :func:`map_channels` cannot map as one array), or None when they cannot be mapped (float32, filtered,
    another byte order, rows not consecutive). One mapping of the file backs every block."""
    rows = _consecutive_rows(rec, names)
    if rows is None:
        return None
    path = blobs.path_for(rec.sha256)
    try:
        with h5py.File(path, "r") as f:
            ds = f["data"]
            layout = plain_blocks(ds) if ds.dtype == np.dtype("=f8") else None
        if layout is None:
            return None
        with open(path, "rb") as fh:
            size = os.fstat(fh.fileno()).st_size
            mapped = mmap.mmap(fh.fileno(), size, flags=mmap.MAP_SHARED, prot=mmap.PROT_READ)
    except (OSError, ValueError):
        return None
    stride = layout.row_samples * 8
    blocks = []
    for offset, _first, count in layout.blocks:
        start = offset + rows[0] * stride
        if start + (len(rows) - 1) * stride + count * 8 > size:
            return None
        blocks.append(
            np.ndarray((len(rows), count), dtype=np.float64, buffer=mapped, offset=start, strides=(stride, 8))
        )
    return blocks


def apply_preprocessing(x: FloatArray, fs_hz: float, pre: ResolvedPreprocessing) -> FloatArray:
    """§8.2 [3] in order: ① mean, ② trend, then the zero-phase filters (science functions only)."""
    if pre.remove_mean:
        x = preprocess.remove_mean(x).x
    if pre.detrend_order is not None:
        x = preprocess.detrend(x, fs_hz, order=pre.detrend_order).x
    if pre.highpass_hz is not None:
        x = preprocess.highpass(x, fs_hz, cutoff_hz=pre.highpass_hz, order=pre.filter_order or 4).x
    if pre.lowpass_hz is not None:
        x = preprocess.lowpass(x, fs_hz, cutoff_hz=pre.lowpass_hz, order=pre.filter_order or 8).x
    return x


def load(
    blobs: BlobStore,
    rec: RecordingInfo,
    names: Sequence[str],
    fs_hz: float,
    pre: ResolvedPreprocessing,
    *,
    out: FloatArray | None = None,
) -> FloatArray:
    """The preprocessed samples: mapped read-only from the blob when it can be (:func:`map_channels`),
    else read into ``out`` when given (the preprocessing returns new arrays)."""
    x = map_channels(blobs, rec, names)
    if x is None:
        x = read_channels(blobs, rec, names, out=out)
    return apply_preprocessing(x, fs_hz, pre)


class LazySignal:
    """An array-like that reads its samples only when a science function converts it with
    ``np.asarray`` — so a waterfall over many runs holds one or two runs in memory, not all of them."""

    def __init__(self, shape: tuple[int, ...], fetch: Callable[[], FloatArray]) -> None:
        self.shape = shape
        self.ndim = len(shape)
        self._fetch = fetch

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> FloatArray:
        data = self._fetch()
        return data if dtype is None else data.astype(dtype, copy=False)

    def __len__(self) -> int:
        return self.shape[0]


class Prefetcher:
    """Loads item ``i`` when asked and, meanwhile, the next ``depth`` items in the expected order on a
    background thread, so reading the next runs' blobs overlaps the FFTs of this one (the reads release
    the GIL: :func:`read_plain`); reading two ahead lets the reader use a core whenever one is free on a
    shared machine instead of only while one run is computed. ``before_each(i, position)`` runs on the
    calling thread before item ``i`` is handed out (progress, cancellation).

    Loaders that take an ``out`` keyword (:func:`load`) read into a buffer of an earlier item that nothing
    references any more (the science is done with it: its reference count is the pool's own), so a
    waterfall over many runs does not fault in fresh pages for every run; a buffer still referenced
    anywhere — the science holding the array or a view of it — is never written."""

    def __init__(
        self,
        loaders: Sequence[Callable[..., FloatArray]],
        order: Sequence[int],
        before_each: Callable[[int, int], None] | None = None,
        *,
        depth: int = 2,
    ) -> None:
        if depth < 1:
            raise ValueError(f"depth={depth} must be at least 1")
        self._depth = depth
        self._largest = 0  # bytes of the largest registered item (lazy): bounds the read-ahead
        self._loaders = list(loaders)
        self._order = list(order)
        self._position = {item: k for k, item in enumerate(self._order)}
        self._before = before_each
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="dmhub-prefetch")
        self._futures: dict[int, Future[FloatArray]] = {}
        self._shapes: dict[int, tuple[int, ...]] = {}
        self._buffers: list[FloatArray] = []
        self._takes_out = [_accepts_out(loader) for loader in self._loaders]
        probe = [np.empty(0)]
        for buffer in probe:  # the count of an array referenced by the pool list only, seen from _free
            self._unreferenced = sys.getrefcount(buffer)
        if self._order:  # start on the first item at once: it overlaps whatever runs before the first get
            self._futures[self._order[0]] = self._submit(self._order[0])

    def _free(self, shape: tuple[int, ...]) -> FloatArray | None:
        for buffer in self._buffers:
            if buffer.shape == shape and sys.getrefcount(buffer) <= self._unreferenced:
                return buffer
        return None

    def _submit(self, i: int) -> Future[FloatArray]:
        shape = self._shapes.get(i)
        if not self._takes_out[i] or shape is None:
            return self._pool.submit(self._loaders[i])
        buffer = self._free(shape)
        if buffer is None:
            buffer = np.empty(shape, dtype=np.float64)
            self._buffers.append(buffer)
            if len(self._buffers) > self._ahead() + 1:  # those read ahead and the one computed on
                self._buffers.pop(0)
        return self._pool.submit(self._loaders[i], out=buffer)

    def get(self, i: int) -> FloatArray:
        position = self._position.get(i, 0)
        future = self._futures.pop(i, None) or self._submit(i)
        for following in self._order[position + 1 : position + 1 + self._ahead()]:
            if following not in self._futures:
                self._futures[following] = self._submit(following)
        if self._before is not None:  # after the reads are queued: a progress write overlaps them
            self._before(i, position)
        return future.result()

    #: Most bytes read ahead: beyond it (very long recordings) only the next item is read ahead.
    LOOKAHEAD_BYTES = 256 * 2**20

    def _ahead(self) -> int:
        if self._depth > 1 and self._largest * self._depth > self.LOOKAHEAD_BYTES:
            return 1
        return self._depth

    def lazy(self, i: int, shape: tuple[int, ...]) -> LazySignal:
        self._shapes[i] = tuple(shape)
        self._largest = max(self._largest, 8 * math.prod(shape))
        return LazySignal(shape, lambda: self.get(i))

    def close(self) -> None:
        for future in self._futures.values():
            future.cancel()
        self._futures.clear()
        self._pool.shutdown(wait=True, cancel_futures=True)
        self._buffers.clear()

    def __enter__(self) -> Prefetcher:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _accepts_out(loader: Callable[..., Any]) -> bool:
    """Whether ``loader(out=…)`` is accepted (a partial of :func:`load`, or any callable with ``out``)."""
    if isinstance(loader, partial):
        return "out" not in loader.keywords and _takes_out(loader.func)
    return _takes_out(loader)


@lru_cache(maxsize=64)
def _takes_out(fn: Callable[..., Any]) -> bool:
    try:
        return "out" in inspect.signature(fn).parameters
    except (TypeError, ValueError):
        return False


def tach_pulse_times(x: FloatArray, fs_hz: float, threshold: float | None) -> FloatArray:
    """Times [s] of the rising crossings of ``threshold`` (default midway between min and max) by a tach
    channel, interpolated linearly between the two samples around each crossing (sample 0 at t = 0)."""
    level = 0.5 * (float(np.min(x)) + float(np.max(x))) if threshold is None else float(threshold)
    below = x[:-1] < level
    above = x[1:] >= level
    k = np.flatnonzero(below & above)
    if k.size == 0:
        return np.zeros(0)
    a, b = x[k], x[k + 1]
    frac = (level - a) / (b - a)
    return (k + frac) / fs_hz
