"""Sensor conversions and force-measurement reductions of the disturbance manual (§7).

* volts → newtons (newton metres) with sensor sensitivities and amplifier gains;
* the 4-sensor 6-axis dynamometer ("Kistler table") combination, eq. 7.2.1.1-1, and the reference-plane
  shift from the sensor plane to the interface, eq. 7.2.1.1-3;
* the general N-sensor sum F = Σ f_i, T = Σ r_i × f_i (3 force links of a cryocooler plate, 6 of a
  paddle-drive rig; §10.3.3.3: done on the time series, before any FFT);
* indirect methods: spring-suspended table ᴰW = (ᵀM_S + ᴰM_S)·A₂ (eqs. 7.2.2.1-1/-2) with the static
  mass matrix of eq. II.1-38, and the air-bearing table ᴰW = −ω²(ᴰM + ᴬM)X + jωC·X + K·X
  (eqs. 7.2.2.2-3/-4), on a spectrum or, through rfft/irfft, on a whole time record;
* the high-frequency jig correction W = Q·F₁, Q(ω) = S·R#(ω) (eqs. 7.2.1.1-4…-9, III.1-6).

Conventions: six-component arrays are ordered (Fx, Fy, Fz, Tx, Ty, Tz) [N, N m]; time series and
spectra are ``(components, samples)`` / ``(components, frequencies)``; sensor forces are
``(n_sensors, 3, n_samples)``.

**Dynamometer frame.** Eq. 7.2.1.1-1 is T = Σ r_i × f_i about the interface origin with sensor i at
(x_i, y_i, z_i) = (a, b), (−a, b), (−a, −b), (a, −b) and z_i = h + d for all four: the Z axis points
*into* the table (Kistler's convention, Z down), so the sensor plane lies h + d below the interface along
+Z. The same frame gives eq. 7.2.1.1-3 as a shift of the reference point by (0, 0, −(h + d)).

**Pseudo-inverse.** The seed writes R# = (RᵀR)⁻¹Rᵀ, but R is 6 × 3N with 3N ≥ 9 > 6, so RᵀR
(3N × 3N) has rank 6 and is singular; what is meant is the Moore–Penrose pseudo-inverse (for full row
rank R# = Rᴴ(RRᴴ)⁻¹, with the conjugate transpose because R is complex), computed by
``numpy.linalg.pinv`` (SVD) for every frequency at once.

The static mass matrices of the spring-table method (eq. II.1-38) come from
:func:`dmhub.science.mass.static_mass_matrix`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .mass import skew

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]


def _finite(name: str, arr: NDArray[np.generic]) -> None:
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds NaN or infinite values")


def _as_float(name: str, value: ArrayLike) -> FloatArray:
    arr = np.asarray(value, dtype=np.float64)
    _finite(name, arr)
    return arr


# ----------------------------------------------------------------------------------------------------
# volts → SI


@dataclass(frozen=True)
class SensorScaling:
    """Sensor output converted to physical units.

    Attributes
    ----------
    values_si : converted signal, same shape as the input voltage [N or N m].
    volts_per_unit : overall sensitivity per channel [V/N or V/(N m)], the divisor that was applied.
    method : ``"voltage"`` (sensitivity in mV per unit) or ``"charge"`` (pC per unit × charge-amplifier
        gain in mV/pC).
    sensitivity : the sensitivity given [mV/unit or pC/unit], per channel.
    charge_gain_mv_per_pc : the charge-amplifier gain [mV/pC] (charge method only, else NaN).
    gain : additional dimensionless gain after the sensor/amplifier.
    """

    values_si: FloatArray
    volts_per_unit: FloatArray
    method: Literal["voltage", "charge"]
    sensitivity: FloatArray
    charge_gain_mv_per_pc: FloatArray
    gain: FloatArray


def _per_channel(name: str, value: ArrayLike, n_channels: int | None) -> FloatArray:
    arr = np.atleast_1d(_as_float(name, value))
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a scalar or one value per channel, got shape {arr.shape}")
    if np.any(arr == 0):
        raise ValueError(f"{name}={arr.tolist()} must not be zero")
    if n_channels is not None and arr.size not in (1, n_channels):
        raise ValueError(f"{name} has {arr.size} values for {n_channels} channels")
    return arr


def _voltage_to_si(
    voltage_v: ArrayLike,
    sens_mv: ArrayLike | None,
    sens_pc: ArrayLike | None,
    charge_gain: ArrayLike | None,
    gain: ArrayLike,
    unit: str,
) -> SensorScaling:
    v = _as_float("voltage_v", voltage_v)
    n_ch = v.shape[0] if v.ndim == 2 else None
    if v.ndim not in (1, 2):
        raise ValueError(f"voltage_v must be 1-D (samples) or 2-D (channels × samples), got {v.ndim}-D")
    g = _per_channel("gain", gain, n_ch)
    if (sens_mv is None) == (sens_pc is None):
        raise ValueError(f"give exactly one of sensitivity_mv_per_{unit} and sensitivity_pc_per_{unit}")
    if sens_mv is not None:
        if charge_gain is not None:
            raise ValueError("charge_gain_mv_per_pc applies only to a charge sensitivity (pC per unit)")
        s = _per_channel(f"sensitivity_mv_per_{unit}", sens_mv, n_ch)
        mv_per_unit = s * g
        method: Literal["voltage", "charge"] = "voltage"
        cg = np.full_like(s, np.nan)
    else:
        if charge_gain is None:
            raise ValueError("a charge sensitivity (pC per unit) needs charge_gain_mv_per_pc")
        s = _per_channel(f"sensitivity_pc_per_{unit}", sens_pc, n_ch)  # type: ignore[arg-type]
        cg = _per_channel("charge_gain_mv_per_pc", charge_gain, n_ch)
        mv_per_unit = s * cg * g
        method = "charge"
    volts_per_unit = np.asarray(mv_per_unit * 1e-3, dtype=np.float64)
    divisor = volts_per_unit[:, None] if (v.ndim == 2 and volts_per_unit.size > 1) else volts_per_unit
    if v.ndim == 1 and volts_per_unit.size > 1:
        raise ValueError(f"{volts_per_unit.size} sensitivities given for a single-channel (1-D) signal")
    values = np.asarray(v / divisor, dtype=np.float64)
    return SensorScaling(
        values_si=values,
        volts_per_unit=volts_per_unit,
        method=method,
        sensitivity=s,
        charge_gain_mv_per_pc=np.asarray(cg, dtype=np.float64),
        gain=g,
    )


def voltage_to_force(
    voltage_v: ArrayLike,
    *,
    sensitivity_mv_per_n: ArrayLike | None = None,
    sensitivity_pc_per_n: ArrayLike | None = None,
    charge_gain_mv_per_pc: ArrayLike | None = None,
    gain: ArrayLike = 1.0,
) -> SensorScaling:
    """Force from a sensor voltage (§7.2.1.1: sensitivities and charge-amplifier gains convert volts
    to newtons).

    Voltage sensor: ``F = V / (S[mV/N] · 1e-3 · gain)``. Piezo sensor with charge amplifier:
    ``F = V / (S_q[pC/N] · G[mV/pC] · 1e-3 · gain)``. Sensitivities and gains are scalars or one value
    per channel (rows of a 2-D ``voltage_v``).
    """
    return _voltage_to_si(
        voltage_v, sensitivity_mv_per_n, sensitivity_pc_per_n, charge_gain_mv_per_pc, gain, "n"
    )


def voltage_to_torque(
    voltage_v: ArrayLike,
    *,
    sensitivity_mv_per_nm: ArrayLike | None = None,
    sensitivity_pc_per_nm: ArrayLike | None = None,
    charge_gain_mv_per_pc: ArrayLike | None = None,
    gain: ArrayLike = 1.0,
) -> SensorScaling:
    """Torque [N m] from a voltage; as :func:`voltage_to_force` with sensitivities per N m."""
    return _voltage_to_si(
        voltage_v, sensitivity_mv_per_nm, sensitivity_pc_per_nm, charge_gain_mv_per_pc, gain, "nm"
    )


# ----------------------------------------------------------------------------------------------------
# sensor combination


@dataclass(frozen=True)
class SixComponent:
    """Forces and torques at a reference point.

    Attributes
    ----------
    force_n : (3, n) Fx, Fy, Fz [N] (or (3,) for a single instant).
    torque_nm : (3, n) Tx, Ty, Tz [N m] about ``reference``.
    reference : what the torques refer to (``"interface"``, ``"sensor plane"``, ``"origin"``).
    method : which equation produced them.
    """

    force_n: FloatArray
    torque_nm: FloatArray
    reference: str
    method: str

    def stacked(self) -> FloatArray:
        """(6, n) rows Fx, Fy, Fz, Tx, Ty, Tz."""
        return np.concatenate([self.force_n, self.torque_nm], axis=0)


def _sensor_forces(name: str, forces: ArrayLike, n_sensors: int | None = None) -> FloatArray:
    arr = _as_float(name, forces)
    if arr.ndim == 2:
        arr = arr[:, :, None]
    if arr.ndim != 3 or arr.shape[1] != 3:
        raise ValueError(
            f"{name} must have shape (n_sensors, 3, n_samples) or (n_sensors, 3), got {arr.shape}"
        )
    if n_sensors is not None and arr.shape[0] != n_sensors:
        raise ValueError(f"{name} has {arr.shape[0]} sensors, expected {n_sensors}")
    return arr


def _squeeze_like(arr: FloatArray, original_ndim: int) -> FloatArray:
    return arr[:, 0] if original_ndim == 2 else arr


def combine_sensors(
    sensor_forces_n: ArrayLike,
    positions_m: ArrayLike,
    *,
    reference_m: ArrayLike = (0.0, 0.0, 0.0),
) -> SixComponent:
    """Resultant force and torque of N three-axis force sensors (§7.2.1.1, §10.3.3.3).

    ``F = Σ f_i`` and ``T = Σ (r_i − r_ref) × f_i``, vectorised over time.

    Parameters
    ----------
    sensor_forces_n : (N, 3, n) or (N, 3) forces measured by each sensor [N].
    positions_m : (N, 3) sensor positions [m] in the measurement frame.
    reference_m : point the torques refer to [m].
    """
    original = np.asarray(sensor_forces_n)
    f = _sensor_forces("sensor_forces_n", sensor_forces_n)
    r = _as_float("positions_m", positions_m)
    if r.shape != (f.shape[0], 3):
        raise ValueError(
            f"positions_m must have shape ({f.shape[0]}, 3) for {f.shape[0]} sensors, got {r.shape}"
        )
    ref = _as_float("reference_m", reference_m)
    if ref.shape != (3,):
        raise ValueError(f"reference_m must have 3 coordinates, got shape {ref.shape}")
    lever = r - ref
    force = f.sum(axis=0)
    torque = np.cross(lever[:, :, None], f, axis=1).sum(axis=0)
    return SixComponent(
        force_n=_squeeze_like(force, original.ndim),
        torque_nm=_squeeze_like(np.asarray(torque, dtype=np.float64), original.ndim),
        reference=f"point {tuple(float(c) for c in ref)} m",
        method="F = sum f_i, T = sum r_i x f_i",
    )


def kistler_sensor_positions(*, a_m: float, b_m: float, z_m: float) -> FloatArray:
    """(4, 3) positions of the four sensors of eq. 7.2.1.1-1: (a, b), (−a, b), (−a, −b), (a, −b), all at
    z = ``z_m`` (h + d for the interface, 0 for the sensor plane; Z into the table)."""
    for name, value in (("a_m", a_m), ("b_m", b_m)):
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name}={value} must be a positive distance")
    return np.array(
        [[a_m, b_m, z_m], [-a_m, b_m, z_m], [-a_m, -b_m, z_m], [a_m, -b_m, z_m]], dtype=np.float64
    )


def combine_kistler(
    sensor_forces_n: ArrayLike,
    *,
    a_m: float,
    b_m: float,
    h_m: float,
    d_m: float,
) -> SixComponent:
    """Six components at the interface from the four 3-component sensors of a dynamometer, eq. 7.2.1.1-1::

        Fx = ΣFxi   Fy = ΣFyi   Fz = ΣFzi
        Tx = b(Fz1 + Fz2 − Fz3 − Fz4) − (h + d)·Fy
        Ty = a(−Fz1 + Fz2 + Fz3 − Fz4) + (h + d)·Fx
        Tz = b(−Fx1 − Fx2 + Fx3 + Fx4) + a(Fy1 − Fy2 − Fy3 + Fy4)

    Parameters
    ----------
    sensor_forces_n : (4, 3, n) or (4, 3) forces of sensors 1…4 [N].
    a_m, b_m : sensor distances from the Y_P and X_P axes [m] (manual of the dynamometer).
    h_m : distance from the table top to the sensor plane [m].
    d_m : jig thickness [m].
    """
    original = np.asarray(sensor_forces_n)
    f = _sensor_forces("sensor_forces_n", sensor_forces_n, 4)
    for name, value in (("a_m", a_m), ("b_m", b_m)):
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name}={value} must be a positive distance")
    for name, value in (("h_m", h_m), ("d_m", d_m)):
        if not (np.isfinite(value) and value >= 0):
            raise ValueError(f"{name}={value} must be a non-negative distance")
    fx, fy, fz = f[:, 0], f[:, 1], f[:, 2]
    lever = h_m + d_m
    Fx = fx.sum(axis=0)
    Fy = fy.sum(axis=0)
    Fz = fz.sum(axis=0)
    Tx = b_m * (fz[0] + fz[1] - fz[2] - fz[3]) - lever * Fy
    Ty = a_m * (-fz[0] + fz[1] + fz[2] - fz[3]) + lever * Fx
    Tz = b_m * (-fx[0] - fx[1] + fx[2] + fx[3]) + a_m * (fy[0] - fy[1] - fy[2] + fy[3])
    force = np.stack([Fx, Fy, Fz])
    torque = np.stack([Tx, Ty, Tz])
    return SixComponent(
        force_n=_squeeze_like(force, original.ndim),
        torque_nm=_squeeze_like(torque, original.ndim),
        reference="interface",
        method="eq. 7.2.1.1-1",
    )


def shift_reference(force_n: ArrayLike, torque_nm: ArrayLike, *, new_origin_m: ArrayLike) -> SixComponent:
    """Move the torque reference point: ``T' = T − p × F`` with ``p`` the new origin in the old frame [m]."""
    F = _as_float("force_n", force_n)
    T = _as_float("torque_nm", torque_nm)
    if F.shape != T.shape or F.shape[0] != 3:
        raise ValueError(f"force_n and torque_nm must both have shape (3, ...), got {F.shape} and {T.shape}")
    p = _as_float("new_origin_m", new_origin_m)
    if p.shape != (3,):
        raise ValueError(f"new_origin_m must have 3 coordinates, got shape {p.shape}")
    p_b = p.reshape((3,) + (1,) * (F.ndim - 1))
    shifted = T - np.cross(np.broadcast_to(p_b, F.shape), F, axis=0)
    return SixComponent(
        force_n=F.copy(),
        torque_nm=np.asarray(shifted, dtype=np.float64),
        reference=f"point {tuple(float(c) for c in p)} m",
        method="T' = T - p x F",
    )


