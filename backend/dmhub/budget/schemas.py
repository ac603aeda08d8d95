"""Requests and responses of the budget API (issue #21): installations, operating scenarios, evaluation
points, transfer functions, the ``budget.analyse`` parameters and its results.

Units are SI: positions in m, speeds in rpm (as everywhere in the API), windows in s, limits in the
output's unit (rad for a line-of-sight angle, m/s² for an acceleration).
"""

from __future__ import annotations

import math
import re
import uuid
from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator

from dmhub.core.bounds import DurationS, SpeedRpm
from dmhub.core.paging import Page
from dmhub.disturbance_models.schemas import Name

#: labels, point and output names appear in the column names of a transfer function ("RW1.Fx",
#: "camera.los_x"): letters, digits, "_" and "-", no dot.
IDENT = r"^[A-Za-z0-9_-]+$"
Ident = Annotated[str, Field(min_length=1, max_length=64, pattern=IDENT)]
Description = Annotated[str, Field(max_length=20000)]
Coordinate = Annotated[float, Field(ge=-1e3, le=1e3, allow_inf_nan=False, strict=True)]
Matrix3 = Annotated[
    list[
        Annotated[
            list[Annotated[float, Field(allow_inf_nan=False, strict=True)]], Field(min_length=3, max_length=3)
        ]
    ],
    Field(min_length=3, max_length=3),
]
Angle = Annotated[float, Field(ge=-360.0, le=360.0, allow_inf_nan=False, strict=True)]

#: most speed points a scenario's sweep may hold (the product over its speed ranges)
MAX_SWEEP_POINTS = 256
MAX_INSTALLATIONS = 64
DOFS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
QUANTITY_UNITS = {"los_angle": "rad", "acceleration": "m/s^2"}
METRICS = ("rms", "windowed_mean", "jitter", "stability", "windowed_stability")


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


# --- installations ---------------------------------------------------------------------------------------


class EulerAngles(_Body):
    roll_deg: Angle = 0.0
    pitch_deg: Angle = 0.0
    yaw_deg: Angle = 0.0
    order: Literal["ZYX", "XYZ", "ZXY", "YXZ", "XZY", "YZX"] = Field(
        default="ZYX", description="intrinsic rotation order (ZYX: yaw, then pitch, then roll)"
    )


def _one_orientation(value: EulerAngles | None, info: ValidationInfo) -> EulerAngles | None:
    if value is not None and info.data.get("rotation") is not None:
        raise ValueError("give the orientation as rotation or as euler_deg, not both")
    return value


class InstallationCreate(_Body):
    label: Ident = Field(description="unique in the project; names the input DOFs of a transfer function")
    group: str = Field(
        default="", max_length=64, description="identical units share a group (the four wheels: 'RWA')"
    )
    model_id: uuid.UUID = Field(description="the disturbance model of the source")
    model_version_id: uuid.UUID | None = Field(
        default=None,
        description="a version of that model; null: its approved version when the analysis runs. A "
        "version that is not approved is used as chosen and flagged draft in every result",
    )
    position_m: tuple[Coordinate, Coordinate, Coordinate] = Field(
        default=(0.0, 0.0, 0.0), description="the interface point r in the spacecraft frame [m]"
    )
    rotation: Matrix3 | None = Field(
        default=None,
        description="R, interface → spacecraft frame (rows; proper: det +1, orthonormal to 1e-9)",
    )
    euler_deg: EulerAngles | None = Field(default=None, description="R as Euler angles instead of a matrix")
    description: Description = ""

    @field_validator("euler_deg")
    @classmethod
    def _one_orientation(cls, value: EulerAngles | None, info: ValidationInfo) -> EulerAngles | None:
        return _one_orientation(value, info)


class InstallationUpdate(_Body):
    label: Ident | None = None
    group: str | None = Field(default=None, max_length=64)
    model_id: uuid.UUID | None = None
    model_version_id: uuid.UUID | None = None
    position_m: tuple[Coordinate, Coordinate, Coordinate] | None = None
    rotation: Matrix3 | None = None
    euler_deg: EulerAngles | None = None
    description: Description | None = None

    @field_validator("euler_deg")
    @classmethod
    def _one_orientation(cls, value: EulerAngles | None, info: ValidationInfo) -> EulerAngles | None:
        return _one_orientation(value, info)


