"""The per-point arrays of a compliance result as one HDF5 blob (``dmhub.compliance`` version 1).

Layout, written without timestamps (the same result gives the same bytes):

* root attributes ``dmhub_format``, ``format_version``, ``summary_json``;
* ``/lines/<i>`` per envelope line (attribute ``name``), ``/lines/<i>/<j>`` per axis (attributes ``axis``,
  ``summary_json`` — :meth:`AxisCompliance.summary` — and ``figure_json``: quantity label, display unit,
  power flag) with datasets ``freq_hz``, ``value``, ``limit``, ``margin_db`` (NaN where not judged),
  ``verdict_code`` (0 outside, 1 pass, 2 fail, 3 not assessable), optional ``background`` and ``labels``;
* ``/comparison/<j>`` per axis of the flight-model-vs-model comparison: ``freq_hz``, ``measured``,
  ``model``, ``margin_db``, ``flagged``, ``assessable`` (attributes ``axis``, ``summary_json``);
* ``/speed_sweep/<i>`` per envelope line when a model was judged over a speed range (attributes ``name``,
  ``summary_json`` — :meth:`SpeedRangeReport.summary`) with datasets ``speed_rad_s``, ``kind`` (why each
  speed is in the grid: uniform, end, breakpoint, mode, measured), ``margin_db`` (minimum over the axes,
  NaN where nothing was judged), ``worst_freq_hz``, ``worst_axis``, and ``/speed_sweep/<i>/<j>`` per axis
  (attribute ``axis``) with ``margin_db`` and ``worst_freq_hz``. Results without a sweep have no group.
"""

from __future__ import annotations

import io
import json
from dataclasses import dataclass
from typing import Any

import h5py
import numpy as np
from numpy.typing import NDArray

from dmhub.science.compliance import VERDICT_NAMES, VERDICT_OUTSIDE, ComplianceReport, ModelComparison
from dmhub.science.speed_compliance import SpeedRangeReport

FORMAT = "dmhub.compliance"
FORMAT_VERSION = 1
_STR = h5py.string_dtype("utf-8")


def _group(parent: h5py.Group, name: str) -> h5py.Group:
    gcpl = h5py.h5p.create(h5py.h5p.GROUP_CREATE)
    gcpl.set_obj_track_times(False)
    return h5py.Group(h5py.h5g.create(parent.id, name.encode(), gcpl=gcpl))


def _json(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False, ensure_ascii=False)


def _data(g: h5py.Group, name: str, values: Any) -> None:
    arr = np.asarray(values)
    if arr.dtype == np.bool_:
        g.create_dataset(name, data=arr.astype(np.uint8), track_times=False).attrs["dtype"] = "bool"
    elif arr.dtype.kind in ("U", "O", "S"):
        g.create_dataset(name, data=arr.astype(object), dtype=_STR, track_times=False)
    else:
        g.create_dataset(name, data=arr, track_times=False)


def write(
    reports: list[ComplianceReport],
    comparisons: list[ModelComparison],
    summary: dict[str, Any],
    sweeps: list[SpeedRangeReport] | None = None,
) -> bytes:
    buffer = io.BytesIO()
    with h5py.File(buffer, "w", track_order=False) as f:
        f.attrs["dmhub_format"] = FORMAT
        f.attrs["format_version"] = np.int64(FORMAT_VERSION)
        f.attrs["summary_json"] = _json(summary)
        lines = _group(f, "lines")
        for i, report in enumerate(reports):
            g = _group(lines, str(i))
            g.attrs["name"] = report.line_name
            for j, a in enumerate(report.axes):
                ga = _group(g, str(j))
                ga.attrs["axis"] = a.axis
                ga.attrs["summary_json"] = _json(a.summary())
                ga.attrs["figure_json"] = _json(
                    {
                        "quantity": a.quantity.label,
                        "unit": a.quantity.display_unit,
                        "power_quantity": a.quantity.is_power,
                        "verdict": a.verdict,
                    }
                )
                for name in ("freq_hz", "value", "limit", "margin_db", "verdict_code"):
                    _data(ga, name, getattr(a, name))
                if a.background is not None:
                    _data(ga, "background", a.background)
                if a.labels:
                    _data(ga, "labels", np.array(a.labels, dtype=object))
        comp = _group(f, "comparison")
        for j, c in enumerate(comparisons):
            gc = _group(comp, str(j))
            gc.attrs["axis"] = c.axis
            for name in ("freq_hz", "measured", "model", "margin_db", "flagged", "assessable"):
                _data(gc, name, getattr(c, name))
        if sweeps:
            sg = _group(f, "speed_sweep")
            for i, sweep in enumerate(sweeps):
                g = _group(sg, str(i))
                g.attrs["name"] = sweep.line_name
                g.attrs["summary_json"] = _json(sweep.summary())
                _data(g, "speed_rad_s", sweep.speed_rad_s)
                _data(g, "kind", np.array(sweep.grid.kinds.tolist(), dtype=object))
                _data(g, "margin_db", sweep.margin_db)
                _data(g, "worst_freq_hz", sweep.worst_freq_hz)
                _data(g, "worst_axis", np.array(list(sweep.worst_axis), dtype=object))
                for j, axis_sweep in enumerate(sweep.axes):
                    ga = _group(g, str(j))
                    ga.attrs["axis"] = axis_sweep.axis
                    _data(ga, "margin_db", axis_sweep.margin_db)
                    _data(ga, "worst_freq_hz", axis_sweep.worst_freq_hz)
    return buffer.getvalue()


