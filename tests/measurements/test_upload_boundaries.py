"""What an independent review of the upload boundary found, each as a test: concurrent ingests of one upload,
thousands of channels, refusals a mapping can fix by skipping a channel, files with nothing to map, absurd
sample rates, Japanese (Shift-JIS) headers."""

from __future__ import annotations

import io
import threading
import uuid
from typing import Any

import numpy as np
import pytest
import scipy.io
from sqlalchemy import func, select

from dmhub.core.errors import ProblemError
from dmhub.measurements import schemas
from dmhub.measurements.models import Recording, Upload
from dmhub.measurements.uploads import ingest_staged
from tests.measurements.test_uploads import BAD_DIR, csv_bytes


def _post(a: Any, setup: Any, name: str, data: bytes, **params: Any) -> Any:
    return a.post(
        f"{setup.base}/runs/{setup.run_id}/recordings", params={"filename": name, **params}, content=data
    )


def test_concurrent_ingests_of_one_upload_store_it_once(client_as, wheel_setup, app, demo) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    up = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads", json={"filename": "twice.csv"}
    ).json()
    assert (
        a.put(f"{wheel_setup.base}/uploads/{up['id']}/content", content=csv_bytes(20_000)).status_code == 200
    )
    outcomes: list[Any] = []
    start = threading.Barrier(3)

    def ingest() -> None:
        start.wait()
        try:
            outcomes.append(
                ingest_staged(
                    db=app.state.db,
                    blobs=app.state.blobs,
                    equipment_id=uuid.UUID(wheel_setup.equipment_id),
                    upload_id=uuid.UUID(up["id"]),
                    options=schemas.IngestOptions(),
                    max_bytes=app.state.settings.max_upload_bytes,
                    actor=None,
                    project_id=None,
                )
            )
        except ProblemError as exc:
            outcomes.append(exc)

    threads = [threading.Thread(target=ingest) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    stored = [o for o in outcomes if not isinstance(o, ProblemError) and o.recording is not None]
    refused = [o for o in outcomes if isinstance(o, ProblemError)]
    assert len(stored) == 1 and len(refused) == 2, outcomes
    assert all(p.status == 409 for p in refused)
    with app.state.db.session() as s:
        assert s.scalar(select(func.count()).select_from(Recording)) == 1
    assert list(app.state.blobs.staging_dir.glob("*")) == []


def test_thousands_of_channels_are_stored_and_too_many_are_413(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    n_ch = 9000  # the channel attributes exceed an HDF5 object header (64 KiB): dense attribute storage
    header = ",".join(f"Force channel {i:05d} [N]" for i in range(n_ch))
    rows = [",".join(f"{(i + k) % 7}.5" for i in range(n_ch)) for k in range(4)]
    data = ("# fs = 1000 Hz\n" + header + "\n" + "\n".join(rows) + "\n").encode()
    r = _post(a, wheel_setup, "wide.csv", data)
    assert r.status_code == 201, r.text[:300]
    assert len(r.json()["channels"]) == n_ch and r.json()["channels"][-1]["name"] == "Force channel 08999"
    too_many = ",".join(f"F{i} [N]" for i in range(10_001))
    r = _post(
        a,
        wheel_setup,
        "wider.csv",
        ("# fs = 1000 Hz\n" + too_many + "\n" + ",".join(["1"] * 10_001) + "\n").encode(),
    )
    assert r.status_code == 413 and "10001 channels" in r.json()["detail"], r.text[:300]


def test_a_short_channel_keeps_the_upload_and_skipping_it_stores_the_rest(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    r = _post(a, wheel_setup, "short.csv", (BAD_DIR / "unequal_lengths.csv").read_bytes())
    assert r.status_code == 422 and r.json()["code"] == "unequal_lengths", r.text
    assert "skip" in r.json()["detail"]
    uid = r.json()["upload_id"]
    short = r.json()["channel"]
    ok = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={"mapping": [{"key": short, "skip": True}]})
    assert ok.status_code == 201, ok.text
    assert short not in [c["name"] for c in ok.json()["channels"]]


def test_a_file_with_nothing_to_map_is_refused_for_good(client_as, wheel_setup, app) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    buf = io.BytesIO()
    scipy.io.savemat(buf, {"note": "only text here", "names": np.array(["a", "b"], dtype=object)})
    r = _post(a, wheel_setup, "notes.mat", buf.getvalue())
    assert r.status_code == 422 and r.json()["code"] == "no_channels", r.text
    assert "upload_id" not in r.json()
    with app.state.db.session() as s:
        assert s.scalar(select(func.count()).select_from(Upload)) == 0


@pytest.mark.parametrize("fs", ["5e-324", "1e-300", "1e12"])
def test_absurd_sample_rates_are_refused(fs: str, client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    r = _post(a, wheel_setup, "nofs.csv", b"Fx [N]\n1.0\n2.0\n3.0\n", fs_hz=fs)
    assert r.status_code == 422, r.text
    assert r.json()["errors"][0]["loc"] == ["query", "fs_hz"]
    in_file = _post(a, wheel_setup, "tiny.csv", f"# fs = {fs} Hz\nFx [N]\n1.0\n2.0\n".encode())
    assert in_file.status_code == 422 and "outside" in in_file.json()["detail"], in_file.text


def test_a_shift_jis_header_is_read_as_japanese(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    text = "# fs = 1000 Hz\n力X [N],力Y [N],トルクZ [N m]\n1.0,2.0,3.0\n1.5,2.5,3.5\n"
    r = _post(a, wheel_setup, "jis.csv", text.encode("cp932"))
    assert r.status_code == 201, r.text
    assert [c["name"] for c in r.json()["channels"]] == ["力X", "力Y", "トルクZ"]
    assert r.json()["metadata"]["csv.encoding"] == "cp932"
    latin = "# fs = 1000 Hz\nTempérature Fx [N],Gerät Fy [N],Fz [µN]\n1.0,2.0,3.0\n"
    r = _post(a, wheel_setup, "latin.csv", latin.encode("cp1252"))
    assert r.status_code == 201, r.text
    assert [c["name"] for c in r.json()["channels"]] == ["Température Fx", "Gerät Fy", "Fz"]
