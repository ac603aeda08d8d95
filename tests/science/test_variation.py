"""Parameter variation across units and runs (dmhub.science.variation, table 6.3.5-1)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.representations import (
    EvaluatedLines,
    EvaluatedSpectrum,
    SpectralQuantity,
    representation_from_dict,
)
from dmhub.science.variation import combine_lines, combine_spectra, match_lines

NB = SpectralQuantity("narrowband_rms", "N", delta_f_hz=1.0)
FREQ = np.array([10.0, 11.0, 12.0])
# three synthetic units, narrowband RMS [N rms] in three bins
UNIT_A = np.array([1.0, 2.0, 4.0])
UNIT_B = np.array([2.0, 2.0, 1.0])
UNIT_C = np.array([3.0, 2.0, 1.0])


def _units() -> list[EvaluatedSpectrum]:
    return [
        EvaluatedSpectrum(axis="Fx", quantity=NB, freq_hz=FREQ, value=v) for v in (UNIT_A, UNIT_B, UNIT_C)
    ]


def test_three_units_worst_case_margin_and_mean_plus_3_sigma_by_hand() -> None:
    units = _units()
    # worst case: max per bin
    worst = combine_spectra(units, method="worst-case")
    np.testing.assert_array_equal(worst.value, [3.0, 2.0, 4.0])
    assert worst.family == "worst-case" and worst.record.n_inputs == 3
    # mean = [2, 2, 2]; deviations bin 0: -1, 0, 1 → Σd² = 2 → σ² = 2/(3−1) = 1 → σ = 1
    #                   bin 1: 0, 0, 0 → σ = 0;  bin 2: 2, -1, -1 → Σd² = 6 → σ² = 3 → σ = √3
    stat = combine_spectra(units, method="mean+k-sigma", k_sigma=3.0)
    np.testing.assert_allclose(stat.mean, [2.0, 2.0, 2.0], rtol=1e-15)
    np.testing.assert_allclose(stat.sigma, [1.0, 0.0, 1.7320508075688772], rtol=1e-15)
    np.testing.assert_allclose(stat.value, [5.0, 2.0, 7.196152422706632], rtol=1e-15)  # 2 + 3·√3
    assert stat.family == "statistical"
    assert stat.record.method == "mean+k-sigma" and stat.record.k_sigma == 3.0
    one = combine_spectra(units, method="mean+k-sigma", k_sigma=1.0)
    np.testing.assert_allclose(one.value, [3.0, 2.0, 3.732050807568877], rtol=1e-15)
    # margin: nominal × 1.5 with the nominal the mean → [3, 3, 3]; + 20 % on unit A → [1.2, 2.4, 4.8]
    np.testing.assert_allclose(
        combine_spectra(units, method="margin", factor=1.5, nominal="mean").value, [3.0, 3.0, 3.0], rtol=1e-15
    )
    plus = combine_spectra(units, method="margin", percent=20.0, nominal=0)
    np.testing.assert_allclose(plus.value, [1.2, 2.4, 4.8], rtol=1e-15)
    assert plus.record.nominal == "input 0" and plus.record.percent == 20.0 and plus.record.factor is None
    np.testing.assert_allclose(
        combine_spectra(units, method="margin", factor=2.0, nominal="median").value,
        [4.0, 4.0, 2.0],
        rtol=1e-15,
    )
    # RMS: sqrt((1 + 4 + 9)/3) = sqrt(14/3), 2, sqrt((16 + 1 + 1)/3) = sqrt(6)
    rms = combine_spectra(units, method="rms")
    np.testing.assert_allclose(rms.value, [2.160246899469287, 2.0, 2.449489742783178], rtol=1e-15)


def test_variation_result_becomes_a_model_that_records_the_method() -> None:
    stat = combine_spectra(_units(), method="mean+k-sigma", k_sigma=3.0)
    model = stat.to_continuous_spectrum()
    assert model.form == "narrowband_rms" and model.delta_f_hz == 1.0
    assert model.variation is not None and model.variation.method == "mean+k-sigma"
    assert (
        model.variation.k_sigma == 3.0 and model.variation.n_inputs == 3 and model.variation.basis == "bins"
    )
    back = representation_from_dict(json.loads(json.dumps(model.to_dict(), allow_nan=False)))
    assert back == model


def test_per_bin_refusals() -> None:
    units = _units()
    shifted = EvaluatedSpectrum(axis="Fx", quantity=NB, freq_hz=FREQ + 0.5, value=UNIT_A)
    with pytest.raises(ValueError, match="compute them on one grid"):
        combine_spectra([*units, shifted], method="worst-case")
    other_df = EvaluatedSpectrum(
        axis="Fx",
        quantity=SpectralQuantity("narrowband_rms", "N", delta_f_hz=0.5),
        freq_hz=FREQ,
        value=UNIT_A,
    )
    with pytest.raises(ValueError, match=r"Δf = 0.5 Hz.*Δf = 1 Hz"):
        combine_spectra([units[0], other_df], method="worst-case")
    psd = EvaluatedSpectrum(axis="Fx", quantity=SpectralQuantity("psd", "N"), freq_hz=FREQ, value=UNIT_A)
    with pytest.raises(ValueError, match="combine like with like"):
        combine_spectra([units[0], psd], method="rms")
    with pytest.raises(ValueError, match="axis='Fy'"):
        combine_spectra(
            [units[0], EvaluatedSpectrum(axis="Fy", quantity=NB, freq_hz=FREQ, value=UNIT_A)], method="rms"
        )
    with pytest.raises(ValueError, match="needs nominal"):
        combine_spectra(units, method="margin", factor=1.2)
    with pytest.raises(ValueError, match="exactly one of factor"):
        combine_spectra(units, method="margin", factor=1.2, percent=10.0, nominal="mean")
    with pytest.raises(ValueError, match=r"factor=0\.5 must be >= 1"):
        combine_spectra(units, method="margin", factor=0.5, nominal="mean")
    with pytest.raises(ValueError, match="input index 0 … 2"):
        combine_spectra(units, method="margin", factor=1.2, nominal=3)
    with pytest.raises(ValueError, match="needs k_sigma"):
        combine_spectra(units, method="mean+k-sigma")
    with pytest.raises(ValueError, match="k_sigma applies to method='mean\\+k-sigma'"):
        combine_spectra(units, method="worst-case", k_sigma=3.0)
    with pytest.raises(ValueError, match="at least 2 inputs"):
        combine_spectra(units[:1], method="mean+k-sigma", k_sigma=3.0)
    with pytest.raises(ValueError, match="method='median'"):
        combine_spectra(units, method="median")  # type: ignore[arg-type]


# ----------------------------------------------------------------------------------------------- per line


def _line_sets() -> list[EvaluatedLines]:
    q = SpectralQuantity("line_0p", "N")

    def lines(f: list[float], a: list[float]) -> EvaluatedLines:
        return EvaluatedLines(
            axis="Fx",
            quantity=q,
            freq_hz=np.array(f),
            amplitude=np.array(a),
            amplitude_meaning="0-p worst window",
        )

    return [
        lines([50.0, 120.0], [0.10, 0.02]),
        lines([50.1, 120.2, 300.0], [0.20, 0.04, 0.01]),
        lines([49.95], [0.30]),
    ]


def test_three_units_per_line_with_an_unmatched_line() -> None:
    sets = _line_sets()
    worst = combine_lines(sets, method="worst-case", tolerance_hz=0.5)
    np.testing.assert_allclose(worst.freq_hz, [(50.0 + 50.1 + 49.95) / 3, 120.1, 300.0], rtol=1e-15)
    np.testing.assert_allclose(worst.freq_spread_hz, [0.15, 0.2, 0.0], atol=1e-12)
    np.testing.assert_array_equal(worst.value, [0.30, 0.04, 0.01])
    np.testing.assert_array_equal(worst.n_present, [3, 2, 1])
    np.testing.assert_array_equal(worst.members, [[0, 0, 0], [1, 1, -1], [-1, 2, -1]])
    assert [(u.present_in, round(u.freq_hz, 6)) for u in worst.unmatched] == [((0, 1), 120.1), ((1,), 300.0)]
    # mean + 3σ at 50 Hz: mean 0.2, σ = sqrt((0.01 + 0 + 0.01)/2) = 0.1 → 0.5
    # at 120 Hz over the two units that have it: mean 0.03, σ = sqrt(2·0.01²/1) = 0.0141421… → 0.0724264…
    stat = combine_lines(sets, method="mean+k-sigma", k_sigma=3.0, tolerance_hz=0.5)
    assert stat.value[0] == pytest.approx(0.5, rel=1e-14)
    assert stat.value[1] == pytest.approx(0.03 + 3 * 0.01 * math.sqrt(2), rel=1e-14)
    assert math.isnan(stat.value[2]) and stat.undefined_hz == (300.0,)
    with pytest.raises(ValueError, match="no defined value"):
        stat.to_line_spectrum()
    # counting the missing lines as 0: 120 Hz → values 0.02, 0.04, 0 → mean 0.02, σ = 0.02 → 0.08
    zero = combine_lines(sets, method="mean+k-sigma", k_sigma=3.0, tolerance_hz=0.5, missing="zero")
    np.testing.assert_allclose(
        zero.value,
        [0.5, 0.08, 0.01 / 3 + 3 * math.sqrt(((2 / 3) ** 2 + 2 * (1 / 3) ** 2) * 1e-4 / 2)],
        rtol=1e-13,
    )
    model = zero.to_line_spectrum()
    assert model.amplitude_meaning == "0-p worst window"
    assert (
        model.variation is not None and model.variation.basis == "lines" and model.variation.missing == "zero"
    )
    assert model.variation.match_tolerance_hz == 0.5
    assert representation_from_dict(json.loads(json.dumps(model.to_dict()))) == model


def test_line_sets_must_share_the_quantity() -> None:
    sets = _line_sets()
    rms = EvaluatedLines(
        axis="Fx",
        quantity=SpectralQuantity("line_rms", "N"),
        freq_hz=np.array([50.0]),
        amplitude=np.array([0.1]),
    )
    with pytest.raises(ValueError, match="convert explicitly"):
        combine_lines([sets[0], rms], method="worst-case", tolerance_hz=0.5)
    with pytest.raises(ValueError, match="tolerance_hz or tolerance_rel"):
        combine_lines(sets, method="worst-case")


def test_matching_is_one_to_one_and_by_nearest() -> None:
    # set 1 has two lines near the group at 100 Hz: the nearer one matches, the other starts a group
    groups = match_lines([[100.0], [99.7, 100.1]], tolerance_hz=0.5)
    np.testing.assert_array_equal(groups, [[-1, 0], [0, 1]])
    rel = match_lines([[1000.0, 10.0], [1004.0, 10.3]], tolerance_rel=0.005)
    np.testing.assert_array_equal(rel, [[1, -1], [-1, 1], [0, 0]])  # 10 ↔ 10.3 is 3 %, 1000 ↔ 1004 is 0.4 %
    assert match_lines([[], []], tolerance_hz=1.0).shape == (0, 2)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.lists(st.floats(0.0, 10.0), min_size=4, max_size=4), min_size=2, max_size=6),
    st.permutations(range(6)),
)
def test_statistics_are_ordered_and_permutation_invariant(rows: list[list[float]], perm: list[int]) -> None:
    freq = np.array([1.0, 2.0, 3.0, 4.0])
    units = [EvaluatedSpectrum(axis="Fx", quantity=NB, freq_hz=freq, value=np.array(r)) for r in rows]
    worst = combine_spectra(units, method="worst-case").value
    stat = combine_spectra(units, method="mean+k-sigma", k_sigma=1.0)
    rms = combine_spectra(units, method="rms").value
    assert np.all(worst >= stat.mean - 1e-12)
    assert np.all(stat.value >= stat.mean - 1e-12)
    assert np.all(rms >= stat.mean - 1e-12)  # quadratic mean ≥ arithmetic mean for x ≥ 0
    order = [p for p in perm if p < len(units)]
    shuffled = [units[i] for i in order]
    np.testing.assert_allclose(
        combine_spectra(shuffled, method="mean+k-sigma", k_sigma=1.0).value,
        stat.value,
        rtol=1e-12,
        atol=1e-15,
    )
    np.testing.assert_array_equal(combine_spectra(shuffled, method="worst-case").value, worst)
    np.testing.assert_allclose(stat.sigma, np.std(np.array(rows), axis=0, ddof=1), rtol=1e-12, atol=1e-15)
