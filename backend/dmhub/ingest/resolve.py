"""From a reader's :class:`~.base.RawLayout` and the user's :class:`~.base.ChannelMapping` to a
:class:`~.base.RecordingData`: names, units, quantities, duplicates, lengths and the sample rate are checked
here, on what the header tells cheaply (the samples are checked while they stream, in :mod:`.base`)."""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from datetime import UTC, datetime
from typing import Protocol

import numpy as np

from .base import (
    AXES,
    FS_RTOL,
    JITTER_RTOL,
    MAX_CHANNEL_NAME,
    MAX_CHANNELS,
    MAX_FS_HZ,
    MIN_FS_HZ,
    ChannelInfo,
    ChannelMapping,
    IngestError,
    MetadataValue,
    NeedsMappingError,
    RawLayout,
    ReadPlan,
    RecordingData,
    TimeAxis,
    time_column,
)
from .naming import infer_from_name
from .safety import IngestLimits, resolve_limits
from .units import CHANNEL_QUANTITIES, UnitInfo, as_quantity, explain_unknown, lookup_unit, not_stored_reason

# ----------------------------------------------------------------------------------------------------
# resolution


def as_utc(value: datetime | None) -> datetime | None:
    """A timezone-aware UTC time; a naive time is taken as UTC (what the file formats mean by one)."""
    if value is None:
        return None
    if value.tzinfo is None:
        return value.replace(tzinfo=UTC)
    return value.astimezone(UTC)


def _validate_name(name: str, file: str) -> str:
    clean = name.strip()
    if not clean:
        raise IngestError(
            "bad_channel_name",
            f"{file}: a channel has an empty name; give every channel a name in the header or the mapping",
            file=file,
        )
    if len(clean) > MAX_CHANNEL_NAME or any(ord(ch) < 32 or ord(ch) == 127 for ch in clean):
        raise IngestError(
            "bad_channel_name",
            f"{file}: channel name {clean[:40]!r} is longer than"
            f" {MAX_CHANNEL_NAME} characters or holds control characters; rename it",
            file=file,
            channel=clean[:40],
        )
    return clean


def _unit_error(file: str, channel: str, unit: str) -> IngestError:
    why = explain_unknown(unit, quantity=infer_from_name(channel)[0])
    return IngestError(
        "unknown_unit",
        f"{file}: channel '{channel}' has unit {unit!r}, which cannot be used ({why}); state a unit"
        " the hub knows (N, N m, m/s^2, g, m, V, rad/s, rpm …) in the header or in the channel mapping",
        file=file,
        channel=channel,
    )


_COMPATIBLE = {("tach_pulse", "voltage"), ("tach_pulse", "other")}


def _check_quantity(file: str, channel: str, quantity: str, unit: UnitInfo, unit_text: str) -> None:
    not_stored = not_stored_reason(unit, unit_text)
    if not_stored is not None and (quantity == unit.quantity or unit.quantity == "temperature"):
        raise IngestError(
            "unit_mismatch", f"{file}: channel '{channel}': {not_stored}", file=file, channel=channel
        )
    if quantity not in CHANNEL_QUANTITIES:
        raise IngestError(
            "bad_mapping",
            f"{file}: channel '{channel}' has quantity {quantity!r}; use one of "
            f"{', '.join(CHANNEL_QUANTITIES)}",
            file=file,
            channel=channel,
        )
    if quantity == unit.quantity or quantity == "other" or (quantity, unit.quantity) in _COMPATIBLE:
        return
    advice = ""
    if unit.quantity == "voltage":
        advice = " (convert volts with the sensor sensitivity, dmhub.science.sensors, or map it as voltage)"
    raise IngestError(
        "unit_mismatch",
        f"{file}: channel '{channel}' is a {quantity} but its unit {unit_text!r} "
        f"measures {unit.quantity}{advice}; correct the unit or the quantity in the mapping",
        file=file,
        channel=channel,
    )


