"""Test campaigns, measurement runs and recordings (DOMAIN.md §4, §7.3)."""

from __future__ import annotations

import datetime as dt
import math
import uuid
from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, TypeAdapter, model_validator

from dmhub.core.paging import Page
from dmhub.equipment.schemas import MassProperties
from dmhub.ingest.safety import checked_filename
from dmhub.science.units import RAD_S_PER_RPM

Method = Literal[
    "dynamometer_6axis",  # Kistler table / 6-axis force plate (§7.2.1.1)
    "force_links",  # N three-axis force links (cryocooler plates, paddle rig)
    "spring_table",  # spring-suspended table (§7.2.2.1)
    "air_bearing_1d",
    "air_bearing_2d",  # air-bearing table (§7.2.2.2)
    "cross_spring_table",
    "tach_period",  # tachometer pulse periods (§10.1.3.3)
    "torque_ripple_meter",  # §10.1.3.4
]

Vector3 = Annotated[list[float], Field(min_length=3, max_length=3)]


def _nonzero_sensitivity(value: float) -> float:
    if value == 0:
        raise ValueError(
            "a sensitivity of 0 cannot be inverted: give the sensor's sensitivity, its sign being the "
            "polarity (piezo force sensors are often negative, e.g. -7.8 pC/N)"
        )
    return value


SignedSensitivity = Annotated[
    float,
    Field(
        allow_inf_nan=False,
        description="finite and non-zero; the sign is the sensor's polarity (e.g. -7.8 pC/N for a piezo "
        "sensor whose charge is negative under a positive force)",
    ),
    AfterValidator(_nonzero_sensitivity),
]
"""A sensor sensitivity: any finite non-zero value (a negative one flips the sign of the measured quantity)."""


UploadFilename = Annotated[str, AfterValidator(checked_filename)]
"""An uploaded file's name, refused (422 naming the parameter) before any byte is read when it is not safe
to keep (:func:`dmhub.ingest.safety.safe_filename`: path separators, ``..``, control characters, a drive
colon …)."""


class Sensitivity(BaseModel):
    model_config = ConfigDict(extra="forbid")

    sensor: str = Field(min_length=1, max_length=50, description="sensor name, e.g. S1")
    axis: Literal["x", "y", "z"]
    value: SignedSensitivity
    unit: Literal["pC/N", "mV/N", "V/N", "pC/(N m)", "mV/(N m)"]


class KistlerGeometry(BaseModel):
    """Four 3-component sensors at (±a, ±b), sensor plane h below the table top, jig thickness d
    (eq. 7.2.1.1-1)."""

    model_config = ConfigDict(extra="forbid")

    a_m: float = Field(gt=0)
    b_m: float = Field(gt=0)
    h_m: float = Field(ge=0)
    d_m: float = Field(ge=0)


class CampaignSetup(BaseModel):
    model_config = ConfigDict(extra="forbid")

    dynamometer_type: str = Field(default="", max_length=100, description="e.g. Kistler 9253B")
    sensor_count: int | None = Field(default=None, ge=1, le=64)
    sensor_positions_m: list[Vector3] | None = Field(
        default=None, description="sensor positions r_i [m] from the interface reference point"
    )
    geometry: KistlerGeometry | None = None
    sensitivities: list[Sensitivity] = Field(default_factory=list)
    amplifier_gain_mv_per_pc: float | None = Field(default=None, gt=0)
    lowpass_hz: float | None = Field(default=None, gt=0)
    mounting: str = Field(default="", max_length=100, description="e.g. SAH / SAV on the air table")
    jig: str = Field(default="", max_length=400)
    table_mass_properties: MassProperties | None = Field(
        default=None,
        description="spring-suspended table (§7.2.2.1): the table's mass, centre of mass and inertia, with "
        "the centre of mass from the interface reference point at which the accelerations are measured "
        "(ᵀM_S of eq. 7.2.2.1-2)",
    )

    @model_validator(mode="after")
    def _positions(self) -> CampaignSetup:
        positions, count = self.sensor_positions_m, self.sensor_count
        if positions is not None and count is not None and len(positions) != count:
            raise ValueError(f"sensor_positions_m has {len(positions)} entries but sensor_count is {count}")
        for p in self.sensor_positions_m or []:
            if not all(math.isfinite(v) for v in p):
                raise ValueError("sensor_positions_m must be finite")
        return self


