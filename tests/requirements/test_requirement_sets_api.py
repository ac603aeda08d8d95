"""Requirement sets through the API: reviewers own them, everyone reads them; every line, axis and segment is
validated naming the field; the TYPE-M envelope of the demo is continuous at 100 Hz; the live evaluation
for the editor."""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pytest

from dmhub.science.envelope import type_m_wheel_requirement
from tests.disturbance_models.world import World, problem_locs


def _type_m_lines(**kwargs: Any) -> list[dict[str, Any]]:
    return [line.to_dict() for line in type_m_wheel_requirement(**kwargs).lines]


def _body(name: str, **kwargs: Any) -> dict[str, Any]:
    return {
        "item": "disturbance_vibration",
        "name": name,
        "source": "table 10.1.1-1",
        "lines": _type_m_lines(**kwargs),
    }


def test_the_demo_project_has_the_type_m_requirement(world: World) -> None:
    r = world.clients["viewer"].get(f"{world.base}/requirement-sets")
    assert r.status_code == 200
    (demo,) = [s for s in r.json()["items"] if s["id"] == str(world.requirement_set_id)]
    assert demo["name"] == "TYPE-M reaction wheel disturbance" and demo["item"] == "disturbance_vibration"
    (line,) = demo["summary"]
    assert line["name"] == "specification" and line["axes"] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    assert line["quantities"]["Mx"] == "narrowband_rms (Δf = 1 Hz) [N m rms]"
    assert line["band_hz"]["Fz"] == [10.0, 200.0] and all(line["continuous"].values())
    assert demo["lines"] == _type_m_lines()


def test_the_type_m_envelope_is_continuous_at_100_hz(world: World) -> None:
    r = world.a.get(
        f"{world.base}/requirement-sets/{world.requirement_set_id}/envelope",
        params={"delta_f_hz": 0.5, "f_min_hz": 5, "f_max_hz": 250},
    )
    assert r.status_code == 200, r.text
    axes = {a["axis"]: a for a in r.json()["lines"][0]["axes"]}
    for name, c, plateau in (("Mx", 4e-5, 0.4), ("Fx", 2e-4, 2.0)):
        a = axes[name]
        freq, limit = np.array(a["freq_hz"]), np.array(a["limit"], dtype=float)
        assert limit[freq == 100.0][0] == pytest.approx(plateau, rel=1e-15)  # c·100² = 0.4 N m, 2 N
        assert limit[freq == 99.5][0] == pytest.approx(c * 99.5**2, rel=1e-15)
        assert limit[freq == 150.0][0] == plateau and limit[freq == 200.0][0] == plateau
        assert np.isnan(limit[freq == 5.0][0]) and np.isnan(limit[freq == 250.0][0])  # no requirement there
        (join,) = a["joins"]
        assert join["freq_hz"] == 100.0 and join["owner"] == "left" and join["relative_jump"] < 1e-15
        assert a["continuous"] is True and a["unit"] in ("N m rms", "N rms")
        assert a["vertices_freq_hz"] == [10.0, 100.0, 100.0, 200.0]
        assert a["vertices_limit"] == pytest.approx([c * 100, plateau, plateau, plateau], rel=1e-15)
    log = world.a.get(
        f"{world.base}/requirement-sets/{world.requirement_set_id}/envelope", params={"n_points": 50}
    )
    fz = log.json()["lines"][0]["axes"][2]
    assert fz["freq_hz"][0] == 10.0 and fz["freq_hz"][-1] == pytest.approx(200.0) and len(fz["freq_hz"]) == 50


def test_reviewers_write_requirements_and_nobody_else(world: World) -> None:
    url = f"{world.base}/requirement-sets"
    body = _body("TYPE-M with a manufacturing target", manufacturing_margin_db=3.0)
    for key in ("supplier_a", "viewer", "admin"):
        assert world.clients[key].post(url, json=body).status_code == 403, key
    r = world.reviewer.post(url, json=body)
    assert r.status_code == 201, r.text
    created = r.json()
    assert [s["name"] for s in created["summary"]] == ["manufacturing target", "specification"]
    item = f"{url}/{created['id']}"
    assert world.clients["supplier_b"].get(item).status_code == 200  # requirements are the project's
    assert world.reviewer.post(url, json=body).status_code == 409
    assert world.a.patch(item, json={"description": "x"}).status_code == 403
    edited = world.reviewer.patch(item, json={"lines": _type_m_lines(axes=("Fx", "Mx"))})
    assert edited.status_code == 200 and edited.json()["summary"][0]["axes"] == ["Fx", "Mx"]
    assert edited.json()["content_sha256"] != created["content_sha256"]
    assert world.a.delete(item).status_code == 403
    assert world.reviewer.delete(item).status_code == 204
    assert world.reviewer.get(item).status_code == 404
    audit = world.reviewer.get(f"{world.base}/audit", params={"action": "requirement_set.*"}).json()
    actions = {e["action"] for e in (audit["items"] if isinstance(audit, dict) else audit)}
    assert {"requirement_set.created", "requirement_set.updated", "requirement_set.deleted"} <= actions


