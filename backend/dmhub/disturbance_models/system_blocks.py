"""The parts of an export a system analysis needs besides the representations (issue #17 item 5).

* :func:`equipment_block` — the interface frame, reference point and mass properties of the equipment, in
  SI and in the interface frame, with the 6×6 static mass matrix of eq. II.1-38 about the reference point;
* :func:`conditions_block` — the conditions of use with speeds in rad/s (rpm kept as a display value) and
  temperatures in °C named as such;
* :func:`representation_units` — the unit of every numeric field of a representation;
* :func:`phases_block` — per axis: whether the data define a phase, relative to what, and if not, why.

Everything here is derived from stored content: an import ignores it (and recomputes it on export).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

from dmhub.disturbance_models.document_fields import DYNAMICS_FIELD_UNITS, field_units
from dmhub.equipment.models import Equipment
from dmhub.figures.statistics import STATISTIC_NAMES
from dmhub.science.mass import static_mass_matrix
from dmhub.science.units import RAD_S_PER_RPM

COMPONENTS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
COMPONENT_UNITS = ("N", "N", "N", "N m", "N m", "N m")


def _matrix(a: Any) -> list[list[float]]:
    return [[float(v) for v in row] for row in a]


def equipment_block(equipment: Equipment) -> dict[str, Any]:
    """``model.equipment`` of the document: identity, interface frame and mass properties (null with a
    reason when the equipment record has none)."""
    interface = dict(equipment.interface or {})
    frame = {
        "name": "interface",
        "reference_point": interface.get("reference_point"),
        "axes": interface.get("axes"),
        "components": list(COMPONENTS),
        "component_units": list(COMPONENT_UNITS),
        "origin": "the reference point; forces act at it and torques are about it",
        "mechanical_frame": interface.get("mechanical_frame"),
        "origin_m": interface.get("origin_m"),
        "axes_in_mechanical_frame": interface.get("axes_in_mechanical_frame"),
        "units": {"origin_m": "m", "axes_in_mechanical_frame": "1"},
    }
    block: dict[str, Any] = {
        "id": str(equipment.id),
        "name": equipment.name,
        "kind": equipment.kind,
        "type_designation": equipment.type_designation,
        "serial": equipment.serial,
        "build": equipment.build,
        "interface_frame": frame,
        "mass_properties": None,
    }
    mp = equipment.mass_properties
    if not mp:
        block["mass_properties_missing"] = (
            "the equipment record has no mass properties (set mass_kg, cg_m, inertia_kgm2 on the equipment)"
        )
        return block
    about: Literal["centre_of_mass", "reference_point"] = (
        "centre_of_mass" if mp.get("inertia_about", "cg") == "cg" else "reference_point"
    )
    static = static_mass_matrix(float(mp["mass_kg"]), mp["cg_m"], mp["inertia_kgm2"], inertia_about=about)
    block["mass_properties"] = {
        "frame": "interface",
        "mass_kg": static.mass_kg,
        "centre_of_mass_m": [float(v) for v in static.centre_of_mass_m],
        "inertia_about_reference_point_kg_m2": _matrix(static.inertia_about_reference_kg_m2),
        "inertia_about_centre_of_mass_kg_m2": _matrix(static.inertia_about_centre_of_mass_kg_m2),
        "inertia_given_about": about,
        "inertia_convention": "tensor of eq. II.1-37: diagonal Ixx, Iyy, Izz; off-diagonal −∫x·y dm …",
        "static_mass_matrix": _matrix(static.matrix),
        "static_mass_matrix_order": list(COMPONENTS),
        "units": {
            "mass_kg": "kg",
            "centre_of_mass_m": "m",
            "inertia_about_reference_point_kg_m2": "kg m^2",
            "inertia_about_centre_of_mass_kg_m2": "kg m^2",
            "static_mass_matrix": "rows Fx Fy Fz [N], Mx My Mz [N m] per column ax ay az [m/s^2], "
            "αx αy αz [rad/s^2]: kg, kg m, kg m^2 blocks (eq. II.1-38)",
        },
    }
    return block


# --- conditions ----------------------------------------------------------------------------------------------

#: Keys of the exported conditions computed from the stored ones (ignored on import).
DERIVED_CONDITION_KEYS = ("speed_min_rad_s", "speed_max_rad_s", "units")

CONDITION_UNITS = {
    "speed_min_rad_s": "rad/s",
    "speed_max_rad_s": "rad/s",
    "speed_min_rpm": "rpm (display value: rad/s · 60/2π)",
    "speed_max_rpm": "rpm (display value: rad/s · 60/2π)",
    "temperature_min_c": "degC",
    "temperature_max_c": "degC",
}


def conditions_block(stored: Mapping[str, Any]) -> dict[str, Any]:
    """The stored conditions plus the speeds in rad/s and the unit of every field."""
    out: dict[str, Any] = {}
    for end in ("min", "max"):
        rpm = stored.get(f"speed_{end}_rpm")
        out[f"speed_{end}_rad_s"] = None if rpm is None else float(rpm) * RAD_S_PER_RPM
    out.update(stored)
    out["units"] = dict(CONDITION_UNITS)
    return out


def rpm_from_rad_s(value: float) -> float:
    """rad/s → rpm, rounded to 12 significant digits (so 1000 rpm reads back as 1000)."""
    return float(f"{value / RAD_S_PER_RPM:.12g}")


# --- units of the representation fields -----------------------------------------------------------------


def squared(unit: str) -> str:
    return f"({unit})^2" if " " in unit else f"{unit}^2"


def _value_unit(rep: Mapping[str, Any]) -> str:
    unit = str(rep.get("unit", ""))
    form = rep.get("form")
    if form == "psd":
        return f"{squared(unit)}/Hz"
    if form == "narrowband_rms":
        return f"{unit} rms"
    return f"{unit} 0-p"


_BY_NAME = {
    "freq_hz": "Hz",
    "delta_f_hz": "Hz",
    "fs_hz": "Hz",
    "phase_rad": "rad",
    "omega_rad_s": "rad/s",
    "speeds_rad_s": "rad/s",
    "speed_min_rad_s": "rad/s",
    "speed_max_rad_s": "rad/s",
    "period_s": "s",
    "onset_s": "s",
    "pulse_width_s": "s",
    "tau_m_s": "s",
    "tau_0_s": "s",
    "t0_s": "s",
    "h": "1",
    "time_rate_fraction": "1",
    "n_samples": "1",
}
#: Fields in the disturbance's own unit: the waveform, Fourier coefficients and the numbers of table 6.3.4-1.
_SAME_AS_UNIT = ("samples", "max_abs", "a0", "a_n", "b_n", *STATISTIC_NAMES)


def representation_units(rep: Mapping[str, Any]) -> dict[str, str]:
    """Field → unit of every numeric field present in ``rep`` (``"1"``: a pure number)."""
    kind = str(rep.get("kind"))
    unit = str(rep.get("unit", ""))
    if kind in DYNAMICS_FIELD_UNITS:
        found = field_units(rep)
        for name in ("phase_rad", "speed_min_rad_s", "speed_max_rad_s", "h", "spin_rate_hz"):
            if name in rep and name not in found:
                found[name] = _BY_NAME.get(name, "Hz")
        return found
    out: dict[str, str] = {}
    for key in rep:
        if key in _BY_NAME:
            out[key] = _BY_NAME[key]
        elif key in _SAME_AS_UNIT:
            out[key] = unit
        elif key == "max_rate_per_s":
            out[key] = f"{unit}/s"
        elif key == "values":
            out[key] = _value_unit(rep)
        elif key == "coefficient":
            out[key] = str(rep.get("coefficient_unit", ""))
        elif key == "amplitude":
            if kind == "line_spectrum":
                meaning = rep.get("amplitude_meaning")
                out[key] = f"{unit} rms" if meaning == "rms" else f"{unit} {meaning}"
            elif kind == "ideal_waveform":
                shape = rep.get("shape")
                out[key] = {"impulse": f"{unit} s", "ramp": f"{unit}/s"}.get(str(shape), unit)
            else:
                out[key] = f"{unit} 0-p"
        elif key == "h_m":
            out[key] = f"{unit} s"
    return out


# --- phases --------------------------------------------------------------------------------------------------

_NO_PHASE_BY_KIND = {
    "statistics": "statistics of a time series carry no phase (§6.3.4)",
    "speed_spectrum": "a PSD / narrowband RMS per speed carries no phase",
    "cryocooler_opposed_pair": "a dynamics model: the phases follow from its simulation",
    "stepper_drive": "a dynamics model: the phases follow from its simulation",
}
_IN_THE_WAVEFORM = ("measured_waveform", "ideal_waveform", "fourier_series")


def _details(provenance: Mapping[str, Any] | None) -> Mapping[str, Any]:
    raw = (provenance or {}).get("details")
    return raw if isinstance(raw, Mapping) else {}


def phases_block(doc: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Per axis: ``phase`` ``"given"`` (the field holding it and its reference) or ``"none"`` with the
    reason — the build's own reason where the provenance records one."""
    details = _details(doc.get("provenance"))
    method = str((doc.get("provenance") or {}).get("method", "manual"))
    cross = doc.get("cross_spectra")
    cross_axes = set(cross.get("channels", [])) if isinstance(cross, Mapping) else set()
    out: list[dict[str, Any]] = []
    for rep in doc["representations"]:
        axis, kind = str(rep["axis"]), str(rep["kind"])
        entry: dict[str, Any] = {"axis": axis, "kind": kind, "phase": "none", "field": None}
        entry["reference"] = None
        entry["reason"] = None
        build_phase = details.get(axis, {}).get("phases") if isinstance(details.get(axis), Mapping) else None
        harmonic = details.get("phases", {}).get(axis) if isinstance(details.get("phases"), Mapping) else None
        if kind in _IN_THE_WAVEFORM:
            entry.update(phase="given", field="(the waveform)", reference="t = 0 of the waveform")
        elif kind == "continuous_spectrum" and rep.get("form") != "amplitude_phase":
            if axis in cross_axes:
                entry.update(
                    phase="relative",
                    field="cross_spectra",
                    reference="relative phase between axes: arg S_ij of the cross-spectral matrix",
                    reason="an auto spectrum (PSD / narrowband RMS) has no absolute phase",
                )
            else:
                entry["reason"] = (
                    "an auto spectrum (PSD / narrowband RMS) has no phase, and this version has no "
                    "cross-spectral matrix (build it from spectrum analyses with cross_spectra to get the "
                    "relative phases between axes)"
                )
        elif kind in _NO_PHASE_BY_KIND:
            entry["reason"] = _NO_PHASE_BY_KIND[kind]
        elif "phase_rad" in rep:
            if rep.get("phase_rad") is not None:
                entry.update(phase="given", field="phase_rad")
                if isinstance(harmonic, Mapping):
                    entry["reference"] = harmonic.get("reference")
                elif isinstance(build_phase, str):
                    entry["reference"] = build_phase
                elif kind == "harmonic_model":
                    entry["reference"] = "φ_i of C_i Ω² sin(h_i Ω t + φ_i) as given"
                else:
                    entry["reference"] = "φ of A sin(2π f t + φ) at t = 0, as given"
            elif isinstance(harmonic, Mapping):
                entry["reason"] = harmonic.get("reason") or "the waterfall fits give no consistent phase"
            elif isinstance(build_phase, str):
                entry["reason"] = build_phase
            elif method == "manual":
                entry["reason"] = "entered without phases"
            else:
                entry["reason"] = f"the {method} build gave no phase for this axis"
        else:
            entry["reason"] = "this kind has no phase field"
        out.append(entry)
    return out
