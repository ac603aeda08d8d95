"""NASTRAN bulk data of a model version for a frequency response / random analysis (``format=bdf``).

Small-field format: 8-character fields, 8 data fields a line, a continuation line starting with a blank
field 1 (the parent's field 10 blank), reals in NASTRAN notation (``1.2345-5``: the ``E`` left out to keep
the most digits in 8 characters; always with a decimal point), integers without one. ``$`` lines are
comments: what the model is, the units (SI: N, N m, Hz, deg for NASTRAN's phase tables), the DOF mapping
and the case control to use.

Interface DOF → NASTRAN DOF: the six components Fx, Fy, Fz, Mx, My, Mz act at the GRID ``grid_id`` (a
parameter) on its components 1 … 6 (T1, T2, T3, R1, R2, R3), in the grid's displacement coordinate system,
which must be the interface frame (``model.equipment.interface_frame`` of the JSON document).

Lines (line spectrum, sine series, harmonic model at ``speed``): one frequency response load per DOF,
``DAREA`` (unit scale at the DOF) + ``RLOAD2`` with ``TB`` a ``TABLED1`` of the amplitude B(f) [N, N m 0-p]
and ``TP`` a ``TABLED1`` of the phase φ(f) [deg], combined by one ``DLOAD``; a ``FREQ`` lists the line
frequencies. Every table is on the union of the axes' line frequencies (zero where an axis has no line),
so the solution evaluated at the ``FREQ`` points is exact. NASTRAN's load is Re{B e^{i(φ + 2π f t)}}: a
line A sin(2π f t + φ_k) has φ = φ_k − 90°; an RMS amplitude is written as its peak √2·A_rms, a 0-p or 3σ
amplitude as given; an axis without phases gets φ = −90° (a sine at t = 0) and a comment saying so.

Spectral densities (continuous PSD or narrowband RMS → PSD = rms²/Δf, speed spectrum at ``speed``): one
subcase per DOF whose load is the unit ``DAREA`` + ``RLOAD2`` (``TB`` a ``TABLED1`` of 1.0) and
``RANDPS`` J = K = that subcase with X = 1.0, Y = 0.0 and a ``TABRND1`` of the PSD [N²/Hz, (N m)²/Hz].
With the version's cross-spectral matrix, each pair J < K gets two ``RANDPS`` entries, X + iY = 1 and i,
on ``TABRND1`` tables of Re S_JK and Im S_JK (the entries of one pair add: S_JK = Re + i·Im).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from dmhub.disturbance_models.system_blocks import COMPONENTS

#: interface component → GRID component (T1 T2 T3 R1 R2 R3)
DOF_OF_COMPONENT = {name: i + 1 for i, name in enumerate(COMPONENTS)}
FIELD = 8


class NastranError(ValueError):
    """The version has nothing NASTRAN can take, or a parameter does not fit it."""


def nastran_real(value: float) -> str:
    """The most precise 8-character NASTRAN real for ``value`` (``1.2345-5``, ``12345.67``, ``0.``)."""
    x = float(value)
    if not math.isfinite(x):
        raise NastranError(f"{value!r} is not a finite number")
    if x == 0.0:
        return "0."
    candidates = [t for t in (_exponent_form(x), _fixed_form(x)) if t and read_real(t) != 0.0]
    # the most precise; of equally precise ones the shortest (1. rather than 1.0000+0)
    best = min(((abs(read_real(t) - x), len(t), t) for t in candidates), default=(0.0, 0, ""))[2]
    if not best:
        raise NastranError(f"{value!r} does not fit an 8-character field")
    return best


def _exponent_form(x: float) -> str:
    """``x`` as mantissa and signed exponent without ``E`` in at most 8 characters (the most digits)."""
    exponent = int(f"{x:e}".split("e")[1])
    for _ in range(2):  # rounding may carry into the exponent (9.99996-5 → 1.0000-4): then once more
        room = FIELD - (x < 0) - 2 - len(f"{exponent:+d}")
        if room < 0:
            return ""
        mantissa, written = f"{x:.{room}e}".split("e")
        if int(written) == exponent:
            text = f"{mantissa if '.' in mantissa else mantissa + '.'}{exponent:+d}"
            return _shortest(text, x)
        exponent = int(written)
    return ""


def _fixed_form(x: float) -> str:
    """``x`` as a plain decimal in at most 8 characters, or '' when its integer part does not fit."""
    whole = len(str(int(abs(x)))) + (x < 0)
    room = FIELD - whole - 1
    if room < 0:
        return ""
    text = f"{x:.{room}f}"
    if len(text) > FIELD:  # rounding carried into a new integer digit (99999.995 → 100000.00)
        text = f"{x:.{room - 1}f}" if room > 0 else ""
    return _shortest(text if "." in text else text + ".", x) if text else ""


def _shortest(text: str, x: float) -> str:
    """Trailing zeros of the mantissa dropped when that reads back the same (1.0000+0 → 1.+0, 50.000 → 50.)."""
    mantissa, tail = text, ""
    for i in range(len(text) - 1, 0, -1):
        if text[i] in "+-" and text[i - 1].isdigit() and "." in text[:i]:
            mantissa, tail = text[:i], text[i:]
            break
    trimmed = mantissa.rstrip("0") if "." in mantissa else mantissa
    candidate = trimmed + tail
    return candidate if read_real(candidate) == read_real(text) else text


def read_real(text: str) -> float:
    """A NASTRAN real (``1.2345-5``, ``1.2+3``, ``1.E-3``, ``.5``) as a float."""
    t = text.strip().upper().replace("D", "E")
    if "E" not in t:
        for i in range(len(t) - 1, 0, -1):
            if t[i] in "+-" and t[i - 1] != "E":
                t = f"{t[:i]}E{t[i:]}"
                break
    return float(t)


def _field(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        raise NastranError("no booleans in bulk data")
    if isinstance(value, int):
        text = str(value)
    elif isinstance(value, float):
        text = nastran_real(value)
    else:
        text = str(value)
    if len(text) > FIELD:
        raise NastranError(f"{text!r} is longer than a small field")
    return text


def card(name: str, fields: Sequence[Any], *, new_line_at: int | None = None) -> list[str]:
    """One bulk data entry: ``name`` in field 1, then 8 data fields a line; continuations start with a
    blank field 1. ``new_line_at``: start the first continuation after that many data fields."""
    cells = [_field(v) for v in fields]
    first = cells[:8] if new_line_at is None else cells[:new_line_at] + [""] * (8 - new_line_at)
    rest = cells[len(cells[:8]) if new_line_at is None else new_line_at :]
    lines = [f"{name:<8}" + "".join(f"{c:>8}" for c in first).rstrip()]
    for i in range(0, len(rest), 8):
        lines.append(" " * FIELD + "".join(f"{c:>8}" for c in rest[i : i + 8]).rstrip())
    return [line.rstrip() for line in lines]


def _table(name: str, tid: int, points: Sequence[tuple[float, float]]) -> list[str]:
    values: list[Any] = [tid, "LINEAR", "LINEAR"]
    flat: list[Any] = [v for x, y in points for v in (float(x), float(y))]
    return card(name, [*values, *flat, "ENDT"], new_line_at=3)


@dataclass(frozen=True)
class AxisLines:
    component: str
    unit: str
    freq_hz: tuple[float, ...]
    peak: tuple[float, ...]
    phase_deg: tuple[float, ...]
    note: str


@dataclass(frozen=True)
class AxisPsd:
    component: str
    unit: str
    freq_hz: tuple[float, ...]
    psd: tuple[float, ...]
    note: str


def _check_grid(grid_id: int, first_id: int) -> None:
    if not 1 <= grid_id <= 99_999_999:
        raise NastranError(f"grid_id={grid_id} must be 1 … 99999999 (8 digits)")
    if first_id < 1 or first_id + 200 > 99_999_999:
        raise NastranError(f"first_id={first_id} leaves no room for the entry ids (8 digits)")


def bulk_data(
    *,
    title: str,
    content_sha256: str,
    lines: Sequence[AxisLines],
    psds: Sequence[AxisPsd],
    cross: Mapping[str, Any] | None,
    grid_id: int,
    first_id: int,
    speed_note: str,
    skipped: Sequence[str],
    equipment_notes: Sequence[str] = (),
) -> str:
    """The bulk data text (see the module docstring for the mapping)."""
    _check_grid(grid_id, first_id)
    out = [
        f"$ dmhub.disturbance-model/1 - {title}",
        f"$ content_sha256 {content_sha256}",
        "$ units: SI (N, N m, Hz); RLOAD2 phase tables in degrees; PSD tables in N^2/Hz, (N m)^2/Hz",
        f"$ interface DOFs at GRID {grid_id}: Fx=1 Fy=2 Fz=3 Mx=4 My=5 Mz=6 (the grid's displacement "
        "coordinate system must be the interface frame)",
    ]
    if speed_note:
        out.append(f"$ {speed_note}")
    out += [f"$ {note}" for note in equipment_notes]
    for note in skipped:
        out.append(f"$ not in NASTRAN form: {note}")
    if lines:
        dload = first_id
        grid = sorted({f for a in lines for f in a.freq_hz})
        out += [
            "$",
            f"$ --- line spectra: frequency response, case control: DLOAD = {dload}, FREQUENCY = {dload}",
        ]
        pairs: list[Any] = []
        for k, axis in enumerate(lines):
            dof = DOF_OF_COMPONENT[axis.component]
            rload, darea, tb, tp = first_id + 10 + k, first_id + 20 + k, first_id + 30 + k, first_id + 40 + k
            amp = dict(zip(axis.freq_hz, axis.peak, strict=True))
            phase = dict(zip(axis.freq_hz, axis.phase_deg, strict=True))
            out.append(f"$ {axis.component} [{axis.unit}] at GRID {grid_id} component {dof}: {axis.note}")
            out += card("DAREA", [darea, grid_id, dof, 1.0])
            out += card("RLOAD2", [rload, darea, None, None, tb, tp, 0])
            out += _table("TABLED1", tb, [(f, amp.get(f, 0.0)) for f in grid])
            out += _table("TABLED1", tp, [(f, phase.get(f, 0.0)) for f in grid])
            pairs += [1.0, rload]
        out += card("DLOAD", [dload, 1.0, *pairs])
        out += card("FREQ", [dload, *[float(f) for f in grid]])
    if psds:
        base = first_id + 100
        randps = base
        out += [
            "$",
            f"$ --- spectral densities: random analysis, case control: RANDOM = {randps}, one SUBCASE per DOF:",
        ]
        subcase_of: dict[str, int] = {}
        for k, density in enumerate(psds):
            subcase = base + 1 + k
            subcase_of[density.component] = subcase
            dof = DOF_OF_COMPONENT[density.component]
            rload, darea, unit_table, tid = base + 10 + k, base + 20 + k, base + 30 + k, base + 40 + k
            out.append(
                f"$ SUBCASE {subcase}: DLOAD = {rload} - {density.component} [{density.unit}] unit load at GRID "
                f"{grid_id} component {dof}; PSD {density.note}"
            )
            out += card("DAREA", [darea, grid_id, dof, 1.0])
            out += card("RLOAD2", [rload, darea, None, None, unit_table, None, 0])
            lo, hi = float(density.freq_hz[0]), float(density.freq_hz[-1])
            out += _table("TABLED1", unit_table, [(lo, 1.0), (hi if hi > lo else lo + 1.0, 1.0)])
            out += _table("TABRND1", tid, list(zip(density.freq_hz, density.psd, strict=True)))
            out += card("RANDPS", [randps, subcase, subcase, 1.0, 0.0, tid])
        if cross is not None:
            channels = list(cross["channels"])
            freq = [float(f) for f in cross["freq_hz"]]
            real, imag = np.asarray(cross["real"]), np.asarray(cross["imag"])
            tid = base + 60
            out.append(
                "$ cross spectra S_JK = Re + i Im (one RANDPS of X=1 on Re, one of Y=1 on Im per pair)"
            )
            for i, a in enumerate(channels):
                for j, b in enumerate(channels):
                    if j <= i or a not in subcase_of or b not in subcase_of:
                        continue
                    out.append(f"$ S({a},{b})")
                    out += _table("TABRND1", tid, list(zip(freq, real[:, i, j], strict=True)))
                    out += card("RANDPS", [randps, subcase_of[a], subcase_of[b], 1.0, 0.0, tid])
                    out += _table("TABRND1", tid + 1, list(zip(freq, imag[:, i, j], strict=True)))
                    out += card("RANDPS", [randps, subcase_of[a], subcase_of[b], 0.0, 1.0, tid + 1])
                    tid += 2
    out.append("ENDDATA")
    return "\n".join(out) + "\n"


_LINE_KINDS = (
    "line_spectrum",
    "sine_series",
    "harmonic_model",
    "wheel_analytical_model",
    "isolated_gyro_lines",
)
_SPEED_KINDS = ("harmonic_model", "wheel_analytical_model", "speed_spectrum")


def bdf_text(doc: Mapping[str, Any], *, grid_id: int, first_id: int, speed_rad_s: float | None) -> str:
    """The bulk data of a document (:func:`dmhub.disturbance_models.document.document`); raises
    :class:`NastranError` when no axis has a NASTRAN form or a speed-dependent axis has no speed."""
    from dmhub.science.representations import representation_from_dict

    lines: list[AxisLines] = []
    psds: list[AxisPsd] = []
    skipped: list[str] = []
    for raw in doc["representations"]:
        axis, kind = str(raw["axis"]), str(raw["kind"])
        if axis not in DOF_OF_COMPONENT:
            skipped.append(f"axis {axis!r} ({kind}) is not one of {', '.join(COMPONENTS)}")
            continue
        if kind in _SPEED_KINDS and speed_rad_s is None:
            raise NastranError(f"axis {axis} is a {kind}: give the speed (speed_rpm) to evaluate it at")
        rep = representation_from_dict(raw)
        if kind in _LINE_KINDS:
            got = rep.to_lines(quantity="line_0p", speed_rad_s=speed_rad_s)
            phase = got.phase_rad
            known = phase is not None and bool(np.all(np.isfinite(phase)))
            order = np.argsort(got.freq_hz, kind="stable")
            freq = np.asarray(got.freq_hz, dtype=np.float64)[order]
            if np.any(np.diff(freq) <= 0):
                raise NastranError(f"axis {axis}: two lines at the same frequency cannot be one table")
            phase_deg = (
                np.degrees(np.asarray(phase, dtype=np.float64)[order]) - 90.0
                if known
                else np.full(freq.size, -90.0)
            )
            meaning = raw.get("amplitude_meaning", "0-p")
            note = (
                f"{kind}, amplitude 0-p (from {meaning})"
                + (", sqrt(2)*rms" if meaning == "rms" else "")
                + (
                    "; phase = phi - 90 deg"
                    if known
                    else "; no phases in the model: phase = -90 deg (sines at t = 0)"
                )
            )
            if freq.size:
                lines.append(
                    AxisLines(
                        component=axis,
                        unit=str(raw["unit"]),
                        freq_hz=tuple(float(f) for f in freq),
                        peak=tuple(float(a) for a in np.asarray(got.amplitude)[order]),
                        phase_deg=tuple(float(p) for p in phase_deg),
                        note=note,
                    )
                )
            else:
                skipped.append(f"axis {axis}: no lines")
        elif kind == "speed_spectrum" or (
            kind == "continuous_spectrum" and raw.get("form") in ("psd", "narrowband_rms")
        ):
            grid = np.asarray(raw["freq_hz"], dtype=np.float64)
            if grid.size == 0:
                skipped.append(f"axis {axis}: no frequencies")
                continue
            spectrum = rep.to_spectrum(quantity="psd", freq_hz=grid, speed_rad_s=speed_rad_s)
            values = np.asarray(spectrum.value, dtype=np.float64)
            if not np.all(np.isfinite(values)):
                raise NastranError(f"axis {axis}: the PSD is not defined at every frequency of the model")
            form = raw.get("form")
            psds.append(
                AxisPsd(
                    component=axis,
                    unit=str(raw["unit"]),
                    freq_hz=tuple(float(f) for f in grid),
                    psd=tuple(float(v) for v in values),
                    note=f"from {kind} ({form}{', rms^2/df' if form == 'narrowband_rms' else ''})",
                )
            )
        else:
            skipped.append(
                f"axis {axis} is a {kind} ({raw.get('form', '')}): no frequency-response form".replace(
                    " ()", ""
                )
            )
    if not lines and not psds:
        raise NastranError(
            "no axis of this version has a NASTRAN form (lines: line spectrum, sine series, harmonic model; "
            "spectral densities: PSD or narrowband RMS)"
        )
    cross = doc.get("cross_spectra")
    psd_axes = {a.component for a in psds}
    if cross is not None and not set(cross["channels"]) <= psd_axes:
        cross = None
    speed_note = (
        f"evaluated at speed {speed_rad_s!r} rad/s ({speed_rad_s * 60 / (2 * math.pi):.6g} rpm)"
        if speed_rad_s is not None
        else ""
    )
    return bulk_data(
        title=f"{doc['model']['name']} v{doc['version']['number']}",
        content_sha256=str(doc["content_sha256"]),
        lines=lines,
        psds=psds,
        cross=cross,
        grid_id=grid_id,
        first_id=first_id,
        speed_note=speed_note,
        skipped=skipped,
        equipment_notes=_equipment_comments(doc["model"].get("equipment") or {}),
    )


def _equipment_comments(equipment: Mapping[str, Any]) -> list[str]:
    """Comment lines with the interface frame and the mass properties (SI, interface frame, about the
    reference point) for the structural model the loads go into (a CONM2 is the analyst's to write: its
    product-of-inertia sign convention differs between solvers)."""
    frame = equipment.get("interface_frame") or {}
    out = [f"interface frame: reference point {frame.get('reference_point')!s}; axes {frame.get('axes')!s}"]
    if frame.get("origin_m") is not None:
        out.append(f"  origin in the mechanical frame [m]: {frame['origin_m']}")
    if frame.get("axes_in_mechanical_frame") is not None:
        out.append(f"  interface axes (rows) in the mechanical frame: {frame['axes_in_mechanical_frame']}")
    mp = equipment.get("mass_properties")
    if mp is None:
        out.append("mass properties: none on the equipment record")
        return out
    out.append(f"mass [kg] {mp['mass_kg']!r}; centre of mass [m] {mp['centre_of_mass_m']}")
    out.append("inertia about the reference point [kg m^2] (tensor, off-diagonal -int(xy dm)):")
    out += [f"  {row}" for row in mp["inertia_about_reference_point_kg_m2"]]
    return [line.encode("ascii", "replace").decode("ascii") for line in out]
