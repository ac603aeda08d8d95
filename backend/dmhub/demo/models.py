"""The demo disturbance model: "RW-A disturbance lines" of the demo wheel, with complete description
documents, one version approved and the next in review, and a compliance result that fails.

The lines are the demo wheel's own harmonics at 3000 rpm (50 Hz), taken from the harmonic table the demo
campaign is synthesised from (:func:`dmhub.demo.wheel_campaign.demo_spec`): f = h·Ω/2π and the 0-p
amplitude C·Ω²·|G(f)| (G: the structural modes of the synthetic wheel) — the values a line extraction
of the 3000 rpm run recovers (it has the same noise-free truth), without running one here.

* **version 1** — the design estimate (:func:`dmhub.science.synth.type_m_like_spec`, dynamic imbalance
  4 g·cm²), approved by the demo reviewer;
* **version 2** — the EM unit as measured (dynamic imbalance 24 g·cm², the campaign's
  :data:`~dmhub.demo.wheel_campaign.DEMO_DYNAMIC_IMBALANCE_KG_M2`), submitted and in review; only the
  Mx and My 1N lines differ from version 1, and its compliance check against the TYPE-M requirement
  FAILs on Mx and My at 50 Hz (written here like the compliance job writes it).

Transitions go through :func:`dmhub.reviews.service.apply_transition` (trusted, ``access=None``).
Idempotent: every step is skipped when already done, so a second run changes nothing and a run after an
interrupted one finishes the rest.
"""

from __future__ import annotations

import dataclasses
import math
import uuid
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.auth.models import User
from dmhub.core.config import Settings
from dmhub.core.principal import Principal
from dmhub.core.storage import BlobStore
from dmhub.demo.wheel_campaign import DEMO_FS_HZ, DEMO_SEED, DemoCampaign, demo_spec
from dmhub.disturbance_models import schemas as dm_schemas
from dmhub.disturbance_models import service as dm_service
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.equipment.models import Equipment
from dmhub.measurements.models import Recording
from dmhub.model_documents import service as doc_service
from dmhub.model_documents.schemas import DocumentWrite
from dmhub.science.representations import LineSpectrum
from dmhub.science.synth import WheelSynthSpec, synth_wheel_run, type_m_like_spec
from dmhub.science.units import rpm_to_rad_s

DEMO_MODEL_NAME = "RW-A disturbance lines"
DEMO_MODEL_SPEED_RPM = 3000.0
AXES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
_LABELS = {
    "static imbalance": "1N (static imbalance)",
    "dynamic imbalance": "1N (dynamic imbalance)",
    "cage": "cage (FTF)",
    "outer_race": "outer race (BPFO)",
    "inner_race": "inner race (BPFI)",
    "ball_spin": "ball spin (BSF)",
}


@dataclass(frozen=True)
class DemoModels:
    model_id: uuid.UUID
    version_ids: dict[int, uuid.UUID]
    states: dict[int, str]
    compliance_id: uuid.UUID | None
    changes: int
    notes: list[str] = field(default_factory=list)


# --- the lines -------------------------------------------------------------------------------------------


def _significant(x: float, digits: int = 4) -> float:
    if x == 0 or not math.isfinite(x):
        return x
    return float(f"{x:.{digits - 1}e}")


def _label(raw: str, h: float) -> str:
    if raw in _LABELS:
        return _LABELS[raw]
    if raw.startswith("harmonic "):
        return f"{h:g}N"
    return raw


def wheel_lines(spec: WheelSynthSpec, speed_rpm: float) -> list[dict[str, Any]]:
    """One ``line_spectrum`` dict per axis Fx … Mz: the spec's lines at ``speed_rpm`` (0-p, worst window;
    amplitudes to 4 significant digits, as a test report gives them)."""
    omega = rpm_to_rad_s(speed_rpm)
    # the truth table only (a few samples): which lines, their C and labels; the noise is irrelevant here
    run = synth_wheel_run(spec, omega, fs_hz=DEMO_FS_HZ, duration_s=0.01, seed=DEMO_SEED)
    out = []
    for axis in AXES:
        table = run.truth_for(axis)
        freq = table.h * omega / (2.0 * math.pi)
        gain = np.ones(freq.shape, dtype=np.complex128)
        for mode in spec.structural_modes:
            if axis in mode.components:
                gain = gain * mode.gain(freq)
        amplitude = table.amplitude(omega) * np.abs(gain)
        labels = [_label(str(lab), float(h)) for lab, h in zip(table.labels, table.h, strict=True)]
        order = np.argsort(freq)
        out.append(
            LineSpectrum(
                axis=axis,
                unit=table.unit,
                freq_hz=tuple(_significant(float(freq[i]), 6) for i in order),
                amplitude=tuple(_significant(float(amplitude[i])) for i in order),
                amplitude_meaning="0-p worst window",
                labels=tuple(labels[i] for i in order),
            ).to_dict()
        )
    return out


