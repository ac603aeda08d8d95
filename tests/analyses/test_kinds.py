"""The other job kinds end to end through the API on the embedded runner — statistics, waterfall (constant
speed runs; a run-up with a speed channel and with tach pulses), spectrogram, lines, transfer (H1 and the
jig correction Q = S·R#) — each checked against the science function called directly on the same data,
their 422s, plot payloads and CSV tables; and the instant processing-design endpoint."""

from __future__ import annotations

import csv
import io
import math
from typing import Any

import numpy as np
import pytest

from dmhub.analyses.inputs import tach_pulse_times
from dmhub.science import sensors
from dmhub.science.design import design_processing
from dmhub.science.lines import (
    bearing_frequencies,
    bearing_references,
    extract_lines,
    harmonic_series,
    label_lines,
)
from dmhub.science.order_cut import order_cut
from dmhub.science.preprocess import remove_mean
from dmhub.science.spectra import csd_welch, psd_welch, transfer_function_h1
from dmhub.science.stats import moving_statistics, time_statistics
from dmhub.science.synth import type_m_like_spec
from dmhub.science.timefreq import (
    order_lines,
    spectrogram,
    speed_binned_waterfall,
    waterfall_from_runs,
)
from tests.analyses.conftest import (
    World,
    add_recording,
    analyse,
    locs,
    recording_array,
    refused,
    result_of,
)

SPEEDS = (500, 1000, 1500, 2000, 2500, 3000, 3500, 4000)
CHANNELS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
UNITS = ["N"] * 3 + ["N m"] * 3


# --- statistics -----------------------------------------------------------------------------------------


def test_statistics_are_table_6_3_4_1_whole_and_moving(world: World) -> None:
    params = {
        "recording_id": world.rec("1500 rpm"),
        "moving_window_s": 0.5,
        "moving_step_s": 0.25,
        "spike_method": "mad",
    }
    result = analyse(world, "statistics", params)
    x, fs = recording_array(world, world.rec("1500 rpm"))
    whole = time_statistics(x, fs, spike_method="mad")
    moving = moving_statistics(x, fs, window_s=0.5, step_s=0.25, spike_method="mad")
    stored = result_of(world, result["id"])
    for name in (
        "mean",
        "sigma_set",
        "sigma_time",
        "three_sigma",
        "rms",
        "time_rate_value",
        "zero_to_peak",
        "peak_to_peak",
    ):
        np.testing.assert_allclose(
            stored.table("whole").array(name).data, getattr(whole, name), rtol=1e-12, atol=0
        )
        np.testing.assert_allclose(
            stored.table("moving").array(name).data, getattr(moving, name), rtol=1e-12, atol=0
        )
    np.testing.assert_array_equal(stored.axes["time_s"].values, moving.time_s)
    fx = result["summary"]["channels"][0]
    assert fx["rms"] == {"value": pytest.approx(float(whole.rms[0]), rel=1e-15), "unit": "N"}
    assert result["summary"]["channels"][5]["peak_to_peak"]["unit"] == "N m"
    assert result["resolved"]["preprocessing"]["remove_mean"] is False  # statistics keep the mean
    # the whole-record table as CSV: one row per channel with its unit
    rows = list(
        csv.DictReader(
            io.StringIO(
                world.a.get(
                    f"{world.base}/analyses/{result['id']}/data", params={"format": "csv", "table": "whole"}
                ).text
            )
        )
    )
    assert [r["channel"] for r in rows] == CHANNELS and rows[3]["unit"] == "N m"
    assert float(rows[0]["rms"]) == float(whole.rms[0])
    problem = refused(world, "statistics", {"recording_id": world.rec("1500 rpm"), "moving_window_s": 60.0})
    assert locs(problem) == [["body", "params", "moving_window_s"]]
    problem = refused(world, "statistics", {"recording_id": world.rec("1500 rpm"), "time_rate_fraction": 1.0})
    assert ["body", "params", "time_rate_fraction"] in locs(problem)


