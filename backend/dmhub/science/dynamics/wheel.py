"""Reaction-wheel disturbance science (manual §10.1, App. V).

Contents
--------
* Bearing defect frequencies from the geometry, inner or outer ring rotating (eqs. 10.1.2-1 … 10.1.2-4).
* Static and dynamic imbalance from the 1N line amplitudes across speeds (eqs. 10.1.2-5 … 10.1.2-8).
* The empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (App. V, Masterson 1999): the table,
  its evaluation at any speed and its identification from a waterfall of constant-speed PSDs.
* The analytical model of App. V: radial translation (M, k, c), rocking (I_rr, I_zz, k_θ, c_θ) with
  gyroscopic whirl, the transmitted force / torque of each harmonic and the Campbell diagram.
* Loss-torque variation from tachometer pulse times (§10.1.3.3) and the zero-crossing torque step and
  ripple from a torque-ripple-meter record (§10.1.3.4).

Units are SI throughout: speeds Ω in rad/s, frequencies in Hz, imbalance in kg m and kg m² (the g·cm and
g·cm² figures are reported alongside; 1 kg m = 1e5 g cm, 1 kg m² = 1e7 g cm²).

Rocking equations with gyroscopic coupling (App. V, eqs. V-3 … V-10)
--------------------------------------------------------------------
Let the rotor spin at +Ω about z with polar inertia I_zz and transverse inertia I_rr, and let θ be the
small tilt about x and φ the tilt about y (the first parameter list of fig. V-1; the seed's second list
swaps the two names, which only flips the sign of the coupling matrix). The spin axis is then
s ≈ (φ, −θ, 1), the angular momentum H ≈ I_rr·(θ̇, φ̇, 0) + I_zz·Ω·s and Euler's law dH/dt = T with the
support torque −k_θ·(θ, φ) − c_θ·(θ̇, φ̇) gives exactly eq. V-5::

    I_rr θ̈ + c_θ θ̇ + Ω I_zz φ̇ + k_θ θ = T_x(t)
    I_rr φ̈ + c_θ φ̇ − Ω I_zz θ̇ + k_θ φ = T_y(t)

(V-3 is the same with the small imbalance masses kept; they are dropped, m_s = m_d = 0, as the manual
does for V-5). With the complex tilt ψ = θ + jφ the pair collapses to one equation::

    I_rr ψ̈ + (c_θ − jΩ I_zz) ψ̇ + k_θ ψ = T_x + jT_y.

A torque rotating *with* the spin, T_x + jT_y = T·e^{+jωt} (forward), gives ψ = Ψe^{+jωt} with
Ψ = T / (k_θ − I_rr ω² + Ω I_zz ω + jωc_θ); one rotating *against* the spin (e^{−jωt}, backward) gives
Ψ = T / (k_θ − I_rr ω² − Ω I_zz ω − jωc_θ). The undamped zeros of these denominators are the two roots
of V-8, i.e. V-9: ω_{f,b} = ±Ω·I_zz/(2I_rr) + sqrt((Ω·I_zz/(2I_rr))² + k_θ/I_rr), so that
ω_f·ω_b = k_θ/I_rr and ω_f − ω_b = Ω·I_zz/I_rr. The torque transmitted to the (blocked) base is that of
the support, k_θ·ψ + c_θ·ψ̇. Written for the e^{+jωt} phasor of each real component (the backward
gain is the complex conjugate of the e^{−jωt} one), the rocking transmissibilities are::

    G_f(ω) = (k_θ + jωc_θ) / (k_θ − I_rr ω² + Ω I_zz ω + jωc_θ)        forward
    G_b(ω) = (k_θ + jωc_θ) / (k_θ − I_rr ω² − Ω I_zz ω + jωc_θ)        backward

A harmonic h crosses the backward whirl where hΩ = ω_b(Ω), i.e. Ω = ω₀/sqrt(h(h + I_zz/I_rr)), and the
forward one where hΩ = ω_f(Ω), Ω = ω₀/sqrt(h(h − I_zz/I_rr)) (only for h > I_zz/I_rr), ω₀ = sqrt(k_θ/I_rr)
(eq. V-21 written as a speed). A planar (single-axis) harmonic T_x = A·cos ωt is half forward, half
backward: with phasors (A, B) of (T_x, T_y) the transmitted phasors are::

    [A'; B'] = [[S, jD], [−jD, S]]·[A; B],   S = (G_f + G_b)/2,   D = (G_f − G_b)/2

(a forward pair has B = −jA and comes out as G_f·A, a backward pair B = +jA as G_b·A); at Ω = 0,
G_f = G_b and D = 0.

The radial translation (eq. V-1/V-11) is an ordinary single-degree-of-freedom mount,
M ẍ + c ẋ + k x = F(t), and the force on the base is k x + c ẋ, so G_r(ω) = (k + jωc)/(k − Mω² + jωc);
it is crossed by harmonic h at Ω = ω_r/h, ω_r = sqrt(k/M) (eq. V-2). The manual's eqs. V-17 and V-26
keep only the spring term (F = k x, T = k_θ θ); ``transmitted="spring_only"`` reproduces that choice.

The seed's particular solutions V-14, V-23 and V-24 are OCR-damaged (a missing square in the first
denominator, ξ_T = c/(2ω_T) without the mass, the mixed θ/φ coefficients of V-23); they are not
transcribed — the complex-amplitude solution above is exact for the same equations and is checked
against a time integration of V-5 in the tests.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science._lazy import lazy_module
from dmhub.science.dynamics.wheel_modes import (
    FittedMode,
    GainKind,
    HarmonicModesFit,
    ModeStart,
    fit_harmonics_with_modes,
)

ndimage = lazy_module("scipy.ndimage")
optimize = lazy_module("scipy.optimize")
signal = lazy_module("scipy.signal")

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

COMPONENTS: tuple[str, ...] = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
COMPONENT_UNITS: dict[str, str] = {"Fx": "N", "Fy": "N", "Fz": "N", "Mx": "N m", "My": "N m", "Mz": "N m"}
KG_M_TO_G_CM = 1.0e5
KG_M2_TO_G_CM2 = 1.0e7

RotatingRing = Literal["inner", "outer"]
SpeedUnit = Literal["rad/s", "Hz"]
Transmitted = Literal["spring_and_damper", "spring_only"]
WhirlSense = Literal["forward", "backward"]
ExcitationSense = Literal["forward", "backward", "planar"]
ModeModel = Literal["auto", "fit", "exclude"]
MODE_MODELS: tuple[str, ...] = ("auto", "fit", "exclude")
BearingLineKind = Literal["cage", "ball_spin", "ball_defect", "outer_race", "inner_race"]
BEARING_LINE_KINDS: tuple[str, ...] = ("cage", "ball_spin", "ball_defect", "outer_race", "inner_race")


# ---------------------------------------------------------------------------------------------------
# validation helpers
# ---------------------------------------------------------------------------------------------------


def _positive(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name}={value!r} must be a finite positive number")
    return value


def _non_negative(name: str, value: float) -> float:
    value = float(value)
    if not math.isfinite(value) or value < 0.0:
        raise ValueError(f"{name}={value!r} must be a finite number >= 0")
    return value


def _float_1d(name: str, values: ArrayLike, *, min_size: int = 1) -> FloatArray:
    array = np.asarray(values, dtype=np.float64)
    if array.ndim == 0:
        array = array.reshape(1)
    if array.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {array.shape}")
    if array.size < min_size:
        raise ValueError(f"{name} needs at least {min_size} values, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} contains non-finite values")
    return array


def _fit_through_origin(x: FloatArray, y: FloatArray) -> tuple[float, float, float]:
    """Least squares y ≈ b·x through the origin; returns (b, standard error of b, residual rms)."""
    solution, _, _, _ = np.linalg.lstsq(x[:, np.newaxis], y, rcond=None)
    coefficient = float(solution[0])
    residual = y - coefficient * x
    n = x.size
    rss = float(residual @ residual)
    sxx = float(x @ x)
    stderr = math.sqrt(rss / (n - 1) / sxx) if n > 1 and sxx > 0.0 else math.nan
    return coefficient, stderr, math.sqrt(rss / n)


# ---------------------------------------------------------------------------------------------------
# bearings (eqs. 10.1.2-1 … 10.1.2-4)
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BearingGeometry:
    """Ball-bearing geometry: ball diameter D_w, pitch diameter D_pw, contact angle α, ball count Z."""

    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_rad: float
    n_balls: int

    def __post_init__(self) -> None:
        _positive("ball_diameter_m", self.ball_diameter_m)
        _positive("pitch_diameter_m", self.pitch_diameter_m)
        if self.ball_diameter_m >= self.pitch_diameter_m:
            raise ValueError(
                f"ball_diameter_m={self.ball_diameter_m} must be smaller than "
                f"pitch_diameter_m={self.pitch_diameter_m}"
            )
        if not 0.0 <= float(self.contact_angle_rad) < math.pi / 2:
            raise ValueError(f"contact_angle_rad={self.contact_angle_rad} must be in [0, π/2)")
        if int(self.n_balls) != self.n_balls or self.n_balls < 1:
            raise ValueError(f"n_balls={self.n_balls} must be a positive integer")

    @property
    def gamma(self) -> float:
        """γ = D_w·cos α / D_pw (eq. 10.1.2-1)."""
        return self.ball_diameter_m * math.cos(self.contact_angle_rad) / self.pitch_diameter_m


@dataclass(frozen=True)
class BearingFrequencies:
    """Bearing defect frequencies [Hz] in the stationary (housing) frame.

    ``cage_hz`` is the cage (fundamental train, FTF) speed, ``ball_spin_hz`` the ball spin about its own
    axis relative to the cage (BSF), ``ball_defect_hz`` = 2·BSF (a ball defect touches both races per
    spin), ``outer_race_hz`` / ``inner_race_hz`` the ball-pass frequencies over a point of the outer /
    inner race (BPFO / BPFI).
    """

    shaft_hz: float
    rotating_ring: str
    gamma: float
    cage_hz: float
    ball_spin_hz: float
    ball_defect_hz: float
    outer_race_hz: float
    inner_race_hz: float
    geometry: BearingGeometry

    def orders(self) -> dict[str, float]:
        """Each line as a multiple h of the shaft speed (the harmonic number of the empirical model)."""
        return {
            "cage": self.cage_hz / self.shaft_hz,
            "ball_spin": self.ball_spin_hz / self.shaft_hz,
            "ball_defect": self.ball_defect_hz / self.shaft_hz,
            "outer_race": self.outer_race_hz / self.shaft_hz,
            "inner_race": self.inner_race_hz / self.shaft_hz,
        }


def bearing_frequencies(
    shaft_hz: float, geometry: BearingGeometry, *, rotating_ring: RotatingRing = "inner"
) -> BearingFrequencies:
    """Bearing defect frequencies for one ring rotating at ``shaft_hz`` and the other fixed.

    With ring speeds f_i (inner) and f_o (outer) and γ = D_w cos α / D_pw, pure rolling gives the cage
    speed f_c = ((1 − γ)·f_i + (1 + γ)·f_o)/2, the ball spin BSF = D_pw/(2D_w)·(1 − γ²)·|f_i − f_o|,
    BPFO = Z·|f_o − f_c| and BPFI = Z·|f_i − f_c|. Inner ring rotating (eqs. 10.1.2-1/-2):
    FTF = (1 − γ)/2·n, BSF = D_pw/(2D_w)·(1 − γ²)·n (the seed's (1/γ − γ)·cos α·n/2 is the same number),
    BPFO = Z·FTF, BPFI = Z·(n − FTF). Outer ring rotating: FTF = (1 + γ)/2·n (≈ 0.6 n, §7.2.2.2) while
    BPFO and BPFI keep their values. The seed's eqs. 10.1.2-3/-4 (S_o = ωZ, S_I = (1 − ω)Z) are OCR-garbled;
    these are the standard forms.

    Parameters
    ----------
    shaft_hz : float
        Rotation frequency n of the rotating ring [Hz], > 0.
    geometry : BearingGeometry
        Ball and pitch diameters [m], contact angle [rad] and number of balls.
    rotating_ring : {"inner", "outer"}
        Which ring turns with the rotor; the other is fixed to the housing.
    """
    n = _positive("shaft_hz", shaft_hz)
    if rotating_ring not in ("inner", "outer"):
        raise ValueError(f"rotating_ring={rotating_ring!r} must be 'inner' or 'outer'")
    gamma = geometry.gamma
    f_inner, f_outer = (n, 0.0) if rotating_ring == "inner" else (0.0, n)
    f_cage = ((1.0 - gamma) * f_inner + (1.0 + gamma) * f_outer) / 2.0
    bsf = geometry.pitch_diameter_m / (2.0 * geometry.ball_diameter_m) * (1.0 - gamma**2) * n
    z = geometry.n_balls
    return BearingFrequencies(
        shaft_hz=n,
        rotating_ring=rotating_ring,
        gamma=gamma,
        cage_hz=f_cage,
        ball_spin_hz=bsf,
        ball_defect_hz=2.0 * bsf,
        outer_race_hz=z * abs(f_outer - f_cage),
        inner_race_hz=z * abs(f_inner - f_cage),
        geometry=geometry,
    )


# ---------------------------------------------------------------------------------------------------
# imbalance (eqs. 10.1.2-5 … 10.1.2-8)
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ImbalanceResult:
    """Static U_s [kg m] and dynamic U_d [kg m²] imbalance from 1N amplitudes (0-p) across speeds.

    ``None`` where the corresponding amplitudes were not given. Standard errors are those of the
    least-squares slope through the origin against Ω².
    """

    speed_rad_s: FloatArray
    force_amplitude_n: FloatArray | None
    torque_amplitude_n_m: FloatArray | None
    static_kg_m: float | None
    static_g_cm: float | None
    static_standard_error_kg_m: float | None
    dynamic_kg_m2: float | None
    dynamic_g_cm2: float | None
    dynamic_standard_error_kg_m2: float | None
    amplitude_kind: str = "0-p"


def imbalance_from_1n_lines(
    speed_rad_s: ArrayLike,
    *,
    force_amplitude_n: ArrayLike | None = None,
    torque_amplitude_n_m: ArrayLike | None = None,
) -> ImbalanceResult:
    """Static and dynamic imbalance from the 1N line amplitudes by least squares through the origin.

    F = U_s·Ω² (eq. 10.1.2-6) and T = U_d·Ω² (eq. 10.1.2-8), hence U = Σ A_k Ω_k² / Σ Ω_k⁴.

    Parameters
    ----------
    speed_rad_s : array_like, shape (n_speed,)
        Wheel speeds Ω [rad/s], > 0.
    force_amplitude_n : array_like, shape (n_speed,), optional
        0-p amplitude of the 1N line of one radial force component (or the magnitude of the rotating
        radial force) [N].
    torque_amplitude_n_m : array_like, shape (n_speed,), optional
        0-p amplitude of the 1N line of one radial torque component [N m].
    """
    speed = _float_1d("speed_rad_s", speed_rad_s)
    if np.any(speed <= 0.0):
        raise ValueError("speed_rad_s must be positive")
    if force_amplitude_n is None and torque_amplitude_n_m is None:
        raise ValueError("give force_amplitude_n, torque_amplitude_n_m or both")
    omega2 = speed**2

    def fit(name: str, values: ArrayLike | None) -> tuple[FloatArray | None, float | None, float | None]:
        if values is None:
            return None, None, None
        amplitude = _float_1d(name, values)
        if amplitude.shape != speed.shape:
            raise ValueError(f"{name} has {amplitude.size} values but speed_rad_s has {speed.size}")
        if np.any(amplitude < 0.0):
            raise ValueError(f"{name} must be >= 0 (0-p amplitudes)")
        coefficient, stderr, _ = _fit_through_origin(omega2, amplitude)
        return amplitude, coefficient, stderr

    force, u_s, u_s_err = fit("force_amplitude_n", force_amplitude_n)
    torque, u_d, u_d_err = fit("torque_amplitude_n_m", torque_amplitude_n_m)
    return ImbalanceResult(
        speed_rad_s=speed,
        force_amplitude_n=force,
        torque_amplitude_n_m=torque,
        static_kg_m=u_s,
        static_g_cm=None if u_s is None else u_s * KG_M_TO_G_CM,
        static_standard_error_kg_m=u_s_err,
        dynamic_kg_m2=u_d,
        dynamic_g_cm2=None if u_d is None else u_d * KG_M2_TO_G_CM2,
        dynamic_standard_error_kg_m2=u_d_err,
    )


# ---------------------------------------------------------------------------------------------------
# empirical harmonic model (App. V, "構造共振の一般的な扱い")
# ---------------------------------------------------------------------------------------------------


def coefficient_unit(unit: str, speed_unit: SpeedUnit) -> str:
    """Unit of C in A = C·Ω² for a disturbance in ``unit`` and Ω in ``speed_unit``."""
    if unit == "N":
        return "kg m" if speed_unit == "rad/s" else "N/Hz^2"
    if unit == "N m":
        return "kg m^2" if speed_unit == "rad/s" else "N m/Hz^2"
    return f"{unit}/({speed_unit})^2"


@dataclass(frozen=True)
class HarmonicLineSpectrum:
    """Lines of a harmonic table at one speed: f_i = h_i·Ω/(2π), 0-p amplitude C_i·Ω², sine phase φ_i."""

    component: str
    unit: str
    speed_rad_s: float
    h: FloatArray
    freq_hz: FloatArray
    amplitude: FloatArray
    phase_rad: FloatArray
    phase_seed: int | None
    amplitude_kind: str = "0-p"


@dataclass(frozen=True)
class HarmonicTimeSeries:
    """m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) sampled at ``fs_hz`` from ``t0_s``."""

    component: str
    unit: str
    speed_rad_s: float
    fs_hz: float
    t0_s: float
    data: FloatArray
    phase_rad: FloatArray
    phase_seed: int | None


@dataclass(frozen=True)
class HarmonicTable:
    """One component's empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i).

    ``coefficient`` is C_i for Ω expressed in ``speed_unit``: with Ω in rad/s C is in kg m (forces) or
    kg m² (torques) and C_1 is the imbalance itself; with the speed in Hz (Masterson's thesis) C is in
    N/Hz² or N m/Hz² and (2π)² larger (:meth:`in_speed_unit` converts). ``phase_rad`` may be ``None``
    (a model identified from PSDs has no phase); evaluation then draws uniform random phases from a
    recorded seed.
    """

    component: str
    unit: str
    h: FloatArray
    coefficient: FloatArray
    speed_unit: SpeedUnit = "rad/s"
    phase_rad: FloatArray | None = None
    labels: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        h = _float_1d("h", self.h, min_size=0)
        c = _float_1d("coefficient", self.coefficient, min_size=0)
        if h.shape != c.shape:
            raise ValueError(f"h has {h.size} entries but coefficient has {c.size}")
        if np.any(h <= 0.0):
            raise ValueError("harmonic numbers h must be positive")
        if np.any(c < 0.0):
            raise ValueError("coefficients C must be >= 0 (put the sign into the phase)")
        if self.speed_unit not in ("rad/s", "Hz"):
            raise ValueError(f"speed_unit={self.speed_unit!r} must be 'rad/s' or 'Hz'")
        object.__setattr__(self, "h", h)
        object.__setattr__(self, "coefficient", c)
        if self.phase_rad is not None:
            phase = _float_1d("phase_rad", self.phase_rad, min_size=0)
            if phase.shape != h.shape:
                raise ValueError(f"phase_rad has {phase.size} entries but h has {h.size}")
            object.__setattr__(self, "phase_rad", phase)
        labels = tuple(self.labels)
        if labels and len(labels) != h.size:
            raise ValueError(f"labels has {len(labels)} entries but h has {h.size}")
        object.__setattr__(self, "labels", labels)

    @property
    def coefficient_unit(self) -> str:
        return coefficient_unit(self.unit, self.speed_unit)

    def in_speed_unit(self, speed_unit: SpeedUnit) -> HarmonicTable:
        """The same model with C for Ω in ``speed_unit``: C_Hz = (2π)²·C_rad/s."""
        if speed_unit not in ("rad/s", "Hz"):
            raise ValueError(f"speed_unit={speed_unit!r} must be 'rad/s' or 'Hz'")
        if speed_unit == self.speed_unit:
            return self
        factor = (2.0 * math.pi) ** 2 if speed_unit == "Hz" else 1.0 / (2.0 * math.pi) ** 2
        return HarmonicTable(
            component=self.component,
            unit=self.unit,
            h=self.h,
            coefficient=self.coefficient * factor,
            speed_unit=speed_unit,
            phase_rad=self.phase_rad,
            labels=self.labels,
        )

    def amplitude(self, speed_rad_s: float) -> FloatArray:
        """0-p line amplitudes C_i·Ω² [unit] at wheel speed Ω [rad/s]."""
        omega = _non_negative("speed_rad_s", speed_rad_s)
        speed = omega if self.speed_unit == "rad/s" else omega / (2.0 * math.pi)
        return np.asarray(self.coefficient * speed**2, dtype=np.float64)

    def _phases(self, phase_seed: int | None) -> tuple[FloatArray, int | None]:
        if self.phase_rad is not None:
            return self.phase_rad, None
        if phase_seed is None:
            raise ValueError("this table has no phases: give phase_seed to draw random phases")
        rng = np.random.default_rng(phase_seed)
        return rng.uniform(0.0, 2.0 * math.pi, size=self.h.size), int(phase_seed)

    def line_spectrum(self, speed_rad_s: float, *, phase_seed: int | None = None) -> HarmonicLineSpectrum:
        """The lines at speed Ω [rad/s]: frequencies h_i·Ω/(2π) [Hz], 0-p amplitudes and phases."""
        amplitude = self.amplitude(speed_rad_s)
        if self.phase_rad is None and phase_seed is None:
            phase, seed = np.full(self.h.size, np.nan), None  # unknown phases stay unknown
        else:
            phase, seed = self._phases(phase_seed)
        return HarmonicLineSpectrum(
            component=self.component,
            unit=self.unit,
            speed_rad_s=float(speed_rad_s),
            h=self.h,
            freq_hz=self.h * float(speed_rad_s) / (2.0 * math.pi),
            amplitude=amplitude,
            phase_rad=phase,
            phase_seed=seed,
        )

    def time_series(
        self,
        speed_rad_s: float,
        *,
        fs_hz: float,
        n_samples: int,
        phase_seed: int | None = None,
        t0_s: float = 0.0,
    ) -> HarmonicTimeSeries:
        """Evaluate m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) at t = t0 + k/fs, k = 0 … n_samples − 1."""
        fs = _positive("fs_hz", fs_hz)
        if int(n_samples) != n_samples or n_samples < 1:
            raise ValueError(f"n_samples={n_samples} must be a positive integer")
        amplitude = self.amplitude(speed_rad_s)
        phase, seed = self._phases(phase_seed)
        t = float(t0_s) + np.arange(int(n_samples), dtype=np.float64) / fs
        data = np.zeros(int(n_samples), dtype=np.float64)
        omega = float(speed_rad_s)
        for a, h, p in zip(amplitude, self.h, phase, strict=True):
            if a != 0.0:
                data += a * np.sin(h * omega * t + p)
        return HarmonicTimeSeries(
            component=self.component,
            unit=self.unit,
            speed_rad_s=omega,
            fs_hz=fs,
            t0_s=float(t0_s),
            data=data,
            phase_rad=phase,
            phase_seed=seed,
        )


def line_band_power(
    freq_hz: FloatArray,
    psd: FloatArray,
    line_freq_hz: ArrayLike,
    *,
    df_hz: float,
    half_width_bins: int = 3,
    floor_half_width_bins: int | None = 25,
) -> FloatArray:
    """Power of lines from a one-sided PSD: Σ PSD·Δf over the bins within ±half_width_bins of each line.

    This is the line's band power (eq. 6.3.1.1 band power), not sqrt(PSD·Δf) at one bin, which
    under-reads a windowed line by sqrt(ENBW) (0.816 for Hanning). With ``floor_half_width_bins`` the
    median PSD of the surrounding bins (outside the band) times the band width is subtracted as the
    noise floor, and the result is clipped at 0. A sine of 0-p amplitude A has power A²/2.

    Parameters
    ----------
    freq_hz : ndarray, shape (n_freq,)
        Uniform frequency grid [Hz].
    psd : ndarray, shape (..., n_freq)
        One-sided PSD [unit²/Hz]; leading axes broadcast against ``line_freq_hz``.
    line_freq_hz : array_like
        Line frequencies [Hz]; lines whose band leaves the grid give NaN.
    """
    df = _positive("df_hz", df_hz)
    freq = np.asarray(freq_hz, dtype=np.float64)
    spectrum = np.asarray(psd, dtype=np.float64)
    if spectrum.shape[-1] != freq.size:
        raise ValueError(f"psd has {spectrum.shape[-1]} frequency bins but freq_hz has {freq.size}")
    if half_width_bins < 0:
        raise ValueError(f"half_width_bins={half_width_bins} must be >= 0")
    lines = np.asarray(line_freq_hz, dtype=np.float64)
    shape = np.broadcast_shapes(spectrum.shape[:-1], lines.shape)
    spectrum_b = np.broadcast_to(spectrum, (*shape, freq.size)).reshape(-1, freq.size)
    lines_b = np.broadcast_to(lines, shape).reshape(-1)
    out = np.full(lines_b.size, np.nan)
    hw = int(half_width_bins)
    for i, (row, f_line) in enumerate(zip(spectrum_b, lines_b, strict=True)):
        k0 = round(float((f_line - freq[0]) / df))
        if k0 - hw < 0 or k0 + hw >= freq.size:
            continue
        power = float(np.sum(row[k0 - hw : k0 + hw + 1])) * df
        if floor_half_width_bins is not None:
            fw = int(floor_half_width_bins)
            lo, hi = max(0, k0 - fw), min(freq.size, k0 + fw + 1)
            around = np.concatenate([row[lo : max(lo, k0 - hw - 1)], row[min(hi, k0 + hw + 2) : hi]])
            if around.size:
                power -= float(np.median(around)) * (2 * hw + 1) * df
        out[i] = max(power, 0.0)
    return out.reshape(shape)


@dataclass(frozen=True)
class FittedHarmonic:
    """Diagnostics of one identified ridge (harmonic) of the waterfall."""

    h: float
    h_standard_error: float
    coefficient: float
    coefficient_standard_error: float
    detected_speed_rad_s: FloatArray
    detected_freq_hz: FloatArray
    fit_speed_rad_s: FloatArray
    fit_amplitude: FloatArray
    excluded_speed_rad_s: FloatArray
    relative_residual: float
    flagged: bool = False
    flag_reason: str = ""
    speed_exponent: float = math.nan
    model_amplitude: FloatArray | None = None
    measured_amplification: FloatArray | None = None
    model_amplification: FloatArray | None = None


@dataclass(frozen=True)
class HarmonicFitResult:
    """Empirical harmonic model identified from a waterfall, with the parameters used."""

    table: HarmonicTable
    harmonics: tuple[FittedHarmonic, ...]
    component: str
    unit: str
    speed_rad_s: FloatArray
    df_hz: float
    mode_freq_hz: tuple[float, ...]
    mode_tolerance: float
    detection_snr: float
    line_half_width_bins: int
    floor_half_width_bins: int
    cluster_tolerance: float
    min_runs: int
    h_min: float
    h_max: float
    noise_floor_correction: bool
    mode_model: str = "exclude"
    modes: tuple[FittedMode, ...] = ()
    mode_fit: HarmonicModesFit | None = None


def _refine_peaks(freq: FloatArray, row: FloatArray, peaks: NDArray[np.intp], hw: int) -> FloatArray:
    """Power-weighted centroid over ±hw bins: unbiased for a symmetric window's main lobe."""
    refined = np.empty(peaks.size)
    for i, k in enumerate(peaks):
        lo, hi = max(0, int(k) - hw), min(freq.size, int(k) + hw + 1)
        weights = row[lo:hi]
        refined[i] = float(weights @ freq[lo:hi]) / float(np.sum(weights))
    return refined


