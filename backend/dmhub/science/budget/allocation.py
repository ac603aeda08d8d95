"""Allocation of the requirement to the sources (manual §6.2: "the system revises the sources'
disturbance requirements according to the analysis results"; DOMAIN.md §9).

For a power-summed metric σ² = Σ σ_i², the largest scale of source i alone that still meets σ_req is
k_i = √max(0, σ_req² − Σ_{j≠i} σ_j²)/σ_i; for a linear worst-case sum σ = Σ σ_i it is
k_i = max(0, σ_req − Σ_{j≠i} σ_j)/σ_i. A source that contributes nothing (σ_i = 0) is not limited
(k_i = ∞). k_i < 1 means source i must be tightened; its envelope scaled by k_i is the revised
requirement to hand back (k_i scales the amplitude; a PSD scales by k_i²).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.budget._arrays import FloatArray, real_array
from dmhub.science.validate import check_choice, check_positive

#: The summation rules of :func:`allocation_scales`.
ALLOCATION_RULES = ("power", "linear")


def allocation_scales(sigmas: ArrayLike, sigma_req: float, rule: str = "power") -> FloatArray:
    """The largest amplitude scale k_i (N,) of each source i (the others unchanged) that meets
    ``sigma_req`` (> 0), from the sources' contributions ``sigmas`` (N,) (≥ 0, same unit), under
    ``rule`` ``"power"`` (σ² = Σσ_i²) or ``"linear"`` (σ = Σσ_i). k_i ≥ 0; σ_i = 0 gives ∞."""
    s = real_array("sigmas", sigmas, ndim=1)
    if s.size == 0:
        raise ValueError("sigmas must hold at least one source's contribution")
    if np.any(s < 0.0):
        raise ValueError(f"sigmas must be >= 0, got min {float(s.min()):g}")
    req = check_positive("sigma_req", sigma_req)
    check_choice("rule", rule, ALLOCATION_RULES)
    if rule == "power":
        others = np.sum(s * s) - s * s
        room = np.sqrt(np.maximum(0.0, req * req - others))
    else:
        others = np.sum(s) - s
        room = np.maximum(0.0, req - others)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.where(s > 0.0, room / np.where(s > 0.0, s, 1.0), np.inf)
    return np.asarray(k, dtype=np.float64)


__all__ = ["ALLOCATION_RULES", "allocation_scales"]
