"""The coupled response of a source on a structure (App. I) and the dynamic mass from modal data (App. II):
the instant evaluations of ``POST …/dynamics/coupled-response[/hdf5]`` and ``…/dynamics/dynamic-mass``."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from dmhub.science import mass as sci_mass

from . import schemas
from .service import _list, problem_at

#: Largest array (elements) the coupled response answers with in one request.
MAX_COUPLED_ELEMENTS = 5_000_000

# --- coupled response ------------------------------------------------------------------------------------

COUPLED_EQUATIONS = [
    "A₂ = (ˢM + ᴰM)⁻¹ᴰW, F₂ = ˢM·A₂ = ˢM(ˢM + ᴰM)⁻¹ᴰW (eq. I.4-1)",
    "A₁ = ˢG·A₂ (eq. 6.4-1 / I.3-7)",
]

COUPLED_LAYOUT = """HDF5 layout of a coupled-response input (n_freq frequencies, N sources, n = dof_per_source·N
interface DOF, M evaluation DOF; complex datasets are native complex (h5py complex128) or real):

- ``freq_hz`` (n_freq,) float [Hz]
- ``structure_dynamic_mass`` (n_freq, n, n) complex ˢM [kg, kg m, kg m²]
- ``source_dynamic_mass`` (n_freq, n, n) complex ᴰM (block diagonal), or (N, n_freq, d, d) the per-source
  blocks (d = dof_per_source), assembled block-diagonally
