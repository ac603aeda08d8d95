"""NumPy .npz → :class:`~dmhub.ingest.base.RecordingData`.

Conventions (``np.savez(path, **arrays)``):

* each 1-D numeric array is a channel named after its key (``Fx=...``);
* a 2-D array ``data`` (or any 2-D array) gives one channel per row (channels × samples; if it has more
  rows than columns, per column), keys ``data[0]`` …, names from a string array ``channel_names`` (or
  ``channels``/``names``) of the same count;
* units from a string array ``units`` aligned with ``channel_names``, or per channel ``unit_<name>``
  (0-d string array);
* the sample rate from ``fs``/``fs_hz`` (or ``dt``), the start time from ``t0``/``t0_s``; a 1-D array
  ``t``/``time`` is the time column.

Loaded with ``allow_pickle=False``: object arrays (which would run pickle code) are refused as
``unsafe_file``.

**Limits** (:class:`~dmhub.ingest.safety.IngestLimits`), checked before anything is decompressed or
allocated (:func:`check_members`): at most ``max_variables`` members; the sizes the ZIP directory
declares (each member's and their sum) against ``max_data_bytes``, the file's decoded budget and
``max_expansion`` × the compressed size (``too_large`` / ``decompression_bomb``); then each member's
``.npy`` header (``numpy.lib.format.read_magic`` / ``read_array_header_*``, a few hundred bytes inflated):
a shape whose ``prod(shape) × itemsize`` exceeds what the member holds is ``decompression_bomb`` (numpy
would allocate the declared size first), text arrays at most ``max_string_bytes``. Only then is the
CRC of every member checked and the arrays loaded.
"""

from __future__ import annotations

import io
import math
import os
import zipfile
from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np

from .base import (
    ArraySource,
    IngestError,
    MetadataValue,
    RawChannel,
    RawLayout,
    TimeAxis,
    named_channel,
    time_column,
    unit_from_lists,
)
from .resolve import reader_open
from .safety import IngestLimits, bomb, check_decoded, check_file, resolve_limits

_FS_KEYS = ("fs", "fs_hz", "sample_rate", "sampling_rate")
_DT_KEYS = ("dt", "dt_s")
_T0_KEYS = ("t0", "t0_s")
_TIME_KEYS = ("t", "time", "t_s")
_NAME_KEYS = ("channel_names", "channels", "names")
NPY_HEADER_SLACK = 4096
"""Bytes of a member's ZIP size allowed for its ``.npy`` header in the directory check."""


