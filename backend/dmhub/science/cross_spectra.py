"""The cross-spectral matrix of several channels (the six components Fx … Mz) and the relative phase
between axes (§6.3.1.1, eq. 6.3.1.1-5/6; App. VI eq. VI.1.3-10).

A continuous model per axis (a PSD per component) says nothing about how the axes move together; a
system analysis that applies the six components at once needs their cross spectra. Per frequency bin f_k
the one-sided cross-spectral matrix is

    S_ij(f_k) = c_k ⟨X_i*(f_k) · X_j(f_k)⟩ / (fs Σw²),     c_k = 1 at DC and Nyquist, 2 elsewhere,

the Welch average of the segment products on the :func:`~dmhub.science.spectra.psd_welch` grid — the
``X*·Y`` convention of ``scipy.signal.csd(x_i, x_j)`` (:func:`~dmhub.science.spectra.csd_welch`). Its
diagonal is the PSD of each channel (``S_ii = psd_welch(x_i)``); it is Hermitian (``S_ji = S_ij*``) and
positive semi-definite in every bin (a mean of rank-one matrices ``X Xᴴ`` with positive weights). The
**relative phase** of axis j against axis i is ``θ_ij(f) = arg S_ij(f)`` [rad]: for ``x_j(t) = a·x_i(t − τ)``
it is ``−2π f τ`` and ``|S_ij| = a·S_ii``.

**Over several units** (§6.3.5) the matrices are averaged bin by bin, ``S̄ = (1/N) Σ_u S_u`` — the mean
keeps the matrix Hermitian and positive semi-definite, and its diagonal is the mean PSD. The worst-case
rules of table 6.3.5-1 (envelope, margin, mean + kσ) apply to the auto spectra, not to off-diagonal
terms: a per-element maximum of complex numbers is not defined, and an element-wise envelope of
magnitudes with some phase need not be positive semi-definite. When a model's auto spectra were combined
by a worst-case rule, its cross spectra are the **mean** matrix and its coherence
``|S̄_ij|²/(S̄_ii S̄_jj)`` is what is kept: scale the matrix as ``D·C̄·D`` with ``D = diag(sqrt(E_i/S̄_ii))``
to put it on the worst-case diagonals ``E_i`` — that keeps positive semi-definiteness
(:func:`rescale_to_auto_spectra`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any, Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.spectra.segments import _one_sided_factor, _segment_ffts, make_segment_grid
from dmhub.science.windows import WindowName

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]

#: Relative grid tolerance when matrices of several units are averaged.
GRID_RTOL: Final[float] = 1e-9


@dataclass(frozen=True)
class CrossSpectralMatrix:
    """The one-sided cross-spectral matrix of n channels.

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        ``(n_freq,)`` [Hz].
    csd : NDArray[np.complex128]
        ``(n_freq, n, n)``: ``csd[k, i, j] = S_ij(f_k)`` [unit_i·unit_j/Hz], ``X_i*·X_j`` convention.
    channels : tuple[str, ...]
        ``(n,)`` names (axes).
    units : tuple[str, ...]
        ``(n,)`` the unit of each channel.
    df_hz : float
        Bin spacing [Hz].
    n_averaged : int
        Segments averaged (one unit) or units averaged (:func:`mean_matrix`).
    rule : str
        How it was obtained (``"welch"``, ``"mean over N units"`` …).
    """

    freq_hz: FloatArray
    csd: ComplexArray
    channels: tuple[str, ...]
    units: tuple[str, ...]
    df_hz: float
    n_averaged: int
    rule: str = "welch"

    def __post_init__(self) -> None:
        n = len(self.channels)
        if self.csd.ndim != 3 or self.csd.shape[1:] != (n, n) or self.csd.shape[0] != self.freq_hz.size:
            raise ValueError(
                f"csd has shape {self.csd.shape}: expected ({self.freq_hz.size}, {n}, {n}) for "
                f"{self.freq_hz.size} bins and channels {list(self.channels)}"
            )
        if len(self.units) != n:
            raise ValueError(f"units has {len(self.units)} entries but there are {n} channels")

    @property
    def psd(self) -> FloatArray:
        """``(n, n_freq)`` the diagonal, each channel's PSD [unit²/Hz]."""
        return np.asarray(np.real(np.diagonal(self.csd, axis1=1, axis2=2)).T, dtype=np.float64)

    def relative_phase(self) -> FloatArray:
        """``(n_freq, n, n)`` ``θ_ij = arg S_ij`` [rad] in (−π, π] (0 on the diagonal)."""
        return np.asarray(np.angle(self.csd), dtype=np.float64)

    def coherence(self) -> FloatArray:
        """``(n_freq, n, n)`` ``|S_ij|²/(S_ii S_jj)`` in [0, 1] (NaN where an auto spectrum is 0)."""
        d = self.psd.T
        denominator = d[:, :, None] * d[:, None, :]
        with np.errstate(divide="ignore", invalid="ignore"):
            value = np.where(
                denominator > 0, np.abs(self.csd) ** 2 / np.where(denominator > 0, denominator, 1), np.nan
            )
        return np.asarray(value, dtype=np.float64)

    def pair(self, i: str, j: str) -> ComplexArray:
        """``(n_freq,)`` ``S_ij`` by channel names."""
        a, b = self.channels.index(i), self.channels.index(j)
        return np.asarray(self.csd[:, a, b], dtype=np.complex128)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``real`` and ``imag`` as ``[n_freq][n][n]`` lists (the model document's layout)."""
        return {
            "channels": list(self.channels),
            "units": list(self.units),
            "freq_hz": self.freq_hz.tolist(),
            "real": self.csd.real.tolist(),
            "imag": self.csd.imag.tolist(),
            "df_hz": self.df_hz,
            "n_averaged": self.n_averaged,
            "rule": self.rule,
            "convention": "S_ij = one-sided <X_i* X_j>, unit_i·unit_j/Hz",
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> CrossSpectralMatrix:
        real = np.asarray(data["real"], dtype=np.float64)
        imag = np.asarray(data["imag"], dtype=np.float64)
        return cls(
            freq_hz=np.asarray(data["freq_hz"], dtype=np.float64),
            csd=np.asarray(real + 1j * imag, dtype=np.complex128),
            channels=tuple(data["channels"]),
            units=tuple(data["units"]),
            df_hz=float(data["df_hz"]),
            n_averaged=int(data["n_averaged"]),
            rule=str(data.get("rule", "welch")),
        )


def cross_spectral_matrix(
    x: ArrayLike,
    fs: float,
    *,
    channels: Sequence[str],
    units: Sequence[str] | None = None,
    segment_samples: int | None = None,
    segment_s: float | None = None,
    overlap: float = 0.5,
    nfft: int | None = None,
    window: WindowName = "hanning",
    periodic: bool = False,
) -> CrossSpectralMatrix:
    """The cross-spectral matrix of the rows of ``x`` (module docstring; eq. VI.1.3-10).

    Parameters
    ----------
    x : array_like
        ``(n, n_samples)`` real signals [unit_i].
    fs : float
        Sampling frequency [Hz].
    channels, units : sequence of str
        Names and units of the rows.
    segment_samples, segment_s, overlap, nfft, window, periodic
        The segment grid of :func:`~dmhub.science.spectra.psd_welch` (mean averaging).

    Raises
    ------
    ValueError
        ``x`` not 2-D or not finite, names that do not match the rows, and the grid's own errors.
    """
    data = np.asarray(x, dtype=np.float64)
    if data.ndim != 2 or data.shape[0] < 1:
        raise ValueError(f"x has shape {data.shape}: give (n_channels, n_samples)")
    if not np.all(np.isfinite(data)):
        raise ValueError("x must be finite")
    names = tuple(str(c) for c in channels)
    if len(names) != data.shape[0]:
        raise ValueError(f"channels has {len(names)} names but x has {data.shape[0]} rows")
    unit_names = tuple(units) if units is not None else ("",) * len(names)
    grid = make_segment_grid(
        data.shape[-1],
        float(fs),
        segment_samples=segment_samples,
        segment_s=segment_s,
        overlap=overlap,
        nfft=nfft,
        window=window,
        periodic=periodic,
    )
    n_freq = grid.nfft // 2 + 1
    total = np.zeros((n_freq, data.shape[0], data.shape[0]), dtype=np.complex128)
    # the segment FFTs of psd_welch itself, so that the diagonal is its PSD to round-off
    for block in _segment_ffts(np.ascontiguousarray(data), grid):
        total += np.einsum("isk,jsk->kij", np.conj(block), block)
    csd = total * (_one_sided_factor(grid) / grid.n_segments)[:, None, None]
    return CrossSpectralMatrix(
        freq_hz=np.asarray(grid.freq_hz, dtype=np.float64),
        csd=np.asarray(csd, dtype=np.complex128),
        channels=names,
        units=unit_names,
        df_hz=grid.fs_hz / grid.nfft,
        n_averaged=grid.n_segments,
    )


def mean_matrix(matrices: Sequence[CrossSpectralMatrix]) -> CrossSpectralMatrix:
    """``S̄ = (1/N) Σ_u S_u`` over units on one grid with the same channels and units (module docstring)."""
    if not matrices:
        raise ValueError("give at least one cross-spectral matrix")
    first = matrices[0]
    for i, m in enumerate(matrices[1:], start=1):
        if m.channels != first.channels or m.units != first.units:
            raise ValueError(
                f"matrix {i} has channels {m.channels} {m.units}, the first {first.channels} {first.units}"
            )
        if m.freq_hz.shape != first.freq_hz.shape or not np.allclose(
            m.freq_hz, first.freq_hz, rtol=GRID_RTOL, atol=0.0
        ):
            raise ValueError(
                f"matrix {i} is on another frequency grid: compute every unit with the same segment grid"
            )
    mean = np.mean(np.stack([m.csd for m in matrices]), axis=0)
    return replace(
        first,
        csd=np.asarray(mean, dtype=np.complex128),
        n_averaged=len(matrices),
        rule=f"mean over {len(matrices)} units",
    )


def rescale_to_auto_spectra(matrix: CrossSpectralMatrix, psd: ArrayLike) -> CrossSpectralMatrix:
    """``D·S·D`` with ``D = diag(sqrt(E_i/S_ii))``: the same coherence and phases on the auto spectra
    ``psd`` (``(n, n_freq)``, e.g. the worst-case envelope of the units); positive semi-definite stays so.
    Bins where ``S_ii = 0`` are left at 0."""
    target = np.asarray(psd, dtype=np.float64)
    if target.shape != matrix.psd.shape:
        raise ValueError(f"psd has shape {target.shape}, the matrix's diagonal {matrix.psd.shape}")
    if np.any(target < 0) or not np.all(np.isfinite(target)):
        raise ValueError("psd must be finite and >= 0")
    own = matrix.psd
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.where(own > 0, np.sqrt(target / np.where(own > 0, own, 1.0)), 0.0).T  # (n_freq, n)
    csd = matrix.csd * d[:, :, None] * d[:, None, :]
    return replace(
        matrix, csd=np.asarray(csd, dtype=np.complex128), rule=f"{matrix.rule}, rescaled to the auto spectra"
    )


__all__ = [
    "CrossSpectralMatrix",
    "cross_spectral_matrix",
    "mean_matrix",
    "rescale_to_auto_spectra",
]
