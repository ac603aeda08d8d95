"""Benchmark: one E_s point of the ETG/Craig comparison against its bare solve_ivp call.

Baseline (measured in the same run): ``scipy.integrate.solve_ivp`` on the same right-hand side, from
the same starting state, with the same tolerances and output times as :func:`craig_error` uses.  The
figure: :func:`craig_error` itself (that solve plus Craig's closed-form solution, the angle conversion
and the RMS).  The ratio is the wrapper's overhead; the script exits with status 1 when it exceeds
``--max-ratio``.  Best of ``--repeat`` interleaved runs each.

    .venv/bin/python bench/bench_gyro.py [--reference memo|lagrange] [--amplitude-deg 10] [--frequency-hz 5]
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp  # type: ignore[import-untyped]

from dmhub.science.dynamics.gyro import (
    CaseVibration,
    EtgParameters,
    craig_error,
    equations_of_motion,
    initial_state,
)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--reference", choices=("memo", "lagrange"), default="memo")
    parser.add_argument("--amplitude-deg", type=float, default=10.0)
    parser.add_argument("--frequency-hz", type=float, default=5.0)
    parser.add_argument("--beta-deg", type=float, default=0.0)
    parser.add_argument("--rtol", type=float, default=1e-10)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--max-ratio", type=float, default=1.15)
    args = parser.parse_args()

    params = EtgParameters.table1()
    spin = params.tuning_speed_rad_s()
    vibration = CaseVibration(
        math.radians(args.amplitude_deg), args.frequency_hz, math.radians(args.beta_deg)
    )
    duration_s, interval_s = 2.0, 1e-3

    # One call to learn the tolerance the wrapper picks, so the baseline solves the identical problem.
    probe = craig_error(params, vibration, reference=args.reference, rtol=args.rtol)
    atol = np.array([probe.atol_rad, probe.atol_rad, probe.atol_rad * spin, probe.atol_rad * spin])
    rhs = equations_of_motion(params, vibration, model=args.reference)
    state0 = initial_state(params, vibration, "inertially_fixed").as_array()
    times = np.arange(round(duration_s / interval_s) + 1) * interval_s

    baseline_s, wrapper_s = [], []
    baseline_nfev = 0
    result = probe
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        raw = solve_ivp(
            rhs, (0.0, duration_s), state0, method="DOP853", t_eval=times, rtol=args.rtol, atol=atol
        )
        baseline_s.append(time.perf_counter() - t0)
        baseline_nfev = int(raw.nfev)
        t0 = time.perf_counter()
        result = craig_error(params, vibration, reference=args.reference, rtol=args.rtol)
        wrapper_s.append(time.perf_counter() - t0)

    baseline, figure = min(baseline_s), min(wrapper_s)
    ratio = figure / baseline
    print(
        f"E_s point: reference={args.reference} phi0={args.amplitude_deg:g}° f={args.frequency_hz:g} Hz "
        f"beta={args.beta_deg:g}° N={spin:.3f} rad/s T={duration_s:g} s at {interval_s * 1e3:g} ms, "
        f"rtol={args.rtol:g}"
    )
    print(
        f"  E_s = {result.error_percent:.6g} %   (rhs evaluations: wrapper {result.rhs_evaluations}, "
        f"baseline {baseline_nfev})"
    )
    print(
        f"  baseline solve_ivp : {baseline * 1e3:9.1f} ms  "
        f"({baseline / baseline_nfev * 1e6:.2f} µs per evaluation)"
    )
    print(f"  craig_error        : {figure * 1e3:9.1f} ms")
    print(f"  ratio              : {ratio:9.3f}  (target <= {args.max_ratio:g})")
    if result.rhs_evaluations != baseline_nfev:
        print("  FAIL: the baseline did not solve the same problem (different evaluation counts)")
        return 1
    if ratio > args.max_ratio:
        print("  FAIL: wrapper overhead above target")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
