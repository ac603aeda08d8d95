"""Overlay of two versions of a disturbance model, axis by axis (the review diff, issue 9).

One row per axis (the union of both versions' axes). The older version ("from") is drawn in grey, the
newer ("to") in the axis colour: line tables as stems (:func:`dmhub.figures.lines.add_stems`), continuous
spectra as narrowband RMS per bin, dashed for the older version, decimated with per-bucket maxima
(:func:`dmhub.figures.decimate.decimate_spectrum`). Both are in ``unit rms`` — a line's narrowband RMS in
its bin is its rms amplitude — so a line table and a continuous spectrum compare on one axis.

Axes: log amplitude; log frequency when a continuous spectrum is drawn (as the spectrum figures), linear
for lines only (as the stem plots). ``layout.meta`` is ``{"kind": "version-diff", "units": {"x": "Hz",
"y": [per row]}, "channels", "status", "from", "to", …}``; every trace's ``meta`` has ``role`` (``stem``,
``stem-tip``, ``spectrum``), ``channel`` and ``version`` (``from`` / ``to``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

from dmhub.figures.decimate import decimate_spectrum, points_meta
from dmhub.figures.lines import _stem_floor, add_stems
from dmhub.figures.style import (
    BACKGROUND_COLOUR,
    axis_name,
    axis_title,
    channel_colour,
    finish_layout,
    rms_unit,
    rows_figure,
)

FloatArray = NDArray[np.float64]
Basis = Literal["lines", "bins"]
Side = Literal["from", "to"]


@dataclass(frozen=True)
class VersionAxis:
    """One axis of one version, evaluated for the overlay.

    ``basis="lines"``: line frequencies [Hz] and rms amplitudes [``unit`` rms]; ``"bins"``: a grid [Hz]
    and the narrowband RMS per bin [``unit`` rms]. ``unit`` is the signal's (``"N"``, ``"N m"``)."""

    basis: Basis
    freq_hz: FloatArray
    value: FloatArray
    unit: str
    labels: tuple[str | None, ...] | None = None

    def __post_init__(self) -> None:
        if self.basis not in ("lines", "bins"):
            raise ValueError(f"basis={self.basis!r} must be 'lines' or 'bins'")
        freq = np.asarray(self.freq_hz, dtype=np.float64).ravel()
        value = np.asarray(self.value, dtype=np.float64).ravel()
        if freq.size != value.size:
            raise ValueError(f"{freq.size} frequencies but {value.size} values")
        if self.labels is not None and len(self.labels) != freq.size:
            raise ValueError(f"{len(self.labels)} labels for {freq.size} lines")
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "value", value)


@dataclass(frozen=True)
class AxisPair:
    """An axis in both versions (``old`` None: added in the newer one; ``new`` None: removed)."""

    axis: str
    old: VersionAxis | None
    new: VersionAxis | None

    def __post_init__(self) -> None:
        if self.old is None and self.new is None:
            raise ValueError(f"axis {self.axis!r} is in neither version")


def as_version_axis(
    basis: Basis,
    freq_hz: ArrayLike,
    value: ArrayLike,
    unit: str,
    labels: Sequence[str | None] | None = None,
) -> VersionAxis:
    return VersionAxis(
        basis=basis,
        freq_hz=np.asarray(freq_hz, dtype=np.float64),
        value=np.asarray(value, dtype=np.float64),
        unit=unit,
        labels=tuple(labels) if labels else None,
    )


def _status(pair: AxisPair) -> str:
    if pair.old is None:
        return "added"
    if pair.new is None:
        return "removed"
    return "both"


def _y_label(bases: set[Basis]) -> str:
    if bases == {"lines"}:
        return "Amplitude"
    if bases == {"bins"}:
        return "Narrowband RMS"
    return "Narrowband RMS / line amplitude"


def _finite(values: Sequence[FloatArray]) -> FloatArray:
    if not values:
        return np.zeros(0)
    return np.concatenate([v[np.isfinite(v)] for v in values])


