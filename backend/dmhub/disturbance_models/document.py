"""The exchange formats of a model version: the versioned JSON document, CSV per axis, MATLAB .mat, HDF5.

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
                    :data:`~dmhub.disturbance_models.representation_bodies.REPRESENTATION_FIELDS` (e.g. a line spectrum: ``freq_hz``, ``amplitude``,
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

CSV (every axis: ``format=csv`` without ``axis``)
================================================

One header row (:data:`TABLE_COLUMNS`) and no comment lines, an ``axis`` column (and ``axis_index``); the
JSON document is its sidecar. See :func:`table_csv`.

CSV (one axis: ``format=csv&axis=…``)
=====================================

Comment lines ``# key: value`` (JSON values) with the schema, model, version, hash, axis, kind, unit and
every scalar field of the representation, then one header row and the table of the kind
(:data:`CSV_COLUMNS`): units in the header (``amplitude [N rms]``); floats printed with ``repr``.

A ``speed_spectrum`` (one spectrum per measured speed) is written long: one row per (speed, frequency),
speeds in increasing order and the frequencies within each, columns ``speed_rad_s``, ``speed_rpm``
(``speed_rad_s·60/2π``, for reading), ``frequency_hz``, ``value [N rms per 1.0 Hz]`` (narrowband RMS) or
``value [N^2/Hz]`` (PSD) and, when the model states them, ``source`` (the run the row came from).

MATLAB (.mat, version 5)
========================

``schema``, ``document_json`` (the whole JSON document, so the file re-imports), ``model_name``, ``item``,
``version_number``, ``content_sha256``, ``axes`` (cell array of axis names), ``conditions`` (struct; NaN
where not stated) and ``representations`` (cell array of structs, one per axis, the fields of the JSON
objects; null → empty matrix). A list of equal-length number lists — the ``values`` of a
``speed_spectrum``, one row per speed — is a 2-D double matrix (n_speed × n_freq).

HDF5
====

Root attributes ``schema``, ``document_json``, ``content_sha256``; group ``/conditions`` (attributes);
one group ``/representations/<index>_<axis>`` per axis with the scalar fields as attributes (objects such as
``variation`` as JSON text, null as ``"null"``) and the list fields as datasets (numbers float64, strings
UTF-8; an empty list is an empty float dataset; a list of equal-length number lists — the ``values`` of a
``speed_spectrum`` — a 2-D float64 dataset, one row per speed). Written without timestamps, so the same
version gives the same bytes.

Dynamics models (§6.3.3)
========================

The kinds of :mod:`dmhub.science.dynamics.representations` travel in every format: their fields are those
of their ``to_dict()`` (:data:`~dmhub.disturbance_models.representation_bodies.REPRESENTATION_FIELDS`, from the science's ``FIELD_DESCRIPTIONS``), the JSON
document and the ``document_json`` inside MAT and HDF5 re-import them exactly, and the unit of every
numeric field is in :data:`DYNAMICS_FIELD_UNITS` (ASCII: ``kg m^2``, ``N m/rad``; ``1`` for a pure number;
the wheel's ``coefficient`` takes its ``coefficient_unit``):

=========================== ====================================================================================
kind                        layout
=========================== ====================================================================================
``wheel_analytical_model``  CSV: the structure (M_t, k, c, I_rr, I_zz, k_θ, c_θ), ``sense``, ``transmitted``,
                            the speed range … as comment lines, then the applied harmonic table
                            ``h, coefficient [kg m], phase_rad, label`` (phase and label columns only when
                            given)
``isolated_gyro_lines``     CSV: ``natural_freq_hz`` and ``damping_ratio`` as comment lines, then one row per
                            gyro ``spin_rate_hz, imbalance_force [N 0-p], phase_rad, label``
``cryocooler_opposed_pair`` CSV: every field as a comment line, then the table ``field, value, unit``
``stepper_drive``           CSV: every field as a comment line, then the table ``field, value, unit``
=========================== ====================================================================================

MAT: the representation's struct has the fields of the JSON object plus ``units``, a struct field → unit of
its numeric fields. HDF5: each dataset of the group has a ``unit`` attribute, and the group an attribute
``units_json`` (JSON object field → unit, scalars included). Integers (``n_harmonics``,
``record_periods``, ``oversampling``) are doubles in MAT and int64 attributes in HDF5.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping, Sequence
from typing import Any, Literal

import h5py
import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field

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
from dmhub.science.cross_spectra import CrossSpectralMatrix
from dmhub.science.units import RAD_S_PER_RPM, RPM_PER_RAD_S

#: Units of the numeric fields of the dynamics kinds (``"1"``: a pure number; the wheel's ``coefficient`` is
#: in its ``coefficient_unit``); fields not listed (``axis``, ``sense``, ``labels`` …) have none.
DYNAMICS_FIELD_UNITS: dict[str, dict[str, str]] = {
    "wheel_analytical_model": {
        "rotor_mass_kg": "kg",
        "radial_stiffness_n_m": "N/m",
        "radial_damping_n_s_m": "N s/m",
        "i_rr_kg_m2": "kg m^2",
        "i_zz_kg_m2": "kg m^2",
        "rocking_stiffness_n_m_rad": "N m/rad",
        "rocking_damping_n_m_s_rad": "N m s/rad",
        "h": "1",
        "coefficient": "",  # coefficient_unit
        "phase_rad": "rad",
        "speed_min_rad_s": "rad/s",
        "speed_max_rad_s": "rad/s",
    },
    "isolated_gyro_lines": {
        "spin_rate_hz": "Hz",
        "imbalance_force_n": "N 0-p",
        "natural_freq_hz": "Hz",
        "damping_ratio": "1",
        "phase_rad": "rad",
    },
    "cryocooler_opposed_pair": {
        "drive_freq_hz": "Hz",
        "mass_kg": "kg",
        "damping_n_s_m": "N s/m",
        "stiffness_n_m": "N/m",
        "force_amplitude_n": "N 0-p",
        "delta_mass_kg": "kg",
        "delta_damping_n_s_m": "N s/m",
        "delta_stiffness_n_m": "N/m",
        "delta_force_n": "N",
        "delta_phase_rad": "rad",
        "quadratic_stiffness_n_m2": "N/m^2",
        "cubic_stiffness_n_m3": "N/m^3",
        "n_harmonics": "1",
    },
    "stepper_drive": {
        "pulse_rate_hz": "Hz",
        "pulse_width_s": "s",
        "motor_inertia_kg_m2": "kg m^2",
        "load_inertia_kg_m2": "kg m^2",
        "gear_stiffness_n_m_rad": "N m/rad",
        "gear_damping_n_m_s_rad": "N m s/rad",
        "gear_ratio": "1",
        "motor_damping_n_m_s_rad": "N m s/rad",
        "load_damping_n_m_s_rad": "N m s/rad",
        "step_angle_rad": "rad",
        "energized_stiffness_n_m_rad": "N m/rad",
        "detent_stiffness_n_m_rad": "N m/rad",
        "pulse_torque_n_m": "N m",
        "settle_s": "s",
        "record_periods": "1",
        "oversampling": "1",
    },
}


def field_unit(rep: Mapping[str, Any], field: str) -> str:
    """Unit of a numeric field of a dynamics representation ('' when it has none or the kind is not one)."""
    units = DYNAMICS_FIELD_UNITS.get(str(rep.get("kind")), {})
    if rep.get("kind") == "wheel_analytical_model" and field == "coefficient":
        return str(rep.get("coefficient_unit", ""))
    return units.get(field, "")


def field_units(rep: Mapping[str, Any]) -> dict[str, str]:
    """Field → unit of every numeric field of a dynamics representation present in ``rep``."""
    return {
        key: field_unit(rep, key) for key in DYNAMICS_FIELD_UNITS.get(str(rep.get("kind")), {}) if key in rep
    }


#: The table of each kind in the CSV export: (column, field of the dict, unit suffix rule).
CSV_COLUMNS: dict[str, tuple[tuple[str, str], ...]] = {
    "line_spectrum": (
        ("frequency_hz", "freq_hz"),
        ("amplitude", "amplitude"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
    "continuous_spectrum": (("frequency_hz", "freq_hz"), ("value", "values"), ("phase_rad", "phase_rad")),
    "sine_series": (("omega_rad_s", "omega_rad_s"), ("amplitude", "amplitude"), ("phase_rad", "phase_rad")),
    "fourier_series": (("a_n", "a_n"), ("b_n", "b_n")),
    "harmonic_model": (
        ("h", "h"),
        ("coefficient", "coefficient"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
    "measured_waveform": (("sample", "samples"),),
    "wheel_analytical_model": (
        ("h", "h"),
        ("coefficient", "coefficient"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
    "isolated_gyro_lines": (
        ("spin_rate_hz", "spin_rate_hz"),
        ("imbalance_force", "imbalance_force_n"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
}
_SCALAR_TABLE_KINDS = ("statistics", "ideal_waveform")
#: Kinds of one table per speed (``values`` n_speed × n_freq), written long: a row per (speed, frequency).
_SPEED_TABLE_KINDS = ("speed_spectrum",)
#: Kinds of scalar parameters only, written as a ``field, value, unit`` table.
_PARAMETER_TABLE_KINDS = ("cryocooler_opposed_pair", "stepper_drive")
#: Columns left out of a CSV table when the field is null or empty (the others are always written).
_OPTIONAL_FIELDS = ("phase_rad", "labels")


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


def cross_spectra_units(raw: Mapping[str, Any]) -> dict[str, Any]:
    """Units of the cross-spectral matrix's fields: ``real``/``imag`` element [i][j] in ``csd[i][j]``."""
    units = list(raw["units"])
    return {
        "freq_hz": "Hz",
        "df_hz": "Hz",
        "csd": [[cross_unit(a, b) for b in units] for a in units],
        "real": "csd[i][j]",
        "imag": "csd[i][j]",
    }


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


