"""The fields of the representation kinds in the exchange formats: what each means, the unit of each
numeric field of the dynamics kinds, the units of the cross-spectral matrix, and the shapes of values the
binary writers tell apart. Shared by the JSON document (:mod:`dmhub.disturbance_models.document`), its
JSON Schema, the CSV, MAT and HDF5 writers (``export_csv``, ``export_mat``, ``export_hdf5``) and the
derived unit blocks (:mod:`dmhub.disturbance_models.system_blocks`).

Dynamics models (§6.3.3)
========================

The kinds of :mod:`dmhub.science.dynamics.representations` travel in every format: their fields are those
of their ``to_dict()`` (:data:`REPRESENTATION_FIELDS`, from the science's ``FIELD_DESCRIPTIONS``), the JSON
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

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray

from dmhub.science.cross_spectra import CrossSpectralMatrix
from dmhub.science.dynamics.representations import FIELD_DESCRIPTIONS as DYNAMICS_FIELD_DESCRIPTIONS

#: Fields of each representation kind (besides ``kind`` and ``version``): type and meaning.
REPRESENTATION_FIELDS: dict[str, dict[str, str]] = {
    "line_spectrum": {
        "axis": "component (Fx … Mz)",
        "unit": "unit of the disturbance (N, N m)",
        "freq_hz": "list: line frequencies f_k [Hz], > 0, increasing",
        "amplitude": "list: A_k [unit] in the sense of amplitude_meaning",
        "amplitude_meaning": "'0-p worst window', '3sigma' or 'rms' (§6.3.1.2(1))",
        "phase_rad": "list or null: φ_k [rad] of A_k sin(2π f_k t + φ_k)",
        "labels": "list of strings (may be empty): 1N, cage …",
        "variation": "variation record or null",
    },
    "continuous_spectrum": {
        "axis": "component",
        "unit": "unit of the disturbance",
        "form": "'psd' [unit²/Hz], 'narrowband_rms' [unit rms per Δf] or 'amplitude_phase' [unit 0-p per Δf]",
        "freq_hz": "list: frequencies f_i [Hz], >= 0, increasing",
        "values": "list: values in the form's quantity",
        "delta_f_hz": "bin width Δf [Hz] (null for a PSD)",
        "phase_rad": "list or null: ∠Y(f_i) [rad] (amplitude_phase only)",
        "interpolation": "'linear' or 'log-log' between the f_i",
        "variation": "variation record or null",
    },
    "sine_series": {
        "axis": "component",
        "unit": "unit",
        "omega_rad_s": "list: ω_i [rad/s], increasing",
        "amplitude": "list: A_i [unit, 0-p]",
        "phase_rad": "list or null: φ_i [rad] of A_i sin(ω_i t + φ_i)",
    },
    "fourier_series": {
        "axis": "component",
        "unit": "unit",
        "period_s": "T [s]; ω_n = 2πn/T",
        "a0": "a_0 [unit] (the mean is a_0/2)",
        "a_n": "list: a_1 … a_N [unit] (cosine terms)",
        "b_n": "list: b_1 … b_N [unit] (sine terms)",
    },
    "ideal_waveform": {
        "axis": "component",
        "unit": "unit of the torque/force",
        "shape": "'step', 'impulse', 'ramp', 'rectangular' or 'trapezoidal' (fig. 9.2-3)",
        "amplitude": "a: step [unit], impulse [unit s], ramp [unit/s] (transients only)",
        "onset_s": "t_0 [s] of a transient",
        "pulse_width_s": "impulse sampling width [s] or null",
        "h_m": "plateau h_M of the momentum profile [unit s]",
        "tau_m_s": "τ_M [s]",
        "tau_0_s": "rise/fall time τ_0 [s] (trapezoidal)",
        "period_s": "T [s]",
        "output": "'torque' (dh_D/dt) or 'angular_momentum' (h_D)",
    },
    "measured_waveform": {
        "axis": "component",
        "unit": "unit",
        "fs_hz": "sampling rate [Hz]",
        "samples": "list: the record [unit]",
        "t0_s": "time of the first sample [s]",
        "max_abs": "derived: max |x| [unit] (written by the export, ignored on import)",
        "max_rate_per_s": "derived: max |dx/dt| [unit/s] (written by the export, ignored on import)",
    },
    "statistics": {
        "axis": "component",
        "unit": "unit",
        "mean": "① mean [unit]",
        "sigma": "② σ [unit]",
        "three_sigma": "③ 3σ [unit]",
        "rms": "④ RMS [unit]",
        "time_rate_value": "⑤ value not exceeded for time_rate_fraction of the time [unit]",
        "zero_to_peak": "⑥ (max − min)/2 [unit]",
        "peak_to_peak": "⑦ max − min [unit]",
        "sigma_form": "'time-series' (1/N) or 'set' (1/(N−1))",
        "time_rate_fraction": "fraction of ⑤ (0.997)",
        "n_samples": "samples used, or null",
        "spike_exclusion": "how spikes were excluded ('none' …)",
    },
    "harmonic_model": {
        "axis": "component",
        "unit": "unit of the disturbance",
        "h": "list: harmonic numbers h_i (> 0)",
        "coefficient": "list: C_i in coefficient_unit, lines of 0-p amplitude C_i Ω² at h_i Ω/2π",
        "coefficient_unit": "derived from unit and speed_unit (kg m, kg m², N/Hz² …)",
        "speed_unit": "'rad/s' or 'Hz': the Ω of C_i Ω²",
        "phase_rad": "list or null: φ_i [rad]",
        "labels": "list of strings",
        "speed_min_rad_s": "lowest speed it may be evaluated at [rad/s] or null",
        "speed_max_rad_s": "highest speed [rad/s] or null",
    },
    "speed_spectrum": {
        "axis": "component",
        "unit": "unit of the disturbance",
        "form": "'psd' [unit²/Hz] or 'narrowband_rms' [unit rms per Δf]: the quantity of values",
        "speeds_rad_s": "list: the measured speeds Ω_j [rad/s], >= 0, increasing",
        "freq_hz": "list: frequencies f_i [Hz], >= 0, increasing, shared by every speed",
        "values": "list of rows, one per speed (n_speed × n_freq), in the form's quantity "
        "[(unit)²/Hz (psd) or unit rms per Δf (narrowband_rms)]; between two speeds each bin is "
        "interpolated linearly in PSD / rms², outside them the model is not defined",
        "delta_f_hz": "bin width Δf [Hz] (null for a PSD)",
        "sources": "list of strings, one per speed (may be empty): the run id or speed bin of each row",
        "variation": "variation record or null",
    },
    # the dynamics models of §6.3.3: the meanings are the science's
    **{kind: dict(fields) for kind, fields in DYNAMICS_FIELD_DESCRIPTIONS.items()},
}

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


# --- cross-spectral matrix -------------------------------------------------------------------------------


def cross_arrays(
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


# --- value shapes ----------------------------------------------------------------------------------------


def is_number_matrix(value: Any) -> bool:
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
