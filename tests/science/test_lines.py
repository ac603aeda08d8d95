"""Line extraction, amplitude, refinement and labelling (dmhub.science.lines)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.science.lines import (
    MAIN_LOBE_HALF_WIDTH_BINS,
    BearingFrequencies,
    ReferenceFrequency,
    bearing_frequencies,
    bearing_references,
    extract_lines,
    extract_lines_from_arrays,
    harmonic_series,
    label_lines,
    sum_difference_references,
)
from dmhub.science.spectra import psd_welch

# A wheel bearing of the size used in small reaction wheels: 9/32" balls on a 39 mm pitch circle, 15°.
BALL_M = 7.144e-3
PITCH_M = 39.0e-3
ALPHA_RAD = math.radians(15.0)
N_BALLS = 14


def _bearing(shaft_hz: float, rotating: str = "inner") -> BearingFrequencies:
    return bearing_frequencies(
        shaft_hz,
        ball_diameter_m=BALL_M,
        pitch_diameter_m=PITCH_M,
        contact_angle_rad=ALPHA_RAD,
        n_balls=N_BALLS,
        rotating=rotating,  # type: ignore[arg-type]
    )


# ------------------------------------------------------------------------------------ bearing frequencies


def test_bearing_frequencies_closed_forms_inner_ring_rotating() -> None:
    n = 50.0
    b = _bearing(n)
    gamma = BALL_M * math.cos(ALPHA_RAD) / PITCH_M
    assert b.gamma == pytest.approx(gamma, rel=1e-15)
    assert b.cage_hz == pytest.approx((1 - gamma) / 2 * n, rel=1e-14)  # eq. 10.1.2-1
    # eq. 10.1.2-2 as the seed writes it: S_b = (1/γ - γ)·(n/2)·cos α × 2
    seed_ball_defect = (1 / gamma - gamma) * n / 2 * math.cos(ALPHA_RAD) * 2
    assert b.ball_defect_hz == pytest.approx(seed_ball_defect, rel=1e-13)
    assert b.ball_spin_hz == pytest.approx(PITCH_M / (2 * BALL_M) * (1 - gamma**2) * n, rel=1e-14)
    assert b.outer_race_hz == pytest.approx(N_BALLS * b.cage_hz, rel=1e-14)
    assert b.inner_race_hz == pytest.approx(N_BALLS * (n - b.cage_hz), rel=1e-14)
    # hand values for this geometry: γ = 0.176938, FTF = 20.5766 Hz, BPFO = 288.072 Hz, BPFI = 411.928 Hz
    assert b.cage_hz == pytest.approx(20.57656, abs=1e-4)
    assert b.outer_race_hz == pytest.approx(288.0718, abs=1e-3)
    assert b.inner_race_hz == pytest.approx(411.9282, abs=1e-3)


def test_bearing_frequencies_outer_ring_rotating() -> None:
    n = 40.0
    b = _bearing(n, rotating="outer")
    gamma = b.gamma
    assert b.cage_hz == pytest.approx((1 + gamma) / 2 * n, rel=1e-14)
    assert b.outer_race_hz == pytest.approx(N_BALLS * (n - b.cage_hz), rel=1e-14)
    assert b.inner_race_hz == pytest.approx(N_BALLS * b.cage_hz, rel=1e-14)
    assert b.ball_spin_hz == pytest.approx(_bearing(n).ball_spin_hz, rel=1e-14)


@settings(max_examples=50, deadline=None)
@given(
    shaft_hz=st.floats(0.1, 200.0),
    ratio=st.floats(0.05, 0.4),
    alpha=st.floats(0.0, 1.2),
    z=st.integers(3, 40),
    rotating=st.sampled_from(["inner", "outer"]),
)
def test_bearing_identities(shaft_hz: float, ratio: float, alpha: float, z: int, rotating: str) -> None:
    b = bearing_frequencies(
        shaft_hz,
        ball_diameter_m=ratio * 0.05,
        pitch_diameter_m=0.05,
        contact_angle_rad=alpha,
        n_balls=z,
        rotating=rotating,  # type: ignore[arg-type]
    )
    # the balls pass the two races together Z times per relative revolution
    assert b.outer_race_hz + b.inner_race_hz == pytest.approx(z * shaft_hz, rel=1e-12)
    assert b.ball_defect_hz == pytest.approx(2 * b.ball_spin_hz, rel=1e-15)
    orders = b.orders()
    assert orders["BPFO"] * shaft_hz == pytest.approx(b.outer_race_hz, rel=1e-12)
    assert 0 < b.cage_hz < shaft_hz


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"ball_diameter_m": 0.05, "pitch_diameter_m": 0.04}, "ball_diameter_m"),
        ({"ball_diameter_m": -1.0}, "ball_diameter_m"),
        ({"pitch_diameter_m": math.nan}, "pitch_diameter_m"),
        ({"contact_angle_rad": math.pi / 2}, "contact_angle_rad"),
        ({"n_balls": 0}, "n_balls"),
        ({"n_balls": 7.5}, "n_balls"),
        ({"rotating": "cage"}, "rotating"),
    ],
)
def test_bearing_frequencies_rejects_bad_geometry(kwargs: dict[str, object], name: str) -> None:
    args: dict[str, object] = {
        "ball_diameter_m": BALL_M,
        "pitch_diameter_m": PITCH_M,
        "contact_angle_rad": ALPHA_RAD,
        "n_balls": N_BALLS,
    }
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        bearing_frequencies(50.0, **args)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="shaft_hz"):
        bearing_frequencies(
            -1.0, ball_diameter_m=BALL_M, pitch_diameter_m=PITCH_M, contact_angle_rad=0.0, n_balls=9
        )


# ------------------------------------------------------------------------------------ reference sets


def test_reference_sets() -> None:
    shaft = harmonic_series(50.0, 4)
    assert [r.label for r in shaft] == ["1N", "2N", "3N", "4N"]
    assert [r.frequency_hz for r in shaft] == [50.0, 100.0, 150.0, 200.0]
    assert [r.order_h for r in shaft] == [1.0, 2.0, 3.0, 4.0]
    drive = harmonic_series(52.5, 3, name="fd", first=2)
    assert [(r.label, r.frequency_hz) for r in drive] == [("2fd", 105.0), ("3fd", 157.5)]
    b = _bearing(50.0)
    refs = bearing_references(b, harmonics=(1, 2))
    labels = [r.label for r in refs]
    assert labels[:5] == ["FTF", "BSF", "2BSF", "BPFO", "BPFI"]
    assert "2·BSF" not in labels  # it is the ball-defect line 2BSF already
    assert "2·BPFO" in labels
    assert refs[3].order_h == pytest.approx(b.outer_race_hz / 50.0)
    combos = sum_difference_references(shaft[:1] + refs[:1])
    assert [(c.label, c.frequency_hz) for c in combos] == [
        ("1N+FTF", pytest.approx(50.0 + b.cage_hz)),
        ("1N-FTF", pytest.approx(50.0 - b.cage_hz)),
    ]
    assert combos[0].order_h == pytest.approx(1.0 + b.cage_hz / 50.0)
    with pytest.raises(ValueError, match="n_harmonics"):
        harmonic_series(50.0, 0)
    with pytest.raises(ValueError, match="base_hz"):
        harmonic_series(0.0, 3)
    with pytest.raises(ValueError, match="harmonics"):
        bearing_references(b, harmonics=(0,))


# ------------------------------------------------------------------------------- single-line accuracy


def _sine_psd(window: str, offset_bins: float, amplitude: float = 1.3, nfft_factor: int = 1):  # type: ignore[no-untyped-def]
    fs, m = 1000.0, 1024
    t = np.arange(8 * m) / fs
    f0 = (100 + offset_bins) * fs / m
    x = amplitude * np.sin(2 * np.pi * f0 * t + 0.3)
    return f0, psd_welch(x, fs, segment_samples=m, nfft=m * nfft_factor, window=window)  # type: ignore[arg-type]


@pytest.mark.parametrize("window", ["hanning", "hamming", "blackman-harris", "flattop"])
@pytest.mark.parametrize("offset_bins", [0.0, 0.2, 0.37, 0.5, 0.81])
def test_single_sine_frequency_and_rms(window: str, offset_bins: float) -> None:
    f0, p = _sine_psd(window, offset_bins)
    ex = extract_lines(p, prominence_db=20.0)
    (line,) = ex.table().lines
    df = p.df_hz
    # centroid over the main lobe recovers a non-bin frequency to a small fraction of a bin
    assert abs(line.frequency_hz - f0) < 0.003 * df
    # band power over the main lobe: A/√2 whatever the window (the peak bin alone would read low)
    assert line.rms == pytest.approx(1.3 / math.sqrt(2), rel=5e-4)
    assert line.amplitude_0p == pytest.approx(1.3, rel=5e-4)
    assert ex.half_width_bins == MAIN_LOBE_HALF_WIDTH_BINS[window]
    assert line.last_bin - line.first_bin == 2 * ex.half_width_bins
    peak_narrowband = math.sqrt(p.psd[line.peak_bin] * df)
    if window == "hanning" and offset_bins == 0.0:
        assert peak_narrowband == pytest.approx(1.3 / math.sqrt(2) / math.sqrt(1.5), rel=1e-3)


@pytest.mark.parametrize("offset_bins", [0.0, 0.25, 0.5])
def test_parabolic_log_refinement_hanning(offset_bins: float) -> None:
    f0, p = _sine_psd("hanning", offset_bins)
    (line,) = extract_lines(p, refine="parabolic-log", prominence_db=20.0).table().lines
    # a parabola through ln|W|² of Hanning's main lobe: a few hundredths of a bin
    assert abs(line.frequency_hz - f0) < 0.02 * p.df_hz


def test_zero_padding_widens_the_main_lobe() -> None:
    f0, p = _sine_psd("hanning", 0.4, nfft_factor=2)
    ex = extract_lines(p, prominence_db=20.0)
    assert ex.half_width_bins == 4
    line = max(ex.table().lines, key=lambda item: item.rms)
    assert line.rms == pytest.approx(1.3 / math.sqrt(2), rel=2e-3)
    assert abs(line.frequency_hz - f0) < 0.01 * (1000.0 / 1024)


def test_subtract_floor_removes_noise_under_the_line() -> None:
    rng = np.random.default_rng(7)
    fs, m = 1000.0, 512
    t = np.arange(200 * m) / fs
    amplitude = 0.1
    x = amplitude * np.sin(2 * np.pi * 123.4 * t) + 0.2 * rng.standard_normal(t.size)
    p = psd_welch(x, fs, segment_samples=m, window="flattop")
    # subtract_floor is on by default since issue #20; the gross band power needs subtract_floor=False
    plain = extract_lines(p, prominence_db=6.0, f_min_hz=120, f_max_hz=127, subtract_floor=False)
    net = extract_lines(p, prominence_db=6.0, f_min_hz=120, f_max_hz=127)
    assert net.subtract_floor and net.floor_estimator == "mean"
    (a,) = plain.table().lines
    (b,) = net.table().lines
    expected = amplitude / math.sqrt(2)
    noise_power = 2 * 0.2**2 / fs * 11 * p.df_hz  # white-noise PSD × 11 bins
    assert a.rms == pytest.approx(math.sqrt(expected**2 + noise_power), rel=0.03)
    assert b.rms == pytest.approx(expected, rel=0.03)
    assert abs(b.rms - expected) < abs(a.rms - expected)


# -------------------------------------------------------------------------------- synthetic wheel data

FS = 3000.0
SPEED_RPM = 3000.0
SHAFT_HZ = SPEED_RPM / 60.0


def _wheel_components() -> dict[str, tuple[float, float]]:
    b = _bearing(SHAFT_HZ)
    return {
        "1N": (SHAFT_HZ, 0.1),
        "2N": (2 * SHAFT_HZ, 0.03),
        "FTF": (b.cage_hz, 0.01),
        "BSF": (b.ball_spin_hz, 0.015),
        "BPFO": (b.outer_race_hz, 0.02),
        "BPFI": (b.inner_race_hz, 0.008),
        "1N+FTF": (SHAFT_HZ + b.cage_hz, 0.005),
    }


def _wheel_record(n_channels_scale: tuple[float, ...] = (1.0, 2.0)) -> np.ndarray:
    rng = np.random.default_rng(20240611)
    t = np.arange(int(40 * FS)) / FS
    x = np.zeros_like(t)
    for f, a in _wheel_components().values():
        x += a * np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi))
    x += 1e-3 * rng.standard_normal(t.size)
    return np.stack([s * x for s in n_channels_scale])


@pytest.mark.parametrize("window", ["hanning", "flattop"])
def test_wheel_lines_are_found_and_labelled(window: str) -> None:
    x = _wheel_record()
    p = psd_welch(x, FS, segment_samples=8192, window=window, unit="N")  # type: ignore[arg-type]
    references = harmonic_series(SHAFT_HZ, 8) + bearing_references(_bearing(SHAFT_HZ))
    lines = label_lines(extract_lines(p), references, tolerance_rel=0.005)
    components = _wheel_components()
    for channel, scale in (((0,), 1.0), ((1,), 2.0)):
        table = lines.table(channel)
        # exactly the injected lines, nothing spurious from the noise
        assert sorted(line.label or "?" for line in table.lines) == sorted(components)
        for label, (f, a) in components.items():
            line = table.by_label(label)
            assert line is not None, label
            assert line.rms == pytest.approx(scale * a / math.sqrt(2), rel=0.01), label
            assert line.amplitude_0p == pytest.approx(scale * a, rel=0.01), label
            assert abs(line.frequency_hz - f) < 0.01 * p.df_hz, label
            assert line.reference_hz == pytest.approx(f, rel=1e-12), label
            assert line.prominence_db > 30.0
    table = lines.table(0)
    assert table.by_label("1N").order_h == 1.0  # type: ignore[union-attr]
    assert table.by_label("2N").order_h == 2.0  # type: ignore[union-attr]
    bpfo = table.by_label("BPFO")
    assert bpfo is not None and bpfo.order_h == pytest.approx(_bearing(SHAFT_HZ).outer_race_hz / SHAFT_HZ)
    assert table.by_label("1N+FTF").order_h == pytest.approx(1 + _bearing(SHAFT_HZ).cage_hz / SHAFT_HZ)  # type: ignore[union-attr]
    assert lines.tolerance_rel == 0.005
    assert lines.references is not None and any(r.label == "1N+FTF" for r in lines.references)
    assert lines.unit == "N"
    assert lines.floor_psd.shape == p.psd.shape


def test_labelling_without_sum_difference_leaves_the_tone_unlabelled() -> None:
    p = psd_welch(_wheel_record((1.0,))[0], FS, segment_samples=8192)
    references = harmonic_series(SHAFT_HZ, 8) + bearing_references(_bearing(SHAFT_HZ))
    lines = label_lines(extract_lines(p), references, tolerance_rel=0.005, sum_difference=False)
    f_sum = _wheel_components()["1N+FTF"][0]
    unlabelled = [line for line in lines.table().lines if line.label is None]
    assert len(unlabelled) == 1 and abs(unlabelled[0].frequency_hz - f_sum) < 0.05


def test_nearest_reference_wins_and_tolerance_is_respected() -> None:
    freq = np.arange(0, 200.0, 0.5)
    psd = np.full(freq.size, 1e-6)
    psd[200] = 1.0  # 100 Hz
    ex = extract_lines_from_arrays(freq, psd, df_hz=0.5, window="hanning", prominence_db=10.0)
    refs = (
        ReferenceFrequency("a", 100.8, None, "harmonic"),
        ReferenceFrequency("b", 100.3, 2.0, "harmonic"),
    )
    labelled = label_lines(ex, refs, tolerance_hz=1.0)
    (line,) = labelled.table().lines
    assert (line.label, line.reference_hz, line.order_h) == ("b", 100.3, 2.0)
    assert label_lines(ex, refs, tolerance_hz=0.2).table().lines[0].label is None
    # default tolerance: one bin
    assert label_lines(ex, refs).tolerance_hz == 0.5


# ------------------------------------------------- drive, pulse-rate and difference-tone labelling


def _lines_record(
    components: dict[str, tuple[float, float]], fs: float, seconds: float, seed: int
) -> np.ndarray:
    """Sines ``a·sin(2πft + φ)`` of ``components`` (label → (f, a)) on a 1e-3 white floor."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(seconds * fs)) / fs
    x = np.zeros_like(t)
    for f, a in components.values():
        x += a * np.sin(2 * np.pi * f * t + rng.uniform(0, 2 * np.pi))
    return x + 1e-3 * rng.standard_normal(t.size)


