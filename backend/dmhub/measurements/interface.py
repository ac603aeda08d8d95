"""Derive the interface recording (Fx, Fy, Fz [N], Mx, My, Mz [N m]) from sensor channels.

Methods (the science is in :mod:`dmhub.science.sensors`):

* ``kistler``, ``sensors``, ``plane_shift``: force sensors (eqs. 7.2.1.1-1/-3, F = Σf_i, T = Σ r_i × f_i);
* ``spring_table``: six accelerations of the spring-suspended table's interface,
  ᴰW = (ᵀM_S + ᴰM_S)·A (eq. 7.2.2.1-2), ᴰM_S from the equipment's mass properties (eq. II.1-38), ᵀM_S
  from the request or the campaign set-up's ``table_mass_properties``;
* ``air_bearing``: laser displacements of the air-bearing table per axis (1-D or 2-D tables: e.g. Fx, Fy,
  Mz), ᴰW(t) = IDFT((−ω²(ᴰM + ᴬM) + jωC + K)·X(ω)) (eq. 7.2.2.2-3); the output holds the requested axes
  only.

All but ``air_bearing`` are linear and instantaneous, so they are applied block by block on the time
series before any FFT (§10.3.3.3), streaming from the stored recording into a new canonical blob: never
the whole record in memory. ``air_bearing`` is a frequency-domain operator applied to the whole record at
once; it refuses records longer than :data:`AIR_BEARING_MAX_SAMPLES` samples per channel (2²², 11.6 h at
100 Hz; the method serves 0.1–10 Hz tests at low sample rates).

Voltage channels of force sensors take their sensitivity from the request's ``sensitivities`` or, for a
channel not listed there, from the campaign set-up's ``sensitivities``, matched by the channel's sensor
and axis (exactly one entry must match; pC/N entries use the set-up's ``amplifier_gain_mv_per_pc``).
"""

from __future__ import annotations

import uuid
from collections.abc import Callable, Iterator, Sequence
from typing import Annotated, Any, Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy.orm import Session

from dmhub import __version__
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobInfo, BlobStore
from dmhub.equipment.models import Equipment
from dmhub.equipment.schemas import MassProperties
from dmhub.ingest import canonical
from dmhub.ingest.base import (
    ArraySource,
    BlockSource,
    ChannelInfo,
    IngestError,
    RawChannel,
    RawLayout,
    RecordingData,
)
from dmhub.ingest.resolve import resolve_layout
from dmhub.measurements.models import Campaign, Recording, RecordingChannel
from dmhub.measurements.schemas import KistlerGeometry, SignedSensitivity
from dmhub.science import mass as sci_mass
from dmhub.science import sensors

Vector3 = Annotated[list[float], Field(min_length=3, max_length=3)]
SensorTriple = Annotated[
    list[str], Field(min_length=3, max_length=3, description="channels Fx_i, Fy_i, Fz_i")
]

OUTPUT = (
    ("Fx", "force", "N", "x"),
    ("Fy", "force", "N", "y"),
    ("Fz", "force", "N", "z"),
    ("Mx", "torque", "N m", "rx"),
    ("My", "torque", "N m", "ry"),
    ("Mz", "torque", "N m", "rz"),
)
OutputChannel = tuple[str, str, str, str]
Axis = Literal["x", "y", "z", "rx", "ry", "rz"]
AXES: tuple[str, ...] = ("x", "y", "z", "rx", "ry", "rz")

AIR_BEARING_MAX_SAMPLES = sensors.AIR_BEARING_MAX_SAMPLES
"""Longest recording (samples per channel) the ``air_bearing`` method accepts: it transforms the whole
record at once (see :func:`dmhub.science.sensors.air_bearing_blocked_force_series`)."""


