"""Description documents of model versions (§9.1 B): reading, the template, the previous version's copy,
saving, and the field list of the electronic data.

The field list
==============

§9.1 ④ asks the document to define "every number in the electronic data" with its unit. The electronic
data of a version is its ``dmhub.disturbance-model/1`` JSON document
(:mod:`dmhub.disturbance_models.document`); its delivered content is ``conditions``, ``representations``
and ``variation``. :func:`electronic_fields` names each field of that content once:

* ``conditions.<field>`` — the conditions of use (:class:`dmhub.disturbance_models.schemas.Conditions`);
* ``representations[].kind`` and ``representations[].version`` — common to every axis;
* ``representations[<kind>].<field>`` — each field of each representation kind present in the version
  (:data:`~dmhub.disturbance_models.representation_bodies.REPRESENTATION_FIELDS`, the science's ``FIELD_DESCRIPTIONS``
  for dynamics models, else the keys of the stored dict), once per kind whatever the number of axes;
* ``variation.record.<field>`` and ``variation.inputs`` — when the version records how unit/run
  variation was covered.

Each comes with the schema's definition and a unit where the schema knows it: from the representation
itself (``N`` or ``N m``, the amplitude's meaning, a PSD's unit², the harmonic coefficient's unit), from
the unit the description gives in brackets, or from the field's name (``_hz``, ``_rad``, ``_rpm`` …);
``—`` for text and enumerations, ``1`` for pure numbers. When the axes of one kind differ (forces in N,
torques in N m) the unit says which is which: ``N (Fx, Fy, Fz); N m (Mx, My, Mz)``. What the schema
cannot know is left blank for the supplier.

Reading before the first save
=============================

A version without a stored document answers — without storing anything — the document of the newest
earlier version of the same model that has one (its fields re-aligned to this version's electronic
data), else the template: each section holds guidance as an HTML comment and the directives that fill in
the model's tables and figures (:mod:`dmhub.model_documents.render`).
"""

from __future__ import annotations

import re
import uuid
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.disturbance_models import document
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.disturbance_models.representation_bodies import REPRESENTATION_FIELDS
from dmhub.disturbance_models.schemas import Conditions
from dmhub.equipment.models import Equipment
from dmhub.model_documents.models import ModelDocument
from dmhub.model_documents.schemas import DocumentWrite
from dmhub.science.dynamics.representations import FIELD_DESCRIPTIONS

SECTIONS: tuple[str, ...] = ("overview", "requirements", "representation", "usage")
SECTION_TITLES: dict[str, str] = {
    "overview": "① Device overview",
    "requirements": "② Requirement items answered",
    "representation": "③ Representation per item",
    "usage": "④ How to use the model",
}
NO_UNIT = "—"  # text, enumerations, lists of labels
PURE_NUMBER = "1"  # a dimensionless number

ITEM_NAMES: dict[str, str] = {
    "disturbance_vibration": "disturbance vibration",
    "ripple": "ripple",
    "torque_variation": "torque variation",
    "imbalance": "imbalance",
    "loss_torque": "loss torque",
    "other": "other",
}

KIND_NAMES: dict[str, str] = {
    "line_spectrum": "line spectrum",
    "continuous_spectrum": "continuous spectrum",
    "sine_series": "sine series",
    "fourier_series": "Fourier series",
    "ideal_waveform": "ideal waveform",
    "measured_waveform": "measured waveform",
    "statistics": "statistics",
    "harmonic_model": "harmonic model (speed-dependent)",
    "speed_spectrum": "spectrum per speed (speed-dependent)",
    "wheel_analytical_model": "wheel analytical model (dynamics)",
    "isolated_gyro_lines": "isolated gyro lines (dynamics)",
    "cryocooler_opposed_pair": "cryocooler opposed pair (dynamics)",
    "stepper_drive": "stepper drive (dynamics)",
}


# --- the field list of the electronic data ---------------------------------------------------------------


@dataclass(frozen=True)
class FieldSpec:
    """One field of the electronic data: its name and what the schema says of it ('' = unknown)."""

    name: str
    definition: str
    unit: str

    def as_dict(self) -> dict[str, str]:
        return {"name": self.name, "definition": self.definition, "unit": self.unit}