# --- CSV -------------------------------------------------------------------------------------------------


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _unit_suffix(rep: Mapping[str, Any], column: str, field: str = "") -> str:
    unit = str(rep.get("unit", ""))
    kind = rep["kind"]
    if column in ("frequency_hz", "omega_rad_s", "phase_rad", "label", "h", "spin_rate_hz"):
        return ""
    if kind in DYNAMICS_FIELD_UNITS:
        found = field_unit(rep, field)
        return f" [{found}]" if found else ""
    if kind == "line_spectrum" and column == "amplitude":
        meaning = rep.get("amplitude_meaning")
        return f" [{unit} rms]" if meaning == "rms" else f" [{unit} {meaning}]"
    if kind in ("continuous_spectrum", "speed_spectrum"):
        form = rep.get("form")
        if form == "psd":
            return f" [({unit})^2/Hz]" if " " in unit else f" [{unit}^2/Hz]"
        if form == "narrowband_rms":
            return f" [{unit} rms per {rep.get('delta_f_hz')} Hz]"
        return f" [{unit} 0-p per {rep.get('delta_f_hz')} Hz]"
    if kind == "harmonic_model" and column == "coefficient":
        return f" [{rep.get('coefficient_unit')}]"
    if kind == "sine_series" and column == "amplitude":
        return f" [{unit} 0-p]"
    return f" [{unit}]"