def _mapping_dict(
    mapping: Sequence[ChannelMapping] | Mapping[str, ChannelMapping] | None, layout: RawLayout
) -> dict[str, ChannelMapping]:
    if mapping is None:
        return {}
    entries = list(mapping.values()) if isinstance(mapping, Mapping) else list(mapping)
    keys = {rc.key for rc in layout.raw_channels}
    out: dict[str, ChannelMapping] = {}
    for entry in entries:
        if not isinstance(entry, ChannelMapping):
            raise TypeError(f"mapping entries must be ChannelMapping, not {type(entry).__name__}")
        if entry.raw not in keys:
            listing = ", ".join(repr(k) for k in sorted(keys)[:20])
            raise IngestError(
                "bad_mapping",
                f"{layout.file}: the mapping names raw channel {entry.raw!r}, which is "
                f"not in the file; its raw channels are {listing}",
                file=layout.file,
                channel=entry.raw,
            )
        if entry.raw in out:
            raise IngestError(
                "bad_mapping",
                f"{layout.file}: the mapping describes raw channel {entry.raw!r} twice",
                file=layout.file,
                channel=entry.raw,
            )
        if entry.axis is not None and entry.axis not in AXES:
            raise IngestError(
                "bad_mapping",
                f"{layout.file}: channel {entry.raw!r} is mapped to axis {entry.axis!r};"
                f" use one of {', '.join(AXES)} or none",
                file=layout.file,
                channel=entry.raw,
            )
        out[entry.raw] = entry
    return out


def _mapped_time(
    layout: RawLayout, entries: Mapping[str, ChannelMapping], detected: TimeAxis | None
) -> TimeAxis | None:
    """The time axis when the mapping names a column as time (quantity ``time``; its unit, default s,
    must be a time unit): the sample rate is then derived from that column and its uniformity checked
    while the samples stream, as for a time column the reader found. Else the reader's (``detected``)."""
    file = layout.file
    chosen = [
        (i, raw)
        for i, raw in enumerate(layout.raw_channels)
        if (e := entries.get(raw.key)) is not None and not e.skip and e.quantity == "time"
    ]
    if detected is not None and all(i != detected.index for i, _ in chosen) and chosen:
        chosen.insert(0, (detected.index, layout.raw_channels[detected.index]))
    if len(chosen) > 1:
        a, b = chosen[0][1].key, chosen[1][1].key
        raise IngestError(
            "bad_mapping",
            f"{file}: columns '{a}' and '{b}' are both time columns; keep one as time and skip the other or"
            " give it another quantity",
            file=file,
            channel=b,
        )
    if not chosen:
        return detected
    index, raw = chosen[0]
    entry = entries[raw.key]
    unit_text = (entry.unit or raw.unit or "s").strip()
    unit = lookup_unit(unit_text)
    if unit is None or unit.quantity != "time":
        raise IngestError(
            "unit_mismatch",
            f"{file}: column '{raw.key}' is mapped as time but its unit {unit_text!r} is not a unit of time;"
            " give the unit its values are in (s, ms or µs)",
            file=file,
            channel=raw.key,
        )
    if detected is not None and detected.index == index and detected.factor == unit.factor:
        return detected
    n = raw.n_samples if raw.n_samples is not None else layout.n_samples
    if not n:
        raise IngestError(
            "empty_channel", f"{file}: the time column '{raw.key}' has no values", file=file, channel=raw.key
        )
    if layout.time_axis_of is not None:
        return layout.time_axis_of(index, unit.factor)
    first = float(next(iter(layout.source.iter_raw([index], 1, 0, 1)))[0, 0])
    last = float(next(iter(layout.source.iter_raw([index], 1, n - 1, n)))[0, 0])
    if not (math.isfinite(first) and math.isfinite(last)):
        raise IngestError(
            "non_uniform_time",
            f"{file}: the first or last value of the time column '{raw.key}' is not a number",
            file=file,
            channel=raw.key,
        )
    axis, _ = time_column(
        index=index,
        key=raw.key,
        name=raw.name,
        unit=unit_text,
        first=first,
        last=last,
        n_samples=n,
        dtype=raw.dtype,
        factor=unit.factor,
    )
    return axis


