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
``" : <unit>"``), else ``channel <n>``. When an entity name repeats across records (m+p SO Analyzer
names every record of a run the same), the records sharing it are named, in this order of preference,
by their ID line 1 when those are unique, else by node + direction (``N12+X``) when those are
unique, else by ``<name> #<dataset number>``. The raw channel key is always ``58#<dataset number>``
(the record's 1-based position in the file, stable whatever the name), so a mapping can rename any
channel. Axis from the
response direction (1…6 = +X…+RZ; negative directions are recorded in the metadata and get no axis,
the data are not sign-flipped). Units from the ordinate axis units label (record 9); without a label
the ordinate specific data type gives the quantity (and SI units if dataset 164 says the file is SI).

Start time: ID line 3 of the first time record, written ``DD-MMM-YY HH:MM:SS`` (``18-Apr-16
13:49:58``; a 4-digit year and ISO 8601 are also read) → :attr:`RawLayout.start_time`. The line has no
time zone: the local time is taken as UTC and ``uff.start_time_zone`` says so; an ID line 3 that is
not a date gives no start time (``uff.start_time_note``).

Parsing is :func:`read_records` (every dataset 58 as a :class:`Record58`: function type, abscissa,
ordinate, units, node/direction, ID lines), which the spectrum importers use as well; :func:`probe`
keeps the time records.

Sample rate: record 7 prints the abscissa increment with six significant digits (E13.5), so 1/dt is
known only to ~5e-6; when an integer rate lies inside that rounding interval it is taken (e.g.
1.52588E-05 s → 65536 Hz) and ``uff.abscissa_inc`` keeps the printed value.
"""

from __future__ import annotations

import builtins
import math
import os
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pyuff

from .base import (
    ArraySource,
    IngestError,
    MetadataValue,
    RawChannel,
    RawLayout,
    TimeAxis,
)
from .naming import infer_from_name
from .resolve import reader_open
from .safety import IngestLimits, bomb, check_file, resolve_limits, too_large_data
from .start_time import parse_uff_date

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


@dataclass(frozen=True)
class Record58:
    """One dataset 58/58b as parsed by pyuff (what :func:`read_records` returns).

    Attributes
    ----------
    index : 0-based position of the dataset in the file (all dataset types counted).
    number : ``index + 1``; the raw channel key of a time record is ``58#<number>``.
    func_type : record 6 field 1 (1 time response, 2 auto spectrum, 4 FRF, 9 PSD …; :data:`FUNCTION_TYPES`).
    id_lines : ID lines 1–5 (records 1–5) as written, ``""`` for ``NONE``.
    rsp_name, rsp_node, rsp_dir, ref_name, ref_node, ref_dir : response / reference entity name, node
        and direction (record 6; directions 1…6 = +X…+RZ, negative = −X…, 0 = scalar).
    binary : True for 58b.
    ord_data_type : record 7 field 1 (2/4 real single/double, 5/6 complex single/double).
    abscissa_even : True for even spacing (record 7 field 3 = 1): ``abscissa_min + k·abscissa_inc``.
    abscissa_min, abscissa_inc : record 7 (the increment is printed E13.5: six significant digits).
    abscissa_spec_data_type : record 8 field 1 (17 time, 18 frequency …).
    abscissa_label, abscissa_units : record 8 axis label and units label.
    ordinate_spec_data_type, ordinate_label, ordinate_units : record 9 (numerator).
    ordinate_len_unit_exp : record 9 length-unit exponent.
    denominator_spec_data_type, denominator_label, denominator_units : record 10 (e.g. ``Hz`` of a PSD).
    x : abscissa values (even spacing: computed by pyuff); None when read header-only.
    data : ordinate values (real or complex); None when read header-only.
    header : every field pyuff returned except ``x``/``data`` (for anything not listed above).
    """

    index: int
    func_type: int
    id_lines: tuple[str, str, str, str, str]
    rsp_name: str
    rsp_node: int
    rsp_dir: int
    ref_name: str
    ref_node: int
    ref_dir: int
    binary: bool
    ord_data_type: int
    abscissa_even: bool
    abscissa_min: float
    abscissa_inc: float
    abscissa_spec_data_type: int
    abscissa_label: str
    abscissa_units: str
    ordinate_spec_data_type: int
    ordinate_label: str
    ordinate_units: str
    ordinate_len_unit_exp: int
    denominator_spec_data_type: int
    denominator_label: str
    denominator_units: str
    x: np.ndarray[Any, Any] | None
    data: np.ndarray[Any, Any] | None
    header: Mapping[str, Any]

    @property
    def number(self) -> int:
        return self.index + 1

    @property
    def func_name(self) -> str:
        return FUNCTION_TYPES.get(self.func_type, f"function type {self.func_type}")

    @property
    def is_time(self) -> bool:
        """A time record: function type 1, or 0 (general) with a time abscissa (data type 17)."""
        return self.func_type == 1 or (self.func_type == 0 and self.abscissa_spec_data_type == 17)

    @property
    def num_pts(self) -> int | None:
        value = self.header.get("num_pts")
        return int(value) if value not in (None, "") else None


@dataclass(frozen=True)
class UffContent:
    """What :func:`read_records` found: every dataset type in order, the 58 records, the header
    fields of datasets 151/164 (``uff.<type>.<field>``) and whether dataset 164 says SI units."""

    file: str
    types: tuple[int, ...]
    records: tuple[Record58, ...]
    header_fields: Mapping[str, MetadataValue]
    si_units: bool


def _text_field(header: Mapping[str, Any], key: str) -> str:
    value = _clean(header.get(key))
    return "" if value in _NONE else value


def _int_field(header: Mapping[str, Any], key: str, default: int = 0) -> int:
    try:
        return int(header.get(key, default))
    except (TypeError, ValueError):
        return default


def _float_field(header: Mapping[str, Any], key: str) -> float:
    try:
        return float(header.get(key, 0.0))
    except (TypeError, ValueError):
        return 0.0


def _record(index: int, header: Mapping[str, Any], with_data: bool) -> Record58:
    x = np.asarray(header["x"]) if with_data and header.get("x") is not None else None
    data = np.asarray(header["data"]) if with_data and header.get("data") is not None else None
    id_lines = tuple(_text_field(header, f"id{k}") for k in range(1, 6))
    return Record58(
        index=index,
        func_type=_int_field(header, "func_type", -1),
        id_lines=(id_lines[0], id_lines[1], id_lines[2], id_lines[3], id_lines[4]),
        rsp_name=_text_field(header, "rsp_ent_name"),
        rsp_node=_int_field(header, "rsp_node"),
        rsp_dir=_int_field(header, "rsp_dir"),
        ref_name=_text_field(header, "ref_ent_name"),
        ref_node=_int_field(header, "ref_node"),
        ref_dir=_int_field(header, "ref_dir"),
        binary=bool(_int_field(header, "binary")),
        ord_data_type=_int_field(header, "ord_data_type", 2),
        abscissa_even=_int_field(header, "abscissa_spacing", 1) == 1,
        abscissa_min=_float_field(header, "abscissa_min"),
        abscissa_inc=_float_field(header, "abscissa_inc"),
        abscissa_spec_data_type=_int_field(header, "abscissa_spec_data_type"),
        abscissa_label=_text_field(header, "abscissa_axis_lab"),
        abscissa_units=_text_field(header, "abscissa_axis_units_lab"),
        ordinate_spec_data_type=_int_field(header, "ordinate_spec_data_type"),
        ordinate_label=_text_field(header, "ordinate_axis_lab"),
        ordinate_units=_text_field(header, "ordinate_axis_units_lab"),
        ordinate_len_unit_exp=_int_field(header, "ordinate_len_unit_exp"),
        denominator_spec_data_type=_int_field(header, "orddenom_spec_data_type"),
        denominator_label=_text_field(header, "orddenom_axis_lab"),
        denominator_units=_text_field(header, "orddenom_axis_units_lab"),
        x=x,
        data=data,
        header={k: v for k, v in header.items() if k not in ("x", "data")},
    )


def read_records(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    with_data: bool | Callable[[Record58], bool] = True,
    limits: IngestLimits | None = None,
) -> UffContent:
    """Parse a UFF file: every dataset 58/58b as a :class:`Record58`, plus the 151/164 header fields.

    The file checks of :func:`probe` apply (size, delimiters, a missing end tag = ``truncated_file``,
    what pyuff cannot parse = ``corrupt_file``); nothing is refused for its content. ``with_data``
    says which records get their ``x``/``data`` read (True: all; a predicate on the header-only
    record, e.g. ``lambda r: r.func_type == 9``); the others have ``x = data = None``. Raises only
    :class:`IngestError`.
    """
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
    header_fields: dict[str, MetadataValue] = {}
    records: list[Record58] = []
    si_units = False
    heads = {
        i: _record(i, _read(uff, i, file, header_only=True), False) for i, t in enumerate(types) if t == 58
    }
    wanted = {i for i, h in heads.items() if (with_data(h) if callable(with_data) else with_data)}
    check_declared_points([heads[i] for i in sorted(wanted)], file, file_bytes, limits)
    for i, t in enumerate(types):
        if t == 58:
            records.append(
                _record(i, _read(uff, i, file, header_only=False), True) if i in wanted else heads[i]
            )
        elif t in (151, 164):
            header = _read(uff, i, file, header_only=False)
            for key, value in header.items():
                if key != "type" and isinstance(value, str | int | float) and _clean(value) not in _NONE:
                    header_fields[f"uff.{t}.{key}"] = (
                        value if isinstance(value, int | float) else _clean(value)[:200]
                    )
            if t == 164:
                si_units = int(header.get("units_code", 0)) == 1 or (
                    float(header.get("length", 0)) == 1.0 and float(header.get("force", 0)) == 1.0
                )
    return UffContent(
        file=file, types=tuple(types), records=tuple(records), header_fields=header_fields, si_units=si_units
    )


def _id1_name(id1: str) -> str:
    """ID line 1 without a trailing ``" : <unit>"`` (HBM catman writes ``1x : m/s²``)."""
    return id1.split(" : ")[0].strip() if " : " in id1 else id1


def _channel_names(records: Sequence[Record58]) -> list[str]:
    """Unique channel names for the time records (see the module docstring, "Channel names")."""
    base: list[str] = []
    for n, r in enumerate(records):
        id1 = r.id_lines[0]
        if r.rsp_name:
            base.append(r.rsp_name)
        elif id1:
            base.append(_id1_name(id1))
        else:
            base.append(f"channel {n + 1}")
    repeated = [n for n, name in enumerate(base) if base.count(name) > 1]
    if not repeated:
        return base
    kept = {name for n, name in enumerate(base) if n not in repeated}

    def usable(candidates: list[str]) -> bool:
        return all(candidates) and len(set(candidates)) == len(candidates) and not kept & set(candidates)

    by_id1 = [_id1_name(records[n].id_lines[0]) for n in repeated]
    by_node = [
        f"N{records[n].rsp_node}{_DIR_LABEL.get(records[n].rsp_dir, str(records[n].rsp_dir))}"
        for n in repeated
    ]
    for candidates in (by_id1, by_node):
        if usable(candidates):
            break
    else:
        candidates = [f"{base[n]} #{records[n].number}" for n in repeated]
    names = list(base)
    for n, name in zip(repeated, candidates, strict=True):
        names[n] = name
    return names


def probe(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    limits: IngestLimits | None = None,
) -> RawLayout:
    """Read a UFF file (headers first, then the time datasets; :func:`check_declared_points` between)."""
    content = read_records(
        path, filename=filename, max_bytes=max_bytes, with_data=lambda r: r.is_time, limits=limits
    )
    file = content.file
    types = content.types
    metadata: dict[str, MetadataValue] = {"uff.datasets": " ".join(str(t) for t in types)}
    metadata.update(content.header_fields)
    si_units = content.si_units
    sets = [r for r in content.records if r.is_time]
    skipped = [f"58 #{r.number} ({r.func_name})" for r in content.records if not r.is_time]
    if not sets:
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

    first = sets[0]
    for k, line in enumerate(first.id_lines, start=1):
        if line:
            metadata[f"uff.id{k}"] = line[:200]
    metadata["uff.binary"] = int(first.binary)
    metadata["uff.abscissa_inc"] = float(first.abscissa_inc)
    start_time = None
    if first.id_lines[2]:
        parsed = parse_uff_date(first.id_lines[2])
        if parsed is None:
            metadata["uff.start_time_note"] = (
                f"ID line 3 {first.id_lines[2][:40]!r} is not a date DD-MMM-YY HH:MM:SS; no start time"
            )
        else:
            start_time, note = parsed
            if note:
                metadata["uff.start_time_zone"] = note

    arrays: list[np.ndarray[Any, Any]] = []
    for s in sets:
        assert s.data is not None
        data = s.data
        if np.iscomplexobj(data) or s.ord_data_type in (5, 6):
            raise IngestError(
                "not_time_data",
                f"{file}: dataset 58 #{s.number} is a time response with "
                "complex values; only real time series can be stored",
                file=file,
            )
        if data.shape[0] != (s.num_pts or data.shape[0]):
            raise IngestError(
                "truncated_file",
                f"{file}: dataset 58 #{s.number} announces {s.num_pts} "
                f"points but holds {data.shape[0]}; the file is truncated",
                file=file,
            )
        arrays.append(data)
    final: list[RawChannel] = []
    for s, name, data in zip(sets, _channel_names(sets), arrays, strict=True):
        unit = s.ordinate_units or None
        quantity, axis, sensor = infer_from_name(name)
        spec = SPEC_DATA_TYPES.get(s.ordinate_spec_data_type)
        if unit is None and spec is not None:
            quantity = spec[0]
            if si_units and s.ordinate_len_unit_exp == 0:
                unit = spec[1]
        if s.rsp_dir in _DIRECTIONS:
            axis = _DIRECTIONS[s.rsp_dir]
        elif s.rsp_dir < 0:
            axis = None
            metadata[f"uff.direction.{name}"] = _DIR_LABEL.get(s.rsp_dir, str(s.rsp_dir))
        if s.rsp_node:
            sensor = f"node {s.rsp_node}"
        final.append(
            RawChannel(
                key=f"58#{s.number}",
                name=name,
                unit=unit,
                quantity=quantity,
                axis=axis,
                sensor=sensor,
                n_samples=int(data.shape[0]),
                dtype="float64",
            )
        )
    # a common abscissa
    ref = sets[0]
    for n, s in enumerate(sets[1:], start=1):
        if s.abscissa_even != ref.abscissa_even or not math.isclose(
            s.abscissa_inc, ref.abscissa_inc, rel_tol=1e-6
        ):
            raise IngestError(
                "contradictory_sample_rate",
                f"{file}: channel '{final[n].name}' has abscissa increment "
                f"{s.abscissa_inc} s but '{final[0].name}' has {ref.abscissa_inc} s; "
                "upload channels of different rates separately",
                file=file,
                channel=final[n].name,
            )
        if not math.isclose(s.abscissa_min, ref.abscissa_min, abs_tol=1e-12):
            raise IngestError(
                "contradictory_sample_rate",
                f"{file}: channel '{final[n].name}' starts at "
                f"{s.abscissa_min} s but '{final[0].name}' at {ref.abscissa_min} s",
                file=file,
                channel=final[n].name,
            )
    fs: float | None = None
    time: TimeAxis | None = None
    t0 = ref.abscissa_min
    if ref.abscissa_even:
        inc = ref.abscissa_inc
        if not inc > 0:
            raise IngestError(
                "missing_sample_rate",
                f"{file}: the abscissa increment is {inc}; it must be positive",
                file=file,
            )
        fs = _fs_from_increment(inc)
    else:
        x = np.asarray(ref.x, dtype=np.float64)
        arrays.append(x)
        quantum = 5e-6 * float(np.max(np.abs(x))) if not ref.binary else float(np.spacing(np.max(np.abs(x))))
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
        start_time=start_time,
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


open = reader_open(probe, "a UFF file")


MIN_BYTES_PER_POINT = 4
"""The fewest bytes one point of dataset 58 occupies in a file (binary single precision; ASCII needs
13 or 20 characters)."""


def check_declared_points(
    heads: Sequence[Record58], file: str, file_bytes: int, limits: IngestLimits
) -> None:
    """Record 7's ``num_pts`` of the datasets about to be read (headers only) against the file: more points
    than ``file bytes / MIN_BYTES_PER_POINT`` is ``decompression_bomb`` (a forged or broken header), more
    than ``max_data_bytes`` as float64 is ``too_large`` — before the data are parsed."""
    total = 0
    for head in heads:
        points = max(head.num_pts or 0, 0)
        total += points
        what = f"dataset 58 #{head.number} ({head.id_lines[0] or 'no id'})"
        if points * MIN_BYTES_PER_POINT > file_bytes:
            raise bomb(
                file,
                f"{what} declares {points:,} points in record 7, which need at least "
                f"{points * MIN_BYTES_PER_POINT:,} bytes, but the file has only {file_bytes:,} bytes "
                "(the limit is what the file holds)",
            )
        if total * 8 > limits.max_data_bytes:
            raise too_large_data(file, f"{what} and the datasets before it", total * 8, limits)
