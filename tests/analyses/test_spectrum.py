"""The ``spectrum`` job kind end to end through the API on the embedded runner (demo wheel campaign): the
stored arrays are the science functions on the same recording, defaults come from the equipment kind,
backgrounds give S/N and validity, a re-run is bit-identical, bad parameters are refused with a 422 naming
the field before any job exists, suppliers see only their own, and the downloads and plot payloads are
faithful."""

from __future__ import annotations

import csv
import hashlib
import io
from typing import Any

import numpy as np
import pytest

from dmhub.analyses.results import read_hdf5
from dmhub.science.background import compare_with_background
from dmhub.science.preprocess import remove_mean
from dmhub.science.spectra import amplitude_from_psd, narrowband_rms, phase_spectrum, psd_welch
from tests.analyses.conftest import (
    World,
    add_equipment,
    add_recording,
    analyse,
    download_h5,
    locs,
    recording_array,
    refused,
    result_of,
)

CHANNELS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]


@pytest.fixture(scope="module")
def spectrum(world: World) -> dict[str, Any]:
    """The 3000 rpm run with the wheel defaults and its linked background runs (6 dB threshold)."""
    return analyse(
        world,
        "spectrum",
        {"recording_id": world.rec("3000 rpm"), "use_linked_backgrounds": True, "snr_threshold_db": 6},
    )


def test_the_result_is_the_science_functions_on_the_same_recording(
    world: World, spectrum: dict[str, Any]
) -> None:
    x, fs = recording_array(world, world.rec("3000 rpm"))
    prepared = remove_mean(x).x  # the wheel-on-Kistler default: mean removal, Hanning, 1 Hz, 50 %
    psd = psd_welch(prepared, fs, segment_samples=3000, overlap=0.5, window="hanning")
    result = result_of(world, spectrum["id"])
    table = result.table("spectrum")
    np.testing.assert_allclose(table.array("psd").data, psd.psd, rtol=1e-12, atol=0)
    np.testing.assert_allclose(
        table.array("narrowband_rms").data, narrowband_rms(psd).rms, rtol=1e-12, atol=0
    )
    np.testing.assert_allclose(
        table.array("amplitude").data, amplitude_from_psd(psd).amplitude, rtol=1e-12, atol=0
    )
    phase = phase_spectrum(prepared, fs, segment_samples=3000, overlap=0.5, window="hanning")
    np.testing.assert_allclose(table.array("phase_rad").data, phase.phase_rad, rtol=1e-12, atol=1e-15)
    np.testing.assert_array_equal(result.axes["freq_hz"].values, psd.freq_hz)
    backgrounds = [
        psd_welch(
            remove_mean(recording_array(world, world.rec(name))[0]).x, fs, segment_samples=3000, overlap=0.5
        )
        for name in ("background before", "background after")
    ]
    comparison = compare_with_background(psd, backgrounds, threshold_db=6.0)
    np.testing.assert_allclose(
        table.array("background_psd").data, comparison.background_psd, rtol=1e-12, atol=0
    )
    np.testing.assert_array_equal(table.array("assessable").data, comparison.assessable)
    assert result.channels == tuple(CHANNELS)
    assert table.array("psd").unit == ("N^2/Hz",) * 3 + ("(N m)^2/Hz",) * 3