CONDITION_DEFINITIONS: dict[str, tuple[str, str]] = {
    "speed_min_rad_s": (
        "lowest speed the model covers, SI (derived from speed_min_rpm; null: not stated)",
        "rad/s",
    ),
    "speed_max_rad_s": (
        "highest speed the model covers, SI (derived from speed_max_rpm; null: not stated)",
        "rad/s",
    ),
    "speed_min_rpm": ("lowest speed the model covers (null: not stated)", "rpm"),
    "speed_max_rpm": ("highest speed the model covers (null: not stated)", "rpm"),
    "mode": ("operating mode the model is valid in (constant speed, slew, …)", NO_UNIT),
    "temperature_min_c": ("lowest temperature the model covers (null: not stated)", "°C"),
    "temperature_max_c": ("highest temperature the model covers (null: not stated)", "°C"),
    "notes": ("further conditions of use, free text", NO_UNIT),
    "units": ("the unit of each condition field (derived)", NO_UNIT),
}

VARIATION_DEFINITIONS: dict[str, tuple[str, str]] = {
    "method": (
        "how units/runs were combined: worst-case, margin, mean+k-sigma or rms (table 6.3.5-1)",
        NO_UNIT,
    ),
    "n_inputs": ("number of units/runs combined", PURE_NUMBER),
    "k_sigma": ("k of mean + k·σ (mean+k-sigma only), else null", PURE_NUMBER),
    "factor": ("margin: nominal × factor, else null", PURE_NUMBER),
    "percent": ("margin: nominal + percent %, else null", "%"),
    "nominal": ("margin: what the nominal is (mean, median, worst-case or an input)", NO_UNIT),
    "basis": ("'bins' (per frequency bin on one grid) or 'lines' (per line, matched by frequency)", NO_UNIT),
    "match_tolerance_hz": ("line matching: |Δf| ≤ max(match_tolerance_hz, match_tolerance_rel·f)", "Hz"),
    "match_tolerance_rel": ("line matching: relative frequency tolerance", PURE_NUMBER),
    "missing": ("a line absent from a set: 'skip' or 'zero'", NO_UNIT),
}

COMMON_REPRESENTATION_FIELDS: dict[str, tuple[str, str]] = {
    "kind": ("representation kind of the axis (line_spectrum, continuous_spectrum, …; §6.3)", NO_UNIT),
    "version": ("layout version of the representation object (1)", PURE_NUMBER),
}

# fields whose unit the description does not give, but which are known to be dimensionless or text
_DIMENSIONLESS = frozenset(
    {
        "h",
        "damping_ratio",
        "gear_ratio",
        "time_rate_fraction",
        "n_samples",
        "n_harmonics",
        "record_periods",
        "oversampling",
    }
)
_TEXT = frozenset(
    {
        "axis",
        "unit",
        "amplitude_meaning",
        "labels",
        "variation",
        "form",
        "interpolation",
        "shape",
        "output",
        "sigma_form",
        "spike_exclusion",
        "coefficient_unit",
        "speed_unit",
        "sense",
        "transmitted",
        "method",
        "motor_model",
        "direction",
    }
)
_SUFFIX_UNITS: tuple[tuple[str, str], ...] = (
    ("_rad_s", "rad/s"),
    ("_hz", "Hz"),
    ("_rpm", "rpm"),
    ("_rad", "rad"),
    ("_kg", "kg"),
    ("_s", "s"),
    ("_c", "°C"),
)
_BRACKET = re.compile(r"\[([^\]]+)\]")


def kind_descriptions(kind: str) -> dict[str, str]:
    return dict(REPRESENTATION_FIELDS.get(kind) or FIELD_DESCRIPTIONS.get(kind) or {})


def _squared(unit: str) -> str:
    return f"({unit})²" if " " in unit else f"{unit}²"


def amplitude_unit(unit: str, meaning: Any) -> str:
    """The unit of a line amplitude with its meaning: ``N m 0-p (worst window)``, ``N rms``, ``N 3σ``."""
    if meaning == "rms":
        return f"{unit} rms"
    if meaning == "3sigma":
        return f"{unit} 3σ"
    if meaning == "0-p worst window":
        return f"{unit} 0-p (worst window)"
    return f"{unit} {meaning}".strip()


