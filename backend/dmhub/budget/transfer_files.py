"""Transfer-function files of a structures team (issue #21, item 2) → :class:`TransferData`, and the
canonical HDF5 blob the budget keeps.

Formats (``docs/budget.md`` has the details):

* **HDF5** — datasets ``f_hz`` (nf,), ``H`` (nf, M, K) complex or ``H_re`` / ``H_im``, ``outputs`` (M,)
  ``"<point>.<output>"``, ``inputs`` (K,) ``"<installation label>.<DOF>"`` (DOF Fx … Mz) and ``units``
  (M, K) or (K,) — each entry of H in (output unit)/(N) or (output unit)/(N m); names and units may also
  be attributes of the file. Optional ``SM`` (nf, K, K) (or ``SM_re``/``SM_im``), the structure's apparent
  mass at the interfaces, and ``DM`` likewise, the sources' dynamic masses (eq. 6.4-1).
* **MAT** — the same names as variables (scipy.io; strings as char or cell arrays).
* **UFF 58** — one function-type-4 (FRF) record per output/input DOF pair; the input is the reference
  node and direction (1…6 → Fx … Mz, a negative direction flips the sign), the output the response node
  and direction, named through ``uff_nodes`` (``{"inputs": {"<node>": "<label>"}, "outputs":
  {"<node>:<dir>": "<point>.<output>"}}``); the unit is the ordinate's label over the denominator's.

Nothing here knows HTTP or the database: a bad file raises :class:`TransferError` naming the field.
"""

from __future__ import annotations

import io
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from dmhub.ingest.mat import mat_version

DOFS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")
FORMATS = ("hdf5", "mat", "uff")
MAX_FREQUENCIES = 100_000
MAX_ENTRIES = 50_000_000  # nf × M × K complex values (800 MB): above it the upload is refused


class TransferError(ValueError):
    """A transfer-function file that cannot be used; ``field`` names what is wrong."""

    def __init__(self, field: str, message: str) -> None:
        super().__init__(f"{field}: {message}")
        self.field = field
        self.message = message


@dataclass(frozen=True)
class TransferData:
    f_hz: np.ndarray  # (nf,)
    H: np.ndarray  # (nf, M, K) complex
    outputs: tuple[str, ...]
    inputs: tuple[str, ...]
    units: tuple[tuple[str, ...], ...]  # (M, K)
    SM: np.ndarray | None = None  # (nf, K, K) complex
    DM: np.ndarray | None = None  # (nf, K, K) complex


# --- format detection ------------------------------------------------------------------------------------

HDF5_MAGIC = b"\x89HDF\r\n\x1a\n"


def detect(filename: str, head: bytes) -> str:
    """``hdf5``, ``mat`` or ``uff`` from the content (and, for UFF text, the name); TransferError else."""
    if head.startswith(HDF5_MAGIC):
        return "hdf5"
    if head.startswith(b"MATLAB 5.0 MAT-file"):
        return "mat"
    text = head[:400].decode("latin-1", errors="replace")
    if re.match(r"\s*-1\s*\n\s*(58|2414|151|164)\b", text) or filename.lower().endswith((".uff", ".unv")):
        return "uff"
    raise TransferError(
        "file", "not a transfer-function file this server reads: HDF5, MAT (v5, v7; v7.3 is HDF5) or UFF 58"
    )


# --- common ----------------------------------------------------------------------------------------------


def _strings(field: str, value: Any) -> list[str]:
    arr = np.asarray(value)
    if arr.dtype.kind == "O":
        out = []
        for v in arr.ravel():
            if isinstance(v, bytes):
                out.append(v.decode("utf-8", errors="replace"))
                continue
            item = np.asarray(v).ravel()
            if item.dtype.kind == "S":
                out.append("".join(x.decode("utf-8", errors="replace") for x in item))
            elif item.dtype.kind == "U":
                out.append("".join(str(x) for x in item))
            else:
                raise TransferError(field, f"must be text (names), got {item.dtype}")
    elif arr.dtype.kind == "S":
        out = [v.decode("utf-8") for v in arr.ravel()]
    elif arr.dtype.kind == "U":
        out = [str(v) for v in arr.ravel()]
    else:
        raise TransferError(field, f"must be text (names), got {arr.dtype}")
    return [s.strip() for s in out]