def _fs_from_time(time: TimeAxis, n: int) -> tuple[float, float]:
    """(fs from the time column, its relative uncertainty from the values' resolution)."""
    span = time.last_s - time.first_s
    return (n - 1) / span, (time.resolution_s + 4 * math.ulp(max(abs(time.first_s), abs(time.last_s)))) / span


def _fmt_fs(fs: float) -> str:
    return f"{fs:.10g} Hz"


def resolve_layout(
    layout: RawLayout,
    *,
    mapping: Sequence[ChannelMapping] | Mapping[str, ChannelMapping] | None = None,
    fs_hz: float | None = None,
    t0_s: float | None = None,
    max_data_bytes: int | None = None,
) -> RecordingData:
    """Apply the mapping and the header checks; return the :class:`RecordingData` (see module docstring).

    ``fs_hz``/``t0_s`` are the values the user states (upload form); they must agree with what the file
    states (relative tolerance :data:`FS_RTOL`) and with a time column (tolerance widened by the time
    column's resolution). The stated value wins over the one derived from a time column.
    """
    file = layout.file
    if len(layout.raw_channels) > MAX_CHANNELS:
        raise IngestError(
            "too_large",
            f"{file}: the file has {len(layout.raw_channels)} channels (columns, datasets or records), more than "
            f"the limit of {MAX_CHANNELS}; split it",
            file=file,
        )
    entries = _mapping_dict(mapping, layout)
    if layout.channel_infos is not None and entries:
        raise IngestError(
            "bad_mapping",
            f"{file}: this is a canonical recording whose channels are already "
            "described; upload it without a mapping",
            file=file,
        )

    time = layout.time
    if time is not None and time.index < len(layout.raw_channels):
        time_entry = entries.get(layout.raw_channels[time.index].key)
        if time_entry is not None and (time_entry.skip or time_entry.quantity not in (None, "time")):
            time = None  # the user dropped the time column or turned it into a data channel
    time = _mapped_time(layout, entries, time)

    infos: list[ChannelInfo] = []
    rows: list[int] = []
    factors: list[float] = []
    unresolved: list[str] = []
    for index, raw in enumerate(layout.raw_channels):
        entry = entries.get(raw.key)
        if entry is not None and entry.skip:
            continue
        if time is not None and index == time.index:
            continue
        if layout.channel_infos is not None:
            infos.append(layout.channel_infos[index])
            rows.append(index)
            factors.append(1.0)
            continue
        name = (entry.name if entry and entry.name else None) or raw.name
        unit_text = (entry.unit if entry and entry.unit else None) or raw.unit
        if not name or not unit_text:
            unresolved.append(raw.key)
            continue
        name = _validate_name(name, file)
        unit = lookup_unit(unit_text)
        if unit is None:
            raise _unit_error(file, name, unit_text)
        if unit.quantity == "time":
            raise IngestError(
                "unit_mismatch",
                f"{file}: channel '{name}' has the time unit {unit_text!r} but is not the"
                " time column; keep a single time column (first column named 't' or 'time') or skip it",
                file=file,
                channel=name,
            )
        quantity = entry.quantity if entry and entry.quantity else None
        if quantity is None:
            quantity = unit.quantity
            if raw.quantity == "tach_pulse" and unit.quantity in ("voltage", "other"):
                quantity = "tach_pulse"
            elif unit.quantity == "frequency" and "speed" in (raw.quantity, infer_from_name(name)[0]):
                quantity = "speed"  # a speed in Hz is revolutions per second (units.as_quantity)
        unit = as_quantity(unit, quantity)
        _check_quantity(file, name, quantity, unit, unit_text)
        inferred_axis, inferred_sensor = raw.axis, raw.sensor
        if entry is not None and entry.name:  # renamed: what the raw name suggested no longer applies
            _, inferred_axis, inferred_sensor = infer_from_name(entry.name)
        axis = entry.axis if entry and entry.axis else inferred_axis
        if axis is not None and axis not in AXES:
            axis = None
        if quantity == "torque" and axis in ("x", "y", "z"):
            axis = "r" + axis
        sensor = entry.sensor if entry and entry.sensor else inferred_sensor
        infos.append(
            ChannelInfo(
                name=name,
                quantity=quantity,
                unit=unit_text.strip(),
                si_unit=unit.si_unit,
                scale_to_si=unit.factor,
                sensor=sensor,
                axis=axis,
                raw=raw.key,
            )
        )
        rows.append(index)
        factors.append(unit.factor)

    if unresolved:
        listing = ", ".join(repr(k) for k in unresolved[:10]) + (" …" if len(unresolved) > 10 else "")
        raise NeedsMappingError(
            f"{file}: {len(unresolved)} channel(s) have no name or unit ({listing}); give a channel mapping"
            " with"
            " name, quantity, unit and axis (or skip) for each",
            file=file,
            raw_channels=layout.raw_channels,
            unresolved=unresolved,
        )
    if not infos:
        raise IngestError(
            "no_channels",
            f"{file}: no data channel is left to store (the file has only a time column"
            " or every channel was skipped)",
            file=file,
        )

    seen: dict[str, str] = {}
    for info in infos:
        if info.name in seen:
            raise IngestError(
                "duplicate_channel",
                f"{file}: two channels are named '{info.name}' (raw {seen[info.name]!r}"
                f" and {info.raw!r}); rename one in the header or the mapping",
                file=file,
                channel=info.name,
            )
        seen[info.name] = info.raw or info.name

    # lengths known from the header
    for i, r in enumerate(rows):
        if layout.raw_channels[r].n_samples == 0:
            raise IngestError(
                "empty_channel",
                f"{file}: channel '{infos[i].name}' has no samples; remove the empty "
                "channel or export its data",
                file=file,
                channel=infos[i].name,
            )
    lengths = {layout.raw_channels[r].key: layout.raw_channels[r].n_samples for r in rows}
    if time is not None:
        lengths[layout.raw_channels[time.index].key] = layout.raw_channels[time.index].n_samples
    known = {k: v for k, v in lengths.items() if v is not None}
    if known and len(set(known.values())) > 1:
        shortest = min(known, key=lambda k: known[k])
        longest = max(known, key=lambda k: known[k])
        raise IngestError(
            "unequal_lengths",
            f"{file}: channels have different lengths: {shortest!r} has "
            f"{known[shortest]} samples but {longest!r} has {known[longest]}; export all channels over "
            "the same time span, or skip the shorter channels in the channel mapping",
            file=file,
            channel=shortest,
        )
    n_samples = (
        layout.n_samples if layout.n_samples is not None else (next(iter(known.values())) if known else None)
    )
    if n_samples is None:
        raise RuntimeError("reader did not establish the number of samples")
    if n_samples == 0:
        raise IngestError(
            "empty_channel",
            f"{file}: the channels have no samples (the file has a header but no"
            " data); upload a file with data",
            file=file,
            channel=infos[0].name,
        )

    layout = _with_channel_fs(layout, rows, infos)
    fs, fs_origin, time_dt, time_tol = _resolve_fs(layout, time, n_samples, fs_hz)
    if not MIN_FS_HZ <= fs <= MAX_FS_HZ:
        raise IngestError(
            "contradictory_sample_rate" if fs_origin != "the sample rate you gave" else "missing_sample_rate",
            f"{file}: the sample rate from {fs_origin} is {_fmt_fs(fs)}, outside {MIN_FS_HZ:g} … {MAX_FS_HZ:g} Hz; "
            "check the rate (and the unit of a time column: s, ms, µs)",
            file=file,
        )
    t0 = (
        t0_s
        if t0_s is not None
        else (layout.t0_s if layout.t0_s is not None else (time.first_s if time else 0.0))
    )

    dtypes = [layout.raw_channels[r].dtype for r in rows]
    all_f32 = all(d == "float32" for d in dtypes) and all(f == 1.0 for f in factors)
    dtype = "float32" if all_f32 else "float64"
    if max_data_bytes is not None:
        n_bytes = len(infos) * n_samples * np.dtype(dtype).itemsize
        if n_bytes > max_data_bytes:
            raise IngestError(
                "too_large",
                f"{file}: the data ({len(infos)} channels × {n_samples} samples = "
                f"{n_bytes / 2**20:.1f} MiB) exceed the limit of {max_data_bytes / 2**20:.1f} MiB; split "
                "the record or drop channels",
                file=file,
            )

    metadata: dict[str, MetadataValue] = {"format": layout.format, "file": file, "fs_origin": fs_origin}
    metadata.update(layout.metadata)
    metadata.setdefault("source_format", layout.format)
    if time is not None and time_dt > 0 and time.resolution_s > 0.25 * time_dt:
        metadata["time_check"] = (
            f"the time stamps have a resolution of {time.resolution_s:.3g} s, coarser than dt/4 = "
            f"{time_dt / 4:.3g} s: uniformity was checked only to that resolution"
        )
    plan = ReadPlan(
        rows=tuple(rows),
        factors=tuple(factors),
        time_row=time.index if time else None,
        time_first_s=time.first_s if time else 0.0,
        time_dt_s=time_dt,
        time_tolerance_s=time_tol,
        time_resolution_s=time.resolution_s if time else 0.0,
        time_factor=time.factor if time else 1.0,
        dtype=dtype,
    )
    return RecordingData(
        channels=tuple(infos),
        fs_hz=float(fs),
        t0_s=float(t0),
        n_samples=int(n_samples),
        metadata=metadata,
        _source=layout.source,
        _plan=plan,
        _file=file,
        _position_hint=layout.position_hint,
        start_time=as_utc(layout.start_time),
    )