@dataclass(frozen=True)
class StoredSweep:
    """The margin against speed of one envelope line, as stored."""

    line: str
    summary: dict[str, Any]
    speed_rad_s: NDArray[np.float64]
    kind: tuple[str, ...]
    margin_db: NDArray[np.float64]
    worst_freq_hz: NDArray[np.float64]
    worst_axis: tuple[str, ...]
    axis_margin_db: dict[str, NDArray[np.float64]]


def _strings(values: Any) -> tuple[str, ...]:
    return tuple(v.decode() if isinstance(v, bytes) else str(v) for v in values)


def read_sweeps(source: Any) -> dict[str, StoredSweep]:
    """Envelope line name → its margin against speed (empty when the result has no sweep)."""
    out: dict[str, StoredSweep] = {}
    with h5py.File(source, "r") as f:
        if f.attrs.get("dmhub_format") != FORMAT:
            raise ValueError("not a dmhub compliance result")
        if "speed_sweep" not in f:
            return out
        for i in sorted(f["speed_sweep"], key=int):
            g = f["speed_sweep"][i]
            axes = {
                str(g[j].attrs["axis"]): g[j]["margin_db"][()]
                for j in sorted((k for k in g if k.isdigit()), key=int)
            }
            out[str(g.attrs["name"])] = StoredSweep(
                line=str(g.attrs["name"]),
                summary=json.loads(g.attrs["summary_json"]),
                speed_rad_s=g["speed_rad_s"][()],
                kind=_strings(g["kind"][()]),
                margin_db=g["margin_db"][()],
                worst_freq_hz=g["worst_freq_hz"][()],
                worst_axis=_strings(g["worst_axis"][()]),
                axis_margin_db=axes,
            )
    return out


@dataclass(frozen=True)
class StoredAxis:
    """One axis of one envelope line, as stored."""

    line: str
    axis: str
    summary: dict[str, Any]
    figure: dict[str, Any]
    freq_hz: NDArray[np.float64]
    value: NDArray[np.float64]
    limit: NDArray[np.float64]
    margin_db: NDArray[np.float64]
    verdict_code: NDArray[np.int8]
    background: NDArray[np.float64] | None

    def verdict_names(self) -> NDArray[np.str_]:
        names = np.asarray(VERDICT_NAMES, dtype=str)[self.verdict_code]
        return np.where(self.verdict_code == VERDICT_OUTSIDE, "not_assessable", names)


def read(source: Any) -> dict[str, list[StoredAxis]]:
    """Envelope line name → its axes."""
    out: dict[str, list[StoredAxis]] = {}
    with h5py.File(source, "r") as f:
        if f.attrs.get("dmhub_format") != FORMAT:
            raise ValueError("not a dmhub compliance result")
        for i in sorted(f["lines"], key=int):
            g = f["lines"][i]
            name = str(g.attrs["name"])
            axes = []
            for j in sorted(g, key=int):
                ga = g[j]
                axes.append(
                    StoredAxis(
                        line=name,
                        axis=str(ga.attrs["axis"]),
                        summary=json.loads(ga.attrs["summary_json"]),
                        figure=json.loads(ga.attrs["figure_json"]),
                        freq_hz=ga["freq_hz"][()],
                        value=ga["value"][()],
                        limit=ga["limit"][()],
                        margin_db=ga["margin_db"][()],
                        verdict_code=ga["verdict_code"][()],
                        background=ga["background"][()] if "background" in ga else None,
                    )
                )
            out[name] = axes
    return out