# --- waterfall -----------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def waterfall(world: World) -> dict[str, Any]:
    runs = [world.run_id(f"{rpm} rpm") for rpm in reversed(SPEEDS)]  # any order: rows are sorted by speed
    return analyse(world, "waterfall", {"run_ids": runs})


def test_a_waterfall_of_constant_speed_runs_is_waterfall_from_runs(
    world: World, waterfall: dict[str, Any]
) -> None:
    pairs = [
        (rpm * 2 * math.pi / 60, remove_mean(recording_array(world, world.rec(f"{rpm} rpm"))[0]).x)
        for rpm in SPEEDS
    ]
    expected = waterfall_from_runs(pairs, 3000.0, segment_samples=3000, overlap=0.5, window="hanning")
    stored = result_of(world, waterfall["id"])
    np.testing.assert_allclose(stored.table("waterfall").array("psd").data, expected.psd, rtol=1e-12, atol=0)
    np.testing.assert_array_equal(stored.axes["speed_rad_s"].values, expected.speed_rad_s)
    np.testing.assert_allclose(waterfall["summary"]["speeds_rpm"], SPEEDS, rtol=1e-12)
    assert waterfall["summary"]["rows"] == [f"{rpm} rpm" for rpm in SPEEDS]
    # order lines 1N … 6N and the bearing orders of the equipment's bearing geometry
    spec = type_m_like_spec()
    assert spec.bearing is not None
    bearing = bearing_frequencies(
        1.0,
        ball_diameter_m=spec.bearing.ball_diameter_m,
        pitch_diameter_m=spec.bearing.pitch_diameter_m,
        contact_angle_rad=spec.bearing.contact_angle_rad,
        n_balls=spec.bearing.n_balls,
        rotating=spec.rotating_ring,
    )
    orders = {f"{h}N": float(h) for h in range(1, 7)} | bearing.orders()
    assert waterfall["summary"]["order_lines"] == list(orders)
    lines = order_lines(expected.speed_rad_s, orders)
    np.testing.assert_allclose(stored.table("order_lines").array("freq_hz").data, lines.freq_hz, rtol=1e-12)
    rows = list(
        csv.reader(
            io.StringIO(
                world.a.get(
                    f"{world.base}/analyses/{waterfall['id']}/data", params={"format": "csv", "channel": "Mz"}
                ).text
            )
        )
    )
    assert rows[0][:3] == ["speed_rad_s [rad/s]", "freq_hz [Hz]", "Mz psd [(N m)^2/Hz]"]
    assert len(rows) - 1 == len(SPEEDS) * expected.freq_hz.size  # long form: one row per speed × frequency
    assert float(rows[1 + 3 * expected.freq_hz.size + 50][2]) == float(expected.psd[5, 3, 50])


def test_a_waterfall_rerun_is_bit_identical(world: World, waterfall: dict[str, Any]) -> None:
    again = analyse(world, "waterfall", waterfall["params"])
    assert again["result_sha256"] == waterfall["result_sha256"]
    assert again["inputs"] == waterfall["inputs"] and again["resolved"] == waterfall["resolved"]


def test_waterfall_inputs_are_checked(world: World) -> None:
    problem = refused(
        world, "waterfall", {"run_ids": [world.run_id("500 rpm"), world.run_id("background before")]}
    )
    assert locs(problem) == [["body", "params", "run_ids", 1]] and "no speed" in problem["errors"][0]["msg"]
    problem = refused(world, "waterfall", {"run_ids": [world.run_id("500 rpm")], "segment_s": 9.0})
    assert locs(problem) == [["body", "params", "segment_s"]]
    problem = refused(world, "waterfall", {"run_ids": [world.run_id("500 rpm")], "channels": ["Fx", "Tz"]})
    assert locs(problem) == [["body", "params", "channels", 1]]
    problem = refused(world, "waterfall", {"run_ids": [world.run_id("500 rpm")], "overlap": 1})
    assert locs(problem) == [["body", "params", "overlap"]]
    problem = refused(world, "waterfall", {"run_ids": [world.run_id("500 rpm")], "window": "hann"})
    assert locs(problem) == [["body", "params", "window"]]
    problem = refused(world, "waterfall", {})
    assert "run_ids" in problem["errors"][0]["msg"]