def test_the_summary_has_units_and_the_record_of_what_was_done(
    world: World, spectrum: dict[str, Any]
) -> None:
    s = spectrum["summary"]
    assert s["grid"]["window"] == "hanning" and s["grid"]["df_hz"] == 1.0 and s["grid"]["overlap"] == 0.5
    assert s["grid"]["n_segments"] == 15  # 8 s at 3 kHz, 1 s segments, 50 % overlap
    fx = s["channels"][0]
    assert fx["name"] == "Fx" and fx["unit"] == "N" and fx["psd_unit"] == "N^2/Hz"
    assert fx["rms_total"]["unit"] == "N" and fx["rms_total"]["value"] > 0
    assert fx["peak"]["frequency_hz"] == 50.0  # the 1N imbalance line at 3000 rpm
    assert s["channels"][5]["rms_total"]["unit"] == "N m"
    assert 0 < fx["assessable_fraction"] < 1
    assert s["backgrounds"] == 2 and s["snr_threshold_db"] == 6
    resolved = spectrum["resolved"]
    assert resolved["defaults_case"].startswith("wheel on a 6-axis dynamometer")
    assert resolved["preprocessing"]["remove_mean"] is True
    assert resolved["spectral"] == {
        "window": "hanning",
        "segment_samples": 3000,
        "segment_s": 1.0,
        "nfft": 3000,
        "df_hz": 1.0,
        "overlap": 0.5,
        "average": "mean",
    }
    with world.app.state.db.session() as session:
        from dmhub.measurements.models import Recording

        hashes = {str(r.id): r.content_sha256 for r in session.query(Recording).all()}
    assert {i["id"] for i in spectrum["inputs"]} == {
        world.rec(n) for n in ("3000 rpm", "background before", "background after")
    }
    assert all(hashes[i["id"]] == i["sha256"] and i["kind"] == "recording" for i in spectrum["inputs"])
    assert spectrum["software_version"].startswith("dmhub ") and "numpy" in spectrum["software_version"]
    assert spectrum["params"]["recording_id"] == world.rec("3000 rpm")
    assert spectrum["tables"]["spectrum"][:3] == ["psd", "narrowband_rms", "amplitude"]
    assert spectrum["_job"]["result"]["analysis_id"] == spectrum["id"]


def test_a_rerun_recomputes_identically(world: World, spectrum: dict[str, Any]) -> None:
    again = analyse(world, "spectrum", spectrum["params"])
    assert again["id"] != spectrum["id"]
    assert again["result_sha256"] == spectrum["result_sha256"]  # the same bytes, hence the same blob
    first, second = result_of(world, spectrum["id"]), result_of(world, again["id"])
    for a, b in zip(first.table("spectrum").arrays, second.table("spectrum").arrays, strict=True):
        assert a.data.tobytes() == b.data.tobytes(), a.name


def test_explicit_parameters_override_the_defaults(world: World) -> None:
    params = {
        "recording_id": world.rec("2000 rpm"),
        "channels": ["Mz", "Fx"],
        "window": "flattop",
        "segment_samples": 4096,
        "overlap": 0.75,
        "remove_mean": False,
        "detrend_order": 1,
        "lowpass_hz": 400,
        "phase": False,
    }
    result = analyse(world, "spectrum", params)
    x, fs = recording_array(world, world.rec("2000 rpm"), ["Mz", "Fx"])
    from dmhub.science.preprocess import detrend, lowpass

    expected = psd_welch(
        lowpass(detrend(x, fs, order=1).x, fs, cutoff_hz=400).x,
        fs,
        segment_samples=4096,
        overlap=0.75,
        window="flattop",
    )
    stored = result_of(world, result["id"])
    assert stored.channels == ("Mz", "Fx")
    np.testing.assert_allclose(stored.table("spectrum").array("psd").data, expected.psd, rtol=1e-12, atol=0)
    assert "phase_rad" not in result["tables"]["spectrum"]
    assert result["resolved"]["preprocessing"] == {
        "remove_mean": False,
        "detrend_order": 1,
        "highpass_hz": None,
        "lowpass_hz": 400.0,
        "filter_order": None,
    }


# --- refused before any job exists ------------------------------------------------------------------


