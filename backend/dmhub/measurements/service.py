"""Campaigns, runs, uploads and recordings: the business logic (no HTTP, no numpy arithmetic here).

Upload life cycle (nothing is half-saved):

1. ``create_upload`` — an :class:`Upload` row in state ``receiving`` and an empty staging file in the
   blob store's temporary folder.
2. ``append_upload`` — bytes are streamed to the staging file at the given offset (resumable: a client
   that lost its connection asks for ``received_bytes`` and continues from there).
3. ``ingest_upload`` — the staging file is inspected by the format readers; if channels need describing
   the upload waits in state ``needs_mapping`` with the raw channels listed; if the file is rejected the
   upload row and the staging file are deleted (no row, no blob remains); otherwise the samples are
   streamed into the canonical HDF5 (validated block by block), the original file and the canonical file
   become content-addressed blobs, and the :class:`Recording` rows are written in the same transaction.
"""

from __future__ import annotations

import hashlib
import os
import uuid
from collections.abc import AsyncIterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub import __version__
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobInfo, BlobStore, WritebackFlusher
from dmhub.equipment.models import Equipment
from dmhub.ingest import canonical
from dmhub.ingest.base import ChannelMapping, IngestError, NeedsMappingError, RecordingData
from dmhub.ingest.safety import safe_filename
from dmhub.measurements import schemas
from dmhub.measurements.models import Campaign, Recording, RecordingChannel, Run, Upload

# -- campaigns ------------------------------------------------------------------------------------------------


def create_campaign(*, session: Session, equipment: Equipment, data: schemas.CampaignCreate) -> Campaign:
    campaign = Campaign(
        equipment_id=equipment.id,
        name=data.name,
        date=data.date,
        facility=data.facility,
        method=data.method,
        setup=data.setup.model_dump(mode="json"),
        notes=data.notes,
    )
    session.add(campaign)
    session.flush()
    return campaign


def update_campaign(*, session: Session, campaign: Campaign, data: schemas.CampaignUpdate) -> Campaign:
    for key, value in data.model_dump(exclude_unset=True).items():
        if key == "setup" and value is not None:
            value = schemas.CampaignSetup.model_validate(value).model_dump(mode="json")
        if value is not None:
            setattr(campaign, key, value)
    session.flush()
    return campaign


def list_campaigns(*, session: Session, equipment: Equipment) -> Sequence[Campaign]:
    stmt = (
        select(Campaign).where(Campaign.equipment_id == equipment.id).order_by(Campaign.date, Campaign.name)
    )
    return session.scalars(stmt).all()


def campaign_read(c: Campaign) -> schemas.CampaignRead:
    return schemas.CampaignRead.model_validate(
        {
            "id": c.id,
            "equipment_id": c.equipment_id,
            "name": c.name,
            "date": c.date,
            "facility": c.facility,
            "method": c.method,
            "setup": c.setup,
            "notes": c.notes,
            "created_at": c.created_at,
            "updated_at": c.updated_at,
        }
    )


# -- runs -----------------------------------------------------------------------------------------------------


def _check_background_links(
    *,
    session: Session,
    campaign: Campaign,
    run_id: uuid.UUID | None,
    before: uuid.UUID | None,
    after: uuid.UUID | None,
) -> None:
    for field, bg_id in (("background_before_id", before), ("background_after_id", after)):
        if bg_id is None:
            continue
        bg = session.get(Run, bg_id)
        bg_campaign = session.get(Campaign, bg.campaign_id) if bg is not None else None
        if bg is None or bg_campaign is None or bg_campaign.equipment_id != campaign.equipment_id:
            raise ProblemError(
                422,
                f"{field}: run {bg_id} is not a run of this equipment",
                errors=[{"loc": ["body", field], "msg": "not a run of this equipment"}],
            )
        if bg.role != "background":
            raise ProblemError(
                422,
                f"{field}: run '{bg.name}' is an operating run, not a background run",
                errors=[{"loc": ["body", field], "msg": "the linked run must have role 'background'"}],
            )
        if run_id is not None and bg.id == run_id:
            raise ProblemError(422, f"{field}: a run cannot be its own background")