def _run_up(fs: float, duration_s: float, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A run-up from 600 to 3000 rpm: a 1N imbalance force growing with Ω², its speed, and tach pulses
    (one per revolution) as a 0/5 V square wave."""
    t = np.arange(int(fs * duration_s)) / fs
    omega = (600 + 2400 * t / duration_s) * 2 * math.pi / 60
    angle = np.cumsum(omega) / fs
    force = 1e-4 * omega**2 * np.sin(angle)
    rng = np.random.default_rng(seed)
    data = np.vstack([force + 1e-3 * rng.standard_normal(t.size), 1e-3 * rng.standard_normal(t.size)])
    tach = np.where(np.mod(angle, 2 * math.pi) < math.pi, 5.0, 0.0)
    return data, omega, tach


def test_a_run_up_waterfall_from_the_speed_channel_and_from_tach_pulses(world: World) -> None:
    fs = 2000.0
    data, omega, tach = _run_up(fs, 12.0, seed=5)
    run_id, rec_id = add_recording(
        world,
        equipment_id=world.campaign.equipment_id,
        run_name="run-up 600-3000 rpm",
        data=np.vstack([data, omega, tach]),
        names=["Fx", "Fy", "speed", "tach"],
        units=["N", "N", "rad/s", "V"],
        fs_hz=fs,
        condition={"mode": "run_up"},
    )
    by_speed = analyse(
        world,
        "waterfall",
        {"run_id": str(run_id), "speed_channel": "speed", "segment_s": 0.5, "speed_bin_width_rpm": 120},
    )
    assert by_speed["resolved"]["channels"] == ["Fx", "Fy"]  # speed and tach are not analysed by default
    x, _ = recording_array(world, rec_id, ["Fx", "Fy"])
    speed, _ = recording_array(world, rec_id, ["speed"])
    expected = speed_binned_waterfall(
        remove_mean(x).x,
        fs,
        speed_rad_s=speed[0],
        speed_bin_width_rad_s=120 * 2 * math.pi / 60,
        segment_samples=1000,
        overlap=0.5,
    )
    stored = result_of(world, by_speed["id"])
    np.testing.assert_allclose(stored.table("waterfall").array("psd").data, expected.psd, rtol=1e-12, atol=0)
    assert (
        by_speed["summary"]["speed_source"] == "speed channel"
        and by_speed["summary"]["method"] == "speed-binned"
    )
    by_tach = analyse(
        world,
        "waterfall",
        {"run_id": str(run_id), "tach_channel": "tach", "segment_s": 0.5, "speed_bin_width_rpm": 120},
    )
    tach_rec, _ = recording_array(world, rec_id, ["tach"])
    pulses = tach_pulse_times(tach_rec[0], fs, None)
    true_edges = (
        np.flatnonzero(np.diff((np.mod(np.cumsum(omega) / fs, 2 * math.pi) < math.pi).astype(int)) == 1) + 1
    )
    assert pulses.size == true_edges.size and np.all(np.abs(pulses - true_edges / fs) <= 1 / fs)
    expected_tach = speed_binned_waterfall(
        remove_mean(x).x,
        fs,
        pulse_times_s=pulses,
        speed_bin_width_rad_s=120 * 2 * math.pi / 60,
        segment_samples=1000,
        overlap=0.5,
    )
    np.testing.assert_allclose(
        result_of(world, by_tach["id"]).table("waterfall").array("psd").data,
        expected_tach.psd,
        rtol=1e-12,
        atol=0,
    )
    assert by_tach["summary"]["speed_source"] == "tach pulses"
    # the 1N line follows the speed: at the fastest bin its frequency is the speed in Hz
    top = expected.speed_rad_s[-1] / (2 * math.pi)
    peak = expected.freq_hz[np.argmax(expected.psd[0, -1, 1:]) + 1]
    assert abs(peak - top) <= 2 * expected.df_hz
    problem = refused(world, "waterfall", {"run_id": str(run_id), "speed_channel": "rpm"})
    assert locs(problem) == [["body", "params", "speed_channel"]]


# --- spectrogram ---------------------------------------------------------------------------------------


def test_a_spectrogram_is_the_stft_of_the_recording(world: World) -> None:
    params = {
        "recording_id": world.rec("2500 rpm"),
        "channels": ["Fx", "Mz"],
        "segment_s": 0.5,
        "overlap": 0.5,
        "remove_mean": False,
    }
    result = analyse(world, "spectrogram", params)
    x, fs = recording_array(world, world.rec("2500 rpm"), ["Fx", "Mz"])
    expected = spectrogram(x, fs, segment_samples=1500, overlap=0.5, window="hanning")
    stored = result_of(world, result["id"])
    np.testing.assert_allclose(
        stored.table("spectrogram").array("psd").data, expected.psd, rtol=1e-12, atol=0
    )
    np.testing.assert_array_equal(stored.axes["time_s"].values, expected.time_s)
    problem = refused(world, "spectrogram", {"recording_id": world.rec("2500 rpm"), "average": "median"})
    assert locs(problem) == [["body", "params", "average"]]


# --- lines ---------------------------------------------------------------------------------------------


def test_the_line_table_is_labelled_against_the_speed_and_the_bearing(world: World) -> None:
    result = analyse(
        world, "lines", {"recording_id": world.rec("3000 rpm"), "channels": ["Fx", "Fy"], "f_max_hz": 600}
    )
    x, fs = recording_array(world, world.rec("3000 rpm"), ["Fx", "Fy"])
    psd = psd_welch(remove_mean(x).x, fs, segment_samples=3000, overlap=0.5)
    spec = type_m_like_spec()
    assert spec.bearing is not None
    bearing = bearing_frequencies(
        50.0,
        ball_diameter_m=spec.bearing.ball_diameter_m,
        pitch_diameter_m=spec.bearing.pitch_diameter_m,
        contact_angle_rad=spec.bearing.contact_angle_rad,
        n_balls=spec.bearing.n_balls,
        rotating=spec.rotating_ring,
    )
    refs = harmonic_series(50.0, 10) + bearing_references(bearing)
    expected = label_lines(extract_lines(psd, f_max_hz=600), refs)
    stored = result_of(world, result["id"])
    table = stored.table("lines")
    channel = table.array("channel").data
    for i, name in enumerate(["Fx", "Fy"]):
        mine = channel == name
        want = expected.table(i)
        np.testing.assert_allclose(table.array("frequency_hz").data[mine], want.frequency_hz, rtol=1e-12)
        np.testing.assert_allclose(table.array("rms").data[mine], want.rms, rtol=1e-12)
        assert list(table.array("label").data[mine]) == [lbl or "" for lbl in want.labels]
    fx = result["summary"]["channels"][0]
    labels = {line["label"] for line in fx["lines"]}
    assert {"1N", "2N", "FTF", "BPFO"} <= labels
    one_n = next(line for line in fx["lines"] if line["label"] == "1N")
    assert abs(one_n["frequency_hz"] - 50.0) < 0.1 and one_n["rms"]["unit"] == "N" and one_n["order_h"] == 1.0
    assert result["resolved"]["references"]["shaft_hz"] == pytest.approx(50.0, rel=1e-12)
    problem = refused(world, "lines", {"recording_id": world.rec("3000 rpm"), "f_max_hz": 2000})
    assert locs(problem) == [["body", "params", "f_max_hz"]]


# --- transfer ------------------------------------------------------------------------------------------


def test_frfs_are_h1_and_coherence_between_channels(world: World) -> None:
    fs, n = 1000.0, 20000
    rng = np.random.default_rng(11)
    force = rng.standard_normal(n)
    response = np.vstack(
        [2.0 * force + 0.1 * rng.standard_normal(n), np.convolve(force, [0.5, 0.3, 0.2], mode="same")]
    )
    _, rec_id = add_recording(
        world,
        equipment_id=world.campaign.equipment_id,
        run_name="shaker sweep",
        data=np.vstack([force, response]),
        names=["F_exc", "Fx", "Fy"],
        units=["N", "N", "N"],
        fs_hz=fs,
    )
    result = analyse(
        world,
        "transfer",
        {
            "recording_id": str(rec_id),
            "excitation_channels": ["F_exc"],
            "response_channels": ["Fx", "Fy"],
            "segment_samples": 1000,
        },
    )
    x, _ = recording_array(world, rec_id, ["F_exc"])
    y, _ = recording_array(world, rec_id, ["Fx", "Fy"])
    expected = transfer_function_h1(x[None, :, :], y[:, None, :], fs, segment_samples=1000, overlap=0.5)
    stored = result_of(world, result["id"])
    np.testing.assert_allclose(stored.table("frf").array("h1").data, expected.h1, rtol=1e-12)
    np.testing.assert_allclose(stored.table("frf").array("coherence").data, expected.coherence, rtol=1e-12)
    pair = result["summary"]["frf"]["pairs"][0]
    assert pair["unit"] == "1" and pair["mean_coherence"] > 0.99
    assert abs(stored.table("frf").array("h1").data[0, 0, 1:]).mean() == pytest.approx(2.0, rel=1e-2)
    problem = refused(
        world,
        "transfer",
        {"recording_id": str(rec_id), "excitation_channels": ["F_exc"], "response_channels": ["Fz"]},
    )
    assert locs(problem) == [["body", "params", "response_channels", 0]]


def test_the_jig_correction_is_q_equals_s_times_r_pinv_applied_to_a_spectrum(world: World) -> None:
    """Three excitation points × 3 axes, each test its own recording, the dynamometer reading G·S·F_h
    (a jig that amplifies each component by g_i): Q = S·(G S)# = G⁻¹, so the corrected PSD is PSD/g²."""
    fs, n = 1000.0, 16000
    points = [[0.1, 0.0, 0.05], [-0.05, 0.09, 0.05], [-0.05, -0.09, 0.05]]
    geometry = sensors.excitation_geometry_matrix(points)
    gains = np.array([1.5, 0.8, 1.2, 2.0, 1.1, 0.9])
    rng = np.random.default_rng(21)
    excitations = []
    for k in range(3):
        for a, axis in enumerate("xyz"):
            force = rng.standard_normal(n)
            outputs = (gains[:, None] * geometry[:, 3 * k + a][:, None]) * force[None, :]
            outputs += 1e-9 * rng.standard_normal((6, n))
            _, rec_id = add_recording(
                world,
                equipment_id=world.campaign.equipment_id,
                run_name=f"hammer p{k}{axis}",
                data=np.vstack([force, outputs]),
                names=["F_hammer", *CHANNELS],
                units=["N", *UNITS],
                fs_hz=fs,
            )
            excitations.append({"recording_id": str(rec_id), "channel": "F_hammer", "point": k, "axis": axis})
    operating = rng.standard_normal((6, n)) * np.array([1, 2, 3, 0.1, 0.2, 0.3])[:, None]
    _, op_id = add_recording(
        world,
        equipment_id=world.campaign.equipment_id,
        run_name="operating for jig",
        data=operating,
        names=CHANNELS,
        units=UNITS,
        fs_hz=fs,
    )
    params = {
        "response_channels": CHANNELS,
        "segment_samples": 500,
        "jig": {"points_m": points, "excitations": excitations, "apply_to_recording_id": str(op_id)},
    }
    result = analyse(world, "transfer", params)
    stored = result_of(world, result["id"])
    q = stored.table("jig_q").array("q").data
    # Q from the science functions on the same recordings
    r = np.empty((251, 6, 9), dtype=np.complex128)
    for e in excitations:
        xe, _ = recording_array(world, e["recording_id"], ["F_hammer"])
        ye, _ = recording_array(world, e["recording_id"], CHANNELS)
        r[:, :, 3 * e["point"] + "xyz".index(e["axis"])] = transfer_function_h1(
            xe[0], ye, fs, segment_samples=500
        ).h1.T
    expected = sensors.jig_correction_matrix(r, geometry, np.arange(251) * 2.0)
    np.testing.assert_allclose(q, expected.q, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(q[1:], np.broadcast_to(np.diag(1 / gains), (250, 6, 6)), atol=1e-6)
    assert (
        result["summary"]["jig"]["min_rank"] == 6
        and result["summary"]["jig"]["quasi_static_up_to_hz"] is None
    )
    corrected = stored.table("corrected")
    xo, _ = recording_array(world, op_id, CHANNELS)
    plain = psd_welch(xo, fs, segment_samples=500).psd
    cross = csd_welch(xo[:, None, :], xo[None, :, :], fs, segment_samples=500).csd
    np.testing.assert_allclose(
        corrected.array("psd").data, np.real(np.diagonal(cross, axis1=0, axis2=1)).T, rtol=1e-12
    )
    np.testing.assert_allclose(corrected.array("psd").data[:, 1:], plain[:, 1:], rtol=1e-9)
    np.testing.assert_allclose(
        corrected.array("psd_corrected").data[:, 1:], plain[:, 1:] / gains[:, None] ** 2, rtol=1e-5
    )
    per_axis = analyse(world, "transfer", {**params, "jig": {**params["jig"], "correction": "per-axis-gain"}})
    np.testing.assert_allclose(
        result_of(world, per_axis["id"]).table("corrected").array("psd_corrected").data[:, 1:],
        plain[:, 1:] / gains[:, None] ** 2,
        rtol=1e-5,
    )
    bad = {**params, "jig": {**params["jig"], "excitations": excitations[:8]}}
    assert ["body", "params", "jig", "excitations"] in locs(refused(world, "transfer", bad))
    twice = {**params, "jig": {**params["jig"], "excitations": [*excitations[:8], {**excitations[7]}]}}
    assert ["body", "params", "jig", "excitations", 8, "axis"] in locs(refused(world, "transfer", twice))


# --- design (instant) --------------------------------------------------------------------------------


def test_the_design_calculator_answers_at_once(world: World) -> None:
    r = world.a.post(
        f"{world.base}/design", json={"f_high_hz": 1000, "accuracy": 0.1, "effective_bandwidth_hz": 1.0}
    )
    assert r.status_code == 200, r.text
    d = design_processing(1000, 0.1, 1.0)
    body = r.json()
    assert body["fs_hz"] == d.fs_hz and body["record_s"] == d.record_s == pytest.approx(100.0, rel=1e-12)
    assert (
        body["n_samples"] == d.n_samples and body["nfft"] == d.nfft and body["smoothing_n"] == d.smoothing_n
    )
    assert any("8.2-4" in e for e in body["equations"])
    r = world.clients["viewer"].post(
        f"{world.base}/design",
        json={"f_high_hz": 1000, "accuracy": 0.1, "effective_bandwidth_hz": 1.0, "fs_hz": 1500},
    )
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "fs_hz"]
    r = world.a.post(
        f"{world.base}/design", json={"f_high_hz": 1000, "accuracy": 2, "effective_bandwidth_hz": 1.0}
    )
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "accuracy"]
    # issue #15 (fuzzing): accuracy 5e-324 divided by zero (a 500); the inputs are physically bounded now
    for field, value in (("accuracy", 5e-324), ("effective_bandwidth_hz", 5e-324), ("f_high_hz", 1e300)):
        body = {"f_high_hz": 1000, "accuracy": 0.1, "effective_bandwidth_hz": 1.0, field: value}
        r = world.a.post(f"{world.base}/design", json=body)
        assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", field], (field, r.text)