def _complex(field: str, data: Mapping[str, Any]) -> np.ndarray | None:
    if field in data:
        value = np.asarray(data[field])
        if value.dtype.kind not in "fciu":
            raise TransferError(field, f"must be numbers, got {value.dtype}")
        return value.astype(np.complex128)
    re_, im_ = f"{field}_re", f"{field}_im"
    if re_ in data or im_ in data:
        if re_ not in data or im_ not in data:
            raise TransferError(re_ if re_ not in data else im_, f"give both {re_} and {im_}")
        real, imag = np.asarray(data[re_], dtype=np.float64), np.asarray(data[im_], dtype=np.float64)
        if real.shape != imag.shape:
            raise TransferError(im_, f"shape {imag.shape} differs from {re_}'s {real.shape}")
        return real + 1j * imag
    return None


def _assemble(data: Mapping[str, Any]) -> TransferData:
    for name in ("f_hz", "outputs", "inputs", "units"):
        if name not in data:
            raise TransferError(name, "is required")
    f = np.asarray(data["f_hz"], dtype=np.float64).ravel()
    H = _complex("H", data)
    if H is None:
        raise TransferError("H", "is required (complex H, or H_re and H_im)")
    outputs = _strings("outputs", data["outputs"])
    inputs = _strings("inputs", data["inputs"])
    if H.ndim == 2 and len(outputs) == 1:
        H = H[:, None, :]
    if H.ndim != 3 or H.shape != (f.size, len(outputs), len(inputs)):
        raise TransferError(
            "H",
            f"must have shape (nf, M, K) = ({f.size}, {len(outputs)}, {len(inputs)}) from f_hz, outputs and "
            f"inputs; got {H.shape}",
        )
    raw_units = np.asarray(data["units"])
    units = _strings("units", raw_units)
    if (len(units) == len(inputs) and raw_units.ndim <= 1) or (
        len(outputs) == 1 and len(units) == len(inputs)
    ):
        table = [list(units) for _ in outputs]
    elif len(units) == len(outputs) * len(inputs):
        table = [units[i * len(inputs) : (i + 1) * len(inputs)] for i in range(len(outputs))]
    else:
        raise TransferError(
            "units", f"must be (M, K) = ({len(outputs)}, {len(inputs)}) or (K,) units; got {len(units)}"
        )
    masses = {}
    k = len(inputs)
    for name in ("SM", "DM"):
        m = _complex(name, data)
        if m is not None and m.shape != (f.size, k, k):
            raise TransferError(name, f"must have shape (nf, K, K) = ({f.size}, {k}, {k}); got {m.shape}")
        masses[name] = m
    return TransferData(
        f_hz=f,
        H=H,
        outputs=tuple(outputs),
        inputs=tuple(inputs),
        units=tuple(tuple(row) for row in table),
        SM=masses["SM"],
        DM=masses["DM"],
    )


# --- readers --------------------------------------------------------------------------------------------


def read_hdf5(path: Path) -> TransferData:
    import h5py

    try:
        with h5py.File(path, "r") as f:
            data: dict[str, Any] = {k: v for k, v in f.attrs.items()}
            for name, item in f.items():
                if isinstance(item, h5py.Dataset):
                    if item.size > MAX_ENTRIES:
                        raise TransferError(name, f"has {item.size} values; at most {MAX_ENTRIES}")
                    data[name] = item[()]
    except OSError as exc:
        raise TransferError("file", f"not a readable HDF5 file ({exc})") from None
    return _assemble(data)


