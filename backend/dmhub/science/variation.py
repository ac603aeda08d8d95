"""Parameter variation across units, runs and time (§6.3.5, table 6.3.5-1).

The representations of §6.3.1–6.3.4 describe one unit measured once; units differ (manufacturing
scatter) and so do runs. Table 6.3.5-1 lists three ways of putting that variation into the parameters:

=================== ======================================================================================
worst-case          the worst value over the units and cases measured — ``max`` per bin / line
margin              a nominal value (whose definition must also be given) with a margin on top:
                    ``nominal × k`` (k ≥ 1) or ``nominal × (1 + p/100)`` (p ≥ 0); the nominal is the
                    ``"mean"``, the ``"median"``, the ``"worst-case"`` or one input by index
statistical         ``mean + k·σ`` (the table's examples: k = 1 and k = 3), σ the sample standard deviation
                    with ``1/(N−1)`` (table 6.3.4-1 for a set of values); or the RMS ``sqrt(Σx²/N)``
=================== ======================================================================================

The statistic is taken of the values *in the quantity given* (PSD, narrowband RMS, line amplitude …) and
the result records the method, its parameters and the number of inputs
(:class:`~dmhub.science.representations.VariationRecord`), which the model built from it keeps.

**Per bin** (:func:`combine_spectra`): the spectra must share the quantity (and Δf) and the frequency
grid (relative 1e-9); otherwise a ``ValueError`` — re-run the analyses on one grid.

**Per line** (:func:`combine_lines`, :func:`match_lines`): lines of the different sets are matched by
frequency within ``max(tolerance_hz, tolerance_rel·f)``. Set by set, the candidate pairs (group, line)
within tolerance of the group's mean frequency are taken in order of increasing distance, each group and
line at most once; a line that matches no group starts a new one. Lines present in only some sets are
kept and reported (:attr:`LineVariation.unmatched`); ``missing="skip"`` computes the statistic over the
sets that have the line, ``missing="zero"`` counts a missing line as amplitude 0. Where a statistic is
undefined (σ of fewer than two values) the value is NaN and the line is listed in
:attr:`LineVariation.undefined_hz`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Final, Literal, get_args

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.representations import (
    ContinuousSpectrum,
    EvaluatedLines,
    EvaluatedSpectrum,
    LineSpectrum,
    SpectralQuantity,
    VariationRecord,
)

FloatArray = NDArray[np.float64]

VariationMethod = Literal["worst-case", "margin", "mean+k-sigma", "rms"]
VARIATION_METHODS: Final[tuple[str, ...]] = get_args(VariationMethod)
NominalName = Literal["mean", "median", "worst-case"]
MissingPolicy = Literal["skip", "zero"]
#: Table 6.3.5-1 groups "mean + kσ" and "RMS" as its statistical representation.
METHOD_FAMILY: Final[dict[str, str]] = {
    "worst-case": "worst-case",
    "margin": "margin",
    "mean+k-sigma": "statistical",
    "rms": "statistical",
}
GRID_RTOL: Final[float] = 1e-9


@dataclass(frozen=True)
class _Method:
    method: str
    k_sigma: float | None
    factor: float | None
    percent: float | None
    nominal: str | int | None


def _validate_method(
    method: str,
    *,
    k_sigma: float | None,
    factor: float | None,
    percent: float | None,
    nominal: str | int | None,
    n_inputs: int,
) -> _Method:
    if method not in VARIATION_METHODS:
        raise ValueError(f"method={method!r} is not one of {', '.join(VARIATION_METHODS)}")
    if n_inputs < 1:
        raise ValueError("give at least one input (unit or run)")

    def finite(name: str, value: float) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
            raise ValueError(f"{name}={value!r} must be a number")
        if not math.isfinite(float(value)):
            raise ValueError(f"{name}={value!r} must be finite")
        return float(value)

    if method != "mean+k-sigma" and k_sigma is not None:
        raise ValueError(f"k_sigma applies to method='mean+k-sigma', not {method!r}")
    if method != "margin" and (factor is not None or percent is not None or nominal is not None):
        raise ValueError(f"factor / percent / nominal apply to method='margin', not {method!r}")
    if method == "mean+k-sigma":
        if k_sigma is None:
            raise ValueError("method='mean+k-sigma' needs k_sigma (table 6.3.5-1: 1 or 3)")
        k = finite("k_sigma", k_sigma)
        if k <= 0.0:
            raise ValueError(f"k_sigma={k_sigma!r} must be > 0")
        if n_inputs < 2:
            raise ValueError(f"mean + k·σ needs at least 2 inputs for σ with 1/(N−1), got {n_inputs}")
        return _Method(method, k, None, None, None)
    if method == "margin":
        if (factor is None) == (percent is None):
            raise ValueError("method='margin' needs exactly one of factor (× k) or percent (+ p %)")
        if factor is not None and finite("factor", factor) < 1.0:
            raise ValueError(f"factor={factor!r} must be >= 1 (a margin is added on top of the nominal)")
        if percent is not None and finite("percent", percent) < 0.0:
            raise ValueError(f"percent={percent!r} must be >= 0 (a margin is added on top of the nominal)")
        if nominal is None:
            raise ValueError(
                "method='margin' needs nominal: 'mean', 'median', 'worst-case' or the index of the nominal "
                "input (table 6.3.5-1: the nominal value must be defined too)"
            )
        if isinstance(nominal, str):
            if nominal not in get_args(NominalName):
                raise ValueError(
                    f"nominal={nominal!r} is not 'mean', 'median', 'worst-case' or an input index"
                )
        elif (
            isinstance(nominal, bool)
            or not isinstance(nominal, (int, np.integer))
            or not 0 <= nominal < n_inputs
        ):
            raise ValueError(f"nominal={nominal!r} must be an input index 0 … {n_inputs - 1}")
        return _Method(
            method,
            None,
            None if factor is None else float(factor),
            None if percent is None else float(percent),
            nominal if isinstance(nominal, str) else int(nominal),
        )
    return _Method(method, None, None, None, None)


def _nominal_label(nominal: str | int | None) -> str | None:
    if nominal is None or isinstance(nominal, str):
        return nominal
    return f"input {nominal}"


def _combine(values: FloatArray, present: NDArray[np.bool_], m: _Method) -> FloatArray:
    """Combine along axis 0 over the present entries; NaN where undefined."""
    count = present.sum(axis=0)
    x = np.where(present, values, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = x.sum(axis=0) / count
        if m.method == "worst-case":
            out = np.where(count > 0, np.max(np.where(present, values, -np.inf), axis=0), np.nan)
        elif m.method == "rms":
            out = np.sqrt((x**2).sum(axis=0) / count)
        elif m.method == "mean+k-sigma":
            assert m.k_sigma is not None
            dev = np.where(present, values - mean, 0.0)
            sigma = np.sqrt((dev**2).sum(axis=0) / (count - 1))
            out = np.where(count >= 2, mean + m.k_sigma * sigma, np.nan)
        else:
            if m.nominal == "mean":
                nominal = mean
            elif m.nominal == "median":
                nominal = np.nanmedian(np.where(present, values, np.nan), axis=0)
            elif m.nominal == "worst-case":
                nominal = np.max(np.where(present, values, -np.inf), axis=0)
            else:
                assert isinstance(m.nominal, int)
                nominal = np.where(present[m.nominal], values[m.nominal], np.nan)
            scale = m.factor if m.factor is not None else 1.0 + (m.percent or 0.0) / 100.0
            out = np.where(count > 0, nominal * scale, np.nan)
    return np.asarray(out, dtype=np.float64)


def _mean_sigma(values: FloatArray, present: NDArray[np.bool_]) -> tuple[FloatArray, FloatArray]:
    count = present.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(present, values, 0.0).sum(axis=0) / count
        dev = np.where(present, values - mean, 0.0)
        sigma = np.where(count >= 2, np.sqrt((dev**2).sum(axis=0) / (count - 1)), np.nan)
    return np.asarray(mean, dtype=np.float64), np.asarray(sigma, dtype=np.float64)


# ------------------------------------------------------------------------------------------------ per bin


@dataclass(frozen=True)
class SpectrumVariation:
    """Per-bin combination of several spectra of one axis.

    Attributes
    ----------
    axis : str
    quantity : SpectralQuantity
        Quantity of the inputs and of ``value``.
    freq_hz : NDArray[np.float64]
        ``(n_bins,)`` common grid [Hz].
    value : NDArray[np.float64]
        ``(n_bins,)`` combined value.
    inputs : NDArray[np.float64]
        ``(n_inputs, n_bins)`` the input values.
    mean, sigma : NDArray[np.float64]
        ``(n_bins,)`` mean and sample σ (1/(N−1); NaN for one input) of the inputs.
    record : VariationRecord
        Method, parameters and number of inputs.
    family : str
        ``"worst-case"``, ``"margin"`` or ``"statistical"`` (table 6.3.5-1).
    """

    axis: str
    quantity: SpectralQuantity
    freq_hz: FloatArray
    value: FloatArray
    inputs: FloatArray
    mean: FloatArray
    sigma: FloatArray
    record: VariationRecord
    family: str

    def to_spectrum(self) -> EvaluatedSpectrum:
        return EvaluatedSpectrum(
            axis=self.axis,
            quantity=self.quantity,
            freq_hz=self.freq_hz,
            value=self.value,
            source_kind="variation",
            conversions=(f"variation: {self.record.method}",),
        )

    def to_continuous_spectrum(self) -> ContinuousSpectrum:
        """The combined spectrum as a model (``psd``, ``narrowband_rms`` or ``amplitude_phase`` form
        without phases), recording the variation method."""
        forms = {"psd": "psd", "narrowband_rms": "narrowband_rms", "amplitude_0p": "amplitude_phase"}
        if self.quantity.kind not in forms:
            raise ValueError(f"a {self.quantity.describe()} spectrum is not a continuous-spectrum model form")
        if not np.all(np.isfinite(self.value)):
            raise ValueError("the combined spectrum has undefined (NaN) bins; it cannot be stored as a model")
        return ContinuousSpectrum(
            axis=self.axis,
            unit=self.quantity.unit,
            form=forms[self.quantity.kind],  # type: ignore[arg-type]
            freq_hz=tuple(float(f) for f in self.freq_hz),
            values=tuple(float(v) for v in self.value),
            delta_f_hz=self.quantity.delta_f_hz,
            variation=self.record,
        )


def combine_spectra(
    spectra: Sequence[EvaluatedSpectrum],
    *,
    method: VariationMethod,
    k_sigma: float | None = None,
    factor: float | None = None,
    percent: float | None = None,
    nominal: NominalName | int | None = None,
) -> SpectrumVariation:
    """Combine spectra of one axis bin by bin (table 6.3.5-1).

    Parameters
    ----------
    spectra : sequence of EvaluatedSpectrum
        One per unit / run, same axis, quantity (with Δf) and grid.
    method : {"worst-case", "margin", "mean+k-sigma", "rms"}
    k_sigma : float
        k of ``mean + k·σ`` (required for that method; the table's examples are 1 and 3).
    factor, percent : float
        Margin ``× factor`` (≥ 1) or ``+ percent`` % (≥ 0); exactly one, for ``"margin"``.
    nominal : {"mean", "median", "worst-case"} or int
        Nominal of the margin: a statistic of the inputs or the index of the nominal input.

    Returns
    -------
    SpectrumVariation

    Raises
    ------
    ValueError
        Empty input; axes, quantities or grids that differ; NaN bins; method parameters missing or not
        applicable.
    """
    items = list(spectra)
    m = _validate_method(
        method, k_sigma=k_sigma, factor=factor, percent=percent, nominal=nominal, n_inputs=len(items)
    )
    first = items[0]
    for i, s in enumerate(items[1:], start=1):
        if s.axis != first.axis:
            raise ValueError(f"spectra[{i}].axis={s.axis!r} differs from spectra[0].axis={first.axis!r}")
        if not s.quantity.matches(first.quantity):
            raise ValueError(
                f"spectra[{i}] is {s.quantity.describe()} but spectra[0] is {first.quantity.describe()}: "
                "combine like with like"
            )
        if s.freq_hz.shape != first.freq_hz.shape or not np.allclose(
            s.freq_hz, first.freq_hz, rtol=GRID_RTOL, atol=0.0
        ):
            raise ValueError(
                f"spectra[{i}] has {s.freq_hz.size} bins up to {s.freq_hz[-1]:g} Hz, spectra[0] {first.freq_hz.size} "
                f"up to {first.freq_hz[-1]:g} Hz: compute them on one grid"
            )
    stacked = np.stack([s.value for s in items], axis=0)
    if not np.all(np.isfinite(stacked)):
        raise ValueError("the spectra hold NaN/inf bins; restrict them to the band where all are defined")
    present = np.ones(stacked.shape, dtype=np.bool_)
    value = _combine(stacked, present, m)
    mean, sigma = _mean_sigma(stacked, present)
    record = VariationRecord(
        method=m.method,
        n_inputs=len(items),
        k_sigma=m.k_sigma,
        factor=m.factor,
        percent=m.percent,
        nominal=_nominal_label(m.nominal),
        basis="bins",
    )
    return SpectrumVariation(
        axis=first.axis,
        quantity=first.quantity,
        freq_hz=first.freq_hz,
        value=value,
        inputs=stacked,
        mean=mean,
        sigma=sigma,
        record=record,
        family=METHOD_FAMILY[m.method],
    )


# ----------------------------------------------------------------------------------------------- per line


def _tolerance(tolerance_hz: float, tolerance_rel: float) -> tuple[float, float]:
    for name, value in (("tolerance_hz", tolerance_hz), ("tolerance_rel", tolerance_rel)):
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not math.isfinite(value)
            or value < 0
        ):
            raise ValueError(f"{name}={value!r} must be a finite number >= 0")
    if tolerance_hz == 0.0 and tolerance_rel == 0.0:
        raise ValueError("give tolerance_hz or tolerance_rel > 0 to match lines by frequency")
    return float(tolerance_hz), float(tolerance_rel)


def match_lines(
    freq_sets: Sequence[ArrayLike], *, tolerance_hz: float = 0.0, tolerance_rel: float = 0.0
) -> NDArray[np.int64]:
    """Match lines of several sets by frequency (see the module notes).

    Parameters
    ----------
    freq_sets : sequence of array_like
        Line frequencies [Hz] of each set.
    tolerance_hz, tolerance_rel : float
        Two lines match when ``|f − f_group| ≤ max(tolerance_hz, tolerance_rel·f_group)``.

    Returns
    -------
    NDArray[np.int64]
        ``(n_groups, n_sets)``: index of the group's line in each set, −1 where the set has none; groups by
        increasing mean frequency.
    """
    tol_hz, tol_rel = _tolerance(tolerance_hz, tolerance_rel)
    sets = [np.asarray(f, dtype=np.float64).ravel() for f in freq_sets]
    if not sets:
        raise ValueError("freq_sets is empty")
    n_sets = len(sets)
    members: list[list[int]] = []
    sums: list[float] = []
    counts: list[int] = []
    for s, freqs in enumerate(sets):
        if not np.all(np.isfinite(freqs)):
            raise ValueError(f"freq_sets[{s}] holds non-finite frequencies")
        refs = np.array([sums[g] / counts[g] for g in range(len(members))], dtype=np.float64)
        pairs: list[tuple[float, int, int]] = []
        for j, f in enumerate(freqs):
            if refs.size == 0:
                break
            dist = np.abs(refs - f)
            limit = np.maximum(tol_hz, tol_rel * refs)
            for group in np.flatnonzero(dist <= limit * (1 + 1e-12)):
                pairs.append((float(dist[group]), int(group), j))
        pairs.sort()
        used_g: set[int] = set()
        used_j: set[int] = set()
        for _, g, j in pairs:
            if g in used_g or j in used_j:
                continue
            used_g.add(g)
            used_j.add(j)
            members[g][s] = j
            sums[g] += float(freqs[j])
            counts[g] += 1
        for j, f in enumerate(freqs):
            if j not in used_j:
                row = [-1] * n_sets
                row[s] = j
                members.append(row)
                sums.append(float(f))
                counts.append(1)
    if not members:
        return np.zeros((0, n_sets), dtype=np.int64)
    means = np.array(sums) / np.array(counts)
    order = np.argsort(means, kind="stable")
    return np.asarray(members, dtype=np.int64)[order]


@dataclass(frozen=True)
class UnmatchedLine:
    """A line group missing from some sets: its mean frequency and the sets that have it."""

    freq_hz: float
    present_in: tuple[int, ...]


@dataclass(frozen=True)
class LineVariation:
    """Per-line combination of several line sets of one axis.

    Attributes
    ----------
    axis : str
    quantity : SpectralQuantity
        ``line_0p`` or ``line_rms``, of the inputs and of ``value``.
    freq_hz : NDArray[np.float64]
        ``(n_groups,)`` mean frequency of each matched group [Hz].
    freq_spread_hz : NDArray[np.float64]
        ``(n_groups,)`` max − min of the matched frequencies [Hz].
    value : NDArray[np.float64]
        ``(n_groups,)`` combined amplitude (NaN where undefined).
    members : NDArray[np.int64]
        ``(n_groups, n_inputs)`` index of each group's line in each input, −1 where missing.
    amplitudes : NDArray[np.float64]
        ``(n_groups, n_inputs)`` the matched amplitudes, NaN where missing.
    n_present : NDArray[np.int64]
        ``(n_groups,)`` inputs that have the line.
    unmatched : tuple[UnmatchedLine, ...]
        Groups missing from at least one input.
    undefined_hz : tuple[float, ...]
        Groups whose statistic is undefined (e.g. σ of a single value).
    amplitude_meaning : str | None
        Shared meaning of the input amplitudes (``None`` if they differ).
    record : VariationRecord
    family : str
    """

    axis: str
    quantity: SpectralQuantity
    freq_hz: FloatArray
    freq_spread_hz: FloatArray
    value: FloatArray
    members: NDArray[np.int64]
    amplitudes: FloatArray
    n_present: NDArray[np.int64]
    unmatched: tuple[UnmatchedLine, ...]
    undefined_hz: tuple[float, ...]
    amplitude_meaning: str | None
    record: VariationRecord
    family: str

    def to_lines(self) -> EvaluatedLines:
        keep = np.isfinite(self.value)
        return EvaluatedLines(
            axis=self.axis,
            quantity=self.quantity,
            freq_hz=self.freq_hz[keep],
            amplitude=self.value[keep],
            amplitude_meaning=self.amplitude_meaning,
            source_kind="variation",
            conversions=(f"variation: {self.record.method}",),
        )

    def to_line_spectrum(self, *, amplitude_meaning: str | None = None) -> LineSpectrum:
        """The combined lines as a :class:`LineSpectrum` model (no phases) recording the method.

        ``amplitude_meaning`` defaults to the inputs' shared meaning when it is one of the model's
        (``"0-p worst window"``, ``"3sigma"``, ``"rms"``); it must agree with the quantity (rms ↔
        ``line_rms``). Lines whose statistic is undefined are refused.
        """
        if self.undefined_hz:
            raise ValueError(
                f"lines at {', '.join(f'{f:g}' for f in self.undefined_hz)} Hz have no defined value "
                f"({self.record.method} of too few inputs): use missing='zero' or another method"
            )
        meaning = amplitude_meaning if amplitude_meaning is not None else self.amplitude_meaning
        if meaning not in ("0-p worst window", "3sigma", "rms"):
            raise ValueError(
                f"amplitude_meaning={meaning!r}: state what the amplitudes mean ('0-p worst window', '3sigma', 'rms')"
            )
        if (meaning == "rms") != (self.quantity.kind == "line_rms"):
            raise ValueError(f"amplitude_meaning={meaning!r} does not fit {self.quantity.describe()}")
        return LineSpectrum(
            axis=self.axis,
            unit=self.quantity.unit,
            freq_hz=tuple(float(f) for f in self.freq_hz),
            amplitude=tuple(float(v) for v in self.value),
            amplitude_meaning=meaning,  # type: ignore[arg-type]
            variation=self.record,
        )


def combine_lines(
    line_sets: Sequence[EvaluatedLines],
    *,
    method: VariationMethod,
    tolerance_hz: float = 0.0,
    tolerance_rel: float = 0.0,
    k_sigma: float | None = None,
    factor: float | None = None,
    percent: float | None = None,
    nominal: NominalName | int | None = None,
    missing: MissingPolicy = "skip",
) -> LineVariation:
    """Combine line sets of one axis line by line (table 6.3.5-1), matching lines by frequency.

    Parameters
    ----------
    line_sets : sequence of EvaluatedLines
        One per unit / run; same axis and quantity (``line_0p`` or ``line_rms``).
    method, k_sigma, factor, percent, nominal
        As for :func:`combine_spectra`.
    tolerance_hz, tolerance_rel : float
        Matching tolerance (see :func:`match_lines`).
    missing : {"skip", "zero"}
        Statistic over the sets that have a line, or with a missing line counted as 0.

    Returns
    -------
    LineVariation
    """
    items = list(line_sets)
    m = _validate_method(
        method, k_sigma=k_sigma, factor=factor, percent=percent, nominal=nominal, n_inputs=len(items)
    )
    if missing not in ("skip", "zero"):
        raise ValueError(f"missing={missing!r} must be 'skip' or 'zero'")
    first = items[0]
    for i, s in enumerate(items[1:], start=1):
        if s.axis != first.axis:
            raise ValueError(f"line_sets[{i}].axis={s.axis!r} differs from line_sets[0].axis={first.axis!r}")
        if not s.quantity.matches(first.quantity):
            raise ValueError(
                f"line_sets[{i}] is {s.quantity.describe()} but line_sets[0] is {first.quantity.describe()}: "
                "convert explicitly (representations.convert_lines) before combining"
            )
    for i, item in enumerate(items):
        if not np.all(np.isfinite(item.amplitude)):
            raise ValueError(f"line_sets[{i}] holds non-finite amplitudes")
    members = match_lines([s.freq_hz for s in items], tolerance_hz=tolerance_hz, tolerance_rel=tolerance_rel)
    n_groups, n_sets = members.shape
    amps = np.full((n_groups, n_sets), np.nan)
    freqs = np.full((n_groups, n_sets), np.nan)
    for col, lines in enumerate(items):
        have = members[:, col] >= 0
        amps[have, col] = lines.amplitude[members[have, col]]
        freqs[have, col] = lines.freq_hz[members[have, col]]
    present = members >= 0
    n_present = present.sum(axis=1).astype(np.int64)
    if missing == "zero":
        values_in = np.where(present, amps, 0.0).T
        present_in = np.ones((n_sets, n_groups), dtype=np.bool_)
    else:
        values_in = np.nan_to_num(amps, nan=0.0).T
        present_in = present.T
    value = _combine(values_in, present_in, m) if n_groups else np.zeros(0)
    freq_mean = np.nanmean(freqs, axis=1) if n_groups else np.zeros(0)
    spread = (np.nanmax(freqs, axis=1) - np.nanmin(freqs, axis=1)) if n_groups else np.zeros(0)
    unmatched = tuple(
        UnmatchedLine(float(freq_mean[g]), tuple(int(s) for s in np.flatnonzero(present[g])))
        for g in range(n_groups)
        if n_present[g] < n_sets
    )
    undefined = tuple(float(freq_mean[g]) for g in range(n_groups) if not math.isfinite(float(value[g])))
    meanings = {s.amplitude_meaning for s in items}
    record = VariationRecord(
        method=m.method,
        n_inputs=len(items),
        k_sigma=m.k_sigma,
        factor=m.factor,
        percent=m.percent,
        nominal=_nominal_label(m.nominal),
        basis="lines",
        match_tolerance_hz=float(tolerance_hz),
        match_tolerance_rel=float(tolerance_rel),
        missing=missing,
    )
    return LineVariation(
        axis=first.axis,
        quantity=first.quantity,
        freq_hz=np.asarray(freq_mean, dtype=np.float64),
        freq_spread_hz=np.asarray(spread, dtype=np.float64),
        value=np.asarray(value, dtype=np.float64),
        members=members,
        amplitudes=amps,
        n_present=n_present,
        unmatched=unmatched,
        undefined_hz=undefined,
        amplitude_meaning=meanings.pop() if len(meanings) == 1 else None,
        record=record,
        family=METHOD_FAMILY[m.method],
    )


__all__ = [
    "METHOD_FAMILY",
    "VARIATION_METHODS",
    "LineVariation",
    "SpectrumVariation",
    "UnmatchedLine",
    "combine_lines",
    "combine_spectra",
    "match_lines",
]
