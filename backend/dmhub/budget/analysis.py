"""The budget analysis (issue #21, item 3): resolve a scenario's inputs, then compute the response at every
evaluation output with :mod:`dmhub.science.budget` (DOMAIN.md §9, manual §6.4, eq. 6.4-1).

Per source i (an installation that is on): its model version evaluated at the scenario's speed — the line
kinds as complex 0-peak lines (phase 0 where the model states none), the continuous kinds as a one-sided
PSD on the transfer function's grid (auto-spectra only: S_WW,i diagonal) — is moved to the spacecraft
frame by T_i = :func:`~dmhub.science.budget.frames.wrench_transform` (r_i, R_i) and propagated through
H_i, the transfer function's columns of installation i: lines by
:func:`~dmhub.science.budget.propagation.propagate_lines`, spectra by
:func:`~dmhub.science.budget.propagation.propagate_psd`. With ``coupling="dynamic_mass"`` H is replaced
by the coupled H_eff = ˢG·(ˢM + ᴰM)⁻¹ (ˢG = H·ˢM; ˢM and ᴰM as uploaded, in the spacecraft frame at the
interfaces), :func:`~dmhub.science.budget.propagation.coupled_frf` (eq. 6.4-1).

Summation: lines at one frequency from the sources of one group (identical units) at one speed combine
by the selected rule (:func:`~dmhub.science.budget.summation.combine_lines`: ``coherent_worst`` Σ|A| or
``power`` √Σ|A|²); those groups, other frequencies and the spectra of independent sources add in power.
Each requirement's metric is :func:`~dmhub.science.budget.metrics.metric_rms` with its window weight; the
contribution of a source is its own metric, its share σ_i²/Σσ_j²; its allocation scale
:func:`~dmhub.science.budget.allocation.allocation_scales` (``power`` rule, ``linear`` for
``coherent_worst``). A speed range sweeps every combination of the groups' speeds; each requirement's
value and verdict are its own worst over the combinations; the arrays, contributions and allocation are
kept at the overall worst combination (the largest value/limit of any requirement), stated in the summary.
"""

from __future__ import annotations

import hashlib
import itertools
import math
import re
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from sqlalchemy.orm import Session

from dmhub.budget import schemas, service, transfer_files
from dmhub.budget.models import BudgetInstallation, BudgetScenario, BudgetTransferFunction
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.disturbance_models.models import ModelVersion
from dmhub.disturbance_models.service import canonical_json, problem_at
from dmhub.projects.access import ProjectAccess
from dmhub.science.budget.allocation import allocation_scales
from dmhub.science.budget.frames import wrench_transform
from dmhub.science.budget.metrics import (
    jitter_weight,
    metric_rms,
    stability_weight,
    windowed_mean_weight,
    windowed_stability_weight,
)
from dmhub.science.budget.propagation import coupled_frf, propagate_lines, propagate_psd
from dmhub.science.budget.summation import combine_lines, rss
from dmhub.science.representations import representation_from_dict
from dmhub.science.representations.line_based import LineBased
from dmhub.science.units import rpm_to_rad_s

DOFS = transfer_files.DOFS
#: two line frequencies closer than this (relative) are one frequency
SAME_FREQUENCY_RTOL = 1e-9


def _p(field_name: str, msg: str) -> ProblemError:
    return problem_at(["body", "params", field_name], msg)


@dataclass(frozen=True)
class Source:
    label: str
    group: str
    installation_id: uuid.UUID
    version_id: uuid.UUID
    version_number: int
    version_sha256: str
    version_state: str
    model_id: uuid.UUID
    representations: tuple[dict[str, Any], ...]
    T: np.ndarray  # (6, 6)
    position_m: tuple[float, ...]
    rotation: tuple[tuple[float, ...], ...]
    speeds_rpm: tuple[float, ...] | None  # None: no speed; one or a swept grid
    duty: float

    @property
    def sweep_key(self) -> str:
        return self.group or f"installation {self.installation_id}"