def _csv_with_head(doc: Mapping[str, Any], **extra: str) -> io.StringIO:
    """A CSV buffer starting with the ``# key: value`` lines that name the document (and ``extra``)."""
    out = io.StringIO()
    head = {
        "schema": doc["schema"],
        "model": doc["model"]["name"],
        "item": doc["model"]["item"],
        "version": doc["version"]["number"],
        "content_sha256": doc["content_sha256"],
        **extra,
    }
    for key, value in head.items():
        out.write(f"# {key}: {json.dumps(value, ensure_ascii=False)}\n")
    return out


def csv_text(doc: Mapping[str, Any], axis: str) -> str:
    """The CSV export of one axis of a document."""
    rep = next(r for r in doc["representations"] if r["axis"] == axis)
    out = _csv_with_head(doc)
    kind = rep["kind"]
    for key, value in rep.items():
        table_field = isinstance(value, list) and (kind in CSV_COLUMNS or kind in _SPEED_TABLE_KINDS)
        if not table_field or kind in _SCALAR_TABLE_KINDS:
            out.write(f"# {key}: {json.dumps(value, ensure_ascii=False)}\n")
    writer = csv.writer(out, lineterminator="\n")
    if kind in _SPEED_TABLE_KINDS:
        # one spectrum per speed, long: a row per (speed, frequency)
        sources = rep.get("sources") or []
        header = ["speed_rad_s", "speed_rpm", "frequency_hz", f"value{_unit_suffix(rep, 'value')}"]
        writer.writerow(header + (["source"] if sources else []))
        for j, speed in enumerate(rep["speeds_rad_s"]):
            rpm = _cell(float(speed) * RPM_PER_RAD_S)
            tail = [str(sources[j])] if sources else []
            for f, v in zip(rep["freq_hz"], rep["values"][j], strict=True):
                writer.writerow([_cell(float(speed)), rpm, _cell(f), _cell(v), *tail])
        return out.getvalue()
    if kind in _PARAMETER_TABLE_KINDS:
        # the parameters of a dynamics model, one per row with its unit
        writer.writerow(["field", "value", "unit"])
        for key, value in rep.items():
            if key not in ("kind", "version", "axis", "unit"):
                writer.writerow([key, _cell(value), field_unit(rep, key)])
        return out.getvalue()
    if kind in _SCALAR_TABLE_KINDS or kind not in CSV_COLUMNS:
        # parameters rather than a table (statistics, ideal waveform, the dynamics models of §6.3.3)
        writer.writerow(["field", "value"])
        for key, value in rep.items():
            if key not in ("kind", "version", "axis", "unit"):
                cell = (
                    json.dumps(value, ensure_ascii=False) if isinstance(value, (list, dict)) else _cell(value)
                )
                writer.writerow([key, cell])
        return out.getvalue()
    columns = [
        (name, field)
        for name, field in CSV_COLUMNS[kind]
        if field not in _OPTIONAL_FIELDS or rep.get(field) not in (None, [])
    ]
    if kind == "fourier_series":
        columns = [("n", ""), *columns]
    if kind == "measured_waveform":
        columns = [("time_s", ""), *columns]
    writer.writerow([f"{name}{_unit_suffix(rep, name, field)}" for name, field in columns])
    size = max((len(rep[field]) for _, field in columns if field), default=0)
    for i in range(size):
        row = []
        for name, field in columns:
            if name == "n":
                row.append(str(i + 1))
            elif name == "time_s":
                row.append(repr(float(rep["t0_s"]) + i / float(rep["fs_hz"])))
            else:
                row.append(_cell(rep[field][i]))
        writer.writerow(row)
    return out.getvalue()


