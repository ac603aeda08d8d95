"""The working-memory estimates of the dynamics job kinds against what a real computation allocates
(tracemalloc's peak): the ``wheel_fit`` result builder on a synthetic waterfall of a 1N line, and the
estimates' arithmetic for ``gyro_validity`` and ``dynamics_evaluate`` (issue #15)."""

from __future__ import annotations

import math
import tracemalloc
import uuid

import numpy as np
import pytest

from dmhub.dynamics.kinds import Waterfall, wheel_fit_result
from dmhub.dynamics.kinds.evaluate import evaluate_working_bytes
from dmhub.dynamics.kinds.gyro_validity import GYRO_BYTES_PER_SAMPLE, gyro_validity_working_bytes
from dmhub.dynamics.kinds.wheel_fit import FIT_MATRICES, fit_working_bytes, wheel_fit_working_bytes
from dmhub.dynamics.schemas import GyroValidityParams, WheelFitParams

#: The estimate may exceed the measured peak by at most this factor (it must never be below it).
FACTOR = 4.0


def _waterfall(n_components: int, n_speeds: int, n_freq: int) -> Waterfall:
    """A 1N line A = U·Ω² (U = 2e-6 kg m) over a flat floor in every component, at ``n_speeds`` speeds."""
    df = 0.25
    freq = np.arange(n_freq, dtype=np.float64) * df
    speeds = np.linspace(100.0, 600.0, n_speeds)
    psd = np.full((n_components, speeds.size, freq.size), 1e-10)
    for k, speed in enumerate(speeds):
        psd[:, k, round(speed / (2 * math.pi) / df)] += (2e-6 * speed**2) ** 2 / 2 / df
    names = tuple(f"F{c}" for c in "xyz"[:n_components])
    return Waterfall(speeds, freq, psd, df, names, ("N",) * n_components, {"kind": "test"})


@pytest.mark.parametrize(("n_components", "n_speeds", "n_freq"), [(1, 8, 4001), (3, 16, 8001)])
def test_a_wheel_fit_peaks_within_its_estimate(n_components: int, n_speeds: int, n_freq: int) -> None:
    wf = _waterfall(n_components, n_speeds, n_freq)
    params = WheelFitParams(run_ids=[uuid.uuid4(), uuid.uuid4()], components=list(wf.components))

    def fit() -> None:
        wheel_fit_result(
            wf, params, equipment_id=uuid.uuid4(), equipment_name="w", progress=lambda f, m: None
        )

    fit()  # once before measuring: the first call imports scipy.optimize (tens of MB of module objects)
    tracemalloc.start()
    try:
        fit()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # the waterfall was in memory before the fit: what the job adds to it is the fit's
    estimate = fit_working_bytes(n_speeds=n_speeds, n_freq=n_freq)
    assert estimate == FIT_MATRICES * 8 * n_speeds * n_freq
    assert peak <= estimate <= FACTOR * peak, (peak, estimate)


def test_the_wheel_fit_estimate_counts_the_waterfall_read_and_the_runs() -> None:
    grid = 8 * 10 * 1001
    fit = FIT_MATRICES * grid
    assert wheel_fit_working_bytes(n_read=6, n_components=2, n_speeds=10, n_freq=1001) == 14 * grid + fit
    assert (
        wheel_fit_working_bytes(n_read=2, n_components=2, n_speeds=10, n_freq=1001, run_samples=10**6)
        == 6 * grid + fit + 3 * 8 * 2 * 10**6
    )


def test_the_gyro_estimate_is_one_simulation_and_the_map() -> None:
    p = GyroValidityParams(
        amplitudes_deg=[0.5, 1.0],
        frequencies_hz=[10.0, 20.0, 30.0],
        axis_angles_deg=[0.0, 90.0],
        duration_s=2.0,
        sample_interval_s=1e-3,
    )
    assert gyro_validity_working_bytes(p) == GYRO_BYTES_PER_SAMPLE * 2001 + 8 * 4 * 12


def test_the_evaluate_estimate_keeps_every_axis_twice() -> None:
    assert evaluate_working_bytes(n_axes=3, n_samples=1000, n_bins=0) == 8 * 1000 * (6 + 1 + 6)
    assert evaluate_working_bytes(n_axes=1, n_samples=0, n_bins=500) == 8 * 500 * (2 + 1 + 4)
