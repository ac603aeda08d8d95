"""Requirement sets: validating envelope lines (naming the offending field), storing their normalised
form, evaluating them on a grid for the editor, and turning a row into a science
:class:`~dmhub.science.envelope.Requirement`."""

from __future__ import annotations

import hashlib
import math
import uuid
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import sqlalchemy as sa
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.core.paging import PageQuery, paginate
from dmhub.disturbance_models.service import canonical_json, field_of, problem_at, problems
from dmhub.requirements import schemas
from dmhub.requirements.models import RequirementSet
from dmhub.science.envelope import AxisEnvelope, EnvelopeLine, PowerLawSegment, Requirement, TableSegment
from dmhub.science.representations import SpectralQuantity

_SEGMENT_FIELDS = {
    "power_law": {"kind", "c", "p", "f_min_hz", "f_max_hz", "include_min", "include_max"},
    "table": {"kind", "freq_hz", "limit_values", "include_min", "include_max"},
}
_AXIS_FIELDS = {"axis", "quantity", "segments", "allow_gaps", "allow_overlaps"}
_LINE_FIELDS = {"name", "description", "axes"}
_QUANTITY_FIELDS = {"kind", "unit", "delta_f_hz", "band"}
MAX_GRID_POINTS = 200_001


def _unknown(data: Mapping[str, Any], allowed: set[str], loc: list[Any], what: str) -> list[dict[str, Any]]:
    return [{"loc": [*loc, k], "msg": f"{k} is not a field of {what}"} for k in sorted(set(data) - allowed)]


def _call(
    loc: list[Any], data: Mapping[str, Any], known: set[str], fn: Any
) -> tuple[Any, list[dict[str, Any]]]:
    try:
        return fn(), []
    except KeyError as exc:
        name = str(exc.args[0]) if exc.args else "?"
        return None, [{"loc": [*loc, name], "msg": f"{name} is required"}]
    except (ValueError, TypeError) as exc:
        message = str(exc)
        field = field_of(message, data, tuple(known))
        return None, [{"loc": [*loc, field] if field else loc, "msg": message}]


def _axis(data: Any, loc: list[Any]) -> tuple[AxisEnvelope | None, list[dict[str, Any]]]:
    if not isinstance(data, Mapping):
        return None, [{"loc": loc, "msg": "an axis envelope must be an object"}]
    errors = _unknown(data, _AXIS_FIELDS, loc, "an axis envelope")
    quantity = None
    raw_q = data.get("quantity")
    if not isinstance(raw_q, Mapping):
        errors.append(
            {"loc": [*loc, "quantity"], "msg": "quantity is required: {kind, unit, delta_f_hz, band}"}
        )
    else:
        errors += _unknown(raw_q, _QUANTITY_FIELDS, [*loc, "quantity"], "a quantity")
        quantity, errs = _call(
            [*loc, "quantity"], raw_q, _QUANTITY_FIELDS, lambda: SpectralQuantity.from_dict(raw_q)
        )
        errors += errs
    segments = []
    raw_s = data.get("segments")
    if not isinstance(raw_s, list) or not raw_s:
        errors.append({"loc": [*loc, "segments"], "msg": "segments must be a non-empty list"})
    else:
        for k, seg in enumerate(raw_s):
            sloc = [*loc, "segments", k]
            if not isinstance(seg, Mapping) or seg.get("kind") not in _SEGMENT_FIELDS:
                errors.append({"loc": [*sloc, "kind"], "msg": "kind must be 'power_law' or 'table'"})
                continue
            fields = _SEGMENT_FIELDS[str(seg["kind"])]
            errors += _unknown(seg, fields, sloc, f"a {seg['kind']} segment")
            cls = PowerLawSegment if seg["kind"] == "power_law" else TableSegment
            made, errs = _call(sloc, seg, fields, lambda cls=cls, seg=seg: cls.from_dict(seg))
            errors += errs
            if made is not None:
                segments.append(made)
    if errors or quantity is None:
        return None, errors
    return _call(
        loc,
        data,
        _AXIS_FIELDS,
        lambda: AxisEnvelope(
            axis=data["axis"],
            quantity=quantity,
            segments=tuple(segments),
            allow_gaps=data.get("allow_gaps", False),
            allow_overlaps=data.get("allow_overlaps", False),
        ),
    )