def design_spec() -> WheelSynthSpec:
    """The design estimate of version 1: the TYPE-M-like table as designed (dynamic imbalance 4e-7 kg m²)."""
    return dataclasses.replace(type_m_like_spec())


CONDITIONS = dm_schemas.Conditions(
    speed_min_rpm=DEMO_MODEL_SPEED_RPM,
    speed_max_rpm=DEMO_MODEL_SPEED_RPM,
    mode="constant speed, clockwise, nominal speed 3000 rpm",
    temperature_min_c=15.0,
    temperature_max_c=30.0,
    notes="Wheel on its own mounting flange, rigidly fixed (blocked force). Not valid during speed changes "
    "(run-up, coast-down, zero crossing) or at other speeds.",
)


# --- the documents ---------------------------------------------------------------------------------------

_OVERVIEW = """\
The RW-M demo wheel is a reaction wheel of the TYPE-M class made by Aster Wheels Ltd. This model is of the
engineering model, serial EM-001 (build EM).

The wheel has these main parts:

- a flywheel rotor (polar inertia I_zz = 0.032 kg m², transverse inertia I_rr = 0.018 kg m²);
- a brushless DC motor with a 12-pole magnet ring, driven by the wheel drive electronics (WDE);
- one pair of preloaded angular-contact ball bearings: 11 balls, ball diameter 7.144 mm, pitch diameter
  35.0 mm, contact angle 15°, inner ring rotating;
- a housing with a mounting flange (four M5 bolts on the satellite panel).

| item | value |
|---|---|
| mass | 5.0 kg |
| speed range | −6000 to +6000 rpm |
| angular momentum at 6000 rpm | 20 N m s |
| interface | mounting flange, 4 × M5 |
| test set-up | Kistler 9253B six-axis table, jig 15 mm aluminium plate |

The disturbance comes mainly from the rotor imbalance (once per revolution, "1N"), from higher harmonics of
the rotor speed (2N, 3N, 4N), from the bearings (cage and ball-pass lines) and from the motor (12N torque
ripple on Mz). Structural modes of the wheel and its flange near 140 Hz (radial) and 260 Hz (axial)
amplify the lines close to them.
"""

_REQUIREMENTS = """\
This model answers one requirement item: **disturbance vibration** (擾乱振動) of the wheel.

- Quantities: the six blocked-force components at the mounting interface, Fx, Fy, Fz in N and Mx, My, Mz
  in N m, in the wheel's mechanical frame (z along the spin axis).
- Frequency range: 10 Hz to 200 Hz, as in the TYPE-M disturbance specification.
- Requirement: the demo project's requirement set "TYPE-M reaction wheel disturbance", narrowband RMS per
  1 Hz bin: force 2×10⁻⁴·f² N up to 100 Hz and 2 N above; torque 4×10⁻⁵·f² N m up to 100 Hz and 0.4 N m
  above.

It does not answer ripple, torque variation, imbalance as a separate item, or loss torque. Those items are
delivered as separate models.

{{compliance}}
"""

_REQUIREMENTS_V2_NOTE = """
**Note on this version.** The compliance check of this version FAILS on Mx and My at the 1N line (50 Hz):
the measured dynamic imbalance of EM-001 (24 g·cm²) is larger than the design value (4 g·cm²) used for
version 1. Fx, Fy, Fz and Mz pass. The flight rotor will be balanced to a tighter limit; until then, use
this version for system analyses because it describes the real unit.
"""

