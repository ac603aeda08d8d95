"""Uploads through the HTTP API: one request or resumable parts, the mapping step, duplicates,
downloads, previews, and a corpus of broken files that leave nothing behind."""

from __future__ import annotations

import hashlib
import io
import itertools
import json
from pathlib import Path

import h5py
import numpy as np
import pytest
from sqlalchemy import func, select

from dmhub.measurements.models import Recording, RecordingChannel, Upload
from dmhub.measurements.uploads import MAPPING_FIXABLE

BAD_DIR = Path(__file__).resolve().parents[1] / "data" / "bad"


def csv_bytes(n: int = 3000, fs: float = 1000.0, *, units: bool = True, delimiter: str = ",") -> bytes:
    t = np.arange(n) / fs
    fx = 0.01 * np.sin(2 * np.pi * 50 * t)
    fz = 0.02 * np.cos(2 * np.pi * 120 * t)
    header = delimiter.join(["time [s]", "Fx [N]", "Fz [mN]"] if units else ["time", "ch1", "ch2"])
    lines = [header] + [
        delimiter.join(f"{v:.9g}" for v in row) for row in zip(t, fx, fz * 1e3 if units else fz, strict=True)
    ]
    return ("\n".join(lines) + "\n").encode()


def counts(app) -> tuple[int, int, int, list[Path]]:  # type: ignore[no-untyped-def]
    with app.state.db.session() as s:
        n_rec = s.scalar(select(func.count()).select_from(Recording))
        n_ch = s.scalar(select(func.count()).select_from(RecordingChannel))
        n_up = s.scalar(select(func.count()).select_from(Upload))
    root = app.state.blobs.root
    blobs = [p for p in root.rglob("*") if p.is_file() and p.parent != root / "tmp"]
    tmp = [p for p in (root / "tmp").glob("*")]
    return n_rec, n_ch, n_up, blobs + tmp


def test_one_request_upload_stores_an_si_recording(client_as, wheel_setup, app) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    data = csv_bytes()
    r = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": "run 3000rpm.csv"},
        content=data,
        headers={"content-type": "application/octet-stream"},
    )
    assert r.status_code == 201, r.text
    rec = r.json()
    assert rec["fs_hz"] == pytest.approx(1000.0)
    assert rec["n_samples"] == 3000 and rec["duration_s"] == pytest.approx(3.0)
    assert [(c["name"], c["unit"], c["original_unit"], c["scale_to_si"]) for c in rec["channels"]] == [
        ("Fx", "N", "N", 1.0),
        ("Fz", "N", "mN", 0.001),
    ]
    assert rec["original_sha256"] == hashlib.sha256(data).hexdigest()
    # The original comes back byte for byte; the canonical HDF5 holds SI values.
    orig = a.get(f"{wheel_setup.base}/recordings/{rec['id']}/original")
    assert orig.status_code == 200 and orig.content == data
    can = a.get(f"{wheel_setup.base}/recordings/{rec['id']}/canonical")
    assert hashlib.sha256(can.content).hexdigest() == rec["content_sha256"]
    with h5py.File(io.BytesIO(can.content)) as f:
        fz = f["data"][1]
    t = np.arange(3000) / 1000.0
    np.testing.assert_allclose(fz, 0.02 * np.cos(2 * np.pi * 120 * t), rtol=0, atol=1e-9)
    # listed under the run, visible to the reviewer, invisible to the other supplier
    assert [
        x["id"] for x in a.get(f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings").json()["items"]
    ] == [rec["id"]]
    assert client_as("reviewer").get(f"{wheel_setup.base}/recordings/{rec['id']}").status_code == 200
    assert client_as("supplier_b").get(f"{wheel_setup.base}/recordings/{rec['id']}").status_code == 404
    assert (
        client_as("supplier_b").get(f"{wheel_setup.base}/recordings/{rec['id']}/original").status_code == 404
    )


def test_resumable_upload_in_parts(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    data = csv_bytes(n=20000, delimiter=";")
    up = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads",
        json={"filename": "long.csv", "size_bytes": len(data)},
    )
    assert up.status_code == 201, up.text
    uid = up.json()["id"]
    cut = [0, 100_000, 250_000, len(data)]
    for start, stop in itertools.pairwise(cut):
        r = a.put(
            f"{wheel_setup.base}/uploads/{uid}/content",
            content=data[start:stop],
            headers={"Upload-Offset": str(start)},
        )
        assert r.status_code == 200, r.text
        assert r.json()["received_bytes"] == stop
    # A part sent from the wrong offset is refused with where to resume.
    bad = a.put(f"{wheel_setup.base}/uploads/{uid}/content", content=b"x", headers={"Upload-Offset": "5"})
    assert bad.status_code == 409 and bad.json()["received_bytes"] == len(data)
    assert a.get(f"{wheel_setup.base}/uploads/{uid}").json()["received_bytes"] == len(data)
    r = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={})
    assert r.status_code == 201, r.text
    assert r.json()["n_samples"] == 20000
    assert a.get(f"{wheel_setup.base}/uploads/{uid}").json()["state"] == "ingested"


