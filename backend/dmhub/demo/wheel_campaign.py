"""The demo campaign: a TYPE-M-like reaction wheel on a Kistler table (DOMAIN.md §6, §10.1.3.1), whose
dynamic imbalance is over the requirement (see DEMO_DYNAMIC_IMBALANCE_KG_M2).

Constant-speed runs from 500 to 4000 rpm with background runs before and after, synthesised by
:func:`dmhub.science.synth.synth_wheel_campaign` from the stated harmonic table of
:func:`~dmhub.science.synth.type_m_like_spec` (1N imbalance lines, 2N…, cage and outer-race lines, two
structural modes, sensor noise), written as ``.npz`` files and uploaded through the same ingest path as a
user's file. Idempotent: an existing demo wheel is left as it is.
"""

from __future__ import annotations

import math
import tempfile
import uuid
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.core.config import Settings
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.equipment import schemas as eq_schemas
from dmhub.equipment import service as eq_service
from dmhub.equipment.models import Equipment
from dmhub.measurements import schemas as m_schemas
from dmhub.measurements import service as m_service
from dmhub.measurements import uploads as m_uploads
from dmhub.science.synth import WheelSynthSpec, campaign_seed, synth_wheel_run, type_m_like_spec
from dmhub.science.units import rpm_to_rad_s

DEMO_WHEEL_NAME = "RW-M demo wheel"
DEMO_SPEEDS_RPM = (500, 1000, 1500, 2000, 2500, 3000, 3500, 4000)
DEMO_FS_HZ = 3000.0
DEMO_DURATION_S = 8.0
DEMO_SEED = 20261213
DEMO_DYNAMIC_IMBALANCE_KG_M2 = 2.4e-6
"""The demo EM unit's dynamic imbalance: 24 g·cm² (2.4×10⁻⁶ kg m²), over the 10.1 g·cm² (4×10⁻⁵/(2π)² kg m²)
that the TYPE-M torque requirement (4×10⁻⁵·f² N m) allows at 1N, so a reviewer sees Mx and My FAIL at every
speed (the static imbalance stays inside the force requirement, about 11 dB under it). The rest is
:func:`type_m_like_spec`."""


def demo_spec() -> WheelSynthSpec:
    """The harmonic table of the demo wheel (stated, so its analyses can be checked against it)."""
    import dataclasses

    return dataclasses.replace(type_m_like_spec(), dynamic_imbalance_kg_m2=DEMO_DYNAMIC_IMBALANCE_KG_M2)


@dataclass(frozen=True)
class DemoCampaign:
    equipment_id: uuid.UUID
    campaign_id: uuid.UUID
    run_ids: dict[str, uuid.UUID]
    created: bool


def _wheel_create() -> eq_schemas.EquipmentCreate:
    spec = demo_spec()
    assert spec.bearing is not None
    return eq_schemas.EquipmentCreate(
        kind="reaction_wheel",
        name=DEMO_WHEEL_NAME,
        type_designation="TYPE-M (synthetic)",
        serial="EM-001",
        build="EM",
        mass_properties=eq_schemas.MassProperties(
            mass_kg=5.0,
            cg_m=[0.0, 0.0, 0.06],
            inertia_kgm2=[[0.045, 0.0, 0.0], [0.0, 0.045, 0.0], [0.0, 0.0, 0.07]],
        ),
        properties=eq_schemas.WheelProperties(
            speed_min_rpm=-6000,
            speed_max_rpm=6000,
            rotor_izz_kgm2=0.032,
            rotor_irr_kgm2=0.018,
            angular_momentum_nms=20.0,
            bearing=eq_schemas.Bearing(
                ball_diameter_m=spec.bearing.ball_diameter_m,
                pitch_diameter_m=spec.bearing.pitch_diameter_m,
                contact_angle_deg=math.degrees(spec.bearing.contact_angle_rad),
                ball_count=spec.bearing.n_balls,
                rotating_ring=spec.rotating_ring,
            ),
        ),
    )


def _write_npz(path: Path, data: np.ndarray, fs_hz: float) -> None:
    np.savez(
        path,
        data=data,
        channel_names=np.array(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]),
        units=np.array(["N", "N", "N", "N m", "N m", "N m"]),
        fs_hz=np.array(fs_hz),
    )