- ``blocked_force`` (n_freq, n) complex ᴰW [N, N m]
- ``structure_transfer`` (n_freq, M, n) complex ˢG, optional (then A₁ is answered)"""


def _complex_read(values: Any) -> schemas.ComplexRead:
    arr = np.asarray(values, dtype=np.complex128)
    return schemas.ComplexRead(
        re=[_list(r) for r in arr.real], im=[_list(r) for r in arr.imag], abs=[_list(r) for r in np.abs(arr)]
    )


def _complex_body(value: Any, name: str, ndim: int) -> Any:
    try:
        re = np.asarray(value.re, dtype=np.float64)
        im = None if value.im is None else np.asarray(value.im, dtype=np.float64)
    except ValueError:
        raise problem_at(
            ["body", name], f"{name}.re/im are ragged: every row must have the same length"
        ) from None
    if re.ndim != ndim:
        raise problem_at(["body", name], f"{name}.re has shape {re.shape}: expected {ndim} dimensions")
    if im is not None and im.shape != re.shape:
        raise problem_at(["body", name], f"{name}.im has shape {im.shape} but {name}.re has {re.shape}")
    return re + 0j if im is None else re + 1j * im


def coupled_response_arrays(
    freq: Any,
    sm: Any,
    dm: Any,
    w: Any,
    g: Any | None,
    *,
    dof_per_source: int,
) -> schemas.CoupledResponseRead:
    """Check the shapes (a 422 naming the dataset) and evaluate :func:`sci_mass.coupled_response`."""
    freq = np.asarray(freq)
    if freq.ndim != 1 or freq.size < 1:
        raise problem_at(["body", "freq_hz"], f"freq_hz has shape {freq.shape}: expected (n_freq,)")
    if not np.isrealobj(freq) or not np.all(np.isfinite(freq)):
        raise problem_at(["body", "freq_hz"], "freq_hz must be real and finite")
    nf = freq.size
    sm = np.asarray(sm)
    if sm.ndim != 3 or sm.shape[0] != nf or sm.shape[1] != sm.shape[2]:
        raise problem_at(
            ["body", "structure_dynamic_mass"],
            f"structure_dynamic_mass has shape {sm.shape}, expected ({nf}, n, n) for {nf} frequencies",
        )
    n = sm.shape[1]
    if n % dof_per_source:
        raise problem_at(
            ["body", "structure_dynamic_mass"],
            f"structure_dynamic_mass: interface size n={n} is not a multiple of dof_per_source={dof_per_source}",
        )
    dm = np.asarray(dm)
    if dm.ndim == 4:
        d = dof_per_source
        if dm.shape[1:] != (nf, d, d) or dm.shape[0] * d != n:
            raise problem_at(
                ["body", "source_dynamic_mass"],
                f"source_dynamic_mass blocks have shape {dm.shape}, expected ({n // d}, {nf}, {d}, {d})",
            )
        dm = sci_mass.block_diagonal(list(dm), nf)
    elif dm.shape != sm.shape:
        raise problem_at(
            ["body", "source_dynamic_mass"],
            f"source_dynamic_mass has shape {dm.shape}, expected {sm.shape} (like structure_dynamic_mass)",
        )
    w = np.asarray(w)
    if w.shape != (nf, n):
        raise problem_at(
            ["body", "blocked_force"], f"blocked_force has shape {w.shape}, expected ({nf}, {n})"
        )
    if g is not None:
        g = np.asarray(g)
        if g.ndim != 3 or g.shape[0] != nf or g.shape[2] != n:
            raise problem_at(
                ["body", "structure_transfer"],
                f"structure_transfer has shape {g.shape}, expected ({nf}, M, {n})",
            )
    total = sm.size + dm.size + w.size + (0 if g is None else g.size)
    if total > MAX_COUPLED_ELEMENTS:
        raise problem_at(["body"], f"the input has {total} complex values; at most {MAX_COUPLED_ELEMENTS}")
    for name, arr in (
        ("structure_dynamic_mass", sm),
        ("source_dynamic_mass", dm),
        ("blocked_force", w),
        ("structure_transfer", g),
    ):
        if arr is not None and not np.all(np.isfinite(arr)):
            raise problem_at(["body", name], f"{name} has non-finite values")
    try:
        result = sci_mass.coupled_response(
            freq.astype(np.float64),
            structure_dynamic_mass=sm,
            source_dynamic_mass=dm,
            blocked_force=w,
            structure_transfer=g,
            dof_per_source=dof_per_source,
        )
    except np.linalg.LinAlgError as exc:
        raise problem_at(
            ["body", "source_dynamic_mass"], f"ˢM + ᴰM is singular at some frequency ({exc})"
        ) from None
    return schemas.CoupledResponseRead(
        freq_hz=_list(result.freq_hz),
        n_sources=result.n_sources,
        n_interface_dof=n,
        n_evaluation_dof=None if g is None else int(g.shape[1]),
        interface_force=_complex_read(result.interface_force),
        interface_acceleration=_complex_read(result.interface_acceleration),
        evaluation_acceleration=None
        if result.evaluation_acceleration is None
        else _complex_read(result.evaluation_acceleration),
        equations=COUPLED_EQUATIONS,
    )


def coupled_response(body: schemas.CoupledResponseRequest) -> schemas.CoupledResponseRead:
    g = (
        None
        if body.structure_transfer is None
        else _complex_body(body.structure_transfer, "structure_transfer", 3)
    )
    return coupled_response_arrays(
        np.asarray(body.freq_hz, dtype=np.float64),
        _complex_body(body.structure_dynamic_mass, "structure_dynamic_mass", 3),
        _complex_body(body.source_dynamic_mass, "source_dynamic_mass", 3),
        _complex_body(body.blocked_force, "blocked_force", 2),
        g,
        dof_per_source=body.dof_per_source,
    )


def coupled_response_hdf5(path: str, *, filename: str, dof_per_source: int) -> schemas.CoupledResponseRead:
    """The coupled response from an uploaded HDF5 file (layout: :data:`COUPLED_LAYOUT`)."""
    import h5py

    try:
        f = h5py.File(path, "r")
    except OSError as exc:
        raise problem_at(["body"], f"{filename}: not an HDF5 file ({exc})") from None
    with f:
        arrays: dict[str, Any] = {}
        for name in (
            "freq_hz",
            "structure_dynamic_mass",
            "source_dynamic_mass",
            "blocked_force",
            "structure_transfer",
        ):
            if name not in f:
                if name == "structure_transfer":
                    arrays[name] = None
                    continue
                raise problem_at(["body", name], f"{filename}: dataset {name!r} is missing")
            ds = f[name]
            if not isinstance(ds, h5py.Dataset) or ds.dtype.kind not in "fiuc":
                raise problem_at(["body", name], f"{filename}: {name!r} is not a numeric dataset")
            if ds.size > MAX_COUPLED_ELEMENTS:
                raise problem_at(
                    ["body", name], f"{name} has {ds.size} values; at most {MAX_COUPLED_ELEMENTS}"
                )
            arrays[name] = ds[()]
    if np.iscomplexobj(arrays["freq_hz"]):
        raise problem_at(["body", "freq_hz"], "freq_hz must be real")
    return coupled_response_arrays(
        np.asarray(arrays["freq_hz"], dtype=np.float64),
        np.asarray(arrays["structure_dynamic_mass"], dtype=np.complex128),
        np.asarray(arrays["source_dynamic_mass"], dtype=np.complex128),
        np.asarray(arrays["blocked_force"], dtype=np.complex128),
        None
        if arrays["structure_transfer"] is None
        else np.asarray(arrays["structure_transfer"], np.complex128),
        dof_per_source=dof_per_source,
    )


# --- dynamic mass from modal data ------------------------------------------------------------------------

DYNAMIC_MASS_EQUATION = (
    "M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei, H_i(ω) = 1/(ω_i² − ω² + 2jζ_iω_iω), M_ei = δ_i·δ_iᵀ/μ_i (eq. II.1-35); "
    "M_S = M_R + Σ_i M_ei"
)
#: Most complex values (n_freq·n²) of a dynamic mass answered as JSON, and as HDF5.
MAX_DYNAMIC_MASS_JSON = 1_000_000
MAX_DYNAMIC_MASS_HDF5 = MAX_COUPLED_ELEMENTS

DYNAMIC_MASS_LAYOUT = """HDF5 answer of POST …/dynamics/dynamic-mass?format=h5 (``dmhub.dynamic-mass`` version 1, no
timestamps: the same request gives the same bytes):

