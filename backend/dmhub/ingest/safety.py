"""Checks on uploaded names and sizes, done before a file is parsed, and the :class:`IngestLimits`
on what a file may make the readers decode (decompression and declared-size bombs)."""

from __future__ import annotations

import os
import unicodedata
from dataclasses import dataclass, replace
from pathlib import Path

from .base import IngestError

MAX_FILENAME_CHARS = 200
MAX_FILENAME_BYTES = 255  # what ext4, XFS, APFS and NTFS accept for one path component

_WINDOWS_RESERVED = {
    "CON",
    "PRN",
    "AUX",
    "NUL",
    *(f"COM{i}" for i in range(1, 10)),
    *(f"LPT{i}" for i in range(1, 10)),
}


def safe_filename(name: str, *, max_chars: int = MAX_FILENAME_CHARS) -> str:
    """Return the upload's file name (NFC-normalised) when it is safe to keep, else raise.

    Refused (``IngestError`` ``unsafe_filename``): empty names; path separators ``/`` and ``\\``;
    ``..`` anywhere; a leading dot (hidden files, ``.htaccess``); control characters (``\\x00``–``\\x1f``,
    ``\\x7f``, and Unicode format/bidi controls such as U+202E that disguise extensions); a trailing dot
    or space; a drive colon; Windows device names (``CON``, ``NUL.txt`` …); more than ``max_chars``
    characters or 255 UTF-8 bytes.

    The name is only ever kept as a label (blobs are stored under their content hash), but it is shown
    to people and offered back as a download name, so it must be plain.
    """
    if not isinstance(name, str):
        raise TypeError(f"file name must be a str, not {type(name).__name__}")
    shown = repr(name[:60]) + ("…" if len(name) > 60 else "")

    def refuse(why: str) -> IngestError:
        return IngestError(
            "unsafe_filename",
            f"file name {shown} is refused: {why}; rename the file and upload it again",
            file=name[:60],
        )

    norm = unicodedata.normalize("NFC", name)
    if not norm.strip():
        raise refuse("it is empty")
    if any(ord(c) < 32 or ord(c) == 127 or unicodedata.category(c) in ("Cc", "Cf", "Zl", "Zp") for c in norm):
        raise refuse("it contains control characters")
    if "/" in norm or "\\" in norm:
        raise refuse("it contains a path separator")
    if ".." in norm:
        raise refuse("it contains '..'")
    if norm.startswith("."):
        raise refuse("it starts with a dot")
    if norm != norm.strip() or norm.endswith("."):
        raise refuse("it starts or ends with a space or ends with a dot")
    if ":" in norm:
        raise refuse("it contains ':'")
    if norm.split(".")[0].upper() in _WINDOWS_RESERVED:
        raise refuse("it is a reserved device name")
    if len(norm) > max_chars or len(norm.encode("utf-8")) > MAX_FILENAME_BYTES:
        raise refuse(f"it is longer than {max_chars} characters or {MAX_FILENAME_BYTES} bytes")
    return norm


def checked_filename(name: str) -> str:
    """:func:`safe_filename` for a request parameter's validator: the refusal as a ``ValueError`` (the web
    layer's 422 naming the parameter) instead of an ``IngestError``."""
    try:
        return safe_filename(name)
    except IngestError as err:
        raise ValueError(err.detail) from None


def check_size(n_bytes: int, *, max_bytes: int | None, file: str) -> None:
    """Raise ``too_large`` when ``n_bytes`` exceeds ``max_bytes`` (None: no limit). The web layer calls
    this while receiving an upload, the readers on the stored file."""
    if max_bytes is not None and n_bytes > max_bytes:
        raise IngestError(
            "too_large",
            f"{file}: the file is {n_bytes:,} bytes, more than the limit of "
            f"{max_bytes:,} bytes; split the record or ask an administrator to raise the limit",
            file=file,
        )
    if n_bytes == 0:
        raise IngestError(
            "corrupt_file", f"{file}: the file is empty (0 bytes); upload the file again", file=file
        )


