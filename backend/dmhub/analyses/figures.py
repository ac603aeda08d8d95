"""The plotly figure of an analysis result (``GET …/analyses/{id}/figure``), built with the standard figure
builders of :mod:`dmhub.figures` from the stored arrays: spectrum (with background and the bins that are not
assessable), waterfall (with order lines) and the spectrum at one of its speeds (``speed_index`` /
``speed_rpm``), line stems, spectrogram, statistics (table 6.3.4-1).

A statistics result stores the numbers of table 6.3.4-1 (whole record, and per moving window), not the
samples: its ``view="series"`` figure draws the samples of the analysed recording — read again and
preprocessed exactly as the job did (:func:`statistics_series`) — with the stored mean, ±σ / ±3σ bands and
time-rate value; ``view="moving"`` draws the stored moving-window statistics. Times count from the
record's first sample (t = 0), as the moving windows' centres do.
"""

from __future__ import annotations

import math
import uuid
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.figures import (
    LineSeries,
    spectrogram_figure_from_arrays,
    spectrum_figure_from_arrays,
    stem_figure,
    to_json_dict,
    waterfall_figure_from_arrays,
)
from dmhub.figures.statistics import moving_statistics_figure_from_arrays, statistics_figure_from_arrays
from dmhub.figures.waterfall import order_cut_figure_from_arrays, waterfall_speed_figure_from_arrays
from dmhub.projects.access import ProjectAccess
from dmhub.science.units import RPM_PER_RAD_S

from .models import Analysis
from .overlays import FittedModes
from .results import ResultData

FIGURE_KINDS = ("spectrum", "waterfall", "lines", "spectrogram", "statistics")
STATISTICS_VIEWS = ("series", "moving")

#: Loads the analysed samples of one channel of a statistics result: name → ((n,) samples, fs [Hz]).
SeriesLoader = Callable[[str], tuple[NDArray[np.float64], float]]


class FigureQueryError(ValueError):
    """A query parameter the figure cannot honour (answered 422 at ``["query", parameter]``)."""

    def __init__(self, parameter: str, message: str) -> None:
        super().__init__(message)
        self.parameter = parameter