def _with_channel_fs(layout: RawLayout, rows: Sequence[int], infos: Sequence[ChannelInfo]) -> RawLayout:
    """Fold per-channel sample rates of the kept channels into the layout's stated rate."""
    stated = [
        (infos[i].name, layout.raw_channels[r].fs_hz)
        for i, r in enumerate(rows)
        if layout.raw_channels[r].fs_hz is not None
    ]
    if not stated:
        return layout
    ref_name, ref = stated[0]
    assert ref is not None
    for name, value in stated[1:]:
        assert value is not None
        if abs(value - ref) > FS_RTOL * ref:
            raise IngestError(
                "contradictory_sample_rate",
                f"{layout.file}: channel '{ref_name}' is sampled at "
                f"{_fmt_fs(ref)} but '{name}' at {_fmt_fs(value)}; store channels of different rates "
                "as separate recordings (skip one of them in the mapping)",
                file=layout.file,
                channel=name,
            )
    if layout.fs_hz is not None and abs(layout.fs_hz - ref) > FS_RTOL * ref:
        raise IngestError(
            "contradictory_sample_rate",
            f"{layout.file}: the file states {_fmt_fs(layout.fs_hz)} "
            f"({layout.fs_origin}) but channel '{ref_name}' states {_fmt_fs(ref)}",
            file=layout.file,
            channel=ref_name,
        )
    if layout.fs_hz is not None:
        return layout
    return replace(layout, fs_hz=ref, fs_origin=layout.fs_origin or "channel properties")