def _assert_labelled(lines, components: dict[str, tuple[float, float]], df: float) -> None:  # type: ignore[no-untyped-def]
    table = lines.table()
    # exactly the injected lines, each with its own label (nothing spurious, nothing left unlabelled)
    assert sorted(line.label or "?" for line in table.lines) == sorted(components)
    for label, (f, a) in components.items():
        line = table.by_label(label)
        assert line is not None, label
        assert line.reference_hz == pytest.approx(f, rel=1e-12), label
        assert abs(line.frequency_hz - f) < 0.01 * df, label
        assert line.amplitude_0p == pytest.approx(a, rel=0.01), label


def test_cryocooler_drive_harmonics_are_labelled_hfd() -> None:
    """A cryocooler driven at fd = 50 Hz (§10.3): lines at 50, 100, 150 Hz are 1fd, 2fd, 3fd."""
    fd, fs = 50.0, 2000.0
    components = {"1fd": (fd, 0.2), "2fd": (2 * fd, 0.05), "3fd": (3 * fd, 0.02)}
    p = psd_welch(
        _lines_record(components, fs, 30.0, 3), fs, segment_samples=4096, window="hanning", unit="N"
    )
    references = harmonic_series(fd, 10, name="fd")
    lines = label_lines(extract_lines(p, prominence_db=20.0), references, tolerance_rel=0.005)
    _assert_labelled(lines, components, p.df_hz)
    table = lines.table()
    assert [line.order_h for line in table.lines] == [1.0, 2.0, 3.0]
    assert [line.label for line in table.lines] == ["1fd", "2fd", "3fd"]  # by increasing frequency
    # 3fd = 2fd + 1fd as a sum tone too, but a line matching a reference itself keeps that label
    assert table.by_label("2fd+1fd") is None