def _display(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


def probe(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    max_data_bytes: int | None = None,
    limits: IngestLimits | None = None,
) -> RawLayout:
    """Raw channels of an .npz file (``limits`` default derived from ``max_bytes`` / ``max_data_bytes``)."""
    file = _display(path, filename)
    file_bytes = check_file(path, max_bytes=max_bytes, file=file)
    limits = resolve_limits(limits, max_bytes=max_bytes, max_data_bytes=max_data_bytes)
    try:
        with zipfile.ZipFile(path) as zf:
            check_members(zf, file, file_bytes, limits)
            bad = zf.testzip()
    except zipfile.BadZipFile as exc:
        with io.open(path, "rb") as fh:  # noqa: UP020 - this module defines its own open()
            starts_like_zip = fh.read(4) == b"PK\x03\x04"
        # a ZIP's directory is at its end: a cut-off archive keeps its first header but loses the directory
        code = "truncated_file" if starts_like_zip else "corrupt_file"
        raise IngestError(
            code, f"{file}: the .npz archive cannot be opened ({exc}); upload the complete file", file=file
        ) from None
    except (OSError, EOFError) as exc:
        raise IngestError(
            "truncated_file", f"{file}: the .npz archive is damaged ({exc})", file=file
        ) from None
    if bad is not None:
        raise IngestError(
            "corrupt_file", f"{file}: member {bad!r} of the .npz archive fails its CRC check", file=file
        )
    arrays: dict[str, np.ndarray[Any, Any]] = {}
    try:
        with np.load(path, allow_pickle=False) as content:
            for key in content.files:
                arrays[key] = content[key]
    except ValueError as exc:
        if "pickle" in str(exc).lower() or "object" in str(exc).lower():
            raise IngestError(
                "unsafe_file",
                f"{file}: the archive holds object arrays, which need pickle to load and "
                "are refused; save numeric and string arrays only",
                file=file,
            ) from None
        raise IngestError(
            "corrupt_file", f"{file}: the .npz content cannot be read ({exc})", file=file
        ) from None
    except (OSError, EOFError, zipfile.BadZipFile) as exc:
        raise IngestError(
            "corrupt_file", f"{file}: the .npz content cannot be read ({exc})", file=file
        ) from None
    except MemoryError:
        raise IngestError(
            "too_large", f"{file}: the arrays do not fit in the server's memory; split the record", file=file
        ) from None
    if not arrays:
        raise IngestError("no_channels", f"{file}: the archive holds no arrays", file=file)

    def scalar(keys: Sequence[str]) -> float | None:
        for k in keys:
            if k in arrays and arrays[k].size == 1 and arrays[k].dtype.kind in "fiu":
                return float(arrays[k].ravel()[0])
        return None

    fs = scalar(_FS_KEYS)
    if fs is None:
        dt = scalar(_DT_KEYS)
        fs = 1.0 / dt if dt else None
    t0 = scalar(_T0_KEYS)
    names_list = next(
        (
            arrays[k].astype(str).tolist()
            for k in _NAME_KEYS
            if k in arrays and arrays[k].dtype.kind in "US" and arrays[k].ndim == 1
        ),
        None,
    )
    units_arr = arrays.get("units")
    units_list = (
        units_arr.astype(str).tolist()
        if units_arr is not None and units_arr.dtype.kind in "US" and units_arr.ndim == 1
        else None
    )
    metadata: dict[str, MetadataValue] = {}
    raws: list[RawChannel] = []
    columns: list[np.ndarray[Any, Any]] = []
    time: TimeAxis | None = None
    special = set(_FS_KEYS + _DT_KEYS + _T0_KEYS + _NAME_KEYS) | {"units"}
    for key, arr in arrays.items():
        if key in special or key.startswith("unit_"):
            continue
        if arr.dtype.kind in "US":
            if arr.size == 1:
                metadata[f"npz.{key}"] = str(arr.ravel()[0])[:200]
            continue
        if arr.dtype.kind == "c":
            raise IngestError(
                "not_time_data",
                f"{file}: array '{key}' is complex (a spectrum or FRF); only real time series can be stored",
                file=file,
                channel=key,
            )
        if arr.dtype.kind not in "fiu":
            continue
        if arr.size == 1:
            metadata[f"npz.{key}"] = float(arr.ravel()[0])
            continue
        if arr.ndim == 1:
            unit_arr = arrays.get(f"unit_{key}")
            unit = str(unit_arr.ravel()[0]) if unit_arr is not None and unit_arr.dtype.kind in "US" else None
            if unit is None:
                unit = unit_from_lists(key, names_list, units_list)
            if time is None and key in _TIME_KEYS:
                time, raw = time_column(
                    index=len(raws),
                    key=key,
                    name=key,
                    unit="s",
                    first=float(arr[0]),
                    last=float(arr[-1]),
                    n_samples=arr.shape[0],
                    dtype=arr.dtype,
                )
                raws.append(raw)
                columns.append(arr)
                continue
            raws.append(named_channel(key=key, name=key, unit=unit, n_samples=arr.shape[0], dtype=arr.dtype))
            columns.append(arr)
        elif arr.ndim == 2:
            channel_major = arr.shape[0] <= arr.shape[1]
            n_ch = arr.shape[0] if channel_major else arr.shape[1]
            for i in range(n_ch):
                column = np.ascontiguousarray(arr[i] if channel_major else arr[:, i])
                name = names_list[i] if names_list is not None and len(names_list) == n_ch else f"{key}[{i}]"
                unit = units_list[i] if units_list is not None and len(units_list) == n_ch else None
                unit_arr = arrays.get(f"unit_{name}")
                if unit_arr is not None and unit_arr.dtype.kind in "US":
                    unit = str(unit_arr.ravel()[0])
                raws.append(
                    named_channel(
                        key=f"{key}[{i}]", name=name, unit=unit, n_samples=column.shape[0], dtype=arr.dtype
                    )
                )
                columns.append(column)
    if not raws:
        raise IngestError("no_channels", f"{file}: the archive has no numeric 1-D or 2-D array", file=file)
    return RawLayout(
        file=file,
        format="npz",
        raw_channels=tuple(raws),
        source=ArraySource(columns),
        n_samples=None,
        fs_hz=fs,
        fs_origin="the fs array" if fs else "",
        t0_s=t0,
        time=time,
        metadata=metadata,
    )


open = reader_open(probe, "an .npz archive")


def _member_name(info: zipfile.ZipInfo) -> str:
    return info.filename[:-4] if info.filename.endswith(".npy") else info.filename


def check_members(zf: zipfile.ZipFile, file: str, file_bytes: int, limits: IngestLimits) -> None:
    """The archive's declared sizes and every ``.npy`` header against ``limits`` (module docstring).

    Reads the ZIP directory and, per member, only the ``.npy`` header (its first bytes, inflated
    through ``zipfile``, which never yields more than the member's declared size)."""
    infos = zf.infolist()
    if len(infos) > limits.max_variables:
        raise IngestError(
            "too_large",
            f"{file}: the archive has {len(infos):,} members, more than the limit of "
            f"{limits.max_variables:,}",
            file=file,
        )
    # the directory's sizes include each member's .npy header: allow NPY_HEADER_SLACK bytes for it
    directory = replace(limits, max_data_bytes=limits.max_data_bytes + NPY_HEADER_SLACK * len(infos))
    for info in infos:
        check_decoded(
            file,
            f"array '{_member_name(info)}'",
            info.file_size,
            file_bytes,
            directory,
            stored_bytes=info.compress_size,
            channel=_member_name(info),
        )
    check_decoded(
        file,
        f"the {len(infos)} arrays together",
        sum(i.file_size for i in infos),
        file_bytes,
        directory,
        stored_bytes=sum(i.compress_size for i in infos),
    )
    declared = sum(_check_npy_header(zf, i, file, limits) for i in infos if i.filename.endswith(".npy"))
    check_decoded(file, "the sample arrays' .npy headers together", declared, file_bytes, limits)


def _check_npy_header(zf: zipfile.ZipFile, info: zipfile.ZipInfo, file: str, limits: IngestLimits) -> int:
    """Declared shape × itemsize of one ``.npy`` member against what the member holds; returns it for
    numeric arrays of more than one value (the sample data), else 0."""
    from numpy.lib import format as npy_format

    key = _member_name(info)
    try:
        with zf.open(info) as fh:
            version = npy_format.read_magic(fh)
            if version == (1, 0):
                shape, _fortran, dtype = npy_format.read_array_header_1_0(fh)
            elif version == (2, 0):
                shape, _fortran, dtype = npy_format.read_array_header_2_0(fh)
            else:
                shape, _fortran, dtype = npy_format._read_array_header(fh, version)
            header_bytes = fh.tell()
    except (ValueError, TypeError, SyntaxError, OSError, EOFError, zipfile.BadZipFile) as exc:
        raise IngestError(
            "corrupt_file",
            f"{file}: array '{key}' has an unreadable .npy header ({exc}); save the archive again with numpy.savez",
            file=file,
            channel=key,
        ) from None
    if dtype.hasobject:
        raise IngestError(
            "unsafe_file",
            f"{file}: the archive holds object arrays, which need pickle to load and "
            "are refused; save numeric and string arrays only",
            file=file,
        )
    declared = math.prod(int(v) for v in shape) * int(dtype.itemsize)
    held = info.file_size - header_bytes
    shown = f"array '{key}' (shape {tuple(int(v) for v in shape)}, {dtype})"
    if declared > held:
        raise bomb(
            file,
            f"{shown} declares {declared:,} bytes in its .npy header but its member holds only "
            f"{max(held, 0):,} bytes (the limit is what the member holds)",
            key,
        )
    if dtype.kind in "US" and declared > limits.max_string_bytes:
        raise IngestError(
            "too_large",
            f"{file}: text {shown} has {declared:,} bytes, more than the limit of "
            f"{limits.max_string_bytes:,} bytes for a text array",
            file=file,
            channel=key,
        )
    return declared if dtype.kind in "fiubc" and math.prod(int(v) for v in shape) > 1 else 0
