"""Synthetic test signals with a known truth: reaction-wheel blocked-force runs (§10.1, App. V).

Used by the science tests (identification round trips) and by the demo campaign loader. A run is the
six blocked-force components Fx, Fy, Fz [N], Mx, My, Mz [N m] of a wheel at one constant speed:

* the empirical harmonic lines m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) of a stated table per component
  (App. V; Ω in rad/s, C in kg m for forces, kg m² for torques);
* static imbalance U_s as a radial force rotating with the rotor, Fx = U_sΩ²cos(Ωt + φ_s),
  Fy = U_sΩ²sin(Ωt + φ_s) (eq. 10.1.2-6), and dynamic imbalance U_d as the rotating radial torque
  Mx = U_dΩ²cos(Ωt + φ_d), My = U_dΩ²sin(Ωt + φ_d) (eq. 10.1.2-8, the right-hand side of eq. V-3);
* bearing lines (cage, ball spin, ball defect, outer / inner race) at the orders given by a bearing
  geometry (eqs. 10.1.2-1 … 10.1.2-4), each with its own C per component;
* optional structural modes that amplify everything near f_mode (the lines through their complex gain at
  the line frequency, the broadband mechanical noise through the same gain in the frequency domain);
* broadband mechanical noise (before the modes) and sensor noise (after), Gaussian and seeded.

The result records the truth table actually used (all phases filled in), so a test can compare an
identified model with it. Everything is deterministic for a seed.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.dynamics.wheel import (
    BEARING_LINE_KINDS,
    COMPONENT_UNITS,
    COMPONENTS,
    BearingGeometry,
    BearingLineKind,
    HarmonicTable,
    RotatingRing,
    bearing_frequencies,
)
from dmhub.science.units import RAD_S_PER_RPM

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
ModeKind = Literal["peaking", "transmissibility"]


@dataclass(frozen=True)
class BearingLine:
    """A bearing line of the given kind with its coefficient C per component (A = C·Ω², Ω in rad/s)."""

    kind: BearingLineKind
    coefficients: Mapping[str, float]

    def __post_init__(self) -> None:
        if self.kind not in BEARING_LINE_KINDS:
            raise ValueError(f"kind={self.kind!r} must be one of {BEARING_LINE_KINDS}")
        for name, value in self.coefficients.items():
            if name not in COMPONENTS:
                raise ValueError(f"bearing line component {name!r} must be one of {COMPONENTS}")
            if not math.isfinite(value) or value < 0.0:
                raise ValueError(f"bearing line coefficient for {name}={value!r} must be >= 0")
        object.__setattr__(self, "coefficients", dict(self.coefficients))


@dataclass(frozen=True)
class StructuralMode:
    """A structural resonance that amplifies the listed components near ``freq_hz``.

    ``kind="peaking"``: a second-order section H = (1 − r² + 2jζ_z r)/(1 − r² + 2jζr), ζ_z = G·ζ,
    r = f/f_mode: gain G = ``peak_gain`` at f_mode and → 1 far from it (above and below), so the lines
    away from the crossing keep their table amplitudes — the case the empirical model assumes.
    ``kind="transmissibility"``: the base-excited single-degree-of-freedom mount
    H = (1 + 2jζr)/(1 − r² + 2jζr) (eq. 10.2.2.2-5), which also isolates above the mode (``peak_gain`` is
    then not used).
    """

    freq_hz: float
    damping_ratio: float
    peak_gain: float = 1.0
    components: tuple[str, ...] = COMPONENTS
    kind: ModeKind = "peaking"

    def __post_init__(self) -> None:
        if not math.isfinite(self.freq_hz) or self.freq_hz <= 0.0:
            raise ValueError(f"freq_hz={self.freq_hz!r} must be positive")
        if not math.isfinite(self.damping_ratio) or self.damping_ratio <= 0.0:
            raise ValueError(f"damping_ratio={self.damping_ratio!r} must be positive")
        if self.kind not in ("peaking", "transmissibility"):
            raise ValueError(f"kind={self.kind!r} must be 'peaking' or 'transmissibility'")
        if self.kind == "peaking" and (not math.isfinite(self.peak_gain) or self.peak_gain <= 0.0):
            raise ValueError(f"peak_gain={self.peak_gain!r} must be positive")
        for name in self.components:
            if name not in COMPONENTS:
                raise ValueError(f"mode component {name!r} must be one of {COMPONENTS}")
        object.__setattr__(self, "components", tuple(self.components))

    def gain(self, freq_hz: ArrayLike) -> ComplexArray:
        """Complex gain H(f) of the mode."""
        r = np.asarray(freq_hz, dtype=np.float64) / self.freq_hz
        zeta = self.damping_ratio
        if self.kind == "peaking":
            numerator = 1.0 - r**2 + 2j * self.peak_gain * zeta * r
        else:
            numerator = 1.0 + 2j * zeta * r
        return np.asarray(numerator / (1.0 - r**2 + 2j * zeta * r), dtype=np.complex128)


def _six(name: str, values: float | Sequence[float]) -> tuple[float, ...]:
    out: tuple[float, ...] = (
        (float(values),) * 6 if isinstance(values, int | float) else tuple(float(v) for v in values)
    )
    if len(out) != 6:
        raise ValueError(f"{name} needs 6 values (Fx … Mz), got {len(out)}")
    if any(not math.isfinite(v) or v < 0.0 for v in out):
        raise ValueError(f"{name}={out} must be finite and >= 0")
    return out


@dataclass(frozen=True)
class WheelSynthSpec:
    """Everything that defines a synthetic wheel, independent of speed, record length and seed.

    ``harmonics`` holds at most one :class:`HarmonicTable` per component (any speed unit; phases may be
    ``None`` and are then drawn per run). A radial table (Fx, Fy / Mx, My) may not contain h = 1 while
    the corresponding imbalance is non-zero: the imbalance is that line. ``sensor_noise_rms`` and
    ``broadband_rms`` are per component [N or N m rms] (a scalar applies to all six).
    """

    harmonics: tuple[HarmonicTable, ...] = ()
    static_imbalance_kg_m: float = 0.0
    dynamic_imbalance_kg_m2: float = 0.0
    bearing: BearingGeometry | None = None
    rotating_ring: RotatingRing = "inner"
    bearing_lines: tuple[BearingLine, ...] = ()
    structural_modes: tuple[StructuralMode, ...] = ()
    sensor_noise_rms: tuple[float, ...] = field(default=(0.0,) * 6)
    broadband_rms: tuple[float, ...] = field(default=(0.0,) * 6)
    static_phase_rad: float | None = None
    dynamic_phase_rad: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "harmonics", tuple(self.harmonics))
        object.__setattr__(self, "bearing_lines", tuple(self.bearing_lines))
        object.__setattr__(self, "structural_modes", tuple(self.structural_modes))
        object.__setattr__(self, "sensor_noise_rms", _six("sensor_noise_rms", self.sensor_noise_rms))
        object.__setattr__(self, "broadband_rms", _six("broadband_rms", self.broadband_rms))
        for name, value in (
            ("static_imbalance_kg_m", self.static_imbalance_kg_m),
            ("dynamic_imbalance_kg_m2", self.dynamic_imbalance_kg_m2),
        ):
            if not math.isfinite(value) or value < 0.0:
                raise ValueError(f"{name}={value!r} must be finite and >= 0")
        if self.rotating_ring not in ("inner", "outer"):
            raise ValueError(f"rotating_ring={self.rotating_ring!r} must be 'inner' or 'outer'")
        if self.bearing_lines and self.bearing is None:
            raise ValueError("bearing_lines need a bearing geometry (bearing=BearingGeometry(...))")
        seen: set[str] = set()
        for table in self.harmonics:
            if table.component not in COMPONENTS:
                raise ValueError(f"harmonic table component {table.component!r} must be one of {COMPONENTS}")
            if table.component in seen:
                raise ValueError(f"two harmonic tables for component {table.component}")
            seen.add(table.component)
            if table.unit != COMPONENT_UNITS[table.component]:
                raise ValueError(
                    f"table for {table.component} has unit {table.unit!r}, "
                    f"expected {COMPONENT_UNITS[table.component]!r}"
                )
            on_one = bool(np.any(np.abs(table.h - 1.0) < 1e-9))
            if on_one and table.component in ("Fx", "Fy") and self.static_imbalance_kg_m > 0.0:
                raise ValueError(f"{table.component} table has h = 1 but the static imbalance is that line")
            if on_one and table.component in ("Mx", "My") and self.dynamic_imbalance_kg_m2 > 0.0:
                raise ValueError(f"{table.component} table has h = 1 but the dynamic imbalance is that line")


@dataclass(frozen=True)
class SynthWheelRun:
    """One synthetic constant-speed run: ``data`` (6, n) in the channel order and units given."""

    channels: tuple[str, ...]
    units: tuple[str, ...]
    fs_hz: float
    speed_rad_s: float
    duration_s: float
    data: FloatArray
    truth: tuple[HarmonicTable, ...]
    seed: int
    spec: WheelSynthSpec

    @property
    def speed_hz(self) -> float:
        return self.speed_rad_s / (2.0 * math.pi)

    @property
    def speed_rpm(self) -> float:
        return self.speed_rad_s / RAD_S_PER_RPM

    @property
    def n_samples(self) -> int:
        return int(self.data.shape[1])

    def time_s(self) -> FloatArray:
        return np.arange(self.n_samples, dtype=np.float64) / self.fs_hz

    def truth_for(self, component: str) -> HarmonicTable:
        """The un-amplified truth table of one component (C for Ω in rad/s, phases as used)."""
        for table in self.truth:
            if table.component == component:
                return table
        raise ValueError(f"component={component!r} must be one of {COMPONENTS}")


def _mode_gain(spec: WheelSynthSpec, component: str, freq_hz: FloatArray) -> ComplexArray:
    gain = np.ones(freq_hz.shape, dtype=np.complex128)
    for mode in spec.structural_modes:
        if component in mode.components:
            gain = gain * mode.gain(freq_hz)
    return gain


def _truth_tables(spec: WheelSynthSpec, rng: np.random.Generator) -> tuple[HarmonicTable, ...]:
    """Merge imbalance, stated harmonics and bearing lines into one table per component (rad/s)."""
    phase_s = rng.uniform(0.0, 2.0 * math.pi) if spec.static_phase_rad is None else spec.static_phase_rad
    phase_d = rng.uniform(0.0, 2.0 * math.pi) if spec.dynamic_phase_rad is None else spec.dynamic_phase_rad
    entries: dict[str, list[tuple[float, float, float, str]]] = {name: [] for name in COMPONENTS}
    if spec.static_imbalance_kg_m > 0.0:
        # Fx = U cos(Ωt + φ) = U sin(Ωt + φ + π/2), Fy = U sin(Ωt + φ): a force rotating with the rotor
        entries["Fx"].append((1.0, spec.static_imbalance_kg_m, phase_s + math.pi / 2.0, "static imbalance"))
        entries["Fy"].append((1.0, spec.static_imbalance_kg_m, phase_s, "static imbalance"))
    if spec.dynamic_imbalance_kg_m2 > 0.0:
        entries["Mx"].append(
            (1.0, spec.dynamic_imbalance_kg_m2, phase_d + math.pi / 2.0, "dynamic imbalance")
        )
        entries["My"].append((1.0, spec.dynamic_imbalance_kg_m2, phase_d, "dynamic imbalance"))
    by_component = {table.component: table for table in spec.harmonics}
    for name in COMPONENTS:
        table = by_component.get(name)
        if table is None:
            continue
        table_rad = table.in_speed_unit("rad/s")
        phases = (
            table_rad.phase_rad
            if table_rad.phase_rad is not None
            else rng.uniform(0.0, 2.0 * math.pi, size=table_rad.h.size)
        )
        labels = table_rad.labels or tuple(f"harmonic {h:g}" for h in table_rad.h)
        for h, c, p, label in zip(table_rad.h, table_rad.coefficient, phases, labels, strict=True):
            entries[name].append((float(h), float(c), float(p), label))
    if spec.bearing is not None and spec.bearing_lines:
        orders = bearing_frequencies(1.0, spec.bearing, rotating_ring=spec.rotating_ring).orders()
        for line in spec.bearing_lines:
            for name in COMPONENTS:
                c = line.coefficients.get(name, 0.0)
                if c > 0.0:
                    entries[name].append((orders[line.kind], c, rng.uniform(0.0, 2.0 * math.pi), line.kind))
    tables = []
    for name in COMPONENTS:
        rows = sorted(entries[name])
        hs = np.array([row[0] for row in rows], dtype=np.float64)
        if hs.size > 1 and np.any(np.diff(hs) <= 1e-9 * hs[1:]):
            raise ValueError(f"component {name} has two lines at the same harmonic number")
        tables.append(
            HarmonicTable(
                component=name,
                unit=COMPONENT_UNITS[name],
                h=hs,
                coefficient=np.array([row[1] for row in rows], dtype=np.float64),
                speed_unit="rad/s",
                phase_rad=np.array([row[2] for row in rows], dtype=np.float64),
                labels=tuple(row[3] for row in rows),
            )
        )
    return tuple(tables)


def synth_wheel_run(
    spec: WheelSynthSpec,
    speed_rad_s: float,
    *,
    fs_hz: float,
    duration_s: float,
    seed: int,
) -> SynthWheelRun:
    """Six-component blocked-force record of a wheel at constant speed Ω (§10.1.3.1, App. V).

    Parameters
    ----------
    spec : WheelSynthSpec
        Harmonic tables, imbalances, bearing, structural modes and noise levels.
    speed_rad_s : float
        Wheel speed Ω [rad/s], > 0.
    fs_hz : float
        Sampling frequency [Hz]; lines above fs/2 are rejected (they would alias).
    duration_s : float
        Record length [s]; n = round(duration_s·fs_hz) samples.
    seed : int
        Seed of ``numpy.random.default_rng`` for the phases not given in the spec and both noises.

    Returns
    -------
    SynthWheelRun
        ``data`` (6, n) float64 in Fx, Fy, Fz [N], Mx, My, Mz [N m] and the truth table used.
    """
    if not math.isfinite(speed_rad_s) or speed_rad_s <= 0.0:
        raise ValueError(f"speed_rad_s={speed_rad_s!r} must be positive")
    if not math.isfinite(fs_hz) or fs_hz <= 0.0:
        raise ValueError(f"fs_hz={fs_hz!r} must be positive")
    if not math.isfinite(duration_s) or duration_s <= 0.0:
        raise ValueError(f"duration_s={duration_s!r} must be positive")
    n = round(duration_s * fs_hz)
    if n < 2:
        raise ValueError(f"duration_s={duration_s} at fs_hz={fs_hz} gives fewer than 2 samples")
    rng = np.random.default_rng(seed)
    truth = _truth_tables(spec, rng)
    t = np.arange(n, dtype=np.float64) / fs_hz
    data = np.zeros((6, n), dtype=np.float64)
    for row, table in enumerate(truth):
        if table.h.size == 0:
            continue
        freq = table.h * speed_rad_s / (2.0 * math.pi)
        if np.any(freq >= fs_hz / 2.0):
            top = float(freq.max())
            raise ValueError(
                f"{table.component} line at {top:.6g} Hz is above fs/2 = {fs_hz / 2:.6g} Hz at this speed"
            )
        gain = _mode_gain(spec, table.component, freq)
        amplitude = table.amplitude(speed_rad_s) * np.abs(gain)
        assert table.phase_rad is not None
        phase = table.phase_rad + np.angle(gain)
        omega = 2.0 * math.pi * freq
        for a, w, p in zip(amplitude, omega, phase, strict=True):
            data[row] += a * np.sin(w * t + p)
    broadband = np.asarray(spec.broadband_rms, dtype=np.float64)
    if np.any(broadband > 0.0):
        noise = rng.standard_normal((6, n)) * broadband[:, np.newaxis]
        if spec.structural_modes:
            freq_grid = np.asarray(np.fft.rfftfreq(n, 1.0 / fs_hz), dtype=np.float64)
            spectrum = np.fft.rfft(noise, axis=1)
            for row, name in enumerate(COMPONENTS):
                spectrum[row] *= _mode_gain(spec, name, freq_grid)
            noise = np.fft.irfft(spectrum, n=n, axis=1)
        data += noise
    sensor = np.asarray(spec.sensor_noise_rms, dtype=np.float64)
    if np.any(sensor > 0.0):
        data += rng.standard_normal((6, n)) * sensor[:, np.newaxis]
    return SynthWheelRun(
        channels=COMPONENTS,
        units=tuple(COMPONENT_UNITS[name] for name in COMPONENTS),
        fs_hz=float(fs_hz),
        speed_rad_s=float(speed_rad_s),
        duration_s=n / float(fs_hz),
        data=data,
        truth=truth,
        seed=int(seed),
        spec=spec,
    )


def campaign_seed(seed: int, index: int) -> int:
    """Seed of run ``index`` of a campaign: independent streams from ``numpy.random.SeedSequence``."""
    return int(np.random.SeedSequence([int(seed), int(index)]).generate_state(1)[0])


def synth_wheel_campaign(
    spec: WheelSynthSpec,
    speeds_rad_s: ArrayLike,
    *,
    fs_hz: float,
    duration_s: float,
    seed: int,
) -> tuple[SynthWheelRun, ...]:
    """Constant-speed runs at each speed (a waterfall campaign, §10.1.3.1), run k seeded with
    :func:`campaign_seed` (seed, k). Phases not fixed in the spec are drawn afresh for every run, as in
    separate measurements.
    """
    speeds = np.asarray(speeds_rad_s, dtype=np.float64).reshape(-1)
    if speeds.size == 0:
        raise ValueError("speeds_rad_s is empty")
    return tuple(
        synth_wheel_run(spec, float(s), fs_hz=fs_hz, duration_s=duration_s, seed=campaign_seed(seed, k))
        for k, s in enumerate(speeds)
    )


def type_m_like_spec() -> WheelSynthSpec:
    """A wheel resembling the manual's TYPE-M example (§10.1, figs. 10.1.3.1-2/-3).

    Imbalance within the example requirement (force ≤ 2e-4·f² N ⇔ U_s < 5.1e-6 kg m; torque
    ≤ 4e-5·f² N m ⇔ U_d < 1.0e-6 kg m²): U_s = 2.5e-6 kg m (0.25 g cm), U_d = 4e-7 kg m² (4 g cm²);
    a few integer harmonics; cage and ball-pass lines of an inner-ring-rotating bearing (the cage line is
    the one the manual sees at 4000 rpm); a rocking-type mode at 140 Hz on the radial components and an
    axial mode at 260 Hz on Fz; motor ripple on Mz at 12 per revolution; Kistler-like noise. The real
    case is 500–4000 rpm, ~80 s at 3 kHz per speed.
    """
    harmonics = (
        HarmonicTable("Fx", "N", h=np.array([2.0, 3.0, 4.0]), coefficient=np.array([1.5e-7, 6e-8, 3e-8])),
        HarmonicTable("Fy", "N", h=np.array([2.0, 3.0, 4.0]), coefficient=np.array([1.5e-7, 6e-8, 3e-8])),
        HarmonicTable("Fz", "N", h=np.array([1.0, 2.0, 3.0]), coefficient=np.array([4e-7, 1e-7, 5e-8])),
        HarmonicTable("Mx", "N m", h=np.array([2.0, 3.0]), coefficient=np.array([4e-8, 2e-8])),
        HarmonicTable("My", "N m", h=np.array([2.0, 3.0]), coefficient=np.array([4e-8, 2e-8])),
        HarmonicTable("Mz", "N m", h=np.array([1.0, 12.0]), coefficient=np.array([5e-9, 2e-9])),
    )
    bearing = BearingGeometry(
        ball_diameter_m=7.144e-3, pitch_diameter_m=35.0e-3, contact_angle_rad=math.radians(15.0), n_balls=11
    )
    bearing_lines = (
        BearingLine("cage", {"Fx": 2e-7, "Fy": 2e-7, "Mx": 3e-8, "My": 3e-8, "Mz": 2e-9}),
        BearingLine("outer_race", {"Fx": 2e-8, "Fy": 2e-8, "Fz": 3e-8}),
    )
    modes = (
        StructuralMode(140.0, 0.01, peak_gain=6.0, components=("Fx", "Fy", "Mx", "My")),
        StructuralMode(260.0, 0.015, peak_gain=4.0, components=("Fz",)),
    )
    return WheelSynthSpec(
        harmonics=harmonics,
        static_imbalance_kg_m=2.5e-6,
        dynamic_imbalance_kg_m2=4e-7,
        bearing=bearing,
        rotating_ring="inner",
        bearing_lines=bearing_lines,
        structural_modes=modes,
        sensor_noise_rms=(2e-3, 2e-3, 2e-3, 2e-4, 2e-4, 2e-4),
        broadband_rms=(5e-3, 5e-3, 5e-3, 5e-4, 5e-4, 5e-4),
    )
