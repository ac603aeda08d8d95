"""Creating and receiving an upload: an :class:`~dmhub.measurements.models.Upload` row in state
``receiving`` and its staging file; bytes appended at an offset, fsynced and checkpointed every
:data:`CHECKPOINT_BYTES` in a short transaction of their own, so a client resumes after a lost connection
or a server restart. :mod:`dmhub.measurements.uploads` ingests what was received."""

from __future__ import annotations

import hashlib
import logging
import os
import time
import uuid
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

from fastapi.concurrency import run_in_threadpool
from sqlalchemy import select, update
from sqlalchemy.orm import Session

from dmhub.core.db import Database
from dmhub.core.errors import ProblemError
from dmhub.core.sqltypes import utcnow
from dmhub.core.storage import BlobStore, WritebackFlusher
from dmhub.ingest.base import IngestError, NeedsMappingError
from dmhub.ingest.safety import safe_filename
from dmhub.measurements.models import Run, Upload

log = logging.getLogger(__name__)

CHECKPOINT_BYTES = 16 * 2**20
"""Received bytes between two durable checkpoints of a streaming upload (fsync + ``received_bytes``)."""

CHECKPOINT_SECONDS = 30.0
"""... or at most this long between two checkpoints of a slow upload, so that a live upload's row is never
older than that: the staging sweep of another server process (:func:`dmhub.measurements.staging.reconcile_staging`) tells a live upload
from an abandoned one by it."""

LIVE_STATES = ("receiving", "needs_mapping")
"""States of an upload whose staged bytes are kept."""


def ingest_problem(err: IngestError, *, status: int = 422) -> ProblemError:
    """An ingest error as a problem document: the code, the file and the channel are machine-readable."""
    extra: dict[str, Any] = {"code": err.code, "file": err.file, "channel": err.channel}
    if isinstance(err, NeedsMappingError):
        extra["raw_channels"] = [c.to_dict() for c in err.raw_channels]
        extra["unresolved"] = list(err.unresolved)
    return ProblemError(
        status, err.detail, title=err.title, slug=f"ingest/{err.code.replace('_', '-')}", extra=extra
    )


# -- creating and receiving -----------------------------------------------------------------------------------


def create_upload(
    *,
    session: Session,
    blobs: BlobStore,
    run: Run,
    filename: str,
    size_bytes: int | None,
    max_bytes: int,
    actor_id: uuid.UUID | None,
    resumable: bool = True,
) -> Upload:
    """A new upload row (flushed, not committed) and its empty staging file."""
    try:
        name = safe_filename(filename)
    except IngestError as err:
        raise ingest_problem(err) from None
    if size_bytes is not None and size_bytes > max_bytes:
        raise ProblemError(
            413,
            f"{name}: the file has {size_bytes} bytes, more than the limit of {max_bytes} bytes",
            slug="ingest/too-large",
            extra={"code": "too_large", "file": name},
        )
    upload_id = uuid.uuid4()
    path = blobs.staging_path(str(upload_id))
    upload = Upload(
        id=upload_id,
        run_id=run.id,
        filename=name,
        size_bytes=size_bytes,
        received_bytes=0,
        staging_path=str(path),
        state="receiving",
        resumable=resumable,
        created_by_id=actor_id,
    )
    session.add(upload)
    session.flush()
    path.touch()
    return upload


def start_upload(
    *,
    db: Database,
    blobs: BlobStore,
    run: Run,
    filename: str,
    size_bytes: int | None,
    max_bytes: int,
    actor_id: uuid.UUID | None,
    resumable: bool,
) -> Upload:
    """:func:`create_upload` committed at once in a transaction of its own (before a body streams)."""
    with db.session() as session:
        return create_upload(
            session=session,
            blobs=blobs,
            run=run,
            filename=filename,
            size_bytes=size_bytes,
            max_bytes=max_bytes,
            actor_id=actor_id,
            resumable=resumable,
        )


_receiving: set[uuid.UUID] = set()
"""Uploads a request of this process is streaming into (a second concurrent part is refused)."""


def _checkpoint(db: Database, upload_id: uuid.UUID, fd: int, received: int, sha256: str | None) -> None:
    os.fsync(fd)
    with db.session() as session:
        session.execute(
            update(Upload)
            .where(Upload.id == upload_id, Upload.state == "receiving")
            .values(received_bytes=received, sha256=sha256, updated_at=utcnow())
        )


