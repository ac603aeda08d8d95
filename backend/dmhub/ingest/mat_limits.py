"""Size limits of .mat files, checked before scipy or h5py decode anything: the sizes a v5 file declares
(compressed elements inflated without keeping them, so decompression bombs stop early) and the datasets
of a v7.3 file, against :class:`~.safety.IngestLimits`."""

from __future__ import annotations

import builtins
import os
import struct
from typing import Any

import h5py
import numpy as np

from dmhub.science._lazy import lazy_module

from .base import IngestError
from .hdf5 import check_datasets, check_links, open_h5
from .safety import IngestLimits, bomb, check_decoded, too_large_data

scipy_io = lazy_module("scipy.io")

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


def h5_matlab_class(obj: Any) -> str:
    """The ``MATLAB_class`` attribute of a v7.3 dataset or group (``double``, ``char``, ``struct`` …)."""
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
        cls = h5_matlab_class(obj)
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
        variables = scipy_io.whosmat(path)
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
