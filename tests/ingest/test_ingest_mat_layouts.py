"""MAT files as vendors and MATLAB write them: flavour detection by content (v4, v5/v7, HDF5-based v7.3
whatever the header text), scipy's own test files as a corpus, struct layouts, start times."""

from __future__ import annotations

from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
import scipy.io

from dmhub.ingest import (
    ChannelMapping,
    IngestError,
    detect_format,
    open_recording,
    probe_recording,
    read_canonical,
    write_canonical,
)
from dmhub.ingest import mat as mat_reader

SCIPY_MAT = Path(scipy.io.__file__).parent / "matlab/tests/data"
CORPUS = sorted(SCIPY_MAT.glob("*.mat"))
RNG = np.random.default_rng(2024)
N = 3000
DATA = RNG.normal(size=(N, 3))
FX, FY, FZ = (np.ascontiguousarray(DATA[:, i]) for i in range(3))


def _bitwise(a: np.ndarray, b: np.ndarray) -> None:
    assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


# ---------------------------------------------------------------------------------------------------
# scipy's test files: each is read (numeric vectors/matrices → channels that need units) or refused
# with what it holds; never another exception


@pytest.mark.skipif(not CORPUS, reason="scipy's MATLAB test files are not installed")
@pytest.mark.parametrize("path", CORPUS, ids=[p.name for p in CORPUS])
def test_scipy_corpus_is_read_or_refused_with_what_it_holds(path):
    try:
        layout = probe_recording(path)
    except IngestError as exc:
        assert exc.code in ("no_channels", "not_time_data", "corrupt_file", "truncated_file"), exc
        assert path.name in exc.detail
        if exc.code == "no_channels":
            assert "holds only" in exc.detail and "numeric time series" in exc.detail
        return
    data = [r for r in layout.raw_channels if not r.is_time]
    assert data and all(r.n_samples and r.n_samples > 1 for r in data)
    with pytest.raises(IngestError) as err:  # these files state no units (one an unknown one) nor a rate
        open_recording(path)
    assert err.value.code in ("needs_mapping", "unknown_unit", "missing_sample_rate")


@pytest.mark.parametrize(
    "name, phrase",
    [
        ("teststring_4.2c_SOL2.mat", "'teststring' (text)"),
        ("teststring_7.4_GLNX86.mat", "'teststring' (text)"),
        ("testsparse_7.4_GLNX86.mat", "'testsparse' (a sparse matrix)"),
        ("testsparse_4.2c_SOL2.mat", "'testsparse' (a sparse matrix)"),
        ("testcell_7.1_GLNX86.mat", "'testcell' (a cell array)"),
        ("testfunc_7.4_GLNX86.mat", "'testfunc' (a function handle)"),
        ("test3dmatrix_7.4_GLNX86.mat", "'test3dmatrix' (a 3-D array 2 × 3 × 4)"),
        ("testminus_4.2c_SOL2.mat", "'testminus' (a scalar)"),
        ("teststructarr_7.4_GLNX86.mat", "'teststructarr' (a struct array)"),
    ],
)
def test_refusals_say_what_the_file_holds(name, phrase):
    with pytest.raises(IngestError) as err:
        open_recording(SCIPY_MAT / name)
    assert err.value.code == "no_channels" and phrase in err.value.detail


@pytest.mark.parametrize(
    "name, version",
    [
        ("testdouble_4.2c_SOL2.mat", "4"),  # big-endian v4
        ("testvec_4_GLNX86.mat", "4"),
        ("testdouble_6.1_SOL2.mat", "5"),
        ("testdouble_7.4_GLNX86.mat", "5"),
        ("testhdf5_7.4_GLNX86.mat", "7.3"),  # header "MATLAB 7.0 MAT-file", HDF5 at 512
    ],
)
def test_flavour_by_content_and_values_as_scipy_or_h5py_read_them(name, version):
    path = SCIPY_MAT / name
    assert mat_reader.mat_version(path) == version and detect_format(path) == "mat"
    layout = probe_recording(path)
    assert layout.metadata["mat.version"] == version
    key = layout.raw_channels[0].key
    skip = [ChannelMapping(r.key, skip=True) for r in layout.raw_channels[1:]]
    rec = open_recording(path, mapping=[ChannelMapping(key, name="Fx", unit="N"), *skip], fs_hz=10.0)
    if version == "7.3":
        import h5py

        with h5py.File(path, "r") as f:
            expected = np.asarray(f[key][()]).ravel()
    else:
        expected = np.asarray(scipy.io.loadmat(path, squeeze_me=True)[key], dtype=np.float64).ravel()
    np.testing.assert_array_equal(rec.to_array()[0], expected)
    assert rec.to_array().dtype.byteorder in "=|"