def check_file(path: str | os.PathLike[str], *, max_bytes: int | None, file: str) -> int:
    """Size of the file at ``path`` after :func:`check_size`."""
    size = Path(path).stat().st_size
    check_size(size, max_bytes=max_bytes, file=file)
    return size


# ----------------------------------------------------------------------------------------------------
# limits on what a file may make the server decode (decompression and declared-size bombs)

DEFAULT_MAX_UPLOAD_BYTES = 2 * 1024**3
"""The upload limit assumed when neither the caller nor ``DMHUB_MAX_UPLOAD_BYTES`` gives one (2 GiB,
the default of ``Settings.max_upload_bytes``)."""

DATA_BYTES_PER_UPLOAD_BYTE = 4
"""``max_data_bytes = 4 × max upload bytes``: a file near the upload limit may decode to four times
its size (int16 samples as float64, a CSV of short numbers such as ``1,2``)."""


@dataclass(frozen=True)
class IngestLimits:
    """What one uploaded file may make the readers decode, checked against the file's *declared*
    shapes, sizes and storage before anything is allocated, decompressed or written.

    Attributes
    ----------
    max_data_bytes : decoded sample bytes (channels × samples × itemsize) of the whole file
        (``too_large``); default :data:`DATA_BYTES_PER_UPLOAD_BYTE` × the upload limit.
    max_expansion : decoded bytes ÷ stored bytes allowed for compressed or unwritten data, per dataset
        and for the whole file (``decompression_bomb``); real noisy measurements compress 1–5×,
        a ZIP/gzip of zeros ~1000×, a dataset of unwritten chunks (fill values) infinitely.
    expansion_floor_bytes : decoded sizes up to this are never a bomb, whatever their ratio (a small
        test file of zeros is harmless): the decoded budget of a file is
        ``min(max_data_bytes, max(expansion_floor_bytes, max_expansion × file bytes))``.
    max_chunks : chunks of all HDF5 channel datasets together (each is a B-tree lookup per read).
    max_chunk_bytes : bytes of one HDF5 chunk (a chunk is decompressed whole to read one sample).
    max_string_bytes : bytes of one text variable (MAT char array, HDF5/NPZ string array) read as
        metadata or names.
    max_variables : HDF5 objects / MAT variables / NPZ members / TDMS channels visited.
    """

    max_data_bytes: int
    max_expansion: float = 200.0
    expansion_floor_bytes: int = 32 * 2**20
    max_chunks: int = 2**22
    max_chunk_bytes: int = 64 * 2**20
    max_string_bytes: int = 4 * 2**20
    max_variables: int = 10_000

    @classmethod
    def from_upload_bytes(cls, max_upload_bytes: int) -> IngestLimits:
        """The limits for an upload limit of ``max_upload_bytes`` (the other fields keep their defaults)."""
        return cls(max_data_bytes=DATA_BYTES_PER_UPLOAD_BYTE * int(max_upload_bytes))

    @classmethod
    def default(cls) -> IngestLimits:
        """The limits for ``DMHUB_MAX_UPLOAD_BYTES`` (read from the environment; 2 GiB if unset or
        unreadable)."""
        text = os.environ.get("DMHUB_MAX_UPLOAD_BYTES", "")
        try:
            upload = int(text) if text.strip() else DEFAULT_MAX_UPLOAD_BYTES
        except ValueError:
            upload = DEFAULT_MAX_UPLOAD_BYTES
        return cls.from_upload_bytes(upload if upload > 0 else DEFAULT_MAX_UPLOAD_BYTES)

    def decoded_budget(self, file_bytes: int) -> int:
        """Most decoded bytes a file of ``file_bytes`` bytes may yield (see ``expansion_floor_bytes``)."""
        by_ratio = self.max_expansion * max(file_bytes, 0)
        if by_ratio >= self.max_data_bytes:
            return self.max_data_bytes
        return min(self.max_data_bytes, max(self.expansion_floor_bytes, int(by_ratio)))


