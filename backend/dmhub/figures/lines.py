"""Stem plots of line tables (line-spectrum models, §6.3.1.2(1), DOMAIN §3 "bar/stem plot").

Each line is a vertical stem from the axis floor to its amplitude, with a marker at the tip whose hover
(and, for at most ``max_text_labels`` lines, text) gives the label (``1N``, ``BPFO`` …), frequency and
amplitude. The amplitude is stated on the axis: ``Amplitude [N rms]``, ``[N 0-p]`` or ``[N 3σ]`` — what
A means must be explicit in a line model.

Traces per channel: ``meta["role"] = "stem"`` (the stems, one trace with ``None`` breaks) and
``"stem-tip"`` (markers, hover and labels).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import NDArray

from dmhub.figures.style import (
    axis_name,
    axis_ref,
    axis_title,
    channel_colour,
    finish_layout,
    peak_unit,
    rms_unit,
    rows_figure,
)
from dmhub.science.lines import LineExtraction, LineTable

FloatArray = NDArray[np.float64]
AmplitudeKind = Literal["rms", "0-p", "3-sigma"]


def amplitude_unit(kind: str, unit: str) -> str:
    """``"N rms"``, ``"N 0-p"``, ``"N 3σ"``."""
    if kind == "rms":
        return rms_unit(unit)
    if kind == "0-p":
        return peak_unit(unit)
    if kind == "3-sigma":
        return f"{unit.strip()} 3σ".strip()
    raise ValueError(f"amplitude={kind!r} must be 'rms', '0-p' or '3-sigma'")


def _stem_floor(amplitudes: FloatArray, y_log: bool) -> float:
    if not y_log:
        return 0.0
    positive = amplitudes[np.isfinite(amplitudes) & (amplitudes > 0)]
    if positive.size == 0:
        return 1e-12
    # round-off "zeros" (a vanishing harmonic at 1e-16) must not stretch the axis over 15 decades
    positive = positive[positive >= 1e-9 * positive.max()]
    return float(10.0 ** math.floor(math.log10(float(positive.min())) - 1.0))


def add_stems(
    fig: go.Figure,
    freq_hz: FloatArray,
    amplitude: FloatArray,
    *,
    labels: Sequence[str | None],
    name: str,
    unit: str,
    colour: str,
    floor: float,
    row: int | None,
    max_text_labels: int,
) -> None:
    n = freq_hz.size
    xs = np.full(3 * n, np.nan)
    ys = np.full(3 * n, np.nan)
    xs[0::3] = freq_hz
    xs[1::3] = freq_hz
    ys[0::3] = floor
    ys[1::3] = amplitude
    text = [lab or "" for lab in labels]
    show_text = n <= max_text_labels
    kwargs = {"row": row, "col": 1} if row is not None else {}
    fig.add_trace(
        go.Scatter(
            x=xs,
            y=ys,
            mode="lines",
            name=name,
            legendgroup=f"channel:{name}",
            line={"color": colour, "width": 2},
            hoverinfo="skip",
            meta={"role": "stem", "channel": name, "unit": unit, "n_lines": n},
        ),
        **kwargs,
    )
    fig.add_trace(
        go.Scatter(
            x=freq_hz,
            y=amplitude,
            mode="markers+text" if show_text else "markers",
            text=text,
            textposition="top center",
            cliponaxis=False,
            name=f"{name} lines",
            legendgroup=f"channel:{name}",
            showlegend=False,
            marker={"color": colour, "size": 7},
            customdata=text,
            hovertemplate=f"%{{customdata}}<br>%{{x:.5g}} Hz<br>%{{y:.4g}} {unit}<extra>{name}</extra>",
            meta={"role": "stem-tip", "channel": name, "unit": unit, "labels": text},
        ),
        **kwargs,
    )


@dataclass(frozen=True)
class LineSeries:
    """The lines of one channel: frequencies [Hz], amplitudes [``unit``, of the figure's kind], labels."""

    name: str
    freq_hz: FloatArray
    amplitude: FloatArray
    unit: str
    labels: tuple[str | None, ...] | None = None

    def __post_init__(self) -> None:
        freq = np.asarray(self.freq_hz, dtype=np.float64).ravel()
        amp = np.asarray(self.amplitude, dtype=np.float64).ravel()
        if freq.size != amp.size:
            raise ValueError(f"line series {self.name!r}: {freq.size} frequencies but {amp.size} amplitudes")
        labels = tuple(self.labels) if self.labels is not None else (None,) * freq.size
        if len(labels) != freq.size:
            raise ValueError(f"line series {self.name!r}: {len(labels)} labels for {freq.size} lines")
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "labels", labels)