def kistler_plane_shift(force_n: ArrayLike, torque_nm: ArrayLike, *, h_m: float, d_m: float) -> SixComponent:
    """Charge-amplifier output (sensor plane, eq. 7.2.1.1-2) → interface, eq. 7.2.1.1-3::

    Tx = Txp − (h + d)·Fyp,   Ty = Typ + (h + d)·Fxp,   F, Tz unchanged.
    """
    F = _as_float("force_n", force_n)
    T = _as_float("torque_nm", torque_nm)
    if F.shape != T.shape or F.shape[0] != 3:
        raise ValueError(f"force_n and torque_nm must both have shape (3, ...), got {F.shape} and {T.shape}")
    for name, value in (("h_m", h_m), ("d_m", d_m)):
        if not (np.isfinite(value) and value >= 0):
            raise ValueError(f"{name}={value} must be a non-negative distance")
    lever = h_m + d_m
    out = T.copy()
    out[0] = T[0] - lever * F[1]
    out[1] = T[1] + lever * F[0]
    return SixComponent(force_n=F.copy(), torque_nm=out, reference="interface", method="eq. 7.2.1.1-3")


# ----------------------------------------------------------------------------------------------------
# static mass and indirect methods


@dataclass(frozen=True)
class BlockedForce:
    """Blocked force ᴰW from an indirect method.

    Attributes
    ----------
    wrench : (6, n) Fx, Fy, Fz [N], Tx, Ty, Tz [N m] (complex for spectra).
    method : the equation used.
    """

    wrench: NDArray[np.float64] | NDArray[np.complex128]
    method: str

    @property
    def force_n(self) -> NDArray[np.float64] | NDArray[np.complex128]:
        return self.wrench[:3]

    @property
    def torque_nm(self) -> NDArray[np.float64] | NDArray[np.complex128]:
        return self.wrench[3:]


