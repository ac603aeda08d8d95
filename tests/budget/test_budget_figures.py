"""The budget result's figures (issue #21 item 5): each figure's data equals the result's own arrays —
the summary's contributions and limits, the HDF5's cumulative RMS, the sweep's values — every axis names
its unit, the ETag revalidates, a result without a sweep answers 422 for the heatmap."""

from __future__ import annotations

import io
from typing import Any

import h5py
import numpy as np
import pytest

from tests.budget.world import World, problem_locs
from tests.support import start_job, wait_job


def _run(world: World, scenario: str, **kw: Any) -> dict[str, Any]:
    params = {
        "scenario_id": str(world.budget.scenario_ids[scenario]),
        "transfer_function_id": str(world.budget.transfer_function_id),
        **kw,
    }
    job = start_job(world.reviewer, world.base, "budget.analyse", params)
    done = wait_job(world.reviewer, world.base, job["id"], timeout=120.0)
    assert done["status"] == "succeeded", done
    body: dict[str, Any] = world.reviewer.get(
        f"{world.b}/results/{done['result']['budget_result_id']}"
    ).json()
    return body


@pytest.fixture(scope="module")
def nominal(world: World) -> dict[str, Any]:
    return _run(world, "nominal")


def _arrays(world: World, result: dict[str, Any]) -> dict[str, Any]:
    raw = world.reviewer.get(f"{world.b}/results/{result['id']}/data").content
    with h5py.File(io.BytesIO(raw), "r") as f:
        out = {k: f[k][()] for k in ("f_hz", "psd_total", "psd_source", "cumulative_rms")}
        out["sources"] = [s.decode() if isinstance(s, bytes) else s for s in f["sources"][()]]
        out["outputs"] = [s.decode() if isinstance(s, bytes) else s for s in f["outputs"][()]]
        out["lines"] = [
            (f[f"source_lines/{i}/f_hz"][()], f[f"source_lines/{i}/amplitude_0p"][()])
            for i in range(len(out["sources"]))
        ]
    return out


def _axes_have_units(layout: dict[str, Any]) -> None:
    for key, axis in layout.items():
        if key.startswith(("xaxis", "yaxis")) and isinstance(axis, dict) and "title" in axis:
            text = axis["title"]["text"] if isinstance(axis["title"], dict) else axis["title"]
            assert "[" in text or text == "Output and metric", (key, text)


def test_contributions_stack_to_the_metric_with_the_requirement(
    world: World, nominal: dict[str, Any]
) -> None:
    r = world.reviewer.get(f"{world.b}/results/{nominal['id']}/figures/contributions")
    assert r.status_code == 200, r.text
    fig = r.json()
    assert fig["layout"]["meta"]["kind"] == "budget-contributions"
    assert fig["layout"]["yaxis"]["title"]["text"] == "Contribution to the metric [rad]"
    summary = nominal["summary"]
    bars = [t for t in fig["data"] if t["meta"]["role"] == "contribution"]
    assert sorted(t["name"] for t in bars) == sorted({c["source"] for c in summary["contributions"]})
    for j, m in enumerate(summary["metrics"]):
        assert sum(t["y"][j] for t in bars) == pytest.approx(m["value"], rel=1e-12)
        for t in bars:
            c = next(
                c
                for c in summary["contributions"]
                if c["source"] == t["name"] and c["output"] == m["output"] and c["metric"] == m["metric"]
            )
            assert t["customdata"][j][0] == pytest.approx(c["sigma"], rel=1e-12)
            assert t["y"][j] == pytest.approx(c["share"] * m["value"], rel=1e-12)
    limit = next(t for t in fig["data"] if t["meta"]["role"] == "requirement")
    assert limit["y"] == [m["limit"] for m in summary["metrics"]]


