"""The CSV exports of a model version's document (:mod:`dmhub.disturbance_models.document`): every axis in
one file, one axis with its comment lines, and the cross-spectral matrix (``table=cross_spectra``).

CSV (every axis: ``format=csv`` without ``axis``)
================================================

One header row (:data:`TABLE_COLUMNS`) and no comment lines, an ``axis`` column (and ``axis_index``); the
JSON document is its sidecar. See :func:`table_csv`.

CSV (one axis: ``format=csv&axis=…``)
=====================================

Comment lines ``# key: value`` (JSON values) with the schema, model, version, hash, axis, kind, unit and
every scalar field of the representation, then one header row and the table of the kind
(:data:`CSV_COLUMNS`): units in the header (``amplitude [N rms]``); floats printed with ``repr``.

A ``speed_spectrum`` (one spectrum per measured speed) is written long: one row per (speed, frequency),
speeds in increasing order and the frequencies within each, columns ``speed_rad_s``, ``speed_rpm``
(``speed_rad_s·60/2π``, for reading), ``frequency_hz``, ``value [N rms per 1.0 Hz]`` (narrowband RMS) or
``value [N^2/Hz]`` (PSD) and, when the model states them, ``source`` (the run the row came from).

The cross-spectral matrix (``table=cross_spectra``): comment lines as above plus the matrix's ``channels``,
``units``, ``df_hz``, ``n_averaged``, ``rule`` and ``convention``, then one row per (frequency, i, j):
frequency_hz, axis_i, axis_j, re, im, unit, phase_rad (arg S_ij), coherence. See :func:`cross_spectra_csv`.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping
from typing import Any

from dmhub.disturbance_models.document_fields import (
    DYNAMICS_FIELD_UNITS,
    cross_arrays,
    cross_unit,
    field_unit,
)
from dmhub.science.units import RPM_PER_RAD_S

#: The table of each kind in the CSV export: (column, field of the dict, unit suffix rule).
CSV_COLUMNS: dict[str, tuple[tuple[str, str], ...]] = {
    "line_spectrum": (
        ("frequency_hz", "freq_hz"),
        ("amplitude", "amplitude"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
    "continuous_spectrum": (("frequency_hz", "freq_hz"), ("value", "values"), ("phase_rad", "phase_rad")),
    "sine_series": (("omega_rad_s", "omega_rad_s"), ("amplitude", "amplitude"), ("phase_rad", "phase_rad")),
    "fourier_series": (("a_n", "a_n"), ("b_n", "b_n")),
    "harmonic_model": (
        ("h", "h"),
        ("coefficient", "coefficient"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
    "measured_waveform": (("sample", "samples"),),
    "wheel_analytical_model": (
        ("h", "h"),
        ("coefficient", "coefficient"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
    "isolated_gyro_lines": (
        ("spin_rate_hz", "spin_rate_hz"),
        ("imbalance_force", "imbalance_force_n"),
        ("phase_rad", "phase_rad"),
        ("label", "labels"),
    ),
}
_SCALAR_TABLE_KINDS = ("statistics", "ideal_waveform")
#: Kinds of one table per speed (``values`` n_speed × n_freq), written long: a row per (speed, frequency).
_SPEED_TABLE_KINDS = ("speed_spectrum",)
#: Kinds of scalar parameters only, written as a ``field, value, unit`` table.
_PARAMETER_TABLE_KINDS = ("cryocooler_opposed_pair", "stepper_drive")
#: Columns left out of a CSV table when the field is null or empty (the others are always written).
_OPTIONAL_FIELDS = ("phase_rad", "labels")


# --- CSV -------------------------------------------------------------------------------------------------


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _unit_suffix(rep: Mapping[str, Any], column: str, field: str = "") -> str:
    unit = str(rep.get("unit", ""))
    kind = rep["kind"]
    if column in ("frequency_hz", "omega_rad_s", "phase_rad", "label", "h", "spin_rate_hz"):
        return ""
    if kind in DYNAMICS_FIELD_UNITS:
        found = field_unit(rep, field)
        return f" [{found}]" if found else ""
    if kind == "line_spectrum" and column == "amplitude":
        meaning = rep.get("amplitude_meaning")
        return f" [{unit} rms]" if meaning == "rms" else f" [{unit} {meaning}]"
    if kind in ("continuous_spectrum", "speed_spectrum"):
        form = rep.get("form")
        if form == "psd":
            return f" [({unit})^2/Hz]" if " " in unit else f" [{unit}^2/Hz]"
        if form == "narrowband_rms":
            return f" [{unit} rms per {rep.get('delta_f_hz')} Hz]"
        return f" [{unit} 0-p per {rep.get('delta_f_hz')} Hz]"
    if kind == "harmonic_model" and column == "coefficient":
        return f" [{rep.get('coefficient_unit')}]"
    if kind == "sine_series" and column == "amplitude":
        return f" [{unit} 0-p]"
    return f" [{unit}]"


def _csv_with_head(doc: Mapping[str, Any], **extra: str) -> io.StringIO:
    """A CSV buffer starting with the ``# key: value`` lines that name the document (and ``extra``)."""
    out = io.StringIO()
    head = {
        "schema": doc["schema"],
        "model": doc["model"]["name"],
        "item": doc["model"]["item"],
        "version": doc["version"]["number"],
        "content_sha256": doc["content_sha256"],
        **extra,
    }
    for key, value in head.items():
        out.write(f"# {key}: {json.dumps(value, ensure_ascii=False)}\n")
    return out


