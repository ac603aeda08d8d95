"""The analyses' recording reader (:func:`dmhub.analyses.inputs.read_channels`): the direct ``readinto`` of
the canonical layout gives the bytes HDF5 gives, for every layout it accepts (chunked with a partial last
chunk, contiguous, float32, a channel subset in any order), and hands anything else to HDF5 (compressed,
big-endian, chunks splitting the channels, unwritten chunks); a truncated file is an error, never silent
zeros. The :class:`~dmhub.analyses.inputs.Prefetcher` reuses a buffer only when nothing references it.
A run stored as one float64 chunk is mapped, not copied (:func:`~dmhub.analyses.inputs.map_channels`)."""

from __future__ import annotations

import uuid
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest

from dmhub.analyses.inputs import (
    Prefetcher,
    RecordingInfo,
    map_channels,
    plain_blocks,
    read_channels,
    read_plain,
)
from dmhub.ingest import open_recording, write_canonical
from dmhub.ingest.canonical import sample_layout

NAMES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")


class Blobs:
    def __init__(self, path: Path) -> None:
        self.path = path

    def path_for(self, sha256: str) -> Path:
        return self.path


def _info(n: int, names: tuple[str, ...] = NAMES) -> RecordingInfo:
    return RecordingInfo(
        uuid.uuid4(), uuid.uuid4(), "0" * 64, 3000.0, n, names, ("N",) * len(names), ("force",) * len(names)
    )


def _dataset(path: Path, x: np.ndarray, **kwargs: Any) -> None:
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("data", data=x, **kwargs)
        ds.attrs["channel_names"] = np.array(NAMES[: x.shape[0]], dtype=h5py.string_dtype())


def _hdf5(path: Path, rows: list[int]) -> np.ndarray:
    with h5py.File(path, "r") as f:
        return np.asarray(f["data"][rows, :])


@pytest.mark.parametrize(
    "case",
    [
        {"shape": (6, 240_001), "chunks": (6, 65536), "dtype": "<f8"},  # a partial last chunk
        {"shape": (6, 1000), "chunks": None, "dtype": "<f8"},  # contiguous
        {"shape": (3, 70_000), "chunks": (3, 8192), "dtype": "<f4"},  # float32, converted
        {"shape": (2, 10), "chunks": (2, 4), "dtype": "<f8"},
    ],
)
def test_the_direct_read_gives_the_bytes_hdf5_gives(tmp_path: Path, case: dict[str, Any]) -> None:
    rng = np.random.default_rng(5)
    x = rng.standard_normal(case["shape"]).astype(case["dtype"])
    path = tmp_path / "a.h5"
    _dataset(path, x, chunks=case["chunks"])
    with h5py.File(path, "r") as f:
        assert plain_blocks(f["data"]) is not None
    n_ch, n = x.shape
    names = NAMES[:n_ch]
    for rows in (list(range(n_ch)), [n_ch - 1, 0]):
        got = read_channels(Blobs(path), _info(n, names), [names[r] for r in rows])  # type: ignore[arg-type]
        expected = _hdf5(path, sorted(rows))[[sorted(rows).index(r) for r in rows]].astype(np.float64)
        assert got.dtype == np.float64 and got.tobytes() == expected.tobytes()
        out = np.full((len(rows), n), np.nan)
        back = read_channels(Blobs(path), _info(n, names), [names[r] for r in rows], out=out)  # type: ignore[arg-type]
        assert back is out and out.tobytes() == expected.tobytes()


def test_a_canonical_recording_reads_bit_for_bit(tmp_path: Path) -> None:
    x = np.random.default_rng(6).standard_normal((6, 200_000))
    src = tmp_path / "a.npz"
    np.savez(src, data=x, channel_names=np.array(NAMES), units=np.array(["N"] * 6), fs_hz=np.array(3000.0))
    blob = tmp_path / "blob.h5"
    write_canonical(open_recording(src, filename="a.npz"), blob)
    with h5py.File(blob, "r") as f:
        assert plain_blocks(f["data"]) is not None
    got = read_channels(Blobs(blob), _info(200_000), list(NAMES))  # type: ignore[arg-type]
    assert got.tobytes() == x.tobytes()


@pytest.mark.parametrize(
    "kwargs",
    [
        {"chunks": (6, 1024), "compression": "gzip"},
        {"chunks": (6, 1024), "dtype": ">f8"},
        {"chunks": (2, 1024)},  # chunks that split the channels
    ],
)
def test_other_layouts_are_read_by_hdf5(tmp_path: Path, kwargs: dict[str, Any]) -> None:
    x = np.random.default_rng(7).standard_normal((6, 5000))
    path = tmp_path / "b.h5"
    dtype = kwargs.pop("dtype", "<f8")
    _dataset(path, x.astype(dtype), **kwargs)
    with h5py.File(path, "r") as f:
        assert plain_blocks(f["data"]) is None
    got = read_channels(Blobs(path), _info(5000), list(NAMES))  # type: ignore[arg-type]
    assert got.tobytes() == x.tobytes()