def load_demo_campaign(
    session: Session,
    *,
    settings: Settings,
    project_id: uuid.UUID,
    organisation_id: uuid.UUID,
    actor_id: uuid.UUID | None,
) -> DemoCampaign:
    existing = session.scalar(
        select(Equipment).where(Equipment.project_id == project_id, Equipment.name == DEMO_WHEEL_NAME)
    )
    if existing is not None:
        campaigns = m_service.list_campaigns(session=session, equipment=existing)
        runs = m_service.list_runs(session=session, campaign=campaigns[0]) if campaigns else []
        return DemoCampaign(
            existing.id,
            campaigns[0].id if campaigns else uuid.UUID(int=0),
            {r.name: r.id for r in runs},
            created=False,
        )

    blobs = BlobStore(settings.blob_path)
    equipment = eq_service.create(
        session=session, project_id=project_id, organisation_id=organisation_id, data=_wheel_create()
    )
    campaign = m_service.create_campaign(
        session=session,
        equipment=equipment,
        data=m_schemas.CampaignCreate(
            name="Kistler table, constant speeds 500–4000 rpm",
            date="2026-11-16",  # type: ignore[arg-type]
            facility="Demo micro-vibration laboratory",
            method="dynamometer_6axis",
            setup=m_schemas.CampaignSetup(
                dynamometer_type="Kistler 9253B",
                sensor_count=4,
                geometry=m_schemas.KistlerGeometry(a_m=0.12, b_m=0.12, h_m=0.035, d_m=0.015),
                lowpass_hz=1000.0,
                jig="aluminium interface plate, 15 mm",
            ),
            notes="Synthetic data from dmhub.science.synth.type_m_like_spec (seed "
            f"{DEMO_SEED}); {DEMO_DURATION_S:g} s per run at {DEMO_FS_HZ:g} Hz.",
        ),
    )
    spec = demo_spec()
    quiet = type(spec)(sensor_noise_rms=spec.sensor_noise_rms, broadband_rms=spec.broadband_rms)
    run_ids: dict[str, uuid.UUID] = {}

    def upload(run_id_name: str, run: m_service.Run, data: np.ndarray, workdir: Path) -> None:
        path = workdir / f"{run_id_name.replace(' ', '_')}.npz"
        _write_npz(path, data, DEMO_FS_HZ)
        outcome = m_uploads.ingest_local_file(
            session=session,
            blobs=blobs,
            equipment=equipment,
            run=run,
            source=path,
            max_bytes=settings.max_upload_bytes,
            actor_id=actor_id,
        )
        if outcome.problem is not None:
            raise ProblemError(500, f"demo data could not be ingested: {outcome.problem.detail}")

    with tempfile.TemporaryDirectory() as tmp:
        workdir = Path(tmp)
        backgrounds = {}
        for k, label in enumerate(("before", "after")):
            bg = m_service.create_run(
                session=session,
                campaign=campaign,
                data=m_schemas.RunCreate(
                    name=f"background {label}",
                    role="background",
                    acquisition=m_schemas.Acquisition(
                        fs_hz=DEMO_FS_HZ, duration_s=DEMO_DURATION_S, lowpass_hz=1000.0
                    ),
                ),
            )
            noise = synth_wheel_run(
                quiet,
                1.0,
                fs_hz=DEMO_FS_HZ,
                duration_s=DEMO_DURATION_S,
                seed=campaign_seed(DEMO_SEED, 100 + k),
            ).data
            upload(bg.name, bg, noise, workdir)
            backgrounds[label] = bg
            run_ids[bg.name] = bg.id
        for k, rpm in enumerate(DEMO_SPEEDS_RPM):
            run = m_service.create_run(
                session=session,
                campaign=campaign,
                data=m_schemas.RunCreate(
                    name=f"{rpm} rpm",
                    condition=m_schemas.OperatingCondition(
                        speed_rpm=rpm, direction="cw", mode="constant_speed", temperature_c=22.0
                    ),
                    acquisition=m_schemas.Acquisition(
                        fs_hz=DEMO_FS_HZ, duration_s=DEMO_DURATION_S, lowpass_hz=1000.0
                    ),
                    background_before_id=backgrounds["before"].id,
                    background_after_id=backgrounds["after"].id,
                ),
            )
            synth = synth_wheel_run(
                spec,
                rpm_to_rad_s(rpm),
                fs_hz=DEMO_FS_HZ,
                duration_s=DEMO_DURATION_S,
                seed=campaign_seed(DEMO_SEED, k),
            )
            upload(run.name, run, synth.data, workdir)
            run_ids[run.name] = run.id
    return DemoCampaign(equipment.id, campaign.id, run_ids, created=True)
