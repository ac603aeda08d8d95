"""Representations from analysis results: a Welch PSD (eq. 8.2-3) as a continuous spectrum, a line
table (App. VI) as lines.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    convert_lines,
    convert_spectrum,
)
from dmhub.science.representations.quantities import (
    BIN_QUANTITY_KINDS,
    LINE_QUANTITY_KINDS,
    BinQuantityKind,
    FloatArray,
    LineQuantityKind,
    SpectralQuantity,
)
from dmhub.science.validate import check_choice, check_name


class _PsdLike(Protocol):
    @property
    def freq_hz(self) -> FloatArray: ...

    @property
    def psd(self) -> FloatArray: ...

    @property
    def df_hz(self) -> float: ...

    @property
    def unit(self) -> str: ...


def spectrum_from_psd(
    psd: _PsdLike,
    *,
    axis: str,
    channel: tuple[int, ...] | int = (),
    quantity: BinQuantityKind = "psd",
    unit: str | None = None,
) -> EvaluatedSpectrum:
    """One channel of a :class:`~dmhub.science.spectra.PsdResult` as a measured spectrum: the PSD, or
    the narrowband RMS ``sqrt(PSD·Δf)`` with Δf = ``df_hz`` (``narrowband_rms``, App. VI.2)."""
    check_choice("quantity", quantity, BIN_QUANTITY_KINDS)
    values = np.asarray(psd.psd, dtype=np.float64)
    index = (channel,) if isinstance(channel, int) else tuple(channel)
    try:
        row = values[index]
    except IndexError as exc:
        raise ValueError(
            f"channel={channel!r} is not an index into the PSD's channels {values.shape[:-1]}"
        ) from exc
    if row.ndim != 1:
        raise ValueError(
            f"channel={channel!r} selects shape {row.shape}: index every leading axis of {values.shape}"
        )
    the_unit = check_name("unit", unit if unit is not None else psd.unit)
    spectrum = EvaluatedSpectrum(
        axis=check_name("axis", axis),
        quantity=SpectralQuantity("psd", the_unit),
        freq_hz=np.asarray(psd.freq_hz, dtype=np.float64),
        value=row,
        resolution_hz=float(psd.df_hz),
        source_kind="psd",
    )
    return spectrum if quantity == "psd" else convert_spectrum(spectrum, "narrowband_rms")


class _LineTableLike(Protocol):
    @property
    def frequency_hz(self) -> FloatArray: ...

    @property
    def rms(self) -> FloatArray: ...

    @property
    def labels(self) -> tuple[str | None, ...]: ...


def lines_from_table(
    table: _LineTableLike,
    *,
    axis: str,
    unit: str,
    quantity: LineQuantityKind = "line_rms",
    amplitude_meaning: str = "rms over the record (band power of an averaged PSD)",
) -> EvaluatedLines:
    """A :class:`~dmhub.science.lines.LineTable` (measured lines, band-power rms) as :class:`EvaluatedLines`."""
    check_choice("quantity", quantity, LINE_QUANTITY_KINDS)
    labels = tuple("" if label is None else label for label in table.labels)
    lines = EvaluatedLines(
        axis=check_name("axis", axis),
        quantity=SpectralQuantity("line_rms", check_name("unit", unit)),
        freq_hz=np.asarray(table.frequency_hz, dtype=np.float64),
        amplitude=np.asarray(table.rms, dtype=np.float64),
        amplitude_meaning=amplitude_meaning,
        labels=labels if any(labels) else (),
        source_kind="line_table",
    )
    return convert_lines(lines, quantity)
