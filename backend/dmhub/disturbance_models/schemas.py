"""Requests and responses of the disturbance-model API.

Representations travel as the science dicts of :mod:`dmhub.science.representations` (``kind``,
``version``, ``axis``, ``unit`` and the fields of that kind, see :data:`dmhub.disturbance_models.document_fields.
REPRESENTATION_FIELDS`); they are validated by :func:`~dmhub.science.representations.
representation_from_dict` and stored in the normalised form ``to_dict()`` gives, so what is read back is
exactly what the science reads. In the OpenAPI each kind's body is a model of its own and
``representations`` their union on ``kind`` (:mod:`dmhub.disturbance_models.representation_bodies`); in a
request the science, not pydantic, checks them. Units are in the field names (``_hz``, ``_rpm``, ``_c``); speeds at the API
are in rpm.
"""

from __future__ import annotations

import math
import uuid
from datetime import datetime
from typing import Annotated, Any, Literal, get_args

from pydantic import BaseModel, ConfigDict, Field, model_validator

from dmhub.core.bounds import IsoDatetime
from dmhub.core.paging import Page, PageLimit, PageOffset
from dmhub.disturbance_models.representation_bodies import RepresentationIn, RepresentationRead

RequirementItem = Literal[
    "disturbance_vibration", "ripple", "torque_variation", "imbalance", "loss_torque", "other"
]
REQUIREMENT_ITEMS: tuple[str, ...] = get_args(RequirementItem)

VersionState = Literal[
    "draft", "submitted", "in_review", "approved", "changes_requested", "withdrawn", "superseded"
]
"""The review states of a model version (the transitions are the table ``TRANSITIONS`` of
``dmhub.disturbance_models.lifecycle``)."""
VERSION_STATES: tuple[str, ...] = get_args(VersionState)
VariationMethodName = Literal["worst-case", "margin", "mean+k-sigma", "rms"]

Name = Annotated[str, Field(min_length=1, max_length=200)]
AxisName = Annotated[str, Field(min_length=1, max_length=32)]
ChannelName = Annotated[str, Field(min_length=1, max_length=128)]


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


def _finite(name: str, value: float | None) -> None:
    if value is not None and not math.isfinite(value):
        raise ValueError(f"{name} must be a finite number")


class Conditions(_Body):
    """Conditions of use (§9.1 ④): the model is valid in these conditions only."""

    speed_min_rpm: float | None = Field(default=None, description="lowest speed the model covers [rpm]")
    speed_max_rpm: float | None = Field(default=None, description="highest speed the model covers [rpm]")
    mode: str = Field(default="", max_length=200, description="operating mode (constant speed, slew, …)")
    temperature_min_c: float | None = Field(default=None, description="lowest temperature [°C]")
    temperature_max_c: float | None = Field(default=None, description="highest temperature [°C]")
    notes: str = Field(default="", max_length=4000)

    @model_validator(mode="after")
    def _ranges(self) -> Conditions:
        for name in ("speed_min_rpm", "speed_max_rpm", "temperature_min_c", "temperature_max_c"):
            _finite(name, getattr(self, name))
        for lo, hi in (("speed_min_rpm", "speed_max_rpm"), ("temperature_min_c", "temperature_max_c")):
            a, b = getattr(self, lo), getattr(self, hi)
            if a is not None and b is not None and a > b:
                raise ValueError(f"{lo}={a:g} must not exceed {hi}={b:g}")
        return self


# --- models ----------------------------------------------------------------------------------------------


class ModelCreate(_Body):
    item: RequirementItem = Field(description="the requirement item the model answers (§9.1 ②)")
    name: Name
    description: str = Field(default="", max_length=20000)


class ModelUpdate(_Body):
    name: Name | None = None
    description: str | None = Field(default=None, max_length=20000)


class ModelRead(BaseModel):
    id: uuid.UUID
    project_id: uuid.UUID
    equipment_id: uuid.UUID
    organisation_id: uuid.UUID
    item: RequirementItem
    name: str
    description: str
    created_by_id: uuid.UUID | None
    created_at: datetime
    updated_at: datetime
    n_versions: int
    latest_version: int | None = Field(description="number of the newest version (None before the first)")
    latest_state: VersionState | None = Field(default=None, description="state of the newest version")
    approved_version_number: int | None = Field(
        default=None, description="number of the current approved version (None when there is none)"
    )


