"""Compliance of a measured spectrum, a line table or a model with a requirement envelope (DOMAIN §7).

Per axis, for one envelope line (:class:`~dmhub.science.envelope.AxisEnvelope`):

* only bins / lines **inside the envelope's band** are judged (the envelope is NaN elsewhere; verdict
  ``"outside"``);
* a judged point is ``"not_assessable"`` when it is not above the background by the S/N threshold
  (the ``assessable`` mask of :func:`dmhub.science.background.compare_with_background`, via
  :func:`assessable_mask` / :func:`assessable_at_lines`) or when its value is undefined (NaN); it is
  **never** counted as a pass, whatever its value;
* otherwise ``"pass"`` when ``value ≤ limit`` (a requirement "以下", at most), ``"fail"`` when above;
* margin ``20·log10(limit/value)`` dB for amplitude quantities (rms, 0-p) and ``10·log10(limit/value)``
  for a PSD (a power ratio, so that the same physical excess reads the same number of dB); ``+inf`` for a
  value of 0;
* the axis verdict is ``"fail"`` if any assessable point fails, else ``"pass"`` if any passes, else
  ``"not_assessable"`` (all judged points below the background, or none in band); the worst margin and its
  frequency are over the assessable judged points; the exceeding frequency ranges merge contiguous failing
  bins (each failing line is its own range).

Quantities must match: kind, unit and (narrowband RMS) Δf. A PSD against an rms envelope, a 0-p line
against an rms envelope, or a narrowband RMS of another Δf is refused with a ``ValueError`` naming both
quantities — unless ``convert=True`` and the conversion is defined
(:func:`~dmhub.science.representations.convert_spectrum`, ``convert_lines``: ``sqrt(PSD·Δf)`` on the
PSD's own bin width, 0-p ↔ rms by √2), in which case it is recorded in ``conversions``.

:func:`compare_with_model` compares a flight-model measurement with the model in the same quantity
(bins on one grid or lines matched by frequency): measured above the model is flagged, with the margin
``20·log10(model/measured)`` (10·log10 for a PSD); a measured line the model lacks is flagged with
margin −inf.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Final, Literal, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.envelope import AxisEnvelope, EnvelopeLine
from dmhub.science.representations import (
    EvaluatedLines,
    EvaluatedSpectrum,
    Representation,
    SpectralQuantity,
    convert_lines,
    convert_spectrum,
)
from dmhub.science.variation import match_lines

FloatArray = NDArray[np.float64]

VERDICT_OUTSIDE: Final[int] = 0
VERDICT_PASS: Final[int] = 1
VERDICT_FAIL: Final[int] = 2
VERDICT_NOT_ASSESSABLE: Final[int] = 3
#: Name of each verdict code (index = code).
VERDICT_NAMES: Final[tuple[str, ...]] = ("outside", "pass", "fail", "not_assessable")
AxisVerdict = Literal["pass", "fail", "not_assessable"]
GRID_RTOL: Final[float] = 1e-9


def _json_float(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _json_list(values: NDArray[Any]) -> list[float | None]:
    return [_json_float(float(v)) for v in np.asarray(values, dtype=np.float64)]


@dataclass(frozen=True)
class ExceedanceRange:
    """A run of contiguous failing bins (or one failing line): first and last frequency [Hz], the number of
    points and the worst margin [dB] within, at ``worst_freq_hz``."""

    f_start_hz: float
    f_end_hz: float
    n_points: int
    worst_margin_db: float
    worst_freq_hz: float

    def to_dict(self) -> dict[str, Any]:
        return {
            "f_start_hz": self.f_start_hz,
            "f_end_hz": self.f_end_hz,
            "n_points": self.n_points,
            "worst_margin_db": _json_float(self.worst_margin_db),
            "worst_freq_hz": self.worst_freq_hz,
        }


@dataclass(frozen=True)
class AxisCompliance:
    """One axis judged against one envelope line.

    Attributes
    ----------
    axis : str
        Component.
    line_name : str
        Envelope line judged against (``"specification"``, ``"manufacturing target"`` …).
    basis : str
        ``"bins"`` (a spectrum) or ``"lines"`` (a line table).
    quantity : SpectralQuantity
        Compared quantity (after any conversion); ``value`` and ``limit`` are in its unit.
    freq_hz, value, limit : NDArray[np.float64]
        ``(n,)`` frequency [Hz], measured or model value, limit (NaN outside the band).
    margin_db : NDArray[np.float64]
        ``(n,)`` ``20·log10(limit/value)`` (10·log10 for a PSD) [dB]; NaN where not judged.
    verdict_code : NDArray[np.int8]
        ``(n,)`` 0 outside, 1 pass, 2 fail, 3 not assessable (:data:`VERDICT_NAMES`).
    verdict : str
        Axis verdict ``"pass"`` / ``"fail"`` / ``"not_assessable"``.
    worst_margin_db, worst_freq_hz : float | None
        Smallest margin over assessable judged points and where (``None`` if there is none).
    exceedances : tuple[ExceedanceRange, ...]
        Failing ranges.
    n_pass, n_fail, n_not_assessable, n_outside : int
        Point counts per verdict.
    band_hz : tuple[float, float]
        Envelope band ``(f_min, f_max)``.
    margin_factor_db : float
        20 (amplitudes) or 10 (PSD).
    conversions : tuple[str, ...]
        Conversions applied to the input (explicit ``convert=True`` or the evaluation of a model).
    amplitude_meaning : str | None
        Meaning of line amplitudes (0-p worst window, 3σ, rms …) when the basis is lines.
    background : NDArray[np.float64] | None
        Background in the same quantity (for figures), when given.
    labels : tuple[str, ...]
        Line labels (lines basis; may be empty).
    """

    axis: str
    line_name: str
    basis: Literal["bins", "lines"]
    quantity: SpectralQuantity
    freq_hz: FloatArray
    value: FloatArray
    limit: FloatArray
    margin_db: FloatArray
    verdict_code: NDArray[np.int8]
    verdict: AxisVerdict
    worst_margin_db: float | None
    worst_freq_hz: float | None
    exceedances: tuple[ExceedanceRange, ...]
    n_pass: int
    n_fail: int
    n_not_assessable: int
    n_outside: int
    band_hz: tuple[float, float]
    margin_factor_db: float
    conversions: tuple[str, ...] = ()
    amplitude_meaning: str | None = None
    background: FloatArray | None = None
    labels: tuple[str, ...] = ()

    @property
    def verdict_names(self) -> NDArray[np.str_]:
        """``(n,)`` verdict names per point."""
        return np.asarray(VERDICT_NAMES, dtype=str)[self.verdict_code]

    @property
    def judged(self) -> NDArray[np.bool_]:
        return np.asarray(self.verdict_code != VERDICT_OUTSIDE, dtype=np.bool_)

    @property
    def assessable_fraction(self) -> float | None:
        """Fraction of judged points that are assessable (``None`` if none is judged)."""
        judged = self.n_pass + self.n_fail + self.n_not_assessable
        return None if judged == 0 else (self.n_pass + self.n_fail) / judged

    def figure_axis_fields(self, *, limit_label: str | None = None) -> dict[str, Any]:
        """Keyword arguments of :class:`dmhub.figures.compliance.ComplianceAxis` (``ComplianceAxis(**…)``).

        Points outside the band get ``limit = NaN`` (drawn, not judged) and the verdict
        ``"not_assessable"`` there, which the figure ignores where the limit is NaN.
        """
        names = np.where(self.verdict_code == VERDICT_OUTSIDE, "not_assessable", self.verdict_names)
        return {
            "name": self.axis,
            "freq_hz": self.freq_hz,
            "measured": self.value,
            "limit": self.limit,
            "verdict": names,
            "quantity": self.quantity.label,
            "unit": self.quantity.display_unit,
            "power_quantity": self.quantity.is_power,
            "limit_label": limit_label or self.line_name,
            "background": self.background,
            "axis_verdict": self.verdict,
        }

    def summary(self) -> dict[str, Any]:
        """JSON-ready summary without the per-point arrays."""
        return {
            "axis": self.axis,
            "line_name": self.line_name,
            "basis": self.basis,
            "quantity": self.quantity.to_dict(),
            "verdict": self.verdict,
            "worst_margin_db": None if self.worst_margin_db is None else _json_float(self.worst_margin_db),
            "worst_freq_hz": self.worst_freq_hz,
            "exceedances": [e.to_dict() for e in self.exceedances],
            "counts": {
                "pass": self.n_pass,
                "fail": self.n_fail,
                "not_assessable": self.n_not_assessable,
                "outside": self.n_outside,
            },
            "band_hz": list(self.band_hz),
            "margin_factor_db": self.margin_factor_db,
            "conversions": list(self.conversions),
            "amplitude_meaning": self.amplitude_meaning,
        }

    def to_dict(self) -> dict[str, Any]:
        """Summary plus the per-point arrays (non-finite numbers as ``null``)."""
        out = self.summary()
        out.update(
            {
                "freq_hz": _json_list(self.freq_hz),
                "value": _json_list(self.value),
                "limit": _json_list(self.limit),
                "margin_db": _json_list(self.margin_db),
                "verdict_code": [int(v) for v in self.verdict_code],
                "labels": list(self.labels),
            }
        )
        return out


def _margin(numerator: FloatArray, value: FloatArray, factor: float) -> FloatArray:
    with np.errstate(divide="ignore", invalid="ignore"):
        margin = factor * np.log10(numerator / value)
    margin = np.where(value == 0.0, np.inf, margin)
    return np.asarray(margin, dtype=np.float64)


def _ranges(
    freq: FloatArray, margin: FloatArray, mask: NDArray[np.bool_], merge: bool
) -> tuple[ExceedanceRange, ...]:
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return ()
    if merge:
        breaks = np.flatnonzero(np.diff(idx) > 1) + 1
        runs = np.split(idx, breaks)
    else:
        runs = [np.array([i]) for i in idx]
    out: list[ExceedanceRange] = []
    for run in runs:
        k = int(run[np.argmin(margin[run])])
        out.append(
            ExceedanceRange(
                f_start_hz=float(freq[run[0]]),
                f_end_hz=float(freq[run[-1]]),
                n_points=int(run.size),
                worst_margin_db=float(margin[k]),
                worst_freq_hz=float(freq[k]),
            )
        )
    return tuple(out)


def worst_index(margin: FloatArray, where: NDArray[np.bool_]) -> int | None:
    """Index of the smallest margin among the bins ``where`` is true (the first of equal ones), None when
    there is none."""
    if not np.any(where):
        return None
    return int(np.flatnonzero(where)[np.argmin(margin[where])])


def _judge(
    *,
    axis: str,
    line_name: str,
    basis: Literal["bins", "lines"],
    quantity: SpectralQuantity,
    freq: FloatArray,
    value: FloatArray,
    envelope: AxisEnvelope,
    assessable: ArrayLike | None,
    conversions: tuple[str, ...],
    amplitude_meaning: str | None = None,
    background: FloatArray | None = None,
    labels: tuple[str, ...] = (),
) -> AxisCompliance:
    n = freq.size
    if assessable is None:
        ok = np.ones(n, dtype=np.bool_)
    else:
        ok = np.asarray(assessable, dtype=np.bool_).ravel()
        if ok.size != n:
            raise ValueError(f"assessable has {ok.size} entries but there are {n} {basis}")
    limit = envelope.evaluate(freq)
    in_band = np.isfinite(limit)
    defined = np.isfinite(value)
    if np.any(defined & (value < 0.0)):
        raise ValueError(f"axis {axis!r}: values must be >= 0 ({quantity.describe()})")
    factor = 10.0 if quantity.is_power else 20.0
    margin = np.where(in_band & defined, _margin(limit, value, factor), np.nan)
    code = np.full(n, VERDICT_OUTSIDE, dtype=np.int8)
    assessable_pts = in_band & defined & ok
    code[in_band] = VERDICT_NOT_ASSESSABLE
    code[assessable_pts & (value <= limit)] = VERDICT_PASS
    code[assessable_pts & (value > limit)] = VERDICT_FAIL
    n_pass = int(np.count_nonzero(code == VERDICT_PASS))
    n_fail = int(np.count_nonzero(code == VERDICT_FAIL))
    verdict: AxisVerdict = "fail" if n_fail else ("pass" if n_pass else "not_assessable")
    judged = (code == VERDICT_PASS) | (code == VERDICT_FAIL)
    k = worst_index(margin, judged)
    worst_margin = None if k is None else float(margin[k])
    worst_freq = None if k is None else float(freq[k])
    return AxisCompliance(
        axis=axis,
        line_name=line_name,
        basis=basis,
        quantity=quantity,
        freq_hz=freq,
        value=value,
        limit=limit,
        margin_db=np.asarray(margin, dtype=np.float64),
        verdict_code=code,
        verdict=verdict,
        worst_margin_db=worst_margin,
        worst_freq_hz=worst_freq,
        exceedances=_ranges(freq, margin, code == VERDICT_FAIL, merge=basis == "bins"),
        n_pass=n_pass,
        n_fail=n_fail,
        n_not_assessable=int(np.count_nonzero(code == VERDICT_NOT_ASSESSABLE)),
        n_outside=int(np.count_nonzero(code == VERDICT_OUTSIDE)),
        band_hz=(envelope.f_min_hz, envelope.f_max_hz),
        margin_factor_db=factor,
        conversions=conversions,
        amplitude_meaning=amplitude_meaning,
        background=background,
        labels=labels,
    )


def _mismatch(given: SpectralQuantity, envelope: AxisEnvelope, hint: str) -> ValueError:
    return ValueError(
        f"axis {envelope.axis!r}: the measurement is {given.describe()} but the envelope bounds "
        f"{envelope.quantity.describe()}; {hint}"
    )


def _check_axis(given_axis: str, envelope: AxisEnvelope) -> None:
    if given_axis != envelope.axis:
        raise ValueError(
            f"the data are for axis {given_axis!r} but the envelope is for axis {envelope.axis!r}"
        )


def check_spectrum(
    measured: EvaluatedSpectrum,
    envelope: AxisEnvelope,
    *,
    assessable: ArrayLike | None = None,
    background: EvaluatedSpectrum | None = None,
    convert: bool = False,
    line_name: str = "requirement",
) -> AxisCompliance:
    """Judge a binned spectrum against an envelope, bin by bin.

    Parameters
    ----------
    measured : EvaluatedSpectrum
        Measured (or model-evaluated) spectrum of one axis.
    envelope : AxisEnvelope
        The axis's envelope (binned quantity: narrowband RMS with Δf, band RMS or PSD).
    assessable : array_like of bool, optional
        ``(n_bins,)`` bins above the background by the threshold (:func:`assessable_mask`); default all.
    background : EvaluatedSpectrum, optional
        Background on the same grid, in the same quantity (converted like ``measured``), for figures.
    convert : bool
        Apply a defined conversion to the envelope's quantity (recorded) instead of refusing.
    line_name : str
        Name of the envelope line (recorded).

    Raises
    ------
    ValueError
        Axis or unit mismatch; quantities that do not match (e.g. a PSD against an rms envelope) without
        ``convert=True`` or without a defined conversion; a line envelope.
    """
    _check_axis(measured.axis, envelope)
    target = envelope.quantity
    if target.is_line:
        raise _mismatch(
            measured.quantity,
            envelope,
            "a binned spectrum cannot be judged against line amplitudes: extract a line table first",
        )
    if measured.quantity.unit != target.unit:
        raise _mismatch(
            measured.quantity, envelope, f"units {measured.quantity.unit!r} and {target.unit!r} differ"
        )

    def to_target(spectrum: EvaluatedSpectrum, what: str) -> EvaluatedSpectrum:
        if spectrum.quantity.matches(target):
            return spectrum
        if not convert:
            raise _mismatch(
                spectrum.quantity,
                envelope,
                f"compare like with like: convert the {what} explicitly (convert=True applies "
                "sqrt(PSD·Δf) on the PSD's own bins, ×/÷√2 between amplitude and rms)",
            )
        if target.kind not in ("psd", "narrowband_rms"):
            raise _mismatch(spectrum.quantity, envelope, "no conversion to this quantity is defined")
        try:
            converted = convert_spectrum(spectrum, target.kind, delta_f_hz=target.delta_f_hz)
        except ValueError as exc:
            raise _mismatch(spectrum.quantity, envelope, str(exc)) from exc
        if not converted.quantity.matches(target):
            raise _mismatch(converted.quantity, envelope, "the converted quantity still differs")
        return converted

    spectrum = to_target(measured, "measurement")
    bg_values: FloatArray | None = None
    if background is not None:
        if background.freq_hz.shape != spectrum.freq_hz.shape or not np.allclose(
            background.freq_hz, spectrum.freq_hz, rtol=GRID_RTOL, atol=0.0
        ):
            raise ValueError("background.freq_hz does not match the measurement's grid")
        bg_values = to_target(background, "background").value
    return _judge(
        axis=measured.axis,
        line_name=line_name,
        basis="bins",
        quantity=spectrum.quantity,
        freq=spectrum.freq_hz,
        value=spectrum.value,
        envelope=envelope,
        assessable=assessable,
        conversions=spectrum.conversions,
        background=bg_values,
    )


def check_lines(
    lines: EvaluatedLines,
    envelope: AxisEnvelope,
    *,
    assessable: ArrayLike | None = None,
    convert: bool = False,
    line_name: str = "requirement",
) -> AxisCompliance:
    """Judge a line table against a line-amplitude envelope, line by line.

    ``assessable`` (``(n_lines,)`` bool, :func:`assessable_at_lines`) marks the lines above the background.
    A 0-p set against an rms envelope (or the reverse) is refused unless ``convert=True`` (÷/×√2).
    """
    _check_axis(lines.axis, envelope)
    target = envelope.quantity
    if not target.is_line:
        raise _mismatch(
            lines.quantity,
            envelope,
            "lines cannot be judged against a binned envelope directly: put them into bins of the "
            "envelope's Δf with representations.lines_to_narrowband",
        )
    if lines.quantity.unit != target.unit:
        raise _mismatch(lines.quantity, envelope, f"units {lines.quantity.unit!r} and {target.unit!r} differ")
    if lines.quantity.kind != target.kind:
        if not convert:
            raise _mismatch(
                lines.quantity,
                envelope,
                "compare like with like: convert explicitly (convert=True: rms = 0-p/√2)",
            )
        lines = convert_lines(lines, target.kind)  # type: ignore[arg-type]
    return _judge(
        axis=lines.axis,
        line_name=line_name,
        basis="lines",
        quantity=lines.quantity,
        freq=lines.freq_hz,
        value=lines.amplitude,
        envelope=envelope,
        assessable=assessable,
        conversions=lines.conversions,
        amplitude_meaning=lines.amplitude_meaning,
        labels=lines.labels,
    )


def default_grid(envelope: AxisEnvelope) -> FloatArray:
    """Bins ``k·Δf`` inside the envelope's band for a narrowband-RMS envelope."""
    df = envelope.quantity.delta_f_hz
    if df is None:
        raise ValueError(f"{envelope.quantity.describe()} has no bin width: give freq_hz")
    k = np.arange(math.ceil(envelope.f_min_hz / df - 1e-9), math.floor(envelope.f_max_hz / df + 1e-9) + 1)
    return np.asarray(k * df, dtype=np.float64)


