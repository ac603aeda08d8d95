"""Benchmark: dmhub.science.spectra.psd_welch against a bare scipy.signal.welch loop.

Targets (issue 5): for 6 channels × 240 000 float64 samples,
  * time of psd_welch (all channels in one call) <= 1.15 × a loop of one scipy.signal.welch call per
    channel over the same arrays, with the same window and segment grid (best of several repeats,
    both measured in this run);
  * peak memory allocated during psd_welch (tracemalloc) < 2 × the input size.
Configurations: Hanning, 8192-sample segments, 50 % overlap (the paddle-drive analysis of §10.4.3.3);
and flattop, 4096-sample segments, 75 % overlap, Nfft = 8192 (zero padding).

Prints the figures and ratios; exits 1 if a target is missed. Runs in well under 60 s.

    .venv/bin/python bench/bench_psd.py
"""

from __future__ import annotations

import sys
import time
import tracemalloc
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.signal as sp_signal

from dmhub.science.spectra import psd_welch
from dmhub.science.windows import get_window

N_CHANNELS = 6
N_SAMPLES = 240_000
FS_HZ = 3000.0
REPEATS = 7
TIME_RATIO_TARGET = 1.15
MEMORY_RATIO_TARGET = 2.0


@dataclass(frozen=True)
class Config:
    label: str
    window: str
    segment: int
    overlap: float
    nfft: int


CONFIGS = (
    Config("hanning, 8192 samples, 50 % overlap", "hanning", 8192, 0.5, 8192),
    Config("flattop, 4096 samples, 75 % overlap, nfft 8192", "flattop", 4096, 0.75, 8192),
)


def best_time(function: Callable[[], object], repeats: int = REPEATS) -> float:
    function()  # warm-up (FFT plans, caches)
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def peak_bytes(function: Callable[[], object]) -> int:
    tracemalloc.start()
    tracemalloc.reset_peak()
    try:
        function()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return peak


def main() -> int:
    started = time.perf_counter()
    x = np.random.default_rng(2026).standard_normal((N_CHANNELS, N_SAMPLES))
    input_bytes = x.nbytes
    failures: list[str] = []
    print(f"input: {N_CHANNELS} channels x {N_SAMPLES} samples float64 = {input_bytes / 2**20:.1f} MiB")
    for config in CONFIGS:
        noverlap = int(config.overlap * config.segment)
        win = get_window(config.window, config.segment)

        def ours(config: Config = config) -> object:
            return psd_welch(
                x,
                FS_HZ,
                segment_samples=config.segment,
                overlap=config.overlap,
                nfft=config.nfft,
                window=config.window,
            )

        def scipy_loop(config: Config = config, win: np.ndarray = win, noverlap: int = noverlap) -> object:
            return [
                sp_signal.welch(
                    x[channel],
                    FS_HZ,
                    window=win,
                    nperseg=config.segment,
                    noverlap=noverlap,
                    nfft=config.nfft,
                    detrend=False,
                    scaling="density",
                )[1]
                for channel in range(N_CHANNELS)
            ]

        def scipy_2d(config: Config = config, win: np.ndarray = win, noverlap: int = noverlap) -> object:
            return sp_signal.welch(
                x,
                FS_HZ,
                window=win,
                nperseg=config.segment,
                noverlap=noverlap,
                nfft=config.nfft,
                detrend=False,
                scaling="density",
                axis=-1,
            )[1]

        reference = np.stack(scipy_loop())
        result = psd_welch(
            x,
            FS_HZ,
            segment_samples=config.segment,
            overlap=config.overlap,
            nfft=config.nfft,
            window=config.window,
        ).psd
        max_rel = float(np.max(np.abs(result / reference - 1)))
        t_ours = best_time(ours)
        t_scipy = best_time(scipy_loop)
        t_scipy_2d = best_time(scipy_2d, repeats=3)
        m_ours = peak_bytes(ours)
        m_scipy = peak_bytes(scipy_loop)
        time_ratio = t_ours / t_scipy
        memory_ratio = m_ours / input_bytes
        print(f"\n[{config.label}]  max relative difference to scipy: {max_rel:.1e}")
        print(f"  scipy.signal.welch loop : {t_scipy * 1e3:8.1f} ms   peak {m_scipy / 2**20:6.1f} MiB")
        print(f"  (scipy welch, axis=-1   : {t_scipy_2d * 1e3:8.1f} ms, for information)")
        print(f"  psd_welch (vectorised)  : {t_ours * 1e3:8.1f} ms   peak {m_ours / 2**20:6.1f} MiB")
        print(f"  time ratio   {time_ratio:5.2f}  (target <= {TIME_RATIO_TARGET})")
        print(f"  memory ratio {memory_ratio:5.2f}  x input (target < {MEMORY_RATIO_TARGET})")
        if max_rel > 1e-12:
            failures.append(f"{config.label}: result differs from scipy by {max_rel:.1e}")
        if time_ratio > TIME_RATIO_TARGET:
            failures.append(f"{config.label}: time ratio {time_ratio:.2f} > {TIME_RATIO_TARGET}")
        if memory_ratio >= MEMORY_RATIO_TARGET:
            failures.append(f"{config.label}: memory ratio {memory_ratio:.2f} >= {MEMORY_RATIO_TARGET}")
    print(f"\ntotal bench time {time.perf_counter() - started:.1f} s")
    for failure in failures:
        print(f"FAIL: {failure}")
    if not failures:
        print("all targets met")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