def figure_for(
    result: ResultData,
    *,
    analysis_id: str,
    quantity: str | None,
    channel: str | None,
    max_points: int,
    freq_range_hz: tuple[float, float] | None = None,
    speed_index: int | None = None,
    speed_rpm: float | None = None,
    view: str | None = None,
    samples: SeriesLoader | None = None,
    fitted_modes: FittedModes | None = None,
    order: str | None = None,
) -> dict[str, Any]:
    """The figure dict; raises :class:`FigureQueryError` (answered 422) for a kind without a figure or a
    parameter it does not take.

    ``speed_index`` (a row) or ``speed_rpm`` (the nearest row) of a waterfall: the spectrum at that speed.
    ``view`` of a statistics result: ``"series"`` (default; ``samples`` loads them) or ``"moving"``.
    ``fitted_modes`` (a waterfall heatmap only): structural modes of a wheel fit drawn as dotted red lines
    (:func:`dmhub.figures.waterfall.add_mode_lines`), their source in ``meta.fitted_modes_source``.
    ``order`` (a waterfall's order-line label, ``1N``): the order cut, that order's RMS against speed
    (:func:`dmhub.figures.waterfall.order_cut_figure_from_arrays`).
    """
    meta: dict[str, Any] = {"analysis_id": analysis_id, "analysis_kind": result.kind}
    if fitted_modes is not None:
        if result.kind != "waterfall":
            raise FigureQueryError(
                "wheel_fit_id", f"wheel_fit_id applies to waterfall results, not to a {result.kind} result"
            )
        if speed_index is not None or speed_rpm is not None:
            raise FigureQueryError(
                "wheel_fit_id",
                "wheel_fit_id applies to the waterfall itself, not to the spectrum at one speed",
            )
        meta["fitted_modes_source"] = {
            "wheel_fit_id": fitted_modes.source_id,
            "component": fitted_modes.component,
        }
    if order is not None:
        if result.kind != "waterfall":
            raise FigureQueryError(
                "order", f"order applies to waterfall results, not to a {result.kind} result"
            )
        if speed_index is not None or speed_rpm is not None or fitted_modes is not None:
            raise FigureQueryError(
                "order", "order (an order cut against speed) does not combine with a speed or wheel_fit_id"
            )
    if result.kind != "waterfall" and (speed_index is not None or speed_rpm is not None):
        name = "speed_index" if speed_index is not None else "speed_rpm"
        raise FigureQueryError(name, f"{name} applies to waterfall results, not to a {result.kind} result")
    if result.kind != "statistics" and view is not None:
        raise FigureQueryError("view", f"view applies to statistics results, not to a {result.kind} result")
    if result.kind == "spectrum":
        table = result.table("spectrum")
        q = quantity or "psd"
        if q not in ("psd", "narrowband_rms", "amplitude"):
            raise FigureQueryError(
                "quantity", f"quantity={q!r} must be psd, narrowband_rms or amplitude for a spectrum figure"
            )
        freq = result.axes["freq_hz"].values
        names = {a.name for a in table.arrays}
        background = None
        if "background_psd" in names and q != "amplitude":
            bg = table.array("background_psd").data
            df = float(freq[1] - freq[0]) if freq.size > 1 else 1.0
            background = bg if q == "psd" else np.sqrt(bg * df)
        # Bins whose S/N against the background is under the threshold are shaded "not assessable".
        not_assessable = None
        if "assessable" in names and q != "amplitude":
            not_assessable = ~np.asarray(table.array("assessable").data, dtype=bool)
        threshold = None
        fig = spectrum_figure_from_arrays(
            freq,
            table.array(q).data,
            quantity=q,  # type: ignore[arg-type]
            unit=list(result.channel_units),
            channel_names=list(result.channels),
            background=background,
            not_assessable=not_assessable,
            snr_threshold_db=threshold,
            max_points=max_points,
            freq_range_hz=freq_range_hz,
            extra_meta=meta,
        )
    elif result.kind == "waterfall":
        q = quantity or "narrowband_rms"
        if q not in ("psd", "narrowband_rms"):
            raise FigureQueryError(
                "quantity", f"quantity={q!r} must be psd or narrowband_rms for a waterfall figure"
            )
        i = result.channel_index(channel) if channel else 0
        labels = result.table("orders").array("label").data
        orders = {str(label): float(h) for label, h in zip(labels, result.axes["order"].values, strict=True)}
        if order is not None:
            if order not in orders:
                known = ", ".join(orders) or "none"
                raise FigureQueryError(
                    "order", f"order={order!r} is not an order line of this waterfall ({known})"
                )
            fig = order_cut_figure_from_arrays(
                result.axes["speed_rad_s"].values,
                result.axes["freq_hz"].values,
                result.table("waterfall").array("psd").data[i],
                order=orders[order],
                label=order,
                unit=result.channel_units[i],
                channel_name=result.channels[i],
                extra_meta=meta,
            )
            return to_json_dict(fig)
        if speed_index is not None or speed_rpm is not None:
            row = _speed_row(result, speed_index, speed_rpm)
            fig = waterfall_speed_figure_from_arrays(
                result.axes["speed_rad_s"].values,
                result.axes["freq_hz"].values,
                result.table("waterfall").array(q).data[i][row],
                speed_index=row,
                quantity=q,  # type: ignore[arg-type]
                unit=result.channel_units[i],
                channel_name=result.channels[i],
                orders=orders,
                max_points=max_points,
                freq_range_hz=freq_range_hz,
                extra_meta=meta,
            )
            return to_json_dict(fig)
        fig = waterfall_figure_from_arrays(
            result.axes["speed_rad_s"].values,
            result.axes["freq_hz"].values,
            result.table("waterfall").array(q).data[i],
            quantity=q,  # type: ignore[arg-type]
            unit=result.channel_units[i],
            channel_name=result.channels[i],
            orders=orders,
            modes=fitted_modes.modes if fitted_modes is not None else (),
            max_bins=max_points,
            freq_range_hz=freq_range_hz,
            extra_meta=meta,
        )
    elif result.kind == "lines":
        table = result.table("lines")
        column = table.array("channel").data
        series = []
        for ch, unit in zip(result.channels, result.channel_units, strict=True):
            rows = column == ch
            series.append(
                LineSeries(
                    name=ch,
                    freq_hz=table.array("frequency_hz").data[rows],
                    amplitude=table.array("rms").data[rows],
                    unit=unit,
                    labels=tuple(str(v) or None for v in table.array("label").data[rows]),
                )
            )
        fig = stem_figure(series, amplitude_kind="rms", extra_meta=meta)
    elif result.kind == "spectrogram":
        i = result.channel_index(channel) if channel else 0
        fig = spectrogram_figure_from_arrays(
            result.axes["time_s"].values,
            result.axes["freq_hz"].values,
            result.table("spectrogram").array("psd").data[i],
            unit=result.channel_units[i],
            channel_name=result.channels[i],
            max_freq_bins=max_points,
            freq_range_hz=freq_range_hz,
            extra_meta=meta,
        )
    elif result.kind == "statistics":
        if quantity is not None:
            raise FigureQueryError("quantity", "quantity does not apply to a statistics figure (see view)")
        i = result.channel_index(channel) if channel else 0
        fig = _statistics_figure(result, i, view or "series", samples, max_points, meta)
    else:
        raise FigureQueryError(
            "kind",
            f"there is no standard figure for a {result.kind} result (figures: {', '.join(FIGURE_KINDS)})",
        )
    return to_json_dict(fig)