def fit_harmonic_model(
    speed_rad_s: ArrayLike,
    freq_hz: ArrayLike,
    psd: ArrayLike,
    *,
    df_hz: float,
    component: str,
    unit: str,
    mode_freq_hz: Sequence[float] = (),
    mode_tolerance: float = 0.1,
    detection_snr: float = 10.0,
    line_half_width_bins: int = 3,
    floor_half_width_bins: int = 25,
    cluster_tolerance: float = 0.01,
    min_runs: int = 3,
    h_min: float = 0.1,
    h_max: float | None = None,
    noise_floor_correction: bool = True,
    mode_model: ModeModel = "auto",
    mode_gain: GainKind = "compliance",
    max_modes: int = 2,
    whirl_inertia_ratios: Sequence[float] = (),
) -> HarmonicFitResult:
    """Identify m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) from a waterfall of constant-speed PSDs (App. V).

    Steps (DOMAIN §6, Masterson 1999):

    1. per run k, candidate peaks: local maxima (``scipy.signal.find_peaks``, at least 2·hw + 1 bins
       apart) higher than ``detection_snr`` × the running median of the PSD (the noise floor); each
       peak frequency is refined by the power-weighted centroid of its ±hw bins;
    2. ridges through the origin: the ratios h = f_peak/f_speed of all runs are sorted and split where
       consecutive ratios differ by more than ``cluster_tolerance`` (relative); a cluster seen in at
       least ``min_runs`` runs is a harmonic (one peak per run, the one closest to the cluster median).
       Speed-independent peaks (structural resonances, background lines) do not line up in h and drop
       out;
    3. h_i = least-squares slope of f_peak against f_speed through the origin;
    4. amplitudes A_ik = sqrt(2·P_ik) (0-p) from the band power P over the line's ±hw bins at h_i·f_k
       (:func:`line_band_power`, noise floor subtracted), for every run whose line h_i·f_k is not within
       ``mode_tolerance``·f_mode of a listed structural mode;
    5. C_i = Σ A_ik Ω_k² / Σ Ω_k⁴ (least squares through the origin against Ω², Ω in rad/s) — or, with
       structural amplification, C_i of A_ik = C_i·Ω_k²·Π_m|G_m(h_iΩ_k)| fitted jointly with the modes
       (:func:`dmhub.science.dynamics.wheel_modes.fit_harmonics_with_modes`): ``mode_model="auto"``
       (default) detects amplification shared by the harmonics and fits it when found (without it the
       result is exactly step 5), ``"fit"`` fits the declared ``mode_freq_hz`` as start values (or
       detects), ``"exclude"`` is the classic exclusion of crossings within ``mode_tolerance``
       (declared modes are excluded in ``"auto"`` too). Each harmonic gets a standard uncertainty,
       its relative residual and a flag when its amplitude does not follow the model.

    Parameters
    ----------
    speed_rad_s : array_like, shape (n_speed,)
        Wheel speed of each constant-speed run [rad/s].
    freq_hz : array_like, shape (n_freq,)
        Uniform frequency grid of the PSDs [Hz].
    psd : array_like, shape (n_speed, n_freq)
        One-sided PSD of the component for each run [unit²/Hz].
    df_hz : float
        Bin width [Hz] (fs/nfft).
    component, unit : str
        Name ("Fx" …) and unit ("N" or "N m") of the component, stored in the table.
    mode_freq_hz : sequence of float
        Structural-mode frequencies [Hz] whose crossings are excluded from the amplitude fit.
    mode_tolerance : float
        Relative half-width of the excluded band around each mode.
    h_min, h_max : float
        Range of harmonic numbers searched (h_max defaults to the grid's top frequency over the lowest
        speed).

    Returns
    -------
    HarmonicFitResult
        ``table`` (C for Ω in rad/s, no phases) and per-harmonic diagnostics, sorted by h.
    """
    speed = _float_1d("speed_rad_s", speed_rad_s, min_size=2)
    if np.any(speed <= 0.0):
        raise ValueError("speed_rad_s must be positive")
    freq = _float_1d("freq_hz", freq_hz, min_size=8)
    spectra = np.asarray(psd, dtype=np.float64)
    if spectra.shape != (speed.size, freq.size):
        raise ValueError(
            f"psd has shape {spectra.shape}, expected (n_speed, n_freq) = ({speed.size}, {freq.size})"
        )
    if not np.all(np.isfinite(spectra)) or np.any(spectra < 0.0):
        raise ValueError("psd must be finite and >= 0")
    df = _positive("df_hz", df_hz)
    if not np.allclose(np.diff(freq), df, rtol=1e-6, atol=0.0):
        raise ValueError(f"freq_hz is not a uniform grid with spacing df_hz={df}")
    modes = tuple(_positive("mode_freq_hz", f) for f in mode_freq_hz)
    if mode_model not in MODE_MODELS:
        raise ValueError(f"mode_model={mode_model!r} must be one of {MODE_MODELS}")
    exclude_declared = mode_model != "fit"
    _non_negative("mode_tolerance", mode_tolerance)
    _positive("detection_snr", detection_snr)
    _positive("cluster_tolerance", cluster_tolerance)
    if line_half_width_bins < 1:
        raise ValueError(f"line_half_width_bins={line_half_width_bins} must be >= 1")
    if floor_half_width_bins <= line_half_width_bins:
        raise ValueError(
            f"floor_half_width_bins={floor_half_width_bins} must exceed "
            f"line_half_width_bins={line_half_width_bins}"
        )
    if min_runs < 2 or min_runs > speed.size:
        raise ValueError(f"min_runs={min_runs} must be between 2 and the number of runs ({speed.size})")
    h_lo = _positive("h_min", h_min)
    f_speed = speed / (2.0 * math.pi)
    h_hi = float(freq[-1] / f_speed.min()) if h_max is None else _positive("h_max", h_max)
    hw = int(line_half_width_bins)

    # 1. candidate peaks per run
    floor = ndimage.median_filter(spectra, size=(1, 2 * int(floor_half_width_bins) + 1), mode="nearest")
    run_index: list[NDArray[np.intp]] = []
    peak_freq: list[FloatArray] = []
    for k in range(speed.size):
        peaks, _ = signal.find_peaks(spectra[k], height=detection_snr * floor[k], distance=2 * hw + 1)
        peaks = peaks[(peaks >= hw) & (peaks < freq.size - hw)]
        refined = _refine_peaks(freq, spectra[k], peaks, hw)
        run_index.append(np.full(refined.size, k, dtype=np.intp))
        peak_freq.append(refined)
    runs = np.concatenate(run_index) if run_index else np.empty(0, dtype=np.intp)
    f_peaks = np.concatenate(peak_freq) if peak_freq else np.empty(0)
    ratios = f_peaks / f_speed[runs]
    keep = (ratios >= h_lo) & (ratios <= h_hi)
    runs, f_peaks, ratios = runs[keep], f_peaks[keep], ratios[keep]

    # 2. cluster the ratios
    order = np.argsort(ratios)
    runs, f_peaks, ratios = runs[order], f_peaks[order], ratios[order]
    breaks = np.flatnonzero(np.diff(ratios) > cluster_tolerance * ratios[:-1]) + 1
    ridges: list[dict[str, object]] = []
    for members in np.split(np.arange(ratios.size), breaks):
        if members.size == 0 or np.unique(runs[members]).size < min_runs:
            continue
        median_h = float(np.median(ratios[members]))
        chosen: dict[int, int] = {}
        for m in members:
            k = int(runs[m])
            if k not in chosen or abs(ratios[m] - median_h) < abs(ratios[chosen[k]] - median_h):
                chosen[k] = int(m)
        picked = np.array(sorted(chosen.values()), dtype=np.intp)
        det_runs = runs[picked]
        det_freq = f_peaks[picked]
        # 3. h through the origin
        h, h_err, _ = _fit_through_origin(f_speed[det_runs], det_freq)
        # 4. amplitudes from band power (away from the declared structural modes unless they are fitted)
        line_f = h * f_speed
        excluded = np.zeros(speed.size, dtype=bool)
        if exclude_declared:
            for f_mode in modes:
                excluded |= np.abs(line_f - f_mode) <= mode_tolerance * f_mode
        power = line_band_power(
            freq,
            spectra,
            line_f,
            df_hz=df,
            half_width_bins=hw,
            floor_half_width_bins=int(floor_half_width_bins) if noise_floor_correction else None,
        )
        usable = ~excluded & np.isfinite(power)
        if np.count_nonzero(usable) < 1:
            continue
        ridges.append(
            {
                "h": h,
                "h_err": h_err,
                "det_speed": speed[det_runs],
                "det_freq": det_freq,
                "usable": usable,
                "excluded": excluded,
                "amplitude": np.where(usable, np.sqrt(2.0 * np.where(usable, power, 0.0)), np.nan),
            }
        )
    # 5. C through the origin against Ω², jointly with the structural modes where they amplify
    mode_fit: HarmonicModesFit | None = None
    if ridges:
        starts: Sequence[ModeStart] | None
        if mode_model == "exclude":
            starts = ()
        elif mode_model == "fit" and modes:
            starts = [ModeStart("fixed", f, 0.03) for f in modes]
        else:
            starts = None
        mode_fit = fit_harmonics_with_modes(
            speed,
            np.array([float(r["h"]) for r in ridges]),  # type: ignore[arg-type]
            np.vstack([np.asarray(r["amplitude"]) for r in ridges]),
            modes=starts,
            max_modes=int(max_modes),
            gain=mode_gain,
            whirl_inertia_ratios=tuple(whirl_inertia_ratios),
        )
    harmonics: list[FittedHarmonic] = []
    for ridge, joint in zip(ridges, mode_fit.harmonics if mode_fit is not None else (), strict=True):
        usable_r = np.asarray(ridge["usable"], dtype=bool)
        harmonics.append(
            FittedHarmonic(
                h=float(ridge["h"]),  # type: ignore[arg-type]
                h_standard_error=float(ridge["h_err"]),  # type: ignore[arg-type]
                coefficient=max(joint.coefficient, 0.0),
                coefficient_standard_error=joint.coefficient_standard_uncertainty,
                detected_speed_rad_s=np.asarray(ridge["det_speed"], dtype=np.float64),
                detected_freq_hz=np.asarray(ridge["det_freq"], dtype=np.float64),
                fit_speed_rad_s=speed[usable_r],
                fit_amplitude=joint.amplitude,
                excluded_speed_rad_s=speed[np.asarray(ridge["excluded"], dtype=bool)],
                relative_residual=joint.relative_residual,
                flagged=joint.flagged,
                flag_reason=joint.flag_reason,
                speed_exponent=joint.speed_exponent,
                model_amplitude=joint.model_amplitude,
                measured_amplification=joint.measured_amplification,
                model_amplification=joint.model_amplification,
            )
        )
    harmonics.sort(key=lambda item: item.h)
    table = HarmonicTable(
        component=component,
        unit=unit,
        h=np.array([item.h for item in harmonics]),
        coefficient=np.array([item.coefficient for item in harmonics]),
        speed_unit="rad/s",
        phase_rad=None,
    )
    return HarmonicFitResult(
        table=table,
        harmonics=tuple(harmonics),
        component=component,
        unit=unit,
        speed_rad_s=speed,
        df_hz=df,
        mode_freq_hz=modes,
        mode_tolerance=float(mode_tolerance),
        detection_snr=float(detection_snr),
        line_half_width_bins=hw,
        floor_half_width_bins=int(floor_half_width_bins),
        cluster_tolerance=float(cluster_tolerance),
        min_runs=int(min_runs),
        h_min=h_lo,
        h_max=h_hi,
        noise_floor_correction=bool(noise_floor_correction),
        mode_model=mode_model,
        modes=mode_fit.modes if mode_fit is not None else (),
        mode_fit=mode_fit,
    )