class CampaignBase(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(min_length=1, max_length=200)
    date: dt.date
    facility: str = Field(default="", max_length=200)
    method: Method
    setup: CampaignSetup = Field(default_factory=CampaignSetup)
    notes: str = Field(default="", max_length=10000)


class CampaignCreate(CampaignBase):
    pass


class CampaignUpdate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str | None = Field(default=None, min_length=1, max_length=200)
    date: dt.date | None = None
    facility: str | None = Field(default=None, max_length=200)
    method: Method | None = None
    setup: CampaignSetup | None = None
    notes: str | None = Field(default=None, max_length=10000)


class CampaignRead(CampaignBase):
    model_config = ConfigDict(extra="forbid", from_attributes=True)

    id: uuid.UUID
    equipment_id: uuid.UUID
    created_at: datetime
    updated_at: datetime


Mode = Literal["constant_speed", "slew", "clock", "hold", "coast_down", "run_up", "operating", "off"]


class OperatingCondition(BaseModel):
    """What the device was doing. Speeds in rpm at the API, rad/s inside."""

    model_config = ConfigDict(extra="forbid")

    speed_rpm: float | None = Field(
        default=None, description="constant speed [rpm]; sign gives the direction"
    )
    direction: Literal["cw", "ccw"] | None = None
    mode: Mode = "operating"
    pulse_width_ms: float | None = Field(default=None, gt=0)
    pulse_rate_hz: float | None = Field(default=None, gt=0)
    drive_power_w: float | None = Field(default=None, ge=0)
    temperature_c: float | None = Field(default=None, ge=-273.15)
    environment_phase: Literal["initial", "after_environmental_test"] = "initial"

    @property
    def speed_rad_s(self) -> float | None:
        return None if self.speed_rpm is None else self.speed_rpm * RAD_S_PER_RPM


class Acquisition(BaseModel):
    model_config = ConfigDict(extra="forbid")

    fs_hz: float | None = Field(default=None, gt=0)
    duration_s: float | None = Field(default=None, gt=0)
    lowpass_hz: float | None = Field(default=None, gt=0)
    highpass_hz: float | None = Field(default=None, ge=0)


class RunBase(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str = Field(min_length=1, max_length=200)
    role: Literal["operating", "background"] = "operating"
    condition: OperatingCondition = Field(default_factory=OperatingCondition)
    acquisition: Acquisition = Field(default_factory=Acquisition)
    background_before_id: uuid.UUID | None = Field(default=None, description="background run recorded before")
    background_after_id: uuid.UUID | None = Field(default=None, description="background run recorded after")
    notes: str = Field(default="", max_length=10000)


class RunCreate(RunBase):
    pass


class RunUpdate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str | None = Field(default=None, min_length=1, max_length=200)
    condition: OperatingCondition | None = None
    acquisition: Acquisition | None = None
    background_before_id: uuid.UUID | None = None
    background_after_id: uuid.UUID | None = None
    notes: str | None = Field(default=None, max_length=10000)


class RunRead(RunBase):
    model_config = ConfigDict(extra="forbid", from_attributes=True)

    id: uuid.UUID
    campaign_id: uuid.UUID
    created_at: datetime


class ChannelRead(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    index: int
    name: str
    quantity: str
    unit: str = Field(description="SI unit the samples are stored in")
    original_unit: str = Field(description="unit in the uploaded file")
    scale_to_si: float
    sensor: str | None
    axis: str | None


class SpectrumSummary(BaseModel):
    """What a measured-spectrum recording (kind ``spectrum`` or ``frf``) holds, instead of samples."""

    kind: Literal["psd", "autospectrum", "cross_spectrum", "spectrum", "frf"]
    function_type: int = Field(description="UFF 58 function type (9 PSD, 2 auto spectrum, 4 FRF …)")
    function_name: str
    n_freq: int = Field(description="number of spectral lines (also the recording's n_samples)")
    f_min_hz: float
    f_max_hz: float = Field(description="highest line; the recording's fs_hz is 2·f_max_hz")
    df_hz: float = Field(description="line spacing (the mean step when the grid is not uniform)")
    uniform: bool
    complex: bool
    amplitude_scaling: Literal["rms", "peak", "peak_to_peak"] | None = Field(
        description="for amplitude and auto spectra, as the file states it; null for PSDs and FRFs"
    )
    amplitude_scaling_source: str | None = None


class RecordingRead(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    run_id: uuid.UUID
    kind: Literal["uploaded", "interface", "spectrum", "frf"] = Field(
        description="uploaded / interface: time series; spectrum (PSD, auto spectrum …) / frf: measured "
        "spectra on a frequency grid (see spectrum), fs_hz = 2·f_max and n_samples = number of lines"
    )
    original_filename: str
    source_format: str
    fs_hz: float
    n_samples: int
    duration_s: float
    t0_s: float = Field(description="time of the first sample on the recording's own time axis [s]")
    start_time: datetime | None = Field(
        default=None,
        description="absolute time of the first sample (UTC, ISO 8601) when the file states it; null otherwise",
    )
    content_sha256: str = Field(description="SHA-256 of the canonical HDF5 blob")
    original_sha256: str | None = Field(description="SHA-256 of the uploaded file")
    size_bytes: int
    channels: list[ChannelRead]
    metadata: dict[str, Any] = Field(validation_alias="source_metadata")
    provenance: dict[str, Any]
    created_at: datetime
    spectrum: SpectrumSummary | None = Field(
        default=None, description="for kind spectrum / frf: what the measured spectra are"
    )

    @model_validator(mode="before")
    @classmethod
    def _spectrum_from_provenance(cls, data: Any) -> Any:
        """A measured-spectrum recording keeps its summary in ``provenance["spectrum"]``."""
        if isinstance(data, dict) and data.get("kind") in ("spectrum", "frf") and "spectrum" not in data:
            provenance = data.get("provenance") or {}
            if isinstance(provenance, dict) and isinstance(provenance.get("spectrum"), dict):
                data = {**data, "spectrum": provenance["spectrum"]}
        return data


class ChannelMappingIn(BaseModel):
    """How one raw channel of the file is to be stored (the mapping step)."""

    model_config = ConfigDict(extra="forbid")

    key: str = Field(description="the raw channel's key as reported by the upload inspection")
    name: str | None = Field(default=None, max_length=128)
    quantity: str | None = Field(
        default=None,
        description="force, torque, acceleration, … or time: the column is the time axis (unit s, ms or µs; "
        "default s) and the sample rate is derived from it",
    )
    unit: str | None = None
    axis: Literal["x", "y", "z", "rx", "ry", "rz"] | None = None
    sensor: str | None = Field(default=None, max_length=50)
    skip: bool = False


ChannelMappingList = TypeAdapter(list[ChannelMappingIn])
"""A mapping sent as JSON text (the single-request upload's ``mapping`` query parameter)."""


class IngestOptions(BaseModel):
    model_config = ConfigDict(extra="forbid")

    fs_hz: float | None = Field(
        default=None, ge=1e-3, le=1e9, description="sample rate [Hz] when the file does not state it"
    )
    mapping: list[ChannelMappingIn] | None = Field(default=None, max_length=10_000)


class UploadRead(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    run_id: uuid.UUID
    filename: str
    size_bytes: int | None
    received_bytes: int
    state: Literal["receiving", "needs_mapping", "ingested", "failed"]
    resumable: bool = Field(
        default=True, description="false for a single-request upload (its bytes cannot be continued)"
    )
    inspection: dict[str, Any] | None = Field(
        description="for needs_mapping: raw_channels (what the file says of each), preview (the first values "
        "of each raw channel by key, as stored in the file; null for a value that is not a finite number), "
        "file_fs_hz (the sample rate the file states, null if none), "
        "unresolved (keys that need a mapping entry), code and detail of the refusal a mapping can fix"
    )
    recording_id: uuid.UUID | None
    created_at: datetime
    updated_at: datetime | None = None


class PreviewChannel(BaseModel):
    name: str
    unit: str
    time_s: list[float]
    values: list[float]


class PreviewRead(BaseModel):
    """Min/max envelope of a time window: each bucket of ``bucket_samples`` samples contributes its
    minimum and maximum, in time order, so no peak is lost."""

    recording_id: uuid.UUID
    t_start_s: float
    t_end_s: float
    bucket_samples: int
    channels: list[PreviewChannel]


class JigCorrectionRead(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    campaign_id: uuid.UUID
    name: str
    original_filename: str
    source_format: str
    frf_sha256: str = Field(description="SHA-256 of the uploaded FRF set")
    q_sha256: str = Field(description="SHA-256 of the HDF5 with freq_hz and Q (n_freq, 6, 6)")
    n_points: int
    n_freq: int
    f_min_hz: float
    f_max_hz: float
    summary: dict[str, Any] = Field(
        description="rank_min, condition_number_max, quasi_static_max_hz (Q within 10 % of I), full_rank"
    )
    provenance: dict[str, Any]
    created_at: datetime


class CampaignPage(Page[CampaignRead]):
    """A page of campaigns."""


class RunPage(Page[RunRead]):
    """A page of runs."""


class UploadPage(Page[UploadRead]):
    """A page of uploads."""


class RecordingPage(Page[RecordingRead]):
    """A page of recordings."""


class JigCorrectionPage(Page[JigCorrectionRead]):
    """A page of jig corrections."""