def check_representation(
    model: Representation,
    envelope: AxisEnvelope,
    *,
    freq_hz: ArrayLike | None = None,
    speed_rad_s: float | None = None,
    line_name: str = "requirement",
) -> AxisCompliance:
    """Evaluate a model in the envelope's quantity and judge it (models have no background: all points
    are assessable).

    Line envelopes: the model's lines up to the band's top (``to_lines``). Narrowband RMS: the model on
    ``freq_hz`` or on the bins ``k·Δf`` of the band (``to_spectrum``; lines go into their bins). PSD:
    ``freq_hz`` is required. Band RMS: refused (evaluate the bands yourself).
    """
    if model.axis != envelope.axis:
        raise ValueError(
            f"the model is for axis {model.axis!r} but the envelope is for axis {envelope.axis!r}"
        )
    q = envelope.quantity
    if q.is_line:
        lines = model.to_lines(quantity=q.kind, speed_rad_s=speed_rad_s, f_max_hz=envelope.f_max_hz)  # type: ignore[arg-type]
        return check_lines(lines, envelope, line_name=line_name)
    if q.kind == "narrowband_rms":
        grid = default_grid(envelope) if freq_hz is None else np.asarray(freq_hz, dtype=np.float64)
        spectrum = model.to_spectrum(
            quantity="narrowband_rms", freq_hz=grid, delta_f_hz=q.delta_f_hz, speed_rad_s=speed_rad_s
        )
        return check_spectrum(spectrum, envelope, line_name=line_name)
    if q.kind == "psd":
        if freq_hz is None:
            raise ValueError("a PSD envelope needs freq_hz, the grid to evaluate the model on")
        spectrum = model.to_spectrum(quantity="psd", freq_hz=freq_hz, speed_rad_s=speed_rad_s)
        return check_spectrum(spectrum, envelope, line_name=line_name)
    raise ValueError(f"evaluating a model as {q.describe()} is not defined here: compute the band RMS first")


