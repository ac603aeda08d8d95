"""CSV/TSV/semicolon reader: dialects, units, sample rates, mappings, validation, streaming."""

from __future__ import annotations

import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from dmhub.ingest import ChannelMapping, IngestError, NeedsMappingError, csv_reader, open_recording
from dmhub.ingest.csv_reader import token_resolution

FX = [1.5, -1.25, 0.125, 2.0]
FY_MN = [10.0, 20.0, -30.0, 40.5]


def _write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_bytes(text.encode("utf-8"))
    return path


def _check_standard(rec):
    assert rec.names == ("Fx", "Fy")
    assert rec.fs_hz == pytest.approx(1000.0, rel=1e-12)
    assert rec.t0_s == 0.0
    assert rec.n_samples == 4
    data = rec.to_array()
    assert data.dtype == np.float64
    np.testing.assert_array_equal(data[0], FX)
    np.testing.assert_allclose(data[1], np.array(FY_MN) * 1e-3, rtol=1e-15)
    fy = rec.channels[1]
    assert (fy.unit, fy.si_unit, fy.scale_to_si, fy.quantity, fy.axis) == ("mN", "N", 1e-3, "force", "y")


def test_comma_dialect_with_bracket_units(tmp_path):
    rows = "\n".join(f"{k / 1000:.3f},{x},{y}" for k, (x, y) in enumerate(zip(FX, FY_MN, strict=True)))
    rec = csv_reader.open(_write(tmp_path, "a.csv", "t [s],Fx [N],Fy [mN]\n" + rows + "\n"))
    _check_standard(rec)
    assert rec.metadata["csv.delimiter"] == ","
    assert rec.metadata["fs_origin"] == "time column"


def test_semicolon_dialect_with_decimal_comma_and_unit_row(tmp_path):
    rows = "\n".join(
        f"{k / 1000:.3f};{x};{y}".replace(".", ",") for k, (x, y) in enumerate(zip(FX, FY_MN, strict=True))
    )
    rec = csv_reader.open(_write(tmp_path, "b.csv", "Zeit;Fx;Fy\ns;N;mN\n" + rows + "\r\n"))
    assert rec.metadata["csv.decimal"] == ","
    # 'Zeit' is not a time name, but its unit is a time: the time column
    _check_standard(rec)


def test_tab_dialect_with_parenthesis_units_and_bom(tmp_path):
    rows = "\n".join(f"{k / 1000:.3f}\t{x}\t{y}" for k, (x, y) in enumerate(zip(FX, FY_MN, strict=True)))
    path = tmp_path / "c.tsv"
    path.write_bytes(b"\xef\xbb\xbf" + ("time (s)\tFx (N)\tFy (mN)\n" + rows + "\n").encode())
    rec = open_recording(path)
    _check_standard(rec)
    assert rec.metadata["csv.delimiter"] == "tab"


def test_whitespace_dialect_and_latin1_header(tmp_path):
    rows = "\n".join(f"  {k / 1000:.3f}   {x}   {y}" for k, (x, y) in enumerate(zip(FX, FY_MN, strict=True)))
    path = tmp_path / "d.txt"
    path.write_bytes(("t Fx Fy\ns N mN\n" + rows + "\n").encode("latin-1"))
    _check_standard(csv_reader.open(path))
    path.write_bytes(("t [s]\tFx [N]\tFy [\u00b5m]\n0\t1\t2\n0.5\t1\t2\n").encode("cp1252"))
    rec = csv_reader.open(path)
    assert rec.channels[1].unit == "\u00b5m" and rec.channels[1].quantity == "displacement"
    assert rec.metadata["csv.encoding"] == "cp1252"


def test_stated_sample_rate_from_comment_and_parameter(tmp_path):
    path = _write(tmp_path, "e.csv", "# fs = 2 kHz\n# operator: J. Doe\nFx [N]\n1\n2\n3\n")
    rec = csv_reader.open(path)
    assert rec.fs_hz == 2000.0
    assert rec.metadata["csv.operator"] == "J. Doe"
    assert csv_reader.open(path, fs_hz=2000.0).fs_hz == 2000.0
    with pytest.raises(IngestError) as err:
        csv_reader.open(path, fs_hz=1000.0)
    assert err.value.code == "contradictory_sample_rate"
    no_rate = _write(tmp_path, "f.csv", "Fx [N]\n1\n2\n")
    assert csv_reader.open(no_rate, fs_hz=50.0, t0_s=1.5).t0_s == 1.5


