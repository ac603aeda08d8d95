"""Binary formats (HDF5, TDMS, MAT v5/v7/v7.3, NPZ, UFF written by their own libraries) load with the
right channels, units, rates, and round-trip bit for bit through the canonical HDF5 blob."""

from __future__ import annotations

import io
from datetime import UTC, datetime
from pathlib import Path

import h5py
import nptdms
import numpy as np
import pytest
import pyuff
import scipy.io
from nptdms import ChannelObject, GroupObject, RootObject, TdmsWriter

from dmhub.ingest import (
    ChannelMapping,
    IngestError,
    NeedsMappingError,
    RecordingData,
    open_recording,
    read_canonical,
    write_canonical,
)
from dmhub.ingest import hdf5 as hdf5_reader
from dmhub.ingest import mat as mat_reader
from dmhub.ingest import npz as npz_reader
from dmhub.ingest import tdms as tdms_reader
from dmhub.ingest import uff as uff_reader

RNG = np.random.default_rng(42)
N = 5000
FX = RNG.normal(size=N)
FY32 = RNG.normal(size=N).astype(np.float32)
FZ = RNG.normal(size=N) * 1e3


def assert_bitwise(a: np.ndarray, b: np.ndarray) -> None:
    assert a.dtype == b.dtype and a.shape == b.shape
    assert a.tobytes() == b.tobytes()


def roundtrip(rec: RecordingData, tmp_path: Path) -> RecordingData:
    """Canonical copy of ``rec``: headers equal, samples bit for bit equal."""
    out = tmp_path / "canonical.h5"
    summary = write_canonical(rec, out)
    back = read_canonical(out)
    assert back == rec  # channels, fs, t0, n_samples, metadata
    assert summary.n_samples == rec.n_samples
    assert_bitwise(back.to_array(), rec.to_array())
    return back


# ---------------------------------------------------------------------------------------------------
# HDF5


def test_hdf5_generic_layout_with_attributes(tmp_path):
    path = tmp_path / "rig.h5"
    with h5py.File(path, "w") as f:
        g = f.create_group("run1")
        g.attrs["sample_rate"] = 3000.0
        g.create_dataset("Fx", data=FX).attrs["unit"] = "N"
        g.create_dataset("Fy", data=FY32).attrs["unit"] = "N"
        f.attrs["operator"] = "J. Doe"
    rec = hdf5_reader.open(path)
    assert rec.names == ("Fx", "Fy") and rec.fs_hz == 3000.0
    assert rec.dtype == np.float64  # mixed float32/float64 sources → float64
    assert rec.metadata["hdf5.operator"] == "J. Doe"
    data = rec.to_array()
    assert_bitwise(data[0], FX)
    np.testing.assert_array_equal(data[1], FY32.astype(np.float64))
    roundtrip(rec, tmp_path)


def test_hdf5_float32_stays_float32_bitwise(tmp_path):
    path = tmp_path / "f32.h5"
    block = RNG.normal(size=(3, N)).astype(np.float32)
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("signals", data=block, chunks=(3, 1000))
        ds.attrs["channel_names"] = ["Fx", "Fy", "Fz"]
        ds.attrs["units"] = ["N", "N", "N"]
        ds.attrs["fs_hz"] = 8000.0
        ds.attrs["t0_s"] = -0.5
        f.attrs["t0_s"] = -0.5
    rec = hdf5_reader.open(path)
    assert rec.dtype == np.float32 and rec.t0_s == -0.5
    assert_bitwise(rec.to_array(), block)
    back = roundtrip(rec, tmp_path)
    with h5py.File(tmp_path / "canonical.h5") as f:
        assert f["data"].dtype == np.float32 and f["data"].chunks == (3, N)
    assert back.channels[2].axis == "z"


def test_hdf5_sample_major_matrix_and_time_dataset(tmp_path):
    path = tmp_path / "sm.h5"
    t = 1.0 + np.arange(N) / 500.0
    with h5py.File(path, "w") as f:
        f.create_dataset("time", data=t).attrs["unit"] = "s"
        ds = f.create_dataset("acc", data=np.column_stack([FX, FZ]))  # (n_samples, 2)
        ds.attrs["units"] = ["g", "mg"]
        ds.attrs["names"] = ["Ax", "Az"]
    rec = hdf5_reader.open(path)
    assert rec.names == ("Ax", "Az")
    assert rec.fs_hz == pytest.approx(500.0, rel=1e-12) and rec.t0_s == 1.0
    data = rec.to_array()
    np.testing.assert_array_equal(data[0], FX * 9.80665)
    np.testing.assert_array_equal(data[1], FZ * 9.80665e-3)
    assert rec.channels[0].quantity == "acceleration" and rec.channels[0].axis == "x"


