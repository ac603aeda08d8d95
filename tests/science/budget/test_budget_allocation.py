"""``dmhub.science.budget.allocation``: the scale reproduces the requirement exactly at the limit, for
both summation rules (DOMAIN.md §9)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.budget import allocation_scales, linear_sum, rss

sigma_lists = st.lists(st.floats(1e-3, 10.0), min_size=1, max_size=6)


def _total(s: np.ndarray, rule: str) -> float:
    return float(rss(s) if rule == "power" else linear_sum(s))


@settings(max_examples=50, deadline=None)
@given(sigmas=sigma_lists, req=st.floats(1e-2, 30.0), rule=st.sampled_from(["power", "linear"]))
def test_scaled_source_meets_the_requirement_exactly(sigmas: list[float], req: float, rule: str) -> None:
    """Scale source i by k_i and recompute the total: σ_total == σ_req to 1e-12 wherever the other
    sources leave room; where they do not (they already exceed σ_req alone), k_i = 0."""
    s = np.array(sigmas)
    k = allocation_scales(s, req, rule)
    assert k.shape == s.shape and np.all(k >= 0.0)
    for i in range(s.size):
        others = _total(np.delete(s, i), rule) if s.size > 1 else 0.0
        scaled = s.copy()
        scaled[i] *= k[i]
        if others < req * (1 - 1e-9):
            assert _total(scaled, rule) == pytest.approx(req, rel=1e-12)
        else:
            # the others leave at most a sliver of room (σ_others ≥ σ_req·(1 − 1e-9)): the scaled source
            # may keep √(1 − (1 − 1e-9)²) ≈ 4.5e-5 of σ_req (power) or 1e-9 of it (linear), no more
            room = np.sqrt(2e-9) if rule == "power" else 1e-9
            assert k[i] * s[i] <= room * req * (1 + 1e-6)


def test_hand_cases() -> None:
    """σ = (3, 4), σ_req = 5: both power limits are exactly 1 (3² + 4² = 5²). σ_req = 13 with σ = (5,
    12): the first can grow to √(169 − 144)/5 = 1, the second to √(169 − 25)/12 = 1. Linear, σ = (1,
    2), σ_req = 6: (6 − 2)/1 = 4 and (6 − 1)/2 = 2.5."""
    np.testing.assert_allclose(allocation_scales([3.0, 4.0], 5.0), [1.0, 1.0], rtol=1e-15)
    np.testing.assert_allclose(allocation_scales([5.0, 12.0], 13.0), [1.0, 1.0], rtol=1e-15)
    np.testing.assert_allclose(allocation_scales([1.0, 2.0], 6.0, "linear"), [4.0, 2.5], rtol=1e-15)
    # a failing budget: σ = (1, 2), σ_req = 1.5 → the first must go to √(2.25 − 4) < 0 → 0, the second
    # to √(2.25 − 1)/2
    np.testing.assert_allclose(allocation_scales([1.0, 2.0], 1.5), [0.0, np.sqrt(1.25) / 2], rtol=1e-15)


def test_a_silent_source_is_not_limited() -> None:
    k = allocation_scales([0.0, 1.0], 2.0)
    assert k[0] == np.inf
    assert k[1] == pytest.approx(2.0)
    assert allocation_scales([0.0], 1.0, "linear")[0] == np.inf


def test_bad_inputs_are_refused() -> None:
    with pytest.raises(ValueError, match=">= 0"):
        allocation_scales([-1.0, 1.0], 1.0)
    with pytest.raises(ValueError, match="sigma_req"):
        allocation_scales([1.0], 0.0)
    with pytest.raises(ValueError, match="rule"):
        allocation_scales([1.0], 1.0, "rss")
    with pytest.raises(ValueError, match="at least one"):
        allocation_scales([], 1.0)
    with pytest.raises(ValueError, match="non-finite"):
        allocation_scales([np.nan], 1.0)
