"""Figure routes of a budget result (issue #21 item 5): ``GET …/budget/results/{id}/figures/contributions``,
``…/cumulative`` and ``…/sweep`` — plotly JSON (``{"data", "layout"}``) drawn by
:mod:`dmhub.figures.budget` from the result's stored HDF5 and summary, under a strong ETag (the result
blob is immutable) and kept in the application's figure cache."""

from __future__ import annotations

import io
import json
from typing import Any

import numpy as np
from fastapi import APIRouter, Request

from dmhub import __version__
from dmhub.budget.dependencies import ReadableResult
from dmhub.core.deps import BlobStoreDep
from dmhub.core.errors import ProblemError
from dmhub.core.http_cache import cached_json
from dmhub.core.i18n import LangQuery, language_of
from dmhub.figures.budget import (
    BudgetMetric,
    contributions_figure,
    cumulative_figure,
    source_cumulative_rms,
    sweep_figure,
)
from dmhub.figures.localize import localize_figure
from dmhub.figures.serialize import to_json_dict

router = APIRouter(prefix="/projects/{project_id}/budget", tags=["budget"])

NO_SWEEP = "this result has no speed sweep (its scenario has no speed range)"


def budget_metrics(summary: dict[str, Any]) -> list[BudgetMetric]:
    units = {o["name"]: o["unit"] for o in summary.get("outputs", [])}
    return [
        BudgetMetric(
            output=m["output"],
            metric=m["metric"],
            window_s=m.get("window_s"),
            value=float(m["value"]),
            limit=float(m["limit"]),
            verdict=m["verdict"],
            unit=units.get(m["output"], ""),
        )
        for m in summary.get("metrics", [])
    ]


def contribution_matrices(
    summary: dict[str, Any], metrics: list[BudgetMetric], sources: list[str]
) -> tuple[np.ndarray, np.ndarray]:
    """σ_i and share_i as (metrics, sources) from the summary's ranked contribution list."""
    sigma = np.zeros((len(metrics), len(sources)))
    share = np.zeros_like(sigma)
    by_metric: dict[tuple[str, str], list[int]] = {}
    for j, m in enumerate(metrics):
        by_metric.setdefault((m.output, m.metric), []).append(j)
    seen: dict[tuple[str, str, str], int] = {}
    for c in summary.get("contributions", []):
        # contributions name output and metric; two requirements of one metric on one output (two windows)
        # are told apart by order of appearance
        rows = by_metric.get((c["output"], c["metric"]), [])
        k = seen.get((c["source"], c["output"], c["metric"]), 0)
        seen[(c["source"], c["output"], c["metric"])] = k + 1
        if k < len(rows) and c["source"] in sources:
            j = rows[k]
            i = sources.index(c["source"])
            sigma[j, i], share[j, i] = float(c["sigma"]), float(c["share"])
    return sigma, share


def _figure(name: str, raw: bytes, summary: dict[str, Any]) -> dict[str, Any]:
    import h5py

    metrics = budget_metrics(summary)
    with h5py.File(io.BytesIO(raw), "r") as f:
        sources = [s.decode() if isinstance(s, bytes) else str(s) for s in f["sources"][()]]
        outputs = [s.decode() if isinstance(s, bytes) else str(s) for s in f["outputs"][()]]
        if name == "contributions":
            sigma, share = contribution_matrices(summary, metrics, sources)
            return to_json_dict(contributions_figure(metrics, sources, sigma, share))
        if name == "cumulative":
            freq = f["f_hz"][()]
            psd_source = f["psd_source"][()]
            per_source = {}
            for i, label in enumerate(sources):
                g = f.get(f"source_lines/{i}")
                lf = g["f_hz"][()] if g is not None else np.zeros(0)
                la = g["amplitude_0p"][()] if g is not None else np.zeros((0, len(outputs)))
                per_source[label] = source_cumulative_rms(freq, psd_source[i], lf, la)
            units = {o["name"]: o["unit"] for o in summary.get("outputs", [])}
            return to_json_dict(
                cumulative_figure(
                    freq,
                    outputs,
                    [units.get(o, "") for o in outputs],
                    f["cumulative_rms"][()],
                    per_source,
                    metrics,
                )
            )
    sweep = summary["sweep"]
    return to_json_dict(sweep_figure(sweep["speeds_rpm"], np.asarray(sweep["values"], dtype=float), metrics))


def _respond(request: Request, row: Any, blobs: Any, name: str, lang: str | None) -> dict[str, object]:
    language = language_of(request.headers, lang)
    summary = row.summary if isinstance(row.summary, dict) else json.loads(row.summary)
    key = "\x1f".join(
        [
            "budget-figure",
            __version__,
            str(row.id),
            row.result_sha256,
            language,
            name,
        ]
    )

    def build() -> dict[str, object]:
        return localize_figure(_figure(name, blobs.open(row.result_sha256).read(), summary), language)

    return cached_json(request, request.app.state.figure_cache, key, build)  # type: ignore[return-value]


@router.get("/results/{budget_result_id}/figures/contributions")
def budget_results_figure_contributions(
    request: Request, row: ReadableResult, blobs: BlobStoreDep, lang: LangQuery = None
) -> dict[str, object]:
    """The stacked contributions of the sources to each output and metric, with the requirement (plotly
    JSON ``{"data": [...], "layout": {...}}``): a bar is the metric's value split by the sources' shares of
    Σσ², the requirement a marker."""
    return _respond(request, row, blobs, "contributions", lang)


@router.get("/results/{budget_result_id}/figures/cumulative")
def budget_results_figure_cumulative(
    request: Request, row: ReadableResult, blobs: BlobStoreDep, lang: LangQuery = None
) -> dict[str, object]:
    """The cumulative RMS against frequency per output, total and per source, each requirement of the output
    as a line (plotly JSON)."""
    return _respond(request, row, blobs, "cumulative", lang)


@router.get("/results/{budget_result_id}/figures/sweep")
def budget_results_figure_sweep(
    request: Request, row: ReadableResult, blobs: BlobStoreDep, lang: LangQuery = None
) -> dict[str, object]:
    """The heatmap of the metrics (over their limits) against the wheel speed of a speed sweep (plotly
    JSON); 422 when the result's scenario has no speed range."""
    summary = row.summary if isinstance(row.summary, dict) else json.loads(row.summary)
    if not summary.get("sweep"):
        raise ProblemError(422, NO_SWEEP, errors=[{"loc": ["path", "budget_result_id"], "msg": NO_SWEEP}])
    return _respond(request, row, blobs, "sweep", lang)
