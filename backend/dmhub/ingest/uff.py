"""Universal File Format (UFF/UNV) dataset 58 / 58b time data → :class:`~dmhub.ingest.base.RecordingData`.

Read with pyuff. Only datasets 58 (ASCII) and 58b (binary) whose function type is 1 (time response) —
or 0 (general) with a time abscissa (specific data type 17) — are recordings. Each such dataset is one
channel; all must share the abscissa (number of points, start, increment).

What other content gets:

* datasets 58 with other function types (FRF 4, PSD 9, auto spectrum 2, coherence 6 …): refused with
  ``not_time_data`` naming the function type, when the file holds no time data at all; skipped (and
  listed in the metadata as ``uff.skipped``) when it also holds time data;
* geometry/units/header datasets (15, 18, 82, 151, 164, 2411 …; a Simcenter Testlab geometry export):
  header fields go to the metadata; a file with no dataset 58 at all is ``not_time_data``;
* complex ordinates (ord_data_type 5/6) with function type 1: ``not_time_data``.

Channel names: the response entity name (record 6) if set, else ID line 1 (without a trailing
``" : <unit>"``), else ``channel <n>``; duplicates get ``:<node>:<direction>`` appended. Axis from the
response direction (1…6 = +X…+RZ; negative directions are recorded in the metadata and get no axis,
the data are not sign-flipped). Units from the ordinate axis units label (record 9); without a label
the ordinate specific data type gives the quantity (and SI units if dataset 164 says the file is SI).

Sample rate: record 7 prints the abscissa increment with six significant digits (E13.5), so 1/dt is
known only to ~5e-6; when an integer rate lies inside that rounding interval it is taken (e.g.
1.52588E-05 s → 65536 Hz) and ``uff.abscissa_inc`` keeps the printed value.
"""

from __future__ import annotations

import builtins
import math
import os
import warnings
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pyuff

from .base import (
    ArraySource,
    ChannelMapping,
    IngestError,
    MetadataValue,
    RawChannel,
    RawLayout,
    RecordingData,
    TimeAxis,
    infer_from_name,
    resolve_layout,
)
from .safety import IngestLimits, bomb, check_file, resolve_limits, too_large_data

FUNCTION_TYPES = {
    0: "general or unknown",
    1: "time response",
    2: "auto spectrum",
    3: "cross spectrum",
    4: "frequency response function",
    5: "transmissibility",
    6: "coherence",
    7: "auto correlation",
    8: "cross correlation",
    9: "power spectral density",
    10: "energy spectral density",
    11: "probability density function",
    12: "spectrum",
    13: "cumulative frequency distribution",
    14: "peaks valley",
    15: "stress/cycles",
    16: "strain/cycles",
    17: "orbit",
    18: "mode indicator function",
    19: "force pattern",
    20: "partial power",
    21: "partial coherence",
    22: "eigenvalue",
    23: "eigenvector",
    24: "shock response spectrum",
    25: "finite impulse response filter",
    26: "multiple coherence",
    27: "order function",
    28: "phase compensation",
}
DATASET_NAMES = {
    15: "nodes",
    18: "coordinate systems",
    55: "modal data at nodes",
    82: "trace lines",
    151: "header",
    164: "units",
    1858: "qualifiers for 58",
    2400: "model header",
    2411: "nodes",
    2412: "elements",
    2414: "analysis data",
    2420: "coordinate systems",
    2429: "groups",
    2467: "groups",
}
# ordinate specific data type (record 9 field 1) → (quantity, SI unit)
SPEC_DATA_TYPES: dict[int, tuple[str, str | None]] = {
    8: ("displacement", "m"),
    9: ("force", "N"),
    11: ("velocity", "m/s"),
    12: ("acceleration", "m/s^2"),
    13: ("force", "N"),
    19: ("speed", "rpm"),
    15: ("other", "Pa"),
    21: ("other", "Pa"),
}
_DIRECTIONS = {1: "x", 2: "y", 3: "z", 4: "rx", 5: "ry", 6: "rz"}
_DIR_LABEL = {
    1: "+X",
    2: "+Y",
    3: "+Z",
    4: "+RX",
    5: "+RY",
    6: "+RZ",
    -1: "-X",
    -2: "-Y",
    -3: "-Z",
    -4: "-RX",
    -5: "-RY",
    -6: "-RZ",
    0: "S",
}
_NONE = {"", "NONE", "none", "None"}


