"""Benchmark: the system-analysis exports of one continuous model with its 6×6 cross-spectral matrix.

Workload: six PSD axes of 1025 bins and their cross-spectral matrix (6 × 6 × 1025, from
:func:`dmhub.science.cross_spectra.cross_spectral_matrix` of a seeded 6-channel record), as an exported
document (the derived blocks: units, phases, conditions). Timed, interleaved over ``REPEATS`` rounds: the
JSON bytes (the baseline, measured in the same run), the one-file CSV, the NASTRAN bulk data, MAT and
HDF5 — each printed as median and spread (min–max) in ms and as a ratio to the JSON median.

Target: the NASTRAN bulk data within 10× the JSON (it writes every number of the matrix through the
8-character formatter). Exit status 1 when missed.

Run: ``PYTHONPATH=backend .venv/bin/python bench/bench_exports.py``
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from typing import Any

import numpy as np

from dmhub.disturbance_models import document, document_fields, export_csv, export_hdf5, export_mat, nastran
from dmhub.disturbance_models.system_blocks import conditions_block, phases_block, representation_units
from dmhub.science.cross_spectra import cross_spectral_matrix
from dmhub.science.representations import ContinuousSpectrum

REPEATS = 5
TARGET_RATIO = 10.0
AXES = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
UNITS = ("N", "N", "N", "N m", "N m", "N m")


def make_document() -> dict[str, Any]:
    rng = np.random.default_rng(11)
    n = 2048 * 16
    common = rng.standard_normal(n + 8)
    x = np.stack([(k + 1) * common[8 - k : 8 - k + n] + 0.3 * rng.standard_normal(n) for k in range(6)])
    matrix = cross_spectral_matrix(x, 2048.0, channels=AXES, units=UNITS, segment_samples=2048)
    reps = [
        ContinuousSpectrum(
            axis=a,
            unit=u,
            form="psd",
            freq_hz=tuple(float(f) for f in matrix.freq_hz),
            values=tuple(float(v) for v in matrix.psd[i]),
        ).to_dict()
        for i, (a, u) in enumerate(zip(AXES, UNITS, strict=True))
    ]
    cross = matrix.to_dict()
    doc: dict[str, Any] = {
        "schema": "dmhub.disturbance-model/1",
        "schema_url": "/api/v1/schemas/disturbance-model-1.json",
        "model": {"id": "bench", "name": "bench", "item": "disturbance_vibration", "equipment": {}},
        "version": {"number": 1},
        "conditions": conditions_block({"speed_min_rpm": 1000.0, "speed_max_rpm": 3000.0}),
        "representations": reps,
        "units": {
            "representations": [representation_units(r) for r in reps],
            "cross_spectra": document_fields.cross_spectra_units(cross),
        },
        "variation": None,
        "cross_spectra": cross,
        "provenance": {"method": "spectrum"},
        "content_sha256": "0" * 64,
    }
    doc["phases"] = phases_block(doc)
    doc["model"]["equipment"] = {
        "interface_frame": {"units": {}},
        "mass_properties": None,
        "mass_properties_missing": "bench",
    }
    return doc


def main() -> int:
    doc = make_document()
    tasks = {
        "json": lambda: document.document_bytes(doc),
        "csv (one file)": lambda: export_csv.table_csv(doc),
        "bdf": lambda: nastran.bdf_text(doc, grid_id=1, first_id=1000, speed_rad_s=None),
        "mat": lambda: export_mat.mat_bytes(doc),
        "h5": lambda: export_hdf5.h5_bytes(doc),
    }
    times: dict[str, list[float]] = {name: [] for name in tasks}
    for _ in range(REPEATS):  # interleaved: each round runs every task once
        for name, task in tasks.items():
            t0 = time.perf_counter()
            task()
            times[name].append(time.perf_counter() - t0)
    load = os.getloadavg()
    base = statistics.median(times["json"])
    print(f"load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; {REPEATS} interleaved rounds")
    for name, values in times.items():
        med = statistics.median(values)
        print(
            f"{name:16s} median {med * 1e3:8.1f} ms  spread {min(values) * 1e3:8.1f}–{max(values) * 1e3:8.1f} ms"
            f"  ratio to json {med / base:6.2f}"
        )
    ratio = statistics.median(times["bdf"]) / base
    ok = ratio <= TARGET_RATIO
    print(f"target: bdf ≤ {TARGET_RATIO:g}× json: {'met' if ok else 'MISSED'} ({ratio:.2f}×)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
