"""The MATLAB export of a model version's document (:mod:`dmhub.disturbance_models.document`).

MATLAB (.mat, version 5)
========================

``schema``, ``document_json`` (the whole JSON document, so the file re-imports), ``model_name``, ``item``,
``version_number``, ``content_sha256``, ``axes`` (cell array of axis names), ``conditions`` (struct; NaN
where not stated) and ``representations`` (cell array of structs, one per axis, the fields of the JSON
objects; null → empty matrix). A list of equal-length number lists — the ``values`` of a
``speed_spectrum``, one row per speed — is a 2-D double matrix (n_speed × n_freq).
"""

from __future__ import annotations

import io
import json
import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from dmhub.disturbance_models.document_fields import (
    DYNAMICS_FIELD_UNITS,
    cross_arrays,
    cross_unit,
    field_units,
    is_number_matrix,
)


def _cross_mat(raw: Mapping[str, Any]) -> dict[str, Any]:
    csd, phase, coherence = cross_arrays(raw)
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


def _mat_value(value: Any) -> Any:
    if value is None:
        return np.zeros((0, 0))
    if isinstance(value, Mapping):
        return {str(k): _mat_value(v) for k, v in value.items()}
    if isinstance(value, list):
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            return np.asarray(value, dtype=np.float64)
        if is_number_matrix(value):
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