_REPRESENTATION = """\
Every axis is a **line spectrum** (§6.3.1.2 (1)). The disturbance of one axis is the sum of sine lines:

    T_D(t) = Σ_k A_k · sin(2π f_k t + φ_k)

- f_k is the frequency of line k in Hz.
- A_k is the amplitude of line k, in N (Fx, Fy, Fz) or N m (Mx, My, Mz). It is the **0-p amplitude in
  the worst time window**: the record was divided into time windows, the 0-p amplitude of the line was
  taken in each window, and the largest value is given. For a steady line this is the sine amplitude; for
  a line whose amplitude changes with time it covers the largest value.
- φ_k is not given (phase_rad is null). The phases change from run to run, so they are not part of the
  model. Use random phases, or add the lines in phase for a worst case.

The lines at the nominal speed of 3000 rpm (rotor frequency N = 50 Hz) are:

- 1N (50 Hz): static imbalance on Fx and Fy, dynamic imbalance on Mx and My;
- 2N, 3N, 4N (100, 150, 200 Hz): higher harmonics of the rotor; 3N is amplified by the radial mode near
  140 Hz;
- cage line (FTF, 0.401·N = 20.07 Hz) and outer-race ball-pass line (BPFO, 4.416·N = 220.78 Hz);
- 12N (600 Hz) motor ripple on Mz.

{version_note}

Unit and run variation: one unit (EM-001) at one speed was used, so no variation across units is covered
(variation is null). The flight model will be given as the worst case of the flight units.

{{{{parameters}}}}

{{{{figure:lines}}}}
"""

_REPRESENTATION_NOTES = {
    1: "Version 1 is the design estimate: the amplitudes come from the design harmonic table of the wheel "
    "(static imbalance 0.25 g·cm, dynamic imbalance 4 g·cm²), not from a measurement.",
    2: "Version 2 is the EM unit as measured at 3000 rpm. Compared with version 1, only the 1N lines of Mx "
    "and My changed (dynamic imbalance 24 g·cm² instead of 4 g·cm²); all other lines are the same.",
}

_USAGE = """\
**Conditions of use.** Use this model only in the conditions below: constant speed 3000 rpm, clockwise,
15 °C to 30 °C, wheel rigidly fixed at its flange. The line frequencies scale with the speed (f = h·N) and
the amplitudes with the square of the speed, so the model is not valid at other speeds; ask for the
speed-dependent harmonic model for other speeds.

{{conditions}}

**How to read the electronic data.** The JSON document (`dmhub.disturbance-model/1`) has one object per
axis in `representations`. For one axis, `freq_hz[k]`, `amplitude[k]` and `labels[k]` describe line k.
`amplitude_meaning` is "0-p worst window" for every axis. Units are SI: Hz for frequencies, N for forces
and N m for torques (field `unit` of each axis). The CSV export has the same table per axis with the units
in the column headers.

**How to use it.**

1. Time series: T_D(t) = Σ A_k sin(2π f_k t + φ_k) with A_k from the table and φ_k random (the API's
   time-series evaluation does this with a recorded seed).
2. Comparison with a narrowband RMS requirement per Δf: each line falls in one bin; its RMS is A_k/√2.
   Lines in the same bin add as the root of the sum of squares.
3. Margins: the amplitudes include no margin. Add the project's margin policy on top.

Every field of the electronic data is defined here:

{{fields}}

{{provenance}}
"""


def document_for(version_number: int, model: DisturbanceModel, version: ModelVersion) -> DocumentWrite:
    """The complete demo document of version 1 or 2 (fields: the schema's definitions and units)."""
    requirements = _REQUIREMENTS + (_REQUIREMENTS_V2_NOTE if version_number == 2 else "")
    sections = {
        "overview": _OVERVIEW,
        "requirements": requirements,
        "representation": _REPRESENTATION.format(version_note=_REPRESENTATION_NOTES[version_number]),
        "usage": _USAGE,
    }
    fields = [f.as_dict() for f in doc_service.electronic_fields(version)]
    return DocumentWrite.model_validate(
        {
            "title": f"{model.name} — disturbance model description, version {version_number}",
            "sections": sections,
            "fields": fields,
        }
    )


# --- loading ---------------------------------------------------------------------------------------------


def _principal(session: Session, user_id: uuid.UUID | None) -> Principal | None:
    user = session.get(User, user_id) if user_id is not None else None
    return Principal.cli(user) if user is not None else None


