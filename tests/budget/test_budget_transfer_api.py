"""Transfer-function uploads (issue #21, item 2): HDF5 written with h5py, MAT with scipy.io.savemat and
UFF 58 with pyuff give the same stored H; every mismatch with the configuration is a 422 naming the field;
the stored blob is the canonical HDF5 named by its SHA-256."""

from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest
import scipy.io

from dmhub.budget.transfer_files import DOFS, from_hdf5_bytes
from tests.budget.world import World, problem_locs

LABELS = ("RW1", "RW2", "RW3", "RW4", "CC1")
OUTPUTS = ("camera.los_x", "camera.los_y")
F = np.linspace(1.0, 200.0, 40)


def _inputs() -> list[str]:
    return [f"{lab}.{d}" for lab in LABELS for d in DOFS]


def _units() -> list[list[str]]:
    return [["rad/N" if d.startswith("F") else "rad/(N m)" for _ in LABELS for d in DOFS] for _ in OUTPUTS]


def _H() -> np.ndarray:
    rng = np.random.default_rng(7)
    shape = (F.size, len(OUTPUTS), 6 * len(LABELS))
    return rng.normal(size=shape) * 1e-6 + 1j * rng.normal(size=shape) * 1e-6


def _hdf5(path: Path, **override: Any) -> Path:
    data: dict[str, Any] = {
        "f_hz": F,
        "H": _H(),
        "outputs": list(OUTPUTS),
        "inputs": _inputs(),
        "units": _units(),
    }
    data.update(override)
    with h5py.File(path, "w") as f:
        for name, value in data.items():
            if value is None:
                continue
            if name in ("outputs", "inputs", "units"):
                f.create_dataset(name, data=np.array(value, dtype=h5py.string_dtype()))
            else:
                f.create_dataset(name, data=value)
    return path


def _upload(world: World, path: Path, name: str, **fields: str) -> Any:
    with path.open("rb") as fh:
        return world.reviewer.post(
            f"{world.b}/transfer-functions",
            files={"file": (path.name, fh, "application/octet-stream")},
            data={"name": name, **fields},
        )


def _stored(world: World, body: dict[str, Any]) -> Any:
    raw = world.app.state.blobs.path_for(body["sha256"]).read_bytes()
    assert hashlib.sha256(raw).hexdigest() == body["sha256"]
    return from_hdf5_bytes(raw)


def test_hdf5_upload(world: World, tmp_path: Path) -> None:
    r = _upload(world, _hdf5(tmp_path / "h.h5"), "fe model h5")
    assert r.status_code == 201, r.text
    body = r.json()
    assert body["source_format"] == "hdf5" and body["n_freq"] == F.size
    assert body["f_min_hz"] == 1.0 and body["f_max_hz"] == 200.0 and body["outputs"] == list(OUTPUTS)
    stored = _stored(world, body)
    assert np.array_equal(stored.H, _H()) and np.array_equal(stored.f_hz, F)
    r = world.clients["viewer"].get(f"{world.b}/transfer-functions/{body['id']}")
    assert r.status_code == 200 and r.json()["sha256"] == body["sha256"]
    assert _upload(world, _hdf5(tmp_path / "h.h5"), "fe model h5").status_code == 409  # name taken
    # columns in another order are stored in the installations' order
    order = np.random.default_rng(1).permutation(30)
    H = _H()[:, :, order]
    inputs = [_inputs()[k] for k in order]
    units = [[row[k] for k in order] for row in _units()]
    r = _upload(world, _hdf5(tmp_path / "p.h5", H=H, inputs=inputs, units=units), "permuted")
    assert r.status_code == 201, r.text
    assert np.array_equal(_stored(world, r.json()).H, _H())


def test_mat_upload(world: World, tmp_path: Path) -> None:
    path = tmp_path / "h.mat"
    H = _H()
    scipy.io.savemat(
        path,
        {
            "f_hz": F,
            "H_re": H.real,
            "H_im": H.imag,
            "outputs": np.array(OUTPUTS, dtype=object),
            "inputs": np.array(_inputs(), dtype=object),
            "units": np.array(_units(), dtype=object),
        },
    )
    r = _upload(world, path, "fe model mat")
    assert r.status_code == 201, r.text
    assert r.json()["source_format"] == "mat"
    assert np.allclose(_stored(world, r.json()).H, H, rtol=0, atol=0)