def version_diff_figure(
    axes: Sequence[AxisPair],
    *,
    from_name: str = "from",
    to_name: str = "to",
    x_log: bool | None = None,
    y_log: bool = True,
    max_points: int = 2000,
    max_text_labels: int = 30,
    delta_f_hz: float | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Overlay of two versions, one row per axis.

    Parameters
    ----------
    axes : sequence of AxisPair
        Each axis in the older (``old``) and newer (``new``) version, in the order of the rows.
    from_name, to_name : str
        Legend names of the versions (``"v1"``, ``"v2"``).
    x_log : bool, optional
        Log frequency axis; default: log when a continuous spectrum is drawn, linear for lines only.
    y_log : bool
        Log amplitude axis (default; on it the stems start one decade below the smallest line of the row).
    max_points : int
        Points per spectrum trace after decimation (per-bucket maxima).
    delta_f_hz : float, optional
        Bin width of the narrowband RMS [Hz], recorded in ``layout.meta``.
    """
    pairs = list(axes)
    if not pairs:
        raise ValueError("axes must hold at least one AxisPair")
    drawn = [v for p in pairs for v in (p.old, p.new) if v is not None]
    use_x_log = any(v.basis == "bins" for v in drawn) if x_log is None else x_log
    scale: Literal["log", "linear"] = "log" if use_x_log else "linear"
    n_rows = len(pairs)
    statuses = [_status(p) for p in pairs]
    subplot_titles = [
        p.axis
        if s == "both"
        else f"{p.axis} ({'only in ' + to_name if s == 'added' else 'only in ' + from_name})"
        for p, s in zip(pairs, statuses, strict=True)
    ]
    fig = rows_figure(n_rows, subplot_titles=subplot_titles if n_rows > 1 or statuses[0] != "both" else None)
    display_units: list[str] = []
    for i, pair in enumerate(pairs):
        row = i + 1 if n_rows > 1 else None
        present = [v for v in (pair.old, pair.new) if v is not None]
        unit = rms_unit((pair.new or pair.old).unit)  # type: ignore[union-attr]
        display_units.append(unit)
        floor = _stem_floor(_finite([v.value for v in present]), y_log)
        for side, data in (("from", pair.old), ("to", pair.new)):
            if data is None:
                continue
            name = f"{from_name if side == 'from' else to_name} {pair.axis}"
            colour = BACKGROUND_COLOUR if side == "from" else channel_colour(i)
            trace_meta = {"channel": pair.axis, "version": side, "unit": rms_unit(data.unit)}
            if data.basis == "lines":
                add_stems(
                    fig,
                    data.freq_hz,
                    data.value,
                    labels=data.labels or (None,) * data.freq_hz.size,
                    name=name,
                    unit=rms_unit(data.unit),
                    colour=colour,
                    floor=floor,
                    row=row,
                    max_text_labels=max_text_labels,
                )
                fig.data[-2].meta = {**fig.data[-2].meta, **trace_meta}
                fig.data[-1].meta = {**fig.data[-1].meta, **trace_meta}
                continue
            d = decimate_spectrum(data.freq_hz, data.value, max_points=max_points, scale=scale)
            trace = go.Scatter(
                x=d.freq_hz,
                y=d.value,
                mode="lines",
                name=name,
                legendgroup=f"{side}:{pair.axis}",
                line={"color": colour, "width": 1.4, "dash": "dash" if side == "from" else "solid"},
                hovertemplate=f"%{{x:.5g}} Hz<br>%{{y:.4g}} {trace_meta['unit']}<extra>{name}</extra>",
                meta={
                    "role": "spectrum",
                    **trace_meta,
                    "decimated": d.decimated,
                    "n_input": d.n_input,
                    "points": points_meta(d.freq_hz.size, d.n_input),
                },
            )
            if row is None:
                fig.add_trace(trace)
            else:
                fig.add_trace(trace, row=row, col=1)
        bases = {v.basis for v in present}
        fig.update_layout(
            {
                axis_name("x", i + 1): {
                    "type": "log" if use_x_log else "linear",
                    "title": {"text": axis_title("Frequency", "Hz") if i == n_rows - 1 else ""},
                },
                axis_name("y", i + 1): {
                    "type": "log" if y_log else "linear",
                    "title": {"text": axis_title(_y_label(bases), unit)},
                },
            }
        )
    meta: dict[str, Any] = {
        "units": {"x": "Hz", "y": display_units},
        "channels": [p.axis for p in pairs],
        "status": statuses,
        "from": from_name,
        "to": to_name,
        "x_log": use_x_log,
        "y_log": y_log,
        "max_points": max_points,
        "delta_f_hz": delta_f_hz,
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="version-diff",
        title=title or f"{from_name} → {to_name}",
        meta=meta,
        width=width,
        height=height,
        n_rows=n_rows,
    )