@dataclass(frozen=True)
class Requirement:
    output: str  # "point.output"
    metric: str
    window_s: float | None
    averaging_window_s: float | None
    limit: float

    def weight(self) -> Callable[[Any], Any]:
        t, td = self.window_s, self.averaging_window_s
        if self.metric == "rms":
            return lambda f: np.ones_like(np.asarray(f, dtype=np.float64))
        assert t is not None
        if self.metric == "windowed_mean":
            return lambda f: windowed_mean_weight(f, t)
        if self.metric == "jitter":
            return lambda f: jitter_weight(f, t)
        if self.metric == "stability":
            return lambda f: stability_weight(f, t)
        assert td is not None
        return lambda f: windowed_stability_weight(f, t, td)


@dataclass(frozen=True)
class Resolved:
    scenario: BudgetScenario
    transfer_function: BudgetTransferFunction
    sources: tuple[Source, ...]
    outputs: tuple[str, ...]  # the TF's outputs that are evaluation outputs, in TF order
    units: dict[str, str]
    requirements: tuple[Requirement, ...]
    config_sha256: str
    f_min_hz: float
    f_max_hz: float
    summation: str
    coupling: str
    band_given: bool = False  # f_min_hz / f_max_hz given: what lies outside the band is left out

    @property
    def draft(self) -> bool:
        return any(s.version_state != "approved" for s in self.sources)

    def snapshot(self) -> dict[str, Any]:
        """The configuration the analysis used (stored with the result: it reproduces the analysis)."""
        return {
            "scenario": {
                "id": str(self.scenario.id),
                "name": self.scenario.name,
                "entries": self.scenario.entries,
            },
            "sources": [
                {
                    "label": s.label,
                    "group": s.group,
                    "installation_id": str(s.installation_id),
                    "model_id": str(s.model_id),
                    "version_id": str(s.version_id),
                    "version_number": s.version_number,
                    "version_state": s.version_state,
                    "content_sha256": s.version_sha256,
                    "position_m": list(s.position_m),
                    "rotation": [list(r) for r in s.rotation],
                    "speeds_rpm": None if s.speeds_rpm is None else list(s.speeds_rpm),
                    "duty": s.duty,
                }
                for s in self.sources
            ],
            "transfer_function": {
                "id": str(self.transfer_function.id),
                "name": self.transfer_function.name,
                "sha256": self.transfer_function.sha256,
            },
            "outputs": [{"name": o, "unit": self.units[o]} for o in self.outputs],
            "requirements": [vars(r) for r in self.requirements],
        }