def parse_lines(raw: Sequence[Any], loc: Sequence[Any] = ("body", "lines")) -> list[EnvelopeLine]:
    """Validate every line, axis and segment; one 422 listing each bad field."""
    errors: list[dict[str, Any]] = []
    lines: list[EnvelopeLine] = []
    for i, data in enumerate(raw):
        lloc = [*loc, i]
        if not isinstance(data, Mapping):
            errors.append({"loc": lloc, "msg": "a line must be an object {name, description, axes}"})
            continue
        errors += _unknown(data, _LINE_FIELDS, lloc, "an envelope line")
        raw_axes = data.get("axes")
        if not isinstance(raw_axes, list) or not raw_axes:
            errors.append({"loc": [*lloc, "axes"], "msg": "axes must be a non-empty list of axis envelopes"})
            continue
        axes = []
        for j, axis in enumerate(raw_axes):
            made, errs = _axis(axis, [*lloc, "axes", j])
            errors += errs
            if made is not None:
                axes.append(made)
        if len(axes) != len(raw_axes):
            continue
        line, errs = _call(
            lloc,
            data,
            _LINE_FIELDS,
            lambda data=data, axes=axes: EnvelopeLine(
                name=data.get("name"), axes=tuple(axes), description=data.get("description", "")
            ),
        )
        errors += errs
        if line is not None:
            lines.append(line)
    names = [line.name for line in lines]
    for i, name in enumerate(names):
        if name in names[:i]:
            errors.append({"loc": [*loc, i, "name"], "msg": f"line name {name!r} is used twice"})
    if errors:
        raise problems(errors)
    return lines


def requirement_of(row: RequirementSet) -> Requirement:
    return Requirement(
        name=row.name,
        item=row.item,
        lines=tuple(EnvelopeLine.from_dict(d) for d in row.lines),
        source=row.source,
    )


def requirement_hash(requirement: Requirement) -> str:
    return hashlib.sha256(canonical_json(requirement.to_dict())).hexdigest()


def _hash(item: str, name: str, source: str, lines: Sequence[EnvelopeLine]) -> str:
    return requirement_hash(Requirement(name=name, item=item, lines=tuple(lines), source=source))


def list_sets(
    *, session: Session, project_id: uuid.UUID, page: PageQuery, item: str | None = None
) -> tuple[list[RequirementSet], int]:
    """One page of the project's requirement sets, oldest first, and their count."""
    where = [RequirementSet.project_id == project_id]
    if item is not None:
        where.append(RequirementSet.item == item)
    stmt = sa.select(RequirementSet).where(*where).order_by(RequirementSet.created_at, RequirementSet.id)
    return paginate(session, stmt, page)


def _flush(session: Session, name: str, item: str) -> None:
    try:
        with session.begin_nested():
            session.flush()
    except IntegrityError:
        raise ProblemError(409, f"the project already has a {item} requirement set named {name!r}") from None


def create(
    *, session: Session, project_id: uuid.UUID, data: schemas.RequirementSetCreate, actor_id: uuid.UUID | None
) -> RequirementSet:
    lines = parse_lines(data.lines)
    row = RequirementSet(
        id=uuid.uuid4(),
        project_id=project_id,
        item=data.item,
        name=data.name,
        description=data.description,
        source=data.source,
        lines=[line.to_dict() for line in lines],
        content_sha256=_hash(data.item, data.name, data.source, lines),
        created_by_id=actor_id,
    )
    session.add(row)
    _flush(session, data.name, data.item)
    return row


def update(*, session: Session, row: RequirementSet, data: schemas.RequirementSetUpdate) -> RequirementSet:
    if data.lines is not None:
        row.lines = [line.to_dict() for line in parse_lines(data.lines)]
    for key in ("name", "description", "source"):
        value = getattr(data, key)
        if value is not None:
            setattr(row, key, value)
    row.content_sha256 = requirement_hash(requirement_of(row))
    _flush(session, row.name, row.item)
    return row


