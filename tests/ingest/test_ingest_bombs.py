"""Decompression and declared-size bombs are refused from their headers, before anything is decoded.

Each bomb is built here, small on disk and huge when decoded: HDF5 datasets of unwritten chunks (fill
value), gzip HDF5 of zeros, a deflated NPZ of zeros, an NPZ whose .npy header forges a shape of 10¹²,
MAT 7.3 with a huge declared char variable, MAT v5 compressed zeros (plain and inside a cell), a UFF
declaring 10⁹ points. Every refusal is checked for its code, for naming the dataset/variable and the
limit, and for its cost: peak RSS growth (``getrusage`` in a fresh subprocess, so HDF5's and zlib's C
allocations count too) and ``tracemalloc`` peak (numpy's allocations) under 50 MB. Legit compressed
files still pass, and two bombs go through the HTTP upload, which must leave nothing behind.
"""

from __future__ import annotations

import json
import os
import struct
import subprocess
import sys
import zipfile
import zlib
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest

from dmhub.ingest import ERROR_CODES, IngestError, IngestLimits, open_recording
from dmhub.ingest import detect as detect_module
from dmhub.ingest.safety import DATA_BYTES_PER_UPLOAD_BYTE, resolve_limits
from tests.measurements import conftest as measurement_fixtures
from tests.measurements.test_uploads import counts

REPO = Path(__file__).resolve().parents[2]
MAX_COST_BYTES = 50 * 2**20
wheel_setup = measurement_fixtures.wheel_setup  # the upload tests' fixture (a run to upload into)

# ----------------------------------------------------------------------------------------------------
# bomb builders (each writes a small file that declares a lot)


def fill_value_h5(path: Path, n: int = 5 * 10**7, k: int = 6) -> Path:
    """k chunked float64 datasets of n samples, fill value 0, not one chunk written (~7 KB)."""
    with h5py.File(path, "w") as f:
        for i in range(k):
            ds = f.create_dataset(
                f"F{'xyz'[i % 3]}{i}", shape=(n,), chunks=(65536,), dtype="f8", fillvalue=0.0
            )
            ds.attrs["unit"] = "N"
        f.attrs["fs_hz"] = 1000.0
    return path


def gzip_zeros_h5(path: Path, n: int = 10**7) -> Path:
    """One float64 dataset of n zeros, gzip level 9, written in 1 Mi-sample slices (~1000:1)."""
    with h5py.File(path, "w") as f:
        ds = f.create_dataset(
            "Fx", shape=(n,), chunks=(2**20,), dtype="f8", compression="gzip", compression_opts=9
        )
        ds.attrs["unit"] = "N"
        zeros = np.zeros(2**20)
        for s in range(0, n, 2**20):
            ds[s : min(n, s + 2**20)] = zeros[: min(n, s + 2**20) - s]
        f.attrs["fs_hz"] = 1000.0
    return path


def _npy_header(shape: tuple[int, ...], descr: str = "<f8") -> bytes:
    import io

    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(buf, {"descr": descr, "fortran_order": False, "shape": shape})
    return buf.getvalue()


def npz_zeros(path: Path, n: int = 25_000_000) -> Path:
    """An NPZ whose member Fx.npy is n float64 zeros, deflated while streaming (~1000:1)."""
    with zipfile.ZipFile(path, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=9) as zf:
        with zf.open("Fx.npy", "w", force_zip64=True) as fh:
            fh.write(_npy_header((n,)))
            block = bytes(2**20)
            left = n * 8
            while left > 0:
                fh.write(block[: min(left, len(block))])
                left -= len(block)
        zf.writestr("fs.npy", _npy_header(()) + np.float64(1000.0).tobytes())
    return path


def npz_forged(path: Path, shape: tuple[int, ...] = (10**12,)) -> Path:
    """An NPZ whose Fx.npy header declares ``shape`` but holds 10 values (numpy would allocate 7.3 TiB)."""
    with zipfile.ZipFile(path, "w") as zf:
        zf.writestr("Fx.npy", _npy_header(shape) + np.arange(10.0).tobytes())
        zf.writestr("fs.npy", _npy_header(()) + np.float64(1000.0).tobytes())
    return path


