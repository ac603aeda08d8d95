"""Derive the 6-component interface recording (Fx, Fy, Fz [N], Mx, My, Mz [N m]) from sensor channels.

The combination is linear and instantaneous, so it is applied block by block on the time series before
any FFT (§10.3.3.3), streaming from the stored recording into a new canonical blob: never the whole record
in memory. The science is in :mod:`dmhub.science.sensors` (eqs. 7.2.1.1-1/-3, F = Σf_i, T = Σ r_i × f_i).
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
from dmhub.ingest import canonical
from dmhub.ingest.base import IngestError, RawChannel, RawLayout, RecordingData, resolve_layout
from dmhub.measurements.models import Campaign, Recording, RecordingChannel
from dmhub.measurements.schemas import KistlerGeometry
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


class ChannelSensitivity(BaseModel):
    """Volts → newtons for one voltage channel (§7.2.1.1): F = V / (S·1e-3·gain) for a voltage sensor
    [mV/N], F = V / (S_q·G·1e-3·gain) for a piezo sensor [pC/N] with a charge amplifier [mV/pC]."""

    model_config = ConfigDict(extra="forbid")

    channel: str
    sensitivity_mv_per_n: float | None = Field(default=None, gt=0)
    sensitivity_pc_per_n: float | None = Field(default=None, gt=0)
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


class InterfaceRequest(BaseModel):
    """How to combine the sensor channels of a recording into the interface's six components."""

    model_config = ConfigDict(extra="forbid")

    method: Literal["kistler", "sensors", "plane_shift"] = Field(
        description="kistler: four 3-axis sensors, eq. 7.2.1.1-1; sensors: N 3-axis sensors at stated positions "
        "(F = Σf_i, T = Σ r_i × f_i); plane_shift: a dynamometer's sensor-plane output moved to the interface, "
        "eq. 7.2.1.1-3"
    )
    sensor_channels: list[SensorTriple] | None = Field(
        default=None, description="per sensor the channel names of its x, y, z forces (kistler, sensors)"
    )
    plane_channels: Annotated[list[str], Field(min_length=6, max_length=6)] | None = Field(
        default=None, description="channels Fxp, Fyp, Fzp, Txp, Typ, Tzp (plane_shift)"
    )
    geometry: KistlerGeometry | None = Field(default=None, description="a, b, h, d; default: the campaign's")
    positions_m: list[Vector3] | None = Field(
        default=None, description="sensor positions; default: the campaign's"
    )
    reference_m: Vector3 = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], description="torque reference point [m]"
    )
    sensitivities: list[ChannelSensitivity] = Field(
        default_factory=list, description="volts → newtons for sensor channels recorded as voltages"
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


def _rows(
    rec: RecordingData, names: Sequence[str], field: str, sensitivities: Sequence[ChannelSensitivity] = ()
) -> tuple[list[int], NDArray[np.float64]]:
    """Row of each named channel and the factor that turns it into newtons (1 for force channels)."""
    rows = []
    scale = np.ones(len(names))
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
    return rows, scale


def build_combination(
    req: InterfaceRequest, rec: RecordingData, campaign: Campaign
) -> tuple[list[int], Callable[[NDArray[np.float64]], NDArray[np.float64]], dict[str, Any]]:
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
        rows, scale = _rows(rec, names, "sensor_channels", req.sensitivities)
        g = geometry  # type: ignore[possibly-undefined]

        def combine(x: NDArray[np.float64]) -> NDArray[np.float64]:
            f = (x * scale[:, None]).reshape(4, 3, -1)
            return sensors.combine_kistler(f, a_m=g.a_m, b_m=g.b_m, h_m=g.h_m, d_m=g.d_m).stacked()

        params = {
            "method": "eq. 7.2.1.1-1",
            "geometry": g.model_dump(),
            "sensor_channels": req.sensor_channels,
            "sensitivities": [s.model_dump() for s in req.sensitivities],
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
        rows, scale = _rows(rec, names, "sensor_channels", req.sensitivities)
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
            "sensitivities": [s.model_dump() for s in req.sensitivities],
        }
        return rows, combine, params
    if not req.plane_channels:
        raise _problem("give the six sensor-plane channels Fxp, Fyp, Fzp, Txp, Typ, Tzp", "plane_channels")
    rows, _ = _rows(rec, req.plane_channels, "plane_channels")
    g = geometry  # type: ignore[possibly-undefined]

    def combine(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return sensors.kistler_plane_shift(x[:3], x[3:], h_m=g.h_m, d_m=g.d_m).stacked()

    return (
        rows,
        combine,
        {"method": "eq. 7.2.1.1-3", "geometry": g.model_dump(), "plane_channels": req.plane_channels},
    )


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
    rows, combine, params = build_combination(request, rec, campaign)
    layout = RawLayout(
        file=f"{source.original_filename} (interface)",
        format="derived",
        raw_channels=tuple(
            RawChannel(key=name, name=name, unit=unit, quantity=q, axis=axis, n_samples=rec.n_samples)
            for name, q, unit, axis in OUTPUT
        ),
        source=_CombinedSource(rec, rows, combine),
        n_samples=rec.n_samples,
        fs_hz=rec.fs_hz,
        fs_origin="input recording",
        t0_s=rec.t0_s,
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
    try:
        recording = Recording(
            run_id=source.run_id,
            kind="interface",
            original_filename=f"{source.original_filename.rsplit('.', 1)[0]} (interface 6 components)",
            source_format="derived",
            fs_hz=derived.fs_hz,
            n_samples=derived.n_samples,
            t0_s=derived.t0_s,
            content_sha256=blob.sha256,
            original_sha256=None,
            size_bytes=blob.size_bytes,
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
                for i, (name, q, unit, axis) in enumerate(OUTPUT)
            ],
        )
        session.add(recording)
        session.flush()
    except BaseException:
        if blob.created:
            blobs.delete(blob.sha256)
        raise
    return recording
