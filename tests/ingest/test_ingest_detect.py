"""Format detection by extension and content, file-name safety, size limits, the error type."""

from __future__ import annotations

import h5py
import numpy as np
import pytest

from dmhub.ingest import ERROR_CODES, IngestError, check_size, detect_format, open_recording, safe_filename


@pytest.mark.parametrize(
    "name",
    ["run_01.csv", "Kistler 9253B – 3000 rpm.tdms", "données.h5", "a.b.c.mat", "x" * 200 + ".csv"[:0]],
)
def test_safe_names_pass(name):
    assert safe_filename(name) == name


@pytest.mark.parametrize(
    "name, why",
    [
        ("", "empty"),
        ("   ", "empty"),
        ("../etc/passwd", "path separator"),
        ("a/b.csv", "path separator"),
        ("a\\b.csv", "path separator"),
        ("..", "'..'"),
        ("x..csv", "'..'"),
        (".htaccess", "starts with a dot"),
        ("run\x00.csv", "control characters"),
        ("run\n.csv", "control characters"),
        ("evil\u202etxt.exe", "control characters"),  # right-to-left override disguising the extension
        ("run.csv ", "ends with a space"),
        ("run.", "ends with a dot"),
        ("C:run.csv", "':'"),
        ("NUL.txt", "reserved device name"),
        ("con", "reserved device name"),
        ("x" * 201, "longer than 200"),
        ("é" * 150, "255 bytes"),
    ],
)
def test_unsafe_names_are_refused(name, why):
    with pytest.raises(IngestError) as err:
        safe_filename(name)
    assert err.value.code == "unsafe_filename" and why in err.value.detail


def test_size_limit():
    check_size(100, max_bytes=100, file="a.csv")
    check_size(10**9, max_bytes=None, file="a.csv")
    with pytest.raises(IngestError) as err:
        check_size(101, max_bytes=100, file="a.csv")
    assert err.value.code == "too_large" and "101 bytes" in err.value.detail


def test_data_size_limit(tmp_path):
    path = tmp_path / "big.npz"
    np.savez(path, Fx=np.zeros(1000), fs=10.0, channels=np.array(["Fx"]), units=np.array(["N"]))
    with pytest.raises(IngestError) as err:
        open_recording(path, max_data_bytes=4000)
    assert err.value.code == "too_large"
    assert open_recording(path, max_data_bytes=8000).n_samples == 1000


@pytest.mark.parametrize(
    "filename, expected",
    [("a.csv", "csv"), ("a.TSV", "csv"), ("a.txt", "csv"), ("a.h5", "hdf5"), ("a.hdf5", "hdf5")],
)
def test_detect_by_extension(tmp_path, filename, expected):
    path = tmp_path / "upload.bin"
    if expected == "hdf5":
        with h5py.File(path, "w") as f:
            f["x"] = np.zeros(3)
    else:
        path.write_text("t,Fx\n0,1\n")
    assert detect_format(path, filename=filename) == expected


def test_stored_path_and_upload_name_differ(tmp_path):
    stored = tmp_path / "0a1b2c"  # the web layer's temporary name
    stored.write_text("t [s],Fx [N]\n0,1\n0.5,2\n")
    rec = open_recording(stored, filename="wheel run.csv")
    assert rec.metadata["file"] == "wheel run.csv" and rec.fs_hz == 2.0
    with pytest.raises(IngestError) as err:
        open_recording(stored, filename="wheel run")
    assert err.value.code == "unsupported_format" and "rename it to .csv" in err.value.detail


def test_format_can_be_forced(tmp_path):
    path = tmp_path / "data.dat"
    path.write_text("Fx [N]\n1\n2\n")
    assert open_recording(path, format="csv", fs_hz=1.0).n_samples == 2


def test_error_codes_are_documented_and_validated():
    assert {
        "nan_values",
        "unequal_lengths",
        "unknown_unit",
        "non_uniform_time",
        "missing_sample_rate",
        "contradictory_sample_rate",
        "empty_channel",
        "duplicate_channel",
        "unsupported_format",
        "corrupt_file",
        "truncated_file",
        "unsafe_filename",
        "needs_mapping",
        "too_large",
    } <= set(ERROR_CODES)
    err = IngestError("nan_values", "a.csv: channel 'Fz' has NaN", file="a.csv", channel="Fz")
    assert err.to_dict() == {
        "code": "nan_values",
        "title": ERROR_CODES["nan_values"],
        "detail": "a.csv: channel 'Fz' has NaN",
        "file": "a.csv",
        "channel": "Fz",
    }
    assert str(err).startswith("[nan_values]")
    with pytest.raises(ValueError, match="unknown ingest error code"):
        IngestError("oops", "x")
