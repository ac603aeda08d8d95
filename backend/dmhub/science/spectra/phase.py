"""Phase spectrum ``θ = arg X(f)`` (§6.3.1.1, eq. 6.3.1.1-3)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.spectra.psd import _psd_from_grid
from dmhub.science.spectra.segments import (
    _INTEGER_TOLERANCE,
    ComplexArray,
    FloatArray,
    SegmentGrid,
    _segment_ffts,
    make_segment_grid,
)
from dmhub.science.validate import as_signal, check_fs
from dmhub.science.windows import WindowName


@dataclass(frozen=True)
class PhaseSpectrumResult:
    """Relative phase spectrum ``Δθ(f) = arg⟨X(f)·X*(f_b)⟩`` (eqs. 6.3.1.1-5, -6).

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        Frequencies [Hz].
    phase_rad : NDArray[np.float64]
        ``(..., n_freq)`` relative phase in ``(-π, π]`` [rad]; 0 at the reference bin.
    reference_hz : NDArray[np.float64]
        ``(...)`` reference frequency ``f_b`` per channel [Hz] (a bin frequency).
    reference_bin : NDArray[np.int64]
        ``(...)`` index of the reference bin per channel.
    cross : NDArray[np.complex128]
        ``(..., n_freq)`` segment average ``⟨X(f) X*(f_b)⟩`` of the windowed FFTs (un-normalised).
    grid : SegmentGrid
    reference : str
        ``"psd-maximum"`` or ``"given"``.
    """

    freq_hz: FloatArray
    phase_rad: FloatArray
    reference_hz: FloatArray
    reference_bin: NDArray[np.int64]
    cross: ComplexArray
    grid: SegmentGrid
    reference: str


def phase_spectrum(
    x: ArrayLike,
    fs: float,
    *,
    reference_hz: float | None = None,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
) -> PhaseSpectrumResult:
    """Phase relative to a reference frequency, from segment-averaged cross products (eq. 6.3.1.1-6).

    ``Δθ(f) = tan⁻¹ ⟨Im{X(f)X*(f_b)}⟩ / ⟨Re{X(f)X*(f_b)}⟩`` (four-quadrant). Note that for
    ``f ≠ f_b`` the product rotates by ``2π(f - f_b)·t_start`` from segment to segment; it only
    averages coherently when ``(f - f_b)·step/fs`` is an integer (e.g. harmonics on exact bins).

    Parameters
    ----------
    x, fs, segment_samples, segment_s, overlap, nfft, window, periodic
        As for :func:`psd_welch`.
    reference_hz : float, optional
        ``f_b`` [Hz], rounded to the nearest bin. Default: per channel, the bin of the PSD maximum
        among ``f > 0`` (DC only if it is the only bin), as the manual suggests.

    Returns
    -------
    PhaseSpectrumResult
    """
    fs_value = check_fs(fs)
    signal = as_signal(x)
    grid = make_segment_grid(
        signal.shape[-1],
        fs_value,
        segment_samples=segment_samples,
        segment_s=segment_s,
        overlap=overlap,
        nfft=nfft,
        window=window,
        periodic=periodic,
    )
    lead = signal.shape[:-1]
    x2d = np.ascontiguousarray(signal.reshape(-1, signal.shape[-1]))
    n_channels = x2d.shape[0]
    n_freq = grid.nfft // 2 + 1
    if reference_hz is None:
        psd = _psd_from_grid(x2d, grid, "mean")
        first = 1 if n_freq > 1 else 0
        reference_bin = np.argmax(psd[:, first:], axis=-1).astype(np.int64) + first
        reference = "psd-maximum"
    else:
        nyquist = 0.5 * fs_value
        if not (math.isfinite(reference_hz) and 0 <= reference_hz <= nyquist * (1 + _INTEGER_TOLERANCE)):
            raise ValueError(f"reference_hz={reference_hz!r} must lie in [0, {nyquist:g}] Hz (Nyquist)")
        k = min(round(reference_hz / grid.df_hz), n_freq - 1)
        reference_bin = np.full(n_channels, k, dtype=np.int64)
        reference = "given"
    cross = np.zeros((n_channels, n_freq), dtype=np.complex128)
    rows = np.arange(n_channels)
    for spectra in _segment_ffts(x2d, grid):
        ref = np.conj(spectra[rows, :, reference_bin])  # (channels, block)
        cross += np.einsum("cbf,cb->cf", spectra, ref)
    cross /= grid.n_segments
    return PhaseSpectrumResult(
        freq_hz=grid.freq_hz,
        phase_rad=np.angle(cross).reshape((*lead, n_freq)),
        reference_hz=(reference_bin * grid.df_hz).astype(np.float64).reshape(lead),
        reference_bin=reference_bin.reshape(lead),
        cross=cross.reshape((*lead, n_freq)),
        grid=grid,
        reference=reference,
    )
