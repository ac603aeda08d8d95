"""MATLAB .mat (v4 and v5/v7 via scipy.io.loadmat, v7.3 = HDF5 via h5py) → :class:`~dmhub.ingest.base.RecordingData`.

The flavour is decided by content (:func:`mat_version`), not by the header text: an HDF5 signature at
byte 512 (or 0) is v7.3 whatever the header says ("MATLAB 7.0 MAT-file … HDF5 schema" included); a
116-byte text header with ``IM``/``MI`` at 126 is v5/v6/v7; a file starting with a v4 variable header
(no text header) is v4 — its declared sizes are checked against the file (:func:`check_v4`) before
scipy reads it.

Conventions understood (MATLAB names; any case for the special ones):

* each numeric vector is a channel named after its variable (``Fx = randn(1e5, 1)``);
* a numeric matrix gives one channel per column (or per row when it has more columns than rows); keys
  ``data[0]``, ``data[1]`` … (0-based); names from a cell array or char matrix ``channel_names`` (or
  ``names``) of the same count, else the keys;
* units from a struct ``units`` with one char field per channel (``units.Fx = 'N'``) or a cell array
  ``units`` aligned with ``channel_names`` (or with the matrix's channels);
* the sample rate from a scalar ``fs``/``Fs``/``fs_hz``/``sample_rate``/``SampleRate`` (or ``dt`` as its
  inverse), the relative start time from ``t0``/``t0_s``; a vector ``t``/``time`` is the time column;
* the absolute start time (:attr:`RawLayout.start_time`) from ``start_time``/``t0_utc``/``start_time_utc``
  as ISO 8601 text or a MATLAB datenum (1900–2100; its local time taken as UTC, ``mat.start_time_zone``
  says so); a ``start_time`` number outside that range is, as before, the relative start in seconds;
* **structs**: each scalar struct at the top level is read by the same rules (one level deep), e.g.
  ``rec.data`` (n×c or c×n) + ``rec.fs`` + ``rec.names`` + ``rec.units`` (+ ``rec.t0``,
  ``rec.start_time``), or a struct of vectors ``rec.Fx``, ``rec.Fy`` + ``rec.fs``. Keys are
  ``rec.data[0]`` / ``rec.Fx``; names are the fields (or ``rec.names``), prefixed ``rec.`` only where two
  structs give the same name. A struct's rate is its channels' rate (two structs at different rates
  are ``contradictory_sample_rate``: skip one);
* other scalars and char variables go to the metadata (``mat.<name>``, ``mat.<struct>.<field>``).

A file with no numeric vector or matrix is ``no_channels`` naming what it holds (text, cells, sparse
matrices, function handles/objects, 3-D arrays, scalars …); complex variables are ``not_time_data``.
What is not described (no units) is asked for through a mapping. v4/v5/v7 files are loaded whole
(scipy reads them whole anyway; the size limit applies); v7.3 files are streamed from the HDF5 datasets
(MATLAB stores them transposed: a MATLAB ``n × c`` matrix is an HDF5 ``(c, n)`` dataset, so a channel
is one contiguous row).
"""

from __future__ import annotations

import builtins
import os
import struct
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from datetime import datetime
from typing import Any

import h5py
import numpy as np

from dmhub.science._lazy import lazy_module

from .base import (
    ArraySource,
    BlockSource,
    IngestError,
    MetadataValue,
    RawChannel,
    RawLayout,
    TimeAxis,
    named_channel,
    time_column,
    unit_from_lists,
)
from .hdf5 import _Column, _GenericSource, check_links, open_h5
from .mat_limits import (
    check_v5_sizes,
    check_v73_sizes,
    h5_matlab_class,
)
from .resolve import reader_open
from .safety import IngestLimits, check_file, resolve_limits
from .start_time import NAIVE_NOTE, from_datenum, parse_iso
from .units import lookup_unit

scipy_io = lazy_module("scipy.io")
scipy_sparse = lazy_module("scipy.sparse")

