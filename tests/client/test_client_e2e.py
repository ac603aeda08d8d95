"""The Python client (clients/python: dmhub_client over the generated dmhub_api) and its CLI against a real
`dmhub serve`, as an analysis pipeline uses them (issue #17 item 4).

API tokens (supplier and reviewer) → upload of a folder (pyuff's real UFF export from ../shared/data and a
six-axis wheel recording written with numpy.savez) through a proxy that cuts the connection mid-file, so
the upload resumes from the server's checkpoint → a spectrum analysis followed on the event stream → a
model built from it → submitted, reviewed and approved with the reviewer's token → the approved models as
numpy arrays → every export format through the CLI, whose numbers equal the server's own API answer and
what json, csv, scipy.io.loadmat and h5py read from the files. The README's "For pipelines" script is
extracted and run against the same server.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import threading
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import h5py
import httpx
import numpy as np
import pytest
import scipy.io

from dmhub.demo.service import DEMO_PROJECT
from dmhub.measurements.receiving import CHECKPOINT_BYTES
from tests.equipment.test_equipment_api import WHEEL
from tests.jobs.conftest import make_settings, serve, stop_process

REPO_ROOT = Path(__file__).resolve().parents[2]
CLIENT_SRC = REPO_ROOT / "clients" / "python"
SHARED_UFF = REPO_ROOT.parent / "shared" / "data" / "uff" / "Sample_UFF58b_bin.uff"
README = REPO_ROOT / "README.md"
FS = 3000.0
SINE_HZ = 75.0
SINE_AMPLITUDE = 2.0  # N (Fx): the spectrum's peak

if str(CLIENT_SRC) not in sys.path:  # installed by `make install`; the source tree works too
    sys.path.insert(0, str(CLIENT_SRC))

from dmhub_api.api.equipment import equipment_create  # noqa: E402
from dmhub_api.api.measurements import measurements_campaigns_create  # noqa: E402
from dmhub_api.api.models import models_create, models_versions_build, models_versions_get  # noqa: E402
from dmhub_api.models import CampaignCreate, EquipmentCreate, ModelCreate, SpectrumBuild  # noqa: E402
from dmhub_client import Client, DmhubProblem  # noqa: E402

pytestmark = [pytest.mark.slow, pytest.mark.backend_agnostic]


# --- a proxy that cuts one connection mid-upload ---------------------------------------------------


class CuttingProxy:
    """A TCP proxy on 127.0.0.1 to the server. ``cut_after(n)``: the next connection that has carried
    more than ``n`` bytes towards the server is closed (both ways) — a broken connection mid-request."""

    def __init__(self, upstream: str) -> None:
        host, port = upstream.removeprefix("http://").split(":")
        self.upstream = (host, int(port))
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.url = f"http://127.0.0.1:{self.listener.getsockname()[1]}"
        self.cut_at: int | None = None
        self.cuts = 0
        self.lock = threading.Lock()
        self.closed = False
        threading.Thread(target=self._accept, daemon=True).start()

    def cut_after(self, n_bytes: int) -> None:
        with self.lock:
            self.cut_at = n_bytes

    def _accept(self) -> None:
        while not self.closed:
            try:
                downstream, _ = self.listener.accept()
            except OSError:
                return
            upstream = socket.create_connection(self.upstream)
            threading.Thread(target=self._pump, args=(downstream, upstream, True), daemon=True).start()
            threading.Thread(target=self._pump, args=(upstream, downstream, False), daemon=True).start()

    def _pump(self, src: socket.socket, dst: socket.socket, counting: bool) -> None:
        sent = 0
        try:
            while data := src.recv(65536):
                dst.sendall(data)
                sent += len(data)
                if counting:
                    with self.lock:
                        cut = self.cut_at is not None and sent > self.cut_at
                        if cut:
                            self.cut_at, self.cuts = None, self.cuts + 1
                    if cut:
                        break
        except OSError:
            pass
        for s in (src, dst):
            with contextlib.suppress(OSError):
                s.shutdown(socket.SHUT_RDWR)
            s.close()

    def close(self) -> None:
        self.closed = True
        self.listener.close()


# --- the served world ------------------------------------------------------------------------------


def _wheel_npz(path: Path, n_samples: int, seed: int = 17) -> np.ndarray:
    """Six axes at 3 kHz: Fx a 75 Hz sine of amplitude 2 N on noise, the others noise (seeded)."""
    rng = np.random.default_rng(seed)
    data = rng.normal(scale=0.01, size=(6, n_samples))
    t = np.arange(n_samples) / FS
    data[0] += SINE_AMPLITUDE * np.sin(2 * np.pi * SINE_HZ * t)
    np.savez(
        path,
        data=data,
        channel_names=np.array(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]),
        units=np.array(["N", "N", "N", "N m", "N m", "N m"]),
        fs_hz=np.array(FS),
    )
    return data


def _token(base_url: str, account: Any, name: str) -> str:
    with httpx.Client(base_url=base_url, timeout=30) as c:
        r = c.post("/api/v1/auth/sign-in", json={"email": account.email, "password": account.password})
        assert r.status_code == 200, r.text
        r = c.post(
            "/api/v1/me/tokens",
            json={"name": name, "scope": "read-write"},
            headers={"X-CSRF-Token": r.json()["csrf_token"]},
        )
        assert r.status_code == 201, r.text
        return str(r.json()["secret"])


@pytest.fixture
def served(tmp_path: Path, database_url: str, settings: Any, app: Any, demo: Any) -> Iterator[dict[str, Any]]:
    served_settings = make_settings(tmp_path / "served", database_url, settings.blob_path, embedded_workers=1)
    proc, base_url = serve(served_settings, tmp_path / "serve.log")
    proxy = CuttingProxy(base_url)
    try:
        yield {
            "url": base_url,
            "proxy": proxy,
            "project": str(demo.project_id),
            "supplier": _token(base_url, demo.account("supplier_a"), "pipeline"),
            "reviewer": _token(base_url, demo.account("reviewer"), "review"),
            "log": tmp_path / "serve.log",
        }
    finally:
        proxy.close()
        stop_process(proc)


def _python(args: list[str], **env: str) -> subprocess.CompletedProcess[str]:
    """``python *args`` with the client importable and ``env`` (DMHUB_URL, DMHUB_TOKEN …) set."""
    path = os.pathsep.join([str(CLIENT_SRC), os.environ.get("PYTHONPATH", "")])
    return subprocess.run(
        [sys.executable, *args],
        env={**os.environ, "PYTHONPATH": path, **env},
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )


def _cli(served: dict[str, Any], *args: str, token: str | None = None) -> subprocess.CompletedProcess[str]:
    return _python(
        ["-m", "dmhub_client.cli", "--quiet", *args],
        DMHUB_URL=served["url"],
        DMHUB_TOKEN=token if token is not None else served["supplier"],
        DMHUB_PROJECT=served["project"],
    )


def _complete_document(client: Client, project: str, model_id: str, version_id: str) -> None:
    """Write the version's description document through the API, filling whatever the submit check
    names as missing (sections, field definitions) until the submit is accepted."""
    url = f"/api/v1/projects/{project}/models/{model_id}/versions/{version_id}"
    http = client.api.get_httpx_client()
    sections = {
        "overview": "RW-A, a reaction wheel on ball bearings.",
        "requirements": "The disturbance-vibration item: forces and moments up to 200 Hz.",
        "representation": "PSD per axis from a spectrum analysis of the 3000 rpm run.",
        "usage": "Valid at 3000 rpm, constant speed.",
    }
    fields: list[dict[str, str]] = []
    for _ in range(6):
        r = http.put(f"{url}/document", json={"title": "RW-A model", "sections": sections, "fields": fields})
        assert r.status_code == 200, r.text
        r = http.post(f"{url}/transitions", json={"action": "submit", "reason": "ready"})
        if r.status_code == 200:
            return
        assert r.status_code == 409, r.text  # the document is incomplete: errors name what is missing
        for item in r.json().get("errors", []):
            loc = [str(p) for p in item["loc"]]
            if loc[:2] == ["document", "sections"]:
                sections[loc[2]] = f"The {loc[2]} of the model."
            elif loc[:2] == ["document", "fields"]:
                fields.append({"name": loc[2], "definition": f"the {loc[2]}", "unit": "1"})
            else:
                raise AssertionError(f"cannot fill {item}")
    raise AssertionError("the version could not be submitted")


def _numbers(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, (int, float)) for v in value)


def _mat_field(struct: Any, name: str) -> np.ndarray:
    return np.asarray(struct[name][0, 0], dtype=np.float64).ravel()


def _readme_script() -> str:
    text = README.read_text()
    match = re.search(r"<!-- pipeline-script -->\s*```python\n(.*?)```", text, re.S)
    assert match, "README: the For pipelines script (```python after <!-- pipeline-script -->) is missing"
    return match.group(1)


def test_pipeline_end_to_end(served: dict[str, Any], tmp_path: Path) -> None:
    if not SHARED_UFF.is_file() and not os.environ.get("CI"):
        pytest.skip(f"{SHARED_UFF} (the shared data beside the repository) is not here")
    project = served["project"]
    folder = tmp_path / "measurements"
    folder.mkdir()
    shutil.copy(SHARED_UFF, folder / SHARED_UFF.name)
    n_samples = (
        600_000  # 6 axes × 600 000 float64 = 28.8 MB: one server checkpoint (16 MiB) fits before the cut
    )
    data = _wheel_npz(folder / "wheel-3000rpm.npz", n_samples)
    npz_bytes = (folder / "wheel-3000rpm.npz").read_bytes()
    assert len(npz_bytes) > CHECKPOINT_BYTES + 4 * 2**20

    # through the proxy: the connection breaks 4 MiB after the first checkpoint of the npz's upload
    supplier = Client(served["proxy"].url, served["supplier"], progress=False)
    eq = supplier.call(equipment_create, uuid.UUID(project), body=EquipmentCreate.from_dict(WHEEL))
    campaign = supplier.call(
        measurements_campaigns_create,
        uuid.UUID(project),
        eq.id,
        body=CampaignCreate.from_dict(
            {
                "name": "EM disturbance test",
                "date": "2026-11-02",
                "facility": "Micro-vibration lab",
                "method": "dynamometer_6axis",
                "setup": {"dynamometer_type": "Kistler 9253B", "sensor_count": 4, "lowpass_hz": 1000},
            }
        ),
    )
    served["proxy"].cut_after(CHECKPOINT_BYTES + 4 * 2**20)
    uff_result, wheel = supplier.upload(folder, project=project, run="3000 rpm", campaign=str(campaign.id))
    assert served["proxy"].cuts == 1
    # resumed where the server had the bytes durable: at least its first checkpoint, at most the cut
    assert len(wheel.resumed_from) == 1 and not uff_result.resumed_from
    assert CHECKPOINT_BYTES <= wheel.resumed_from[0] <= CHECKPOINT_BYTES + 4 * 2**20
    assert wheel.recording.original_sha256 == hashlib.sha256(npz_bytes).hexdigest()
    assert uff_result.recording.original_sha256 == hashlib.sha256(SHARED_UFF.read_bytes()).hexdigest()
    assert [c.name for c in wheel.recording.channels] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]

    # a folder through the CLI, into a new run: one line per recording; the same bytes again are refused
    second = tmp_path / "second"
    second.mkdir()
    _wheel_npz(second / "wheel-2000rpm.npz", 30_000, seed=2)
    out = _cli(served, "upload", str(second), "--campaign", str(campaign.id), "--run", "2000 rpm")
    assert out.returncode == 0, out.stderr
    assert [line.split("\t")[1] for line in out.stdout.splitlines()] == ["wheel-2000rpm.npz"]
    out = _cli(served, "upload", str(folder), "--campaign", str(campaign.id), "--run", "2000 rpm")
    assert out.returncode == 1 and "409" in out.stderr and "already uploaded" in out.stderr, out.stderr

    # a spectrum followed on the event stream (CLI analyse, then the library's wait on the same job)
    analyse = f"analyse --kind spectrum --recording {wheel.recording.id}".split()
    out = _cli(served, "--json", *analyse, "--param", "resolution_hz=1.0", "--no-wait")
    assert out.returncode == 0, out.stderr
    job_id = json.loads(out.stdout)["job_id"]
    out = _cli(served, "--json", "wait", job_id)
    assert out.returncode == 0, out.stderr
    analysis_id = json.loads(out.stdout)["analysis_id"]
    assert json.loads(out.stdout)["status"] == "succeeded"
    job = supplier.wait(project, job_id)
    assert job.result["analysis_id"] == analysis_id

    # a model from it, submitted, then reviewed and approved with the reviewer's token
    pid = uuid.UUID(project)
    model = supplier.call(
        models_create,
        pid,
        eq.id,
        body=ModelCreate.from_dict({"item": "disturbance_vibration", "name": "RW-A pipeline model"}),
    )
    version = supplier.call(
        models_versions_build,
        pid,
        model.id,
        body=SpectrumBuild.from_dict({"source": "spectrum", "analysis_ids": [analysis_id], "f_max_hz": 200}),
    )
    _complete_document(supplier, project, str(model.id), str(version.id))
    with Client(served["url"], served["reviewer"], progress=False) as reviewer:
        http = reviewer.api.get_httpx_client()
        url = f"/api/v1/projects/{project}/models/{model.id}/versions/{version.id}/transitions"
        for action in ("start_review", "approve"):
            r = http.post(
                url, json={"action": action, "reason": f"{action}: checked against the test report"}
            )
            assert r.status_code == 200, r.text

    # the approved models as numpy arrays, equal to the server's own version answer
    [approved] = [m for m in supplier.approved_models(project) if str(m.model_id) == str(model.id)]
    assert str(approved.version_id) == str(version.id) and approved.version.state == "approved"
    api_version = supplier.call(models_versions_get, pid, model.id, version.id).to_dict()
    arrays = approved.arrays()
    assert list(arrays) == [rep["axis"] for rep in api_version["representations"]]
    for rep in api_version["representations"]:
        for key, value in rep.items():
            if _numbers(value):
                np.testing.assert_array_equal(arrays[rep["axis"]][key], np.asarray(value, dtype=float))
    fx = arrays["Fx"]
    freq = fx["freq_hz"]
    assert freq.max() <= 200.0
    assert fx["kind"] == "continuous_spectrum" and fx["form"] == "psd" and fx["unit"] == "N"
    psd = fx["values"]
    assert abs(freq[np.argmax(psd)] - SINE_HZ) <= 1.0  # the sine is where it was put (1 Hz resolution)
    # a sine's band power is A²/2 (Parseval): the PSD integrated over ±5 Hz around it, from the arrays
    df = float(np.median(np.diff(freq)))
    band = np.abs(freq - SINE_HZ) <= 5.0
    assert np.isclose(psd[band].sum() * df, SINE_AMPLITUDE**2 / 2, rtol=0.05)
    assert np.isclose(data[0].std(), SINE_AMPLITUDE / np.sqrt(2), rtol=1e-2)

    out = _cli(served, "--json", "models", "--state", "approved")
    assert out.returncode == 0, out.stderr
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    assert {"model_id": str(model.id), "approved_version_id": str(version.id)}.items() <= next(
        r for r in rows if r["model_id"] == str(model.id)
    ).items()

    # every export format through the CLI; each file's numbers equal the API's
    files: dict[str, Path] = {}
    for fmt, extra in (("json", []), ("hdf5", []), ("mat", []), ("csv", ["--axis", "Fx"])):
        files[fmt] = tmp_path / f"model.{fmt}"
        out = _cli(served, "export", str(version.id), "--format", fmt, "-o", str(files[fmt]), *extra)
        assert out.returncode == 0, out.stderr
    doc = json.loads(files["json"].read_text())
    assert doc["schema"] == "dmhub.disturbance-model/1"
    assert doc["representations"] == api_version["representations"]
    # the same document through either address; schema_url names the server it was fetched from
    direct = supplier.export_document(project, version.id)
    for d in (doc, direct):
        assert d.pop("schema_url").endswith("/api/v1/schemas/disturbance-model-1.json")
    assert doc == direct
    with h5py.File(files["hdf5"], "r") as h5:
        assert h5.attrs["content_sha256"] == doc["content_sha256"]
        groups = sorted(h5["representations"], key=lambda g: int(g.split("_", 1)[0]))
        for name, rep in zip(groups, api_version["representations"], strict=True):
            assert name.split("_", 1)[1] == rep["axis"]
            for key, value in rep.items():
                if _numbers(value):
                    np.testing.assert_array_equal(h5["representations"][name][key][()], np.asarray(value))
    mat = scipy.io.loadmat(files["mat"])
    assert str(mat["content_sha256"][0]) == doc["content_sha256"]
    for i, rep in enumerate(api_version["representations"]):
        struct = (
            mat["representations"][0, i]
            if mat["representations"].shape[0] == 1
            else mat["representations"][i, 0]
        )
        for key, value in rep.items():
            if _numbers(value):
                np.testing.assert_array_equal(_mat_field(struct, key), np.asarray(value, dtype=float))
    table = [
        row for row in csv.reader(io.StringIO(files["csv"].read_text())) if row and not row[0].startswith("#")
    ]
    header, body = table[0], np.array([[float(x) for x in row] for row in table[1:]])
    fx_api = next(rep for rep in api_version["representations"] if rep["axis"] == "Fx")
    np.testing.assert_array_equal(body[:, header.index("frequency_hz")], np.asarray(fx_api["freq_hz"]))

    # errors: the problem's detail on stderr, exit 1
    out = _cli(served, "export", str(uuid.uuid4()), "--format", "json", "-o", str(tmp_path / "x.json"))
    assert out.returncode == 1 and "404" in out.stderr
    out = _cli(served, *analyse, "--param", "resolution_hz=-1")
    assert out.returncode == 1 and "422" in out.stderr and "resolution_hz" in out.stderr, out.stderr
    with pytest.raises(DmhubProblem) as problem:
        supplier.start(project, "spectrum", {"recording_id": str(wheel.recording.id), "overlap": 2})
    assert problem.value.status == 422 and problem.value.errors
    assert any("overlap" in [str(p) for p in e["loc"]] for e in problem.value.errors)
    assert _cli(served, "models", token="not-a-token").returncode == 1

    # the README's script, as written, against this server (through the proxy, uncut), on new data
    third = tmp_path / "third"
    third.mkdir()
    _wheel_npz(third / "wheel-4000rpm.npz", 30_000, seed=3)
    out = _python(
        ["-c", _readme_script()],
        DMHUB_URL=served["proxy"].url,
        DMHUB_TOKEN=served["supplier"],
        DMHUB_PROJECT=DEMO_PROJECT,  # by name
        DMHUB_CAMPAIGN=str(campaign.id),
        DMHUB_FOLDER=str(third),
    )
    assert out.returncode == 0, out.stderr
    assert "RW-A pipeline model" in out.stdout and "Fx" in out.stdout
    supplier.close()
