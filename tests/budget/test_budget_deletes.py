"""Deleting what an analysis needs (issue #21 review, items 4 and 5): a transfer function used by a queued
or running ``budget.analyse`` job is a 409 naming the job; a job whose transfer function or scenario went
away while it ran fails with a clean message (no foreign-key error); an evaluation point a transfer
function has rows for is a 409 naming the transfer functions."""

from __future__ import annotations

import io
import threading
import uuid
from typing import Any

import h5py
import numpy as np
import pytest

from dmhub.budget import analysis
from dmhub.budget.models import BudgetTransferFunction
from dmhub.demo import budget as demo_budget
from tests.budget.world import World
from tests.support import start_job, wait_job


def _upload_tf(world: World, name: str) -> str:
    data = demo_budget.demo_transfer_function(["RW1", "RW2", "RW3", "RW4", "CC1"])
    buffer = io.BytesIO()
    with h5py.File(buffer, "w") as f:
        f["f_hz"] = data.f_hz
        f["H"] = data.H
        for key in ("outputs", "inputs", "units"):
            f[key] = np.array(getattr(data, key), dtype=h5py.string_dtype())
    r = world.reviewer.post(
        f"{world.b}/transfer-functions",
        files={"file": (f"{name}.h5", io.BytesIO(buffer.getvalue()))},
        data={"name": name},
    )
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def _params(world: World, tf_id: str) -> dict[str, Any]:
    return {"scenario_id": str(world.budget.scenario_ids["nominal"]), "transfer_function_id": tf_id}


def test_a_transfer_function_in_use_by_a_running_job_is_a_409_naming_it(
    world: World, monkeypatch: pytest.MonkeyPatch
) -> None:
    tf_id = _upload_tf(world, "in use")
    started, release = threading.Event(), threading.Event()
    real = analysis.compute

    def held(*args: Any, **kwargs: Any) -> Any:
        started.set()
        release.wait(60.0)
        return real(*args, **kwargs)

    monkeypatch.setattr(analysis, "compute", held)
    job = start_job(world.reviewer, world.base, "budget.analyse", _params(world, tf_id))
    try:
        # queued (before the worker takes it) or running (held): either way the delete is refused
        r = world.reviewer.delete(f"{world.b}/transfer-functions/{tf_id}")
        assert r.status_code == 409, r.text
        assert job["id"] in r.json()["detail"] and "in use" in r.json()["detail"]
        assert started.wait(60.0)
        r = world.reviewer.delete(f"{world.b}/transfer-functions/{tf_id}")
        assert r.status_code == 409 and f"{job['id']} (running)" in r.json()["detail"], r.text
    finally:
        release.set()
    done = wait_job(world.reviewer, world.base, job["id"], timeout=120.0)
    assert done["status"] == "succeeded", done
    assert world.reviewer.delete(f"{world.b}/transfer-functions/{tf_id}").status_code == 204


def test_a_transfer_function_gone_before_the_result_is_stored_fails_the_job_cleanly(
    world: World, monkeypatch: pytest.MonkeyPatch
) -> None:
    tf_id = _upload_tf(world, "going away")
    real = analysis.compute

    def then_delete(*args: Any, **kwargs: Any) -> Any:
        out = real(*args, **kwargs)
        with world.app.state.db.session() as s:  # behind the API's back (the 409 refuses it there)
            row = s.get(BudgetTransferFunction, uuid.UUID(tf_id))
            assert row is not None
            s.delete(row)
        return out

    monkeypatch.setattr(analysis, "compute", then_delete)
    job = start_job(world.reviewer, world.base, "budget.analyse", _params(world, tf_id))
    done = wait_job(world.reviewer, world.base, job["id"], timeout=120.0)
    assert done["status"] == "failed", done
    text = str(done)
    assert "transfer function 'going away' was deleted" in text, done
    assert "IntegrityError" not in text and "FOREIGN KEY" not in text and "[SQL" not in text


def test_an_evaluation_point_with_rows_in_a_transfer_function_is_a_409_naming_it(world: World) -> None:
    url = f"{world.b}/points/{world.budget.point_id}"
    r = world.reviewer.delete(url)
    assert r.status_code == 409, r.text
    assert "'camera'" in r.json()["detail"] and "transfer function" in r.json()["detail"]
    assert world.reviewer.get(url).status_code == 200  # nothing changed
    # a point no transfer function names is deleted
    body = {"name": "unused", "outputs": [{"name": "z", "quantity": "los_angle", "unit": "rad"}]}
    r = world.reviewer.post(f"{world.b}/points", json=body)
    assert r.status_code == 201, r.text
    assert world.reviewer.delete(f"{world.b}/points/{r.json()['id']}").status_code == 204


def test_a_taken_installation_label_says_an_installation(world: World) -> None:
    body = {
        "label": "RW1",
        "model_id": str(world.budget.cryo_model_id),
        "position_m": [0.1, 0.2, 0.3],
    }
    r = world.reviewer.post(f"{world.b}/installations", json=body)
    assert r.status_code == 409, r.text
    assert "an installation named 'RW1'" in r.json()["detail"]