def csv_text(doc: Mapping[str, Any], axis: str) -> str:
    """The CSV export of one axis of a document."""
    rep = next(r for r in doc["representations"] if r["axis"] == axis)
    out = _csv_with_head(doc)
    kind = rep["kind"]
    for key, value in rep.items():
        table_field = isinstance(value, list) and (kind in CSV_COLUMNS or kind in _SPEED_TABLE_KINDS)
        if not table_field or kind in _SCALAR_TABLE_KINDS:
            out.write(f"# {key}: {json.dumps(value, ensure_ascii=False)}\n")
    writer = csv.writer(out, lineterminator="\n")
    if kind in _SPEED_TABLE_KINDS:
        # one spectrum per speed, long: a row per (speed, frequency)
        sources = rep.get("sources") or []
        header = ["speed_rad_s", "speed_rpm", "frequency_hz", f"value{_unit_suffix(rep, 'value')}"]
        writer.writerow(header + (["source"] if sources else []))
        for j, speed in enumerate(rep["speeds_rad_s"]):
            rpm = _cell(float(speed) * RPM_PER_RAD_S)
            tail = [str(sources[j])] if sources else []
            for f, v in zip(rep["freq_hz"], rep["values"][j], strict=True):
                writer.writerow([_cell(float(speed)), rpm, _cell(f), _cell(v), *tail])
        return out.getvalue()
    if kind in _PARAMETER_TABLE_KINDS:
        # the parameters of a dynamics model, one per row with its unit
        writer.writerow(["field", "value", "unit"])
        for key, value in rep.items():
            if key not in ("kind", "version", "axis", "unit"):
                writer.writerow([key, _cell(value), field_unit(rep, key)])
        return out.getvalue()
    if kind in _SCALAR_TABLE_KINDS or kind not in CSV_COLUMNS:
        # parameters rather than a table (statistics, ideal waveform, the dynamics models of §6.3.3)
        writer.writerow(["field", "value"])
        for key, value in rep.items():
            if key not in ("kind", "version", "axis", "unit"):
                cell = (
                    json.dumps(value, ensure_ascii=False) if isinstance(value, (list, dict)) else _cell(value)
                )
                writer.writerow([key, cell])
        return out.getvalue()
    columns = [
        (name, field)
        for name, field in CSV_COLUMNS[kind]
        if field not in _OPTIONAL_FIELDS or rep.get(field) not in (None, [])
    ]
    if kind == "fourier_series":
        columns = [("n", ""), *columns]
    if kind == "measured_waveform":
        columns = [("time_s", ""), *columns]
    writer.writerow([f"{name}{_unit_suffix(rep, name, field)}" for name, field in columns])
    size = max((len(rep[field]) for _, field in columns if field), default=0)
    for i in range(size):
        row = []
        for name, field in columns:
            if name == "n":
                row.append(str(i + 1))
            elif name == "time_s":
                row.append(repr(float(rep["t0_s"]) + i / float(rep["fs_hz"])))
            else:
                row.append(_cell(rep[field][i]))
        writer.writerow(row)
    return out.getvalue()


