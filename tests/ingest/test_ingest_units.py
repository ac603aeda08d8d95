"""Units through pint plus the lab's aliases: spellings, factors to SI, quantities, refusals, suggestions,
header cells (name + unit), and the end-to-end decisions (Hz on a speed channel, temperature channels)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmhub.ingest import ChannelMapping, IngestError, csv_reader
from dmhub.ingest.naming import infer_from_name
from dmhub.ingest.units import (
    CHANNEL_QUANTITIES,
    STANDARD_GRAVITY_M_S2,
    explain_unknown,
    lookup_unit,
    split_name_unit,
    suggest_units,
)

LBF = 0.45359237 * 9.80665


@pytest.mark.parametrize(
    "text, quantity, si, factor",
    [
        ("N", "force", "N", 1.0),
        ("kN", "force", "N", 1e3),
        ("mN", "force", "N", 1e-3),
        ("lbf", "force", "N", 4.4482216152605),
        ("N m", "torque", "N m", 1.0),
        ("N·m", "torque", "N m", 1.0),
        ("Nm", "torque", "N m", 1.0),
        ("N.m", "torque", "N m", 1.0),
        ("N*m", "torque", "N m", 1.0),
        ("mN m", "torque", "N m", 1e-3),
        ("mN·m", "torque", "N m", 1e-3),
        ("kN m", "torque", "N m", 1e3),
        ("lbf in", "torque", "N m", 4.4482216152605 * 0.0254),
        ("lbf·ft", "torque", "N m", 4.4482216152605 * 0.3048),
        ("in-lb", "torque", "N m", 4.4482216152605 * 0.0254),
        ("m/s²", "acceleration", "m/s^2", 1.0),
        ("m/s^2", "acceleration", "m/s^2", 1.0),
        ("m/s2", "acceleration", "m/s^2", 1.0),
        ("mm/s²", "acceleration", "m/s^2", 1e-3),
        ("g", "acceleration", "m/s^2", 9.80665),
        ("mg", "acceleration", "m/s^2", 9.80665e-3),
        ("m", "displacement", "m", 1.0),
        ("mm", "displacement", "m", 1e-3),
        ("µm", "displacement", "m", 1e-6),  # micro sign U+00B5
        ("μm", "displacement", "m", 1e-6),  # Greek mu U+03BC
        ("um", "displacement", "m", 1e-6),
        ("nm", "displacement", "m", 1e-9),
        ("m/s", "velocity", "m/s", 1.0),
        ("mm/s", "velocity", "m/s", 1e-3),
        ("V", "voltage", "V", 1.0),
        ("mV", "voltage", "V", 1e-3),
        ("rpm", "speed", "rad/s", 2 * math.pi / 60),
        ("RPM", "speed", "rad/s", 2 * math.pi / 60),
        ("rad/s", "speed", "rad/s", 1.0),
        ("Hz", "frequency", "Hz", 1.0),  # a frequency; on a speed channel rev/s (test below)
        ("kHz", "frequency", "Hz", 1e3),
        ("1/s", "frequency", "Hz", 1.0),
        ("deg", "angle", "rad", math.pi / 180),
        ("°", "angle", "rad", math.pi / 180),
        ("rad", "angle", "rad", 1.0),
        ("pC", "other", "C", 1e-12),
        ("[N]", "force", "N", 1.0),
        ("(mV)", "voltage", "V", 1e-3),
        ("s", "time", "s", 1.0),
        ("ms", "time", "s", 1e-3),
    ],
)
def test_unit_table(text, quantity, si, factor):
    info = lookup_unit(text)
    assert info is not None, text
    assert (info.quantity, info.si_unit) == (quantity, si)
    assert info.factor == pytest.approx(factor, rel=1e-15)


def test_standard_gravity_is_exact():
    assert lookup_unit("g").factor == STANDARD_GRAVITY_M_S2 == 9.80665


def test_case_matters_where_it_changes_the_unit():
    assert lookup_unit("nm").quantity == "displacement"  # nanometre
    assert lookup_unit("Nm").quantity == "torque"  # newton metre
    assert lookup_unit("mN").factor == 1e-3
    assert lookup_unit("MN") is None  # meganewton is not in the table: refused rather than guessed


@pytest.mark.parametrize(
    "text, quantity, si, factor",
    [
        # the lab spellings of the evaluation (issue #14), factors from the definitions
        ("Volts", "voltage", "V", 1.0),  # NI DAQmx
        ("volt", "voltage", "V", 1.0),
        ("Newtons", "force", "N", 1.0),
        ("gn", "acceleration", "m/s^2", 9.80665),
        ("G", "acceleration", "m/s^2", 9.80665),  # decision: acceleration of gravity, not gauss
        ("g0", "acceleration", "m/s^2", 9.80665),
        ("m s^-2", "acceleration", "m/s^2", 1.0),
        ("m s**-2", "acceleration", "m/s^2", 1.0),
        ("m/s/s", "acceleration", "m/s^2", 1.0),
        ("mN.m", "torque", "N m", 1e-3),
        ("mNm", "torque", "N m", 1e-3),
        ("N mm", "torque", "N m", 1e-3),
        ("Ncm", "torque", "N m", 1e-2),
        ("kN*m", "torque", "N m", 1e3),
        ("lb in", "torque", "N m", LBF * 0.0254),
        ("in·lbf", "torque", "N m", LBF * 0.0254),
        ("ft-lb", "torque", "N m", LBF * 0.3048),
        ("lb", "force", "N", LBF),  # pound-force in a lab file, not the pound mass
        ("oz", "force", "N", LBF / 16),
        ("kgf", "force", "N", 9.80665),
        ("1/min", "speed", "rad/s", 2 * math.pi / 60),
        ("min^-1", "speed", "rad/s", 2 * math.pi / 60),
        ("r/min", "speed", "rad/s", 2 * math.pi / 60),
        ("rev/min", "speed", "rad/s", 2 * math.pi / 60),
        ("U/min", "speed", "rad/s", 2 * math.pi / 60),
        ("rps", "speed", "rad/s", 2 * math.pi),
        ("deg/s", "speed", "rad/s", math.pi / 180),
        ("rad/s^2", "acceleration", "rad/s^2", 1.0),
        ("micron", "displacement", "m", 1e-6),
        ("mil", "displacement", "m", 25.4e-6),  # a thousandth of an inch (pint: an angular mil)
        ("in", "displacement", "m", 0.0254),
        ("ips", "velocity", "m/s", 0.0254),
        ("uV", "voltage", "V", 1e-6),
        ("arcsec", "angle", "rad", math.pi / 180 / 3600),
        ("mrad", "angle", "rad", 1e-3),
        ("nC", "other", "C", 1e-9),
        ("kPa", "other", "Pa", 1e3),
        ("mA", "other", "A", 1e-3),
        ("counts", "other", "1", 1.0),
        ("us", "time", "s", 1e-6),
        ("µs", "time", "s", 1e-6),
        ("min", "time", "s", 60.0),
    ],
)
def test_lab_spellings(text, quantity, si, factor):
    info = lookup_unit(text)
    assert info is not None, text
    assert (info.quantity, info.si_unit) == (quantity, si)
    assert info.factor == pytest.approx(factor, rel=1e-15)


@pytest.mark.parametrize("text", ["°C", "degC", "deg C", "° C", "K", "degF"])
def test_temperatures_are_recognised_with_their_offset(text):
    info = lookup_unit(text)
    assert info is not None and info.quantity == "temperature" and info.si_unit == "K"
    # value_K = factor · value + offset, against the definitions (°C: +273.15; °F: 5/9, 459.67·5/9)
    expected = {"K": (1.0, 0.0), "degF": (5 / 9, 459.67 * 5 / 9)}.get(text, (1.0, 273.15))
    assert (info.factor, info.offset) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize(
    "text, reason",
    [
        ("furlong", "not a unit used"),
        ("", "empty"),
        ("   ", "empty"),
        ("g²/Hz", "spectral density"),
        ("N/Hz", "spectral density"),
        ("kg", "mass"),
        ("pC/N", "sensitivity"),
        ("mV/g", "sensitivity"),
        ("J", "energy"),
        ("C", "coulomb"),  # ambiguous: coulomb or degrees Celsius
        ("MN", "mega"),  # meganewton: refused with the letter-case advice, not guessed as mN
        ("asdf", "not a unit spelling"),
        ("N/", "not a unit spelling"),
        ("1e-3", "not a unit spelling"),
    ],
)
def test_unknown_units(text, reason):
    assert lookup_unit(text) is None
    assert reason in explain_unknown(text)


def test_suggestions_for_typos():
    assert "mN" in suggest_units("mNN") or "mN m" in suggest_units("mNN")
    assert "m/s^2" in suggest_units("m/ss^2")


def test_suggestions_stay_in_the_channels_quantity_family():
    force = suggest_units("Nn", quantity="force")
    assert force and all(lookup_unit(u).quantity == "force" for u in force)
    accel = suggest_units("m/s^3", quantity="acceleration")
    assert accel and all(lookup_unit(u).quantity == "acceleration" for u in accel)
    # a coulomb is never offered for a temperature-looking typo, nor for a sensitivity
    assert "pC" not in explain_unknown("°CC", quantity=None).split("did you mean")[0]
    assert "did you mean" not in explain_unknown("pC/N")


def test_the_registry_is_built_once():
    from dmhub.ingest import units

    first = units._registry()
    lookup_unit("mN")
    assert units._registry() is first


def test_every_channel_quantity_has_a_unit():
    from dmhub.ingest.units import units_for

    for q in CHANNEL_QUANTITIES:
        if q != "tach_pulse":  # tach pulses are volts (or counts) tagged by the mapping or the name
            assert units_for(q), q


@pytest.mark.parametrize(
    "header, name, unit",
    [
        ("Fx [N]", "Fx", "N"),
        ("Fx[N]", "Fx", "N"),
        ("Fx (N)", "Fx", "N"),
        ("Fx/N", "Fx", "N"),
        ("Fx / N", "Fx", "N"),
        ("Fx in N", "Fx", "N"),
        ("Fx_N", "Fx", "N"),
        ("Fz_mN", "Fz", "mN"),
        ("Mz_Nm", "Mz", "Nm"),
        ("Mz (N.m)", "Mz", "N.m"),
        ("ax (m/s^2)", "ax", "m/s^2"),
        ("ax_g", "ax", "g"),
        ("time_s", "time", "s"),
        ("Time (s)", "Time", "s"),
        ("t [ms]", "t", "ms"),
        ("t_ms", "t", "ms"),
        ("speed_rpm", "speed", "rpm"),
        ("wheel speed (Hz)", "wheel speed", "Hz"),
        ("Fx_1_N", "Fx_1", "N"),
        ("Fx [furlong]", "Fx", "furlong"),  # a bracket is always the unit: the unit check names it
        # names that hold _ or / legitimately stay whole
        ("Fx_1", "Fx_1", None),
        ("acc_x", "acc_x", None),
        ("Fx_A", "Fx_A", None),  # sensor A, not ampere
        ("Fx_m", "Fx_m", None),  # a force is not in metres
        ("F/T sensor", "F/T sensor", None),
        ("x_time", "x_time", None),
        ("Fx", "Fx", None),
        ("Fx_1x", "Fx_1x", None),
    ],
)
def test_header_cells(header, name, unit):
    assert split_name_unit(header, name_quantity=lambda n: infer_from_name(n)[0]) == (name, unit)


def _csv(tmp_path, header, rows):
    path = tmp_path / "u.csv"
    path.write_text(header + "\n" + "\n".join(rows) + "\n", encoding="utf-8")
    return path


def test_speed_channel_in_hz_is_revolutions_per_second(tmp_path):
    """Decision: a channel named speed/rpm (or mapped as speed) in Hz is rev/s → ×2π rad/s."""
    path = _csv(tmp_path, "t [s],wheel speed [Hz],Fx [N]", [f"{k / 100:.2f},{50 + k},1" for k in range(5)])
    rec = csv_reader.open(path)
    speed = rec.channels[0]
    assert (speed.quantity, speed.si_unit, speed.unit) == ("speed", "rad/s", "Hz")
    np.testing.assert_allclose(rec.to_array()[0], 2 * np.pi * (50 + np.arange(5)), rtol=1e-15)
    mapped = csv_reader.open(
        _csv(tmp_path, "t [s],w [kHz]", ["0,1", "0.01,2"]),
        mapping=[ChannelMapping(raw="w", quantity="speed")],
    )
    assert mapped.channels[0].scale_to_si == pytest.approx(2e3 * np.pi, rel=1e-15)


def test_other_channel_in_hz_is_refused_with_advice(tmp_path):
    with pytest.raises(IngestError) as exc:
        csv_reader.open(_csv(tmp_path, "t [s],f0 [Hz]", ["0,1", "0.01,2"]))
    assert exc.value.code == "unit_mismatch" and exc.value.channel == "f0"
    assert "frequency" in exc.value.detail and "speed" in exc.value.detail


def test_temperature_channel_is_refused_and_can_be_skipped(tmp_path):
    path = _csv(tmp_path, "t [s],Fx [N],T_case [°C]", ["0,1,20.5", "0.01,2,20.6"])
    with pytest.raises(IngestError) as exc:
        csv_reader.open(path)
    assert exc.value.code == "unit_mismatch" and exc.value.channel == "T_case"
    assert "temperature channels are not stored" in exc.value.detail and "skip" in exc.value.detail
    with pytest.raises(IngestError, match="temperature"):  # not even as 'other' (affine unit)
        csv_reader.open(path, mapping=[ChannelMapping(raw="T_case", quantity="other")])
    rec = csv_reader.open(path, mapping=[ChannelMapping(raw="T_case", skip=True)])
    assert rec.names == ("Fx",)


def test_unknown_unit_message_names_file_channel_and_family(tmp_path):
    with pytest.raises(IngestError) as exc:
        csv_reader.open(_csv(tmp_path, "t [s],Fx [Nn]", ["0,1", "0.01,2"]))
    detail = exc.value.detail
    assert exc.value.code == "unknown_unit" and exc.value.channel == "Fx"
    assert "u.csv" in detail and "'Nn'" in detail and "'N'" in detail and "pC" not in detail


def test_volts_from_ni_daqmx_tdms(tmp_path):
    from nptdms import ChannelObject, TdmsWriter

    path = tmp_path / "daq.tdms"
    data = np.random.default_rng(3).standard_normal(100)
    with TdmsWriter(path) as w:
        w.write_segment(
            [ChannelObject("Group", "ai0", data, properties={"unit_string": "Volts", "wf_increment": 1e-3})]
        )
    from dmhub.ingest import open_recording

    rec = open_recording(path)
    assert rec.channels[0].quantity == "voltage" and rec.channels[0].si_unit == "V"
    np.testing.assert_array_equal(rec.to_array()[0], data)


def test_import_does_not_build_the_registry():
    import subprocess
    import sys

    code = "import dmhub.ingest, sys; print('pint' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
