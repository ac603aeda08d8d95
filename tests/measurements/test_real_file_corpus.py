"""Every real file from other tools through the HTTP upload, as a supplier would send it (issue 14, item 8).

The corpus: the files in ``../shared/data/`` (pyuff's real UFF exports: time data, a vibration
controller's PSD, a Simcenter Testlab geometry export …), scipy's own MATLAB test files (v4, v5, v7.3,
shipped inside scipy's package), the NI DAQmx / LabVIEW files that npTDMS ships, and files written here with
the tools' own writers (h5py, scipy.io.savemat, nptdms.TdmsWriter, pyuff, numpy.savez, a CSV as a data
logger writes it). Each one is either stored — with its names, SI units, sample rate and, where the file
states it, its start time — or refused with a 4xx problem that names the file and says what it holds. None
may answer 5xx, and a refused file leaves no row, blob or staged file behind.

The reader-level tests (tests/ingest) check the values bit for bit against each tool's own reader; this test
checks what the server does with the same files end to end.
"""

from __future__ import annotations

import io
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest
import scipy.io
import scipy.io.matlab
from sqlalchemy import func, select

from dmhub.measurements.models import Recording, Upload
from dmhub.measurements.uploads import MAPPING_FIXABLE

pytestmark = pytest.mark.backend_agnostic  # the readers' work; the PostgreSQL pass has nothing to add

REPO_ROOT = Path(__file__).resolve().parents[2]
SHARED = REPO_ROOT.parent / "shared" / "data"
SCIPY_MAT = Path(scipy.io.matlab.__file__).parent / "tests" / "data"
try:
    import nptdms

    NPTDMS_DATA = Path(nptdms.__file__).parent / "test" / "data"
except ImportError:  # pragma: no cover - npTDMS is a runtime dependency
    NPTDMS_DATA = Path("/nonexistent")


def _files(folder: Path, pattern: str) -> list[Path]:
    return sorted(p for p in folder.glob(pattern) if p.is_file()) if folder.is_dir() else []


SHARED_FILES = [
    p for p in _files(SHARED, "**/*") if p.suffix.lower() in (".uff", ".unv", ".mat", ".h5", ".tdms", ".csv")
]
SCIPY_FILES = _files(SCIPY_MAT, "*.mat")
NPTDMS_FILES = _files(NPTDMS_DATA, "*.tdms")
CORPUS = SHARED_FILES + SCIPY_FILES + NPTDMS_FILES


def _counts(app: Any) -> tuple[int, int, int]:
    with app.state.db.session() as s:
        n_rec = s.scalar(select(func.count()).select_from(Recording))
        n_up = s.scalar(select(func.count()).select_from(Upload))
    staged = len(list(app.state.blobs.staging_dir.glob("*")))
    return int(n_rec or 0), int(n_up or 0), staged


def _upload(client: Any, setup: Any, name: str, data: bytes, **params: Any) -> Any:
    return client.post(
        f"{setup.base}/runs/{setup.run_id}/recordings", params={"filename": name, **params}, content=data
    )


def _check_answer(r: Any, name: str) -> dict[str, Any]:
    assert r.status_code < 500, (name, r.status_code, r.text[:500])
    body: dict[str, Any] = r.json()
    if r.status_code == 201:
        assert body["channels"], name
        assert body["fs_hz"] > 0 and body["n_samples"] > 0, body
        for ch in body["channels"]:
            assert ch["name"] and ch["unit"] and ch["quantity"], (name, ch)
        assert body["source_format"] not in ("", "unknown"), body["source_format"]
    else:
        assert 400 <= r.status_code < 500, (name, r.status_code)
        assert r.headers["content-type"].startswith("application/problem+json")
        assert name in body["detail"] or body.get("file") == name, (name, body["detail"])
        assert body.get("code"), body
    return body


