"""The analytical wheel model of App. V: radial translation (M, k, c), rocking (I_rr, I_zz, k_θ, c_θ) with
gyroscopic whirl, the transmitted force / torque of each harmonic and the Campbell diagram.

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
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.dynamics.wheel._common import (
    ComplexArray,
    ExcitationSense,
    FloatArray,
    Transmitted,
    WhirlSense,
    _float_1d,
    optimize,
)
from dmhub.science.dynamics.wheel.harmonic import HarmonicTable
from dmhub.science.validate import check_non_negative, check_positive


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
        check_positive("rotor_mass_kg", self.rotor_mass_kg)
        check_positive("radial_stiffness_n_m", self.radial_stiffness_n_m)
        check_non_negative("radial_damping_n_s_m", self.radial_damping_n_s_m)
        check_positive("i_rr_kg_m2", self.i_rr_kg_m2)
        check_positive("i_zz_kg_m2", self.i_zz_kg_m2)
        check_positive("rocking_stiffness_n_m_rad", self.rocking_stiffness_n_m_rad)
        check_non_negative("rocking_damping_n_m_s_rad", self.rocking_damping_n_m_s_rad)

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