def _broken(path: list[Any], value: Any) -> list[dict[str, Any]]:
    lines = _type_m_lines()
    target: Any = lines
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return lines


@pytest.mark.parametrize(
    ("path", "value", "loc", "text"),
    [
        ([0, "axes", 1, "segments", 0, "c"], -1.0, [0, "axes", 1, "segments", 0, "c"], "c=-1.0 must be > 0"),
        ([0, "axes", 1, "segments", 1, "f_min_hz"], 110.0, [0, "axes", 1], "leave a gap of 10 Hz"),
        ([0, "axes", 1, "segments", 1, "include_min"], True, [0, "axes", 1], "both include 100 Hz"),
        ([0, "axes", 3, "quantity", "kind"], "amplitude_0p", [0, "axes", 3], "an envelope bounds one of"),
        ([0, "axes", 3, "quantity", "delta_f_hz"], KeyError, [0, "axes", 3, "quantity"], "needs delta_f_hz"),
        ([0, "axes", 0, "segments", 0, "kind"], "spline", [0, "axes", 0, "segments", 0, "kind"], "power_law"),
        ([0, "axes", 0, "segmets"], [], [0, "axes", 0, "segmets"], "not a field of an axis envelope"),
        ([0, "axes", 2, "axis"], "Fx", [0], "must be unique"),
    ],
)
def test_bad_envelopes_are_refused_naming_the_field(
    world: World, path: list[Any], value: Any, loc: list[Any], text: str
) -> None:
    body = {"item": "disturbance_vibration", "name": "broken", "lines": _broken(path, value)}
    r = world.reviewer.post(f"{world.base}/requirement-sets", json=body)
    assert r.status_code == 422, r.text
    assert ["body", "lines", *loc] in problem_locs(r.json()), r.json()
    assert text in r.json()["detail"] or any(text in e["msg"] for e in r.json()["errors"]), r.json()


def test_the_editor_evaluates_unsaved_lines(world: World) -> None:
    lines = _type_m_lines(axes=("Fz",))
    table = copy.deepcopy(lines)
    table[0]["axes"][0]["segments"] = [
        {"kind": "table", "freq_hz": [10.0, 100.0, 1000.0], "limit_values": [0.01, 1.0, 1.0]}
    ]
    table[0]["name"] = "table line"
    r = world.a.post(
        f"{world.base}/envelopes/evaluate",
        json={"lines": lines + table, "f_min_hz": 10, "f_max_hz": 1000, "n_points": 3},
    )
    assert r.status_code == 200, r.text
    spec, tab = (line["axes"][0] for line in r.json()["lines"])
    assert spec["freq_hz"] == pytest.approx([10.0, 100.0, 1000.0])
    assert spec["limit"][:2] == pytest.approx([0.02, 2.0]) and spec["limit"][2] is None
    assert tab["limit"] == pytest.approx([0.01, 1.0, 1.0])  # log-log between the table's points
    assert r.json()["figure"] is None  # only when asked for
    r = world.a.post(f"{world.base}/envelopes/evaluate", json={"lines": lines + table, "figure": True})
    assert r.status_code == 200, r.text
    figure = r.json()["figure"]
    assert figure["layout"]["meta"]["kind"] == "requirement"
    assert figure["layout"]["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    drawn = {t["meta"]["line"]: t for t in figure["data"] if t["meta"]["role"] == "envelope"}
    assert set(drawn) == {"specification", "table line"}
    r = world.a.post(
        f"{world.base}/envelopes/evaluate", json={"lines": _broken([0, "axes", 0, "segments", 0, "p"], "two")}
    )
    assert r.status_code == 422 and ["body", "lines", 0, "axes", 0, "segments", 0, "p"] in problem_locs(
        r.json()
    )


def test_loading_the_demo_requirement_again_changes_nothing(world: World) -> None:
    from dmhub.demo.requirements import load_demo_requirements

    before = world.a.get(f"{world.base}/requirement-sets/{world.requirement_set_id}").json()
    with world.app.state.db.session() as s:
        again = load_demo_requirements(s, project_id=world.demo.project_id, actor_id=None)
    assert again.created is False and again.requirement_set_id == world.requirement_set_id
    assert world.a.get(f"{world.base}/requirement-sets/{world.requirement_set_id}").json() == before
    names = [r["name"] for r in world.a.get(f"{world.base}/requirement-sets").json()["items"]]
    assert names.count("TYPE-M reaction wheel disturbance") == 1
