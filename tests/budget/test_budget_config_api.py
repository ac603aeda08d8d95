"""The spacecraft configuration through the API (issue #21, item 1): installations, scenarios, evaluation
points — CRUD, paging, audit, the permissions (reviewers write, viewers read, no supplier sees any of it),
and a 422 naming the field for every bad input (an improper rotation, a draft not chosen explicitly …)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from tests.budget.world import World, problem_locs, some_id


def _installation(world: World, **kwargs: Any) -> dict[str, Any]:
    body = {"label": "X1", "model_id": str(world.budget.cryo_model_id), "position_m": [0.1, 0.2, 0.3]}
    body.update(kwargs)
    return body


def test_the_demo_configuration_reads_back(world: World) -> None:
    r = world.clients["viewer"].get(f"{world.b}/installations", params={"limit": 2})
    assert r.status_code == 200, r.text
    page = r.json()
    assert page["total"] == 5 and len(page["items"]) == 2 and page["next"] == 2
    r = world.clients["viewer"].get(f"{world.b}/installations", params={"limit": 100})
    items = {i["label"]: i for i in r.json()["items"]}
    assert set(items) == {"RW1", "RW2", "RW3", "RW4", "CC1"}
    rw2 = items["RW2"]
    assert rw2["group"] == "RWA" and rw2["model_version_id"] is None
    assert rw2["version"]["state"] == "approved" and rw2["version"]["draft"] is False
    # Euler ZYX (yaw 135°, pitch 60°) against scipy's intrinsic rotations
    expected = Rotation.from_euler("ZYX", [135.0, 60.0, 0.0], degrees=True).as_matrix()
    assert np.allclose(rw2["rotation"], expected, atol=1e-12)
    r = world.clients["viewer"].get(f"{world.b}/scenarios")
    scenarios = {s["name"]: s for s in r.json()["items"]}
    assert scenarios["nominal"]["sweep_points"] == 1
    assert scenarios["wheel speed sweep"]["sweep_points"] == 13  # the four wheels sweep together
    r = world.clients["viewer"].get(f"{world.b}/points")
    (camera,) = r.json()["items"]
    assert [o["name"] for o in camera["outputs"]] == ["los_x", "los_y"]
    assert camera["outputs"][0]["requirements"] == [
        {"metric": "jitter", "window_s": 1.0, "averaging_window_s": None, "limit": 1e-6}
    ]


def test_installation_crud_and_audit(world: World) -> None:
    c = world.reviewer
    r = c.post(f"{world.b}/installations", json=_installation(world, euler_deg={"yaw_deg": 90.0}))
    assert r.status_code == 201, r.text
    row = r.json()
    assert np.allclose(row["rotation"], [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)
    assert row["equipment_id"] and row["model_name"].startswith("CC-1")
    url = f"{world.b}/installations/{row['id']}"
    r = c.patch(url, json={"position_m": [1.0, 0.0, 0.0], "description": "moved"})
    assert r.status_code == 200 and r.json()["position_m"] == [1.0, 0.0, 0.0]
    assert c.post(f"{world.b}/installations", json=_installation(world)).status_code == 409  # label taken
    assert c.delete(url).status_code == 204
    r = world.clients["admin"].get(f"{world.base}/audit", params={"object_id": row["id"]})
    assert r.status_code == 200, r.text
    actions = sorted(e["action"] for e in r.json()["items"])
    assert actions == [
        "budget_installation.created",
        "budget_installation.deleted",
        "budget_installation.updated",
    ]
    assert c.get(url).status_code == 404


@pytest.mark.parametrize(
    ("change", "loc"),
    [
        ({"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}, ["body", "rotation"]),  # det −1: a reflection
        ({"rotation": [[1, 1e-6, 0], [0, 1, 0], [0, 0, 1]]}, ["body", "rotation"]),  # not orthonormal
        ({"rotation": [[1, 0, 0], [0, 1, 0]]}, ["body", "rotation"]),
        ({"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "euler_deg": {}}, ["body", "euler_deg"]),
        ({"label": "has.dot"}, ["body", "label"]),
        ({"position_m": [0, 0, 1e9]}, ["body", "position_m", 2]),
        ({"model_id": some_id()}, ["body", "model_id"]),
        ({"model_version_id": some_id()}, ["body", "model_version_id"]),
        ({"surprise": 1}, ["body", "surprise"]),
    ],
)
def test_a_bad_installation_is_a_422_naming_the_field(
    world: World, change: dict[str, Any], loc: list[Any]
) -> None:
    r = world.reviewer.post(
        f"{world.b}/installations", json=_installation(world, **{"label": "BAD", **change})
    )
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert loc in problem_locs(r.json()), r.json()


def test_a_draft_is_used_only_when_chosen_and_then_flagged(world: World) -> None:
    from dmhub.disturbance_models import service as dm_service
    from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion

    with world.app.state.db.session() as s:
        model = s.get(DisturbanceModel, world.budget.cryo_model_id)
        assert model is not None
        v1 = s.query(ModelVersion).filter_by(model_id=model.id, number=1).one()
        draft_model = dm_service.create_model(
            session=s,
            equipment=s.get(
                __import__("dmhub.equipment.models", fromlist=["Equipment"]).Equipment, model.equipment_id
            ),  # type: ignore[arg-type]
            data=__import__("dmhub.disturbance_models.schemas", fromlist=["ModelCreate"]).ModelCreate(
                item="disturbance_vibration", name="draft-only model"
            ),
            actor_id=None,
        )
        draft = dm_service.create_version(
            session=s,
            model=draft_model,
            new=dm_service.NewVersion(
                representations=v1.representations,
                conditions={},
                variation=None,
                provenance={"method": "manual"},
            ),
            actor_id=None,
        )
        draft_model_id, draft_id = str(draft_model.id), str(draft.id)
    body = _installation(world, label="DRAFT1", model_id=draft_model_id)
    r = world.reviewer.post(f"{world.b}/installations", json=body)
    assert r.status_code == 422 and ["body", "model_version_id"] in problem_locs(r.json())
    r = world.reviewer.post(f"{world.b}/installations", json={**body, "model_version_id": draft_id})
    assert r.status_code == 201, r.text
    assert r.json()["version"] == {**r.json()["version"], "state": "draft", "draft": True}
    assert world.reviewer.delete(f"{world.b}/installations/{r.json()['id']}").status_code == 204


def test_scenarios_validate_their_entries(world: World) -> None:
    ids = world.budget.installation_ids
    url = f"{world.b}/scenarios"
    cases: list[tuple[dict[str, Any], list[Any]]] = [
        ({"installation_id": some_id()}, ["body", "entries", 0, "installation_id"]),
        (
            {
                "installation_id": str(ids["CC1"]),
                "speed_rpm": 1.0,
                "speed_range_rpm": [1, 2],
                "speed_step_rpm": 1,
            },
            ["body", "entries", 0, "speed_range_rpm"],
        ),
        (
            {"installation_id": str(ids["CC1"]), "speed_range_rpm": [2, 1], "speed_step_rpm": 1},
            ["body", "entries", 0, "speed_range_rpm"],
        ),
        (
            {"installation_id": str(ids["CC1"]), "speed_range_rpm": [1, 2]},
            ["body", "entries", 0, "speed_step_rpm"],
        ),
        ({"installation_id": str(ids["CC1"]), "speed_step_rpm": 5}, ["body", "entries", 0, "speed_step_rpm"]),
        ({"installation_id": str(ids["CC1"]), "duty": 1.5}, ["body", "entries", 0, "duty"]),
    ]
    for entry, loc in cases:
        r = world.reviewer.post(url, json={"name": "bad", "entries": [entry]})
        assert r.status_code == 422, (entry, r.text)
        assert loc in problem_locs(r.json()), (entry, r.json())
    # the wheels of one group sweep together: different ranges are refused, naming the entry
    entries = [
        {"installation_id": str(ids["RW1"]), "speed_range_rpm": [0, 100], "speed_step_rpm": 10},
        {"installation_id": str(ids["RW2"]), "speed_range_rpm": [0, 200], "speed_step_rpm": 10},
    ]
    r = world.reviewer.post(url, json={"name": "bad", "entries": entries})
    assert r.status_code == 422 and ["body", "entries", 1, "speed_range_rpm"] in problem_locs(r.json())
    # too many combinations: RW1 and CC1 sweep independently
    entries = [
        {"installation_id": str(ids["RW1"]), "speed_range_rpm": [0, 1000], "speed_step_rpm": 10},
        {"installation_id": str(ids["CC1"]), "speed_range_rpm": [0, 1000], "speed_step_rpm": 10},
    ]
    r = world.reviewer.post(url, json={"name": "bad", "entries": entries})
    assert r.status_code == 422 and ["body", "entries"] in problem_locs(r.json())
    r = world.reviewer.post(
        url, json={"name": "cryo only", "entries": [{"installation_id": str(ids["CC1"]), "duty": 0.5}]}
    )
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    r = world.reviewer.patch(f"{url}/{sid}", json={"description": "half the time"})
    assert r.status_code == 200 and r.json()["entries"][0]["duty"] == 0.5
    # an installation in a scenario cannot be deleted (nothing is changed)
    r = world.reviewer.delete(f"{world.b}/installations/{ids['CC1']}")
    assert r.status_code == 409 and "cryo only" in r.json()["detail"]
    assert world.reviewer.delete(f"{url}/{sid}").status_code == 204


@pytest.mark.parametrize(
    ("output", "loc"),
    [
        ({"name": "a", "quantity": "los_angle", "unit": "m/s^2"}, ["body", "outputs", 0, "unit"]),
        ({"name": "a", "quantity": "speed", "unit": "rad"}, ["body", "outputs", 0, "quantity"]),
        (
            {
                "name": "a",
                "quantity": "los_angle",
                "unit": "rad",
                "requirements": [{"metric": "jitter", "limit": 1e-6}],
            },
            ["body", "outputs", 0, "requirements", 0, "window_s"],
        ),
        (
            {
                "name": "a",
                "quantity": "los_angle",
                "unit": "rad",
                "requirements": [{"metric": "rms", "window_s": 1, "limit": 1}],
            },
            ["body", "outputs", 0, "requirements", 0, "window_s"],
        ),
        (
            {
                "name": "a",
                "quantity": "los_angle",
                "unit": "rad",
                "requirements": [{"metric": "windowed_stability", "window_s": 1, "limit": 1}],
            },
            ["body", "outputs", 0, "requirements", 0, "averaging_window_s"],
        ),
        (
            {
                "name": "a",
                "quantity": "los_angle",
                "unit": "rad",
                "requirements": [{"metric": "rms", "limit": 0}],
            },
            ["body", "outputs", 0, "requirements", 0, "limit"],
        ),
    ],
)
def test_a_bad_evaluation_point_is_a_422_naming_the_field(
    world: World, output: dict[str, Any], loc: list[Any]
) -> None:
    r = world.reviewer.post(f"{world.b}/points", json={"name": "bad", "outputs": [output]})
    assert r.status_code == 422, r.text
    assert loc in problem_locs(r.json()), r.json()


def test_evaluation_point_crud(world: World) -> None:
    body = {
        "name": "star_tracker",
        "outputs": [
            {
                "name": "acc_z",
                "quantity": "acceleration",
                "unit": "m/s^2",
                "requirements": [{"metric": "rms", "limit": 1e-3}],
            }
        ],
    }
    r = world.reviewer.post(f"{world.b}/points", json=body)
    assert r.status_code == 201, r.text
    url = f"{world.b}/points/{r.json()['id']}"
    assert world.reviewer.post(f"{world.b}/points", json=body).status_code == 409
    dup = {"outputs": [body["outputs"][0], body["outputs"][0]]}
    r = world.reviewer.patch(url, json=dup)
    assert r.status_code == 422 and ["body", "outputs"] in problem_locs(r.json())
    assert world.reviewer.delete(url).status_code == 204


def test_permissions(world: World) -> None:
    for persona in ("supplier_a", "supplier_b"):  # a budget holds every organisation's models
        for path in ("installations", "scenarios", "points", "transfer-functions"):
            assert world.clients[persona].get(f"{world.b}/{path}").status_code == 403
        url = f"{world.b}/installations/{world.budget.installation_ids['RW1']}"
        assert world.clients[persona].get(url).status_code == 403
    for persona in ("viewer", "admin"):
        assert world.clients[persona].get(f"{world.b}/installations").status_code == 200
        r = world.clients[persona].post(f"{world.b}/installations", json=_installation(world, label="V1"))
        assert r.status_code == 403
    assert world.clients["viewer"].get(f"{world.b}/installations", params={"nope": 1}).status_code == 422


def test_loading_the_demo_budget_twice_changes_nothing(world: World) -> None:
    from dmhub.demo.budget import load_demo_budget

    with world.app.state.db.session() as s:
        again = load_demo_budget(s, settings=world.app.state.settings, demo=world.demo)
    assert again.changes == 0 and again.installation_ids == world.budget.installation_ids
    assert world.budget.changes > 0


@pytest.mark.parametrize(
    ("speed_range", "step"),
    [([1000, 1000.000001], 1e-300), ([0, 1e6], 0.001), ([0, 1e6], 5e-324)],
)
def test_a_tiny_speed_step_is_refused_before_the_grid_is_built(
    world: World, speed_range: list[float], step: float
) -> None:
    # the count is arithmetic: the grids of 1e294 or 1e9 speeds are never built (the request answers)
    ids = world.budget.installation_ids
    url = f"{world.b}/scenarios"
    entry = {"installation_id": str(ids["CC1"]), "speed_range_rpm": speed_range, "speed_step_rpm": step}
    r = world.reviewer.post(url, json={"name": "tiny step", "entries": [entry]})
    assert r.status_code == 422, r.text
    assert ["body", "entries"] in problem_locs(r.json())
    assert "more than 256 speed combinations" in r.text
    r = world.reviewer.post(url, json={"name": "fine", "entries": [{"installation_id": str(ids["CC1"])}]})
    assert r.status_code == 201, r.text
    sid = r.json()["id"]
    r = world.reviewer.patch(f"{url}/{sid}", json={"entries": [entry]})
    assert r.status_code == 422 and "more than 256 speed combinations" in r.text
    assert world.reviewer.delete(f"{url}/{sid}").status_code == 204


def test_the_product_over_groups_is_limited(world: World) -> None:
    # 17 × 17 = 289 > 256 combinations, though each range alone is within the limit
    ids = world.budget.installation_ids
    entries = [
        {"installation_id": str(ids["RW1"]), "speed_range_rpm": [0, 160], "speed_step_rpm": 10},
        {"installation_id": str(ids["CC1"]), "speed_range_rpm": [0, 160], "speed_step_rpm": 10},
    ]
    r = world.reviewer.post(f"{world.b}/scenarios", json={"name": "product", "entries": entries})
    assert r.status_code == 422 and "more than 256 speed combinations" in r.text
    entries[1]["speed_range_rpm"] = [0, 140]  # 17 × 15 = 255
    r = world.reviewer.post(f"{world.b}/scenarios", json={"name": "product", "entries": entries})
    assert r.status_code == 201 and r.json()["sweep_points"] == 255, r.text
    assert world.reviewer.delete(f"{world.b}/scenarios/{r.json()['id']}").status_code == 204


@pytest.mark.parametrize(
    ("entry", "field"),
    [
        ({"speed_rpm": -3000.0}, "speed_rpm"),
        ({"speed_range_rpm": [-1000.0, 1000.0], "speed_step_rpm": 500.0}, "speed_range_rpm"),
    ],
)
def test_a_negative_speed_is_refused_at_save_time(world: World, entry: dict[str, Any], field: str) -> None:
    ids = world.budget.installation_ids
    body = {"name": "reverse", "entries": [{"installation_id": str(ids["RW1"]), **entry}]}
    r = world.reviewer.post(f"{world.b}/scenarios", json=body)
    assert r.status_code == 422, r.text
    assert ["body", "entries", 0, field] in problem_locs(r.json())
    assert ">= 0 rpm" in r.text
    sid = world.budget.scenario_ids["nominal"]
    r = world.reviewer.patch(f"{world.b}/scenarios/{sid}", json={"entries": body["entries"]})
    assert r.status_code == 422 and ["body", "entries", 0, field] in problem_locs(r.json())
