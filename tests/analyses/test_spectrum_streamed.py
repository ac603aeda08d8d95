"""A large recording's spectrum streamed from its mapped chunks (issue #18 item 4): the PSD and phase of
the streamed job equal those of the one-shot path (a whole-array read; forced here by asking for the
cross-spectral matrix, which needs the array) to 1e-12, and the streamed path was the one taken."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from dmhub.analyses import streamed
from tests.analyses.conftest import World, add_recording, analyse, result_of

NAMES = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
UNITS = ["N", "N", "N", "N m", "N m", "N m"]


@pytest.fixture(scope="module")
def large(world: World) -> str:
    fs, n = 3000.0, 420_000  # 6 × 420 000 float64 = 20 MB: 7 chunks of 65 536 samples
    t = np.arange(n) / fs
    rng = np.random.default_rng(5)
    data = 0.2 * rng.standard_normal((6, n)) + 1.5  # an offset, so the mean removal matters
    data[0] += np.sin(2 * np.pi * 50.0 * t)
    data[5] += 0.3 * np.sin(2 * np.pi * 120.0 * t + 0.4)
    _, rec_id = add_recording(
        world,
        equipment_id=world.campaign.equipment_id,
        run_name="streamed 140 s",
        data=data,
        names=NAMES,
        units=UNITS,
        fs_hz=fs,
        condition={"speed_rpm": 3000},
    )
    return str(rec_id)


def test_the_streamed_spectrum_equals_the_one_shot_spectrum(
    world: World, large: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    taken: list[int] = []
    original = streamed._streamed

    def spy(mapped: Any, *args: Any, **kwargs: Any) -> Any:
        taken.append(len(mapped))
        return original(mapped, *args, **kwargs)

    monkeypatch.setattr(streamed, "_streamed", spy)
    params = {"recording_id": large, "segment_s": 1.0, "phase": True}
    fast = analyse(world, "spectrum", params)
    assert taken and taken[0] > 1  # mapped chunk by chunk
    taken.clear()
    whole = analyse(world, "spectrum", {**params, "cross_spectra": True})
    assert not taken  # the cross-spectral matrix needs the whole array: not streamed
    a, b = result_of(world, fast["id"]).table("spectrum"), result_of(world, whole["id"]).table("spectrum")
    for name in ("psd", "narrowband_rms", "amplitude"):
        np.testing.assert_allclose(a.array(name).data, b.array(name).data, rtol=1e-12, atol=0)
    phase_a, phase_b = a.array("phase_rad").data, b.array("phase_rad").data
    strong = b.array("psd").data > 1e-9 * b.array("psd").data.max(axis=-1, keepdims=True)
    np.testing.assert_allclose(phase_a[strong], phase_b[strong], atol=1e-9)
