"""Equipment: what a supplier's device is, with mass properties and kind-specific properties.

The API takes and returns the units people use where they differ from SI (rpm, deg, ms — always in the
field name); the database stores SI (rad/s, rad, s): :func:`properties_to_si` and
:func:`properties_from_si` convert at the edge (ARCHITECTURE.md convention 3).
"""

from __future__ import annotations

import math
import uuid
from datetime import datetime
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from dmhub.core.paging import Page
from dmhub.science.units import RAD_S_PER_RPM

EquipmentKind = Literal[
    "reaction_wheel", "momentum_wheel", "iru_gyro", "cryocooler", "paddle_drive", "antenna_drive", "other"
]
Build = Literal["EM", "QM", "FM", "PFM"]

DEG_TO_RAD = math.pi / 180.0

Vector3 = Annotated[list[float], Field(min_length=3, max_length=3)]


def _finite(values: list[float], what: str) -> list[float]:
    for v in values:
        if not math.isfinite(v):
            raise ValueError(f"{what} must be finite numbers, got {v}")
    return values


class MassProperties(BaseModel):
    """Mass, centre of mass and inertia tensor about a stated point (eq. II.1-38 needs all three)."""

    model_config = ConfigDict(extra="forbid")

    mass_kg: float = Field(gt=0, description="mass [kg]")
    cg_m: Vector3 = Field(description="centre of mass [m] in the interface axes, from the reference point")
    inertia_kgm2: Annotated[list[Vector3], Field(min_length=3, max_length=3)] = Field(
        description="inertia tensor [kg m²] as a symmetric 3×3 matrix (Ixx, Ixy, Ixz; Iyx, Iyy, Iyz; …)"
    )
    inertia_about: Literal["cg", "reference_point"] = Field(
        default="cg", description="point the inertia tensor is given about"
    )

    @field_validator("cg_m")
    @classmethod
    def _cg_finite(cls, v: list[float]) -> list[float]:
        return _finite(v, "cg_m")

    @field_validator("inertia_kgm2")
    @classmethod
    def _inertia_valid(cls, m: list[list[float]]) -> list[list[float]]:
        for row in m:
            _finite(row, "inertia_kgm2")
        for i in range(3):
            if m[i][i] <= 0:
                raise ValueError(f"inertia_kgm2[{i}][{i}] must be positive, got {m[i][i]}")
            for j in range(3):
                if abs(m[i][j] - m[j][i]) > 1e-9 * max(1.0, abs(m[i][j])):
                    raise ValueError(
                        f"inertia_kgm2 must be symmetric: [{i}][{j}]={m[i][j]} but [{j}][{i}]={m[j][i]}"
                    )
        # the principal moments: a body's tensor is positive semi-definite and its principal moments obey
        # the triangle inequality (I1 + I2 ≥ I3); the diagonal alone does not show either
        principal = sorted(float(v) for v in np.linalg.eigvalsh(np.asarray(m, dtype=np.float64)))
        scale = max(abs(v) for v in principal)
        if principal[0] < -1e-9 * scale:
            raise ValueError(
                f"inertia_kgm2 must be positive semi-definite: its smallest principal moment is {principal[0]:.6g}"
            )
        if principal[0] + principal[1] < principal[2] * (1 - 1e-9):
            raise ValueError(
                "inertia_kgm2 violates the triangle inequality of principal moments (I1 + I2 ≥ I3): "
                f"{principal[0]:.6g} + {principal[1]:.6g} < {principal[2]:.6g}"
            )
        return m