# --- cross-spectral matrix -------------------------------------------------------------------------------


def _cross_arrays(
    raw: Mapping[str, Any],
) -> tuple[NDArray[np.complex128], NDArray[np.float64], NDArray[np.float64]]:
    """``(csd, relative_phase_rad, coherence)`` of a stored matrix, ``(n_freq, n, n)`` each."""
    matrix = CrossSpectralMatrix.from_dict(dict(raw))
    return matrix.csd, matrix.relative_phase(), matrix.coherence()


def cross_unit(unit_i: str, unit_j: str) -> str:
    """Unit of ``S_ij``: ``N^2/Hz``, ``(N m)^2/Hz`` on the diagonal, ``N·N m/Hz`` off it (ASCII powers)."""
    if unit_i == unit_j:
        return f"({unit_i})^2/Hz" if " " in unit_i else f"{unit_i}^2/Hz"
    return f"{unit_i}·{unit_j}/Hz"


def cross_spectra_csv(doc: Mapping[str, Any]) -> str:
    """The cross-spectral matrix as CSV, long: one row per (frequency, i, j) over every pair."""
    raw = doc["cross_spectra"]
    _, phase, coherence = _cross_arrays(raw)
    out = _csv_with_head(doc, table="cross_spectra")
    for key in ("channels", "units", "df_hz", "n_averaged", "rule", "convention"):
        out.write(f"# {key}: {json.dumps(raw.get(key), ensure_ascii=False)}\n")
    out.write(
        "# derived: phase_rad = arg S_ij (relative phase of axis_j against axis_i), "
        "coherence = |S_ij|^2/(S_ii S_jj)\n"
    )
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["frequency_hz", "axis_i", "axis_j", "re", "im", "unit", "phase_rad", "coherence"])
    channels, units = list(raw["channels"]), list(raw["units"])
    real, imag = raw["real"], raw["imag"]
    for k, f in enumerate(raw["freq_hz"]):
        for i, a in enumerate(channels):
            for j, b in enumerate(channels):
                c = float(coherence[k, i, j])
                writer.writerow(
                    [
                        _cell(float(f)),
                        a,
                        b,
                        _cell(float(real[k][i][j])),
                        _cell(float(imag[k][i][j])),
                        cross_unit(units[i], units[j]),
                        _cell(float(phase[k, i, j])),
                        _cell(c) if math.isfinite(c) else "",
                    ]
                )
    return out.getvalue()