# ---------------------------------------------------------------------------------------------------
# analytical model (App. V)
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class WheelStructure:
    """Physical parameters of the App. V wheel model (fig. V-1, DOMAIN §3 dynamics model).

    ``rotor_mass_kg`` is M_t of eq. V-1, the stiffnesses and damping those of the rotor support;
    k_θ = k·d_k² and c_θ = c·d_c² for a pair of radial springs at ±d_k (eq. V-11).
    """

    rotor_mass_kg: float
    radial_stiffness_n_m: float
    radial_damping_n_s_m: float
    i_rr_kg_m2: float
    i_zz_kg_m2: float
    rocking_stiffness_n_m_rad: float
    rocking_damping_n_m_s_rad: float

    def __post_init__(self) -> None:
        _positive("rotor_mass_kg", self.rotor_mass_kg)
        _positive("radial_stiffness_n_m", self.radial_stiffness_n_m)
        _non_negative("radial_damping_n_s_m", self.radial_damping_n_s_m)
        _positive("i_rr_kg_m2", self.i_rr_kg_m2)
        _positive("i_zz_kg_m2", self.i_zz_kg_m2)
        _positive("rocking_stiffness_n_m_rad", self.rocking_stiffness_n_m_rad)
        _non_negative("rocking_damping_n_m_s_rad", self.rocking_damping_n_m_s_rad)

    @property
    def radial_freq_rad_s(self) -> float:
        """ω_r = sqrt(k/M_t) (eq. V-2)."""
        return math.sqrt(self.radial_stiffness_n_m / self.rotor_mass_kg)

    @property
    def rocking_freq_rad_s(self) -> float:
        """ω₀ = sqrt(k_θ/I_rr), the rocking frequency at rest."""
        return math.sqrt(self.rocking_stiffness_n_m_rad / self.i_rr_kg_m2)

    @property
    def inertia_ratio(self) -> float:
        """I_zz/I_rr (≈ 2 for a thin disc)."""
        return self.i_zz_kg_m2 / self.i_rr_kg_m2