class ResolvedVersion(BaseModel):
    id: uuid.UUID
    number: int
    state: str
    content_sha256: str
    draft: bool = Field(description="true when the version used is not an approved one")


class InstallationRead(BaseModel):
    id: uuid.UUID
    label: str
    group: str
    model_id: uuid.UUID
    model_name: str
    equipment_id: uuid.UUID
    model_version_id: uuid.UUID | None = Field(description="the version chosen; null: the approved one")
    version: ResolvedVersion | None = Field(
        description="the version the analysis would use now; null when the model has no approved version"
    )
    position_m: list[float]
    rotation: list[list[float]]
    description: str
    created_at: datetime
    updated_at: datetime


class InstallationPage(Page[InstallationRead]):
    pass


# --- scenarios ------------------------------------------------------------------------------------------


class ScenarioEntry(_Body):
    installation_id: uuid.UUID
    on: bool = True
    speed_rpm: SpeedRpm | None = Field(default=None, description="a constant speed")
    speed_range_rpm: tuple[SpeedRpm, SpeedRpm] | None = Field(
        default=None, description="a speed range swept from the first to the second speed"
    )
    speed_step_rpm: Annotated[float, Field(gt=0, le=1e6, allow_inf_nan=False, strict=True)] | None = Field(
        default=None, validate_default=True, description="the step of the range's grid"
    )
    duty: Annotated[float, Field(ge=0, le=1, allow_inf_nan=False, strict=True)] = Field(
        default=1.0,
        description="fraction of the time the source runs (reported; a source that is on counts in full, "
        "the worst case over a window)",
    )

    @field_validator("speed_range_rpm")
    @classmethod
    def _range(cls, value: tuple[float, float] | None, info: ValidationInfo) -> tuple[float, float] | None:
        if value is not None and info.data.get("speed_rpm") is not None:
            raise ValueError("give speed_rpm or speed_range_rpm, not both")
        if value is not None and not value[0] < value[1]:
            raise ValueError("speed_range_rpm must be [low, high] with low < high")
        return value

    @field_validator("speed_step_rpm")
    @classmethod
    def _step(cls, value: float | None, info: ValidationInfo) -> float | None:
        ranged = info.data.get("speed_range_rpm") is not None
        if ranged and value is None:
            raise ValueError("speed_step_rpm is required with speed_range_rpm")
        if not ranged and value is not None and "speed_range_rpm" in info.data:
            raise ValueError("speed_step_rpm belongs to speed_range_rpm")
        return value

    def _grid_steps(self) -> tuple[float, float, float, int] | None:
        """(low, high, step, n) of the range's grid, the grid being low + k·step for k = 0 … n (and high
        when the last step falls short of it); None without a range. n is counted with arithmetic, so a
        tiny step costs nothing here; ``n = -1`` stands for a count too large for a float (inf)."""
        if self.speed_range_rpm is None:
            return None
        lo, hi = self.speed_range_rpm
        step = float(self.speed_step_rpm or 1.0)
        q = (hi - lo) / step + 1e-9
        if not math.isfinite(q):
            return lo, hi, step, -1
        return lo, hi, step, int(q)

    def speed_count(self) -> int | None:
        """How many speeds :meth:`speeds_rpm` gives, without building them (None: no speed given;
        ``MAX_SWEEP_POINTS + 1`` stands for any count above the limit)."""
        steps = self._grid_steps()
        if steps is None:
            return None if self.speed_rpm is None else 1
        lo, hi, step, n = steps
        if n < 0 or n + 1 > MAX_SWEEP_POINTS:
            return MAX_SWEEP_POINTS + 1
        return n + 1 + (1 if hi - (lo + n * step) > 1e-9 * max(1.0, abs(hi)) else 0)

    def speeds_rpm(self) -> list[float] | None:
        """The speeds of this entry (None: no speed given; one for a constant speed; the range's grid).
        ValueError when the range holds more than ``MAX_SWEEP_POINTS`` speeds (the grid is not built)."""
        steps = self._grid_steps()
        if steps is None:
            return None if self.speed_rpm is None else [float(self.speed_rpm)]
        count = self.speed_count()
        if count is None or count > MAX_SWEEP_POINTS:
            raise ValueError(f"the speed range gives more than {MAX_SWEEP_POINTS} speeds")
        lo, hi, step, n = steps
        points = [lo + k * step for k in range(n + 1)]
        if hi - points[-1] > 1e-9 * max(1.0, abs(hi)):
            points.append(hi)
        return points