def _cross_mat(raw: Mapping[str, Any]) -> dict[str, Any]:
    csd, phase, coherence = _cross_arrays(raw)
    channels, units = list(raw["channels"]), list(raw["units"])
    names = np.empty(len(channels), dtype=object)
    unit_cells = np.empty(len(units), dtype=object)
    for i, (c, u) in enumerate(zip(channels, units, strict=True)):
        names[i], unit_cells[i] = c, u
    csd_units = np.empty((len(units), len(units)), dtype=object)
    for i, a in enumerate(units):
        for j, b in enumerate(units):
            csd_units[i, j] = cross_unit(a, b)
    return {
        "channels": names,
        "units": unit_cells,
        "csd_unit": csd_units,
        "freq_hz": np.asarray(raw["freq_hz"], dtype=np.float64),
        "csd": csd,
        "relative_phase_rad": phase,
        "coherence": coherence,
        "df_hz": float(raw["df_hz"]),
        "n_averaged": float(raw.get("n_averaged", 0)),
        "rule": str(raw.get("rule", "")),
        "convention": str(raw.get("convention", "")),
    }


# --- MATLAB ----------------------------------------------------------------------------------------------


def _is_matrix(value: Any) -> bool:
    """A non-empty list of equal-length, non-empty lists of numbers (a ``speed_spectrum``'s ``values``)."""
    if not isinstance(value, list) or not value:
        return False
    if not all(isinstance(row, list) and row for row in value):
        return False
    width = len(value[0])
    return all(
        len(row) == width and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in row)
        for row in value
    )


def _mat_value(value: Any) -> Any:
    if value is None:
        return np.zeros((0, 0))
    if isinstance(value, Mapping):
        return {str(k): _mat_value(v) for k, v in value.items()}
    if isinstance(value, list):
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            return np.asarray(value, dtype=np.float64)
        if _is_matrix(value):
            return np.asarray(value, dtype=np.float64).reshape(len(value), len(value[0]))
        cell = np.empty(len(value), dtype=object)
        for i, v in enumerate(value):
            cell[i] = _mat_value(v)
        return cell
    if isinstance(value, bool):
        return np.bool_(value)
    if isinstance(value, (int, float)):
        return float(value)
    return str(value)


def mat_bytes(doc: Mapping[str, Any]) -> bytes:
    import scipy.io

    conditions = {k: (math.nan if v is None else v) for k, v in doc["conditions"].items()}
    reps = np.empty(len(doc["representations"]), dtype=object)
    for i, rep in enumerate(doc["representations"]):
        reps[i] = _mat_value(rep)
        if rep.get("kind") in DYNAMICS_FIELD_UNITS:
            reps[i]["units"] = field_units(rep)
    axes = np.empty(len(doc["representations"]), dtype=object)
    for i, rep in enumerate(doc["representations"]):
        axes[i] = rep["axis"]
    buffer = io.BytesIO()
    scipy.io.savemat(
        buffer,
        {
            "schema": doc["schema"],
            "document_json": json.dumps(doc, ensure_ascii=False, allow_nan=False),
            "model_name": doc["model"]["name"],
            "item": doc["model"]["item"],
            "version_number": float(doc["version"]["number"]),
            "content_sha256": doc["content_sha256"],
            "axes": axes,
            "conditions": conditions,
            "representations": reps,
            "equipment": _mat_value(doc["model"]["equipment"]),
            "units": _mat_value(doc["units"]),
            "phases": _mat_value(doc["phases"]),
            **({"cross_spectra": _cross_mat(doc["cross_spectra"])} if doc.get("cross_spectra") else {}),
        },
        format="5",
        long_field_names=True,
        do_compression=True,
        oned_as="row",
    )
    return buffer.getvalue()


