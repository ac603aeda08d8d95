"""Benchmark: waterfall of constant-speed runs against a bare scipy.signal.welch loop.

Workload (issue 5): 80 runs × 6 channels × 240 000 samples (fs = 3000 Hz, 80 s per run), Hanning
(the manual's symmetric form), 8192-sample segments, 50 % overlap.

The runs are generated once, before any timing, as float64 arrays (so neither side converts dtype):
input size = 80 × 6 × 240 000 × 8 B = 921.6 MB. Each run is white noise plus a 1N line at the run's speed.

Targets, measured in the same process:

* time of ``waterfall_from_runs`` ≤ 1.15 × time of the baseline loop — one
  ``scipy.signal.welch(x[channel], fs, window=<same window>, nperseg=8192, noverlap=4096, detrend=False,
  scaling="density")`` call per run per channel. Both are timed ``REPEATS`` times, interleaved, and the
  best time of each is compared (the machine is shared).
* peak memory traced by ``tracemalloc`` during one ``waterfall_from_runs`` call < 2 × the input size.

The script also checks that the waterfall rows equal the baseline spectra (relative error ≤ 1e-10).
Exit status 1 when a target is missed.

Run: ``.venv/bin/python bench/bench_waterfall.py``
"""

from __future__ import annotations

import math
import sys
import time
import tracemalloc

import numpy as np
import scipy.signal

from dmhub.science.timefreq import RPM_PER_RAD_S, waterfall_from_runs
from dmhub.science.windows import get_window

FS = 3000.0
N_RUNS = 80
N_CHANNELS = 6
N_SAMPLES = 240_000
SEGMENT = 8192
OVERLAP = 0.5
REPEATS = 2
TIME_TARGET = 1.15
MEMORY_TARGET = 2.0


def make_runs() -> list[tuple[float, np.ndarray]]:
    rng = np.random.default_rng(2024)
    t = np.arange(N_SAMPLES) / FS
    speeds_rpm = rng.permutation(np.linspace(300.0, 6000.0, N_RUNS))
    runs = []
    for speed_rpm in speeds_rpm:
        omega = speed_rpm / RPM_PER_RAD_S
        x = rng.standard_normal((N_CHANNELS, N_SAMPLES))
        x[:2] += 1e-6 * omega**2 * np.sin(omega * t)
        runs.append((float(omega), x))
    return runs


def baseline(runs: list[tuple[float, np.ndarray]], window: np.ndarray) -> list[np.ndarray]:
    out = []
    for _, x in runs:
        rows = []
        for channel in range(x.shape[0]):
            _, pxx = scipy.signal.welch(
                x[channel],
                FS,
                window=window,
                nperseg=SEGMENT,
                noverlap=int(OVERLAP * SEGMENT),
                detrend=False,
                scaling="density",
            )
            rows.append(pxx)
        out.append(np.stack(rows))
    return out


def waterfall(runs: list[tuple[float, np.ndarray]]):  # type: ignore[no-untyped-def]
    return waterfall_from_runs(runs, FS, segment_samples=SEGMENT, overlap=OVERLAP, window="hanning")


def main() -> int:
    t0 = time.perf_counter()
    runs = make_runs()
    input_bytes = sum(x.nbytes for _, x in runs)
    print(
        f"input: {N_RUNS} runs × {N_CHANNELS} channels × {N_SAMPLES} samples, float64, "
        f"{input_bytes / 1e6:.1f} MB (generated in {time.perf_counter() - t0:.1f} s)"
    )
    window = get_window("hanning", SEGMENT)

    base_times, wf_times = [], []
    reference = result = None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        reference = baseline(runs, window)
        base_times.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        result = waterfall(runs)
        wf_times.append(time.perf_counter() - t0)
    assert reference is not None and result is not None

    tracemalloc.start()
    tracemalloc.reset_peak()
    waterfall(runs)
    _, peak_bytes = tracemalloc.get_traced_memory()
    tracemalloc.stop()

    worst = 0.0
    for row, index in enumerate(result.source_index):
        ref = reference[int(index)]
        worst = max(worst, float(np.max(np.abs(result.psd[:, row, :] - ref) / np.abs(ref))))

    best_base, best_wf = min(base_times), min(wf_times)
    time_ratio = best_wf / best_base
    memory_ratio = peak_bytes / input_bytes
    print(
        f"baseline scipy.signal.welch loop ({N_RUNS * N_CHANNELS} calls): "
        + ", ".join(f"{t:.2f} s" for t in base_times)
    )
    print(
        f"waterfall_from_runs ({N_RUNS} psd_welch calls):           "
        + ", ".join(f"{t:.2f} s" for t in wf_times)
    )
    print(f"time ratio (best / best): {time_ratio:.3f}  (target <= {TIME_TARGET})")
    print(
        f"peak traced memory of the waterfall: {peak_bytes / 1e6:.1f} MB = {memory_ratio:.3f} × input "
        f"(target < {MEMORY_TARGET})"
    )
    print(f"max relative difference waterfall vs baseline: {worst:.2e}  (target <= 1e-10)")
    print(f"rows sorted by speed: {result.speed_rpm[0]:.0f} … {result.speed_rpm[-1]:.0f} rpm")

    failed = []
    if not time_ratio <= TIME_TARGET:
        failed.append(f"time ratio {time_ratio:.3f} > {TIME_TARGET}")
    if not memory_ratio < MEMORY_TARGET:
        failed.append(f"memory ratio {memory_ratio:.3f} >= {MEMORY_TARGET}")
    if not (math.isfinite(worst) and worst <= 1e-10):
        failed.append(f"waterfall differs from scipy.signal.welch by {worst:.2e}")
    if failed:
        print("FAILED: " + "; ".join(failed))
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
