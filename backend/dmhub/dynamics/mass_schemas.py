"""Bodies and answers of the coupled-response and dynamic-mass evaluations (App. I, App. II), re-exported by
:mod:`dmhub.dynamics.schemas`."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, Field, model_validator

from dmhub.core.bounds import Damping, FrequencyHz, FrequencyOrZeroHz, MassKg

from .schemas import _Body


class ComplexMatrices(_Body):
    """Complex (n_freq, rows, cols) arrays as real and imaginary parts (im omitted: real)."""

    re: list[list[list[float]]]
    im: list[list[list[float]]] | None = None


class ComplexVectors(_Body):
    """Complex (n_freq, n) arrays as real and imaginary parts (im omitted: real)."""

    re: list[list[float]]
    im: list[list[float]] | None = None


class CoupledResponseRequest(_Body):
    """N sources on a structure at the interface (eqs. 6.4-1, I.4-1), per frequency; n = dof_per_source·N."""

    freq_hz: list[FrequencyOrZeroHz] = Field(min_length=1, max_length=20000)
    structure_dynamic_mass: ComplexMatrices = Field(description="ˢM (n_freq, n, n) [kg, kg m, kg m²]")
    source_dynamic_mass: ComplexMatrices = Field(description="ᴰM (n_freq, n, n), block diagonal")
    blocked_force: ComplexVectors = Field(description="ᴰW (n_freq, n) [N, N m]")
    structure_transfer: ComplexMatrices | None = Field(
        default=None, description="ˢG (n_freq, M, n): interface → evaluation-point accelerations"
    )
    dof_per_source: int = Field(default=6, ge=1, le=6, description="interface DOF of one source")


class ComplexRead(BaseModel):
    re: list[list[float]]
    im: list[list[float]]
    abs: list[list[float]]


class CoupledResponseRead(BaseModel):
    freq_hz: list[float]
    n_sources: int
    n_interface_dof: int
    n_evaluation_dof: int | None
    interface_force: ComplexRead = Field(description="F₂ = ˢM(ˢM + ᴰM)⁻¹ᴰW (n_freq, n) [N, N m]")
    interface_acceleration: ComplexRead = Field(description="A₂ = (ˢM + ᴰM)⁻¹ᴰW (n_freq, n) [m/s², rad/s²]")
    evaluation_acceleration: ComplexRead | None = Field(
        description="A₁ = ˢG·A₂ (n_freq, M) [m/s², rad/s²], when ˢG is given"
    )
    equations: list[str]


# --- dynamic mass from modal data (eq. II.1-35) ---------------------------------------------------------

MassRow = Annotated[list[Annotated[float, Field(allow_inf_nan=False)]], Field(min_length=1, max_length=60)]
MassMatrix = Annotated[list[MassRow], Field(min_length=1, max_length=60)]


class ModeBody(_Body):
    """One fixed-interface mode: f_i, ζ_i and its effective mass M_ei, given directly or as the coupling
    vector δ_i with the modal mass μ_i (M_ei = δ_i·δ_iᵀ/μ_i, eqs. II.1-22/-23/-28)."""

    natural_freq_hz: FrequencyHz = Field(description="fixed-interface natural frequency f_i [Hz]")
    damping_ratio: Damping = Field(allow_inf_nan=False, description="modal damping ratio ζ_i")
    effective_mass: MassMatrix | None = Field(
        default=None, description="M_ei (n × n, symmetric) [kg, kg m, kg m²]"
    )
    participation: MassRow | None = Field(
        default=None, description="coupling vector δ_i (n values) such that δ_i·δ_iᵀ/μ_i is M_ei"
    )
    modal_mass_kg: MassKg | None = Field(
        default=None, description="modal mass μ_i with participation (default 1: mass-normalised modes)"
    )

    @model_validator(mode="after")
    def _one_form(self) -> ModeBody:
        if (self.effective_mass is None) == (self.participation is None):
            raise ValueError("give effective_mass (M_ei) or participation (δ_i), not both or neither")
        if self.modal_mass_kg is not None and self.participation is None:
            raise ValueError("modal_mass_kg goes with participation (M_ei = δ_i·δ_iᵀ/μ_i)")
        return self


class DynamicMassRequest(_Body):
    """The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei of eq. II.1-35 from modal data, on a frequency grid.

    Give the static mass M_S (eq. II.1-38, M(0)) or the residual mass M_R = M_S − Σ M_ei (the mass rigidly on
    the interface, M(∞)). ``?format=h5`` answers an HDF5 file holding ``freq_hz`` and
    ``<role>_dynamic_mass`` as ``POST …/dynamics/coupled-response/hdf5`` reads them."""

    freq_hz: list[FrequencyOrZeroHz] = Field(min_length=1, max_length=20000, description="frequencies [Hz]")
    static_mass: MassMatrix | None = Field(default=None, description="M_S (n × n) [kg, kg m, kg m²]")
    residual_mass: MassMatrix | None = Field(default=None, description="M_R = M_S − Σ M_ei (n × n)")
    modes: list[ModeBody] = Field(default_factory=list, max_length=1000, description="the modes")
    dof: list[Literal["translation", "rotation"]] | None = Field(
        default=None,
        min_length=1,
        max_length=60,
        description="kind of each interface DOF, for the units (default: x y z translations and rotations "
        "for n = 6, translations otherwise)",
    )
    role: Literal["source", "structure"] = Field(
        default="source",
        description="HDF5: store it as source_dynamic_mass (ᴰM) or structure_dynamic_mass (ˢM)",
    )

    @model_validator(mode="after")
    def _one_mass(self) -> DynamicMassRequest:
        if (self.static_mass is None) == (self.residual_mass is None):
            raise ValueError(
                "give static_mass (M_S) or residual_mass (M_R = M_S − Σ M_ei), not both or neither"
            )
        return self


class ComplexMatricesRead(BaseModel):
    re: list[list[list[float]]]
    im: list[list[list[float]]]
    abs: list[list[list[float]]]
    phase_deg: list[list[list[float]]]


class DynamicMassModeRead(BaseModel):
    natural_freq_hz: float
    damping_ratio: float
    effective_mass: list[list[float]] = Field(description="M_ei [kg, kg m, kg m²]")


class DynamicMassRead(BaseModel):
    freq_hz: list[float]
    n_dof: int
    dof: list[Literal["translation", "rotation"]]
    unit: list[list[str]] = Field(description="unit of each element: kg, kg m or kg m^2")
    dynamic_mass: ComplexMatricesRead = Field(
        description="M(ω) (n_freq, n, n); re/im can be sent as source_dynamic_mass or structure_dynamic_mass "
        "of POST …/dynamics/coupled-response"
    )
    static_mass: list[list[float]] = Field(description="M_S = M(0)")
    residual_mass: list[list[float]] = Field(description="M_R = M_S − Σ M_ei = M(∞)")
    modes: list[DynamicMassModeRead]
    role: Literal["source", "structure"]
    equation: str
