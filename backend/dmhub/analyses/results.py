"""Result arrays of an analysis: the in-memory form, the HDF5 blob, CSV tables and plotting payloads.

**HDF5 layout** (``dmhub.analysis`` version 1), written deterministically (no timestamps, sorted JSON) so
that recomputing an analysis gives the same bytes and hence the same SHA-256:

* root attributes ``dmhub_format``, ``format_version``, ``kind``, ``channels``, ``channel_units`` and
  ``metadata_json`` (parameters as requested and as resolved, inputs with their SHA-256, software);
* ``/axes/<name>`` one-dimensional coordinates (``freq_hz``, ``speed_rad_s``, ``time_s`` …) with ``unit``;
* ``/<table>/<array>`` the results, each with ``dims`` (JSON list; ``"channel"`` first for per-channel
  arrays, then axis names or a row dimension without coordinates), ``unit`` (JSON: one per channel or one
  string) and ``description``. Complex arrays are stored as HDF5 compound (r, i), booleans as uint8.

**CSV** is made from one table: the axes of its dimensions as columns (long form when there are several —
one row per speed × frequency), then one column per channel and array, ``"<channel> <array> [<unit>]"``.
Floats are printed with ``repr`` (the shortest text that reads back to the same double).

**Plots** are decimated on the server: a spectrum is cut into logarithmic frequency buckets and each keeps
the bin of its maximum, so no peak is lost however few points are sent (:func:`log_bucket_indices`); time
series keep each bucket's minimum and maximum.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import IO, Any

import h5py
import numpy as np
from numpy.typing import NDArray

FORMAT = "dmhub.analysis"
FORMAT_VERSION = 1
CHANNEL = "channel"

_STR = h5py.string_dtype("utf-8")


# --- in memory ------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Axis:
    name: str
    values: NDArray[Any]
    unit: str
    description: str = ""


@dataclass(frozen=True)
class Array:
    """One result array. ``unit`` is one string per channel when ``dims[0] == "channel"``."""

    name: str
    data: NDArray[Any]
    dims: tuple[str, ...]
    unit: tuple[str, ...] | str
    description: str = ""

    @property
    def per_channel(self) -> bool:
        return bool(self.dims) and self.dims[0] == CHANNEL

    @property
    def value_dims(self) -> tuple[str, ...]:
        return self.dims[1:] if self.per_channel else self.dims

    def unit_of(self, channel_index: int | None) -> str:
        if isinstance(self.unit, str):
            return self.unit
        return self.unit[channel_index or 0]


@dataclass(frozen=True)
class Table:
    name: str
    arrays: tuple[Array, ...]

    def __post_init__(self) -> None:
        dims = {a.value_dims for a in self.arrays}
        if len(dims) > 1:
            raise ValueError(f"table {self.name!r} mixes dimensions {sorted(dims)}")

    @property
    def value_dims(self) -> tuple[str, ...]:
        return self.arrays[0].value_dims if self.arrays else ()

    def array(self, name: str) -> Array:
        for a in self.arrays:
            if a.name == name:
                return a
        raise KeyError(f"table {self.name!r} has no array {name!r}")


@dataclass(frozen=True)
class ResultData:
    kind: str
    channels: tuple[str, ...]
    channel_units: tuple[str, ...]
    axes: dict[str, Axis]
    tables: dict[str, Table]
    metadata: dict[str, Any] = field(default_factory=dict)

    def table(self, name: str | None = None) -> Table:
        if name is None:
            return next(iter(self.tables.values()))
        try:
            return self.tables[name]
        except KeyError:
            raise KeyError(f"no table {name!r}; tables are {', '.join(self.tables)}") from None

    def channel_index(self, name: str) -> int:
        try:
            return self.channels.index(name)
        except ValueError:
            raise KeyError(f"no channel {name!r}; channels are {', '.join(self.channels)}") from None

    def select(self, channels: Sequence[str]) -> ResultData:
        """The same result restricted to some channels (per-channel arrays sliced, row tables filtered
        on their ``channel`` column)."""
        idx = [self.channel_index(c) for c in channels]
        names = [self.channels[i] for i in idx]
        tables: dict[str, Table] = {}
        for tname, table in self.tables.items():
            arrays = []
            keep_rows: NDArray[np.bool_] | None = None
            channel_column = next((a for a in table.arrays if a.name == CHANNEL and not a.per_channel), None)
            if channel_column is not None:
                keep_rows = np.isin(channel_column.data.astype(str), names)
            for a in table.arrays:
                if a.per_channel:
                    unit = a.unit if isinstance(a.unit, str) else tuple(a.unit[i] for i in idx)
                    arrays.append(replace(a, data=a.data[idx], unit=unit))
                elif keep_rows is not None and a.data.ndim >= 1 and a.data.shape[0] == keep_rows.size:
                    arrays.append(replace(a, data=a.data[keep_rows]))
                else:
                    arrays.append(a)
            tables[tname] = Table(tname, tuple(arrays))
        return replace(
            self,
            channels=tuple(names),
            channel_units=tuple(self.channel_units[i] for i in idx),
            tables=tables,
        )

    def listing(self) -> dict[str, list[str]]:
        return {name: [a.name for a in t.arrays] for name, t in self.tables.items()}


# --- HDF5 -----------------------------------------------------------------------------------------------


def _json(value: Any) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=True)


def _group(parent: h5py.Group, name: str) -> h5py.Group:
    """A group without modification times (HDF5 tracks object times by default; they would make two
    identical results differ in bytes)."""
    gcpl = h5py.h5p.create(h5py.h5p.GROUP_CREATE)
    gcpl.set_obj_track_times(False)
    gid = h5py.h5g.create(parent.id, name.encode(), gcpl=gcpl)
    return h5py.Group(gid)


def _dataset(parent: h5py.Group, name: str, data: NDArray[Any]) -> h5py.Dataset:
    arr = np.asarray(data)
    if arr.dtype.kind in ("U", "O", "S"):
        return parent.create_dataset(name, data=arr.astype(object), dtype=_STR, track_times=False)
    if arr.dtype == np.bool_:
        ds = parent.create_dataset(name, data=arr.astype(np.uint8), track_times=False)
        ds.attrs["dtype"] = "bool"
        return ds
    return parent.create_dataset(name, data=arr, track_times=False)


def write_hdf5(result: ResultData, dest: str | Path | IO[bytes]) -> None:
    """Write ``result`` in the layout of the module notes."""
    with h5py.File(dest, "w", track_order=False) as f:
        f.attrs["dmhub_format"] = FORMAT
        f.attrs["format_version"] = np.int64(FORMAT_VERSION)
        f.attrs["kind"] = result.kind
        f.attrs["channels_json"] = _json(list(result.channels))
        f.attrs["channel_units_json"] = _json(list(result.channel_units))
        f.attrs["metadata_json"] = _json(result.metadata)
        f.attrs["tables_json"] = _json(list(result.tables))
        axes = _group(f, "axes")
        for name, axis in result.axes.items():
            ds = _dataset(axes, name, axis.values)
            ds.attrs["unit"] = axis.unit
            ds.attrs["description"] = axis.description
        for tname, table in result.tables.items():
            g = _group(f, tname)
            g.attrs["order_json"] = _json([a.name for a in table.arrays])
            for a in table.arrays:
                ds = _dataset(g, a.name, a.data)
                ds.attrs["dims_json"] = _json(list(a.dims))
                ds.attrs["unit_json"] = _json(a.unit if isinstance(a.unit, str) else list(a.unit))
                ds.attrs["description"] = a.description


def _read_dataset(ds: h5py.Dataset) -> NDArray[Any]:
    if h5py.check_string_dtype(ds.dtype) is not None:
        return np.asarray(ds.asstr()[()], dtype=object).astype(str)
    data = ds[()]
    if ds.attrs.get("dtype") == "bool":
        return np.asarray(data, dtype=np.bool_)
    return np.asarray(data)


def read_hdf5(source: str | Path | IO[bytes]) -> ResultData:
    """Read a result written by :func:`write_hdf5`; arrays come back bit for bit."""
    with h5py.File(source, "r") as f:
        if f.attrs.get("dmhub_format") != FORMAT:
            raise ValueError("not a dmhub analysis result (no dmhub_format attribute)")
        f_kind = f.attrs["kind"]
        channels = tuple(json.loads(f.attrs["channels_json"]))
        units = tuple(json.loads(f.attrs["channel_units_json"]))
        metadata = json.loads(f.attrs["metadata_json"])
        axes = {
            name: Axis(name, _read_dataset(ds), str(ds.attrs["unit"]), str(ds.attrs["description"]))
            for name, ds in f["axes"].items()
        }
        tables: dict[str, Table] = {}
        for tname in json.loads(f.attrs["tables_json"]):
            g = f[tname]
            arrays = []
            for aname in json.loads(g.attrs["order_json"]):
                ds = g[aname]
                unit = json.loads(ds.attrs["unit_json"])
                arrays.append(
                    Array(
                        aname,
                        _read_dataset(ds),
                        tuple(json.loads(ds.attrs["dims_json"])),
                        unit if isinstance(unit, str) else tuple(unit),
                        str(ds.attrs["description"]),
                    )
                )
            tables[tname] = Table(tname, tuple(arrays))
    return ResultData(str(f_kind), channels, units, axes, tables, metadata)


def read_listing(source: str | Path | IO[bytes]) -> dict[str, list[str]]:
    """The tables of a stored result and their arrays, without reading any array."""
    with h5py.File(source, "r") as f:
        return {
            name: list(json.loads(f[name].attrs["order_json"])) for name in json.loads(f.attrs["tables_json"])
        }


def write_result_blob(result: ResultData, blobs: Any) -> tuple[str, int]:
    """Write the HDF5 file into the blob store (temporary name, then atomic rename): (sha256, size)."""
    fh, tmp = blobs.temporary_file()
    fh.close()
    try:
        write_hdf5(result, tmp)
        info = blobs.adopt(tmp)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return info.sha256, info.size_bytes


def hdf5_bytes(result: ResultData) -> bytes:
    buffer = io.BytesIO()
    write_hdf5(result, buffer)
    return buffer.getvalue()


# --- CSV ------------------------------------------------------------------------------------------------


def _cell(value: Any) -> str:
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (bool, np.bool_)):
        return "1" if value else "0"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return str(value)


def csv_columns(result: ResultData, table: Table) -> list[tuple[str, NDArray[Any]]]:
    """The CSV columns of one table, each flattened to the long form of its dimensions."""
    dims = table.value_dims
    if not dims and table.arrays and all(a.per_channel for a in table.arrays):
        # one value per channel (whole-record statistics): one row per channel, its unit in a column
        rows: list[tuple[str, NDArray[Any]]] = [
            ("channel", np.array(result.channels, dtype=object)),
            ("unit", np.array(result.channel_units, dtype=object)),
        ]
        return rows + [(a.name, np.asarray(a.data)) for a in table.arrays]
    sizes: list[int] = []
    for a in table.arrays:
        shape = a.data.shape[1:] if a.per_channel else a.data.shape
        sizes = list(shape)
        break
    columns: list[tuple[str, NDArray[Any]]] = []
    if len(dims) >= 1:
        grids = np.meshgrid(*[np.arange(n) for n in sizes], indexing="ij") if sizes else []
        for d, name in enumerate(dims):
            axis = result.axes.get(name)
            if axis is not None:
                label = f"{name} [{axis.unit}]" if axis.unit else name
                columns.append((label, axis.values[grids[d].ravel()]))
    for a in table.arrays:
        targets: list[tuple[str, NDArray[Any], str]] = []
        if a.per_channel:
            for i, ch in enumerate(result.channels):
                targets.append((f"{ch} {a.name}", a.data[i], a.unit_of(i)))
        else:
            targets.append((a.name, a.data, a.unit_of(None)))
        for label, values, unit in targets:
            flat = np.asarray(values).reshape(-1)
            suffix = f" [{unit}]" if unit else ""
            if np.iscomplexobj(flat):
                columns.append((f"{label} (real){suffix}", flat.real))
                columns.append((f"{label} (imag){suffix}", flat.imag))
            else:
                columns.append((f"{label}{suffix}", flat))
    return columns


def iter_csv(
    result: ResultData, table_name: str | None = None, *, rows_per_chunk: int = 2000
) -> Iterator[str]:
    """CSV text of one table, in chunks (header first)."""
    table = result.table(table_name)
    columns = csv_columns(result, table)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow([name for name, _ in columns])
    n_rows = len(columns[0][1]) if columns else 0
    for start in range(0, n_rows, rows_per_chunk):
        stop = min(n_rows, start + rows_per_chunk)
        blocks = [col[start:stop].tolist() for _, col in columns]
        for row in zip(*blocks, strict=True):
            writer.writerow([_cell(v) for v in row])
        yield buffer.getvalue()
        buffer.seek(0)
        buffer.truncate()
    rest = buffer.getvalue()
    if rest or n_rows == 0:
        yield rest


# --- JSON helpers ---------------------------------------------------------------------------------------


def jsonable(value: Any) -> Any:
    """Plain JSON: numpy scalars and arrays to Python, NaN and ±inf to None (strict JSON has neither)."""
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, (np.bool_, bool)):
        return bool(value)
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        f = float(value)
        return f if math.isfinite(f) else None
    return value


def quantity(value: Any, unit: str) -> dict[str, Any]:
    """``{"value": v, "unit": u}`` for a summary entry whose unit depends on the channel."""
    return {"value": jsonable(value), "unit": unit}
