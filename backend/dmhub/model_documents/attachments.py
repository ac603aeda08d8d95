"""Files attached to a model version's description document (the supplier's own reports, calibration
certificates, drawings): type by content sniffing, size limit, blobs in the content-addressed store.

Accepted types, recognised by their content — never by the name or the client's ``Content-Type``:

============== ==============================================================================
type           recognised by
============== ==============================================================================
PDF            starts with ``%PDF-``
PNG            the 8-byte PNG signature
JPEG           ``FF D8 FF``
plain text     valid UTF-8 (a BOM allowed) without NUL bytes, the whole file
CSV            the same, named ``.csv``
============== ==============================================================================

A name whose extension promises another type than the content (``report.pdf`` that is not a PDF, a PNG
named ``.jpg``) is refused, and so is any other extension (``.exe``, ``.zip``, ``.docx``) and any content
known to be something else (executables, archives, Office files) — 415 with the file name and what was
found. An empty file is 422; one larger than ``DMHUB_ATTACHMENT_MAX_BYTES`` (default 25 MiB) 413. The
bytes are hashed and stored as they stream in; a refused file leaves nothing behind.
"""

from __future__ import annotations

import codecs
import re
import uuid
from collections.abc import Iterator
from typing import BinaryIO

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.core.errors import ProblemError
from dmhub.core.storage import CHUNK_BYTES, BlobStore, BlobTooLarge
from dmhub.disturbance_models.models import ModelVersion
from dmhub.model_documents.models import ModelAttachment

HEAD_BYTES = 8192