def _specific_unit(kind: str, name: str, rep: Mapping[str, Any]) -> str | None:
    """Units that follow from the representation's own content (None: no rule here)."""
    unit = str(rep.get("unit") or "")
    if kind == "line_spectrum" and name == "amplitude":
        return amplitude_unit(unit, rep.get("amplitude_meaning"))
    if kind in ("continuous_spectrum", "speed_spectrum") and name == "values":
        form = rep.get("form")
        if form == "psd":
            return f"{_squared(unit)}/Hz"
        df = rep.get("delta_f_hz")
        per = f" per {df:g} Hz" if isinstance(df, (int, float)) else " per Δf"
        return f"{unit} rms{per}" if form == "narrowband_rms" else f"{unit} 0-p{per}"
    if kind in ("continuous_spectrum", "speed_spectrum") and name == "delta_f_hz":
        return "Hz"
    if kind == "sine_series" and name == "amplitude":
        return f"{unit} 0-p"
    if kind == "ideal_waveform" and name == "amplitude":
        shape = rep.get("shape")
        return {"step": unit, "impulse": f"{unit} s", "ramp": f"{unit}/s"}.get(str(shape), unit)
    if name == "coefficient" and rep.get("coefficient_unit"):
        return str(rep["coefficient_unit"])
    if kind == "measured_waveform" and name in ("samples", "max_abs"):
        return unit
    if kind == "statistics" and name in (
        "mean",
        "sigma",
        "three_sigma",
        "rms",
        "time_rate_value",
        "zero_to_peak",
        "peak_to_peak",
    ):
        return unit
    return None


def field_unit(kind: str, name: str, rep: Mapping[str, Any], description: str) -> str:
    """The unit of field ``name`` of one representation dict ('' when the schema does not know it)."""
    specific = _specific_unit(kind, name, rep)
    if specific is not None:
        return specific
    dynamics_units = getattr(document, "DYNAMICS_FIELD_UNITS", {}).get(kind, {})
    if dynamics_units.get(name):
        return str(dynamics_units[name])
    if name in _TEXT:
        return NO_UNIT
    if name in _DIMENSIONLESS:
        return PURE_NUMBER
    value = rep.get(name)
    if isinstance(value, (str, bool)) or (
        isinstance(value, list) and value and all(isinstance(v, str) for v in value)
    ):
        return NO_UNIT
    bracket = _BRACKET.search(description)
    if bracket is not None:
        found = bracket.group(1).strip()
        unit = str(rep.get("unit") or "")
        return re.sub(r"\bunit\b", unit, found) if unit else found
    for suffix, suffix_unit in _SUFFIX_UNITS:
        if name.endswith(suffix):
            return suffix_unit
    return ""


def _merge_units(per_axis: Sequence[tuple[str, str]]) -> str:
    """One unit, or ``N (Fx, Fy, Fz); N m (Mx, My, Mz)`` when the axes differ ('' if none is known)."""
    groups: dict[str, list[str]] = {}
    for axis, unit in per_axis:
        if unit:
            groups.setdefault(unit, []).append(axis)
    if not groups:
        return ""
    if len(groups) == 1:
        return next(iter(groups))
    return "; ".join(f"{unit} ({', '.join(axes)})" for unit, axes in groups.items())


def representation_field_name(kind: str, name: str) -> str:
    return f"representations[{kind}].{name}"


def electronic_fields(version: ModelVersion) -> list[FieldSpec]:
    """Every field of the version's electronic data, with the schema's definition and unit (see the
    module docstring); the order is that of the JSON document."""
    out: list[FieldSpec] = []
    # the exported conditions: the SI speeds (derived), the stored fields, their units (derived)
    for name in ("speed_min_rad_s", "speed_max_rad_s", *Conditions.model_fields, "units"):
        info = Conditions.model_fields.get(name)
        description = info.description if info is not None else None
        definition, unit = CONDITION_DEFINITIONS.get(name, (description or "", ""))
        out.append(FieldSpec(f"conditions.{name}", definition, unit))
    reps = [r for r in version.representations if isinstance(r, Mapping)]
    for name, (definition, unit) in COMMON_REPRESENTATION_FIELDS.items():
        out.append(FieldSpec(f"representations[].{name}", definition, unit))
    kinds: dict[str, list[Mapping[str, Any]]] = {}
    for rep in reps:
        kinds.setdefault(str(rep.get("kind")), []).append(rep)
    for kind, of_kind in kinds.items():
        descriptions = kind_descriptions(kind)
        names = list(descriptions)
        for rep in of_kind:  # fields the stored dicts have but the schema does not describe
            names += [k for k in rep if k not in ("kind", "version") and k not in names]
        for name in names:
            description = descriptions.get(name, "")
            unit = _merge_units(
                [(str(rep.get("axis")), field_unit(kind, name, rep, description)) for rep in of_kind]
            )
            out.append(FieldSpec(representation_field_name(kind, name), description, unit))
    variation = version.variation
    if isinstance(variation, Mapping) and variation:
        record = variation.get("record")
        if isinstance(record, Mapping):
            for name in record:
                definition, unit = VARIATION_DEFINITIONS.get(str(name), ("", ""))
                out.append(FieldSpec(f"variation.record.{name}", definition, unit))
        if "inputs" in variation:
            out.append(
                FieldSpec("variation.inputs", "the units/runs that were combined (analysis, run)", NO_UNIT)
            )
    return out


