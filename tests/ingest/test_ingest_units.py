"""The unit table: spellings, factors to SI, quantities, unknown units."""

from __future__ import annotations

import math

import pytest

from dmhub.ingest.units import CHANNEL_QUANTITIES, STANDARD_GRAVITY_M_S2, lookup_unit, suggest_units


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
        ("Hz", "speed", "rad/s", 2 * math.pi),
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


@pytest.mark.parametrize("text", ["furlong", "", "   ", "g²/Hz", "N/Hz", "°C", "kg"])
def test_unknown_units(text):
    assert lookup_unit(text) is None


def test_suggestions_for_typos():
    assert "mN" in suggest_units("mNN") or "mN m" in suggest_units("mNN")
    assert "m/s^2" in suggest_units("m/ss^2")


def test_every_channel_quantity_has_a_unit():
    from dmhub.ingest.units import units_for

    for q in CHANNEL_QUANTITIES:
        if q != "tach_pulse":  # tach pulses are volts (or counts) tagged by the mapping or the name
            assert units_for(q), q
