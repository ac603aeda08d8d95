"""Measured spectra as recordings: a UFF upload of PSDs, auto spectra or FRFs becomes a recording of kind
``spectrum`` (PSD, auto/cross spectrum, amplitude spectrum) or ``frf`` (issue #14 item 1).

The recording row keeps the columns of a time recording so that nothing downstream has to cope with
nulls: ``n_samples`` is the number of spectral lines, ``fs_hz`` is 2·f_max (the rate whose Nyquist
frequency is the highest line), ``t0_s`` 0; ``provenance["spectrum"]`` describes what the spectra are
(:meth:`dmhub.ingest.spectra.SpectrumData.summary`, shown as ``RecordingRead.spectrum``). The blob is
the canonical spectrum HDF5 (:func:`dmhub.ingest.spectra.write_spectrum`), written through the blob
store's temporary file and adopted only together with the row.

Every consumer of recordings that needs samples refuses these with :func:`require_time_series` (a 422
naming the recording and what it holds); the ``spectrum`` analysis reads a measured PSD directly and the
jig correction can be computed from an FRF recording (:mod:`dmhub.measurements.jig`).
"""

from __future__ import annotations

import uuid
from pathlib import Path
from typing import Any

from dmhub import __version__
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobInfo, BlobStore
from dmhub.ingest.base import IngestError
from dmhub.ingest.spectra import (
    SpectrumData,
    is_spectrum_file,
    nyquist_equivalent_fs_hz,
    read_uff_spectra,
    write_spectrum,
)
from dmhub.measurements import schemas
from dmhub.measurements.models import Recording, RecordingChannel

SPECTRUM_RECORDING_KINDS = frozenset({"spectrum", "frf"})

_WHAT = {
    "psd": "power spectral densities",
    "autospectrum": "auto spectra",
    "cross_spectrum": "cross spectra",
    "spectrum": "amplitude spectra",
    "frf": "frequency response functions",
}


def is_spectrum_recording(recording: Recording) -> bool:
    return recording.kind in SPECTRUM_RECORDING_KINDS


def describe(kind: str, provenance: dict[str, Any] | None) -> str:
    """``measured power spectral densities (3201 lines, 0–3200 Hz)`` for a recording's kind/provenance."""
    info = (provenance or {}).get("spectrum") or {}
    what = _WHAT.get(str(info.get("kind")), "frequency response functions" if kind == "frf" else "spectra")
    if info:
        return f"measured {what} ({info['n_freq']} lines, {info['f_min_hz']:g}–{info['f_max_hz']:g} Hz)"
    return f"measured {what}"


def require_time_series(recording: Recording, what: str) -> None:
    """A 422 when ``recording`` holds measured spectra, for a consumer (``what``: "a preview", "the
    interface derivation" …) that needs time samples."""
    if is_spectrum_recording(recording):
        raise ProblemError(
            422,
            f"recording {recording.id} ('{recording.original_filename}') holds "
            f"{describe(recording.kind, recording.provenance)}, not time series; {what} needs a time "
            "recording (a measured PSD can be used by the spectrum analysis directly)",
            slug="measurements/not-time-series",
            extra={"code": "not_time_series", "recording_id": str(recording.id), "kind": recording.kind},
        )


def is_spectrum_upload(staging: Path, filename: str) -> bool:
    """Whether the staged upload is a file of measured spectra (:func:`is_spectrum_file`)."""
    return is_spectrum_file(staging, filename=filename)


def parse_spectrum_upload(
    blobs: BlobStore,
    staging: Path,
    filename: str,
    options: schemas.IngestOptions,
    max_bytes: int,
    max_data_bytes: int,
) -> tuple[SpectrumData, Path]:
    """Read and validate the spectra of a staged upload and write their canonical spectrum HDF5 to a
    temporary file of the blob store (the spectrum branch of :mod:`dmhub.measurements.uploads`; no
    database access). Raises :class:`IngestError`."""
    if options.mapping is not None or options.fs_hz is not None:
        given = "a channel mapping" if options.mapping is not None else "fs_hz"
        raise IngestError(
            "bad_mapping",
            f"{filename}: the file holds measured spectra, whose channels and frequencies the file "
            f"describes itself; {given} does not apply — ingest it without",
            file=filename,
        )
    spectrum = read_uff_spectra(
        staging, filename=filename, max_bytes=max_bytes, max_data_bytes=max_data_bytes
    )
    fh, canonical_tmp = blobs.temporary_file()
    try:
        with fh:
            write_spectrum(spectrum, fh)
    except BaseException:
        canonical_tmp.unlink(missing_ok=True)
        raise
    return spectrum, canonical_tmp


def recording_row(
    spectrum: SpectrumData,
    *,
    run_id: uuid.UUID,
    upload_id: uuid.UUID,
    filename: str,
    canonical: BlobInfo,
    original: BlobInfo,
    actor_id: uuid.UUID | None,
) -> Recording:
    """The recording row of measured spectra (the caller adds ``source_metadata``)."""
    return Recording(
        run_id=run_id,
        kind=spectrum.recording_kind,
        original_filename=filename,
        source_format=spectrum.source_format,
        fs_hz=nyquist_equivalent_fs_hz(spectrum),
        n_samples=spectrum.n_freq,
        t0_s=0.0,
        start_time=None,
        content_sha256=canonical.sha256,
        original_sha256=original.sha256,
        size_bytes=canonical.size_bytes,
        sample_layout=None,
        source_metadata={},
        provenance={
            "software": f"dmhub {__version__}",
            "upload_id": str(upload_id),
            "original_sha256": original.sha256,
            "original_size_bytes": original.size_bytes,
            "spectrum": spectrum.summary(),
            "fs_hz": "2·f_max (the spectra are not sampled in time)",
            "n_samples": "the number of spectral lines",
            "channels": [
                {
                    "name": c.name,
                    "record": c.record,
                    "base_unit": c.base_unit,
                    "response": {"node": c.response_node, "direction": c.response_dir},
                    "reference": {
                        "node": c.reference_node,
                        "direction": c.reference_dir,
                        "unit": c.reference_unit,
                    }
                    if spectrum.kind in ("frf", "cross_spectrum")
                    else None,
                    "ids": [i for i in c.ids if i not in ("", "NONE")],
                }
                for c in spectrum.channels
            ],
        },
        created_by_id=actor_id,
        channels=[
            RecordingChannel(
                index=i,
                name=c.name,
                quantity=c.quantity,
                unit=c.unit[:32],
                original_unit=c.original_unit[:32],
                scale_to_si=c.scale_to_si,
                sensor=f"node {c.response_node}" if c.response_node else None,
                axis=c.axis,
            )
            for i, c in enumerate(spectrum.channels)
        ],
    )