# ---------------------------------------------------------------------------------------------- background


class _BackgroundLike(Protocol):
    @property
    def freq_hz(self) -> FloatArray: ...

    @property
    def assessable(self) -> NDArray[np.bool_]: ...


def _channel_mask(comparison: _BackgroundLike, channel: tuple[int, ...] | int) -> NDArray[np.bool_]:
    mask = np.asarray(comparison.assessable, dtype=np.bool_)
    index = (channel,) if isinstance(channel, int) else tuple(channel)
    try:
        row = mask[index]
    except IndexError as exc:
        raise ValueError(
            f"channel={channel!r} is not an index into the comparison's channels {mask.shape[:-1]}"
        ) from exc
    if row.ndim != 1:
        raise ValueError(
            f"channel={channel!r} selects shape {row.shape}: index every leading axis of {mask.shape}"
        )
    return np.asarray(row, dtype=np.bool_)


def assessable_mask(
    comparison: _BackgroundLike, *, freq_hz: ArrayLike, channel: tuple[int, ...] | int = ()
) -> NDArray[np.bool_]:
    """The ``assessable`` bins of a :class:`~dmhub.science.background.BackgroundComparison` for one
    channel, checked against the measurement's grid ``freq_hz`` (same bins, relative 1e-9)."""
    grid = np.asarray(freq_hz, dtype=np.float64)
    if comparison.freq_hz.shape != grid.shape or not np.allclose(
        comparison.freq_hz, grid, rtol=GRID_RTOL, atol=0.0
    ):
        raise ValueError(
            f"the background comparison has {comparison.freq_hz.size} bins, the measurement {grid.size}: "
            "compute both on the same grid"
        )
    return _channel_mask(comparison, channel)


