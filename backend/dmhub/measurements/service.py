"""Campaigns, runs and recordings: the business logic (no HTTP, no numpy arithmetic here). The upload
life cycle that creates recordings is :mod:`dmhub.measurements.uploads`.
"""

from __future__ import annotations

import uuid
from collections.abc import Sequence
from typing import Any

from sqlalchemy import Select, select
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.core.paging import PageQuery, paginate
from dmhub.core.storage import BlobStore
from dmhub.equipment.models import Equipment
from dmhub.figures import to_json_dict
from dmhub.figures.decimate import sample_window
from dmhub.figures.timeseries import decimate_blocks, timeseries_figure_from_series
from dmhub.ingest import canonical
from dmhub.measurements import schemas
from dmhub.measurements.models import Campaign, Recording, RecordingChannel, Run

# -- campaigns ------------------------------------------------------------------------------------------------


def create_campaign(*, session: Session, equipment: Equipment, data: schemas.CampaignCreate) -> Campaign:
    campaign = Campaign(
        equipment_id=equipment.id,
        name=data.name,
        date=data.date,
        facility=data.facility,
        method=data.method,
        setup=data.setup.model_dump(mode="json"),
        notes=data.notes,
    )
    session.add(campaign)
    session.flush()
    return campaign


def update_campaign(*, session: Session, campaign: Campaign, data: schemas.CampaignUpdate) -> Campaign:
    for key, value in data.model_dump(exclude_unset=True).items():
        if key == "setup" and value is not None:
            value = schemas.CampaignSetup.model_validate(value).model_dump(mode="json")
        if value is not None:
            setattr(campaign, key, value)
    session.flush()
    return campaign


def _campaigns(equipment: Equipment) -> Select[tuple[Campaign]]:
    return (
        select(Campaign)
        .where(Campaign.equipment_id == equipment.id)
        .order_by(Campaign.date, Campaign.name, Campaign.id)
    )


def list_campaigns(*, session: Session, equipment: Equipment) -> Sequence[Campaign]:
    return session.scalars(_campaigns(equipment)).all()


def page_campaigns(*, session: Session, equipment: Equipment, page: PageQuery) -> tuple[list[Campaign], int]:
    return paginate(session, _campaigns(equipment), page)


def campaign_read(c: Campaign) -> schemas.CampaignRead:
    return schemas.CampaignRead.model_validate(c)  # from_attributes: the row's columns are the fields


# -- runs -----------------------------------------------------------------------------------------------------


def _check_background_links(
    *,
    session: Session,
    campaign: Campaign,
    run_id: uuid.UUID | None,
    before: uuid.UUID | None,
    after: uuid.UUID | None,
) -> None:
    for field, bg_id in (("background_before_id", before), ("background_after_id", after)):
        if bg_id is None:
            continue
        bg = session.get(Run, bg_id)
        bg_campaign = session.get(Campaign, bg.campaign_id) if bg is not None else None
        if bg is None or bg_campaign is None or bg_campaign.equipment_id != campaign.equipment_id:
            raise ProblemError(
                422,
                f"{field}: run {bg_id} is not a run of this equipment",
                errors=[{"loc": ["body", field], "msg": "not a run of this equipment"}],
            )
        if bg.role != "background":
            raise ProblemError(
                422,
                f"{field}: run '{bg.name}' is an operating run, not a background run",
                errors=[{"loc": ["body", field], "msg": "the linked run must have role 'background'"}],
            )
        if run_id is not None and bg.id == run_id:
            raise ProblemError(422, f"{field}: a run cannot be its own background")


