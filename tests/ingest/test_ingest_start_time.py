"""Absolute start times: each format's start time arrives in RecordingData.start_time (aware UTC) and
comes back equal from the canonical file; the converters against closed forms."""

from __future__ import annotations

from datetime import UTC, datetime, timedelta
from pathlib import Path

import h5py
import numpy as np
import pytest
import pyuff
import scipy.io
from nptdms import ChannelObject, GroupObject, RootObject, TdmsWriter

from dmhub.ingest import open_recording, read_canonical, write_canonical
from dmhub.ingest import start_time as st

FX = np.random.default_rng(7).normal(size=2048)
START = datetime(2024, 3, 1, 12, 30, 15, 250000, tzinfo=UTC)


def _through_canonical(rec, tmp_path):
    out = tmp_path / "canonical.h5"
    write_canonical(rec, out)
    back = read_canonical(out)
    assert back.start_time == rec.start_time and back.start_time.tzinfo is not None
    return back


def _uff(path, uff58):
    sets = [uff58(rsp_ent_name="Fx", ordinate_axis_units_lab="N", id3="01-Mar-24 12:30:15", data=FX)]
    pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")


def _tdms(path, _):
    props = {
        "unit_string": "N",
        "wf_increment": 1e-3,
        "wf_start_time": np.datetime64("2024-03-01T12:30:15.250"),
    }
    with TdmsWriter(str(path)) as w:
        w.write_segment([RootObject(), GroupObject("g"), ChannelObject("g", "Fx", FX, properties=props)])


def _hdf5_iso(path, _):
    with h5py.File(path, "w") as f:
        f.attrs["start_time"] = "2024-03-01T12:30:15.250+00:00"
        ds = f.create_dataset("Fx", data=FX)
        ds.attrs.update({"unit": "N", "fs": 1000.0})


def _hdf5_posix(path, _):
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("Fx", data=FX)
        ds.attrs.update({"unit": "N", "fs": 1000.0, "t0_utc": START.timestamp()})


def _mat_iso(path, _):
    scipy.io.savemat(
        path, {"Fx": FX, "fs": 1000.0, "units": {"Fx": "N"}, "t0_utc": "2024-03-01 12:30:15.25Z"}
    )


def _mat_datenum(path, _):
    # datenum(2024,3,1,12,30,15.25): days since year 0, fraction of the day
    day = 739312 + (12 * 3600 + 30 * 60 + 15.25) / 86400
    scipy.io.savemat(path, {"rec": {"Fx": FX, "fs": 1000.0, "units": {"Fx": "N"}, "start_time": day}})


@pytest.mark.parametrize(
    "writer, name, expected",
    [
        (_uff, "r.uff", START.replace(microsecond=0)),  # ID line 3 has whole seconds
        (_tdms, "r.tdms", START),
        (_hdf5_iso, "r.h5", START),
        (_hdf5_posix, "p.h5", START),
        (_mat_iso, "r.mat", START),
        (_mat_datenum, "d.mat", START),
    ],
)
def test_each_format_start_time_reaches_the_recording_and_the_canonical_file(
    tmp_path, uff58, writer, name, expected
):
    path = tmp_path / name
    writer(path, uff58)
    rec = open_recording(path)
    # datenum: a double of ~7.4e5 days resolves ~10 µs
    tolerance = timedelta(microseconds=20) if name == "d.mat" else timedelta(0)
    assert rec.start_time is not None and abs(rec.start_time - expected) <= tolerance
    assert rec.start_time.utcoffset() == timedelta(0)
    _through_canonical(rec, tmp_path)


def test_no_start_time_stays_none(tmp_path):
    path = tmp_path / "n.h5"
    with h5py.File(path, "w") as f:
        ds = f.create_dataset("Fx", data=FX)
        ds.attrs.update({"unit": "N", "fs": 1000.0, "start_time": 0.5})  # a relative time, not a date
    rec = open_recording(path)
    assert rec.start_time is None and "POSIX" in str(rec.metadata["hdf5.start_time_note"])
    write_canonical(rec, tmp_path / "c.h5")
    assert read_canonical(tmp_path / "c.h5").start_time is None


def test_converters_against_closed_forms():
    assert st.from_datenum(730486.0) == datetime(2000, 1, 1, tzinfo=UTC)  # datenum(2000,1,1)
    assert st.from_datenum(739312.5) == datetime(2024, 3, 1, 12, tzinfo=UTC)
    assert st.from_datenum(12.0) is None and st.from_datenum(float("nan")) is None
    assert st.from_posix(1e9) == datetime(2001, 9, 9, 1, 46, 40, tzinfo=UTC)
    assert st.from_posix(3.0) is None
    assert st.from_datetime64(np.datetime64("2024-03-01T12:30:15.250000123")) == START
    assert st.from_datetime64(np.datetime64("NaT")) is None
    assert st.parse_uff_date("18-Apr-16 13:49:58") == (
        datetime(2016, 4, 18, 13, 49, 58, tzinfo=UTC),
        st.NAIVE_NOTE,
    )
    assert st.parse_uff_date("01-Jan-1999 00:00:01")[0] == datetime(1999, 1, 1, 0, 0, 1, tzinfo=UTC)
    assert st.parse_uff_date("31-Feb-20 00:00:00") is None and st.parse_uff_date("NONE") is None
    assert st.parse_iso("2024-03-01T13:30:15.25+01:00") == (START, "")
    assert st.parse_iso("2024-03-01T12:30:15.25") == (START, st.NAIVE_NOTE)
    assert st.parse_iso("yesterday") is None
    assert st.parse_start_time(b"2024-03-01T12:30:15.25Z", numbers="posix") == (START, "")
    assert st.parse_start_time(np.array([1.0, 2.0]), numbers="posix") is None
    assert st.parse_start_time(True, numbers="posix") is None


def test_csv_start_time_from_a_comment_line(tmp_path: Path) -> None:
    path = tmp_path / "logger.csv"
    path.write_text("# fs = 1000 Hz\n# start_time = 2026-11-02T09:30:15+09:00\nFx [N]\n1.0\n2.0\n3.0\n")
    rec = open_recording(path)
    assert rec.start_time == datetime(2026, 11, 2, 0, 30, 15, tzinfo=UTC)
    naive = tmp_path / "naive.csv"
    naive.write_text("# fs = 1000 Hz\n# start_time: 2026-11-02 09:30:15\nFx [N]\n1.0\n2.0\n")
    rec = open_recording(naive)
    assert rec.start_time == datetime(2026, 11, 2, 9, 30, 15, tzinfo=UTC)
    assert "UTC" in str(rec.metadata["csv.start_time_zone"])