def _resolve_fs(
    layout: RawLayout, time: TimeAxis | None, n: int, fs_param: float | None
) -> tuple[float, str, float, float]:
    file = layout.file
    for value, origin in (
        (fs_param, "the sample rate you gave"),
        (layout.fs_hz, layout.fs_origin or "the file"),
    ):
        if value is not None and not (math.isfinite(value) and value > 0):
            raise IngestError(
                "missing_sample_rate" if value == 0 else "contradictory_sample_rate",
                f"{file}: the sample rate from {origin} is {value!r}; it must be a positive number",
                file=file,
            )
    if (
        fs_param is not None
        and layout.fs_hz is not None
        and abs(fs_param - layout.fs_hz) > FS_RTOL * layout.fs_hz
    ):
        raise IngestError(
            "contradictory_sample_rate",
            f"{file}: the stated sample rate {_fmt_fs(fs_param)} "
            f"contradicts the file's {_fmt_fs(layout.fs_hz)} ({layout.fs_origin}); leave the field "
            "empty or correct it",
            file=file,
        )
    stated = fs_param if fs_param is not None else layout.fs_hz
    origin = "the sample rate you gave" if fs_param is not None else (layout.fs_origin or "the file")
    time_dt = 0.0
    time_tol = 0.0
    if time is not None:
        if n < 2:
            if stated is None:
                raise IngestError(
                    "missing_sample_rate",
                    f"{file}: a single sample does not define a sample rate; give the sample rate",
                    file=file,
                )
        else:
            if (
                not (math.isfinite(time.first_s) and math.isfinite(time.last_s))
                or time.last_s <= time.first_s
            ):
                raise IngestError(
                    "non_uniform_time",
                    f"{file}: the time column runs from {time.first_s!r} s to "
                    f"{time.last_s!r} s; it must increase",
                    file=file,
                )
            fs_time, rel_unc = _fs_from_time(time, n)
            time_dt = (time.last_s - time.first_s) / (n - 1)
            # |t_k - (t_first + k·dt_est)| ≤ q: half a quantum q from t_k's rounding, up to half from
            # the rounding of t_first and t_last that dt_est carries
            time_tol = JITTER_RTOL * time_dt + time.resolution_s
            if stated is not None and abs(fs_time - stated) > (FS_RTOL + rel_unc) * stated:
                raise IngestError(
                    "contradictory_sample_rate",
                    f"{file}: the time column gives a sample rate of "
                    f"{_fmt_fs(fs_time)} but {origin} states {_fmt_fs(stated)}; correct the stated rate "
                    "or the time unit (s, ms)",
                    file=file,
                )
            if stated is None:
                # a whole-Hz rate inside the uncertainty the time stamps' rounding leaves is the rate
                whole = round(fs_time)
                if whole > 0 and abs(whole - fs_time) <= fs_time * rel_unc:
                    return float(whole), "time column", time_dt, time_tol
                return fs_time, "time column", time_dt, time_tol
    if stated is None:
        raise IngestError(
            "missing_sample_rate",
            f"{file}: the file states no sample rate and has no time column;"
            " give the sample rate or add a time column 't [s]' (or map a column as time)",
            file=file,
        )
    return stated, origin, time_dt, time_tol