TRUSTED_LIMITS = IngestLimits(
    max_data_bytes=2**62,
    max_expansion=float("inf"),
    max_chunks=2**62,
    max_chunk_bytes=2**62,
    max_string_bytes=2**62,
    max_variables=2**62,
)
"""No limits: for canonical blobs this server wrote itself (``read_canonical``), never for uploads."""


def resolve_limits(
    limits: IngestLimits | None = None, *, max_bytes: int | None = None, max_data_bytes: int | None = None
) -> IngestLimits:
    """The limits a reader applies: ``limits`` if given, else derived from ``max_bytes`` (the upload
    limit the caller checks the file against) or, without it, from ``DMHUB_MAX_UPLOAD_BYTES``;
    an explicit ``max_data_bytes`` replaces the derived decoded-size limit. Never None: a caller
    that passes nothing is protected by the 2 GiB default."""
    if limits is None:
        limits = IngestLimits.from_upload_bytes(max_bytes) if max_bytes else IngestLimits.default()
    if max_data_bytes is not None:
        limits = replace(limits, max_data_bytes=int(max_data_bytes))
    return limits


def _mib(n: float) -> str:
    if n < 2**20:
        return f"{int(n):,} bytes"
    return f"{n / 2**20:,.1f} MiB" if n < 2**30 else f"{n / 2**30:,.2f} GiB"


def too_large_data(
    file: str, what: str, n_bytes: int, limits: IngestLimits, channel: str | None = None
) -> IngestError:
    """``too_large``: ``what`` (e.g. "variable 'Fx' (1000 × 6 double)") decodes to more than the limit."""
    return IngestError(
        "too_large",
        f"{file}: {what} would decode to {_mib(n_bytes)}, more than the limit of "
        f"{_mib(limits.max_data_bytes)} of sample data per file; split the record into several files "
        "or drop channels",
        file=file,
        channel=channel,
    )


def bomb(file: str, what: str, channel: str | None = None) -> IngestError:
    """``decompression_bomb``: ``what`` says which dataset/variable declares how much against what."""
    return IngestError(
        "decompression_bomb",
        f"{file}: {what}; the file is refused before decoding it. Export the data again with the "
        "vendor software (a genuine export stores what its headers declare, and measured data do not "
        "compress that well)",
        file=file,
        channel=channel,
    )


def check_decoded(
    file: str,
    what: str,
    decoded_bytes: int,
    file_bytes: int,
    limits: IngestLimits,
    *,
    stored_bytes: int | None = None,
    channel: str | None = None,
) -> None:
    """Refuse ``decoded_bytes`` (what ``what`` declares) before it is decoded.

    ``too_large`` above :attr:`IngestLimits.max_data_bytes`; ``decompression_bomb`` above the
    file's :meth:`~IngestLimits.decoded_budget` or, when ``stored_bytes`` (the bytes it occupies in
    the file) is given, when it expands more than ``max_expansion`` times beyond the floor."""
    if decoded_bytes > limits.max_data_bytes:
        raise too_large_data(file, what, decoded_bytes, limits, channel)
    budget = limits.decoded_budget(file_bytes)
    if decoded_bytes > budget:
        raise bomb(
            file,
            f"{what} declares {_mib(decoded_bytes)} of data but the file has only {file_bytes:,} bytes; "
            f"at most {limits.max_expansion:g}× the file size ({_mib(budget)}) is accepted",
            channel,
        )
    if (
        stored_bytes is not None
        and decoded_bytes > limits.expansion_floor_bytes
        and decoded_bytes > limits.max_expansion * stored_bytes
    ):
        ratio = decoded_bytes / stored_bytes if stored_bytes else float("inf")
        raise bomb(
            file,
            f"{what} declares {_mib(decoded_bytes)} of data but stores only {stored_bytes:,} bytes "
            f"(expansion {ratio:,.0f}×, limit {limits.max_expansion:g}×)",
            channel,
        )
