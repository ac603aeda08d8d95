"""Bodies of the dynamics API: the parameters of the ``wheel_fit`` and ``gyro_validity`` job kinds, the
instant evaluations and their answers.

Units are in the field names; speeds at the API are in rpm (computed in rad/s), angles of the gyro map in
degrees (computed in rad), everything else SI. Parameter models forbid unknown fields, so a typo is a 422
naming it; checks that need stored data (a waterfall of another equipment, an unknown channel) are made by
the kinds' ``prepare`` with the same ``loc`` (``["body", "params", …]``).
"""

from __future__ import annotations

import math
import uuid
from datetime import datetime
from types import UnionType
from typing import Annotated, Any, Literal, Union, get_args, get_origin

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator, model_validator

from dmhub.analyses.schemas import PreprocessingParams, SpectralParams
from dmhub.core.paging import Page

DynamicsKind = Literal["wheel_fit", "gyro_validity", "dynamics_evaluate"]
DYNAMICS_KINDS: tuple[str, ...] = ("wheel_fit", "gyro_validity", "dynamics_evaluate")

#: Largest time series (samples) of an instant ``POST …/dynamics/evaluate``; above it the
#: ``dynamics_evaluate`` job.
INSTANT_SERIES_SAMPLES = 2_000_000
#: Largest stepper simulation (samples) of an instant evaluation: it is integrated sample by sample.
INSTANT_STEPPER_SAMPLES = 1_000_000
#: Most spectrum bins of an instant evaluation.
INSTANT_SPECTRUM_BINS = 200_000
#: Largest time series of a ``dynamics_evaluate`` job, all axes together (8 bytes a sample, and as many for
#: the time axis, in the result blob).
JOB_SERIES_SAMPLES = 20_000_000
#: Largest stepper simulation of a ``dynamics_evaluate`` job (about 7 s per million samples on one core).
JOB_STEPPER_SAMPLES = 10_000_000
#: Most spectrum bins of a ``dynamics_evaluate`` job, all axes together.
JOB_SPECTRUM_BINS = 5_000_000

from dmhub.core.bounds import (  # noqa: E402
    MAX_DURATION_S,
    MAX_SPEED_RPM,
    MAX_STIFFNESS,
    Damping,
    DurationS,
    ForceN,
    FrequencyHz,
    FrequencyOrZeroHz,
    InertiaKgM2,
    MassKg,
    SpeedRpm,
    Stiffness,
)
from dmhub.science.units import RAD_S_PER_RPM  # noqa: E402

AngularSpeedRadS = Annotated[
    float, Field(gt=0, le=MAX_SPEED_RPM * RAD_S_PER_RPM, allow_inf_nan=False, strict=True)
]
DurationOrZeroS = Annotated[float, Field(ge=0, le=MAX_DURATION_S, allow_inf_nan=False, strict=True)]
ChannelName = Annotated[str, Field(min_length=1, max_length=128)]


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    @field_validator("*", mode="before")
    @classmethod
    def _a_number_is_not_a_boolean(cls, value: Any, info: ValidationInfo) -> Any:
        """pydantic reads ``false`` as 0.0 for a plain ``float`` field; the OpenAPI says number (issue #15).
        (Nested and bounded number types are strict themselves.)"""
        field = cls.model_fields.get(info.field_name or "")
        if isinstance(value, bool) and field is not None and _is_number(field.annotation):
            raise ValueError("a number is required, not true or false")
        return value


def _is_number(annotation: Any) -> bool:
    """``float``, ``int`` or an optional / annotated one (not ``bool``)."""
    if annotation in (float, int):
        return True
    args = [a for a in get_args(annotation) if a is not type(None)]
    origin = get_origin(annotation)
    if origin is Annotated:
        return _is_number(args[0])
    return origin in (Union, UnionType) and len(args) == 1 and _is_number(args[0])


# --- job parameters -------------------------------------------------------------------------------------


