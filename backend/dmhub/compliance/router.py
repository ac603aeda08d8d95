"""HTTP routes of compliance results. A check is started as a job (``POST …/jobs`` with ``{"kind":
"compliance", "params": {...}}``, 202); its result (``result.compliance_id`` of the succeeded job) is read
here: the report, a table (JSON or CSV) and the compliance figure."""

from __future__ import annotations

import csv
import io
import math
import uuid
from typing import Annotated, Literal

from fastapi import APIRouter, Query, Request, Response

from dmhub.compliance import results, service
from dmhub.compliance.dependencies import ComplianceReader, ReadableResult
from dmhub.compliance.schemas import (
    ComplianceListItem,
    CompliancePage,
    ComplianceRead,
    ComplianceRow,
    SpeedSweepRow,
)
from dmhub.core.bounds import MAX_FREQUENCY_HZ
from dmhub.core.deps import BlobStoreDep, SessionDep
from dmhub.core.errors import ProblemError
from dmhub.core.i18n import LangQuery, language_of
from dmhub.core.paging import PageDep
from dmhub.figures import (
    ComplianceAxis,
    EnvelopeLine,
    WorstSpeed,
    compliance_figure,
    margin_vs_speed_figure,
    to_json_dict,
)
from dmhub.figures.localize import localize_figure
from dmhub.science.envelope import Requirement
from dmhub.science.units import RPM_PER_RAD_S

router = APIRouter(prefix="/projects/{project_id}", tags=["compliance"])


@router.get("/compliance")
def compliance_list(
    access: ComplianceReader,
    session: SessionDep,
    page: PageDep,
    equipment_id: Annotated[uuid.UUID | None, Query(description="only this equipment's")] = None,
    subject_id: Annotated[uuid.UUID | None, Query(description="the analysis or model version judged")] = None,
    requirement_set_id: Annotated[uuid.UUID | None, Query(description="only against this set")] = None,
) -> CompliancePage:
    """Compliance results, newest first (a supplier sees only its organisation's)."""
    rows, total = service.list_results(
        session=session,
        project_id=access.project.id,
        organisation_id=access.organisation_scope,
        equipment_id=equipment_id,
        subject_id=subject_id,
        requirement_set_id=requirement_set_id,
        limit=page.limit,
        offset=page.offset,
    )
    return CompliancePage.of(
        [ComplianceListItem.model_validate(r) for r in rows], total=total, **page.model_dump()
    )


@router.get("/compliance/{compliance_id}")
def compliance_get(row: ReadableResult) -> ComplianceRead:
    """The report: overall verdict; per envelope line and axis the verdict (pass / fail / not assessable),
    the worst margin 20·log10(limit/value) dB (10·log10 for a PSD) and its frequency, the exceeding ranges
    and the point counts; the flight-model-vs-model comparison; the requirement as judged."""
    return ComplianceRead.model_validate(row)


@router.get(
    "/compliance/{compliance_id}/table",
    response_model=None,
    responses={
        200: {
            "model": list[ComplianceRow],
            "content": {"text/csv": {}},
            "description": "one row per envelope line and axis (JSON, or CSV with format=csv)",
        }
    },
)
def compliance_table(
    row: ReadableResult,
    format: Annotated[Literal["json", "csv"], Query()] = "json",
) -> list[ComplianceRow] | Response:
    """The results table: one row per envelope line and axis."""
    rows = [ComplianceRow(**r) for r in service.table_rows(row)]
    if format == "json":
        return rows
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    names = list(ComplianceRow.model_fields)
    writer.writerow(names)
    for r in rows:
        writer.writerow(["" if getattr(r, n) is None else getattr(r, n) for n in names])
    return Response(
        out.getvalue(),
        media_type="text/csv; charset=utf-8",
        headers={"Content-Disposition": f'attachment; filename="compliance-{row.id}.csv"'},
    )