def _display(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


def _count_tags(path: str | os.PathLike[str]) -> int:
    """Dataset delimiters ``    -1`` at a line start (the rule pyuff uses), to catch a missing end tag
    (pyuff silently drops an unterminated last dataset)."""
    with builtins.open(path, "rb") as fh:
        data = fh.read()
    n = len(data)
    count = 0
    ind = -1
    while True:
        ind = data.find(b"    -1", ind + 1)
        if ind == -1:
            break
        if (
            ind + 6 == n
            or (ind + 6 < n and data[ind + 6] in (10, 13))
            or (ind + 80 < n and data[ind + 6 : ind + 80] == b" " * 74)
        ):
            count += 1
    return count


def _fs_from_increment(inc: float) -> float:
    """1/inc, snapped to an integer when one lies in the interval the printed E13.5 value allows."""
    fs = 1.0 / inc
    exponent = math.floor(math.log10(abs(inc)))
    half = 0.5 * 10.0 ** (exponent - 5)
    low, high = 1.0 / (inc + half), 1.0 / (inc - half) if inc > half else math.inf
    candidate = round(fs)
    if candidate > 0 and low <= candidate <= high:
        return float(candidate)
    return fs


def _clean(value: Any) -> str:
    return str(value).strip() if value is not None else ""


def probe(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    limits: IngestLimits | None = None,
) -> RawLayout:
    """Read a UFF file (headers first, then the time datasets; :func:`check_declared_points` between)."""
    file = _display(path, filename)
    file_bytes = check_file(path, max_bytes=max_bytes, file=file)
    limits = resolve_limits(limits, max_bytes=max_bytes)
    tags = _count_tags(path)
    if tags == 0:
        raise IngestError(
            "corrupt_file",
            f"{file}: no UFF dataset delimiters ('    -1' lines) found; this is not a universal file",
            file=file,
        )
    if tags % 2:
        raise IngestError(
            "truncated_file",
            f"{file}: the last UFF dataset has no closing '    -1' line; the file is "
            "truncated, upload the complete file",
            file=file,
        )
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            uff = pyuff.UFF(os.fspath(path))
            types = [int(t) for t in uff.get_set_types()]
    except Exception as exc:  # pyuff raises bare Exception
        raise IngestError(
            "corrupt_file", f"{file}: the UFF file cannot be parsed ({exc})", file=file
        ) from None
    metadata: dict[str, MetadataValue] = {"uff.datasets": " ".join(str(t) for t in types)}
    time_sets: list[int] = []
    skipped: list[str] = []
    si_units = False
    for i, t in enumerate(types):
        if t == 58:
            header = _read(uff, i, file, header_only=True)
            func = int(header.get("func_type", -1))
            abscissa = int(header.get("abscissa_spec_data_type", 0))
            if func == 1 or (func == 0 and abscissa == 17):
                time_sets.append(i)
            else:
                skipped.append(f"58 #{i + 1} ({FUNCTION_TYPES.get(func, f'function type {func}')})")
        elif t in (151, 164):
            header = _read(uff, i, file, header_only=False)
            for key, value in header.items():
                if key != "type" and isinstance(value, str | int | float) and _clean(value) not in _NONE:
                    metadata[f"uff.{t}.{key}"] = (
                        value if isinstance(value, int | float) else _clean(value)[:200]
                    )
            if t == 164:
                si_units = int(header.get("units_code", 0)) == 1 or (
                    float(header.get("length", 0)) == 1.0 and float(header.get("force", 0)) == 1.0
                )
    if not time_sets:
        contents = (
            ", ".join(skipped)
            if skipped
            else ", ".join(f"{t} ({DATASET_NAMES.get(t, 'other')})" for t in dict.fromkeys(types))
        )
        raise IngestError(
            "not_time_data",
            f"{file}: the file holds no time data (dataset 58 with function type 1); it "
            f"contains {contents}. Export the time histories (dataset 58, function type 'time response')",
            file=file,
        )
    if skipped:
        metadata["uff.skipped"] = "; ".join(skipped)[:500]

    check_declared_points(uff, time_sets, file, file_bytes, limits)
    sets = [_read(uff, i, file, header_only=False) for i in time_sets]
    first = sets[0]
    for key in ("id1", "id2", "id3", "id4", "id5"):
        if _clean(first.get(key)) not in _NONE:
            metadata[f"uff.{key}"] = _clean(first.get(key))[:200]
    metadata["uff.binary"] = int(first.get("binary", 0))
    metadata["uff.abscissa_inc"] = float(first.get("abscissa_inc", 0.0))

    arrays: list[np.ndarray[Any, Any]] = []
    raws: list[RawChannel] = []
    base_names: list[str] = []
    for n, s in enumerate(sets):
        data = np.asarray(s.get("data"))
        if np.iscomplexobj(data) or int(s.get("ord_data_type", 2)) in (5, 6):
            raise IngestError(
                "not_time_data",
                f"{file}: dataset 58 #{time_sets[n] + 1} is a time response with "
                "complex values; only real time series can be stored",
                file=file,
            )
        if data.shape[0] != int(s.get("num_pts") or data.shape[0]):
            raise IngestError(
                "truncated_file",
                f"{file}: dataset 58 #{time_sets[n] + 1} announces {s.get('num_pts')} "
                f"points but holds {data.shape[0]}; the file is truncated",
                file=file,
            )
        entity = _clean(s.get("rsp_ent_name"))
        id1 = _clean(s.get("id1"))
        unit_label = _clean(s.get("ordinate_axis_units_lab"))
        if entity not in _NONE:
            name = entity
        elif id1 not in _NONE:
            name = id1.split(" : ")[0].strip() if " : " in id1 else id1
        else:
            name = f"channel {n + 1}"
        base_names.append(name)
        arrays.append(data)
        raws.append(RawChannel(key="", name=name, unit=unit_label if unit_label not in _NONE else None))
    final: list[RawChannel] = []
    for n, (s, raw) in enumerate(zip(sets, raws, strict=True)):
        node = int(s.get("rsp_node", 0))
        direction = int(s.get("rsp_dir", 0))
        name = raw.name or f"channel {n + 1}"
        if base_names.count(name) > 1:
            name = f"{name}:{node}:{_DIR_LABEL.get(direction, direction)}"
        unit = raw.unit
        quantity, axis, sensor = infer_from_name(name)
        spec = SPEC_DATA_TYPES.get(int(s.get("ordinate_spec_data_type", 0)))
        if unit is None and spec is not None:
            quantity = spec[0]
            if si_units and int(s.get("ordinate_len_unit_exp", 0)) == 0:
                unit = spec[1]
        if direction in _DIRECTIONS:
            axis = _DIRECTIONS[direction]
        elif direction < 0:
            axis = None
            metadata[f"uff.direction.{name}"] = _DIR_LABEL.get(direction, str(direction))
        if node:
            sensor = f"node {node}"
        key = f"58#{time_sets[n] + 1}"
        final.append(
            RawChannel(
                key=key,
                name=name,
                unit=unit,
                quantity=quantity,
                axis=axis,
                sensor=sensor,
                n_samples=int(arrays[n].shape[0]),
                dtype="float64",
            )
        )
    # a common abscissa
    ref = sets[0]
    for n, s in enumerate(sets[1:], start=1):
        if int(s.get("abscissa_spacing", 1)) != int(ref.get("abscissa_spacing", 1)) or not math.isclose(
            float(s.get("abscissa_inc", 0)), float(ref.get("abscissa_inc", 0)), rel_tol=1e-6
        ):
            raise IngestError(
                "contradictory_sample_rate",
                f"{file}: channel '{final[n].name}' has abscissa increment "
                f"{s.get('abscissa_inc')} s but '{final[0].name}' has {ref.get('abscissa_inc')} s; "
                "upload channels of different rates separately",
                file=file,
                channel=final[n].name,
            )
        if not math.isclose(
            float(s.get("abscissa_min", 0)), float(ref.get("abscissa_min", 0)), abs_tol=1e-12
        ):
            raise IngestError(
                "contradictory_sample_rate",
                f"{file}: channel '{final[n].name}' starts at "
                f"{s.get('abscissa_min')} s but '{final[0].name}' at {ref.get('abscissa_min')} s",
                file=file,
                channel=final[n].name,
            )
    fs: float | None = None
    time: TimeAxis | None = None
    t0 = float(ref.get("abscissa_min", 0.0))
    if int(ref.get("abscissa_spacing", 1)) == 1:
        inc = float(ref.get("abscissa_inc", 0.0))
        if not inc > 0:
            raise IngestError(
                "missing_sample_rate",
                f"{file}: the abscissa increment is {inc}; it must be positive",
                file=file,
            )
        fs = _fs_from_increment(inc)
    else:
        x = np.asarray(ref.get("x"), dtype=np.float64)
        arrays.append(x)
        quantum = (
            5e-6 * float(np.max(np.abs(x)))
            if not int(ref.get("binary", 0))
            else float(np.spacing(np.max(np.abs(x))))
        )
        time = TimeAxis(index=len(final), first_s=float(x[0]), last_s=float(x[-1]), resolution_s=2 * quantum)
        final.append(
            RawChannel(
                key="abscissa",
                name="time",
                unit="s",
                quantity="time",
                n_samples=int(x.shape[0]),
                is_time=True,
            )
        )
    return RawLayout(
        file=file,
        format="uff",
        raw_channels=tuple(final),
        source=ArraySource(arrays),
        n_samples=None,
        fs_hz=fs,
        fs_origin="the UFF abscissa increment",
        t0_s=t0,
        time=time,
        metadata=metadata,
    )


def _read(uff: Any, index: int, file: str, *, header_only: bool) -> dict[str, Any]:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            result = uff.read_sets(index, header_only=header_only)
    except Exception as exc:
        raise IngestError(
            "corrupt_file",
            f"{file}: UFF dataset #{index + 1} cannot be read ({exc}); the file is damaged or truncated",
            file=file,
        ) from None
    if not isinstance(result, dict):
        raise IngestError("corrupt_file", f"{file}: UFF dataset #{index + 1} cannot be read", file=file)
    return result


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
    """Open a UFF file (see the module docstring); raises :class:`IngestError`."""
    limits = resolve_limits(limits, max_bytes=max_bytes, max_data_bytes=max_data_bytes)
    layout = probe(path, filename=filename, max_bytes=max_bytes, limits=limits)
    return resolve_layout(
        layout, mapping=mapping, fs_hz=fs_hz, t0_s=t0_s, max_data_bytes=limits.max_data_bytes
    )


MIN_BYTES_PER_POINT = 4
"""The fewest bytes one point of dataset 58 occupies in a file (binary single precision; ASCII needs
13 or 20 characters)."""


def check_declared_points(
    uff: Any, time_sets: Sequence[int], file: str, file_bytes: int, limits: IngestLimits
) -> None:
    """Record 7's ``num_pts`` of the time datasets (headers only) against the file: more points than
    ``file bytes / MIN_BYTES_PER_POINT`` is ``decompression_bomb`` (a forged or broken header), more
    than ``max_data_bytes`` as float64 is ``too_large`` — before the data are parsed."""
    total = 0
    for i in time_sets:
        header = _read(uff, i, file, header_only=True)
        try:
            points = max(int(header.get("num_pts") or 0), 0)
        except (TypeError, ValueError):
            continue  # the full read reports the damaged record
        total += points
        what = f"dataset 58 #{i + 1} ({_clean(header.get('id1')) or 'no id'})"
        if points * MIN_BYTES_PER_POINT > file_bytes:
            raise bomb(
                file,
                f"{what} declares {points:,} points in record 7, which need at least "
                f"{points * MIN_BYTES_PER_POINT:,} bytes, but the file has only {file_bytes:,} bytes "
                "(the limit is what the file holds)",
            )
        if total * 8 > limits.max_data_bytes:
            raise too_large_data(file, f"{what} and the time datasets before it", total * 8, limits)