def _recording_source(session: Session, campaign: DemoCampaign, run_name: str) -> list[dict[str, Any]]:
    run_id = campaign.run_ids.get(run_name)
    if run_id is None:
        return []
    rec = session.scalars(
        select(Recording).where(Recording.run_id == run_id).order_by(Recording.created_at)
    ).first()
    if rec is None:
        return []
    return [{"kind": "recording", "id": str(rec.id), "sha256": rec.content_sha256, "run": run_name}]


_PATHS: dict[str, Sequence[str]] = {
    "approved": ("submit", "start_review", "approve"),
    "in_review": ("submit", "start_review"),
}
_REASONS = {
    "approve": "The lines, units and field definitions agree with the design harmonic table of the wheel; "
    "the document is complete. Approved as the design-estimate model of RW-M for system analyses.",
}
_AFTER = {"draft": 0, "submitted": 1, "in_review": 2, "approved": 3}


def _advance(
    session: Session,
    version: ModelVersion,
    model: DisturbanceModel,
    target: str,
    supplier: Principal | None,
    reviewer: Principal | None,
) -> int:
    """Move ``version`` along the review path to ``target`` from wherever it is; transitions applied."""
    from dmhub.reviews import service as reviews

    path = _PATHS[target]
    done = _AFTER.get(version.state)
    if done is None:  # withdrawn, changes requested …: a person changed the demo; leave it
        return 0
    applied = 0
    for action in path[done:]:
        actor = supplier if action == "submit" else reviewer
        reviews.apply_transition(
            session=session,
            version=version,
            model=model,
            action=action,
            actor=actor,
            reason=_REASONS.get(action, ""),
            access=None,
        )
        session.refresh(version)
        applied += 1
    return applied


def _compliance(
    session: Session,
    blobs: BlobStore,
    version: ModelVersion,
    requirement_set_id: uuid.UUID,
    model_id: uuid.UUID,
) -> tuple[uuid.UUID, bool]:
    """The compliance result of ``version`` against the requirement set, written like the compliance job
    writes it (no job row: ``job_id`` null)."""
    from dmhub.analyses.inputs import software_version
    from dmhub.compliance import results as c_results
    from dmhub.compliance import service as c_service
    from dmhub.compliance.models import ComplianceResult
    from dmhub.compliance.schemas import ComplianceParams
    from dmhub.requirements.service import requirement_hash

    existing = session.scalar(
        select(ComplianceResult).where(
            ComplianceResult.subject_id == version.id,
            ComplianceResult.requirement_set_id == requirement_set_id,
        )
    )
    if existing is not None:
        return existing.id, False
    params = ComplianceParams(requirement_set_id=requirement_set_id, model_version_id=version.id)
    r = c_service.resolve(session, None, params)
    c_service.check(r, params)
    computed = c_service.compute(blobs, r, params)
    summary = c_service.summary(r, computed, params)
    info = blobs.write_bytes(c_results.write(computed.reports, computed.comparisons, summary))
    inputs = [
        {
            "kind": "requirement_set",
            "id": str(r.requirement_set.id),
            "sha256": requirement_hash(r.requirement),
        },
        {"kind": r.subject.kind, "id": str(r.subject.id), "sha256": r.subject.sha256},
    ]
    row = ComplianceResult(
        id=uuid.uuid4(),
        project_id=r.requirement_set.project_id,
        equipment_id=r.subject.equipment_id,
        organisation_id=r.subject.organisation_id,
        job_id=None,
        requirement_set_id=r.requirement_set.id,
        requirement=r.requirement.to_dict(),
        requirement_sha256=requirement_hash(r.requirement),
        subject_kind=r.subject.kind,
        subject_id=r.subject.id,
        verdict=computed.verdict,
        params=params.model_dump(mode="json"),
        inputs=inputs,
        summary=summary,
        software_version=software_version(),
        result_sha256=info.sha256,
        result_size_bytes=info.size_bytes,
    )
    session.add(row)
    session.flush()
    audit.record(
        session,
        None,
        "compliance_result.created",
        row,
        details={"verdict": row.verdict, "model_id": str(model_id), "via": "demo"},
    )
    return row.id, True