@dataclass(frozen=True)
class WhirlFrequencies:
    """Forward and backward rocking whirl frequencies against speed (eq. V-9)."""

    speed_rad_s: FloatArray
    forward_rad_s: FloatArray
    backward_rad_s: FloatArray
    forward_hz: FloatArray
    backward_hz: FloatArray


def whirl_frequencies(structure: WheelStructure, speed_rad_s: ArrayLike) -> WhirlFrequencies:
    """ω_{f,b} = ±Ω·I_zz/(2I_rr) + sqrt((Ω·I_zz/(2I_rr))² + k_θ/I_rr) (eq. V-9), undamped.

    Parameters
    ----------
    structure : WheelStructure
    speed_rad_s : array_like
        Wheel speeds Ω >= 0 [rad/s].
    """
    speed = _float_1d("speed_rad_s", speed_rad_s)
    if np.any(speed < 0.0):
        raise ValueError("speed_rad_s must be >= 0 (forward is the sense of rotation)")
    half = speed * structure.inertia_ratio / 2.0
    root = np.sqrt(half**2 + structure.rocking_freq_rad_s**2)
    forward = half + root
    backward = root - half
    return WhirlFrequencies(
        speed_rad_s=speed,
        forward_rad_s=forward,
        backward_rad_s=backward,
        forward_hz=forward / (2.0 * math.pi),
        backward_hz=backward / (2.0 * math.pi),
    )


