"""Signal-to-noise against background-noise runs (§7.3.1).

§7.3.1 asks for the background noise to be measured before and after the operating run and for an
adequate S/N to be shown, so that the result of the run can be trusted. Per frequency bin:

* background ``B_k = max_j PSD_bg,j(f_k)`` — the larger of the runs before and after (any number of
  background runs may be given);
* ``S/N_k = 10·log10(PSD_op(f_k) / B_k)`` [dB] (a power ratio; +inf where ``B_k = 0 < PSD_op``, NaN where
  both are 0);
* assessable where ``S/N_k ≥ threshold_db`` — the bins in which the operating spectrum says something
  about the device rather than about the test set-up;
* optionally the power subtraction ``max(PSD_op - B_k, 0)`` with the bins where it was clipped at 0.

The spectra must be on the same frequency grid (same ``fs`` and ``nfft``) and have the same channel
shape; otherwise a ``ValueError`` is raised — resample or recompute instead of comparing unlike bins.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


class SpectrumLike(Protocol):
    """What :func:`compare_with_background` needs of a :class:`dmhub.science.spectra.PsdResult`."""

    @property
    def freq_hz(self) -> FloatArray: ...

    @property
    def psd(self) -> FloatArray: ...

    @property
    def unit(self) -> str: ...


@dataclass(frozen=True)
class BackgroundComparison:
    """Operating run against its background runs, per bin.

    Attributes
    ----------
    freq_hz : NDArray[np.float64]
        ``(n_freq,)`` common grid [Hz].
    operating_psd : NDArray[np.float64]
        ``(..., n_freq)`` PSD of the operating run [unit²/Hz].
    background_psd : NDArray[np.float64]
        ``(..., n_freq)`` per-bin maximum over the background runs [unit²/Hz].
    background_source : NDArray[np.int64]
        ``(..., n_freq)`` index of the background run that gave the maximum in each bin.
    snr_db : NDArray[np.float64]
        ``(..., n_freq)`` ``10·log10(operating / background)`` [dB].
    assessable : NDArray[np.bool_]
        ``(..., n_freq)`` ``snr_db ≥ threshold_db``.
    threshold_db : float
        Threshold used [dB].
    assessable_fraction : NDArray[np.float64]
        ``(...)`` fraction of the bins that are assessable, per channel.
    subtracted_psd : NDArray[np.float64] | None
        ``max(operating - background, 0)`` when subtraction was asked for.
    clipped : NDArray[np.bool_] | None
        Bins where the subtraction was clipped at 0 (``operating < background``).
    n_background : int
        Number of background runs.
    unit : str
        Unit of the quantity (PSD in unit²/Hz), from the operating spectrum.
    subtract : bool
        Whether the power subtraction was asked for (``subtracted_psd`` and ``clipped`` are set).
    """

    freq_hz: FloatArray
    operating_psd: FloatArray
    background_psd: FloatArray
    background_source: NDArray[np.int64]
    snr_db: FloatArray
    assessable: NDArray[np.bool_]
    threshold_db: float
    assessable_fraction: FloatArray
    subtracted_psd: FloatArray | None
    clipped: NDArray[np.bool_] | None
    n_background: int
    unit: str
    subtract: bool = False


def _checked_psd(name: str, spectrum: SpectrumLike) -> tuple[FloatArray, FloatArray]:
    freq = np.asarray(spectrum.freq_hz, dtype=np.float64)
    psd = np.asarray(spectrum.psd, dtype=np.float64)
    if freq.ndim != 1 or freq.size == 0:
        raise ValueError(f"{name}.freq_hz must be a non-empty 1-D grid, got shape {freq.shape}")
    if psd.ndim == 0 or psd.shape[-1] != freq.size:
        raise ValueError(f"{name}.psd has shape {psd.shape}; its last axis must have {freq.size} bins")
    if not np.all(np.isfinite(psd)) or np.any(psd < 0):
        raise ValueError(f"{name}.psd must be finite and non-negative")
    return freq, psd


def compare_with_background(
    operating: SpectrumLike,
    backgrounds: Sequence[SpectrumLike] | SpectrumLike,
    *,
    threshold_db: float,
    subtract: bool = False,
) -> BackgroundComparison:
    """S/N per bin of an operating run against its background runs, validity mask, subtraction (§7.3.1).

    Parameters
    ----------
    operating : PsdResult
        One-sided PSD of the operating run, ``(..., n_freq)`` [unit²/Hz].
    backgrounds : PsdResult or sequence of PsdResult
        Background runs (typically before and after), same grid and channel shape.
    threshold_db : float
        Minimum S/N [dB] for a bin to be assessable (finite; e.g. 6 dB = operating power 4× the
        background). The manual asks for a "sufficiently high" S/N without a number, so there is no
        default: the requirement or the test plan states it.
    subtract : bool
        Also return ``max(PSD_op - B, 0)`` and the clipped bins.

    Returns
    -------
    BackgroundComparison

    Raises
    ------
    ValueError
        No background, frequency grids that differ (length or values, relative 1e-9), channel shapes
        that differ, units that differ (when both are given), a non-finite threshold.
    """
    if isinstance(threshold_db, bool) or not (
        isinstance(threshold_db, (int, float, np.integer, np.floating)) and math.isfinite(float(threshold_db))
    ):
        raise ValueError(f"threshold_db={threshold_db!r} must be a finite S/N threshold [dB]")
    bg_list: list[SpectrumLike] = (
        list(backgrounds) if isinstance(backgrounds, (list, tuple)) else [backgrounds]  # type: ignore[list-item]
    )
    if not bg_list:
        raise ValueError("backgrounds is empty: give the background runs (before and after)")
    freq, op = _checked_psd("operating", operating)
    bg_psds: list[FloatArray] = []
    for j, bg in enumerate(bg_list):
        bg_freq, bg_psd = _checked_psd(f"backgrounds[{j}]", bg)
        if bg_freq.size != freq.size or not np.allclose(bg_freq, freq, rtol=1e-9, atol=1e-12):
            raise ValueError(
                f"backgrounds[{j}].freq_hz does not match operating.freq_hz "
                f"({bg_freq.size} bins up to {bg_freq[-1]:g} Hz vs {freq.size} bins up to {freq[-1]:g} Hz): "
                "compute both spectra with the same fs and nfft"
            )
        if bg_psd.shape != op.shape:
            raise ValueError(
                f"backgrounds[{j}].psd has shape {bg_psd.shape}, operating.psd has {op.shape}: "
                "the channels must match"
            )
        if bg.unit and operating.unit and bg.unit != operating.unit:
            raise ValueError(
                f"backgrounds[{j}].unit={bg.unit!r} differs from operating.unit={operating.unit!r}"
            )
        bg_psds.append(bg_psd)
    stacked = np.stack(bg_psds, axis=0)
    source = np.argmax(stacked, axis=0).astype(np.int64)
    background = np.max(stacked, axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        snr_db = 10.0 * np.log10(op / background)
    snr_db = np.where((op == 0) & (background == 0), np.nan, snr_db)
    assessable = np.asarray(np.nan_to_num(snr_db, nan=-np.inf) >= float(threshold_db), dtype=np.bool_)
    subtracted: FloatArray | None = None
    clipped: NDArray[np.bool_] | None = None
    if subtract:
        difference = op - background
        clipped = np.asarray(difference < 0, dtype=np.bool_)
        subtracted = np.maximum(difference, 0.0)
    return BackgroundComparison(
        freq_hz=freq,
        operating_psd=op,
        background_psd=background,
        background_source=source,
        snr_db=np.asarray(snr_db, dtype=np.float64),
        assessable=assessable,
        threshold_db=float(threshold_db),
        assessable_fraction=np.asarray(np.mean(assessable, axis=-1), dtype=np.float64),
        subtracted_psd=subtracted,
        clipped=clipped,
        n_background=len(bg_psds),
        unit=operating.unit,
        subtract=bool(subtract),
    )
