"""Disturbance models and versions: creating, finding, validating, hashing and evaluating them.

The science does the numbers (:mod:`dmhub.science.representations`); this module validates the dicts a
caller sends (naming the offending field in a 422), stores their normalised form, numbers the versions,
records provenance and turns evaluations into JSON-ready results.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sqlalchemy as sa
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from dmhub.analyses.dependencies import visible_analysis
from dmhub.analyses.inputs import software_version as analyses_software_version
from dmhub.core.errors import ProblemError
from dmhub.core.paging import PageQuery, paginate
from dmhub.disturbance_models import schemas
from dmhub.disturbance_models.document_fields import REPRESENTATION_FIELDS
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.equipment.models import Equipment
from dmhub.science.representations import (
    FIELD_DESCRIPTIONS,
    ContinuousSpectrum,
    EvaluatedLines,
    EvaluatedSpectrum,
    Representation,
    SpeedSpectrum,
    VariationRecord,
    representation_from_dict,
    representation_kinds,
)
from dmhub.science.units import rpm_to_rad_s

DOCUMENT_SCHEMA = "dmhub.disturbance-model/1"
#: Kinds whose evaluation needs a speed, and what to call them in a message.
SPEED_DEPENDENT_KINDS: dict[str, str] = {
    "harmonic_model": "harmonic model",
    "speed_spectrum": "speed spectrum (a spectrum per measured speed)",
}
#: Largest frequency grid an evaluation may ask for.
MAX_GRID_POINTS = 200_001
#: Largest time series (samples over all axes) an evaluation may return.
MAX_SERIES_SAMPLES = 2_000_000


# --- errors ----------------------------------------------------------------------------------------------


def problem_at(loc: Sequence[str | int], msg: str, *, status: int = 422) -> ProblemError:
    """One field error: ``{"loc": loc, "msg": msg}``, the detail naming the field."""
    where = ".".join(str(p) for p in loc)
    return ProblemError(status, f"{where}: {msg}", errors=[{"loc": list(loc), "msg": msg}])


def problems(items: list[dict[str, Any]]) -> ProblemError:
    fields = ", ".join(".".join(str(p) for p in i["loc"]) for i in items)
    return ProblemError(
        422, f"invalid field{'s' if len(items) > 1 else ''} {fields}: {items[0]['msg']}", errors=items
    )


# "c=-1.0 must be > 0", "freq_hz must be …", "amplitude has 1 values …" name a field; "axis 'Fy': …" is
# a context prefix, not the field.
_LEADING_NAME = re.compile(
    r"^([a-z_][a-z0-9_]*)(?:=| (?:must|has|have|is|are|applies|apply|belong|belongs|does|needs|need)\b)"
)


def field_of(message: str, data: Mapping[str, Any], known: Sequence[str] = ()) -> str | None:
    """The field a science ``ValueError`` names: its message starts with the field's name
    (``"freq_hz must be strictly increasing"``, ``"amplitude_meaning='peak' is not one of …"``)."""
    match = _LEADING_NAME.match(message)
    if match is None:
        return None
    name = match.group(1)
    if name in data or name in known:
        return name
    return None


# --- canonical JSON and hashes ---------------------------------------------------------------------------


def canonical_json(value: Any) -> bytes:
    """Sorted keys, no spaces, UTF-8, no NaN: the same content always gives the same bytes."""
    return json.dumps(
        value, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False
    ).encode("utf-8")


def content_hash(
    conditions: Mapping[str, Any],
    representations: Sequence[Mapping[str, Any]],
    variation: Any,
    cross_spectra: Mapping[str, Any] | None = None,
) -> str:
    """SHA-256 of the delivered content of a version: schema, conditions of use, representations,
    variation record and, when there is one, the cross-spectral matrix (not the provenance, which says
    where the content came from, nor ids and dates), so an exported and re-imported version hashes the
    same. Without a matrix the key is absent, so the hashes of versions without one are unchanged."""
    payload: dict[str, Any] = {
        "schema": DOCUMENT_SCHEMA,
        "conditions": dict(conditions),
        "representations": list(representations),
        "variation": variation,
    }
    if cross_spectra is not None:
        payload["cross_spectra"] = dict(cross_spectra)
    return hashlib.sha256(canonical_json(payload)).hexdigest()


def parse_cross_spectra(
    raw: Mapping[str, Any] | None, reps: Sequence[Representation], loc: Sequence[str | int]
) -> dict[str, Any] | None:
    """A cross-spectral matrix given with a version (import): readable, on channels that are axes of the
    version with their units, Hermitian per bin, and its diagonal the axes' PSDs where they are continuous
    PSD spectra on the same grid (relative 1e-9). Returned as given (a round trip is bit-exact)."""
    if raw is None:
        return None
    from dmhub.science.cross_spectra import CrossSpectralMatrix

    try:
        matrix = CrossSpectralMatrix.from_dict(dict(raw))
    except KeyError as exc:
        name = str(exc.args[0]) if exc.args else "?"
        raise problem_at([*loc, name], f"{name} is required in a cross-spectral matrix") from None
    except (ValueError, TypeError) as exc:
        raise problem_at(list(loc), str(exc)) from None
    known = set(matrix.to_dict())
    unknown = sorted(set(raw) - known)
    if unknown:
        raise problem_at([*loc, unknown[0]], f"{unknown[0]} is not a field of a cross-spectral matrix")
    by_axis = {r.axis: r for r in reps}
    for i, (axis, unit) in enumerate(zip(matrix.channels, matrix.units, strict=True)):
        rep = by_axis.get(axis)
        if rep is None:
            raise problem_at(
                [*loc, "channels", i], f"{axis!r} is not an axis of the version ({', '.join(by_axis)})"
            )
        if getattr(rep, "unit", unit) != unit:
            raise problem_at([*loc, "units", i], f"axis {axis} is in {rep.unit!r}, the matrix says {unit!r}")
    csd = matrix.csd
    if not np.all(np.isfinite(csd.real)) or not np.all(np.isfinite(csd.imag)):
        raise problem_at([*loc, "real"], "the matrix must be finite")
    scale = max(float(np.max(np.abs(csd))) if csd.size else 0.0, 1e-300)
    if float(np.max(np.abs(csd - np.conj(np.swapaxes(csd, 1, 2))))) > 1e-12 * scale:
        raise problem_at([*loc, "imag"], "the matrix is not Hermitian (S_ji = conj(S_ij)) in every bin")
    for i, axis in enumerate(matrix.channels):
        rep = by_axis[axis]
        if isinstance(rep, ContinuousSpectrum) and rep.form == "psd" and rep.freq_hz == tuple(matrix.freq_hz):
            values = np.asarray(rep.values, dtype=np.float64)
            if not np.allclose(
                matrix.psd[i], values, rtol=1e-9, atol=1e-12 * float(np.max(values, initial=0))
            ):
                raise problem_at(
                    [*loc, "real"],
                    f"the diagonal of {axis} is not the axis's PSD (it must be its auto spectrum)",
                )
    return dict(raw)


def cross_spectra_summary(raw: Mapping[str, Any] | None) -> schemas.CrossSpectraSummary | None:
    if raw is None:
        return None
    freq = list(raw.get("freq_hz") or [])
    return schemas.CrossSpectraSummary(
        channels=list(raw["channels"]),
        units=list(raw["units"]),
        n_freq=len(freq),
        f_min_hz=float(freq[0]) if freq else 0.0,
        f_max_hz=float(freq[-1]) if freq else 0.0,
        df_hz=float(raw["df_hz"]),
        rule=str(raw.get("rule", "")),
        n_averaged=int(raw.get("n_averaged", 0)),
    )


# --- representations -------------------------------------------------------------------------------------


def known_kinds() -> tuple[str, ...]:
    """Every representation kind the science rebuilds: the §6.3 kinds and the dynamics models of §6.3.3
    (the registry's explicit list)."""
    return representation_kinds()


def _documented_fields(kind: str) -> set[str]:
    documented = REPRESENTATION_FIELDS.get(kind) or FIELD_DESCRIPTIONS.get(kind, {})
    return set(documented) | {"kind", "version"}


def parse_representation(
    data: Any, loc: Sequence[str | int]
) -> tuple[Representation | None, list[dict[str, Any]]]:
    """One science dict → representation, or the field errors (loc ``[*loc, field]``). Keys the kind does
    not have (usually typos of optional fields) are refused rather than dropped."""
    if not isinstance(data, Mapping):
        return None, [{"loc": list(loc), "msg": "a representation must be an object with a kind"}]
    kind = data.get("kind")
    kinds = known_kinds()
    if kind not in kinds:
        return None, [{"loc": [*loc, "kind"], "msg": f"kind={kind!r} is not one of {', '.join(kinds)}"}]
    try:
        rep = representation_from_dict(data)
    except KeyError as exc:
        name = str(exc.args[0]) if exc.args else "?"
        return None, [{"loc": [*loc, name], "msg": f"{name} is required for a {kind} representation"}]
    except (ValueError, TypeError) as exc:
        message = str(exc)
        field = field_of(message, data, tuple(_documented_fields(str(kind))))
        return None, [{"loc": [*loc, field] if field else list(loc), "msg": message}]
    normalised = rep.to_dict()
    unknown = sorted(set(data) - set(normalised))
    if unknown:
        return None, [
            {"loc": [*loc, name], "msg": f"{name} is not a field of a {kind} representation"}
            for name in unknown
        ]
    given_unit = data.get("coefficient_unit")
    if given_unit is not None and given_unit != normalised.get("coefficient_unit"):
        return None, [
            {
                "loc": [*loc, "coefficient_unit"],
                "msg": f"coefficient_unit={given_unit!r} does not follow from unit and speed_unit "
                f"(it is {normalised.get('coefficient_unit')!r}); leave it out or correct it",
            }
        ]
    return rep, []


def parse_representations(
    raw: Sequence[Any], loc: Sequence[str | int] = ("body", "representations")
) -> list[Representation]:
    """Validate every dict (all errors at once, each naming its field) and check the axes are unique."""
    errors: list[dict[str, Any]] = []
    reps: list[Representation] = []
    seen: dict[str, int] = {}
    for i, data in enumerate(raw):
        rep, errs = parse_representation(data, [*loc, i])
        errors.extend(errs)
        if rep is None:
            continue
        if rep.axis in seen:
            errors.append(
                {
                    "loc": [*loc, i, "axis"],
                    "msg": f"axis {rep.axis!r} is given twice (also representations[{seen[rep.axis]}]): "
                    "a version has one representation per axis",
                }
            )
        seen.setdefault(rep.axis, i)
        reps.append(rep)
    if errors:
        raise problems(errors)
    return reps


def stored(reps: Sequence[Representation]) -> list[dict[str, Any]]:
    return [rep.to_dict() for rep in reps]


def representations_of(version: ModelVersion) -> list[Representation]:
    return [representation_from_dict(d) for d in version.representations]


def parse_variation(raw: Mapping[str, Any] | None, loc: Sequence[str | int]) -> dict[str, Any] | None:
    if raw is None:
        return None
    try:
        record = VariationRecord.from_dict(raw)
    except KeyError as exc:
        name = str(exc.args[0]) if exc.args else "?"
        raise problem_at([*loc, name], f"{name} is required in a variation record") from None
    except (ValueError, TypeError) as exc:
        raise problem_at(list(loc), str(exc)) from None
    unknown = sorted(set(raw) - set(record.to_dict()))
    if unknown:
        raise problem_at([*loc, unknown[0]], f"{unknown[0]} is not a field of a variation record")
    return {"record": record.to_dict()}


# --- models ----------------------------------------------------------------------------------------------


def get_model(*, session: Session, model_id: uuid.UUID) -> DisturbanceModel | None:
    return session.get(DisturbanceModel, model_id)


def list_models(
    *,
    session: Session,
    project_id: uuid.UUID,
    organisation_id: uuid.UUID | None,
    filters: schemas.ModelFilters,
) -> tuple[list[DisturbanceModel], int]:
    """One page of the project's models, oldest first, that match every given filter, and their count."""
    where: list[sa.ColumnElement[bool]] = [DisturbanceModel.project_id == project_id]
    if organisation_id is not None:
        where.append(DisturbanceModel.organisation_id == organisation_id)
    if filters.equipment_id is not None:
        where.append(DisturbanceModel.equipment_id == filters.equipment_id)
    if filters.requirement_item is not None:
        where.append(DisturbanceModel.item == filters.requirement_item)
    if filters.state is not None:
        where.append(
            sa.exists().where(
                ModelVersion.model_id == DisturbanceModel.id, ModelVersion.state == filters.state
            )
        )
    if filters.updated_since is not None:
        since = filters.updated_since
        where.append(
            sa.or_(
                DisturbanceModel.updated_at >= since,
                sa.exists().where(
                    ModelVersion.model_id == DisturbanceModel.id,
                    sa.or_(ModelVersion.created_at >= since, ModelVersion.state_changed_at >= since),
                ),
            )
        )
    stmt = (
        sa.select(DisturbanceModel).where(*where).order_by(DisturbanceModel.created_at, DisturbanceModel.id)
    )
    return paginate(session, stmt, PageQuery(limit=filters.limit, offset=filters.offset))


def _flush_unique(session: Session, what: str) -> None:
    try:
        with session.begin_nested():
            session.flush()
    except IntegrityError:
        raise ProblemError(409, what) from None


def create_model(
    *, session: Session, equipment: Equipment, data: schemas.ModelCreate, actor_id: uuid.UUID | None
) -> DisturbanceModel:
    model = DisturbanceModel(
        id=uuid.uuid4(),
        project_id=equipment.project_id,
        equipment_id=equipment.id,
        organisation_id=equipment.organisation_id,
        item=data.item,
        name=data.name,
        description=data.description,
        created_by_id=actor_id,
    )
    session.add(model)
    _flush_unique(
        session, f"equipment {equipment.name!r} already has a {data.item} model named {data.name!r}"
    )
    return model


def update_model(*, session: Session, model: DisturbanceModel, data: schemas.ModelUpdate) -> DisturbanceModel:
    if data.name is not None:
        model.name = data.name
    if data.description is not None:
        model.description = data.description
    _flush_unique(session, f"this equipment already has a {model.item} model named {model.name!r}")
    return model


def version_counts(
    session: Session, model_ids: Sequence[uuid.UUID]
) -> dict[uuid.UUID, tuple[int, int | None]]:
    if not model_ids:
        return {}
    rows = session.execute(
        sa.select(ModelVersion.model_id, sa.func.count(), sa.func.max(ModelVersion.number))
        .where(ModelVersion.model_id.in_(list(model_ids)))
        .group_by(ModelVersion.model_id)
    ).all()
    return {row[0]: (int(row[1]), row[2]) for row in rows}


def version_states(
    session: Session, model_ids: Sequence[uuid.UUID]
) -> dict[uuid.UUID, tuple[str | None, int | None]]:
    """Per model: the state of its newest version and the number of its approved version (if any)."""
    if not model_ids:
        return {}
    ids = list(model_ids)
    newest = (
        sa.select(ModelVersion.model_id, sa.func.max(ModelVersion.number).label("n"))
        .where(ModelVersion.model_id.in_(ids))
        .group_by(ModelVersion.model_id)
        .subquery()
    )
    latest = {
        row[0]: row[1]
        for row in session.execute(
            sa.select(ModelVersion.model_id, ModelVersion.state).join(
                newest, sa.and_(ModelVersion.model_id == newest.c.model_id, ModelVersion.number == newest.c.n)
            )
        )
    }
    approved = {
        row[0]: row[1]
        for row in session.execute(
            sa.select(ModelVersion.model_id, sa.func.max(ModelVersion.number))
            .where(ModelVersion.model_id.in_(ids), ModelVersion.state == "approved")
            .group_by(ModelVersion.model_id)
        )
    }
    return {i: (latest.get(i), approved.get(i)) for i in ids}


def model_read(
    model: DisturbanceModel,
    counts: tuple[int, int | None] = (0, None),
    states: tuple[str | None, int | None] = (None, None),
) -> schemas.ModelRead:
    return schemas.ModelRead(
        id=model.id,
        project_id=model.project_id,
        equipment_id=model.equipment_id,
        organisation_id=model.organisation_id,
        item=model.item,  # type: ignore[arg-type]
        name=model.name,
        description=model.description,
        created_by_id=model.created_by_id,
        created_at=model.created_at,
        updated_at=model.updated_at,
        n_versions=counts[0],
        latest_version=counts[1],
        latest_state=states[0],
        approved_version_number=states[1],
    )


# --- versions --------------------------------------------------------------------------------------------


def list_versions(*, session: Session, model: DisturbanceModel) -> Sequence[ModelVersion]:
    return session.scalars(
        sa.select(ModelVersion).where(ModelVersion.model_id == model.id).order_by(ModelVersion.number)
    ).all()


def software_version() -> str:
    return analyses_software_version()


@dataclass(frozen=True)
class NewVersion:
    """What a new version holds, however it was made (by hand, from analyses, imported)."""

    representations: list[dict[str, Any]]
    conditions: dict[str, Any]
    variation: dict[str, Any] | None
    provenance: dict[str, Any]
    notes: str = ""
    cross_spectra: dict[str, Any] | None = None


def create_version(
    *, session: Session, model: DisturbanceModel, new: NewVersion, actor_id: uuid.UUID | None
) -> ModelVersion:
    """The next version of ``model``, as a draft, with its content hash."""
    last = session.scalar(
        sa.select(sa.func.max(ModelVersion.number)).where(ModelVersion.model_id == model.id)
    )
    version = ModelVersion(
        id=uuid.uuid4(),
        model_id=model.id,
        number=int(last or 0) + 1,
        state="draft",
        conditions=new.conditions,
        representations=new.representations,
        variation=new.variation,
        provenance=new.provenance,
        notes=new.notes,
        cross_spectra=new.cross_spectra,
        software_version=software_version(),
        content_sha256=content_hash(new.conditions, new.representations, new.variation, new.cross_spectra),
        created_by_id=actor_id,
    )
    session.add(version)
    _flush_unique(
        session,
        f"version {version.number} of model {model.name!r} was created by another request at the same time; "
        "send the request again",
    )
    return version


def version_summary(version: ModelVersion, allowed_actions: Sequence[str] = ()) -> schemas.VersionSummary:
    """``allowed_actions``: the review transitions the caller may apply (the router computes them from the
    caller's permissions, :func:`dmhub.disturbance_models.lifecycle.allowed_actions`)."""
    return schemas.VersionSummary(
        id=version.id,
        model_id=version.model_id,
        number=version.number,
        state=version.state,
        state_changed_at=version.state_changed_at,
        allowed_actions=list(allowed_actions),
        axes=[str(d.get("axis")) for d in version.representations],
        kinds=[str(d.get("kind")) for d in version.representations],
        content_sha256=version.content_sha256,
        created_by_id=version.created_by_id,
        created_at=version.created_at,
    )


def version_read(version: ModelVersion, allowed_actions: Sequence[str] = ()) -> schemas.VersionRead:
    return schemas.VersionRead(
        **version_summary(version, allowed_actions).model_dump(),
        conditions=schemas.Conditions.model_validate(version.conditions),
        representations=version.representations,
        variation=version.variation,
        provenance=version.provenance,
        notes=version.notes,
        software_version=version.software_version,
        cross_spectra=cross_spectra_summary(version.cross_spectra),
    )


def analysis_sources(
    session: Session, access: Any, analysis_ids: Sequence[uuid.UUID], loc: Sequence[str | int]
) -> list[dict[str, Any]]:
    """Provenance entries of analyses the caller may see (their result hash and the recordings they
    read); 422 naming the entry for one that is not visible."""
    sources: list[dict[str, Any]] = []
    seen: set[str] = set()
    for i, analysis_id in enumerate(analysis_ids):
        analysis = visible_analysis(session, analysis_id, access)
        if analysis is None:
            raise problem_at([*loc, i], f"there is no analysis {analysis_id} in this project")
        for entry in (
            {
                "kind": "analysis",
                "id": str(analysis.id),
                "sha256": analysis.result_sha256,
                "analysis_kind": analysis.kind,
            },
            *({**i_ref, "via": str(analysis.id)} for i_ref in analysis.inputs),
        ):
            key = f"{entry['kind']}:{entry['id']}"
            if key not in seen:
                seen.add(key)
                sources.append(dict(entry))
    return sources


# --- evaluation ------------------------------------------------------------------------------------------


def _json_list(values: Any) -> list[float | None]:
    return [float(v) if math.isfinite(float(v)) else None for v in np.asarray(values, dtype=np.float64)]


def _select(reps: Sequence[Representation], axes: Sequence[str] | None) -> list[Representation]:
    if not axes:
        return list(reps)
    have = {r.axis: r for r in reps}
    unknown = [a for a in axes if a not in have]
    if unknown:
        raise problem_at(
            ["query", "axis"], f"unknown axis {', '.join(unknown)}; this version has {', '.join(have)}"
        )
    return [have[a] for a in axes]


def speed_spectrum_of(version: ModelVersion, axis: str | None) -> SpeedSpectrum:
    """The speed spectrum of ``axis`` (default the version's first); 422 naming ``query.axis`` when there
    is none."""
    reps = representations_of(version)
    found = [r for r in reps if isinstance(r, SpeedSpectrum)]
    if axis is None:
        if not found:
            raise problem_at(
                ["query", "axis"],
                f"this version has no speed spectrum (its axes are {', '.join(f'{r.axis} ({r.kind})' for r in reps)})",
            )
        return found[0]
    for r in reps:
        if r.axis == axis:
            if isinstance(r, SpeedSpectrum):
                return r
            raise problem_at(
                ["query", "axis"], f"axis {axis} is a {r.kind}, not a speed spectrum (one spectrum per speed)"
            )
    raise problem_at(
        ["query", "axis"], f"unknown axis {axis}; this version has {', '.join(r.axis for r in reps)}"
    )


def _speed_rad_s(reps: Sequence[Representation], speed_rpm: float | None) -> float | None:
    if speed_rpm is None:
        needing = [r for r in reps if r.kind in SPEED_DEPENDENT_KINDS]
        if needing:
            what = " / ".join(dict.fromkeys(SPEED_DEPENDENT_KINDS[r.kind] for r in needing))
            raise problem_at(
                ["query", "speed_rpm"],
                f"axis {', '.join(r.axis for r in needing)} is a speed-dependent {what}: give speed_rpm, the "
                "wheel speed to evaluate it at",
            )
        return None
    if not math.isfinite(speed_rpm):
        raise problem_at(["query", "speed_rpm"], "speed_rpm must be finite")
    return rpm_to_rad_s(abs(speed_rpm))


def _science_loc(message: str) -> list[str]:
    for needle, name in (
        ("speed", "speed_rpm"),
        ("phase_seed", "phase_seed"),
        ("phases", "phase_seed"),
        ("Nyquist", "fs_hz"),
        ("delta_f_hz", "delta_f_hz"),
        ("duration_s", "duration_s"),
    ):
        if needle in message:
            return ["query", name]
    return ["query", "quantity"]


def grid(f_min_hz: float, f_max_hz: float, delta_f_hz: float) -> np.ndarray:
    """Bins ``k·Δf`` in ``[f_min, f_max]`` (the grid of a Welch estimate with that resolution)."""
    k0 = math.ceil(f_min_hz / delta_f_hz - 1e-9)
    k1 = math.floor(f_max_hz / delta_f_hz + 1e-9)
    if k1 < k0:
        raise problem_at(
            ["query", "f_max_hz"], f"no bin k·{delta_f_hz:g} Hz lies in [{f_min_hz:g}, {f_max_hz:g}] Hz"
        )
    if k1 - k0 + 1 > MAX_GRID_POINTS:
        raise problem_at(
            ["query", "delta_f_hz"],
            f"{k1 - k0 + 1} bins asked for; at most {MAX_GRID_POINTS}: narrow the band or widen delta_f_hz",
        )
    return np.arange(k0, k1 + 1, dtype=np.float64) * delta_f_hz


def evaluated_axis(result: EvaluatedSpectrum | EvaluatedLines) -> schemas.EvaluatedAxis:
    if isinstance(result, EvaluatedLines):
        return schemas.EvaluatedAxis(
            axis=result.axis,
            unit=result.quantity.unit,
            quantity=result.quantity.to_dict(),
            basis="lines",
            freq_hz=[float(f) for f in result.freq_hz],
            value=_json_list(result.amplitude),
            phase_rad=None if result.phase_rad is None else _json_list(result.phase_rad),
            labels=list(result.labels),
            speed_rad_s=result.speed_rad_s,
            source_kind=result.source_kind,
            conversions=list(result.conversions),
        )
    return schemas.EvaluatedAxis(
        axis=result.axis,
        unit=result.quantity.unit,
        quantity=result.quantity.to_dict(),
        basis="bins",
        freq_hz=[float(f) for f in result.freq_hz],
        value=_json_list(result.value),
        speed_rad_s=result.speed_rad_s,
        source_kind=result.source_kind,
        conversions=list(result.conversions),
    )


def evaluate(
    rep: Representation,
    *,
    quantity: str,
    freq_hz: np.ndarray | None,
    delta_f_hz: float | None,
    f_min_hz: float,
    f_max_hz: float,
    speed_rad_s: float | None,
) -> EvaluatedSpectrum | EvaluatedLines:
    """One representation in ``quantity`` (raises ``ValueError`` where it is not defined)."""
    if quantity in ("line_0p", "line_rms"):
        lines = rep.to_lines(quantity=quantity, speed_rad_s=speed_rad_s, f_max_hz=f_max_hz)  # type: ignore[arg-type]
        keep = (lines.freq_hz >= f_min_hz) & (lines.freq_hz <= f_max_hz)
        if np.all(keep):
            return lines
        return EvaluatedLines(
            axis=lines.axis,
            quantity=lines.quantity,
            freq_hz=lines.freq_hz[keep],
            amplitude=lines.amplitude[keep],
            phase_rad=None if lines.phase_rad is None else lines.phase_rad[keep],
            amplitude_meaning=lines.amplitude_meaning,
            labels=tuple(label for label, k in zip(lines.labels, keep, strict=True) if k)
            if lines.labels
            else (),
            dc_value=lines.dc_value,
            speed_rad_s=lines.speed_rad_s,
            source_kind=lines.source_kind,
            conversions=lines.conversions,
        )
    return rep.to_spectrum(
        quantity=quantity,  # type: ignore[arg-type]
        freq_hz=freq_hz,
        delta_f_hz=delta_f_hz if quantity == "narrowband_rms" else None,
        speed_rad_s=speed_rad_s,
    )


def evaluate_spectrum(
    version: ModelVersion,
    *,
    quantity: str,
    f_min_hz: float,
    f_max_hz: float,
    delta_f_hz: float,
    speed_rpm: float | None,
    axes: Sequence[str] | None,
) -> schemas.SpectrumEvaluation:
    if not f_min_hz < f_max_hz:
        raise problem_at(["query", "f_min_hz"], f"f_min_hz={f_min_hz:g} must be below f_max_hz={f_max_hz:g}")
    reps = _select(representations_of(version), axes)
    speed = _speed_rad_s(reps, speed_rpm)
    bins = None if quantity.startswith("line_") else grid(f_min_hz, f_max_hz, delta_f_hz)
    out = []
    for rep in reps:
        try:
            result = evaluate(
                rep,
                quantity=quantity,
                freq_hz=bins,
                delta_f_hz=delta_f_hz,
                f_min_hz=f_min_hz,
                f_max_hz=f_max_hz,
                speed_rad_s=speed,
            )
        except ValueError as exc:
            raise problem_at(_science_loc(str(exc)), f"axis {rep.axis} ({rep.kind}): {exc}") from None
        out.append(evaluated_axis(result))
    return schemas.SpectrumEvaluation(version_id=version.id, quantity=quantity, speed_rpm=speed_rpm, axes=out)


def evaluate_time_series(
    version: ModelVersion,
    *,
    fs_hz: float,
    duration_s: float,
    phase_seed: int | None,
    speed_rpm: float | None,
    axes: Sequence[str] | None,
) -> schemas.TimeSeriesEvaluation:
    reps = _select(representations_of(version), axes)
    n = round(fs_hz * duration_s)
    if n < 1:
        raise problem_at(["query", "duration_s"], f"duration_s={duration_s:g} is shorter than one sample")
    if n * len(reps) > MAX_SERIES_SAMPLES:
        raise problem_at(
            ["query", "duration_s"],
            f"{n} samples × {len(reps)} axes is more than {MAX_SERIES_SAMPLES}: shorten the record or ask "
            "for fewer axes",
        )
    speed = _speed_rad_s(reps, speed_rpm)
    out = []
    for i, rep in enumerate(reps):
        seed = None if phase_seed is None else phase_seed + i
        try:
            ts = rep.to_time_series(fs_hz=fs_hz, duration_s=duration_s, phase_seed=seed, speed_rad_s=speed)
        except ValueError as exc:
            raise problem_at(_science_loc(str(exc)), f"axis {rep.axis} ({rep.kind}): {exc}") from None
        out.append(
            schemas.TimeSeriesAxis(
                axis=ts.axis,
                unit=ts.unit,
                fs_hz=ts.fs_hz,
                t0_s=ts.t0_s,
                n_samples=int(ts.data.size),
                data=[float(v) for v in ts.data],
                phase_source=ts.phase_source,
                phase_seed=ts.phase_seed,
                phase_rad=None if ts.phase_rad is None else [float(v) for v in ts.phase_rad],
                speed_rad_s=ts.speed_rad_s,
                source_kind=ts.source_kind,
                note=ts.note,
            )
        )
    return schemas.TimeSeriesEvaluation(
        version_id=version.id,
        fs_hz=fs_hz,
        duration_s=duration_s,
        speed_rpm=speed_rpm,
        phase_seed=phase_seed,
        axes=out,
    )