def create_run(*, session: Session, campaign: Campaign, data: schemas.RunCreate) -> Run:
    if data.role == "background" and (data.background_before_id or data.background_after_id):
        raise ProblemError(422, "a background run cannot itself have background runs")
    _check_background_links(
        session=session,
        campaign=campaign,
        run_id=None,
        before=data.background_before_id,
        after=data.background_after_id,
    )
    run = Run(
        campaign_id=campaign.id,
        name=data.name,
        role=data.role,
        condition=data.condition.model_dump(mode="json"),
        speed_rad_s=data.condition.speed_rad_s,
        acquisition=data.acquisition.model_dump(mode="json"),
        background_before_id=data.background_before_id,
        background_after_id=data.background_after_id,
        notes=data.notes,
    )
    session.add(run)
    session.flush()
    return run


def update_run(*, session: Session, campaign: Campaign, run: Run, data: schemas.RunUpdate) -> Run:
    values = data.model_dump(exclude_unset=True)
    _check_background_links(
        session=session,
        campaign=campaign,
        run_id=run.id,
        before=values.get("background_before_id"),
        after=values.get("background_after_id"),
    )
    for key, value in values.items():
        if key == "condition" and value is not None:
            cond = schemas.OperatingCondition.model_validate(value)
            run.condition = cond.model_dump(mode="json")
            run.speed_rad_s = cond.speed_rad_s
        elif key == "acquisition" and value is not None:
            run.acquisition = schemas.Acquisition.model_validate(value).model_dump(mode="json")
        elif key in ("background_before_id", "background_after_id") or value is not None:
            setattr(run, key, value)
    session.flush()
    return run


def list_runs(*, session: Session, campaign: Campaign) -> Sequence[Run]:
    stmt = select(Run).where(Run.campaign_id == campaign.id).order_by(Run.created_at, Run.name)
    return session.scalars(stmt).all()


def run_read(r: Run) -> schemas.RunRead:
    return schemas.RunRead.model_validate(
        {
            "id": r.id,
            "campaign_id": r.campaign_id,
            "name": r.name,
            "role": r.role,
            "condition": r.condition,
            "acquisition": r.acquisition,
            "background_before_id": r.background_before_id,
            "background_after_id": r.background_after_id,
            "notes": r.notes,
            "created_at": r.created_at,
        }
    )


# -- uploads --------------------------------------------------------------------------------------------------


def ingest_problem(err: IngestError, *, status: int = 422) -> ProblemError:
    """An ingest error as a problem document: the code, the file and the channel are machine-readable."""
    extra: dict[str, Any] = {"code": err.code, "file": err.file, "channel": err.channel}
    if isinstance(err, NeedsMappingError):
        extra["raw_channels"] = [c.to_dict() for c in err.raw_channels]
        extra["unresolved"] = list(err.unresolved)
    return ProblemError(
        status, err.detail, title=err.title, slug=f"ingest/{err.code.replace('_', '-')}", extra=extra
    )


def create_upload(
    *,
    session: Session,
    blobs: BlobStore,
    run: Run,
    filename: str,
    size_bytes: int | None,
    max_bytes: int,
    actor_id: uuid.UUID | None,
) -> Upload:
    try:
        name = safe_filename(filename)
    except IngestError as err:
        raise ingest_problem(err) from None
    if size_bytes is not None and size_bytes > max_bytes:
        raise ProblemError(
            413,
            f"{name}: the file has {size_bytes} bytes, more than the limit of {max_bytes} bytes",
            slug="ingest/too-large",
        )
    fh, path = blobs.temporary_file()
    fh.close()
    upload = Upload(
        run_id=run.id,
        filename=name,
        size_bytes=size_bytes,
        received_bytes=0,
        staging_path=str(path),
        state="receiving",
        created_by_id=actor_id,
    )
    session.add(upload)
    session.flush()
    return upload