def read_mat(path: Path) -> TransferData:
    import scipy.io

    if mat_version(path) == "7.3":  # an HDF5 file behind a MATLAB header: read by content, as ingest does
        return read_hdf5(path)
    try:
        raw = scipy.io.loadmat(path, squeeze_me=True, chars_as_strings=True)
    except Exception as exc:  # hostile files: scipy raises ValueError, TypeError, EOFError, zlib.error …
        raise TransferError("file", f"not a readable MAT file ({exc})") from None
    data = {k: v for k, v in raw.items() if not k.startswith("__")}
    return _assemble(data)


def _unit_label(value: Any) -> str:
    return str(value or "").strip()


def read_uff(path: Path, nodes: Mapping[str, Any] | None) -> TransferData:
    import pyuff

    if (
        not nodes
        or not isinstance(nodes.get("inputs"), Mapping)
        or not isinstance(nodes.get("outputs"), Mapping)
    ):
        raise TransferError(
            "uff_nodes",
            'is required for UFF: {"inputs": {"<node>": "<label>"}, "outputs": {"<node>:<dir>": '
            '"<point>.<output>"}}',
        )
    inputs_of = {str(k): str(v) for k, v in nodes["inputs"].items()}
    outputs_of = {str(k): str(v) for k, v in nodes["outputs"].items()}
    try:
        records = pyuff.UFF(str(path)).read_sets()
    except Exception as exc:  # pyuff raises bare Exceptions on a malformed file
        raise TransferError("file", f"not a readable UFF file ({exc})") from None
    if isinstance(records, dict):
        records = [records]
    frfs = [r for r in records if int(r.get("type", 0)) == 58 and int(r.get("func_type", 0)) == 4]
    if not frfs:
        raise TransferError("file", "holds no UFF 58 record of function type 4 (FRF)")
    f_ref: np.ndarray | None = None
    cells: dict[tuple[str, str], tuple[complex | np.ndarray, str]] = {}
    for i, rec in enumerate(frfs):
        ref_node, ref_dir = int(rec["ref_node"]), int(rec["ref_dir"])
        rsp_key = f"{int(rec['rsp_node'])}:{int(rec['rsp_dir'])}"
        label = inputs_of.get(str(ref_node))
        if label is None:
            raise TransferError(
                "uff_nodes", f"record {i}: reference node {ref_node} is not in uff_nodes.inputs"
            )
        if not 1 <= abs(ref_dir) <= 6:
            raise TransferError("file", f"record {i}: reference direction {ref_dir} is not ±1 … ±6")
        output = outputs_of.get(rsp_key)
        if output is None:
            raise TransferError("uff_nodes", f"record {i}: response {rsp_key} is not in uff_nodes.outputs")
        x = np.asarray(rec["x"], dtype=np.float64)
        if f_ref is None:
            f_ref = x
        elif x.shape != f_ref.shape or not np.allclose(x, f_ref, rtol=1e-9, atol=0.0):
            raise TransferError("f_hz", f"record {i}: its frequencies differ from the first record's")
        values = np.asarray(rec["data"]).astype(np.complex128) * (1.0 if ref_dir > 0 else -1.0)
        unit = f"{_unit_label(rec.get('ordinate_axis_units_lab'))}/{_unit_label(rec.get('orddenom_axis_units_lab'))}"
        key = (output, f"{label}.{DOFS[abs(ref_dir) - 1]}")
        if key in cells:
            raise TransferError("file", f"record {i}: a second record for {key[0]} / {key[1]}")
        cells[key] = (values, unit)
    assert f_ref is not None
    outputs = sorted({k[0] for k in cells}, key=list(outputs_of.values()).index)
    labels = list(dict.fromkeys(inputs_of.values()))
    present = {k[1] for k in cells}
    inputs = [f"{lab}.{d}" for lab in labels for d in DOFS if f"{lab}.{d}" in present]
    H = np.zeros((f_ref.size, len(outputs), len(inputs)), dtype=np.complex128)
    units = [["" for _ in inputs] for _ in outputs]
    for (out, inp), (values, unit) in cells.items():
        i, j = outputs.index(out), inputs.index(inp)
        H[:, i, j] = values
        units[i][j] = unit
    missing = [f"{o} / {p}" for o in outputs for p in inputs if (o, p) not in cells]
    if missing:
        raise TransferError(
            "file", f"no record for {', '.join(missing[:5])}{' …' if len(missing) > 5 else ''}"
        )
    return TransferData(
        f_hz=f_ref, H=H, outputs=tuple(outputs), inputs=tuple(inputs), units=tuple(tuple(u) for u in units)
    )


