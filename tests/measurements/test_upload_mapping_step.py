"""The mapping step of an upload (issue 19 item 3) through the HTTP API: the value preview of every raw
channel (against the values this test wrote), a column mapped as time (the sample rate computed by hand
from the values written), and which refusals keep the upload staged for a mapping and which delete it."""

from __future__ import annotations

import io

import h5py
import numpy as np
import pytest

from dmhub.ingest.base import ERROR_CODES
from dmhub.ingest.value_preview import PREVIEW_ROWS
from dmhub.measurements.uploads import MAPPING_FIXABLE


def send(a, setup, filename: str, content: bytes):  # type: ignore[no-untyped-def]
    return a.post(
        f"{setup.base}/runs/{setup.run_id}/recordings", params={"filename": filename}, content=content
    )


def pending_ids(a, setup) -> list[str]:  # type: ignore[no-untyped-def]
    return [u["id"] for u in a.get(f"{setup.base}/runs/{setup.run_id}/uploads").json()["items"]]


# -- the value preview ----------------------------------------------------------------------------------------


def test_csv_preview_gives_the_first_rows_of_every_column(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(19)
    n = 50
    columns = {"t": np.arange(n) / 3000.0, **{k: rng.normal(size=n) for k in "abcdef"}}
    text = ["t,a,b,c,d,e,f"] + [",".join(f"{columns[k][i]:.7g}" for k in "tabcdef") for i in range(n)]
    a = client_as("supplier_a")
    r = send(a, wheel_setup, "six.csv", ("\n".join(text) + "\n").encode())
    assert r.status_code == 422 and r.json()["code"] == "needs_mapping", r.text
    body = r.json()
    # the expected values: the tokens this test printed, parsed back (the file's values, no unit applied)
    expected = {
        k: [float(line.split(",")[j]) for line in text[1 : PREVIEW_ROWS + 1]] for j, k in enumerate("tabcdef")
    }
    assert body["preview"] == expected
    assert body["file_fs_hz"] is None  # the file states no rate (its time column gives one)
    staged = a.get(f"{wheel_setup.base}/uploads/{body['upload_id']}").json()
    assert staged["inspection"]["preview"] == expected  # kept for a reloaded page


def test_short_csv_preview_and_missing_values_are_null(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    r = send(a, wheel_setup, "short.csv", b"t [s],Fx [N],Fx [N]\n0.000,1.5,\n0.001,-2.25,3\n")
    assert r.status_code == 422 and r.json()["code"] == "duplicate_channel", r.text
    preview = r.json()["preview"]
    keys = [c["key"] for c in r.json()["raw_channels"]]
    assert preview == {keys[0]: [0.0, 0.001], keys[1]: [1.5, -2.25], keys[2]: [None, 3.0]}


def test_hdf5_preview_gives_the_first_values_of_each_dataset(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    ch1 = np.linspace(-1.0, 1.0, 40)
    ch2 = np.arange(40, dtype=np.float32) * 0.5
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:  # no units: the file needs a mapping
        f.create_dataset("ch1", data=ch1)
        f.create_dataset("ch2", data=ch2)
        f.attrs["fs_hz"] = 1000.0
    a = client_as("supplier_a")
    r = send(a, wheel_setup, "raw.h5", buf.getvalue())
    assert r.status_code == 422 and r.json()["code"] == "needs_mapping", r.text
    preview = r.json()["preview"]
    assert r.json()["file_fs_hz"] == 1000.0  # stated by the file's attribute
    by_name = {k.strip("/"): v for k, v in preview.items()}
    assert by_name["ch1"] == pytest.approx(ch1[:PREVIEW_ROWS].tolist(), abs=0)
    assert by_name["ch2"] == [float(v) for v in ch2[:PREVIEW_ROWS]]


# -- a column mapped as time ----------------------------------------------------------------------------------


def _clock_csv(step_ms: float, n: int = 400, *, jump_at: int | None = None) -> bytes:
    lines = ["n,clock,x"]
    for k in range(n):
        t = k * step_ms + (step_ms * 0.5 if jump_at is not None and k >= jump_at else 0.0)
        lines.append(f"{k},{t:.4f},{np.sin(0.1 * k):.6f}")
    return ("\n".join(lines) + "\n").encode()


TIME_MAPPING = [
    {"key": "n", "skip": True},
    {"key": "clock", "quantity": "time", "unit": "ms"},
    {"key": "x", "name": "Fx", "quantity": "force", "unit": "N", "axis": "x"},
]


def test_a_column_mapped_as_time_gives_the_sample_rate(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    r = send(a, wheel_setup, "clock.csv", _clock_csv(0.4))
    assert r.status_code == 422 and r.json()["code"] == "needs_mapping", r.text
    uid = r.json()["upload_id"]
    ok = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={"mapping": TIME_MAPPING})
    assert ok.status_code == 201, ok.text
    rec = ok.json()
    # by hand: 400 samples, 0.4 ms apart → fs = 399 / (399 · 0.4e-3 s) = 2500 Hz; t0 = 0
    assert rec["fs_hz"] == pytest.approx(2500.0, rel=1e-12)
    assert rec["n_samples"] == 400 and rec["t0_s"] == 0.0
    assert [(c["name"], c["quantity"], c["axis"]) for c in rec["channels"]] == [("Fx", "force", "x")]


def test_a_time_column_with_a_gap_is_refused_as_the_csv_reader_refuses_it(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    r = send(a, wheel_setup, "gap.csv", _clock_csv(0.4, jump_at=200))
    uid = r.json()["upload_id"]
    bad = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={"mapping": TIME_MAPPING})
    assert bad.status_code == 422 and bad.json()["code"] == "non_uniform_time", bad.text
    assert "sample 200" in bad.json()["detail"]
    assert uid not in pending_ids(a, wheel_setup)  # the file is wrong: nothing is kept


def test_a_time_column_needs_a_time_unit_and_only_one(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    uid = send(a, wheel_setup, "clock2.csv", _clock_csv(0.4)).json()["upload_id"]
    volts = [dict(TIME_MAPPING[0]), {"key": "clock", "quantity": "time", "unit": "V"}, TIME_MAPPING[2]]
    r = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={"mapping": volts})
    assert r.status_code == 422 and r.json()["code"] == "unit_mismatch" and r.json()["channel"] == "clock"
    assert "fs_hz" not in r.json()["detail"]
    two = [{"key": "n", "quantity": "time"}, TIME_MAPPING[1], TIME_MAPPING[2]]
    r = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={"mapping": two})
    assert r.status_code == 422 and r.json()["code"] == "bad_mapping"
    assert pending_ids(a, wheel_setup) == [uid]  # both refusals are fixable: still waiting
    ok = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json={"mapping": TIME_MAPPING})
    assert ok.status_code == 201, ok.text


# -- which refusals keep the upload for a mapping -------------------------------------------------------------

FIXABLE_CASES: dict[str, tuple[bytes, dict[str, object]]] = {
    "needs_mapping": (
        b"t,a\n0,1\n0.001,2\n0.002,3\n",
        {"mapping": [{"key": "a", "name": "Fx", "quantity": "force", "unit": "N"}]},
    ),
    "bad_mapping": (b"", {}),  # from a wrong mapping of a good file, below
    "unit_mismatch": (b"", {}),  # from a wrong mapping, below
    "unknown_unit": (
        b"t [s],Fx [furlong]\n0,1\n0.001,2\n",
        {"mapping": [{"key": "Fx", "unit": "N"}]},
    ),
    "duplicate_channel": (
        b"t [s],Fx [N],Fx [N]\n0,1,2\n0.001,1,2\n",
        {"mapping": [{"key": "Fx (column 3)", "name": "Fy"}]},
    ),
    "bad_channel_name": (
        (b"t [s],F\x01x [N]\n0,1\n0.001,2\n"),
        {"mapping": [{"key": "F\x01x", "name": "Fx"}]},
    ),
    "no_channels": (b"t [s],Fx [N]\n0,1\n0.001,2\n", {"mapping": [{"key": "Fx", "skip": False}]}),
    "missing_sample_rate": (b"Fx [N],Fy [N]\n1,2\n3,4\n", {"fs_hz": 1000.0}),
    "contradictory_sample_rate": (
        b"# fs = 1000 Hz\nt [s],Fx [N]\n0.000,0\n0.002,1\n0.004,2\n0.006,3\n",
        {"mapping": [{"key": "t", "skip": True}]},
    ),
    "unequal_lengths": (b"", {}),  # HDF5, below
    "empty_channel": (
        b"t [s],Fx [N],Fz [N]\n0.000,1.0,\n0.001,1.1,\n0.002,1.2,\n",
        {"mapping": [{"key": "Fz", "skip": True}]},
    ),
}


def _unequal_h5() -> bytes:
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f.attrs["fs_hz"] = 100.0
        f.create_dataset("Fx", data=np.ones(20)).attrs["unit"] = "N"
        f.create_dataset("Fy", data=np.ones(15)).attrs["unit"] = "N"
    return buf.getvalue()


def test_the_fixable_list_is_a_list_of_ingest_codes() -> None:
    assert set(ERROR_CODES) >= MAPPING_FIXABLE
    assert set(FIXABLE_CASES) == MAPPING_FIXABLE


@pytest.mark.parametrize("code", sorted(MAPPING_FIXABLE))
def test_each_fixable_refusal_keeps_the_upload_staged_and_mappable(code: str, client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    content, fix = FIXABLE_CASES[code]
    filename = f"{code}.csv"
    first: dict[str, object] | None = None
    if code == "unequal_lengths":
        content, filename, fix = _unequal_h5(), "unequal.h5", {}
    if code in ("bad_mapping", "unit_mismatch"):
        content = b"t [s],Fx [N]\n0,1\n0.001,2\n"
        first = {
            "bad_mapping": {"mapping": [{"key": "nope", "unit": "N"}]},
            "unit_mismatch": {"mapping": [{"key": "Fx", "quantity": "acceleration"}]},
        }[code]
    if code == "no_channels":
        first = {"mapping": [{"key": "Fx", "skip": True}]}
    if first is None:
        r = send(a, wheel_setup, filename, content)
    else:  # a good file refused for the wrong mapping it was sent with (the resumable flow)
        staged = a.post(f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads", json={"filename": filename})
        uid = staged.json()["id"]
        assert a.put(f"{wheel_setup.base}/uploads/{uid}/content", content=content).status_code == 200
        r = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json=first)
    assert r.status_code == 422, r.text
    body = r.json()
    assert body["code"] == code, body
    assert body["upload_state"] == "needs_mapping"
    uid = body["upload_id"]
    assert uid in pending_ids(a, wheel_setup)
    waiting = a.get(f"{wheel_setup.base}/uploads/{uid}").json()
    assert waiting["state"] == "needs_mapping" and waiting["inspection"]["code"] == code
    assert waiting["inspection"]["raw_channels"] and waiting["inspection"]["preview"]
    if code == "unequal_lengths":
        keys = [c["key"] for c in waiting["inspection"]["raw_channels"]]
        fix = {"mapping": [{"key": next(k for k in keys if k.endswith("Fy")), "skip": True}]}
    if code == "no_channels":
        fix = {"mapping": [{"key": "Fx", "skip": False}]}
    ok = a.post(f"{wheel_setup.base}/uploads/{uid}/ingest", json=fix)
    assert ok.status_code == 201, ok.text
    assert uid not in pending_ids(a, wheel_setup)


UNFIXABLE = {
    "nan_values": b"t [s],Fx [N]\n0,1\n0.001,nan\n0.002,3\n",
    "bad_number": b"t [s],Fx [N]\n0,1\n0.001,x1\n0.002,3\n",
    "non_uniform_time": b"t [s],Fx [N]\n0,1\n0.001,2\n0.005,3\n0.006,4\n",
    "truncated_file": b"t [s],Fx [N],Fy [N]\n0,1,2\n0.001,2",
}


@pytest.mark.parametrize("code", sorted(UNFIXABLE))
def test_unfixable_refusals_delete_the_upload(code: str, client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    assert code not in MAPPING_FIXABLE
    a = client_as("supplier_a")
    r = send(a, wheel_setup, f"{code}.csv", UNFIXABLE[code])
    assert r.status_code == 422 and r.json()["code"] == code, r.text
    assert "upload_id" not in r.json()
    assert pending_ids(a, wheel_setup) == []


def test_an_hdf5_dataset_mapped_as_time_gives_the_sample_rate(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    """The readers without a time hook (HDF5 here): first and last values read through the block source."""
    n = 300
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f.create_dataset("clock", data=np.arange(n) * 0.5)  # ms, no unit attribute
        f.create_dataset("x", data=np.sin(np.arange(n) * 0.2))
    a = client_as("supplier_a")
    r = send(a, wheel_setup, "clock.h5", buf.getvalue())
    assert r.status_code == 422 and r.json()["code"] == "needs_mapping", r.text
    keys = {k.strip("/"): k for k in r.json()["preview"]}
    assert r.json()["preview"][keys["clock"]][:3] == [0.0, 0.5, 1.0]
    mapping = [
        {"key": keys["clock"], "quantity": "time", "unit": "ms"},
        {"key": keys["x"], "name": "ax", "quantity": "acceleration", "unit": "m/s^2", "axis": "x"},
    ]
    ok = a.post(f"{wheel_setup.base}/uploads/{r.json()['upload_id']}/ingest", json={"mapping": mapping})
    assert ok.status_code == 201, ok.text
    # by hand: 300 samples 0.5 ms apart → fs = 299 / (299 · 0.5e-3 s) = 2000 Hz
    assert ok.json()["fs_hz"] == pytest.approx(2000.0, rel=1e-12) and ok.json()["n_samples"] == n
