"""Lookups with permission checks for campaigns, runs, uploads and recordings, and the visibility of
their ids in paths. Every object is reached through its equipment, whose organisation decides whether a
supplier may see it (404 otherwise, exactly as for an id that does not exist)."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.permissions import path_object
from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.core.principal import Principal
from dmhub.equipment.dependencies import visible_equipment
from dmhub.equipment.models import Equipment
from dmhub.measurements.models import Campaign, JigCorrection, Recording, Run, Upload
from dmhub.projects.access import ProjectAccess, require

MeasurementReader = Annotated[ProjectAccess, Depends(require(Permission.MEASUREMENT_READ))]
MeasurementWriter = Annotated[ProjectAccess, Depends(require(Permission.MEASUREMENT_WRITE))]


def visible_campaign(
    session: Session, campaign_id: uuid.UUID, access: ProjectAccess | None
) -> tuple[Campaign, Equipment] | None:
    campaign = session.get(Campaign, campaign_id)
    if campaign is None:
        return None
    equipment = visible_equipment(session, campaign.equipment_id, access)
    return None if equipment is None else (campaign, equipment)


def visible_run(
    session: Session, run_id: uuid.UUID, access: ProjectAccess | None
) -> tuple[Run, Campaign, Equipment] | None:
    run = session.get(Run, run_id)
    if run is None:
        return None
    found = visible_campaign(session, run.campaign_id, access)
    return None if found is None else (run, *found)


def visible_upload(session: Session, upload_id: uuid.UUID, access: ProjectAccess | None) -> Upload | None:
    upload = session.get(Upload, upload_id)
    if upload is None or visible_run(session, upload.run_id, access) is None:
        return None
    return upload


def visible_recording(
    session: Session, recording_id: uuid.UUID, access: ProjectAccess | None
) -> Recording | None:
    recording = session.get(Recording, recording_id)
    if recording is None or visible_run(session, recording.run_id, access) is None:
        return None
    return recording


@path_object("campaign_id")
def _campaign_visible(
    session: Session, object_id: uuid.UUID, _p: Principal, access: ProjectAccess | None
) -> bool:
    return visible_campaign(session, object_id, access) is not None


@path_object("run_id")
def _run_visible(session: Session, object_id: uuid.UUID, _p: Principal, access: ProjectAccess | None) -> bool:
    return visible_run(session, object_id, access) is not None


@path_object("upload_id")
def _upload_visible(
    session: Session, object_id: uuid.UUID, _p: Principal, access: ProjectAccess | None
) -> bool:
    return visible_upload(session, object_id, access) is not None


@path_object("recording_id")
def _recording_visible(
    session: Session, object_id: uuid.UUID, _p: Principal, access: ProjectAccess | None
) -> bool:
    return visible_recording(session, object_id, access) is not None


# The path checks above already answered 404 for invisible objects; these fetch the objects for the route.


def _campaign(campaign_id: uuid.UUID, access: ProjectAccess, session: Session) -> tuple[Campaign, Equipment]:
    found = visible_campaign(session, campaign_id, access)
    if found is None:
        raise NotFound("campaign")
    return found


def _run(run_id: uuid.UUID, access: ProjectAccess, session: Session) -> tuple[Run, Campaign, Equipment]:
    found = visible_run(session, run_id, access)
    if found is None:
        raise NotFound("run")
    return found


def readable_campaign(
    campaign_id: uuid.UUID, access: MeasurementReader, session: SessionDep
) -> tuple[Campaign, Equipment]:
    return _campaign(campaign_id, access, session)


def editable_campaign(
    campaign_id: uuid.UUID, access: MeasurementWriter, session: SessionDep
) -> tuple[Campaign, Equipment]:
    return _campaign(campaign_id, access, session)


def readable_run(
    run_id: uuid.UUID, access: MeasurementReader, session: SessionDep
) -> tuple[Run, Campaign, Equipment]:
    return _run(run_id, access, session)


def editable_run(
    run_id: uuid.UUID, access: MeasurementWriter, session: SessionDep
) -> tuple[Run, Campaign, Equipment]:
    return _run(run_id, access, session)


def editable_upload(upload_id: uuid.UUID, access: MeasurementWriter, session: SessionDep) -> Upload:
    upload = visible_upload(session, upload_id, access)
    if upload is None:
        raise NotFound("upload")
    return upload


def readable_upload(upload_id: uuid.UUID, access: MeasurementReader, session: SessionDep) -> Upload:
    upload = visible_upload(session, upload_id, access)
    if upload is None:
        raise NotFound("upload")
    return upload


def readable_recording(recording_id: uuid.UUID, access: MeasurementReader, session: SessionDep) -> Recording:
    recording = visible_recording(session, recording_id, access)
    if recording is None:
        raise NotFound("recording")
    return recording


ReadableCampaign = Annotated[tuple[Campaign, Equipment], Depends(readable_campaign)]
EditableCampaign = Annotated[tuple[Campaign, Equipment], Depends(editable_campaign)]
ReadableRun = Annotated[tuple[Run, Campaign, Equipment], Depends(readable_run)]
EditableRun = Annotated[tuple[Run, Campaign, Equipment], Depends(editable_run)]
ReadableUpload = Annotated[Upload, Depends(readable_upload)]
EditableUpload = Annotated[Upload, Depends(editable_upload)]
ReadableRecording = Annotated[Recording, Depends(readable_recording)]


def visible_jig(session: Session, jig_id: uuid.UUID, access: ProjectAccess | None) -> JigCorrection | None:
    jig = session.get(JigCorrection, jig_id)
    if jig is None or visible_campaign(session, jig.campaign_id, access) is None:
        return None
    return jig


@path_object("jig_id")
def _jig_visible(session: Session, object_id: uuid.UUID, _p: Principal, access: ProjectAccess | None) -> bool:
    return visible_jig(session, object_id, access) is not None


def readable_jig(jig_id: uuid.UUID, access: MeasurementReader, session: SessionDep) -> JigCorrection:
    jig = visible_jig(session, jig_id, access)
    if jig is None:
        raise NotFound("jig correction")
    return jig


ReadableJig = Annotated[JigCorrection, Depends(readable_jig)]