def read(path: Path, source_format: str, *, uff_nodes: Mapping[str, Any] | None = None) -> TransferData:
    if source_format == "hdf5":
        return read_hdf5(path)
    if source_format == "mat":
        return read_mat(path)
    return read_uff(path, uff_nodes)


# --- validation against the configuration -----------------------------------------------------------------


def _norm_unit(unit: str) -> str:
    u = (
        unit.replace("²", "^2")
        .replace("·", "")
        .replace("*", "")
        .replace(" ", "")
        .replace("(", "")
        .replace(")", "")
    )
    return u


def expected_unit(output_unit: str, dof: str) -> str:
    return f"{output_unit}/{'N' if dof.startswith('F') else 'N m'}"


def unit_matches(unit: str, output_unit: str, dof: str) -> bool:
    """``unit`` is (output unit)/(N) for a force DOF, (output unit)/(N m) for a moment DOF."""
    want = _norm_unit(f"{output_unit}/{'N' if dof.startswith('F') else 'Nm'}")
    return _norm_unit(unit) == want


def validate(
    data: TransferData,
    *,
    labels: Sequence[str],
    output_units: Mapping[str, str],
) -> None:
    """Check ``data`` against the project's installations (``labels``) and evaluation outputs
    (``"point.output"`` → unit): frequency grid, DOFs, outputs, units, finiteness."""
    f = data.f_hz
    if f.size < 2 or f.size > MAX_FREQUENCIES:
        raise TransferError("f_hz", f"must hold 2 … {MAX_FREQUENCIES} frequencies; got {f.size}")
    if not np.all(np.isfinite(f)):
        raise TransferError("f_hz", "must be finite")
    if np.any(f < 0):
        raise TransferError("f_hz", f"must be ≥ 0 Hz; the lowest is {float(f.min()):g}")
    steps = np.diff(f)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0))
        raise TransferError(
            "f_hz", f"must be strictly increasing: f_hz[{k + 1}] = {f[k + 1]:g} after f_hz[{k}] = {f[k]:g}"
        )
    for name, arr in (("H", data.H), ("SM", data.SM), ("DM", data.DM)):
        if arr is not None and not np.all(np.isfinite(arr)):
            raise TransferError(name, "must be finite (no NaN or infinity)")
    expected = [f"{lab}.{dof}" for lab in labels for dof in DOFS]
    if len(data.inputs) != len(expected) or set(data.inputs) != set(expected):
        extra = sorted(set(data.inputs) - set(expected))
        missing = [e for e in expected if e not in data.inputs]
        detail = []
        if missing:
            detail.append(f"missing {', '.join(missing[:8])}{' …' if len(missing) > 8 else ''}")
        if extra:
            detail.append(f"unknown {', '.join(extra[:8])}{' …' if len(extra) > 8 else ''}")
        raise TransferError(
            "inputs",
            f"must be the 6 × {len(labels)} = {len(expected)} DOFs '<label>.<Fx…Mz>' of the project's "
            f"installations; got {len(data.inputs)} ({'; '.join(detail) or 'duplicates'})",
        )
    unknown = [o for o in data.outputs if o not in output_units]
    if unknown or len(set(data.outputs)) != len(data.outputs):
        raise TransferError(
            "outputs",
            f"{', '.join(unknown) or 'duplicate names'}: not an evaluation output of the project "
            f"('<point>.<output>'; known: {', '.join(sorted(output_units)) or 'none'})",
        )
    for i, out in enumerate(data.outputs):
        for j, inp in enumerate(data.inputs):
            dof = inp.rsplit(".", 1)[1]
            if not unit_matches(data.units[i][j], output_units[out], dof):
                raise TransferError(
                    "units",
                    f"H[{out}, {inp}] is in {data.units[i][j]!r}; it must be "
                    f"{expected_unit(output_units[out], dof)} (the output's unit per the "
                    f"{'force' if dof.startswith('F') else 'moment'} it multiplies)",
                )