@pytest.mark.parametrize(
    "group", [SHARED_FILES, SCIPY_FILES, NPTDMS_FILES], ids=["shared-data", "scipy-matlab", "nptdms"]
)
def test_real_files_are_stored_or_refused_saying_what_they_hold(
    group: list[Path], client_as, wheel_setup, app
) -> None:  # type: ignore[no-untyped-def]
    """One app for a whole group (the per-file work is the upload itself): every file answers 201 or a 4xx
    problem naming it, and a refused file leaves nothing behind."""
    a = client_as("supplier_a")
    outcomes: dict[str, str] = {}
    for path in group:
        before = _counts(app)
        r = _upload(a, wheel_setup, path.name, path.read_bytes())
        body = _check_answer(r, path.name)
        if r.status_code == 201:
            outcomes[path.name] = f"stored ({len(body['channels'])} channels, {body['kind']})"
            continue
        outcomes[path.name] = f"{r.status_code} {body['code']}"
        if body.get("upload_id"):
            # kept for a mapping: it lists the raw channels; describe them all as volts at 1 kHz (what a user
            # of a file that says nothing would do), and the same upload is stored — the file was read
            assert body["code"] in MAPPING_FIXABLE, (path.name, body)
            raws = [c for c in body.get("raw_channels", []) if not c["is_time"]]
            if body["code"] == "needs_mapping" and raws:
                mapping = [
                    {"key": c["key"], "name": f"ch{i}", "quantity": "voltage", "unit": "V"}
                    for i, c in enumerate(raws)
                ]
                again = a.post(
                    f"{wheel_setup.base}/uploads/{body['upload_id']}/ingest",
                    json={"mapping": mapping, "fs_hz": 1000.0},
                )
                assert again.status_code < 500, (path.name, again.text[:300])
                outcomes[path.name] += f" → {again.status_code} {again.json().get('code', 'stored')}"
                if again.status_code == 201:
                    continue
                if "upload_id" not in again.json():  # refused for good this time: deleted with its bytes
                    assert _counts(app)[1:] == before[1:], f"{path.name}: a refused upload left something"
                    continue
            assert a.delete(f"{wheel_setup.base}/uploads/{body['upload_id']}").status_code == 204
        assert _counts(app)[1:] == before[1:], f"{path.name}: a refused upload left something behind"
    assert len(outcomes) == len(group)
    assert any("stored" in v for v in outcomes.values()), outcomes


def test_the_shared_corpus_is_present() -> None:
    """The corpus is not silently empty (the shared folder and the packages' test data are where expected)."""
    assert len(SHARED_FILES) >= 7, SHARED
    assert len(SCIPY_FILES) >= 50, SCIPY_MAT
    assert len(NPTDMS_FILES) >= 3, NPTDMS_DATA


