"""Reference frequencies to label lines with: shaft harmonics hN, the bearing frequencies
(eqs. 10.1.2-1 … 10.1.2-4) and sum / difference tones f_a ± f_b (§10.1.2.2).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from dmhub.science.lines._common import RotatingRing
from dmhub.science.validate import check_positive


@dataclass(frozen=True)
class BearingFrequencies:
    """Defect frequencies of a ball bearing (§10.1.2.2 (1), eqs. 10.1.2-1 … 10.1.2-4).

    Attributes
    ----------
    shaft_hz : float
        Rotation frequency ``n`` of the rotating ring relative to the fixed one [Hz].
    cage_hz : float
        Cage (retainer) rotation, FTF: ``(1 - γ)/2 · n`` (inner ring rotating, eq. 10.1.2-1) or
        ``(1 + γ)/2 · n`` (outer ring rotating).
    ball_spin_hz : float
        Ball spin, BSF: ``D_pw/(2 D_w) · (1 - γ²) · n``.
    ball_defect_hz : float
        Ball defect ``2 · BSF`` (eq. 10.1.2-2: a defect on a ball touches both races once per spin).
    outer_race_hz : float
        Ball pass on the outer race, BPFO: ``Z · |f_cage - f_outer|`` (``Z · FTF`` with the inner ring
        rotating, eq. 10.1.2-3).
    inner_race_hz : float
        Ball pass on the inner race, BPFI: ``Z · |f_inner - f_cage|`` (``Z · (n - FTF)``, eq. 10.1.2-4).
    gamma : float
        ``γ = D_w cos α / D_pw``.
    ball_diameter_m, pitch_diameter_m, contact_angle_rad, n_balls, rotating
        The geometry used.
    """

    shaft_hz: float
    cage_hz: float
    ball_spin_hz: float
    ball_defect_hz: float
    outer_race_hz: float
    inner_race_hz: float
    gamma: float
    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_rad: float
    n_balls: int
    rotating: str

    def orders(self) -> dict[str, float]:
        """The bearing frequencies as orders of the shaft speed (frequency / ``shaft_hz``), by label."""
        if self.shaft_hz == 0:
            raise ValueError("shaft_hz=0: orders are undefined at zero speed")
        return {label: f / self.shaft_hz for label, f in self.by_label().items()}

    def by_label(self) -> dict[str, float]:
        """``{"FTF": …, "BSF": …, "2BSF": …, "BPFO": …, "BPFI": …}`` [Hz]."""
        return {
            "FTF": self.cage_hz,
            "BSF": self.ball_spin_hz,
            "2BSF": self.ball_defect_hz,
            "BPFO": self.outer_race_hz,
            "BPFI": self.inner_race_hz,
        }


def bearing_frequencies(
    shaft_hz: float,
    *,
    ball_diameter_m: float,
    pitch_diameter_m: float,
    contact_angle_rad: float,
    n_balls: int,
    rotating: RotatingRing = "inner",
) -> BearingFrequencies:
    """Cage, ball-spin, ball-defect, outer- and inner-race frequencies (eqs. 10.1.2-1 … 10.1.2-4).

    With ``γ = D_w cos α / D_pw``, ring speeds ``f_i`` (inner) and ``f_o`` (outer), one of them
    ``shaft_hz`` and the other 0:

    * cage ``f_c = f_i (1 - γ)/2 + f_o (1 + γ)/2`` (eq. 10.1.2-1 for ``f_o = 0``);
    * ball spin ``BSF = D_pw/(2 D_w) (1 - γ²) |f_i - f_o|``; ball defect ``2 BSF`` (eq. 10.1.2-2, where the
      seed's ``(1/γ - γ) cos α · n/2 · 2`` is the same expression);
    * outer race ``BPFO = Z |f_c - f_o|``, inner race ``BPFI = Z |f_i - f_c|`` (eqs. 10.1.2-3/4; the OCR
      of the seed garbled these to ``S_o = ωZ`` and ``S_I = (1 - ω)Z``; these are the standard forms
      ``Z·FTF`` and ``Z·(n - FTF)`` the text describes).

    Parameters
    ----------
    shaft_hz : float
        Speed of the rotating ring [Hz] (≥ 0).
    ball_diameter_m, pitch_diameter_m : float
        Ball diameter ``D_w`` and pitch diameter ``D_pw`` [m] (only their ratio matters; ``D_w < D_pw``).
    contact_angle_rad : float
        Contact angle ``α`` [rad], ``0 ≤ α < π/2``.
    n_balls : int
        Number of balls ``Z`` (≥ 1).
    rotating : {"inner", "outer"}
        Which ring rotates (inner for a wheel on a fixed housing; with the outer ring rotating the cage
        runs at ``(1 + γ)/2 · n``, ≈ 0.6 n as in §7.2.2.2).

    Returns
    -------
    BearingFrequencies
    """
    if isinstance(shaft_hz, bool) or not (
        isinstance(shaft_hz, (int, float, np.integer, np.floating))
        and math.isfinite(float(shaft_hz))
        and shaft_hz >= 0
    ):
        raise ValueError(f"shaft_hz={shaft_hz!r} must be a finite speed >= 0 [Hz]")
    d_w = check_positive("ball_diameter_m", ball_diameter_m)
    d_pw = check_positive("pitch_diameter_m", pitch_diameter_m)
    if d_w >= d_pw:
        raise ValueError(
            f"ball_diameter_m={ball_diameter_m!r} must be smaller than pitch_diameter_m={pitch_diameter_m!r}"
        )
    if isinstance(contact_angle_rad, bool) or not (
        isinstance(contact_angle_rad, (int, float, np.integer, np.floating))
        and 0 <= contact_angle_rad < math.pi / 2
    ):
        raise ValueError(f"contact_angle_rad={contact_angle_rad!r} must be in [0, π/2) [rad]")
    if isinstance(n_balls, bool) or not (isinstance(n_balls, (int, np.integer)) and n_balls >= 1):
        raise ValueError(f"n_balls={n_balls!r} must be a positive integer")
    if rotating not in ("inner", "outer"):
        raise ValueError(f"rotating={rotating!r} must be 'inner' or 'outer'")
    n = float(shaft_hz)
    gamma = d_w * math.cos(float(contact_angle_rad)) / d_pw
    f_inner, f_outer = (n, 0.0) if rotating == "inner" else (0.0, n)
    f_cage = f_inner * (1 - gamma) / 2 + f_outer * (1 + gamma) / 2
    bsf = d_pw / (2 * d_w) * (1 - gamma**2) * abs(f_inner - f_outer)
    return BearingFrequencies(
        shaft_hz=n,
        cage_hz=f_cage,
        ball_spin_hz=bsf,
        ball_defect_hz=2 * bsf,
        outer_race_hz=int(n_balls) * abs(f_cage - f_outer),
        inner_race_hz=int(n_balls) * abs(f_inner - f_cage),
        gamma=gamma,
        ball_diameter_m=d_w,
        pitch_diameter_m=d_pw,
        contact_angle_rad=float(contact_angle_rad),
        n_balls=int(n_balls),
        rotating=rotating,
    )


@dataclass(frozen=True)
class ReferenceFrequency:
    """A frequency a line may be labelled with.

    Attributes
    ----------
    label : str
        E.g. ``"1N"``, ``"BPFO"``, ``"2fd"``, ``"1N+FTF"``.
    frequency_hz : float
        Reference frequency [Hz].
    order_h : float | None
        Frequency divided by the base frequency of its family (shaft speed for ``hN`` and bearing
        lines, drive frequency for drive harmonics …), ``None`` if it has none.
    kind : str
        ``"harmonic"``, ``"bearing"``, ``"sum"`` or ``"difference"``.
    """

    label: str
    frequency_hz: float
    order_h: float | None
    kind: str


def harmonic_series(
    base_hz: float, n_harmonics: int, *, name: str = "N", first: int = 1
) -> tuple[ReferenceFrequency, ...]:
    """Harmonics ``h · base_hz`` for ``h = first … n_harmonics``, labelled ``f"{h}{name}"``.

    ``name="N"`` gives the shaft harmonics 1N, 2N … of §10.1 (``base_hz`` = speed in Hz); use e.g.
    ``name="fd"`` for a cryocooler's drive frequency (§10.3) or ``name="fp"`` for a stepping motor's
    pulse rate (§10.4).
    """
    base = check_positive("base_hz", base_hz)
    if isinstance(n_harmonics, bool) or not (isinstance(n_harmonics, (int, np.integer)) and n_harmonics >= 1):
        raise ValueError(f"n_harmonics={n_harmonics!r} must be a positive integer")
    if isinstance(first, bool) or not (isinstance(first, (int, np.integer)) and 1 <= first <= n_harmonics):
        raise ValueError(f"first={first!r} must be an integer in [1, n_harmonics={n_harmonics}]")
    return tuple(
        ReferenceFrequency(label=f"{h}{name}", frequency_hz=h * base, order_h=float(h), kind="harmonic")
        for h in range(int(first), int(n_harmonics) + 1)
    )


def bearing_references(
    bearing: BearingFrequencies, *, harmonics: Sequence[int] = (1,)
) -> tuple[ReferenceFrequency, ...]:
    """FTF, BSF, 2BSF, BPFO and BPFI (and their harmonics ``m`` labelled ``"m·BPFO"`` …) as references.

    A harmonic that falls on an earlier reference's frequency (``2·BSF`` = ``2BSF``) is left out.
    """
    if not harmonics or any(
        isinstance(m, bool) or not (isinstance(m, (int, np.integer)) and m >= 1) for m in harmonics
    ):
        raise ValueError(f"harmonics={tuple(harmonics)!r} must be positive integers")
    refs: list[ReferenceFrequency] = []
    seen: list[float] = []
    for m in harmonics:
        for label, f in bearing.by_label().items():
            frequency = int(m) * f
            if any(math.isclose(frequency, s, rel_tol=1e-12) for s in seen):
                continue
            seen.append(frequency)
            refs.append(
                ReferenceFrequency(
                    label=label if m == 1 else f"{m}·{label}",
                    frequency_hz=frequency,
                    order_h=frequency / bearing.shaft_hz if bearing.shaft_hz > 0 else None,
                    kind="bearing",
                )
            )
    return tuple(refs)


def _base_hz(ref: ReferenceFrequency) -> float | None:
    """Base frequency ``f / h`` of a reference's family, ``None`` without a (non-zero) order."""
    if ref.order_h is None or ref.order_h == 0:
        return None
    return ref.frequency_hz / ref.order_h


def _same_base(a: ReferenceFrequency, b: ReferenceFrequency) -> bool:
    base_a, base_b = _base_hz(a), _base_hz(b)
    return base_a is not None and base_b is not None and math.isclose(base_a, base_b, rel_tol=1e-9)


def sum_difference_references(
    references: Sequence[ReferenceFrequency],
) -> tuple[ReferenceFrequency, ...]:
    """Sum and difference tones ``f_a + f_b`` and ``|f_a - f_b|`` of every pair of ``references``.

    Labels are ``"a+b"`` and ``"a-b"`` with ``a`` the higher frequency of the two. The order is the
    sum / difference of the orders when both are orders of the *same* base frequency
    (``f_a / h_a = f_b / h_b``, e.g. ``2N - FTF`` = ``2 - FTF/N``: shaft harmonics and bearing lines are
    both orders of the shaft speed); a tone mixing two families, such as ``1fp - 1fd`` of a stepper's
    pulse rate and a cryocooler's drive frequency, has no order (``None``) — adding the two orders
    would give a meaningless ``0``. Zero differences are left out.
    """
    out: list[ReferenceFrequency] = []
    refs = list(references)
    for i, a in enumerate(refs):
        for b in refs[i + 1 :]:
            hi, lo = (a, b) if a.frequency_hz >= b.frequency_hz else (b, a)
            sum_order = difference_order = None
            if _same_base(hi, lo) and hi.order_h is not None and lo.order_h is not None:
                sum_order = hi.order_h + lo.order_h
                difference_order = hi.order_h - lo.order_h
            out.append(
                ReferenceFrequency(
                    label=f"{hi.label}+{lo.label}",
                    frequency_hz=hi.frequency_hz + lo.frequency_hz,
                    order_h=sum_order,
                    kind="sum",
                )
            )
            difference = hi.frequency_hz - lo.frequency_hz
            if difference > 0:
                out.append(
                    ReferenceFrequency(
                        label=f"{hi.label}-{lo.label}",
                        frequency_hz=difference,
                        order_h=difference_order,
                        kind="difference",
                    )
                )
    return tuple(out)
