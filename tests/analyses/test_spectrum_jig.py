"""A stored jig correction Q(ω) = S·R#(ω) (an FRF set uploaded to the campaign) applied by the ``spectrum``
kind (``jig_correction_id``): the corrected PSD is Q S_FF Qᴴ (matrix) or |Q_ii|² PSD (per-axis gain) with Q
interpolated linearly in its real and imaginary parts onto the PSD grid — checked here by hand from the
same Q blob and the uncorrected cross-spectra — bins outside Q's range are left uncorrected and flagged,
the correction is a job input (a changed Q fails the job), and bad requests are refused naming the field."""

from __future__ import annotations

import io
import uuid
from typing import Any

import h5py
import numpy as np
import pytest

from dmhub.analyses.kinds import run_spectrum
from dmhub.jobs.registry import InputRef, JobFailed
from dmhub.measurements.models import JigCorrection
from dmhub.science.preprocess import remove_mean
from dmhub.science.spectra import csd_welch, psd_welch
from tests.analyses.conftest import (
    World,
    add_equipment,
    add_recording,
    analyse,
    locs,
    recording_array,
    refused,
    result_of,
)
from tests.measurements.test_jig import FREQ, POINTS, frf_matrix, hdf5_bytes

CHANNELS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
UNITS = ["N"] * 3 + ["N m"] * 3


def upload_jig(
    world: World, campaign_id: uuid.UUID | str, content: bytes, client: Any = None
) -> dict[str, Any]:
    c = client or world.a
    r = c.post(
        f"{world.base}/campaigns/{campaign_id}/jig-corrections",
        params={"filename": "hammer.h5", "name": "EM jig, hammer test"},
        content=content,
    )
    assert r.status_code == 201, r.text
    body: dict[str, Any] = r.json()
    return body


def q_blob(world: World, jig_id: str) -> tuple[np.ndarray, np.ndarray]:
    r = world.a.get(f"{world.base}/jig-corrections/{jig_id}/data")
    assert r.status_code == 200, r.text
    with h5py.File(io.BytesIO(r.content)) as f:
        return f["freq_hz"][()], f["q"][()]