def assessable_at_lines(
    comparison: _BackgroundLike, line_freq_hz: ArrayLike, *, channel: tuple[int, ...] | int = ()
) -> NDArray[np.bool_]:
    """Whether each line's frequency falls in an assessable bin (the nearest bin; lines more than half a
    bin outside the grid are not assessable)."""
    grid = np.asarray(comparison.freq_hz, dtype=np.float64)
    mask = _channel_mask(comparison, channel)
    f = np.asarray(line_freq_hz, dtype=np.float64).ravel()
    if grid.size < 2:
        raise ValueError("the background grid needs at least two bins")
    df = float(grid[1] - grid[0])
    index = np.clip(np.searchsorted(grid, f), 1, grid.size - 1)
    nearest = np.where(np.abs(f - grid[index - 1]) <= np.abs(f - grid[index]), index - 1, index)
    inside = (f >= grid[0] - 0.5 * df) & (f <= grid[-1] + 0.5 * df)
    return np.asarray(inside & mask[nearest], dtype=np.bool_)


# ------------------------------------------------------------------------------------------ whole requirement


@dataclass(frozen=True)
class ComplianceReport:
    """Every axis of one envelope line.

    ``verdict`` is ``"fail"`` if any axis fails, ``"pass"`` if every axis of the line passes, else
    ``"not_assessable"`` (an axis not assessable or not measured: ``missing_axes``).
    """

    line_name: str
    axes: tuple[AxisCompliance, ...]
    missing_axes: tuple[str, ...]
    verdict: AxisVerdict

    def axis(self, name: str) -> AxisCompliance:
        for a in self.axes:
            if a.axis == name:
                return a
        raise ValueError(f"no result for axis {name!r}")

    def summary(self) -> dict[str, Any]:
        return {
            "line_name": self.line_name,
            "verdict": self.verdict,
            "missing_axes": list(self.missing_axes),
            "axes": [a.summary() for a in self.axes],
        }