def test_v4_written_by_scipy_and_a_truncated_v4(tmp_path):
    path = tmp_path / "v4.mat"
    scipy.io.savemat(path, {"Fx": FX.reshape(-1, 1), "Fz": FZ.reshape(-1, 1), "fs": 500.0}, format="4")
    assert not path.read_bytes().startswith(b"MATLAB")
    rec = open_recording(path, mapping=[ChannelMapping("Fx", unit="N"), ChannelMapping("Fz", unit="N")])
    assert rec.metadata["mat.version"] == "4" and rec.fs_hz == 500.0 and rec.names == ("Fx", "Fz")
    _bitwise(rec.to_array(), np.vstack([FX, FZ]))
    cut = tmp_path / "cut.mat"
    cut.write_bytes(path.read_bytes()[:-100])
    with pytest.raises(IngestError) as err:
        open_recording(cut)
    assert err.value.code == "truncated_file" and "cut.mat" in err.value.detail
    with pytest.raises(IngestError) as err:
        open_recording(SCIPY_MAT / "debigged_m4.mat")  # declares 3 GB in a 1 kB file: nothing allocated
    assert err.value.code == "truncated_file"


def test_hdf5_based_mat_whatever_the_header_text(tmp_path, mat73_writer):
    path = tmp_path / "v70.mat"
    mat73_writer(
        path,
        {"Fx": FX, "fs": np.array(256.0), "units": {"Fx": "N"}},
        header=b"MATLAB 7.0 MAT-file, Platform: PCWIN64, Created on: Tue Feb  6 10:00:00 2024 HDF5 schema 1.00 .",
    )
    rec = open_recording(path)
    assert rec.metadata["mat.version"] == "7.3" and rec.fs_hz == 256.0
    _bitwise(rec.to_array()[0], FX)
    # a bare HDF5 file named .mat is the same reader
    with open(path, "rb") as fh:
        fh.seek(512)
        body = fh.read()
    bare = tmp_path / "bare.mat"
    bare.write_bytes(body)
    assert mat_reader.mat_version(bare) == "7.3"


# ---------------------------------------------------------------------------------------------------
# struct layouts


def test_v5_struct_with_data_matrix_fs_names_units_t0(tmp_path):
    path = tmp_path / "rec.mat"
    rec_struct = {
        "data": DATA,
        "fs": 2000.0,
        "names": np.array(["Fx", "Fy", "Fz"], dtype=object),
        "units": np.array(["N", "N", "mN"], dtype=object),
        "t0": 0.5,
    }
    scipy.io.savemat(path, {"rec": rec_struct})
    rec = open_recording(path)
    assert rec.names == ("Fx", "Fy", "Fz") and rec.fs_hz == 2000.0 and rec.t0_s == 0.5
    assert [c.raw for c in rec.channels] == ["rec.data[0]", "rec.data[1]", "rec.data[2]"]
    assert rec.metadata["fs_origin"] == "the field rec.fs"
    data = rec.to_array()
    _bitwise(data[:2], DATA[:, :2].T.copy())
    np.testing.assert_array_equal(data[2], FZ * 1e-3)


@pytest.mark.parametrize("rate", [{"Fs": 1000.0}, {"sample_rate": 1000.0}, {"dt": 1e-3}])
def test_v5_struct_channels_by_row_with_char_matrix_names(tmp_path, rate):
    path = tmp_path / "rows.mat"
    # a list of str is saved as a char matrix (rows padded with blanks)
    scipy.io.savemat(path, {"rec": {"data": DATA.T, "channel_names": ["Fx", "Fy", "Mz"], **rate}})
    layout = probe_recording(path)
    assert [r.name for r in layout.raw_channels] == ["Fx", "Fy", "Mz"]
    units = [ChannelMapping(f"rec.data[{i}]", unit=u) for i, u in enumerate(["N", "N", "N m"])]
    rec = open_recording(path, mapping=units)
    assert rec.fs_hz == pytest.approx(1000.0, rel=1e-15) and rec.channels[2].quantity == "torque"
    _bitwise(rec.to_array(), DATA.T.copy())


def test_v5_struct_of_vectors(tmp_path):
    path = tmp_path / "vec.mat"
    fy32 = FY.astype(np.float32)
    scipy.io.savemat(
        path, {"rec": {"Fx": FX, "Fy": fy32, "fs": 4096.0, "units": {"Fx": "N", "Fy": "N"}}, "note": "run 3"}
    )
    rec = open_recording(path)
    assert rec.names == ("Fx", "Fy") and [c.raw for c in rec.channels] == ["rec.Fx", "rec.Fy"]
    assert rec.fs_hz == 4096.0 and rec.metadata["mat.note"] == "run 3"
    data = rec.to_array()
    _bitwise(data[0], FX)
    np.testing.assert_array_equal(data[1], fy32.astype(np.float64))