async def append_upload(*, upload: Upload, offset: int, chunks: AsyncIterator[bytes], max_bytes: int) -> int:
    """Write the streamed body at ``offset`` (which must equal the bytes already received). Returns the
    new received size. The caller commits the row."""
    if upload.state not in ("receiving",):
        raise ProblemError(409, f"upload {upload.id} is {upload.state}; it takes no more data")
    if offset != upload.received_bytes:
        raise ProblemError(
            409,
            f"the upload has {upload.received_bytes} bytes; send the next part from offset {upload.received_bytes}, "
            f"not {offset}",
            extra={"received_bytes": upload.received_bytes},
        )
    path = Path(upload.staging_path)
    limit = upload.size_bytes if upload.size_bytes is not None else max_bytes
    received = upload.received_bytes
    # A body that starts at 0 is hashed as it arrives, which saves a pass over a large file at ingest;
    # a resumed upload is hashed at ingest (a hash state cannot be carried across requests).
    digest = hashlib.sha256() if offset == 0 else None
    upload.sha256 = None
    with open(path, "r+b" if path.exists() else "w+b") as fh, WritebackFlusher(fh.fileno()):
        fh.seek(received)
        fh.truncate()
        async for chunk in chunks:
            if not chunk:
                continue
            received += len(chunk)
            if received > limit:
                fh.truncate(upload.received_bytes)
                what = "the declared size" if upload.size_bytes is not None else "the upload size limit"
                raise ProblemError(
                    413,
                    f"{upload.filename}: more than {limit} bytes ({what}); split the recording or ask for a higher limit",
                    slug="ingest/too-large",
                    extra={"code": "too_large", "file": upload.filename},
                )
            fh.write(chunk)
            if digest is not None:
                digest.update(chunk)
        fh.flush()
        os.fsync(fh.fileno())
    upload.received_bytes = received
    if digest is not None:
        upload.sha256 = digest.hexdigest()
    return received


def discard_upload(*, session: Session, upload: Upload) -> None:
    Path(upload.staging_path).unlink(missing_ok=True)
    session.delete(upload)
    session.flush()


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


MAPPING_FIXABLE = frozenset(
    {"bad_mapping", "unit_mismatch", "unknown_unit", "duplicate_channel", "bad_channel_name", "no_channels"}
)
"""Ingest errors that a corrected channel mapping can fix: the waiting upload is kept for another try."""


@dataclass
class IngestOutcome:
    recording: Recording | None
    problem: ProblemError | None
    duplicate_of: Recording | None = None


