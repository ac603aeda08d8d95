"""Response headers built from request or stored text: never the raw text itself.

A header value must be Latin-1 without CR/LF. A raw query value (an ``axis``), a model name or a channel
name written into a header failed to encode (a 500) or, with CR/LF, broke the response. So a variant's
ETag is a hash of its parts, and a download name is an ASCII fallback plus its RFC 5987 UTF-8 form.
"""

from __future__ import annotations

import hashlib
import re
from urllib.parse import quote

_UNSAFE_IN_NAME = re.compile(r"[^A-Za-z0-9._-]+")


def etag(*parts: str) -> str:
    """A strong ETag naming one representation: the SHA-256 of ``parts`` (e.g. the content hash, the
    format and the axis), quoted. Equal parts give equal tags; any text is safe to pass."""
    digest = hashlib.sha256("\x1f".join(parts).encode("utf-8", "surrogatepass")).hexdigest()
    return f'"{digest[:40]}"'


def ascii_filename(name: str, *, fallback: str = "download") -> str:
    """``name`` reduced to ``A-Z a-z 0-9 . _ -`` (runs of anything else become one ``_``)."""
    return _UNSAFE_IN_NAME.sub("_", name).strip("_.") or fallback


def content_disposition(filename: str, *, inline: bool = False) -> str:
    """``attachment; filename="…"; filename*=UTF-8''…``: an ASCII name for old clients, the exact name
    (percent-encoded UTF-8) for the others."""
    kind = "inline" if inline else "attachment"
    return f"{kind}; filename=\"{ascii_filename(filename)}\"; filename*=UTF-8''{quote(filename, safe='')}"