def test_what_the_known_real_files_become(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    """Named files with known content: a time series in, the controller's PSD as a measured spectrum, the
    Testlab geometry export refused as geometry."""
    a = client_as("supplier_a")
    ascii_uff = _check_answer(
        _upload(
            a, wheel_setup, "Sample_UFF58_ascii.uff", (SHARED / "uff/Sample_UFF58_ascii.uff").read_bytes()
        ),
        "Sample_UFF58_ascii.uff",
    )
    assert ascii_uff["kind"] == "uploaded" and ascii_uff["source_format"] == "uff"
    psd = _upload(a, wheel_setup, "controller.uff", (SHARED / "uff/sample_dataset58_psd.uff").read_bytes())
    assert psd.status_code == 201, psd.text
    assert psd.json()["kind"] == "spectrum" and psd.json()["n_samples"] == 3201
    assert psd.json()["channels"][0]["unit"] == "m^2 s^-4/Hz" or "/Hz" in psd.json()["channels"][0]["unit"]
    geometry = _upload(
        a, wheel_setup, "testlab.uff", (SHARED / "uff/TestLab_161_164_18_15_82.uff").read_bytes()
    )
    assert geometry.status_code == 422 and geometry.json()["code"] == "not_time_data"
    assert "geometry" in geometry.json()["detail"].lower() or "151" in geometry.json()["detail"]


# -- files written with the other tools' own writers ----------------------------------------------------------

START = datetime(2026, 11, 2, 9, 30, 15, tzinfo=UTC)
FS = 2000.0
N = 4000


def _signals() -> np.ndarray:
    t = np.arange(N) / FS
    return np.vstack([np.sin(2 * np.pi * 50 * t), 0.5 * np.cos(2 * np.pi * 120 * t), 1e-3 * t])


def _h5py_file() -> bytes:
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f.attrs["fs_hz"] = FS
        f.attrs["start_time"] = START.isoformat()
        ds = f.create_dataset("data", data=_signals())
        ds.attrs["channel_names"] = ["Fx", "Fy", "Mz"]
        ds.attrs["units"] = ["N", "N", "N m"]
    return buf.getvalue()


def _savemat_struct() -> bytes:
    buf = io.BytesIO()
    scipy.io.savemat(
        buf,
        {
            "rec": {
                "data": _signals().T,
                "fs": FS,
                "names": np.array(["Fx", "Fy", "Mz"], dtype=object),
                "units": np.array(["N", "N", "N.m"], dtype=object),
                "start_time": START.isoformat(),
            }
        },
    )
    return buf.getvalue()


def _tdms_file() -> bytes:
    from nptdms import ChannelObject, GroupObject, RootObject, TdmsWriter

    buf = io.BytesIO()
    sig = _signals()
    with TdmsWriter(buf) as w:
        channels = [
            ChannelObject(
                "Dynamometer",
                name,
                sig[i],
                properties={
                    "unit_string": unit,
                    "wf_increment": 1 / FS,
                    "wf_start_time": np.datetime64(START.replace(tzinfo=None), "us"),
                },
            )
            for i, (name, unit) in enumerate([("Fx", "N"), ("Fy", "N"), ("Mz", "N.m")])
        ]
        w.write_segment([RootObject(), GroupObject("Dynamometer"), *channels])
    return buf.getvalue()


def _daqmx_volts_tdms() -> bytes:
    from nptdms import ChannelObject, GroupObject, RootObject, TdmsWriter

    buf = io.BytesIO()
    with TdmsWriter(buf) as w:
        ch = ChannelObject(
            "Voltage", "ai0", _signals()[0], properties={"unit_string": "Volts", "wf_increment": 1 / FS}
        )
        w.write_segment([RootObject(), GroupObject("Voltage"), ch])
    return buf.getvalue()


def _logger_csv() -> bytes:
    sig = _signals()
    lines = ["Time (s),Fx_N,Fy (N),Mz/Nm"]
    lines += [f"{k / FS:.6f},{sig[0, k]:.9g},{sig[1, k]:.9g},{sig[2, k]:.9g}" for k in range(N)]
    return ("\n".join(lines) + "\n").encode()


def _npz_file() -> bytes:
    buf = io.BytesIO()
    np.savez(
        buf,
        data=_signals(),
        channel_names=np.array(["Fx", "Fy", "Mz"]),
        units=np.array(["N", "N", "N m"]),
        fs_hz=np.array(FS),
    )
    return buf.getvalue()


WRITTEN = {
    "h5py.h5": (_h5py_file, ["Fx", "Fy", "Mz"], START),
    "savemat_struct.mat": (_savemat_struct, ["Fx", "Fy", "Mz"], START),
    "nptdms.tdms": (_tdms_file, ["Fx", "Fy", "Mz"], START),
    "daqmx_volts.tdms": (_daqmx_volts_tdms, ["ai0"], None),
    "logger.csv": (_logger_csv, ["Fx", "Fy", "Mz"], None),
    "numpy.npz": (_npz_file, ["Fx", "Fy", "Mz"], None),
}


@pytest.mark.parametrize("name", list(WRITTEN))
def test_files_written_by_the_tools_own_writers(name: str, client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    make, names, start = WRITTEN[name]
    a = client_as("supplier_a")
    r = _upload(a, wheel_setup, name, make())
    assert r.status_code == 201, r.text
    rec = r.json()
    assert [c["name"] for c in rec["channels"]] == names
    assert rec["fs_hz"] == pytest.approx(FS, rel=1e-9) and rec["n_samples"] == N
    units = {c["name"]: c["unit"] for c in rec["channels"]}
    if "Fx" in units:
        assert units["Fx"] == "N" and units["Mz"] == "N m"
    else:
        assert units["ai0"] == "V"  # DAQmx "Volts"
    if start is not None:
        assert datetime.fromisoformat(rec["start_time"]) == start
    preview = a.get(f"{wheel_setup.base}/recordings/{rec['id']}/preview", params={"max_points": 4000})
    assert preview.status_code == 200
    first = preview.json()["channels"][0]["values"]
    assert max(first) == pytest.approx(_signals()[0].max(), rel=1e-6)