class ChannelSensitivity(BaseModel):
    """Volts → newtons for one voltage channel (§7.2.1.1): F = V / (S·1e-3·gain) for a voltage sensor
    [mV/N], F = V / (S_q·G·1e-3·gain) for a piezo sensor [pC/N] with a charge amplifier [mV/pC]. A
    sensitivity may be negative (its sign is the sensor's polarity, e.g. −7.8 pC/N for Fx of a Kistler
    9253B): it flips the sign of the force; zero is refused."""

    model_config = ConfigDict(extra="forbid")

    channel: str
    sensitivity_mv_per_n: SignedSensitivity | None = Field(
        default=None, description="voltage sensor [mV/N]; finite, non-zero, the sign is the polarity"
    )
    sensitivity_pc_per_n: SignedSensitivity | None = Field(
        default=None,
        description="piezo sensor [pC/N]; finite, non-zero, the sign is the polarity (e.g. -7.8 pC/N)",
    )
    charge_gain_mv_per_pc: float | None = Field(default=None, gt=0)
    gain: float = Field(default=1.0, gt=0)

    def newtons_per_volt(self) -> float:
        try:
            scaling = sensors.voltage_to_force(
                np.ones(1),
                sensitivity_mv_per_n=self.sensitivity_mv_per_n,
                sensitivity_pc_per_n=self.sensitivity_pc_per_n,
                charge_gain_mv_per_pc=self.charge_gain_mv_per_pc,
                gain=self.gain,
            )
        except ValueError as err:
            raise _problem(f"sensitivity of '{self.channel}': {err}", "sensitivities") from None
        return float(scaling.values_si[0])


class AirBearingAxis(BaseModel):
    """One axis of the air-bearing table (§7.2.2.2): the displacement channel measuring it and the masses,
    damping and stiffness of eq. 7.2.2.2-3 along it (translation: kg, N s/m, N/m; rotation: kg m²,
    N m s/rad, N m/rad)."""

    model_config = ConfigDict(extra="forbid")

    axis: Axis = Field(description="x, y, z (force Fx, Fy, Fz) or rx, ry, rz (torque Mx, My, Mz)")
    channel: str = Field(description="displacement channel [m] for x/y/z, angle channel [rad] for rx/ry/rz")
    slider_mass: float = Field(
        ge=0, description="ᴬM: slider mass [kg] (x/y/z) or its inertia about the axis [kg m²] (rx/ry/rz)"
    )
    source_mass: float | None = Field(
        default=None,
        gt=0,
        description="ᴰM [kg or kg m²]; default: from the equipment's mass properties, m for x/y/z and the "
        "diagonal of the inertia about the interface reference point for rx/ry/rz",
    )
    damping: float = Field(default=0.0, ge=0, description="C [N s/m or N m s/rad]")
    stiffness: float = Field(default=0.0, ge=0, description="K [N/m or N m/rad]")


