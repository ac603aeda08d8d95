"""The system disturbance budget (manual §6.2, §6.4, eq. 6.4-1, App. I; DOMAIN.md §9): the sources'
blocked wrenches ᴰW moved to the spacecraft frame, through the structure's transfer functions to the
evaluation points, summed over sources, and judged by windowed pointing metrics; the allocation of the
requirement back to the sources.

SI units throughout (N, N·m, rad, m/s², Hz). ``f`` is a 1-D frequency grid [Hz] of ``nf`` points; a
wrench has the 6 components (Fx, Fy, Fz, Mx, My, Mz) in that order.

One idea a module:

* ``frames`` — the cross-product matrix, the 6×6 wrench transformation T_i (and T·M·Tᵀ of a mass),
  rotations from Euler angles.
* ``propagation`` — FRF interpolation, S_yy = H T S_WW Tᵀ Hᴴ, line propagation, eq. 6.4-1 coupled
  (its response, its FRF ˢG(ˢM + ᴰM)⁻¹, the uncoupled H = ˢG·ˢM⁻¹, the interface force of eq. I.4-1).
* ``summation`` — coherent worst-case and power sums of lines, RSS, linear sum, time-domain summation
  with seeded random phases.
* ``metrics`` — the windowed pointing-error weights on a one-sided PSD, cumulative RMS, the metric RMS.
* ``allocation`` — the largest scale of each source that still meets the requirement.
"""

from dmhub.science.budget.allocation import ALLOCATION_RULES, allocation_scales
from dmhub.science.budget.frames import (
    rotation_from_euler_deg,
    rotation_is_proper,
    skew,
    transform_dynamic_mass,
    wrench_transform,
)
from dmhub.science.budget.metrics import (
    cumulative_rms,
    jitter_weight,
    metric_rms,
    stability_weight,
    windowed_mean_weight,
    windowed_stability_weight,
)
from dmhub.science.budget.propagation import (
    coupled_frf,
    coupled_response,
    interface_force,
    interpolate_frf,
    propagate_lines,
    propagate_psd,
    structure_frf,
)
from dmhub.science.budget.summation import (
    LINE_RULES,
    combine_lines,
    linear_sum,
    rss,
    time_domain_sum,
)

__all__ = [
    "ALLOCATION_RULES",
    "LINE_RULES",
    "allocation_scales",
    "combine_lines",
    "coupled_frf",
    "coupled_response",
    "cumulative_rms",
    "interface_force",
    "interpolate_frf",
    "jitter_weight",
    "linear_sum",
    "metric_rms",
    "propagate_lines",
    "propagate_psd",
    "rotation_from_euler_deg",
    "rotation_is_proper",
    "rss",
    "skew",
    "stability_weight",
    "structure_frf",
    "time_domain_sum",
    "transform_dynamic_mass",
    "windowed_mean_weight",
    "windowed_stability_weight",
    "wrench_transform",
]