- root attributes ``dmhub_format`` = ``"dmhub.dynamic-mass"``, ``format_version`` 1, ``role``, ``dof_json``,
  ``unit_json`` (n × n units), ``equation``
- ``freq_hz`` (n_freq,) float64 [Hz]
- ``source_dynamic_mass`` (role ``source``) or ``structure_dynamic_mass`` (role ``structure``) (n_freq, n, n)
  complex128 — the dataset names of ``POST …/dynamics/coupled-response/hdf5``: add the other datasets
  (``blocked_force`` …) to the file and send it there
- ``static_mass`` (n, n), ``residual_mass`` (n, n), ``effective_mass`` (n_modes, n, n) float64;
  ``natural_freq_hz``, ``damping_ratio`` (n_modes,) float64"""


def _dof_units(dof: Sequence[str]) -> list[list[str]]:
    def unit(a: str, b: str) -> str:
        rotations = (a == "rotation") + (b == "rotation")
        return ("kg", "kg m", "kg m^2")[rotations]

    return [[unit(a, b) for b in dof] for a in dof]


def _matrix(value: Any, loc: Sequence[str | int], n: int | None) -> np.ndarray:
    rows = [len(r) for r in value]
    if any(r != len(value) for r in rows):
        raise problem_at(loc, f"must be square: {len(value)} rows of {sorted(set(rows))} values")
    if n is not None and len(value) != n:
        raise problem_at(loc, f"is {len(value)}×{len(value)}, but the mass matrix is {n}×{n}")
    return np.asarray(value, dtype=np.float64)


def dynamic_mass_arrays(body: schemas.DynamicMassRequest, *, limit: int) -> tuple[Any, list[str]]:
    """The science's :class:`~dmhub.science.mass.DynamicMass` of the body (422s name the field) and the DOF."""
    given_name = "static_mass" if body.static_mass is not None else "residual_mass"
    given = _matrix(getattr(body, given_name), ["body", given_name], None)
    n = given.shape[0]
    if body.dof is not None and len(body.dof) != n:
        raise problem_at(["body", "dof"], f"dof has {len(body.dof)} entries for a {n}×{n} mass matrix")
    dof: list[str] = (
        list(body.dof)
        if body.dof is not None
        else (["translation"] * 3 + ["rotation"] * 3 if n == 6 else ["translation"] * n)
    )
    effective = []
    for i, mode in enumerate(body.modes):
        if mode.effective_mass is not None:
            effective.append(_matrix(mode.effective_mass, ["body", "modes", i, "effective_mass"], n))
            continue
        assert mode.participation is not None
        if len(mode.participation) != n:
            raise problem_at(
                ["body", "modes", i, "participation"],
                f"has {len(mode.participation)} values for a {n}×{n} mass matrix",
            )
        mu = 1.0 if mode.modal_mass_kg is None else mode.modal_mass_kg
        effective.append(sci_mass.effective_modal_mass(mode.participation, [mu])[0])
    size = len(body.freq_hz) * n * n
    if size > limit:
        raise problem_at(
            ["body", "freq_hz"],
            f"{len(body.freq_hz)} frequencies × {n}×{n} is {size} complex values; at most {limit} "
            + ("as JSON: ask for ?format=h5, or fewer frequencies" if limit < MAX_DYNAMIC_MASS_HDF5 else ""),
        )
    me = np.asarray(effective, dtype=np.float64) if effective else np.zeros((0, n, n))
    try:
        result = sci_mass.modal_dynamic_mass(
            np.asarray(body.freq_hz, dtype=np.float64),
            natural_freq_hz=[m.natural_freq_hz for m in body.modes],
            damping_ratio=[m.damping_ratio for m in body.modes],
            effective_mass=me,
            **{given_name: given},
        )
    except ValueError as exc:
        message = str(exc)
        if message.startswith("effective_mass must be symmetric"):
            bad = next(
                i
                for i, m in enumerate(me)
                if np.max(np.abs(m - m.T)) > 1e-12 * max(np.max(np.abs(m)), 1e-300)
            )
            raise problem_at(["body", "modes", bad, "effective_mass"], message) from None
        if message.startswith(given_name):
            raise problem_at(["body", given_name], message) from None
        raise problem_at(["body"], message) from None
    return result, dof