def ordered(data: TransferData, labels: Sequence[str]) -> TransferData:
    """``data`` with its columns in the order of ``labels`` × (Fx … Mz)."""
    order = [data.inputs.index(f"{lab}.{dof}") for lab in labels for dof in DOFS]
    if order == list(range(len(order))):
        return data
    idx = np.asarray(order)
    return TransferData(
        f_hz=data.f_hz,
        H=data.H[:, :, idx],
        outputs=data.outputs,
        inputs=tuple(data.inputs[k] for k in order),
        units=tuple(tuple(row[k] for k in order) for row in data.units),
        SM=None if data.SM is None else data.SM[:, idx][:, :, idx],
        DM=None if data.DM is None else data.DM[:, idx][:, :, idx],
    )


# --- the canonical blob ---------------------------------------------------------------------------------


def to_hdf5_bytes(data: TransferData) -> bytes:
    """The canonical HDF5 of ``data`` (the same content gives the same bytes: no timestamps)."""
    import h5py

    buffer = io.BytesIO()
    with h5py.File(buffer, "w", track_order=True) as f:
        f.attrs["format"] = "dmhub.budget.transfer_function"
        f.attrs["version"] = 1
        f.create_dataset("f_hz", data=data.f_hz, track_times=False)
        f.create_dataset("H", data=data.H, track_times=False)
        f.create_dataset("outputs", data=np.array(data.outputs, dtype=h5py.string_dtype()), track_times=False)
        f.create_dataset("inputs", data=np.array(data.inputs, dtype=h5py.string_dtype()), track_times=False)
        f.create_dataset("units", data=np.array(data.units, dtype=h5py.string_dtype()), track_times=False)
        for name in ("SM", "DM"):
            value = getattr(data, name)
            if value is not None:
                f.create_dataset(name, data=value, track_times=False)
    return buffer.getvalue()


def from_hdf5_bytes(raw: bytes) -> TransferData:
    import h5py

    with h5py.File(io.BytesIO(raw), "r") as f:

        def text(name: str) -> list[str]:
            return [v.decode() if isinstance(v, bytes) else str(v) for v in f[name][()].ravel()]

        outputs, inputs = text("outputs"), text("inputs")
        flat = text("units")
        return TransferData(
            f_hz=np.asarray(f["f_hz"][()], dtype=np.float64),
            H=np.asarray(f["H"][()], dtype=np.complex128),
            outputs=tuple(outputs),
            inputs=tuple(inputs),
            units=tuple(tuple(flat[i * len(inputs) : (i + 1) * len(inputs)]) for i in range(len(outputs))),
            SM=np.asarray(f["SM"][()], dtype=np.complex128) if "SM" in f else None,
            DM=np.asarray(f["DM"][()], dtype=np.complex128) if "DM" in f else None,
        )


def covers(data: TransferData, f_lo: float, f_hi: float) -> bool:
    return bool(data.f_hz[0] <= f_lo + 1e-9 * max(1.0, abs(f_lo)) and f_hi <= data.f_hz[-1] * (1 + 1e-12))


__all__ = [
    "DOFS",
    "FORMATS",
    "TransferData",
    "TransferError",
    "covers",
    "detect",
    "from_hdf5_bytes",
    "read",
    "to_hdf5_bytes",
    "validate",
]