class InterfaceRequest(BaseModel):
    """How to combine the sensor channels of a recording into the interface's components."""

    model_config = ConfigDict(extra="forbid")

    method: Literal["kistler", "sensors", "plane_shift", "spring_table", "air_bearing"] = Field(
        description="kistler: four 3-axis sensors, eq. 7.2.1.1-1; sensors: N 3-axis sensors at stated positions "
        "(F = Σf_i, T = Σ r_i × f_i); plane_shift: a dynamometer's sensor-plane output moved to the interface, "
        "eq. 7.2.1.1-3; spring_table: six interface accelerations, ᴰW = (ᵀM_S + ᴰM_S)·A, eq. 7.2.2.1-2; "
        "air_bearing: displacements per axis, ᴰW = −ω²(ᴰM + ᴬM)X + jωC·X + K·X, eq. 7.2.2.2-3 (whole record, "
        f"at most {AIR_BEARING_MAX_SAMPLES} samples per channel; only the requested axes are output)"
    )
    sensor_channels: list[SensorTriple] | None = Field(
        default=None, description="per sensor the channel names of its x, y, z forces (kistler, sensors)"
    )
    plane_channels: Annotated[list[str], Field(min_length=6, max_length=6)] | None = Field(
        default=None,
        description="channels Fxp, Fyp, Fzp [N] (quantity force), Txp, Typ, Tzp [N m] (quantity torque) "
        "(plane_shift)",
    )
    geometry: KistlerGeometry | None = Field(default=None, description="a, b, h, d; default: the campaign's")
    positions_m: list[Vector3] | None = Field(
        default=None, description="sensor positions; default: the campaign's"
    )
    reference_m: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], description="torque reference point [m]"
    )
    sensitivities: list[ChannelSensitivity] = Field(
        default_factory=list,
        description="volts → newtons for sensor channels recorded as voltages (kistler, sensors; refused "
        "with the other methods); a voltage channel not listed takes the campaign set-up's sensitivity of "
        "its sensor and axis",
    )
    acceleration_channels: Annotated[list[str], Field(min_length=6, max_length=6)] | None = Field(
        default=None,
        description="spring_table: channels A_x, A_y, A_z [m/s²], α_x, α_y, α_z [rad/s²] of the table "
        "interface (quantity acceleration)",
    )
    table_mass_properties: MassProperties | None = Field(
        default=None,
        description="spring_table: the table's mass, centre of mass and inertia about the interface "
        "reference point's axes (ᵀM_S); default: the campaign set-up's table_mass_properties",
    )
    source_mass_properties: MassProperties | None = Field(
        default=None,
        description="spring_table, air_bearing: the device's mass properties (ᴰM_S); default: the "
        "equipment's mass_properties",
    )
    air_bearing_axes: Annotated[list[AirBearingAxis], Field(min_length=1, max_length=6)] | None = Field(
        default=None, description="air_bearing: the measured axes (1-D table: one; 2-D table: e.g. x, y, rz)"
    )


class _CombinedSource:
    """A block source computing the six components from the input recording's blocks."""

    def __init__(
        self,
        rec: RecordingData,
        rows_in: list[int],
        combine: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    ):
        self.rec = rec
        self.rows_in = rows_in
        self.combine = combine

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]:
        for block in self.rec.iter_blocks(max_samples, start=start, stop=stop):
            six = self.combine(np.asarray(block[self.rows_in], dtype=np.float64))
            yield six[list(rows)]


def _problem(detail: str, field: str) -> ProblemError:
    return ProblemError(422, detail, errors=[{"loc": ["body", field], "msg": detail}])


def _campaign_sensitivity(info: ChannelInfo, setup: dict[str, Any], field: str) -> ChannelSensitivity:
    """The campaign set-up's sensitivity of the sensor and axis that the voltage channel ``info`` records.

    Matched by the channel's ``sensor`` and ``axis`` (as stored with the recording: inferred from names
    such as ``1x`` or set in the upload's mapping step) against the set-up's ``sensor`` and ``axis``,
    exactly; no match, several matches or a torque sensitivity are refused (give it in the request)."""
    ask = f"channel '{info.name}' is a voltage: give its sensitivity in 'sensitivities'"
    entries: list[dict[str, Any]] = list(setup.get("sensitivities") or [])
    if not entries:
        raise _problem(f"{ask} (the campaign's set-up lists no sensitivities)", field)
    if info.sensor is None or info.axis not in ("x", "y", "z"):
        lacks = "no sensor" if info.sensor is None else "no axis x, y or z"
        raise _problem(
            f"{ask} (the campaign's set-up sensitivities are matched by sensor and axis, and this channel "
            f"states {lacks}; set them in the upload's mapping step)",
            field,
        )
    where = f"sensor '{info.sensor}' axis {info.axis}"
    found = [e for e in entries if str(e.get("sensor")) == info.sensor and e.get("axis") == info.axis]
    if not found:
        listed = ", ".join(sorted({f"'{e.get('sensor')}' {e.get('axis')}" for e in entries}))
        raise _problem(f"{ask} (the campaign's set-up has none for {where}; it lists {listed})", field)
    if len(found) > 1:
        raise _problem(
            f"{ask}: the campaign's set-up has {len(found)} sensitivities for {where}", "sensitivities"
        )
    value, unit = float(found[0]["value"]), str(found[0]["unit"])
    if unit == "mV/N":
        return ChannelSensitivity(channel=info.name, sensitivity_mv_per_n=value)
    if unit == "V/N":
        return ChannelSensitivity(channel=info.name, sensitivity_mv_per_n=value * 1e3)
    if unit == "pC/N":
        gain = setup.get("amplifier_gain_mv_per_pc")
        if gain is None:
            raise _problem(
                f"{ask}: the campaign's set-up gives {where} in pC/N but no amplifier_gain_mv_per_pc",
                "sensitivities",
            )
        return ChannelSensitivity(
            channel=info.name, sensitivity_pc_per_n=value, charge_gain_mv_per_pc=float(gain)
        )
    raise _problem(
        f"{ask}: the campaign's set-up gives {where} in {unit}, a torque sensitivity, for a force channel",
        "sensitivities",
    )


