"""Lookups with permission checks for campaigns, runs, uploads and recordings, and the visibility of
their ids in paths. Every object is reached through its equipment, whose organisation decides whether a
supplier may see it (404 otherwise, exactly as for an id that does not exist)."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.equipment.dependencies import visible_equipment
from dmhub.equipment.models import Equipment
from dmhub.measurements.models import Campaign, JigCorrection, Recording, Run, Upload
from dmhub.projects.access import ProjectAccess, found_or_404, require, visible_path_object

MeasurementReader = Annotated[ProjectAccess, Depends(require(Permission.MEASUREMENT_READ))]
MeasurementWriter = Annotated[ProjectAccess, Depends(require(Permission.MEASUREMENT_WRITE))]


@visible_path_object("campaign_id")
def visible_campaign(
    session: Session, campaign_id: uuid.UUID, access: ProjectAccess | None
) -> tuple[Campaign, Equipment] | None:
    campaign = session.get(Campaign, campaign_id)
    if campaign is None:
        return None
    equipment = visible_equipment(session, campaign.equipment_id, access)
    return None if equipment is None else (campaign, equipment)


@visible_path_object("run_id")
def visible_run(
    session: Session, run_id: uuid.UUID, access: ProjectAccess | None
) -> tuple[Run, Campaign, Equipment] | None:
    run = session.get(Run, run_id)
    if run is None:
        return None
    found = visible_campaign(session, run.campaign_id, access)
    return None if found is None else (run, *found)


@visible_path_object("upload_id")
def visible_upload(session: Session, upload_id: uuid.UUID, access: ProjectAccess | None) -> Upload | None:
    upload = session.get(Upload, upload_id)
    if upload is None or visible_run(session, upload.run_id, access) is None:
        return None
    return upload


@visible_path_object("recording_id")
def visible_recording(
    session: Session, recording_id: uuid.UUID, access: ProjectAccess | None
) -> Recording | None:
    recording = session.get(Recording, recording_id)
    if recording is None or visible_run(session, recording.run_id, access) is None:
        return None
    return recording


# The path checks above already answered 404 for invisible objects; these fetch the objects for the route.


def readable_campaign(
    campaign_id: uuid.UUID, access: MeasurementReader, session: SessionDep
) -> tuple[Campaign, Equipment]:
    return found_or_404(visible_campaign(session, campaign_id, access), "campaign")


def editable_campaign(
    campaign_id: uuid.UUID, access: MeasurementWriter, session: SessionDep
) -> tuple[Campaign, Equipment]:
    return found_or_404(visible_campaign(session, campaign_id, access), "campaign")


def readable_run(
    run_id: uuid.UUID, access: MeasurementReader, session: SessionDep
) -> tuple[Run, Campaign, Equipment]:
    return found_or_404(visible_run(session, run_id, access), "run")


def editable_run(
    run_id: uuid.UUID, access: MeasurementWriter, session: SessionDep
) -> tuple[Run, Campaign, Equipment]:
    return found_or_404(visible_run(session, run_id, access), "run")


def editable_upload(upload_id: uuid.UUID, access: MeasurementWriter, session: SessionDep) -> Upload:
    return found_or_404(visible_upload(session, upload_id, access), "upload")


def readable_upload(upload_id: uuid.UUID, access: MeasurementReader, session: SessionDep) -> Upload:
    return found_or_404(visible_upload(session, upload_id, access), "upload")


def readable_recording(recording_id: uuid.UUID, access: MeasurementReader, session: SessionDep) -> Recording:
    return found_or_404(visible_recording(session, recording_id, access), "recording")


ReadableCampaign = Annotated[tuple[Campaign, Equipment], Depends(readable_campaign)]
EditableCampaign = Annotated[tuple[Campaign, Equipment], Depends(editable_campaign)]
ReadableRun = Annotated[tuple[Run, Campaign, Equipment], Depends(readable_run)]
EditableRun = Annotated[tuple[Run, Campaign, Equipment], Depends(editable_run)]
ReadableUpload = Annotated[Upload, Depends(readable_upload)]
EditableUpload = Annotated[Upload, Depends(editable_upload)]
ReadableRecording = Annotated[Recording, Depends(readable_recording)]


@visible_path_object("jig_id")
def visible_jig(session: Session, jig_id: uuid.UUID, access: ProjectAccess | None) -> JigCorrection | None:
    jig = session.get(JigCorrection, jig_id)
    if jig is None or visible_campaign(session, jig.campaign_id, access) is None:
        return None
    return jig


def readable_jig(jig_id: uuid.UUID, access: MeasurementReader, session: SessionDep) -> JigCorrection:
    return found_or_404(visible_jig(session, jig_id, access), "jig correction")


ReadableJig = Annotated[JigCorrection, Depends(readable_jig)]