def q_on_grid(freq_q: np.ndarray, q: np.ndarray, freq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Q at the PSD bins within its range, each entry interpolated in its real and imaginary parts."""
    inside = (freq >= freq_q[0]) & (freq <= freq_q[-1])
    at = freq[inside]
    out = np.empty((at.size, 6, 6), dtype=complex)
    for i in range(6):
        for j in range(6):
            out[:, i, j] = np.interp(at, freq_q, q[:, i, j].real) + 1j * np.interp(
                at, freq_q, q[:, i, j].imag
            )
    return out, inside


@pytest.fixture(scope="module")
def jig(world: World) -> dict[str, Any]:
    """Q = D⁻¹ of a dynamometer resonating at 800 Hz with Fx/My cross-talk, on 10 … 1000 Hz."""
    frf, _ = frf_matrix()
    return upload_jig(world, world.campaign.campaign_id, hdf5_bytes(frf))


def expected_spectra(
    world: World, analysis: dict[str, Any], recording_id: str, names: list[str]
) -> tuple[np.ndarray, np.ndarray, dict[str, Any]]:
    """The uncorrected PSD and the cross-spectral matrix S_ij = <F_i F_j*> of the interface channels,
    from the science functions on the recording with the resolved preprocessing and segment grid."""
    resolved = analysis["resolved"]
    assert resolved["preprocessing"] == {
        "remove_mean": True,
        "detrend_order": None,
        "highpass_hz": None,
        "lowpass_hz": None,
        "filter_order": None,
    }
    grid = {k: resolved["spectral"][k] for k in ("segment_samples", "nfft", "overlap", "window")}
    x, fs = recording_array(world, recording_id, names)
    prepared = remove_mean(x).x
    plain = psd_welch(prepared, fs, **grid).psd
    rows = [names.index(c) for c in CHANNELS]
    f6 = prepared[rows]
    s_ff = np.conj(csd_welch(f6[:, None, :], f6[None, :, :], fs, **grid).csd)
    return plain, s_ff, grid


def test_the_matrix_correction_is_q_s_qh_of_the_stored_q(world: World, jig: dict[str, Any]) -> None:
    rec = world.rec("3000 rpm")
    analysis = analyse(world, "spectrum", {"recording_id": rec, "jig_correction_id": jig["id"]})
    result = result_of(world, analysis["id"])
    table = result.table("spectrum")
    freq = result.axes["freq_hz"].values
    plain, s_ff, _ = expected_spectra(world, analysis, rec, CHANNELS)
    freq_q, q = q_blob(world, jig["id"])
    np.testing.assert_array_equal(freq_q, FREQ)
    qg, inside = q_on_grid(freq_q, q, freq)
    expected = np.real(np.einsum("fij,jkf,fik->if", qg, s_ff[:, :, inside], np.conj(qg)))
    psd = table.array("psd").data
    np.testing.assert_allclose(psd[:, inside], expected, rtol=1e-10, atol=0)
    # outside Q's range (below 10 Hz, above 1000 Hz) the bins are the uncorrected PSD, flagged as such
    np.testing.assert_allclose(table.array("psd_uncorrected").data, plain, rtol=1e-12, atol=0)
    np.testing.assert_array_equal(psd[:, ~inside], table.array("psd_uncorrected").data[:, ~inside])
    np.testing.assert_array_equal(table.array("jig_corrected").data, np.broadcast_to(inside, psd.shape))
    assert table.array("jig_corrected").data.dtype == bool
    # the resonance at 800 Hz is taken out: the correction changes the PSD there, not at 100 Hz
    k800, k100 = int(np.argmin(abs(freq - 800))), int(np.argmin(abs(freq - 100)))
    assert np.all(psd[:, k800] < 0.2 * plain[:, k800])
    np.testing.assert_allclose(psd[2, k100], plain[2, k100], rtol=0.1)
    # narrowband RMS, amplitude and the totals derive from the corrected PSD
    df = analysis["summary"]["grid"]["df_hz"]
    np.testing.assert_allclose(table.array("narrowband_rms").data, np.sqrt(psd * df), rtol=1e-12)
    fx = analysis["summary"]["channels"][0]
    assert fx["rms_total"]["value"] == pytest.approx(np.sqrt(psd[0].sum() * df), rel=1e-12)
    assert fx["rms_total_uncorrected"]["value"] == pytest.approx(np.sqrt(plain[0].sum() * df), rel=1e-12)
    # provenance: the correction and its Q blob are recorded and are a job input
    got = analysis["resolved"]["jig_correction"]
    assert got["id"] == jig["id"] and got["q_sha256"] == jig["q_sha256"] and got["mode"] == "matrix"
    assert got["q_range_hz"] == [10.0, 1000.0]
    assert {"kind": "jig_correction", "id": jig["id"], "sha256": jig["q_sha256"]} in analysis["inputs"]
    summary = analysis["summary"]["jig_correction"]
    assert summary["corrected_bins"] == int(inside.sum()) and summary["uncorrected_bins"] == int(
        (~inside).sum()
    )
    assert summary["corrected_band_hz"] == [float(freq[inside][0]), float(freq[inside][-1])]
    # the wheel's band of interest runs from 10 Hz to Nyquist (1500 Hz): Q stops at 1000 Hz
    assert summary["band_of_interest_hz"] == [10.0, None] and summary["band_of_interest_covered"] is False
    assert analysis["tables"]["spectrum"][-2:] == ["psd_uncorrected", "jig_corrected"]
    # a re-run with the same Q gives the same bytes
    assert analyse(world, "spectrum", analysis["params"])["result_sha256"] == analysis["result_sha256"]


def test_the_per_axis_gain_is_the_squared_diagonal_of_q(world: World, jig: dict[str, Any]) -> None:
    rec = world.rec("3000 rpm")
    params = {
        "recording_id": rec,
        "jig_correction_id": jig["id"],
        "jig_correction": "per-axis-gain",
        "use_linked_backgrounds": True,
        "snr_threshold_db": 6,
    }
    analysis = analyse(world, "spectrum", params)
    result = result_of(world, analysis["id"])
    table = result.table("spectrum")
    freq = result.axes["freq_hz"].values
    plain, _, _ = expected_spectra(world, analysis, rec, CHANNELS)
    qg, inside = q_on_grid(*q_blob(world, jig["id"]), freq)
    gain2 = np.abs(np.diagonal(qg, axis1=1, axis2=2)).T ** 2  # (6, bins)
    psd = table.array("psd").data
    np.testing.assert_allclose(psd[:, inside], gain2 * plain[:, inside], rtol=1e-10, atol=0)
    np.testing.assert_array_equal(psd[:, ~inside], table.array("psd_uncorrected").data[:, ~inside])
    assert analysis["resolved"]["jig_correction"]["mode"] == "per-axis-gain"
    # the backgrounds are corrected alike, so a gain leaves the S/N as it was
    plain_run = analyse(world, "spectrum", {k: v for k, v in params.items() if not k.startswith("jig")})
    reference = result_of(world, plain_run["id"]).table("spectrum")
    np.testing.assert_allclose(
        table.array("background_psd").data[:, inside],
        gain2 * reference.array("background_psd").data[:, inside],
        rtol=1e-10,
    )
    np.testing.assert_allclose(
        table.array("snr_db").data[:, inside], reference.array("snr_db").data[:, inside], rtol=1e-9, atol=1e-9
    )
    # without a correction nothing of it appears in the parameters, the record or the tables
    assert "jig_correction_id" not in plain_run["params"] and "jig_correction" not in plain_run["params"]
    assert "jig_correction" not in plain_run["resolved"] and "jig_correction" not in plain_run["summary"]
    assert "psd_uncorrected" not in plain_run["tables"]["spectrum"]
    assert all(i["kind"] == "recording" for i in plain_run["inputs"])


def test_other_channels_and_any_order(world: World, jig: dict[str, Any]) -> None:
    """The interface channels are found by name among the analysed ones; another channel is not touched."""
    rng = np.random.default_rng(31)
    data = rng.normal(size=(7, 12000)) * np.array([1, 2, 3, 0.1, 0.2, 0.3, 5.0])[:, None]
    _, rec_id = add_recording(
        world,
        equipment_id=world.campaign.equipment_id,
        run_name="jig spectrum, seven channels",
        data=data,
        names=[*CHANNELS, "Acc1"],
        units=[*UNITS, "m/s^2"],
        fs_hz=3000.0,
    )
    names = ["Mz", "Acc1", "Fy", "Fx", "Mx", "Fz", "My"]
    analysis = analyse(
        world, "spectrum", {"recording_id": str(rec_id), "channels": names, "jig_correction_id": jig["id"]}
    )
    result = result_of(world, analysis["id"])
    table = result.table("spectrum")
    plain, s_ff, _ = expected_spectra(world, analysis, str(rec_id), names)
    qg, inside = q_on_grid(*q_blob(world, jig["id"]), result.axes["freq_hz"].values)
    expected = np.real(np.einsum("fij,jkf,fik->if", qg, s_ff[:, :, inside], np.conj(qg)))
    psd = table.array("psd").data
    for k, name in enumerate(CHANNELS):
        np.testing.assert_allclose(psd[names.index(name), inside], expected[k], rtol=1e-10, atol=0)
    acc = names.index("Acc1")
    np.testing.assert_array_equal(psd[acc], table.array("psd_uncorrected").data[acc])
    np.testing.assert_allclose(psd[acc], plain[acc], rtol=1e-12)
    flags = table.array("jig_corrected").data
    assert not flags[acc].any() and all((flags[names.index(c)] == inside).all() for c in CHANNELS)


# --- refused before any job exists ------------------------------------------------------------------


def _campaign(world: World, equipment_id: uuid.UUID, client: Any) -> str:
    r = client.post(
        f"{world.base}/equipment/{equipment_id}/campaigns",
        json={"name": "jig campaign", "date": "2026-12-01", "method": "dynamometer_6axis"},
    )
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def test_a_correction_of_another_equipment_or_unknown_is_refused_alike(
    world: World, jig: dict[str, Any]
) -> None:
    frf, _ = frf_matrix()
    other = add_equipment(world, name="jig other wheel")
    other_jig = upload_jig(world, _campaign(world, other, world.a), hdf5_bytes(frf))
    b = world.clients["supplier_b"]
    b_eq = add_equipment(world, name="supplier B jig wheel", organisation="supplier_b")
    b_jig = upload_jig(world, _campaign(world, b_eq, b), hdf5_bytes(frf), client=b)
    unknown = str(uuid.uuid4())
    rec = world.rec("3000 rpm")
    messages = []
    for jig_id in (other_jig["id"], b_jig["id"], unknown):
        problem = refused(world, "spectrum", {"recording_id": rec, "jig_correction_id": jig_id})
        assert locs(problem) == [["body", "params", "jig_correction_id"]], problem
        messages.append(problem["errors"][0]["msg"].replace(jig_id, "<id>"))
    assert messages[0] == messages[1] == messages[2], messages
    assert messages[0].startswith("there is no jig correction <id>")


def test_the_interface_channels_are_required(world: World, jig: dict[str, Any]) -> None:
    rng = np.random.default_rng(37)
    _, five = add_recording(
        world,
        equipment_id=world.campaign.equipment_id,
        run_name="jig spectrum, no Mz",
        data=rng.normal(size=(5, 6000)),
        names=CHANNELS[:5],
        units=UNITS[:5],
        fs_hz=3000.0,
    )
    problem = refused(world, "spectrum", {"recording_id": str(five), "jig_correction_id": jig["id"]})
    assert locs(problem) == [["body", "params", "jig_correction_id"]]
    assert "the recording has no Mz" in problem["errors"][0]["msg"]
    _, volts = add_recording(
        world,
        equipment_id=world.campaign.equipment_id,
        run_name="jig spectrum, Mz in volts",
        data=rng.normal(size=(6, 6000)),
        names=CHANNELS,
        units=[*UNITS[:5], "V"],
        fs_hz=3000.0,
    )
    problem = refused(world, "spectrum", {"recording_id": str(volts), "jig_correction_id": jig["id"]})
    assert locs(problem) == [["body", "params", "jig_correction_id"]]
    assert "channel 'Mz' is voltage in V, not a torque" in problem["errors"][0]["msg"]
    rec = world.rec("3000 rpm")
    problem = refused(
        world, "spectrum", {"recording_id": rec, "channels": ["Fx", "Fz"], "jig_correction_id": jig["id"]}
    )
    assert locs(problem) == [["body", "params", "channels"]]
    assert "add Fy, Mx, My, Mz" in problem["errors"][0]["msg"]


def test_other_bad_jig_parameters_are_refused(world: World, jig: dict[str, Any]) -> None:
    rec = world.rec("3000 rpm")
    problem = refused(world, "spectrum", {"recording_id": rec, "jig_correction": "matrix"})
    assert locs(problem) == [["body", "params", "jig_correction"]]
    problem = refused(
        world, "spectrum", {"recording_id": rec, "jig_correction_id": jig["id"], "average": "max-hold"}
    )
    assert locs(problem) == [["body", "params", "average"]]
    assert "per-axis-gain" in problem["errors"][0]["msg"]
    ok = {"recording_id": rec, "jig_correction_id": jig["id"], "average": "max-hold", "phase": False}
    assert analyse(world, "spectrum", {**ok, "jig_correction": "per-axis-gain"})["summary"]["jig_correction"]
    # a Q measured above the spectrum's band (2–3 kHz; Nyquist is 1500 Hz) corrects no bin
    high = np.linspace(2000.0, 3000.0, 11)
    buf = io.BytesIO()
    frf, _ = frf_matrix()
    with h5py.File(buf, "w") as f:
        f["freq_hz"] = high
        f["frf"] = frf[:11]
        f["points_m"] = POINTS
    above = upload_jig(world, world.campaign.campaign_id, buf.getvalue())
    problem = refused(world, "spectrum", {"recording_id": rec, "jig_correction_id": above["id"]})
    assert locs(problem) == [["body", "params", "jig_correction_id"]]
    assert (
        "covers 2000–3000 Hz" in problem["errors"][0]["msg"] and "has no bin" in problem["errors"][0]["msg"]
    )


# --- a changed Q ------------------------------------------------------------------------------------------


class _Context:
    """A JobContext running a kind's ``run`` in the test (no runner), with given inputs."""

    def __init__(self, world: World, params: dict[str, Any], inputs: tuple[InputRef, ...]) -> None:
        self.job_id = uuid.uuid4()
        self.settings = world.app.state.settings
        self.blobs = world.app.state.blobs
        self.database = world.app.state.db
        self.params = params
        self.inputs = inputs

    def progress(self, fraction: float, message: str) -> None:
        return None

    def check_cancelled(self) -> None:
        return None


def test_a_changed_q_fails_the_job_with_the_reason(world: World) -> None:
    frf, _ = frf_matrix()
    own = upload_jig(world, world.campaign.campaign_id, hdf5_bytes(frf))
    params = {"recording_id": world.rec("3000 rpm"), "jig_correction_id": own["id"], "phase": False}
    first = analyse(world, "spectrum", params)
    requested = tuple(
        InputRef(kind=i["kind"], id=uuid.UUID(i["id"]), sha256=i["sha256"]) for i in first["inputs"]
    )
    # the stored Q is replaced (another blob) after the job was requested
    freq_q, q = q_blob(world, own["id"])
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f["freq_hz"] = freq_q
        f["q"] = 1.5 * q
    changed = world.app.state.blobs.write_bytes(buf.getvalue()).sha256
    with world.app.state.db.session() as s:
        row = s.get(JigCorrection, uuid.UUID(own["id"]))
        assert row is not None
        row.q_sha256 = changed
    with pytest.raises(JobFailed) as failed:
        run_spectrum(_Context(world, first["params"], requested))  # type: ignore[arg-type]
    reason = failed.value.reason
    assert f"jig correction {own['id']}" in reason and "is not the one this job was requested for" in reason
    assert changed[:12] in reason and own["q_sha256"][:12] in reason
    # a new request reads the new Q: 1.5² times the PSD where it applies
    again = analyse(world, "spectrum", params)
    assert {"kind": "jig_correction", "id": own["id"], "sha256": changed} in again["inputs"]
    before = result_of(world, first["id"]).table("spectrum")
    after = result_of(world, again["id"]).table("spectrum")
    flags = after.array("jig_corrected").data
    np.testing.assert_allclose(
        after.array("psd").data[flags], 2.25 * before.array("psd").data[flags], rtol=1e-10, atol=0
    )
