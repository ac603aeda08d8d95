"""Regenerate the broken-input corpus in tests/data/bad/ (committed; run only to change it).

    .venv/bin/python tests/data/make_bad_corpus.py

Each file is tiny and broken in exactly one way; tests/data/README.md lists them with the expected
IngestError code, and tests/ingest/test_bad_corpus.py checks every one.
"""

from __future__ import annotations

import io
import os
import zipfile
from pathlib import Path

import h5py
import numpy as np
import pyuff
from nptdms import ChannelObject, GroupObject, RootObject, TdmsWriter

BAD = Path(__file__).resolve().parent / "bad"


def uff58(**fields: object) -> dict[str, object]:
    """A complete dataset-58 dict for pyuff.write_sets (every record field set)."""
    dset: dict[str, object] = {
        "type": 58,
        "binary": 0,
        "id1": "NONE",
        "id2": "NONE",
        "id3": "NONE",
        "id4": "NONE",
        "id5": "NONE",
        "func_type": 1,
        "func_id": 0,
        "ver_num": 0,
        "load_case_id": 0,
        "rsp_ent_name": "NONE",
        "rsp_node": 0,
        "rsp_dir": 0,
        "ref_ent_name": "NONE",
        "ref_node": 0,
        "ref_dir": 0,
        "ord_data_type": 2,
        "abscissa_spacing": 1,
        "abscissa_min": 0.0,
        "abscissa_inc": 0.001,
        "z_axis_value": 0.0,
        "abscissa_spec_data_type": 17,
        "abscissa_len_unit_exp": 0,
        "abscissa_force_unit_exp": 0,
        "abscissa_temp_unit_exp": 0,
        "abscissa_axis_lab": "Time",
        "abscissa_axis_units_lab": "s",
        "ordinate_spec_data_type": 12,
        "ordinate_len_unit_exp": 0,
        "ordinate_force_unit_exp": 0,
        "ordinate_temp_unit_exp": 0,
        "ordinate_axis_lab": "NONE",
        "ordinate_axis_units_lab": "m/s^2",
        "orddenom_spec_data_type": 0,
        "orddenom_len_unit_exp": 0,
        "orddenom_force_unit_exp": 0,
        "orddenom_temp_unit_exp": 0,
        "orddenom_axis_lab": "NONE",
        "orddenom_axis_units_lab": "NONE",
        "z_axis_spec_data_type": 0,
        "z_axis_len_unit_exp": 0,
        "z_axis_force_unit_exp": 0,
        "z_axis_temp_unit_exp": 0,
        "z_axis_axis_lab": "NONE",
        "z_axis_axis_units_lab": "NONE",
    }
    dset.update(fields)
    data = np.asarray(dset["data"])
    dset["num_pts"] = data.shape[0]
    if "x" not in dset:
        dset["x"] = float(dset["abscissa_min"]) + np.arange(data.shape[0]) * float(dset["abscissa_inc"])  # type: ignore[arg-type]
    return dset


def text(name: str, content: str) -> None:
    (BAD / name).write_text(content, encoding="utf-8", newline="")


def rows(n: int, fs: float = 1000.0, cols: int = 2) -> list[str]:
    return [",".join([f"{k / fs:.3f}"] + [f"{0.1 * (k + j):.2f}" for j in range(cols)]) for k in range(n)]