class LimitedProbe(Protocol):
    """A reader's ``probe`` that takes :class:`~.safety.IngestLimits`."""

    def __call__(
        self,
        path: str | os.PathLike[str],
        *,
        filename: str | None = ...,
        max_bytes: int | None = ...,
        limits: IngestLimits | None = ...,
    ) -> RawLayout: ...


def reader_open(probe: LimitedProbe, what: str) -> Callable[..., RecordingData]:
    """The ``open`` of a reader: ``probe`` the file within the limits, then :func:`resolve_layout` with the
    caller's mapping, sample rate and start (``what`` names the format in the docstring)."""

    def open(
        path: str | os.PathLike[str],
        *,
        filename: str | None = None,
        mapping: Sequence[ChannelMapping] | Mapping[str, ChannelMapping] | None = None,
        fs_hz: float | None = None,
        t0_s: float | None = None,
        max_bytes: int | None = None,
        max_data_bytes: int | None = None,
        limits: IngestLimits | None = None,
    ) -> RecordingData:
        limits = resolve_limits(limits, max_bytes=max_bytes, max_data_bytes=max_data_bytes)
        layout = probe(path, filename=filename, max_bytes=max_bytes, limits=limits)
        return resolve_layout(
            layout, mapping=mapping, fs_hz=fs_hz, t0_s=t0_s, max_data_bytes=limits.max_data_bytes
        )

    open.__doc__ = f"Open {what} (see the module docstring); raises :class:`IngestError`."
    return open