class InterfaceFrame(BaseModel):
    """The interface frame: its origin (the reference point, where the 6 components and the mass properties
    refer to) and axes. The text fields describe them for people; the optional numbers place the frame in
    the unit's mechanical (drawing) frame for a system model: ``origin_m`` is the reference point and the
    rows of ``axes_in_mechanical_frame`` are the interface X, Y, Z unit vectors, both in the mechanical
    frame (a right-handed rotation, so ``v_mech = Rᵀ·v_if`` with R the matrix as given)."""

    model_config = ConfigDict(extra="forbid")

    reference_point: str = Field(default="centre of the mounting interface plane", max_length=200)
    axes: str = Field(default="Z along the spin/drive axis, X and Y in the mounting plane", max_length=400)
    mechanical_frame: str | None = Field(
        default=None, max_length=400, description="the unit's mechanical (drawing) frame the numbers refer to"
    )
    origin_m: Vector3 | None = Field(
        default=None, description="reference point (interface origin) in the mechanical frame [m]"
    )
    axes_in_mechanical_frame: Annotated[list[Vector3], Field(min_length=3, max_length=3)] | None = Field(
        default=None,
        description="rotation R [1]: row i is interface axis i (X, Y, Z) as a unit vector in the mechanical "
        "frame; orthonormal with det R = +1",
    )

    @field_validator("origin_m")
    @classmethod
    def _origin_finite(cls, v: list[float] | None) -> list[float] | None:
        return None if v is None else _finite(v, "origin_m")

    @field_validator("axes_in_mechanical_frame")
    @classmethod
    def _rotation(cls, m: list[list[float]] | None) -> list[list[float]] | None:
        if m is None:
            return None
        for row in m:
            _finite(row, "axes_in_mechanical_frame")
        r = np.asarray(m, dtype=np.float64)
        error = float(np.max(np.abs(r @ r.T - np.eye(3))))
        if error > 1e-9:
            raise ValueError(
                f"axes_in_mechanical_frame must be orthonormal (R·Rᵀ = I), off by {error:.3g}: give unit "
                "vectors at right angles"
            )
        if float(np.linalg.det(r)) < 0:
            raise ValueError("axes_in_mechanical_frame must be right-handed (det R = +1), got det R = -1")
        return m


class Bearing(BaseModel):
    model_config = ConfigDict(extra="forbid")

    ball_diameter_m: float = Field(gt=0, description="ball diameter D_w [m]")
    pitch_diameter_m: float = Field(gt=0, description="pitch diameter D_pw [m]")
    contact_angle_deg: float = Field(ge=0, lt=90, description="α [deg]")
    ball_count: int = Field(ge=3, le=200, description="Z")
    rotating_ring: Literal["inner", "outer"] = "inner"

    @model_validator(mode="after")
    def _geometry(self) -> Bearing:
        if self.ball_diameter_m >= self.pitch_diameter_m:
            raise ValueError("ball_diameter_m (D_w) must be smaller than pitch_diameter_m (D_pw)")
        return self


class WheelProperties(BaseModel):
    model_config = ConfigDict(extra="forbid")

    kind: Literal["wheel"] = "wheel"
    speed_min_rpm: float = Field(description="lowest operating speed [rpm] (negative for reverse)")
    speed_max_rpm: float = Field(description="highest operating speed [rpm]")
    rotor_izz_kgm2: float | None = Field(
        default=None, gt=0, description="rotor spin-axis inertia I_zz [kg m²]"
    )
    rotor_irr_kgm2: float | None = Field(default=None, gt=0, description="rotor radial inertia I_rr [kg m²]")
    angular_momentum_nms: float | None = Field(
        default=None, gt=0, description="nominal angular momentum [N m s]"
    )
    bearing: Bearing | None = None

    @model_validator(mode="after")
    def _range(self) -> WheelProperties:
        if self.speed_min_rpm >= self.speed_max_rpm:
            raise ValueError(
                f"speed_min_rpm ({self.speed_min_rpm}) must be below speed_max_rpm ({self.speed_max_rpm})"
            )
        return self


class Isolator(BaseModel):
    model_config = ConfigDict(extra="forbid")

    natural_frequency_hz: float = Field(gt=0)
    damping_ratio: float = Field(ge=0, lt=1)


class GyroProperties(BaseModel):
    model_config = ConfigDict(extra="forbid")

    kind: Literal["gyro"] = "gyro"
    gyro_count: int = Field(ge=1, le=6)
    spin_rate_hz: float = Field(gt=0, description="rotor spin frequency [Hz] (e.g. ~155 Hz)")
    isolator: Isolator | None = None


class CryocoolerProperties(BaseModel):
    model_config = ConfigDict(extra="forbid")

    kind: Literal["cryocooler"] = "cryocooler"
    drive_frequency_hz: float = Field(gt=0)
    drive_axis: Literal["x", "y", "z"] = "z"
    unit: Literal["compressor", "expander", "both"] = "both"


class DriveProperties(BaseModel):
    """Stepping-motor drives: paddle (solar array) and antenna drives."""

    model_config = ConfigDict(extra="forbid")

    kind: Literal["drive"] = "drive"
    step_angle_deg: float = Field(gt=0, description="output step angle [deg]")
    pulse_width_ms: float = Field(gt=0, description="drive pulse width [ms] (e.g. 15.6)")
    gear_ratio: float = Field(gt=0)