def resolve(
    session: Session, access: ProjectAccess | None, p: schemas.BudgetParams, project_id: uuid.UUID
) -> Resolved:
    """The scenario's sources, the transfer function and the requirements (422 naming the parameter)."""
    scenario = session.get(BudgetScenario, p.scenario_id)
    if scenario is None or scenario.project_id != project_id:
        raise _p("scenario_id", f"no scenario {p.scenario_id} in this project")
    tf = session.get(BudgetTransferFunction, p.transfer_function_id)
    if tf is None or tf.project_id != project_id:
        raise _p("transfer_function_id", f"no transfer function {p.transfer_function_id} in this project")
    entries = service.scenario_entries(scenario)
    try:
        sweeps = service.sweep_groups(entries, service.group_map(session, project_id))
    except ValueError as exc:
        raise _p("scenario_id", f"scenario {scenario.name!r}: {exc}") from None
    del sweeps
    sources = []
    for i, entry in enumerate(entries):
        if not entry.on:
            continue
        inst = session.get(BudgetInstallation, entry.installation_id)
        if inst is None:
            raise _p("scenario_id", f"scenario {scenario.name!r}, entry {i}: its installation was deleted")
        version = service.version_in_use(session, inst)
        if version is None:
            raise _p(
                "scenario_id",
                f"installation {inst.label!r}: its model has no approved version (choose one explicitly)",
            )
        missing = [f"{inst.label}.{d}" for d in DOFS if f"{inst.label}.{d}" not in tf.inputs]
        if missing:
            raise _p(
                "transfer_function_id",
                f"transfer function {tf.name!r} has no column for {', '.join(missing)}: upload one with the "
                "installations of this scenario",
            )
        try:
            speeds = entry.speeds_rpm()
        except ValueError as exc:  # a scenario saved before the limit was counted first
            raise _p("scenario_id", f"scenario {scenario.name!r}, entry {i}: {exc}") from None
        sources.append(
            Source(
                label=inst.label,
                group=inst.group,
                installation_id=inst.id,
                version_id=version.id,
                version_number=version.number,
                version_sha256=version.content_sha256,
                version_state=version.state,
                model_id=inst.model_id,
                representations=tuple(version.representations),
                T=wrench_transform(np.asarray(inst.position_m), np.asarray(inst.rotation)),
                position_m=tuple(float(v) for v in inst.position_m),
                rotation=tuple(tuple(float(v) for v in row) for row in inst.rotation),
                speeds_rpm=None if speeds is None else tuple(speeds),
                duty=entry.duty,
            )
        )
    if not sources:
        raise _p("scenario_id", f"scenario {scenario.name!r} has no source that is on")
    units = service.output_units(session, project_id)
    outputs = tuple(o for o in tf.outputs if o in units)
    requirements = []
    for point in service.all_points(session, project_id):
        for out in point.outputs:
            name = f"{point.name}.{out['name']}"
            for req in out.get("requirements") or []:
                if name not in outputs:
                    raise _p(
                        "transfer_function_id",
                        f"output {name} has a requirement but transfer function {tf.name!r} has no row for it",
                    )
                requirements.append(
                    Requirement(
                        output=name,
                        metric=str(req["metric"]),
                        window_s=req.get("window_s"),
                        averaging_window_s=req.get("averaging_window_s"),
                        limit=float(req["limit"]),
                    )
                )
    if not outputs:
        raise _p("transfer_function_id", f"transfer function {tf.name!r} has no row for an evaluation output")
    f_lo = tf.f_min_hz if p.f_min_hz is None else p.f_min_hz
    f_hi = tf.f_max_hz if p.f_max_hz is None else p.f_max_hz
    if not f_lo < f_hi:
        raise _p("f_max_hz", f"f_max_hz={f_hi:g} must be above f_min_hz={f_lo:g}")
    if f_lo < tf.f_min_hz or f_hi > tf.f_max_hz:
        raise _p(
            "f_max_hz" if f_hi > tf.f_max_hz else "f_min_hz",
            f"the band [{f_lo:g}, {f_hi:g}] Hz leaves the transfer function's grid "
            f"[{tf.f_min_hz:g}, {tf.f_max_hz:g}] Hz",
        )
    if p.coupling == "dynamic_mass" and not (tf.has_structure_mass and tf.has_source_mass):
        raise _p(
            "coupling",
            "dynamic_mass needs the structure's ˢM (SM) and the sources' ᴰM (DM) in the transfer function; "
            f"{tf.name!r} has {'SM' if tf.has_structure_mass else 'no SM'} and "
            f"{'DM' if tf.has_source_mass else 'no DM'}",
        )
    del access
    resolved = Resolved(
        scenario=scenario,
        transfer_function=tf,
        sources=tuple(sources),
        outputs=outputs,
        units=units,
        requirements=tuple(requirements),
        config_sha256="",
        f_min_hz=float(f_lo),
        f_max_hz=float(f_hi),
        summation=p.summation,
        coupling=p.coupling,
        band_given=p.f_min_hz is not None or p.f_max_hz is not None,
    )
    digest = hashlib.sha256(canonical_json(resolved.snapshot())).hexdigest()
    return Resolved(**{**vars(resolved), "config_sha256": digest})


# --- evaluation of the sources --------------------------------------------------------------------------


@dataclass
class SourceEval:
    f_lines: np.ndarray  # (n,)
    W_lines: np.ndarray  # (n, 6) complex 0-p
    S_ww: np.ndarray | None  # (nf, 6, 6) on the analysis grid, or None
    left_out: list[str] = field(default_factory=list)  # what an explicit band left out, for the notes


class OutsideGrid(ValueError):
    """A source's line or spectrum outside the transfer function's grid."""


