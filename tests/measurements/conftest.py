"""Fixtures for the measurement API: an equipment with a campaign and runs of the demo project."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from tests.equipment.test_equipment_api import WHEEL


@dataclass
class Setup:
    base: str
    equipment_id: str
    campaign_id: str
    run_id: str
    background_id: str


@pytest.fixture
def wheel_setup(client_as, demo) -> Setup:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    base = f"/api/v1/projects/{demo.project_id}"
    eq = a.post(f"{base}/equipment", json=WHEEL)
    assert eq.status_code == 201, eq.text
    eq_id = eq.json()["id"]
    camp = a.post(
        f"{base}/equipment/{eq_id}/campaigns",
        json={
            "name": "EM disturbance test",
            "date": "2026-11-02",
            "facility": "Micro-vibration lab",
            "method": "dynamometer_6axis",
            "setup": {
                "dynamometer_type": "Kistler 9253B",
                "sensor_count": 4,
                "geometry": {"a_m": 0.1, "b_m": 0.1, "h_m": 0.03, "d_m": 0.01},
                "lowpass_hz": 1000,
            },
        },
    )
    assert camp.status_code == 201, camp.text
    camp_id = camp.json()["id"]
    bg = a.post(f"{base}/campaigns/{camp_id}/runs", json={"name": "background before", "role": "background"})
    assert bg.status_code == 201, bg.text
    run = a.post(
        f"{base}/campaigns/{camp_id}/runs",
        json={
            "name": "3000 rpm",
            "condition": {"speed_rpm": 3000, "mode": "constant_speed", "direction": "cw"},
            "acquisition": {"fs_hz": 3000, "duration_s": 2},
            "background_before_id": bg.json()["id"],
        },
    )
    assert run.status_code == 201, run.text
    return Setup(base, eq_id, camp_id, run.json()["id"], bg.json()["id"])
