"""Jig (high-frequency) correction of a dynamometer: FRF set upload → Q(ω) = S·R#(ω).

Hammer or shaker excitation at N points × 3 axes gives the measured 6 × 3N FRF matrix R(ω) from the
hammer forces F_h to the dynamometer's six outputs F₁ (F₁ = R·F_h), while the forces actually applied at
the interface are F_e = S·F_h with the 6 × 3N geometry matrix S. Hence W(ω) = Q(ω)·F₁(ω) with
Q = S·R# and R# the Moore–Penrose pseudo-inverse (§7.2.1.1(2), App. III, eqs. 7.2.1.1-4…-9; see DOMAIN.md
§4 for why the seed's (RᵀR)⁻¹Rᵀ cannot be used). Q ≈ I marks the quasi-static band.

Accepted files:

* **HDF5** (documented layout): ``/freq_hz`` (n_freq,) increasing, ``/frf`` complex (n_freq, 6, 3N) with
  rows Fx, Fy, Fz [N/N], Mx, My, Mz [N m/N] and columns (point 1 x, y, z, point 2 x, …), ``/points_m``
  (N, 3) excitation points [m] relative to the interface reference point; optional root attribute
  ``reference_m`` (3,).
* **UFF 58 FRFs** (function type 4): one dataset per (output, excitation) pair; ``rsp_dir`` 1…6 names
  the output (+X, +Y, +Z, +RX, +RY, +RZ; negative directions flip the sign), ``ref_node``/``ref_dir``
  (1…3) the excitation; the excitation points' coordinates are given with the upload (``points``:
  node → [x, y, z] in metres) since UFF FRF exports rarely carry them.
"""

from __future__ import annotations

import json
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py
import numpy as np
from numpy.typing import NDArray
from sqlalchemy.orm import Session

from dmhub import __version__
from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobStore
from dmhub.ingest.base import IngestError
from dmhub.ingest.safety import safe_filename
from dmhub.ingest.spectra import read_spectrum
from dmhub.measurements.models import Campaign, JigCorrection, Recording
from dmhub.science import sensors

QUASI_STATIC_TOLERANCE = 0.1
"""Q is taken as the identity while ‖Q − I‖_F / √6 stays below this (10 %)."""


@dataclass(frozen=True)
class FrfSet:
    freq_hz: NDArray[np.float64]
    frf: NDArray[np.complex128]  # (n_freq, 6, 3N)
    points_m: NDArray[np.float64]  # (N, 3)
    reference_m: NDArray[np.float64]
    source_format: str


def _bad(file: str, detail: str) -> ProblemError:
    return ProblemError(
        422, f"{file}: {detail}", slug="ingest/bad-frf", extra={"code": "bad_frf", "file": file}
    )


def _check(
    file: str, freq: NDArray[np.float64], frf: NDArray[np.complex128], points: NDArray[np.float64]
) -> None:
    if freq.ndim != 1 or freq.size < 1:
        raise _bad(file, "freq_hz must be a non-empty 1-D array")
    if not np.all(np.isfinite(freq)) or np.any(np.diff(freq) <= 0) or freq[0] < 0:
        raise _bad(file, "freq_hz must be finite, non-negative and strictly increasing")
    if points.ndim != 2 or points.shape[1] != 3 or points.shape[0] < 2:
        raise _bad(file, f"points_m must have shape (N, 3) with N ≥ 2 excitation points, got {points.shape}")
    n3 = 3 * points.shape[0]
    if frf.shape != (freq.size, 6, n3):
        raise _bad(
            file, f"frf must have shape ({freq.size}, 6, {n3}) for {points.shape[0]} points, got {frf.shape}"
        )
    bad = ~np.isfinite(frf)
    if bad.any():
        first = np.argwhere(bad)[0]
        raise _bad(
            file, f"frf holds {int(bad.sum())} NaN/infinite values (first at frequency index {first[0]})"
        )