def test_bad_parameters_are_refused_naming_the_field(world: World) -> None:
    rec = world.rec("3000 rpm")
    cases: list[tuple[dict[str, Any], list[Any]]] = [
        ({"segment_s": 100.0}, ["body", "params", "segment_s"]),  # the record is 8 s
        ({"segment_samples": 30000}, ["body", "params", "segment_samples"]),
        ({"resolution_hz": 0.01}, ["body", "params", "resolution_hz"]),
        ({"overlap": 1.0}, ["body", "params", "overlap"]),
        ({"overlap": 1.5}, ["body", "params", "overlap"]),
        ({"lowpass_hz": 1500.0}, ["body", "params", "lowpass_hz"]),  # Nyquist is 1500 Hz
        ({"highpass_hz": 2000.0}, ["body", "params", "highpass_hz"]),
        ({"reference_hz": 1600.0}, ["body", "params", "reference_hz"]),
        ({"window": "kaiser"}, ["body", "params", "window"]),
        ({"channels": ["Fx", "Fq"]}, ["body", "params", "channels", 1]),
        ({"nfft": 1024}, ["body", "params", "nfft"]),  # shorter than the 3000-sample default segment
    ]
    for extra, loc in cases:
        problem = refused(world, "spectrum", {"recording_id": rec, **extra})
        assert loc in locs(problem), (extra, problem)
    problem = refused(world, "spectrum", {"recording_id": rec, "segment_s": 100.0})
    assert "longer than the record" in problem["errors"][0]["msg"]
    # issue #20: background runs without snr_threshold_db are no longer refused (6 dB default); out of range is
    problem = refused(
        world,
        "spectrum",
        {
            "recording_id": rec,
            "background_run_ids": [world.run_id("background before")],
            "snr_threshold_db": 500,
        },
    )
    assert ["body", "params", "snr_threshold_db"] in locs(problem)


def test_a_background_of_another_equipment_is_refused(world: World) -> None:
    other = add_equipment(world, name="another wheel")
    rng = np.random.default_rng(3)
    run_id, _ = add_recording(
        world,
        equipment_id=other,
        run_name="bg other",
        data=rng.normal(size=(6, 24000)),
        names=CHANNELS,
        units=["N"] * 3 + ["N m"] * 3,
        fs_hz=3000.0,
        role="background",
    )
    problem = refused(
        world,
        "spectrum",
        {
            "recording_id": world.rec("3000 rpm"),
            "background_run_ids": [world.run_id("background before"), str(run_id)],
            "snr_threshold_db": 6,
        },
    )
    assert locs(problem) == [["body", "params", "background_run_ids", 1]]
    assert "another equipment" in problem["errors"][0]["msg"]
    # a run the caller cannot see (another supplier's) reads as one that does not exist
    b_eq = add_equipment(world, name="supplier B cooler", kind="cryocooler", organisation="supplier_b")
    b_run, _ = add_recording(
        world,
        equipment_id=b_eq,
        run_name="bg b",
        data=rng.normal(size=(6, 24000)),
        names=CHANNELS,
        units=["N"] * 3 + ["N m"] * 3,
        fs_hz=3000.0,
        role="background",
    )
    problem = refused(
        world,
        "spectrum",
        {"recording_id": world.rec("3000 rpm"), "background_run_ids": [str(b_run)], "snr_threshold_db": 6},
    )
    assert locs(problem) == [["body", "params", "background_run_ids", 0]]
    assert "there is no run" in problem["errors"][0]["msg"]


# --- supplier isolation -------------------------------------------------------------------------------


def test_another_supplier_sees_nothing_of_it(world: World, spectrum: dict[str, Any]) -> None:
    b = world.clients["supplier_b"]
    url = f"{world.base}/analyses/{spectrum['id']}"
    for suffix in ("", "/data", "/data?format=csv"):
        r = b.get(url + suffix)
        assert r.status_code == 404, (suffix, r.text)
        assert r.headers["content-type"].startswith("application/problem+json")
    listed = b.get(f"{world.base}/analyses")
    assert listed.status_code == 200 and spectrum["id"] not in {a["id"] for a in listed.json()["items"]}
    assert b.get(f"{world.base}/jobs/{spectrum['job_id']}").status_code == 404
    # nor can it analyse supplier A's recording
    problem = refused(world, "spectrum", {"recording_id": world.rec("3000 rpm")}, client=b)
    assert locs(problem) == [["body", "params", "recording_id"]]
    for key in ("reviewer", "viewer"):
        assert world.clients[key].get(url).status_code == 200