def dynamic_mass(body: schemas.DynamicMassRequest) -> schemas.DynamicMassRead:
    """M(ω) of eq. II.1-35 from modal data (:func:`sci_mass.modal_dynamic_mass`) as JSON."""
    result, dof = dynamic_mass_arrays(body, limit=MAX_DYNAMIC_MASS_JSON)
    m = result.matrix

    def nested(arr: np.ndarray) -> list[list[list[float]]]:
        return [[_list(row) for row in block] for block in arr]

    assert result.residual_mass is not None
    return schemas.DynamicMassRead(
        freq_hz=_list(result.freq_hz),
        n_dof=int(m.shape[1]),
        dof=dof,  # type: ignore[arg-type]
        unit=_dof_units(dof),
        dynamic_mass=schemas.ComplexMatricesRead(
            re=nested(m.real),
            im=nested(m.imag),
            abs=nested(np.abs(m)),
            phase_deg=nested(np.degrees(np.angle(m))),
        ),
        static_mass=[_list(r) for r in result.static_mass],
        residual_mass=[_list(r) for r in result.residual_mass],
        modes=[
            schemas.DynamicMassModeRead(
                natural_freq_hz=float(f), damping_ratio=float(z), effective_mass=[_list(r) for r in me]
            )
            for f, z, me in zip(
                result.natural_freq_hz, result.damping_ratio, result.effective_mass, strict=True
            )
        ],
        role=body.role,
        equation=DYNAMIC_MASS_EQUATION,
    )


def dynamic_mass_hdf5(body: schemas.DynamicMassRequest) -> bytes:
    """M(ω) as the HDF5 file of :data:`DYNAMIC_MASS_LAYOUT`."""
    import io
    import json

    import h5py

    result, dof = dynamic_mass_arrays(body, limit=MAX_DYNAMIC_MASS_HDF5)
    buffer = io.BytesIO()
    with h5py.File(buffer, "w", track_order=False) as f:
        f.attrs["dmhub_format"] = "dmhub.dynamic-mass"
        f.attrs["format_version"] = np.int64(1)
        f.attrs["role"] = body.role
        f.attrs["dof_json"] = json.dumps(dof)
        f.attrs["unit_json"] = json.dumps(_dof_units(dof))
        f.attrs["equation"] = DYNAMIC_MASS_EQUATION
        for name, data in (
            ("freq_hz", result.freq_hz),
            (f"{body.role}_dynamic_mass", result.matrix),
            ("static_mass", result.static_mass),
            ("residual_mass", result.residual_mass),
            ("effective_mass", result.effective_mass),
            ("natural_freq_hz", result.natural_freq_hz),
            ("damping_ratio", result.damping_ratio),
        ):
            f.create_dataset(name, data=np.asarray(data), track_times=False)
    return buffer.getvalue()