class ScenarioCreate(_Body):
    name: Name
    description: Description = ""
    entries: list[ScenarioEntry] = Field(min_length=1, max_length=MAX_INSTALLATIONS)


class ScenarioUpdate(_Body):
    name: Name | None = None
    description: Description | None = None
    entries: list[ScenarioEntry] | None = Field(default=None, min_length=1, max_length=MAX_INSTALLATIONS)


class ScenarioRead(BaseModel):
    id: uuid.UUID
    name: str
    description: str
    entries: list[ScenarioEntry]
    sweep_points: int = Field(description="speed combinations the analysis evaluates (1 without a range)")
    created_at: datetime
    updated_at: datetime


class ScenarioPage(Page[ScenarioRead]):
    pass


# --- evaluation points ----------------------------------------------------------------------------------


class StabilityRequirement(_Body):
    metric: Literal["rms", "windowed_mean", "jitter", "stability", "windowed_stability"] = Field(
        description="rms: the whole band; windowed_mean over T_d (sinc²); jitter within T_j (1 − sinc²); "
        "stability over T_s (4 sin²); windowed_stability over T_s of means over T_d"
    )
    window_s: DurationS | None = Field(
        default=None, validate_default=True, description="T_d, T_j or T_s [s] (not for rms)"
    )
    averaging_window_s: DurationS | None = Field(
        default=None, validate_default=True, description="T_d of windowed_stability [s]"
    )
    limit: Annotated[float, Field(gt=0, le=1e6, allow_inf_nan=False, strict=True)] = Field(
        description="the largest RMS allowed, in the output's unit (1 µrad: 1e-6)"
    )

    @field_validator("window_s")
    @classmethod
    def _window(cls, value: float | None, info: ValidationInfo) -> float | None:
        metric = info.data.get("metric")
        if metric == "rms" and value is not None:
            raise ValueError("metric rms takes no window")
        if metric not in (None, "rms") and value is None:
            raise ValueError(f"window_s is required for metric {metric}")
        return value

    @field_validator("averaging_window_s")
    @classmethod
    def _averaging(cls, value: float | None, info: ValidationInfo) -> float | None:
        metric = info.data.get("metric")
        if metric == "windowed_stability" and value is None:
            raise ValueError("averaging_window_s is required for metric windowed_stability")
        if metric not in (None, "windowed_stability") and value is not None:
            raise ValueError("averaging_window_s belongs to metric windowed_stability")
        return value


class EvaluationOutput(_Body):
    name: Ident = Field(description="e.g. los_x; the transfer function's output is '<point>.<name>'")
    quantity: Literal["los_angle", "acceleration"]
    unit: Literal["rad", "m/s^2"] = Field(description="rad for los_angle, m/s^2 for acceleration")
    requirements: list[StabilityRequirement] = Field(default_factory=list, max_length=16)

    @field_validator("unit")
    @classmethod
    def _unit(cls, value: str, info: ValidationInfo) -> str:
        quantity = info.data.get("quantity")
        if quantity is not None and QUANTITY_UNITS[quantity] != value:
            raise ValueError(f"unit of a {quantity} must be {QUANTITY_UNITS[quantity]}")
        return value


class EvaluationPointCreate(_Body):
    name: Ident
    description: Description = ""
    outputs: list[EvaluationOutput] = Field(min_length=1, max_length=12)

    @field_validator("outputs")
    @classmethod
    def _unique(cls, value: Any) -> Any:
        names = [o.name for o in value or []]
        if len(set(names)) != len(names):
            raise ValueError("output names must be unique within a point")
        return value


