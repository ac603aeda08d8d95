"""Checks on uploaded names and sizes, done before a file is parsed."""

from __future__ import annotations

import os
import unicodedata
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
