"""Compliance of a measured line table computed against background runs (§7.3.1): a line that is no
stronger than in the background run is ``not_assessable`` (code 3, never a pass nor a fail, whatever its
amplitude), a line above the background is judged with its margin; the flight-model-vs-model comparison
leaves the buried line out too; without background runs (or with ``use_background`` false) every line is
counted as assessable, as the report's notes say."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.science.envelope import AxisEnvelope, EnvelopeLine, PowerLawSegment
from dmhub.science.representations import SpectralQuantity
from tests.disturbance_models.world import (
    World,
    add_equipment,
    add_recording,
    analyse,
    comply,
    new_model,
    new_version,
)

FS = 3000.0
N = int(8 * FS)
LIMIT_RMS = 1.0  # N rms, flat
DEVICE_HZ, DEVICE_0P = 50.0, 1.0  # 1/√2 N rms: 3.01 dB under the limit
RIG_HZ, RIG_0P = 120.0, 2.0  # √2 N rms: above the limit, but as strong in the background run


def _signal(lines: dict[float, float], seed: int) -> np.ndarray:
    t = np.arange(N) / FS
    x = sum(a * np.sin(2 * math.pi * f * t) for f, a in lines.items())
    return np.asarray(x + np.random.default_rng(seed).normal(scale=1e-3, size=N))[None, :]


def _envelope(name: str, f_min_hz: float, f_max_hz: float) -> EnvelopeLine:
    return EnvelopeLine(
        name=name,
        axes=(
            AxisEnvelope(
                "Fx",
                SpectralQuantity("line_rms", "N"),
                (PowerLawSegment(c=LIMIT_RMS, p=0.0, f_min_hz=f_min_hz, f_max_hz=f_max_hz),),
            ),
        ),
    )


@pytest.fixture(scope="module")
def bench(world: World) -> dict[str, Any]:
    eq = add_equipment(world, name="RW lines-bg", serial="LB-1")
    common = {"equipment_id": eq, "names": ["Fx"], "units": ["N"], "fs_hz": FS}
    _, rec = add_recording(
        world,
        run_name="LB 3000 rpm",
        data=_signal({DEVICE_HZ: DEVICE_0P, RIG_HZ: RIG_0P}, 1),
        condition={"speed_rpm": 3000},
        **common,
    )
    bg_run, _ = add_recording(
        world, run_name="LB background", data=_signal({RIG_HZ: RIG_0P}, 2), role="background", **common
    )
    lines = {"recording_id": str(rec), "f_min_hz": 5.0, "f_max_hz": 400.0}
    with_bg = analyse(world, "lines", {**lines, "background_run_ids": [str(bg_run)], "snr_threshold_db": 6.0})
    without_bg = analyse(world, "lines", lines)
    r = world.reviewer.post(
        f"{world.base}/requirement-sets",
        json={
            "item": "disturbance_vibration",
            "name": "LB line limits",
            "lines": [
                _envelope("wide band", 10.0, 200.0).to_dict(),  # both lines
                _envelope("rig band", 100.0, 200.0).to_dict(),  # only the buried line
            ],
        },
    )
    assert r.status_code == 201, r.text
    model_id = new_model(world, name="LB model", equipment_id=eq)
    model = new_version(
        world,
        model_id,
        {
            "representations": [
                {
                    "kind": "line_spectrum",
                    "axis": "Fx",
                    "unit": "N",
                    "freq_hz": [DEVICE_HZ, RIG_HZ],
                    "amplitude": [1.0, 0.1],  # rms: the measured 120 Hz line is far above it
                    "amplitude_meaning": "rms",
                }
            ]
        },
    )
    return {
        "with_bg": with_bg,
        "without_bg": without_bg,
        "requirement_set_id": r.json()["id"],
        "model_version_id": model["id"],
    }


def _fx(report: dict[str, Any], line: int) -> dict[str, Any]:
    (axis,) = report["summary"]["lines"][line]["axes"]
    assert axis["axis"] == "Fx"
    return dict(axis)


def _points(world: World, report: dict[str, Any], line: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    import h5py

    with h5py.File(world.app.state.blobs.path_for(report["result_sha256"]), "r") as f:
        g = f[f"lines/{line}/0"]
        return g["freq_hz"][()], g["verdict_code"][()], g["margin_db"][()]


def _compared(world: World, report: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    import h5py

    with h5py.File(world.app.state.blobs.path_for(report["result_sha256"]), "r") as f:
        g = f["comparison/0"]
        return g["freq_hz"][()], g["assessable"][()].astype(bool), g["flagged"][()].astype(bool)


def test_the_buried_line_is_not_assessable_and_the_line_above_the_background_is_judged(
    world: World, bench: dict[str, Any]
) -> None:
    report = comply(
        world,
        {
            "requirement_set_id": bench["requirement_set_id"],
            "analysis_id": bench["with_bg"],
            "compare_model_version_id": bench["model_version_id"],
        },
    )
    wide = _fx(report, 0)
    assert wide["basis"] == "lines"
    # the 120 Hz line is above the limit but not above the background: not a fail, not a pass
    assert wide["verdict"] == "pass"
    assert wide["counts"]["fail"] == 0 and wide["counts"]["not_assessable"] >= 1
    assert wide["worst_freq_hz"] == pytest.approx(DEVICE_HZ, abs=0.05)
    assert wide["worst_margin_db"] == pytest.approx(
        20 * math.log10(LIMIT_RMS / (DEVICE_0P / math.sqrt(2))), abs=0.1
    )
    freq, code, margin = _points(world, report, 0)
    rig = int(np.argmin(np.abs(freq - RIG_HZ)))
    device = int(np.argmin(np.abs(freq - DEVICE_HZ)))
    assert abs(freq[rig] - RIG_HZ) < 0.5 and code[rig] == 3
    assert code[device] == 1 and margin[device] == pytest.approx(wide["worst_margin_db"], abs=1e-9)
    # a band holding only the buried line: nothing is assessable, so the axis is not a pass
    rig_band = _fx(report, 1)
    assert rig_band["verdict"] == "not_assessable"
    assert rig_band["counts"]["pass"] == 0 and rig_band["counts"]["fail"] == 0
    assert rig_band["worst_margin_db"] is None
    assert report["verdict"] == "not_assessable"
    s = report["summary"]
    assert s["background_used"] is True
    assert not any("counted as assessable" in n for n in s["notes"])
    # flight model vs model: the 120 Hz line (far above the model's 0.1 N rms) is not assessable, so not
    # flagged; the 50 Hz line is under the model
    (cmp,) = s["model_comparison"]["axes"]
    assert cmp["basis"] == "lines" and cmp["n_flagged"] == 0
    assert 1 <= cmp["n_assessable"] < cmp["n_points"]
    freq, assessable, flagged = _compared(world, report)
    rig = int(np.argmin(np.abs(freq - RIG_HZ)))
    assert abs(freq[rig] - RIG_HZ) < 0.5 and not assessable[rig] and not flagged[rig]
    assert assessable[int(np.argmin(np.abs(freq - DEVICE_HZ)))]


def test_without_background_every_line_counts_and_the_notes_say_so(
    world: World, bench: dict[str, Any]
) -> None:
    plain = comply(
        world,
        {
            "requirement_set_id": bench["requirement_set_id"],
            "analysis_id": bench["without_bg"],
            "compare_model_version_id": bench["model_version_id"],
        },
    )
    wide = _fx(plain, 0)
    assert wide["verdict"] == "fail" and wide["counts"]["not_assessable"] == 0
    assert wide["worst_freq_hz"] == pytest.approx(RIG_HZ, abs=0.05)
    assert _fx(plain, 1)["verdict"] == "fail"
    assert plain["summary"]["background_used"] is False
    assert any("a line table carries no background comparison" in n for n in plain["summary"]["notes"])
    (cmp,) = plain["summary"]["model_comparison"]["axes"]
    assert cmp["n_flagged"] == 1 and cmp["worst_freq_hz"] == pytest.approx(RIG_HZ, abs=0.05)
    assert cmp["n_assessable"] == cmp["n_points"]
    # the mask is there but not used
    off = comply(
        world,
        {
            "requirement_set_id": bench["requirement_set_id"],
            "analysis_id": bench["with_bg"],
            "use_background": False,
        },
    )
    assert _fx(off, 0)["verdict"] == "fail" and _fx(off, 0)["counts"]["not_assessable"] == 0
    assert off["summary"]["background_used"] is False
    assert any("use_background is false" in n for n in off["summary"]["notes"])
