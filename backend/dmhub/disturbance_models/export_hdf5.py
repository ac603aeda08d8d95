"""The HDF5 export of a model version's document (:mod:`dmhub.disturbance_models.document`).

HDF5
====

Root attributes ``schema``, ``document_json``, ``content_sha256``; group ``/conditions`` (attributes);
one group ``/representations/<index>_<axis>`` per axis with the scalar fields as attributes (objects such as
``variation`` as JSON text, null as ``"null"``) and the list fields as datasets (numbers float64, strings
UTF-8; an empty list is an empty float dataset; a list of equal-length number lists — the ``values`` of a
``speed_spectrum`` — a 2-D float64 dataset, one row per speed). Written without timestamps, so the same
version gives the same bytes.
"""

from __future__ import annotations

import io
import json
from collections.abc import Mapping
from typing import Any

import h5py
import numpy as np

from dmhub.disturbance_models.document_fields import (
    DYNAMICS_FIELD_UNITS,
    cross_arrays,
    cross_unit,
    field_unit,
    field_units,
    is_number_matrix,
)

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
                ) or is_number_matrix(
                    value
                ):  # numbers; or one row of numbers per speed (speed_spectrum values)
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
    csd, phase, coherence = cross_arrays(raw)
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