def read_hdf5(path: Path, file: str) -> FrfSet:
    try:
        with h5py.File(path, "r") as f:
            for name in ("freq_hz", "frf", "points_m"):
                if name not in f:
                    raise _bad(file, f"missing dataset /{name} (layout: /freq_hz, /frf, /points_m)")
            freq = np.asarray(f["freq_hz"][()], dtype=np.float64)
            raw = f["frf"][()]
            if not np.iscomplexobj(raw):
                raise _bad(file, "/frf must be complex (the FRF's magnitude and phase)")
            frf = np.asarray(raw, dtype=np.complex128)
            points = np.asarray(f["points_m"][()], dtype=np.float64)
            ref = np.asarray(f.attrs.get("reference_m", (0.0, 0.0, 0.0)), dtype=np.float64)
    except OSError as exc:
        raise _bad(file, f"not a readable HDF5 file ({exc})") from None
    _check(file, freq, frf, points)
    if ref.shape != (3,):
        raise _bad(file, f"attribute reference_m must have 3 coordinates, got shape {ref.shape}")
    return FrfSet(freq, frf, points, ref, "hdf5")


def read_uff(path: Path, file: str, points_by_node: dict[str, list[float]]) -> FrfSet:
    import pyuff

    try:
        sets = pyuff.UFF(str(path)).read_sets()
    except Exception as exc:  # pyuff raises many kinds on damaged files
        raise _bad(file, f"not a readable UFF file ({type(exc).__name__})") from None
    sets = sets if isinstance(sets, list) else [sets]
    frfs = [s for s in sets if s.get("type") == 58 and int(s.get("func_type", -1)) == 4]
    if not frfs:
        raise _bad(file, "no dataset 58 with function type 4 (FRF) found")
    return frf_set_from_records(file, frfs, points_by_node)


def frf_set_from_records(
    file: str, frfs: list[dict[str, Any]], points_by_node: dict[str, list[float]]
) -> FrfSet:
    """The FRF set of UFF-58-like records (``x``, ``data``, ``rsp_dir``, ``ref_node``, ``ref_dir``): one
    record per (output, excitation) pair, as described in the module docstring."""
    if not points_by_node:
        raise _bad(
            file, "give the excitation points' coordinates (points: node → [x, y, z] m) with the upload"
        )
    nodes = sorted({int(s["ref_node"]) for s in frfs})
    missing = [n for n in nodes if str(n) not in points_by_node]
    if missing:
        raise _bad(file, f"no coordinates given for excitation node(s) {', '.join(map(str, missing))}")
    freq = np.asarray(frfs[0]["x"], dtype=np.float64)
    frf = np.full((freq.size, 6, 3 * len(nodes)), np.nan + 0j, dtype=np.complex128)
    for s in frfs:
        x = np.asarray(s["x"], dtype=np.float64)
        if x.shape != freq.shape or not np.allclose(x, freq, rtol=1e-9, atol=0):
            raise _bad(file, "the FRFs do not share one frequency axis")
        rsp, ref = int(s["rsp_dir"]), int(s["ref_dir"])
        if abs(rsp) not in range(1, 7) or abs(ref) not in (1, 2, 3):
            raise _bad(file, f"dataset with rsp_dir={rsp}, ref_dir={ref}: outputs are 1…6, excitations 1…3")
        col = 3 * nodes.index(int(s["ref_node"])) + abs(ref) - 1
        frf[:, abs(rsp) - 1, col] = np.sign(rsp) * np.sign(ref) * np.asarray(s["data"], dtype=np.complex128)
    holes = np.isnan(frf[0].real)
    if holes.any():
        out, col = np.argwhere(holes)[0]
        raise _bad(file, f"the FRF from excitation column {col + 1} to output {out + 1} is missing")
    points = np.array([points_by_node[str(n)] for n in nodes], dtype=np.float64)
    _check(file, freq, frf, points)
    return FrfSet(freq, frf, points, np.zeros(3), "uff58")


def compute_correction(frf_set: FrfSet) -> tuple[sensors.JigCorrection, dict[str, Any]]:
    s = sensors.excitation_geometry_matrix(frf_set.points_m, reference_m=frf_set.reference_m)
    q = sensors.jig_correction_matrix(frf_set.frf, s, frf_set.freq_hz)
    deviation = np.linalg.norm(q.q - np.eye(6), axis=(1, 2)) / np.sqrt(6.0)
    inside = deviation < QUASI_STATIC_TOLERANCE
    # The quasi-static band: from the lowest frequency up to the first one where Q departs from I.
    first_out = int(np.argmin(inside)) if not inside.all() else inside.size
    summary = {
        "rank_min": int(q.rank.min()),
        "condition_number_max": float(np.max(q.condition_number)),
        "quasi_static_tolerance": QUASI_STATIC_TOLERANCE,
        "quasi_static_max_hz": float(frf_set.freq_hz[first_out - 1]) if first_out > 0 else None,
        "deviation_from_identity_max": float(deviation.max()),
        "full_rank": bool(np.all(q.rank == 6)),
    }
    return q, summary