def test_incomplete_upload_cannot_be_ingested(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    data = csv_bytes()
    uid = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads",
        json={"filename": "x.csv", "size_bytes": len(data)},
    ).json()["id"]
    a.put(f"{wheel_setup.base}/uploads/{uid}/content", content=data[:1000])
    r = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={})
    assert r.status_code == 409
    assert "1000 of" in r.json()["detail"]


def test_mapping_step(client_as, wheel_setup, app) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    data = csv_bytes(units=False)
    r = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": "raw.csv"},
        content=data,
    )
    assert r.status_code == 422, r.text
    problem = r.json()
    assert problem["code"] == "needs_mapping"
    assert {c["key"] for c in problem["raw_channels"]} >= {"ch1", "ch2"}
    uid = problem["upload_id"]
    assert counts(app)[0] == 0  # nothing stored as a recording yet
    # A wrong unit for the quantity is refused, the upload stays waiting ...
    wrong = a.post(
        f"{wheel_setup.base}/uploads/{uid}/ingest",
        json={
            "mapping": [
                {"key": "ch1", "name": "Fx", "quantity": "force", "unit": "N m", "axis": "x"},
                {"key": "ch2", "name": "Fz", "quantity": "force", "unit": "N", "axis": "z"},
            ]
        },
    )
    assert wrong.status_code == 422
    assert wrong.json()["code"] in ("unit_mismatch", "unknown_unit")
    # ... and the upload stays waiting for a corrected mapping (no second transfer of the file):
    waiting = a.get(f"{wheel_setup.base}/uploads/{uid}").json()
    assert waiting["state"] == "needs_mapping"
    assert waiting["inspection"]["last_error"]["code"] == wrong.json()["code"]
    ok = a.post(
        f"{wheel_setup.base}/uploads/{uid}/ingest",
        json={
            "mapping": [
                {"key": "ch1", "name": "Fx", "quantity": "force", "unit": "N", "axis": "x"},
                {"key": "ch2", "name": "Fz", "quantity": "force", "unit": "N", "axis": "z"},
            ]
        },
    )
    assert ok.status_code == 201, ok.text
    assert [(c["name"], c["axis"]) for c in ok.json()["channels"]] == [("Fx", "x"), ("Fz", "z")]


def test_duplicate_content_is_recognised(client_as, wheel_setup, app) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    data = csv_bytes()
    first = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings", params={"filename": "a.csv"}, content=data
    )
    assert first.status_code == 201
    before = counts(app)
    again = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.background_id}/recordings",
        params={"filename": "b.csv"},
        content=data,
    )
    assert again.status_code == 409
    body = again.json()
    assert body["recording_id"] == first.json()["id"]
    assert "a.csv" in body["detail"] and "already uploaded" in body["detail"]
    assert counts(app) == before


def test_preview_is_decimated_on_the_server(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    rec = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": "p.csv"},
        content=csv_bytes(n=30000),
    ).json()
    r = a.get(
        f"{wheel_setup.base}/recordings/{rec['id']}/preview", params={"max_points": 500, "channels": ["Fz"]}
    )
    assert r.status_code == 200, r.text
    pv = r.json()
    (ch,) = pv["channels"]
    assert ch["name"] == "Fz" and ch["unit"] == "N"
    assert len(ch["values"]) <= 500
    fz = 0.02 * np.cos(2 * np.pi * 120 * np.arange(30000) / 1000.0)
    assert max(ch["values"]) == pytest.approx(fz.max(), rel=1e-7)  # the envelope keeps the extremes
    assert min(ch["values"]) == pytest.approx(fz.min(), rel=1e-7)
    win = a.get(
        f"{wheel_setup.base}/recordings/{rec['id']}/preview", params={"t_start": 1.0, "t_end": 1.1}
    ).json()
    assert win["t_start_s"] >= 1.0 and win["t_end_s"] <= 1.1 + 1e-9
    bad = a.get(f"{wheel_setup.base}/recordings/{rec['id']}/preview", params={"channels": ["Mz"]})
    assert bad.status_code == 422 and "Mz" in bad.json()["detail"]


