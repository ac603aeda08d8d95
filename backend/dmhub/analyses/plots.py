"""Plotting payloads of analysis results, decimated on the server (ARCHITECTURE.md convention 10).

Spectra are cut into logarithmic frequency buckets (at most ``max_points`` per trace) and each bucket
keeps its largest bin — with that bin's own frequency — so no line is lost however far the trace is
reduced (:func:`dmhub.analyses.results.log_buckets`). Quantities that have no meaningful maximum (phase,
S/N, coherence) are read at the bins of the PSD / magnitude peaks. Heat maps (waterfall, spectrogram) keep
each bucket's maximum per row. Time series keep each bucket's minimum and maximum.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from dmhub.ingest.canonical import decimate_minmax
from dmhub.science.units import RPM_PER_RAD_S

from .results import (
    Array,
    LogDecimation,
    ResultData,
    bucket_max,
    indices_of_peaks,
    jsonable,
    log_decimation,
    peak_trace,
)

MAX_TIME_BUCKETS = 600

#: Quantities a ``plot`` can show per kind; the first is the default.
PLOT_QUANTITIES: dict[str, tuple[str, ...]] = {
    "spectrum": ("psd", "narrowband_rms", "amplitude", "phase_rad", "snr_db"),
    "lines": ("psd",),
    "waterfall": ("narrowband_rms", "psd"),
    "spectrogram": ("psd",),
    "statistics": (
        "rms",
        "zero_to_peak",
        "peak_to_peak",
        "mean",
        "three_sigma",
        "time_rate_value",
        "sigma_time",
    ),
    "transfer": ("h1", "coherence", "psd_corrected"),
}


def _trace(
    channel: str, quantity: str, unit: str, x: list[Any], y: list[Any], n_source: int, how: str
) -> dict[str, Any]:
    return {
        "channel": channel,
        "quantity": quantity,
        "unit": unit,
        "x": x,
        "y": y,
        "n_source": n_source,
        "decimation": how,
    }


def _how(dec: LogDecimation) -> str:
    return "log-bucket-max" if dec.starts.size < dec.freq_hz.size else "none"


def _spectral_traces(
    result: ResultData, table_name: str, quantity: str, max_points: int, f_min_hz: float | None
) -> dict[str, Any]:
    table = result.table(table_name)
    freq = result.axes["freq_hz"].values
    dec = log_decimation(freq, max_points, f_min_hz)
    names = [a.name for a in table.arrays]
    traces = []
    peak_source = "psd" if "psd" in names else quantity
    for i, ch in enumerate(result.channels):
        if quantity in ("phase_rad", "snr_db", "assessable"):
            idx = indices_of_peaks(table.array(peak_source).data[i], dec)
            arr = table.array(quantity)
            traces.append(
                _trace(
                    ch,
                    quantity,
                    arr.unit_of(i),
                    jsonable(freq[idx]),
                    jsonable(arr.data[i][idx]),
                    freq.size,
                    "at-psd-peaks",
                )
            )
            continue
        arr = table.array(quantity)
        x, y = peak_trace(freq, arr.data[i], dec)
        traces.append(_trace(ch, quantity, arr.unit_of(i), x, y, freq.size, _how(dec)))
        overlays = {
            "psd": ("background_psd", "floor_psd", "psd_corrected"),
            "narrowband_rms": (),
            "amplitude": (),
        }
        for extra in overlays.get(quantity, ()):
            if extra in names:
                other = table.array(extra)
                xo, yo = peak_trace(freq, other.data[i], dec)
                traces.append(_trace(ch, extra, other.unit_of(i), xo, yo, freq.size, _how(dec)))
        if quantity == "narrowband_rms" and "background_psd" in names:
            bg = table.array("background_psd")
            df = float(freq[1] - freq[0]) if freq.size > 1 else 1.0
            xo, yo = peak_trace(freq, np.sqrt(bg.data[i] * df), dec)
            traces.append(
                _trace(
                    ch,
                    "background_narrowband_rms",
                    table.array("narrowband_rms").unit_of(i),
                    xo,
                    yo,
                    freq.size,
                    _how(dec),
                )
            )
    return {
        "x_axis": {"name": "freq_hz", "unit": "Hz", "scale": "log"},
        "y_scale": "linear" if quantity in ("phase_rad", "snr_db") else "log",
        "traces": traces,
    }


def _heatmap(z: np.ndarray, freq: np.ndarray, dec: LogDecimation) -> tuple[list[Any], list[Any], list[Any]]:
    """Bucket the last (frequency) axis of ``z`` keeping each bucket's maximum."""
    part = z[..., dec.first :]
    lo, hi = dec.edges_hz
    centre = np.sqrt(lo * hi)
    return jsonable(centre), jsonable(np.stack([lo, hi], axis=1)), jsonable(bucket_max(part, dec.starts))


