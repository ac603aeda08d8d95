"""Names shared by the line modules (App. VI, §10.1.2): literals, window main-lobe widths, lazy scipy."""

from __future__ import annotations

from typing import Final, Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from dmhub.science._lazy import lazy_callable

median_filter = lazy_callable("scipy.ndimage", "median_filter")
uniform_filter1d = lazy_callable("scipy.ndimage", "uniform_filter1d")
least_squares = lazy_callable("scipy.optimize", "least_squares")
find_peaks = lazy_callable("scipy.signal", "find_peaks")

RefineMethod = Literal["centroid", "parabolic-log"]
FloorEstimator = Literal["mean", "median"]
RotatingRing = Literal["inner", "outer"]

#: Main-lobe half width [bins, no zero padding] used for the band power of a line, per window of
#: table VI.1-1: the first null of the window's transform is at ±1 (rectangular), ±2 (Hanning, Hamming),
#: ±3 (3-term Blackman-Harris), ±5 bins (5-term flattop).
MAIN_LOBE_HALF_WIDTH_BINS: Final[dict[str, int]] = {
    "rectangular": 1,
    "hanning": 2,
    "hamming": 2,
    "blackman-harris": 3,
    "flattop": 5,
}


class PsdLike(Protocol):
    """What :func:`extract_lines` needs of a :class:`dmhub.science.spectra.PsdResult`."""

    @property
    def freq_hz(self) -> NDArray[np.float64]: ...

    @property
    def psd(self) -> NDArray[np.float64]: ...

    @property
    def df_hz(self) -> float: ...

    @property
    def window(self) -> str: ...

    @property
    def nfft(self) -> int: ...

    @property
    def segment_samples(self) -> int: ...

    @property
    def unit(self) -> str: ...