def radial_gain(
    structure: WheelStructure, freq_hz: ArrayLike, *, transmitted: Transmitted = "spring_and_damper"
) -> ComplexArray:
    """Force transmitted to the base per unit radial force on the rotor (eqs. V-1, V-17).

    G_r(ω) = (k + jωc)/(k − M_t ω² + jωc), or k/(…) with ``transmitted="spring_only"`` (eq. V-17).
    """
    omega = 2.0 * math.pi * np.asarray(freq_hz, dtype=np.float64)
    if transmitted not in ("spring_and_damper", "spring_only"):
        raise ValueError(f"transmitted={transmitted!r} must be 'spring_and_damper' or 'spring_only'")
    k, c, m = structure.radial_stiffness_n_m, structure.radial_damping_n_s_m, structure.rotor_mass_kg
    numerator = k + 1j * omega * c if transmitted == "spring_and_damper" else k + 0j * omega
    return np.asarray(numerator / (k - m * omega**2 + 1j * omega * c), dtype=np.complex128)


def rocking_gain(
    structure: WheelStructure,
    freq_hz: ArrayLike,
    speed_rad_s: ArrayLike,
    *,
    sense: WhirlSense = "forward",
    transmitted: Transmitted = "spring_and_damper",
) -> ComplexArray:
    """Torque transmitted to the base per unit rotating torque on the rotor (eq. V-5, module docstring).

    ``sense="forward"``: the excitation rotates with the spin (e.g. the dynamic imbalance);
    ``"backward"``: against it. The gain is written for the e^{+jωt} phasor of each real component, so a
    line a·sin(ωt + φ) becomes |G|·a·sin(ωt + φ + arg G) for both senses. ``freq_hz`` and
    ``speed_rad_s`` broadcast.
    """
    if sense not in ("forward", "backward"):
        raise ValueError(f"sense={sense!r} must be 'forward' or 'backward'")
    if transmitted not in ("spring_and_damper", "spring_only"):
        raise ValueError(f"transmitted={transmitted!r} must be 'spring_and_damper' or 'spring_only'")
    omega = 2.0 * math.pi * np.asarray(freq_hz, dtype=np.float64)
    speed = np.asarray(speed_rad_s, dtype=np.float64)
    k, c = structure.rocking_stiffness_n_m_rad, structure.rocking_damping_n_m_s_rad
    i_rr, i_zz = structure.i_rr_kg_m2, structure.i_zz_kg_m2
    gyro = speed * i_zz * omega if sense == "forward" else -speed * i_zz * omega
    numerator = k + 1j * omega * c if transmitted == "spring_and_damper" else k + 0j * omega
    # backward: the e^{-jωt} response conjugated back to the e^{+jωt} phasor of the real signal
    return np.asarray(numerator / (k - i_rr * omega**2 + gyro + 1j * omega * c), dtype=np.complex128)


