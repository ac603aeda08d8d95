"""Helpers for the ingest tests: writers for MATLAB v7.3 (as MATLAB lays it out) and UFF 58 datasets."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
SHARED_UFF = REPO_ROOT.parent / "shared/data/uff"
BAD_DIR = REPO_ROOT / "tests/data/bad"


def _matlab_char(group: h5py.Group, name: str, text: str) -> h5py.Dataset:
    # MATLAB stores a 1×k char row as uint16 with HDF5 shape (k, 1)
    ds = group.create_dataset(name, data=np.array([[ord(c)] for c in text], dtype=np.uint16))
    ds.attrs["MATLAB_class"] = np.bytes_(b"char")
    ds.attrs["MATLAB_int_decode"] = np.int32(2)
    return ds


_MATLAB_CLASSES = {
    np.dtype("float64"): b"double",
    np.dtype("float32"): b"single",
    np.dtype("int16"): b"int16",
    np.dtype("int32"): b"int32",
    np.dtype("uint8"): b"uint8",
}


def _matlab_value(group: h5py.Group, refs: h5py.Group, name: str, value: Any) -> None:
    if isinstance(value, str):  # 1×k char
        _matlab_char(group, name, value)
    elif isinstance(value, dict):  # scalar struct: its fields (text, numeric, cells, structs)
        g = group.create_group(name)
        g.attrs["MATLAB_class"] = np.bytes_(b"struct")
        for field, item in value.items():
            _matlab_value(g, refs, field, item)
    elif isinstance(value, list):  # 1×c cell of char
        ref_ds = group.create_dataset(name, shape=(len(value), 1), dtype=h5py.ref_dtype)
        for i, text in enumerate(value):
            item = _matlab_char(refs, f"r{len(refs)}", text)
            ref_ds[i, 0] = item.ref
        ref_ds.attrs["MATLAB_class"] = np.bytes_(b"cell")
    else:
        arr = np.asarray(value)
        matlab = arr.reshape(-1, 1) if arr.ndim <= 1 else arr  # MATLAB shape (n × 1 for vectors)
        ds = group.create_dataset(name, data=np.ascontiguousarray(matlab.T))
        ds.attrs["MATLAB_class"] = np.bytes_(_MATLAB_CLASSES[arr.dtype])


def write_mat73(path: Path, variables: dict[str, Any], *, header: bytes | None = None) -> None:
    """Write ``variables`` the way MATLAB's ``save -v7.3`` does: 512-byte text header, HDF5 datasets
    transposed (a MATLAB n × c matrix is an HDF5 (c, n) dataset), MATLAB_class attributes, char as uint16,
    cells as object references into /#refs#, structs as groups (fields: text, numbers, cells, structs).
    ``header`` replaces the header text (other tools write e.g. "MATLAB 7.0 MAT-file … HDF5 schema")."""
    with h5py.File(path, "w", userblock_size=512) as f:
        refs = f.create_group("#refs#")
        for name, value in variables.items():
            _matlab_value(f, refs, name, value)
    if header is None:
        header = (
            b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Jan  1 00:00:00 2024 HDF5 schema 1.00 ."
        )
    block = header.ljust(116, b" ") + b"\x00" * 8 + b"\x00\x02" + b"IM"
    block = block.ljust(512, b"\x00")
    with open(path, "r+b") as fh:
        fh.write(block)


def uff58(**fields: Any) -> dict[str, Any]:
    """A complete dataset-58 dict for ``pyuff.UFF.write_sets``."""
    dset: dict[str, Any] = {
        "type": 58, "binary": 0, "id1": "NONE", "id2": "NONE", "id3": "NONE", "id4": "NONE", "id5": "NONE",
        "func_type": 1, "func_id": 0, "ver_num": 0, "load_case_id": 0, "rsp_ent_name": "NONE", "rsp_node": 0,
        "rsp_dir": 0, "ref_ent_name": "NONE", "ref_node": 0, "ref_dir": 0, "ord_data_type": 4,
        "abscissa_spacing": 1, "abscissa_min": 0.0, "abscissa_inc": 0.001, "z_axis_value": 0.0,
        "abscissa_spec_data_type": 17,
        "abscissa_len_unit_exp": 0, "abscissa_force_unit_exp": 0, "abscissa_temp_unit_exp": 0,
        "abscissa_axis_lab": "Time", "abscissa_axis_units_lab": "s", "ordinate_spec_data_type": 12,
        "ordinate_len_unit_exp": 0, "ordinate_force_unit_exp": 0, "ordinate_temp_unit_exp": 0,
        "ordinate_axis_lab": "NONE", "ordinate_axis_units_lab": "m/s^2", "orddenom_spec_data_type": 0,
        "orddenom_len_unit_exp": 0, "orddenom_force_unit_exp": 0, "orddenom_temp_unit_exp": 0,
        "orddenom_axis_lab": "NONE", "orddenom_axis_units_lab": "NONE", "z_axis_spec_data_type": 0,
        "z_axis_len_unit_exp": 0, "z_axis_force_unit_exp": 0, "z_axis_temp_unit_exp": 0,
        "z_axis_axis_lab": "NONE", "z_axis_axis_units_lab": "NONE",
    }  # fmt: skip
    dset.update(fields)
    data = np.asarray(dset["data"])
    dset["num_pts"] = data.shape[0]
    dset.setdefault("x", float(dset["abscissa_min"]) + np.arange(data.shape[0]) * float(dset["abscissa_inc"]))
    return dset


@pytest.fixture
def mat73_writer() -> Callable[[Path, dict[str, Any]], None]:
    return write_mat73


@pytest.fixture(name="uff58")
def uff58_fixture() -> Callable[..., dict[str, Any]]:
    return uff58


@pytest.fixture
def shared_uff() -> Path:
    if not SHARED_UFF.is_dir():
        pytest.skip(
            f"the shared UFF files are not available at {SHARED_UFF} (shared/ is laid beside the repo)"
        )
    return SHARED_UFF