def csv_files() -> None:
    good = ["t [s],Fx [N],Fz [N]", *rows(6)]
    text(
        "nan_values.csv",
        "\n".join(
            [
                "t [s],Fx [N],Fz [N]",
                "0.000,1.0,2.0",
                "0.001,1.1,nan",
                "0.002,1.2,NaN",
                "0.003,1.3,2.3",
                "0.004,1.4,nan",
            ]
        )
        + "\n",
    )
    text("inf_values.csv", "\n".join(["t [s],Fx [N]", "0.000,1.0", "0.001,inf", "0.002,1.2"]) + "\n")
    text(
        "unequal_lengths.csv",
        "\n".join(["t [s],Fx [N],Fz [N]", "0.000,1.0,2.0", "0.001,1.1,2.1", "0.002,1.2,", "0.003,1.3,"])
        + "\n",
    )
    text(
        "missing_values.csv",
        "\n".join(["t [s],Fx [N],Fz [N]", "0.000,1.0,2.0", "0.001,,2.1", "0.002,1.2,2.2"]) + "\n",
    )
    text("unknown_unit.csv", "\n".join(["t [s],Fx [furlong]", "0.000,1.0", "0.001,1.1"]) + "\n")
    text(
        "non_uniform_time.csv",
        "\n".join(["t [s],Fx [N]", "0.0000,1.0", "0.0010,1.1", "0.0020,1.2", "0.0040,1.3", "0.0050,1.4"])
        + "\n",
    )
    text(
        "time_not_increasing.csv",
        "\n".join(["t [s],Fx [N]", "0.000,1.0", "0.002,1.1", "0.001,1.2", "0.003,1.3"]) + "\n",
    )
    text("missing_sample_rate.csv", "\n".join(["Fx [N],Fz [N]", "1.0,2.0", "1.1,2.1"]) + "\n")
    text(
        "contradictory_sample_rate.csv",
        "# fs = 1000 Hz\n"
        + "\n".join(["t [s],Fx [N]"] + [f"{k * 0.002:.3f},{k:.1f}" for k in range(5)])
        + "\n",
    )
    text("duplicate_channel.csv", "\n".join(["t [s],Fx [N],Fx [N]", "0.000,1.0,2.0", "0.001,1.1,2.1"]) + "\n")
    text(
        "empty_channel.csv",
        "\n".join(["t [s],Fx [N],Fz [N]", "0.000,1.0,", "0.001,1.1,", "0.002,1.2,"]) + "\n",
    )
    text("header_only.csv", "t [s],Fx [N],Fz [N]\n")
    text("bad_number.csv", "\n".join(["t [s],Fx [N]", "0.000,1.0", "0.001,abc", "0.002,1.2"]) + "\n")
    text("too_many_fields.csv", "\n".join(["t [s],Fx [N]", "0.000,1.0", "0.001,1.1,9.9", "0.002,1.2"]) + "\n")
    text("truncated.csv", "\n".join(["t [s],Fx [N],Fz [N]", "0.000,1.0,2.0", "0.001,1.1,2.1", "0.002,1.2"]))
    text("needs_mapping.csv", "\n".join(["1.0,2.0,3.0", "1.1,2.1,3.1", "1.2,2.2,3.2"]) + "\n")
    text("blank_line_inside.csv", "\n".join(["t [s],Fx [N]", "0.000,1.0", "", "0.001,1.1"]) + "\n")
    (BAD / "empty.csv").write_bytes(b"")
    (BAD / "binary.csv").write_bytes(bytes(range(256)))
    (BAD / "utf16.csv").write_bytes("t [s],Fx [N]\n0.0,1.0\n".encode("utf-16"))
    text("bad..name.csv", "\n".join(good) + "\n")
    text("too_large.csv", "\n".join(["t [s],Fx [N],Fz [N]", *rows(20)]) + "\n")