def _write_q(blobs: BlobStore, q: sensors.JigCorrection) -> str:
    fh, tmp = blobs.temporary_file()
    try:
        with fh, h5py.File(fh, "w") as f:
            f.attrs["dmhub_format"] = "dmhub.jig_correction"
            f.attrs["format_version"] = 1
            f.create_dataset("freq_hz", data=q.freq_hz)
            f.create_dataset("q", data=q.q)
            f.create_dataset("rank", data=q.rank)
            f.create_dataset("condition_number", data=q.condition_number)
            f.attrs["rcond"] = q.rcond
        return blobs.adopt(tmp).sha256
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def read_q(path: Path) -> tuple[NDArray[np.float64], NDArray[np.complex128]]:
    """``(freq_hz (n,), q (n, 6, 6))`` of a stored Q blob (:func:`_write_q`); ``ValueError`` when the
    blob does not hold a finite Q on a strictly increasing grid."""
    with h5py.File(path, "r") as f:
        freq = np.asarray(f["freq_hz"][()], dtype=np.float64)
        q = np.asarray(f["q"][()], dtype=np.complex128)
    if freq.ndim != 1 or freq.size < 1 or q.shape != (freq.size, 6, 6):
        raise ValueError(f"the Q blob holds freq_hz {freq.shape} and q {q.shape}, not (n,) and (n, 6, 6)")
    if not (np.all(np.isfinite(freq)) and np.all(np.diff(freq) > 0) and np.all(np.isfinite(q))):
        raise ValueError("the Q blob's frequencies are not strictly increasing or Q is not finite")
    return freq, q


def interpolate_q(
    freq_q: NDArray[np.float64], q: NDArray[np.complex128], freq_hz: NDArray[np.float64]
) -> tuple[NDArray[np.complex128], NDArray[np.bool_]]:
    """Q(ω), given on its own grid ``freq_q``, on the grid ``freq_hz`` (a PSD's bins).

    Each of the 36 entries is interpolated linearly in its real and its imaginary part (``numpy.interp``
    of each) between the two neighbouring frequencies of ``freq_q`` — only for bins within Q's range
    ``freq_q[0] ≤ f ≤ freq_q[-1]``: there is no extrapolation. Returns ``(q_on, inside)``: ``q_on``
    ``(len(freq_hz), 6, 6)`` with the identity at the bins outside the range, and ``inside`` the bins
    within it (those a correction applies to)."""
    f = np.asarray(freq_hz, dtype=np.float64)
    inside = (f >= freq_q[0]) & (f <= freq_q[-1])
    out = np.broadcast_to(np.eye(6, dtype=np.complex128), (f.size, 6, 6)).copy()
    at = f[inside]
    flat = q.reshape(q.shape[0], 36)
    part = np.empty((at.size, 36), dtype=np.complex128)
    for k in range(36):
        part[:, k].real = np.interp(at, freq_q, flat[:, k].real)
        part[:, k].imag = np.interp(at, freq_q, flat[:, k].imag)
    out[inside] = part.reshape(at.size, 6, 6)
    return out, inside


def create_jig_correction(
    *,
    session: Session,
    blobs: BlobStore,
    campaign: Campaign,
    staging: Path,
    filename: str,
    name: str | None,
    points_json: str | None,
    actor_id: uuid.UUID | None,
) -> JigCorrection:
    try:
        file = safe_filename(filename)
    except IngestError as err:
        raise _bad(filename[:60], err.detail) from None
    ext = file.rsplit(".", 1)[-1].lower() if "." in file else ""
    if ext in ("h5", "hdf5", "hdf"):
        frf_set = read_hdf5(staging, file)
    elif ext in ("uff", "unv", "58"):
        frf_set = read_uff(staging, file, _points(points_json))
    else:
        raise _bad(file, f"extension '.{ext}' is not an FRF set format (use .h5 or .uff)")
    with open(staging, "rb") as fh:
        frf_blob = blobs.write_file(fh)
    return _store(session, blobs, campaign, frf_set, file, name, frf_blob.sha256, actor_id, {})


