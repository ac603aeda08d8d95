"""Field checks and line helpers shared by the dynamics-model kinds (§6.3.3)."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Any, Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.representations.evaluated import EvaluatedLines, EvaluatedSpectrum, lines_to_narrowband
from dmhub.science.representations.quantities import FloatArray
from dmhub.science.validate import check_choice, check_finite, check_non_negative, check_positive

#: Line amplitudes at or below this fraction of the largest are numerical zeros and are not listed.
_ZERO_LINE: Final[float] = 1e-12


def _floats(
    name: str,
    values: object,
    *,
    positive: bool = False,
    non_negative: bool = False,
    increasing: bool = False,
    min_size: int = 0,
) -> tuple[float, ...]:
    if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
        raise ValueError(f"{name} must be a list of numbers, got {values!r}")
    out = tuple(check_finite(f"{name}[{i}]", v) for i, v in enumerate(values))
    if len(out) < min_size:
        raise ValueError(f"{name} must hold at least {min_size} value(s), got {len(out)}")
    if positive and any(v <= 0.0 for v in out):
        raise ValueError(f"{name} must be > 0, got min {min(out)!r}")
    if non_negative and any(v < 0.0 for v in out):
        raise ValueError(f"{name} must be >= 0, got min {min(out)!r}")
    if increasing and any(b <= a for a, b in itertools.pairwise(out)):
        raise ValueError(f"{name} must be strictly increasing")
    return out


def _optional_floats(name: str, values: object, size: int, size_of: str) -> tuple[float, ...] | None:
    if values is None:
        return None
    out = _floats(name, values)
    if len(out) != size:
        raise ValueError(f"{name} has {len(out)} values but {size_of} has {size}")
    return out


def _labels(values: object, size: int, size_of: str) -> tuple[str, ...]:
    if isinstance(values, str) or not isinstance(values, Sequence):
        raise ValueError(f"labels must be a list of strings, got {values!r}")
    out = tuple(str(v) for v in values)
    if out and len(out) != size:
        raise ValueError(f"labels has {len(out)} entries but {size_of} has {size}")
    return out


def _speed_range(lo: object, hi: object) -> tuple[float | None, float | None]:
    low = None if lo is None else check_non_negative("speed_min_rad_s", lo)
    high = None if hi is None else check_positive("speed_max_rad_s", hi)
    if low is not None and high is not None and low >= high:
        raise ValueError(f"speed_min_rad_s={low!r} must be below speed_max_rad_s={high!r}")
    return low, high


def _tuple_or_none(values: Any) -> tuple[float, ...] | None:
    return None if values is None else tuple(values)


def _random_phases(n: int, phase_seed: int | None) -> FloatArray | None:
    if phase_seed is None:
        return None
    if isinstance(phase_seed, bool) or not isinstance(phase_seed, (int, np.integer)):
        raise ValueError(f"phase_seed={phase_seed!r} must be an integer")
    return np.random.default_rng(int(phase_seed)).uniform(0.0, 2.0 * math.pi, size=n)


def _narrowband(
    kind: str,
    lines: EvaluatedLines,
    *,
    quantity: str,
    freq_hz: ArrayLike | None,
    delta_f_hz: float | None,
) -> EvaluatedSpectrum:
    check_choice("quantity", quantity, ("psd", "narrowband_rms"))
    if quantity == "psd":
        raise ValueError(
            f"a {kind} predicts lines (δ functions in frequency): it has no psd [unit²/Hz]; "
            "evaluate it as narrowband_rms with a Δf or as lines (line_0p / line_rms)"
        )
    if freq_hz is None:
        raise ValueError("freq_hz is required: give the frequency grid [Hz] to evaluate on")
    return lines_to_narrowband(lines, freq_hz=freq_hz, delta_f_hz=delta_f_hz)


def _nonzero(amplitude: FloatArray) -> NDArray[np.bool_]:
    top = float(np.max(amplitude)) if amplitude.size else 0.0
    return (
        np.asarray(amplitude > _ZERO_LINE * top, dtype=np.bool_)
        if top > 0.0
        else np.zeros(amplitude.shape, dtype=np.bool_)
    )