def evaluate_source(
    source: Source,
    speed_rpm: float | None,
    grid: np.ndarray,
    f_lo: float,
    f_hi: float,
    *,
    strict: bool = False,
) -> SourceEval:
    """Lines (complex 0-p wrench per distinct frequency) and the diagonal PSD matrix of one source at one
    speed, in its interface frame. ValueError (naming the axis) for what the model cannot give;
    ``strict``: :class:`OutsideGrid` for a line or a spectrum reaching outside [f_lo, f_hi] (else what
    lies outside is left out)."""
    speed = None if speed_rpm is None else rpm_to_rad_s(speed_rpm)
    lines: dict[float, np.ndarray] = {}
    left_out: list[str] = []
    S: np.ndarray | None = None
    for raw in source.representations:
        axis = str(raw.get("axis"))
        if axis not in DOFS:
            raise ValueError(f"{source.label}: axis {axis!r} is not one of {', '.join(DOFS)}")
        dof = DOFS.index(axis)
        rep = representation_from_dict(raw)
        try:
            if isinstance(rep, LineBased):
                got = rep.to_lines(quantity="line_0p", speed_rad_s=speed, f_max_hz=f_hi)
                phase = got.phase_rad
                for k, (f, a) in enumerate(zip(got.freq_hz, got.amplitude, strict=True)):
                    f = float(f)
                    if a == 0:
                        continue
                    if not f_lo <= f <= f_hi:
                        at = "" if speed_rpm is None else f" ({speed_rpm:g} rpm)"
                        if strict:
                            raise OutsideGrid(
                                f"{source.label}, axis {axis}: a line at {f:g} Hz{at} is outside the "
                                f"transfer function's grid [{f_lo:g}, {f_hi:g}] Hz"
                            )
                        left_out.append(
                            f"{source.label}, axis {axis}: the line at {f:g} Hz{at} is outside the band "
                            f"[{f_lo:g}, {f_hi:g}] Hz and left out"
                        )
                        continue
                    ph = 0.0 if phase is None or not math.isfinite(float(phase[k])) else float(phase[k])
                    key = next((g for g in lines if abs(g - f) <= SAME_FREQUENCY_RTOL * max(f, 1.0)), f)
                    row = lines.setdefault(key, np.zeros(6, dtype=np.complex128))
                    row[dof] += float(a) * np.exp(1j * ph)
            else:
                band = raw.get("freq_hz")
                if isinstance(band, list) and band and (min(band) < f_lo or max(band) > f_hi):
                    b_lo, b_hi = float(min(band)), float(max(band))
                    if strict:
                        raise OutsideGrid(
                            f"{source.label}, axis {axis}: its spectrum spans [{b_lo:g}, {b_hi:g}] Hz, "
                            f"beyond the transfer function's grid [{f_lo:g}, {f_hi:g}] Hz"
                        )
                    parts = [(b_lo, min(b_hi, f_lo)), (max(b_lo, f_hi), b_hi)]
                    for a, b in parts:
                        if b > a or (a == b and not f_lo <= a <= f_hi):
                            left_out.append(
                                f"{source.label}, axis {axis}: the spectrum's part [{a:g}, {b:g}] Hz is "
                                f"outside the band [{f_lo:g}, {f_hi:g}] Hz and left out"
                            )
                spectrum = rep.to_spectrum(quantity="psd", freq_hz=grid, speed_rad_s=speed)
                values = np.nan_to_num(np.asarray(spectrum.value, dtype=np.float64), nan=0.0)
                if S is None:
                    S = np.zeros((grid.size, 6, 6), dtype=np.complex128)
                S[:, dof, dof] += values
        except OutsideGrid:
            raise
        except ValueError as exc:
            what = f" at {speed_rpm:g} rpm" if speed_rpm is not None else " (no speed in the scenario)"
            raise ValueError(f"{source.label}, axis {axis} ({raw.get('kind')}){what}: {exc}") from None
    freqs = np.array(sorted(lines), dtype=np.float64)
    W = np.array([lines[f] for f in sorted(lines)], dtype=np.complex128).reshape(-1, 6)
    return SourceEval(freqs, W, S, left_out)


def combinations(sources: Sequence[Source]) -> list[dict[str, float | None]]:
    """Every speed combination: {sweep key: speed}; a source without a range keeps its own speed."""
    grids: dict[str, tuple[float, ...]] = {}
    for s in sources:
        if s.speeds_rpm is not None and len(s.speeds_rpm) > 1:
            grids[s.sweep_key] = s.speeds_rpm
    keys = sorted(grids)
    return [
        dict(zip(keys, combo, strict=True)) for combo in itertools.product(*(grids[k] for k in keys))
    ] or [{}]


def speed_of(source: Source, combo: dict[str, float | None]) -> float | None:
    if source.speeds_rpm is None:
        return None
    if len(source.speeds_rpm) == 1:
        return source.speeds_rpm[0]
    return combo[source.sweep_key]


