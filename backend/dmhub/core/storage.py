"""Content-addressed blob store on a local folder.

Blobs are named by the SHA-256 of their bytes. A write streams into a temporary file inside the store,
hashing as it goes, is fsynced, and is then atomically renamed to its final name (and the directory
fsynced), so a crash at any point never leaves a partial blob visible under a hash name. Temporary files
left by a crash are swept by :meth:`BlobStore.sweep_temporary`.
"""

from __future__ import annotations

import hashlib
import os
import re
import tempfile
import threading
import time
from collections.abc import AsyncIterator, Iterable, Iterator
from contextlib import asynccontextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

from dmhub.core.errors import ProblemError

CHUNK_BYTES = 1024 * 1024
_HASH_RE = re.compile(r"^[0-9a-f]{64}$")


class BlobNotFound(KeyError):
    pass


class BlobTooLarge(ValueError):
    def __init__(self, limit: int) -> None:
        super().__init__(f"the data is larger than the limit of {limit} bytes")
        self.limit = limit


@dataclass(frozen=True)
class BlobInfo:
    sha256: str
    size_bytes: int
    created: bool  # False when identical content was already stored


def _fsync_dir(path: Path) -> None:
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


class WritebackFlusher:
    """While a large file is being written, push what has been written so far to the disk from a
    background thread (``fdatasync`` releases the GIL), so that the disk writes overlap the work that
    produces the bytes and the final ``fsync`` finds little left — without it the fsync of a 520 MB upload
    waits for the whole file after the last byte (0.7–0.9 s here). The final fsync stays with the caller:
    this only changes when the pages are written, not what is guaranteed.

    ``with WritebackFlusher(fh.fileno()): …write…``"""

    def __init__(self, fd: int, *, interval_s: float = 0.05) -> None:
        self._fd = fd
        self._interval_s = interval_s
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="dmhub-writeback", daemon=True)

    def _run(self) -> None:
        while not self._stop.wait(self._interval_s):
            try:
                os.fdatasync(self._fd)
            except OSError:  # the caller's own fsync reports a real failure
                return

    def __enter__(self) -> WritebackFlusher:
        self._thread.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self._stop.set()
        self._thread.join()