def _waterfall(result: ResultData, quantity: str, max_points: int, f_min_hz: float | None) -> dict[str, Any]:
    table = result.table("waterfall")
    arr = table.array(quantity)
    freq = result.axes["freq_hz"].values
    dec = log_decimation(freq, max_points, f_min_hz)
    speeds_rpm = result.axes["speed_rad_s"].values * RPM_PER_RAD_S
    heatmaps = []
    for i, ch in enumerate(result.channels):
        x, edges, z = _heatmap(arr.data[i], freq, dec)
        heatmaps.append(
            {
                "channel": ch,
                "quantity": quantity,
                "unit": arr.unit_of(i),
                "x": x,
                "x_edges_hz": edges,
                "y": jsonable(speeds_rpm),
                "y_name": "speed_rpm",
                "y_unit": "rpm",
                "z": z,
                "n_source": int(freq.size),
                "decimation": _how(dec),
            }
        )
    lines = result.table("order_lines").array("freq_hz").data
    labels = result.table("orders").array("label").data
    orders = result.axes["order"].values
    order_lines = [
        {
            "label": str(labels[k]),
            "order_h": float(orders[k]),
            "x_speed_rpm": jsonable(speeds_rpm),
            "y_freq_hz": jsonable(lines[k]),
        }
        for k in range(len(labels))
    ]
    return {
        "x_axis": {"name": "freq_hz", "unit": "Hz", "scale": "log"},
        "heatmaps": heatmaps,
        "order_lines": order_lines,
    }


def _spectrogram(result: ResultData, max_points: int, f_min_hz: float | None) -> dict[str, Any]:
    arr = result.table("spectrogram").array("psd")
    freq = result.axes["freq_hz"].values
    time = result.axes["time_s"].values
    dec = log_decimation(freq, max_points, f_min_hz)
    n_t = time.size
    t_starts = np.arange(0, n_t, max(1, math.ceil(n_t / MAX_TIME_BUCKETS)), dtype=np.int64)
    heatmaps = []
    for i, ch in enumerate(result.channels):
        data = arr.data[i]  # (freq, time)
        over_time = np.maximum.reduceat(data, t_starts, axis=1) if t_starts.size < n_t else data
        x, edges, z = _heatmap(over_time.T, freq, dec)  # rows = time buckets, columns = frequency buckets
        heatmaps.append(
            {
                "channel": ch,
                "quantity": "psd",
                "unit": arr.unit_of(i),
                "x": x,
                "x_edges_hz": edges,
                "y": jsonable(time[t_starts]),
                "y_name": "time_s",
                "y_unit": "s",
                "z": z,
                "n_source": int(freq.size),
                "decimation": _how(dec),
            }
        )
    return {"x_axis": {"name": "freq_hz", "unit": "Hz", "scale": "log"}, "heatmaps": heatmaps}


def _statistics(result: ResultData, quantity: str, max_points: int) -> dict[str, Any]:
    if "moving" not in result.tables:
        return {"x_axis": {"name": "time_s", "unit": "s", "scale": "linear"}, "traces": []}
    arr = result.table("moving").array(quantity)
    time = result.axes["time_s"].values
    traces = []
    for i, ch in enumerate(result.channels):
        env = decimate_minmax(arr.data[i], max(2, max_points))
        how = "none" if env.bucket_samples == 1 else "min-max"
        traces.append(
            _trace(
                ch,
                quantity,
                arr.unit_of(i),
                jsonable(time[env.index]),
                jsonable(env.values),
                int(time.size),
                how,
            )
        )
    return {
        "x_axis": {"name": "time_s", "unit": "s", "scale": "linear"},
        "y_scale": "linear",
        "traces": traces,
    }