def check(r: Resolved, tf: transfer_files.TransferData) -> None:
    """Every source evaluates at every speed of the scenario, inside the transfer function's grid; the
    band holds at least two points of that grid (422 on f_min_hz otherwise)."""
    grid = analysis_grid(tf, r)
    if grid.size < 2:
        raise _p(
            "f_min_hz",
            f"the band [{r.f_min_hz:g}, {r.f_max_hz:g}] Hz is too narrow: it holds {grid.size} point(s) of "
            f"the transfer function's grid, at least 2 are needed (widen the band)",
        )
    for combo in combinations(r.sources):
        for s in r.sources:
            speed = speed_of(s, combo)
            try:
                ev = evaluate_source(s, speed, grid, r.f_min_hz, r.f_max_hz, strict=not r.band_given)
            except OutsideGrid as exc:
                raise _p(
                    "transfer_function_id",
                    f"{exc}: upload a transfer function covering the models' frequencies, or give "
                    "f_min_hz / f_max_hz to leave them out",
                ) from None
            except ValueError as exc:
                raise _p("scenario_id", plain_numbers(str(exc))) from None
            del ev


def plain_numbers(message: str) -> str:
    """``np.float64(1.5)`` → ``1.5`` in a message for the user (numpy's repr of a scalar)."""
    return re.sub(r"np\.(?:float|int|complex)\d*\(([^()]*)\)", r"\1", message)


def analysis_grid(tf: transfer_files.TransferData, r: Resolved) -> np.ndarray:
    f = tf.f_hz
    keep = (f >= r.f_min_hz - 1e-12) & (f <= r.f_max_hz + 1e-12)
    return np.asarray(f[keep], dtype=np.float64)


# --- the computation ------------------------------------------------------------------------------------


@dataclass
class Computed:
    f_hz: np.ndarray  # (nf,) the analysis grid
    outputs: tuple[str, ...]
    labels: tuple[str, ...]
    psd_source: np.ndarray  # (N, nf, M)
    psd_total: np.ndarray  # (nf, M)
    line_f: np.ndarray  # (n,) distinct line frequencies of the total
    line_total: np.ndarray  # (n, M) 0-p after summation
    source_lines: list[tuple[np.ndarray, np.ndarray]]  # per source: f (n_i,), |y| (n_i, M)
    cumulative_rms: np.ndarray  # (nf, M): √(∫ S_total + Σ lines below f of A²/2)
    values: np.ndarray  # (R,) metric per requirement at the worst combination
    source_sigmas: np.ndarray  # (R, N)
    sweep_speeds: list[dict[str, float | None]]
    sweep_values: np.ndarray  # (C, R)
    worst: int
    notes: list[str] = field(default_factory=list)


def _effective_H(tf: transfer_files.TransferData, keep: np.ndarray, coupling: str) -> np.ndarray:
    """H itself (``none``), or eq. 6.4-1's ˢG·(ˢM + ᴰM)⁻¹ with ˢG = H·ˢM (``dynamic_mass``)."""
    H = tf.H[keep]
    if coupling == "none":
        return H
    assert tf.SM is not None and tf.DM is not None
    SM, DM = tf.SM[keep], tf.DM[keep]
    G = np.einsum("fmk,fkl->fml", H, SM)
    return np.asarray(coupled_frf(G, SM, DM), dtype=np.complex128)


def _one(
    r: Resolved,
    tf: transfer_files.TransferData,
    H: np.ndarray,
    grid: np.ndarray,
    rows: np.ndarray,
    combo: dict[str, float | None],
    line_grid: np.ndarray,
    H_lines: np.ndarray,
) -> tuple[np.ndarray, list[tuple[np.ndarray, np.ndarray, str]], list[str]]:
    """(psd per source (N, nf, M), lines per source [(f, y complex (n, M), coherence key)], what the band
    left out). The PSD uses ``H`` on ``grid``; the lines interpolate ``H_lines`` on ``line_grid``, the
    band's grid widened by a point each side."""
    M = rows.size
    left_out: list[str] = []
    psd = np.zeros((len(r.sources), grid.size, M))
    lines: list[tuple[np.ndarray, np.ndarray, str]] = []
    for i, s in enumerate(r.sources):
        cols = np.array([tf.inputs.index(f"{s.label}.{d}") for d in DOFS])
        Hi = H[:, rows][:, :, cols]
        speed = speed_of(s, combo)
        ev = evaluate_source(s, speed, grid, r.f_min_hz, r.f_max_hz)
        left_out.extend(ev.left_out)
        if ev.S_ww is not None:
            Syy = propagate_psd(Hi, s.T, ev.S_ww)
            psd[i] = np.clip(np.real(np.einsum("fmm->fm", Syy)), 0.0, None)
        if ev.f_lines.size:
            y = propagate_lines(line_grid, H_lines[:, rows][:, :, cols], s.T, ev.f_lines, ev.W_lines)
        else:
            y = np.zeros((0, M), dtype=np.complex128)
        key = f"{s.group}@{speed}" if s.group else f"{s.installation_id}"
        lines.append((ev.f_lines, y, key))
    return psd, lines, left_out