def test_stepper_pulse_rate_harmonics_are_labelled_hfp() -> None:
    """A paddle drive stepping at a pulse rate fp = 83.3 Hz (§10.4), not on a bin (Δf = 0.488 Hz):
    lines at fp, 2fp, 3fp are 1fp, 2fp, 3fp — also with a cryocooler's drive harmonics in the same
    reference set, against which they must not be matched: 3fp = 249.9 Hz lies 0.1 Hz from 5fd = 250 Hz,
    inside the 0.5 % tolerance of both, and the nearer reference wins."""
    fp, fd, fs = 83.3, 50.0, 2000.0
    components = {"1fp": (fp, 0.1), "2fp": (2 * fp, 0.04), "3fp": (3 * fp, 0.015), "1fd": (fd, 0.05)}
    p = psd_welch(_lines_record(components, fs, 30.0, 5), fs, segment_samples=4096, window="flattop")
    references = harmonic_series(fp, 5, name="fp") + harmonic_series(fd, 5, name="fd")
    lines = label_lines(extract_lines(p, prominence_db=20.0), references, tolerance_rel=0.005)
    _assert_labelled(lines, components, p.df_hz)
    table = lines.table()
    assert table.by_label("3fp").order_h == 3.0  # type: ignore[union-attr]
    assert table.by_label("1fd").order_h == 1.0  # type: ignore[union-attr]