def test_hdf5_needs_mapping_and_mapping_by_dataset_path(tmp_path):
    path = tmp_path / "plain.h5"
    with h5py.File(path, "w") as f:
        f.create_dataset("a/ch0", data=FX)
        f.create_dataset("a/ch1", data=FZ)
        f.create_dataset("calibration", data=np.arange(6.0))
    with pytest.raises(NeedsMappingError) as err:
        hdf5_reader.open(path)
    assert {r.key for r in err.value.raw_channels} == {"/a/ch0", "/a/ch1", "/calibration"}
    mapping = [
        ChannelMapping("/a/ch0", name="Fx", unit="N", axis="x"),
        ChannelMapping("/a/ch1", name="Mz", unit="mN m", axis="rz"),
        ChannelMapping("/calibration", skip=True),
    ]
    with pytest.raises(IngestError) as err2:
        hdf5_reader.open(path, mapping=mapping)
    assert err2.value.code == "missing_sample_rate"
    rec = hdf5_reader.open(path, mapping=mapping, fs_hz=1000.0)
    assert rec.names == ("Fx", "Mz") and rec.channels[1].quantity == "torque"
    np.testing.assert_array_equal(rec.to_array()[1], FZ * 1e-3)


def test_hdf5_external_storage_is_refused(tmp_path):
    raw = tmp_path / "raw.bin"
    FX.tofile(raw)
    path = tmp_path / "ext.h5"
    with h5py.File(path, "w") as f:
        f.create_dataset("Fx", shape=(N,), dtype="<f8", external=[(str(raw), 0, h5py.h5f.UNLIMITED)])
    with pytest.raises(IngestError) as err:
        hdf5_reader.open(path, fs_hz=1.0)
    assert err.value.code == "unsafe_file" and "external file" in err.value.detail


# ---------------------------------------------------------------------------------------------------
# TDMS


def test_tdms_streaming_with_waveform_properties(tmp_path):
    path = tmp_path / "run.tdms"
    props = {"wf_increment": 1 / 3000.0, "wf_start_offset": 0.25, "unit_string": "N"}
    with TdmsWriter(str(path)) as w:
        w.write_segment(
            [
                RootObject({"title": "wheel 3000 rpm"}),
                GroupObject("Kistler", {"serial": "9253B"}),
                ChannelObject("Kistler", "Fx", FX[:3000], properties=props),
                ChannelObject("Kistler", "Fy", FY32[:3000], properties={**props, "unit_string": "kN"}),
            ]
        )
        w.write_segment(
            [ChannelObject("Kistler", "Fx", FX[3000:]), ChannelObject("Kistler", "Fy", FY32[3000:])]
        )
    rec = tdms_reader.open(path)
    assert rec.names == ("Fx", "Fy")
    assert rec.fs_hz == pytest.approx(3000.0, rel=1e-15) and rec.t0_s == 0.25
    assert rec.metadata["tdms.title"] == "wheel 3000 rpm" and rec.metadata["tdms.Kistler.serial"] == "9253B"
    assert rec.channels[1].scale_to_si == 1e3
    blocks = list(rec.iter_blocks(700))  # crosses the segment boundary at 3000
    assert max(b.shape[1] for b in blocks) == 700
    data = np.concatenate(blocks, axis=1)
    assert_bitwise(data[0], FX)
    np.testing.assert_array_equal(data[1], FY32.astype(np.float64) * 1e3)
    roundtrip(rec, tmp_path)


def test_tdms_float32_exact_and_same_names_in_two_groups(tmp_path):
    path = tmp_path / "two.tdms"
    props = {"wf_increment": 0.001, "unit_string": "m/s^2"}
    with TdmsWriter(str(path)) as w:
        w.write_segment(
            [
                RootObject(),
                GroupObject("cmp"),
                GroupObject("exp"),
                ChannelObject("cmp", "ax", FY32, properties=props),
                ChannelObject("exp", "ax", FY32[::-1].copy(), properties=props),
            ]
        )
    rec = tdms_reader.open(path)
    assert rec.names == ("cmp/ax", "exp/ax") and rec.dtype == np.float32
    assert_bitwise(rec.to_array()[0], FY32)
    roundtrip(rec, tmp_path)