class EvaluationPointUpdate(_Body):
    name: Ident | None = None
    description: Description | None = None
    outputs: list[EvaluationOutput] | None = Field(default=None, min_length=1, max_length=12)

    @field_validator("outputs")
    @classmethod
    def _unique(cls, value: Any) -> Any:
        names = [o.name for o in value or []]
        if len(set(names)) != len(names):
            raise ValueError("output names must be unique within a point")
        return value


class EvaluationPointRead(BaseModel):
    id: uuid.UUID
    name: str
    description: str
    outputs: list[EvaluationOutput]
    created_at: datetime
    updated_at: datetime


class EvaluationPointPage(Page[EvaluationPointRead]):
    pass


# --- transfer functions ---------------------------------------------------------------------------------


class TransferFunctionRead(BaseModel):
    id: uuid.UUID
    name: str
    description: str
    source_format: str = Field(description="hdf5, mat or uff")
    filename: str
    sha256: str = Field(description="SHA-256 of the stored canonical HDF5")
    size_bytes: int
    n_freq: int
    f_min_hz: float
    f_max_hz: float
    outputs: list[str] = Field(description="'<point>.<output>', H's rows")
    inputs: list[str] = Field(description="'<label>.<DOF>', H's columns")
    units: list[list[str]]
    has_structure_mass: bool = Field(description="ˢM(f) was uploaded")
    has_source_mass: bool = Field(description="ᴰM(f) was uploaded")
    created_at: datetime


class TransferFunctionPage(Page[TransferFunctionRead]):
    pass


# --- the analysis -------------------------------------------------------------------------------------


class BudgetParams(_Body):
    """Parameters of the ``budget.analyse`` job."""

    scenario_id: uuid.UUID
    transfer_function_id: uuid.UUID
    summation: Literal["coherent_worst", "power"] = Field(
        default="power",
        description="lines at one frequency from sources of identical speed (one group): worst-case "
        "coherent Σ|A| or power √Σ|A|²; different frequencies and independent sources always add in power",
    )
    coupling: Literal["none", "dynamic_mass"] = Field(
        default="none",
        description="none: y = Σ H_i T_i W_i; dynamic_mass: eq. 6.4-1 with the uploaded ˢM and ᴰM",
    )
    f_min_hz: Annotated[float, Field(ge=0, le=1e6, allow_inf_nan=False)] | None = Field(
        default=None, description="lower end of the band (default: the transfer function's)"
    )
    f_max_hz: Annotated[float, Field(gt=0, le=1e6, allow_inf_nan=False)] | None = Field(
        default=None, description="upper end of the band (default: the transfer function's)"
    )


class MetricVerdict(BaseModel):
    output: str
    metric: str
    window_s: float | None
    averaging_window_s: float | None
    value: float
    limit: float
    verdict: Literal["pass", "fail"]
    worst_speeds_rpm: dict[str, float] | None = None


class Contribution(BaseModel):
    source: str
    output: str
    sigma: float
    share: float = Field(description="share of the total σ² of the output (0 … 1)")


class Allocation(BaseModel):
    source: str
    output: str
    metric: str
    scale: float | None = Field(description="the largest scale of the source that meets the limit; null: ∞")


class BudgetResultRead(BaseModel):
    id: uuid.UUID
    job_id: uuid.UUID | None
    scenario_id: uuid.UUID | None
    transfer_function_id: uuid.UUID | None
    verdict: str
    draft: bool = Field(description="a draft (not approved) model version was used")
    stale: bool = Field(description="a model version it used has been superseded since")
    stale_versions: list[uuid.UUID]
    params: dict[str, Any]
    inputs: list[dict[str, Any]]
    software_version: str
    summary: dict[str, Any]
    result_sha256: str
    result_size_bytes: int
    created_at: datetime


class BudgetResultPage(Page[BudgetResultRead]):
    pass


def split_name(name: str) -> tuple[str, str]:
    """``"a.b"`` → ``("a", "b")``; ValueError otherwise."""
    parts = name.split(".")
    if len(parts) != 2 or not all(re.fullmatch(r"[A-Za-z0-9_-]+", p) for p in parts):
        raise ValueError(f"{name!r} must be '<name>.<name>'")
    return parts[0], parts[1]