def test_the_list_filters_by_equipment_and_kind(world: World, spectrum: dict[str, Any]) -> None:
    a = world.a
    everything = a.get(f"{world.base}/analyses")
    assert everything.status_code == 200
    page = everything.json()
    assert page["total"] == len(page["items"]) >= 1 and page["next"] is None and page["offset"] == 0
    mine = a.get(
        f"{world.base}/analyses",
        params={"equipment_id": str(world.campaign.equipment_id), "kind": "spectrum"},
    ).json()["items"]
    assert spectrum["id"] in {x["id"] for x in mine} and all(x["kind"] == "spectrum" for x in mine)
    assert (
        a.get(
            f"{world.base}/analyses",
            params={"kind": "waterfall", "equipment_id": str(world.campaign.equipment_id)},
        ).json()["items"]
        == []
    )
    assert a.get(f"{world.base}/analyses", params={"kind": "nonsense"}).status_code == 422


# --- downloads ------------------------------------------------------------------------------------------


def test_the_hdf5_download_is_the_stored_blob(world: World, spectrum: dict[str, Any]) -> None:
    blob = download_h5(world, spectrum["id"])
    assert hashlib.sha256(blob).hexdigest() == spectrum["result_sha256"]
    assert len(blob) == spectrum["result_size_bytes"]
    subset = read_hdf5(io.BytesIO(download_h5(world, spectrum["id"], channel=["Mz"])))
    full = read_hdf5(io.BytesIO(blob))
    assert subset.channels == ("Mz",)
    np.testing.assert_array_equal(
        subset.table("spectrum").array("psd").data[0], full.table("spectrum").array("psd").data[5]
    )
    assert subset.metadata == full.metadata


def test_the_csv_parses_back_to_the_same_numbers(world: World, spectrum: dict[str, Any]) -> None:
    r = world.a.get(
        f"{world.base}/analyses/{spectrum['id']}/data", params={"format": "csv", "channel": ["Fx", "Mz"]}
    )
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    rows = list(csv.reader(io.StringIO(r.text)))
    header, body = rows[0], rows[1:]
    assert header[:3] == ["freq_hz [Hz]", "Fx psd [N^2/Hz]", "Mz psd [(N m)^2/Hz]"]
    assert "Fx narrowband_rms [N]" in header and "Mz assessable" in header
    full = result_of(world, spectrum["id"])
    table = full.table("spectrum")
    columns = {name: [row[k] for row in body] for k, name in enumerate(header)}
    np.testing.assert_array_equal(np.array(columns["freq_hz [Hz]"], dtype=float), full.axes["freq_hz"].values)
    np.testing.assert_array_equal(
        np.array(columns["Fx psd [N^2/Hz]"], dtype=float), table.array("psd").data[0]
    )
    np.testing.assert_array_equal(
        np.array(columns["Mz narrowband_rms [N m]"], dtype=float), table.array("narrowband_rms").data[5]
    )
    np.testing.assert_array_equal(
        np.array(columns["Mz assessable"], dtype=int).astype(bool), table.array("assessable").data[5]
    )
    assert (
        world.a.get(
            f"{world.base}/analyses/{spectrum['id']}/data", params={"format": "csv", "table": "nope"}
        ).status_code
        == 422
    )
    assert (
        world.a.get(
            f"{world.base}/analyses/{spectrum['id']}/data", params={"format": "csv", "channel": "Fq"}
        ).status_code
        == 422
    )


def test_a_job_needing_more_memory_than_the_limit_is_refused_before_it_is_queued(world: World) -> None:
    """Issue #15: nfft = 2⁴⁰ was accepted (202) and the job died of MemoryError."""
    problem = refused(world, "spectrum", {"recording_id": world.rec("3000 rpm"), "nfft": 2**40})
    assert ["body", "params", "nfft"] in locs(problem)
    msg = problem["errors"][0]["msg"]
    assert msg.startswith("nfft = 1099511627776 needs ≈ ") and "TiB of working memory" in msg
    assert "the limit is 4 GiB (DMHUB_JOB_MAX_MEMORY_BYTES)" in msg
    beyond = refused(world, "spectrum", {"recording_id": world.rec("3000 rpm"), "nfft": 2**40 + 1})
    assert ["body", "params", "nfft"] in locs(beyond)
    jobs = world.a.get(f"{world.base}/jobs", params={"kind": "spectrum", "limit": 500}).json()["items"]
    assert all(j["params"].get("nfft") not in (2**40, 2**40 + 1) for j in jobs)