# ---------------------------------------------------------------------------------------------------
# MAT


def test_mat_v5_vectors_units_struct_and_fs(tmp_path):
    path = tmp_path / "v5.mat"
    scipy.io.savemat(
        path,
        {
            "Fx": FX.reshape(-1, 1),
            "Fz": FZ,
            "fs": 2048.0,
            "units": {"Fx": "N", "Fz": "mN"},
            "operator": "J. Doe",
        },
    )
    rec = mat_reader.open(path)
    assert rec.names == ("Fx", "Fz") and rec.fs_hz == 2048.0
    assert rec.metadata["mat.operator"] == "J. Doe" and rec.metadata["mat.version"] == "5"
    data = rec.to_array()
    assert_bitwise(data[0], FX)
    np.testing.assert_array_equal(data[1], FZ * 1e-3)
    roundtrip(rec, tmp_path)


def test_mat_v7_compressed_loads_and_round_trips_exactly(tmp_path):
    """MATLAB's default -v7 is the v5 container with zlib-compressed variables (scipy do_compression)."""
    path = tmp_path / "v7.mat"
    scipy.io.savemat(
        path,
        {"Fx": FX, "Fy": FY32, "Fz": FZ, "fs": 4096.0, "units": {"Fx": "N", "Fy": "N", "Fz": "N"}},
        do_compression=True,
    )
    plain = tmp_path / "v5.mat"
    scipy.io.savemat(plain, {"Fx": FX, "Fy": FY32, "Fz": FZ, "fs": 4096.0})
    assert path.stat().st_size < plain.stat().st_size  # the variables really are compressed
    rec = mat_reader.open(path)
    assert rec.names == ("Fx", "Fy", "Fz") and rec.fs_hz == 4096.0
    assert rec.metadata["mat.version"] == "5"
    data = rec.to_array()
    assert_bitwise(data[0], FX)
    np.testing.assert_array_equal(data[1], FY32.astype(np.float64))
    assert_bitwise(data[2], FZ)
    roundtrip(rec, tmp_path)


def test_mat_v5_matrix_with_channel_names_and_time(tmp_path):
    path = tmp_path / "m.mat"
    t = np.arange(N) / 1000.0
    scipy.io.savemat(
        path,
        {
            "data": np.column_stack([FX, FZ]),
            "t": t,
            "channel_names": np.array(["Fx", "Fz"], dtype=object),
            "units": np.array(["N", "N"], dtype=object),
        },
    )
    rec = mat_reader.open(path)
    assert rec.names == ("Fx", "Fz") and rec.fs_hz == pytest.approx(1000.0, rel=1e-12)
    assert_bitwise(rec.to_array(), np.vstack([FX, FZ]))


def test_mat_v5_without_units_needs_mapping(tmp_path):
    path = tmp_path / "nounits.mat"
    scipy.io.savemat(path, {"ch1": FX, "Fs": 100.0})
    with pytest.raises(NeedsMappingError) as err:
        mat_reader.open(path)
    assert err.value.raw_channels[0].key == "ch1"
    rec = mat_reader.open(path, mapping=[ChannelMapping("ch1", name="Fy", unit="N")])
    assert rec.fs_hz == 100.0 and rec.channels[0].axis == "y"


def test_mat_v73_as_matlab_writes_it(tmp_path, mat73_writer):
    path = tmp_path / "v73.mat"
    mat73_writer(
        path,
        {
            "Fx": FX,
            "data": np.column_stack([FZ, -FZ]),
            "fs": np.array(4096.0),
            "channel_names": ["Mx", "My"],
            "units": {"Fx": "N", "Mx": "N m", "My": "N m"},
        },
    )
    assert path.read_bytes()[:10] == b"MATLAB 7.3"
    rec = open_recording(path)
    assert rec.metadata["format"] == "mat" and rec.metadata["mat.version"] == "7.3"
    assert rec.names == ("Fx", "Mx", "My") and rec.fs_hz == 4096.0
    assert [c.quantity for c in rec.channels] == ["force", "torque", "torque"]
    assert [c.axis for c in rec.channels] == ["x", "rx", "ry"]
    blocks = list(rec.iter_blocks(1000))
    assert max(b.shape[1] for b in blocks) == 1000
    assert_bitwise(np.concatenate(blocks, axis=1), np.vstack([FX, FZ, -FZ]))
    roundtrip(rec, tmp_path)


# ---------------------------------------------------------------------------------------------------
# NPZ