def create_run(*, session: Session, campaign: Campaign, data: schemas.RunCreate) -> Run:
    if data.role == "background" and (data.background_before_id or data.background_after_id):
        raise ProblemError(422, "a background run cannot itself have background runs")
    _check_background_links(
        session=session,
        campaign=campaign,
        run_id=None,
        before=data.background_before_id,
        after=data.background_after_id,
    )
    run = Run(
        campaign_id=campaign.id,
        name=data.name,
        role=data.role,
        condition=data.condition.model_dump(mode="json"),
        speed_rad_s=data.condition.speed_rad_s,
        acquisition=data.acquisition.model_dump(mode="json"),
        background_before_id=data.background_before_id,
        background_after_id=data.background_after_id,
        notes=data.notes,
    )
    session.add(run)
    session.flush()
    return run


def update_run(*, session: Session, campaign: Campaign, run: Run, data: schemas.RunUpdate) -> Run:
    values = data.model_dump(exclude_unset=True)
    _check_background_links(
        session=session,
        campaign=campaign,
        run_id=run.id,
        before=values.get("background_before_id"),
        after=values.get("background_after_id"),
    )
    for key, value in values.items():
        if key == "condition" and value is not None:
            cond = schemas.OperatingCondition.model_validate(value)
            run.condition = cond.model_dump(mode="json")
            run.speed_rad_s = cond.speed_rad_s
        elif key == "acquisition" and value is not None:
            run.acquisition = schemas.Acquisition.model_validate(value).model_dump(mode="json")
        elif key in ("background_before_id", "background_after_id") or value is not None:
            setattr(run, key, value)
    session.flush()
    return run


def _runs(campaign: Campaign) -> Select[tuple[Run]]:
    return select(Run).where(Run.campaign_id == campaign.id).order_by(Run.created_at, Run.name, Run.id)


def list_runs(*, session: Session, campaign: Campaign) -> Sequence[Run]:
    return session.scalars(_runs(campaign)).all()


def page_runs(*, session: Session, campaign: Campaign, page: PageQuery) -> tuple[list[Run], int]:
    return paginate(session, _runs(campaign), page)


def run_read(r: Run) -> schemas.RunRead:
    return schemas.RunRead.model_validate(r)  # from_attributes: the row's columns are the fields


def end_reads(session: Session) -> None:
    """End the request's transaction once its permission checks have read what they need, before a body
    streams or a file is read: its connection goes back to the pool and no lock or snapshot is held
    meanwhile (anything the request had pending — a session's last-seen time — is written now)."""
    session.commit()


# -- recordings ---------------------------------------------------------------------------------------------


def recording_read(r: Recording) -> schemas.RecordingRead:
    return schemas.RecordingRead.model_validate(
        {
            "id": r.id,
            "run_id": r.run_id,
            "kind": r.kind,
            "original_filename": r.original_filename,
            "source_format": r.source_format,
            "fs_hz": r.fs_hz,
            "n_samples": r.n_samples,
            "duration_s": r.duration_s,
            "t0_s": r.t0_s,
            "start_time": r.start_time,
            "content_sha256": r.content_sha256,
            "original_sha256": r.original_sha256,
            "size_bytes": r.size_bytes,
            "channels": [schemas.ChannelRead.model_validate(c) for c in r.channels],
            "source_metadata": r.source_metadata,
            "provenance": r.provenance,
            "created_at": r.created_at,
        }
    )


def list_recordings(*, session: Session, run: Run, page: PageQuery) -> tuple[list[Recording], int]:
    """One page of a run's recordings, oldest first, and the count of all of them."""
    stmt = select(Recording).where(Recording.run_id == run.id).order_by(Recording.created_at, Recording.id)
    return paginate(session, stmt, page)


