"""Labelling: each line matched to the nearest reference frequency within a tolerance (§10.1.2)."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

from dmhub.science.lines.extraction import LineExtraction, LineTable, SpectralLine
from dmhub.science.lines.references import ReferenceFrequency, sum_difference_references


def _match(
    frequency: float,
    references: Sequence[ReferenceFrequency],
    tolerance_hz: float,
    tolerance_rel: float,
) -> ReferenceFrequency | None:
    best: ReferenceFrequency | None = None
    best_error = math.inf
    for ref in references:
        error = abs(frequency - ref.frequency_hz)
        if error <= max(tolerance_hz, tolerance_rel * ref.frequency_hz) and error < best_error:
            best, best_error = ref, error
    return best


def _labelled(line: SpectralLine, ref: ReferenceFrequency) -> SpectralLine:
    return dataclasses.replace(line, label=ref.label, order_h=ref.order_h, reference_hz=ref.frequency_hz)


def label_lines(
    extraction: LineExtraction,
    references: Sequence[ReferenceFrequency],
    *,
    tolerance_hz: float | None = None,
    tolerance_rel: float | None = None,
    sum_difference: bool = True,
) -> LineExtraction:
    """Label every line with the nearest reference frequency within tolerance (§10.1.2.2).

    Parameters
    ----------
    extraction : LineExtraction
        Result of :func:`extract_lines` (earlier labels are replaced).
    references : sequence of ReferenceFrequency
        E.g. ``harmonic_series(speed_hz, 6) + bearing_references(bearing)``. When two references are at
        the same distance, the earlier one wins.
    tolerance_hz, tolerance_rel : float, optional
        A line matches ``f_ref`` when ``|f - f_ref| ≤ max(tolerance_hz, tolerance_rel · f_ref)``. With
        neither given, one bin (``df_hz``).
    sum_difference : bool
        After the first pass, try the still unlabelled lines against the sum and difference tones of the
        references that were found in the same channel (:func:`sum_difference_references`).

    Returns
    -------
    LineExtraction
        A copy with labels, orders and reference frequencies filled in, and the tolerance recorded.
    """
    refs = tuple(references)
    if not refs:
        raise ValueError("references is empty: give at least one ReferenceFrequency")
    for ref in refs:
        if not (math.isfinite(ref.frequency_hz) and ref.frequency_hz >= 0):
            raise ValueError(f"references: {ref.label!r} has frequency_hz={ref.frequency_hz!r}")
    tol_hz = 0.0 if tolerance_hz is None else float(tolerance_hz)
    tol_rel = 0.0 if tolerance_rel is None else float(tolerance_rel)
    if not (math.isfinite(tol_hz) and tol_hz >= 0):
        raise ValueError(f"tolerance_hz={tolerance_hz!r} must be a finite tolerance >= 0 [Hz]")
    if not (math.isfinite(tol_rel) and 0 <= tol_rel < 1):
        raise ValueError(f"tolerance_rel={tolerance_rel!r} must be in [0, 1)")
    if tolerance_hz is None and tolerance_rel is None:
        tol_hz = extraction.df_hz
    tried: list[ReferenceFrequency] = list(refs)
    tables: list[LineTable] = []
    for table in extraction.tables:
        lines = [
            dataclasses.replace(line, label=None, order_h=None, reference_hz=None) for line in table.lines
        ]
        found: list[ReferenceFrequency] = []
        for i, line in enumerate(lines):
            match = _match(line.frequency_hz, refs, tol_hz, tol_rel)
            if match is not None:
                lines[i] = _labelled(line, match)
                if match not in found:
                    found.append(match)
        if sum_difference and len(found) >= 2:
            combos = sum_difference_references(found)
            tried.extend(c for c in combos if c not in tried)
            for i, line in enumerate(lines):
                if line.label is None:
                    combo = _match(line.frequency_hz, combos, tol_hz, tol_rel)
                    if combo is not None:
                        lines[i] = _labelled(line, combo)
        tables.append(LineTable(channel=table.channel, lines=tuple(lines)))
    return dataclasses.replace(
        extraction,
        tables=tuple(tables),
        references=tuple(tried),
        tolerance_hz=tol_hz,
        tolerance_rel=tol_rel,
    )