def _rows(
    rec: RecordingData,
    names: Sequence[str],
    field: str,
    sensitivities: Sequence[ChannelSensitivity] = (),
    setup: dict[str, Any] | None = None,
) -> tuple[list[int], NDArray[np.float64], list[dict[str, Any]]]:
    """Row of each named channel, the factor that turns it into newtons (1 for force channels) and, for
    provenance, the sensitivities applied (from the request, else from the campaign ``setup``)."""
    rows = []
    scale = np.ones(len(names))
    used: list[dict[str, Any]] = []
    by_name = {c.name: i for i, c in enumerate(rec.channels)}
    given = {s.channel: s for s in sensitivities}
    unused = sorted(set(given) - set(names))
    if unused:
        raise _problem(
            f"sensitivities given for channels that are not used: {', '.join(unused)}", "sensitivities"
        )
    for k, name in enumerate(names):
        if name not in by_name:
            raise _problem(f"channel '{name}' is not in the recording (it has {', '.join(by_name)})", field)
        info = rec.channels[by_name[name]]
        if field == "sensor_channels":
            if info.quantity == "voltage" and name in given:
                scale[k] = given[name].newtons_per_volt()
                used.append({**given[name].model_dump(), "origin": "request"})
            elif info.quantity == "voltage" and setup is not None:
                found = _campaign_sensitivity(info, setup, field)
                scale[k] = found.newtons_per_volt()
                used.append(
                    {
                        **found.model_dump(),
                        "origin": f"campaign set-up (sensor '{info.sensor}', axis {info.axis})",
                    }
                )
            elif info.quantity == "voltage":
                raise _problem(
                    f"channel '{name}' is a voltage: give its sensitivity in 'sensitivities'", field
                )
            elif info.quantity != "force":
                raise _problem(f"channel '{name}' is {info.quantity}, not a force", field)
            elif name in given:
                raise _problem(
                    f"channel '{name}' is already a force; it takes no sensitivity", "sensitivities"
                )
        rows.append(by_name[name])
    return rows, scale, used


def _no_sensitivities(req: InterfaceRequest) -> None:
    if req.sensitivities:
        raise _problem(
            f"sensitivities convert force-sensor voltages (methods kistler, sensors); {req.method} takes "
            "no sensitivities",
            "sensitivities",
        )


def _distinct(names: Sequence[str], what: str, field: str) -> None:
    repeated = sorted({n for n in names if list(names).count(n) > 1})
    if repeated:
        raise _problem(f"{what} {', '.join(repr(n) for n in repeated)} given more than once", field)


def _mass_matrix(props: dict[str, Any], field: str, what: str) -> sci_mass.StaticMass:
    """M_S of eq. II.1-38 from stored or requested mass properties (as :class:`MassProperties`)."""
    about = "centre_of_mass" if props.get("inertia_about", "cg") == "cg" else "reference_point"
    try:
        return sci_mass.static_mass_matrix(
            float(props["mass_kg"]),
            props["cg_m"],
            props["inertia_kgm2"],
            inertia_about=about,  # type: ignore[arg-type]
        )
    except (KeyError, TypeError, ValueError) as err:
        raise _problem(f"the mass properties of {what} are not usable: {err}", field) from None