def test_npz_per_channel_arrays(tmp_path):
    path = tmp_path / "a.npz"
    np.savez(
        path,
        Fx=FX,
        Fy=FY32,
        fs=np.array(1000.0),
        t0=np.array(2.0),
        unit_Fx=np.array("N"),
        unit_Fy=np.array("N"),
        note=np.array("run 7"),
    )
    rec = npz_reader.open(path)
    assert rec.names == ("Fx", "Fy") and rec.t0_s == 2.0 and rec.metadata["npz.note"] == "run 7"
    data = rec.to_array()
    assert_bitwise(data[0], FX)
    roundtrip(rec, tmp_path)


def test_npz_matrix_float32_exact(tmp_path):
    path = tmp_path / "b.npz"
    block = RNG.normal(size=(6, 2000)).astype(np.float32)
    names = np.array(["Fx", "Fy", "Fz", "Tx", "Ty", "Tz"])
    np.savez_compressed(
        path, data=block, channel_names=names, units=np.array(["N"] * 3 + ["N m"] * 3), fs=3000.0
    )
    rec = npz_reader.open(path)
    assert rec.dtype == np.float32
    assert [c.axis for c in rec.channels] == ["x", "y", "z", "rx", "ry", "rz"]
    assert_bitwise(rec.to_array(), block)
    roundtrip(rec, tmp_path)


def test_npz_fs_from_parameter_and_contradiction(tmp_path):
    path = tmp_path / "c.npz"
    np.savez(path, Fx=FX, fs=100.0, channels=np.array(["Fx"]), units=np.array(["N"]))
    assert npz_reader.open(path, fs_hz=100.0).fs_hz == 100.0
    with pytest.raises(IngestError) as err:
        npz_reader.open(path, fs_hz=200.0)
    assert err.value.code == "contradictory_sample_rate"


# ---------------------------------------------------------------------------------------------------
# UFF written by pyuff


def _write_uff(path: Path, sets: list[dict]) -> None:
    path.unlink(missing_ok=True)
    pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")


def test_uff_multi_channel_time_data(tmp_path, uff58):
    # ASCII 58 (pyuff 2.5's writer mangles multi-set 58b files; 58b reading is tested on the real files)
    binary = 0
    path = tmp_path / "acc.uff"
    sets = [
        uff58(
            binary=binary,
            rsp_ent_name="Point1",
            rsp_node=1,
            rsp_dir=d,
            ordinate_axis_units_lab="g",
            abscissa_inc=1 / 2048,
            data=FX[:1024] * d,
            id1=f"Point1:+{'XYZ'[d - 1]}",
        )
        for d in (1, 2, 3)
    ]
    sets.append(
        uff58(
            binary=binary,
            func_type=4,
            data=np.ones(8, dtype=complex),
            ord_data_type=6,
            abscissa_spec_data_type=18,
            abscissa_inc=1.0,
        )
    )  # an FRF in the same file: skipped
    _write_uff(path, sets)
    rec = uff_reader.open(path)
    # the entity name repeats: the records are named by their (unique) ID line 1
    assert rec.names == ("Point1:+X", "Point1:+Y", "Point1:+Z")
    assert [c.raw for c in rec.channels] == ["58#1", "58#2", "58#3"]
    assert [c.axis for c in rec.channels] == ["x", "y", "z"]
    assert rec.fs_hz == 2048.0  # 1/4.88281E-04 snapped to the whole rate within the printed precision
    assert "frequency response function" in str(rec.metadata["uff.skipped"])
    data = rec.to_array()
    np.testing.assert_allclose(data[1], FX[:1024] * 2 * 9.80665, rtol=1e-11)  # ASCII E20.12 values
    roundtrip(rec, tmp_path)


def test_uff_mismatched_abscissa(tmp_path, uff58):
    path = tmp_path / "mixed.uff"
    _write_uff(
        path,
        [
            uff58(rsp_ent_name="a", data=np.ones(16)),
            uff58(rsp_ent_name="b", data=np.ones(16), abscissa_inc=0.002),
        ],
    )
    with pytest.raises(IngestError) as err:
        uff_reader.open(path)
    assert err.value.code == "contradictory_sample_rate" and "'b'" in err.value.detail


def test_uff_fs_snapping():
    assert uff_reader._fs_from_increment(1.52588e-05) == 65536.0
    assert uff_reader._fs_from_increment(3.33333e-04) == 3000.0
    assert uff_reader._fs_from_increment(1.23457e-04) == 8100.0  # 1/8100 prints as 1.23457E-04
    assert uff_reader._fs_from_increment(1.23456e-04) == 1 / 1.23456e-04  # 8100.04: no whole Hz fits


