"""The real UFF files in ../shared/data/uff (pyuff's test data: Simcenter Testlab, HBM catman, vendor
samples). Time data load; spectra, FRFs and geometry exports are refused with a message naming them."""

from __future__ import annotations

from datetime import UTC, datetime

import numpy as np
import pytest
import pyuff

from dmhub.ingest import ChannelMapping, IngestError, open_recording, read_canonical, write_canonical
from dmhub.ingest import uff as uff_reader


def _reference(path):
    """What pyuff itself reads: the ordinate values of the first dataset."""
    return np.asarray(pyuff.UFF(str(path)).read_sets(0)["data"])


@pytest.mark.parametrize("name, binary", [("Sample_UFF58_ascii.uff", 0), ("Sample_UFF58b_bin.uff", 1)])
def test_microphone_time_series_ascii_and_binary(shared_uff, name, binary, tmp_path):
    rec = open_recording(shared_uff / name)
    assert rec.n_samples == 79292
    # record 7 prints dt = 1.52588E-05 s: the whole rate inside its rounding interval is 65536 Hz
    assert rec.fs_hz == 65536.0 and rec.metadata["uff.abscissa_inc"] == 1.52588e-05
    ch = rec.channels[0]
    assert (ch.name, ch.unit, ch.si_unit, ch.quantity) == ("Mic 01", "Pa", "Pa", "other")
    assert rec.metadata["uff.id3"] == "18-Apr-16 13:49:58" and rec.metadata["uff.binary"] == binary
    data = rec.to_array()
    np.testing.assert_array_equal(data[0], _reference(shared_uff / name))
    write_canonical(rec, tmp_path / "c.h5")
    assert read_canonical(tmp_path / "c.h5").to_array().tobytes() == data.tobytes()


def test_ascii_and_binary_samples_agree(shared_uff):
    a = open_recording(shared_uff / "Sample_UFF58_ascii.uff").to_array()
    b = open_recording(shared_uff / "Sample_UFF58b_bin.uff").to_array()
    np.testing.assert_allclose(a, b, rtol=1e-5, atol=1e-9)  # the ASCII file prints 6 significant digits


def test_binary_8_byte_values_in_g(shared_uff):
    rec = open_recording(shared_uff / "binary8byte.uff")
    assert rec.fs_hz == 100.0 and rec.n_samples == 250
    ch = rec.channels[0]
    assert (ch.name, ch.unit, ch.quantity, ch.si_unit, ch.scale_to_si) == (
        "sine 5 Hz",
        "g",
        "acceleration",
        "m/s^2",
        9.80665,
    )
    np.testing.assert_array_equal(rec.to_array()[0], _reference(shared_uff / "binary8byte.uff") * 9.80665)


def test_catman_export_with_a_short_last_line(shared_uff):
    rec = open_recording(shared_uff / "time-history-not-all-columns-filled.uff")
    assert rec.n_samples == 13 and rec.fs_hz == 20000.0
    ch = rec.channels[0]
    assert (ch.name, ch.unit, ch.quantity, ch.axis, ch.sensor) == ("1x", "m/s²", "acceleration", "x", "1")
    assert rec.metadata["uff.id2"] == "UFF58 file created by HBM catman"
    assert rec.to_array()[0, -1] == pytest.approx(-5.84096)


@pytest.mark.parametrize(
    "name, phrase",
    [
        ("sample_dataset58_psd.uff", "power spectral density"),
        ("non_ascii_header.uff", "frequency response function"),
        ("TestLab_161_164_18_15_82.uff", "151 (header), 164 (units), 18 (coordinate systems), 15 (nodes)"),
    ],
)
def test_non_time_data_is_refused_with_what_it_holds(shared_uff, name, phrase):
    with pytest.raises(IngestError) as err:
        open_recording(shared_uff / name)
    assert err.value.code == "not_time_data"
    assert phrase in err.value.detail and name in err.value.detail
    assert "time response" in err.value.detail


# ---------------------------------------------------------------------------------------------------
# repeated response entity names (m+p SO Analyzer: every record of a run has the same entity name)

_ID1 = b"Mic 01.0Scalar"
_RECORD6 = b"Mic 01             0   1 "


def _concatenated(shared_uff, tmp_path, name, patches):
    """The shared file's dataset written len(patches) times into one file (a UFF file is a sequence of
    datasets), record k with the byte replacements patches[k] applied to its header only."""
    original = (shared_uff / name).read_bytes()
    split = 0
    for _ in range(13):  # delimiter, dataset line, ID lines 1-5, records 6-11: the header of a 58
        split = original.index(b"\n", split) + 1
    parts = []
    for replace in patches:
        head = original[:split]
        for old, new in replace:
            assert len(old) == len(new) and head.count(old) == 1
            head = head.replace(old, new)
        parts.append(head + original[split:])
    path = tmp_path / f"repeated_{name}"
    path.write_bytes(b"".join(parts))
    return path


@pytest.mark.parametrize("name", ["Sample_UFF58b_bin.uff", "Sample_UFF58_ascii.uff"])
def test_repeated_entity_names_named_by_unique_id1(shared_uff, tmp_path, name):
    n_records = 4 if "bin" in name else 2  # the ASCII file is 1 MB per record
    patches = [[(_ID1, f"Mic 0{k + 1}.0Scalar".encode())] for k in range(n_records)]
    path = _concatenated(shared_uff, tmp_path, name, patches)
    rec = open_recording(path)
    assert rec.names == tuple(f"Mic 0{k + 1}.0Scalar" for k in range(n_records))
    assert [c.raw for c in rec.channels] == [f"58#{k + 1}" for k in range(n_records)]
    reference = _reference(shared_uff / name)
    data = rec.to_array()
    for row in data:
        np.testing.assert_array_equal(row, reference)
    # the key stays stable: a mapping renames by it
    renamed = open_recording(path, mapping=[ChannelMapping("58#2", name="Mic B")])
    assert renamed.names[1] == "Mic B"