def test_unwritten_chunks_are_left_to_hdf5(tmp_path: Path) -> None:
    path = tmp_path / "c.h5"
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("data", shape=(6, 5000), dtype="<f8", chunks=(6, 1024), fillvalue=0.0)
        ds[:, :1024] = 1.0  # four chunks never written
        ds.attrs["channel_names"] = np.array(NAMES, dtype=h5py.string_dtype())
    with h5py.File(path, "r") as f:
        assert plain_blocks(f["data"]) is None
    got = read_channels(Blobs(path), _info(5000), list(NAMES))  # type: ignore[arg-type]
    assert np.all(got[:, :1024] == 1.0) and np.all(got[:, 1024:] == 0.0)


def test_a_truncated_file_is_an_error(tmp_path: Path) -> None:
    x = np.random.default_rng(8).standard_normal((6, 100_000))
    path = tmp_path / "d.h5"
    _dataset(path, x, chunks=(6, 65536))
    with h5py.File(path, "r") as f:
        layout = plain_blocks(f["data"])
    assert layout is not None
    last_offset, _, last_count = layout.blocks[-1]
    with open(path, "r+b") as fh:  # cut into the last chunk's samples
        fh.truncate(last_offset + last_count * 8 // 2)
    with pytest.raises(OSError, match=r"beyond the file|short read"):
        read_plain(path, layout, range(6), np.empty((6, 100_000)))


def test_the_prefetcher_reuses_only_unreferenced_buffers() -> None:
    calls: list[tuple[int, int | None]] = []

    def loader(k: int, *, out: np.ndarray | None = None) -> np.ndarray:
        calls.append((k, None if out is None else id(out)))
        target = np.empty((2, 8)) if out is None else out
        target[...] = k
        return target

    loaders = [lambda k=k, out=None: loader(k, out=out) for k in range(8)]
    with Prefetcher(loaders, list(range(8))) as prefetch:
        signals = [prefetch.lazy(k, (2, 8)) for k in range(8)]
        values, held = [], None
        for k in range(8):
            x = np.asarray(signals[k])
            values.append(float(x[0, 0]))
            view = x[:, 2:]  # a view keeps its buffer referenced too
            assert np.all(view == k)
            if k == 3:
                held = view  # kept by the caller: its buffer must never be written again
            del x, view
        assert held is not None and np.all(held == 3) and values == [float(k) for k in range(8)]
    buffer_of_3 = next(i for k, i in calls if k == 3)
    assert buffer_of_3 is not None and buffer_of_3 == id(held.base)
    after = [i for k, i in calls[[k for k, _ in calls].index(3) + 1 :]]
    assert buffer_of_3 not in after  # never the one still held …
    ids = [i for _, i in calls if i is not None]
    assert len(set(ids)) < len(ids)  # … though buffers were reused


def _canonical_run(tmp_path: Path, x: np.ndarray) -> Path:
    names = NAMES[: x.shape[0]]
    np.savez(
        tmp_path / "src.npz",
        data=x,
        channel_names=np.array(names),
        units=np.array(["N"] * len(names)),
        fs_hz=np.array(3000.0),
    )
    write_canonical(open_recording(tmp_path / "src.npz"), tmp_path / "run.h5")
    return tmp_path / "run.h5"


def test_a_run_in_one_float64_chunk_is_mapped_with_the_bytes_hdf5_gives(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    x = np.random.default_rng(9).standard_normal((6, 240_000))  # 11.5 MB: one chunk
    path = _canonical_run(tmp_path, x)
    layout = sample_layout(path)
    assert layout is not None and layout["dtype"] == "<f8" and layout["offset"] % 4096 == 0
    info = RecordingInfo(**{**_info(240_000).__dict__, "layout": layout})
    monkeypatch.setattr(h5py, "File", None)  # with the layout recorded, HDF5 is not opened at all
    for rows in ([0, 1, 2, 3, 4, 5], [2, 3], [5]):
        got = map_channels(Blobs(path), info, [NAMES[r] for r in rows])
        assert got is not None and not got.flags.writeable  # read-only: the blob is immutable
        assert got.tobytes() == x[rows].tobytes()
    assert map_channels(Blobs(path), info, ["Fz", "Fx"]) is None  # not consecutive ascending rows: copied
    monkeypatch.undo()
    without = _info(240_000)  # no layout recorded (an older recording): found in the file
    got = map_channels(Blobs(path), without, list(NAMES))
    assert got is not None and got.tobytes() == x.tobytes()


@pytest.mark.parametrize("case", ["float32", "several chunks", "truncated"])
def test_what_cannot_be_mapped_is_copied_instead(tmp_path: Path, case: str) -> None:
    rng = np.random.default_rng(10)
    n = 400_000 if case == "several chunks" else 20_000  # 19 MB exceeds one chunk
    x = rng.standard_normal((6, n)).astype(np.float32 if case == "float32" else np.float64)
    path = _canonical_run(tmp_path, x)
    layout = sample_layout(path)
    info = RecordingInfo(**{**_info(n).__dict__, "layout": layout})
    if case == "truncated":
        assert layout is not None
        with open(path, "r+b") as fh:
            fh.truncate(layout["offset"] + 100)
        assert map_channels(Blobs(path), info, list(NAMES)) is None
        return
    assert map_channels(Blobs(path), info, list(NAMES)) is None
    assert read_channels(Blobs(path), info, list(NAMES)).tobytes() == x.astype(np.float64).tobytes()
