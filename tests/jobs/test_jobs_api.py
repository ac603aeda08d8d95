"""The jobs API on both runners: 202 and the job, progress by polling, success with a stored result,
failure with a reason, cancel (queued at once, running at its next progress), idempotency keys, the
422s that name the field, and supplier isolation."""

from __future__ import annotations

from typing import Any

import pytest

from tests.equipment.test_equipment_api import WHEEL
from tests.jobs.conftest import BOTH, jobs_url, poll, start, wait_for
from tests.jobs.kinds import result_rows

pytestmark = pytest.mark.usefixtures("runner_started")


def _result_rows(app: Any, job_id: str) -> int:
    import uuid

    with app.state.db.session() as s:
        return len(result_rows(s, uuid.UUID(job_id)))


@pytest.mark.parametrize("job_backend", BOTH, indirect=True)
def test_a_job_runs_to_success_and_reports_progress(app: Any, client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    # 10 steps of 0.25 s: long enough that polling sees two progress values even on a loaded CI machine
    # (with 0.08 s steps a busy machine once saw only the first)
    r = a.post(jobs_url(demo), json={"kind": "test.count", "params": {"steps": 10, "step_s": 0.25}})
    assert r.status_code == 202, r.text
    job = r.json()
    assert job["status"] == "queued" and job["progress"] == 0 and job["result"] is None
    assert r.headers["location"] == jobs_url(demo, f"/{job['id']}")
    assert job["organisation_id"] == str(demo.organisation_ids["supplier_a"])
    seen: set[tuple[float, str]] = set()

    def record(j: dict[str, Any]) -> bool:
        if j["status"] == "running" and 0 < j["progress"] < 1:
            seen.add((j["progress"], j["message"]))
        return j["status"] in ("succeeded", "failed", "cancelled")

    done = poll(a, demo, job["id"], record)
    assert done["status"] == "succeeded", done
    assert len(seen) >= 2, seen  # progress was visible while it ran
    assert all(msg == f"step {round(p * 10)} of 10" for p, msg in seen)
    assert done["progress"] == 1 and done["message"] == "done" and done["error"] is None
    assert done["result"]["summary"] == {"count": 10}
    assert done["result"]["blobs"] == []
    assert done["attempts"] == 1 and len(done["history"]) == 1
    assert done["history"][0]["outcome"] == "succeeded"
    assert done["started_at"] <= done["finished_at"] and done["worker"] is None
    assert _result_rows(app, job["id"]) == 1


@pytest.mark.parametrize("job_backend", BOTH, indirect=True)
def test_a_result_blob_is_referenced_and_readable(app: Any, client_as: Any, demo: Any) -> None:
    import io

    import numpy as np

    from dmhub.science.spectra import psd_welch
    from tests.jobs.kinds import SpectraParams, spectra_data

    a = client_as("supplier_a")
    params = {"n_channels": 2, "n_samples": 20_000, "segment_samples": 1024, "seed": 7}
    done = wait_for(a, demo, start(a, demo, "test.spectra", params)["id"])
    assert done["status"] == "succeeded", done
    (blob,) = done["result"]["blobs"]
    assert blob["name"] == "psd.npy"
    with app.state.blobs.open(blob["sha256"]) as fh:
        stored = np.load(io.BytesIO(fh.read()))
    p = SpectraParams.model_validate(params)
    expected = psd_welch(spectra_data(p), p.fs_hz, segment_samples=1024).psd
    np.testing.assert_array_equal(stored, expected)  # the job computes exactly the science function
    assert done["result"]["summary"]["mean_psd"] == pytest.approx(expected.mean(axis=1).tolist(), rel=1e-15)


@pytest.mark.parametrize("job_backend", BOTH, indirect=True)
def test_a_failed_job_says_why_and_stores_nothing(app: Any, client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    done = wait_for(a, demo, start(a, demo, "test.count", {"steps": 5, "fail_at": 2})["id"])
    assert done["status"] == "failed"
    assert done["error"] == "asked to fail at step 2: change fail_at to let it finish"
    assert done["result"] is None and 0 < done["progress"] < 1
    assert done["attempts"] == 1  # a job that fails is not retried: the reason would not change
    assert _result_rows(app, done["id"]) == 0


def test_an_unexpected_error_fails_the_job_with_its_message(app: Any, client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    done = wait_for(a, demo, start(a, demo, "test.count", {"steps": 3, "crash_at": 1})["id"])
    assert done["status"] == "failed"
    assert done["error"] == "test.count stopped on an unexpected error: RuntimeError: boom at step 1"
    assert _result_rows(app, done["id"]) == 0


def test_a_result_that_cannot_be_stored_leaves_nothing_behind(app: Any, client_as: Any, demo: Any) -> None:
    """The kind's commit wrote its row, then failed: the row goes with the transaction, the job fails."""
    a = client_as("supplier_a")
    done = wait_for(a, demo, start(a, demo, "test.count", {"steps": 2, "commit_fails": True})["id"])
    assert done["status"] == "failed" and done["result"] is None
    assert done["error"] == "storing the result failed: RuntimeError: the result table refused the row"
    assert _result_rows(app, done["id"]) == 0


@pytest.mark.parametrize("job_backend", BOTH, indirect=True)
def test_cancel_a_running_job(app: Any, client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    job = start(a, demo, "test.count", {"steps": 200, "step_s": 0.05})
    poll(a, demo, job["id"], lambda j: j["status"] == "running" and j["progress"] > 0)
    r = a.post(jobs_url(demo, f"/{job['id']}/cancel"))
    assert r.status_code == 200, r.text
    assert r.json()["cancel_requested"] is True
    assert r.json()["status"] in ("running", "cancelled")
    done = wait_for(a, demo, job["id"], timeout=10)
    assert done["status"] == "cancelled", done
    assert done["error"] == "cancelled on request"
    assert done["result"] is None and done["progress"] < 1
    assert _result_rows(app, job["id"]) == 0
    again = a.post(jobs_url(demo, f"/{job['id']}/cancel"))  # idempotent: a finished job stays as it is
    assert again.status_code == 200 and again.json()["status"] == "cancelled"


def test_cancel_a_finished_job_leaves_it_as_it_is(client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    done = wait_for(a, demo, start(a, demo, "test.count", {"steps": 1})["id"])
    r = a.post(jobs_url(demo, f"/{done['id']}/cancel"))
    assert r.status_code == 200
    assert r.json()["status"] == "succeeded" and r.json()["cancel_requested"] is False
    assert r.json()["result"] == done["result"]


def test_idempotency_key(client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    body = {"kind": "test.count", "params": {"steps": 2}}
    first = a.post(jobs_url(demo), json=body, headers={"Idempotency-Key": "run-42"})
    assert first.status_code == 202
    replay = a.post(jobs_url(demo), json=body, headers={"Idempotency-Key": "run-42"})
    assert replay.status_code == 200, replay.text
    assert replay.headers["idempotent-replayed"] == "true"
    assert replay.json()["id"] == first.json()["id"]
    # the same parameters spelled with their defaults are the same request
    spelled = {"kind": "test.count", "params": {"steps": 2, "step_s": 0, "overlap": 0.5}}
    assert (
        a.post(jobs_url(demo), json=spelled, headers={"Idempotency-Key": "run-42"}).json()["id"]
        == first.json()["id"]
    )
    other = a.post(
        jobs_url(demo),
        json={"kind": "test.count", "params": {"steps": 3}},
        headers={"Idempotency-Key": "run-42"},
    )
    assert other.status_code == 409, other.text
    assert "run-42" in other.json()["detail"]
    # keys belong to their requester: another account's identical key starts its own job
    b = client_as("reviewer")
    theirs = b.post(jobs_url(demo), json=body, headers={"Idempotency-Key": "run-42"})
    assert theirs.status_code == 202 and theirs.json()["id"] != first.json()["id"]
    listed = client_as("reviewer").get(jobs_url(demo), params={"kind": "test.count"}).json()
    assert listed["total"] == 2
    bad = a.post(jobs_url(demo), json=body, headers={"Idempotency-Key": "has spaces"})
    assert bad.status_code == 422 and bad.json()["errors"][0]["loc"] == ["header", "Idempotency-Key"]


@pytest.mark.parametrize(
    ("body", "loc"),
    [
        ({"kind": "no-such-kind", "params": {}}, ["body", "kind"]),
        ({"kind": "test.count", "params": {"overlap": 1.0}}, ["body", "params", "overlap"]),
        ({"kind": "test.count", "params": {"steps": 0}}, ["body", "params", "steps"]),
        ({"kind": "test.count", "params": {"bogus": 1}}, ["body", "params", "bogus"]),
        (
            {"kind": "test.spectra", "params": {"n_samples": 2048, "segment_samples": 4096}},
            ["body", "params", "segment_samples"],
        ),
        ({"params": {}}, ["body", "kind"]),
    ],
)
def test_bad_requests_are_422_naming_the_field_and_create_nothing(
    client_as: Any, demo: Any, body: dict[str, Any], loc: list[Any]
) -> None:
    a = client_as("supplier_a")
    r = a.post(jobs_url(demo), json=body)
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert loc in [e["loc"] for e in r.json()["errors"]], r.json()
    assert a.get(jobs_url(demo)).json()["total"] == 0


def test_unknown_kind_lists_the_known_ones(client_as: Any, demo: Any) -> None:
    r = client_as("supplier_a").post(jobs_url(demo), json={"kind": "waterfal", "params": {}})
    assert r.status_code == 422
    assert "unknown job kind 'waterfal'" in r.json()["detail"] and "test.count" in r.json()["detail"]


def test_supplier_isolation(client_as: Any, demo: Any) -> None:
    a, b, reviewer = client_as("supplier_a"), client_as("supplier_b"), client_as("reviewer")
    eq = a.post(f"/api/v1/projects/{demo.project_id}/equipment", json=WHEEL)
    assert eq.status_code == 201, eq.text
    eq_id = eq.json()["id"]
    # another organisation's equipment is refused as an input, naming the field
    r = b.post(jobs_url(demo), json={"kind": "test.count", "params": {"equipment_id": eq_id}})
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "params", "equipment_id"]
    mine = start(a, demo, "test.count", {"equipment_id": eq_id})
    assert mine["equipment_id"] == eq_id and mine["organisation_id"] == str(
        demo.organisation_ids["supplier_a"]
    )
    by_reviewer = start(reviewer, demo, "test.count", {"equipment_id": eq_id})  # on A's equipment: A's scope
    project_wide = start(reviewer, demo, "test.count", {})  # no organisation: not a supplier's business
    assert project_wide["organisation_id"] is None
    wait_for(a, demo, mine["id"])
    assert b.get(jobs_url(demo, f"/{mine['id']}")).status_code == 404
    assert b.post(jobs_url(demo, f"/{mine['id']}/cancel")).status_code == 404
    assert b.get(jobs_url(demo, f"/{mine['id']}/events")).status_code == 404
    assert b.get(jobs_url(demo)).json()["total"] == 0
    assert a.get(jobs_url(demo, f"/{project_wide['id']}")).status_code == 404
    assert {j["id"] for j in a.get(jobs_url(demo)).json()["items"]} == {mine["id"], by_reviewer["id"]}
    assert reviewer.get(jobs_url(demo)).json()["total"] == 3
    on_wheel = reviewer.get(jobs_url(demo), params={"equipment_id": eq_id}).json()
    assert {j["id"] for j in on_wheel["items"]} == {mine["id"], by_reviewer["id"]}
    viewer = client_as("viewer")
    assert viewer.get(jobs_url(demo, f"/{mine['id']}")).status_code == 200
    assert viewer.post(jobs_url(demo), json={"kind": "test.count", "params": {}}).status_code == 403
    assert viewer.post(jobs_url(demo, f"/{mine['id']}/cancel")).status_code == 403


def test_list_filters_and_pages(client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    ids = [start(a, demo, "test.count", {"steps": 1})["id"] for _ in range(3)]
    failed = start(a, demo, "test.count", {"steps": 2, "fail_at": 0})["id"]
    spectra = start(a, demo, "test.spectra", {"n_channels": 1, "n_samples": 4096, "segment_samples": 256})[
        "id"
    ]
    for job_id in [*ids, failed, spectra]:
        wait_for(a, demo, job_id)
    assert a.get(jobs_url(demo), params={"kind": "test.count"}).json()["total"] == 4
    assert [j["id"] for j in a.get(jobs_url(demo), params={"status": "failed"}).json()["items"]] == [failed]
    page = a.get(jobs_url(demo), params={"limit": 2, "offset": 1}).json()
    assert page["total"] == 5 and page["limit"] == 2 and page["offset"] == 1
    newest_first = [spectra, failed, *reversed(ids)]
    assert [j["id"] for j in page["items"]] == newest_first[1:3]
    assert a.get(jobs_url(demo), params={"status": "exploded"}).status_code == 422


def test_job_kinds_are_listed_with_their_parameter_schema(client_as: Any, demo: Any) -> None:
    kinds = {
        k["name"]: k
        for k in client_as("viewer").get(f"/api/v1/projects/{demo.project_id}/job-kinds").json()["items"]
    }
    assert kinds["test.count"]["params_schema"]["properties"]["overlap"]["exclusiveMaximum"] == 1
    assert kinds["test.spectra"]["max_attempts"] == 3


def test_a_key_that_races_in_is_answered_as_a_replay(
    app: Any, demo: Any, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Two requests with one key at the same moment: the loser's insert hits the unique constraint and
    it answers with the winner's job (or 409 if its body differs), never with a second job."""
    from dmhub.auth import service as auth_service
    from dmhub.core.errors import ProblemError
    from dmhub.core.principal import Principal
    from dmhub.jobs import service
    from dmhub.jobs.registry import get_kind
    from dmhub.projects.access import resolve_project_access

    kind = get_kind("test.count")

    def create(steps: int) -> tuple[Any, bool]:
        with app.state.db.session() as s:
            user = auth_service.get_user_or_raise(s, user_id=demo.user_ids["supplier_a"])
            access = resolve_project_access(s, principal=Principal.cli(user), project_id=demo.project_id)
            params = kind.params_model.model_validate({"steps": steps})
            return service.create(
                s,
                access=access,
                kind=kind,
                params=params,
                idempotency_key="race",
                settings=app.state.settings,
            )

    winner, created = create(2)
    assert created
    real = service._by_key
    seen: list[int] = []

    def lookup_misses_once(*args: Any, **kwargs: Any) -> Any:
        seen.append(1)
        return None if len(seen) == 1 else real(*args, **kwargs)

    monkeypatch.setattr(service, "_by_key", lookup_misses_once)
    loser, created = create(2)
    assert not created and loser.id == winner.id and len(seen) == 2
    seen.clear()
    with pytest.raises(ProblemError) as exc:
        create(3)
    assert exc.value.status == 409