def ingest_upload(
    *,
    session: Session,
    blobs: BlobStore,
    equipment: Equipment,
    run: Run,
    upload: Upload,
    options: schemas.IngestOptions,
    max_bytes: int,
    actor_id: uuid.UUID | None,
) -> IngestOutcome:
    """Turn a fully received upload into a recording, or say why not.

    Returns the problem instead of raising so that the caller's transaction can commit the deletion of a
    rejected upload (or the ``needs_mapping`` state) together with the error response.
    """
    from dmhub.ingest import open_recording

    if upload.state == "ingested":
        raise ProblemError(409, f"upload {upload.id} was already ingested as recording {upload.recording_id}")
    if upload.size_bytes is not None and upload.received_bytes != upload.size_bytes:
        raise ProblemError(
            409,
            f"{upload.filename}: {upload.received_bytes} of {upload.size_bytes} bytes received; send the rest first",
            extra={"received_bytes": upload.received_bytes},
        )
    staging = Path(upload.staging_path)
    original_sha = upload.sha256 or _sha256_file(staging)

    duplicate = session.scalars(
        select(Recording)
        .join(Run, Recording.run_id == Run.id)
        .join(Campaign, Run.campaign_id == Campaign.id)
        .where(Campaign.equipment_id == equipment.id, Recording.original_sha256 == original_sha)
    ).first()
    if duplicate is not None:
        discard_upload(session=session, upload=upload)
        dup_run = session.get(Run, duplicate.run_id)
        return IngestOutcome(
            None,
            ProblemError(
                409,
                f"{upload.filename}: the same content was already uploaded as '{duplicate.original_filename}' "
                f"(recording {duplicate.id} of run '{dup_run.name if dup_run else duplicate.run_id}')",
                slug="ingest/duplicate",
                extra={"code": "duplicate", "recording_id": str(duplicate.id)},
            ),
            duplicate_of=duplicate,
        )

    # Measured spectra (UFF 58 PSD / auto spectrum / FRF …) are a recording kind of their own (issue #14):
    # routed to their own service before the time-series readers, which would refuse them.
    from dmhub.measurements import spectra as measured_spectra

    if measured_spectra.is_spectrum_upload(staging, upload.filename):
        return measured_spectra.ingest_spectrum_upload(
            session=session,
            blobs=blobs,
            run=run,
            upload=upload,
            options=options,
            original_sha=original_sha,
            max_bytes=max_bytes,
            actor_id=actor_id,
        )

    try:
        recording_data: RecordingData = open_recording(
            staging,
            filename=upload.filename,
            fs_hz=options.fs_hz,
            mapping=_mapping(options),
            max_bytes=max_bytes,
        )
        fh, canonical_tmp = blobs.temporary_file()
        try:
            # HDF5 writes the file by its name with its own driver (a Python file object would route every
            # write through Python); this descriptor lets the flusher sync the same file meanwhile
            with fh, WritebackFlusher(fh.fileno()):
                summary = canonical.write_canonical(recording_data, canonical_tmp)
        except BaseException:
            canonical_tmp.unlink(missing_ok=True)
            raise
    except NeedsMappingError as err:
        upload.state = "needs_mapping"
        upload.inspection = {
            "raw_channels": [c.to_dict() for c in err.raw_channels],
            "unresolved": list(err.unresolved),
            "detail": err.detail,
        }
        upload.sha256 = original_sha
        session.flush()
        return IngestOutcome(None, ingest_problem(err))
    except IngestError as err:
        if upload.state == "needs_mapping" and options.mapping is not None and err.code in MAPPING_FIXABLE:
            # A wrong entry in the mapping form: keep the (possibly large) file waiting for a better one.
            upload.inspection = {**(upload.inspection or {}), "last_error": err.to_dict()}
            session.flush()
            return IngestOutcome(None, ingest_problem(err))
        discard_upload(session=session, upload=upload)
        status = 413 if err.code == "too_large" else 422
        return IngestOutcome(None, ingest_problem(err, status=status))

    created: list[BlobInfo] = []
    try:
        canonical_blob = blobs.adopt(canonical_tmp)
        created.append(canonical_blob)
        original_blob = blobs.adopt(staging, sha256=original_sha)
        created.append(original_blob)
        recording = Recording(
            run_id=run.id,
            kind="uploaded",
            original_filename=upload.filename,
            source_format=str(recording_data.metadata.get("source_format", "unknown"))[:32],
            fs_hz=recording_data.fs_hz,
            n_samples=recording_data.n_samples,
            t0_s=recording_data.t0_s,
            start_time=recording_data.start_time,
            content_sha256=canonical_blob.sha256,
            original_sha256=original_blob.sha256,
            size_bytes=canonical_blob.size_bytes,
            sample_layout=canonical.sample_layout(blobs.path_for(canonical_blob.sha256)),
            source_metadata=_jsonable(dict(recording_data.metadata)),
            provenance={
                "software": f"dmhub {__version__}",
                "upload_id": str(upload.id),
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
                for i, c in enumerate(recording_data.channels)
            ],
        )
        session.add(recording)
        session.flush()
        upload.state = "ingested"
        upload.sha256 = original_sha
        upload.recording_id = recording.id
        upload.inspection = None
        session.flush()
    except BaseException:
        # Undo the blobs this call created (content-addressed: only those no other row points at).
        for info in created:
            if info.created:
                blobs.delete(info.sha256)
        raise
    return IngestOutcome(recording, None)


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


def recording_read(r: Recording) -> schemas.RecordingRead:
    return schemas.RecordingRead.model_validate(
        {
            "id": r.id,
            "run_id": r.run_id,
            "kind": r.kind,
            "original_filename": r.original_filename,
            "source_format": r.source_format,
            "fs_hz": r.fs_hz,
            "n_samples": r.n_samples,
            "duration_s": r.duration_s,
            "t0_s": r.t0_s,
            "start_time": r.start_time,
            "content_sha256": r.content_sha256,
            "original_sha256": r.original_sha256,
            "size_bytes": r.size_bytes,
            "channels": [schemas.ChannelRead.model_validate(c) for c in r.channels],
            "source_metadata": r.source_metadata,
            "provenance": r.provenance,
            "created_at": r.created_at,
        }
    )


def list_recordings(*, session: Session, run: Run) -> Sequence[Recording]:
    return session.scalars(
        select(Recording).where(Recording.run_id == run.id).order_by(Recording.created_at)
    ).all()