def preview(
    *,
    recording: Recording,
    blobs: BlobStore,
    t_start: float | None,
    t_end: float | None,
    channels: list[str] | None,
    max_points: int,
) -> schemas.PreviewRead:
    known = [c.name for c in recording.channels]
    if channels:
        unknown = [c for c in channels if c not in known]
        if unknown:
            raise ProblemError(
                422,
                f"unknown channel(s) {', '.join(unknown)}; this recording has {', '.join(known)}",
                errors=[{"loc": ["query", "channels"], "msg": f"unknown channel {u}"} for u in unknown],
            )
    try:
        pv = canonical.preview_canonical(
            blobs.path_for(recording.content_sha256),
            max_points=max_points,
            channels=channels or None,
            t_start=t_start,
            t_end=t_end,
        )
    except ValueError as err:
        raise ProblemError(422, str(err), errors=[{"loc": ["query", "t_end"], "msg": str(err)}]) from None
    out = []
    for i, name in enumerate(pv.channel_names):
        out.append(
            schemas.PreviewChannel(
                name=name,
                unit=pv.si_units[i],
                time_s=pv.time_s[i].tolist(),
                values=pv.values[i].astype(float).tolist(),
            )
        )
    t = pv.time_s
    return schemas.PreviewRead(
        recording_id=recording.id,
        t_start_s=float(t.min()),
        t_end_s=float(t.max()),
        bucket_samples=pv.bucket_samples,
        channels=out,
    )


def _quantity_label(channel: RecordingChannel) -> str:
    """``force`` → ``Force``; a channel of no named quantity is labelled by its name."""
    q = (channel.quantity or "").replace("_", " ").strip()
    return q[:1].upper() + q[1:] if q and q != "other" else channel.name


def figure(
    *,
    recording: Recording,
    blobs: BlobStore,
    channels: list[str] | None,
    t_start_s: float | None,
    t_end_s: float | None,
    max_points: int,
) -> dict[str, Any]:
    """The standard time-series figure of a window of the recording (:mod:`dmhub.figures.timeseries`):
    min/max envelopes of at most ``max_points`` points per channel, one row per unit, time [s] on the
    recording's time axis. The window is read block by block; the record is never wholly in memory."""
    known = {c.name: c for c in recording.channels}
    if channels:
        unknown = [c for c in channels if c not in known]
        if unknown:
            raise ProblemError(
                422,
                f"unknown channel(s) {', '.join(unknown)}; this recording has {', '.join(known)}",
                errors=[{"loc": ["query", "channel"], "msg": f"unknown channel {u}"} for u in unknown],
            )
    if t_start_s is not None and t_end_s is not None and not t_end_s > t_start_s:
        msg = f"t_end_s={t_end_s:g} must be after t_start_s={t_start_s:g}"
        raise ProblemError(422, msg, errors=[{"loc": ["query", "t_end_s"], "msg": msg}])
    names = list(dict.fromkeys(channels)) if channels else [c.name for c in recording.channels]
    rec = canonical.read_canonical(blobs.path_for(recording.content_sha256)).select(names)
    t0, fs, n = rec.t0_s, rec.fs_hz, rec.n_samples
    end = t0 + (n - 1) / fs
    i0, i1 = 0, n
    if t_start_s is not None or t_end_s is not None:
        lo = t0 if t_start_s is None else t_start_s
        hi = end if t_end_s is None else t_end_s
        i0, i1 = sample_window(n, fs, t0_s=t0, time_range_s=(lo, hi)) if hi > lo else (0, 0)
        if i1 <= i0:
            msg = f"the window {lo:g} … {hi:g} s holds no sample of this recording ({t0:g} … {end:g} s)"
            raise ProblemError(422, msg, errors=[{"loc": ["query", "t_start_s"], "msg": msg}])
    series = decimate_blocks(
        rec.iter_blocks(start=i0, stop=i1),
        fs=fs,
        t0_s=t0,
        start_index=i0,
        stop_index=i1,
        max_points=max_points,
    )
    chosen = [known[name] for name in names]
    fig = timeseries_figure_from_series(
        series,
        fs=fs,
        n_samples=n,
        t0_s=t0,
        units=[c.unit for c in chosen],
        channel_names=names,
        quantity=[_quantity_label(c) for c in chosen],
        arrangement="units",
        title=f"{recording.original_filename} — time series",
        extra_meta={"recording_id": str(recording.id)},
    )
    return to_json_dict(fig)