def test_time_column_in_ms_and_offset_start(tmp_path):
    rows = "\n".join(f"{100 + 0.5 * k:.1f},{k}" for k in range(11))
    rec = csv_reader.open(_write(tmp_path, "g.csv", "t [ms],Fx [N]\n" + rows + "\n"))
    assert rec.fs_hz == pytest.approx(2000.0, rel=1e-12)
    assert rec.t0_s == pytest.approx(0.1, rel=1e-15)


def test_time_column_contradicting_stated_rate(tmp_path):
    rows = "\n".join(f"{k / 1000:.3f},{k}" for k in range(10))
    path = _write(tmp_path, "h.csv", "t [s],Fx [N]\n" + rows + "\n")
    assert csv_reader.open(path, fs_hz=1000.0).fs_hz == 1000.0
    with pytest.raises(IngestError) as err:
        csv_reader.open(path, fs_hz=1e6)  # e.g. a time column in ms mistaken for s
    assert err.value.code == "contradictory_sample_rate"
    assert "1000 Hz" in err.value.detail and "1000000 Hz" in err.value.detail


def test_jitter_within_the_printed_resolution_is_accepted(tmp_path):
    # 3 kHz printed with 6 decimals: every value is rounded by up to 5e-7 s
    t = np.arange(3000) / 3000.0
    rows = "\n".join(f"{x:.6f},{k}" for k, x in enumerate(t))
    rec = csv_reader.open(_write(tmp_path, "i.csv", "t [s],Fx [N]\n" + rows + "\n"))
    rec.validate()
    assert rec.fs_hz == pytest.approx(3000.0, rel=1e-9)


def test_a_single_missing_sample_in_a_long_record_is_non_uniform(tmp_path):
    t = np.delete(np.arange(5000) / 1000.0, 2500)
    rows = "\n".join(f"{x:.6f},1" for x in t)
    rec = csv_reader.open(_write(tmp_path, "j.csv", "t [s],Fx [N]\n" + rows + "\n"))
    with pytest.raises(IngestError) as err:
        rec.validate(max_samples=1000)
    assert err.value.code == "non_uniform_time"
    assert "sample 2500" in err.value.detail and "line 2502" in err.value.detail


def test_needs_mapping_then_mapping(tmp_path):
    path = _write(tmp_path, "k.csv", "ch1,ch2,ch3\n1,2,3\n4,5,6\n")
    with pytest.raises(NeedsMappingError) as err:
        csv_reader.open(path, fs_hz=100.0)
    raw = {r.key: r for r in err.value.raw_channels}
    assert set(raw) == {"ch1", "ch2", "ch3"}
    assert err.value.unresolved == ("ch1", "ch2", "ch3")
    mapping = [
        ChannelMapping("ch1", name="Fz", quantity="force", unit="kN", axis="z"),
        ChannelMapping("ch2", name="Mx", unit="N m", axis="rx", sensor="table"),
        ChannelMapping("ch3", skip=True),
    ]
    rec = csv_reader.open(path, fs_hz=100.0, mapping=mapping)
    assert rec.names == ("Fz", "Mx")
    np.testing.assert_array_equal(rec.to_array(), [[1000.0, 4000.0], [2.0, 5.0]])
    assert rec.channels[1].quantity == "torque" and rec.channels[1].sensor == "table"
    assert rec.channels[0].raw == "ch1"


def test_headerless_file_gets_generic_keys(tmp_path):
    path = _write(tmp_path, "l.csv", "1;2\n3;4\n")
    with pytest.raises(NeedsMappingError) as err:
        csv_reader.open(path, fs_hz=10.0)
    assert [r.key for r in err.value.raw_channels] == ["column 1", "column 2"]
    rec = csv_reader.open(
        path,
        fs_hz=10.0,
        mapping=[
            ChannelMapping("column 1", name="a", unit="V"),
            ChannelMapping("column 2", name="b", unit="V"),
        ],
    )
    np.testing.assert_array_equal(rec.to_array(), [[1, 3], [2, 4]])


