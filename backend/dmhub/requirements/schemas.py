"""Requests and responses of the requirement-set API.

A line is the science dict of :class:`dmhub.science.envelope.EnvelopeLine`::

    {"name": "specification", "description": "...",
     "axes": [{"axis": "Fx",
               "quantity": {"kind": "narrowband_rms", "unit": "N", "delta_f_hz": 1.0, "band": null},
               "segments": [{"kind": "power_law", "c": 2e-4, "p": 2, "f_min_hz": 10, "f_max_hz": 100,
                             "include_min": true, "include_max": true},
                            {"kind": "table", "freq_hz": [100, 200], "limit_values": [2, 2],
                             "include_min": false, "include_max": true}],
               "allow_gaps": false, "allow_overlaps": false}, ...]}

The bounded quantity is stated per axis: ``narrowband_rms`` (with its Δf), ``line_0p``, ``line_rms``,
``band_rms`` (with its band) or ``psd``; limits are in its unit (N rms, N m 0-p, N²/Hz …).
"""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from dmhub.core.paging import Page
from dmhub.disturbance_models.schemas import Name, RequirementItem


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


class RequirementSetCreate(_Body):
    item: RequirementItem = Field(description="the requirement item (disturbance vibration, ripple …)")
    name: Name
    description: str = Field(default="", max_length=20000)
    source: str = Field(default="", max_length=2000, description="where the requirement comes from")
    lines: list[dict[str, Any]] = Field(
        min_length=1, max_length=16, description="envelope lines (e.g. manufacturing target, specification)"
    )


class RequirementSetUpdate(_Body):
    name: Name | None = None
    description: str | None = Field(default=None, max_length=20000)
    source: str | None = Field(default=None, max_length=2000)
    lines: list[dict[str, Any]] | None = Field(default=None, min_length=1, max_length=16)


class LineSummary(BaseModel):
    name: str
    axes: list[str]
    quantities: dict[str, str] = Field(
        description="per axis: the bounded quantity, e.g. narrowband_rms (Δf = 1 Hz) [N rms]"
    )
    band_hz: dict[str, list[float]]
    continuous: dict[str, bool] = Field(description="per axis: no gap or jump at any join")


class RequirementSetRead(BaseModel):
    id: uuid.UUID
    project_id: uuid.UUID
    item: RequirementItem
    name: str
    description: str
    source: str
    lines: list[dict[str, Any]]
    summary: list[LineSummary]
    content_sha256: str
    created_by_id: uuid.UUID | None
    created_at: datetime
    updated_at: datetime


class GridSpec(_Body):
    f_min_hz: float | None = Field(default=None, gt=0, description="default: the lowest band edge")
    f_max_hz: float | None = Field(default=None, gt=0, description="default: the highest band edge")
    n_points: int = Field(default=400, ge=2, le=20000)
    scale: Literal["log", "linear"] = "log"
    delta_f_hz: float | None = Field(default=None, gt=0, description="instead of n_points: the bins k·Δf")

    @model_validator(mode="after")
    def _order(self) -> GridSpec:
        if self.f_min_hz is not None and self.f_max_hz is not None and self.f_min_hz >= self.f_max_hz:
            raise ValueError("f_min_hz must be below f_max_hz")
        return self


class EnvelopePreview(GridSpec):
    """Evaluate lines that are not saved yet (the editor's live plot)."""

    lines: list[dict[str, Any]] = Field(min_length=1, max_length=16)
    figure: bool = Field(
        default=False, description="also return the plotly figure of the lines (dmhub.figures.envelope)"
    )


class JoinRead(BaseModel):
    freq_hz: float
    gap_hz: float
    left_limit: float
    right_limit: float
    relative_jump: float
    owner: str


class AxisEnvelopeRead(BaseModel):
    axis: str
    quantity: dict[str, Any]
    description: str
    unit: str = Field(description="unit of the limits as displayed (N rms, N m 0-p, N²/Hz)")
    band_hz: list[float]
    freq_hz: list[float]
    limit: list[float | None] = Field(description="null outside the band and in gaps")
    vertices_freq_hz: list[float | None] = Field(description="segment end points (null separates segments)")
    vertices_limit: list[float | None]
    joins: list[JoinRead]
    continuous: bool


class LineEnvelopeRead(BaseModel):
    name: str
    description: str
    axes: list[AxisEnvelopeRead]


class EnvelopeEvaluation(BaseModel):
    lines: list[LineEnvelopeRead]
    figure: dict[str, Any] | None = Field(
        default=None, description="the requirement figure (log-log, one row per unit) when asked for"
    )


class RequirementSetPage(Page[RequirementSetRead]):
    """A page of requirement sets."""