def mat73_char(path: Path, n_chars: int = 10**8) -> Path:
    """MAT 7.3 with a numeric Fx and a 1 × n_chars char variable 'notes' whose chunks are unwritten."""
    with h5py.File(path, "w", userblock_size=512) as f:
        fx = f.create_dataset("Fx", data=np.arange(100.0).reshape(1, 100))
        fx.attrs["MATLAB_class"] = np.bytes_(b"double")
        fs = f.create_dataset("fs", data=np.array([[1000.0]]))
        fs.attrs["MATLAB_class"] = np.bytes_(b"double")
        notes = f.create_dataset(
            "notes", shape=(n_chars, 1), chunks=(65536, 1), dtype=np.uint16, fillvalue=65
        )
        notes.attrs["MATLAB_class"] = np.bytes_(b"char")
        notes.attrs["MATLAB_int_decode"] = np.int32(2)
    with open(path, "r+b") as fh:
        fh.write(
            b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Jan  1 00:00:00 2024 HDF5 schema 1.00 ."
        )
    return path


def _el(mdtype: int, payload: bytes) -> bytes:
    return struct.pack("<II", mdtype, len(payload)) + payload + b"\0" * (-len(payload) % 8)


def _matrix_head(mx_class: int, dims: tuple[int, ...], name: str) -> bytes:
    return (
        _el(6, struct.pack("<II", mx_class, 0))  # array flags
        + _el(5, struct.pack("<" + "i" * len(dims), *dims))  # dimensions
        + _el(1, name.encode())  # array name
    )


def mat5_zeros(path: Path, n: int = 10**7, *, in_cell: bool = False) -> Path:
    """A MAT v5 file with one compressed variable: an n × 1 double of zeros ('Fx'), or a 1 × 1 cell
    'c' holding it (whosmat then shows only the 1 × 1 cell). Deflated while streaming (~1000:1)."""
    inner_head = _matrix_head(6, (n, 1), "" if in_cell else "Fx")
    data_tag = struct.pack("<II", 9, n * 8)
    inner_len = len(inner_head) + len(data_tag) + n * 8
    prefix = struct.pack("<II", 14, inner_len) + inner_head + data_tag
    if in_cell:
        outer_head = _matrix_head(1, (1, 1), "c")
        prefix = struct.pack("<II", 14, len(outer_head) + 8 + inner_len) + outer_head + prefix
    deflate = zlib.compressobj(9)
    parts = [deflate.compress(prefix)]
    block = bytes(2**20)
    left = n * 8
    while left > 0:
        parts.append(deflate.compress(block[: min(left, len(block))]))
        left -= len(block)
    parts.append(deflate.flush())
    body = b"".join(parts)
    header = (
        b"MATLAB 5.0 MAT-file, written by test_ingest_bombs".ljust(116)
        + b"\0" * 8
        + struct.pack("<H", 0x0100)
        + b"IM"
    )
    fs = _matrix_head(6, (1, 1), "fs") + _el(9, struct.pack("<d", 1000.0))
    path.write_bytes(header + struct.pack("<II", 15, len(body)) + body + _el(14, fs))
    return path


def uff_points(path: Path, uff58: Any, declared: int = 10**9) -> Path:
    """A valid ASCII UFF 58 of 6 points whose record 7 then declares ``declared`` points."""
    import pyuff

    path.unlink(missing_ok=True)
    pyuff.UFF(str(path)).write_sets(uff58(data=np.arange(6.0), id1="acc"), mode="overwrite")
    lines = path.read_text().split("\n")
    # record 7: ordinate data type, number of points, abscissa spacing, min, increment, z value
    row = next(i for i, line in enumerate(lines) if line[10:20].strip() == "6" and "e-03" in line)
    lines[row] = lines[row][:10] + f"{declared:10d}" + lines[row][20:]
    path.write_text("\n".join(lines))
    return path


# ----------------------------------------------------------------------------------------------------
# measuring a refusal in a fresh process