def check_requirement_line(
    measured: Mapping[str, EvaluatedSpectrum | EvaluatedLines],
    line: EnvelopeLine,
    *,
    assessable: Mapping[str, ArrayLike] | None = None,
    convert: bool = False,
) -> ComplianceReport:
    """Judge every axis of ``line`` with the measurement of that axis (spectrum or lines)."""
    results: list[AxisCompliance] = []
    missing: list[str] = []
    for env in line.axes:
        data = measured.get(env.axis)
        if data is None:
            missing.append(env.axis)
            continue
        mask = None if assessable is None else assessable.get(env.axis)
        if isinstance(data, EvaluatedLines):
            results.append(check_lines(data, env, assessable=mask, convert=convert, line_name=line.name))
        else:
            results.append(check_spectrum(data, env, assessable=mask, convert=convert, line_name=line.name))
    verdicts = [r.verdict for r in results]
    overall: AxisVerdict
    if "fail" in verdicts:
        overall = "fail"
    elif not missing and verdicts and all(v == "pass" for v in verdicts):
        overall = "pass"
    else:
        overall = "not_assessable"
    return ComplianceReport(
        line_name=line.name, axes=tuple(results), missing_axes=tuple(missing), verdict=overall
    )


# ---------------------------------------------------------------------------------------- FM versus model


