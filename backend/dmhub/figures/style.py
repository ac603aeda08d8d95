"""Shared look of every figure: colours, verdict colours, unit strings on axes, the layout skeleton.

One small template is embedded in each figure (plotly's default template adds ~7 kB of settings for
trace types these figures never use), so the browser, notebooks and the SVG export all draw the same
thing and nothing depends on ``plotly.io.templates.default``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Any, Final, Literal

import plotly.graph_objects as go  # type: ignore[import-untyped]
from plotly.subplots import make_subplots  # type: ignore[import-untyped]

Verdict = Literal["pass", "fail", "not_assessable"]
VERDICTS: Final[tuple[str, ...]] = ("pass", "fail", "not_assessable")

#: Verdict colours: pass green, fail red, not assessable grey (ARCHITECTURE convention 10).
VERDICT_COLOURS: Final[Mapping[str, str]] = {
    "pass": "#2ca02c",
    "fail": "#d62728",
    "not_assessable": "#8c8c8c",
}
#: Translucent fills for verdict ranges (exceeding bands, not-assessable bins).
VERDICT_FILLS: Final[Mapping[str, str]] = {
    "pass": "rgba(44,160,44,0.12)",
    "fail": "rgba(214,39,40,0.15)",
    "not_assessable": "rgba(140,140,140,0.22)",
}
VERDICT_TEXT: Final[Mapping[str, str]] = {"pass": "PASS", "fail": "FAIL", "not_assessable": "N/A"}

#: Channel colours, chosen to stay clear of the verdict green and red (Okabe–Ito / Tol based).
CHANNEL_COLOURS: Final[tuple[str, ...]] = (
    "#0072B2",
    "#E69F00",
    "#CC79A7",
    "#56B4E9",
    "#332288",
    "#882255",
    "#44AA99",
    "#999933",
)
BACKGROUND_COLOUR: Final[str] = "#7f7f7f"
ENVELOPE_COLOUR: Final[str] = "#000000"
#: Order lines: each colour reads on the white legend (WCAG contrast ratio >= 3 against #fff, tested), and
#: over the heatmap each line and label is drawn on a white outline (:data:`ORDER_LINE_OUTLINE`).
ORDER_LINE_COLOURS: Final[tuple[str, ...]] = (
    "#D55E00",
    "#0072B2",
    "#AA3377",
    "#009E73",
    "#B8860B",
    "#8E44AD",
    "#00838F",
    "#CC79A7",
)
ORDER_LINE_OUTLINE: Final[str] = "rgba(255,255,255,0.85)"
#: CSS text-shadow of an order line's label, so it reads over a dark or a light cell (plotly.js >= 2.31).
ORDER_LABEL_SHADOW: Final[str] = "1px 1px 0 #fff, -1px -1px 0 #fff, 1px -1px 0 #fff, -1px 1px 0 #fff"
HEATMAP_COLOURSCALE: Final[str] = "Viridis"

DEFAULT_WIDTH: Final[int] = 900
DEFAULT_HEIGHT: Final[int] = 480
ROW_HEIGHT: Final[int] = 230
FONT_FAMILY: Final[str] = "Arial, Helvetica, sans-serif"

DashName = Literal["solid", "dot", "dash", "longdash", "dashdot", "longdashdot"]

_AXIS_STYLE: Final[dict[str, Any]] = {
    "showline": True,
    "linecolor": "#444444",
    "mirror": True,
    "ticks": "outside",
    "gridcolor": "#e5e5e5",
    "zeroline": False,
    "automargin": True,
    "exponentformat": "power",
}

TEMPLATE: Final[go.layout.Template] = go.layout.Template(
    layout={
        "font": {"family": FONT_FAMILY, "size": 12, "color": "#222222"},
        "colorway": list(CHANNEL_COLOURS),
        "paper_bgcolor": "white",
        "plot_bgcolor": "white",
        "hovermode": "closest",
        "xaxis": _AXIS_STYLE,
        "yaxis": _AXIS_STYLE,
        "legend": {"bgcolor": "rgba(255,255,255,0.8)"},
        "title": {"x": 0.02, "xanchor": "left"},
    }
)

_SIMPLE_UNIT = re.compile(r"[A-Za-zµμΩ°%]+")


def channel_colour(index: int) -> str:
    return CHANNEL_COLOURS[index % len(CHANNEL_COLOURS)]


def squared_unit(unit: str) -> str:
    """``"N"`` → ``"N²"``, ``"N m"`` → ``"(N m)²"``; ``""`` (dimensionless) stays ``""``."""
    unit = unit.strip()
    if not unit:
        return ""
    if _SIMPLE_UNIT.fullmatch(unit):
        return unit + "²"
    return f"({unit})²"


def psd_unit(unit: str) -> str:
    """Unit of a one-sided PSD of a quantity in ``unit``: ``"N²/Hz"``, ``"(N m)²/Hz"``, ``"1/Hz"``."""
    sq = squared_unit(unit)
    return f"{sq}/Hz" if sq else "1/Hz"


def rms_unit(unit: str) -> str:
    """``"N"`` → ``"N rms"`` (the manual's narrowband power unit)."""
    unit = unit.strip()
    return f"{unit} rms" if unit else "rms"


def peak_unit(unit: str) -> str:
    """``"N"`` → ``"N 0-p"``."""
    unit = unit.strip()
    return f"{unit} 0-p" if unit else "0-p"


def db_unit(unit: str) -> str:
    """Unit of a level in dB against 1 of ``unit``: ``"dB re 1 N²/Hz"``, ``"dB re 1 N rms"``."""
    return f"dB re 1 {unit}" if unit else "dB"


def axis_title(quantity: str, unit: str) -> str:
    """``"Frequency [Hz]"``; a dimensionless quantity gets ``[1]`` so every axis states its unit."""
    return f"{quantity} [{unit.strip() or '1'}]"


def axis_name(kind: Literal["x", "y"], index: int) -> str:
    """Layout key of the ``index``-th (1-based) x or y axis: ``xaxis``, ``xaxis2`` …"""
    return f"{kind}axis" if index == 1 else f"{kind}axis{index}"


def axis_ref(kind: Literal["x", "y"], index: int) -> str:
    """Trace / shape reference of the ``index``-th axis: ``x``, ``x2`` …"""
    return kind if index == 1 else f"{kind}{index}"


def rows_figure(
    n_rows: int,
    *,
    shared_xaxes: bool = True,
    subplot_titles: Sequence[str] | None = None,
    n_cols: int = 1,
    shared_yaxes: bool = False,
) -> go.Figure:
    """An empty figure with ``n_rows × n_cols`` subplots (a plain figure for a single one)."""
    if n_rows == 1 and n_cols == 1:
        fig = go.Figure()
        if subplot_titles:
            fig.add_annotation(
                text=subplot_titles[0],
                x=0.5,
                y=1.0,
                xref="paper",
                yref="paper",
                xanchor="center",
                yanchor="bottom",
                showarrow=False,
                font={"size": 13},
            )
        return fig
    spacing = min(0.08, 0.3 / max(n_rows - 1, 1))
    return make_subplots(
        rows=n_rows,
        cols=n_cols,
        shared_xaxes=shared_xaxes,
        shared_yaxes=shared_yaxes,
        vertical_spacing=spacing,
        horizontal_spacing=0.08 if n_cols > 1 else 0.02,
        subplot_titles=list(subplot_titles) if subplot_titles else None,
    )


def default_height(n_rows: int) -> int:
    return DEFAULT_HEIGHT if n_rows <= 1 else min(ROW_HEIGHT * n_rows + 120, 1600)


def finish_layout(
    fig: go.Figure,
    *,
    kind: str,
    title: str,
    meta: Mapping[str, Any],
    width: int | None,
    height: int | None,
    n_rows: int = 1,
    showlegend: bool = True,
) -> go.Figure:
    """Title, size, template and ``layout.meta = {"kind": kind, **meta}`` (read by tests and the UI)."""
    fig.update_layout(
        template=TEMPLATE,
        title={"text": title},
        width=int(width) if width is not None else DEFAULT_WIDTH,
        height=int(height) if height is not None else default_height(n_rows),
        margin={"l": 80, "r": 30, "t": 70, "b": 60},
        showlegend=showlegend,
        meta={"kind": kind, **dict(meta)},
    )
    return fig


# The plotly.js config wherever a figure is drawn in a browser outside the web interface (the standalone
# description document); the web interface's own is frontend/src/plots/config.ts, with the same values.
# Nothing may leave this server: plotly.js 4 offers "Share chart…" (upload to Plotly Cloud) by default.
PLOTLY_CLOUD_BUTTONS = ("sendChartToCloud", "sendDataToCloud", "editInChartStudio")
PLOTLY_CONFIG: dict[str, Any] = {
    "responsive": True,
    "displaylogo": False,
    "showLink": False,
    "showSendToCloud": False,
    "showEditInChartStudio": False,
    "plotlyServerURL": "",
    "topojsonURL": "/assets/no-topojson/",
    "modeBarButtonsToRemove": [*PLOTLY_CLOUD_BUTTONS, "select2d", "lasso2d"],
}