class BlobStore:
    def __init__(self, root: Path) -> None:
        self.root = Path(root)
        self.tmp_dir = self.root / "tmp"
        self.staging_dir = self.root / "staging"
        """Bytes of uploads still being received or waiting for a channel mapping: one file per upload row,
        kept as long as the row (never swept by age, unlike :attr:`tmp_dir`)."""
        self.root.mkdir(parents=True, exist_ok=True)
        self.tmp_dir.mkdir(parents=True, exist_ok=True)
        self.staging_dir.mkdir(parents=True, exist_ok=True)

    # -- naming ---------------------------------------------------------------------------------------------
    def path_for(self, sha256: str) -> Path:
        if not _HASH_RE.match(sha256):
            raise BlobNotFound(sha256)
        return self.root / sha256[:2] / sha256[2:4] / sha256

    def exists(self, sha256: str) -> bool:
        try:
            return self.path_for(sha256).is_file()
        except BlobNotFound:
            return False

    # -- writing --------------------------------------------------------------------------------------------
    def temporary_file(self) -> tuple[BinaryIO, Path]:
        """An open temporary file inside the store (same filesystem, so the final rename is atomic)."""
        fd, name = tempfile.mkstemp(prefix="blob-", suffix=".part", dir=self.tmp_dir)
        return os.fdopen(fd, "w+b"), Path(name)

    def staging_path(self, key: str) -> Path:
        """Where the staged bytes of upload ``key`` (its id) live."""
        if not re.fullmatch(r"[0-9a-f-]{1,64}", key):
            raise ValueError(f"staging key {key!r} must be an upload id")
        return self.staging_dir / f"{key}.upload"

    def staged_keys(self) -> list[str]:
        """The keys of every staged file (for the startup cross-check against the upload rows)."""
        return sorted(p.name.removesuffix(".upload") for p in self.staging_dir.glob("*.upload"))

    def link_for_adoption(self, path: Path) -> Path:
        """A second name for ``path`` in the temporary folder (a hard link, else a copy), to adopt as a blob
        while the original stays in place until the row that points at the blob is committed."""
        fd, name = tempfile.mkstemp(prefix="blob-", suffix=".part", dir=self.tmp_dir)
        os.close(fd)
        tmp = Path(name)
        tmp.unlink()
        try:
            os.link(path, tmp)
        except OSError:
            import shutil

            shutil.copyfile(path, tmp)
        return tmp

    def write_chunks(self, chunks: Iterable[bytes], *, max_bytes: int | None = None) -> BlobInfo:
        """Store the concatenation of ``chunks`` without holding it in memory."""
        fh, tmp = self.temporary_file()
        digest = hashlib.sha256()
        size = 0
        try:
            with fh:
                for chunk in chunks:
                    if not chunk:
                        continue
                    size += len(chunk)
                    if max_bytes is not None and size > max_bytes:
                        raise BlobTooLarge(max_bytes)
                    digest.update(chunk)
                    fh.write(chunk)
                fh.flush()
                os.fsync(fh.fileno())
            return self._commit(tmp, digest.hexdigest(), size)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise

    def write_file(self, src: BinaryIO, *, max_bytes: int | None = None) -> BlobInfo:
        return self.write_chunks(iter(lambda: src.read(CHUNK_BYTES), b""), max_bytes=max_bytes)

    def write_bytes(self, data: bytes) -> BlobInfo:
        return self.write_chunks([data])

    def adopt(self, tmp: Path, *, sha256: str | None = None) -> BlobInfo:
        """Commit a finished temporary file of this store (e.g. one written by h5py) under its hash.

        ``sha256`` may be passed when the caller has just hashed the same closed file, to avoid a second
        pass over a large file."""
        if sha256 is not None:
            with open(tmp, "rb") as fh:
                os.fsync(fh.fileno())
            return self._commit(tmp, sha256, tmp.stat().st_size)
        digest = hashlib.sha256()
        size = 0
        with open(tmp, "rb") as fh:
            for chunk in iter(lambda: fh.read(CHUNK_BYTES), b""):
                digest.update(chunk)
                size += len(chunk)
            os.fsync(fh.fileno())
        return self._commit(tmp, digest.hexdigest(), size)

    def _commit(self, tmp: Path, sha256: str, size: int) -> BlobInfo:
        final = self.path_for(sha256)
        if final.is_file():
            tmp.unlink(missing_ok=True)
            return BlobInfo(sha256, size, created=False)
        final.parent.mkdir(parents=True, exist_ok=True)
        os.chmod(tmp, 0o444)  # blobs are immutable
        os.replace(tmp, final)
        _fsync_dir(final.parent)
        return BlobInfo(sha256, size, created=True)

    # -- reading --------------------------------------------------------------------------------------------
    def open(self, sha256: str) -> BinaryIO:
        path = self.path_for(sha256)
        try:
            return open(path, "rb")
        except FileNotFoundError as exc:
            raise BlobNotFound(sha256) from exc

    def iter_chunks(self, sha256: str, chunk_bytes: int = CHUNK_BYTES) -> Iterator[bytes]:
        with self.open(sha256) as fh:
            yield from iter(lambda: fh.read(chunk_bytes), b"")

    def size(self, sha256: str) -> int:
        try:
            return self.path_for(sha256).stat().st_size
        except FileNotFoundError as exc:
            raise BlobNotFound(sha256) from exc

    def delete(self, sha256: str) -> None:
        """Remove a blob that no row references (used to undo a rejected upload)."""
        self.path_for(sha256).unlink(missing_ok=True)

    # -- health and housekeeping ----------------------------------------------------------------------------
    def check_writable(self) -> None:
        fh, tmp = self.temporary_file()
        with fh:
            fh.write(b"ok")
        tmp.unlink()

    def sweep_temporary(self, older_than_s: float = 3600.0) -> int:
        """Delete temporary files left by crashed writers; returns how many were removed."""
        now = time.time()
        removed = 0
        for p in self.tmp_dir.glob("*.part"):
            try:
                if now - p.stat().st_mtime >= older_than_s:
                    p.unlink()
                    removed += 1
            except FileNotFoundError:
                continue
        return removed


@asynccontextmanager
async def staged_body(
    blobs: BlobStore, chunks: AsyncIterator[bytes], *, max_bytes: int, filename: str
) -> AsyncIterator[Path]:
    """A raw request body (``request.stream()``) written to a temporary file of ``blobs`` — a 413 once it
    passes ``max_bytes`` — and the file's path; the file is removed when the block ends."""
    fh, staging = blobs.temporary_file()
    fh.close()
    try:
        received = 0
        with open(staging, "wb") as out:
            async for chunk in chunks:
                received += len(chunk)
                if received > max_bytes:
                    raise ProblemError(
                        413, f"{filename}: more than {max_bytes} bytes", slug="ingest/too-large"
                    )
                out.write(chunk)
        yield staging
    finally:
        staging.unlink(missing_ok=True)
