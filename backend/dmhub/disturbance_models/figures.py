"""The figures of an evaluated model version: ``…/versions/{version_id}/figure``, the standard spectrum
figure (one row per axis) for binned quantities or the stem plot for lines (:mod:`dmhub.figures`), with the
envelopes of a requirement set drawn when they bound the same quantity; ``…/time-series/figure``, the
standard time-series figure of the evaluated series; ``…/speed-figure``, the stored spectra of a speed
spectrum (one per measured speed) as the standard waterfall heatmap (frequency across, speed up)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np

from dmhub.disturbance_models.schemas import SpectrumEvaluation, TimeSeriesEvaluation
from dmhub.figures import (
    EnvelopeLine,
    LineSeries,
    decimate_series,
    spectrum_figure_from_arrays,
    stem_figure,
    to_json_dict,
    waterfall_figure_from_arrays,
)
from dmhub.figures.timeseries import timeseries_figure_from_series
from dmhub.science.envelope import EnvelopeLine as ScienceLine
from dmhub.science.representations import SpeedSpectrum

_DASHES = ("solid", "dot", "dash", "longdash")


def envelopes_of(
    lines: Sequence[Mapping[str, Any]], axes: Sequence[str], quantity: str
) -> list[EnvelopeLine]:
    """The requirement lines to draw: each line's envelope of every plotted axis that bounds ``quantity``
    (an envelope of another quantity would be drawn in the wrong unit, so it is left out)."""
    out = []
    for i, data in enumerate(lines):
        line = ScienceLine.from_dict(data)
        for env in line.axes:
            if env.axis in axes and env.quantity.kind == quantity:
                freq, limit = env.vertices()
                out.append(
                    EnvelopeLine(
                        label=line.name,
                        freq_hz=freq,
                        limit=limit,
                        dash=_DASHES[i % len(_DASHES)],  # type: ignore[arg-type]
                        applies_to=(env.axis,),
                    )
                )
    return out


def version_figure(
    evaluation: SpectrumEvaluation, *, title: str, envelopes: Sequence[EnvelopeLine], max_points: int
) -> dict[str, Any]:
    axes = evaluation.axes
    meta = {
        "version_id": str(evaluation.version_id),
        "quantity": evaluation.quantity,
        "speed_rpm": evaluation.speed_rpm,
    }
    if evaluation.quantity in ("line_0p", "line_rms"):
        series = [
            LineSeries(
                name=a.axis,
                freq_hz=np.asarray(a.freq_hz, dtype=np.float64),
                amplitude=np.asarray([np.nan if v is None else v for v in a.value], dtype=np.float64),
                unit=a.unit,
                labels=tuple(a.labels) if a.labels else None,
            )
            for a in axes
        ]
        fig = stem_figure(
            series,
            amplitude_kind="0-p" if evaluation.quantity == "line_0p" else "rms",
            title=title,
            extra_meta=meta,
        )
        return to_json_dict(fig)
    freq = np.asarray(axes[0].freq_hz, dtype=np.float64)
    values = np.asarray([[np.nan if v is None else v for v in a.value] for a in axes], dtype=np.float64)
    fig = spectrum_figure_from_arrays(
        freq,
        values,
        quantity="psd" if evaluation.quantity == "psd" else "narrowband_rms",
        unit=[a.unit for a in axes],
        channel_names=[a.axis for a in axes],
        envelopes=envelopes,
        max_points=max_points,
        title=title,
        extra_meta=meta,
    )
    return to_json_dict(fig)


def time_series_figure(
    evaluation: TimeSeriesEvaluation, *, title: str, max_points: int, extra_meta: Mapping[str, Any]
) -> dict[str, Any]:
    """One row per unit (forces in N together, torques in N m together), time [s] below, each axis
    decimated to a min/max envelope of at most ``max_points`` points on its own clock (a measured waveform
    keeps its ``t0_s``); ``layout.meta.axes`` carries what ``…/time-series`` reports per axis."""
    axes = evaluation.axes
    series = [decimate_series(a.data, a.fs_hz, t0_s=a.t0_s, max_points=max_points) for a in axes]
    fig = timeseries_figure_from_series(
        series,
        fs=evaluation.fs_hz,
        n_samples=max(a.n_samples for a in axes),
        t0_s=axes[0].t0_s,
        units=[a.unit for a in axes],
        channel_names=[a.axis for a in axes],
        arrangement="units",
        title=title,
        extra_meta={
            **extra_meta,
            "duration_s": evaluation.duration_s,
            "axes": [
                a.model_dump(include={"axis", "unit", "t0_s", "n_samples", "phase_source", "phase_seed"})
                for a in axes
            ],
        },
    )
    return to_json_dict(fig)


def speed_spectrum_figure(
    rep: SpeedSpectrum,
    *,
    title: str,
    colour_scale: Literal["db", "linear"],
    max_bins: int,
    extra_meta: Mapping[str, Any],
) -> dict[str, Any]:
    """The rows of a speed spectrum as they are stored (no interpolation): a waterfall heatmap
    (:func:`dmhub.figures.waterfall_figure_from_arrays`) of the model's quantity — PSD or narrowband RMS
    — against frequency [Hz] and speed [rpm], decimated to at most ``max_bins`` frequency columns
    (per-column maxima, so no peak is lost). ``layout.meta`` adds the form, Δf and each row's source."""
    fig = waterfall_figure_from_arrays(
        np.asarray(rep.speeds_rad_s, dtype=np.float64),
        np.asarray(rep.freq_hz, dtype=np.float64),
        np.asarray(rep.values, dtype=np.float64),
        quantity=rep.form,
        unit=rep.unit,
        channel_name=rep.axis,
        colour_scale=colour_scale,
        speed_unit="rpm",
        max_bins=max_bins,
        title=title,
        extra_meta={
            **extra_meta,
            "kind": rep.kind,
            "form": rep.form,
            "delta_f_hz": rep.delta_f_hz,
            "sources": list(rep.sources),
        },
    )
    return to_json_dict(fig)


def no_speed_spectrum_figure(
    *, title: str, axes: Sequence[str], extra_meta: Mapping[str, Any]
) -> dict[str, Any]:
    """What ``…/speed-figure`` draws for a version without a speed spectrum: no trace, a note saying so
    (a figure route answers with a figure; asking for a named axis that is not one is a 422)."""
    import plotly.graph_objects as go

    fig = go.Figure()
    fig.update_layout(
        title={"text": title},
        xaxis={"visible": False},
        yaxis={"visible": False},
        annotations=[
            {
                "text": f"this version has no speed spectrum (axes: {', '.join(axes)})",
                "showarrow": False,
                "xref": "paper",
                "yref": "paper",
                "x": 0.5,
                "y": 0.5,
            }
        ],
        meta={**extra_meta, "kind": None},
    )
    return to_json_dict(fig)
