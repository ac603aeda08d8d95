"""Equipment through the API: create, read, update, validation, SI storage and supplier isolation."""

from __future__ import annotations

import math

import pytest

WHEEL = {
    "kind": "reaction_wheel",
    "name": "RW-A",
    "type_designation": "TYPE-M",
    "serial": "SN-001",
    "build": "EM",
    "mass_properties": {
        "mass_kg": 5.2,
        "cg_m": [0.0, 0.0, 0.061],
        "inertia_kgm2": [[0.041, 0, 0], [0, 0.041, 0], [0, 0, 0.06]],
        "inertia_about": "cg",
    },
    "properties": {
        "kind": "wheel",
        "speed_min_rpm": -6000,
        "speed_max_rpm": 6000,
        "rotor_izz_kgm2": 0.032,
        "rotor_irr_kgm2": 0.018,
        "bearing": {
            "ball_diameter_m": 0.00635,
            "pitch_diameter_m": 0.0385,
            "contact_angle_deg": 15,
            "ball_count": 12,
            "rotating_ring": "inner",
        },
    },
}


def url(demo, suffix: str = "") -> str:  # type: ignore[no-untyped-def]
    return f"/api/v1/projects/{demo.project_id}/equipment{suffix}"


def test_supplier_creates_and_reads_equipment(client_as, demo, app) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    r = a.post(url(demo), json=WHEEL)
    assert r.status_code == 201, r.text
    body = r.json()
    assert body["organisation_id"] == str(demo.organisation_ids["supplier_a"])
    assert body["properties"]["speed_max_rpm"] == 6000
    assert body["properties"]["bearing"]["contact_angle_deg"] == 15
    # Stored in SI (rad/s, rad) — the API converts at the edge.
    from dmhub.equipment.models import Equipment

    with app.state.db.session() as s:
        row = s.get(Equipment, __import__("uuid").UUID(body["id"]))
        assert math.isclose(row.properties_si["speed_max_rad_s"], 6000 * 2 * math.pi / 60, rel_tol=1e-15)
        assert math.isclose(
            row.properties_si["bearing"]["contact_angle_rad"], math.radians(15), rel_tol=1e-15
        )
    got = a.get(url(demo, f"/{body['id']}")).json()
    assert got == body


def test_other_supplier_cannot_see_it(client_as, demo) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    created = a.post(url(demo), json=WHEEL).json()
    b = client_as("supplier_b")
    assert b.get(url(demo, f"/{created['id']}")).status_code == 404
    assert b.patch(url(demo, f"/{created['id']}"), json={"name": "x"}).status_code == 404
    assert b.get(url(demo)).json()["items"] == []
    # reviewers and viewers see everything of the project
    for role in ("reviewer", "viewer"):
        assert [e["id"] for e in client_as(role).get(url(demo)).json()["items"]] == [created["id"]]


def test_reviewer_cannot_create(client_as, demo) -> None:  # type: ignore[no-untyped-def]
    r = client_as("reviewer").post(url(demo), json=WHEEL)
    assert r.status_code == 403


def test_update_and_conflict(client_as, demo) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    created = a.post(url(demo), json=WHEEL).json()
    r = a.patch(url(demo, f"/{created['id']}"), json={"build": "FM", "serial": "SN-002"})
    assert r.status_code == 200 and r.json()["build"] == "FM"
    assert a.post(url(demo), json=WHEEL).status_code == 201  # SN-001 is free again
    dup = a.post(url(demo), json=WHEEL)
    assert dup.status_code == 409
    assert "SN-001" in dup.json()["detail"]