@pytest.mark.parametrize(
    "mapping, code",
    [
        ([ChannelMapping("nope", unit="N")], "bad_mapping"),
        ([ChannelMapping("Fx", quantity="force", unit="V")], "unit_mismatch"),
        ([ChannelMapping("Fx", unit="parsec")], "unknown_unit"),
        ([ChannelMapping("Fx", axis="w")], "bad_mapping"),
        ([ChannelMapping("Fx", name="Fy")], "duplicate_channel"),
        ([ChannelMapping("Fx", skip=True), ChannelMapping("Fy", skip=True)], "no_channels"),
        ([ChannelMapping("Fx"), ChannelMapping("Fx")], "bad_mapping"),
    ],
)
def test_bad_mappings(tmp_path, mapping, code):
    path = _write(tmp_path, "m.csv", "Fx [N],Fy [N]\n1,2\n3,4\n")
    with pytest.raises(IngestError) as err:
        csv_reader.open(path, fs_hz=10.0, mapping=mapping)
    assert err.value.code == code
    assert "m.csv" in err.value.detail


def test_nan_detail_counts_and_positions(tmp_path):
    values = ["1.0"] * 60
    for k in (10, 11, 57):
        values[k] = "nan"
    path = _write(tmp_path, "accel.csv", "Fz [N]\n" + "\n".join(values) + "\n")
    rec = csv_reader.open(path, fs_hz=100.0)
    with pytest.raises(IngestError) as err:
        rec.validate(max_samples=7)  # positions must survive block boundaries
    e = err.value
    assert e.code == "nan_values" and e.channel == "Fz" and e.file == "accel.csv"
    assert "channel 'Fz' has 3 NaN values (first at samples 10, 11, 57" in e.detail
    assert "remove or interpolate" in e.detail


def test_csv_values_are_the_nearest_doubles(tmp_path):
    texts = ["0.1", "1e-300", "-2.5E+03", "123456789.123456789", "3.141592653589793238"]
    path = _write(tmp_path, "n.csv", "x [V]\n" + "\n".join(texts) + "\n")
    data = csv_reader.open(path, fs_hz=1.0).to_array()[0]
    assert [float(t) for t in texts] == data.tolist()


def test_trailing_delimiters_are_tolerated(tmp_path):
    path = _write(tmp_path, "o.csv", "Fx [N];Fy [N];\n1,5;2;\n3;4;\n")
    np.testing.assert_array_equal(csv_reader.open(path, fs_hz=1.0).to_array(), [[1.5, 3.0], [2.0, 4.0]])


def test_token_resolution():
    assert token_resolution("0.0125") == pytest.approx(1e-4)
    assert token_resolution("1.5E-03") == pytest.approx(1e-4)
    assert token_resolution("12") == 1.0
    assert token_resolution("0,25", ",") == pytest.approx(1e-2)