def _points(points_json: str | None) -> dict[str, list[float]]:
    try:
        points = json.loads(points_json) if points_json else {}
    except json.JSONDecodeError as exc:
        raise ProblemError(
            422,
            f"points is not valid JSON: {exc}",
            errors=[{"loc": ["query", "points"], "msg": str(exc)}],
        ) from None
    if not isinstance(points, dict) or not all(
        isinstance(v, list) and len(v) == 3 and all(isinstance(c, int | float) for c in v)
        for v in points.values()
    ):
        raise ProblemError(
            422,
            "points must map node numbers to [x, y, z] in metres",
            errors=[{"loc": ["query", "points"], "msg": "node → [x, y, z]"}],
        )
    return {str(k): v for k, v in points.items()}


#: SI units an FRF of the jig set must have, by response direction (1…3 forces, 4…6 torques, per N).
_JIG_FRF_UNITS = {1: "N", 2: "N", 3: "N", 4: "N m", 5: "N m", 6: "N m"}


def create_jig_correction_from_recording(
    *,
    session: Session,
    blobs: BlobStore,
    campaign: Campaign,
    recording: Recording,
    name: str | None,
    points_json: str | None,
    actor_id: uuid.UUID | None,
) -> JigCorrection:
    """Q(ω) from an FRF recording (kind ``frf``, a UFF 58 FRF set uploaded to a run of this campaign):
    the same records as :func:`read_uff` reads from the file, in SI (forces and torques per newton)."""
    loc = [{"loc": ["query", "recording_id"], "msg": "not an FRF recording of this campaign"}]
    file = recording.original_filename
    if recording.kind != "frf":
        from dmhub.measurements.spectra import describe

        what = (
            describe(recording.kind, recording.provenance) if recording.kind == "spectrum" else "time series"
        )
        raise ProblemError(
            422,
            f"recording {recording.id} ('{file}') holds {what}; a jig correction needs an FRF recording (a "
            "UFF file of FRFs, function type 4, uploaded to a run)",
            errors=loc,
        )
    try:
        spectrum = read_spectrum(blobs.path_for(recording.content_sha256))
    except (OSError, KeyError, ValueError) as exc:
        raise _bad(file, f"the FRF recording's spectra cannot be read ({exc})") from None
    records = []
    for i, c in enumerate(spectrum.channels):
        wanted = _JIG_FRF_UNITS.get(abs(c.response_dir))
        if wanted is not None and (c.base_unit != wanted or c.reference_unit != "N"):
            raise _bad(
                file,
                f"FRF '{c.name}' (dataset 58 #{c.record}) is in {c.unit}; output direction {c.response_dir} "
                f"of the jig set must be in {wanted}/N (the dynamometer output per newton of excitation)",
            )
        records.append(
            {
                "x": spectrum.freq_hz,
                "data": spectrum.values[i],
                "rsp_dir": c.response_dir,
                "ref_node": c.reference_node,
                "ref_dir": c.reference_dir,
            }
        )
    frf_set = frf_set_from_records(file, records, _points(points_json))
    frf_sha = recording.original_sha256 or recording.content_sha256
    return _store(
        session, blobs, campaign, frf_set, file, name, frf_sha, actor_id, {"recording_id": str(recording.id)}
    )


def _store(
    session: Session,
    blobs: BlobStore,
    campaign: Campaign,
    frf_set: FrfSet,
    file: str,
    name: str | None,
    frf_sha256: str,
    actor_id: uuid.UUID | None,
    extra: dict[str, Any],
) -> JigCorrection:
    q, summary = compute_correction(frf_set)
    q_sha = _write_q(blobs, q)
    row = JigCorrection(
        campaign_id=campaign.id,
        name=name or file,
        original_filename=file,
        source_format=frf_set.source_format,
        frf_sha256=frf_sha256,
        q_sha256=q_sha,
        n_points=int(frf_set.points_m.shape[0]),
        n_freq=int(frf_set.freq_hz.size),
        f_min_hz=float(frf_set.freq_hz[0]),
        f_max_hz=float(frf_set.freq_hz[-1]),
        summary=summary,
        provenance={
            "software": f"dmhub {__version__}",
            "method": "Q = S·R# (Moore–Penrose, numpy.linalg.pinv), eqs. 7.2.1.1-4…-9",
            "points_m": frf_set.points_m.tolist(),
            "reference_m": frf_set.reference_m.tolist(),
            "frf_sha256": frf_sha256,
            "rcond": q.rcond,
            **extra,
        },
        created_by_id=actor_id,
    )
    session.add(row)
    session.flush()
    return row