class ModelFilters(BaseModel):
    """Every given filter must match (``GET /projects/{p}/models?state=approved&requirement_item=…``)."""

    model_config = ConfigDict(extra="forbid")

    equipment_id: uuid.UUID | None = Field(default=None, description="only this equipment's models")
    requirement_item: RequirementItem | None = Field(
        default=None, description="only models of this requirement item (a model's ``item``)"
    )
    state: VersionState | None = Field(
        default=None, description="only models with a version in this state (approved: what pipelines fetch)"
    )
    updated_since: IsoDatetime | None = Field(
        default=None,
        description="only models changed at or after this time (ISO 8601 with an offset): the model, a new "
        "version, or a version's state",
    )
    limit: PageLimit = 100
    offset: PageOffset = 0


class ModelPage(Page[ModelRead]):
    """A page of disturbance models."""


# --- versions --------------------------------------------------------------------------------------------


class VersionCreate(_Body):
    """A new draft version with one representation per axis."""

    representations: list[RepresentationIn] = Field(
        min_length=1,
        max_length=64,
        description="one science dict per axis (kind, version, axis, unit and the kind's fields), checked by "
        "the science (a bad field answers 422 naming it)",
    )
    conditions: Conditions = Field(default_factory=Conditions)
    variation: dict[str, Any] | None = Field(
        default=None,
        description="how unit/run variation was covered (a VariationRecord: method, n_inputs, k_sigma, "
        "factor, percent, nominal, basis …), if it was",
    )
    source_analysis_ids: list[uuid.UUID] = Field(
        default_factory=list, max_length=100, description="analyses the model was made from (provenance)"
    )
    notes: str = Field(default="", max_length=20000)


class SourceRead(BaseModel):
    kind: str
    id: uuid.UUID
    sha256: str
    analysis_kind: str | None = None


class VersionSummary(BaseModel):
    id: uuid.UUID
    model_id: uuid.UUID
    number: int
    state: VersionState = Field(description="the review state (dmhub.disturbance_models.lifecycle)")
    state_changed_at: datetime | None = Field(default=None, description="when the state last changed")
    allowed_actions: list[str] = Field(
        default_factory=list, description="the review transitions the caller may apply now"
    )
    axes: list[str]
    kinds: list[str]
    content_sha256: str = Field(description="SHA-256 of the canonical JSON of the delivered content")
    created_by_id: uuid.UUID | None
    created_at: datetime


class VersionSummaryPage(Page[VersionSummary]):
    """A page of a model's versions."""


class CrossSpectraSummary(BaseModel):
    """What a version's cross-spectral matrix holds (the matrix itself is in the exports)."""

    channels: list[str] = Field(description="the axes of the matrix, in order")
    units: list[str]
    n_freq: int
    f_min_hz: float
    f_max_hz: float
    df_hz: float
    rule: str = Field(description="how it was combined over the analyses and scaled to the auto spectra")
    n_averaged: int


class VersionRead(VersionSummary):
    conditions: Conditions
    representations: list[RepresentationRead] = Field(
        description="one per axis, as stored: the science dict of its kind (discriminator ``kind``)"
    )
    variation: dict[str, Any] | None
    provenance: dict[str, Any]
    notes: str
    software_version: str
    cross_spectra: CrossSpectraSummary | None = Field(
        default=None,
        description="the 6×6 (n×n) cross-spectral matrix stored with a continuous model, or null",
    )


# --- building from analyses ------------------------------------------------------------------------------


class VariationSpec(_Body):
    """Table 6.3.5-1: worst-case, margin (nominal × factor or + percent %) or statistical (mean + kσ, RMS)."""

    method: VariationMethodName
    k_sigma: float | None = Field(default=None, gt=0, description="k of mean + k·σ")
    factor: float | None = Field(default=None, ge=1, description="margin: nominal × factor")
    percent: float | None = Field(default=None, ge=0, description="margin: nominal + percent %")
    nominal: Literal["mean", "median", "worst-case"] | int | None = Field(
        default=None, description="margin: the nominal (a statistic, or the index of the nominal input)"
    )


class _BuildBase(_Body):
    analysis_ids: list[uuid.UUID] = Field(min_length=1, max_length=50)
    channels: list[ChannelName] | None = Field(
        default=None, min_length=1, description="channels to model (default every channel of the result)"
    )
    axis_names: dict[ChannelName, AxisName] = Field(
        default_factory=dict, description="axis name per channel (default the channel name: Fx … Mz)"
    )
    conditions: Conditions | None = Field(
        default=None, description="conditions of use (default: the speed range of the runs analysed)"
    )
    notes: str = Field(default="", max_length=20000)


