"""The exchange formats of a model version: the versioned JSON document, its import, and the one entry
:func:`export_bytes` to every format. The writers are one module each: CSV
(:mod:`dmhub.disturbance_models.export_csv`), MATLAB (:mod:`~dmhub.disturbance_models.export_mat`), HDF5
(:mod:`~dmhub.disturbance_models.export_hdf5`), NASTRAN bulk data (:mod:`~dmhub.disturbance_models.nastran`);
the fields of each kind and their units are :mod:`dmhub.disturbance_models.document_fields`.

JSON document ``dmhub.disturbance-model/1``
===========================================

One version of one disturbance model — the electronic data of the delivered package (§9.1 A) — as one
UTF-8 JSON object. Numbers are JSON numbers written as the shortest text that reads back to the same
IEEE-754 double (so export → import → export is exact); there is no NaN or infinity. Quantities are SI with
the unit in the field name or in a ``unit``/``units`` field. The full field tables, the one-file CSV and the
NASTRAN bulk data (:mod:`dmhub.disturbance_models.nastran`) are in ``docs/exports.md``; the JSON Schema is
:mod:`dmhub.disturbance_models.json_schema`; the derived blocks (equipment frame and mass properties,
conditions in SI, units, phases) are :mod:`dmhub.disturbance_models.system_blocks`.

=================== =========================================================================================
key                 content
=================== =========================================================================================
``schema``          ``"dmhub.disturbance-model/1"`` — readers refuse other values; a change that old readers
                    cannot ignore gets a new number
``model``           ``id``, ``name``, ``item`` (requirement item: ``disturbance_vibration``, ``ripple``,
                    ``torque_variation``, ``imbalance``, ``loss_torque``, ``other``), ``description``,
                    ``equipment`` {``id``, ``name``, ``kind``, ``type_designation``, ``serial``, ``build``,
                    ``interface_frame``, ``mass_properties`` (SI, interface frame, eq. II.1-38 matrix)}
``version``         ``id``, ``number``, ``state``, ``created_at`` (ISO 8601 UTC), ``notes``
``schema_url``      URL of the JSON Schema (derived)
``conditions``      conditions of use (§9.1 ④): ``speed_min_rad_s``, ``speed_max_rad_s`` (derived),
                    ``speed_min_rpm``, ``speed_max_rpm`` (display, stored), ``mode``, ``temperature_min_c``,
                    ``temperature_max_c`` [degC], ``notes`` (null where not stated), ``units`` (derived)
``units``           derived: field → unit of every numeric field of each representation, and of the matrix
``phases``          derived: per axis ``phase`` (given / relative / none), ``field``, ``reference``, ``reason``
``representations`` one object per axis (component ``Fx`` … ``Mz``): ``kind``, ``version`` (layout of the
                    object, 1), ``axis``, ``unit`` and the fields of the kind, see
                    :data:`~dmhub.disturbance_models.document_fields.REPRESENTATION_FIELDS` (e.g. a line spectrum: ``freq_hz``, ``amplitude``,
                    ``amplitude_meaning`` ∈ {``0-p worst window``, ``3sigma``, ``rms``}, ``phase_rad`` or
                    null, ``labels``, ``variation``)
``variation``       how unit/run variation was covered (§6.3.5): ``{"record": {method, n_inputs, k_sigma,
                    factor, percent, nominal, basis, match_tolerance_hz, match_tolerance_rel, missing},
                    "inputs": [...]}`` or null
``cross_spectra``   only with a continuous model built with the matrix: ``channels`` (axes), ``units``,
                    ``freq_hz``, ``real`` and ``imag`` ([n_freq][n][n], S_ij = one-sided ⟨X_i*·X_j⟩ in
                    unit_i·unit_j/Hz; the diagonal is the axes' PSD), ``df_hz``, ``n_averaged``, ``rule``,
                    ``convention``; part of ``content_sha256`` when present. CSV ``table=cross_spectra``:
                    frequency_hz, axis_i, axis_j, re, im, unit, phase_rad (arg S_ij), coherence; MAT variable
                    and HDF5 group ``cross_spectra``: complex ``csd``, ``relative_phase_rad``, ``coherence``,
                    ``freq_hz`` with units
``provenance``      where the content came from: ``method`` (``manual``, ``lines``, ``spectrum``,
                    ``statistics``, ``waterfall``, ``import``), ``sources`` [{``kind``: analysis |
                    recording, ``id``, ``sha256`` (content hash of the result / recording blob)}],
                    ``parameters``
``software_version`` the software that made the version
``content_sha256``  SHA-256 of the canonical JSON (sorted keys, no spaces, UTF-8) of ``{"schema",
                    "conditions", "representations", "variation"}`` — the delivered content, independent of
                    ids, dates and provenance; an import checks it when present
=================== =========================================================================================
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from dmhub.disturbance_models import export_csv, export_hdf5, export_mat
from dmhub.disturbance_models.document_fields import cross_spectra_units
from dmhub.disturbance_models.json_schema import SCHEMA_PATH
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.disturbance_models.representation_bodies import RepresentationIn, RepresentationRead
from dmhub.disturbance_models.schemas import Conditions
from dmhub.disturbance_models.service import (
    DOCUMENT_SCHEMA,
    NewVersion,
    content_hash,
    parse_cross_spectra,
    parse_representations,
    parse_variation,
    problem_at,
    stored,
)
from dmhub.disturbance_models.system_blocks import (
    DERIVED_CONDITION_KEYS,
    conditions_block,
    equipment_block,
    phases_block,
    representation_units,
    rpm_from_rad_s,
)
from dmhub.equipment.models import Equipment
from dmhub.science.units import RAD_S_PER_RPM

# --- JSON document ---------------------------------------------------------------------------------------


def document(
    version: ModelVersion, model: DisturbanceModel, equipment: Equipment, *, schema_url: str = SCHEMA_PATH
) -> dict[str, Any]:
    """The ``dmhub.disturbance-model/1`` document of a version (``schema_url``: where its JSON Schema is)."""
    doc: dict[str, Any] = {
        "schema": DOCUMENT_SCHEMA,
        "schema_url": schema_url,
        "model": {
            "id": str(model.id),
            "name": model.name,
            "item": model.item,
            "description": model.description,
            "equipment": equipment_block(equipment),
        },
        "version": {
            "id": str(version.id),
            "number": version.number,
            "state": version.state,
            "created_at": version.created_at.isoformat(),
            "notes": version.notes,
        },
        "conditions": conditions_block(version.conditions),
        "representations": version.representations,
        "units": {
            "representations": [representation_units(r) for r in version.representations],
            **(
                {"cross_spectra": cross_spectra_units(version.cross_spectra)} if version.cross_spectra else {}
            ),
        },
        "phases": [],
        "variation": version.variation,
        **({"cross_spectra": version.cross_spectra} if version.cross_spectra is not None else {}),
        "provenance": version.provenance,
        "software_version": version.software_version,
        "content_sha256": version.content_sha256,
    }
    doc["phases"] = phases_block(doc)
    return doc


def document_bytes(doc: Mapping[str, Any]) -> bytes:
    return (json.dumps(doc, ensure_ascii=False, allow_nan=False, indent=1) + "\n").encode("utf-8")


class DocumentModelInfo(BaseModel):
    model_config = ConfigDict(extra="allow")

    name: str | None = None
    item: str | None = None


class ExportedConditions(Conditions):
    """The conditions as exported: the stored fields (rpm, °C) plus the derived ``speed_*_rad_s`` and
    ``units``. Stored are the rpm values when given (exact), else the rad/s ones converted."""

    speed_min_rad_s: float | None = Field(default=None, description="lowest speed [rad/s] (derived)")
    speed_max_rad_s: float | None = Field(default=None, description="highest speed [rad/s] (derived)")
    units: dict[str, str] | None = Field(default=None, description="derived: the unit of every field")

    def stored(self) -> dict[str, Any]:
        values = self.model_dump(mode="json", exclude=set(DERIVED_CONDITION_KEYS))
        for end in ("min", "max"):
            rad_s, rpm = getattr(self, f"speed_{end}_rad_s"), getattr(self, f"speed_{end}_rpm")
            if rad_s is None:
                continue
            if rpm is None:
                values[f"speed_{end}_rpm"] = rpm_from_rad_s(rad_s)
            elif not math.isclose(rad_s, rpm * RAD_S_PER_RPM, rel_tol=1e-9, abs_tol=1e-12):
                raise problem_at(
                    ["body", "conditions", f"speed_{end}_rad_s"],
                    f"speed_{end}_rad_s={rad_s!r} is not speed_{end}_rpm={rpm!r} in rad/s "
                    f"({rpm * RAD_S_PER_RPM!r}): give one of them, or both consistent",
                )
        return Conditions.model_validate(values).model_dump(mode="json")


class DisturbanceModelDocument(BaseModel):
    """An exported version to import (``dmhub.disturbance-model/1``); ``model``, ``version`` and the
    other descriptive keys are informative — the new version takes ``conditions``, ``representations``,
    ``variation`` and ``cross_spectra``, and records the rest in its provenance. The derived keys
    (``schema_url``, ``units``, ``phases``, the conditions' ``speed_*_rad_s`` and ``units``) are
    accepted and recomputed on export."""

    model_config = ConfigDict(extra="forbid")

    schema_: Literal["dmhub.disturbance-model/1"] = Field(alias="schema")
    schema_url: str | None = Field(
        default=None, max_length=2000, description="derived: the JSON Schema's URL"
    )
    model: DocumentModelInfo | None = None
    version: dict[str, Any] | None = None
    conditions: ExportedConditions = Field(default_factory=ExportedConditions)
    representations: list[RepresentationIn] = Field(
        min_length=1, max_length=64, description="one per axis (checked by the science on import)"
    )
    units: dict[str, Any] | None = Field(default=None, description="derived: units of the fields")
    phases: list[dict[str, Any]] | None = Field(
        default=None, max_length=64, description="derived: per axis, the phase and its reference or why none"
    )
    variation: dict[str, Any] | None = None
    cross_spectra: dict[str, Any] | None = Field(
        default=None, description="the cross-spectral matrix (layout in the module docstring) or absent"
    )
    provenance: dict[str, Any] | None = None
    software_version: str | None = None
    content_sha256: str | None = Field(
        default=None, pattern="^[0-9a-f]{64}$", description="checked when given: the content is unchanged"
    )


class ExportedDocument(BaseModel):
    """The ``dmhub.disturbance-model/1`` document ``…/export?format=json`` sends (the JSON Schema served at
    ``/api/v1/schemas/disturbance-model-1.json`` is the full contract; the layout is in the module
    docstring). Only the OpenAPI uses this model: the export writes the document's bytes itself."""

    model_config = ConfigDict(extra="forbid")

    schema_: Literal["dmhub.disturbance-model/1"] = Field(alias="schema")
    schema_url: str = Field(description="the JSON Schema's URL")
    model: dict[str, Any] = Field(
        description="id, name, item, description, equipment (frame, mass properties)"
    )
    version: dict[str, Any] = Field(description="id, number, state, created_at, notes")
    conditions: dict[str, Any] = Field(description="conditions of use, in SI and as stored, with their units")
    representations: list[RepresentationRead] = Field(description="one per axis (discriminator ``kind``)")
    units: dict[str, Any] = Field(description="field → unit of every representation (and of the matrix)")
    phases: list[dict[str, Any]] = Field(description="per axis: the phase, its reference, or why none")
    variation: dict[str, Any] | None
    cross_spectra: dict[str, Any] | None = Field(
        default=None, description="only with a continuous model built with the cross-spectral matrix"
    )
    provenance: dict[str, Any]
    software_version: str
    content_sha256: str


def export_bytes(
    doc: Mapping[str, Any], fmt: str, axis: str | None, table: str = "representation"
) -> tuple[bytes, str, str]:
    """(content, media type, file suffix) of ``doc`` in ``fmt`` (CSV: one axis, or ``table`` =
    ``cross_spectra``)."""
    if fmt == "json":
        return document_bytes(doc), "application/json", "json"
    if fmt == "csv" and table == "cross_spectra":
        return (
            export_csv.cross_spectra_csv(doc).encode("utf-8"),
            "text/csv; charset=utf-8",
            "cross_spectra.csv",
        )
    if fmt == "csv" and axis is None:
        return export_csv.table_csv(doc).encode("utf-8"), "text/csv; charset=utf-8", "csv"
    if fmt == "csv":
        return export_csv.csv_text(doc, axis).encode("utf-8"), "text/csv; charset=utf-8", f"{axis}.csv"
    if fmt == "mat":
        return export_mat.mat_bytes(doc), "application/x-matlab-data", "mat"
    return export_hdf5.h5_bytes(doc), "application/x-hdf5", "h5"


def axes_of(doc: Mapping[str, Any]) -> Sequence[str]:
    return [str(r["axis"]) for r in doc["representations"]]


# --- import ----------------------------------------------------------------------------------------------


def imported(doc: DisturbanceModelDocument, model: DisturbanceModel) -> NewVersion:
    """The content of a new version from an exported document (checked: representations, variation,
    the content hash when given, and the requirement item when the document names one)."""
    if doc.model is not None and doc.model.item is not None and doc.model.item != model.item:
        raise problem_at(
            ["body", "model", "item"],
            f"the document is a {doc.model.item} model; this model answers {model.item}: import it into a "
            f"{doc.model.item} model",
        )
    reps = parse_representations(doc.representations)
    representations = stored(reps)
    variation = None
    if doc.variation is not None:
        record = doc.variation.get("record") if isinstance(doc.variation, Mapping) else None
        if record is not None:
            parse_variation(record, ["body", "variation", "record"])
        variation = doc.variation
    conditions = doc.conditions.stored()
    cross_spectra = parse_cross_spectra(doc.cross_spectra, reps, ["body", "cross_spectra"])
    digest = content_hash(conditions, representations, variation, cross_spectra)
    if doc.content_sha256 is not None and doc.content_sha256 != digest:
        raise problem_at(
            ["body", "content_sha256"],
            f"the content hashes to {digest}, not {doc.content_sha256}: the document was changed after it "
            "was exported (leave content_sha256 out to import edited content)",
        )
    original = doc.provenance or {}
    provenance = {
        "method": "import",
        "sources": list(original.get("sources", [])) if isinstance(original.get("sources"), list) else [],
        "document": {
            "model": doc.model.model_dump(mode="json") if doc.model is not None else None,
            "version": doc.version,
            "content_sha256": doc.content_sha256,
            "software_version": doc.software_version,
        },
        "original_provenance": original,
    }
    notes = str(doc.version.get("notes", "")) if isinstance(doc.version, Mapping) else ""
    return NewVersion(
        representations=representations,
        conditions=conditions,
        variation=variation,
        provenance=provenance,
        notes=notes,
        cross_spectra=cross_spectra,
    )