def test_large_csv_streams_in_blocks(tmp_path):
    """200 000 rows × 4 columns: blocks never exceed max_samples and peak memory stays near one block."""
    n = 200_000
    t = np.arange(n) / 10_000.0
    rng = np.random.default_rng(0)
    cols = rng.normal(size=(3, n))
    path = tmp_path / "big.csv"
    with path.open("w") as fh:
        fh.write("t [s],Fx [N],Fy [N],Fz [N]\n")
        np.savetxt(fh, np.column_stack([t, *cols]), fmt=["%.7f", "%.17g", "%.17g", "%.17g"], delimiter=",")
    rec = csv_reader.open(path)
    assert rec.n_samples == n and rec.fs_hz == pytest.approx(10_000.0, rel=1e-9)
    max_samples = 4096
    tracemalloc.start()
    sizes = []
    total = np.zeros(3)
    last = None
    for block in rec.iter_blocks(max_samples):
        sizes.append(block.shape[1])
        total += block.sum(axis=1)
        last = block
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert max(sizes) <= max_samples and sum(sizes) == n
    assert len(sizes) == -(-n // max_samples)
    np.testing.assert_allclose(total, cols.sum(axis=1), rtol=1e-12)
    np.testing.assert_array_equal(last, cols[:, -last.shape[1] :])
    # materialising the file would hold its 14 MB of text or at least 6.4 MB of floats; one block of 4096
    # lines needs about 1.4 MB (the line strings and the parser's buffers)
    assert peak < path.stat().st_size / 4, f"peak {peak} bytes suggests the file was materialised"


# ---------------------------------------------------------------------------------------------------
# time column checked to its own resolution (issue #14, finding 2)


def _time_csv(tmp_path: Path, t: np.ndarray, fmt: str = "{:.6f}", first: str | None = None) -> Path:
    rng = np.random.default_rng(7)
    x = rng.normal(size=t.size)
    cells = [fmt.format(v) for v in t]
    if first is not None:
        cells[0] = first
    rows = "\n".join(f"{c},{v:.6g}" for c, v in zip(cells, x, strict=True))
    return _write(tmp_path, "time.csv", "t [s],Fx [N]\n" + rows + "\n")


def test_ten_missing_samples_after_a_bare_zero_are_refused_with_the_line(tmp_path):
    # "0" then 6 decimals: the bare "0" must not widen the tolerance to 1 s
    rng = np.random.default_rng(11)
    drop = np.sort(rng.choice(np.arange(100, 1900), size=10, replace=False))
    t = np.delete(np.arange(2010) / 1000.0, drop)
    assert t.size == 2000
    rec = csv_reader.open(_time_csv(tmp_path, t, first="0"))
    with pytest.raises(IngestError) as err:
        rec.validate()
    assert err.value.code == "non_uniform_time"
    # the first gap: sample drop[0] is the first one whose step is 2 ms; file line = sample + 2 (header)
    assert f"sample {drop[0]} " in err.value.detail and f"line {drop[0] + 2})" in err.value.detail


def test_one_repeated_row_is_refused_with_the_line(tmp_path):
    t = np.arange(2000) / 1000.0
    t = np.insert(t, 1234, t[1233])
    rec = csv_reader.open(_time_csv(tmp_path, t, first="0"))
    with pytest.raises(IngestError) as err:
        rec.validate()
    assert err.value.code == "non_uniform_time"
    assert "sample 1234 " in err.value.detail and "line 1236" in err.value.detail


def test_jitter_beyond_the_resolution_is_refused(tmp_path):
    rng = np.random.default_rng(5)
    t = np.arange(3000) / 3000.0
    k = int(rng.integers(200, 2800))
    t[k] += 3e-6  # 3 quanta of the 6-decimal column
    rec = csv_reader.open(_time_csv(tmp_path, t))
    with pytest.raises(IngestError) as err:
        rec.validate()
    assert err.value.code == "non_uniform_time"
    assert f"line {k + 2}" in err.value.detail


def test_clean_3khz_column_rounded_to_6_decimals_passes(tmp_path):
    # 1/3000 is not exact: every value is rounded by up to 5e-7 s, within the column's resolution
    t = np.arange(30000) / 3000.0
    rec = csv_reader.open(_time_csv(tmp_path, t, first="0"))
    rec.validate()
    assert rec.fs_hz == 3000.0
    assert "time_check" not in rec.metadata


def test_g_format_time_column_gets_coarser_and_passes(tmp_path):
    # %g keeps 6 significant digits: 1e-9 s resolution near 0, 1e-5 s at 10 s; fs = 3 kHz, dt/4 ≈ 8e-5 s
    t = np.arange(30000) / 3000.0
    rec = csv_reader.open(_time_csv(tmp_path, t, fmt="{:.6g}"))
    rec.validate()
    assert rec.fs_hz == pytest.approx(3000.0, rel=1e-6)


# ---------------------------------------------------------------------------------------------------
# numbers (finding 3)


@pytest.mark.parametrize(
    "token, why",
    [
        ("1_000", "not a number"),
        ("\u0663", "not a number"),  # Arabic-Indic three
        ("\uff13", "not a number"),  # full-width three
        ("0x10", "not a number"),
        ("1e-400", "underflows"),
        ("-2.5e-330", "underflows"),
        ("1e400", "overflows"),
        ("-1.8e308", "overflows"),
    ],
)
@pytest.mark.parametrize("delimiter", [",", ";", " "])
def test_numbers_that_float_accepts_but_are_refused(tmp_path, token, why, delimiter):
    rows = [f"{k / 1000:.3f}{delimiter}{k}{delimiter}{k}" for k in range(200)]
    rows[150] = f"0.150{delimiter}{token}{delimiter}1"
    header = delimiter.join(["t [s]", "Fx [N]", "Fy [N]"])
    rec = csv_reader.open(_write(tmp_path, "n.csv", header + "\n" + "\n".join(rows) + "\n"))
    with pytest.raises(IngestError) as err:
        rec.validate()
    assert err.value.code == "bad_number" and err.value.channel == "Fx"
    assert "line 152" in err.value.detail and "column 'Fx'" in err.value.detail and why in err.value.detail


@pytest.mark.parametrize("token", ["+1.5", "-.5", "5.", "1E5", "-2.5e-300", "4.9e-324", " 7 ", '"3.25"'])
def test_plain_ascii_numbers_are_read_exactly(tmp_path, token):
    rows = [f"{k / 1000:.3f},{token if k == 3 else k}" for k in range(10)]
    rec = csv_reader.open(_write(tmp_path, "ok.csv", "t [s],Fx [N]\n" + "\n".join(rows) + "\n"))
    assert rec.to_array()[0, 3] == float(token.strip().strip('"'))


@pytest.mark.parametrize(
    "token, code", [("nan", "nan_values"), ("NaN", "nan_values"), ("-inf", "inf_values")]
)
def test_nan_and_inf_text_are_reported_as_before(tmp_path, token, code):
    rows = [f"{k / 1000:.3f},{token if k == 4 else k}" for k in range(10)]
    rec = csv_reader.open(_write(tmp_path, "nf.csv", "t [s],Fx [N]\n" + "\n".join(rows) + "\n"))
    with pytest.raises(IngestError) as err:
        rec.validate()
    assert err.value.code == code and "sample 4" in err.value.detail


def test_zeros_in_scientific_data_are_values(tmp_path):
    rows = [f"{k / 1000:.3f},{0.0 if k % 3 else 1.5e-5:.6e},0" for k in range(300)]
    rec = csv_reader.open(_write(tmp_path, "z.csv", "t [s],Fx [N],Fy [N]\n" + "\n".join(rows) + "\n"))
    data = rec.to_array()
    assert np.count_nonzero(data[0]) == 100 and not data[1].any()


# ---------------------------------------------------------------------------------------------------
# header spellings (finding 4) end to end; the table of cells is in test_ingest_units.py


def test_header_spellings_end_to_end(tmp_path):
    header = "time_s,Fx_N,Fy/N,Fz in N,Mz_Nm,Mx (N.m),ax (m/s^2),Fx_1,acc_x"
    rows = "\n".join(f"{k / 100:.2f},1,2,3,4,5,6,7,8" for k in range(4))
    path = _write(tmp_path, "h.csv", header + "\n" + rows + "\n")
    with pytest.raises(NeedsMappingError) as err:
        csv_reader.open(path)
    assert err.value.unresolved == ("Fx_1", "acc_x")  # names, not name + unit
    raw = {r.key: r for r in err.value.raw_channels}
    assert (raw["Fx_1"].quantity, raw["Fx_1"].axis, raw["Fx_1"].sensor) == ("force", "x", "1")
    assert raw["acc_x"].axis == "x"
    rec = csv_reader.open(
        path, mapping=[ChannelMapping("Fx_1", skip=True), ChannelMapping("acc_x", skip=True)]
    )
    assert rec.names == ("Fx", "Fy", "Fz", "Mz", "Mx", "ax")
    assert [c.quantity for c in rec.channels] == ["force"] * 3 + ["torque"] * 2 + ["acceleration"]
    assert [c.axis for c in rec.channels] == ["x", "y", "z", "rz", "rx", "x"]
    assert rec.fs_hz == 100.0


@pytest.mark.parametrize("header, factor", [("t [ms]", 1e-3), ("Time (s)", 1.0), ("t_ms", 1e-3)])
def test_time_header_spellings(tmp_path, header, factor):
    rows = "\n".join(f"{k * 2},{k}" for k in range(5))
    rec = csv_reader.open(_write(tmp_path, "t.csv", f"{header},Fx [N]\n" + rows + "\n"))
    assert rec.names == ("Fx",)
    assert rec.fs_hz == pytest.approx(1 / (2 * factor), rel=1e-12)


def test_blank_line_inside_the_data_is_refused_with_its_line(tmp_path):
    rows = [f"{k / 1000:.3f},{k}" for k in range(10)]
    rows.insert(6, "  ")
    with pytest.raises(IngestError) as err:
        csv_reader.open(_write(tmp_path, "b.csv", "t [s],Fx [N]\n" + "\n".join(rows) + "\n\n \n"))
    assert err.value.code == "corrupt_file" and "line 8 " in err.value.detail
