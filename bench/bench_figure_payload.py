"""Benchmark: size of the figure JSON the browser receives (issue 10, server half).

Workload: a waterfall of 80 speeds × 4096 frequency bins (300–6000 rpm, fs = 3000 Hz … any grid of
4096 bins), PSD in dB with order lines 1N, 2N, 3N, cage, BPFO, BPFI — the figure the waterfall view
draws. It is built with :func:`dmhub.figures.waterfall_figure` at its defaults (per-bucket maxima to at
most 1024 frequency columns, dB to 0.01 dB), converted with :func:`dmhub.figures.to_json_dict` and
serialised with ``json.dumps(..., allow_nan=False)`` — the bytes an API ``…/figure`` endpoint sends.

Target: that payload ≤ 2 MB (2 000 000 bytes). Exit status 1 when missed.

Also printed, for reference, measured in the same run: the same figure without decimation
(``max_bins=4096``, the baseline), and the payloads of a 6-channel spectrum of 32 769 bins and a
6 × 240 000-sample time-series preview. The browser-render half of the issue's bench (time to plotly's
``afterplot`` against a local JSON file) belongs to the frontend and is not measured here.

Run: ``.venv/bin/python bench/bench_figure_payload.py``
"""

from __future__ import annotations

import json
import math
import sys
import time

import numpy as np

from dmhub.figures import spectrum_figure_from_arrays, timeseries_figure, to_json_dict, waterfall_figure
from dmhub.science.timefreq import RPM_PER_RAD_S, WaterfallResult

TARGET_BYTES = 2_000_000
N_SPEEDS = 80
N_BINS = 4096
FS = 3000.0
ORDERS = {"1N": 1.0, "2N": 2.0, "3N": 3.0, "cage": 0.42, "BPFO": 5.04, "BPFI": 6.96}


def make_waterfall() -> WaterfallResult:
    rng = np.random.default_rng(2024)
    df = FS / 2 / N_BINS
    freq = np.arange(N_BINS) * df
    speed = np.linspace(300.0, 6000.0, N_SPEEDS) / RPM_PER_RAD_S
    psd = 1e-8 * (1.0 + rng.random((N_SPEEDS, N_BINS)))
    for i, omega in enumerate(speed):
        for h, level in ((1.0, 1e-6), (2.0, 2e-7), (3.0, 5e-8), (5.04, 1e-8)):
            k = round(h * omega / (2 * math.pi) / df)
            if k < N_BINS:
                psd[i, k] += level * omega**2
    psd[:, round(420.0 / df)] += 1e-5  # a speed-independent structural resonance
    return WaterfallResult(
        speed_rad_s=speed,
        freq_hz=freq,
        psd=psd,
        n_segments=np.full(N_SPEEDS, 20, dtype=np.int64),
        source_index=np.arange(N_SPEEDS, dtype=np.int64),
        method="constant-speed runs",
        speed_bin_edges_rad_s=None,
        speed_source="given",
        n_segments_unused=0,
        df_hz=df,
        fs_hz=FS,
        window="hanning",
        periodic=False,
        segment_samples=2 * N_BINS,
        nfft=2 * N_BINS,
        overlap=0.5,
        average="mean",
        unit="N",
    )


def payload(fig: object) -> tuple[int, float]:
    start = time.perf_counter()
    text = json.dumps(to_json_dict(fig), allow_nan=False)  # type: ignore[arg-type]
    return len(text.encode("utf-8")), time.perf_counter() - start


def main() -> int:
    wf = make_waterfall()
    start = time.perf_counter()
    fig = waterfall_figure(wf, channel_name="Fx", orders=ORDERS)
    build_s = time.perf_counter() - start
    size, ser_s = payload(fig)
    heat = fig.data[0]
    columns = len(heat.x)

    full = waterfall_figure(wf, channel_name="Fx", orders=ORDERS, max_bins=N_BINS)
    full_size, _ = payload(full)

    rng = np.random.default_rng(7)
    n_freq = 32_769
    spectrum = spectrum_figure_from_arrays(
        np.arange(n_freq) * (FS / 2 / (n_freq - 1)),
        rng.lognormal(-18.0, 1.0, (6, n_freq)),
        quantity="psd",
        unit="N",
        channel_names=["Fx", "Fy", "Fz", "Mx", "My", "Mz"],
    )
    spectrum_size, _ = payload(spectrum)
    series = timeseries_figure(
        rng.standard_normal((6, 240_000)),
        FS,
        units=["N", "N", "N", "N m", "N m", "N m"],
        channel_names=["Fx", "Fy", "Fz", "Mx", "My", "Mz"],
    )
    series_size, _ = payload(series)

    print(f"waterfall {N_SPEEDS} speeds x {N_BINS} bins, {len(ORDERS)} order lines")
    print(
        f"  default figure: {columns} frequency columns, build {build_s * 1e3:.0f} ms, serialise {ser_s * 1e3:.0f} ms"
    )
    print(f"  payload: {size:,} bytes ({size / 1e6:.3f} MB), target <= {TARGET_BYTES:,} bytes")
    print(f"  ratio payload / target: {size / TARGET_BYTES:.3f}")
    print(
        f"  baseline without decimation (max_bins={N_BINS}): {full_size:,} bytes ({full_size / 1e6:.3f} MB)"
    )
    print(f"  ratio payload / undecimated: {size / full_size:.3f}")
    print(f"spectrum 6 channels x {n_freq} bins (2000 points each): {spectrum_size:,} bytes")
    print(f"time series 6 x 240000 samples (4000 points each): {series_size:,} bytes")
    if size > TARGET_BYTES:
        print("FAIL: waterfall payload above 2 MB")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
