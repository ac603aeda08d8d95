"""The real UFF files in ../shared/data/uff (pyuff's test data: Simcenter Testlab, HBM catman, vendor
samples). Time data load; spectra, FRFs and geometry exports are refused with a message naming them."""

from __future__ import annotations

import numpy as np
import pytest
import pyuff

from dmhub.ingest import IngestError, open_recording, read_canonical, write_canonical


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