def test_unknown_kind_and_malformed_params(world: World) -> None:
    r = world.a.post(f"{world.base}/jobs", json={"kind": "spectra", "params": {}})
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "kind"]
    problem = refused(world, "spectrum", {"recording_id": "not-a-uuid"})
    assert locs(problem) == [["body", "params", "recording_id"]]
    problem = refused(world, "spectrum", {"recording_id": world.rec("500 rpm"), "colour": "red"})
    assert locs(problem) == [["body", "params", "colour"]]


# --- figures (dmhub.figures builders) ------------------------------------------------------------------


def test_the_order_cut_of_a_waterfall(world: World, waterfall: dict[str, Any]) -> None:
    """``?order=1N``: that order's RMS against speed, from the stored PSD (science.order_cut)."""
    url = f"{world.base}/analyses/{waterfall['id']}/figure"
    r = world.a.get(url, params={"channel": "Fx", "order": "1N"})
    assert r.status_code == 200, r.text
    fig = r.json()
    assert fig["layout"]["meta"]["kind"] == "order-cut"
    (trace,) = [t for t in fig["data"] if (t.get("meta") or {}).get("role") == "order-cut"]
    stored = result_of(world, waterfall["id"])
    psd = stored.table("waterfall").array("psd").data[stored.channel_index("Fx")]
    expected = order_cut(stored.axes["speed_rad_s"].values, stored.axes["freq_hz"].values, psd, 1.0)
    np.testing.assert_allclose(trace["y"], expected.rms, rtol=1e-12)
    np.testing.assert_allclose(trace["x"], sorted(SPEEDS), rtol=1e-9)
    for params, name in (
        ({"order": "7Z"}, "order"),
        ({"order": "1N", "speed_index": 0}, "order"),
    ):
        bad = world.a.get(url, params=params)
        assert bad.status_code == 422, bad.text
        assert bad.json()["errors"][0]["loc"] == ["query", name]
    assert world.a.get(url, params={"order": "x" * 129}).status_code == 422