def preview(
    *,
    recording: Recording,
    blobs: BlobStore,
    t_start: float | None,
    t_end: float | None,
    channels: list[str] | None,
    max_points: int,
) -> schemas.PreviewRead:
    known = [c.name for c in recording.channels]
    if channels:
        unknown = [c for c in channels if c not in known]
        if unknown:
            raise ProblemError(
                422,
                f"unknown channel(s) {', '.join(unknown)}; this recording has {', '.join(known)}",
                errors=[{"loc": ["query", "channels"], "msg": f"unknown channel {u}"} for u in unknown],
            )
    try:
        pv = canonical.preview_canonical(
            blobs.path_for(recording.content_sha256),
            max_points=max_points,
            channels=channels or None,
            t_start=t_start,
            t_end=t_end,
        )
    except ValueError as err:
        raise ProblemError(422, str(err), errors=[{"loc": ["query", "t_end"], "msg": str(err)}]) from None
    out = []
    for i, name in enumerate(pv.channel_names):
        out.append(
            schemas.PreviewChannel(
                name=name,
                unit=pv.si_units[i],
                time_s=pv.time_s[i].tolist(),
                values=pv.values[i].astype(float).tolist(),
            )
        )
    t = pv.time_s
    return schemas.PreviewRead(
        recording_id=recording.id,
        t_start_s=float(t.min()),
        t_end_s=float(t.max()),
        bucket_samples=pv.bucket_samples,
        channels=out,
    )


def _quantity_label(channel: RecordingChannel) -> str:
    """``force`` → ``Force``; a channel of no named quantity is labelled by its name."""
    q = (channel.quantity or "").replace("_", " ").strip()
    return q[:1].upper() + q[1:] if q and q != "other" else channel.name


def figure(
    *,
    recording: Recording,
    blobs: BlobStore,
    channels: list[str] | None,
    t_start_s: float | None,
    t_end_s: float | None,
    max_points: int,
) -> dict[str, Any]:
    """The standard time-series figure of a window of the recording (:mod:`dmhub.figures.timeseries`):
    min/max envelopes of at most ``max_points`` points per channel, one row per unit, time [s] on the
    recording's time axis. The window is read block by block; the record is never wholly in memory."""
    from dmhub.figures import to_json_dict
    from dmhub.figures.decimate import sample_window
    from dmhub.figures.timeseries import decimate_blocks, timeseries_figure_from_series

    known = {c.name: c for c in recording.channels}
    if channels:
        unknown = [c for c in channels if c not in known]
        if unknown:
            raise ProblemError(
                422,
                f"unknown channel(s) {', '.join(unknown)}; this recording has {', '.join(known)}",
                errors=[{"loc": ["query", "channel"], "msg": f"unknown channel {u}"} for u in unknown],
            )
    if t_start_s is not None and t_end_s is not None and not t_end_s > t_start_s:
        msg = f"t_end_s={t_end_s:g} must be after t_start_s={t_start_s:g}"
        raise ProblemError(422, msg, errors=[{"loc": ["query", "t_end_s"], "msg": msg}])
    names = list(dict.fromkeys(channels)) if channels else [c.name for c in recording.channels]
    rec = canonical.read_canonical(blobs.path_for(recording.content_sha256)).select(names)
    t0, fs, n = rec.t0_s, rec.fs_hz, rec.n_samples
    end = t0 + (n - 1) / fs
    i0, i1 = 0, n
    if t_start_s is not None or t_end_s is not None:
        lo = t0 if t_start_s is None else t_start_s
        hi = end if t_end_s is None else t_end_s
        i0, i1 = sample_window(n, fs, t0_s=t0, time_range_s=(lo, hi)) if hi > lo else (0, 0)
        if i1 <= i0:
            msg = f"the window {lo:g} … {hi:g} s holds no sample of this recording ({t0:g} … {end:g} s)"
            raise ProblemError(422, msg, errors=[{"loc": ["query", "t_start_s"], "msg": msg}])
    series = decimate_blocks(
        rec.iter_blocks(start=i0, stop=i1),
        fs=fs,
        t0_s=t0,
        start_index=i0,
        stop_index=i1,
        max_points=max_points,
    )
    chosen = [known[name] for name in names]
    fig = timeseries_figure_from_series(
        series,
        fs=fs,
        n_samples=n,
        t0_s=t0,
        units=[c.unit for c in chosen],
        channel_names=names,
        quantity=[_quantity_label(c) for c in chosen],
        arrangement="units",
        title=f"{recording.original_filename} — time series",
        extra_meta={"recording_id": str(recording.id)},
    )
    return to_json_dict(fig)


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
    equipment: Equipment,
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
    return ingest_upload(
        session=session,
        blobs=blobs,
        equipment=equipment,
        run=run,
        upload=upload,
        options=options or schemas.IngestOptions(),
        max_bytes=max_bytes,
        actor_id=actor_id,
    )
