"""Permission-matrix entries for the dynamics routes (see tests/auth/matrix.py).

The world's wheel of supplier A gets a bearing geometry and mass properties (for the bearing-frequency and
static-mass routes), and a ``wheel_fit`` result of supplier A is made by the real result builder of the job
kind (:func:`dmhub.dynamics.kinds.wheel_fit_result`) from a small synthetic waterfall, its blob written to
the app's blob store, so every results route — get, data, figure, lines — has a real result to answer with.
"""

from __future__ import annotations

import math
import uuid
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from dmhub.analyses.results import write_result_blob
from dmhub.core.storage import BlobStore
from dmhub.dynamics.kinds import Waterfall, wheel_fit_result
from dmhub.dynamics.models import DynamicsResult
from dmhub.dynamics.schemas import WheelFitParams
from dmhub.equipment.models import Equipment
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World
from tests.equipment.matrix_entries import _equipment_of_supplier_a

STRUCTURE = {
    "rotor_mass_kg": 3.0,
    "radial_stiffness_n_m": 2e7,
    "i_rr_kg_m2": 0.011,
    "i_zz_kg_m2": 0.0195,
    "rocking_stiffness_n_m_rad": 9e3,
}


def _dynamics_of_supplier_a(session: Session, world: World) -> None:
    equipment = session.get(Equipment, world.extra["equipment_id"])
    assert equipment is not None
    equipment.properties_si = {
        "kind": "wheel",
        "speed_min_rad_s": -600.0,
        "speed_max_rad_s": 600.0,
        "bearing": {
            "ball_diameter_m": 0.00635,
            "pitch_diameter_m": 0.0385,
            "contact_angle_rad": math.radians(15.0),
            "ball_count": 12,
            "rotating_ring": "inner",
        },
    }
    equipment.mass_properties = {
        "mass_kg": 5.0,
        "cg_m": [0.0, 0.0, 0.05],
        "inertia_kgm2": [[0.04, 0.0, 0.0], [0.0, 0.04, 0.0], [0.0, 0.0, 0.06]],
        "inertia_about": "cg",
    }
    # a waterfall of one 1N line A = U·Ω² (U = 2e-6 kg m) over a flat floor, four speeds
    df = 0.5
    freq = np.arange(0.0, 200.0, df)
    speeds = np.array([100.0, 200.0, 300.0, 400.0])
    psd = np.full((1, speeds.size, freq.size), 1e-10)
    for k, speed in enumerate(speeds):
        psd[0, k, round(speed / (2 * math.pi) / df)] += (2e-6 * speed**2) ** 2 / 2 / df
    wf = Waterfall(speeds, freq, psd, df, ("Fx",), ("N",), {"kind": "matrix"})
    params = WheelFitParams(run_ids=[uuid.uuid4(), uuid.uuid4()], components=["Fx"])
    result, resolved, summary = wheel_fit_result(
        wf, params, equipment_id=equipment.id, equipment_name=equipment.name, progress=lambda f, m: None
    )
    sha, size = write_result_blob(result, BlobStore(world.extra["settings"].blob_path))
    row = DynamicsResult(
        id=uuid.uuid4(),
        project_id=equipment.project_id,
        equipment_id=equipment.id,
        organisation_id=equipment.organisation_id,
        kind="wheel_fit",
        job_id=None,
        params=params.model_dump(mode="json"),
        resolved=resolved,
        inputs=[],
        software_version="matrix",
        summary=summary,
        result_sha256=sha,
        result_size_bytes=size,
    )
    session.add(row)
    session.flush()
    world.extra["dynamics_result_id"] = row.id


WORLD_SETUP = [_equipment_of_supplier_a, _dynamics_of_supplier_a]

PATH_TARGETS = {
    # supplier A's fit: the other supplier may not see another organisation's results.
    "dynamics_result_id": PathTarget(
        lambda w, p: str(w.extra["dynamics_result_id"]), PROJECT_MEMBERS - {"supplier_b"}
    ),
}