TYPE_NAMES: dict[str, str] = {
    "application/pdf": "PDF",
    "image/png": "PNG",
    "image/jpeg": "JPEG",
    "text/plain": "plain text",
    "text/csv": "CSV",
}
EXTENSION_TYPES: dict[str, str] = {
    ".pdf": "application/pdf",
    ".png": "image/png",
    ".jpg": "image/jpeg",
    ".jpeg": "image/jpeg",
    ".txt": "text/plain",
    ".text": "text/plain",
    ".log": "text/plain",
    ".md": "text/plain",
    ".csv": "text/csv",
}
_SIGNATURES: tuple[tuple[bytes, str], ...] = (
    (b"%PDF-", "application/pdf"),
    (b"\x89PNG\r\n\x1a\n", "image/png"),
    (b"\xff\xd8\xff", "image/jpeg"),
)
# content known to be something else: named in the refusal
_REFUSED_SIGNATURES: tuple[tuple[bytes, str], ...] = (
    (b"MZ", "a Windows executable"),
    (b"\x7fELF", "an ELF executable"),
    (b"\xcf\xfa\xed\xfe", "a Mach-O executable"),
    (b"PK\x03\x04", "a ZIP archive (or an Office document, which is one)"),
    (b"PK\x05\x06", "an empty ZIP archive"),
    (b"\x1f\x8b", "a gzip archive"),
    (b"Rar!", "a RAR archive"),
    (b"7z\xbc\xaf\x27\x1c", "a 7-Zip archive"),
    (b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1", "an old Microsoft Office document"),
    (b"GIF8", "a GIF image"),
    (b"\x89HDF\r\n\x1a\n", "an HDF5 file"),
)
ACCEPTED_TEXT = "PDF, PNG, JPEG, plain text (UTF-8) or CSV"


def safe_filename(name: str) -> str:
    """The file name without directories and control characters, at most 255 characters."""
    base = re.split(r"[\\/]", name or "")[-1]
    base = re.sub(r"[\x00-\x1f\x7f]", "", base).strip().strip(".") or "attachment"
    if len(base) > 255:
        stem, dot, ext = base.rpartition(".")
        base = (stem[: 254 - len(ext)] + dot + ext) if dot and len(ext) < 16 else base[:255]
    return base


def _extension(filename: str) -> str:
    dot = filename.rfind(".")
    return filename[dot:].lower() if dot > 0 else ""


def _refused(filename: str, msg: str) -> ProblemError:
    return ProblemError(
        415,
        f"{filename}: {msg}",
        errors=[{"loc": ["body", "file"], "msg": msg}],
    )


def media_type_of(filename: str, head: bytes) -> str:
    """The media type of a file from its first bytes (and its extension, which must agree); 415 with
    the reason otherwise. Text is only provisionally accepted here: :func:`stored_chunks` checks the
    whole file."""
    ext = _extension(filename)
    for signature, what in _REFUSED_SIGNATURES:
        if head.startswith(signature):
            return_msg = f"the content is {what}; attach {ACCEPTED_TEXT}"
            raise _refused(filename, return_msg)
    if ext and ext not in EXTENSION_TYPES:
        raise _refused(filename, f"{ext} files are not accepted; attach {ACCEPTED_TEXT}")
    expected = EXTENSION_TYPES.get(ext)
    sniffed = next((media for signature, media in _SIGNATURES if head.startswith(signature)), None)
    if sniffed is not None:
        if expected is not None and expected != sniffed:
            raise _refused(
                filename,
                f"the name says {TYPE_NAMES[expected]} but the content is {TYPE_NAMES[sniffed]}: "
                "rename the file or attach the right one",
            )
        return sniffed
    if expected in ("application/pdf", "image/png", "image/jpeg"):
        raise _refused(
            filename,
            f"the name says {TYPE_NAMES[expected]} but the content is not one "
            f"(it starts with {head[:8]!r}): the file is damaged or not what its name says",
        )
    if b"\x00" in head:
        raise _refused(filename, f"the content is not {ACCEPTED_TEXT}")
    try:
        codecs.getincrementaldecoder("utf-8")().decode(head, final=False)
    except UnicodeDecodeError as exc:
        raise _refused(
            filename, f"the content is not UTF-8 text (byte {exc.start}): attach text files in UTF-8"
        ) from None
    return expected or "text/plain"


def stored_chunks(filename: str, media_type: str, head: bytes, rest: BinaryIO) -> Iterator[bytes]:
    """The file's bytes for the blob store; a text file is checked to be UTF-8 without NUL to the end
    (raising 415 stops the write, and the store removes its temporary file)."""
    decoder = codecs.getincrementaldecoder("utf-8")() if media_type.startswith("text/") else None
    offset = 0

    def check(chunk: bytes, final: bool) -> None:
        if decoder is None:
            return
        try:
            if b"\x00" in chunk:
                raise UnicodeDecodeError(
                    "utf-8", chunk, chunk.index(b"\x00"), chunk.index(b"\x00") + 1, "NUL"
                )
            decoder.decode(chunk, final=final)
        except UnicodeDecodeError as exc:
            raise _refused(
                filename,
                f"the content is not UTF-8 text (byte {offset + exc.start}): attach text files in UTF-8",
            ) from None

    chunk = head
    while chunk:
        nxt = rest.read(CHUNK_BYTES)
        check(chunk, final=not nxt)
        offset += len(chunk)
        yield chunk
        chunk = nxt
    if decoder is not None:
        check(b"", final=True)


def create(
    session: Session,
    *,
    blobs: BlobStore,
    version: ModelVersion,
    filename: str,
    stream: BinaryIO,
    kind: str,
    description: str,
    max_bytes: int,
    actor_id: uuid.UUID | None,
) -> ModelAttachment:
    """Sniff, size-check and store one file; the new row (the caller checked the version is a draft)."""
    name = safe_filename(filename)
    head = stream.read(HEAD_BYTES)
    if not head:
        raise ProblemError(
            422, f"{name}: the file is empty", errors=[{"loc": ["body", "file"], "msg": "empty"}]
        )
    media_type = media_type_of(name, head)
    try:
        info = blobs.write_chunks(stored_chunks(name, media_type, head, stream), max_bytes=max_bytes)
    except BlobTooLarge:
        raise ProblemError(
            413,
            f"{name}: larger than the limit of {max_bytes} bytes ({max_bytes / 2**20:g} MiB) for an attachment",
            errors=[{"loc": ["body", "file"], "msg": f"larger than {max_bytes} bytes"}],
        ) from None
    row = ModelAttachment(
        id=uuid.uuid4(),
        version_id=version.id,
        filename=name,
        media_type=media_type,
        kind=kind,
        description=description,
        size_bytes=info.size_bytes,
        sha256=info.sha256,
        uploaded_by_id=actor_id,
    )
    session.add(row)
    session.flush()
    session.refresh(row)
    return row


def list_for(session: Session, version: ModelVersion) -> list[ModelAttachment]:
    return list(
        session.scalars(
            sa.select(ModelAttachment)
            .where(ModelAttachment.version_id == version.id)
            .order_by(ModelAttachment.created_at, ModelAttachment.id)
        ).all()
    )


def delete(session: Session, attachment: ModelAttachment) -> None:
    """Remove the row. The blob stays: the store is content-addressed and shared, and blobs are immutable
    (another row may hold the same bytes)."""
    session.delete(attachment)
    session.flush()
