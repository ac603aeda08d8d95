"""The ``lines`` job kind against background runs (§7.3.1), end to end through the API: a line well above
the background is assessable, a line of the test set-up that is as strong in the background run is not;
each line's S/N at its peak bin is the science functions' on the same grid; the arrays are in the line table
(HDF5 and CSV) next to the unchanged ones; the background inputs are refused with a 422 naming the field
under the same rules as ``spectrum``."""

from __future__ import annotations

import csv
import io
import math
import uuid
from typing import Any

import numpy as np
import pytest

from dmhub.science.background import compare_with_background
from dmhub.science.preprocess import remove_mean
from dmhub.science.spectra import psd_welch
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

FS = 3000.0
N = int(8 * FS)
THRESHOLD_DB = 6.0
DEVICE_HZ = 50.0  # the device's line: absent from the background run
RIG_HZ = 120.0  # a line of the test set-up: as strong in the background run as in the operating run


def _signal(lines: dict[float, float], seed: int) -> np.ndarray:
    t = np.arange(N) / FS
    x = sum(a * np.sin(2 * math.pi * f * t) for f, a in lines.items())
    return np.asarray(x + np.random.default_rng(seed).normal(scale=1e-3, size=N))[None, :]


@pytest.fixture(scope="module")
def bench(world: World) -> dict[str, Any]:
    """A wheel with one operating run (lines at 50 Hz and 120 Hz) and one background run (the 120 Hz line
    only), and the lines analysis of the operating run against that background at 6 dB."""
    eq = add_equipment(world, name="lines-bg wheel")
    common = {"equipment_id": eq, "names": ["Fx"], "units": ["N"], "fs_hz": FS}
    run, rec = add_recording(
        world, run_name="op 3000 rpm", data=_signal({DEVICE_HZ: 1.0, RIG_HZ: 0.05}, 1), **common
    )
    bg_run, bg_rec = add_recording(
        world, run_name="bg", data=_signal({RIG_HZ: 0.05}, 2), role="background", **common
    )
    params = {
        "recording_id": str(rec),
        "background_run_ids": [str(bg_run)],
        "snr_threshold_db": THRESHOLD_DB,
        "f_min_hz": 5.0,
        "f_max_hz": 400.0,
    }
    return {
        "equipment": eq,
        "run": run,
        "recording": rec,
        "bg_run": bg_run,
        "bg_recording": bg_rec,
        "params": params,
        "analysis": analyse(world, "lines", params),
    }


def _nearest(freq: np.ndarray, f: float) -> int:
    return int(np.argmin(np.abs(freq - f)))


