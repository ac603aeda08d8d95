"""Result storage and the pieces of the analyses that need no database: the HDF5 layout (bit-exact and
byte-deterministic), CSV (reads back to the same numbers) and the defaults per device kind (the figures'
decimation is tested in tests/figures/test_decimate.py)."""

from __future__ import annotations

import csv
import io
import math

import numpy as np
import pytest

from dmhub.analyses.defaults import ParameterError, defaults_for, resolve_preprocessing, resolve_spectral
from dmhub.analyses.inputs import tach_pulse_times
from dmhub.analyses.results import (
    Array,
    Axis,
    ResultData,
    Table,
    hdf5_bytes,
    iter_csv,
    read_hdf5,
)
from dmhub.analyses.schemas import SpectrumParams


def _result(seed: int = 0) -> ResultData:
    rng = np.random.default_rng(seed)
    freq = np.arange(65) * 0.5
    return ResultData(
        "spectrum",
        ("Fx", "Mz"),
        ("N", "N m"),
        {"freq_hz": Axis("freq_hz", freq, "Hz"), "excitation": Axis("excitation", np.array(["a", "b"]), "")},
        {
            "spectrum": Table(
                "spectrum",
                (
                    Array(
                        "psd", rng.random((2, 65)) * 1e-9, ("channel", "freq_hz"), ("N^2/Hz", "(N m)^2/Hz")
                    ),
                    Array("ok", rng.random((2, 65)) > 0.5, ("channel", "freq_hz"), ""),
                ),
            ),
            "frf": Table(
                "frf",
                (
                    Array(
                        "h1",
                        rng.normal(size=(2, 2, 65)) + 1j * rng.normal(size=(2, 2, 65)),
                        ("channel", "excitation", "freq_hz"),
                        "1",
                    ),
                ),
            ),
            "rows": Table(
                "rows",
                (
                    Array("channel", np.array(["Fx", "Mz", "Fx"]), ("line",), ""),
                    Array("f", np.array([1.0, math.pi, np.nan]), ("line",), "Hz"),
                ),
            ),
        },
        {"params": {"x": 1}, "resolved": {"nan": float("nan")}},
    )


def test_hdf5_round_trip_is_bit_exact_and_the_bytes_are_deterministic() -> None:
    first, second = hdf5_bytes(_result()), hdf5_bytes(_result())
    assert first == second  # no timestamps: recomputing gives the same blob
    back = read_hdf5(io.BytesIO(first))
    original = _result()
    assert back.kind == "spectrum" and back.channels == ("Fx", "Mz") and back.channel_units == ("N", "N m")
    assert list(back.tables) == ["spectrum", "frf", "rows"]
    for name, table in original.tables.items():
        for a, b in zip(table.arrays, back.tables[name].arrays, strict=True):
            assert a.dims == b.dims and a.unit == b.unit
            if a.data.dtype.kind in "fc":
                assert a.data.tobytes() == b.data.tobytes()
            else:
                np.testing.assert_array_equal(a.data, b.data)
    assert back.table("spectrum").array("ok").data.dtype == np.bool_
    assert back.table("frf").array("h1").data.dtype == np.complex128
    assert math.isnan(back.metadata["resolved"]["nan"])
    assert hdf5_bytes(_result(1)) != first


def test_csv_tables_read_back_to_the_same_numbers() -> None:
    result = _result()
    rows = list(csv.reader(io.StringIO("".join(iter_csv(result, "frf")))))
    assert rows[0] == [
        "excitation",
        "freq_hz [Hz]",
        "Fx h1 (real) [1]",
        "Fx h1 (imag) [1]",
        "Mz h1 (real) [1]",
        "Mz h1 (imag) [1]",
    ]
    h1 = result.table("frf").array("h1").data
    got = np.array([[complex(float(r[2]), float(r[3])) for r in rows[1:]]]).reshape(2, 65)
    np.testing.assert_array_equal(got, h1[0])
    assert [r[0] for r in rows[1:66]] == ["a"] * 65
    lines = list(csv.reader(io.StringIO("".join(iter_csv(result.select(["Mz"]), "rows")))))
    assert lines == [["channel", "f [Hz]"], ["Mz", repr(math.pi)]]


def test_defaults_per_device_kind() -> None:
    paddle = defaults_for("paddle_drive", "force_links")
    notes: list[str] = []
    spec = resolve_spectral(
        SpectrumParams(recording_id="00000000-0000-0000-0000-000000000000"),
        paddle,
        3000.0,
        540_000,
        notes,
        max_memory_bytes=2**32,
    )  # type: ignore[arg-type]
    assert (spec.segment_samples, spec.nfft, spec.window, spec.overlap) == (
        6000,
        8192,
        "hanning",
        0.5,
    )  # 2 s → 2¹³ points
    pre = resolve_preprocessing(
        SpectrumParams(recording_id="00000000-0000-0000-0000-000000000000"), paddle, 3000.0, notes
    )  # type: ignore[arg-type]
    assert pre.remove_mean and pre.lowpass_hz == 250.0
    wheel = defaults_for("reaction_wheel", "dynamometer_6axis")
    assert wheel.resolution_hz == 1.0 and wheel.window == "hanning"
    assert defaults_for("reaction_wheel", "air_bearing_1d").detrend_order == 1
    assert defaults_for("iru_gyro", None).resolution_hz == 0.5
    # a default segment longer than the record becomes the whole record, with a note
    notes = []
    short = resolve_spectral(
        SpectrumParams(recording_id="00000000-0000-0000-0000-000000000000"),
        wheel,
        3000.0,
        1200,
        notes,
        max_memory_bytes=2**32,
    )  # type: ignore[arg-type]
    assert short.segment_samples == 1200 and "periodogram" in notes[0]
    # a default low-pass above Nyquist is left out, with a note
    notes = []
    low_fs = resolve_preprocessing(
        SpectrumParams(recording_id="00000000-0000-0000-0000-000000000000"), paddle, 400.0, notes
    )  # type: ignore[arg-type]
    assert low_fs.lowpass_hz is None and "Nyquist" in notes[0]
    # but a given one is an error naming the field
    with pytest.raises(ParameterError) as err:
        resolve_preprocessing(
            SpectrumParams(recording_id="00000000-0000-0000-0000-000000000000", lowpass_hz=250),
            paddle,
            400.0,
            [],
        )  # type: ignore[arg-type]
    assert err.value.field == "lowpass_hz"
    with pytest.raises(ParameterError) as err:
        resolve_spectral(
            SpectrumParams(recording_id="00000000-0000-0000-0000-000000000000", segment_s=2.0),
            wheel,
            3000.0,
            1200,
            [],
            max_memory_bytes=2**32,
        )  # type: ignore[arg-type]
    assert err.value.field == "segment_s" and "longer than the record" in str(err.value)


def test_tach_pulse_times_are_the_interpolated_rising_edges() -> None:
    fs = 1000.0
    t = np.arange(2000) / fs
    edges = np.array([0.1234, 0.5678, 1.0011, 1.5])
    x = np.zeros_like(t)
    for e in edges:
        x += np.clip((t - e) * fs / 4 + 0.5, 0.0, 1.0) * np.where(
            t < e + 0.2, 1.0, 0.0
        )  # ramps up through 0.5 at e
    found = tach_pulse_times(x, fs, 0.5)
    np.testing.assert_allclose(found, edges, atol=1e-9)
