"""MATLAB .mat (v5/v7 via scipy.io.loadmat, v7.3 = HDF5 via h5py) → :class:`~dmhub.ingest.base.RecordingData`.

Conventions understood (MATLAB names; any case for the special ones):

* each numeric vector is a channel named after its variable (``Fx = randn(1e5, 1)``);
* a numeric matrix gives one channel per column (or per row when it has more columns than rows); keys
  ``data[0]``, ``data[1]`` … (0-based); names from a cell array ``channel_names`` (or ``names``) of the
  same count, else the keys;
* units from a struct ``units`` with one char field per channel (``units.Fx = 'N'``) or a cell array
  ``units`` aligned with ``channel_names``;
* the sample rate from a scalar ``fs``/``Fs``/``fs_hz``/``sample_rate``/``SampleRate`` (or ``dt`` as its
  inverse), the start time from ``t0``/``t0_s``; a vector ``t``/``time`` is the time column;
* other scalars and char variables go to the metadata (``mat.<name>``).

What is not described (no units) is asked for through a mapping. v5/v7 files are loaded whole
(scipy reads them whole anyway; the size limit applies); v7.3 files are streamed from the HDF5 datasets
(MATLAB stores them transposed: a MATLAB ``n × c`` matrix is an HDF5 ``(c, n)`` dataset, so a channel
is one contiguous row).
"""

from __future__ import annotations

import builtins
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import h5py
import numpy as np
import scipy.io