class LinesBuild(_BuildBase):
    """Line spectrum per axis from ``lines`` analyses (band-power rms of each line); several analyses
    (units, runs) are combined line by line, matched by frequency."""

    source: Literal["lines"]
    variation: VariationSpec | None = Field(default=None, description="required with several analyses")
    tolerance_hz: float = Field(default=0.5, ge=0, description="line matching: |Δf| ≤ max(tol_hz, tol_rel·f)")
    tolerance_rel: float = Field(default=0.0, ge=0)
    missing: Literal["skip", "zero"] = "skip"
    f_min_hz: float | None = Field(default=None, ge=0)
    f_max_hz: float | None = Field(default=None, gt=0)


class SpectrumBuild(_BuildBase):
    """Continuous spectrum per axis (PSD or narrowband RMS) from ``spectrum`` analyses; several analyses are
    combined bin by bin (envelope: worst-case; or margin, mean + kσ, RMS)."""

    source: Literal["spectrum"]
    quantity: Literal["psd", "narrowband_rms"] = "psd"
    variation: VariationSpec | None = Field(default=None, description="required with several analyses")
    f_min_hz: float | None = Field(default=None, ge=0, description="lowest frequency kept [Hz]")
    f_max_hz: float | None = Field(default=None, gt=0, description="highest frequency kept [Hz]")
    cross_spectra: bool | None = Field(
        default=None,
        description="store the cross-spectral matrix of the modelled axes (mean over the analyses, rescaled to "
        "the model's auto spectra): true requires every analysis to have one (spectrum with cross_spectra), "
        "false leaves it out, null (default) stores it when every analysis has one",
    )


class StatisticsBuild(_BuildBase):
    """Statistics model per axis (table 6.3.4-1) from one ``statistics`` analysis."""

    source: Literal["statistics"]
    analysis_ids: list[uuid.UUID] = Field(min_length=1, max_length=1)


#: Fields of :class:`WaterfallBuild` that belong to one mode only (the other mode refuses them).
WATERFALL_PER_ORDER_FIELDS: tuple[str, ...] = (
    "mode_freq_hz",
    "mode_tolerance",
    "detection_snr",
    "min_runs",
    "cluster_tolerance",
    "line_half_width_bins",
    "h_max",
    "phase_max_spread_rad",
)
WATERFALL_PER_SPEED_FIELDS: tuple[str, ...] = (
    "quantity",
    "variation",
    "f_min_hz",
    "f_max_hz",
    "speed_tolerance_rpm",
)


class WaterfallBuild(_BuildBase):
    """A speed-dependent model per axis from ``waterfall`` analyses, ``mode``:

    * ``per_order`` (default): the harmonic model m(t) = Σ C_i Ω² sin(h_i Ω t + φ_i) from one waterfall of
      constant-speed runs (ridges through the origin, C_i by least squares against Ω²);
    * ``per_speed``: a speed spectrum — the waterfall's narrowband RMS (or PSD) at each measured speed,
      interpolated in power between them and refused outside them; several waterfalls (units of one
      design, measured at the same speeds) are combined per speed and bin (``variation``, table 6.3.5-1).
    """

    source: Literal["waterfall"]
    mode: Literal["per_order", "per_speed"] = Field(
        default="per_order",
        description="per_order: harmonic model (one analysis); per_speed: a spectrum at each measured speed",
    )
    analysis_ids: list[uuid.UUID] = Field(
        min_length=1, max_length=50, description="one waterfall (per_order); one or more (per_speed)"
    )
    quantity: Literal["psd", "narrowband_rms"] = Field(
        default="narrowband_rms", description="per_speed: the waterfall quantity the model stores"
    )
    variation: VariationSpec | None = Field(
        default=None, description="per_speed: how several waterfalls are combined (required with several)"
    )
    f_min_hz: float | None = Field(default=None, ge=0, description="per_speed: lowest frequency kept [Hz]")
    f_max_hz: float | None = Field(default=None, gt=0, description="per_speed: highest frequency kept [Hz]")
    speed_tolerance_rpm: float = Field(
        default=0.5,
        ge=0,
        description="per_speed with several waterfalls: their speeds must agree within this [rpm]",
    )
    mode_freq_hz: list[Annotated[float, Field(gt=0)]] = Field(
        default_factory=list, max_length=50, description="structural modes whose crossings are not fitted"
    )
    mode_tolerance: float = Field(default=0.1, ge=0, le=1)
    detection_snr: float = Field(default=10.0, gt=0, description="peak above the running-median floor")
    min_runs: int = Field(default=3, ge=2, description="speeds a ridge must be seen at")
    cluster_tolerance: float = Field(default=0.01, gt=0, le=0.5)
    line_half_width_bins: int = Field(default=3, ge=1, le=50)
    h_max: float | None = Field(default=None, gt=0, description="highest harmonic number searched")
    phase_max_spread_rad: float = Field(
        default=0.35,
        gt=0,
        le=3.2,
        description="per_order: a harmonic's phase (weighted circular mean of φ_h − h·φ_1 over the fit speeds) "
        "is kept when the circular standard deviation over the speeds is at most this [rad]",
    )


