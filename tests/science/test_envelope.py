"""Requirement envelopes (dmhub.science.envelope)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.envelope import (
    AxisEnvelope,
    EnvelopeLine,
    PowerLawSegment,
    Requirement,
    TableSegment,
    type_m_wheel_requirement,
)
from dmhub.science.representations import SpectralQuantity

NB_N = SpectralQuantity("narrowband_rms", "N", delta_f_hz=1.0)


def _two_segments(
    *, c1: float = 1e-4, c2: float = 1.0, incl_a: bool = True, incl_b: bool = False, **kw: bool
) -> AxisEnvelope:
    return AxisEnvelope(
        "Fx",
        NB_N,
        (
            PowerLawSegment(c=c1, p=2.0, f_min_hz=10.0, f_max_hz=100.0, include_max=incl_a),
            PowerLawSegment(c=c2, p=0.0, f_min_hz=100.0, f_max_hz=200.0, include_min=incl_b),
        ),
        **kw,
    )


# -------------------------------------------------------------------------------------------------- TYPE-M


def test_type_m_envelope_is_continuous_at_100_hz_with_0_4_n_m_and_2_n() -> None:
    req = type_m_wheel_requirement()
    spec = req.line("specification")
    assert spec.axis_names == ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
    for axis, plateau in (("Fx", 2.0), ("Fy", 2.0), ("Fz", 2.0), ("Mx", 0.4), ("My", 0.4), ("Mz", 0.4)):
        env = spec.axis(axis)
        (join,) = env.joins()
        assert join.freq_hz == 100.0
        assert join.gap_hz == 0.0
        assert join.left_limit == pytest.approx(plateau, rel=1e-14)  # 4e-5·100² = 0.4, 2e-4·100² = 2
        assert join.right_limit == plateau
        assert join.relative_jump < 1e-14
        assert join.owner == "left"  # [10, 100] closed, (100, 200] open at 100 Hz
        assert env.is_continuous()
        env.check_continuous()
        # approaching 100 Hz from both sides
        below, at, above = env.evaluate([100.0 - 1e-9, 100.0, 100.0 + 1e-9])
        assert below == pytest.approx(plateau, rel=1e-10)
        assert at == pytest.approx(plateau, rel=1e-14)
        assert above == plateau


def test_type_m_values_units_and_band() -> None:
    spec = type_m_wheel_requirement().line("specification")
    mx, fx = spec.axis("Mx"), spec.axis("Fx")
    assert mx.quantity == SpectralQuantity("narrowband_rms", "N m", delta_f_hz=1.0)
    assert fx.quantity.unit == "N"
    f = np.array([9.999, 10.0, 50.0, 100.0, 150.0, 200.0, 200.001])
    np.testing.assert_allclose(mx.evaluate(f)[1:-1], [4e-3, 0.1, 0.4, 0.4, 0.4], rtol=1e-14)
    np.testing.assert_allclose(fx.evaluate(f)[1:-1], [0.02, 0.5, 2.0, 2.0, 2.0], rtol=1e-14)
    assert np.isnan(mx.evaluate(f)[[0, -1]]).all()  # NaN outside the defined band
    assert (mx.f_min_hz, mx.f_max_hz) == (10.0, 200.0)


def test_type_m_quantity_choices_and_manufacturing_line() -> None:
    req = type_m_wheel_requirement(quantity="line_0p", delta_f_hz=None, manufacturing_margin_db=6.0)
    assert req.line_names == ("manufacturing target", "specification")
    target, spec = req.line("manufacturing target"), req.line("specification")
    assert spec.axis("Fx").quantity == SpectralQuantity("line_0p", "N")
    f = np.array([20.0, 100.0, 180.0])
    np.testing.assert_allclose(
        target.axis("Mz").evaluate(f) / spec.axis("Mz").evaluate(f), 10 ** (-6 / 20), rtol=1e-14
    )
    with pytest.raises(ValueError, match="delta_f_hz applies to narrowband_rms only"):
        type_m_wheel_requirement(quantity="line_0p")
    with pytest.raises(ValueError, match="manufacturing_margin_db"):
        type_m_wheel_requirement(manufacturing_margin_db=-1.0)
    with pytest.raises(ValueError, match="axes"):
        type_m_wheel_requirement(axes=("Tx",))
    with pytest.raises(ValueError, match="no line 'post-environment'"):
        req.line("post-environment")
    assert type_m_wheel_requirement(axes=("Mz",)).line("specification").axis_names == ("Mz",)


def test_grid_values_that_round_onto_the_join_belong_to_the_closed_side() -> None:
    env = _two_segments(c1=1e-4, c2=0.5)  # discontinuous on purpose: 1.0 below, 0.5 above
    f = np.arange(0, 2001) * 0.1  # 0.1·1000 = 100.00000000000001 in binary
    value = env.evaluate(f)
    assert value[1000] == pytest.approx(1.0, rel=1e-12)  # owned by [10, 100]
    assert value[1001] == 0.5


# ------------------------------------------------------------------------------------------- boundaries


def test_join_ownership_rules() -> None:
    assert _two_segments(incl_a=True, incl_b=False).joins()[0].owner == "left"
    assert _two_segments(incl_a=False, incl_b=True).joins()[0].owner == "right"
    with pytest.raises(ValueError, match="both include 100 Hz"):
        _two_segments(incl_a=True, incl_b=True)
    with pytest.raises(ValueError, match="both exclude 100 Hz"):
        _two_segments(incl_a=False, incl_b=False)
    both = _two_segments(incl_a=True, incl_b=True, allow_overlaps=True, c2=0.5)
    assert both.evaluate([100.0])[0] == 0.5  # overlap: the most stringent limit
    hole = _two_segments(incl_a=False, incl_b=False, allow_gaps=True)
    assert np.isnan(hole.evaluate([100.0])[0])


def test_gaps_and_overlaps_are_refused_unless_allowed() -> None:
    gap = (
        PowerLawSegment(c=1.0, p=0.0, f_min_hz=10.0, f_max_hz=50.0),
        PowerLawSegment(c=2.0, p=0.0, f_min_hz=60.0, f_max_hz=100.0),
    )
    with pytest.raises(ValueError, match="gap of 10 Hz"):
        AxisEnvelope("Fx", NB_N, gap)
    env = AxisEnvelope("Fx", NB_N, gap, allow_gaps=True)
    np.testing.assert_array_equal(env.evaluate([30.0, 55.0, 80.0]), [1.0, np.nan, 2.0])
    assert not env.is_continuous()
    freq, limit = env.vertices()
    assert np.isnan(freq[2]) and np.isnan(limit[2])  # the drawn line breaks at the gap
    overlap = (
        PowerLawSegment(c=1.0, p=0.0, f_min_hz=10.0, f_max_hz=70.0),
        PowerLawSegment(c=2.0, p=0.0, f_min_hz=60.0, f_max_hz=100.0),
    )
    with pytest.raises(ValueError, match="overlap by 10 Hz"):
        AxisEnvelope("Fx", NB_N, overlap)
    env2 = AxisEnvelope("Fx", NB_N, overlap, allow_overlaps=True)
    np.testing.assert_array_equal(env2.evaluate([65.0, 80.0]), [1.0, 2.0])


def test_segments_are_sorted_and_validated() -> None:
    a = PowerLawSegment(c=1.0, p=0.0, f_min_hz=100.0, f_max_hz=200.0, include_min=False)
    b = PowerLawSegment(c=1e-4, p=2.0, f_min_hz=10.0, f_max_hz=100.0)
    env = AxisEnvelope("Fx", NB_N, (a, b))
    assert env.segments == (b, a)
    for kwargs, match in (
        ({"c": 0.0, "p": 1.0, "f_min_hz": 1.0, "f_max_hz": 2.0}, "c=0.0 must be > 0"),
        ({"c": -1.0, "p": 1.0, "f_min_hz": 1.0, "f_max_hz": 2.0}, "must be > 0"),
        ({"c": 1.0, "p": 1.0, "f_min_hz": 2.0, "f_max_hz": 2.0}, "f_min_hz < f_max_hz"),
        ({"c": 1.0, "p": -1.0, "f_min_hz": 0.0, "f_max_hz": 2.0}, "infinite at f_min_hz=0"),
        ({"c": 1.0, "p": math.nan, "f_min_hz": 1.0, "f_max_hz": 2.0}, "finite"),
    ):
        with pytest.raises(ValueError, match=match):
            PowerLawSegment(**kwargs)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="at least one segment"):
        AxisEnvelope("Fx", NB_N, ())
    with pytest.raises(ValueError, match="amplitude_0p"):
        AxisEnvelope("Fx", SpectralQuantity("amplitude_0p", "N", delta_f_hz=1.0), (b,))
    with pytest.raises(ValueError, match="unique"):
        EnvelopeLine("spec", (env, env))


def test_discontinuity_is_reported() -> None:
    env = _two_segments(c1=1e-4, c2=0.4)  # 1.0 at 100 Hz from below, 0.4 above
    assert not env.is_continuous()
    (join,) = env.joins()
    assert join.left_limit == pytest.approx(1.0) and join.right_limit == 0.4
    assert join.relative_jump == pytest.approx(0.6)
    with pytest.raises(ValueError, match="discontinuous at 100 Hz"):
        env.check_continuous()


# ------------------------------------------------------------------------------------------------ tables


def test_table_is_interpolated_log_log() -> None:
    table = TableSegment(freq_hz=(10.0, 100.0, 1000.0), limit_values=(1.0, 100.0, 100.0))
    env = AxisEnvelope("Fx", NB_N, (table,))
    law = PowerLawSegment(c=0.01, p=2.0, f_min_hz=10.0, f_max_hz=100.0)
    f = np.geomspace(10.0, 100.0, 17)
    np.testing.assert_allclose(env.evaluate(f), law.limit(f), rtol=1e-12)  # straight line on log-log = f²
    assert env.evaluate([10**2.5])[0] == pytest.approx(100.0)
    assert np.isnan(env.evaluate([9.0, 1001.0])).all()
    with pytest.raises(ValueError, match="strictly increasing"):
        TableSegment(freq_hz=(10.0, 10.0), limit_values=(1.0, 2.0))
    with pytest.raises(ValueError, match="> 0"):
        TableSegment(freq_hz=(10.0, 20.0), limit_values=(1.0, 0.0))
    with pytest.raises(ValueError, match="at least two"):
        TableSegment(freq_hz=(10.0,), limit_values=(1.0,))


def test_table_and_power_law_join() -> None:
    env = AxisEnvelope(
        "Mz",
        SpectralQuantity("line_0p", "N m"),
        (
            TableSegment(freq_hz=(1.0, 10.0), limit_values=(1e-3, 4e-3), include_max=False),
            PowerLawSegment(c=4e-5, p=2.0, f_min_hz=10.0, f_max_hz=100.0),
        ),
    )
    assert env.is_continuous()
    assert env.joins()[0].owner == "right"


# ------------------------------------------------------------------------------------------- round trip


def test_requirement_round_trips_through_json_exactly() -> None:
    awkward = AxisEnvelope(
        "Fy",
        SpectralQuantity("psd", "N"),
        (
            TableSegment(freq_hz=(0.1, 1 / 3, 7.0), limit_values=(1e-300, 2.0 / 3.0, 5e-324)),
            PowerLawSegment(c=math.pi, p=-1.25, f_min_hz=7.0, f_max_hz=1e5, include_min=False),
        ),
    )
    req = Requirement(
        name="demo",
        item="disturbance",
        lines=(
            *type_m_wheel_requirement(manufacturing_margin_db=3.0).lines,
            EnvelopeLine("odd", (awkward,), description="täble ✓"),
        ),
        source="test",
    )
    text = json.dumps(req.to_dict(), allow_nan=False)
    back = Requirement.from_dict(json.loads(text))
    assert back == req
    assert json.dumps(back.to_dict(), allow_nan=False) == text
    band = SpectralQuantity("band_rms", "N", band="1/3-octave, base 10")
    env = AxisEnvelope("Fz", band, (PowerLawSegment(c=1.0, p=0.0, f_min_hz=1.0, f_max_hz=2.0),))
    assert AxisEnvelope.from_dict(json.loads(json.dumps(env.to_dict()))) == env
    with pytest.raises(ValueError, match="expected 'requirement'"):
        Requirement.from_dict({**req.to_dict(), "kind": "line_spectrum"})


# -------------------------------------------------------------------------------------------- properties


@settings(max_examples=40, deadline=None)
@given(
    st.lists(
        st.tuples(st.floats(-3.0, 3.0), st.floats(1.05, 4.0)),
        min_size=1,
        max_size=5,
    ),
    st.floats(1e-6, 1e3),
)
def test_chained_power_laws_are_continuous(pieces: list[tuple[float, float]], c0: float) -> None:
    segments: list[PowerLawSegment] = []
    f_lo, c = 1.0, c0
    for i, (p, ratio) in enumerate(pieces):
        f_hi = f_lo * ratio
        segments.append(PowerLawSegment(c=c, p=p, f_min_hz=f_lo, f_max_hz=f_hi, include_min=i == 0))
        if i + 1 < len(pieces):
            p_next = pieces[i + 1][0]
            c = c * f_hi**p / f_hi**p_next  # c_{i+1}·f^{p_{i+1}} = c_i·f^{p_i} at the join
        f_lo = f_hi
    env = AxisEnvelope("Fx", NB_N, tuple(segments))
    assert env.is_continuous(rtol=1e-9)
    f = np.geomspace(1.0, f_lo, 50)
    value = env.evaluate(f)
    assert np.all(np.isfinite(value)) and np.all(value > 0)
    for s in segments:  # every point agrees with the segment that contains it
        inside = s.contains(f)
        np.testing.assert_allclose(value[inside], s.limit(f[inside]), rtol=1e-12)
