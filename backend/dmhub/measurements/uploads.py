"""Uploads: staged bytes → a recording (the upload life cycle; no HTTP, no numpy arithmetic here).

1. :func:`~dmhub.measurements.receiving.create_upload` — an :class:`Upload` row in state ``receiving``
   and an empty staging file (``BlobStore.staging_path(upload.id)``). The staging folder is not the
   temporary folder: a staged file lives exactly as long as its row (see
   :func:`dmhub.measurements.staging.reconcile_staging`).
2. :func:`~dmhub.measurements.receiving.append_upload` — bytes are streamed to the staging file at the
   given offset. Every :data:`~dmhub.measurements.receiving.CHECKPOINT_BYTES` the file is fsynced and
   ``received_bytes`` committed in a short transaction of its own, so a client whose connection (or whose
   server) died resumes from the last checkpoint: it asks for ``received_bytes`` and continues from there.
3. :func:`ingest_staged` (this module) — the staged file is read by the format readers and written to the
   canonical HDF5 **with no database transaction open**; then one short transaction inserts the recording
   (and its audit event) and marks the upload ``ingested`` — conditionally on its state, so two concurrent
   ingests of one upload cannot both win. A refusal that a corrected channel mapping (or a stated sample
   rate) can fix keeps the upload waiting in state ``needs_mapping`` with the raw channels listed; any
   other refusal deletes the row and its file, so nothing of it remains.

No request holds a database write transaction while a body streams or a file parses: the rows are written
before and after, each in a transaction of a few milliseconds.

:func:`ingest_upload` runs the same steps inside a caller's session (the demo loader, CLI imports, tests).
"""

from __future__ import annotations

import hashlib
import threading
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from sqlalchemy import select, update
from sqlalchemy.orm import Session

from dmhub import __version__
from dmhub.audit import service as audit
from dmhub.core.db import Database
from dmhub.core.errors import ProblemError
from dmhub.core.principal import Principal
from dmhub.core.sqltypes import utcnow
from dmhub.core.storage import BlobInfo, BlobStore, WritebackFlusher
from dmhub.ingest import canonical
from dmhub.ingest.base import ChannelMapping, IngestError, NeedsMappingError, RecordingData
from dmhub.ingest.spectra import SpectrumData
from dmhub.measurements import schemas
from dmhub.measurements import spectra as measured_spectra
from dmhub.measurements.models import Campaign, Recording, RecordingChannel, Run, Upload
from dmhub.measurements.receiving import (
    LIVE_STATES,
    create_upload,
    discard_upload,
    ingest_problem,
)

DECODED_BYTES_PER_UPLOAD_BYTE = 4
"""The decoded samples of a file may take at most this many times the upload limit (float32 data stored
as float64 doubles; compressed HDF5 expands a few times)."""

MAPPING_FIXABLE = frozenset(
    {
        "needs_mapping",
        "bad_mapping",
        "unit_mismatch",
        "unknown_unit",
        "duplicate_channel",
        "bad_channel_name",
        "no_channels",
        "missing_sample_rate",
        "contradictory_sample_rate",
        "unequal_lengths",
        "empty_channel",
    }
)
"""Ingest errors that a corrected channel mapping (or a stated sample rate) can fix: a channel without a
name or unit, or an unknown one (``needs_mapping``, ``unknown_unit``), a unit that does not fit the quantity
(``unit_mismatch``), a mapping that does not fit the file (``bad_mapping``), two channels of one name or an
unusable name (``duplicate_channel``, ``bad_channel_name``), nothing left to store (``no_channels``), no
sample rate or two that disagree (``missing_sample_rate``, ``contradictory_sample_rate``: state the rate,
map a column as time or skip the time column), a short or empty channel (``unequal_lengths``,
``empty_channel``: skip it). The upload is kept waiting (``needs_mapping``) and the answer carries its id,
so the file is never sent twice. Only when the file has raw channels to map: a file with none (a MAT file
of text only) is refused for good.

Not fixable by a mapping — the file itself is wrong, and the upload is deleted: ``unsupported_format``,
``format_mismatch``, ``corrupt_file``, ``truncated_file``, ``unsafe_filename``, ``unsafe_file``,
``too_large``, ``decompression_bomb``, ``non_uniform_time`` (samples are missing: skipping the time column
would hide it), ``nan_values``, ``inf_values``, ``missing_values``, ``bad_number``, ``bad_header``,
``not_time_data``."""


