"""Housekeeping of the staging folder: at start, :func:`reconcile_staging` matches staged files against their
upload rows (a file without a row is deleted, a row without its file is dropped, an upload idle longer than
the expiry is discarded); while serving, :func:`staging_sweeper` repeats that every
:data:`SWEEP_INTERVAL_SECONDS`."""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from datetime import datetime, timedelta
from pathlib import Path

from fastapi.concurrency import run_in_threadpool
from sqlalchemy import select

from dmhub.core.db import Database
from dmhub.core.sqltypes import utcnow
from dmhub.core.storage import BlobStore
from dmhub.measurements.models import Upload
from dmhub.measurements.receiving import LIVE_STATES, discard_upload

log = logging.getLogger(__name__)


# -- housekeeping ---------------------------------------------------------------------------------------------


@dataclass
class StagingReport:
    orphan_files: int = 0
    abandoned_single_requests: int = 0
    expired: int = 0
    lost: int = 0
    shortened: int = 0
    moved: int = 0

    def any(self) -> bool:
        return any(vars(self).values())


def reconcile_staging(
    *,
    db: Database,
    blobs: BlobStore,
    expiry_hours: float,
    stale_seconds: float,
    now: datetime | None = None,
) -> StagingReport:
    """Cross-check the staging folder against the upload rows (at start-up, before serving, and every few
    minutes while serving — :func:`staging_sweeper`):

    * a staged file without a live upload row, untouched for ``stale_seconds``, is deleted (a request killed
      before its row was committed);
    * a single-request upload still ``receiving`` whose bytes stopped arriving ``stale_seconds`` ago is deleted
      with its file (its server was killed: its client never learnt the id). A live upload checkpoints at
      least every :data:`CHECKPOINT_SECONDS`, so another server process sharing the database and blob folder
      never takes it for an abandoned one;
    * an upload untouched for ``expiry_hours`` (``DMHUB_UPLOAD_EXPIRY_HOURS``) is deleted with its file;
    * ``received_bytes`` is lowered to the staged size when fewer bytes reached the disk (a power cut), so
      the client resumes from where the bytes really end; a waiting upload whose file is gone is deleted;
    * files of uploads staged by older versions in the temporary folder are moved to the staging folder.
    """
    report = StagingReport()
    now = now or utcnow()
    cutoff = now - timedelta(hours=expiry_hours)
    stale_cutoff = now - timedelta(seconds=stale_seconds)
    live: set[str] = set()
    with db.session() as session:
        for upload in session.scalars(select(Upload).where(Upload.state.in_(LIVE_STATES))):
            path = blobs.staging_path(str(upload.id))
            old = Path(upload.staging_path)
            if old != path and old.is_file():
                os.replace(old, path)
                report.moved += 1
            if old != path:
                upload.staging_path = str(path)
            if upload.state == "receiving" and not upload.resumable and upload.updated_at <= stale_cutoff:
                report.abandoned_single_requests += 1
                discard_upload(session=session, upload=upload)
                continue
            if upload.updated_at < cutoff:
                report.expired += 1
                discard_upload(session=session, upload=upload)
                continue
            size = path.stat().st_size if path.is_file() else None
            if size is None and upload.state == "needs_mapping":
                report.lost += 1
                discard_upload(session=session, upload=upload)
                continue
            if size is None:
                path.touch()
                size = 0
            if size < upload.received_bytes:
                report.shortened += 1
                upload.received_bytes = size
                upload.sha256 = None
            live.add(str(upload.id))
        session.flush()
        # rows that are gone or done: their staged files (if any) are orphans
        for key in blobs.staged_keys():
            path = blobs.staging_path(key)
            try:
                fresh = path.stat().st_mtime > stale_cutoff.timestamp()
            except FileNotFoundError:
                continue
            if key not in live and not fresh:
                path.unlink(missing_ok=True)
                report.orphan_files += 1
    return report


SWEEP_INTERVAL_SECONDS = 300.0


async def staging_sweeper(
    *, db: Database, blobs: BlobStore, expiry_hours: float, stale_seconds: float
) -> None:
    """Run :func:`reconcile_staging` every :data:`SWEEP_INTERVAL_SECONDS` (a task of the serving process),
    so that uploads abandoned while it runs — and expired ones — go without waiting for a restart."""
    import asyncio

    while True:
        await asyncio.sleep(SWEEP_INTERVAL_SECONDS)
        try:
            report = await run_in_threadpool(
                reconcile_staging, db=db, blobs=blobs, expiry_hours=expiry_hours, stale_seconds=stale_seconds
            )
        except Exception:  # a failed sweep is retried at the next interval; serving goes on
            log.exception("staging sweep failed")
            continue
        if report.any():
            log.info("staged uploads swept", extra=vars(report))