def _finite(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _sweeps(row: ReadableResult, blobs: BlobStoreDep) -> dict[str, results.StoredSweep]:
    with blobs.open(row.result_sha256) as fh:
        return results.read_sweeps(io.BytesIO(fh.read()))


def _chosen_line(names: list[str], line: str | None) -> str | None:
    if line is None:
        return names[0] if names else None
    if line not in names:
        raise ProblemError(
            422,
            f"line must be one of {', '.join(map(repr, names))}",
            errors=[{"loc": ["query", "line"], "msg": f"one of {', '.join(names)}"}],
        )
    return line


@router.get(
    "/compliance/{compliance_id}/speed-sweep",
    response_model=None,
    responses={
        200: {
            "model": list[SpeedSweepRow],
            "content": {"text/csv": {}},
            "description": "one row per speed of the grid (JSON, or CSV with format=csv); empty when the "
            "result was judged at one speed",
        }
    },
)
def compliance_speed_sweep(
    row: ReadableResult,
    blobs: BlobStoreDep,
    line: Annotated[
        str | None, Query(max_length=128, description="the envelope line (default every line)")
    ] = None,
    format: Annotated[Literal["json", "csv"], Query()] = "json",
) -> list[SpeedSweepRow] | Response:
    """Margin against speed of a model judged over a speed range: per speed of the grid the smallest
    margin over the axes, the axis and frequency that set it, and each axis's margin [dB]."""
    stored = _sweeps(row, blobs)
    names = list(stored) if line is None else [n for n in [_chosen_line(list(stored), line)] if n]
    rows: list[SpeedSweepRow] = []
    for name in names:
        sw = stored[name]
        for i, speed in enumerate(sw.speed_rad_s):
            rows.append(
                SpeedSweepRow(
                    line=name,
                    speed_rpm=float(speed) * RPM_PER_RAD_S,
                    speed_rad_s=float(speed),
                    point=sw.kind[i],
                    margin_db=_finite(float(sw.margin_db[i])),
                    worst_axis=sw.worst_axis[i] or None,
                    worst_freq_hz=_finite(float(sw.worst_freq_hz[i])),
                    axis_margin_db={a: _finite(float(m[i])) for a, m in sw.axis_margin_db.items()},
                )
            )
    if format == "json":
        return rows
    axes = list(dict.fromkeys(a for r in rows for a in r.axis_margin_db))
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    fixed = [n for n in SpeedSweepRow.model_fields if n != "axis_margin_db"]
    writer.writerow([*fixed, *(f"margin_db_{a}" for a in axes)])
    for r in rows:
        cells = [getattr(r, n) for n in fixed] + [r.axis_margin_db.get(a) for a in axes]
        writer.writerow(["" if c is None else (repr(c) if isinstance(c, float) else c) for c in cells])
    return Response(
        out.getvalue(),
        media_type="text/csv; charset=utf-8",
        headers={"Content-Disposition": f'attachment; filename="compliance-{row.id}-speed.csv"'},
    )


@router.get("/compliance/{compliance_id}/speed-figure")
def compliance_speed_figure(
    request: Request,
    row: ReadableResult,
    blobs: BlobStoreDep,
    line: Annotated[
        str | None, Query(max_length=128, description="the envelope line (default the first)")
    ] = None,
    lang: LangQuery = None,
) -> dict[str, object]:
    """Margin against speed of one envelope line (plotly ``{"data", "layout"}``): the smallest margin over
    the axes at each speed of the grid, each axis dotted, the line / breakpoint crossings marked, the worst
    case (speed, margin, frequency, axis) marked and written. A result judged at one speed has no sweep:
    the figure is empty and says so (``layout.meta.has_sweep`` false)."""
    stored = _sweeps(row, blobs)
    chosen = _chosen_line(list(stored), line)
    requirement_name = row.requirement.get("name", "requirement")
    if chosen is None:
        fig = margin_vs_speed_figure(
            [0.0],
            [float("nan")],
            worst=None,
            title=f"{requirement_name}: judged at one speed (no speed range)",
        )
        fig.update_layout(meta={**fig.layout.meta, "has_sweep": False, "compliance_id": str(row.id)})
        return localize_figure(to_json_dict(fig), language_of(request.headers, lang))
    sw = stored[chosen]
    s = sw.summary
    worst = (
        None
        if s.get("worst_margin_db") is None
        else WorstSpeed(
            speed_rpm=float(s["worst_speed_rpm"]),
            margin_db=float(s["worst_margin_db"]),
            freq_hz=float(s["worst_freq_hz"]),
            axis=str(s["worst_axis"]),
        )
    )
    fig = margin_vs_speed_figure(
        sw.speed_rad_s * RPM_PER_RAD_S,
        sw.margin_db,
        worst=worst,
        axis_margins=sw.axis_margin_db,
        point_kinds=sw.kind,
        title=f"{requirement_name} — {chosen}: margin against speed ({s['verdict'].upper().replace('_', ' ')})",
        extra_meta={"compliance_id": str(row.id), "line": chosen, "has_sweep": True, "grid": s.get("grid")},
    )
    return localize_figure(to_json_dict(fig), language_of(request.headers, lang))


@router.get("/compliance/{compliance_id}/figure")
def compliance_figure_get(
    request: Request,
    row: ReadableResult,
    blobs: BlobStoreDep,
    line: Annotated[
        str | None, Query(max_length=128, description="the envelope line judged (default the first)")
    ] = None,
    max_points: Annotated[int, Query(ge=16, le=20000)] = 2000,
    f_min_hz: Annotated[float | None, Query(gt=0, le=MAX_FREQUENCY_HZ)] = None,
    f_max_hz: Annotated[float | None, Query(gt=0, le=MAX_FREQUENCY_HZ)] = None,
    lang: LangQuery = None,
) -> dict[str, object]:
    """The compliance figure of one envelope line (plotly ``{"data", "layout"}``): per axis the measured
    value against the requirement, exceeding ranges red, not-assessable bins grey, a PASS / FAIL badge and
    the worst margin; the other lines of the requirement dotted."""
    with blobs.open(row.result_sha256) as fh:
        stored = results.read(io.BytesIO(fh.read()))
    names = list(stored)
    chosen = line if line is not None else (names[0] if names else None)
    if chosen is None or chosen not in stored:
        raise ProblemError(
            422,
            f"line must be one of {', '.join(map(repr, names))}",
            errors=[{"loc": ["query", "line"], "msg": f"one of {', '.join(names)}"}],
        )
    span = None
    if f_min_hz is not None or f_max_hz is not None:
        lo, hi = f_min_hz or 1e-3, f_max_hz or 1e9
        if not lo < hi:
            raise ProblemError(
                422,
                "f_min_hz must be below f_max_hz",
                errors=[{"loc": ["query", "f_min_hz"], "msg": "must be below f_max_hz"}],
            )
        span = (lo, hi)
    requirement = Requirement.from_dict(row.requirement)
    others = [ln for ln in requirement.lines if ln.name != chosen]
    axes = []
    for a in stored[chosen]:
        other_limits = []
        for other in others:
            if a.axis in other.axis_names:
                vf, vl = other.axis(a.axis).vertices()
                other_limits.append(EnvelopeLine(label=other.name, freq_hz=vf, limit=vl, dash="dot"))
        axes.append(
            ComplianceAxis(
                name=a.axis,
                freq_hz=a.freq_hz,
                measured=a.value,
                limit=a.limit,
                verdict=a.verdict_names(),
                quantity=a.figure["quantity"],
                unit=a.figure["unit"],
                power_quantity=a.figure["power_quantity"],
                limit_label=chosen,
                other_limits=tuple(other_limits),
                background=a.background,
                axis_verdict=a.figure["verdict"],
            )
        )
    if not axes:
        raise ProblemError(
            422,
            f"line {chosen!r} has no judged axis",
            errors=[{"loc": ["query", "line"], "msg": "no judged axis"}],
        )
    subject = row.summary.get("subject", {})
    title = f"{requirement.name} — {chosen}: {row.verdict.upper().replace('_', ' ')}"
    if subject.get("run"):
        title += f" ({subject['run']})"
    fig = compliance_figure(
        axes,
        max_points=max_points,
        freq_range_hz=span,
        title=title,
        extra_meta={"compliance_id": str(row.id), "line": chosen, "subject": subject},
    )
    return localize_figure(to_json_dict(fig), language_of(request.headers, lang))