def _sum_lines(
    lines: list[tuple[np.ndarray, np.ndarray, str]], rule: str, M: int
) -> tuple[np.ndarray, np.ndarray]:
    """Distinct frequencies and the summed 0-p amplitude (n, M)."""
    entries = [(float(f), y[k], key) for fl, y, key in lines for k, f in enumerate(fl)]
    entries.sort(key=lambda e: e[0])
    clusters: list[list[tuple[float, np.ndarray, str]]] = []
    for e in entries:
        if clusters and abs(e[0] - clusters[-1][0][0]) <= SAME_FREQUENCY_RTOL * max(e[0], 1.0):
            clusters[-1].append(e)
        else:
            clusters.append([e])
    freqs = np.array([c[0][0] for c in clusters], dtype=np.float64)
    out = np.zeros((len(clusters), M))
    for n, cluster in enumerate(clusters):
        by_key: dict[str, list[np.ndarray]] = {}
        for _, y, key in cluster:
            by_key.setdefault(key, []).append(y)
        groups = [np.array(v) for v in by_key.values()]
        combined = combine_lines(groups, rule)  # (G, M): one amplitude per coherent group
        out[n] = rss(combined)  # independent groups add in power
    return freqs, out


def compute(blobs: BlobStore, r: Resolved, progress: Callable[[float, str], None] | None = None) -> Computed:
    tf = service.load_transfer_function(blobs, r.transfer_function)
    keep = (tf.f_hz >= r.f_min_hz - 1e-12) & (tf.f_hz <= r.f_max_hz + 1e-12)
    # the lines interpolate H on the band's grid widened by one grid point each side, so a line inside
    # the band but beyond its first/last grid point (a band edge on or near a line) is still propagated
    inside = np.flatnonzero(keep)
    if inside.size < 2:
        raise ValueError(
            f"the band [{r.f_min_hz:g}, {r.f_max_hz:g}] Hz holds fewer than 2 points of the transfer "
            "function's grid"
        )
    lo_i, hi_i = max(int(inside[0]) - 1, 0), min(int(inside[-1]) + 1, tf.f_hz.size - 1)
    wide = np.zeros_like(keep)
    wide[lo_i : hi_i + 1] = True
    H_wide = _effective_H(tf, wide, r.coupling)
    line_grid = tf.f_hz[wide]
    inner = slice(int(inside[0]) - lo_i, int(inside[-1]) - lo_i + 1)
    grid = tf.f_hz[keep]
    H = H_wide[inner]
    left_out: dict[str, None] = {}
    rows = np.array([tf.outputs.index(o) for o in r.outputs])
    M = rows.size
    reqs = r.requirements
    combos = combinations(r.sources)
    sweep_values = np.zeros((len(combos), len(reqs)))
    kept: dict[str, Any] | None = None
    worst, worst_ratio = 0, -1.0
    for c, combo in enumerate(combos):
        if progress is not None:
            progress(0.1 + 0.8 * c / len(combos), f"speed combination {c + 1} of {len(combos)}")
        psd, lines, dropped = _one(r, tf, H, grid, rows, combo, line_grid, H_wide)
        left_out.update(dict.fromkeys(dropped))
        line_f, line_total = _sum_lines(lines, r.summation, M)
        psd_total = psd.sum(axis=0)
        values = np.array(
            [
                metric_rms(
                    grid,
                    psd_total[:, r.outputs.index(q.output)],
                    q.weight(),
                    line_f,
                    line_total[:, r.outputs.index(q.output)],
                )
                for q in reqs
            ]
        )
        sweep_values[c] = values
        ratio = float(np.max(values / np.array([q.limit for q in reqs]))) if reqs else 0.0
        if kept is None or ratio > worst_ratio:
            worst, worst_ratio = c, ratio
            kept = {"psd": psd, "lines": lines, "line_f": line_f, "line_total": line_total, "values": values}
    assert kept is not None
    psd, lines = kept["psd"], kept["lines"]
    sigmas = np.zeros((len(reqs), len(r.sources)))
    for j, q in enumerate(reqs):
        m = r.outputs.index(q.output)
        for i in range(len(r.sources)):
            fl, y, _ = lines[i]
            sigmas[j, i] = metric_rms(grid, psd[i, :, m], q.weight(), fl, np.abs(y[:, m]) if fl.size else fl)
    psd_total = psd.sum(axis=0)
    cum = _cumulative(grid, psd_total, kept["line_f"], kept["line_total"])
    return Computed(
        f_hz=grid,
        outputs=r.outputs,
        labels=tuple(s.label for s in r.sources),
        psd_source=psd,
        psd_total=psd_total,
        line_f=kept["line_f"],
        line_total=kept["line_total"],
        source_lines=[(fl, np.abs(y)) for fl, y, _ in lines],
        cumulative_rms=cum,
        values=kept["values"],
        source_sigmas=sigmas,
        sweep_speeds=combos,
        sweep_values=sweep_values,
        worst=worst,
        notes=[
            "continuous spectra propagate as auto-spectra only (S_WW diagonal; cross-spectra not used)",
            f"lines at one frequency from sources of one group at one speed: {r.summation}; everything "
            "else adds in power",
            "a source that is on counts in full whatever its duty (the worst case over a window)",
            *_left_out_notes(list(left_out)),
        ],
    )