from .base import (
    ArraySource,
    BlockSource,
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
from .hdf5 import _Column, _GenericSource, check_datasets, check_links, open_h5
from .safety import IngestLimits, bomb, check_decoded, check_file, resolve_limits, too_large_data
from .units import lookup_unit

_FS_NAMES = {"fs", "fs_hz", "sample_rate", "samplerate", "sampling_rate", "sampling_frequency", "srate"}
_DT_NAMES = {"dt", "dt_s", "sample_interval"}
_T0_NAMES = {"t0", "t0_s", "start_time"}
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


def mat_version(path: str | os.PathLike[str]) -> str:
    """'5' (v5/v6/v7), '7.3' (HDF5 with a MATLAB header) or '' (no MATLAB header)."""
    with builtins.open(path, "rb") as fh:
        head = fh.read(128)
    if head.startswith(b"MATLAB 7.3"):
        return "7.3"
    if head.startswith(b"MATLAB 5.0") or (len(head) >= 128 and head[126:128] in (b"IM", b"MI")):
        return "5"
    if head.startswith(b"\x89HDF\r\n\x1a\n"):
        return "7.3"
    return ""


@dataclass
class _Matrix:
    """A numeric variable seen as channels: n_samples × n_channels, plus how to fetch them."""

    name: str
    n_samples: int
    n_channels: int
    dtype: np.dtype[Any]
    columns: list[Any]  # per channel: 1-D array (v5) or _Column (v7.3)
    vector: bool


def _interpret(
    file: str,
    fmt: str,
    matrices: list[_Matrix],
    scalars: dict[str, float],
    texts: dict[str, Any],
    units_struct: dict[str, str] | None,
    source_kind: str,
    path: str | os.PathLike[str],
) -> RawLayout:
    lower_scalars = {k.lower(): v for k, v in scalars.items()}
    fs = next((lower_scalars[k] for k in _FS_NAMES if k in lower_scalars), None)
    if fs is None:
        dt = next((lower_scalars[k] for k in _DT_NAMES if k in lower_scalars), None)
        fs = 1.0 / dt if dt else None
    t0 = next((lower_scalars[k] for k in _T0_NAMES if k in lower_scalars), None)
    name_list: list[str] | None = None
    unit_list: list[str] | None = None
    for key, value in texts.items():
        if key.lower() in _NAME_LISTS and isinstance(value, list):
            name_list = [str(v) for v in value]
        if key.lower() == "units" and isinstance(value, list):
            unit_list = [str(v) for v in value]
    metadata: dict[str, MetadataValue] = {"mat.version": fmt}
    for key, value in list(scalars.items())[:50]:
        if key.lower() not in _FS_NAMES | _DT_NAMES | _T0_NAMES:
            metadata[f"mat.{key}"] = float(value)
    for key, value in list(texts.items())[:50]:
        if isinstance(value, str):
            metadata[f"mat.{key}"] = value[:200]

    raws: list[RawChannel] = []
    fetch: list[Any] = []
    time: TimeAxis | None = None
    multi = [m for m in matrices if not m.vector]
    for m in matrices:
        if m.vector and time is None and m.name.lower() in _TIME_NAMES:
            column = m.columns[0]
            first, last = _ends(column, path, file)
            info = lookup_unit((units_struct or {}).get(m.name, "s"))
            factor = info.factor if info is not None and info.quantity == "time" else 1.0
            resolution = (
                float(np.spacing(np.asarray(max(abs(first), abs(last)), dtype=m.dtype)))
                if m.dtype.kind == "f"
                else 1.0
            )
            time = TimeAxis(
                index=len(raws),
                first_s=first * factor,
                last_s=last * factor,
                resolution_s=resolution * factor,
                factor=factor,
            )
            raws.append(
                RawChannel(
                    key=m.name,
                    name=m.name,
                    unit="s",
                    quantity="time",
                    n_samples=m.n_samples,
                    dtype=str(m.dtype),
                    is_time=True,
                )
            )
            fetch.append(column)
            continue
        for i in range(m.n_channels):
            if m.vector:
                key = m.name
                name = m.name
            else:
                key = f"{m.name}[{i}]"
                name = (
                    name_list[i]
                    if name_list is not None and len(name_list) == m.n_channels and len(multi) == 1
                    else key
                )
            unit = (units_struct or {}).get(name) or (units_struct or {}).get(key)
            if (
                unit is None
                and unit_list is not None
                and name_list is not None
                and name in name_list
                and len(unit_list) == len(name_list)
            ):
                unit = unit_list[name_list.index(name)]
            quantity, axis, sensor = infer_from_name(name)
            raws.append(
                RawChannel(
                    key=key,
                    name=name,
                    unit=unit or None,
                    quantity=quantity,
                    axis=axis,
                    sensor=sensor,
                    n_samples=m.n_samples,
                    dtype=str(m.dtype),
                )
            )
            fetch.append(m.columns[i])
    if not raws:
        raise IngestError(
            "no_channels", f"{file}: the MAT file has no numeric vector or matrix variable", file=file
        )
    source: BlockSource = ArraySource(fetch) if source_kind == "memory" else _GenericSource(path, file, fetch)
    return RawLayout(
        file=file,
        format="mat",
        raw_channels=tuple(raws),
        source=source,
        n_samples=None,
        fs_hz=fs,
        fs_origin="the sample-rate variable" if fs else "",
        t0_s=t0,
        time=time,
        metadata=metadata,
    )


def _ends(column: Any, path: str | os.PathLike[str], file: str) -> tuple[float, float]:
    if isinstance(column, np.ndarray):
        return float(column[0]), float(column[-1])
    with open_h5(path, file) as f:
        ds = f[column.path]
        if column.sample_major:
            return float(ds[0, column.index]), float(ds[-1, column.index])
        return float(ds[column.index, 0]), float(ds[column.index, -1])


def _probe_v5(path: str | os.PathLike[str], file: str) -> RawLayout:
    try:
        content = scipy.io.loadmat(path, simplify_cells=True, mat_dtype=False)
    except (OSError, ValueError, TypeError, EOFError) as exc:
        text = str(exc)
        if "could not read bytes" in text or "truncated" in text.lower() or isinstance(exc, EOFError):
            raise IngestError(
                "truncated_file",
                f"{file}: the MAT file ends too early ({text}); upload the complete file",
                file=file,
            ) from None
        raise IngestError(
            "corrupt_file", f"{file}: the MAT file cannot be read ({text})", file=file
        ) from None
    matrices: list[_Matrix] = []
    scalars: dict[str, float] = {}
    texts: dict[str, Any] = {}
    units_struct: dict[str, str] | None = None
    for name, value in content.items():
        if name.startswith("__"):
            continue
        if isinstance(value, dict):
            if name.lower() == "units":
                units_struct = {str(k): str(v) for k, v in value.items() if isinstance(v, str)}
            continue
        if isinstance(value, str):
            texts[name] = value
            continue
        if isinstance(value, list) or (isinstance(value, np.ndarray) and value.dtype == object):
            items = list(value)
            if all(isinstance(v, str) for v in items):
                texts[name] = [str(v) for v in items]
            continue
        arr = np.asarray(value)
        if arr.dtype.kind == "c":
            raise IngestError(
                "not_time_data",
                f"{file}: variable '{name}' is complex (a spectrum or FRF); only real "
                "time series can be stored",
                file=file,
                channel=name,
            )
        if arr.dtype.kind not in "fiub":
            continue
        if arr.size == 1:
            scalars[name] = float(arr.ravel()[0])
            continue
        if arr.ndim == 1:
            matrices.append(_Matrix(name, arr.shape[0], 1, arr.dtype, [arr], True))
        elif arr.ndim == 2:
            if arr.shape[0] >= arr.shape[1]:
                cols = [np.ascontiguousarray(arr[:, i]) for i in range(arr.shape[1])]
                matrices.append(_Matrix(name, arr.shape[0], arr.shape[1], arr.dtype, cols, False))
            else:
                cols = [np.ascontiguousarray(arr[i]) for i in range(arr.shape[0])]
                matrices.append(_Matrix(name, arr.shape[1], arr.shape[0], arr.dtype, cols, False))
    return _interpret(file, "5", matrices, scalars, texts, units_struct, "memory", path)


def _h5_text(f: h5py.File, obj: Any) -> Any:
    """A MATLAB char dataset → str (row) or list of str (char matrix); a cell of chars → list of str."""
    cls = obj.attrs.get("MATLAB_class", b"")
    cls = cls.decode() if isinstance(cls, bytes) else str(cls)
    if cls == "char":
        if obj.attrs.get("MATLAB_empty", 0):
            return ""
        arr = np.asarray(obj[()]).T  # MATLAB shape
        rows = ["".join(chr(int(c)) for c in row) for row in np.atleast_2d(arr)]
        return rows[0] if len(rows) == 1 else rows
    if cls == "cell":
        out = []
        for ref in np.asarray(obj[()]).T.ravel():
            item = _h5_text(f, f[ref])
            out.append(item if isinstance(item, str) else str(item))
        return out
    return None


def _probe_v73(path: str | os.PathLike[str], file: str) -> RawLayout:
    matrices: list[_Matrix] = []
    scalars: dict[str, float] = {}
    texts: dict[str, Any] = {}
    units_struct: dict[str, str] | None = None
    with open_h5(path, file) as f:
        check_links(f, file)
        for name, obj in f.items():
            if name.startswith("#"):
                continue
            cls = obj.attrs.get("MATLAB_class", b"")
            cls = cls.decode() if isinstance(cls, bytes) else str(cls)
            if isinstance(obj, h5py.Group):
                if cls == "struct" and name.lower() == "units":
                    units_struct = {}
                    for field_name, field in obj.items():
                        value = _h5_text(f, field) if isinstance(field, h5py.Dataset) else None
                        if isinstance(value, str):
                            units_struct[field_name] = value
                continue
            if cls in ("char", "cell"):
                value = _h5_text(f, obj)
                if value is not None:
                    texts[name] = value
                continue
            if cls not in _NUMERIC_CLASSES and cls != "logical":
                if obj.dtype.kind == "V" or (obj.dtype.names and "real" in obj.dtype.names):
                    raise IngestError(
                        "not_time_data",
                        f"{file}: variable '{name}' is complex (a spectrum or FRF); "
                        "only real time series can be stored",
                        file=file,
                        channel=name,
                    )
                if cls:
                    continue
            if obj.dtype.kind not in "fiub" or obj.ndim != 2:
                if obj.dtype.names and "real" in obj.dtype.names:
                    raise IngestError(
                        "not_time_data", f"{file}: variable '{name}' is complex", file=file, channel=name
                    )
                continue
            if obj.attrs.get("MATLAB_empty", 0):
                continue
            h_rows, h_cols = (int(v) for v in obj.shape)  # MATLAB shape is (h_cols, h_rows)
            if obj.size == 1:
                scalars[name] = float(np.asarray(obj[()]).ravel()[0])
                continue
            path_name = "/" + name
            if h_rows == 1:  # MATLAB column vector (n × 1)
                matrices.append(_Matrix(name, h_cols, 1, obj.dtype, [_Column(path_name, 0, False)], True))
            elif h_cols == 1:  # MATLAB row vector (1 × n)
                matrices.append(_Matrix(name, h_rows, 1, obj.dtype, [_Column(path_name, 0, True)], True))
            elif h_cols >= h_rows:  # MATLAB n × c with n ≥ c: channel i is HDF5 row i
                matrices.append(
                    _Matrix(
                        name,
                        h_cols,
                        h_rows,
                        obj.dtype,
                        [_Column(path_name, i, False) for i in range(h_rows)],
                        False,
                    )
                )
            else:
                matrices.append(
                    _Matrix(
                        name,
                        h_rows,
                        h_cols,
                        obj.dtype,
                        [_Column(path_name, i, True) for i in range(h_cols)],
                        False,
                    )
                )
    return _interpret(file, "7.3", matrices, scalars, texts, units_struct, "hdf5", path)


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
    raise IngestError(
        "corrupt_file",
        f"{file}: no MATLAB file header (a .mat file starts with 'MATLAB 5.0' or "
        "'MATLAB 7.3'); MATLAB v4 files are not supported — save with save(..., '-v7')",
        file=file,
    )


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
    """Open a MAT file (see the module docstring); raises :class:`IngestError`."""
    limits = resolve_limits(limits, max_bytes=max_bytes, max_data_bytes=max_data_bytes)
    layout = probe(path, filename=filename, max_bytes=max_bytes, limits=limits)
    return resolve_layout(
        layout, mapping=mapping, fs_hz=fs_hz, t0_s=t0_s, max_data_bytes=limits.max_data_bytes
    )


# ----------------------------------------------------------------------------------------------------
# size limits, checked before scipy or h5py decode anything (decompression and declared-size bombs)

_MAT5_COMPRESSED = 15
_MAT5_MATRIX = 14
_CLASS_ITEMSIZE = {
    "double": 8,
    "single": 4,
    "int8": 1,
    "uint8": 1,
    "int16": 2,
    "uint16": 2,
    "int32": 4,
    "uint32": 4,
    "int64": 8,
    "uint64": 8,
    "logical": 1,
    "char": 2,
}


def _h5_class(obj: Any) -> str:
    cls = obj.attrs.get("MATLAB_class", b"")
    return cls.decode(errors="replace") if isinstance(cls, bytes) else str(cls)


def check_v73_sizes(path: str | os.PathLike[str], file: str, file_bytes: int, limits: IngestLimits) -> None:
    """MAT 7.3 (HDF5) limits, from the declared shapes and storage only: at most ``max_variables``
    objects; every char array (also inside cells and structs) at most ``max_string_bytes``; every
    cell at most ``max_variables`` elements; the numeric top-level variables as HDF5 channel datasets
    (:func:`~dmhub.ingest.hdf5.check_datasets`: fill-value and compression bombs, chunks, total)."""
    numeric: list[tuple[str, h5py.Dataset]] = []
    problem: list[IngestError] = []

    def visit(name: str, obj: Any) -> bool | None:
        if not isinstance(obj, h5py.Dataset):
            return None
        cls = _h5_class(obj)
        n_bytes = int(np.prod(obj.shape, dtype=object)) * int(obj.dtype.itemsize)
        if cls == "char" and n_bytes > limits.max_string_bytes:
            problem.append(
                IngestError(
                    "too_large",
                    f"{file}: char variable '{name}' declares {n_bytes:,} bytes of text, more than the "
                    f"limit of {limits.max_string_bytes:,} bytes for a text variable; store long text "
                    "elsewhere",
                    file=file,
                    channel=name,
                )
            )
            return True
        if cls == "cell" and int(obj.size) > limits.max_variables:
            problem.append(
                IngestError(
                    "too_large",
                    f"{file}: cell array '{name}' has {int(obj.size):,} elements, more than the limit of "
                    f"{limits.max_variables:,}",
                    file=file,
                    channel=name,
                )
            )
            return True
        if "/" not in name and not name.startswith("#") and obj.dtype.kind in "fiub" and obj.ndim == 2:
            numeric.append(("/" + name, obj))
        return None

    with open_h5(path, file) as f:
        check_links(f, file, limits)
        f.visititems(visit)
        if problem:
            raise problem[0]
        check_datasets(numeric, file, file_bytes, limits)


def check_v5_sizes(path: str | os.PathLike[str], file: str, file_bytes: int, limits: IngestLimits) -> None:
    """MAT v5/v7 limits, before ``scipy.io.loadmat`` allocates what the headers declare.

    1. ``scipy.io.whosmat`` (reads each variable's header only; a compressed variable is inflated
       just far enough for its header): at most ``max_variables`` variables; the numeric ones'
       declared ``rows × cols × itemsize`` summed against ``max_data_bytes`` and the file's decoded
       budget; each char variable at most ``max_string_bytes`` (2 bytes per character).
    2. The compressed variables are inflated in 1 MiB pieces and only counted (nothing kept), stopping
       as soon as the total exceeds the decoded budget (``decompression_bomb``; this also covers cells
       and structs whose content whosmat does not show).

    Step 2 runs first: scipy inflates a compressed variable's first 128 KiB of input whole even to
    read its header (up to ~130 MB for zeros), so the budget must hold before whosmat runs. A file
    scipy cannot list is left to ``loadmat`` to report (truncated or corrupt).
    """
    _count_inflated_v5(path, file, file_bytes, limits)
    try:
        variables = scipy.io.whosmat(path)
    except Exception:  # loadmat raises the same on the same bytes, with the right message
        variables = []
    if len(variables) > limits.max_variables:
        raise IngestError(
            "too_large",
            f"{file}: the MAT file has {len(variables):,} variables, more than the limit of "
            f"{limits.max_variables:,}",
            file=file,
        )
    total = 0
    for name, shape, cls in variables:
        n = int(np.prod(shape, dtype=object)) if shape else 0
        if cls == "char" and n * 2 > limits.max_string_bytes:
            raise IngestError(
                "too_large",
                f"{file}: char variable '{name}' declares {n:,} characters, more than the limit of "
                f"{limits.max_string_bytes // 2:,} for a text variable; store long text elsewhere",
                file=file,
                channel=name,
            )
        if cls in _CLASS_ITEMSIZE and cls != "char":
            declared = n * _CLASS_ITEMSIZE[cls]
            what = f"variable '{name}' ({' × '.join(str(v) for v in shape)} {cls})"
            if declared > limits.max_data_bytes:
                raise too_large_data(file, what, declared, limits, name)
            check_decoded(file, what, declared, file_bytes, limits, channel=name)
            total += declared
    check_decoded(file, f"the {len(variables)} variables together", total, file_bytes, limits)


def _count_inflated_v5(
    path: str | os.PathLike[str], file: str, file_bytes: int, limits: IngestLimits
) -> None:
    """Inflate each top-level compressed element of a v5 file in 1 MiB pieces without keeping it;
    raise ``decompression_bomb`` (naming the variable, read from the inflated header) once the
    inflated total passes the decoded budget."""
    import struct
    import zlib

    budget = limits.decoded_budget(file_bytes)
    piece = 1 << 20
    total = 0
    with builtins.open(path, "rb") as fh:
        head = fh.read(128)
        endian = ">" if head[126:128] == b"MI" else "<"
        index = 0
        while True:
            tag = fh.read(8)
            if len(tag) < 8:
                return
            mdtype, byte_count = struct.unpack(endian + "II", tag)
            name = f"#{index + 1}"
            if mdtype != _MAT5_COMPRESSED:
                if mdtype != _MAT5_MATRIX:
                    return  # not a v5 element stream: loadmat reports it
                total += byte_count
                fh.seek(byte_count, 1)
            else:
                inflater = zlib.decompressobj()
                left = byte_count
                while left > 0 and not inflater.eof:
                    data = fh.read(min(piece, left))
                    if not data:
                        return  # truncated: loadmat reports it
                    left -= len(data)
                    try:
                        out = inflater.decompress(data, piece)
                        if total == 0 or name.startswith("#"):
                            name = _v5_name(out, endian) or name
                        total += len(out)
                        while inflater.unconsumed_tail and total <= budget:
                            total += len(inflater.decompress(inflater.unconsumed_tail, piece))
                    except zlib.error:
                        return  # damaged stream: loadmat reports it
                    if total > budget:
                        raise bomb(
                            file,
                            f"the compressed variables up to '{name}' inflate to more than "
                            f"{budget / 2**20:,.1f} MiB from a {file_bytes:,}-byte file; at most "
                            f"{limits.max_expansion:g}× the file size is accepted",
                            name,
                        )
                fh.seek(left, 1)
            index += 1


def _v5_name(head: bytes, endian: str) -> str | None:
    """The variable name in the first inflated bytes of a v5 miMATRIX element (tag, array flags,
    dimensions, name), or None when they are too short or not one."""
    import struct

    try:
        mdtype, _ = struct.unpack_from(endian + "II", head, 0)
        if mdtype != _MAT5_MATRIX:
            return None
        pos = 8 + 16  # array flags: tag + 8 bytes
        _, dims_bytes = struct.unpack_from(endian + "II", head, pos)
        pos += 8 + dims_bytes + (-dims_bytes % 8)
        word = struct.unpack_from(endian + "I", head, pos)[0]
        if word >> 16:  # small element: length in the upper half, data in the same 8 bytes
            raw = head[pos + 4 : pos + 4 + (word >> 16)]
        else:
            length = struct.unpack_from(endian + "I", head, pos + 4)[0]
            raw = head[pos + 8 : pos + 8 + min(length, 64)]
        return raw.decode("latin-1") or None
    except struct.error:
        return None