def test_repeated_entity_and_id1_named_by_node_direction_else_record_number(shared_uff, tmp_path):
    name = "Sample_UFF58b_bin.uff"
    by_dir = _concatenated(
        shared_uff, tmp_path, name, [[(_RECORD6, f"Mic 01             0   {d} ".encode())] for d in (1, 2, 3)]
    )
    rec = open_recording(by_dir)
    assert rec.names == ("N0+X", "N0+Y", "N0+Z") and [c.axis for c in rec.channels] == ["x", "y", "z"]
    same = _concatenated(shared_uff, tmp_path, name, [[], [], []])
    rec = open_recording(same)
    assert rec.names == ("Mic 01 #1", "Mic 01 #2", "Mic 01 #3")


def test_pyuff_written_records_with_repeated_entity_names(tmp_path, uff58):
    rng = np.random.default_rng(58)
    values = [rng.standard_normal(512) for _ in range(4)]
    sets = [
        uff58(
            rsp_ent_name="SO-Ana",
            rsp_node=12,
            rsp_dir=(1, 2, 3, 1)[k],
            id1=f"Input {k + 1}",
            id3="07-Mar-24 09:15:30",
            ordinate_axis_units_lab="N",
            abscissa_inc=1 / 1024,
            data=values[k],
        )
        for k in range(4)
    ]
    path = tmp_path / "so.uff"
    pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")
    rec = open_recording(path)
    assert rec.names == ("Input 1", "Input 2", "Input 3", "Input 4")
    assert rec.fs_hz == 1024.0 and [c.sensor for c in rec.channels] == ["node 12"] * 4
    np.testing.assert_allclose(rec.to_array(), np.vstack(values), rtol=1e-11, atol=1e-300)
    # node 12 +X twice: with repeated ID lines too the record number decides
    for s in sets:
        s["id1"] = "NONE"
    path.unlink()
    pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")
    rec = open_recording(path)
    assert rec.names == tuple(f"SO-Ana #{k + 1}" for k in range(4))
    sets[3]["rsp_dir"] = 4
    path.unlink()
    pyuff.UFF(str(path)).write_sets(sets, mode="overwrite")
    assert open_recording(path).names == ("N12+X", "N12+Y", "N12+Z", "N12+RX")


# ---------------------------------------------------------------------------------------------------
# start time (ID line 3) and the parsed records for the spectrum importers


def test_start_time_from_id_line_3_survives_the_canonical_file(shared_uff, tmp_path):
    rec = open_recording(shared_uff / "Sample_UFF58b_bin.uff")
    assert rec.start_time == datetime(2016, 4, 18, 13, 49, 58, tzinfo=UTC)
    assert "taken as UTC" in str(rec.metadata["uff.start_time_zone"])
    write_canonical(rec, tmp_path / "c.h5")
    assert read_canonical(tmp_path / "c.h5").start_time == rec.start_time
    catman = open_recording(shared_uff / "time-history-not-all-columns-filled.uff")
    assert catman.start_time == datetime(2020, 4, 30, 19, 12, 52, tzinfo=UTC)
    no_date = open_recording(shared_uff / "binary8byte.uff")  # ID line 3 is NONE
    assert no_date.start_time is None


def test_start_time_text_that_is_no_date(tmp_path, uff58):
    path = tmp_path / "d.uff"
    pyuff.UFF(str(path)).write_sets(
        [uff58(rsp_ent_name="Fx", ordinate_axis_units_lab="N", id3="run 7", data=np.ones(8))],
        mode="overwrite",
    )
    rec = open_recording(path)
    assert rec.start_time is None and "run 7" in str(rec.metadata["uff.start_time_note"])


def test_read_records_returns_spectra_with_their_fields(shared_uff):
    content = uff_reader.read_records(shared_uff / "sample_dataset58_psd.uff")
    (psd,) = content.records
    assert (psd.func_type, psd.func_name, psd.number) == (9, "power spectral density", 1)
    assert psd.id_lines[:4] == (
        "Power Spectral Density (PSD)",
        "VibControl Random",
        "13-Apr-23 09:57:51",
        "Channel 1",
    )
    assert psd.rsp_name == "Pilot 1" and psd.ord_data_type == 5 and not psd.abscissa_even
    assert psd.abscissa_units == "Hz" and psd.ordinate_units.endswith("/Hz")
    reference = pyuff.UFF(str(shared_uff / "sample_dataset58_psd.uff")).read_sets(0)
    np.testing.assert_array_equal(psd.data, reference["data"])
    np.testing.assert_array_equal(psd.x, reference["x"])
    headers_only = uff_reader.read_records(shared_uff / "sample_dataset58_psd.uff", with_data=False)
    assert headers_only.records[0].data is None and headers_only.records[0].func_type == 9


def test_read_records_of_a_geometry_export_and_of_a_damaged_file(shared_uff, tmp_path):
    content = uff_reader.read_records(shared_uff / "TestLab_161_164_18_15_82.uff")
    assert content.records == () and content.types[:2] == (151, 164) and content.si_units in (True, False)
    bad = tmp_path / "cut.uff"
    bad.write_bytes((shared_uff / "Sample_UFF58_ascii.uff").read_bytes()[:5000])
    with pytest.raises(IngestError) as err:
        uff_reader.read_records(bad)
    assert err.value.code == "truncated_file"