def _begin_part(db: Database, upload_id: uuid.UUID) -> Upload:
    """The upload row at the start of a part, with ``received_bytes`` lowered to the staged size if bytes
    were lost (a power cut before their fsync)."""
    with db.session() as session:
        upload = session.get(Upload, upload_id)
        if upload is None:
            raise ProblemError(404, f"upload {upload_id} not found")
        if upload.state != "receiving":
            raise ProblemError(409, f"upload {upload.id} is {upload.state}; it takes no more data")
        path = Path(upload.staging_path)
        if not path.is_file() or path.stat().st_size < upload.received_bytes:
            upload.received_bytes = path.stat().st_size if path.is_file() else 0
            path.touch()
        return upload


def _get_upload(db: Database, upload_id: uuid.UUID) -> Upload:
    with db.session() as session:
        fresh = session.get(Upload, upload_id)
        if fresh is None:
            raise ProblemError(404, f"upload {upload_id} not found")
        return fresh


async def append_upload(
    *,
    db: Database,
    upload_id: uuid.UUID,
    offset: int,
    chunks: AsyncIterator[bytes],
    max_bytes: int,
) -> Upload:
    """Write the streamed body at ``offset`` (which must equal the bytes already received); the bytes are
    durable and counted at every checkpoint and at the end. Returns the upload as committed.

    Every database step runs on a worker thread, never on the event loop: a step that waits for SQLite's
    write lock must not stop the loop, or the requests holding the lock could never finish."""
    upload = await run_in_threadpool(_begin_part, db, upload_id)
    path = Path(upload.staging_path)
    received = upload.received_bytes
    if offset != received:
        raise ProblemError(
            409,
            f"the upload has {received} bytes; send the next part from offset {received}, not {offset}",
            extra={"received_bytes": received},
        )
    if upload_id in _receiving:
        raise ProblemError(409, f"upload {upload_id} is receiving another part; wait for it or resume later")
    limit = upload.size_bytes if upload.size_bytes is not None else max_bytes
    # A body that starts at 0 is hashed as it arrives, which saves a pass over a large file at ingest; a
    # resumed upload is hashed at ingest (a hash state cannot be carried across requests).
    digest = hashlib.sha256() if offset == 0 else None
    start = received
    _receiving.add(upload_id)
    try:
        with open(path, "r+b") as fh, WritebackFlusher(fh.fileno()):
            fh.seek(received)
            fh.truncate()
            since_checkpoint = 0
            last_checkpoint = time.monotonic()
            try:
                async for chunk in chunks:
                    if not chunk:
                        continue
                    if received + len(chunk) > limit:
                        fh.truncate(start)
                        await run_in_threadpool(_checkpoint, db, upload_id, fh.fileno(), start, None)
                        what = (
                            "the declared size" if upload.size_bytes is not None else "the upload size limit"
                        )
                        raise ProblemError(
                            413,
                            f"{upload.filename}: more than {limit} bytes ({what}); split the recording or ask "
                            "for a higher limit",
                            slug="ingest/too-large",
                            extra={"code": "too_large", "file": upload.filename},
                        )
                    fh.write(chunk)
                    received += len(chunk)
                    since_checkpoint += len(chunk)
                    if digest is not None:
                        digest.update(chunk)
                    if (
                        since_checkpoint >= CHECKPOINT_BYTES
                        or time.monotonic() - last_checkpoint >= CHECKPOINT_SECONDS
                    ):
                        fh.flush()
                        await run_in_threadpool(_checkpoint, db, upload_id, fh.fileno(), received, None)
                        since_checkpoint, last_checkpoint = 0, time.monotonic()
            except ProblemError:
                raise
            except BaseException:
                # the client went away (or the server is stopping): keep what arrived, for a resume
                fh.flush()
                await run_in_threadpool(_checkpoint, db, upload_id, fh.fileno(), received, None)
                raise
            fh.flush()
            sha = digest.hexdigest() if digest is not None else None
            await run_in_threadpool(_checkpoint, db, upload_id, fh.fileno(), received, sha)
    finally:
        _receiving.discard(upload_id)
    return await run_in_threadpool(_get_upload, db, upload_id)


def discard_upload(*, session: Session, upload: Upload) -> None:
    """Delete an upload that will not be ingested, with its staged bytes."""
    Path(upload.staging_path).unlink(missing_ok=True)
    session.delete(upload)
    session.flush()


def discard_by_id(*, db: Database, upload_id: uuid.UUID) -> None:
    with db.session() as session:
        upload = session.get(Upload, upload_id)
        if upload is not None and upload.state != "ingested":
            discard_upload(session=session, upload=upload)


def list_pending(*, session: Session, run: Run) -> list[Upload]:
    """A run's uploads that are not ingested yet (receiving, or waiting for a mapping), newest first."""
    return list(
        session.scalars(
            select(Upload)
            .where(Upload.run_id == run.id, Upload.state.in_(LIVE_STATES))
            .order_by(Upload.created_at.desc())
        )
    )