@dataclass(frozen=True)
class HarmonicAmplification:
    """Transmitted / applied ratio of harmonic h at each speed through the App. V modes.

    ``radial_gain``: radial force (both axes, any sense). ``rocking_forward_gain`` /
    ``rocking_backward_gain``: a rotating torque with / against the spin. ``planar_direct_gain`` and
    ``planar_cross_gain``: a single-axis torque T_x = a·cos(ωt + φ) is transmitted as S·… on x and
    −jD·… on y (module docstring).
    """

    h: FloatArray
    speed_rad_s: FloatArray
    freq_hz: FloatArray
    radial_gain: ComplexArray
    rocking_forward_gain: ComplexArray
    rocking_backward_gain: ComplexArray
    planar_direct_gain: ComplexArray
    planar_cross_gain: ComplexArray
    transmitted: str


def harmonic_amplification(
    structure: WheelStructure,
    h: ArrayLike,
    speed_rad_s: ArrayLike,
    *,
    transmitted: Transmitted = "spring_and_damper",
) -> HarmonicAmplification:
    """Amplification of harmonic(s) h at speed(s) Ω through the radial and rocking modes (App. V).

    ``h`` and ``speed_rad_s`` broadcast; the line frequency is h·Ω/(2π).
    """
    h_arr = np.asarray(h, dtype=np.float64)
    speed = np.asarray(speed_rad_s, dtype=np.float64)
    if np.any(h_arr <= 0.0):
        raise ValueError("h must be positive")
    if np.any(speed < 0.0):
        raise ValueError("speed_rad_s must be >= 0")
    h_b, speed_b = np.broadcast_arrays(h_arr, speed)
    freq = h_b * speed_b / (2.0 * math.pi)
    g_r = radial_gain(structure, freq, transmitted=transmitted)
    g_f = rocking_gain(structure, freq, speed_b, sense="forward", transmitted=transmitted)
    g_b = rocking_gain(structure, freq, speed_b, sense="backward", transmitted=transmitted)
    return HarmonicAmplification(
        h=np.asarray(h_b, dtype=np.float64),
        speed_rad_s=np.asarray(speed_b, dtype=np.float64),
        freq_hz=np.asarray(freq, dtype=np.float64),
        radial_gain=g_r,
        rocking_forward_gain=g_f,
        rocking_backward_gain=g_b,
        planar_direct_gain=(g_f + g_b) / 2.0,
        planar_cross_gain=-1j * (g_f - g_b) / 2.0,
        transmitted=transmitted,
    )


@dataclass(frozen=True)
class TransmittedLines:
    """Lines of a radial pair (x, y) after the App. V structure at one speed (0-p, sine phases)."""

    speed_rad_s: float
    freq_hz: FloatArray
    h: FloatArray
    x_amplitude: FloatArray
    x_phase_rad: FloatArray
    y_amplitude: FloatArray
    y_phase_rad: FloatArray
    mode: str
    sense: str
    unit: str