def test_difference_tones_are_labelled() -> None:
    """Difference tones of components that were found (§10.1.2.2): on wheel data, 2N - FTF (the cage
    modulating the second harmonic) at 100 - 20.58 = 79.42 Hz; on a stepper-plus-cryocooler record the
    intermodulation 1fp - 1fd = 33.3 Hz, below both of its parents."""
    b = _bearing(SHAFT_HZ)
    wheel = {
        "1N": (SHAFT_HZ, 0.1),
        "2N": (2 * SHAFT_HZ, 0.03),
        "FTF": (b.cage_hz, 0.01),
        "BPFO": (b.outer_race_hz, 0.02),
        "2N-FTF": (2 * SHAFT_HZ - b.cage_hz, 0.004),
    }
    p = psd_welch(_lines_record(wheel, FS, 40.0, 11), FS, segment_samples=8192)
    references = harmonic_series(SHAFT_HZ, 8) + bearing_references(b)
    lines = label_lines(extract_lines(p), references, tolerance_rel=0.005)
    _assert_labelled(lines, wheel, p.df_hz)
    tone = lines.table().by_label("2N-FTF")
    assert tone is not None
    assert tone.order_h == pytest.approx(2 - b.cage_hz / SHAFT_HZ, rel=1e-12)
    assert any(r.label == "2N-FTF" and r.kind == "difference" for r in lines.references or ())
    # without the second pass the tone stays unlabelled
    plain = label_lines(extract_lines(p), references, tolerance_rel=0.005, sum_difference=False)
    assert plain.table().by_label("2N-FTF") is None
    assert sum(line.label is None for line in plain.table().lines) == 1

    fp, fd, fs = 83.3, 50.0, 2000.0
    mixed = {"1fp": (fp, 0.1), "1fd": (fd, 0.08), "1fp-1fd": (fp - fd, 0.01)}
    p2 = psd_welch(_lines_record(mixed, fs, 30.0, 13), fs, segment_samples=4096)
    refs2 = harmonic_series(fp, 3, name="fp") + harmonic_series(fd, 3, name="fd")
    lines2 = label_lines(extract_lines(p2, prominence_db=20.0), refs2, tolerance_hz=0.1)
    _assert_labelled(lines2, mixed, p2.df_hz)
    # fp and fd are different base frequencies: the tone has no order (1 - 1 = 0 would be nonsense)
    assert lines2.table().by_label("1fp-1fd").order_h is None  # type: ignore[union-attr]
    combos = {r.label: r for r in sum_difference_references(refs2[:2] + refs2[3:4])}
    assert combos["2fp-1fp"].order_h == 1.0 and combos["1fp+1fd"].order_h is None
    assert combos["1fp+1fd"].frequency_hz == pytest.approx(fp + fd)