_FS_NAMES = {"fs", "fs_hz", "sample_rate", "samplerate", "sampling_rate", "sampling_frequency", "srate"}
_DT_NAMES = {"dt", "dt_s", "sample_interval"}
_T0_NAMES = {"t0", "t0_s", "start_time"}
_START_NAMES = ("start_time", "t0_utc", "start_time_utc")
_TIME_NAMES = {"t", "time", "t_s", "time_s"}
_NAME_LISTS = {"channel_names", "names", "channels", "channelnames"}
_NUMERIC_CLASSES = {
    "double",
    "single",
    "int8",
    "int16",
    "int32",
    "int64",
    "uint8",
    "uint16",
    "uint32",
    "uint64",
}


def _display(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
_V4_ITEMSIZE = {0: 8, 1: 4, 2: 4, 3: 2, 4: 2, 5: 1}  # P digit of the type code MOPT
_V4_MAX_VARIABLES = 100_000


def mat_version(path: str | os.PathLike[str]) -> str:
    """The MAT flavour by content, whatever the header text says: '7.3' (HDF5 signature at byte 512
    after a MATLAB text header — MATLAB 7.3 writes "MATLAB 7.3 MAT-file", some tools "MATLAB 7.0 …
    HDF5 schema" —, or a bare HDF5 file), '5' (v5/v6/v7: 116-byte text header, version and endian
    indicator ``IM``/``MI`` at 126), '4' (MATLAB v4: no text header, the file starts with a variable
    header, see :func:`v4_header`) or '' (none of these)."""
    with builtins.open(path, "rb") as fh:
        head = fh.read(1024)
    if head.startswith(_HDF5_SIGNATURE) or head[512:520] == _HDF5_SIGNATURE:
        return "7.3"
    if head.startswith(b"MATLAB 5.0") or (len(head) >= 128 and head[126:128] in (b"IM", b"MI")):
        return "5"
    if v4_header(head, 0) is not None:
        return "4"
    return ""


def v4_header(head: bytes, pos: int) -> tuple[str, int, int] | None:
    """The MATLAB v4 variable header at ``pos`` of ``head``: (byte order '<'/'>', bytes of the header
    with its name, bytes of the data), or None when the bytes there are not one.

    A v4 file is a sequence of variables, each a 20-byte header — int32 type code ``MOPT`` (M 0/1 =
    little/big endian, O = 0, P = data type, T = 0 full / 1 text / 2 sparse), rows, columns, imagf,
    name length — then the NUL-terminated name and rows × columns values (twice when imagf = 1).
    """
    if len(head) < pos + 20:
        return None
    for order in ("<", ">"):
        mopt, rows, cols, imagf, namlen = struct.unpack_from(order + "5i", head, pos)
        m, o, p, t = mopt // 1000, (mopt // 100) % 10, (mopt // 10) % 10, mopt % 10
        if not (0 <= mopt < 5000 and m == (0 if order == "<" else 1) and o == 0 and p in _V4_ITEMSIZE):
            continue
        if t > 2 or rows < 0 or cols < 0 or imagf not in (0, 1) or not 1 <= namlen <= 4096:
            continue
        name = head[pos + 20 : pos + 20 + namlen]
        if len(name) == namlen and (name[-1] != 0 or not name[:-1].isascii() or 0 in name[:-1]):
            continue
        return order, 20 + namlen, rows * cols * _V4_ITEMSIZE[p] * (2 if imagf else 1)
    return None


def check_v4(path: str | os.PathLike[str], file: str) -> int:
    """Walk the variable headers of a MATLAB v4 file (nothing decoded); return the number of
    variables. A variable whose declared size runs past the end of the file is ``truncated_file``
    (before scipy would allocate it); bytes that are not a v4 header are ``corrupt_file``."""
    size = os.path.getsize(path)
    pos = 0
    count = 0
    with builtins.open(path, "rb") as fh:
        while pos < size:
            fh.seek(pos)
            head = fh.read(20 + 4096)
            parsed = v4_header(head, 0)
            if parsed is None:
                raise IngestError(
                    "truncated_file" if len(head) < 20 else "corrupt_file",
                    f"{file}: the MATLAB v4 file has no valid variable header at byte {pos}; the file is "
                    "damaged or truncated — save it again (save(..., '-v7') is preferred)",
                    file=file,
                )
            _order, header_bytes, data_bytes = parsed
            end = pos + header_bytes + data_bytes
            if end > size:
                raise IngestError(
                    "truncated_file",
                    f"{file}: MATLAB v4 variable {count + 1} declares {data_bytes:,} bytes of data but the "
                    f"file ends after {size - pos - header_bytes:,}; upload the complete file",
                    file=file,
                )
            count += 1
            if count > _V4_MAX_VARIABLES:
                raise IngestError(
                    "too_large", f"{file}: more than {_V4_MAX_VARIABLES} variables in the file", file=file
                )
            pos = end
    return count


@dataclass
class _Matrix:
    """A numeric variable seen as channels: n_samples × n_channels, plus how to fetch them."""

    name: str
    n_samples: int
    n_channels: int
    dtype: np.dtype[Any]
    columns: list[Any]  # per channel: 1-D array (v5) or _Column (v7.3)
    vector: bool


@dataclass
class _Scope:
    """The variables of the file (``struct == ""``) or the fields of one struct variable."""

    struct: str
    matrices: list[_Matrix] = field(default_factory=list)
    scalars: dict[str, float] = field(default_factory=dict)
    texts: dict[str, Any] = field(default_factory=dict)
    units_struct: dict[str, str] | None = None

    def label(self, name: str) -> str:
        return f"{self.struct}.{name}" if self.struct else name


def _start_time(scope: _Scope, metadata: dict[str, MetadataValue]) -> tuple[datetime | None, float | None]:
    """(absolute start time, relative t0 [s]) of a scope: ``start_time``/``t0_utc``/``start_time_utc``
    as ISO 8601 text or a MATLAB datenum (1900–2100); a ``start_time`` number outside the datenum range
    keeps its old meaning, the relative start time in seconds (as ``t0``/``t0_s``)."""
    lower_scalars = {k.lower(): (k, v) for k, v in scope.scalars.items()}
    lower_texts = {k.lower(): (k, v) for k, v in scope.texts.items() if isinstance(v, str)}
    t0 = next((lower_scalars[k][1] for k in ("t0", "t0_s") if k in lower_scalars), None)
    for key in _START_NAMES:
        parsed = None
        if key in lower_texts:
            name, text = lower_texts[key]
            parsed = parse_iso(text)
            if parsed is None:
                metadata[f"mat.{scope.label(name)}.note"] = "not an ISO 8601 time; no start time"
        elif key in lower_scalars:
            name, number = lower_scalars[key]
            converted = from_datenum(number)
            if converted is not None:
                parsed = (converted, NAIVE_NOTE)
            elif key == "start_time" and t0 is None:
                t0 = number
        if parsed is not None:
            if parsed[1]:
                metadata["mat.start_time_zone"] = parsed[1]
            return parsed[0], t0
    return None, t0


def _interpret(
    file: str,
    fmt: str,
    scopes: Sequence[_Scope],
    contents: Sequence[str],
    source_kind: str,
    path: str | os.PathLike[str],
) -> RawLayout:
    """The raw channels of all scopes (the file's variables, then each struct's fields).

    Keys are the variable (``Fx``, ``data[2]``) or ``struct.field`` (``rec.Fx``, ``rec.data[2]``) names;
    a struct's channels are named after its fields (or its ``names``), prefixed with the struct's name
    only where two scopes would give the same name. A struct's ``fs`` (…) is the rate of its channels.
    """
    metadata: dict[str, MetadataValue] = {"mat.version": fmt}
    raws: list[RawChannel] = []
    fetch: list[Any] = []
    time: TimeAxis | None = None
    layout_fs: float | None = None
    fs_origin = ""
    t0: float | None = None
    start: datetime | None = None
    top_units = scopes[0].units_struct if scopes and not scopes[0].struct else None
    for scope in scopes:
        lower_scalars = {k.lower(): (k, v) for k, v in scope.scalars.items()}
        fs_key = next((lower_scalars[k][0] for k in _FS_NAMES if k in lower_scalars), None)
        fs = scope.scalars[fs_key] if fs_key is not None else None
        if fs is None:
            dt_key = next((lower_scalars[k][0] for k in _DT_NAMES if k in lower_scalars), None)
            fs = 1.0 / scope.scalars[dt_key] if dt_key is not None and scope.scalars[dt_key] else None
            fs_key = dt_key
        scope_start, scope_t0 = _start_time(scope, metadata)
        if start is None:
            start = scope_start
        if t0 is None:
            t0 = scope_t0
        name_list: list[str] | None = None
        unit_list: list[str] | None = None
        for key, value in scope.texts.items():
            if key.lower() in _NAME_LISTS and isinstance(value, list):
                name_list = [str(v).strip() for v in value]
            if key.lower() == "units" and isinstance(value, list):
                unit_list = [str(v).strip() for v in value]
        skip = _FS_NAMES | _DT_NAMES | _T0_NAMES | set(_START_NAMES)
        for key, value in list(scope.scalars.items())[:50]:
            if key.lower() not in skip:
                metadata[f"mat.{scope.label(key)}"] = float(value)
        for key, value in list(scope.texts.items())[:50]:
            if isinstance(value, str) and key.lower() not in _START_NAMES:
                metadata[f"mat.{scope.label(key)}"] = value[:200]
        units_struct = scope.units_struct if scope.units_struct is not None else top_units
        if not scope.matrices:
            continue
        channel_fs: float | None = None
        if not scope.struct:
            layout_fs = fs
            fs_origin = f"the variable {fs_key}" if fs is not None else ""
        elif fs is not None:
            channel_fs = fs
            if layout_fs is None:
                layout_fs, fs_origin = fs, f"the field {scope.label(str(fs_key))}"
        multi = [m for m in scope.matrices if not m.vector]
        for m in scope.matrices:
            if m.vector and time is None and m.name.lower() in _TIME_NAMES:
                column = m.columns[0]
                first, last = _ends(column, path, file)
                info = lookup_unit((units_struct or {}).get(m.name, "s"))
                time, raw = time_column(
                    index=len(raws),
                    key=scope.label(m.name),
                    name=m.name,
                    unit="s",
                    first=first,
                    last=last,
                    n_samples=m.n_samples,
                    dtype=m.dtype,
                    factor=info.factor if info is not None and info.quantity == "time" else 1.0,
                )
                raws.append(raw)
                fetch.append(column)
                continue
            for i in range(m.n_channels):
                if m.vector:
                    key = scope.label(m.name)
                    name = m.name
                else:
                    key = scope.label(f"{m.name}[{i}]")
                    name = (
                        name_list[i]
                        if name_list is not None and len(name_list) == m.n_channels and len(multi) == 1
                        else key
                    )
                unit = (units_struct or {}).get(name) or (units_struct or {}).get(key)
                if unit is None:
                    unit = unit_from_lists(name, name_list, unit_list)
                if unit is None and unit_list is not None and m.vector is False and len(multi) == 1:
                    unit = unit_list[i] if len(unit_list) == m.n_channels else None
                raws.append(
                    named_channel(
                        key=key,
                        name=name,
                        unit=unit or None,
                        n_samples=m.n_samples,
                        dtype=m.dtype,
                        fs_hz=channel_fs,
                    )
                )
                fetch.append(m.columns[i])
    if not [r for r in raws if not r.is_time]:
        described = list(contents)
        for scope in scopes:
            described += [f"'{scope.label(k)}' (a scalar)" for k in scope.scalars]
            described += [
                f"'{scope.label(k)}' ({'text' if isinstance(v, str) else 'strings'})"
                for k, v in scope.texts.items()
            ]
            described += [f"'{scope.label(r.name)}' (a time vector)" for r in raws if r.is_time][:1]
        held = "; ".join(described[:12]) + (" …" if len(described) > 12 else "")
        raise IngestError(
            "no_channels",
            f"{file}: the MAT file holds no numeric time series (a real numeric vector, an n×c matrix or a"
            " struct of them)"
            + (f"; it holds only {held}" if held else "; it holds no variables")
            + ". Save the channels as double/single vectors or a matrix (e.g. save('run.mat', 'Fx', 'Fy',"
            " 'fs'))",
            file=file,
        )
    # a name given by two scopes: the struct's channel gets its key (rec.Fx) as name
    names = [r.name for r in raws]
    for n, raw in enumerate(raws):
        if names.count(raw.name) > 1 and raw.key != raw.name and not raw.is_time:
            raws[n] = replace(raw, name=raw.key)
    source: BlockSource = ArraySource(fetch) if source_kind == "memory" else _GenericSource(path, file, fetch)
    return RawLayout(
        file=file,
        format="mat",
        raw_channels=tuple(raws),
        source=source,
        n_samples=None,
        fs_hz=layout_fs,
        fs_origin=fs_origin,
        t0_s=t0,
        time=time,
        metadata=metadata,
        start_time=start,
    )


def _ends(column: Any, path: str | os.PathLike[str], file: str) -> tuple[float, float]:
    if isinstance(column, np.ndarray):
        return float(column[0]), float(column[-1])
    with open_h5(path, file) as f:
        ds = f[column.path]
        if column.sample_major:
            return float(ds[0, column.index]), float(ds[-1, column.index])
        return float(ds[column.index, 0]), float(ds[column.index, -1])


def _load_v5(path: str | os.PathLike[str], file: str) -> dict[str, Any]:
    """scipy.io.loadmat (v4 and v5/v7; ``simplify_cells``), its errors as IngestError."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return dict(scipy_io.loadmat(path, simplify_cells=True, mat_dtype=False))
    except MemoryError:
        raise IngestError(
            "too_large", f"{file}: the MAT file's variables do not fit in memory", file=file
        ) from None
    except Exception as exc:  # scipy raises ValueError, TypeError, EOFError, zlib.error, MatReadError …
        text = str(exc)
        if "could not read bytes" in text or "truncated" in text.lower() or isinstance(exc, EOFError):
            raise IngestError(
                "truncated_file",
                f"{file}: the MAT file ends too early ({text}); upload the complete file",
                file=file,
            ) from None
        raise IngestError(
            "corrupt_file",
            f"{file}: the MAT file cannot be read ({type(exc).__name__}: {text}); save it again from MATLAB",
            file=file,
        ) from None


def _object_kind(value: Any) -> str:
    kind = type(value).__name__
    return {"MatlabFunction": "function handle", "MatlabOpaque": "object", "MatlabObject": "object"}.get(
        kind, "object"
    )


def _collect_v5(
    file: str,
    items: Mapping[str, Any],
    scope: _Scope,
    scopes: list[_Scope],
    contents: list[str],
    depth: int,
) -> None:
    """Sort the loaded variables (or a struct's fields) into ``scope``; a struct at the top level
    becomes a scope of its own; what cannot be a channel is described in ``contents``."""
    for name, value in items.items():
        if name.startswith("__"):
            continue
        label = scope.label(name)
        if isinstance(value, dict):
            if name.lower() == "units":
                scope.units_struct = {str(k): str(v).strip() for k, v in value.items() if isinstance(v, str)}
            elif depth == 0:
                sub = _Scope(name)
                scopes.append(sub)
                _collect_v5(file, value, sub, scopes, contents, 1)
                if not sub.matrices:
                    contents.append(f"'{name}' (a struct without numeric vectors)")
            else:
                contents.append(f"'{label}' (a nested struct)")
            continue
        if scipy_sparse.issparse(value):
            contents.append(f"'{label}' (a sparse matrix)")
            continue
        if isinstance(value, str):
            scope.texts[name] = value
            continue
        if isinstance(value, np.ndarray) and value.dtype.kind in "US":  # char matrix
            strings = [str(v).rstrip() for v in np.atleast_1d(value).ravel()]
            scope.texts[name] = strings[0] if value.ndim == 0 else strings
            continue
        if isinstance(value, list) or (isinstance(value, np.ndarray) and value.dtype == object):
            if isinstance(value, np.ndarray) and value.ndim == 0:
                contents.append(f"'{label}' (a {_object_kind(value)})")
                continue
            entries = list(value.ravel()) if isinstance(value, np.ndarray) else list(value)
            if entries and all(isinstance(v, str) for v in entries):
                scope.texts[name] = [str(v) for v in entries]
            elif entries and all(isinstance(v, dict) for v in entries):
                contents.append(f"'{label}' (a struct array)")
            else:
                contents.append(f"'{label}' (a cell array)" if entries else f"'{label}' (an empty cell)")
            continue
        if not isinstance(value, np.ndarray | np.generic | int | float):
            contents.append(f"'{label}' (a {_object_kind(value)})")
            continue
        arr = np.asarray(value)
        if arr.dtype.kind == "c":
            raise IngestError(
                "not_time_data",
                f"{file}: variable '{label}' is complex (a spectrum or FRF); only real "
                "time series can be stored",
                file=file,
                channel=label,
            )
        if arr.dtype.kind not in "fiub":
            contents.append(f"'{label}' ({arr.dtype})")
            continue
        if arr.dtype.byteorder not in "=|":  # big-endian files (v4 SOL2): native order, same values
            arr = arr.astype(arr.dtype.newbyteorder("="))
        if arr.size == 0:
            contents.append(f"'{label}' (empty)")
            continue
        if arr.size == 1:
            scope.scalars[name] = float(arr.ravel()[0])
            continue
        if arr.ndim == 1:
            scope.matrices.append(_Matrix(name, arr.shape[0], 1, arr.dtype, [arr], True))
        elif arr.ndim == 2:
            if arr.shape[0] >= arr.shape[1]:
                cols = [np.ascontiguousarray(arr[:, i]) for i in range(arr.shape[1])]
                scope.matrices.append(_Matrix(name, arr.shape[0], arr.shape[1], arr.dtype, cols, False))
            else:
                cols = [np.ascontiguousarray(arr[i]) for i in range(arr.shape[0])]
                scope.matrices.append(_Matrix(name, arr.shape[1], arr.shape[0], arr.dtype, cols, False))
        else:
            contents.append(f"'{label}' (a {arr.ndim}-D array {' × '.join(str(d) for d in arr.shape)})")


def _probe_v5(path: str | os.PathLike[str], file: str, fmt: str = "5") -> RawLayout:
    """v5/v6/v7 (and v4, ``fmt="4"``) through scipy.io.loadmat, loaded whole."""
    content = _load_v5(path, file)
    top = _Scope("")
    scopes = [top]
    contents: list[str] = []
    _collect_v5(file, content, top, scopes, contents, 0)
    return _interpret(file, fmt, scopes, contents, "memory", path)


def _h5_text(f: h5py.File, obj: Any) -> Any:
    """A MATLAB char dataset → str (row) or list of str (char matrix); a cell of chars → list of str;
    None for anything else (a cell holding numbers …)."""
    cls = h5_matlab_class(obj)
    if not isinstance(obj, h5py.Dataset):
        return None
    if cls == "char":
        if obj.attrs.get("MATLAB_empty", 0):
            return ""
        arr = np.asarray(obj[()]).T  # MATLAB shape
        rows = ["".join(chr(int(c)) for c in row).rstrip() for row in np.atleast_2d(arr)]
        return rows[0] if len(rows) == 1 else rows
    if cls == "cell":
        out = []
        for ref in np.asarray(obj[()]).T.ravel():
            try:
                item = _h5_text(f, f[ref])
            except (KeyError, ValueError, TypeError):
                return None
            if not isinstance(item, str):
                return None
            out.append(item)
        return out
    return None


def _collect_v73(
    f: h5py.File,
    group: h5py.Group,
    file: str,
    scope: _Scope,
    scopes: list[_Scope],
    contents: list[str],
    depth: int,
) -> None:
    """As :func:`_collect_v5` for a v7.3 (HDF5) file: channels are streamed from their datasets."""
    for name, obj in group.items():
        if name.startswith("#"):
            continue
        label = scope.label(name)
        cls = h5_matlab_class(obj)
        if isinstance(obj, h5py.Group):
            if "MATLAB_sparse" in obj.attrs:
                contents.append(f"'{label}' (a sparse matrix)")
            elif cls == "struct" and name.lower() == "units":
                scope.units_struct = {}
                for field_name, item in obj.items():
                    value = _h5_text(f, item)
                    if isinstance(value, str):
                        scope.units_struct[field_name] = value.strip()
            elif cls == "struct" and depth == 0:
                sub = _Scope(name)
                scopes.append(sub)
                _collect_v73(f, obj, file, sub, scopes, contents, 1)
                if not sub.matrices:
                    contents.append(f"'{name}' (a struct without numeric vectors)")
            else:
                contents.append(f"'{label}' (a {'nested struct' if cls == 'struct' else cls or 'group'})")
            continue
        if cls in ("char", "cell"):
            value = _h5_text(f, obj)
            if value is not None:
                scope.texts[name] = value
            else:
                contents.append(f"'{label}' (a cell array)")
            continue
        if cls not in _NUMERIC_CLASSES and cls != "logical":
            if obj.dtype.kind == "V" or (obj.dtype.names and "real" in obj.dtype.names):
                raise IngestError(
                    "not_time_data",
                    f"{file}: variable '{label}' is complex (a spectrum or FRF); "
                    "only real time series can be stored",
                    file=file,
                    channel=label,
                )
            if cls:
                contents.append(f"'{label}' (a {cls})")
                continue
        if obj.dtype.names and "real" in obj.dtype.names:
            raise IngestError(
                "not_time_data", f"{file}: variable '{label}' is complex", file=file, channel=label
            )
        if obj.dtype.kind not in "fiub" or obj.ndim != 2:
            contents.append(f"'{label}' ({obj.ndim}-D {obj.dtype})")
            continue
        if obj.attrs.get("MATLAB_empty", 0):
            contents.append(f"'{label}' (empty)")
            continue
        h_rows, h_cols = (int(v) for v in obj.shape)  # MATLAB shape is (h_cols, h_rows)
        if obj.size == 1:
            scope.scalars[name] = float(np.asarray(obj[()]).ravel()[0])
            continue
        path_name = obj.name
        if h_rows == 1:  # MATLAB column vector (n × 1)
            scope.matrices.append(_Matrix(name, h_cols, 1, obj.dtype, [_Column(path_name, 0, False)], True))
        elif h_cols == 1:  # MATLAB row vector (1 × n)
            scope.matrices.append(_Matrix(name, h_rows, 1, obj.dtype, [_Column(path_name, 0, True)], True))
        elif h_cols >= h_rows:  # MATLAB n × c with n ≥ c: channel i is HDF5 row i
            columns = [_Column(path_name, i, False) for i in range(h_rows)]
            scope.matrices.append(_Matrix(name, h_cols, h_rows, obj.dtype, columns, False))
        else:
            columns = [_Column(path_name, i, True) for i in range(h_cols)]
            scope.matrices.append(_Matrix(name, h_rows, h_cols, obj.dtype, columns, False))


def _probe_v73(path: str | os.PathLike[str], file: str) -> RawLayout:
    top = _Scope("")
    scopes = [top]
    contents: list[str] = []
    with open_h5(path, file) as f:
        check_links(f, file)
        _collect_v73(f, f, file, top, scopes, contents, 0)
    return _interpret(file, "7.3", scopes, contents, "hdf5", path)


def probe(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    limits: IngestLimits | None = None,
) -> RawLayout:
    """Raw channels of a MAT file, after the size limits (:func:`check_v73_sizes`,
    :func:`check_v5_sizes`; ``limits`` default derived from ``max_bytes``)."""
    file = _display(path, filename)
    file_bytes = check_file(path, max_bytes=max_bytes, file=file)
    limits = resolve_limits(limits, max_bytes=max_bytes)
    version = mat_version(path)
    if version == "7.3":
        check_v73_sizes(path, file, file_bytes, limits)
        return _probe_v73(path, file)
    if version == "5":
        check_v5_sizes(path, file, file_bytes, limits)
        return _probe_v5(path, file)
    if version == "4":
        check_v4(path, file)
        return _probe_v5(path, file, fmt="4")
    raise IngestError(
        "corrupt_file",
        f"{file}: no MATLAB file header (a .mat file starts with a 'MATLAB 5.0'/'MATLAB 7.3' "
        "text header or a MATLAB v4 variable header); save it again with save(..., '-v7')",
        file=file,
    )


open = reader_open(probe, "a MAT file")