# --- HDF5 ------------------------------------------------------------------------------------------------

_STR = h5py.string_dtype("utf-8")


def _group(parent: h5py.Group, name: str) -> h5py.Group:
    gcpl = h5py.h5p.create(h5py.h5p.GROUP_CREATE)
    gcpl.set_obj_track_times(False)
    return h5py.Group(h5py.h5g.create(parent.id, name.encode(), gcpl=gcpl))


def _attr(value: Any) -> Any:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return np.bool_(value)
    if isinstance(value, (dict, list)):
        return json.dumps(value, ensure_ascii=False, allow_nan=False)
    return value


def h5_bytes(doc: Mapping[str, Any]) -> bytes:
    buffer = io.BytesIO()
    with h5py.File(buffer, "w", track_order=False) as f:
        f.attrs["schema"] = doc["schema"]
        f.attrs["document_json"] = json.dumps(doc, ensure_ascii=False, allow_nan=False)
        f.attrs["content_sha256"] = doc["content_sha256"]
        f.attrs["model_name"] = doc["model"]["name"]
        f.attrs["item"] = doc["model"]["item"]
        f.attrs["version_number"] = np.int64(doc["version"]["number"])
        cond = _group(f, "conditions")
        for key, value in doc["conditions"].items():
            cond.attrs[key] = _attr(value)
        reps = _group(f, "representations")
        for i, rep in enumerate(doc["representations"]):
            g = _group(reps, f"{i}_{rep['axis']}")
            dynamics = rep.get("kind") in DYNAMICS_FIELD_UNITS
            for key, value in rep.items():
                ds = None
                if isinstance(value, list) and value and all(isinstance(v, str) for v in value):
                    ds = g.create_dataset(
                        key, data=np.array(value, dtype=object), dtype=_STR, track_times=False
                    )
                elif (
                    isinstance(value, list)
                    and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
                ) or _is_matrix(value):  # numbers; or one row of numbers per speed (speed_spectrum values)
                    ds = g.create_dataset(key, data=np.asarray(value, dtype=np.float64), track_times=False)
                else:  # scalars, null, nested objects (variation, dynamics parameters) as JSON text
                    g.attrs[key] = _attr(value)
                if dynamics and ds is not None:
                    ds.attrs["unit"] = field_unit(rep, key)
            if dynamics:
                g.attrs["units_json"] = json.dumps(field_units(rep), ensure_ascii=False, sort_keys=True)
        if doc.get("cross_spectra"):
            _cross_h5(_group(f, "cross_spectra"), doc["cross_spectra"])
        _equipment_h5(_group(f, "equipment"), doc["model"]["equipment"])
        f.attrs["phases_json"] = json.dumps(doc["phases"], ensure_ascii=False)
    return buffer.getvalue()


def _equipment_h5(g: h5py.Group, equipment: Mapping[str, Any]) -> None:
    """``/equipment``: identity and frame text as attributes, the frame's and the mass properties' numbers
    as datasets with a ``unit`` attribute (``mass_kg`` an attribute; absent datasets when not given)."""
    frame = equipment["interface_frame"]
    for key in ("id", "name", "kind", "type_designation", "serial", "build"):
        g.attrs[key] = _attr(equipment.get(key))
    for key in ("reference_point", "axes", "mechanical_frame", "components", "component_units"):
        g.attrs[key] = _attr(frame.get(key))
    for key in ("origin_m", "axes_in_mechanical_frame"):
        if frame.get(key) is not None:
            ds = g.create_dataset(key, data=np.asarray(frame[key], dtype=np.float64), track_times=False)
            ds.attrs["unit"] = frame["units"][key]
    mp = equipment.get("mass_properties")
    if mp is None:
        g.attrs["mass_properties_missing"] = str(equipment.get("mass_properties_missing", ""))
        return
    g.attrs["mass_kg"] = float(mp["mass_kg"])
    g.attrs["inertia_given_about"] = mp["inertia_given_about"]
    g.attrs["inertia_convention"] = mp["inertia_convention"]
    for key in (
        "centre_of_mass_m",
        "inertia_about_reference_point_kg_m2",
        "inertia_about_centre_of_mass_kg_m2",
        "static_mass_matrix",
    ):
        ds = g.create_dataset(key, data=np.asarray(mp[key], dtype=np.float64), track_times=False)
        ds.attrs["unit"] = mp["units"][key]


