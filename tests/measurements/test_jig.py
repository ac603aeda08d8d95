"""Jig correction through the API: an FRF set (HDF5 or UFF 58) → Q(ω) = S·R#(ω)."""

from __future__ import annotations

import io
import json
from pathlib import Path

import h5py
import numpy as np
import pytest
import pyuff

from dmhub.science.sensors import excitation_geometry_matrix

POINTS = np.array([[0.1, 0.1, 0.05], [-0.1, 0.1, 0.05], [-0.1, -0.1, 0.05], [0.1, -0.1, 0.0]])
FREQ = np.linspace(10.0, 1000.0, 100)


def distortion(freq: np.ndarray) -> np.ndarray:
    """A dynamometer that reads true below ~200 Hz and resonates at 800 Hz (per axis, plus cross-talk)."""
    r = freq / 800.0
    gain = 1.0 / (1.0 - r**2 + 2j * 0.05 * r)
    d = np.zeros((freq.size, 6, 6), dtype=complex)
    for i in range(6):
        d[:, i, i] = gain * (1.0 + 0.01 * i)
    d[:, 0, 4] = 0.02 * gain  # Fx picks up a little My
    return d


def frf_matrix() -> tuple[np.ndarray, np.ndarray]:
    s = excitation_geometry_matrix(POINTS)
    d = distortion(FREQ)
    return np.einsum("fij,jk->fik", d, s), d


def hdf5_bytes(frf: np.ndarray, points: np.ndarray = POINTS) -> bytes:
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f["freq_hz"] = FREQ
        f["frf"] = frf
        f["points_m"] = points
    return buf.getvalue()


def post(a, setup, filename: str, content: bytes, **params):  # type: ignore[no-untyped-def]
    return a.post(
        f"{setup.base}/campaigns/{setup.campaign_id}/jig-corrections",
        params={"filename": filename, **params},
        content=content,
    )


def q_of(a, setup, jig_id: str) -> np.ndarray:  # type: ignore[no-untyped-def]
    with h5py.File(io.BytesIO(a.get(f"{setup.base}/jig-corrections/{jig_id}/data").content)) as f:
        return f["q"][()]


def test_hdf5_frf_set_gives_the_inverse_distortion(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    frf, d = frf_matrix()
    r = post(a, wheel_setup, "hammer.h5", hdf5_bytes(frf), name="EM jig, hammer test")
    assert r.status_code == 201, r.text
    jig = r.json()
    assert jig["n_points"] == 4 and jig["n_freq"] == 100 and jig["summary"]["full_rank"]
    # With R = D·S and S of full row rank, S·R# = S·S#·D⁻¹ = D⁻¹ exactly.
    np.testing.assert_allclose(q_of(a, wheel_setup, jig["id"]), np.linalg.inv(d), rtol=1e-9, atol=1e-12)
    # Q ≈ I below the resonance: the quasi-static band ends where Q departs from I by 10 %.
    qs = jig["summary"]["quasi_static_max_hz"]
    assert 150 < qs < 300
    listed = a.get(f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}/jig-corrections").json()["items"]
    assert [j["id"] for j in listed] == [jig["id"]]
    assert client_as("supplier_b").get(f"{wheel_setup.base}/jig-corrections/{jig['id']}").status_code == 404


def uff_bytes(tmp_path: Path, frf: np.ndarray) -> bytes:
    sets = []
    for node in range(4):
        for ref in range(3):
            for out in range(6):
                sets.append(
                    pyuff.prepare_58(
                        func_type=4,
                        rsp_node=100,
                        rsp_dir=out + 1,
                        ref_node=node + 1,
                        ref_dir=ref + 1,
                        x=FREQ,
                        data=frf[:, out, 3 * node + ref],
                        abscissa_spacing=0,
                        orddenom_spec_data_type=13,
                        id1=f"FRF {out + 1}/{node + 1}:{ref + 1}",
                    )
                )
    path = tmp_path / "frf.uff"
    pyuff.UFF(str(path)).write_sets(sets, mode="add")
    return path.read_bytes()


def test_uff_frf_set_with_points(client_as, wheel_setup, tmp_path) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    frf, d = frf_matrix()
    content = uff_bytes(tmp_path, frf)
    points = {str(i + 1): POINTS[i].tolist() for i in range(4)}
    r = post(a, wheel_setup, "hammer.uff", content, points=json.dumps(points))
    assert r.status_code == 201, r.text
    np.testing.assert_allclose(q_of(a, wheel_setup, r.json()["id"]), np.linalg.inv(d), rtol=1e-6, atol=1e-9)
    missing = post(a, wheel_setup, "hammer.uff", content, points=json.dumps({"1": [0, 0, 0]}))
    assert missing.status_code == 422 and "node(s) 2, 3, 4" in missing.json()["detail"]


@pytest.mark.parametrize(
    ("mutate", "needle"),
    [
        (lambda frf: frf[:, :, :6], "must have shape (100, 6, 12)"),
        (lambda frf: np.where(np.arange(100)[:, None, None] == 5, np.nan, frf), "NaN"),
        (lambda frf: frf.real, "must be complex"),
    ],
)
def test_bad_frf_sets_are_refused(client_as, wheel_setup, app, mutate, needle) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    frf, _ = frf_matrix()
    r = post(a, wheel_setup, "bad.h5", hdf5_bytes(mutate(frf)))
    assert r.status_code == 422, r.text
    assert needle in r.json()["detail"]
    root = app.state.blobs.root
    assert [p for p in root.rglob("*") if p.is_file()] == []  # nothing stored, no staging file left


def test_reviewer_cannot_upload(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    frf, _ = frf_matrix()
    assert post(client_as("reviewer"), wheel_setup, "x.h5", hdf5_bytes(frf)).status_code == 403


@pytest.mark.parametrize("filename", ["../x.h5", "\x1b.h5", "a:b.h5"])
def test_unsafe_frf_set_file_name_is_a_422_naming_the_parameter(
    client_as, wheel_setup, app, filename
) -> None:  # type: ignore[no-untyped-def]
    """Issue #15: the refusal of the name escaped as a 500 (and only after the whole body was read)."""
    frf, _ = frf_matrix()
    r = post(client_as("supplier_a"), wheel_setup, filename, hdf5_bytes(frf))
    assert r.status_code == 422, r.text
    body = r.json()
    assert r.headers["content-type"].startswith("application/problem+json")
    assert body["errors"][0]["loc"] == ["query", "filename"]
    assert "is refused" in body["errors"][0]["msg"]
    assert [p for p in app.state.blobs.root.rglob("*") if p.is_file()] == []
