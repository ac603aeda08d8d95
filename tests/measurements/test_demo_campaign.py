"""The demo wheel campaign goes through the ingest path and is idempotent."""

from __future__ import annotations

import math

import numpy as np

from dmhub.demo.wheel_campaign import DEMO_FS_HZ, DEMO_SPEEDS_RPM, load_demo_campaign
from dmhub.ingest.canonical import read_canonical
from dmhub.measurements.models import Recording, Run
from dmhub.science.spectra import psd_welch


def test_demo_campaign(app, demo, client_as) -> None:  # type: ignore[no-untyped-def]
    settings = app.state.settings
    with app.state.db.session() as s:
        first = load_demo_campaign(
            s,
            settings=settings,
            project_id=demo.project_id,
            organisation_id=demo.organisation_ids["supplier_a"],
            actor_id=demo.user_ids["supplier_a"],
        )
    assert first.created
    assert set(first.run_ids) == {"background before", "background after"} | {
        f"{r} rpm" for r in DEMO_SPEEDS_RPM
    }
    with app.state.db.session() as s:
        again = load_demo_campaign(
            s,
            settings=settings,
            project_id=demo.project_id,
            organisation_id=demo.organisation_ids["supplier_a"],
            actor_id=None,
        )
        assert not again.created and again.run_ids == first.run_ids
        run = s.get(Run, first.run_ids["3000 rpm"])
        assert math.isclose(run.speed_rad_s, 3000 * 2 * math.pi / 60)
        assert run.background_before_id == first.run_ids["background before"]
        (rec,) = s.query(Recording).filter_by(run_id=run.id).all()
        path = app.state.blobs.path_for(rec.content_sha256)
    data = read_canonical(path)
    assert data.fs_hz == DEMO_FS_HZ and data.names == ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
    # The 1N line (50 Hz at 3000 rpm) stands out on Fx: static imbalance U_s Ω².
    psd = psd_welch(data.to_array()[0], data.fs_hz, segment_samples=3000)
    k = int(np.argmin(np.abs(psd.freq_hz - 50.0)))
    assert psd.psd[k] > 100 * np.median(psd.psd)
    # Visible through the API to the owner and the reviewer, not to the other supplier.
    base = f"/api/v1/projects/{demo.project_id}/equipment/{first.equipment_id}"
    assert client_as("reviewer").get(base).status_code == 200
    assert client_as("supplier_b").get(base).status_code == 404
