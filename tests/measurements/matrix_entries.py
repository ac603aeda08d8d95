"""Permission-matrix entries for campaigns, runs, uploads and recordings (see tests/auth/matrix.py).

The world holds supplier A's campaign with a background and an operating run, a staged upload, and a
12-channel Kistler recording. Requests run in a rolled-back transaction, but files are not transactional:
the ingest sample re-creates the staged file it consumes each time it is used.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from dmhub.core.storage import BlobStore
from dmhub.measurements import receiving as m_receiving
from dmhub.measurements import schemas, service
from dmhub.measurements import uploads as m_uploads
from dmhub.measurements.jig import create_jig_correction
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World
from tests.equipment.matrix_entries import _equipment_of_supplier_a

NAMES = [f"F{ax}{i}" for i in range(1, 5) for ax in "xyz"]


def kistler_npz(seed: int) -> bytes:
    buf = io.BytesIO()
    data = np.random.default_rng(seed).normal(size=(12, 400))
    np.savez(buf, data=data, channel_names=np.array(NAMES), units=np.array(["N"] * 12), fs_hz=np.array(200.0))
    return buf.getvalue()


def _measurements_of_supplier_a(session: Session, world: World) -> None:
    from dmhub.equipment.models import Equipment

    if "equipment_id" not in world.extra:
        _equipment_of_supplier_a(session, world)
    settings = world.extra["settings"]
    blobs = BlobStore(settings.blob_path)
    equipment = session.get(Equipment, world.extra["equipment_id"])
    campaign = service.create_campaign(
        session=session,
        equipment=equipment,
        data=schemas.CampaignCreate(
            name="Matrix campaign",
            date="2026-12-01",  # type: ignore[arg-type]
            method="dynamometer_6axis",
            setup=schemas.CampaignSetup(
                geometry=schemas.KistlerGeometry(a_m=0.1, b_m=0.1, h_m=0.02, d_m=0.01)
            ),
        ),
    )
    background = service.create_run(
        session=session, campaign=campaign, data=schemas.RunCreate(name="bg", role="background")
    )
    run = service.create_run(
        session=session,
        campaign=campaign,
        data=schemas.RunCreate(name="op", background_before_id=background.id),
    )
    upload = m_receiving.create_upload(
        session=session,
        blobs=blobs,
        run=run,
        filename="staged.npz",
        size_bytes=None,
        max_bytes=settings.max_upload_bytes,
        actor_id=None,
    )
    upload.received_bytes = len(kistler_npz(2))  # what _stage_for_ingest stages before each cell
    rec_upload = m_receiving.create_upload(
        session=session,
        blobs=blobs,
        run=run,
        filename="kistler.npz",
        size_bytes=None,
        max_bytes=settings.max_upload_bytes,
        actor_id=None,
    )
    Path(rec_upload.staging_path).write_bytes(kistler_npz(1))
    rec_upload.received_bytes = Path(rec_upload.staging_path).stat().st_size
    outcome = m_uploads.ingest_upload(
        session=session,
        blobs=blobs,
        equipment_id=equipment.id,
        upload=rec_upload,
        options=schemas.IngestOptions(),
        max_bytes=settings.max_upload_bytes,
    )
    assert outcome.recording is not None, outcome.problem
    staged = Path(settings.blob_path) / "tmp" / "matrix-jig.h5"
    staged.write_bytes(jig_h5())
    jig = create_jig_correction(
        session=session,
        blobs=blobs,
        campaign=campaign,
        staging=staged,
        filename="jig.h5",
        name=None,
        points_json=None,
        actor_id=None,
    )
    staged.unlink()
    world.extra.update(
        jig_id=jig.id,
        campaign_id=campaign.id,
        run_id=run.id,
        background_run_id=background.id,
        upload_id=upload.id,
        upload_path=upload.staging_path,
        recording_id=outcome.recording.id,
        engine=session.get_bind(),
    )


def jig_h5() -> bytes:
    from tests.measurements.test_jig import frf_matrix, hdf5_bytes

    return hdf5_bytes(frf_matrix()[0])


def _stage_for_ingest(w: World, p: Persona) -> dict[str, Any]:
    """Put bytes into the staged upload (the DB row is rolled back to 'receiving' after every cell), and
    record them as received: an append cell commits its count outside the rolled-back transaction, and
    ingest refuses a staged file whose size differs from the bytes received (lost in a restart)."""
    from sqlalchemy import update

    from dmhub.measurements.models import Upload

    path = Path(w.extra["upload_path"])
    path.write_bytes(kistler_npz(2))
    with Session(w.extra["engine"]) as s, s.begin():
        s.execute(
            update(Upload).where(Upload.id == w.extra["upload_id"]).values(received_bytes=path.stat().st_size)
        )
    return {"json": {}}


WORLD_SETUP = [_equipment_of_supplier_a, _measurements_of_supplier_a]

HIDDEN_FROM_B = PROJECT_MEMBERS - {"supplier_b"}
PATH_TARGETS = {
    "campaign_id": PathTarget(lambda w, p: str(w.extra["campaign_id"]), HIDDEN_FROM_B),
    "run_id": PathTarget(lambda w, p: str(w.extra["run_id"]), HIDDEN_FROM_B),
    "upload_id": PathTarget(lambda w, p: str(w.extra["upload_id"]), HIDDEN_FROM_B),
    "recording_id": PathTarget(lambda w, p: str(w.extra["recording_id"]), HIDDEN_FROM_B),
    "jig_id": PathTarget(lambda w, p: str(w.extra["jig_id"]), HIDDEN_FROM_B),
}

SAMPLES = {
    "measurements_jig_corrections_create": lambda w, p: {
        "params": {"filename": "hammer.h5"},
        "content": jig_h5(),
    },
    "measurements_campaigns_create": lambda w, p: {
        "json": {"name": "Second campaign", "date": "2026-12-02", "method": "air_bearing_1d"}
    },
    "measurements_campaigns_update": lambda w, p: {"json": {"notes": "edited in the matrix"}},
    "measurements_runs_create": lambda w, p: {"json": {"name": "2000 rpm", "condition": {"speed_rpm": 2000}}},
    "measurements_runs_update": lambda w, p: {"json": {"notes": "edited in the matrix"}},
    "measurements_uploads_create": lambda w, p: {"json": {"filename": "later.csv"}},
    "measurements_uploads_append": lambda w, p: {"content": b"t [s],Fx [N]\n0,1\n"},
    # No size was declared for the staged upload, so ingest takes the file as it is on disk.
    "measurements_uploads_ingest": _stage_for_ingest,
    "measurements_recordings_upload": lambda w, p: {
        "params": {"filename": f"{p.key}.npz"},
        "content": kistler_npz(100 + len(p.key)),
    },
    "measurements_recordings_derive_interface": lambda w, p: {
        "json": {
            "method": "kistler",
            "sensor_channels": [[f"Fx{i}", f"Fy{i}", f"Fz{i}"] for i in range(1, 5)],
        }
    },
}