def _source_mass_properties(req: InterfaceRequest, equipment: Equipment | None) -> tuple[dict[str, Any], str]:
    """ᴰM's mass properties: the request's ``source_mass_properties``, else the equipment's."""
    if req.source_mass_properties is not None:
        return req.source_mass_properties.model_dump(), "request"
    if equipment is None or not equipment.mass_properties:
        who = f"equipment '{equipment.name}'" if equipment is not None else "the equipment"
        raise _problem(
            f"{who} has no mass_properties (mass_kg, cg_m, inertia_kgm2, inertia_about), needed for the source "
            f"mass of {req.method}: set them on the equipment or give source_mass_properties",
            "source_mass_properties",
        )
    return dict(equipment.mass_properties), f"equipment {equipment.id}"


def build_combination(
    req: InterfaceRequest, rec: RecordingData, campaign: Campaign, equipment: Equipment | None = None
) -> tuple[list[int], Callable[[NDArray[np.float64]], NDArray[np.float64]], dict[str, Any]]:
    """Input rows, the block-wise combination (inputs → six components) and the provenance parameters of
    the instantaneous methods (all but ``air_bearing``)."""
    setup = campaign.setup or {}
    if req.method in ("kistler", "plane_shift"):
        geometry = req.geometry or (
            KistlerGeometry.model_validate(setup["geometry"]) if setup.get("geometry") else None
        )
        if geometry is None:
            raise _problem(
                "give the dynamometer geometry (a, b, h, d): the campaign's set-up has none", "geometry"
            )
    if req.method == "kistler":
        if not req.sensor_channels or len(req.sensor_channels) != 4:
            raise _problem("kistler needs exactly 4 sensors of 3 channels each", "sensor_channels")
        names = [c for triple in req.sensor_channels for c in triple]
        rows, scale, used = _rows(rec, names, "sensor_channels", req.sensitivities, setup)
        g = geometry  # type: ignore[possibly-undefined]

        def combine(x: NDArray[np.float64]) -> NDArray[np.float64]:
            f = (x * scale[:, None]).reshape(4, 3, -1)
            return sensors.combine_kistler(f, a_m=g.a_m, b_m=g.b_m, h_m=g.h_m, d_m=g.d_m).stacked()

        params = {
            "method": "eq. 7.2.1.1-1",
            "geometry": g.model_dump(),
            "sensor_channels": req.sensor_channels,
            "sensitivities": used,
        }
        return rows, combine, params
    if req.method == "sensors":
        if not req.sensor_channels:
            raise _problem("give the channels of each sensor", "sensor_channels")
        positions = req.positions_m or setup.get("sensor_positions_m")
        if not positions or len(positions) != len(req.sensor_channels):
            raise _problem(
                f"give one position per sensor ({len(req.sensor_channels)}); the campaign's set-up has "
                f"{len(positions) if positions else 'none'}",
                "positions_m",
            )
        names = [c for triple in req.sensor_channels for c in triple]
        rows, scale, used = _rows(rec, names, "sensor_channels", req.sensitivities, setup)
        n = len(req.sensor_channels)
        pos = np.asarray(positions, dtype=np.float64)
        ref = np.asarray(req.reference_m, dtype=np.float64)

        def combine(x: NDArray[np.float64]) -> NDArray[np.float64]:
            return sensors.combine_sensors(
                (x * scale[:, None]).reshape(n, 3, -1), pos, reference_m=ref
            ).stacked()

        params = {
            "method": "F = sum f_i, T = sum r_i x f_i",
            "positions_m": pos.tolist(),
            "reference_m": req.reference_m,
            "sensor_channels": req.sensor_channels,
            "sensitivities": used,
        }
        return rows, combine, params
    if req.method == "spring_table":
        return _spring_table(req, rec, setup, equipment)
    if req.method != "plane_shift":
        raise _problem(f"method {req.method} is not an instantaneous combination", "method")
    if not req.plane_channels:
        raise _problem("give the six sensor-plane channels Fxp, Fyp, Fzp, Txp, Typ, Tzp", "plane_channels")
    _no_sensitivities(req)
    _distinct(req.plane_channels, "channel", "plane_channels")
    rows, _, _ = _rows(rec, req.plane_channels, "plane_channels")
    for k, row in enumerate(rows):
        info = rec.channels[row]
        label = PLANE_INPUTS[k]
        want, unit = ("force", "N") if k < 3 else ("torque", "N m")
        if info.quantity != want:
            raise _problem(
                f"channel '{info.name}' ({label}) is {info.quantity} in {info.si_unit}, not a {want} in {unit}: "
                "plane_shift moves the dynamometer's sensor-plane forces and torques (record them as such, "
                "or combine the sensor voltages with kistler and their sensitivities)",
                "plane_channels",
            )
    g = geometry  # type: ignore[possibly-undefined]

    def combine(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return sensors.kistler_plane_shift(x[:3], x[3:], h_m=g.h_m, d_m=g.d_m).stacked()

    return (
        rows,
        combine,
        {"method": "eq. 7.2.1.1-3", "geometry": g.model_dump(), "plane_channels": req.plane_channels},
    )


PLANE_INPUTS = ("Fxp", "Fyp", "Fzp", "Txp", "Typ", "Tzp")

SPRING_TABLE_INPUTS = (
    ("A_x", "m/s^2"),
    ("A_y", "m/s^2"),
    ("A_z", "m/s^2"),
    ("alpha_x", "rad/s^2"),
    ("alpha_y", "rad/s^2"),
    ("alpha_z", "rad/s^2"),
)


def _spring_table(
    req: InterfaceRequest, rec: RecordingData, setup: dict[str, Any], equipment: Equipment | None
) -> tuple[list[int], Callable[[NDArray[np.float64]], NDArray[np.float64]], dict[str, Any]]:
    """ᴰW = (ᵀM_S + ᴰM_S)·A, eq. 7.2.2.1-2, block by block (linear and instantaneous)."""
    _no_sensitivities(req)
    field = "acceleration_channels"
    if not req.acceleration_channels:
        raise _problem(
            "spring_table needs the six acceleration channels A_x, A_y, A_z [m/s²], α_x, α_y, α_z [rad/s²]",
            field,
        )
    _distinct(req.acceleration_channels, "channel", field)
    rows, _, _ = _rows(rec, req.acceleration_channels, field)
    for (label, want), row in zip(SPRING_TABLE_INPUTS, rows, strict=True):
        info = rec.channels[row]
        if info.quantity != "acceleration" or info.si_unit != want:
            raise _problem(
                f"channel '{info.name}' ({label}) is {info.quantity} in {info.si_unit}, not an acceleration in "
                f"{want}",
                field,
            )
    if req.table_mass_properties is not None:
        table_props, table_origin = req.table_mass_properties.model_dump(), "request"
    elif setup.get("table_mass_properties"):
        table_props, table_origin = dict(setup["table_mass_properties"]), "campaign set-up"
    else:
        raise _problem(
            "spring_table needs the table's mass properties (ᵀM_S): give table_mass_properties (mass_kg, "
            "cg_m, inertia_kgm2, inertia_about) or set them in the campaign's set-up",
            "table_mass_properties",
        )
    table = _mass_matrix(table_props, "table_mass_properties", "the table").matrix
    source_props, source_origin = _source_mass_properties(req, equipment)
    source = _mass_matrix(source_props, "source_mass_properties", "the equipment").matrix

    def combine(x: NDArray[np.float64]) -> NDArray[np.float64]:
        w = sensors.spring_table_blocked_force(x, table_mass=table, source_mass=source).wrench
        return np.asarray(w, dtype=np.float64)

    params = {
        "method": "eq. 7.2.2.1-2: W = (T_M_S + D_M_S) A, static masses of eq. II.1-38",
        "acceleration_channels": req.acceleration_channels,
        "table_mass_properties": table_props,
        "table_mass_origin": table_origin,
        "table_mass_matrix": table.tolist(),
        "source_mass_properties": source_props,
        "source_mass_origin": source_origin,
        "source_mass_matrix": source.tolist(),
        "mass_matrix_units": {
            "rows": ["N"] * 3 + ["N m"] * 3,
            "columns": [u for _, u in SPRING_TABLE_INPUTS],
        },
    }
    return rows, combine, params


def _air_bearing(
    req: InterfaceRequest, rec: RecordingData, equipment: Equipment | None
) -> tuple[list[OutputChannel], BlockSource, dict[str, Any]]:
    """ᴰW(t) = IDFT(H·X), H = −ω²(ᴰM + ᴬM) + jωC + K per axis (eq. 7.2.2.2-3), over the whole record."""
    _no_sensitivities(req)
    field = "air_bearing_axes"
    if not req.air_bearing_axes:
        raise _problem(
            "air_bearing needs the measured axes: give air_bearing_axes (axis, channel, slider_mass, …)",
            field,
        )
    _distinct([a.axis for a in req.air_bearing_axes], "axis", field)
    _distinct([a.channel for a in req.air_bearing_axes], "channel", field)
    limit = AIR_BEARING_MAX_SAMPLES
    if rec.n_samples > limit:
        raise _problem(
            f"the air_bearing method transforms the whole record at once and accepts at most {limit} samples "
            f"per channel; this recording has {rec.n_samples} ({rec.duration_s:.6g} s at {rec.fs_hz:g} Hz): "
            "decimate or split it",
            "method",
        )
    axes = sorted(req.air_bearing_axes, key=lambda a: AXES.index(a.axis))
    names = [a.channel for a in axes]
    rows, _, _ = _rows(rec, names, field)
    for a, row in zip(axes, rows, strict=True):
        info = rec.channels[row]
        want_q, want_u = ("angle", "rad") if a.axis.startswith("r") else ("displacement", "m")
        if info.quantity != want_q or info.si_unit != want_u:
            raise _problem(
                f"channel '{info.name}' for axis {a.axis} is {info.quantity} in {info.si_unit}, not "
                f"{'an angle' if want_q == 'angle' else 'a displacement'} in {want_u}",
                field,
            )
    params: dict[str, Any] = {
        "method": "eq. 7.2.2.2-3: W = -w^2 (D_M + A_M) X + j w C X + K X, whole record (rfft/irfft)",
        "max_samples": limit,
    }
    diagonal = np.zeros(6)
    if any(a.source_mass is None for a in axes):
        # m for x, y, z and the inertia about the interface reference point's axes for rx, ry, rz: the
        # diagonal of M_S (eq. II.1-38).
        props, origin = _source_mass_properties(req, equipment)
        static = _mass_matrix(props, "source_mass_properties", "the equipment").matrix
        diagonal = np.diag(static)
        params.update(
            source_mass_properties=props, source_mass_origin=origin, source_mass_matrix=static.tolist()
        )
    source_mass = [
        a.source_mass if a.source_mass is not None else float(diagonal[AXES.index(a.axis)]) for a in axes
    ]
    data = np.asarray(rec.select(names).to_array(), dtype=np.float64)
    try:
        series = sensors.air_bearing_blocked_force_series(
            data,
            rec.fs_hz,
            source_mass=source_mass,
            slider_mass=[a.slider_mass for a in axes],
            damping=[a.damping for a in axes],
            stiffness=[a.stiffness for a in axes],
            max_samples=limit,
        )
    except ValueError as err:
        raise _problem(f"air_bearing: {err}", field) from None
    del data
    outputs = [OUTPUT[AXES.index(a.axis)] for a in axes]
    params["axes"] = [
        {
            **a.model_dump(),
            "source_mass": m,
            "source_mass_origin": "request" if a.source_mass is not None else "mass properties",
            "output": out[0],
        }
        for a, m, out in zip(axes, source_mass, outputs, strict=True)
    ]
    params["mass_matrix"] = np.diag(
        np.asarray(source_mass) + np.asarray([a.slider_mass for a in axes])
    ).tolist()
    return outputs, ArraySource([series.force[i] for i in range(len(axes))]), params


def plan_derivation(
    req: InterfaceRequest, rec: RecordingData, campaign: Campaign, equipment: Equipment | None = None
) -> tuple[list[OutputChannel], BlockSource, dict[str, Any]]:
    """Output channels, the block source computing them and the provenance parameters."""
    if req.method == "air_bearing":
        return _air_bearing(req, rec, equipment)
    rows, combine, params = build_combination(req, rec, campaign, equipment)
    return list(OUTPUT), _CombinedSource(rec, rows, combine), params


def derive_interface_recording(
    *,
    session: Session,
    blobs: BlobStore,
    source: Recording,
    campaign: Campaign,
    request: InterfaceRequest,
    actor_id: uuid.UUID | None,
) -> Recording:
    rec = canonical.read_canonical(blobs.path_for(source.content_sha256), filename=source.original_filename)
    equipment = session.get(Equipment, campaign.equipment_id)
    outputs, block_source, params = plan_derivation(request, rec, campaign, equipment)
    layout = RawLayout(
        file=f"{source.original_filename} (interface)",
        format="derived",
        raw_channels=tuple(
            RawChannel(key=name, name=name, unit=unit, quantity=q, axis=axis, n_samples=rec.n_samples)
            for name, q, unit, axis in outputs
        ),
        source=block_source,
        n_samples=rec.n_samples,
        fs_hz=rec.fs_hz,
        fs_origin="input recording",
        t0_s=rec.t0_s,
        start_time=rec.start_time,
    )
    try:
        derived = resolve_layout(layout)
        fh, tmp = blobs.temporary_file()
        try:
            with fh:
                summary = canonical.write_canonical(derived, fh)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
    except (IngestError, ValueError) as err:
        raise ProblemError(422, f"the interface components could not be computed: {err}") from None
    blob: BlobInfo = blobs.adopt(tmp)
    what = (
        "interface 6 components"
        if len(outputs) == len(OUTPUT)
        else f"interface {', '.join(name for name, *_ in outputs)}"
    )
    try:
        recording = Recording(
            run_id=source.run_id,
            kind="interface",
            original_filename=f"{source.original_filename.rsplit('.', 1)[0]} ({what})",
            source_format="derived",
            fs_hz=derived.fs_hz,
            n_samples=derived.n_samples,
            t0_s=derived.t0_s,
            start_time=derived.start_time,
            content_sha256=blob.sha256,
            original_sha256=None,
            size_bytes=blob.size_bytes,
            sample_layout=canonical.sample_layout(blobs.path_for(blob.sha256)),
            source_metadata={"derived_from": str(source.id)},
            provenance={
                "software": f"dmhub {__version__}",
                "inputs": [{"recording_id": str(source.id), "content_sha256": source.content_sha256}],
                "parameters": params,
                "summary": {"min": summary.min, "max": summary.max, "mean": summary.mean, "rms": summary.rms},
            },
            created_by_id=actor_id,
            channels=[
                RecordingChannel(
                    index=i,
                    name=name,
                    quantity=q,
                    unit=unit,
                    original_unit=unit,
                    scale_to_si=1.0,
                    sensor=None,
                    axis=axis,
                )
                for i, (name, q, unit, axis) in enumerate(outputs)
            ],
        )
        session.add(recording)
        session.flush()
    except BaseException:
        if blob.created:
            blobs.delete(blob.sha256)
        raise
    return recording