def transmitted_lines(
    structure: WheelStructure,
    table: HarmonicTable,
    speed_rad_s: float,
    *,
    mode: Literal["radial", "rocking"],
    sense: ExcitationSense = "forward",
    phase_seed: int | None = None,
    transmitted: Transmitted = "spring_and_damper",
) -> TransmittedLines:
    """Transmitted radial force (``mode="radial"``) or torque (``"rocking"``) of a harmonic table.

    The table gives the applied lines of the x component, a·sin(hΩt + φ). For ``sense="forward"`` /
    ``"backward"`` the excitation is a rotating vector (y lags / leads x by π/2, like the imbalance
    Fx = U_sΩ²cos Ωt, Fy = U_sΩ²sin Ωt); for ``"planar"`` it acts on x only and the gyroscopic
    coupling transfers part of it to y.
    """
    if mode not in ("radial", "rocking"):
        raise ValueError(f"mode={mode!r} must be 'radial' or 'rocking'")
    if sense not in ("forward", "backward", "planar"):
        raise ValueError(f"sense={sense!r} must be 'forward', 'backward' or 'planar'")
    lines = table.line_spectrum(speed_rad_s, phase_seed=phase_seed)
    if np.any(np.isnan(lines.phase_rad)):
        raise ValueError("the table has no phases: give phase_seed")
    # phasor of a·sin(ωt + φ) for Re(P e^{jωt}): P = a·e^{j(φ − π/2)}
    px = lines.amplitude * np.exp(1j * (lines.phase_rad - math.pi / 2.0))
    if sense == "forward":
        py = -1j * px
    elif sense == "backward":
        py = 1j * px
    else:
        py = np.zeros_like(px)
    amp = harmonic_amplification(structure, table.h, float(speed_rad_s), transmitted=transmitted)
    if mode == "radial":
        out_x, out_y = amp.radial_gain * px, amp.radial_gain * py
    else:
        s, d = amp.planar_direct_gain, (amp.rocking_forward_gain - amp.rocking_backward_gain) / 2.0
        out_x = s * px + 1j * d * py
        out_y = -1j * d * px + s * py
    return TransmittedLines(
        speed_rad_s=float(speed_rad_s),
        freq_hz=lines.freq_hz,
        h=lines.h,
        x_amplitude=np.abs(out_x),
        x_phase_rad=np.angle(out_x) + math.pi / 2.0,
        y_amplitude=np.abs(out_y),
        y_phase_rad=np.angle(out_y) + math.pi / 2.0,
        mode=mode,
        sense=sense,
        unit=table.unit,
    )


@dataclass(frozen=True)
class CampbellCrossing:
    """Speed where the ray f = h·Ω/(2π) meets a structural branch, closed form and numerical."""

    h: float
    branch: str
    speed_closed_form_rad_s: float
    speed_numerical_rad_s: float
    freq_hz: float


@dataclass(frozen=True)
class CampbellDiagram:
    """Whirl branches, radial mode and harmonic rays against speed, with their crossings (fig. V-2)."""

    speed_rad_s: FloatArray
    forward_hz: FloatArray
    backward_hz: FloatArray
    radial_hz: float
    h: FloatArray
    rays_hz: FloatArray
    crossings: tuple[CampbellCrossing, ...]


def campbell_diagram(structure: WheelStructure, speed_rad_s: ArrayLike, h: ArrayLike) -> CampbellDiagram:
    """Campbell diagram and crossing speeds (eqs. V-2, V-9, V-21).

    Closed forms: backward whirl Ω = ω₀/sqrt(h(h + I_zz/I_rr)); forward whirl (h > I_zz/I_rr only)
    Ω = ω₀/sqrt(h(h − I_zz/I_rr)); radial mode Ω = ω_r/h. The numerical crossing is the root of
    hΩ − ω_branch(Ω) bracketed by a sign change on the speed grid and refined with ``scipy.optimize.brentq``
    (NaN when the grid does not bracket it).
    """
    speed = _float_1d("speed_rad_s", speed_rad_s, min_size=2)
    if np.any(speed < 0.0) or np.any(np.diff(speed) <= 0.0):
        raise ValueError("speed_rad_s must be >= 0 and strictly increasing")
    harmonics = _float_1d("h", h)
    if np.any(harmonics <= 0.0):
        raise ValueError("h must be positive")
    whirl = whirl_frequencies(structure, speed)
    ratio = structure.inertia_ratio
    w0 = structure.rocking_freq_rad_s
    wr = structure.radial_freq_rad_s
    if not (np.all(np.isfinite(whirl.forward_rad_s)) and np.all(np.isfinite(whirl.backward_rad_s))):
        raise ValueError(
            f"structure gives non-finite whirl frequencies (I_zz/I_rr = {ratio:.3g}, ω₀ = {w0:.3g} rad/s, "
            f"ω_r = {wr:.3g} rad/s, speeds up to {float(speed[-1]):.3g} rad/s)"
        )

    def branch_rad_s(name: str, omega: float) -> float:
        if name == "radial":
            return wr
        half = omega * ratio / 2.0
        root = math.sqrt(half * half + w0 * w0)
        return root + half if name == "forward" else root - half

    crossings: list[CampbellCrossing] = []
    for hi in harmonics:
        candidates: list[tuple[str, float]] = [("backward", w0 / math.sqrt(hi * (hi + ratio)))]
        if hi > ratio:
            candidates.append(("forward", w0 / math.sqrt(hi * (hi - ratio))))
        candidates.append(("radial", wr / hi))
        for name, closed in candidates:

            def mismatch(omega: float, name: str = name, hi: float = float(hi)) -> float:
                return hi * omega - branch_rad_s(name, omega)

            values = np.array([mismatch(float(o)) for o in speed])
            sign_change = np.flatnonzero(np.signbit(values[:-1]) != np.signbit(values[1:]))
            numerical = math.nan
            if sign_change.size:
                i = int(sign_change[0])
                numerical = float(optimize.brentq(mismatch, float(speed[i]), float(speed[i + 1]), xtol=1e-12))
            crossings.append(
                CampbellCrossing(
                    h=float(hi),
                    branch=name,
                    speed_closed_form_rad_s=closed,
                    speed_numerical_rad_s=numerical,
                    freq_hz=hi * closed / (2.0 * math.pi),
                )
            )
    return CampbellDiagram(
        speed_rad_s=speed,
        forward_hz=whirl.forward_hz,
        backward_hz=whirl.backward_hz,
        radial_hz=wr / (2.0 * math.pi),
        h=harmonics,
        rays_hz=np.outer(harmonics, speed) / (2.0 * math.pi),
        crossings=tuple(crossings),
    )


# ---------------------------------------------------------------------------------------------------
# loss-torque variation from tachometer pulses (§10.1.3.3)
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class LossTorqueResult:
    """Loss-torque variation ΔT = I_zz·dω/dt from tachometer periods, band-filtered (§10.1.3.3)."""

    time_s: FloatArray
    speed_rad_s: FloatArray
    torque_n_m: FloatArray
    fs_hz: float
    max_minus_min_n_m: float
    freq_hz: FloatArray
    amplitude_n_m: FloatArray
    mean_speed_rad_s: float
    pulses_per_rev: int
    i_zz_kg_m2: float
    band_hz: tuple[float, float] | None
    filter_order: int
    edge_trim_s: float
    amplitude_kind: str = "0-p (Hann window, coherent gain compensated)"


