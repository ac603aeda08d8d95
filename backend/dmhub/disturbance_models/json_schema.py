"""The JSON Schema (draft 2020-12) of the export document ``dmhub.disturbance-model/1``.

Served at ``GET /api/v1/schemas/disturbance-model-1.json`` (public, cacheable) and named by every exported
document in ``schema_url``. Built from the same tables the export writes from
(:data:`~dmhub.disturbance_models.representation_bodies.REPRESENTATION_FIELDS`): one ``if kind = … then`` branch per
representation kind listing its fields (no others allowed), the type of each read off its description
(``list`` → array of numbers, ``list or null``, ``list of strings``, ``list of rows`` → array of arrays).
"""

from __future__ import annotations

from typing import Any

SCHEMA_PATH = "/api/v1/schemas/disturbance-model-1.json"
DRAFT = "https://json-schema.org/draft/2020-12/schema"

_NUMBER = {"type": "number"}
_NUMBERS = {"type": "array", "items": _NUMBER}
_NULLABLE_NUMBER = {"type": ["number", "null"]}
_STRINGS = {"type": "array", "items": {"type": "string"}}
_MATRIX3 = {
    "type": "array",
    "minItems": 3,
    "maxItems": 3,
    "items": {**_NUMBERS, "minItems": 3, "maxItems": 3},
}
_VECTOR3 = {**_NUMBERS, "minItems": 3, "maxItems": 3}
_UNITS = {"type": "object", "additionalProperties": {"type": "string"}}


def _field_schema(name: str, description: str) -> dict[str, Any]:
    text = description.lower()
    if name == "variation":
        return {"type": ["object", "null"], "description": description}
    if name in ("labels", "sources") or text.startswith("list of strings"):
        return {**_STRINGS, "description": description}
    if text.startswith("list of rows"):
        return {"type": "array", "items": _NUMBERS, "description": description}
    if text.startswith("list or null"):
        return {"type": ["array", "null"], "items": _NUMBER, "description": description}
    if text.startswith("list"):
        return {**_NUMBERS, "description": description}
    if name in ("axis", "unit"):
        return {"type": "string", "minLength": 1, "description": description}
    if text.startswith("'") or "'" in text.split(":")[0]:  # a choice: 'psd', 'narrowband_rms' …
        return {"type": ["string", "null"], "description": description}
    return {"type": ["number", "string", "boolean", "null"], "description": description}


def _representation_branches() -> list[dict[str, Any]]:
    from dmhub.disturbance_models.representation_bodies import REPRESENTATION_FIELDS
    from dmhub.disturbance_models.service import known_kinds

    branches = []
    for kind in known_kinds():
        fields = REPRESENTATION_FIELDS.get(kind, {})
        properties = {name: _field_schema(name, text) for name, text in fields.items()}
        properties["kind"] = {"const": kind}
        properties["version"] = {"type": "integer", "minimum": 1}
        branches.append(
            {
                "if": {"properties": {"kind": {"const": kind}}, "required": ["kind"]},
                "then": {"properties": properties, "additionalProperties": False},
            }
        )
    return branches


