"""Compliance of a speed-dependent model over its speed range (DOMAIN §6 reaction wheel, §7).

A harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (Masterson; App. V), the analytical wheel model (the
same lines through the rotor's support) and a speed spectrum (one measured spectrum per speed, §10.1.3.1)
are not one spectrum but a family, one member per wheel speed Ω. Judging one member says nothing about
the others: the line h·Ω/2π slides along the envelope as the speed changes, its amplitude grows as Ω², and
it may pass an envelope breakpoint (where the limit law changes) or a structural mode. Here the model is
judged **at every speed of a documented grid** and the margin is reported against speed.

**The speed grid** (:func:`speed_grid`) over ``[Ω_lo, Ω_hi]`` is the sorted union of

* ``n_uniform`` equally spaced speeds ``Ω_lo + k·(Ω_hi − Ω_lo)/(n_uniform − 1)`` (default
  :data:`DEFAULT_SPEED_POINTS` = 201, both ends included);
* every **crossing of a line with an envelope breakpoint**: for each harmonic number h of the model and
  each breakpoint frequency f_b of the envelope (the ends of every segment, the points of a table
  segment, the band edges), the speed ``Ω = 2π·f_b/h`` when it lies inside the range. At such a speed the
  line sits exactly on the breakpoint, where a margin that falls with speed on one side and rises on the
  other has its minimum — a uniform grid would step over it;
* for the analytical wheel model, every **crossing of a line with a structural mode** (closed forms of
  :func:`~dmhub.science.dynamics.wheel.campbell_diagram`: radial ``Ω = ω_r/h``, backward whirl
  ``Ω = ω₀/sqrt(h(h + I_zz/I_rr))``, forward whirl ``Ω = ω₀/sqrt(h(h − I_zz/I_rr))`` for h > I_zz/I_rr),
  where the amplified line peaks;
* for a speed spectrum, every **measured speed** in the range: between two rows each bin is linear in the
  power quantity (:class:`~dmhub.science.representations.SpeedSpectrum`), so the power ratio to a fixed
  limit is linear in Ω there and its extreme is at a row.

Speeds closer than :data:`SPEED_MERGE_RTOL` (relative) are merged, keeping the crossing or measured speed.

**At each speed** the model is evaluated in the envelope's quantity and judged with
:func:`~dmhub.science.compliance.check_representation`: margin ``20·log10(limit/value)`` dB (10·log10 for
a PSD) per point; the speed's margin is the minimum over the judged points (NaN when no line or bin of
the model lies in the envelope's band at that speed — nothing to judge there). Over a requirement line
(:func:`judge_line_over_speed`) the margin at a speed is the minimum over the axes, with the axis that
sets it. The worst case is the speed of the smallest margin, with its frequency and axis; the verdict is
``"fail"`` if any speed fails, ``"pass"`` if some speed was judged and none fails, else
``"not_assessable"``.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any, Final, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.compliance import AxisCompliance, AxisVerdict, check_representation, worst_index
from dmhub.science.envelope import AxisEnvelope, EnvelopeLine
from dmhub.science.representations import Representation, SpectralQuantity
from dmhub.science.units import RPM_PER_RAD_S

FloatArray = NDArray[np.float64]

#: Uniform points of the speed grid (both ends included) unless told otherwise.
DEFAULT_SPEED_POINTS: Final[int] = 201
#: Largest number of grid points (uniform + crossings) a sweep may evaluate.
MAX_SPEED_POINTS: Final[int] = 5001
#: Two grid speeds closer than this (relative to the range's top) are one.
SPEED_MERGE_RTOL: Final[float] = 1e-9

SpeedPointKind = Literal["uniform", "end", "breakpoint", "mode", "measured"]
#: Name of each speed-point kind (index = code in :attr:`SpeedGrid.kind_code`); lower codes win a merge.
SPEED_POINT_KINDS: Final[tuple[str, ...]] = ("breakpoint", "mode", "measured", "end", "uniform")


def _json_float(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


# ------------------------------------------------------------------------------------------------- the grid


@dataclass(frozen=True)
class SpeedCrossing:
    """A line h·Ω/2π meeting a frequency ``freq_hz`` (an envelope breakpoint or a structural mode) at
    ``speed_rad_s``."""

    h: float
    freq_hz: float
    speed_rad_s: float
    what: str

    def to_dict(self) -> dict[str, Any]:
        return {
            "h": self.h,
            "freq_hz": self.freq_hz,
            "speed_rad_s": self.speed_rad_s,
            "speed_rpm": self.speed_rad_s * RPM_PER_RAD_S,
            "what": self.what,
        }


@dataclass(frozen=True)
class SpeedGrid:
    """The speeds a model is judged at.

    Attributes
    ----------
    speed_rad_s : NDArray[np.float64]
        ``(n,)`` strictly increasing speeds Ω [rad/s].
    kind_code : NDArray[np.int8]
        ``(n,)`` why each speed is there (:data:`SPEED_POINT_KINDS`).
    crossings : tuple[SpeedCrossing, ...]
        The line / breakpoint and line / mode crossings inside the range.
    speed_range_rad_s : tuple[float, float]
        ``(Ω_lo, Ω_hi)`` [rad/s].
    n_uniform : int
        Uniform points.
    """

    speed_rad_s: FloatArray
    kind_code: NDArray[np.int8]
    crossings: tuple[SpeedCrossing, ...]
    speed_range_rad_s: tuple[float, float]
    n_uniform: int

    @property
    def kinds(self) -> NDArray[np.str_]:
        return np.asarray(SPEED_POINT_KINDS, dtype=str)[self.kind_code]

    def describe(self) -> str:
        lo, hi = self.speed_range_rad_s
        return (
            f"{self.speed_rad_s.size} speeds over {lo * RPM_PER_RAD_S:.6g} … {hi * RPM_PER_RAD_S:.6g} rpm: "
            f"{self.n_uniform} uniform and {len(self.crossings)} crossings of a line with an envelope "
            "breakpoint or a mode (Ω = 2π·f_b/h)"
        )

    def to_dict(self) -> dict[str, Any]:
        return {
            "speed_range_rad_s": list(self.speed_range_rad_s),
            "n_uniform": self.n_uniform,
            "n_points": int(self.speed_rad_s.size),
            "crossings": [c.to_dict() for c in self.crossings],
            "description": self.describe(),
        }


def envelope_breakpoints(envelope: AxisEnvelope) -> FloatArray:
    """Frequencies [Hz] where the envelope's law changes: the ends of every segment and the points of
    a table segment (band edges included), > 0, sorted, unique."""
    f, _ = envelope.vertices()
    f = f[np.isfinite(f) & (f > 0.0)]
    edges = [s.f_min_hz for s in envelope.segments] + [s.f_max_hz for s in envelope.segments]
    out = np.unique(np.concatenate([f, np.asarray(edges, dtype=np.float64)]))
    return np.asarray(out[out > 0.0], dtype=np.float64)


def speed_grid(
    speed_min_rad_s: float,
    speed_max_rad_s: float,
    *,
    n_uniform: int = DEFAULT_SPEED_POINTS,
    harmonics: ArrayLike = (),
    breakpoints_hz: ArrayLike = (),
    mode_crossings: Iterable[SpeedCrossing] = (),
    measured_speeds_rad_s: ArrayLike = (),
) -> SpeedGrid:
    """The speed grid of the module docstring.

    Parameters
    ----------
    speed_min_rad_s, speed_max_rad_s : float
        The range ``[Ω_lo, Ω_hi]`` [rad/s], ``0 <= Ω_lo < Ω_hi``.
    n_uniform : int
        Uniform points, ``>= 2`` (both ends).
    harmonics : array_like
        Harmonic numbers h (> 0) of the model's lines at h·Ω/2π.
    breakpoints_hz : array_like
        Envelope breakpoint frequencies f_b [Hz] (:func:`envelope_breakpoints`).
    mode_crossings : iterable of SpeedCrossing
        Line / mode crossings (kept when inside the range).
    measured_speeds_rad_s : array_like
        Measured speeds of a speed spectrum (kept when inside the range).

    Raises
    ------
    ValueError
        A range that is not ``0 <= lo < hi``, ``n_uniform < 2``, a harmonic ≤ 0, or more than
        :data:`MAX_SPEED_POINTS` points.
    """
    lo, hi = float(speed_min_rad_s), float(speed_max_rad_s)
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 <= lo < hi):
        raise ValueError(f"the speed range ({lo!r}, {hi!r}) rad/s must satisfy 0 <= lo < hi")
    if isinstance(n_uniform, bool) or not isinstance(n_uniform, int) or n_uniform < 2:
        raise ValueError(f"n_uniform={n_uniform!r} must be an integer >= 2")
    h = np.asarray(harmonics, dtype=np.float64).ravel()
    if np.any(~np.isfinite(h) | (h <= 0.0)):
        raise ValueError(f"harmonics must be finite and > 0, got {h.tolist()!r}")
    fb = np.asarray(breakpoints_hz, dtype=np.float64).ravel()
    fb = fb[np.isfinite(fb) & (fb > 0.0)]
    tol = SPEED_MERGE_RTOL * hi
    crossings: list[SpeedCrossing] = []
    for hi_ in np.unique(h):
        for f in np.unique(fb):
            omega = 2.0 * math.pi * float(f) / float(hi_)
            if lo - tol <= omega <= hi + tol:
                crossings.append(SpeedCrossing(float(hi_), float(f), min(max(omega, lo), hi), "breakpoint"))
    for c in mode_crossings:
        if lo - tol <= c.speed_rad_s <= hi + tol and math.isfinite(c.speed_rad_s):
            crossings.append(c)
    measured = np.asarray(measured_speeds_rad_s, dtype=np.float64).ravel()
    measured = measured[(measured >= lo - tol) & (measured <= hi + tol)]
    uniform = np.linspace(lo, hi, n_uniform)
    points = np.concatenate(
        [
            np.array([c.speed_rad_s for c in crossings if c.what == "breakpoint"]),
            np.array([c.speed_rad_s for c in crossings if c.what != "breakpoint"]),
            measured,
            np.array([lo, hi]),
            uniform[1:-1],
        ]
    )
    codes = np.concatenate(
        [
            np.full(sum(c.what == "breakpoint" for c in crossings), 0),
            np.full(sum(c.what != "breakpoint" for c in crossings), 1),
            np.full(measured.size, 2),
            np.full(2, 3),
            np.full(n_uniform - 2, 4),
        ]
    ).astype(np.int8)
    if points.size > MAX_SPEED_POINTS:
        raise ValueError(
            f"the speed grid would have {points.size} points (more than {MAX_SPEED_POINTS}): use fewer "
            "uniform points or a narrower range"
        )
    points = np.clip(points, lo, hi)
    order = np.lexsort((codes, points))  # by speed, the most specific kind first among equals
    points, codes = points[order], codes[order]
    keep = np.ones(points.size, dtype=np.bool_)
    last = -math.inf
    for i, p in enumerate(points):
        if p - last <= tol:
            keep[i] = False
        else:
            last = float(p)
    return SpeedGrid(
        speed_rad_s=np.asarray(points[keep], dtype=np.float64),
        kind_code=np.asarray(codes[keep], dtype=np.int8),
        crossings=tuple(sorted(crossings, key=lambda c: (c.speed_rad_s, c.h))),
        speed_range_rad_s=(lo, hi),
        n_uniform=n_uniform,
    )


# ------------------------------------------------------------------------------------- what a model offers


def is_speed_dependent(model: Any) -> bool:
    """Whether the representation is a family over speed (harmonic model, analytical wheel model, speed
    spectrum — anything with a speed range or measured speeds)."""
    return model.kind in ("harmonic_model", "wheel_analytical_model", "speed_spectrum")


def model_speed_range(model: Any) -> tuple[float, float] | None:
    """The model's own range of use ``(Ω_lo, Ω_hi)`` [rad/s]: the measured speeds of a speed spectrum, the
    stated ``speed_min_rad_s`` / ``speed_max_rad_s`` of a harmonic or wheel model (``None`` when either is
    not stated, or for a speed-independent model)."""
    if not is_speed_dependent(model):
        return None
    lo, hi = getattr(model, "speed_min_rad_s", None), getattr(model, "speed_max_rad_s", None)
    if lo is None or hi is None or not float(lo) < float(hi):
        return None
    return float(lo), float(hi)


def model_harmonics(model: Any) -> FloatArray:
    """Harmonic numbers h of the lines at h·Ω/2π (empty for a speed spectrum, whose lines are measured)."""
    if model.kind in ("harmonic_model", "wheel_analytical_model"):
        return np.asarray(model.h, dtype=np.float64)
    return np.zeros(0)


def model_mode_crossings(model: Any) -> tuple[SpeedCrossing, ...]:
    """Closed-form line / structural-mode crossings of an analytical wheel model (none for others)."""
    if model.kind != "wheel_analytical_model":
        return ()
    from dmhub.science.dynamics.wheel import campbell_diagram

    h = model_harmonics(model)
    if h.size == 0:
        return ()
    diagram = campbell_diagram(model.structure(), np.array([0.0, 1.0]), h)
    return tuple(
        SpeedCrossing(c.h, c.freq_hz, c.speed_closed_form_rad_s, f"mode ({c.branch})")
        for c in diagram.crossings
        if math.isfinite(c.speed_closed_form_rad_s)
    )


def model_measured_speeds(model: Any) -> FloatArray:
    if model.kind == "speed_spectrum":
        return np.asarray(model.speeds_rad_s, dtype=np.float64)
    return np.zeros(0)


def grid_for(
    models: Iterable[Any],
    envelopes: Iterable[AxisEnvelope],
    speed_range_rad_s: tuple[float, float],
    *,
    n_uniform: int = DEFAULT_SPEED_POINTS,
) -> SpeedGrid:
    """:func:`speed_grid` with every harmonic, mode crossing and measured speed of ``models`` and every
    breakpoint of ``envelopes``."""
    ms = list(models)
    envs = list(envelopes)
    harmonics = np.concatenate([model_harmonics(m) for m in ms]) if ms else np.zeros(0)
    breaks = np.concatenate([envelope_breakpoints(e) for e in envs]) if envs else np.zeros(0)
    measured = np.concatenate([model_measured_speeds(m) for m in ms]) if ms else np.zeros(0)
    modes = [c for m in ms for c in model_mode_crossings(m)]
    return speed_grid(
        speed_range_rad_s[0],
        speed_range_rad_s[1],
        n_uniform=n_uniform,
        harmonics=harmonics,
        breakpoints_hz=breaks,
        mode_crossings=modes,
        measured_speeds_rad_s=measured,
    )


# ---------------------------------------------------------------------------------------- one axis


def _verdict(codes: Iterable[str]) -> AxisVerdict:
    seen = set(codes)
    if "fail" in seen:
        return "fail"
    if "pass" in seen:
        return "pass"
    return "not_assessable"


@dataclass(frozen=True)
class AxisSpeedSweep:
    """One axis judged against one envelope line at every speed of a grid.

    Attributes
    ----------
    axis, line_name : str
    quantity : SpectralQuantity
        The compared quantity.
    speed_rad_s : NDArray[np.float64]
        ``(n,)`` the grid [rad/s].
    margin_db : NDArray[np.float64]
        ``(n,)`` smallest margin over the judged points at each speed [dB] (NaN: nothing judged there).
    worst_freq_hz : NDArray[np.float64]
        ``(n,)`` where that margin is [Hz] (NaN with it).
    verdicts : tuple[str, ...]
        Per speed ``"pass"`` / ``"fail"`` / ``"not_assessable"``.
    verdict : str
        Over the range (module docstring).
    worst_margin_db, worst_speed_rad_s, worst_freq_hz_overall : float | None
        The worst case (``None`` when nothing was judged at any speed).
    at_worst : AxisCompliance | None
        The full judgement at the worst speed (the per-point arrays for the spectrum figure).
    margin_factor_db : float
        20 (amplitudes) or 10 (PSD).
    """

    axis: str
    line_name: str
    quantity: SpectralQuantity
    speed_rad_s: FloatArray
    margin_db: FloatArray
    worst_freq_hz: FloatArray
    verdicts: tuple[str, ...]
    verdict: AxisVerdict
    worst_margin_db: float | None
    worst_speed_rad_s: float | None
    worst_freq_hz_overall: float | None
    at_worst: AxisCompliance | None
    margin_factor_db: float

    def summary(self) -> dict[str, Any]:
        return {
            "axis": self.axis,
            "line_name": self.line_name,
            "quantity": self.quantity.to_dict(),
            "verdict": self.verdict,
            "worst_margin_db": _json_float(self.worst_margin_db),
            "worst_speed_rad_s": self.worst_speed_rad_s,
            "worst_speed_rpm": None
            if self.worst_speed_rad_s is None
            else self.worst_speed_rad_s * RPM_PER_RAD_S,
            "worst_freq_hz": self.worst_freq_hz_overall,
            "n_speeds": int(self.speed_rad_s.size),
            "n_fail": sum(v == "fail" for v in self.verdicts),
            "margin_factor_db": self.margin_factor_db,
        }


def _judge_at(
    model: Representation,
    envelope: AxisEnvelope,
    speed: float,
    freq_hz: ArrayLike | None,
    line_name: str,
) -> AxisCompliance:
    return check_representation(model, envelope, freq_hz=freq_hz, speed_rad_s=speed, line_name=line_name)


def judge_over_speed(
    model: Representation,
    envelope: AxisEnvelope,
    speeds_rad_s: ArrayLike | SpeedGrid,
    *,
    freq_hz: ArrayLike | None = None,
    line_name: str = "requirement",
) -> AxisSpeedSweep:
    """Judge ``model`` against ``envelope`` at every speed of ``speeds_rad_s`` (a :class:`SpeedGrid`
    from :func:`speed_grid` / :func:`grid_for`, or any increasing speeds [rad/s]).

    ``freq_hz`` is the evaluation grid of a PSD envelope (:func:`~dmhub.science.compliance.
    check_representation`). A speed the model refuses (outside its range) raises its ``ValueError``.
    """
    if model.axis != envelope.axis:
        raise ValueError(
            f"the model is for axis {model.axis!r} but the envelope is for axis {envelope.axis!r}"
        )
    speeds = (
        speeds_rad_s.speed_rad_s
        if isinstance(speeds_rad_s, SpeedGrid)
        else np.asarray(speeds_rad_s, dtype=np.float64).ravel()
    )
    if speeds.size == 0 or np.any(~np.isfinite(speeds)) or np.any(speeds < 0.0):
        raise ValueError("speeds_rad_s must be a non-empty list of finite speeds >= 0")
    margin = np.full(speeds.size, np.nan)
    where = np.full(speeds.size, np.nan)
    verdicts: list[str] = []
    worst: tuple[float, int, AxisCompliance] | None = None
    quantity = envelope.quantity
    factor = 10.0 if quantity.is_power else 20.0
    for i, speed in enumerate(speeds):
        judged = _judge_at(model, envelope, float(speed), freq_hz, line_name)
        quantity, factor = judged.quantity, judged.margin_factor_db
        verdicts.append(judged.verdict)
        if judged.worst_margin_db is not None:
            margin[i] = judged.worst_margin_db
            where[i] = float(judged.worst_freq_hz)  # type: ignore[arg-type]
            if worst is None or judged.worst_margin_db < worst[0]:
                worst = (judged.worst_margin_db, i, judged)
    return AxisSpeedSweep(
        axis=envelope.axis,
        line_name=line_name,
        quantity=quantity,
        speed_rad_s=np.asarray(speeds, dtype=np.float64),
        margin_db=margin,
        worst_freq_hz=where,
        verdicts=tuple(verdicts),
        verdict=_verdict(verdicts),
        worst_margin_db=None if worst is None else worst[0],
        worst_speed_rad_s=None if worst is None else float(speeds[worst[1]]),
        worst_freq_hz_overall=None if worst is None else float(where[worst[1]]),
        at_worst=None if worst is None else worst[2],
        margin_factor_db=factor,
    )


# ---------------------------------------------------------------------------------------- a whole line


@dataclass(frozen=True)
class SpeedRangeReport:
    """Every axis of one envelope line over one speed grid.

    Attributes
    ----------
    line_name : str
    grid : SpeedGrid
    axes : tuple[AxisSpeedSweep, ...]
    missing_axes : tuple[str, ...]
        Axes of the line the model does not have.
    margin_db : NDArray[np.float64]
        ``(n,)`` minimum over the axes at each speed [dB] (NaN where no axis judged anything).
    worst_axis : tuple[str, ...]
        Per speed, the axis that sets ``margin_db`` (``""`` where none).
    worst_freq_hz : NDArray[np.float64]
        ``(n,)`` the frequency of that axis's worst point.
    verdict : str
        ``"fail"`` if any axis fails at any speed; ``"pass"`` if every axis of the line was judged and
        passes at every judged speed; else ``"not_assessable"``.
    worst_margin_db, worst_speed_rad_s, worst_freq_hz_overall, worst_axis_overall :
        The worst case over speeds and axes (``None`` when nothing was judged).
    """

    line_name: str
    grid: SpeedGrid
    axes: tuple[AxisSpeedSweep, ...]
    missing_axes: tuple[str, ...]
    margin_db: FloatArray
    worst_axis: tuple[str, ...]
    worst_freq_hz: FloatArray
    verdict: AxisVerdict
    worst_margin_db: float | None
    worst_speed_rad_s: float | None
    worst_freq_hz_overall: float | None
    worst_axis_overall: str | None

    @property
    def speed_rad_s(self) -> FloatArray:
        return self.grid.speed_rad_s

    def summary(self) -> dict[str, Any]:
        return {
            "line_name": self.line_name,
            "verdict": self.verdict,
            "worst_margin_db": _json_float(self.worst_margin_db),
            "worst_speed_rad_s": self.worst_speed_rad_s,
            "worst_speed_rpm": None
            if self.worst_speed_rad_s is None
            else self.worst_speed_rad_s * RPM_PER_RAD_S,
            "worst_freq_hz": self.worst_freq_hz_overall,
            "worst_axis": self.worst_axis_overall,
            "missing_axes": list(self.missing_axes),
            "grid": self.grid.to_dict(),
            "axes": [a.summary() for a in self.axes],
        }


def judge_line_over_speed(
    models: Mapping[str, Representation],
    line: EnvelopeLine,
    speed_range_rad_s: tuple[float, float],
    *,
    n_uniform: int = DEFAULT_SPEED_POINTS,
    freq_hz: Mapping[str, ArrayLike | None] | None = None,
) -> SpeedRangeReport:
    """Judge every axis of ``line`` that ``models`` has (axis → representation) over one speed grid:
    :func:`grid_for` of all those models and envelopes on ``speed_range_rad_s``, then
    :func:`judge_over_speed` per axis; speed-independent axes give the same margin at every speed."""
    present = [env for env in line.axes if env.axis in models]
    missing = tuple(env.axis for env in line.axes if env.axis not in models)
    grid = grid_for([models[e.axis] for e in present], present, speed_range_rad_s, n_uniform=n_uniform)
    sweeps = tuple(
        judge_over_speed(
            models[env.axis],
            env,
            grid,
            freq_hz=None if freq_hz is None else freq_hz.get(env.axis),
            line_name=line.name,
        )
        for env in present
    )
    n = grid.speed_rad_s.size
    margin = np.full(n, np.nan)
    where = np.full(n, np.nan)
    axis_of = [""] * n
    for s in sweeps:
        better = np.isfinite(s.margin_db) & ~(s.margin_db >= margin)  # NaN in margin: take it
        for i in np.flatnonzero(better):
            margin[i], where[i], axis_of[i] = s.margin_db[i], s.worst_freq_hz[i], s.axis
    verdicts = [s.verdict for s in sweeps]
    overall: AxisVerdict
    if "fail" in verdicts:
        overall = "fail"
    elif not missing and verdicts and all(v == "pass" for v in verdicts):
        overall = "pass"
    else:
        overall = "not_assessable"
    k = worst_index(margin, np.isfinite(margin))
    worst = None if k is None else (float(margin[k]), float(grid.speed_rad_s[k]), float(where[k]), axis_of[k])
    return SpeedRangeReport(
        line_name=line.name,
        grid=grid,
        axes=sweeps,
        missing_axes=missing,
        margin_db=margin,
        worst_axis=tuple(axis_of),
        worst_freq_hz=where,
        verdict=overall,
        worst_margin_db=None if worst is None else worst[0],
        worst_speed_rad_s=None if worst is None else worst[1],
        worst_freq_hz_overall=None if worst is None else worst[2],
        worst_axis_overall=None if worst is None else worst[3],
    )


__all__ = [
    "DEFAULT_SPEED_POINTS",
    "MAX_SPEED_POINTS",
    "SPEED_POINT_KINDS",
    "AxisSpeedSweep",
    "SpeedCrossing",
    "SpeedGrid",
    "SpeedRangeReport",
    "envelope_breakpoints",
    "grid_for",
    "is_speed_dependent",
    "judge_line_over_speed",
    "judge_over_speed",
    "model_harmonics",
    "model_measured_speeds",
    "model_mode_crossings",
    "model_speed_range",
    "speed_grid",
]