# ----------------------------------------------------------------------------------------- bad inputs


def test_extract_lines_rejects_bad_inputs() -> None:
    freq = np.arange(0, 100.0, 1.0)
    psd = np.ones(freq.size)
    with pytest.raises(ValueError, match="floor_window_hz"):
        extract_lines_from_arrays(freq, psd, df_hz=1.0, window="hanning", floor_window_hz=10.0)
    with pytest.raises(ValueError, match="refine"):
        extract_lines_from_arrays(freq, psd, df_hz=1.0, window="hanning", refine="cubic")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="window"):
        extract_lines_from_arrays(freq, psd, df_hz=1.0, window="kaiser")
    with pytest.raises(ValueError, match="df_hz"):
        extract_lines_from_arrays(freq, psd, df_hz=2.0, window="hanning")
    with pytest.raises(ValueError, match="psd"):
        extract_lines_from_arrays(freq, -psd, df_hz=1.0, window="hanning")
    with pytest.raises(ValueError, match="psd"):
        extract_lines_from_arrays(freq, psd[:-1], df_hz=1.0, window="hanning")
    with pytest.raises(ValueError, match="prominence_db"):
        extract_lines_from_arrays(freq, psd, df_hz=1.0, window="hanning", prominence_db=0.0)
    with pytest.raises(ValueError, match="half_width_bins"):
        extract_lines_from_arrays(freq, psd, df_hz=1.0, window="hanning", half_width_bins=0)
    with pytest.raises(ValueError, match="f_min_hz"):
        extract_lines_from_arrays(freq, psd, df_hz=1.0, window="hanning", f_min_hz=50, f_max_hz=40)
    ex = extract_lines_from_arrays(freq, psd, df_hz=1.0, window="hanning")
    with pytest.raises(ValueError, match="references"):
        label_lines(ex, [])
    ref = harmonic_series(10.0, 2)
    with pytest.raises(ValueError, match="tolerance_hz"):
        label_lines(ex, ref, tolerance_hz=-1.0)
    with pytest.raises(ValueError, match="tolerance_rel"):
        label_lines(ex, ref, tolerance_rel=1.5)
    with pytest.raises(ValueError, match="channel"):
        ex.table((3,))