def loss_torque_from_tach(
    pulse_times_s: ArrayLike,
    *,
    pulses_per_rev: int,
    i_zz_kg_m2: float,
    band_hz: tuple[float, float] | None = (0.1, 10.0),
    filter_order: int = 4,
    resample_hz: float | None = None,
    edge_trim_s: float = 0.0,
) -> LossTorqueResult:
    """Loss-torque variation from tachometer pulse times (§10.1.3.3).

    The per-revolution period T_k = t_{k+P} − t_k (P pulses/rev, one per pulse, sliding) removes the
    pulse-spacing errors of the encoder that repeat every revolution; ω_k = 2π/T_k is placed at the
    middle of its revolution, interpolated linearly onto a uniform grid (``resample_hz``, default the
    mean revolution rate — the manual's once-per-revolution sampling), differentiated,
    ΔT = I_zz·dω/dt, and filtered to ``band_hz`` with a zero-phase Butterworth band-pass
    (``scipy.signal.sosfiltfilt``, odd padding over three periods of the lower band edge; the filter
    still rings for about two periods of the lower edge at each end — trim them with ``edge_trim_s``).
    The variation is judged as max − min over the trimmed record and as a one-sided 0-p amplitude
    spectrum (Hann window, coherent gain compensated). The per-revolution average attenuates a
    variation at f by sinc(f·T_rev): < 0.2 % below a thirtieth of the revolution rate, 1.6 % at a tenth.

    Parameters
    ----------
    pulse_times_s : array_like
        Strictly increasing pulse times [s].
    pulses_per_rev : int
        Tachometer pulses per revolution P (48–96 in the manual).
    i_zz_kg_m2 : float
        Rotor polar inertia [kg m²].
    band_hz : (float, float) or None
        Pass band [Hz]; None keeps the unfiltered derivative (mean removed).
    """
    times = _float_1d("pulse_times_s", pulse_times_s, min_size=4)
    if np.any(np.diff(times) <= 0.0):
        raise ValueError("pulse_times_s must be strictly increasing")
    if int(pulses_per_rev) != pulses_per_rev or pulses_per_rev < 1:
        raise ValueError(f"pulses_per_rev={pulses_per_rev} must be a positive integer")
    p = int(pulses_per_rev)
    if times.size < 3 * p:
        raise ValueError(f"pulse_times_s has {times.size} pulses: need at least 3 revolutions ({3 * p})")
    inertia = _positive("i_zz_kg_m2", i_zz_kg_m2)
    periods = times[p:] - times[:-p]
    mid = (times[p:] + times[:-p]) / 2.0
    omega = 2.0 * math.pi / periods
    rev_rate = float(1.0 / np.mean(periods))
    fs = rev_rate if resample_hz is None else _positive("resample_hz", resample_hz)
    grid = mid[0] + np.arange(math.floor(float(mid[-1] - mid[0]) * fs) + 1) / fs
    speed = np.interp(grid, mid, omega)
    if speed.size < 16:
        raise ValueError(f"record too short: {speed.size} resampled points (need >= 16)")
    torque = inertia * np.gradient(speed, 1.0 / fs)
    if band_hz is not None:
        f_lo, f_hi = float(band_hz[0]), float(band_hz[1])
        if not 0.0 < f_lo < f_hi < fs / 2.0:
            raise ValueError(f"band_hz={band_hz} must satisfy 0 < low < high < fs/2 = {fs / 2.0:.6g} Hz")
        if filter_order < 1:
            raise ValueError(f"filter_order={filter_order} must be >= 1")
        sos = signal.butter(int(filter_order), [f_lo, f_hi], btype="bandpass", fs=fs, output="sos")
        # pad by a few periods of the low edge: the default padding leaves long edge transients
        torque = signal.sosfiltfilt(sos, torque, padlen=min(torque.size - 1, math.ceil(3.0 * fs / f_lo)))
    else:
        torque = torque - np.mean(torque)
    trim = round(_non_negative("edge_trim_s", edge_trim_s) * fs)
    if 2 * trim >= torque.size - 8:
        raise ValueError(f"edge_trim_s={edge_trim_s} leaves too few samples of {torque.size}")
    sl = slice(trim, torque.size - trim)
    kept = np.asarray(torque[sl], dtype=np.float64)
    window = signal.get_window("hann", kept.size, fftbins=False)
    spectrum = np.abs(np.fft.rfft(kept * window)) * 2.0 / float(np.sum(window))
    spectrum[0] /= 2.0
    return LossTorqueResult(
        time_s=grid[sl],
        speed_rad_s=speed[sl],
        torque_n_m=kept,
        fs_hz=fs,
        max_minus_min_n_m=float(np.max(kept) - np.min(kept)),
        freq_hz=np.asarray(np.fft.rfftfreq(kept.size, 1.0 / fs), dtype=np.float64),
        amplitude_n_m=spectrum,
        mean_speed_rad_s=float(np.mean(omega)),
        pulses_per_rev=p,
        i_zz_kg_m2=inertia,
        band_hz=None if band_hz is None else (float(band_hz[0]), float(band_hz[1])),
        filter_order=int(filter_order),
        edge_trim_s=float(edge_trim_s),
    )


# ---------------------------------------------------------------------------------------------------
# zero-crossing torque from a torque ripple meter (§10.1.3.4)
# ---------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ZeroCrossingResult:
    """Zero-crossing friction step and ripple of a torque-vs-speed record (§10.1.3.4, fig. 10.1.3.4-2)."""

    crossing_time_s: float
    step_n_m: float
    torque_before_n_m: float
    torque_after_n_m: float
    ripple_before_p_p_n_m: float
    ripple_after_p_p_n_m: float
    max_minus_min_n_m: float
    window_rad_s: float
    exclude_rad_s: float
    lowpass_hz: float | None
    fs_hz: float


def zero_crossing_torque(
    torque_n_m: ArrayLike,
    speed_rad_s: ArrayLike,
    fs_hz: float,
    *,
    window_rad_s: float,
    exclude_rad_s: float = 0.0,
    lowpass_hz: float | None = None,
    filter_order: int = 4,
) -> ZeroCrossingResult:
    """Zero-crossing torque step and ripple max − min from a torque-ripple-meter record.

    The first sign change of the speed is the crossing. "Before" / "after" are the samples with
    ``exclude_rad_s`` < |Ω| <= ``window_rad_s`` on the side the wheel comes from / goes to (the
    exclusion leaves out the stiction transient itself, and the smearing of the step by a low-pass
    filter). The step is the difference of the mean torques after − before (the DC-level jump of
    fig. 10.1.3.4-2, the friction change); the ripple of each side is its max − min (the CW/CCW
    peak-to-peak); ``max_minus_min_n_m`` is the manual's max − min over the whole window (ripple and
    step together). ``lowpass_hz`` applies a zero-phase Butterworth low-pass first (the meter's 50 Hz
    band, §10.1.3.4).
    """
    torque = _float_1d("torque_n_m", torque_n_m, min_size=4)
    speed = _float_1d("speed_rad_s", speed_rad_s, min_size=4)
    if torque.shape != speed.shape:
        raise ValueError(f"torque_n_m has {torque.size} samples but speed_rad_s has {speed.size}")
    fs = _positive("fs_hz", fs_hz)
    window = _positive("window_rad_s", window_rad_s)
    exclude = _non_negative("exclude_rad_s", exclude_rad_s)
    if exclude >= window:
        raise ValueError(f"exclude_rad_s={exclude} must be below window_rad_s={window}")
    if lowpass_hz is not None:
        f_c = _positive("lowpass_hz", lowpass_hz)
        if f_c >= fs / 2.0:
            raise ValueError(f"lowpass_hz={f_c} must be below fs/2 = {fs / 2.0}")
        sos = signal.butter(int(filter_order), f_c, btype="lowpass", fs=fs, output="sos")
        torque = signal.sosfiltfilt(sos, torque)
    sign_change = np.flatnonzero((speed[:-1] < 0.0) != (speed[1:] < 0.0))
    if sign_change.size == 0:
        raise ValueError("speed_rad_s never crosses zero")
    i = int(sign_change[0])
    s0, s1 = speed[i], speed[i + 1]
    fraction = float(-s0 / (s1 - s0)) if s1 != s0 else 0.0
    crossing_time = (i + fraction) / fs
    index = np.arange(speed.size)
    near = (np.abs(speed) <= window) & (np.abs(speed) > exclude) & (speed != 0.0)
    coming_from_negative = s0 < 0.0
    before = near & (index <= i) & ((speed < 0.0) == coming_from_negative)
    after = near & (index > i) & ((speed < 0.0) != coming_from_negative)
    if np.count_nonzero(before) < 2 or np.count_nonzero(after) < 2:
        raise ValueError(f"window_rad_s={window} selects fewer than 2 samples on a side of the crossing")
    tb, ta = torque[before], torque[after]
    both = np.concatenate([tb, ta])
    return ZeroCrossingResult(
        crossing_time_s=crossing_time,
        step_n_m=float(np.mean(ta) - np.mean(tb)),
        torque_before_n_m=float(np.mean(tb)),
        torque_after_n_m=float(np.mean(ta)),
        ripple_before_p_p_n_m=float(np.ptp(tb)),
        ripple_after_p_p_n_m=float(np.ptp(ta)),
        max_minus_min_n_m=float(np.ptp(both)),
        window_rad_s=window,
        exclude_rad_s=exclude,
        lowpass_hz=None if lowpass_hz is None else float(lowpass_hz),
        fs_hz=fs,
    )
