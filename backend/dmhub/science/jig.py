"""A jig correction Q applied to the spectra of the six dynamometer outputs (eq. 7.2.1.1-8, §10.4.3.3).

The dynamometer measures F₁ (Fx, Fy, Fz, Mx, My, Mz at its reference point, through the jig); the
interface forces are ``W(ω) = Q(ω)·F₁(ω)`` (:func:`dmhub.science.sensors.apply_jig_correction`). On
power spectra that is the congruence of the 6×6 cross-spectral matrix,

    S_WW(f) = Q(f) · S_FF(f) · Q(f)ᴴ,       S_FF[i, j] = ⟨F_i F_j*⟩,

whose diagonal is the corrected PSD of each axis (:func:`apply_jig_to_psd`, ``mode="matrix"``). When only
the per-axis gains are known (the paddle-drive case of §10.4.3.3) the correction is ``|Q_ii|²`` on each
axis's PSD (``mode="per-axis-gain"``).
"""

from __future__ import annotations

from typing import Literal, TypedDict

import numpy as np
from numpy.typing import NDArray

from dmhub.science import sensors as sci_sensors
from dmhub.science import spectra as sci_spectra
from dmhub.science.windows import WindowName

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
JigMode = Literal["matrix", "per-axis-gain"]

#: The six interface channels a jig correction Q applies to, in the order of Q's rows and columns.
INTERFACE_CHANNELS: tuple[tuple[str, str], ...] = (
    ("Fx", "force"),
    ("Fy", "force"),
    ("Fz", "force"),
    ("Mx", "torque"),
    ("My", "torque"),
    ("Mz", "torque"),
)


class WelchGrid(TypedDict):
    """The segment grid of :func:`dmhub.science.spectra.psd_welch` the spectra are computed on."""

    segment_samples: int
    nfft: int
    overlap: float
    window: WindowName


def cross_spectral_matrix(x: FloatArray, fs: float, grid: WelchGrid) -> ComplexArray:
    """``S[i, j] = ⟨F_i F_j*⟩`` of the rows of ``x``, shape ``(n, n, n_freq)`` [unit_i·unit_j/Hz].

    Mean-averaged Welch cross-spectra (:func:`dmhub.science.spectra.csd_welch`, which gives
    ``⟨F_i* F_j⟩`` = ``scipy.signal.csd(x_i, x_j)``) of each row against itself and the rows after it; the
    lower triangle follows by Hermitian symmetry: n (n + 1) channel FFTs instead of 2 n², and no
    (n, n, samples) copy of the signal. The diagonal is :func:`~dmhub.science.spectra.psd_welch` of each
    row.

    Raises
    ------
    ValueError
        ``x`` not 2-D with at least one row, and the grid's own errors.
    """
    data = np.asarray(x, dtype=np.float64)
    if data.ndim != 2 or data.shape[0] < 1:
        raise ValueError(f"x has shape {data.shape}: give (n_channels, n_samples)")
    n = data.shape[0]
    out: ComplexArray | None = None
    for i in range(n):
        c = sci_spectra.csd_welch(data[i], data[i:], fs, **grid).csd  # (n - i, n_freq): ⟨F_i* F_j⟩, j ≥ i
        if out is None:
            out = np.empty((n, n, c.shape[-1]), dtype=np.complex128)
        out[i, i:] = np.conj(c)
        out[i + 1 :, i] = c[1:]
    assert out is not None
    return out


def congruence(q: ComplexArray, s: ComplexArray) -> ComplexArray:
    """``Q·S·Qᴴ`` per bin: ``q`` (n_freq, 6, 6), ``s`` (6, 6, n_freq) → (6, 6, n_freq)."""
    qs = np.stack([sci_sensors.apply_jig_correction(q, s[:, j, :]) for j in range(6)], axis=1)
    return np.stack([sci_sensors.apply_jig_correction(q, np.conj(qs[j, :, :])) for j in range(6)], axis=1)


def apply_jig_to_psd(
    x: FloatArray,
    fs: float,
    grid: WelchGrid,
    q: ComplexArray,
    mode: JigMode | str,
    *,
    psd: sci_spectra.PsdResult | None = None,
) -> tuple[FloatArray, FloatArray]:
    """The PSDs ``(6, n_freq)`` of the six dynamometer outputs F₁ before and after W = Q·F₁
    (eq. 7.2.1.1-8).

    Parameters
    ----------
    x : (6, n_samples) array
        Fx, Fy, Fz, Mx, My, Mz in this order (the rows and columns of Q) [N, N m].
    fs : float
        Sampling frequency [Hz].
    grid : WelchGrid
        The segment grid (segment, nfft, overlap, window) of the spectra; ``q`` is on its frequencies.
    q : (n_freq, 6, 6) complex array
        Q on the grid ``rfftfreq(nfft, 1/fs)``.
    mode : {"matrix", "per-axis-gain"}
        ``"matrix"``: S_WW = Q S_FF Qᴴ on the cross-spectral matrix (:func:`cross_spectral_matrix`); the
        corrected PSD is its diagonal, "before" the diagonal of S_FF. ``"per-axis-gain"``: |Q_ii| on each
        axis's narrowband RMS, i.e. |Q_ii|² on its PSD; "before" is ``psd`` (``psd_welch(x)`` when not
        given).

    Raises
    ------
    ValueError
        An unknown ``mode``, shapes that do not match, non-finite values.
    """
    if mode not in ("matrix", "per-axis-gain"):
        raise ValueError(f"mode {mode!r} is not 'matrix' or 'per-axis-gain'")
    df = fs / grid["nfft"]
    if mode == "matrix":
        s_ff = cross_spectral_matrix(x, fs, grid)
        qsqh = congruence(q, s_ff)
        before = np.real(np.diagonal(s_ff, axis1=0, axis2=1)).T.copy()
        after = np.real(np.diagonal(qsqh, axis1=0, axis2=1)).T.copy()
        return before, after
    psd0 = psd if psd is not None else sci_spectra.psd_welch(x, fs, **grid)
    narrow0 = sci_spectra.narrowband_rms(psd0).rms
    gains = np.abs(np.diagonal(q, axis1=1, axis2=2))
    corrected = np.abs(sci_sensors.apply_jig_correction(gains, narrow0))
    return np.asarray(psd0.psd, dtype=np.float64), np.asarray(corrected**2 / df, dtype=np.float64)


__all__ = [
    "INTERFACE_CHANNELS",
    "JigMode",
    "WelchGrid",
    "apply_jig_to_psd",
    "congruence",
    "cross_spectral_matrix",
]