# ---------------------------------------------------------------------------------------------------
# canonical file objects


def test_canonical_into_a_file_object_and_gzip(tmp_path):
    path = tmp_path / "x.npz"
    np.savez(path, Fx=FX, fs=1000.0, channels=np.array(["Fx"]), units=np.array(["N"]))
    rec = npz_reader.open(path)
    buf = io.BytesIO()
    write_canonical(rec, buf, compression="gzip")
    (tmp_path / "gz.h5").write_bytes(buf.getvalue())
    back = read_canonical(tmp_path / "gz.h5")
    assert back == rec
    assert_bitwise(back.to_array(), rec.to_array())


def test_failed_validation_leaves_no_canonical_file(tmp_path):
    src = tmp_path / "nan.csv"
    src.write_text("Fx [N]\n1\nnan\n3\n")
    rec = open_recording(src, fs_hz=10.0)
    dest = tmp_path / "blob.h5"
    with pytest.raises(IngestError) as err:
        write_canonical(rec, dest)
    assert err.value.code == "nan_values"
    assert not dest.exists()


def test_tdms_time_channel_instead_of_waveform_properties(tmp_path):
    path = tmp_path / "t.tdms"
    t = 5.0 + np.arange(N) / 2000.0
    with TdmsWriter(str(path)) as w:
        w.write_segment(
            [
                RootObject(),
                GroupObject("g"),
                ChannelObject("g", "Time", t, properties={"unit_string": "s"}),
                ChannelObject("g", "Fz", FZ, properties={"unit_string": "N"}),
            ]
        )
    rec = tdms_reader.open(path)
    assert rec.names == ("Fz",) and rec.fs_hz == 2000.0 and rec.t0_s == 5.0
    rec.validate(max_samples=999)
    t_bad = t.copy()
    t_bad[3001:] += 0.5 / 2000.0  # a half-sample jump
    with TdmsWriter(str(path)) as w:
        w.write_segment(
            [
                RootObject(),
                GroupObject("g"),
                ChannelObject("g", "Time", t_bad, properties={"unit_string": "s"}),
                ChannelObject("g", "Fz", FZ, properties={"unit_string": "N"}),
            ]
        )
    with pytest.raises(IngestError) as err:
        tdms_reader.open(path).validate()
    assert err.value.code == "non_uniform_time" and "sample 3001" in err.value.detail


def test_hdf5_streams_in_bounded_blocks(tmp_path):
    path = tmp_path / "s.h5"
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("Fx", data=FX, chunks=(512,))
        ds.attrs["unit"] = "N"
        ds.attrs["fs"] = 100.0
    rec = hdf5_reader.open(path)
    sizes = [b.shape[1] for b in rec.iter_blocks(777)]
    assert max(sizes) == 777 and sum(sizes) == N
    window = np.concatenate(list(rec.iter_blocks(100, start=1234, stop=2345)), axis=1)
    assert_bitwise(window[0], FX[1234:2345])


def test_probe_lists_raw_channels_for_a_mapping_form(tmp_path):
    from dmhub.ingest import probe_recording

    path = tmp_path / "p.npz"
    np.savez(path, ch0=FX, ch1=FZ, time=np.arange(N) / 10.0)
    layout = probe_recording(path)
    rows = [r.to_dict() for r in layout.raw_channels]
    assert [r["key"] for r in rows] == ["ch0", "ch1", "time"]
    assert rows[2]["is_time"] and rows[0]["unit"] is None and rows[0]["n_samples"] == N


# ---------------------------------------------------------------------------------------------------
# TDMS units as DAQmx writes them; NI's own files


NPTDMS_DATA = Path(nptdms.__file__).parent / "test/data"  # NI's files, when npTDMS ships them


@pytest.mark.parametrize("unit", ["Volts", "°C", "Hz", "m/s^2", " N ", "g"])
def test_tdms_unit_strings_pass_through_untouched(tmp_path, unit):
    path = tmp_path / "u.tdms"
    with TdmsWriter(str(path)) as w:
        w.write_segment(
            [
                RootObject(),
                GroupObject("Dev1"),
                ChannelObject(
                    "Dev1", "ai0", FX[:100], properties={"unit_string": unit, "wf_increment": 1e-3}
                ),
            ]
        )
    layout = tdms_reader.probe(path)
    assert layout.raw_channels[0].unit == unit.strip()