BuildRequest = Annotated[
    LinesBuild | SpectrumBuild | StatisticsBuild | WaterfallBuild, Field(discriminator="source")
]


# --- evaluation ------------------------------------------------------------------------------------------


class EvaluatedAxis(BaseModel):
    axis: str
    unit: str
    quantity: dict[str, Any] = Field(description="kind, unit, delta_f_hz, band of the values")
    basis: Literal["bins", "lines"]
    freq_hz: list[float]
    value: list[float | None] = Field(
        description="bins: value per bin (null where undefined); lines: amplitude"
    )
    phase_rad: list[float | None] | None = None
    labels: list[str] = Field(default_factory=list)
    speed_rad_s: float | None = None
    source_kind: str
    conversions: list[str]


class SpectrumEvaluation(BaseModel):
    version_id: uuid.UUID
    quantity: str
    speed_rpm: float | None
    axes: list[EvaluatedAxis]


class TimeSeriesAxis(BaseModel):
    axis: str
    unit: str
    fs_hz: float
    t0_s: float
    n_samples: int
    data: list[float]
    phase_source: str = Field(description="given (the model's phases), random (from phase_seed) or none")
    phase_seed: int | None
    phase_rad: list[float] | None
    speed_rad_s: float | None
    source_kind: str
    note: str


class TimeSeriesEvaluation(BaseModel):
    version_id: uuid.UUID
    fs_hz: float
    duration_s: float
    speed_rpm: float | None
    phase_seed: int | None = Field(description="the seed asked for; each axis i uses phase_seed + i")
    axes: list[TimeSeriesAxis]


# --- variation calculator --------------------------------------------------------------------------------


class VariationInput(_Body):
    freq_hz: list[float] = Field(max_length=200_000)
    values: list[float] = Field(max_length=200_000)
    name: str = Field(default="", max_length=200, description="unit or run (serial, run name)")


class VariationRequest(_Body):
    """Combine several units / runs of one axis (table 6.3.5-1) — per bin (same grid) or per line
    (matched by frequency)."""

    basis: Literal["bins", "lines"]
    quantity: Literal["psd", "narrowband_rms", "amplitude_0p", "line_0p", "line_rms"]
    unit: Annotated[str, Field(min_length=1, max_length=32)]
    delta_f_hz: float | None = Field(
        default=None, gt=0, description="bin width of narrowband_rms / amplitude_0p"
    )
    axis: AxisName = "x"
    inputs: list[VariationInput] = Field(min_length=1, max_length=200)
    variation: VariationSpec
    tolerance_hz: float = Field(default=0.0, ge=0)
    tolerance_rel: float = Field(default=0.0, ge=0)
    missing: Literal["skip", "zero"] = "skip"


class VariationRead(BaseModel):
    basis: str
    family: str = Field(description="worst-case, margin or statistical (table 6.3.5-1)")
    record: dict[str, Any]
    quantity: dict[str, Any]
    freq_hz: list[float]
    value: list[float | None]
    mean: list[float | None] | None = None
    sigma: list[float | None] | None = None
    n_present: list[int] | None = None
    unmatched: list[dict[str, Any]] = Field(default_factory=list)


def document_representation_kinds(document: dict[str, Any]) -> None:
    """The representation kinds of the registry (``science.representations``) as the enum of a version's
    ``kinds`` in the OpenAPI ``document`` ."""
    from dmhub.science.representations import representation_kinds

    names = sorted(representation_kinds())
    for name, schema in document.get("components", {}).get("schemas", {}).items():
        kinds = schema.get("properties", {}).get("kinds")
        if "Version" in name and kinds is not None and kinds.get("items", {}).get("type") == "string":
            kinds["items"]["enum"] = names