def _json(body: dict[str, Any]) -> Any:
    return lambda w, p: {"json": body}


def _query(params: dict[str, Any]) -> Any:
    return lambda w, p: {"params": params}


def _evaluate(w: World, p: Persona) -> dict[str, Any]:
    return {
        "json": {
            "representation": {
                "kind": "isolated_gyro_lines",
                "axis": "Fx",
                "unit": "N",
                "spin_rate_hz": [155.0],
                "imbalance_force_n": [0.01],
                "natural_freq_hz": 60.0,
                "damping_ratio": 0.1,
            }
        }
    }


SAMPLES = {
    "dynamics_bearing_frequencies": _query({"speed_rpm": 3000}),
    "dynamics_results_lines": _query({"component": "Fx", "speed_rpm": 2500}),
    "dynamics_whirl": _json({"structure": STRUCTURE, "speeds_rpm": [0, 3000]}),
    "dynamics_campbell": _json(
        {"structure": STRUCTURE, "speed_max_rpm": 6000, "n_speeds": 51, "figure": False}
    ),
    "dynamics_isolator": _json({"natural_freq_hz": 60.0, "damping_ratio": 0.1, "n_points": 10}),
    "dynamics_cryocooler": _json(
        {
            "drive_freq_hz": 50.0,
            "mass_kg": 0.5,
            "damping_n_s_m": 20.0,
            "stiffness_n_m": 4e4,
            "force_amplitude_n": 30.0,
        }
    ),
    "dynamics_stepper": _json(
        {
            "pulse_rate_hz": 20.0,
            "pulse_width_s": 0.01,
            "motor_model": "torque_pulse",
            "pulse_torque_n_m": 0.05,
            "motor_inertia_kg_m2": 2e-5,
            "load_inertia_kg_m2": 5.0,
            "gear_stiffness_n_m_rad": 5e4,
            "gear_damping_n_m_s_rad": 60.0,
            "settle_s": 0.1,
            "fs_hz": 1000.0,
            "duration_s": 0.2,
            "f_max_hz": 60.0,
        }
    ),
    "dynamics_evaluate": _evaluate,
    # the measurements' matrix recording: 12 noise channels Fx1 … Fz4 at 200 Hz (2 s)
    "dynamics_loss_torque": _json(
        {"tach_channel": "Fx1", "pulses_per_rev": 1, "i_zz_kg_m2": 0.02, "band_hz": None}
    ),
    "dynamics_zero_crossing": _json(
        {"torque_channel": "Fx1", "speed_channel": "Fx2", "speed_unit": "rad/s", "window_rad_s": 10.0}
    ),
    "dynamics_isolator_identify": _json(
        {
            "freq_hz": [20.0, 40.0, 55.0, 60.0, 65.0, 80.0, 120.0],
            "transmissibility": [1.12, 1.9, 4.0, 5.1, 4.1, 1.6, 0.36],
        }
    ),
    "dynamics_coupled_response": _json(
        {
            "freq_hz": [10.0],
            "structure_dynamic_mass": {"re": [[[40.0]]]},
            "source_dynamic_mass": {"re": [[[8.0]]]},
            "blocked_force": {"re": [[1.0]]},
            "dof_per_source": 1,
        }
    ),
    "dynamics_dynamic_mass": _json(
        {
            "freq_hz": [1.0, 10.0],
            "static_mass": [[5.0]],
            "modes": [{"natural_freq_hz": 18.0, "damping_ratio": 0.02, "effective_mass": [[3.0]]}],
        }
    ),
    "dynamics_coupled_response_hdf5": lambda w, p: {
        "params": {"filename": "coupled.h5", "dof_per_source": 1},
        "content": _coupled_h5(),
    },
}


def _coupled_h5() -> bytes:
    import io

    import h5py

    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f["freq_hz"] = np.array([10.0])
        f["structure_dynamic_mass"] = np.array([[[40.0 + 1.0j]]])
        f["source_dynamic_mass"] = np.array([[[8.0]]])
        f["blocked_force"] = np.array([[1.0]])
    return buf.getvalue()
