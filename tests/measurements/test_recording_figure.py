"""``GET …/recordings/{id}/figure``: the standard time-series figure of a window of a recording
(dmhub.figures.timeseries), read block by block on the server — the same points as
``timeseries_figure`` on the whole record in memory, min/max envelopes that keep every spike, one row per
unit with the units on the axes, and clear 422s for windows and channels that do not exist."""

from __future__ import annotations

import io
import uuid
from typing import Any

import numpy as np
import pytest

from dmhub.figures import to_json_dict
from dmhub.figures.timeseries import timeseries_figure
from dmhub.ingest.canonical import read_canonical
from dmhub.measurements.models import Recording

FS = 2000.0
N = 150_001  # three canonical blocks of 65 536 samples and a bit
NAMES = ["Fx", "Fz", "Mz"]
UNITS = ["N", "N", "N m"]


def npz_bytes() -> tuple[bytes, np.ndarray]:
    rng = np.random.default_rng(21)
    t = np.arange(N) / FS
    data = np.vstack(
        [
            0.05 * np.sin(2 * np.pi * 7.0 * t) + 0.001 * rng.standard_normal(N),
            0.02 * rng.standard_normal(N),
            1e-3 * np.cos(2 * np.pi * 3.0 * t),
        ]
    )
    data[1, 98_765] = 4.0  # one sample wide: the envelope must keep it at any zoom
    data[2, 70_000] = -0.5
    buf = io.BytesIO()
    np.savez(buf, data=data, channel_names=np.array(NAMES), units=np.array(UNITS), fs_hz=np.array(FS))
    return buf.getvalue(), data


@pytest.fixture
def recording(client_as, wheel_setup, app) -> dict[str, Any]:  # type: ignore[no-untyped-def]
    content, _ = npz_bytes()
    r = client_as("supplier_a").post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": "long.npz"},
        content=content,
        headers={"content-type": "application/octet-stream"},
    )
    assert r.status_code == 201, r.text
    rec: dict[str, Any] = r.json()
    with app.state.db.session() as s:
        sha = s.get(Recording, uuid.UUID(rec["id"])).content_sha256
    stored = read_canonical(app.state.blobs.path_for(sha))
    rec["_samples"] = stored.to_array().astype(np.float64)
    rec["_t0"] = stored.t0_s
    rec["_url"] = f"{wheel_setup.base}/recordings/{rec['id']}/figure"
    return rec


def reference(rec: dict[str, Any], rows: list[int], **kwargs: Any) -> dict[str, Any]:
    """The same figure from the samples in memory (``timeseries_figure``)."""
    x = rec["_samples"][rows]
    quantity = ["Torque" if UNITS[i] == "N m" else "Force" for i in rows]
    return to_json_dict(
        timeseries_figure(
            x,
            FS,
            t0_s=rec["_t0"],
            units=[UNITS[i] for i in rows],
            channel_names=[NAMES[i] for i in rows],
            quantity=quantity,
            arrangement="units",
            **kwargs,
        )
    )


