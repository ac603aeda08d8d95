"""The demo system disturbance budget (issue #21): the demo wheel ×4 in a pyramid plus a cryocooler, on a
small analytic structure with a camera whose line of sight about x and y is judged against a 1 µrad
jitter requirement (T_j = 1 s).

* **sources** — a harmonic model of the demo wheel (RW-M: static imbalance 1×, its 2× harmonic, dynamic
  imbalance 1×, m = C·Ω²; approved), installed four times in a pyramid (group ``RWA``, spin axes 60° from
  +z, azimuths 45°, 135°, 225°, 315°); a cryocooler (CC-1, drive 45 Hz: axial lines at 45, 90 and 135 Hz,
  small moments, a broadband lateral PSD; approved) on a bracket at (0, 0.4, 0.6) m;
* **structure** — :func:`demo_structure`: a camera bench (tilts θx, θy) coupled to a panel (z), from its
  mass, damping and stiffness matrices, so its FRF is exact; the bench's θx mode (44 Hz) sits next to the
  cryocooler's drive, which is why the nominal scenario fails;
* **evaluation point** ``camera`` with outputs ``los_x`` and ``los_y`` [rad], each with a jitter
  requirement over T_j = 1 s of 1 µrad;
* **scenarios** — ``nominal``: wheels at 3000 rpm and the cryocooler on (fails: the cryocooler dominates;
  its allocation scale brings the camera back under 1 µrad); ``wheel speed sweep``: the four wheels swept
  together over 1000 … 4000 rpm in 250 rpm steps with the cryocooler on.

The models go through the review workflow (submit, start review, approve) with complete description
documents. Idempotent: nothing is created twice.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from typing import Any

import numpy as np
from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.auth.models import User
from dmhub.budget import schemas as b_schemas
from dmhub.budget import service as b_service
from dmhub.budget import transfer_files
from dmhub.budget.models import (
    BudgetEvaluationPoint,
    BudgetInstallation,
    BudgetScenario,
    BudgetTransferFunction,
)
from dmhub.core.config import Settings
from dmhub.core.principal import Principal
from dmhub.core.storage import BlobStore
from dmhub.demo.service import DemoData
from dmhub.demo.wheel_campaign import DEMO_WHEEL_NAME, _wheel_create
from dmhub.disturbance_models import schemas as dm_schemas
from dmhub.disturbance_models import service as dm_service
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.equipment import schemas as eq_schemas
from dmhub.equipment import service as eq_service
from dmhub.equipment.models import Equipment
from dmhub.model_documents import service as doc_service
from dmhub.model_documents.schemas import DocumentWrite
from dmhub.science.budget.lumped_structure import LumpedStructure
from dmhub.science.representations import ContinuousSpectrum, HarmonicModel, LineSpectrum

WHEEL_MODEL_NAME = "RW-M harmonic model (budget)"
CRYO_NAME = "CC-1 demo cryocooler"
CRYO_MODEL_NAME = "CC-1 disturbance lines (budget)"
CRYO_DRIVE_HZ = 45.0
#: static imbalance [kg m] and dynamic imbalance [kg m²] of the wheel's harmonic model
STATIC_IMBALANCE_KG_M = 3.0e-7
DYNAMIC_IMBALANCE_KG_M2 = 2.0e-8
PYRAMID_TILT_DEG = 60.0
JITTER_WINDOW_S = 1.0
JITTER_LIMIT_RAD = 1.0e-6
NOMINAL = "nominal"
SWEEP = "wheel speed sweep"
TF_NAME = "demo analytic structure"
TF_GRID_HZ = (1.0, 500.0, 2000)  # first, last, points (linear)


@dataclass(frozen=True)
class DemoBudget:
    wheel_model_id: uuid.UUID
    cryo_model_id: uuid.UUID
    installation_ids: dict[str, uuid.UUID]
    point_id: uuid.UUID
    scenario_ids: dict[str, uuid.UUID]
    transfer_function_id: uuid.UUID
    changes: int


# --- the science of the demo ------------------------------------------------------------------------------


def demo_structure() -> LumpedStructure:
    """The camera bench (θx, θy; J = 5 kg m²) on a panel (z; 20 kg): θx mode near 44 Hz, θy near 70 Hz,
    the panel near 30 Hz, coupled; Rayleigh damping D = β·K (ζ = 2 % at 50 Hz). Inputs: Mx → θx, My → θy,
    Fz → z and the lateral forces through a 0.3 m lever (Fy → −θx, Fx → +θy). Outputs: LOS x = θx +
    0.002·z (the panel's motion seen by the camera), LOS y = θy."""
    j, m = 5.0, 20.0
    w = 2.0 * np.pi * np.array([44.0, 70.0, 30.0])
    k_x, k_y, k_z = j * w[0] ** 2, j * w[1] ** 2, m * w[2] ** 2
    k_c = 0.05 * np.sqrt(k_x * k_z)
    stiffness = np.array([[k_x + k_c, 0.0, -k_c], [0.0, k_y, 0.0], [-k_c, 0.0, k_z + k_c]])
    mass = np.diag([j, j, m])
    beta = 2.0 * 0.02 / (2.0 * np.pi * 50.0)
    lever = 0.3
    B = np.zeros((3, 6))
    B[0, 3], B[0, 1] = 1.0, -lever
    B[1, 4], B[1, 0] = 1.0, lever
    B[2, 2] = 1.0
    C = np.array([[1.0, 0.0, 0.002], [0.0, 1.0, 0.0]])
    return LumpedStructure(
        mass=mass, damping=beta * stiffness, stiffness=stiffness, input_matrix=B, output_matrix=C
    )


def demo_grid() -> np.ndarray:
    lo, hi, n = TF_GRID_HZ
    return np.linspace(lo, hi, int(n))


def wheel_representations() -> list[dict[str, Any]]:
    u_s, u_d = STATIC_IMBALANCE_KG_M, DYNAMIC_IMBALANCE_KG_M2
    table: dict[str, tuple[str, tuple[float, ...], tuple[float, ...]]] = {
        "Fx": ("N", (1.0, 2.0), (u_s, 0.05 * u_s)),
        "Fy": ("N", (1.0, 2.0), (u_s, 0.05 * u_s)),
        "Fz": ("N", (1.0, 3.1), (0.2 * u_s, 0.1 * u_s)),
        "Mx": ("N m", (1.0,), (u_d,)),
        "My": ("N m", (1.0,), (u_d,)),
        "Mz": ("N m", (2.0,), (0.05 * u_d,)),
    }
    return [
        HarmonicModel(axis=axis, unit=unit, h=h, coefficient=c, speed_unit="rad/s").to_dict()
        for axis, (unit, h, c) in table.items()
    ]


def cryocooler_representations() -> list[dict[str, Any]]:
    f0 = CRYO_DRIVE_HZ
    lines = {
        "Fz": ("N", (0.3, 0.08, 0.03)),
        "Mx": ("N m", (0.004, 0.001, 0.0005)),
        "My": ("N m", (0.004, 0.001, 0.0005)),
        "Mz": ("N m", (0.002, 0.0005, 0.0002)),
    }
    out = [
        LineSpectrum(
            axis=axis,
            unit=unit,
            freq_hz=(f0, 2 * f0, 3 * f0),
            amplitude=amp,
            amplitude_meaning="0-p worst window",
        ).to_dict()
        for axis, (unit, amp) in lines.items()
    ]
    for axis in ("Fx", "Fy"):
        out.append(
            ContinuousSpectrum(
                axis=axis, unit="N", form="psd", freq_hz=(1.0, 500.0), values=(1e-6, 1e-6)
            ).to_dict()
        )
    return out


def demo_transfer_function(labels: list[str]) -> transfer_files.TransferData:
    """H of :func:`demo_structure` for every installation: the wrench about the spacecraft reference point
    (the same 2 × 6 block for each installation; its T carries the geometry)."""
    f = demo_grid()
    block = demo_structure().frf(f)
    H = np.concatenate([block] * len(labels), axis=2)
    dofs = transfer_files.DOFS
    inputs = tuple(f"{lab}.{d}" for lab in labels for d in dofs)
    units = tuple(
        tuple("rad/N" if d.startswith("F") else "rad/(N m)" for _ in labels for d in dofs) for _ in range(2)
    )
    return transfer_files.TransferData(
        f_hz=f, H=H, outputs=("camera.los_x", "camera.los_y"), inputs=inputs, units=units
    )


# --- loading ----------------------------------------------------------------------------------------------


def _principal(session: Session, user_id: uuid.UUID | None) -> Principal | None:
    user = session.get(User, user_id) if user_id is not None else None
    return Principal.cli(user) if user is not None else None


def _document(model: DisturbanceModel, version: ModelVersion, what: str) -> DocumentWrite:
    fields = [f.as_dict() for f in doc_service.electronic_fields(version)]
    return DocumentWrite.model_validate(
        {
            "title": f"{model.name} — disturbance model description, version {version.number}",
            "sections": {
                "overview": f"{what}: the demonstration source of the system disturbance budget.",
                "requirements": "Disturbance vibration at the mounting interface, six components.",
                "representation": "Lines (0-p) and, where stated, a one-sided PSD, in the interface frame.",
                "usage": "Install it in the spacecraft configuration; the budget propagates it to the payload.",
            },
            "fields": fields,
        }
    )


def _approved_model(
    session: Session,
    *,
    equipment: Equipment,
    name: str,
    what: str,
    representations: list[dict[str, Any]],
    conditions: dm_schemas.Conditions,
    supplier_id: uuid.UUID | None,
    reviewer_id: uuid.UUID | None,
    item: str = "disturbance_vibration",
) -> tuple[DisturbanceModel, int]:
    from dmhub.reviews import service as reviews

    model = session.scalar(
        select(DisturbanceModel).where(
            DisturbanceModel.equipment_id == equipment.id, DisturbanceModel.name == name
        )
    )
    if model is not None:
        return model, 0
    model = dm_service.create_model(
        session=session,
        equipment=equipment,
        data=dm_schemas.ModelCreate(item=item, name=name, description=what),
        actor_id=supplier_id,
    )
    version = dm_service.create_version(
        session=session,
        model=model,
        new=dm_service.NewVersion(
            representations=representations,
            conditions=conditions.model_dump(mode="json"),
            variation=None,
            provenance={"method": "manual", "sources": [], "parameters": {"loader": "dmhub.demo.budget"}},
            notes=what,
        ),
        actor_id=supplier_id,
    )
    doc_service.save(session, version=version, data=_document(model, version, what), actor_id=supplier_id)
    session.flush()
    supplier, reviewer = _principal(session, supplier_id), _principal(session, reviewer_id)
    for action in ("submit", "start_review", "approve"):
        reviews.apply_transition(
            session=session,
            version=version,
            model=model,
            action=action,
            actor=supplier if action == "submit" else reviewer,
            reason="Demo budget source: approved for the system analysis." if action == "approve" else "",
            access=None,
        )
        session.refresh(version)
    return model, 1


def _equipment(session: Session, project_id: uuid.UUID, name: str) -> Equipment | None:
    return session.scalar(select(Equipment).where(Equipment.project_id == project_id, Equipment.name == name))


def load_demo_budget(session: Session, *, settings: Settings, demo: DemoData) -> DemoBudget:
    """Create what is missing of the demo budget (see the module docstring); idempotent."""
    project_id = demo.project_id
    changes = 0
    wheel = _equipment(session, project_id, DEMO_WHEEL_NAME)
    if wheel is None:
        wheel = eq_service.create(
            session=session,
            project_id=project_id,
            organisation_id=demo.organisation_ids["supplier_a"],
            data=_wheel_create(),
        )
        changes += 1
    cryo = _equipment(session, project_id, CRYO_NAME)
    if cryo is None:
        cryo = eq_service.create(
            session=session,
            project_id=project_id,
            organisation_id=demo.organisation_ids["supplier_b"],
            data=eq_schemas.EquipmentCreate(
                kind="cryocooler",
                name=CRYO_NAME,
                type_designation="pulse-tube (synthetic)",
                serial="CC-001",
                build="EM",
                properties=eq_schemas.CryocoolerProperties(drive_frequency_hz=CRYO_DRIVE_HZ),
            ),
        )
        changes += 1
    reviewer_id = demo.user_ids.get("reviewer")
    wheel_model, n = _approved_model(
        session,
        equipment=wheel,
        name=WHEEL_MODEL_NAME,
        what="Harmonic model of the RW-M demo wheel (imbalances, m = C·Ω²)",
        # its own requirement item: approving it must not supersede the approved "RW-A disturbance lines"
        # of the same wheel (one approved version per equipment and item)
        item="imbalance",
        representations=wheel_representations(),
        conditions=dm_schemas.Conditions(speed_min_rpm=0.0, speed_max_rpm=6000.0, mode="constant speed"),
        supplier_id=demo.user_ids.get("supplier_a"),
        reviewer_id=reviewer_id,
    )
    changes += n
    cryo_model, n = _approved_model(
        session,
        equipment=cryo,
        name=CRYO_MODEL_NAME,
        what=f"Lines of the CC-1 demo cryocooler at its {CRYO_DRIVE_HZ:g} Hz drive, and its lateral noise",
        representations=cryocooler_representations(),
        conditions=dm_schemas.Conditions(mode=f"nominal drive {CRYO_DRIVE_HZ:g} Hz"),
        supplier_id=demo.user_ids.get("supplier_b"),
        reviewer_id=reviewer_id,
    )
    changes += n

    existing = {
        i.label: i
        for i in session.scalars(
            select(BudgetInstallation).where(BudgetInstallation.project_id == project_id)
        )
    }
    wanted: list[b_schemas.InstallationCreate] = []
    for k in range(4):
        angle = 45.0 + 90.0 * k
        x, y = np.cos(np.radians(angle)) * 0.5, np.sin(np.radians(angle)) * 0.5
        wanted.append(
            b_schemas.InstallationCreate(
                label=f"RW{k + 1}",
                group="RWA",
                model_id=wheel_model.id,
                position_m=(float(x), float(y), -0.2),
                euler_deg=b_schemas.EulerAngles(pitch_deg=PYRAMID_TILT_DEG, yaw_deg=angle),
                description=f"reaction wheel {k + 1} of the pyramid",
            )
        )
    wanted.append(
        b_schemas.InstallationCreate(
            label="CC1", model_id=cryo_model.id, position_m=(0.0, 0.4, 0.6), description="cryocooler bracket"
        )
    )
    actor = demo.user_ids.get("reviewer")
    for data in wanted:
        if data.label not in existing:
            existing[data.label] = b_service.create_installation(
                session=session, project_id=project_id, data=data, actor_id=actor
            )
            changes += 1
    ids = {label: row.id for label, row in existing.items()}

    point = session.scalar(
        select(BudgetEvaluationPoint).where(
            BudgetEvaluationPoint.project_id == project_id, BudgetEvaluationPoint.name == "camera"
        )
    )
    if point is None:
        jitter = b_schemas.StabilityRequirement(
            metric="jitter", window_s=JITTER_WINDOW_S, limit=JITTER_LIMIT_RAD
        )
        point = b_service.create_point(
            session=session,
            project_id=project_id,
            data=b_schemas.EvaluationPointCreate(
                name="camera",
                description="line of sight of the camera about the spacecraft x and y axes",
                outputs=[
                    b_schemas.EvaluationOutput(
                        name=n, quantity="los_angle", unit="rad", requirements=[jitter]
                    )
                    for n in ("los_x", "los_y")
                ],
            ),
            actor_id=actor,
        )
        changes += 1

    scenarios = {
        s.name: s
        for s in session.scalars(select(BudgetScenario).where(BudgetScenario.project_id == project_id))
    }
    specs = {
        NOMINAL: [
            b_schemas.ScenarioEntry(installation_id=ids[f"RW{k + 1}"], speed_rpm=3000.0) for k in range(4)
        ],
        SWEEP: [
            b_schemas.ScenarioEntry(
                installation_id=ids[f"RW{k + 1}"], speed_range_rpm=(1000.0, 4000.0), speed_step_rpm=250.0
            )
            for k in range(4)
        ],
    }
    for name, entries in specs.items():
        if name in scenarios:
            continue
        scenarios[name] = b_service.create_scenario(
            session=session,
            project_id=project_id,
            data=b_schemas.ScenarioCreate(
                name=name,
                description="the four wheels and the cryocooler",
                entries=[*entries, b_schemas.ScenarioEntry(installation_id=ids["CC1"])],
            ),
            actor_id=actor,
        )
        changes += 1

    tf = session.scalar(
        select(BudgetTransferFunction).where(
            BudgetTransferFunction.project_id == project_id, BudgetTransferFunction.name == TF_NAME
        )
    )
    if tf is None:
        labels = [i.label for i in b_service.all_installations(session, project_id)]
        data = demo_transfer_function(labels)
        info = BlobStore(settings.blob_path).write_bytes(transfer_files.to_hdf5_bytes(data))
        tf = BudgetTransferFunction(
            id=uuid.uuid4(),
            project_id=project_id,
            name=TF_NAME,
            description="the exact FRF of dmhub.demo.budget.demo_structure (mass, damping, stiffness)",
            source_format="hdf5",
            filename="demo_structure.h5",
            sha256=info.sha256,
            size_bytes=info.size_bytes,
            n_freq=int(data.f_hz.size),
            f_min_hz=float(data.f_hz[0]),
            f_max_hz=float(data.f_hz[-1]),
            outputs=list(data.outputs),
            inputs=list(data.inputs),
            units=[list(r) for r in data.units],
            has_structure_mass=False,
            has_source_mass=False,
            created_by_id=actor,
        )
        session.add(tf)
        changes += 1
    session.flush()
    return DemoBudget(
        wheel_model_id=wheel_model.id,
        cryo_model_id=cryo_model.id,
        installation_ids=ids,
        point_id=point.id,
        scenario_ids={name: s.id for name, s in scenarios.items()},
        transfer_function_id=tf.id,
        changes=changes,
    )