def _summary(lines: Sequence[EnvelopeLine]) -> list[schemas.LineSummary]:
    return [
        schemas.LineSummary(
            name=line.name,
            axes=list(line.axis_names),
            quantities={a.axis: a.quantity.describe() for a in line.axes},
            band_hz={a.axis: [a.f_min_hz, a.f_max_hz] for a in line.axes},
            continuous={a.axis: a.is_continuous() for a in line.axes},
        )
        for line in lines
    ]


def read(row: RequirementSet) -> schemas.RequirementSetRead:
    lines = [EnvelopeLine.from_dict(d) for d in row.lines]
    return schemas.RequirementSetRead(
        id=row.id,
        project_id=row.project_id,
        item=row.item,  # type: ignore[arg-type]
        name=row.name,
        description=row.description,
        source=row.source,
        lines=row.lines,
        summary=_summary(lines),
        content_sha256=row.content_sha256,
        created_by_id=row.created_by_id,
        created_at=row.created_at,
        updated_at=row.updated_at,
    )


# --- evaluation for the editor ---------------------------------------------------------------------------


def _json(values: Any) -> list[float | None]:
    return [float(v) if math.isfinite(float(v)) else None for v in np.asarray(values, dtype=np.float64)]


def _grid(spec: schemas.GridSpec, lines: Sequence[EnvelopeLine], where: str) -> np.ndarray:
    lo = spec.f_min_hz if spec.f_min_hz is not None else min(a.f_min_hz for line in lines for a in line.axes)
    hi = spec.f_max_hz if spec.f_max_hz is not None else max(a.f_max_hz for line in lines for a in line.axes)
    if not lo < hi:
        raise problem_at([where, "f_max_hz"], f"f_max_hz={hi:g} must be above f_min_hz={lo:g}")
    if spec.delta_f_hz is not None:
        k0 = math.ceil(lo / spec.delta_f_hz - 1e-9)
        k1 = math.floor(hi / spec.delta_f_hz + 1e-9)
        if k1 - k0 + 1 > MAX_GRID_POINTS or k1 < k0:
            raise problem_at(
                [where, "delta_f_hz"], f"{max(k1 - k0 + 1, 0)} bins: between 1 and {MAX_GRID_POINTS}"
            )
        return np.arange(k0, k1 + 1, dtype=np.float64) * spec.delta_f_hz
    if spec.scale == "log":
        if lo <= 0.0:
            lo = hi * 1e-4
        return np.geomspace(lo, hi, spec.n_points)
    return np.linspace(lo, hi, spec.n_points)


def evaluate(
    lines: Sequence[EnvelopeLine], spec: schemas.GridSpec, *, where: str = "query"
) -> schemas.EnvelopeEvaluation:
    """Each line's envelope per axis on the grid (null outside the band), its vertices and its joins."""
    freq = _grid(spec, lines, where)
    out = []
    for line in lines:
        axes = []
        for env in line.axes:
            vf, vl = env.vertices()
            axes.append(
                schemas.AxisEnvelopeRead(
                    axis=env.axis,
                    quantity=env.quantity.to_dict(),
                    description=env.describe(),
                    unit=env.quantity.display_unit,
                    band_hz=[env.f_min_hz, env.f_max_hz],
                    freq_hz=[float(f) for f in freq],
                    limit=_json(env.evaluate(freq)),
                    vertices_freq_hz=_json(vf),
                    vertices_limit=_json(vl),
                    joins=[
                        schemas.JoinRead(
                            freq_hz=j.freq_hz,
                            gap_hz=j.gap_hz,
                            left_limit=j.left_limit,
                            right_limit=j.right_limit,
                            relative_jump=j.relative_jump,
                            owner=j.owner,
                        )
                        for j in env.joins()
                    ],
                    continuous=env.is_continuous(),
                )
            )
        out.append(schemas.LineEnvelopeRead(name=line.name, description=line.description, axes=axes))
    return schemas.EnvelopeEvaluation(lines=out)
