"""Benchmark: harmonic-model identification (App. V) from a 40-speed waterfall.

Times ``fit_harmonic_model`` on the six components of a TYPE-M-like synthetic campaign (500–4000 rpm,
40 constant speeds, 8 s at 3 kHz each, Welch PSDs with 2 s Hanning segments) against, in the same run,

1. the ``numpy.linalg.lstsq`` calls the fit makes (recorded during a fit and replayed alone), and
2. all the library calls the fit cannot avoid: the ``scipy.ndimage.median_filter`` noise floor, one
   ``scipy.signal.find_peaks`` per run and component, and the recorded lstsq calls.

Prints the figures and ratios; exits 1 when the fit costs more than TARGET_RATIO × the library calls
(the Python around them — clustering, band powers, bookkeeping — must stay small).
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from scipy import ndimage, signal

from dmhub.science.dynamics import wheel
from dmhub.science.synth import synth_wheel_campaign, type_m_like_spec
from dmhub.science.units import RAD_S_PER_RPM

TARGET_RATIO = 4.0
REPEATS = 7
FS = 3000.0
SEGMENT = 6000


def best_of(fn: Callable[[], Any], repeats: int = REPEATS) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> int:
    spec = type_m_like_spec()
    speeds = np.linspace(500.0, 4000.0, 40) * RAD_S_PER_RPM
    t0 = time.perf_counter()
    runs = synth_wheel_campaign(spec, speeds, fs_hz=FS, duration_s=8.0, seed=1)
    data = np.stack([run.data for run in runs])
    freq, psd = signal.welch(data, fs=FS, nperseg=SEGMENT, window="hann", detrend=False, axis=-1)
    df = FS / SEGMENT
    elapsed = time.perf_counter() - t0
    print(f"setup: 40 runs × 6 components × {data.shape[-1]} samples, PSD {psd.shape} in {elapsed:.2f} s")
    modes = [mode.freq_hz for mode in spec.structural_modes]

    def fit_all() -> list[wheel.HarmonicFitResult]:
        return [
            wheel.fit_harmonic_model(
                speeds,
                freq,
                psd[:, row, :],
                df_hz=df,
                component=name,
                unit=wheel.COMPONENT_UNITS[name],
                mode_freq_hz=modes,
                mode_tolerance=0.15,
            )
            for row, name in enumerate(wheel.COMPONENTS)
        ]

    # record the lstsq calls of one fit
    recorded: list[tuple[np.ndarray, np.ndarray]] = []
    original = np.linalg.lstsq

    def recording(a: np.ndarray, b: np.ndarray, rcond: Any = None) -> Any:
        recorded.append((a.copy(), b.copy()))
        return original(a, b, rcond=rcond)

    np.linalg.lstsq = recording  # type: ignore[assignment]
    try:
        results = fit_all()
    finally:
        np.linalg.lstsq = original  # type: ignore[assignment]
    n_lines = sum(r.table.h.size for r in results)
    print(f"identified {n_lines} harmonics over 6 components with {len(recorded)} lstsq calls")
    for r in results:
        print(f"  {r.component}: h = {np.array2string(r.table.h, precision=3)}")

    def lstsq_only() -> None:
        for a, b in recorded:
            np.linalg.lstsq(a, b, rcond=None)

    hw, fw = 3, 25

    def library_calls() -> None:
        for row in range(6):
            spectra = psd[:, row, :]
            floor = ndimage.median_filter(spectra, size=(1, 2 * fw + 1), mode="nearest")
            for k in range(speeds.size):
                signal.find_peaks(spectra[k], height=10.0 * floor[k], distance=2 * hw + 1)
        lstsq_only()

    t_fit = best_of(fit_all)
    t_lstsq = best_of(lstsq_only)
    t_lib = best_of(library_calls)
    samples = [best_of(fit_all, 1) for _ in range(3)]
    median = statistics.median(samples)
    print(
        f"fit_harmonic_model, 6 components × 40 speeds: {t_fit * 1e3:.2f} ms (3 more: {median * 1e3:.2f} ms)"
    )
    print(
        f"  its lstsq calls alone:              {t_lstsq * 1e3:8.3f} ms  fit/lstsq   = {t_fit / t_lstsq:7.1f}"
    )
    print(f"  median_filter + find_peaks + lstsq: {t_lib * 1e3:8.2f} ms  fit/library = {t_fit / t_lib:7.2f}")
    if t_fit / t_lib > TARGET_RATIO:
        print(f"FAIL: fit costs {t_fit / t_lib:.2f}× its library calls (target ≤ {TARGET_RATIO})")
        return 1
    print(f"OK: fit within {TARGET_RATIO}× its unavoidable library calls")
    return 0


if __name__ == "__main__":
    sys.exit(main())