def cross_spectra_csv(doc: Mapping[str, Any]) -> str:
    """The cross-spectral matrix as CSV, long: one row per (frequency, i, j) over every pair."""
    raw = doc["cross_spectra"]
    _, phase, coherence = cross_arrays(raw)
    out = _csv_with_head(doc, table="cross_spectra")
    for key in ("channels", "units", "df_hz", "n_averaged", "rule", "convention"):
        out.write(f"# {key}: {json.dumps(raw.get(key), ensure_ascii=False)}\n")
    out.write(
        "# derived: phase_rad = arg S_ij (relative phase of axis_j against axis_i), "
        "coherence = |S_ij|^2/(S_ii S_jj)\n"
    )
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["frequency_hz", "axis_i", "axis_j", "re", "im", "unit", "phase_rad", "coherence"])
    channels, units = list(raw["channels"]), list(raw["units"])
    real, imag = raw["real"], raw["imag"]
    for k, f in enumerate(raw["freq_hz"]):
        for i, a in enumerate(channels):
            for j, b in enumerate(channels):
                c = float(coherence[k, i, j])
                writer.writerow(
                    [
                        _cell(float(f)),
                        a,
                        b,
                        _cell(float(real[k][i][j])),
                        _cell(float(imag[k][i][j])),
                        cross_unit(units[i], units[j]),
                        _cell(float(phase[k, i, j])),
                        _cell(c) if math.isfinite(c) else "",
                    ]
                )
    return out.getvalue()


# --- one CSV for the whole model ----------------------------------------------------------------------------

#: Columns of the single CSV (``format=csv`` without ``axis``), in order; see docs/exports.md.
TABLE_COLUMNS = (
    "axis",
    "axis_index",
    "kind",
    "quantity",
    "speed_rad_s",
    "h",
    "frequency_hz",
    "omega_rad_s",
    "n",
    "time_s",
    "value",
    "unit",
    "phase_rad",
    "label",
)
#: The table of each kind in the single CSV: field of ``value``, the ``quantity`` written, and the fields of
#: the other columns (column → field); the numeric scalars of every kind follow as one row each.
_TABLE_ROWS: dict[str, tuple[str, str | None, dict[str, str]]] = {
    "line_spectrum": ("amplitude", "amplitude", {"frequency_hz": "freq_hz", "phase_rad": "phase_rad"}),
    "continuous_spectrum": ("values", None, {"frequency_hz": "freq_hz", "phase_rad": "phase_rad"}),
    "sine_series": ("amplitude", "amplitude", {"omega_rad_s": "omega_rad_s", "phase_rad": "phase_rad"}),
    "harmonic_model": ("coefficient", "coefficient", {"h": "h", "phase_rad": "phase_rad"}),
    "wheel_analytical_model": ("coefficient", "coefficient", {"h": "h", "phase_rad": "phase_rad"}),
    "isolated_gyro_lines": (
        "imbalance_force_n",
        "imbalance_force_n",
        {"frequency_hz": "spin_rate_hz", "phase_rad": "phase_rad"},
    ),
    "measured_waveform": ("samples", "sample", {}),
}
#: Fields never written as a scalar row: written in the table, text, or derived from the table.
_NOT_SCALAR_ROWS = {"version", "max_abs", "max_rate_per_s", "n_samples", "a0"}