class WheelFitParams(PreprocessingParams, SpectralParams):
    """``wheel_fit``: the empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) per component and the
    static / dynamic imbalance from a waterfall of constant-speed runs (App. V, §10.1.2).

    Give ``waterfall_analysis_id`` (a ``waterfall`` analysis of the equipment) or ``run_ids`` (constant-speed
    runs; the waterfall is then computed in the job with the preprocessing and spectral parameters, which
    take the defaults of the equipment kind when left out)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    waterfall_analysis_id: uuid.UUID | None = Field(default=None, description="a waterfall analysis")
    run_ids: list[uuid.UUID] | None = Field(
        default=None, min_length=2, max_length=200, description="constant-speed runs of one equipment"
    )
    components: list[ChannelName] | None = Field(
        default=None,
        min_length=1,
        max_length=64,
        description="channels to fit (default every force / torque channel of the waterfall)",
    )
    mode_freq_hz: list[FrequencyHz] = Field(
        default_factory=list, max_length=50, description="structural modes whose crossings are excluded [Hz]"
    )
    mode_tolerance: float = Field(
        default=0.1, ge=0, lt=1, description="relative half-width of the band excluded around each mode"
    )
    detection_snr: float = Field(default=10.0, gt=0, le=1e6, description="peak height over the median floor")
    line_half_width_bins: int = Field(default=3, ge=1, le=200, description="bins each side of a line")
    floor_half_width_bins: int = Field(default=25, ge=2, le=5000, description="bins of the floor median")
    cluster_tolerance: float = Field(default=0.01, gt=0, lt=0.5, description="relative h clustering width")
    min_runs: int = Field(default=3, ge=2, le=200, description="runs a ridge must be seen in")
    h_min: float = Field(default=0.1, gt=0, le=1e3, description="lowest harmonic number searched")
    h_max: float | None = Field(default=None, gt=0, le=1e3, description="highest harmonic number searched")
    noise_floor_correction: bool = Field(default=True, description="subtract the floor from the band power")
    mode_model: Literal["auto", "fit", "exclude"] = Field(
        default="auto",
        description=(
            "structural modes in the harmonic fit: auto = detect amplification shared by the harmonics and fit "
            "A = C·Ω²·Π|G| jointly when found (exactly the Ω² fit otherwise; declared modes are still excluded); "
            "fit = fit the declared mode_freq_hz as start values (or detect); exclude = only exclude the "
            "crossings of the declared modes (the fit before issue #20)"
        ),
    )
    mode_gain: Literal["compliance", "transmissibility"] = Field(
        default="compliance",
        description="gain shape of a mode: 1/(1 − r² + 2jζr) or (1 + 2jζr)/(1 − r² + 2jζr), r = f/f_n",
    )
    max_modes: int = Field(default=2, ge=0, le=5, description="most structural modes detected per component")
    whirl_inertia_ratios: list[Annotated[float, Field(gt=0, le=10, allow_inf_nan=False, strict=True)]] = (
        Field(
            default_factory=list,
            max_length=5,
            description="I_zz/I_rr start values: also try each detected mode as a rocking whirl branch (App. V)",
        )
    )
    static_imbalance_components: list[ChannelName] = Field(
        default_factory=lambda: ["Fx", "Fy"],
        max_length=6,
        description="radial force channels whose 1N lines give U_s (those present are used)",
    )
    dynamic_imbalance_components: list[ChannelName] = Field(
        default_factory=lambda: ["Mx", "My"],
        max_length=6,
        description="radial torque channels whose 1N lines give U_d (those present are used)",
    )

    @model_validator(mode="after")
    def _one_source(self) -> WheelFitParams:
        if (self.waterfall_analysis_id is None) == (self.run_ids is None):
            raise ValueError(
                "give waterfall_analysis_id (a waterfall analysis) or run_ids (constant-speed runs)"
            )
        if self.waterfall_analysis_id is not None:
            given = [
                name
                for name in (*PreprocessingParams.model_fields, *SpectralParams.model_fields)
                if name != "average" and getattr(self, name) is not None
            ]
            if given:
                raise ValueError(
                    f"{', '.join(given)} apply to run_ids only: a waterfall analysis has its own processing"
                )
        if self.floor_half_width_bins <= self.line_half_width_bins:
            raise ValueError(
                f"floor_half_width_bins={self.floor_half_width_bins} must exceed "
                f"line_half_width_bins={self.line_half_width_bins}"
            )
        if self.h_max is not None and self.h_max <= self.h_min:
            raise ValueError(f"h_max={self.h_max} must be above h_min={self.h_min}")
        return self


class EtgParametersBody(_Body):
    """Constants of a single-gimbal ETG (TM-568 table 1 when omitted)."""

    rotor_a_nms2: InertiaKgM2 = Field(description="rotor A about x_r [N m s²]")
    rotor_b_nms2: InertiaKgM2 = Field(description="rotor B about y_r [N m s²]")
    rotor_c_nms2: InertiaKgM2 = Field(description="rotor C about z_r (spin) [N m s²]")
    gimbal_a1_nms2: InertiaKgM2 = Field(description="gimbal A1 [N m s²]")
    gimbal_b1_nms2: InertiaKgM2 = Field(description="gimbal B1 [N m s²]")
    gimbal_c1_nms2: InertiaKgM2 = Field(description="gimbal C1 [N m s²]")
    stiffness_x1_nm_per_rad: Stiffness = Field(description="hinge stiffness K_x1 [N m/rad]")
    stiffness_y1_nm_per_rad: Stiffness = Field(description="hinge stiffness K_y1 [N m/rad]")
    damping_x1_nms: float = Field(default=0.0, ge=0, description="hinge damping D_x1 [N m s]")
    damping_y1_nms: float = Field(default=0.0, ge=0, description="hinge damping D_y1 [N m s]")
    damping_rotor_case_nms: float = Field(default=0.0, ge=0, description="rotor–case damping D_R [N m s]")
    drag_torque_nm: float = Field(
        default=0.0,
        ge=-1e6,
        le=1e6,
        allow_inf_nan=False,
        description="drag torque T_D along the spin axis [N m]",
    )


AngleDeg = Annotated[float, Field(ge=-360, le=360, allow_inf_nan=False, strict=True)]


class GyroValidityParams(_Body):
    """``gyro_validity``: E_s of Craig's linear solution (TM-568 eq. 3.5) over case-vibration amplitude φ₀
    × frequency f for each axis angle β, against the memo's nonlinear model or the rigorous Lagrangian one.
    One point is one ``solve_ivp`` simulation of ``duration_s`` (about a second for the memo's 2 s)."""

    equipment_id: uuid.UUID | None = Field(
        default=None, description="the IRU the map is for (its organisation owns the result)"
    )
    reference: Literal["memo", "lagrange"] = Field(default="memo", description="the nonlinear model")
    start: Literal["inertially_fixed", "at_rest"] = Field(
        default="inertially_fixed", description="rotor inertially fixed, or at rest relative to the case"
    )
    parameters: EtgParametersBody | None = Field(default=None, description="default: TM-568 table 1")
    amplitudes_deg: list[Annotated[float, Field(gt=0, lt=90, allow_inf_nan=False)]] = Field(
        min_length=1, max_length=50, description="case-vibration amplitudes φ₀ [deg]"
    )
    frequencies_hz: list[FrequencyHz] = Field(
        min_length=1, max_length=50, description="case-vibration frequencies f [Hz]"
    )
    axis_angles_deg: list[AngleDeg] = Field(
        default_factory=lambda: [0.0, 45.0, 90.0], min_length=1, max_length=8, description="β [deg]"
    )
    phase_deg: AngleDeg = Field(default=0.0, description="initial phase of the case vibration [deg]")
    spin_rpm: float | None = Field(
        default=None, gt=0, le=MAX_SPEED_RPM, description="spin speed [rpm] (default: tuning speed)"
    )
    duration_s: float = Field(default=2.0, gt=0, le=20, description="simulated time T (eq. 3.4) [s]")
    sample_interval_s: float = Field(default=1e-3, gt=0, le=1, description="sampling of E_crms [s]")
    case_angles: Literal["eq_2_23", "projection", "tilt_vector"] = Field(
        default="eq_2_23", description="gimbal-to-case angle conversion"
    )
    method: Literal["DOP853", "Radau"] = "DOP853"
    rtol: float = Field(default=1e-10, ge=1e-13, le=1e-4, description="solve_ivp relative tolerance")
    limit_percent: float = Field(
        default=1.0, gt=0, le=100, description="validity limit on E_s [%] (the memo: 1 %)"
    )

    @model_validator(mode="after")
    def _grid(self) -> GyroValidityParams:
        points = len(self.amplitudes_deg) * len(self.frequencies_hz) * len(self.axis_angles_deg)
        if points > 400:
            raise ValueError(
                f"the grid has {points} points (β × φ₀ × f); at most 400 per job — split the map"
            )
        if self.sample_interval_s > self.duration_s:
            raise ValueError(
                f"sample_interval_s={self.sample_interval_s} exceeds duration_s={self.duration_s}"
            )
        count = round(self.duration_s / self.sample_interval_s)
        if abs(count * self.sample_interval_s - self.duration_s) > 1e-9 * self.duration_s:
            raise ValueError(
                f"sample_interval_s={self.sample_interval_s} does not divide duration_s={self.duration_s} "
                "into whole samples"
            )
        for name in ("amplitudes_deg", "frequencies_hz", "axis_angles_deg"):
            values = getattr(self, name)
            if len(set(values)) != len(values):
                raise ValueError(f"{name} repeats a value")
        return self


EvaluateOutput = Literal["time_series", "spectrum", "lines"]


def _default_outputs() -> list[EvaluateOutput]:
    return ["time_series"]


class DynamicsEvaluateParams(_Body):
    """``dynamics_evaluate``: a representation (any kind of §6.3 or a dynamics model) or the axes of a
    disturbance-model version evaluated to a long time series, a spectrum and / or lines, stored as an HDF5
    result (``…/dynamics/results/{id}``). For what is too large for the instant ``POST …/dynamics/evaluate``:
    up to :data:`JOB_SERIES_SAMPLES` samples (:data:`JOB_STEPPER_SAMPLES` for a stepper drive) and
    :data:`JOB_SPECTRUM_BINS` bins.

    With a version, axis k of the evaluated axes takes the phase seed ``phase_seed + k`` (as
    ``GET …/versions/{id}/time-series``); a single representation takes ``phase_seed``."""

    representation: dict[str, Any] | None = Field(
        default=None, description="a representation's to_dict() (with its kind)"
    )
    model_version_id: uuid.UUID | None = Field(default=None, description="a disturbance-model version")
    axes: list[ChannelName] | None = Field(
        default=None, min_length=1, max_length=64, description="version: the axes to evaluate (default all)"
    )
    equipment_id: uuid.UUID | None = Field(
        default=None, description="representation: the equipment it is for (its organisation owns the result)"
    )
    outputs: list[EvaluateOutput] = Field(
        default_factory=_default_outputs, min_length=1, max_length=3, description="what to compute"
    )
    speed_rpm: SpeedRpm | None = Field(default=None, description="for speed-dependent models [rpm]")
    fs_hz: FrequencyHz | None = Field(default=None, description="time series: sampling [Hz]")
    duration_s: DurationS | None = Field(default=None, description="time series: length [s]")
    phase_seed: int | None = Field(
        default=None, ge=0, le=2**63 - 1, description="time series: seed of random phases"
    )
    spectrum_quantity: Literal["narrowband_rms", "psd"] = Field(
        default="narrowband_rms", description="spectrum: the quantity of each bin"
    )
    f_min_hz: float = Field(default=0.0, ge=0, description="spectrum: first bin centre [Hz]")
    delta_f_hz: FrequencyHz | None = Field(default=None, description="spectrum: bin width Δf [Hz]")
    n_bins: int = Field(default=1000, ge=1, le=JOB_SPECTRUM_BINS, description="spectrum: number of bins")
    line_quantity: Literal["line_0p", "line_rms"] = Field(default="line_0p", description="lines: amplitude")
    f_max_hz: FrequencyHz | None = Field(default=None, description="lines: highest line (where needed)")

    @model_validator(mode="after")
    def _source_and_outputs(self) -> DynamicsEvaluateParams:
        if (self.representation is None) == (self.model_version_id is None):
            raise ValueError("give representation (a representation dict) or model_version_id (a version)")
        if self.axes is not None and self.model_version_id is None:
            raise ValueError("axes apply to model_version_id only: a representation has one axis")
        if self.equipment_id is not None and self.model_version_id is not None:
            raise ValueError("equipment_id applies to a representation only: a version has its model's")
        if len(set(self.outputs)) != len(self.outputs):
            raise ValueError("outputs repeats a value")
        if "time_series" in self.outputs and (self.fs_hz is None or self.duration_s is None):
            raise ValueError("fs_hz and duration_s are required for the time_series output")
        if "spectrum" in self.outputs and self.delta_f_hz is None:
            raise ValueError("delta_f_hz (the bin width) is required for the spectrum output")
        return self


# --- instant evaluations ----------------------------------------------------------------------------------


# Physical ranges of the App. V structure: wide enough for any wheel or gyro (a few grams to tonnes), narrow
# enough that the whirl frequencies stay finite floating-point numbers (a 5e-324 kg rotor made them inf).
StructureMass = Annotated[float, Field(ge=1e-6, le=1e6, strict=True)]
StructureInertia = Annotated[float, Field(ge=1e-12, le=1e6, strict=True)]
StructureStiffness = Annotated[float, Field(ge=1e-6, le=1e15, strict=True)]
StructureDamping = Annotated[float, Field(ge=0, le=1e12, strict=True)]
MIN_SPEED_STEP_RPM = 1e-6
WheelSpeedRpm = Annotated[float, Field(ge=0, le=MAX_SPEED_RPM, strict=True)]


class WheelStructureBody(_Body):
    """The App. V structure: radial translation (M, k, c) and rocking (I_rr, I_zz, k_θ, c_θ)."""

    rotor_mass_kg: StructureMass = Field(description="rotor mass M_t [kg]")
    radial_stiffness_n_m: StructureStiffness = Field(description="radial stiffness k [N/m]")
    radial_damping_n_s_m: StructureDamping = Field(default=0.0, description="radial damping c [N s/m]")
    i_rr_kg_m2: StructureInertia = Field(description="transverse inertia I_rr [kg m²]")
    i_zz_kg_m2: StructureInertia = Field(description="polar inertia I_zz [kg m²]")
    rocking_stiffness_n_m_rad: StructureStiffness = Field(description="rocking stiffness k_θ [N m/rad]")
    rocking_damping_n_m_s_rad: StructureDamping = Field(
        default=0.0, description="rocking damping c_θ [N m s/rad]"
    )


class WhirlRequest(_Body):
    structure: WheelStructureBody
    speeds_rpm: list[WheelSpeedRpm] = Field(
        min_length=1, max_length=10000, description="wheel speeds [rpm] (>= 0: forward is the spin sense)"
    )


class WhirlRead(BaseModel):
    speeds_rpm: list[float]
    forward_hz: list[float]
    backward_hz: list[float]
    rocking_freq_at_rest_hz: float = Field(description="ω₀/2π, ω₀ = sqrt(k_θ/I_rr)")
    radial_freq_hz: float = Field(description="ω_r/2π, ω_r = sqrt(k/M_t) (eq. V-2)")
    inertia_ratio: float = Field(description="I_zz/I_rr")
    product_rad2_s2: list[float] = Field(description="ω_f·ω_b (= k_θ/I_rr)")
    difference_rad_s: list[float] = Field(description="ω_f − ω_b (= Ω·I_zz/I_rr)")
    equation: str


class CampbellRequest(_Body):
    structure: WheelStructureBody
    speed_min_rpm: WheelSpeedRpm = Field(default=0.0, description="lowest speed [rpm]")
    speed_max_rpm: WheelSpeedRpm = Field(gt=0, description="highest speed [rpm]")
    n_speeds: int = Field(default=201, ge=2, le=5001, description="speeds on the grid")
    harmonics: list[Annotated[float, Field(ge=1e-3, le=1e3)]] = Field(
        default_factory=lambda: [1.0, 2.0, 3.0, 4.0], min_length=1, max_length=50, description="rays h"
    )
    figure: bool = Field(default=True, description="also return the plotly figure")
    speed_unit: Literal["rpm", "rad/s", "Hz"] = Field(default="rpm", description="speed axis of the figure")
    wheel_fit_id: uuid.UUID | None = Field(
        default=None,
        description="a wheel_fit result of this project: draw the structural modes it found (dotted red: a "
        "fixed f_n, or a whirl branch of eq. V-9) over the diagram",
    )
    wheel_fit_component: ChannelName | None = Field(
        default=None, description="which fitted component's modes (default the first with a fitted mode)"
    )

    @model_validator(mode="after")
    def _range(self) -> CampbellRequest:
        if self.speed_min_rpm >= self.speed_max_rpm:
            raise ValueError(
                f"speed_min_rpm={self.speed_min_rpm} must be below speed_max_rpm={self.speed_max_rpm}"
            )
        step = (self.speed_max_rpm - self.speed_min_rpm) / (self.n_speeds - 1)
        if step < MIN_SPEED_STEP_RPM:
            raise ValueError(
                f"the speed grid {self.speed_min_rpm} … {self.speed_max_rpm} rpm in {self.n_speeds} speeds has "
                f"steps of {step:.3g} rpm; they must be at least {MIN_SPEED_STEP_RPM} rpm (widen the range "
                "or use fewer speeds)"
            )
        return self


class CampbellCrossingRead(BaseModel):
    h: float
    branch: Literal["forward", "backward", "radial"]
    speed_rpm: float = Field(description="closed form (eq. V-21 / V-2) [rpm]")
    speed_rad_s: float
    speed_numerical_rpm: float | None = Field(description="root on the grid (brentq); null if not bracketed")
    freq_hz: float
    in_range: bool
    closed_form: str


class CampbellRead(BaseModel):
    speeds_rpm: list[float]
    forward_hz: list[float]
    backward_hz: list[float]
    radial_hz: float
    harmonics: list[float]
    rays_hz: list[list[float]]
    crossings: list[CampbellCrossingRead]
    figure: dict[str, Any] | None


class IsolatorLine(_Body):
    freq_hz: FrequencyHz
    amplitude_n: ForceN = Field(description="0-p amplitude before the isolator [N]")


class GyroSumRequest(_Body):
    """Gyros with slightly different speeds: the vector-sum bound of their imbalance forces."""

    amplitudes_n: list[ForceN] = Field(min_length=1, max_length=6)
    spin_axes: list[Annotated[list[float], Field(min_length=3, max_length=3)]] = Field(
        min_length=1, max_length=6
    )

    @model_validator(mode="after")
    def _sizes(self) -> GyroSumRequest:
        if len(self.amplitudes_n) != len(self.spin_axes):
            raise ValueError(f"{len(self.amplitudes_n)} amplitudes_n but {len(self.spin_axes)} spin_axes")
        for axis in self.spin_axes:
            if not all(math.isfinite(v) for v in axis) or math.hypot(*axis) == 0.0:
                raise ValueError("every spin axis must be a finite, non-zero vector")
        return self


class IsolatorRequest(_Body):
    """A spring–mass–damper isolator given by ω_n and ζ, or by m, k, c (eqs. 10.2.2.2-5 … -8)."""

    natural_freq_hz: FrequencyHz | None = None
    damping_ratio: float | None = Field(default=None, ge=0, lt=1)
    mass_kg: MassKg | None = None
    stiffness_n_m: Stiffness | None = None
    damping_n_s_m: float | None = Field(default=None, ge=0)
    f_min_hz: FrequencyHz = Field(default=1.0, description="lowest frequency of the curve [Hz]")
    f_max_hz: FrequencyHz = Field(default=1000.0, description="highest frequency of the curve [Hz]")
    n_points: int = Field(default=400, ge=2, le=20000)
    spacing: Literal["log", "linear"] = "log"
    lines: list[IsolatorLine] = Field(
        default_factory=list, max_length=50, description="lines to carry through"
    )
    gyro_sum: GyroSumRequest | None = None

    @model_validator(mode="after")
    def _one_form(self) -> IsolatorRequest:
        modal = self.natural_freq_hz is not None or self.damping_ratio is not None
        physical = (
            self.mass_kg is not None or self.stiffness_n_m is not None or self.damping_n_s_m is not None
        )
        if modal == physical:
            raise ValueError(
                "give natural_freq_hz and damping_ratio, or mass_kg, stiffness_n_m and damping_n_s_m"
            )
        if modal and (self.natural_freq_hz is None or self.damping_ratio is None):
            raise ValueError("natural_freq_hz and damping_ratio go together")
        if physical and (self.mass_kg is None or self.stiffness_n_m is None or self.damping_n_s_m is None):
            raise ValueError("mass_kg, stiffness_n_m and damping_n_s_m go together")
        if self.f_min_hz >= self.f_max_hz:
            raise ValueError(f"f_min_hz={self.f_min_hz} must be below f_max_hz={self.f_max_hz}")
        return self


class CryocoolerRequest(_Body):
    """Two opposed drive mechanisms m_e ẍ + c_e ẋ + k_e x = F sin ωt split by the asymmetries (§10.3)."""

    axis: ChannelName = "Fz"
    drive_freq_hz: FrequencyHz
    mass_kg: MassKg
    damping_n_s_m: Damping = Field()
    stiffness_n_m: Stiffness
    force_amplitude_n: ForceN = Field()
    delta_mass_kg: float = 0.0
    delta_damping_n_s_m: float = 0.0
    delta_stiffness_n_m: float = 0.0
    delta_force_n: float = 0.0
    delta_phase_rad: float = 0.0
    quadratic_stiffness_n_m2: float = 0.0
    cubic_stiffness_n_m3: float = Field(
        default=0.0, ge=-MAX_STIFFNESS, le=MAX_STIFFNESS, allow_inf_nan=False, strict=True
    )
    n_harmonics: int = Field(default=1, ge=1, le=50)
    method: Literal["harmonic_balance", "time_integration"] = "harmonic_balance"


class StepperRequest(_Body):
    """A pulse train through a spring–damper gear (§10.4): the torque waveform and its lines."""

    axis: ChannelName = "Mz"
    pulse_rate_hz: FrequencyHz
    pulse_width_s: DurationS
    motor_model: Literal["magnetic_spring", "torque_pulse", "torque_doublet"]
    motor_inertia_kg_m2: InertiaKgM2
    load_inertia_kg_m2: InertiaKgM2
    gear_stiffness_n_m_rad: Stiffness
    gear_damping_n_m_s_rad: Damping = Field()
    gear_ratio: float = Field(default=1.0, gt=0, le=1e4, allow_inf_nan=False)
    motor_damping_n_m_s_rad: float = Field(default=0.0, ge=0)
    load_damping_n_m_s_rad: float = Field(default=0.0, ge=0)
    direction: Literal["cw", "ccw"] = "cw"
    step_angle_rad: float = Field(default=0.0, ge=0, description="motor-side step angle [rad]")
    energized_stiffness_n_m_rad: float = Field(default=0.0, ge=0)
    detent_stiffness_n_m_rad: float = Field(default=0.0, ge=0)
    pulse_torque_n_m: float = Field(default=0.0, ge=0)
    settle_s: float = Field(default=5.0, ge=0, le=600)
    record_periods: int = Field(default=4, ge=1, le=1000)
    oversampling: int = Field(default=32, ge=4, le=1024)
    fs_hz: FrequencyHz = Field(default=3000.0, description="sampling of the waveform [Hz]")
    duration_s: DurationS = Field(default=1.0, le=600, description="waveform length from rest [s]")
    f_max_hz: FrequencyHz = Field(default=250.0, description="highest line [Hz]")
    max_points: int = Field(default=4000, ge=16, le=200000, description="waveform points returned")

    def representation_fields(self) -> dict[str, Any]:
        return self.model_dump(exclude={"fs_hz", "duration_s", "f_max_hz", "max_points"})


class EvaluateRequest(_Body):
    """Evaluate any representation dict (§6.3 kinds and the dynamics models) without storing it."""

    representation: dict[str, Any] = Field(description="a representation's to_dict() (with its kind)")
    output: Literal["lines", "spectrum", "time_series"] = "lines"
    speed_rpm: SpeedRpm | None = Field(default=None, description="for speed-dependent models [rpm]")
    quantity: Literal["line_0p", "line_rms", "psd", "narrowband_rms"] | None = Field(
        default=None,
        description="lines: line_0p (default) / line_rms; spectrum: narrowband_rms (default) / psd",
    )
    f_max_hz: FrequencyHz | None = Field(default=None, description="lines: highest line (where needed)")
    f_min_hz: float = Field(default=0.0, ge=0, description="spectrum: first bin centre [Hz]")
    delta_f_hz: FrequencyHz | None = Field(default=None, description="spectrum: bin width Δf [Hz]")
    n_bins: int = Field(
        default=1000,
        ge=1,
        le=JOB_SPECTRUM_BINS,
        description=f"spectrum: number of bins (at most {INSTANT_SPECTRUM_BINS} here; more in a "
        "dynamics_evaluate job)",
    )
    fs_hz: FrequencyHz | None = Field(default=None, description="time series: sampling [Hz]")
    duration_s: DurationS | None = Field(default=None, description="time series: length [s]")
    phase_seed: int | None = Field(
        default=None, ge=0, le=2**63 - 1, description="time series: seed of random phases"
    )
    max_points: int = Field(default=4000, ge=16, le=200000, description="time series: points returned")


# --- answers ------------------------------------------------------------------------------------------------


class LineRead(BaseModel):
    freq_hz: float
    amplitude: float
    phase_rad: float | None
    label: str | None


class LinesRead(BaseModel):
    axis: str
    quantity: str = Field(description="line_0p or line_rms")
    unit: str = Field(description="e.g. 'N 0-p', 'N m rms'")
    speed_rpm: float | None
    dc_value: float
    lines: list[LineRead]
    source_kind: str


class SeriesRead(BaseModel):
    axis: str
    unit: str
    fs_hz: float
    n_samples: int
    time_s: list[float] = Field(description="kept sample times (min/max envelope when decimated)")
    value: list[float]
    decimated: bool
    phase_source: str
    phase_seed: int | None
    note: str


class SpectrumRead(BaseModel):
    axis: str
    quantity: str
    unit: str
    delta_f_hz: float | None
    freq_hz: list[float]
    value: list[float | None] = Field(description="null where the representation does not define it")
    speed_rpm: float | None
    source_kind: str


class BearingLineRead(BaseModel):
    name: str
    freq_hz: float
    order: float = Field(description="multiple h of the shaft speed")


class BearingFrequenciesRead(BaseModel):
    equipment_id: uuid.UUID
    speed_rpm: float
    shaft_hz: float
    rotating_ring: Literal["inner", "outer"]
    gamma: float = Field(description="γ = D_w cos α / D_pw")
    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_deg: float
    ball_count: int
    lines: list[BearingLineRead]
    equations: list[str]


class StaticMassRead(BaseModel):
    equipment_id: uuid.UUID
    matrix: list[list[float]] = Field(
        description="6×6 M_S: [Fx Fy Fz Tx Ty Tz] = M_S [a_x a_y a_z α_x α_y α_z]"
    )
    row_units: list[str]
    column_units: list[str]
    mass_kg: float
    centre_of_mass_m: list[float]
    inertia_about_reference_kg_m2: list[list[float]]
    inertia_about_centre_of_mass_kg_m2: list[list[float]]
    equation: str


class IsolatorRead(BaseModel):
    natural_freq_hz: float
    damping_ratio: float
    peak_freq_hz: float = Field(description="maximum of |T|")
    peak_transmissibility: float
    displacement_peak_freq_hz: float | None = Field(description="the manual's ω_n sqrt(1 − 2ζ²)")
    mass_kg: float | None
    stiffness_n_m: float | None
    damping_n_s_m: float | None
    freq_hz: list[float]
    transmissibility: list[float]
    phase_deg: list[float]
    lines: list[dict[str, float]]
    gyro_sum: dict[str, Any] | None
    equation: str


class CryocoolerRead(BaseModel):
    closed_form: dict[str, float | None] = Field(
        description="linear residual at the drive frequency (fig. 10.3.1.2-2); cancellation_ratio "
        "(|F̂_res|/|F̂_a|) is null when force_amplitude_n is 0"
    )
    lines: LinesRead
    representation: dict[str, Any]


class StepperRead(BaseModel):
    waveform: SeriesRead
    lines: LinesRead
    gear_torsion_freq_hz: float
    representation: dict[str, Any]


class EvaluateRead(BaseModel):
    kind: str
    lines: LinesRead | None = None
    spectrum: SpectrumRead | None = None
    time_series: SeriesRead | None = None


# --- results ------------------------------------------------------------------------------------------------


class InputRead(BaseModel):
    kind: str
    id: uuid.UUID
    sha256: str


class DynamicsResultListItem(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    project_id: uuid.UUID
    equipment_id: uuid.UUID | None
    organisation_id: uuid.UUID | None
    kind: DynamicsKind
    job_id: uuid.UUID | None
    result_sha256: str = Field(description="SHA-256 of the HDF5 result blob")
    result_size_bytes: int
    software_version: str
    created_at: datetime


class DynamicsResultRead(DynamicsResultListItem):
    params: dict[str, Any] = Field(description="the parameters as requested (validated)")
    resolved: dict[str, Any] = Field(description="the parameters actually used")
    inputs: list[InputRead] = Field(description="what was read, with the SHA-256 of its blob")
    summary: dict[str, Any] = Field(description="small results, values with their units")
    tables: dict[str, list[str]] = Field(description="array tables of the result (data?table=…)")


# --- recordings: loss torque and zero crossing (§10.1.3.3, §10.1.3.4) ------------------------------------


class LossTorqueRequest(_Body):
    """Loss-torque variation ΔT = I_zz·dω/dt from a tachometer channel of the recording (§10.1.3.3)."""

    tach_channel: ChannelName = Field(description="the tachometer pulse channel")
    pulses_per_rev: int = Field(ge=1, le=100000, description="tachometer pulses per revolution P")
    threshold: float | None = Field(
        default=None, description="crossing level in the channel's stored unit (default midway min–max)"
    )
    i_zz_kg_m2: InertiaKgM2 | None = Field(
        default=None, description="rotor polar inertia [kg m²] (default: the wheel's rotor_izz_kgm2)"
    )
    band_hz: list[FrequencyHz] | None = Field(
        default_factory=lambda: [0.1, 10.0],
        min_length=2,
        max_length=2,
        description="pass band [low, high] [Hz]; null keeps the unfiltered derivative (mean removed)",
    )
    filter_order: int = Field(default=4, ge=1, le=12, description="Butterworth order of the band-pass")
    resample_hz: FrequencyHz | None = Field(
        default=None, description="uniform grid of ω [Hz] (default the mean revolution rate)"
    )
    edge_trim_s: float = Field(default=0.0, ge=0, allow_inf_nan=False, description="trimmed at each end [s]")
    max_points: int = Field(default=4000, ge=16, le=200000, description="points of the series and spectrum")


class DecimatedRead(BaseModel):
    x: list[float] = Field(description="abscissa (time [s] or frequency [Hz]; min/max envelope if decimated)")
    value: list[float]
    n_points: int = Field(description="points before decimation")
    decimated: bool


class LossTorqueRead(BaseModel):
    recording_id: uuid.UUID
    tach_channel: str
    n_pulses: int
    pulses_per_rev: int
    i_zz_kg_m2: float
    i_zz_source: Literal["body", "equipment"]
    band_hz: list[float] | None
    filter_order: int
    edge_trim_s: float
    fs_hz: float = Field(description="sampling of the resampled speed and torque [Hz]")
    mean_speed_rad_s: float
    mean_speed_rpm: float
    max_minus_min_n_m: float = Field(description="max − min of ΔT over the trimmed record [N m]")
    rms_n_m: float = Field(description="rms of ΔT over the trimmed record [N m]")
    torque_n_m: DecimatedRead = Field(description="ΔT against time [s]")
    speed_rad_s: DecimatedRead = Field(description="ω against time [s]")
    spectrum_n_m: DecimatedRead = Field(description="0-p amplitude of ΔT against frequency [Hz]")
    amplitude_kind: str
    unit: str = "N m"
    equation: str


class ZeroCrossingRequest(_Body):
    """Zero-crossing friction step and ripple from a torque channel and a speed channel (§10.1.3.4)."""

    torque_channel: ChannelName = Field(description="the torque-ripple-meter channel [N m]")
    speed_channel: ChannelName = Field(description="the wheel-speed channel")
    speed_unit: Literal["rad/s", "rpm"] | None = Field(
        default=None,
        description="unit of the speed channel's stored values; default rad/s for a speed channel "
        "(speeds are stored in rad/s at ingest), required for any other channel",
    )
    window_rad_s: DurationS = Field(description="|Ω| up to which samples count on each side [rad/s]")
    exclude_rad_s: float = Field(
        default=0.0, ge=0, allow_inf_nan=False, description="|Ω| up to which samples are left out [rad/s]"
    )
    lowpass_hz: FrequencyHz | None = Field(default=None, description="zero-phase low-pass first [Hz]")
    filter_order: int = Field(default=4, ge=1, le=12)


class ZeroCrossingRead(BaseModel):
    recording_id: uuid.UUID
    torque_channel: str
    torque_unit: str
    speed_channel: str
    speed_unit: Literal["rad/s", "rpm"]
    crossing_time_s: float = Field(description="from the first sample of the recording [s]")
    step_n_m: float = Field(description="mean torque after − before the crossing [N m]")
    torque_before_n_m: float
    torque_after_n_m: float
    ripple_before_p_p_n_m: float
    ripple_after_p_p_n_m: float
    max_minus_min_n_m: float = Field(description="max − min over both sides of the window [N m]")
    window_rad_s: float
    exclude_rad_s: float
    lowpass_hz: float | None
    fs_hz: float


# --- isolator identification, coupled response ---------------------------------------------------------


class IsolatorIdentifyRequest(_Body):
    """A measured transmissibility |T| or a complex FRF (re/im) → ω_n, ζ (§10.2.2.2)."""

    freq_hz: list[FrequencyOrZeroHz] = Field(
        min_length=5, max_length=200000, description="increasing frequencies [Hz]"
    )
    transmissibility: list[Annotated[float, Field(allow_inf_nan=False)]] | None = Field(
        default=None, max_length=200000, description="|T| at freq_hz (give this or frf_re and frf_im)"
    )
    frf_re: list[Annotated[float, Field(allow_inf_nan=False)]] | None = Field(
        default=None, max_length=200000, description="Re T(jω) at freq_hz"
    )
    frf_im: list[Annotated[float, Field(allow_inf_nan=False)]] | None = Field(
        default=None, max_length=200000, description="Im T(jω) at freq_hz"
    )
    method: Literal["least_squares", "half_power"] = "least_squares"


class IsolatorIdentifyRead(BaseModel):
    natural_freq_hz: float
    damping_ratio: float
    peak_freq_hz: float
    peak_transmissibility: float
    method: Literal["least_squares", "half_power"]
    kind: Literal["magnitude", "complex"]
    relative_rms_residual: float = Field(description="rms of log|T| (magnitude) or |ΔT|/|T| (complex)")
    half_power_natural_freq_hz: float
    half_power_damping_ratio: float
    n_points: int
    freq_hz: list[float]
    fitted_transmissibility: list[float] = Field(description="|T| of the fitted model at freq_hz")
    fitted_phase_deg: list[float]
    equation: str


# the coupled-response and dynamic-mass bodies live in their own module; callers use them from here
from .mass_schemas import (  # noqa: E402  (after _Body, which they extend)
    ComplexMatrices as ComplexMatrices,
)
from .mass_schemas import (  # noqa: E402
    ComplexMatricesRead as ComplexMatricesRead,
)
from .mass_schemas import (  # noqa: E402
    ComplexRead as ComplexRead,
)
from .mass_schemas import (  # noqa: E402
    ComplexVectors as ComplexVectors,
)
from .mass_schemas import (  # noqa: E402
    CoupledResponseRead as CoupledResponseRead,
)
from .mass_schemas import (  # noqa: E402
    CoupledResponseRequest as CoupledResponseRequest,
)
from .mass_schemas import (  # noqa: E402
    DynamicMassModeRead as DynamicMassModeRead,
)
from .mass_schemas import (  # noqa: E402
    DynamicMassRead as DynamicMassRead,
)
from .mass_schemas import (  # noqa: E402
    DynamicMassRequest as DynamicMassRequest,
)
from .mass_schemas import (  # noqa: E402
    ModeBody as ModeBody,
)


class DynamicsResultPage(Page[DynamicsResultListItem]):
    """A page of dynamics results."""