def test_tdms_unknown_unit_names_the_channel_and_a_mapping_fixes_it(tmp_path):
    path = tmp_path / "u.tdms"
    with TdmsWriter(str(path)) as w:
        w.write_segment(
            [
                RootObject(),
                GroupObject("Dev1"),
                ChannelObject("Dev1", "Fx", FX[:100], properties={"unit_string": "N", "wf_increment": 1e-3}),
                ChannelObject(
                    "Dev1",
                    "ai1",
                    FX[:100],
                    properties={"unit_string": "furlong/fortnight", "wf_increment": 1e-3},
                ),
            ]
        )
    with pytest.raises(IngestError) as err:
        tdms_reader.open(path)
    assert err.value.code == "unknown_unit" and err.value.channel == "ai1"
    assert "furlong/fortnight" in err.value.detail and "ai1" in err.value.detail
    rec = tdms_reader.open(path, mapping=[ChannelMapping("Dev1/ai1", unit="m/s")])
    assert rec.channels[1].unit == "m/s"


@pytest.mark.skipif(not (NPTDMS_DATA / "raw1.tdms").exists(), reason="npTDMS ships no test files")
def test_tdms_ni_files_units_and_start_times(tmp_path):
    layout = tdms_reader.probe(NPTDMS_DATA / "raw1.tdms")  # DAQmx-style file: unit_string 'Volts'
    assert {r.unit for r in layout.raw_channels} == {"Volts"}
    volts = [ChannelMapping(r.key, unit="V") for r in layout.raw_channels]
    rec = tdms_reader.open(NPTDMS_DATA / "raw1.tdms", mapping=volts)
    assert rec.start_time == datetime(2016, 12, 15, 22, 35, 21, tzinfo=UTC)
    assert rec.metadata["tdms.start_time_origin"] == "wf_start_time"
    write_canonical(rec, tmp_path / "c.h5")
    assert read_canonical(tmp_path / "c.h5").start_time == rec.start_time
    # relative waveforms: wf_start_time is the 1904 epoch, NI_ExpStartTimeStamp holds the start
    big = NPTDMS_DATA / "big_endian.tdms"
    mapping = [ChannelMapping(r.key, unit="V") for r in tdms_reader.probe(big).raw_channels]
    rec = tdms_reader.open(big, mapping=mapping)
    assert rec.start_time == datetime(2018, 11, 13, 23, 4, 49, 403585, tzinfo=UTC)
    assert rec.metadata["tdms.start_time_origin"] == "NI_ExpStartTimeStamp"
    stamps = NPTDMS_DATA / "raw_timestamps.tdms"
    rec = tdms_reader.open(stamps, mapping=[ChannelMapping("Untitled/Untitled", unit="V")])
    assert rec.start_time == datetime(2024, 1, 24, 1, 48, 43, 68614, tzinfo=UTC)


def test_tdms_wf_start_time_written_by_nptdms_and_group_start_stamp(tmp_path):
    path = tmp_path / "s.tdms"
    start = np.datetime64("2024-05-06T07:08:09.123456")
    with TdmsWriter(str(path)) as w:
        w.write_segment(
            [
                RootObject({"NI_ExpStartTimeStamp": np.datetime64("2000-01-01T00:00:00")}),
                GroupObject("g"),
                ChannelObject(
                    "g",
                    "Fx",
                    FX,
                    properties={"unit_string": "N", "wf_increment": 1e-3, "wf_start_time": start},
                ),
            ]
        )
    rec = tdms_reader.open(path)
    assert rec.start_time == datetime(2024, 5, 6, 7, 8, 9, 123456, tzinfo=UTC)
    write_canonical(rec, tmp_path / "c.h5")
    assert read_canonical(tmp_path / "c.h5").start_time == rec.start_time
    with TdmsWriter(str(path)) as w:  # no wf_start_time: the file's NI_ExpStartTimeStamp
        w.write_segment(
            [
                RootObject({"NI_ExpStartTimeStamp": start}),
                GroupObject("g"),
                ChannelObject("g", "Fx", FX, properties={"unit_string": "N", "wf_increment": 1e-3}),
            ]
        )
    rec = tdms_reader.open(path)
    assert rec.start_time == datetime(2024, 5, 6, 7, 8, 9, 123456, tzinfo=UTC)
    assert rec.metadata["tdms.start_time_origin"] == "file NI_ExpStartTimeStamp"
