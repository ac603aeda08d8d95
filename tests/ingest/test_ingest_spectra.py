"""Measured spectra (UFF 58 PSD, auto spectrum, spectrum, FRF) read into SpectrumData in SI, checked against
pyuff's own reading of the files, and refused with a message naming the dataset when they are unusable;
the canonical spectrum HDF5 round-trips bit for bit."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import pyuff

from dmhub.ingest import IngestError, open_recording
from dmhub.ingest.spectra import is_spectrum_file, read_spectrum, read_uff_spectra, write_spectrum

G = 9.80665


def write_uff(path: Path, sets: list[dict[str, Any]]) -> Path:
    path.unlink(missing_ok=True)
    pyuff.UFF(str(path)).write_sets(sets, mode="add")
    return path


def patch(path: Path, *, func_type: int | None = None, old: str | None = None, new: str = "") -> Path:
    """Edit a pyuff-written ASCII file: pyuff writes neither function type 12 nor NaN (it prints 0)."""
    lines = path.read_text().split("\n")
    if func_type is not None:
        lines[7] = f"{func_type:5d}" + lines[7][5:]  # record 6 starts with the function type
    text = "\n".join(lines)
    if old is not None:
        assert old in text
        text = text.replace(old, new, 1)
    path.write_text(text)
    return path


def psd_set(uff58: Any, data: np.ndarray, **fields: Any) -> dict[str, Any]:
    base = {
        "func_type": 9,
        "abscissa_spec_data_type": 18,
        "abscissa_axis_lab": "Frequency",
        "abscissa_axis_units_lab": "Hz",
        "abscissa_inc": 0.5,
        "ordinate_spec_data_type": 9,
        "ordinate_axis_units_lab": "N^2/Hz",
        "data": data,
    }
    base.update(fields)
    return uff58(**base)  # type: ignore[no-any-return]


def test_the_real_controller_psd_in_g2_per_hz_is_read_in_si(shared_uff: Path, tmp_path: Path) -> None:
    path = shared_uff / "sample_dataset58_psd.uff"
    assert is_spectrum_file(path)
    spectrum = read_uff_spectra(path)
    reference = pyuff.UFF(str(path)).read_sets(0)
    assert spectrum.kind == "psd" and spectrum.recording_kind == "spectrum" and spectrum.function_type == 9
    assert spectrum.n_freq == 3201 and spectrum.uniform and spectrum.df_hz == 1.0
    np.testing.assert_array_equal(spectrum.freq_hz, reference["x"])
    (ch,) = spectrum.channels
    # the unit label is Latin-1 'g²/Hz' (byte 0xB2): read as g², converted with the squared factor
    assert (ch.name, ch.quantity, ch.unit, ch.base_unit, ch.original_unit) == (
        "Pilot 1",
        "acceleration",
        "(m/s^2)^2/Hz",
        "m/s^2",
        "g²/Hz",
    )
    assert ch.scale_to_si == G**2 and ch.ids[3] == "Channel 1"
    np.testing.assert_allclose(spectrum.values[0], reference["data"].real * G**2, rtol=1e-15, atol=0)
    write_spectrum(spectrum, tmp_path / "s.h5")
    back = read_spectrum(tmp_path / "s.h5")
    assert back.values.tobytes() == spectrum.values.tobytes() and back.channels == spectrum.channels
    assert back.summary() == spectrum.summary()
    # the time-series readers keep refusing it (the upload routes it here instead)
    with pytest.raises(IngestError) as err:
        open_recording(path)
    assert err.value.code == "not_time_data"


def test_the_real_testlab_frf_unit_is_a_ratio(shared_uff: Path) -> None:
    path = shared_uff / "non_ascii_header.uff"
    spectrum = read_uff_spectra(path)
    reference = pyuff.UFF(str(path)).read_sets(0)
    assert spectrum.kind == "frf" and spectrum.recording_kind == "frf"
    (ch,) = spectrum.channels
    assert (ch.unit, ch.base_unit, ch.reference_unit, ch.original_unit) == (
        "m/s^2/N",
        "m/s^2",
        "N",
        "(1/N)*(m/s²)",
    )
    assert spectrum.values.dtype == np.complex128
    np.testing.assert_array_equal(spectrum.values[0], reference["data"])


def test_a_pyuff_psd_of_a_known_shape_and_repeated_names(uff58: Any, tmp_path: Path) -> None:
    rng = np.random.default_rng(14)
    f = np.arange(401) * 0.5
    shapes = [1e-4 / (1 + (f / 50.0) ** 2), rng.uniform(1e-8, 1e-6, f.size)]
    sets = [
        psd_set(uff58, shapes[0], id1="PSD", rsp_node=12, rsp_dir=1, ordinate_axis_units_lab="mN^2/Hz"),
        psd_set(uff58, shapes[1], id1="PSD", rsp_node=12, rsp_dir=-3, ordinate_axis_units_lab="(mN)^2/Hz"),
    ]
    path = write_uff(tmp_path / "psd.uff", sets)
    spectrum = read_uff_spectra(path)
    assert [c.name for c in spectrum.channels] == ["N12+X", "N12-Z"]
    assert [c.axis for c in spectrum.channels] == ["x", None]
    assert {c.unit for c in spectrum.channels} == {"N^2/Hz"}
    for i in range(2):
        read = pyuff.UFF(str(path)).read_sets(i)["data"]
        np.testing.assert_allclose(spectrum.values[i], read * 1e-6, rtol=1e-15)
        np.testing.assert_allclose(spectrum.values[i], shapes[i] * 1e-6, rtol=1e-5)  # ASCII: 6 digits
    assert spectrum.uniform and spectrum.df_hz == 0.5


def test_auto_and_amplitude_spectra_record_their_scaling(uff58: Any, tmp_path: Path) -> None:
    data = np.linspace(1.0, 2.0, 10)
    auto = read_uff_spectra(
        write_uff(tmp_path / "a.uff", [psd_set(uff58, data, func_type=2, ordinate_axis_units_lab="g^2")])
    )
    assert auto.kind == "autospectrum" and auto.amplitude_scaling == "rms"
    assert auto.channels[0].unit == "(m/s^2)^2"
    dens = read_uff_spectra(write_uff(tmp_path / "d.uff", [psd_set(uff58, data, func_type=2)]))
    assert dens.kind == "psd"  # an auto spectrum in unit²/Hz is a density
    labelled = psd_set(
        uff58, data, func_type=2, ordinate_axis_units_lab="N", ordinate_axis_lab="Amplitude 0-p"
    )
    peak = read_uff_spectra(patch(write_uff(tmp_path / "p.uff", [labelled]), func_type=12))
    assert peak.kind == "spectrum" and peak.amplitude_scaling == "peak" and peak.channels[0].unit == "N"
    unlabelled = psd_set(uff58, data, func_type=2, ordinate_axis_units_lab="N")
    with pytest.raises(IngestError) as err:
        read_uff_spectra(patch(write_uff(tmp_path / "u.uff", [unlabelled]), func_type=12))
    assert "0-peak, rms or peak-peak" in err.value.detail


@pytest.mark.parametrize(
    ("fields", "code", "phrase"),
    [
        (
            {"data": np.array([1.0, -1e-9, 1.0, 1.0])},
            "corrupt_file",
            "negative value (-1e-09 at 0.5 Hz, line 2)",
        ),
        ({"data": np.array([1.0, 7.0, 1.0, 1.0])}, "nan_values", "dataset 58 #1 has 1 NaN value(s)"),
        ({"ordinate_axis_units_lab": "NONE"}, "unknown_unit", "no ordinate unit label"),
        (
            {"ordinate_axis_units_lab": "furlong^2/Hz"},
            "unknown_unit",
            "'furlong^2/Hz' is not a squared known unit",
        ),
        ({"ordinate_axis_units_lab": "N^2"}, "unknown_unit", "a power spectral density is per Hz"),
        ({"abscissa_spec_data_type": 17, "abscissa_axis_units_lab": "s"}, "corrupt_file", "abscissa is time"),
        ({"abscissa_axis_units_lab": "rpm"}, "unknown_unit", "frequency in Hz"),
        ({"data": np.array([1.0 + 0j, 1.0 + 1j, 1.0, 1.0])}, "corrupt_file", "imaginary part 1"),
    ],
)
def test_unusable_psds_are_refused_naming_the_dataset(
    uff58: Any, tmp_path: Path, fields: dict[str, Any], code: str, phrase: str
) -> None:
    fields = dict(fields)
    data = fields.pop("data", np.ones(4))
    path = write_uff(tmp_path / "bad.uff", [psd_set(uff58, data, **fields)])
    if code == "nan_values":  # pyuff prints NaN as 0: put it into the text
        patch(path, old="7.00000000000e+00", new="              nan")
    with pytest.raises(IngestError) as err:
        read_uff_spectra(path, filename="bad.uff")
    assert err.value.code == code, err.value
    assert phrase in err.value.detail and "bad.uff" in err.value.detail


def test_grids_kinds_and_sizes_must_agree(uff58: Any, tmp_path: Path) -> None:
    two_grids = [psd_set(uff58, np.ones(8), id1="a"), psd_set(uff58, np.ones(8), id1="b", abscissa_inc=1.0)]
    with pytest.raises(IngestError, match="dataset 58 #2 has 8 lines from 0 to 7 Hz"):
        read_uff_spectra(write_uff(tmp_path / "g.uff", two_grids))
    mixed = [psd_set(uff58, np.ones(8), id1="a"), psd_set(uff58, np.ones(8), id1="b", func_type=2)]
    with pytest.raises(IngestError, match="one kind of spectrum per file"):
        read_uff_spectra(write_uff(tmp_path / "m.uff", mixed))
    with pytest.raises(IngestError) as err:
        read_uff_spectra(write_uff(tmp_path / "s.uff", [psd_set(uff58, np.ones(1000))]), max_data_bytes=4000)
    assert err.value.code == "too_large" and "declare 8000 bytes" in err.value.detail
    same = [psd_set(uff58, np.ones(8), id1="a", rsp_node=1, rsp_dir=1)] * 2
    with pytest.raises(IngestError) as err:
        read_uff_spectra(write_uff(tmp_path / "d.uff", same))
    assert err.value.code == "duplicate_channel" and "#1 and #2 are both 'N1+X'" in err.value.detail


def test_non_uniform_grid_is_recorded(uff58: Any, tmp_path: Path) -> None:
    f = np.array([1.0, 2.0, 4.0, 8.0, 16.0])
    path = write_uff(tmp_path / "n.uff", [psd_set(uff58, np.ones(5), abscissa_spacing=0, x=f)])
    spectrum = read_uff_spectra(path)
    assert not spectrum.uniform and spectrum.df_hz == pytest.approx(15.0 / 4)
    np.testing.assert_array_equal(spectrum.freq_hz, f)


def test_detection_leaves_time_data_and_other_formats_alone(shared_uff: Path, tmp_path: Path) -> None:
    assert not is_spectrum_file(shared_uff / "Sample_UFF58_ascii.uff")
    assert not is_spectrum_file(shared_uff / "TestLab_161_164_18_15_82.uff")
    (tmp_path / "x.csv").write_text("time [s],Fx [N]\n0,1\n")
    assert not is_spectrum_file(tmp_path / "x.csv")