def field_names(version: ModelVersion) -> list[str]:
    return [f.name for f in electronic_fields(version)]


# --- the template ----------------------------------------------------------------------------------------


def _figure_directive(version: ModelVersion) -> str:
    kinds = {str(r.get("kind")) for r in version.representations}
    binned = {"continuous_spectrum"}
    return "{{figure:spectrum}}" if kinds and kinds <= binned else "{{figure:lines}}"


def template(version: ModelVersion, model: DisturbanceModel, equipment: Equipment) -> dict[str, Any]:
    """The template document of a version: guidance (HTML comments) and directives in each section, the
    field list of the electronic data (:func:`electronic_fields`)."""
    kinds = ", ".join(
        dict.fromkeys(KIND_NAMES.get(str(r.get("kind")), str(r.get("kind"))) for r in version.representations)
    )
    axes = ", ".join(str(r.get("axis")) for r in version.representations)
    device = ", ".join(
        part
        for part in (
            equipment.name,
            equipment.type_designation,
            f"serial {equipment.serial}" if equipment.serial else "",
            f"build {equipment.build}" if equipment.build else "",
        )
        if part
    )
    sections = {
        "overview": (
            "<!-- ① Device overview (§9.1 B ①). Describe the equipment this model is of: what it is and what it\n"
            "does (for a reaction wheel: rotor, motor, bearings, speed range, angular momentum), its type\n"
            "designation, serial number and build standard (EM / QM / FM), mass and mounting interface, and\n"
            f"the unit(s) the data came from. This model is of: {device} ({equipment.kind}).\n"
            "Comments like this one are guidance: they are never shown and do not count as content. -->\n"
        ),
        "requirements": (
            "<!-- ② Requirement items answered (§9.1 B ②). Name the disturbance requirement items this model\n"
            "answers (disturbance vibration, ripple, torque variation, imbalance, loss torque …), the\n"
            "components and the frequency range, and the requirement document or envelope they come from.\n"
            f"This model answers: {ITEM_NAMES.get(model.item, model.item)}; axes {axes}.\n"
            "{{compliance}} below lists the latest compliance checks of this version. -->\n\n"
            "{{compliance}}\n"
        ),
        "representation": (
            "<!-- ③ Representation per item (§9.1 B ③). For each item say which representation is used and\n"
            f"why (here: {kinds}); what the amplitudes mean (0-p in the worst time window, 3σ, rms), how\n"
            "the lines or spectra were obtained and how unit/run variation is covered. For a dynamics model\n"
            "give the mathematical model and the meaning of each parameter. The directives below insert the\n"
            "model's parameter tables and its figure; keep, move or remove them. -->\n\n"
            "{{parameters}}\n\n"
            f"{_figure_directive(version)}\n"
        ),
        "usage": (
            "<!-- ④ How to use the model (§9.1 B ④). State the conditions of use (speed, mode,\n"
            "temperature …), define every number of the electronic data with its unit (the field table\n"
            "below comes from the field definitions of this document) and explain how to read and apply it\n"
            "(how to build a time series, how to compare it with a requirement, what to add for margins). -->\n\n"
            "{{conditions}}\n\n"
            "{{fields}}\n\n"
            "{{provenance}}\n"
        ),
    }
    return {
        "title": f"{model.name} — disturbance model description",
        "sections": sections,
        "fields": [f.as_dict() for f in electronic_fields(version)],
    }


# --- reading and saving ----------------------------------------------------------------------------------


