"""Evaluations of a stored recording: the loss torque of a coast-down and the zero crossings of a speed channel."""

from __future__ import annotations

from typing import Any

import numpy as np

from dmhub.core.storage import BlobStore
from dmhub.equipment.models import Equipment
from dmhub.figures import decimate_series
from dmhub.science.dynamics import wheel as sci_wheel
from dmhub.science.units import RAD_S_PER_RPM

from . import schemas
from .service import _list, problem_at, rad_s_to_rpm, science_problem

# --- recordings: loss torque and zero crossing -----------------------------------------------------------

LOSS_TORQUE_EQUATION = (
    "T_k = t_{k+P} − t_k, ω_k = 2π/T_k (per revolution, §10.1.3.3); ΔT = I_zz·dω/dt, band-pass filtered"
)


def _channel(info: Any, name: str, field: str) -> None:
    if name not in info.channels:
        raise problem_at(
            ["body", field],
            f"{field}={name!r} is not a channel of the recording ({', '.join(info.channels)})",
        )


def _decimated(values: Any, fs: float, x0: float, max_points: int) -> schemas.DecimatedRead:
    arr = np.asarray(values, dtype=np.float64)
    dec = decimate_series(arr, fs, t0_s=x0, max_points=max_points)
    return schemas.DecimatedRead(
        x=_list(dec.time_s), value=_list(dec.value), n_points=int(arr.size), decimated=dec.decimated
    )


def loss_torque(
    *, blobs: BlobStore, recording: Any, equipment: Equipment, body: schemas.LossTorqueRequest
) -> schemas.LossTorqueRead:
    """ΔT = I_zz·dω/dt from the tach channel of a recording (:func:`sci_wheel.loss_torque_from_tach`)."""
    from dmhub.analyses.inputs import read_channels, recording_info, tach_pulse_times

    info = recording_info(recording)
    _channel(info, body.tach_channel, "tach_channel")
    source = "body"
    inertia = body.i_zz_kg_m2
    if inertia is None:
        props = equipment.properties_si or {}
        value = props.get("rotor_izz_kgm2") if props.get("kind") == "wheel" else None
        if not isinstance(value, int | float) or value <= 0:
            raise problem_at(
                ["body", "i_zz_kg_m2"],
                f"i_zz_kg_m2 is required: equipment {equipment.name!r} has no rotor_izz_kgm2 (a wheel's)",
            )
        inertia, source = float(value), "equipment"
    x = read_channels(blobs, info, [body.tach_channel])[0]
    pulses = tach_pulse_times(x, info.fs_hz, body.threshold)
    band = None if body.band_hz is None else (float(body.band_hz[0]), float(body.band_hz[1]))
    known = ["pulse_times_s", "pulses_per_rev", "i_zz_kg_m2", "band_hz", "filter_order", "resample_hz"]
    try:
        result = sci_wheel.loss_torque_from_tach(
            pulses,
            pulses_per_rev=body.pulses_per_rev,
            i_zz_kg_m2=inertia,
            band_hz=band,
            filter_order=body.filter_order,
            resample_hz=body.resample_hz,
            edge_trim_s=body.edge_trim_s,
        )
    except ValueError as exc:
        message = str(exc)
        if message.startswith("pulse_times_s"):
            raise problem_at(
                ["body", "tach_channel"],
                f"{body.tach_channel!r} gives {pulses.size} pulses at threshold "
                f"{'midway' if body.threshold is None else body.threshold}: {message}",
            ) from None
        if message.startswith("record too short") or message.startswith("edge_trim_s"):
            raise problem_at(
                ["body", "edge_trim_s" if "edge_trim_s" in message else "tach_channel"], message
            ) from None
        raise science_problem(exc, ["body"], known) from None
    torque = result.torque_n_m
    spectrum_df = float(result.freq_hz[1] - result.freq_hz[0]) if result.freq_hz.size > 1 else 1.0
    return schemas.LossTorqueRead(
        recording_id=recording.id,
        tach_channel=body.tach_channel,
        n_pulses=int(pulses.size),
        pulses_per_rev=result.pulses_per_rev,
        i_zz_kg_m2=result.i_zz_kg_m2,
        i_zz_source=source,  # type: ignore[arg-type]
        band_hz=None if result.band_hz is None else list(result.band_hz),
        filter_order=result.filter_order,
        edge_trim_s=result.edge_trim_s,
        fs_hz=result.fs_hz,
        mean_speed_rad_s=result.mean_speed_rad_s,
        mean_speed_rpm=rad_s_to_rpm(result.mean_speed_rad_s),
        max_minus_min_n_m=result.max_minus_min_n_m,
        rms_n_m=float(np.sqrt(np.mean(torque**2))),
        torque_n_m=_decimated(torque, result.fs_hz, float(result.time_s[0]), body.max_points),
        speed_rad_s=_decimated(result.speed_rad_s, result.fs_hz, float(result.time_s[0]), body.max_points),
        spectrum_n_m=_decimated(result.amplitude_n_m, 1.0 / spectrum_df, 0.0, body.max_points),
        amplitude_kind=result.amplitude_kind,
        equation=LOSS_TORQUE_EQUATION,
    )