#: most left-out notes listed one by one (a sweep repeats a line per speed); the rest are counted
MAX_LEFT_OUT_NOTES = 200


def _left_out_notes(left_out: list[str]) -> list[str]:
    notes = left_out[:MAX_LEFT_OUT_NOTES]
    if len(left_out) > MAX_LEFT_OUT_NOTES:
        notes.append(f"… and {len(left_out) - MAX_LEFT_OUT_NOTES} more lines or spectrum parts left out")
    return notes


def _cumulative(
    grid: np.ndarray, psd_total: np.ndarray, line_f: np.ndarray, line_total: np.ndarray
) -> np.ndarray:
    """√(∫_{f0}^{f} S df + Σ_{f_k ≤ f} A_k²/2) per output (the PSD part: trapezoid rule)."""
    from dmhub.science.budget.metrics import cumulative_rms

    cont = cumulative_rms(grid, psd_total) ** 2
    lines = np.zeros_like(cont)
    for f, a in zip(line_f, line_total, strict=True):
        lines[grid >= f] += a * a / 2.0
    return np.asarray(np.sqrt(cont + lines), dtype=np.float64)


# --- the summary ----------------------------------------------------------------------------------------


def summary(r: Resolved, c: Computed) -> dict[str, Any]:
    reqs = r.requirements
    rule = "power" if r.summation == "power" else "linear"
    metrics, contributions, allocations = [], [], []
    worst_speeds = c.sweep_speeds[c.worst]
    swept = len(c.sweep_speeds) > 1
    for j, q in enumerate(reqs):
        # each requirement's own worst over the sweep (its largest value/limit): a requirement that fails
        # at another speed than the overall worst combination is reported failing, at that speed
        own = int(np.argmax(c.sweep_values[:, j])) if swept else c.worst
        value = float(c.sweep_values[own, j]) if swept else float(c.values[j])
        metrics.append(
            {
                "output": q.output,
                "metric": q.metric,
                "window_s": q.window_s,
                "averaging_window_s": q.averaging_window_s,
                "value": value,
                "limit": q.limit,
                "verdict": "pass" if value <= q.limit else "fail",
                "worst_speeds_rpm": dict(c.sweep_speeds[own]) if swept else None,
                "pass_at_every_speed": bool(np.all(c.sweep_values[:, j] <= q.limit)),
            }
        )
        sig = c.source_sigmas[j]
        total = float(np.sum(sig * sig))
        scales = allocation_scales(sig, q.limit, rule=rule)
        for i, label in enumerate(c.labels):
            contributions.append(
                {
                    "source": label,
                    "output": q.output,
                    "metric": q.metric,
                    "sigma": float(sig[i]),
                    "share": float(sig[i] ** 2 / total) if total > 0 else 0.0,
                }
            )
            k = float(scales[i])
            allocations.append(
                {
                    "source": label,
                    "output": q.output,
                    "metric": q.metric,
                    "scale": k if math.isfinite(k) else None,
                }
            )
    contributions.sort(key=lambda x: -x["share"])
    verdict = (
        "fail" if any(m["verdict"] == "fail" or not m["pass_at_every_speed"] for m in metrics) else "pass"
    )
    sweep = None
    notes = list(c.notes)
    if swept:
        sweep = {
            "speeds_rpm": c.sweep_speeds,
            "values": [[float(v) for v in row] for row in c.sweep_values],
            "requirements": [f"{q.output} {q.metric}" for q in reqs],
            "worst": c.worst,
        }
        at = ", ".join(f"{g} {v:g} rpm" for g, v in worst_speeds.items() if v is not None)
        notes.append(
            "each metric's value, verdict and worst_speeds_rpm are its own worst over the sweep; the "
            "contributions, allocation, outputs' RMS and the spectra are computed at the overall worst "
            f"combination (sweep.worst = {c.worst}: {at}), the largest value/limit of any requirement"
        )
    return {
        "verdict": verdict,
        "draft": r.draft,
        "summation": r.summation,
        "coupling": r.coupling,
        "band_hz": [r.f_min_hz, r.f_max_hz],
        "outputs": [
            {"name": o, "unit": r.units[o], "rms": float(c.cumulative_rms[-1, m])}
            for m, o in enumerate(c.outputs)
        ],
        "metrics": metrics,
        "contributions": contributions,
        "allocation": allocations,
        "sweep": sweep,
        "computed_at_speeds_rpm": dict(worst_speeds) if swept else None,
        "configuration": r.snapshot(),
        "configuration_sha256": r.config_sha256,
        "notes": notes,
    }