def test_uff_upload(world: World, tmp_path: Path) -> None:
    import pyuff

    path = tmp_path / "h.uff"
    uff = pyuff.UFF(str(path))
    H = _H()
    nodes = {
        "inputs": {str(100 + i): lab for i, lab in enumerate(LABELS)},
        "outputs": {"900:4": OUTPUTS[0], "900:5": OUTPUTS[1]},
    }
    records = []
    for i, out_dir in enumerate((4, 5)):
        for j, lab in enumerate(LABELS):
            for d, dof in enumerate(DOFS):
                sign = -1 if (j + d) % 3 == 0 else 1  # a negative reference direction flips the sign
                records.append(
                    pyuff.prepare_58(
                        func_type=4,
                        rsp_node=900,
                        rsp_dir=out_dir,
                        ref_node=100 + j,
                        ref_dir=sign * (d + 1),
                        x=F,
                        data=sign * H[:, i, 6 * j + d],
                        ordinate_axis_units_lab="rad",
                        orddenom_axis_units_lab="N" if dof.startswith("F") else "N m",
                        abscissa_spacing=0,
                        orddenom_spec_data_type=13,
                        id1=f"{OUTPUTS[i]} / {lab}.{dof}",
                    )
                )
    uff.write_sets(records, mode="overwrite")
    r = _upload(world, path, "fe model uff", uff_nodes=json.dumps(nodes))
    assert r.status_code == 201, r.text
    assert r.json()["source_format"] == "uff"
    assert np.allclose(_stored(world, r.json()).H, H, rtol=1e-6, atol=0)  # UFF ASCII keeps ~7 digits
    r = _upload(world, path, "fe model uff 2")
    assert r.status_code == 422 and ["body", "uff_nodes"] in problem_locs(r.json())


def _bad_cases() -> list[tuple[dict[str, Any], str]]:
    H = _H()
    f_bad = F.copy()
    f_bad[5] = f_bad[4]
    f_nan = F.copy()
    f_nan[3] = np.nan
    units = _units()
    units[1][4] = "rad/N"  # RW1.Mx in rad/N: a moment column needs rad/(N m)
    return [
        (
            {"inputs": _inputs()[:-6], "H": H[:, :, :-6], "units": [u[:-6] for u in _units()]},
            "inputs",
        ),  # 4 of 5
        ({"inputs": [*_inputs()[:-1], "CC1.Rz"]}, "inputs"),
        ({"outputs": ["camera.los_x", "camera.los_z"]}, "outputs"),
        ({"f_hz": f_bad}, "f_hz"),
        ({"f_hz": f_nan}, "f_hz"),
        ({"units": units}, "units"),
        ({"H": H[:, :, :12]}, "H"),
        ({"H": None}, "H"),
        ({"units": None}, "units"),
    ]


@pytest.mark.parametrize(("override", "field"), _bad_cases())
def test_a_bad_transfer_function_is_a_422_naming_the_field(
    world: World, tmp_path: Path, override: dict[str, Any], field: str
) -> None:
    r = _upload(world, _hdf5(tmp_path / "bad.h5", **override), "bad")
    assert r.status_code == 422, r.text
    assert ["body", field] in problem_locs(r.json()), r.json()


def test_not_a_transfer_function_file(world: World, tmp_path: Path) -> None:
    path = tmp_path / "x.csv"
    path.write_text("f,H\n1,2\n")
    r = _upload(world, path, "csv")
    assert r.status_code == 422 and ["body", "file"] in problem_locs(r.json())
    r = world.reviewer.post(f"{world.b}/transfer-functions", json={"name": "x"})
    assert r.status_code == 415
    with io.BytesIO(b"") as empty:
        r = world.reviewer.post(f"{world.b}/transfer-functions", files={"file": ("a.h5", empty)}, data={})
    assert r.status_code == 422 and ["body", "name"] in problem_locs(r.json())
    r = _upload(world, _hdf5(tmp_path / "ok.h5"), "by a viewer")
    with (tmp_path / "ok.h5").open("rb") as fh:
        r = world.clients["viewer"].post(
            f"{world.b}/transfer-functions", files={"file": ("ok.h5", fh)}, data={"name": "viewer's"}
        )
    assert r.status_code == 403


def test_malformed_files_are_422_not_500(world: World, tmp_path: Path) -> None:
    path = tmp_path / "text.h5"
    with h5py.File(path, "w") as f:
        f["f_hz"] = np.array(["a", "b"], dtype=h5py.string_dtype())
        f["H"] = np.zeros((2, 2, 30))
        f["outputs"] = np.array(OUTPUTS, dtype=h5py.string_dtype())
        f["inputs"] = np.array(_inputs(), dtype=h5py.string_dtype())
        f["units"] = np.array(_units(), dtype=h5py.string_dtype())
    r = _upload(world, path, "text grid")
    assert r.status_code == 422 and problem_locs(r.json()), r.text
    broken = tmp_path / "broken.h5"
    broken.write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 100)
    r = _upload(world, broken, "broken")
    assert r.status_code == 422 and ["body", "file"] in problem_locs(r.json()), r.text
    uff = tmp_path / "junk.uff"
    uff.write_text("    -1\n    58\nnot a record\n    -1\n")
    r = _upload(world, uff, "junk", uff_nodes=json.dumps({"inputs": {}, "outputs": {}}))
    assert r.status_code == 422, r.text
