"""An explicit band (issue #21 review, item 3): lines and spectrum parts outside [f_min_hz, f_max_hz] are
left out before the transfer function is interpolated — a band edge on or near a line never fails the
job — and each is listed in the notes; a band holding fewer than 2 points of the transfer function's grid
is a 422 on f_min_hz at submission; no message shows numpy's reprs (``np.float64(…)``)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from dmhub.budget.analysis import plain_numbers
from dmhub.demo import budget as demo_budget
from dmhub.science.budget.propagation import interpolate_frf
from tests.budget.world import World, problem_locs
from tests.support import start_job, wait_job


def _params(world: World, **kw: Any) -> dict[str, Any]:
    return {
        "scenario_id": str(world.budget.scenario_ids["nominal"]),
        "transfer_function_id": str(world.budget.transfer_function_id),
        **kw,
    }


def _run(world: World, params: dict[str, Any]) -> dict[str, Any]:
    job = start_job(world.reviewer, world.base, "budget.analyse", params)
    done = wait_job(world.reviewer, world.base, job["id"], timeout=120.0)
    assert done["status"] == "succeeded", done
    assert "np.float64(" not in str(done)
    r = world.reviewer.get(f"{world.b}/results/{done['result']['budget_result_id']}")
    assert r.status_code == 200, r.text
    body: dict[str, Any] = r.json()
    return body


def test_a_band_edge_on_a_line_runs_and_lists_what_it_left_out(world: World) -> None:
    # the wheels (3000 rpm) have lines at 50 and 100 Hz, the cryocooler at 45, 90, 135 Hz and a 1 … 500 Hz
    # PSD; the demo grid's points nearest 50 Hz are 49.93 and 50.18: the 50 Hz line is inside [40, 50]
    f = demo_budget.demo_grid()
    assert not np.any(np.isclose(f, 50.0)) and not np.any(np.isclose(f, 100.0))
    result = _run(world, _params(world, f_min_hz=40.0, f_max_hz=50.0))
    notes = result["summary"]["notes"]
    assert result["summary"]["band_hz"] == [40.0, 50.0]
    for label in ("RW1", "RW2", "RW3", "RW4"):
        assert any(n.startswith(f"{label}, axis ") and "line at 100 Hz" in n for n in notes), notes
        assert not any(n.startswith(f"{label}, axis ") and "line at 50 Hz" in n for n in notes), notes
    assert any(n.startswith("CC1, axis ") and "line at 90 Hz" in n for n in notes), notes
    assert any(n.startswith("CC1, axis ") and "spectrum's part [1, 40] Hz" in n for n in notes), notes
    assert any(n.startswith("CC1, axis ") and "spectrum's part [50, 500] Hz" in n for n in notes), notes
    # the 50 Hz lines count: the band [40, 50] gives more than [40, 49.9], which leaves them out
    below = _run(world, _params(world, f_min_hz=40.0, f_max_hz=49.9))
    assert any("line at 50 Hz" in n for n in below["summary"]["notes"])
    for m, n in zip(result["summary"]["metrics"], below["summary"]["metrics"], strict=True):
        assert m["value"] > n["value"]


@pytest.mark.parametrize("band", [(100.0, 500.0), (45.0, 100.0), (44.9, 45.3)])
def test_bands_with_edges_near_lines_run(world: World, band: tuple[float, float]) -> None:
    result = _run(world, _params(world, f_min_hz=band[0], f_max_hz=band[1]))
    assert result["summary"]["band_hz"] == list(band)
    assert all(np.isfinite(m["value"]) and m["value"] > 0 for m in result["summary"]["metrics"])


@pytest.mark.parametrize("band", [(1.1, 1.2), (499.9, 500.0), (44.9, 45.1)])
def test_a_band_with_fewer_than_two_grid_points_is_a_422_on_f_min_hz(
    world: World, band: tuple[float, float]
) -> None:
    f = demo_budget.demo_grid()
    assert np.count_nonzero((f >= band[0]) & (f <= band[1])) < 2
    params = _params(world, f_min_hz=band[0], f_max_hz=band[1])
    r = world.reviewer.post(f"{world.base}/jobs", json={"kind": "budget.analyse", "params": params})
    assert r.status_code == 422, r.text
    assert ["body", "params", "f_min_hz"] in problem_locs(r.json()), r.json()
    assert "too narrow" in r.json()["detail"] and "np.float64(" not in r.text


def test_messages_show_plain_numbers() -> None:
    with pytest.raises(ValueError, match=r"f_query=3 Hz is outside the transfer function's grid \[1, 2\] Hz"):
        interpolate_frf(np.array([1.0, 2.0]), np.array([1.0, 2.0]), np.array([3.0]))
    assert plain_numbers("at np.float64(1.5) Hz in [np.float64(1.0), np.int64(2)]") == "at 1.5 Hz in [1.0, 2]"
