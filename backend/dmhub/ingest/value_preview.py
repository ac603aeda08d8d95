"""The first values of every raw channel of a file, as the file stores them (before any unit conversion):
what the mapping step shows beside each column so that a person sees which column is time, which is a
force, and in what magnitude. Read through the reader's :class:`~.base.BlockSource`, so every format with
raw channels (CSV, HDF5, MAT, TDMS, UFF, NPZ) gives the same answer shape."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from .base import IngestError, RawLayout

PREVIEW_ROWS = 8
"""Values per channel shown in the mapping step."""


def _read(layout: RawLayout, indices: list[int], take: int) -> NDArray[np.float64] | None:
    try:
        block = next(iter(layout.source.iter_raw(indices, take, 0, take)), None)
    except (IngestError, ValueError, IndexError, OSError):
        return None
    if block is None:
        return None
    return np.asarray(block, dtype=np.float64).reshape(len(indices), -1)[:, :take]


def first_values(layout: RawLayout, rows: int = PREVIEW_ROWS) -> dict[str, list[float | None]]:
    """``{raw key: its first ``rows`` values}`` (fewer for a shorter channel; a value that is not finite,
    or a channel that cannot be read, is ``None`` — the refusal itself says why). No unit conversion.
    Channels of one length are read in one pass (a wide CSV file is parsed once, not once a column)."""
    groups: dict[int, list[int]] = {}
    for index, raw in enumerate(layout.raw_channels):
        n = raw.n_samples if raw.n_samples is not None else layout.n_samples
        groups.setdefault(rows if n is None else max(0, min(rows, n)), []).append(index)
    values: dict[int, list[float | None]] = {}
    for take, indices in groups.items():
        if take == 0:
            values.update({i: [] for i in indices})
            continue
        block = _read(layout, indices, take)
        for j, index in enumerate(indices):
            row = block[j] if block is not None else _one(layout, index, take)
            values[index] = (
                [None] * take
                if row is None
                else [float(v) if math.isfinite(v) else None for v in row.tolist()]
            )
    return {raw.key: values[i] for i, raw in enumerate(layout.raw_channels)}


def _one(layout: RawLayout, index: int, take: int) -> NDArray[np.float64] | None:
    block = _read(layout, [index], take)
    return None if block is None else block[0]