def _mass_stack(name: str, m: ArrayLike, n: int) -> NDArray[np.float64] | NDArray[np.complex128]:
    arr = np.asarray(m)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} holds NaN or infinite values")
    if arr.shape == (6, 6):
        return arr
    if arr.ndim == 3 and arr.shape[1:] == (6, 6) and arr.shape[0] == n:
        return arr
    raise ValueError(f"{name} must be (6, 6) or ({n}, 6, 6) (one per frequency), got {arr.shape}")


def spring_table_blocked_force(
    acceleration: ArrayLike,
    *,
    table_mass: ArrayLike,
    source_mass: ArrayLike,
) -> BlockedForce:
    """Blocked force on the spring-suspended table, eqs. 7.2.2.1-1/-2: ᴰW = (ᵀM + ᴰM)·A₂.

    Parameters
    ----------
    acceleration : (6, n) table-interface accelerations (A_x, A_y, A_z [m/s²], α_x, α_y, α_z [rad/s²]),
        a time series or a spectrum (complex).
    table_mass, source_mass : static masses (6, 6) (eq. 7.2.2.1-2, valid above the suspension modes and
        below the first elastic mode; e.g. :func:`dmhub.science.mass.static_mass_matrix`), or dynamic masses (n, 6, 6) per
        frequency for a spectrum (eq. 7.2.2.1-1).
    """
    a = np.asarray(acceleration)
    if a.ndim != 2 or a.shape[0] != 6:
        raise ValueError(f"acceleration must have shape (6, n), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("acceleration holds NaN or infinite values")
    mt = _mass_stack("table_mass", table_mass, a.shape[1])
    ms = _mass_stack("source_mass", source_mass, a.shape[1])
    total = mt + ms
    if total.ndim == 2:
        wrench = total @ a
        method = "eq. 7.2.2.1-2 (static masses)"
    else:
        wrench = np.einsum("kij,jk->ik", total, a)
        method = "eq. 7.2.2.1-1 (dynamic masses)"
    return BlockedForce(wrench=wrench, method=method)


def _axis_matrix(name: str, value: ArrayLike, k: int) -> FloatArray:
    arr = _as_float(name, value)
    if arr.ndim == 0:
        return float(arr) * np.eye(k)
    if arr.shape == (k,):
        return np.diag(arr)
    if arr.shape == (k, k):
        return arr
    raise ValueError(f"{name} must be a scalar, {k} per-axis values or a ({k}, {k}) matrix, got {arr.shape}")


@dataclass(frozen=True)
class AirBearingForce:
    """Blocked force on the air-bearing table, eq. 7.2.2.2-3 (complex) and its magnitude.

    Attributes
    ----------
    freq_hz : (n_freq,) frequencies.
    blocked_force : (k, n_freq) complex ᴰW(ω) per axis [N or N m].
    magnitude : (k, n_freq) |ᴰW(ω)|.
    """

    freq_hz: FloatArray
    blocked_force: ComplexArray
    magnitude: FloatArray


def air_bearing_blocked_force(
    displacement: ArrayLike,
    freq_hz: ArrayLike,
    *,
    source_mass: ArrayLike,
    slider_mass: ArrayLike,
    damping: ArrayLike = 0.0,
    stiffness: ArrayLike = 0.0,
) -> AirBearingForce:
    """ᴰW(ω) = −ω²(ᴰM + ᴬM)X(ω) + jωC·X(ω) + K·X(ω), eq. 7.2.2.2-3 (eq. 7.2.2.2-2 without spring and
    damper); for one axis |ᴰW| = |X|·sqrt((K − ω²(ᴰM+ᴬM))² + ω²C²), eq. 7.2.2.2-4.

    Parameters
    ----------
    displacement : (n_freq,) or (k, n_freq) displacement spectrum X(ω) [m or rad] (complex).
    freq_hz : (n_freq,) frequencies [Hz].
    source_mass, slider_mass : ᴰM, ᴬM [kg or kg m²]: scalars, per-axis values (k,) or (k, k) matrices.
    damping : C [N s/m]; stiffness : K [N/m] of the spring and damper attached to the slider (same forms).
    """
    x = np.asarray(displacement)
    if not np.all(np.isfinite(x)):
        raise ValueError("displacement holds NaN or infinite values")
    x2 = x[None, :] if x.ndim == 1 else x
    if x2.ndim != 2:
        raise ValueError(f"displacement must be 1-D or (k, n_freq), got {x.shape}")
    f = _as_float("freq_hz", freq_hz)
    if f.shape != (x2.shape[1],):
        raise ValueError(f"freq_hz has shape {f.shape}, expected ({x2.shape[1]},) to match displacement")
    if np.any(f < 0):
        raise ValueError("freq_hz must be non-negative")
    k = x2.shape[0]
    M = _axis_matrix("source_mass", source_mass, k) + _axis_matrix("slider_mass", slider_mass, k)
    C = _axis_matrix("damping", damping, k)
    K = _axis_matrix("stiffness", stiffness, k)
    w = 2.0 * np.pi * f
    dyn = -(w**2)[:, None, None] * M[None] + 1j * w[:, None, None] * C[None] + K[None]  # (n_freq, k, k)
    wrench = np.einsum("fij,jf->if", dyn, x2.astype(np.complex128))
    if x.ndim == 1:
        wrench = wrench[:1]
    return AirBearingForce(
        freq_hz=f, blocked_force=np.asarray(wrench, dtype=np.complex128), magnitude=np.abs(wrench)
    )


AIR_BEARING_MAX_SAMPLES = 2**22
"""Longest record (samples per channel) :func:`air_bearing_blocked_force_series` transforms whole.

At 2²² samples one axis needs about 32 MB for its samples, 32 MB for its spectrum and as much for the
operator and the result: a few hundred MB for a 3-axis table, which a server can hold. Air-bearing tests
cover 0.1–10 Hz at low rates (2²² samples are 11.6 h at 100 Hz, 70 min at 1 kHz); longer records are to
be decimated or split first."""


@dataclass(frozen=True)
class AirBearingSeries:
    """Blocked-force time series on the air-bearing table (eq. 7.2.2.2-3 applied through the DFT).

    Attributes
    ----------
    force : (k, n) ᴰW(t) per axis [N for translations, N m for rotations].
    fs_hz : sample rate [Hz].
    method : the equation and how it was applied.
    """

    force: FloatArray
    fs_hz: float
    method: str


def _is_diagonal(m: FloatArray) -> bool:
    return bool(np.all(m == np.diag(np.diag(m))))


def air_bearing_blocked_force_series(
    displacement: ArrayLike,
    fs_hz: float,
    *,
    source_mass: ArrayLike,
    slider_mass: ArrayLike,
    damping: ArrayLike = 0.0,
    stiffness: ArrayLike = 0.0,
    max_samples: int = AIR_BEARING_MAX_SAMPLES,
) -> AirBearingSeries:
    """ᴰW(t) = IDFT(H(ω)·X(ω)), H(ω) = −ω²(ᴰM + ᴬM) + jωC + K (eq. 7.2.2.2-3), from a displacement
    time series over the whole record.

    ``X = numpy.fft.rfft(x)`` at ω_k = 2π·k·fs/n, :func:`air_bearing_blocked_force` applies H per
    frequency and ``numpy.fft.irfft`` returns to the time domain (numpy's e^{−jωt} forward transform, so
    d/dt ↔ jω). This is spectral differentiation: exact for content periodic in the record (an integer
    number of periods), otherwise the jump between the record's end and start leaks and −ω² amplifies it
    — detrend or window the record's ends before if that matters. For an even n the Nyquist bin keeps
    only the real part of H·X (the imaginary part of jωC·X there has no real time-domain counterpart).
    The whole record is transformed at once (H·X couples every sample with every other), so its length
    is bounded by ``max_samples`` (:data:`AIR_BEARING_MAX_SAMPLES`).

    Parameters
    ----------
    displacement : (n,) or (k, n) displacements x(t) [m, or rad for a rotation axis], real.
    fs_hz : sample rate [Hz].
    source_mass, slider_mass : ᴰM, ᴬM [kg, or kg m² for a rotation axis]: scalars, per-axis values (k,)
        or (k, k) matrices.
    damping : C [N s/m, N m s/rad]; stiffness : K [N/m, N m/rad] (same forms); default 0 (eq. 7.2.2.2-2
        without spring and damper).
    max_samples : refuse longer records (ValueError).

    Returns
    -------
    AirBearingSeries with ``force`` of shape (k, n) (k = 1 for a 1-D ``displacement``).
    """
    x = _as_float("displacement", displacement)
    x2 = x[None, :] if x.ndim == 1 else x
    if x2.ndim != 2 or x2.shape[1] < 1:
        raise ValueError(f"displacement must be (n,) or (k, n) with n ≥ 1, got shape {x.shape}")
    if not (np.isfinite(fs_hz) and fs_hz > 0):
        raise ValueError(f"fs_hz={fs_hz} must be a positive sample rate")
    k, n = x2.shape
    if n > max_samples:
        raise ValueError(
            f"the record has {n} samples per channel; the whole-record transform accepts at most "
            f"{max_samples}: decimate or split it"
        )
    m_total = _axis_matrix("source_mass", source_mass, k) + _axis_matrix("slider_mass", slider_mass, k)
    c = _axis_matrix("damping", damping, k)
    kk = _axis_matrix("stiffness", stiffness, k)
    freq = np.fft.rfftfreq(n, d=1.0 / fs_hz)
    out = np.empty((k, n), dtype=np.float64)
    if _is_diagonal(m_total) and _is_diagonal(c) and _is_diagonal(kk):
        # Uncoupled axes one at a time: the (n_freq, k, k) operator stack is never built.
        for i in range(k):
            spectrum = np.fft.rfft(x2[i])
            w = air_bearing_blocked_force(
                spectrum,
                freq,
                source_mass=m_total[i, i],
                slider_mass=0.0,
                damping=c[i, i],
                stiffness=kk[i, i],
            ).blocked_force[0]
            out[i] = np.fft.irfft(w, n=n)
    else:
        spectra = np.fft.rfft(x2, axis=1)
        w2 = air_bearing_blocked_force(
            spectra, freq, source_mass=m_total, slider_mass=0.0, damping=c, stiffness=kk
        ).blocked_force
        out[:] = np.fft.irfft(w2, n=n, axis=1)
    return AirBearingSeries(
        force=out, fs_hz=float(fs_hz), method="eq. 7.2.2.2-3 over the whole record (rfft/irfft)"
    )


# ----------------------------------------------------------------------------------------------------
# jig correction


def excitation_geometry_matrix(
    points_m: ArrayLike, *, reference_m: ArrayLike = (0.0, 0.0, 0.0)
) -> FloatArray:
    """The 6 × 3N matrix S of eq. 7.2.1.1-4 for N excitation points each hit along X, Y and Z:
    F_e = S·F_h with F_h = (F_h1x, F_h1y, F_h1z, F_h2x, …), i.e. S = [E … E; [r_1]× … [r_N]×]."""
    r = _as_float("points_m", points_m)
    if r.ndim != 2 or r.shape[1] != 3 or r.shape[0] < 1:
        raise ValueError(f"points_m must have shape (N, 3), got {r.shape}")
    ref = _as_float("reference_m", reference_m)
    if ref.shape != (3,):
        raise ValueError(f"reference_m must have 3 coordinates, got shape {ref.shape}")
    blocks = [np.vstack([np.eye(3), skew(p - ref)]) for p in r]
    return np.hstack(blocks)


@dataclass(frozen=True)
class JigCorrection:
    """Q(ω) = S·R#(ω), eq. 7.2.1.1-9.

    Attributes
    ----------
    freq_hz : (n_freq,) frequencies (as given).
    q : (n_freq, 6, 6) correction matrices; W(ω) = Q(ω)·F₁(ω) (eq. 7.2.1.1-8).
    rank : (n_freq,) numerical rank of R(ω) (6 for a usable measurement).
    condition_number : (n_freq,) σ_max/σ_min of R(ω).
    rcond : cut-off used by the pseudo-inverse.
    """

    freq_hz: FloatArray
    q: ComplexArray
    rank: NDArray[np.int64]
    condition_number: FloatArray
    rcond: float


def jig_correction_matrix(
    frf: ArrayLike,
    geometry: ArrayLike,
    freq_hz: ArrayLike,
    *,
    rcond: float = 1e-10,
) -> JigCorrection:
    """Jig/dynamometer correction Q(ω) = S·R#(ω) (eqs. 7.2.1.1-4…-9, App. III).

    Parameters
    ----------
    frf : (n_freq, 6, 3N) measured transfer matrices R(ω) from the 3N hammer/shaker inputs to the six
        dynamometer outputs (complex).
    geometry : (6, 3N) constant matrix S (e.g. :func:`excitation_geometry_matrix`).
    freq_hz : (n_freq,) frequencies [Hz].
    rcond : relative singular-value cut-off of the pseudo-inverse.

    R# is the Moore–Penrose pseudo-inverse (``numpy.linalg.pinv``, conjugate transpose) for every
    frequency; (RᵀR)⁻¹Rᵀ would invert a singular 3N × 3N matrix (see the module docstring).
    """
    R = np.asarray(frf)
    if not np.all(np.isfinite(R)):
        raise ValueError("frf holds NaN or infinite values")
    S = _as_float("geometry", geometry)
    if S.ndim != 2 or S.shape[0] != 6:
        raise ValueError(f"geometry must have shape (6, 3N), got {S.shape}")
    if R.ndim != 3 or R.shape[1:] != (6, S.shape[1]):
        raise ValueError(f"frf must have shape (n_freq, 6, {S.shape[1]}), got {R.shape}")
    f = _as_float("freq_hz", freq_hz)
    if f.shape != (R.shape[0],):
        raise ValueError(f"freq_hz has shape {f.shape}, expected ({R.shape[0]},)")
    if not (0 < rcond < 1):
        raise ValueError(f"rcond={rcond} must be in (0, 1)")
    Rc = R.astype(np.complex128)
    pinv = np.linalg.pinv(Rc, rcond=rcond)  # (n_freq, 3N, 6)
    q = np.einsum("ij,fjk->fik", S.astype(np.complex128), pinv)
    sv = np.linalg.svd(Rc, compute_uv=False)
    rank = np.sum(sv > rcond * sv[:, :1], axis=1).astype(np.int64)
    with np.errstate(divide="ignore"):
        cond = np.where(sv[:, -1] > 0, sv[:, 0] / sv[:, -1], np.inf)
    return JigCorrection(
        freq_hz=f,
        q=np.asarray(q, dtype=np.complex128),
        rank=rank,
        condition_number=np.asarray(cond, dtype=np.float64),
        rcond=rcond,
    )


def apply_jig_correction(q: ArrayLike, spectrum: ArrayLike) -> ComplexArray:
    """W(ω) = Q(ω)·F₁(ω) per frequency (eq. 7.2.1.1-8).

    Parameters
    ----------
    q : (n_freq, 6, 6) correction matrices, or (n_freq, 6) per-axis gains (the paddle-drive case of
        §10.4.3.3 applies the measured gain per axis).
    spectrum : (6, n_freq) dynamometer output spectrum F₁(ω).
    """
    Q = np.asarray(q)
    X = np.asarray(spectrum)
    if X.ndim != 2 or X.shape[0] != 6:
        raise ValueError(f"spectrum must have shape (6, n_freq), got {X.shape}")
    if not (np.all(np.isfinite(Q)) and np.all(np.isfinite(X))):
        raise ValueError("q or spectrum holds NaN or infinite values")
    n = X.shape[1]
    if Q.shape == (n, 6, 6):
        return np.asarray(np.einsum("fij,jf->if", Q, X), dtype=np.complex128)
    if Q.shape == (n, 6):
        return np.asarray(Q.T * X, dtype=np.complex128)
    raise ValueError(f"q must have shape ({n}, 6, 6) or ({n}, 6), got {Q.shape}")