def _cross_h5(g: h5py.Group, raw: Mapping[str, Any]) -> None:
    csd, phase, coherence = _cross_arrays(raw)
    units = list(raw["units"])
    for key in ("channels", "units", "rule", "convention"):
        g.attrs[key] = _attr(raw.get(key))
    g.attrs["df_hz"] = float(raw["df_hz"])
    g.attrs["n_averaged"] = np.int64(raw.get("n_averaged", 0))
    csd_units = [[cross_unit(a, b) for b in units] for a in units]
    for name, data, unit in (
        ("freq_hz", np.asarray(raw["freq_hz"], dtype=np.float64), "Hz"),
        ("csd", csd, json.dumps(csd_units, ensure_ascii=False)),
        ("relative_phase_rad", phase, "rad"),
        ("coherence", coherence, "1"),
    ):
        ds = g.create_dataset(name, data=data, track_times=False)
        ds.attrs["unit"] = unit


def export_bytes(
    doc: Mapping[str, Any], fmt: str, axis: str | None, table: str = "representation"
) -> tuple[bytes, str, str]:
    """(content, media type, file suffix) of ``doc`` in ``fmt`` (CSV: one axis, or ``table`` =
    ``cross_spectra``)."""
    if fmt == "json":
        return document_bytes(doc), "application/json", "json"
    if fmt == "csv" and table == "cross_spectra":
        return cross_spectra_csv(doc).encode("utf-8"), "text/csv; charset=utf-8", "cross_spectra.csv"
    if fmt == "csv" and axis is None:
        return table_csv(doc).encode("utf-8"), "text/csv; charset=utf-8", "csv"
    if fmt == "csv":
        return csv_text(doc, axis).encode("utf-8"), "text/csv; charset=utf-8", f"{axis}.csv"
    if fmt == "mat":
        return mat_bytes(doc), "application/x-matlab-data", "mat"
    return h5_bytes(doc), "application/x-hdf5", "h5"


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


# --- one CSV for the whole model ----------------------------------------------------------------------------

#: Columns of the single CSV (``format=csv`` without ``axis``), in order; see docs/exports.md.
TABLE_COLUMNS = (
    "axis",
    "axis_index",
    "kind",
    "quantity",
    "speed_rad_s",
    "h",
    "frequency_hz",
    "omega_rad_s",
    "n",
    "time_s",
    "value",
    "unit",
    "phase_rad",
    "label",
)
#: The table of each kind in the single CSV: field of ``value``, the ``quantity`` written, and the fields of
#: the other columns (column → field); the numeric scalars of every kind follow as one row each.
_TABLE_ROWS: dict[str, tuple[str, str | None, dict[str, str]]] = {
    "line_spectrum": ("amplitude", "amplitude", {"frequency_hz": "freq_hz", "phase_rad": "phase_rad"}),
    "continuous_spectrum": ("values", None, {"frequency_hz": "freq_hz", "phase_rad": "phase_rad"}),
    "sine_series": ("amplitude", "amplitude", {"omega_rad_s": "omega_rad_s", "phase_rad": "phase_rad"}),
    "harmonic_model": ("coefficient", "coefficient", {"h": "h", "phase_rad": "phase_rad"}),
    "wheel_analytical_model": ("coefficient", "coefficient", {"h": "h", "phase_rad": "phase_rad"}),
    "isolated_gyro_lines": (
        "imbalance_force_n",
        "imbalance_force_n",
        {"frequency_hz": "spin_rate_hz", "phase_rad": "phase_rad"},
    ),
    "measured_waveform": ("samples", "sample", {}),
}
#: Fields never written as a scalar row: written in the table, text, or derived from the table.
_NOT_SCALAR_ROWS = {"version", "max_abs", "max_rate_per_s", "n_samples", "a0"}