@dataclass(frozen=True)
class ModelComparison:
    """Flight-model measurement against the disturbance model, per bin or per line.

    Attributes
    ----------
    axis : str
    basis : str
        ``"bins"`` or ``"lines"``.
    quantity : SpectralQuantity
    freq_hz, measured, model : NDArray[np.float64]
        ``(n,)`` frequency [Hz] (measured line frequency for lines), measured and model values (0 for a
        measured line the model lacks).
    margin_db : NDArray[np.float64]
        ``20·log10(model/measured)`` (10·log10 for a PSD) [dB]; negative where the measurement is above.
    flagged : NDArray[np.bool_]
        Assessable points with ``measured > model``.
    assessable : NDArray[np.bool_]
        Points above the background (all when not given) with both values defined.
    n_flagged : int
    worst_margin_db, worst_freq_hz : float | None
        Smallest margin over assessable points.
    flagged_ranges : tuple[ExceedanceRange, ...]
    unmodelled_hz : tuple[float, ...]
        Measured lines with no model line within tolerance (flagged, margin −inf).
    model_only_hz : tuple[float, ...]
        Model lines with no measured counterpart.
    """

    axis: str
    basis: Literal["bins", "lines"]
    quantity: SpectralQuantity
    freq_hz: FloatArray
    measured: FloatArray
    model: FloatArray
    margin_db: FloatArray
    flagged: NDArray[np.bool_]
    assessable: NDArray[np.bool_]
    n_flagged: int
    worst_margin_db: float | None
    worst_freq_hz: float | None
    flagged_ranges: tuple[ExceedanceRange, ...]
    unmodelled_hz: tuple[float, ...] = ()
    model_only_hz: tuple[float, ...] = ()