def test_the_memory_limit_is_the_apps_setting_not_the_environments(world: World) -> None:
    """The check reads the settings the app was created with (``job_max_memory_bytes``), not
    ``get_settings()`` (the environment): an app limited to 1 MiB refuses a default spectrum of a record
    that fits in the default 4 GiB."""
    original = world.app.state.settings
    world.app.state.settings = original.model_copy(update={"job_max_memory_bytes": 2**20})
    try:
        problem = refused(world, "spectrum", {"recording_id": world.rec("3000 rpm"), "nfft": 2**20})
    finally:
        world.app.state.settings = original
    assert ["body", "params", "nfft"] in locs(problem)
    assert "the limit is 1 MiB (DMHUB_JOB_MAX_MEMORY_BYTES)" in problem["errors"][0]["msg"]


def test_a_statistics_job_beyond_the_memory_limit_is_refused_before_it_is_queued(world: World) -> None:
    """The statistics job holds four float64 arrays of the record per channel: an app limited to 64 KiB
    refuses it, naming the recording and the limit."""
    original = world.app.state.settings
    world.app.state.settings = original.model_copy(update={"job_max_memory_bytes": 2**16})
    try:
        problem = refused(world, "statistics", {"recording_id": world.rec("3000 rpm")})
    finally:
        world.app.state.settings = original
    assert ["body", "params", "recording_id"] in locs(problem)
    msg = next(e["msg"] for e in problem["errors"] if e["loc"] == ["body", "params", "recording_id"])
    assert "of working memory" in msg and "the limit is 64 KiB (DMHUB_JOB_MAX_MEMORY_BYTES)" in msg


class _Context:
    """A job context in this process (no runner): the app's database, blobs and settings."""

    def __init__(self, world: World, params: dict[str, Any], inputs: tuple[Any, ...]) -> None:
        import uuid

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


#: A spectrum job's estimate (channels × spectral_working_bytes) is an upper bound of its measured peak, and
#: not more than this factor above it (on the 38 000-sample demo record the block terms dominate).
SPECTRUM_MEMORY_FACTOR = 3.0


def test_a_spectrum_run_peaks_within_its_memory_estimate(world: World) -> None:
    """Issue #15: the spectrum's estimate is per channel (the record, a segment and its window, the FFT's
    arrays); a real run (``run_spectrum`` in this process, tracemalloc) of the whole recording's channels
    peaks at most at channels × estimate, and not SPECTRUM_MEMORY_FACTOR times less."""
    import tracemalloc
    import uuid

    from dmhub.analyses.defaults import spectral_working_bytes
    from dmhub.analyses.kinds import run_spectrum
    from dmhub.jobs.registry import InputRef
    from dmhub.measurements.models import Recording

    rec_id = uuid.UUID(world.rec("3000 rpm"))
    with world.app.state.db.session() as s:
        rec = s.get(Recording, rec_id)
        assert rec is not None
        n_samples, sha = rec.n_samples, rec.content_sha256
    params = {"recording_id": str(rec_id), "phase": False}
    ctx = _Context(world, params, (InputRef("recording", rec_id, sha),))
    run_spectrum(ctx)  # once before measuring: imports and caches are not the job's working memory
    tracemalloc.start()
    try:
        outcome = run_spectrum(ctx)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    grid = outcome.summary["grid"]
    channels = len(outcome.summary["channels"])
    estimate = channels * spectral_working_bytes(
        n_samples=n_samples, segment=grid["segment_samples"], nfft=grid["nfft"]
    )
    assert estimate / SPECTRUM_MEMORY_FACTOR <= peak <= estimate, (peak, estimate)
