"""The plotly figure of an analysis result (``GET …/analyses/{id}/figure``), built with the standard figure
builders of :mod:`dmhub.figures` from the stored arrays: spectrum (with background and the bins that are not
assessable), waterfall (with order lines), line stems, spectrogram."""

from __future__ import annotations

from typing import Any

import numpy as np

from dmhub.figures import (
    LineSeries,
    spectrogram_figure_from_arrays,
    spectrum_figure_from_arrays,
    stem_figure,
    to_json_dict,
    waterfall_figure_from_arrays,
)

from .results import ResultData

FIGURE_KINDS = ("spectrum", "waterfall", "lines", "spectrogram")


def figure_for(
    result: ResultData,
    *,
    analysis_id: str,
    quantity: str | None,
    channel: str | None,
    max_points: int,
    freq_range_hz: tuple[float, float] | None = None,
) -> dict[str, Any]:
    """Raises ``ValueError`` (answered 422) for a kind without a figure or a quantity it does not have."""
    meta = {"analysis_id": analysis_id, "analysis_kind": result.kind}
    if result.kind == "spectrum":
        table = result.table("spectrum")
        q = quantity or "psd"
        if q not in ("psd", "narrowband_rms", "amplitude"):
            raise ValueError(f"quantity={q!r} must be psd, narrowband_rms or amplitude for a spectrum figure")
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
            raise ValueError(f"quantity={q!r} must be psd or narrowband_rms for a waterfall figure")
        i = result.channel_index(channel) if channel else 0
        labels = result.table("orders").array("label").data
        orders = {str(label): float(h) for label, h in zip(labels, result.axes["order"].values, strict=True)}
        fig = waterfall_figure_from_arrays(
            result.axes["speed_rad_s"].values,
            result.axes["freq_hz"].values,
            result.table("waterfall").array(q).data[i],
            quantity=q,  # type: ignore[arg-type]
            unit=result.channel_units[i],
            channel_name=result.channels[i],
            orders=orders,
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
    else:
        raise ValueError(
            f"there is no standard figure for a {result.kind} result (figures: {', '.join(FIGURE_KINDS)})"
        )
    return to_json_dict(fig)
