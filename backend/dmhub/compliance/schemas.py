"""Parameters of the ``compliance`` job kind and the responses of the compliance results API."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from dmhub.core.paging import Page
from dmhub.science.compliance import AxisVerdict

AxisName = Annotated[str, Field(min_length=1, max_length=128)]


class ComplianceParams(BaseModel):
    """``compliance``: judge a measured analysis (a ``spectrum`` result — with its background S/N mask
    when it has one — or a ``lines`` table), a model version, or a model version at a speed, against the
    envelope lines of a requirement set; optionally compare the measurement with a model version
    (flight model vs model).

    Quantities must match the envelope's (kind, unit, Δf): ``measured_quantity="auto"`` picks the
    envelope's from a spectrum (PSD or narrowband RMS of the analysis's own bins); anything else that does
    not match is refused before the job exists, unless ``convert`` allows a defined conversion
    (sqrt(PSD·Δf), 0-p ↔ rms by √2), which the report records."""

    model_config = ConfigDict(extra="forbid")

    requirement_set_id: uuid.UUID
    lines: list[Annotated[str, Field(min_length=1, max_length=200)]] | None = Field(
        default=None, min_length=1, description="envelope lines to judge against (default all)"
    )
    analysis_id: uuid.UUID | None = Field(default=None, description="a spectrum or lines analysis")
    model_version_id: uuid.UUID | None = Field(default=None, description="a model version")
    speed_rpm: float | None = Field(
        default=None,
        description="speed [rpm] to evaluate speed-dependent models at (default the analysed run's speed)",
    )
    speed_range_rpm: tuple[float, float] | None = Field(
        default=None,
        description="model subject: judge at every speed of [lo, hi] rpm (a uniform grid of speed_points plus "
        "every speed where a line h·Ω crosses an envelope breakpoint or a wheel mode); default, when the model "
        "is speed dependent and speed_rpm is not given: the model's own speed range",
    )
    speed_points: int = Field(
        default=201, ge=2, le=2001, description="uniform points of the speed grid (both ends included)"
    )
    measured_quantity: Literal["auto", "psd", "narrowband_rms", "amplitude", "line_rms"] = Field(
        default="auto", description="which quantity of the analysis to judge (auto: the envelope's)"
    )
    convert: bool = Field(default=False, description="allow a defined conversion to the envelope's quantity")
    use_background: bool = Field(
        default=True, description="bins below the analysis's background S/N threshold are not assessable"
    )
    compare_model_version_id: uuid.UUID | None = Field(
        default=None, description="flight model vs model: flag where the measurement is above this model"
    )
    channel_axes: dict[AxisName, AxisName] = Field(
        default_factory=dict, description="requirement axis of each measured channel (default the same name)"
    )
    delta_f_hz: float = Field(
        default=1.0, gt=0, description="model subject against a PSD envelope: the grid spacing k·Δf"
    )
    match_tolerance_hz: float = Field(default=0.5, ge=0, description="line matching (model comparison)")
    match_tolerance_rel: float = Field(default=0.0, ge=0)

    @model_validator(mode="after")
    def _one_subject(self) -> ComplianceParams:
        if (self.analysis_id is None) == (self.model_version_id is None):
            raise ValueError("give analysis_id (a measured result) or model_version_id (a model), not both")
        if self.compare_model_version_id is not None and self.analysis_id is None:
            raise ValueError(
                "compare_model_version_id compares a measured analysis with a model: give analysis_id"
            )
        if self.speed_rpm is not None and self.speed_rpm != self.speed_rpm:
            raise ValueError("speed_rpm must be a number")
        if self.speed_range_rpm is not None:
            lo, hi = self.speed_range_rpm
            if not (0.0 <= lo < hi < float("inf")):
                raise ValueError(f"speed_range_rpm={[lo, hi]} must satisfy 0 <= lo < hi (rpm)")
            if self.speed_rpm is not None:
                raise ValueError("give speed_rpm (one speed) or speed_range_rpm (a range), not both")
            if self.model_version_id is None:
                raise ValueError("speed_range_rpm judges a model over speed: give model_version_id")
        return self


class ComplianceListItem(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    project_id: uuid.UUID
    equipment_id: uuid.UUID
    organisation_id: uuid.UUID
    job_id: uuid.UUID | None
    requirement_set_id: uuid.UUID | None
    subject_kind: str
    subject_id: uuid.UUID
    verdict: AxisVerdict = Field(description="fail if any line fails, pass if every line passes")
    created_at: datetime


class ComplianceRead(ComplianceListItem):
    requirement: dict[str, Any] = Field(description="the requirement judged against, as it was then")
    requirement_sha256: str
    params: dict[str, Any]
    inputs: list[dict[str, Any]]
    summary: dict[str, Any] = Field(
        description="verdict; per envelope line and axis: verdict, worst margin [dB] and its frequency, "
        "exceeding ranges, counts of pass / fail / not assessable / outside points; the model comparison"
    )
    software_version: str
    result_sha256: str


class ComplianceRow(BaseModel):
    line: str
    axis: str
    quantity: str
    verdict: AxisVerdict
    worst_margin_db: float | None
    worst_freq_hz: float | None
    n_pass: int
    n_fail: int
    n_not_assessable: int
    exceedances: str = Field(description="the exceeding ranges, 'f1–f2 Hz (margin dB)'")
    model_flagged: int | None = Field(
        default=None, description="points above the model (flight model vs model)"
    )
    model_worst_margin_db: float | None = None


class SpeedSweepRow(BaseModel):
    """One speed of a model judged over its speed range (one envelope line)."""

    line: str
    speed_rpm: float
    speed_rad_s: float
    point: str = Field(description="why the speed is in the grid: uniform, end, breakpoint, mode, measured")
    margin_db: float | None = Field(description="smallest margin over the axes at this speed [dB]")
    worst_axis: str | None
    worst_freq_hz: float | None
    axis_margin_db: dict[str, float | None] = Field(
        description="axis → its smallest margin at this speed [dB]"
    )


class CompliancePage(Page[ComplianceListItem]):
    """A page of compliance results."""