def test_a_line_above_the_background_is_assessable_and_one_at_its_level_is_not(
    world: World, bench: dict[str, Any]
) -> None:
    result = result_of(world, bench["analysis"]["id"])
    table = result.table("lines")
    names = [a.name for a in table.arrays]
    assert names[-2:] == ["snr_db", "assessable"]
    freq = table.array("frequency_hz").data
    snr = table.array("snr_db").data
    ok = table.array("assessable").data
    assert table.array("snr_db").unit == "dB" and ok.dtype == np.bool_
    device, rig = _nearest(freq, DEVICE_HZ), _nearest(freq, RIG_HZ)
    assert abs(freq[device] - DEVICE_HZ) < 0.5 and abs(freq[rig] - RIG_HZ) < 0.5
    assert ok[device] and snr[device] > 40.0
    assert not ok[rig] and abs(snr[rig]) < 1.0  # as strong in the background: S/N ≈ 0 dB
    np.testing.assert_array_equal(ok, snr >= THRESHOLD_DB)

    # the S/N is the science functions' on the same grid (wheel defaults: mean removal, Hanning, 1 s, 50 %)
    def psd_of(recording_id: uuid.UUID) -> Any:
        x, fs = recording_array(world, recording_id)
        return psd_welch(remove_mean(x).x, fs, segment_samples=3000, overlap=0.5)

    comparison = compare_with_background(
        psd_of(bench["recording"]), [psd_of(bench["bg_recording"])], threshold_db=THRESHOLD_DB
    )
    bins = table.array("peak_bin").data
    np.testing.assert_allclose(snr, comparison.snr_db[0, bins], rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(ok, comparison.assessable[0, bins])


def test_the_summary_and_the_record_name_the_backgrounds(world: World, bench: dict[str, Any]) -> None:
    a = bench["analysis"]
    s = a["summary"]
    assert s["backgrounds"] == 1 and s["snr_threshold_db"] == THRESHOLD_DB
    (fx,) = s["channels"]
    assert fx["n_assessable"] + fx["n_not_assessable"] == fx["n_lines"]
    assert fx["n_assessable"] >= 1 and fx["n_not_assessable"] >= 1
    by_f = {round(line["frequency_hz"]): line for line in fx["lines"]}
    assert by_f[50]["assessable"] is True and by_f[120]["assessable"] is False
    assert by_f[120]["snr_db"] == pytest.approx(0.0, abs=1.0)
    resolved = a["resolved"]
    assert resolved["snr_threshold_db"] == THRESHOLD_DB
    assert resolved["background_runs"] == [
        {"run_id": str(bench["bg_run"]), "recording_id": str(bench["bg_recording"]), "name": "bg"}
    ]
    assert {i["id"] for i in a["inputs"]} == {str(bench["recording"]), str(bench["bg_recording"])}
    assert a["tables"]["lines"][-2:] == ["snr_db", "assessable"]


def test_the_other_arrays_are_those_of_the_same_job_without_background(
    world: World, bench: dict[str, Any]
) -> None:
    params = {k: v for k, v in bench["params"].items() if k not in ("background_run_ids", "snr_threshold_db")}
    plain = analyse(world, "lines", params)
    without = result_of(world, plain["id"]).table("lines")
    with_bg = result_of(world, bench["analysis"]["id"]).table("lines")
    assert [a.name for a in with_bg.arrays] == [a.name for a in without.arrays] + ["snr_db", "assessable"]
    for a in without.arrays:
        np.testing.assert_array_equal(with_bg.array(a.name).data, a.data, err_msg=a.name)
    assert plain["summary"]["backgrounds"] == 0 and plain["summary"]["snr_threshold_db"] is None
    assert "n_assessable" not in plain["summary"]["channels"][0]
    assert "assessable" not in plain["summary"]["channels"][0]["lines"][0]
    assert plain["resolved"]["background_runs"] == []


def test_the_csv_of_the_line_table_carries_the_s_n_and_the_mask(world: World, bench: dict[str, Any]) -> None:
    r = world.a.get(
        f"{world.base}/analyses/{bench['analysis']['id']}/data", params={"format": "csv", "table": "lines"}
    )
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    rows = list(csv.reader(io.StringIO(r.text)))
    header, body = rows[0], rows[1:]
    assert "snr_db [dB]" in header and "assessable" in header
    table = result_of(world, bench["analysis"]["id"]).table("lines")
    columns = {name: [row[k] for row in body] for k, name in enumerate(header)}
    np.testing.assert_array_equal(np.array(columns["snr_db [dB]"], dtype=float), table.array("snr_db").data)
    np.testing.assert_array_equal(
        np.array(columns["assessable"], dtype=int).astype(bool), table.array("assessable").data
    )


# --- refused before any job exists ------------------------------------------------------------------------


def test_background_runs_default_to_a_6_db_threshold(world: World, bench: dict[str, Any]) -> None:
    # issue #20: no 422 without snr_threshold_db (it used to be required); the manual's practice, 6 dB
    params = {"recording_id": str(bench["recording"]), "background_run_ids": [str(bench["bg_run"])]}
    analysis = analyse(world, "lines", params)
    assert analysis["summary"]["snr_threshold_db"] == 6.0
    assert analysis["summary"]["backgrounds"] == 1
    problem = refused(world, "lines", {"recording_id": world.rec("3000 rpm"), "snr_threshold_db": 500})
    assert ["body", "params", "snr_threshold_db"] in locs(problem)


def test_a_background_of_another_equipment_is_refused_naming_it(world: World, bench: dict[str, Any]) -> None:
    # the demo wheel's background run is of another equipment than the bench wheel
    problem = refused(
        world,
        "lines",
        {
            "recording_id": str(bench["recording"]),
            "background_run_ids": [world.run_id("background before")],
            "snr_threshold_db": THRESHOLD_DB,
        },
    )
    assert locs(problem) == [["body", "params", "background_run_ids", 0]]
    assert "another equipment" in problem["errors"][0]["msg"]
    # the same run twice, and a run of another sampling rate
    slow_run, _ = add_recording(
        world,
        equipment_id=bench["equipment"],
        run_name="bg 1 kHz",
        data=np.random.default_rng(4).normal(size=(1, 8000)),
        names=["Fx"],
        units=["N"],
        fs_hz=1000.0,
        role="background",
    )
    problem = refused(
        world,
        "lines",
        {
            "recording_id": str(bench["recording"]),
            "background_run_ids": [str(bench["bg_run"]), str(bench["bg_run"]), str(slow_run)],
            "snr_threshold_db": THRESHOLD_DB,
        },
    )
    assert locs(problem) == [["body", "params", "background_run_ids", i] for i in (1, 2)]
    assert "given twice" in problem["errors"][0]["msg"] and "1000 Hz" in problem["errors"][1]["msg"]


def test_lines_default_to_unbiased_amplitudes_and_lsq_gives_phases(
    world: World, bench: dict[str, Any]
) -> None:
    # issue #20: subtract_floor is on by default (it used to be off); method="lsq" refines on the samples
    params = {"recording_id": str(bench["recording"]), "f_min_hz": 5.0, "f_max_hz": 400.0}
    psd = analyse(world, "lines", params)
    lsq = analyse(world, "lines", {**params, "method": "lsq"})
    resolved = psd["resolved"]
    assert resolved["subtract_floor"] is True and resolved["floor_estimator"] == "mean"
    assert resolved["method"] == "psd"
    (a,) = [d for d in psd["summary"]["channels"][0]["lines"] if abs(d["frequency_hz"] - DEVICE_HZ) < 1]
    (b,) = [d for d in lsq["summary"]["channels"][0]["lines"] if abs(d["frequency_hz"] - DEVICE_HZ) < 1]
    # 1 N 0-p at 50 Hz in 1 mN white noise: the least-squares σ is sqrt(2·1e-6/24000) = 9.1e-6 N
    assert b["amplitude_0p"]["value"] == pytest.approx(1.0, abs=5 * 9.1e-6)
    assert b["amplitude_0p_std"]["value"] == pytest.approx(9.1e-6, rel=0.1)
    assert a["amplitude_0p"]["value"] == pytest.approx(1.0, rel=1e-3)
    assert a["phase_rad"] is None and b["phase_rad"] == pytest.approx(0.0, abs=1e-3)  # a sine at t = 0
    assert a["line_snr_db"] > 40
