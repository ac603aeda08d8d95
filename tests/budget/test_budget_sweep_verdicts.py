"""Sweep verdicts (issue #21 review, item 2): each requirement's value, verdict and worst speed are its
own worst over the sweep, not the values at the one combination where another requirement is worst.
The sweep values are set by hand here (the reference), so the expected verdicts follow by inspection."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np

from dmhub.budget.analysis import Computed, Requirement, summary


def _computed(sweep_values: np.ndarray, worst: int) -> Computed:
    speeds: list[dict[str, float | None]] = [{"RWA": 1000.0}, {"RWA": 2000.0}, {"RWA": 3000.0}]
    n_sources, nf, m = 1, 3, 2
    return Computed(
        f_hz=np.array([1.0, 2.0, 3.0]),
        outputs=("p.a", "p.b"),
        labels=("RW1",),
        psd_source=np.zeros((n_sources, nf, m)),
        psd_total=np.zeros((nf, m)),
        line_f=np.zeros(0),
        line_total=np.zeros((0, m)),
        source_lines=[(np.zeros(0), np.zeros((0, m)))],
        cumulative_rms=np.zeros((nf, m)),
        values=sweep_values[worst],
        source_sigmas=sweep_values[worst][:, None],
        sweep_speeds=speeds,
        sweep_values=sweep_values,
        worst=worst,
    )


def _resolved(reqs: list[Requirement]) -> Any:
    return SimpleNamespace(
        requirements=tuple(reqs),
        summation="power",
        draft=False,
        coupling="none",
        f_min_hz=1.0,
        f_max_hz=3.0,
        units={"p.a": "rad", "p.b": "rad"},
        snapshot=lambda: {},
        config_sha256="0" * 64,
    )


def test_each_requirement_is_judged_at_its_own_worst_speed() -> None:
    # A (limit 1) is worst at 1000 rpm with value 5 (ratio 5),
    # the overall worst; B (limit 2) peaks at 3000 rpm with 3 (fails only there), at 1000 rpm it is 1
    a = Requirement(output="p.a", metric="rms", window_s=None, averaging_window_s=None, limit=1.0)
    b = Requirement(output="p.b", metric="rms", window_s=None, averaging_window_s=None, limit=2.0)
    values = np.array([[5.0, 1.0], [0.5, 1.5], [0.2, 3.0]])
    s = summary(_resolved([a, b]), _computed(values, worst=0))
    by = {m["output"]: m for m in s["metrics"]}
    assert by["p.a"]["value"] == 5.0 and by["p.a"]["verdict"] == "fail"
    assert by["p.a"]["worst_speeds_rpm"] == {"RWA": 1000.0}
    assert by["p.b"]["value"] == 3.0 and by["p.b"]["verdict"] == "fail"
    assert by["p.b"]["worst_speeds_rpm"] == {"RWA": 3000.0}
    assert by["p.b"]["pass_at_every_speed"] is False
    assert s["verdict"] == "fail"
    # the contributions and allocation are stated to be at the overall worst combination
    assert s["computed_at_speeds_rpm"] == {"RWA": 1000.0} and s["sweep"]["worst"] == 0
    assert any("overall worst combination" in n and "RWA 1000 rpm" in n for n in s["notes"])


def test_a_requirement_passing_at_every_speed_passes_with_its_own_worst_value() -> None:
    a = Requirement(output="p.a", metric="rms", window_s=None, averaging_window_s=None, limit=10.0)
    b = Requirement(output="p.b", metric="rms", window_s=None, averaging_window_s=None, limit=4.0)
    values = np.array([[5.0, 1.0], [0.5, 1.5], [0.2, 3.0]])  # ratios: A 0.5 at 1000, B 0.75 at 3000
    s = summary(_resolved([a, b]), _computed(values, worst=2))
    by = {m["output"]: m for m in s["metrics"]}
    assert by["p.a"]["value"] == 5.0 and by["p.a"]["worst_speeds_rpm"] == {"RWA": 1000.0}
    assert by["p.b"]["value"] == 3.0 and by["p.b"]["worst_speeds_rpm"] == {"RWA": 3000.0}
    assert all(m["verdict"] == "pass" and m["pass_at_every_speed"] for m in s["metrics"])
    assert s["verdict"] == "pass"