def test_background_link_must_be_a_background_run_of_the_equipment(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    r = a.post(
        f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}/runs",
        json={"name": "x", "background_before_id": wheel_setup.run_id},
    )
    assert r.status_code == 422
    assert "operating run" in r.json()["detail"]


BAD_FILES = sorted(p for p in BAD_DIR.iterdir() if p.is_file())


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.name for p in BAD_FILES])
def test_broken_files_are_refused_and_leave_nothing(path: Path, client_as, wheel_setup, app) -> None:  # type: ignore[no-untyped-def]
    # too_large.csv is small: it is refused under a configured limit below its size.
    app.state.settings.max_upload_bytes = 256 if path.name.startswith("too_large") else 1 << 20
    a = client_as("supplier_a")
    before = counts(app)
    r = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": path.name},
        content=path.read_bytes(),
    )
    assert 400 <= r.status_code < 500, (r.status_code, r.text)
    body = r.json()
    assert r.headers["content-type"].startswith("application/problem+json")
    assert body["detail"] and body["title"]
    if body.get("code") in MAPPING_FIXABLE and body.get("raw_channels"):
        # Not refused: a mapping can fix it, so it waits for the mapping step (staged, not stored) and the
        # answer names the upload to post the mapping to. Abandoning it removes it all.
        assert r.status_code == 422 and body["upload_state"] == "needs_mapping"
        assert counts(app)[:2] == before[:2]
        staged = a.get(f"{wheel_setup.base}/uploads/{body['upload_id']}").json()
        assert staged["state"] == "needs_mapping" and staged["inspection"]["code"] == body["code"]
        assert a.delete(f"{wheel_setup.base}/uploads/{body['upload_id']}").status_code == 204
    else:
        assert "upload_id" not in body, f"{path.name} was refused, yet its upload was kept"
    assert counts(app) == before, "a refused upload left a row or a file behind"


def test_single_request_upload_takes_a_mapping(client_as, wheel_setup, app) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    mapping = [
        {"key": "ch1", "name": "Fx", "quantity": "force", "unit": "N", "axis": "x"},
        {"key": "ch2", "name": "Fz", "quantity": "force", "unit": "N", "axis": "z"},
    ]
    r = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": "raw.csv", "mapping": json.dumps(mapping)},
        content=csv_bytes(units=False),
    )
    assert r.status_code == 201, r.text
    assert [(c["name"], c["unit"], c["axis"]) for c in r.json()["channels"]] == [
        ("Fx", "N", "x"),
        ("Fz", "N", "z"),
    ]
    bad = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": "raw2.csv", "mapping": '[{"key": "ch1", "axis": "w"}]'},
        content=csv_bytes(units=False) + b"\n",
    )
    assert bad.status_code == 422 and bad.json()["errors"][0]["loc"] == ["query", "mapping"]
    assert "axis" in bad.json()["detail"]
    assert counts(app)[2] == 1  # the refused mapping was refused before any byte was staged


def test_a_refusal_a_mapping_can_fix_keeps_the_file_and_lists_it_for_the_run(
    client_as, wheel_setup, app
) -> None:  # type: ignore[no-untyped-def]
    """Repeated channel names: the answer names the upload, the run lists it as pending (a reloaded page
    finds it), and a mapping that renames one channel stores it — the file is sent once."""
    a = client_as("supplier_a")
    r = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": "twice.csv"},
        content=(BAD_DIR / "duplicate_channel.csv").read_bytes(),
    )
    assert r.status_code == 422 and r.json()["code"] == "duplicate_channel", r.text
    uid = r.json()["upload_id"]
    keys = [c["key"] for c in r.json()["raw_channels"]]
    pending = a.get(f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads").json()["items"]
    assert [(p["id"], p["state"]) for p in pending] == [(uid, "needs_mapping")]
    assert [c["key"] for c in pending[0]["inspection"]["raw_channels"]] == keys
    value_keys = [k for k, c in zip(keys, r.json()["raw_channels"], strict=True) if not c["is_time"]]
    ok = a.post(
        f"{wheel_setup.base}/uploads/{uid}/ingest",
        json={"mapping": [{"key": value_keys[1], "name": "Fx2"}]},
    )
    assert ok.status_code == 201, ok.text
    assert [c["name"] for c in ok.json()["channels"]] == ["Fx", "Fx2"]
    assert a.get(f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads").json()["items"] == []