def _finish_comparison(
    *,
    axis: str,
    basis: Literal["bins", "lines"],
    quantity: SpectralQuantity,
    freq: FloatArray,
    measured: FloatArray,
    model: FloatArray,
    ok: NDArray[np.bool_],
    unmodelled: tuple[float, ...] = (),
    model_only: tuple[float, ...] = (),
) -> ModelComparison:
    factor = 10.0 if quantity.is_power else 20.0
    defined = np.isfinite(measured) & np.isfinite(model)
    with np.errstate(divide="ignore", invalid="ignore"):
        margin = factor * np.log10(model / measured)
    margin = np.where(measured == 0.0, np.inf, margin)
    margin = np.where(defined, margin, np.nan)
    valid = ok & defined
    flagged = valid & (measured > model)
    k = worst_index(margin, valid)
    worst_margin = None if k is None else float(margin[k])
    worst_freq = None if k is None else float(freq[k])
    return ModelComparison(
        axis=axis,
        basis=basis,
        quantity=quantity,
        freq_hz=freq,
        measured=measured,
        model=model,
        margin_db=np.asarray(margin, dtype=np.float64),
        flagged=np.asarray(flagged, dtype=np.bool_),
        assessable=np.asarray(valid, dtype=np.bool_),
        n_flagged=int(np.count_nonzero(flagged)),
        worst_margin_db=worst_margin,
        worst_freq_hz=worst_freq,
        flagged_ranges=_ranges(freq, margin, flagged, merge=basis == "bins"),
        unmodelled_hz=unmodelled,
        model_only_hz=model_only,
    )