def test_the_whole_record_is_the_min_max_envelope_with_units(client_as, recording) -> None:  # type: ignore[no-untyped-def]
    r = client_as("supplier_a").get(recording["_url"], params={"max_points": 1200})
    assert r.status_code == 200, r.text
    fig = r.json()
    ref = reference(recording, [0, 1, 2], max_points=1200)
    assert [t["name"] for t in fig["data"]] == NAMES
    for got, want in zip(fig["data"], ref["data"], strict=True):
        assert got["x"] == want["x"] and got["y"] == want["y"]  # block by block = all at once, bit for bit
        assert len(got["y"]) <= 1200 and got["meta"]["envelope"] == "min/max"
    x = recording["_samples"]
    for i, t in enumerate(fig["data"]):
        assert max(t["y"]) == x[i].max() and min(t["y"]) == x[i].min()
    fz = fig["data"][1]
    assert fz["x"][fz["y"].index(4.0)] == pytest.approx(98_765 / FS, abs=1e-9)
    layout = fig["layout"]
    # one row per unit: forces together in N, the torque in N m; time in s under the bottom row
    assert [t.get("yaxis", "y") for t in fig["data"]] == ["y", "y", "y2"]
    assert layout["yaxis"]["title"]["text"] == "Force [N]"
    assert layout["yaxis2"]["title"]["text"] == "Torque [N m]"
    assert layout["xaxis2"]["title"]["text"] == "Time [s]"
    meta = layout["meta"]
    assert meta["kind"] == "timeseries" and meta["units"] == {"x": "s", "y": UNITS}
    assert meta["n_samples"] == N and meta["window_samples"] == [0, N] and meta["decimated"]
    assert meta["bucket_samples"] == -(-N // 600)
    assert meta["time_range_s"] == [0.0, pytest.approx((N - 1) / FS)]
    assert meta["recording_id"] == recording["id"]


def test_a_zoomed_window_is_decimated_again_down_to_the_samples(client_as, recording) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    # A window across a block boundary (65 536 / 2000 Hz = 32.768 s), still decimated.
    params = {"t_start_s": 30.0, "t_end_s": 55.5, "max_points": 800, "channel": ["Mz", "Fz"]}
    fig = a.get(recording["_url"], params=params).json()
    ref = reference(recording, [2, 1], max_points=800, time_range_s=(30.0, 55.5))
    assert [t["name"] for t in fig["data"]] == ["Mz", "Fz"]
    for got, want in zip(fig["data"], ref["data"], strict=True):
        assert got["x"] == want["x"] and got["y"] == want["y"]
    assert fig["layout"]["meta"]["window_samples"] == [60_000, 111_001]
    assert max(fig["data"][1]["y"]) == 4.0 and min(fig["data"][0]["y"]) == -0.5
    # Few enough samples: the raw samples themselves.
    fig = a.get(recording["_url"], params={"t_start_s": 49.0, "t_end_s": 49.25, "channel": "Fz"}).json()
    (t,) = fig["data"]
    assert t["meta"]["envelope"] == "samples" and t["meta"]["bucket_samples"] == 1
    np.testing.assert_array_equal(t["y"], recording["_samples"][1, 98_000:98_501])
    assert t["x"][0] == pytest.approx(49.0) and t["x"][-1] == pytest.approx(49.25)
    assert fig["layout"]["yaxis"]["title"]["text"] == "Force [N]" and "yaxis2" not in fig["layout"]
    # Only a start: to the end of the record.
    fig = a.get(recording["_url"], params={"t_start_s": 70.0, "max_points": 400}).json()
    assert fig["layout"]["meta"]["window_samples"] == [140_000, N]
    ref = reference(recording, [0, 1, 2], max_points=400, time_range_s=(70.0, (N - 1) / FS))
    assert [t["y"] for t in fig["data"]] == [t["y"] for t in ref["data"]]


def test_bad_windows_and_channels_are_refused_clearly(client_as, recording) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")

    def problem(params: dict[str, Any]) -> dict[str, Any]:
        r = a.get(recording["_url"], params=params)
        assert r.status_code == 422, r.text
        assert r.headers["content-type"].startswith("application/problem+json")
        body: dict[str, Any] = r.json()
        return body

    body = problem({"channel": ["Fx", "Tq"]})
    assert "Tq" in body["detail"] and body["errors"][0]["loc"] == ["query", "channel"]
    body = problem({"t_start_s": 3.0, "t_end_s": 2.0})
    assert "after" in body["detail"] and body["errors"][0]["loc"] == ["query", "t_end_s"]
    body = problem({"t_start_s": 500.0})
    assert "holds no sample" in body["detail"] and "75" in body["detail"]
    assert problem({"t_start_s": "nan"})["errors"]
    assert problem({"max_points": 1})["errors"]


def test_the_figure_has_the_permission_of_the_preview(client_as, recording) -> None:  # type: ignore[no-untyped-def]
    assert client_as("reviewer").get(recording["_url"], params={"max_points": 100}).status_code == 200
    assert client_as("viewer").get(recording["_url"], params={"max_points": 100}).status_code == 200
    r = client_as("supplier_b").get(recording["_url"])
    assert r.status_code == 404