def test_cumulative_rms_is_the_results_and_each_sources(world: World, nominal: dict[str, Any]) -> None:
    fig = world.reviewer.get(f"{world.b}/results/{nominal['id']}/figures/cumulative").json()
    a = _arrays(world, nominal)
    _axes_have_units(fig["layout"])
    assert fig["layout"]["yaxis"]["title"]["text"] == "Cumulative RMS [rad]"
    f = a["f_hz"]
    for m, output in enumerate(a["outputs"]):
        total = next(t for t in fig["data"] if t["meta"]["role"] == "total" and t["meta"]["output"] == output)
        np.testing.assert_allclose(total["x"], f, rtol=0)
        np.testing.assert_allclose(total["y"], a["cumulative_rms"][:, m], rtol=1e-12)
        power = np.zeros(f.size)
        for i, label in enumerate(a["sources"]):
            trace = next(
                t
                for t in fig["data"]
                if t["meta"]["role"] == "source"
                and t["meta"]["source"] == label
                and t["meta"]["output"] == output
            )
            # the reference: scipy's cumulative trapezoid of the source's PSD plus its lines at their frequency
            from scipy.integrate import cumulative_trapezoid

            p = cumulative_trapezoid(a["psd_source"][i, :, m], f, initial=0.0)
            lf, la = a["lines"][i]
            for fk, ak in zip(lf, la[:, m] if la.size else [], strict=False):
                p = p + np.where(f >= fk, abs(ak) ** 2 / 2.0, 0.0)
            np.testing.assert_allclose(trace["y"], np.sqrt(p), rtol=1e-9, atol=1e-30)
            power += p
        # independent sources and distinct lines: the per-source powers add up to the total's
        np.testing.assert_allclose(np.sqrt(power[-1]), a["cumulative_rms"][-1, m], rtol=1e-6)
        limits = [t for t in fig["data"] if t["meta"]["role"] == "limit" and t["meta"]["output"] == output]
        wanted = [q["limit"] for q in nominal["summary"]["metrics"] if q["output"] == output]
        assert [t["y"][0] for t in limits] == wanted


def test_the_sweep_heatmap_holds_the_sweep_values(world: World) -> None:
    result = _run(world, "wheel speed sweep")
    r = world.reviewer.get(f"{world.b}/results/{result['id']}/figures/sweep")
    assert r.status_code == 200, r.text
    fig = r.json()
    _axes_have_units(fig["layout"])
    assert fig["layout"]["xaxis"]["title"]["text"] == "Speed of RWA [rpm]"
    ja = world.reviewer.get(f"{world.b}/results/{result['id']}/figures/sweep", params={"lang": "ja"})
    assert ja.status_code == 200, ja.text
    assert ja.json()["layout"]["xaxis"]["title"]["text"] == "RWA の回転数 [rpm]"  # the unit after the words
    sweep = result["summary"]["sweep"]
    heat = fig["data"][0]
    assert heat["type"] == "heatmap"
    assert heat["x"] == [c["RWA"] for c in sweep["speeds_rpm"]]
    limits = np.array([m["limit"] for m in result["summary"]["metrics"]])
    np.testing.assert_allclose(
        np.array(heat["z"]).T, np.log10(np.array(sweep["values"]) / limits), rtol=1e-12
    )
    assert heat["zmid"] == 0.0
    assert "[1]" in heat["colorbar"]["title"]["text"]


def test_etag_and_the_sweep_of_a_result_without_one(world: World, nominal: dict[str, Any]) -> None:
    url = f"{world.b}/results/{nominal['id']}/figures/contributions"
    first = world.reviewer.get(url)
    again = world.reviewer.get(url, headers={"If-None-Match": first.headers["etag"]})
    assert again.status_code == 304
    r = world.reviewer.get(f"{world.b}/results/{nominal['id']}/figures/sweep")
    assert r.status_code == 422 and problem_locs(r.json()) == [["path", "budget_result_id"]]
    assert world.reviewer.get(f"{world.b}/results/{nominal['id']}/figures/nope").status_code == 404
    assert world.clients["supplier_a"].get(url).status_code == 403


def test_the_figures_speak_the_readers_language(world: World, nominal: dict[str, Any]) -> None:
    """``lang=ja`` (or Accept-Language) draws the budget figures' words in Japanese: titles, axes, legend,
    verdicts; the numbers, units and source names stay; no English phrase of the budget's table is left."""
    from dmhub.core.i18n import MESSAGES

    english = [
        e["en"]
        for k, e in MESSAGES.items()
        if k.startswith(("figure.contribution", "figure.output_and", "figure.cumulative", "figure.metric"))
    ]
    base = f"{world.b}/results/{nominal['id']}/figures"
    for name, title in (("contributions", "発生源ごとの寄与"), ("cumulative", "累積 RMS")):
        ja = world.reviewer.get(f"{base}/{name}?lang=ja")
        assert ja.status_code == 200, ja.text
        by_header = world.reviewer.get(f"{base}/{name}", headers={"Accept-Language": "ja,en;q=0.5"})
        assert by_header.json() == ja.json()
        text = ja.text
        assert title in text
        for phrase in english:
            assert f'"{phrase}' not in text, (name, phrase)
        assert title not in world.reviewer.get(f"{base}/{name}?lang=en").text