def compare_with_model(
    measured: EvaluatedSpectrum | EvaluatedLines,
    model: EvaluatedSpectrum | EvaluatedLines,
    *,
    assessable: ArrayLike | None = None,
    tolerance_hz: float = 0.0,
    tolerance_rel: float = 0.0,
) -> ModelComparison:
    """Flight-model result against the model (both in the same quantity).

    Spectra must share the grid; lines are matched by frequency within
    ``max(tolerance_hz, tolerance_rel·f)`` (:func:`dmhub.science.variation.match_lines`). ``assessable``
    is per measured bin / line (above the background).
    """
    if measured.axis != model.axis:
        raise ValueError(f"measured axis {measured.axis!r} differs from model axis {model.axis!r}")
    if not measured.quantity.matches(model.quantity):
        raise ValueError(
            f"the measurement is {measured.quantity.describe()} but the model is {model.quantity.describe()}: "
            "evaluate the model in the measurement's quantity"
        )
    if isinstance(measured, EvaluatedSpectrum) and isinstance(model, EvaluatedSpectrum):
        if measured.freq_hz.shape != model.freq_hz.shape or not np.allclose(
            measured.freq_hz, model.freq_hz, rtol=GRID_RTOL, atol=0.0
        ):
            raise ValueError(
                "the model was evaluated on another grid: evaluate it on the measurement's freq_hz"
            )
        n = measured.freq_hz.size
        ok = (
            np.ones(n, dtype=np.bool_)
            if assessable is None
            else np.asarray(assessable, dtype=np.bool_).ravel()
        )
        if ok.size != n:
            raise ValueError(f"assessable has {ok.size} entries but there are {n} bins")
        return _finish_comparison(
            axis=measured.axis,
            basis="bins",
            quantity=measured.quantity,
            freq=measured.freq_hz,
            measured=measured.value,
            model=model.value,
            ok=ok,
        )
    if isinstance(measured, EvaluatedLines) and isinstance(model, EvaluatedLines):
        members = match_lines(
            [measured.freq_hz, model.freq_hz], tolerance_hz=tolerance_hz, tolerance_rel=tolerance_rel
        )
        has_meas = members[:, 0] >= 0
        m_idx = members[has_meas, 0]
        mod_idx = members[has_meas, 1]
        n = measured.freq_hz.size
        ok_all = (
            np.ones(n, dtype=np.bool_)
            if assessable is None
            else np.asarray(assessable, dtype=np.bool_).ravel()
        )
        if ok_all.size != n:
            raise ValueError(f"assessable has {ok_all.size} entries but there are {n} measured lines")
        if model.amplitude.size:
            model_values = np.where(mod_idx >= 0, model.amplitude[np.maximum(mod_idx, 0)], 0.0)
        else:
            model_values = np.zeros(mod_idx.size)
        order = np.argsort(measured.freq_hz[m_idx], kind="stable")
        m_idx, model_values, mod_idx = m_idx[order], model_values[order], mod_idx[order]
        unmodelled = tuple(float(measured.freq_hz[i]) for i, j in zip(m_idx, mod_idx, strict=True) if j < 0)
        model_only = tuple(float(model.freq_hz[j]) for j in members[~has_meas, 1])
        return _finish_comparison(
            axis=measured.axis,
            basis="lines",
            quantity=measured.quantity,
            freq=measured.freq_hz[m_idx],
            measured=measured.amplitude[m_idx],
            model=np.asarray(model_values, dtype=np.float64),
            ok=ok_all[m_idx],
            unmodelled=unmodelled,
            model_only=model_only,
        )
    raise ValueError(
        "compare a spectrum with a spectrum or lines with lines (evaluate the model accordingly)"
    )


def report_over_lines(
    measured: Mapping[str, EvaluatedSpectrum | EvaluatedLines],
    lines: Sequence[EnvelopeLine],
    *,
    assessable: Mapping[str, ArrayLike] | None = None,
    convert: bool = False,
) -> tuple[ComplianceReport, ...]:
    """:func:`check_requirement_line` for each envelope line of a requirement (e.g. both wheel targets)."""
    return tuple(
        check_requirement_line(measured, line, assessable=assessable, convert=convert) for line in lines
    )


__all__ = [
    "VERDICT_FAIL",
    "VERDICT_NAMES",
    "VERDICT_NOT_ASSESSABLE",
    "VERDICT_OUTSIDE",
    "VERDICT_PASS",
    "AxisCompliance",
    "ComplianceReport",
    "ExceedanceRange",
    "ModelComparison",
    "assessable_at_lines",
    "assessable_mask",
    "check_lines",
    "check_representation",
    "check_requirement_line",
    "check_spectrum",
    "compare_with_model",
    "default_grid",
    "report_over_lines",
]