def max_data_bytes_for(max_upload_bytes: int) -> int:
    """The decoded-size limit (channels × samples × 8 bytes) that goes with an upload limit."""
    return DECODED_BYTES_PER_UPLOAD_BYTE * max_upload_bytes


# -- ingesting ------------------------------------------------------------------------------------------------


@dataclass
class IngestOutcome:
    """What an ingest ended in: a recording, or a problem (with the upload kept for a mapping or deleted)."""

    recording: Recording | None
    problem: ProblemError | None
    upload_id: uuid.UUID
    upload_state: str
    duplicate_of: Recording | None = None

    @property
    def kept_for_mapping(self) -> bool:
        return self.upload_state == "needs_mapping"


@dataclass(frozen=True)
class _Staged:
    """What ingest needs of an upload row, read in one short transaction."""

    id: uuid.UUID
    run_id: uuid.UUID
    filename: str
    path: Path
    sha256: str | None
    state: str
    inspection: dict[str, Any] | None


@dataclass
class _Parsed:
    """What reading a staged file gave: time data or measured spectra (with the canonical file written to
    a temporary name), or the refusal."""

    data: RecordingData | None = None
    spectrum: SpectrumData | None = None
    canonical_tmp: Path | None = None
    summary: canonical.CanonicalSummary | None = None
    error: IngestError | None = None
    raw_channels: list[dict[str, Any]] = field(default_factory=list)
    unresolved: list[str] = field(default_factory=list)
    mappable: bool = True
    """False for measured spectra: the file describes its channels, so no mapping can fix a refusal."""
    preview: dict[str, list[float | None]] = field(default_factory=dict)
    """The first values of each raw channel (for the mapping step), when kept for a mapping."""
    file_fs_hz: float | None = None
    """The sample rate the file states (None: none), when kept for a mapping."""

    @property
    def kept_for_mapping(self) -> bool:
        return self.error is not None and self.mappable and self.error.code in MAPPING_FIXABLE


def _mapping(options: schemas.IngestOptions) -> list[ChannelMapping] | None:
    if options.mapping is None:
        return None
    return [
        ChannelMapping(
            raw=m.key,
            name=m.name,
            quantity=m.quantity,
            unit=m.unit,
            axis=m.axis,
            sensor=m.sensor,
            skip=m.skip,
        )
        for m in options.mapping
    ]