def load_demo_models(
    session: Session,
    *,
    settings: Settings,
    project_id: uuid.UUID,
    campaign: DemoCampaign,
    supplier_id: uuid.UUID | None,
    reviewer_id: uuid.UUID | None,
    requirement_set_id: uuid.UUID | None,
) -> DemoModels:
    """Create what is missing of the demo model (see the module docstring); idempotent."""
    notes: list[str] = []
    changes = 0
    equipment = session.get(Equipment, campaign.equipment_id)
    if equipment is None or equipment.project_id != project_id:
        raise ValueError("the demo wheel is not in the demo project: load the demo campaign first")
    supplier = _principal(session, supplier_id)
    reviewer = _principal(session, reviewer_id)
    model = session.scalar(
        select(DisturbanceModel).where(
            DisturbanceModel.equipment_id == equipment.id,
            DisturbanceModel.item == "disturbance_vibration",
            DisturbanceModel.name == DEMO_MODEL_NAME,
        )
    )
    if model is None:
        model = dm_service.create_model(
            session=session,
            equipment=equipment,
            data=dm_schemas.ModelCreate(
                item="disturbance_vibration",
                name=DEMO_MODEL_NAME,
                description="Line spectrum of the RW-M demo wheel at 3000 rpm, six components at the mounting "
                "interface (0-p, worst window).",
            ),
            actor_id=supplier_id,
        )
        audit.record(
            session, supplier, "model.created", model, details={"name": model.name, "item": model.item}
        )
        changes += 1
    versions = {v.number: v for v in dm_service.list_versions(session=session, model=model)}
    contents = {
        1: (design_spec(), "design estimate (TYPE-M design harmonic table), 3000 rpm", []),
        2: (demo_spec(), "EM-001 as measured at 3000 rpm", _recording_source(session, campaign, "3000 rpm")),
    }
    for number in (1, 2):
        if number in versions:
            continue
        if number - 1 not in versions and number > 1:
            break
        spec, note, sources = contents[number]
        new = dm_service.NewVersion(
            representations=wheel_lines(spec, DEMO_MODEL_SPEED_RPM),
            conditions=CONDITIONS.model_dump(mode="json"),
            variation=None,
            provenance={
                "method": "manual",
                "sources": sources,
                "parameters": {
                    "speed_rpm": DEMO_MODEL_SPEED_RPM,
                    "basis": note,
                    "loader": "dmhub.demo.models",
                },
            },
            notes=note,
        )
        version = dm_service.create_version(session=session, model=model, new=new, actor_id=supplier_id)
        audit.record(
            session,
            supplier,
            "model_version.created",
            version,
            project_id=project_id,
            details={
                "model_id": str(model.id),
                "number": version.number,
                "method": "manual",
                "content_sha256": version.content_sha256,
            },
        )
        versions[number] = version
        changes += 1
    for number, version in versions.items():
        if number not in (1, 2) or doc_service.get_document(session, version) is not None:
            continue
        if version.state != "draft":
            continue
        row, _ = doc_service.save(
            session, version=version, data=document_for(number, model, version), actor_id=supplier_id
        )
        audit.record(
            session,
            supplier,
            "model_document.created",
            row,
            project_id=project_id,
            details={
                "model_id": str(model.id),
                "version_id": str(version.id),
                "version_number": number,
                "created": True,
                "complete": True,
            },
        )
        changes += 1
    session.flush()
    try:
        import dmhub.reviews.service  # noqa: F401
    except ImportError:
        notes.append("the review workflow is not installed: the demo versions stay drafts")
    else:
        changes += _advance(session, versions[1], model, "approved", supplier, reviewer)
        if 2 in versions:
            changes += _advance(session, versions[2], model, "in_review", supplier, reviewer)
    compliance_id = None
    if requirement_set_id is None:
        from dmhub.demo.requirements import DEMO_REQUIREMENT_NAME
        from dmhub.requirements.models import RequirementSet

        found = session.scalar(
            select(RequirementSet.id).where(
                RequirementSet.project_id == project_id, RequirementSet.name == DEMO_REQUIREMENT_NAME
            )
        )
        requirement_set_id = found
    if requirement_set_id is not None and 2 in versions:
        compliance_id, created = _compliance(
            session, BlobStore(settings.blob_path), versions[2], requirement_set_id, model.id
        )
        changes += int(created)
    session.flush()
    return DemoModels(
        model_id=model.id,
        version_ids={n: v.id for n, v in versions.items()},
        states={n: v.state for n, v in versions.items()},
        compliance_id=compliance_id,
        changes=changes,
        notes=notes,
    )
