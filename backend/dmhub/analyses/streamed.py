"""The samples a spectrum job analyses — whole, or streamed from the mapped chunks of a large blob — and
its PSD and phase spectrum computed from them (issue #18 item 4).

A recording over 16 MiB is stored in several chunks along time (:mod:`dmhub.ingest.canonical`), which
cannot be mapped as one array: :func:`dmhub.analyses.inputs.load` copied it whole into a new array first
(28 % of a 1000 s job). When the spectrum needs nothing but the PSD and the phase spectrum (no jig
correction, no cross-spectral matrix, a mean or max-hold average, at most mean removal), the chunks are
mapped read-only (:func:`dmhub.analyses.inputs.map_blocks`) and the Welch segments accumulated block by
block (:mod:`dmhub.science.welch_stream`), equal to the one-shot PSD to rounding. The mean (§8.2 [3] ①)
is taken in a first pass over the mapping and subtracted block by block in one reused buffer.

The phase spectrum takes its reference bin from the PSD already computed (the maximum above DC of the
mean PSD — what :func:`dmhub.science.spectra.phase_spectrum` would compute again), so it costs one pass
over the segments instead of two, streamed or not.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from dmhub.core.storage import BlobStore
from dmhub.science import spectra as sci_spectra
from dmhub.science.welch_stream import STREAM_AVERAGES, phase_from_psd, psd_blocks

from .defaults import ResolvedPreprocessing
from .inputs import FloatArray, RecordingInfo, load, map_blocks

#: Below this many bytes of analysed samples the recording is one chunk and mapped whole anyway.
STREAM_MIN_BYTES = 16 * 1024**2


@dataclass(frozen=True)
class SpectrumSource:
    """The analysed samples: ``x`` (``(channels, n)``, preprocessed) or, streamed, ``blocks()`` (a fresh
    iterator of consecutive ``(channels, k)`` blocks each time it is called)."""

    fs_hz: float
    n_channels: int
    n_samples: int
    x: FloatArray | None = None
    blocks: Callable[[], Iterator[FloatArray]] | None = None

    def iter_blocks(self) -> Iterator[FloatArray]:
        if self.blocks is not None:
            return self.blocks()
        assert self.x is not None
        return iter((self.x,))


def _streamable(pre: ResolvedPreprocessing) -> bool:
    return pre.detrend_order is None and pre.highpass_hz is None and pre.lowpass_hz is None


def spectrum_source(
    blobs: BlobStore,
    rec: RecordingInfo,
    channels: list[str] | tuple[str, ...],
    fs_hz: float,
    pre: ResolvedPreprocessing,
    *,
    stream: bool,
) -> SpectrumSource:
    """The samples of ``channels``: streamed from the mapped chunks when ``stream`` (the job needs only the
    PSD and phase), the recording is large and stored as plain float64 chunks; else loaded whole."""
    n = rec.n_samples
    if stream and _streamable(pre) and len(channels) * n * 8 > STREAM_MIN_BYTES:
        mapped = map_blocks(blobs, rec, channels)
        if mapped is not None and len(mapped) > 1:
            return _streamed(mapped, fs_hz, n, remove_mean=pre.remove_mean)
    x = load(blobs, rec, channels, fs_hz, pre)
    return SpectrumSource(fs_hz, x.shape[0], x.shape[-1], x=x)


def _streamed(mapped: list[FloatArray], fs_hz: float, n: int, *, remove_mean: bool) -> SpectrumSource:
    n_channels = mapped[0].shape[0]
    if not remove_mean:
        return SpectrumSource(fs_hz, n_channels, n, blocks=lambda: iter(mapped))
    total = np.zeros(n_channels, dtype=np.float64)
    for block in mapped:
        total += block.sum(axis=1)
    mean = (total / n)[:, None]
    width = max(b.shape[1] for b in mapped)
    buffer = np.empty((n_channels, width), dtype=np.float64)

    def centred() -> Iterator[FloatArray]:
        for block in mapped:  # the accumulator keeps no reference to a block: the buffer is reused
            out = buffer[:, : block.shape[1]]
            np.subtract(block, mean, out=out)
            yield out

    return SpectrumSource(fs_hz, n_channels, n, blocks=centred)


def _grid(src: SpectrumSource, kwargs: dict[str, Any]) -> sci_spectra.SegmentGrid:
    return sci_spectra.make_segment_grid(src.n_samples, src.fs_hz, **kwargs)


def source_psd(src: SpectrumSource, *, average: str, kwargs: dict[str, Any]) -> sci_spectra.PsdResult:
    """:func:`dmhub.science.spectra.psd_welch` of the source (streamed over its blocks when it has them)."""
    if src.x is not None:
        return sci_spectra.psd_welch(src.x, src.fs_hz, average=average, **kwargs)  # type: ignore[arg-type]
    if average not in STREAM_AVERAGES:
        raise ValueError(f"average={average!r} cannot be streamed")
    return psd_blocks(src.iter_blocks(), _grid(src, kwargs), src.n_channels, average=average)


def source_phase(
    src: SpectrumSource,
    psd: sci_spectra.PsdResult,
    *,
    reference_hz: float | None,
    kwargs: dict[str, Any],
) -> sci_spectra.PhaseSpectrumResult:
    """:func:`dmhub.science.spectra.phase_spectrum` of the source, its reference bin taken from ``psd`` (the
    PSD of the same samples and grid) when that is a mean PSD, so the PSD is not computed again."""
    if psd.average == "mean" or reference_hz is not None:
        return phase_from_psd(src.iter_blocks(), psd, _grid(src, kwargs), reference_hz=reference_hz)
    assert src.x is not None  # a median PSD is never streamed
    return sci_spectra.phase_spectrum(src.x, src.fs_hz, reference_hz=reference_hz, **kwargs)