def test_the_standard_figures_of_results(world: World, waterfall: dict[str, Any]) -> None:
    spectrum = analyse(
        world,
        "spectrum",
        {
            "recording_id": world.rec("1000 rpm"),
            "background_run_ids": [world.run_id("background after")],
            "snr_threshold_db": 3,
        },
    )
    r = world.a.get(f"{world.base}/analyses/{spectrum['id']}/figure", params={"max_points": 300})
    assert r.status_code == 200, r.text
    fig = r.json()
    assert fig["layout"]["meta"]["analysis_id"] == spectrum["id"]
    spectra = [t for t in fig["data"] if (t.get("meta") or {}).get("role") == "spectrum"]
    assert len(spectra) == 6 and all(len(t["x"]) <= 300 for t in spectra)
    # Bins under the S/N threshold against the background are shaded "not assessable".
    data = world.a.get(f"{world.base}/analyses/{spectrum['id']}/data", params={"format": "h5"}).content
    import io

    import h5py

    with h5py.File(io.BytesIO(data)) as f:
        names = []
        f.visit(names.append)
        (path,) = [n for n in names if n.endswith("assessable") and not n.endswith("not_assessable")]
        n_not = int((~f[path][()].astype(bool)).sum())
    shapes = fig["layout"].get("shapes", [])
    assert (len(shapes) > 0) == (n_not > 0)
    r = world.a.get(
        f"{world.base}/analyses/{waterfall['id']}/figure", params={"channel": "Mz", "max_points": 200}
    )
    assert r.status_code == 200, r.text
    roles = {(t.get("meta") or {}).get("role") for t in r.json()["data"]}
    assert "order-line" in roles
    lines = analyse(world, "lines", {"recording_id": world.rec("2000 rpm"), "channels": ["Fx"]})
    assert world.a.get(f"{world.base}/analyses/{lines['id']}/figure").status_code == 200
    stats = analyse(world, "statistics", {"recording_id": world.rec("2000 rpm"), "channels": ["Fx"]})
    r = world.a.get(f"{world.base}/analyses/{stats['id']}/figure")
    # a statistics result has its figure too (tests/analyses/test_result_figures.py)
    assert r.status_code == 200 and r.json()["layout"]["meta"]["kind"] == "statistics"
    assert (
        world.a.get(f"{world.base}/analyses/{waterfall['id']}/figure", params={"channel": "Tq"}).status_code
        == 422
    )