def zero_crossing(
    *, blobs: BlobStore, recording: Any, body: schemas.ZeroCrossingRequest
) -> schemas.ZeroCrossingRead:
    """Zero-crossing step and ripple of a recording (:func:`sci_wheel.zero_crossing_torque`)."""
    from dmhub.analyses.inputs import read_channels, recording_info

    info = recording_info(recording)
    _channel(info, body.torque_channel, "torque_channel")
    _channel(info, body.speed_channel, "speed_channel")
    is_speed = info.quantity_of(body.speed_channel) == "speed"
    unit = body.speed_unit
    if is_speed:
        if unit == "rpm":
            raise problem_at(
                ["body", "speed_unit"],
                f"speed_unit='rpm': {body.speed_channel!r} is a speed channel, stored in rad/s at ingest; "
                "leave speed_unit out or give rad/s",
            )
        unit = "rad/s"
    elif unit is None:
        raise problem_at(
            ["body", "speed_unit"],
            f"speed_unit is required: {body.speed_channel!r} is not a speed channel "
            f"(its quantity is {info.quantity_of(body.speed_channel)!r}); give rad/s or rpm",
        )
    data = read_channels(blobs, info, [body.torque_channel, body.speed_channel])
    speed = data[1] * (RAD_S_PER_RPM if unit == "rpm" else 1.0)
    try:
        result = sci_wheel.zero_crossing_torque(
            data[0],
            speed,
            info.fs_hz,
            window_rad_s=body.window_rad_s,
            exclude_rad_s=body.exclude_rad_s,
            lowpass_hz=body.lowpass_hz,
            filter_order=body.filter_order,
        )
    except ValueError as exc:
        message = str(exc)
        if message.startswith("speed_rad_s"):
            raise problem_at(["body", "speed_channel"], f"{body.speed_channel!r}: {message}") from None
        raise science_problem(exc, ["body"], ["window_rad_s", "exclude_rad_s", "lowpass_hz"]) from None
    return schemas.ZeroCrossingRead(
        recording_id=recording.id,
        torque_channel=body.torque_channel,
        torque_unit=info.unit_of(body.torque_channel),
        speed_channel=body.speed_channel,
        speed_unit=unit,
        crossing_time_s=result.crossing_time_s,
        step_n_m=result.step_n_m,
        torque_before_n_m=result.torque_before_n_m,
        torque_after_n_m=result.torque_after_n_m,
        ripple_before_p_p_n_m=result.ripple_before_p_p_n_m,
        ripple_after_p_p_n_m=result.ripple_after_p_p_n_m,
        max_minus_min_n_m=result.max_minus_min_n_m,
        window_rad_s=result.window_rad_s,
        exclude_rad_s=result.exclude_rad_s,
        lowpass_hz=result.lowpass_hz,
        fs_hz=result.fs_hz,
    )
