"""The standard analyses as job kinds (issue 6): spectrum, statistics, waterfall, spectrogram, lines,
transfer — one module each, on the shared helpers of :mod:`.common` and the one result pipeline of
:mod:`dmhub.jobs.results`.

Each kind has

* a parameter model (:mod:`dmhub.analyses.schemas`), validated by the jobs API before the job exists;
* ``prepare`` — resolves the inputs the caller may see and checks what needs them (segment longer than the
  record, a frequency above Nyquist, unknown channels, a background run of another equipment), raising a
  422 whose ``loc`` names the field; returns the job's scope (the equipment's organisation, so a supplier
  sees only its own) and the recordings it reads with their content hashes;
* ``run`` — reads the recordings' immutable blobs, computes with the functions of :mod:`dmhub.science`
  only, writes the arrays as one HDF5 blob and returns a small JSON summary with units; the Analysis row is
  written by ``commit`` inside the transaction that marks the job succeeded, so no partial result is ever
  visible.

A result records the parameters as requested, the parameters actually used (the defaults of the equipment
kind filled in, run speeds), its inputs with their SHA-256 and the software version; recomputing it with
the same inputs gives the same arrays bit for bit (and the same blob: the HDF5 writer is deterministic).
"""

from __future__ import annotations

from dmhub.jobs.registry import JobKind, register

from ..defaults import make_plan
from ..schemas import (
    LinesParams,
    SpectrogramParams,
    SpectrumParams,
    StatisticsParams,
    TransferParams,
    WaterfallParams,
)
from .lines import prepare_lines, run_lines
from .spectrogram import prepare_spectrogram, run_spectrogram
from .spectrum import cross_spectra_of, prepare_spectrum, run_spectrum
from .statistics import prepare_statistics, run_statistics
from .transfer import prepare_transfer, run_transfer
from .waterfall import prepare_waterfall, run_waterfall

KINDS = (
    JobKind(
        "spectrum",
        SpectrumParams,
        prepare_spectrum,
        run_spectrum,
        "PSD, narrowband RMS, amplitude and phase per channel, with background S/N",
    ),
    JobKind(
        "statistics",
        StatisticsParams,
        prepare_statistics,
        run_statistics,
        "table 6.3.4-1 per channel, whole record and moving window",
    ),
    JobKind(
        "waterfall",
        WaterfallParams,
        prepare_waterfall,
        run_waterfall,
        "spectra against speed with order lines",
    ),
    JobKind(
        "spectrogram", SpectrogramParams, prepare_spectrogram, run_spectrogram, "STFT as a one-sided PSD"
    ),
    JobKind("lines", LinesParams, prepare_lines, run_lines, "the labelled line table per channel"),
    JobKind(
        "transfer",
        TransferParams,
        prepare_transfer,
        run_transfer,
        "H1 FRFs and coherence; jig correction Q = S·R#",
    ),
)
for _kind in KINDS:
    register(_kind)


__all__ = ["KINDS", "cross_spectra_of", "make_plan", "run_spectrum", "run_waterfall"]
