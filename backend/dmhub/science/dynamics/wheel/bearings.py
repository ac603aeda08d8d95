"""Bearing defect frequencies from the geometry, inner or outer ring rotating (eqs. 10.1.2-1 … 10.1.2-4)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from dmhub.science.dynamics.wheel._common import RotatingRing
from dmhub.science.validate import check_positive


@dataclass(frozen=True)
class BearingGeometry:
    """Ball-bearing geometry: ball diameter D_w, pitch diameter D_pw, contact angle α, ball count Z."""

    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_rad: float
    n_balls: int

    def __post_init__(self) -> None:
        check_positive("ball_diameter_m", self.ball_diameter_m)
        check_positive("pitch_diameter_m", self.pitch_diameter_m)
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
    n = check_positive("shaft_hz", shaft_hz)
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