def _sha256_file(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def _load_staged(session: Session, upload_id: uuid.UUID) -> _Staged:
    upload = session.get(Upload, upload_id)
    if upload is None:
        raise ProblemError(404, f"upload {upload_id} not found")
    if upload.state == "ingested":
        raise ProblemError(409, f"upload {upload.id} was already ingested as recording {upload.recording_id}")
    if upload.state not in LIVE_STATES:
        raise ProblemError(409, f"upload {upload.id} is {upload.state}")
    if upload.size_bytes is not None and upload.received_bytes != upload.size_bytes:
        raise ProblemError(
            409,
            f"{upload.filename}: {upload.received_bytes} of {upload.size_bytes} bytes received; send the rest first",
            extra={"received_bytes": upload.received_bytes},
        )
    path = Path(upload.staging_path)
    if not path.is_file() or path.stat().st_size != upload.received_bytes:
        have = path.stat().st_size if path.is_file() else 0
        raise ProblemError(
            409,
            f"{upload.filename}: {upload.received_bytes} bytes were received but {have} are staged (lost in a "
            f"restart before they reached the disk); send the file again from offset {have}",
            extra={"received_bytes": have},
        )
    return _Staged(
        id=upload.id,
        run_id=upload.run_id,
        filename=upload.filename,
        path=path,
        sha256=upload.sha256,
        state=upload.state,
        inspection=upload.inspection,
    )


def _find_duplicate(session: Session, equipment_id: uuid.UUID, sha256: str) -> Recording | None:
    return session.scalars(
        select(Recording)
        .join(Run, Recording.run_id == Run.id)
        .join(Campaign, Run.campaign_id == Campaign.id)
        .where(Campaign.equipment_id == equipment_id, Recording.original_sha256 == sha256)
    ).first()


def _raw_channels_of(path: Path, filename: str) -> list[dict[str, Any]]:
    """The raw channels of a refused file, for the mapping form (header only; [] when even that fails)."""
    from dmhub.ingest import probe_recording

    try:
        layout = probe_recording(path, filename=filename)
    except (IngestError, ValueError, OSError):
        return []
    return [c.to_dict() for c in layout.raw_channels]


def _preview_of(path: Path, filename: str) -> tuple[dict[str, list[float | None]], float | None]:
    """The first values of every raw channel of a refused file, for the mapping table ({} when the file
    cannot even be probed), and the sample rate the file states itself (None: it states none, so the
    form may offer the run's)."""
    from dmhub.ingest import probe_recording
    from dmhub.ingest.value_preview import first_values

    try:
        layout = probe_recording(path, filename=filename)
    except (IngestError, ValueError, OSError):
        return {}, None
    stated = layout.fs_hz
    if stated is None:
        stated = next((c.fs_hz for c in layout.raw_channels if c.fs_hz is not None), None)
    return first_values(layout), stated


def _parse(blobs: BlobStore, staged: _Staged, options: schemas.IngestOptions, max_bytes: int) -> _Parsed:
    """Read the staged file and write its canonical HDF5 to a temporary file (no database access).
    Measured spectra (UFF 58 PSD, auto spectra, FRFs …) are read by :mod:`dmhub.measurements.spectra`."""
    from dmhub.ingest import open_recording

    try:
        if measured_spectra.is_spectrum_upload(staged.path, staged.filename):
            try:
                spectrum, tmp = measured_spectra.parse_spectrum_upload(
                    blobs, staged.path, staged.filename, options, max_bytes, max_data_bytes_for(max_bytes)
                )
            except IngestError as err:
                return _Parsed(error=err, mappable=False)
            return _Parsed(spectrum=spectrum, canonical_tmp=tmp)
        data = open_recording(
            staged.path,
            filename=staged.filename,
            fs_hz=options.fs_hz,
            mapping=_mapping(options),
            max_bytes=max_bytes,
            max_data_bytes=max_data_bytes_for(max_bytes),
        )
        fh, canonical_tmp = blobs.temporary_file()
        try:
            # HDF5 writes the file by its name with its own driver (a Python file object would route every
            # write through Python); this descriptor lets the flusher sync the same file meanwhile
            with fh, WritebackFlusher(fh.fileno()):
                summary = canonical.write_canonical(data, canonical_tmp)
        except BaseException:
            canonical_tmp.unlink(missing_ok=True)
            raise
    except NeedsMappingError as err:
        return _Parsed(
            error=err, raw_channels=[c.to_dict() for c in err.raw_channels], unresolved=list(err.unresolved)
        )
    except IngestError as err:
        raw = _raw_channels_of(staged.path, staged.filename) if err.code in MAPPING_FIXABLE else []
        return _Parsed(error=err, raw_channels=raw)
    except MemoryError:
        err = IngestError(
            "too_large",
            f"{staged.filename}: the data do not fit in the server's memory; split the recording",
            file=staged.filename,
        )
        return _Parsed(error=err)
    return _Parsed(data=data, canonical_tmp=canonical_tmp, summary=summary)


def _keep_for_mapping(session: Session, staged: _Staged, parsed: _Parsed, sha256: str) -> str:
    """Leave the upload waiting for a mapping with what the form needs; returns its state."""
    err = parsed.error
    assert err is not None
    upload = session.get(Upload, staged.id)
    if upload is None or upload.state not in LIVE_STATES:
        return upload.state if upload is not None else "deleted"
    previous = upload.inspection or {}
    raw = parsed.raw_channels or list(previous.get("raw_channels", []))
    unresolved = parsed.unresolved or ([err.channel] if err.channel else [])
    upload.state = "needs_mapping"
    upload.sha256 = sha256
    upload.inspection = {
        "raw_channels": raw,
        "preview": parsed.preview or previous.get("preview", {}),
        "file_fs_hz": parsed.file_fs_hz,
        "unresolved": unresolved,
        "detail": err.detail,
        "code": err.code,
        "last_error": err.to_dict(),
    }
    session.flush()
    return upload.state


def _store(
    session: Session,
    blobs: BlobStore,
    staged: _Staged,
    parsed: _Parsed,
    sha256: str,
    options: schemas.IngestOptions,
    actor: Principal | None,
    project_id: uuid.UUID | None,
) -> Recording:
    """Adopt the blobs and insert the recording; the upload's state changes only if nobody else ingested
    it meanwhile (else 409, and the blobs this call created are removed again)."""
    canonical_tmp = parsed.canonical_tmp
    assert canonical_tmp is not None
    created: list[BlobInfo] = []
    try:
        canonical_blob = blobs.adopt(canonical_tmp)
        created.append(canonical_blob)
        try:
            second_name = blobs.link_for_adoption(staged.path)
        except FileNotFoundError:
            raise ProblemError(
                409, f"upload {staged.id} was ingested or deleted by another request meanwhile"
            ) from None
        original_blob = blobs.adopt(second_name, sha256=sha256)
        created.append(original_blob)
        claimed = session.execute(
            update(Upload)
            .where(Upload.id == staged.id, Upload.state.in_(LIVE_STATES))
            .values(state="ingested", sha256=sha256, inspection=None, updated_at=utcnow())
        )
        if claimed.rowcount != 1:  # type: ignore[attr-defined]
            raise ProblemError(
                409, f"upload {staged.id} was ingested or deleted by another request meanwhile"
            )
        actor_id = actor.user.id if actor is not None else None
        if parsed.spectrum is not None:
            recording = measured_spectra.recording_row(
                parsed.spectrum,
                run_id=staged.run_id,
                upload_id=staged.id,
                filename=staged.filename,
                canonical=canonical_blob,
                original=original_blob,
                actor_id=actor_id,
            )
            recording.source_metadata = _jsonable(dict(parsed.spectrum.metadata))
        else:
            recording = _time_recording_row(
                parsed, staged, canonical_blob, original_blob, blobs, options, actor_id
            )
        session.add(recording)
        session.flush()
        session.execute(update(Upload).where(Upload.id == staged.id).values(recording_id=recording.id))
        if actor is not None:
            audit.record(
                session,
                actor,
                "recording.uploaded",
                recording,
                project_id=project_id,
                details={"filename": staged.filename, "sha256": original_blob.sha256},
            )
        session.flush()
    except BaseException:
        # Undo the blobs this call created (content-addressed: only those no other row points at).
        for info in created:
            if info.created:
                blobs.delete(info.sha256)
        canonical_tmp.unlink(missing_ok=True)
        raise
    return recording


def _time_recording_row(
    parsed: _Parsed,
    staged: _Staged,
    canonical_blob: BlobInfo,
    original_blob: BlobInfo,
    blobs: BlobStore,
    options: schemas.IngestOptions,
    actor_id: uuid.UUID | None,
) -> Recording:
    data, summary = parsed.data, parsed.summary
    assert data is not None and summary is not None
    return Recording(
        run_id=staged.run_id,
        kind="uploaded",
        original_filename=staged.filename,
        source_format=str(data.metadata.get("source_format", "unknown"))[:32],
        fs_hz=data.fs_hz,
        n_samples=data.n_samples,
        t0_s=data.t0_s,
        start_time=data.start_time,
        content_sha256=canonical_blob.sha256,
        original_sha256=original_blob.sha256,
        size_bytes=canonical_blob.size_bytes,
        sample_layout=canonical.sample_layout(blobs.path_for(canonical_blob.sha256)),
        source_metadata=_jsonable(dict(data.metadata)),
        provenance={
            "software": f"dmhub {__version__}",
            "upload_id": str(staged.id),
            "original_sha256": original_blob.sha256,
            "original_size_bytes": original_blob.size_bytes,
            "fs_hz_given": options.fs_hz,
            "mapping": [m.model_dump() for m in options.mapping] if options.mapping else None,
            "summary": {"min": summary.min, "max": summary.max, "mean": summary.mean, "rms": summary.rms},
        },
        created_by_id=actor_id,
        channels=[
            RecordingChannel(
                index=i,
                name=c.name,
                quantity=c.quantity,
                unit=c.si_unit,
                original_unit=c.unit,
                scale_to_si=c.scale_to_si,
                sensor=c.sensor,
                axis=c.axis,
            )
            for i, c in enumerate(data.channels)
        ],
    )


def _jsonable(d: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, float) and (v != v or v in (float("inf"), float("-inf"))):
            out[str(k)] = str(v)
        elif isinstance(v, (str, int, float, bool)) or v is None:
            out[str(k)] = v
        else:
            out[str(k)] = str(v)
    return out


def _duplicate_problem(session: Session, staged: _Staged, duplicate: Recording) -> ProblemError:
    dup_run = session.get(Run, duplicate.run_id)
    return ProblemError(
        409,
        f"{staged.filename}: the same content was already uploaded as '{duplicate.original_filename}' "
        f"(recording {duplicate.id} of run '{dup_run.name if dup_run else duplicate.run_id}')",
        slug="ingest/duplicate",
        extra={"code": "duplicate", "recording_id": str(duplicate.id)},
    )


_ingesting_lock = threading.Lock()
_ingesting: set[uuid.UUID] = set()
"""Uploads a request of this process is ingesting (a second concurrent ingest is refused with 409; across
processes the conditional state change in :func:`_store` decides)."""


@contextmanager
def _ingesting_alone(upload_id: uuid.UUID) -> Iterator[None]:
    """Hold ``upload_id`` as being ingested by this request; 409 if another request of this process is."""
    with _ingesting_lock:
        if upload_id in _ingesting:
            raise ProblemError(
                409, f"upload {upload_id} is being ingested by another request; wait for its answer"
            )
        _ingesting.add(upload_id)
    try:
        yield
    finally:
        with _ingesting_lock:
            _ingesting.discard(upload_id)


def _ingest(
    transaction: Callable[[], Any],
    *,
    blobs: BlobStore,
    equipment_id: uuid.UUID,
    upload_id: uuid.UUID,
    options: schemas.IngestOptions,
    max_bytes: int,
    actor: Principal | None,
    project_id: uuid.UUID | None,
) -> IngestOutcome:
    """The ingest steps, each database step in ``transaction()`` (a context manager giving a session)."""
    with transaction() as session:
        staged = _load_staged(session, upload_id)
    sha256 = staged.sha256 or _sha256_file(staged.path)
    with transaction() as session:
        duplicate = _find_duplicate(session, equipment_id, sha256)
        if duplicate is not None:
            problem = _duplicate_problem(session, staged, duplicate)
            upload = session.get(Upload, staged.id)
            if upload is not None and upload.state in LIVE_STATES:
                discard_upload(session=session, upload=upload)
            return IngestOutcome(None, problem, staged.id, "deleted", duplicate_of=duplicate)

    parsed = _parse(blobs, staged, options, max_bytes)
    if parsed.kept_for_mapping:
        previous = staged.inspection or {}
        kept = previous.get("preview")
        if isinstance(kept, dict) and kept:
            parsed.preview, parsed.file_fs_hz = kept, previous.get("file_fs_hz")
        else:
            parsed.preview, parsed.file_fs_hz = _preview_of(staged.path, staged.filename)

    with transaction() as session:
        if parsed.error is not None:
            err = parsed.error
            mappable = parsed.raw_channels or (staged.inspection or {}).get("raw_channels")
            if parsed.kept_for_mapping and mappable:
                state = _keep_for_mapping(session, staged, parsed, sha256)
                return IngestOutcome(None, _with_channels(ingest_problem(err), parsed), staged.id, state)
            upload = session.get(Upload, staged.id)
            if upload is not None and upload.state in LIVE_STATES:
                discard_upload(session=session, upload=upload)
            status = 413 if err.code == "too_large" else 422
            return IngestOutcome(None, ingest_problem(err, status=status), staged.id, "deleted")
        recording = _store(session, blobs, staged, parsed, sha256, options, actor, project_id)
    # the row that points at the adopted original is committed: the staged name can go
    staged.path.unlink(missing_ok=True)
    return IngestOutcome(recording, None, staged.id, "ingested")


def _with_channels(problem: ProblemError, parsed: _Parsed) -> ProblemError:
    if parsed.raw_channels and "raw_channels" not in problem.extra:
        problem.extra["raw_channels"] = parsed.raw_channels
        problem.extra["unresolved"] = parsed.unresolved
    problem.extra["preview"] = parsed.preview
    problem.extra["file_fs_hz"] = parsed.file_fs_hz
    return problem


def ingest_staged(
    *,
    db: Database,
    blobs: BlobStore,
    equipment_id: uuid.UUID,
    upload_id: uuid.UUID,
    options: schemas.IngestOptions,
    max_bytes: int,
    actor: Principal | None,
    project_id: uuid.UUID | None,
) -> IngestOutcome:
    """Turn a fully received upload into a recording, or say why not — each database step a short
    transaction of its own, none open while the file is read and converted. A second concurrent ingest of
    the same upload in this process is a 409 at once."""
    with _ingesting_alone(upload_id):
        return _ingest(
            db.session,
            blobs=blobs,
            equipment_id=equipment_id,
            upload_id=upload_id,
            options=options,
            max_bytes=max_bytes,
            actor=actor,
            project_id=project_id,
        )


def ingest_upload(
    *,
    session: Session,
    blobs: BlobStore,
    equipment_id: uuid.UUID,
    upload: Upload,
    options: schemas.IngestOptions,
    max_bytes: int,
    actor: Principal | None = None,
    project_id: uuid.UUID | None = None,
) -> IngestOutcome:
    """:func:`ingest_staged` inside the caller's session (its transaction commits everything at once)."""

    @contextmanager
    def same_session() -> Iterator[Session]:
        yield session

    session.flush()
    return _ingest(
        same_session,
        blobs=blobs,
        equipment_id=equipment_id,
        upload_id=upload.id,
        options=options,
        max_bytes=max_bytes,
        actor=actor,
        project_id=project_id,
    )


def stage_local_file(*, upload: Upload, source: Path) -> None:
    """Fill an upload from a file on the server (the demo loader and CLI imports use the same path as a
    browser upload from here on)."""
    import shutil

    shutil.copyfile(source, upload.staging_path)
    upload.received_bytes = Path(upload.staging_path).stat().st_size
    upload.size_bytes = upload.received_bytes


def ingest_local_file(
    *,
    session: Session,
    blobs: BlobStore,
    equipment: Any,
    run: Run,
    source: Path,
    max_bytes: int,
    actor_id: uuid.UUID | None,
    options: schemas.IngestOptions | None = None,
) -> IngestOutcome:
    """A file on the server through the same upload → ingest path as a browser upload (demo loader, tests):
    :func:`create_upload`, :func:`stage_local_file`, :func:`ingest_upload`."""
    upload = create_upload(
        session=session,
        blobs=blobs,
        run=run,
        filename=source.name,
        size_bytes=None,
        max_bytes=max_bytes,
        actor_id=actor_id,
    )
    stage_local_file(upload=upload, source=source)
    outcome = ingest_upload(
        session=session,
        blobs=blobs,
        equipment_id=equipment.id,
        upload=upload,
        options=options or schemas.IngestOptions(),
        max_bytes=max_bytes,
    )
    if outcome.recording is not None and actor_id is not None:
        outcome.recording.created_by_id = actor_id
    return outcome
