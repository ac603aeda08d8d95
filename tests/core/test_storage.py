"""The content-addressed blob store: streaming, deduplication, atomic visibility under a crash."""

import asyncio
import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobNotFound, BlobStore, BlobTooLarge, staged_body


def visible_blobs(root: Path) -> list[Path]:
    return [p for p in root.rglob("*") if p.is_file() and p.parent != root / "tmp"]


def test_round_trip_and_hash(tmp_path: Path) -> None:
    store = BlobStore(tmp_path)
    data = os.urandom(3 * 1024 * 1024 + 17)
    info = store.write_bytes(data)
    assert info.sha256 == hashlib.sha256(data).hexdigest()
    assert info.size_bytes == len(data) and info.created
    assert b"".join(store.iter_chunks(info.sha256)) == data
    assert store.size(info.sha256) == len(data)
    assert store.path_for(info.sha256).relative_to(tmp_path).parts[:2] == (info.sha256[:2], info.sha256[2:4])


def test_same_content_is_stored_once(tmp_path: Path) -> None:
    store = BlobStore(tmp_path)
    a = store.write_bytes(b"identical")
    b = store.write_chunks([b"iden", b"tical"])
    assert a.sha256 == b.sha256 and a.created and not b.created
    assert len(visible_blobs(tmp_path)) == 1
    assert list((tmp_path / "tmp").iterdir()) == []


def test_streaming_write_from_a_generator(tmp_path: Path) -> None:
    store = BlobStore(tmp_path)
    chunk = b"\x00\x01" * 512 * 1024
    n = 40  # 40 MiB produced lazily, never joined in memory

    def gen():  # type: ignore[no-untyped-def]
        for _ in range(n):
            yield chunk

    info = store.write_chunks(gen())
    expected = hashlib.sha256()
    for _ in range(n):
        expected.update(chunk)
    assert info.sha256 == expected.hexdigest()
    assert info.size_bytes == n * len(chunk)


def test_size_limit_leaves_nothing(tmp_path: Path) -> None:
    store = BlobStore(tmp_path)
    with pytest.raises(BlobTooLarge, match="limit of 10 bytes"):
        store.write_chunks([b"123456", b"789012"], max_bytes=10)
    assert visible_blobs(tmp_path) == []
    assert list((tmp_path / "tmp").iterdir()) == []


def test_unknown_or_malformed_hash(tmp_path: Path) -> None:
    store = BlobStore(tmp_path)
    with pytest.raises(BlobNotFound):
        store.open("0" * 64)
    with pytest.raises(BlobNotFound):
        store.open("../../etc/passwd")
    assert not store.exists("not-a-hash")


def test_blobs_are_read_only(tmp_path: Path) -> None:
    store = BlobStore(tmp_path)
    info = store.write_bytes(b"immutable")
    assert not os.access(store.path_for(info.sha256), os.W_OK) or os.geteuid() == 0
    assert (store.path_for(info.sha256).stat().st_mode & 0o222) == 0


WRITER = r"""
import sys, time
from pathlib import Path
from dmhub.core.storage import BlobStore
store = BlobStore(Path(sys.argv[1]))
def chunks():
    for i in range(10_000):
        if i == 5:
            print("writing", flush=True)
        yield b"x" * 65536
        time.sleep(0.01)
store.write_chunks(chunks())
print("finished", flush=True)
"""


def test_killed_writer_leaves_no_partial_blob(tmp_path: Path) -> None:
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    assert proc.stdout is not None
    assert proc.stdout.readline().strip() == "writing"
    time.sleep(0.2)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    # Nothing visible under a hash name; the partial data sits only in tmp/ ...
    assert visible_blobs(tmp_path) == []
    leftovers = list((tmp_path / "tmp").glob("*.part"))
    assert len(leftovers) == 1 and leftovers[0].stat().st_size > 0
    # ... and is swept on the next start.
    store = BlobStore(tmp_path)
    assert store.sweep_temporary(older_than_s=0) == 1
    assert list((tmp_path / "tmp").iterdir()) == []


def test_sweep_keeps_recent_temporary_files(tmp_path: Path) -> None:
    store = BlobStore(tmp_path)
    fh, tmp = store.temporary_file()
    fh.close()
    assert store.sweep_temporary(older_than_s=3600) == 0
    assert tmp.exists()


def test_the_writeback_flusher_syncs_while_writing_and_stops(tmp_path, monkeypatch):
    """The background fdatasync runs during the write (so the caller's final fsync finds little left) and
    stops with the block; the file's bytes are what was written."""
    import threading

    from dmhub.core.storage import WritebackFlusher

    calls: list[str] = []
    real = os.fdatasync
    monkeypatch.setattr(os, "fdatasync", lambda fd: (calls.append(threading.current_thread().name), real(fd)))
    path = tmp_path / "big.part"
    with open(path, "wb") as fh, WritebackFlusher(fh.fileno(), interval_s=0.01):
        for _ in range(20):
            fh.write(b"x" * 65536)
            fh.flush()
            time.sleep(0.005)
    n = len(calls)
    time.sleep(0.05)
    assert n > 0 and set(calls) == {"dmhub-writeback"} and len(calls) == n  # ran, then stopped
    assert path.read_bytes() == b"x" * 65536 * 20


async def _chunks(*parts: bytes):
    for part in parts:
        yield part


def test_a_staged_body_is_the_bytes_sent_and_is_removed_afterwards(tmp_path):
    store = BlobStore(tmp_path / "blobs")

    async def receive() -> tuple[bytes, bool, bool]:
        async with staged_body(store, _chunks(b"ab", b"", b"cde"), max_bytes=5, filename="f.h5") as path:
            inside = path.parent == store.tmp_dir
            content = path.read_bytes()
        return content, inside, path.exists()

    content, inside, left = asyncio.run(receive())
    assert content == b"abcde" and inside and not left
    assert list(store.tmp_dir.iterdir()) == []


def test_a_staged_body_over_the_limit_is_a_413_and_leaves_no_file(tmp_path):
    store = BlobStore(tmp_path / "blobs")

    async def receive() -> None:
        async with staged_body(store, _chunks(b"abc", b"def"), max_bytes=5, filename="big.h5"):
            raise AssertionError("the body is over the limit: the block must not run")

    with pytest.raises(ProblemError) as info:
        asyncio.run(receive())
    assert info.value.status == 413 and "big.h5: more than 5 bytes" in info.value.detail
    assert list(store.tmp_dir.iterdir()) == []