def _lines(result: ResultData, max_points: int, f_min_hz: float | None) -> dict[str, Any]:
    payload = _spectral_traces(result, "spectrum", "psd", max_points, f_min_hz)
    table = result.table("lines")
    columns = {a.name: a.data for a in table.arrays}
    stems = []
    for k in range(len(columns["channel"])):
        stems.append({name: jsonable(values[k]) for name, values in columns.items()})
    payload["lines"] = stems
    return payload


def _transfer(result: ResultData, quantity: str, max_points: int, f_min_hz: float | None) -> dict[str, Any]:
    freq = result.axes["freq_hz"].values
    dec = log_decimation(freq, max_points, f_min_hz)
    traces: list[dict[str, Any]] = []
    if quantity == "psd_corrected":
        if "corrected" not in result.tables:
            return {"x_axis": {"name": "freq_hz", "unit": "Hz", "scale": "log"}, "traces": []}
        return _spectral_traces(result, "corrected", "psd", max_points, f_min_hz)
    if "frf" not in result.tables:
        return {"x_axis": {"name": "freq_hz", "unit": "Hz", "scale": "log"}, "traces": []}
    frf = result.table("frf")
    h1: Array = frf.array("h1")
    coh = frf.array("coherence")
    excitation = result.axes["excitation"].values
    for i, ch in enumerate(result.channels):
        for j, exc in enumerate(excitation):
            mag = np.abs(h1.data[i, j])
            idx = indices_of_peaks(mag, dec)
            base = {
                "channel": ch,
                "excitation": str(exc),
                "n_source": int(freq.size),
                "decimation": _how(dec),
            }
            if quantity == "h1":
                traces.append(
                    {
                        **base,
                        "quantity": "h1_magnitude",
                        "unit": h1.unit_of(i),
                        "x": jsonable(freq[idx]),
                        "y": jsonable(mag[idx]),
                    }
                )
                traces.append(
                    {
                        **base,
                        "quantity": "h1_phase_rad",
                        "unit": "rad",
                        "x": jsonable(freq[idx]),
                        "y": jsonable(np.angle(h1.data[i, j][idx])),
                        "decimation": "at-magnitude-peaks",
                    }
                )
            else:
                traces.append(
                    {
                        **base,
                        "quantity": "coherence",
                        "unit": "1",
                        "x": jsonable(freq[idx]),
                        "y": jsonable(coh.data[i, j][idx]),
                        "decimation": "at-magnitude-peaks",
                    }
                )
    return {"x_axis": {"name": "freq_hz", "unit": "Hz", "scale": "log"}, "traces": traces}


def plot_payload(
    result: ResultData, *, quantity: str | None, max_points: int, f_min_hz: float | None = None
) -> dict[str, Any]:
    """The decimated payload of one result (``quantity`` one of :data:`PLOT_QUANTITIES` of its kind)."""
    kind = result.kind
    allowed = PLOT_QUANTITIES[kind]
    q = quantity or allowed[0]
    if q not in allowed:
        raise ValueError(f"quantity={q!r} is not one of {', '.join(allowed)} for a {kind} result")
    if kind == "spectrum":
        names = [a.name for a in result.table("spectrum").arrays]
        if q not in names:
            raise ValueError(f"quantity={q!r}: this spectrum has no {q} (it has {', '.join(names)})")
        body = _spectral_traces(result, "spectrum", q, max_points, f_min_hz)
    elif kind == "lines":
        body = _lines(result, max_points, f_min_hz)
    elif kind == "waterfall":
        body = _waterfall(result, q, max_points, f_min_hz)
    elif kind == "spectrogram":
        body = _spectrogram(result, max_points, f_min_hz)
    elif kind == "statistics":
        body = _statistics(result, q, max_points)
    else:
        body = _transfer(result, q, max_points, f_min_hz)
    return {"kind": kind, "quantity": q, "max_points": max_points, **body}
