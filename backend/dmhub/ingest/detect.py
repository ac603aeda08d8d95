"""Format detection (extension + magic bytes) and the single entry point :func:`open_recording`.

The extension says what the uploader claims, the first bytes what the file is; both must agree:

==========================  =======  ===============================================
extension                   format   content required
==========================  =======  ===============================================
.csv .tsv .txt .tab .dat    csv      text (no NUL bytes), not a UFF file
.h5 .hdf5 .hdf .he5         hdf5     HDF5 signature ``\\x89HDF\\r\\n\\x1a\\n``
.mat                        mat      v5/v7 text header (``IM`` at 126), a ``MATLAB …`` header
                                     + HDF5 at 512 (v7.3, whatever the header's version
                                     text), or a MATLAB v4 variable header
.uff .unv .uf .58 .bunv     uff      text starting with a ``    -1`` line and a dataset number
.tdms                       tdms     ``TDSm`` lead-in
.npz                        npz      ZIP signature ``PK\\x03\\x04``
==========================  =======  ===============================================

A known extension on other recognisable content is ``format_mismatch`` (``data.csv`` holding HDF5:
"rename it to .h5"); unrecognisable bytes are ``corrupt_file``; an unknown extension is
``unsupported_format`` (naming what the content looks like when it is recognisable).
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping, Sequence
from pathlib import PurePath

from . import csv_reader, hdf5, mat, npz, tdms, uff
from .base import ChannelMapping, IngestError, RawLayout, RecordingData
from .resolve import resolve_layout
from .safety import IngestLimits, check_file, resolve_limits, safe_filename

EXTENSIONS: dict[str, str] = {
    ".csv": "csv",
    ".tsv": "csv",
    ".txt": "csv",
    ".tab": "csv",
    ".dat": "csv",
    ".h5": "hdf5",
    ".hdf5": "hdf5",
    ".hdf": "hdf5",
    ".he5": "hdf5",
    ".mat": "mat",
    ".uff": "uff",
    ".unv": "uff",
    ".uf": "uff",
    ".58": "uff",
    ".bunv": "uff",
    ".tdms": "tdms",
    ".npz": "npz",
}
FORMAT_NAMES = {
    "csv": "a text table (CSV/TSV)",
    "hdf5": "HDF5",
    "mat": "a MATLAB .mat file",
    "uff": "a UFF file",
    "tdms": "an NI TDMS file",
    "npz": "a NumPy .npz archive",
    "zip": "a ZIP archive",
    "npy": "a NumPy .npy array",
    "tdms_index": "a TDMS index file",
}
SUGGESTED_EXT = {"csv": ".csv", "hdf5": ".h5", "mat": ".mat", "uff": ".uff", "tdms": ".tdms", "npz": ".npz"}
_UFF_START = re.compile(rb"^\s*-1\s*\r?\n\s*\d+b?\s", re.ASCII)


def sniff(path: str | os.PathLike[str]) -> str:
    """What the first bytes say: csv, hdf5, mat, uff, tdms, zip, npy, tdms_index, or '' (unknown binary)."""
    with open(path, "rb") as fh:
        head = fh.read(4096)
    if head.startswith(b"\x89HDF\r\n\x1a\n"):
        return "hdf5"
    if head[512:520] == b"\x89HDF\r\n\x1a\n":  # HDF5 after a 512-byte user block
        return "mat" if head.startswith(b"MATLAB") else "hdf5"
    if head.startswith(b"MATLAB 5.0") or (
        len(head) >= 128 and head[126:128] in (b"IM", b"MI") and head[:116].isascii()
    ):
        return "mat"
    if mat.v4_header(head, 0) is not None:
        return "mat"
    if head.startswith(b"TDSm"):
        return "tdms"
    if head.startswith(b"TDSh"):
        return "tdms_index"
    if head.startswith((b"PK\x03\x04", b"PK\x05\x06")):
        return "zip"
    if head.startswith(b"\x93NUMPY"):
        return "npy"
    if _UFF_START.match(head):
        return "uff"
    if b"\x00" in head[:1024] or head.startswith((b"\xff\xfe", b"\xfe\xff")):
        return "utf16" if head.startswith((b"\xff\xfe", b"\xfe\xff")) else ""
    return "csv"


def detect_format(path: str | os.PathLike[str], *, filename: str | None = None) -> str:
    """The reader to use for ``path`` (uploaded as ``filename``): csv, hdf5, mat, uff, tdms or npz."""
    name = filename or os.path.basename(os.fspath(path))
    ext = PurePath(name).suffix.lower()
    content = sniff(path)
    claimed = EXTENSIONS.get(ext)
    supported = ", ".join(sorted(EXTENSIONS))
    if claimed is None:
        hint = ""
        if content in SUGGESTED_EXT:
            hint = f"; its content looks like {FORMAT_NAMES[content]} — rename it to {SUGGESTED_EXT[content]}"
        elif content == "zip":
            hint = "; its content is a ZIP archive — a NumPy archive must be named .npz"
        raise IngestError(
            "unsupported_format",
            f"{name}: extension {ext or '(none)'!r} is not supported (supported: {supported}){hint}",
            file=name,
        )
    if content == "utf16" and claimed == "csv":
        raise IngestError(
            "unsupported_format", f"{name}: the text is UTF-16 encoded; save it as UTF-8 CSV", file=name
        )
    expected = {"npz": "zip"}.get(claimed, claimed)
    if content == expected or (claimed == "mat" and content == "hdf5"):
        return claimed
    if content in ("", "utf16"):
        raise IngestError(
            "corrupt_file",
            f"{name}: the content is not {FORMAT_NAMES[claimed]} (unrecognised binary "
            "data); check that the upload is the exported file",
            file=name,
        )
    if content == "tdms_index":
        raise IngestError(
            "unsupported_format",
            f"{name}: this is a TDMS index file (.tdms_index); upload the .tdms data file itself",
            file=name,
        )
    if content == "npy":
        raise IngestError(
            "unsupported_format",
            f"{name}: this is a single NumPy .npy array; save channels and fs "
            "with numpy.savez into an .npz archive",
            file=name,
        )
    fix = f"rename it to {SUGGESTED_EXT[content]}" if content in SUGGESTED_EXT else "export it again"
    raise IngestError(
        "format_mismatch",
        f"{name}: the extension {ext!r} says {FORMAT_NAMES[claimed]} but the content "
        f"is {FORMAT_NAMES.get(content, 'something else')}; {fix}",
        file=name,
    )


def probe_recording(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    format: str | None = None,
    max_bytes: int | None = None,
    max_data_bytes: int | None = None,
    csv_delimiter: str | None = None,
    csv_decimal: str | None = None,
    limits: IngestLimits | None = None,
) -> RawLayout:
    """The raw channels of a file and what could be inferred about them (for a mapping form).

    ``limits`` (see :class:`~dmhub.ingest.safety.IngestLimits`; default: derived from ``max_bytes``,
    else from ``DMHUB_MAX_UPLOAD_BYTES``, with ``max_data_bytes`` replacing the decoded-size limit)
    are checked by every reader on the declared sizes before it decodes anything. A ``MemoryError``,
    ``OverflowError``, ``ValueError`` or ``RecursionError`` that a library raises on a hostile file
    is turned into ``too_large`` / ``corrupt_file`` here, so that none escapes as a server error.
    """
    display = safe_filename(filename) if filename is not None else os.path.basename(os.fspath(path))
    check_file(path, max_bytes=max_bytes, file=display)
    limits = resolve_limits(limits, max_bytes=max_bytes, max_data_bytes=max_data_bytes)
    fmt = format or detect_format(path, filename=display)
    readers = {"hdf5": hdf5.probe, "mat": mat.probe, "uff": uff.probe, "tdms": tdms.probe}
    if fmt not in readers and fmt not in ("csv", "npz"):
        raise ValueError(f"format={fmt!r} must be one of csv, npz, {', '.join(readers)}")
    try:
        if fmt == "csv":
            return csv_reader.probe(
                path, filename=display, delimiter=csv_delimiter, decimal=csv_decimal, max_bytes=max_bytes
            )
        if fmt == "npz":
            return npz.probe(path, filename=display, max_bytes=max_bytes, limits=limits)
        return readers[fmt](path, filename=display, max_bytes=max_bytes, limits=limits)
    except (MemoryError, OverflowError) as exc:
        raise IngestError(
            "too_large",
            f"{display}: the file declares data too large to read ({type(exc).__name__}); the limit is "
            f"{limits.max_data_bytes / 2**20:,.1f} MiB of sample data — split the record",
            file=display,
        ) from None
    except (ValueError, RecursionError) as exc:
        raise IngestError(
            "corrupt_file",
            f"{display}: the file cannot be read ({type(exc).__name__}: {str(exc)[:200]}); it is "
            "damaged or not what its extension says — export it again",
            file=display,
        ) from None


def open_recording(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    format: str | None = None,
    mapping: Sequence[ChannelMapping] | Mapping[str, ChannelMapping] | None = None,
    fs_hz: float | None = None,
    t0_s: float | None = None,
    max_bytes: int | None = None,
    max_data_bytes: int | None = None,
    csv_delimiter: str | None = None,
    csv_decimal: str | None = None,
    limits: IngestLimits | None = None,
) -> RecordingData:
    """Detect the format, check name and size, read the header and return the recording.

    Parameters
    ----------
    path : where the uploaded bytes are (any name).
    filename : the name it was uploaded under (checked with :func:`safe_filename`; its extension
        selects the reader; it names the file in error messages).
    format : force a reader (csv, hdf5, mat, uff, tdms, npz) instead of detecting it.
    mapping : channel descriptions for files that do not describe their channels.
    fs_hz, t0_s : sample rate [Hz] and start time [s] stated by the user; must agree with the file.
    max_bytes : file size limit (``too_large``); max_data_bytes : limit on channels × samples × itemsize.
    limits : what the file may make the readers decode (:class:`~dmhub.ingest.safety.IngestLimits`);
        default derived from ``max_bytes`` (4×), else from ``DMHUB_MAX_UPLOAD_BYTES`` (2 GiB), so a
        caller passing nothing is still protected; ``max_data_bytes`` overrides its decoded-size limit.

    The samples are validated while :meth:`RecordingData.iter_blocks` streams them.
    """
    limits = resolve_limits(limits, max_bytes=max_bytes, max_data_bytes=max_data_bytes)
    layout = probe_recording(
        path,
        filename=filename,
        format=format,
        max_bytes=max_bytes,
        csv_delimiter=csv_delimiter,
        csv_decimal=csv_decimal,
        limits=limits,
    )
    return resolve_layout(
        layout, mapping=mapping, fs_hz=fs_hz, t0_s=t0_s, max_data_bytes=limits.max_data_bytes
    )