def hdf5_files() -> None:
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        f.create_dataset("Fx", data=np.arange(8.0)).attrs["unit"] = "N"
        f.attrs["fs_hz"] = 100.0
    (BAD / "hdf5_named.csv").write_bytes(buf.getvalue())
    content = buf.getvalue()
    (BAD / "truncated.h5").write_bytes(content[: len(content) // 2])
    text("text_named.h5", "t [s],Fx [N]\n0.0,1.0\n0.001,1.1\n")
    with h5py.File(BAD / "external_link.h5", "w") as f:
        f.create_dataset("Fx", data=np.arange(4.0)).attrs["unit"] = "N"
        f.attrs["fs_hz"] = 100.0
        f["secret"] = h5py.ExternalLink("/etc/passwd.h5", "/data")
    with h5py.File(BAD / "canonical_future_version.h5", "w") as f:
        f.attrs["dmhub_format"] = "dmhub.recording"
        f.attrs["format_version"] = np.int64(99)
        f.create_dataset("data", data=np.zeros((1, 4)))
    with h5py.File(BAD / "unequal_lengths.h5", "w") as f:
        f.create_dataset("Fx", data=np.arange(8.0)).attrs["unit"] = "N"
        f.create_dataset("Fy", data=np.arange(6.0)).attrs["unit"] = "N"
        f.attrs["fs_hz"] = 100.0
    with h5py.File(BAD / "spectrum_only.h5", "w") as f:
        f.create_dataset("frf", data=np.ones(8, dtype=complex))


def tdms_files() -> None:
    x = np.arange(16, dtype=np.float64)
    with TdmsWriter(str(BAD / "truncated.tdms")) as w:
        w.write_segment(
            [
                RootObject(),
                GroupObject("g"),
                ChannelObject("g", "Fx", x, properties={"wf_increment": 0.001, "unit_string": "N"}),
            ]
        )
    data = (BAD / "truncated.tdms").read_bytes()
    (BAD / "truncated.tdms").write_bytes(data[:-40])
    (BAD / "garbage.tdms").write_bytes(b"TDSm" + b"\x00" * 24 + b"not a real segment")
    with TdmsWriter(str(BAD / "contradictory_sample_rate.tdms")) as w:
        w.write_segment(
            [
                RootObject(),
                GroupObject("g"),
                ChannelObject("g", "Fx", x, properties={"wf_increment": 0.001, "unit_string": "N"}),
                ChannelObject("g", "Fy", x, properties={"wf_increment": 0.002, "unit_string": "N"}),
            ]
        )
    with TdmsWriter(str(BAD / "missing_sample_rate.tdms")) as w:
        w.write_segment(
            [RootObject(), GroupObject("g"), ChannelObject("g", "Fx", x, properties={"unit_string": "N"})]
        )


def uff_files() -> None:
    path = BAD / "psd_not_time.uff"
    path.unlink(missing_ok=True)
    u = pyuff.UFF(str(path))
    u.write_sets(
        uff58(
            func_type=9,
            abscissa_spec_data_type=18,
            abscissa_inc=1.0,
            ordinate_axis_units_lab="g^2/Hz",
            data=np.ones(6),
            id1="PSD",
        ),
        mode="overwrite",
    )
    good = BAD / "_tmp.uff"
    good.unlink(missing_ok=True)
    u = pyuff.UFF(str(good))
    u.write_sets(uff58(data=np.arange(6.0), id1="acc"), mode="overwrite")
    content = good.read_text()
    good.unlink()
    lines = content.rstrip("\n").split("\n")
    assert lines[-1].strip() == "-1"
    text("unterminated.uff", "\n".join(lines[:-1]) + "\n")
    text("not_a_uff.uff", "this is not a universal file\n")


def mat_files() -> None:
    import scipy.io

    buf = io.BytesIO()
    scipy.io.savemat(buf, {"Fx": np.arange(64.0), "fs": 100.0})
    data = buf.getvalue()
    (BAD / "truncated.mat").write_bytes(data[: len(data) - 200])
    (BAD / "no_header.mat").write_bytes(b"\x00\x01\x02\x03" * 40)


def npz_files() -> None:
    buf = io.BytesIO()
    np.savez(buf, Fx=np.arange(8.0), fs=100.0)
    data = buf.getvalue()
    (BAD / "truncated.npz").write_bytes(data[: len(data) // 2])
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        obj = io.BytesIO()
        np.save(obj, np.array([{"a": 1}], dtype=object), allow_pickle=True)
        zf.writestr("Fx.npy", obj.getvalue())
    (BAD / "pickle_object.npz").write_bytes(buf.getvalue())
    np.savez(
        BAD / "unequal_lengths.npz",
        Fx=np.arange(8.0),
        Fy=np.arange(7.0),
        fs=100.0,
        channels=np.array(["Fx", "Fy"]),
        units=np.array(["N", "N"]),
    )
    np.savez(BAD / "complex.npz", H=np.ones(8, dtype=complex), fs=100.0)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        zf.writestr("sheet.xml", "<x/>")
    (BAD / "spreadsheet.xlsx").write_bytes(buf.getvalue())


def bomb_files() -> None:
    """Small decompression / declared-size bombs (tests/ingest/test_ingest_bombs.py builds larger ones)."""
    with h5py.File(BAD / "bomb_fill_value.h5", "w") as f:
        ds = f.create_dataset("Fx", shape=(5 * 10**7,), chunks=(65536,), dtype="f8", fillvalue=0.0)
        ds.attrs["unit"] = "N"
        f.attrs["fs_hz"] = 1000.0
    npy = io.BytesIO()
    np.lib.format.write_array_header_1_0(npy, {"descr": "<f8", "fortran_order": False, "shape": (10**12,)})
    with zipfile.ZipFile(BAD / "bomb_npy_shape.npz", "w") as zf:
        zf.writestr("Fx.npy", npy.getvalue() + np.arange(10.0).tobytes())
    path = BAD / "bomb_num_pts.uff"
    path.unlink(missing_ok=True)
    pyuff.UFF(str(path)).write_sets(uff58(data=np.arange(6.0), id1="acc"), mode="overwrite")
    lines = path.read_text().split("\n")
    row = next(i for i, line in enumerate(lines) if line[10:20].strip() == "6" and "e-03" in line)
    lines[row] = lines[row][:10] + f"{10**9:10d}" + lines[row][20:]
    text("bomb_num_pts.uff", "\n".join(lines))
    path = BAD / "bomb_char.mat"
    with h5py.File(path, "w", userblock_size=512) as f:
        fx = f.create_dataset("Fx", data=np.arange(8.0).reshape(1, 8))
        fx.attrs["MATLAB_class"] = np.bytes_(b"double")
        notes = f.create_dataset("notes", shape=(10**8, 1), chunks=(65536, 1), dtype=np.uint16, fillvalue=65)
        notes.attrs["MATLAB_class"] = np.bytes_(b"char")
    with open(path, "r+b") as fh:
        fh.write(b"MATLAB 7.3 MAT-file, Platform: GLNXA64, HDF5 schema 1.00 .")


def main() -> None:
    BAD.mkdir(exist_ok=True)
    csv_files()
    hdf5_files()
    tdms_files()
    uff_files()
    mat_files()
    npz_files()
    bomb_files()
    for p in sorted(BAD.iterdir()):
        print(f"{p.stat().st_size:6d}  {p.name}")


if __name__ == "__main__":
    os.chdir(BAD.parent)
    main()