def result_hdf5(c: Computed, summary_json: dict[str, Any]) -> bytes:
    import io
    import json

    import h5py

    buffer = io.BytesIO()
    with h5py.File(buffer, "w", track_order=True) as f:
        f.attrs["format"] = "dmhub.budget.result"
        f.attrs["summary"] = json.dumps(summary_json, sort_keys=True)
        f.create_dataset("f_hz", data=c.f_hz, track_times=False)
        f.create_dataset("outputs", data=np.array(c.outputs, dtype=h5py.string_dtype()), track_times=False)
        f.create_dataset("sources", data=np.array(c.labels, dtype=h5py.string_dtype()), track_times=False)
        f.create_dataset("psd_total", data=c.psd_total, track_times=False)
        f.create_dataset("psd_source", data=c.psd_source, track_times=False)
        f.create_dataset("cumulative_rms", data=c.cumulative_rms, track_times=False)
        f.create_dataset("line_f_hz", data=c.line_f, track_times=False)
        f.create_dataset("line_amplitude_0p", data=c.line_total, track_times=False)
        f.create_dataset("sweep_values", data=c.sweep_values, track_times=False)
        for i, (fl, a) in enumerate(c.source_lines):
            g = f.create_group(f"source_lines/{i}", track_order=True)
            g.attrs["source"] = c.labels[i]
            g.create_dataset("f_hz", data=fl, track_times=False)
            g.create_dataset("amplitude_0p", data=a, track_times=False)
    return buffer.getvalue()


def working_bytes(r: Resolved) -> int:
    tf = r.transfer_function
    k = len(tf.inputs)
    per_combo = 16 * tf.n_freq * len(tf.outputs) * k * (2 if r.coupling == "none" else 6)
    return per_combo + 8 * tf.n_freq * len(r.outputs) * (len(r.sources) + 2) * 2


def stale_versions(session: Session, version_ids: Sequence[str]) -> list[uuid.UUID]:
    """The versions among ``version_ids`` that are superseded (or gone) now."""
    out = []
    for raw in version_ids:
        vid = uuid.UUID(str(raw))
        v = session.get(ModelVersion, vid)
        if v is None or v.state == "superseded":
            out.append(vid)
    return out