def disturbance_model_schema(schema_id: str = SCHEMA_PATH) -> dict[str, Any]:
    """The JSON Schema of ``dmhub.disturbance-model/1``; ``schema_id`` is its ``$id`` (the URL it is
    served at)."""
    from dmhub.disturbance_models.service import known_kinds

    mass_properties = {
        "type": ["object", "null"],
        "required": [
            "frame",
            "mass_kg",
            "centre_of_mass_m",
            "inertia_about_reference_point_kg_m2",
            "static_mass_matrix",
            "units",
        ],
        "properties": {
            "frame": {"const": "interface"},
            "mass_kg": {"type": "number", "exclusiveMinimum": 0},
            "centre_of_mass_m": _VECTOR3,
            "inertia_about_reference_point_kg_m2": _MATRIX3,
            "inertia_about_centre_of_mass_kg_m2": _MATRIX3,
            "inertia_given_about": {"enum": ["centre_of_mass", "reference_point"]},
            "inertia_convention": {"type": "string"},
            "static_mass_matrix": {
                "type": "array",
                "minItems": 6,
                "maxItems": 6,
                "items": {**_NUMBERS, "minItems": 6, "maxItems": 6},
            },
            "static_mass_matrix_order": _STRINGS,
            "units": _UNITS,
        },
        "additionalProperties": False,
    }
    interface_frame = {
        "type": "object",
        "required": ["name", "components", "component_units", "units"],
        "properties": {
            "name": {"const": "interface"},
            "reference_point": {"type": ["string", "null"]},
            "axes": {"type": ["string", "null"]},
            "components": {**_STRINGS, "minItems": 6, "maxItems": 6},
            "component_units": {**_STRINGS, "minItems": 6, "maxItems": 6},
            "origin": {"type": "string"},
            "mechanical_frame": {"type": ["string", "null"]},
            "origin_m": {"oneOf": [_VECTOR3, {"type": "null"}]},
            "axes_in_mechanical_frame": {"oneOf": [_MATRIX3, {"type": "null"}]},
            "units": _UNITS,
        },
        "additionalProperties": False,
    }
    equipment = {
        "type": "object",
        "required": ["id", "name", "kind", "interface_frame", "mass_properties"],
        "properties": {
            "id": {"type": "string"},
            "name": {"type": "string"},
            "kind": {"type": "string"},
            "type_designation": {"type": "string"},
            "serial": {"type": "string"},
            "build": {"type": "string"},
            "interface_frame": interface_frame,
            "mass_properties": mass_properties,
            "mass_properties_missing": {"type": "string"},
        },
        "additionalProperties": False,
    }
    conditions = {
        "type": "object",
        "properties": {
            "speed_min_rad_s": _NULLABLE_NUMBER,
            "speed_max_rad_s": _NULLABLE_NUMBER,
            "speed_min_rpm": _NULLABLE_NUMBER,
            "speed_max_rpm": _NULLABLE_NUMBER,
            "mode": {"type": "string"},
            "temperature_min_c": _NULLABLE_NUMBER,
            "temperature_max_c": _NULLABLE_NUMBER,
            "notes": {"type": "string"},
            "units": _UNITS,
        },
        "additionalProperties": False,
    }
    nested = {"type": "array", "items": {"type": "array", "items": _NUMBERS}}
    cross_spectra = {
        "type": "object",
        "required": ["channels", "units", "freq_hz", "real", "imag", "df_hz"],
        "properties": {
            "channels": _STRINGS,
            "units": _STRINGS,
            "freq_hz": _NUMBERS,
            "real": nested,
            "imag": nested,
            "df_hz": {"type": "number", "exclusiveMinimum": 0},
            "n_averaged": {"type": "integer", "minimum": 0},
            "rule": {"type": "string"},
            "convention": {"type": "string"},
        },
        "additionalProperties": False,
    }
    phase_entry = {
        "type": "object",
        "required": ["axis", "kind", "phase", "field", "reference", "reason"],
        "properties": {
            "axis": {"type": "string"},
            "kind": {"type": "string"},
            "phase": {"enum": ["given", "relative", "none"]},
            "field": {"type": ["string", "null"]},
            "reference": {"type": ["string", "null"]},
            "reason": {"type": ["string", "null"]},
        },
        "additionalProperties": False,
        "if": {"properties": {"phase": {"const": "none"}}},
        "then": {"properties": {"reason": {"type": "string", "minLength": 1}}},
    }
    representation = {
        "type": "object",
        "required": ["kind", "axis", "unit"],
        "properties": {"kind": {"enum": list(known_kinds())}},
        "allOf": _representation_branches(),
    }
    return {
        "$schema": DRAFT,
        "$id": schema_id,
        "title": "dmhub.disturbance-model/1",
        "description": "One version of one disturbance model as exported by dmhub (docs/exports.md). SI "
        "units; the unit of every number is in its field name or in a units object beside it.",
        "type": "object",
        "required": ["schema", "representations"],
        "properties": {
            "schema": {"const": "dmhub.disturbance-model/1"},
            "schema_url": {"type": "string", "format": "uri-reference"},
            "model": {
                "type": "object",
                "properties": {
                    "id": {"type": "string"},
                    "name": {"type": "string"},
                    "item": {"type": "string"},
                    "description": {"type": "string"},
                    "equipment": equipment,
                },
            },
            "version": {"type": ["object", "null"]},
            "conditions": conditions,
            "representations": {"type": "array", "minItems": 1, "maxItems": 64, "items": representation},
            "units": {
                "type": "object",
                "properties": {
                    "representations": {"type": "array", "items": _UNITS},
                    "cross_spectra": {"type": "object"},
                },
            },
            "phases": {"type": "array", "items": phase_entry},
            "variation": {"type": ["object", "null"]},
            "cross_spectra": cross_spectra,
            "provenance": {"type": ["object", "null"]},
            "software_version": {"type": ["string", "null"]},
            "content_sha256": {"type": ["string", "null"], "pattern": "^[0-9a-f]{64}$"},
        },
        "additionalProperties": False,
    }