@pytest.mark.parametrize(
    ("patch", "loc_part", "msg_part"),
    [
        ({"kind": "rocket"}, "kind", "Input should be"),
        ({"properties": {"kind": "gyro", "gyro_count": 3, "spin_rate_hz": 155}}, "body", "do not fit"),
        ({"mass_properties": {**WHEEL["mass_properties"], "mass_kg": -1}}, "mass_kg", "greater than 0"),
        (
            {
                "mass_properties": {
                    **WHEEL["mass_properties"],
                    "inertia_kgm2": [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]],
                }
            },
            "inertia_kgm2",
            "symmetric",
        ),
        (
            {"properties": {**WHEEL["properties"], "speed_min_rpm": 7000}},
            "properties",
            "speed_min_rpm",
        ),
        (
            {
                "properties": {
                    **WHEEL["properties"],
                    "bearing": {**WHEEL["properties"]["bearing"], "ball_diameter_m": 0.05},
                }
            },
            "bearing",
            "smaller than pitch",
        ),
    ],
)
def test_validation_names_the_field(client_as, demo, patch, loc_part, msg_part) -> None:  # type: ignore[no-untyped-def]
    r = client_as("supplier_a").post(url(demo), json={**WHEEL, **patch})
    assert r.status_code == 422, r.text
    errs = r.json()["errors"]
    assert any(loc_part in ".".join(map(str, e["loc"])) and msg_part in e["msg"] for e in errs), errs


def test_read_token_cannot_write(bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    r = bearer_as("supplier_a", "read").post(url(demo), json=WHEEL)
    assert r.status_code == 403
    assert bearer_as("supplier_a", "read-write").post(url(demo), json=WHEEL).status_code == 201


@pytest.mark.parametrize(
    ("kind", "properties", "stored_si"),
    [
        (
            "iru_gyro",
            {
                "kind": "gyro",
                "gyro_count": 3,
                "spin_rate_hz": 155.0,
                "isolator": {"natural_frequency_hz": 40.0, "damping_ratio": 0.05},
            },
            {"gyro_count": 3, "spin_rate_hz": 155.0},
        ),
        (
            "cryocooler",
            {"kind": "cryocooler", "drive_frequency_hz": 50.0, "drive_axis": "x", "unit": "compressor"},
            {"drive_frequency_hz": 50.0, "drive_axis": "x", "unit": "compressor"},
        ),
        (
            "paddle_drive",
            {"kind": "drive", "step_angle_deg": 0.075, "pulse_width_ms": 15.6, "gear_ratio": 120.0},
            {"step_angle_rad": math.radians(0.075), "pulse_width_s": 15.6e-3, "gear_ratio": 120.0},
        ),
        (
            "antenna_drive",
            {"kind": "drive", "step_angle_deg": 0.9, "pulse_width_ms": 5.0, "gear_ratio": 50.0},
            {"step_angle_rad": math.radians(0.9), "pulse_width_s": 5e-3, "gear_ratio": 50.0},
        ),
    ],
)
def test_kind_specific_properties_are_stored_and_returned(  # type: ignore[no-untyped-def]
    client_as, demo, app, kind, properties, stored_si
) -> None:
    a = client_as("supplier_a")
    r = a.post(
        url(demo), json={"kind": kind, "name": f"unit {kind}", "serial": "K-1", "properties": properties}
    )
    assert r.status_code == 201, r.text
    body = r.json()
    assert body["kind"] == kind
    assert body["properties"] == properties  # in the API's units (deg, ms), as given
    assert a.get(url(demo, f"/{body['id']}")).json() == body
    from dmhub.equipment.models import Equipment

    with app.state.db.session() as s:
        row = s.get(Equipment, __import__("uuid").UUID(body["id"]))
        for key, value in stored_si.items():
            got = row.properties_si[key]
            assert got == value if isinstance(value, str) else math.isclose(got, value, rel_tol=1e-15), key
    # an update replaces them and reads back the same way
    changed = {**properties, **({"gear_ratio": 160.0} if properties["kind"] == "drive" else {})}
    p = a.patch(url(demo, f"/{body['id']}"), json={"properties": changed})
    assert p.status_code == 200, p.text
    assert a.get(url(demo, f"/{body['id']}")).json()["properties"] == changed