def test_v5_two_structs_with_the_same_field_names_and_rates(tmp_path):
    path = tmp_path / "two.mat"
    units = {"Fx": "N"}
    scipy.io.savemat(
        path, {"a": {"Fx": FX, "fs": 100.0, "units": units}, "b": {"Fx": FY, "fs": 100.0, "units": units}}
    )
    rec = open_recording(path)
    assert rec.names == ("a.Fx", "b.Fx") and rec.fs_hz == 100.0
    scipy.io.savemat(
        path, {"a": {"Fx": FX, "fs": 100.0, "units": units}, "b": {"Fx": FY, "fs": 200.0, "units": units}}
    )
    with pytest.raises(IngestError) as err:
        open_recording(path)
    assert err.value.code == "contradictory_sample_rate"


def test_v73_struct_with_data_matrix_and_struct_of_vectors(tmp_path, mat73_writer):
    path = tmp_path / "rec73.mat"
    mat73_writer(
        path,
        {
            "rec": {
                "data": DATA,
                "fs": np.array(2000.0),
                "names": ["Fx", "Fy", "Fz"],
                "units": ["N", "N", "N"],
                "start_time": "2024-03-01T12:00:00.250Z",
            }
        },
    )
    rec = open_recording(path)
    assert rec.metadata["mat.version"] == "7.3" and rec.names == ("Fx", "Fy", "Fz") and rec.fs_hz == 2000.0
    assert rec.start_time == datetime(2024, 3, 1, 12, 0, 0, 250000, tzinfo=UTC)
    _bitwise(np.concatenate(list(rec.iter_blocks(700)), axis=1), DATA.T.copy())
    vectors = tmp_path / "vec73.mat"
    fy32 = FY.astype(np.float32)
    mat73_writer(
        vectors, {"rec": {"Fx": FX, "Fy": fy32, "dt": np.array(1 / 512), "units": {"Fx": "N", "Fy": "N"}}}
    )
    rec = open_recording(vectors)
    assert rec.names == ("Fx", "Fy") and rec.fs_hz == 512.0 and rec.dtype == np.float64
    data = rec.to_array()
    _bitwise(data[0], FX)
    np.testing.assert_array_equal(data[1], fy32.astype(np.float64))


# ---------------------------------------------------------------------------------------------------
# start time


def test_start_time_iso_text_and_datenum_survive_the_canonical_file(tmp_path, mat73_writer):
    path = tmp_path / "iso.mat"
    scipy.io.savemat(
        path, {"Fx": FX, "fs": 100.0, "units": {"Fx": "N"}, "start_time": "2024-03-01T13:00:00+01:00"}
    )
    rec = open_recording(path)
    assert rec.start_time == datetime(2024, 3, 1, 12, 0, tzinfo=UTC)
    write_canonical(rec, tmp_path / "c.h5")
    assert read_canonical(tmp_path / "c.h5").start_time == rec.start_time
    # datenum(2024, 3, 1, 6, 0, 0) = 739312.25 (a local time: taken as UTC, and said so)
    path2 = tmp_path / "dn.mat"
    scipy.io.savemat(path2, {"rec": {"Fx": FX, "fs": 100.0, "units": {"Fx": "N"}, "t0_utc": 739312.25}})
    rec2 = open_recording(path2)
    assert rec2.start_time == datetime(2024, 3, 1, 6, 0, tzinfo=UTC)
    assert "taken as UTC" in str(rec2.metadata["mat.start_time_zone"])
    write_canonical(rec2, tmp_path / "c2.h5")
    assert read_canonical(tmp_path / "c2.h5").start_time == rec2.start_time
    path3 = tmp_path / "dn73.mat"
    mat73_writer(
        path3, {"Fx": FX, "fs": np.array(100.0), "units": {"Fx": "N"}, "start_time": np.array(739312.25)}
    )
    assert open_recording(path3).start_time == datetime(2024, 3, 1, 6, 0, tzinfo=UTC)


def test_a_small_start_time_number_is_still_the_relative_start(tmp_path):
    path = tmp_path / "rel.mat"
    scipy.io.savemat(path, {"Fx": FX, "fs": 100.0, "units": {"Fx": "N"}, "start_time": 2.5})
    rec = open_recording(path)
    assert rec.t0_s == 2.5 and rec.start_time is None