def _plain(text: Any) -> str:
    """Text safe in a cell that ``np.genfromtxt`` splits on commas and cuts at ``#`` (it knows no quotes):
    ``,`` → ``;``, ``#`` → ``No.``, quotes and line breaks → ``'`` and space (the JSON keeps the exact text)."""
    out = "" if text is None else str(text)
    for old, new in ((",", ";"), ("#", "No."), ('"', "'"), ("\r", " "), ("\n", " ")):
        out = out.replace(old, new)
    return out


def _table_rows(index: int, rep: Mapping[str, Any], units: Mapping[str, str]) -> list[dict[str, Any]]:
    kind = str(rep["kind"])
    base = {"axis": _plain(rep["axis"]), "axis_index": index, "kind": kind}
    rows: list[dict[str, Any]] = []
    in_table: set[str] = set()
    labels = list(rep.get("labels") or [])
    if kind in _TABLE_ROWS:
        value_field, quantity, columns = _TABLE_ROWS[kind]
        in_table |= {value_field, *columns.values(), "labels"}
        for i, value in enumerate(rep.get(value_field) or []):
            row = {
                **base,
                "quantity": quantity or rep.get("form"),
                "value": value,
                "unit": _plain(units.get(value_field)),
            }
            for column, field in columns.items():
                seq = rep.get(field)
                row[column] = seq[i] if isinstance(seq, list) else None
            if kind == "sine_series":
                row["frequency_hz"] = float(rep["omega_rad_s"][i]) / (2.0 * math.pi)
            if kind == "measured_waveform":
                row["time_s"] = float(rep["t0_s"]) + i / float(rep["fs_hz"])
            row["label"] = _plain(labels[i]) if i < len(labels) else None
            rows.append(row)
    elif kind == "speed_spectrum":
        in_table |= {"values", "speeds_rad_s", "freq_hz", "sources"}
        sources = list(rep.get("sources") or [])
        for j, speed in enumerate(rep["speeds_rad_s"]):
            for f, v in zip(rep["freq_hz"], rep["values"][j], strict=True):
                rows.append(
                    {
                        **base,
                        "quantity": rep["form"],
                        "speed_rad_s": speed,
                        "frequency_hz": f,
                        "value": v,
                        "unit": _plain(units.get("values")),
                        "label": _plain(sources[j]) if j < len(sources) else None,
                    }
                )
    elif kind == "fourier_series":
        in_table |= {"a_n", "b_n"}
        rows.append({**base, "quantity": "a0", "n": 0, "value": rep["a0"], "unit": _plain(units.get("a0"))})
        for name in ("a_n", "b_n"):
            for n, v in enumerate(rep[name], start=1):
                rows.append({**base, "quantity": name, "n": n, "value": v, "unit": _plain(units.get(name))})
    for key, value in rep.items():
        numeric = isinstance(value, (int, float)) and not isinstance(value, bool)
        if numeric and key not in in_table and key not in _NOT_SCALAR_ROWS:
            rows.append({**base, "quantity": key, "value": value, "unit": _plain(units.get(key, ""))})
    return rows


def table_csv(doc: Mapping[str, Any]) -> str:
    """Every axis of the document in one CSV with an ``axis`` column: one header row of plain names
    (:data:`TABLE_COLUMNS`), no comment lines, so ``np.genfromtxt(f, names=True, delimiter=",")`` and
    ``pandas.read_csv(f)`` read it without options. The metadata (units of the other fields, frame, mass
    properties, conditions) is the JSON document, its sidecar (``format=json``)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(TABLE_COLUMNS)
    for index, (rep, units) in enumerate(
        zip(doc["representations"], doc["units"]["representations"], strict=True)
    ):
        for row in _table_rows(index, rep, units):
            writer.writerow([_cell(row.get(c)) for c in TABLE_COLUMNS])
    return out.getvalue()
