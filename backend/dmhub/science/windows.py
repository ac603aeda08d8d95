"""Window functions of the manual's table VI.1-1 and their gains.

The manual (App. VI.1.5.2 (2), table VI.1-1) defines five windows for ``n = 0 … N-1``, all *symmetric*
(``N - 1`` in the denominator):

* rectangular: ``W(n) = 1``
* hanning: ``W(n) = 0.5 - 0.5 cos(2πn/(N-1))``
* hamming: ``W(n) = 0.54 - 0.46 cos(2πn/(N-1))``
* blackman-harris (3-term): ``W(n) = 0.423 - 0.498 cos(2πn/(N-1)) + 0.0792 cos(4πn/(N-1))`` — the
  manual's rounded coefficients (they leave 0.0042 at the ends); scipy's ``blackmanharris`` is the
  4-term window and is *not* used
* flattop: ``W(n) = a0 - a1 cos(2πn/(N-1)) + a2 cos(4πn/(N-1)) - a3 cos(6πn/(N-1)) + a4 cos(8πn/(N-1))``
  with MATLAB's coefficients a = 0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368 (the
  table prints them rounded to 3 digits and cites MATLAB [VI.8]); equal to scipy's ``flattop``

``periodic=True`` replaces ``N - 1`` by ``N`` (the DFT-even form, one sample of an ``N + 1`` symmetric
window dropped), which is what spectral analysis with overlapping segments often prefers; the manual's
default, and ours, is the symmetric form.

All windows are evaluated with :func:`scipy.signal.windows.general_cosine` (Hanning, Hamming and
flattop coincide with ``scipy.signal.windows.hann``, ``hamming`` and ``flattop``; the tests check it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Final, Literal, get_args

import numpy as np
from numpy.typing import NDArray

from dmhub.science._lazy import lazy_module

sp_windows = lazy_module("scipy.signal.windows")

WindowName = Literal["rectangular", "hanning", "hamming", "blackman-harris", "flattop"]

WINDOW_NAMES: Final[tuple[str, ...]] = get_args(WindowName)

#: Cosine-series coefficients ``a_k`` of ``W(n) = Σ_k (-1)^k a_k cos(2πkn/(N-1))`` (table VI.1-1).
COSINE_COEFFICIENTS: Final[dict[str, tuple[float, ...]]] = {
    "rectangular": (1.0,),
    "hanning": (0.5, 0.5),
    "hamming": (0.54, 0.46),
    "blackman-harris": (0.423, 0.498, 0.0792),
    "flattop": (0.21557895, 0.41663158, 0.277263158, 0.083578947, 0.006947368),
}


def validate_window_name(window: str) -> None:
    """Raise ``ValueError`` naming ``window`` unless it is one of :data:`WINDOW_NAMES`."""
    if window not in WINDOW_NAMES:
        raise ValueError(f"window={window!r} is not one of {', '.join(WINDOW_NAMES)}")


def get_window(name: WindowName | str, n: int, *, periodic: bool = False) -> NDArray[np.float64]:
    """Window of table VI.1-1 with ``n`` samples.

    Parameters
    ----------
    name : {"rectangular", "hanning", "hamming", "blackman-harris", "flattop"}
        Window of table VI.1-1.
    n : int
        Number of samples ``N`` (>= 1). ``N = 1`` gives ``[1.0]`` for every window (the formulas are
        undefined there; this is scipy's convention).
    periodic : bool
        ``False`` (default): symmetric form of the table, ``N - 1`` in the denominator.
        ``True``: periodic (DFT-even) form, ``N`` in the denominator.

    Returns
    -------
    NDArray[np.float64]
        ``W(0) … W(N-1)``.
    """
    validate_window_name(name)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n={n!r} must be a positive integer number of samples")
    coefficients = COSINE_COEFFICIENTS[name]
    if name == "rectangular":
        return np.ones(int(n), dtype=np.float64)
    window = sp_windows.general_cosine(int(n), list(coefficients), sym=not periodic)
    return np.asarray(window, dtype=np.float64)


@dataclass(frozen=True)
class WindowProperties:
    """Gains of a window ``w`` of ``N`` samples (App. VI.1.5.2 (2): compensate the power loss for a PSD,
    the coherent gain for line amplitudes).

    Attributes
    ----------
    window, n_samples, periodic
        The window evaluated.
    coherent_gain : float
        ``Σw / N``: the factor by which a bin-centred sine's DFT amplitude is reduced.
    power_gain : float
        ``Σw² / N``: the window's mean power, the manual's ``Power_win / Nfft`` (App. VI.2).
    enbw_bins : float
        Equivalent noise bandwidth ``N Σw² / (Σw)²`` in DFT bins of ``fs / N`` (1.5 for Hanning).
    enbw_hz : float | None
        ``fs Σw² / (Σw)²`` [Hz] when ``fs_hz`` was given (independent of zero padding).
    fs_hz : float | None
        Sampling frequency used for ``enbw_hz``.
    """

    window: str
    n_samples: int
    periodic: bool
    coherent_gain: float
    power_gain: float
    enbw_bins: float
    enbw_hz: float | None
    fs_hz: float | None


def window_properties(
    name: WindowName | str, n: int, *, periodic: bool = False, fs_hz: float | None = None
) -> WindowProperties:
    """Coherent gain, power gain and equivalent noise bandwidth of a window of table VI.1-1.

    Parameters
    ----------
    name, n, periodic
        As for :func:`get_window`.
    fs_hz : float, optional
        Sampling frequency [Hz]; when given, ``enbw_hz`` is filled in.

    Returns
    -------
    WindowProperties
    """
    if fs_hz is not None and not (math.isfinite(fs_hz) and fs_hz > 0):
        raise ValueError(f"fs_hz={fs_hz!r} must be a positive finite sampling frequency")
    w = get_window(name, n, periodic=periodic)
    sum_w = float(np.sum(w))
    sum_w2 = float(np.dot(w, w))
    enbw_bins = len(w) * sum_w2 / sum_w**2
    return WindowProperties(
        window=str(name),
        n_samples=int(n),
        periodic=periodic,
        coherent_gain=sum_w / len(w),
        power_gain=sum_w2 / len(w),
        enbw_bins=enbw_bins,
        enbw_hz=None if fs_hz is None else float(fs_hz) * sum_w2 / sum_w**2,
        fs_hz=None if fs_hz is None else float(fs_hz),
    )
