"""Welch's PSD and the relative phase spectrum accumulated block by block (eq. 6.3.1.1-6, -7, -9, App. VI.2).

A long recording need not be one array in memory: its samples can arrive as consecutive blocks (the
chunks of its blob, mapped from the file one after the other). :class:`WelchAccumulator` cuts exactly
the segments :func:`dmhub.science.spectra.psd_welch` cuts from the whole record — the same
:class:`~dmhub.science.spectra.SegmentGrid`, segment ``i`` starting at ``i·step`` — keeping between
blocks only the ``n − step`` samples a segment may still need, and sums ``|FFT(x_seg·w)|²`` over them
(``mean``) or keeps their maximum (``max-hold``). The median needs every periodogram at once and is
not streamed. The result equals the one-shot PSD to rounding (the sums are grouped differently:
relative differences of order 1e-15, tested against ``scipy.signal.welch`` to 1e-12).

Given the reference bin ``b``, the same pass also sums the cross products ``X(f)·X*(f_b)`` of the
phase spectrum (eq. 6.3.1.1-6). :func:`phase_from_psd` takes the reference bin from a PSD already
computed (its maximum above DC, as :func:`dmhub.science.spectra.phase_spectrum` does), so the phase
spectrum does not compute the PSD again.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from numpy.typing import NDArray

from dmhub.science.spectra import PhaseSpectrumResult, PsdResult, SegmentGrid
from dmhub.science.spectra.segments import _one_sided_factor, _segment_ffts

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
STREAM_AVERAGES = ("mean", "max-hold")


class WelchAccumulator:
    """Segment periodograms (and, with ``reference_bin``, phase cross products) of blocks fed in order.

    Parameters
    ----------
    grid : SegmentGrid
        The grid of the whole record (:func:`dmhub.science.spectra.make_segment_grid` with its
        ``n_samples``): its segments are the ones accumulated.
    n_channels : int
        Rows of every block.
    average : {"mean", "max-hold"}
        Segment averaging of the PSD.
    reference_bin : array of int, optional
        ``(n_channels,)`` reference bin ``b`` per channel: also accumulate ``⟨X(f)·X*(f_b)⟩``.
    """

    def __init__(
        self,
        grid: SegmentGrid,
        n_channels: int,
        *,
        average: str = "mean",
        reference_bin: NDArray[np.int64] | None = None,
    ) -> None:
        if average not in STREAM_AVERAGES:
            raise ValueError(
                f"average={average!r} cannot be streamed; use one of {', '.join(STREAM_AVERAGES)}"
            )
        if n_channels < 1:
            raise ValueError(f"n_channels={n_channels!r} must be at least 1")
        n_freq = grid.nfft // 2 + 1
        if reference_bin is not None:
            reference_bin = np.asarray(reference_bin, dtype=np.int64)
            if reference_bin.shape != (n_channels,) or np.any(
                (reference_bin < 0) | (reference_bin >= n_freq)
            ):
                raise ValueError(f"reference_bin must be {n_channels} bin indices in [0, {n_freq - 1}]")
        self.grid = grid
        self.n_channels = n_channels
        self.average = average
        self.reference_bin = reference_bin
        self._power = np.zeros((n_channels, n_freq), dtype=np.float64)
        self._cross = (
            np.zeros((n_channels, n_freq), dtype=np.complex128) if reference_bin is not None else None
        )
        self._tail = np.empty((n_channels, 0), dtype=np.float64)
        self._tail_start = 0  # sample index of the tail's first sample
        self._seen = 0  # samples fed so far
        self._done = 0  # segments accumulated so far

    @property
    def samples_fed(self) -> int:
        return self._seen

    def feed(self, block: NDArray[np.floating]) -> None:
        """The next ``(n_channels, k)`` samples of the record (read, never modified or copied whole: it may
        be a read-only mapping of a file). Only the segments that straddle two blocks are assembled from
        the kept tail and the block's first ``n`` samples."""
        given = np.asarray(block)
        if given.ndim != 2 or given.shape[0] != self.n_channels:
            raise ValueError(f"block has shape {given.shape}, expected ({self.n_channels}, k)")
        data: FloatArray = given if given.dtype == np.float64 else given.astype(np.float64)
        grid = self.grid
        step, n = grid.step_samples, grid.segment_samples
        block_start, k = self._seen, data.shape[1]
        end = block_start + k
        if end > grid.n_samples:
            raise ValueError(f"fed {end} samples; the grid's record has {grid.n_samples}")
        self._seen = end
        last = min(grid.n_segments, (end - n) // step + 1) if end >= n else 0  # segments ending by `end`
        # ① segments that began in earlier blocks: tail + the head of this block
        straddling = min(last, -(-block_start // step))  # segments starting before block_start
        if straddling > self._done:
            head = data[:, : min(k, (straddling - 1) * step + n - block_start)]
            small = np.concatenate([self._tail, head], axis=1)
            offset = self._done * step - self._tail_start
            self._segments(small[:, offset:], straddling - self._done)
            self._done = straddling
        # ② segments inside this block: straight from its memory
        if last > self._done:
            first = self._done * step - block_start
            self._segments(data[:, first : (last - 1) * step + n - block_start], last - self._done)
            self._done = last
        # keep what the next segment still needs (less than n samples)
        keep_from = self._done * step if self._done < grid.n_segments else end
        if keep_from >= block_start:
            self._tail = np.array(data[:, keep_from - block_start :], dtype=np.float64)
        else:  # the block was shorter than what the next segment needs: the tail grows
            self._tail = np.concatenate([self._tail[:, keep_from - self._tail_start :], data], axis=1)
        self._tail_start = keep_from

    def _segments(self, span: FloatArray, count: int) -> None:
        grid = self.grid
        sub = SegmentGrid(
            fs_hz=grid.fs_hz,
            n_samples=span.shape[1],
            segment_samples=grid.segment_samples,
            nfft=grid.nfft,
            overlap=grid.overlap,
            overlap_samples=grid.overlap_samples,
            step_samples=grid.step_samples,
            n_segments=count,
            window=grid.window,
            periodic=grid.periodic,
        )
        self._accumulate(span, sub)

    def _accumulate(self, x2d: FloatArray, sub: SegmentGrid) -> None:
        rows = np.arange(self.n_channels)
        for spectra in _segment_ffts(x2d, sub):
            power = np.square(spectra.real)
            power += np.square(spectra.imag)
            if self.average == "mean":
                self._power += power.sum(axis=1)
            else:
                np.maximum(self._power, power.max(axis=1), out=self._power)
            if self._cross is not None:
                assert self.reference_bin is not None
                ref = np.conj(spectra[rows, :, self.reference_bin])
                self._cross += np.einsum("cbf,cb->cf", spectra, ref)

    def _check_complete(self) -> None:
        if self._done != self.grid.n_segments:
            raise ValueError(
                f"only {self._seen} of the record's {self.grid.n_samples} samples were fed "
                f"({self._done} of {self.grid.n_segments} segments)"
            )

    def psd(self, *, unit: str = "") -> PsdResult:
        """The one-sided PSD of the whole record (eq. 6.3.1.1-9), once every sample was fed."""
        self._check_complete()
        grid = self.grid
        psd = self._power / grid.n_segments if self.average == "mean" else self._power.copy()
        psd *= _one_sided_factor(grid)
        return PsdResult(
            freq_hz=grid.freq_hz,
            psd=psd,
            df_hz=grid.df_hz,
            fs_hz=grid.fs_hz,
            window=grid.window,
            periodic=grid.periodic,
            segment_samples=grid.segment_samples,
            nfft=grid.nfft,
            overlap=grid.overlap,
            n_segments=grid.n_segments,
            average=self.average,
            unit=unit,
        )

    def phase(self, *, reference: str = "given") -> PhaseSpectrumResult:
        """The relative phase spectrum (eq. 6.3.1.1-6), when a ``reference_bin`` was given."""
        self._check_complete()
        if self._cross is None or self.reference_bin is None:
            raise ValueError("no reference_bin was given: the phase cross products were not accumulated")
        cross = self._cross / self.grid.n_segments
        return PhaseSpectrumResult(
            freq_hz=self.grid.freq_hz,
            phase_rad=np.angle(cross),
            reference_hz=(self.reference_bin * self.grid.df_hz).astype(np.float64),
            reference_bin=self.reference_bin.copy(),
            cross=cross,
            grid=self.grid,
            reference=reference,
        )


def psd_maximum_bins(psd: FloatArray) -> NDArray[np.int64]:
    """Per channel, the bin of the PSD maximum above DC (DC only when it is the only bin): the default
    reference ``f_b`` of the phase spectrum."""
    psd2d = np.asarray(psd, dtype=np.float64).reshape(-1, np.shape(psd)[-1])
    first = 1 if psd2d.shape[-1] > 1 else 0
    bins: NDArray[np.int64] = (np.argmax(psd2d[:, first:], axis=-1) + first).astype(np.int64)
    return bins


def psd_blocks(
    blocks: Iterable[NDArray[np.floating]],
    grid: SegmentGrid,
    n_channels: int,
    *,
    average: str = "mean",
    unit: str = "",
) -> PsdResult:
    """Welch's PSD (eq. 6.3.1.1-9) of a record given as consecutive ``(n_channels, k)`` blocks on
    ``grid`` (the whole record's): equal to :func:`dmhub.science.spectra.psd_welch` of their concatenation."""
    acc = WelchAccumulator(grid, n_channels, average=average)
    for block in blocks:
        acc.feed(block)
    return acc.psd(unit=unit)


def phase_from_psd(
    blocks: Iterable[NDArray[np.floating]],
    psd: PsdResult,
    grid: SegmentGrid,
    *,
    reference_hz: float | None = None,
) -> PhaseSpectrumResult:
    """The relative phase spectrum (eq. 6.3.1.1-6) of the record whose ``psd`` (mean average, on ``grid``)
    is known: the reference bin is taken from that PSD (its maximum above DC) or from ``reference_hz``
    (rounded to the nearest bin), so the PSD is not computed again; one pass over ``blocks``.
    Equal to :func:`dmhub.science.spectra.phase_spectrum` with the same parameters."""
    n_channels = int(np.prod(psd.psd.shape[:-1], dtype=np.int64)) if psd.psd.ndim > 1 else 1
    n_freq = grid.nfft // 2 + 1
    if reference_hz is None:
        if psd.average != "mean":
            raise ValueError(f"the PSD's average={psd.average!r}; the reference maximum is of the mean PSD")
        bins = psd_maximum_bins(psd.psd)
        reference = "psd-maximum"
    else:
        nyquist = 0.5 * grid.fs_hz
        if not (np.isfinite(reference_hz) and 0 <= reference_hz <= nyquist * (1 + 1e-9)):
            raise ValueError(f"reference_hz={reference_hz!r} must lie in [0, {nyquist:g}] Hz (Nyquist)")
        bins = np.full(n_channels, min(round(reference_hz / grid.df_hz), n_freq - 1), dtype=np.int64)
        reference = "given"
    acc = WelchAccumulator(grid, n_channels, reference_bin=bins)
    for block in blocks:
        acc.feed(np.asarray(block).reshape(n_channels, -1))
    return acc.phase(reference=reference)