@dataclass
class EffectiveDocument:
    """The document a version has, or the proposal it gets before the first save."""

    title: str
    sections: dict[str, str]
    fields: list[dict[str, str]]
    stored: bool
    source: str  # stored | previous_version | template
    based_on_version: int | None = None
    updated_at: datetime | None = None
    row: ModelDocument | None = field(default=None, repr=False)


def get_document(session: Session, version: ModelVersion) -> ModelDocument | None:
    return session.scalar(sa.select(ModelDocument).where(ModelDocument.version_id == version.id))


def previous_document(session: Session, version: ModelVersion) -> tuple[ModelDocument, int] | None:
    """The document of the newest earlier version of the same model that has one, and that version's
    number."""
    row = session.execute(
        sa.select(ModelDocument, ModelVersion.number)
        .join(ModelVersion, ModelVersion.id == ModelDocument.version_id)
        .where(ModelVersion.model_id == version.model_id, ModelVersion.number < version.number)
        .order_by(ModelVersion.number.desc())
        .limit(1)
    ).first()
    return None if row is None else (row[0], int(row[1]))


_DATA_PREFIXES = ("conditions.", "representations[", "variation.")


def realigned_fields(previous: Sequence[Mapping[str, Any]], version: ModelVersion) -> list[dict[str, str]]:
    """This version's field list with the previous document's definitions where the names match; fields
    of the earlier electronic data that this version does not have are dropped, fields the supplier added
    (other names) kept at the end."""
    before = {str(f.get("name")): f for f in previous if isinstance(f, Mapping)}
    current = electronic_fields(version)
    out = []
    for spec in current:
        old = before.get(spec.name)
        out.append(
            {
                "name": spec.name,
                "definition": (str(old.get("definition") or "") if old else "") or spec.definition,
                "unit": (str(old.get("unit") or "") if old else "") or spec.unit,
            }
        )
    names = {spec.name for spec in current}
    for name, old in before.items():
        if name not in names and not name.startswith(_DATA_PREFIXES):
            out.append(
                {
                    "name": name,
                    "definition": str(old.get("definition") or ""),
                    "unit": str(old.get("unit") or ""),
                }
            )
    return out


def _sections(raw: Any) -> dict[str, str]:
    raw = raw if isinstance(raw, Mapping) else {}
    return {name: str(raw.get(name) or "") for name in SECTIONS}


def _fields(raw: Any) -> list[dict[str, str]]:
    return [
        {
            "name": str(f.get("name") or ""),
            "definition": str(f.get("definition") or ""),
            "unit": str(f.get("unit") or ""),
        }
        for f in (raw or [])
        if isinstance(f, Mapping)
    ]


def effective(
    session: Session, version: ModelVersion, model: DisturbanceModel, equipment: Equipment
) -> EffectiveDocument:
    """The stored document, else the previous version's (not stored), else the template (not stored)."""
    row = get_document(session, version)
    if row is not None:
        return EffectiveDocument(
            row.title,
            _sections(row.sections),
            _fields(row.fields),
            True,
            "stored",
            updated_at=row.updated_at,
            row=row,
        )
    previous = previous_document(session, version)
    if previous is not None:
        doc, number = previous
        return EffectiveDocument(
            doc.title,
            _sections(doc.sections),
            realigned_fields(_fields(doc.fields), version),
            False,
            "previous_version",
            based_on_version=number,
        )
    t = template(version, model, equipment)
    return EffectiveDocument(t["title"], t["sections"], t["fields"], False, "template")


def save(
    session: Session, *, version: ModelVersion, data: DocumentWrite, actor_id: uuid.UUID | None
) -> tuple[ModelDocument, bool]:
    """Store the document of a draft version (the caller checked it is editable); (row, created)."""
    row = get_document(session, version)
    created = row is None
    if row is None:
        row = ModelDocument(id=uuid.uuid4(), version_id=version.id)
        session.add(row)
    row.title = data.title
    row.sections = data.sections.model_dump()
    row.fields = [f.model_dump() for f in data.fields]
    row.updated_by_id = actor_id
    session.flush()
    session.refresh(row)
    return row, created


def model_and_equipment(session: Session, version: ModelVersion) -> tuple[DisturbanceModel, Equipment]:
    model = session.get(DisturbanceModel, version.model_id)
    assert model is not None
    equipment = session.get(Equipment, model.equipment_id)
    assert equipment is not None
    return model, equipment