class OtherProperties(BaseModel):
    model_config = ConfigDict(extra="forbid")

    kind: Literal["other"] = "other"
    description: str = Field(default="", max_length=2000)


KindProperties = Annotated[
    WheelProperties | GyroProperties | CryocoolerProperties | DriveProperties | OtherProperties,
    Field(discriminator="kind"),
]

PROPERTIES_FOR_KIND: dict[str, str] = {
    "reaction_wheel": "wheel",
    "momentum_wheel": "wheel",
    "iru_gyro": "gyro",
    "cryocooler": "cryocooler",
    "paddle_drive": "drive",
    "antenna_drive": "drive",
    "other": "other",
}


class EquipmentBase(BaseModel):
    model_config = ConfigDict(extra="forbid")

    kind: EquipmentKind
    name: str = Field(min_length=1, max_length=200)
    type_designation: str = Field(default="", max_length=200, description="type, e.g. TYPE-M")
    serial: str = Field(default="", max_length=100)
    build: Build = "EM"
    mass_properties: MassProperties | None = None
    interface: InterfaceFrame = Field(default_factory=InterfaceFrame)
    properties: KindProperties | None = None

    @model_validator(mode="after")
    def _properties_match_kind(self) -> EquipmentBase:
        if self.properties is not None and self.properties.kind != PROPERTIES_FOR_KIND[self.kind]:
            raise ValueError(
                f"properties of kind '{self.properties.kind}' do not fit equipment kind '{self.kind}' "
                f"(expected '{PROPERTIES_FOR_KIND[self.kind]}')"
            )
        return self


class EquipmentCreate(EquipmentBase):
    organisation_id: uuid.UUID | None = Field(
        default=None, description="owning supplier organisation; defaults to the supplier's own"
    )


class EquipmentUpdate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str | None = Field(default=None, min_length=1, max_length=200)
    type_designation: str | None = Field(default=None, max_length=200)
    serial: str | None = Field(default=None, max_length=100)
    build: Build | None = None
    mass_properties: MassProperties | None = None
    interface: InterfaceFrame | None = None
    properties: KindProperties | None = None


class EquipmentRead(EquipmentBase):
    model_config = ConfigDict(extra="forbid", from_attributes=True)

    id: uuid.UUID
    project_id: uuid.UUID
    organisation_id: uuid.UUID
    created_at: datetime
    updated_at: datetime


# -- SI storage of the kind-specific properties ---------------------------------------------------------------
_SI_FIELDS: dict[str, tuple[str, float]] = {
    # api field: (stored SI field, factor api→SI)
    "speed_min_rpm": ("speed_min_rad_s", RAD_S_PER_RPM),
    "speed_max_rpm": ("speed_max_rad_s", RAD_S_PER_RPM),
    "contact_angle_deg": ("contact_angle_rad", DEG_TO_RAD),
    "step_angle_deg": ("step_angle_rad", DEG_TO_RAD),
    "pulse_width_ms": ("pulse_width_s", 1e-3),
}
_API_FIELDS = {si: (api, factor) for api, (si, factor) in _SI_FIELDS.items()}


def _convert(d: dict[str, object], table: dict[str, tuple[str, float]], inverse: bool) -> dict[str, object]:
    out: dict[str, object] = {}
    for key, value in d.items():
        if isinstance(value, dict):
            out[key] = _convert(value, table, inverse)
        elif key in table and isinstance(value, (int, float)):
            name, factor = table[key]
            # Back to the API's unit, rounded to 12 significant digits so that 15 deg reads 15, not
            # 15.000000000000002, after the trip through radians.
            out[name] = float(f"{value / factor:.12g}") if inverse else value * factor
        else:
            out[key] = value
    return out


def properties_to_si(p: BaseModel | None) -> dict[str, object] | None:
    """The API model → the stored SI dict (rpm → rad/s, deg → rad, ms → s)."""
    return None if p is None else _convert(p.model_dump(), _SI_FIELDS, inverse=False)


def properties_from_si(d: dict[str, object] | None) -> dict[str, object] | None:
    """The stored SI dict → the API field values."""
    return None if d is None else _convert(d, _API_FIELDS, inverse=True)


class EquipmentPage(Page[EquipmentRead]):
    """A page of equipment."""