_PROBE = r"""
import json, resource, sys, tracemalloc
import h5py, numpy, scipy.io, scipy.io.matlab, pyuff, nptdms, zipfile, zlib
from dmhub.ingest import IngestError, open_recording
path, name, kwargs = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
tracemalloc.start()
try:
    open_recording(path, filename=name, **kwargs).validate()
    out = {"code": None}
except IngestError as exc:
    out = {"code": exc.code, "detail": exc.detail, "channel": exc.channel}
out["traced_peak"] = tracemalloc.get_traced_memory()[1]
out["rss_growth"] = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) * 1024
print(json.dumps(out))
"""


def refuse_measured(path: Path, **kwargs: Any) -> dict[str, Any]:
    """Open ``path`` in a subprocess; the refusal and its peak RSS growth / tracemalloc peak (bytes)."""
    env = {**os.environ, "PYTHONPATH": str(REPO / "backend")}
    env.pop("DMHUB_MAX_UPLOAD_BYTES", None)
    proc = subprocess.run(
        [sys.executable, "-c", _PROBE, str(path), path.name, json.dumps(kwargs)],
        capture_output=True,
        text=True,
        env=env,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    result: dict[str, Any] = json.loads(proc.stdout.strip().splitlines()[-1])
    assert result["code"] is not None, f"{path.name} was accepted"
    assert result["rss_growth"] < MAX_COST_BYTES, result
    assert result["traced_peak"] < MAX_COST_BYTES, result
    assert result["code"] in ERROR_CODES
    assert path.name in result["detail"], "the detail names the file"
    return result


# ----------------------------------------------------------------------------------------------------
# the bombs


def test_fill_value_hdf5_is_refused_naming_the_dataset(tmp_path):
    path = fill_value_h5(tmp_path / "fill.h5")
    assert path.stat().st_size < 20_000  # declares 6 × 400 MB
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "dataset '/Fx0'" in r["detail"] and "0 of its 763 chunks written" in r["detail"]
    assert "fill value" in r["detail"] and "limit of 200× expansion" in r["detail"]
    assert r["channel"] == "/Fx0"


def test_many_small_fill_value_datasets_are_refused_together(tmp_path):
    # each 30 MB dataset stays under the 32 MiB floor; together they exceed the file's budget
    path = fill_value_h5(tmp_path / "many.h5", n=3_750_000, k=40)
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "the 40 channel dataset(s) together" in r["detail"] and "at most 200× the file size" in r["detail"]


def test_gzip_hdf5_of_zeros_is_refused(tmp_path):
    path = gzip_zeros_h5(tmp_path / "zeros.h5")
    assert path.stat().st_size < 400_000  # declares 80 MB
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "dataset '/Fx'" in r["detail"] and "is compressed" in r["detail"]
    assert "limit of 200× expansion" in r["detail"]


def test_canonical_layout_with_unwritten_chunks_is_refused(tmp_path):
    path = tmp_path / "canonical.h5"
    with h5py.File(path, "w") as f:
        f.attrs.update(
            dmhub_format="dmhub.recording", format_version=1, fs_hz=1000.0, t0_s=0.0, n_samples=10**8
        )
        f.attrs["metadata_json"] = "{}"
        f.create_dataset("data", shape=(1, 10**8), chunks=(1, 65536), dtype="f8")
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb" and "dataset '/data'" in r["detail"]


def test_deflated_npz_of_zeros_is_refused_from_the_zip_directory(tmp_path):
    path = npz_zeros(tmp_path / "zeros.npz")
    assert path.stat().st_size < 400_000  # declares 200 MB
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "array 'Fx' declares 190.7 MiB" in r["detail"] and "at most 200× the file size" in r["detail"]
    assert r["channel"] == "Fx"


def test_npz_with_a_forged_shape_is_refused_before_numpy_allocates(tmp_path):
    path = npz_forged(tmp_path / "forged.npz")
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "array 'Fx' (shape (1000000000000,), float64)" in r["detail"]
    assert "8,000,000,000,000 bytes" in r["detail"] and "holds only 80 bytes" in r["detail"]


def test_npz_forged_shape_below_the_data_limit_but_beyond_the_member(tmp_path):
    # 10⁶ declared values, 10 held: numpy would allocate 8 MB and then fail; refused before that
    with pytest.raises(IngestError) as err:
        open_recording(npz_forged(tmp_path / "short.npz", shape=(10**6,)))
    assert err.value.code == "decompression_bomb" and "holds only 80 bytes" in err.value.detail


def test_mat73_with_a_huge_char_variable_is_refused(tmp_path):
    path = mat73_char(tmp_path / "notes.mat")
    assert path.stat().st_size < 20_000  # declares 10⁸ characters
    r = refuse_measured(path)
    assert r["code"] == "too_large"
    assert "char variable 'notes'" in r["detail"] and "limit of 4,194,304 bytes" in r["detail"]


def test_mat73_fill_value_matrix_is_refused(tmp_path, mat73_writer):
    path = tmp_path / "fill73.mat"
    mat73_writer(path, {"fs": 1000.0})
    with h5py.File(path, "r+") as f:
        ds = f.create_dataset("Fx", shape=(1, 10**8), chunks=(1, 65536), dtype="f8")
        ds.attrs["MATLAB_class"] = np.bytes_(b"double")
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb" and "dataset '/Fx'" in r["detail"]


def test_mat5_builder_writes_what_scipy_reads(tmp_path):
    import scipy.io

    plain = scipy.io.loadmat(mat5_zeros(tmp_path / "a.mat", n=10))
    assert plain["Fx"].shape == (10, 1) and not plain["Fx"].any() and plain["fs"][0, 0] == 1000.0
    cell = scipy.io.loadmat(mat5_zeros(tmp_path / "b.mat", n=10, in_cell=True))
    assert cell["c"][0, 0].shape == (10, 1)


def test_mat5_compressed_zeros_are_refused_while_counting(tmp_path):
    path = mat5_zeros(tmp_path / "zeros.mat")
    assert path.stat().st_size < 200_000  # declares 80 MB
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "variables up to 'Fx' inflate to more than 32.0 MiB" in r["detail"]
    assert "at most 200× the file size" in r["detail"]


def test_mat5_forged_dimensions_are_refused_from_the_header(tmp_path):
    # uncompressed, 10 doubles stored but dimensions 10⁷ × 1 declared: whosmat's header is the check
    head = _matrix_head(6, (10**7, 1), "Fx") + _el(9, np.zeros(10).tobytes())
    header = b"MATLAB 5.0 MAT-file".ljust(116) + b"\0" * 8 + struct.pack("<H", 0x0100) + b"IM"
    path = tmp_path / "forged.mat"
    path.write_bytes(header + _el(14, head))
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "variable 'Fx' (10000000 × 1 double) declares 76.3 MiB" in r["detail"]
    assert "at most 200× the file size" in r["detail"]


def test_mat5_compressed_zeros_in_a_cell_are_refused_while_counting(tmp_path):
    path = mat5_zeros(tmp_path / "cell.mat", in_cell=True)
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "'c'" in r["detail"] and "32.0 MiB" in r["detail"] and "200× the file size" in r["detail"]


def test_uff_declaring_a_billion_points_is_refused(tmp_path, uff58):
    path = uff_points(tmp_path / "points.uff", uff58)
    r = refuse_measured(path)
    assert r["code"] == "decompression_bomb"
    assert "dataset 58 #1 (acc) declares 1,000,000,000 points" in r["detail"]
    assert f"the file has only {path.stat().st_size:,} bytes" in r["detail"]


def test_numpy_errors_from_absurd_shapes_are_ingest_errors(tmp_path, monkeypatch):
    path = npz_forged(tmp_path / "x.npz", shape=(10,))

    def explode(exc: BaseException) -> Any:
        def probe(*args: Any, **kwargs: Any) -> Any:
            raise exc

        return probe

    for exc, code in (
        (MemoryError(), "too_large"),
        (OverflowError("big"), "too_large"),
        (ValueError("x"), "corrupt_file"),
    ):
        monkeypatch.setattr(detect_module.npz, "probe", explode(exc))
        with pytest.raises(IngestError) as err:
            open_recording(path)
        assert err.value.code == code and "x.npz" in err.value.detail


# ----------------------------------------------------------------------------------------------------
# limits: where they come from


def test_limits_derive_from_the_upload_limit(monkeypatch):
    monkeypatch.delenv("DMHUB_MAX_UPLOAD_BYTES", raising=False)
    assert IngestLimits.default().max_data_bytes == DATA_BYTES_PER_UPLOAD_BYTE * 2 * 1024**3
    monkeypatch.setenv("DMHUB_MAX_UPLOAD_BYTES", "1048576")
    assert IngestLimits.default().max_data_bytes == 4 * 2**20
    assert resolve_limits(max_bytes=1000).max_data_bytes == 4000
    assert resolve_limits(max_bytes=1000, max_data_bytes=10).max_data_bytes == 10
    limits = IngestLimits(max_data_bytes=10**9)
    assert limits.decoded_budget(10) == 32 * 2**20  # small files: the floor
    assert limits.decoded_budget(10**6) == 200 * 10**6
    assert limits.decoded_budget(10**8) == 10**9  # capped by max_data_bytes


def test_max_data_bytes_refuses_a_genuine_file_as_too_large(tmp_path):
    path = tmp_path / "noisy.h5"
    with h5py.File(path, "w") as f:
        f.create_dataset("Fx", data=np.random.default_rng(1).normal(size=10_000)).attrs["unit"] = "N"
        f.attrs["fs_hz"] = 1000.0
    with pytest.raises(IngestError) as err:
        open_recording(path, max_data_bytes=50_000)
    assert err.value.code == "too_large" and "limit of" in err.value.detail


# ----------------------------------------------------------------------------------------------------
# legit compressed files still pass


def test_legit_gzip_hdf5_of_noisy_data_passes(tmp_path):
    rng = np.random.default_rng(20240514)
    n = 2**20
    # 16-bit ADC counts of a sine plus noise, scaled to volts: compresses ~1.3:1 with shuffle + gzip
    counts = np.round(3000 * np.sin(2 * np.pi * 37 * np.arange(n) / 4096) + rng.normal(0, 200, (3, n)))
    data = (counts * 1e-4).astype(np.float32)
    path = tmp_path / "noisy.h5"
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("data", data=data, chunks=(3, 65536), compression="gzip", shuffle=True)
        ds.attrs["channel_names"] = ["Fx", "Fy", "Fz"]
        ds.attrs["units"] = ["N", "N", "N"]
        f.attrs["fs_hz"] = 4096.0
    assert path.stat().st_size < data.nbytes  # it is compressed
    rec = open_recording(path, max_bytes=path.stat().st_size)  # the tightest derived limits
    assert rec.names == ("Fx", "Fy", "Fz") and rec.n_samples == n
    np.testing.assert_array_equal(rec.to_array(), data)


def test_legit_small_files_of_zeros_pass_under_the_floor(tmp_path):
    # 8 MB of zeros compress ~1000:1 but stay under the 32 MiB floor: harmless, accepted
    np.savez_compressed(
        tmp_path / "quiet.npz",
        Fx=np.zeros(10**6),
        fs=1000.0,
        units=np.array(["N"]),
        channels=np.array(["Fx"]),
    )
    rec = open_recording(tmp_path / "quiet.npz")
    assert rec.n_samples == 10**6
    rec.validate()


# ----------------------------------------------------------------------------------------------------
# through the upload endpoint


@pytest.mark.parametrize(
    ("builder", "name"),
    [(fill_value_h5, "fill.h5"), (npz_forged, "forged.npz")],
)
def test_upload_of_a_bomb_is_refused_and_leaves_nothing(builder, name, tmp_path, client_as, wheel_setup, app):  # type: ignore[no-untyped-def]
    path = builder(tmp_path / name)
    a = client_as("supplier_a")
    before = counts(app)
    r = a.post(
        f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
        params={"filename": name},
        content=path.read_bytes(),
    )
    assert r.status_code in (413, 422), (r.status_code, r.text)
    body = r.json()
    assert body["code"] == "decompression_bomb", body
    assert name in body["detail"] and "limit" in body["detail"]
    assert counts(app) == before, "a refused bomb left a row, a blob or a staging file behind"