def _speed_row(result: ResultData, speed_index: int | None, speed_rpm: float | None) -> int:
    """The waterfall row asked for: ``speed_index`` itself, or the row nearest ``speed_rpm``."""
    n = result.axes["speed_rad_s"].values.size
    if speed_index is not None and speed_rpm is not None:
        raise FigureQueryError("speed_rpm", "give speed_index or speed_rpm, not both")
    if speed_index is not None:
        if not 0 <= speed_index < n:
            raise FigureQueryError(
                "speed_index",
                f"speed_index={speed_index} must be in 0 … {n - 1} (the waterfall has {n} speeds)",
            )
        return speed_index
    assert speed_rpm is not None
    if not math.isfinite(speed_rpm):
        raise FigureQueryError("speed_rpm", f"speed_rpm={speed_rpm!r} must be finite")
    rpm = result.axes["speed_rad_s"].values * RPM_PER_RAD_S
    return int(np.argmin(np.abs(rpm - speed_rpm)))


def _statistics_figure(
    result: ResultData,
    i: int,
    view: str,
    samples: SeriesLoader | None,
    max_points: int,
    meta: dict[str, Any],
) -> Any:
    if view not in STATISTICS_VIEWS:
        raise FigureQueryError("view", f"view={view!r} must be one of {', '.join(STATISTICS_VIEWS)}")
    params = result.metadata.get("params") or {}
    sigma_form = str(params.get("sigma_form", "time-series"))
    name, unit = result.channels[i], result.channel_units[i]
    if view == "moving":
        if "moving" not in result.tables:
            raise FigureQueryError(
                "view", "this statistics result has no moving-window statistics (moving_window_s was null)"
            )
        moving = (result.metadata.get("resolved") or {}).get("moving") or {}
        table = result.table("moving")
        return moving_statistics_figure_from_arrays(
            result.axes["time_s"].values,
            {a.name: a.data[i] for a in table.arrays},
            unit=unit,
            window_s=float(moving.get("window_s", math.nan)),
            step_s=float(moving.get("step_s", math.nan)),
            sigma_form=sigma_form,
            channel_name=name,
            quantities=("mean", "rms", "zero_to_peak", "peak_to_peak"),
            extra_meta=meta,
        )
    if samples is None:
        raise FigureQueryError("view", "the samples of the analysed recording are not available")
    whole = result.table("whole")
    stat = {a.name: float(a.data[i]) for a in whole.arrays}
    stat["sigma"] = stat["sigma_set"] if sigma_form == "set" else stat["sigma_time"]
    x, fs = samples(name)
    return statistics_figure_from_arrays(
        x,
        fs,
        statistics=stat,
        unit=unit,
        sigma_form=sigma_form,
        time_rate_fraction=float(params.get("time_rate_fraction", 0.997)),
        spike_method=str(params.get("spike_method", "none")),
        channel_name=name,
        max_points=max_points,
        extra_meta=meta,
    )


def statistics_series(
    *, session: Session, blobs: BlobStore, analysis: Analysis, access: ProjectAccess
) -> SeriesLoader:
    """A loader of the samples a statistics analysis was computed from: the recording it names (which the
    caller must be allowed to see, and whose content must be the one analysed), preprocessed with the
    analysis's own plan (:func:`dmhub.analyses.defaults.make_plan`, as the job did)."""
    from dmhub.measurements.dependencies import visible_recording

    from .defaults import make_plan
    from .inputs import load, resolve_recording
    from .schemas import StatisticsParams

    p = StatisticsParams.model_validate(analysis.params)
    gone = ProblemError(
        409,
        "the recording this statistics result was computed from is no longer available; "
        "its numbers and the moving-window view (view=moving) still are",
        errors=[{"loc": ["query", "view"], "msg": "the analysed recording is not available"}],
    )
    if visible_recording(session, p.recording_id, access) is None:
        raise gone
    main = resolve_recording(session, None, p.recording_id, ["query", "view"])
    rec = main.recording
    analysed = {uuid.UUID(str(i["id"])): i["sha256"] for i in analysis.inputs if i.get("kind") == "recording"}
    if analysed.get(rec.id) != rec.sha256:
        raise gone
    plan = make_plan(
        p,
        main.equipment.kind,
        main.equipment.method,
        rec.fs_hz,
        rec.n_samples,
        max_memory_bytes=None,
        spectral=False,
        preprocessing_defaults=False,
    )

    def loader(channel: str) -> tuple[NDArray[np.float64], float]:
        return load(blobs, rec, [channel], rec.fs_hz, plan.pre)[0], rec.fs_hz

    return loader