def stem_figure(
    series: LineSeries | Sequence[LineSeries],
    *,
    amplitude_kind: AmplitudeKind = "rms",
    x_log: bool = False,
    y_log: bool = True,
    max_text_labels: int = 30,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Stem plot of one or several line lists (one row per channel).

    Parameters
    ----------
    series : LineSeries or sequence of LineSeries
        One per channel (row).
    amplitude_kind : {"rms", "0-p", "3-sigma"}
        What the amplitudes are (stated on the axis: ``Amplitude [N rms]``).
    x_log, y_log : bool
        Axis types (default linear frequency, log amplitude; on a log axis the stems start one decade
        below the smallest line).
    max_text_labels : int
        Labels are drawn as text for a channel with at most this many lines (always in the hover).
    """
    channels = [series] if isinstance(series, LineSeries) else list(series)
    if not channels:
        raise ValueError("series must hold at least one LineSeries")
    n_ch = len(channels)
    display = [amplitude_unit(amplitude_kind, c.unit) for c in channels]
    names = [c.name for c in channels]
    fig = rows_figure(n_ch, subplot_titles=names if n_ch > 1 else None)
    for i, ch in enumerate(channels):
        add_stems(
            fig,
            ch.freq_hz,
            ch.amplitude,
            labels=ch.labels or (),
            name=ch.name,
            unit=display[i],
            colour=channel_colour(i),
            floor=_stem_floor(ch.amplitude, y_log),
            row=i + 1 if n_ch > 1 else None,
            max_text_labels=max_text_labels,
        )
        if ch.freq_hz.size == 0:
            fig.add_annotation(
                text="no lines",
                xref=f"{axis_ref('x', i + 1)} domain",
                yref=f"{axis_ref('y', i + 1)} domain",
                x=0.5,
                y=0.5,
                showarrow=False,
                font={"color": "#777777"},
                name=f"empty:{ch.name}",
            )
        fig.update_layout(
            {
                axis_name("x", i + 1): {
                    "type": "log" if x_log else "linear",
                    "title": {"text": axis_title("Frequency", "Hz") if i == n_ch - 1 else ""},
                },
                axis_name("y", i + 1): {
                    "type": "log" if y_log else "linear",
                    "title": {"text": axis_title("Amplitude", display[i])},
                },
            }
        )
    meta: dict[str, Any] = {
        "amplitude": amplitude_kind,
        "units": {"x": "Hz", "y": display},
        "channels": names,
        "x_log": x_log,
        "y_log": y_log,
        "n_lines": [int(c.freq_hz.size) for c in channels],
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="line-stems",
        title=title or f"Line spectrum ({amplitude_kind})",
        meta=meta,
        width=width,
        height=height,
        n_rows=n_ch,
    )


def line_table_figure(
    lines: LineExtraction | LineTable | Sequence[LineTable],
    *,
    amplitude: Literal["rms", "0-p"] = "rms",
    unit: str | None = None,
    channel_names: Sequence[str] | None = None,
    x_log: bool = False,
    y_log: bool = True,
    max_text_labels: int = 30,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
) -> go.Figure:
    """Stem plot of extracted line tables (:func:`dmhub.science.lines.extract_lines`).

    ``amplitude="rms"`` plots ``sqrt(Σ PSD·Δf)`` over each line's bins [unit rms], ``"0-p"`` the
    equivalent sine amplitude ``√2·rms`` [unit 0-p]. Labels from :func:`label_lines` are shown; an
    unlabelled line reads ``"?"`` in the hover.
    """
    if amplitude not in ("rms", "0-p"):
        raise ValueError(f"amplitude={amplitude!r} must be 'rms' or '0-p'")
    if isinstance(lines, LineExtraction):
        tables = list(lines.tables)
        unit_ = unit if unit is not None else lines.unit
    else:
        tables = [lines] if isinstance(lines, LineTable) else list(lines)
        unit_ = unit if unit is not None else ""
    names = (
        list(channel_names)
        if channel_names is not None
        else [",".join(str(i) for i in t.channel) if t.channel else "signal" for t in tables]
    )
    if len(names) != len(tables):
        raise ValueError(f"channel_names has {len(names)} names for {len(tables)} line tables")
    series = [
        LineSeries(
            name=name,
            freq_hz=t.frequency_hz,
            amplitude=t.rms if amplitude == "rms" else t.amplitude_0p,
            unit=unit_,
            labels=tuple(line.label or "?" for line in t.lines),
        )
        for name, t in zip(names, tables, strict=True)
    ]
    return stem_figure(
        series,
        amplitude_kind=amplitude,
        x_log=x_log,
        y_log=y_log,
        max_text_labels=max_text_labels,
        title=title,
        width=width,
        height=height,
    )