def _plain(text: Any) -> str:
    """Text safe in a cell that ``np.genfromtxt`` splits on commas and cuts at ``#`` (it knows no quotes):
    ``,`` → ``;``, ``#`` → ``No.``, quotes and line breaks → ``'`` and space (the JSON keeps the exact text)."""
    out = "" if text is None else str(text)
    for old, new in ((",", ";"), ("#", "No."), ('"', "'"), ("\r", " "), ("\n", " ")):
        out = out.replace(old, new)
    return out


def _table_rows(index: int, rep: Mapping[str, Any], units: Mapping[str, str]) -> list[dict[str, Any]]:
    kind = str(rep["kind"])
    base = {"axis": _plain(rep["axis"]), "axis_index": index, "kind": kind}
    rows: list[dict[str, Any]] = []
    in_table: set[str] = set()
    labels = list(rep.get("labels") or [])
    if kind in _TABLE_ROWS:
        value_field, quantity, columns = _TABLE_ROWS[kind]
        in_table |= {value_field, *columns.values(), "labels"}
        for i, value in enumerate(rep.get(value_field) or []):
            row = {
                **base,
                "quantity": quantity or rep.get("form"),
                "value": value,
                "unit": _plain(units.get(value_field)),
            }
            for column, field in columns.items():
                seq = rep.get(field)
                row[column] = seq[i] if isinstance(seq, list) else None
            if kind == "sine_series":
                row["frequency_hz"] = float(rep["omega_rad_s"][i]) / (2.0 * math.pi)
            if kind == "measured_waveform":
                row["time_s"] = float(rep["t0_s"]) + i / float(rep["fs_hz"])
            row["label"] = _plain(labels[i]) if i < len(labels) else None
            rows.append(row)
    elif kind == "speed_spectrum":
        in_table |= {"values", "speeds_rad_s", "freq_hz", "sources"}
        sources = list(rep.get("sources") or [])
        for j, speed in enumerate(rep["speeds_rad_s"]):
            for f, v in zip(rep["freq_hz"], rep["values"][j], strict=True):
                rows.append(
                    {
                        **base,
                        "quantity": rep["form"],
                        "speed_rad_s": speed,
                        "frequency_hz": f,
                        "value": v,
                        "unit": _plain(units.get("values")),
                        "label": _plain(sources[j]) if j < len(sources) else None,
                    }
                )
    elif kind == "fourier_series":
        in_table |= {"a_n", "b_n"}
        rows.append({**base, "quantity": "a0", "n": 0, "value": rep["a0"], "unit": _plain(units.get("a0"))})
        for name in ("a_n", "b_n"):
            for n, v in enumerate(rep[name], start=1):
                rows.append({**base, "quantity": name, "n": n, "value": v, "unit": _plain(units.get(name))})
    for key, value in rep.items():
        numeric = isinstance(value, (int, float)) and not isinstance(value, bool)
        if numeric and key not in in_table and key not in _NOT_SCALAR_ROWS:
            rows.append({**base, "quantity": key, "value": value, "unit": _plain(units.get(key, ""))})
    return rows


def table_csv(doc: Mapping[str, Any]) -> str:
    """Every axis of the document in one CSV with an ``axis`` column: one header row of plain names
    (:data:`TABLE_COLUMNS`), no comment lines, so ``np.genfromtxt(f, names=True, delimiter=",")`` and
    ``pandas.read_csv(f)`` read it without options. The metadata (units of the other fields, frame, mass
    properties, conditions) is the JSON document, its sidecar (``format=json``)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(TABLE_COLUMNS)
    for index, (rep, units) in enumerate(
        zip(doc["representations"], doc["units"]["representations"], strict=True)
    ):
        for row in _table_rows(index, rep, units):
            writer.writerow([_cell(row.get(c)) for c in TABLE_COLUMNS])
    return out.getvalue()
