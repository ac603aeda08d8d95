"""Finding analysis results and reading their arrays (the results API; results are written by the job
kinds of :mod:`dmhub.analyses.kinds`)."""

from __future__ import annotations

import dataclasses
import threading
from collections import OrderedDict
from collections.abc import Sequence
from typing import get_args

from dmhub.core.errors import ProblemError
from dmhub.core.storage import BlobNotFound, BlobStore
from dmhub.jobs.results import ResultRow, row_read
from dmhub.science import design as sci_design
from dmhub.science.spectra import AverageName
from dmhub.science.windows import COSINE_COEFFICIENTS, WINDOW_NAMES

from . import schemas
from .defaults import defaults_for
from .models import Analysis
from .param_contract import bounds_of, choices_of, defaults_of
from .results import ResultData, read_hdf5, read_listing


class _ResultCache:
    """Recently read results, up to a byte budget (blobs are immutable: a hash names one content)."""

    def __init__(self, budget_bytes: int) -> None:
        self.budget = budget_bytes
        self.items: OrderedDict[str, tuple[ResultData, int]] = OrderedDict()
        self.lock = threading.Lock()

    def get(self, path: str, sha256: str, size: int) -> ResultData:
        with self.lock:
            hit = self.items.get(sha256)
            if hit is not None:
                self.items.move_to_end(sha256)
                return hit[0]
        data = read_hdf5(path)
        if size <= self.budget // 4:
            with self.lock:
                self.items[sha256] = (data, size)
                while sum(s for _, s in self.items.values()) > self.budget:
                    self.items.popitem(last=False)
        return data


_CACHE = _ResultCache(256 * 1024 * 1024)


def row_blob_path(blobs: BlobStore, row: ResultRow, what: str) -> str:
    """The path of a result row's blob; a missing blob is a 500 that says which (``what``: "analysis",
    "dynamics result") and to restore it."""
    try:
        path = blobs.path_for(row.result_sha256)
        if not path.is_file():
            raise BlobNotFound(row.result_sha256)
    except BlobNotFound:
        raise ProblemError(
            500, f"the result blob of {what} {row.id} is missing from the blob store; restore it from backup"
        ) from None
    return str(path)


def row_data(blobs: BlobStore, row: ResultRow, what: str) -> ResultData:
    """A result row's arrays (blobs are immutable and named by their hash, so reading them is cached)."""
    return _CACHE.get(row_blob_path(blobs, row, what), row.result_sha256, row.result_size_bytes)


def _blob_path(blobs: BlobStore, analysis: Analysis) -> str:
    return row_blob_path(blobs, analysis, "analysis")


def result_data(*, blobs: BlobStore, analysis: Analysis) -> ResultData:
    """The result arrays of an analysis (:func:`row_data`)."""
    return row_data(blobs, analysis, "analysis")


def result_listing(*, blobs: BlobStore, analysis: Analysis) -> dict[str, list[str]]:
    """The tables of the result and their arrays (reads no array)."""
    return read_listing(_blob_path(blobs, analysis))


def select_channels(result: ResultData, channels: Sequence[str] | None) -> ResultData:
    if not channels:
        return result
    unknown = [c for c in channels if c not in result.channels]
    if unknown:
        raise ProblemError(
            422,
            f"unknown channel(s) {', '.join(unknown)}; this result has {', '.join(result.channels)}",
            errors=[{"loc": ["query", "channel"], "msg": f"unknown channel {c!r}"} for c in unknown],
        )
    return result.select(list(channels))


def analysis_read(analysis: Analysis, tables: dict[str, list[str]]) -> schemas.AnalysisRead:
    return row_read(schemas.AnalysisRead, analysis, tables=tables)


DESIGN_EQUATIONS = [
    "Δt < 1/(2 f_h) (eq. 8.2-2)",
    "σ/m ≈ 1/sqrt(B_e T) (eq. 8.2-3) → T = 1/(B_e (σ/m)²) (eq. 8.2-4)",
    "N = T/Δt (eq. 8.2-5); L zeros to the next power of two",
    "(2n+1)·N/(N+L) = B_e T (eq. 8.2-6); Ŝ(ω_k) = 1/(2n+1) Σ S̃(ω_{k+m}) (eq. 8.2-7)",
]


def design(body: schemas.DesignRequest) -> schemas.DesignRead:
    """The processing-design calculator of §8.2 [1]; a science ValueError becomes a 422 naming its field."""
    kwargs = {} if body.sampling_margin is None else {"sampling_margin": body.sampling_margin}
    try:
        d = sci_design.design_processing(
            body.f_high_hz, body.accuracy, body.effective_bandwidth_hz, fs_hz=body.fs_hz, **kwargs
        )
    except ValueError as exc:
        message = str(exc)
        name = message.split("=", 1)[0] if "=" in message.split(" ", 1)[0] else "body"
        loc = ["body", name] if name in schemas.DesignRequest.model_fields else ["body"]
        raise ProblemError(422, message, errors=[{"loc": loc, "msg": message}]) from None
    return schemas.DesignRead(
        f_high_hz=d.f_high_hz,
        accuracy=d.accuracy,
        effective_bandwidth_hz=d.effective_bandwidth_hz,
        fs_hz=d.fs_hz,
        dt_s=d.dt_s,
        sampling_margin=d.sampling_margin,
        record_s=d.record_s,
        recorded_s=d.recorded_s,
        n_samples=d.n_samples,
        n_zeros=d.n_zeros,
        nfft=d.nfft,
        smoothing_n=d.smoothing_n,
        smoothing_count=d.smoothing_count,
        bin_width_hz=d.bin_width_hz,
        achieved_bandwidth_hz=d.achieved_bandwidth_hz,
        achieved_accuracy=d.achieved_accuracy,
        equations=DESIGN_EQUATIONS,
    )


def analysis_defaults(*, equipment_kind: str, method: str | None) -> schemas.AnalysisDefaultsRead:
    """:func:`defaults.defaults_for` of the equipment kind and method, as the API answers it."""
    case = dataclasses.asdict(defaults_for(equipment_kind, method))
    return schemas.AnalysisDefaultsRead(
        equipment_kind=equipment_kind,
        method=method,
        **case,
        windows={name: list(COSINE_COEFFICIENTS[name]) for name in WINDOW_NAMES},
        averages=list(get_args(AverageName)),
        params={kind: sorted(model.model_fields) for kind, model in schemas.PARAMS_MODELS.items()},
        param_defaults={kind: defaults_of(model) for kind, model in schemas.PARAMS_MODELS.items()},
        param_bounds={
            kind: {name: schemas.ParamBounds(**b) for name, b in bounds_of(model).items()}
            for kind, model in schemas.PARAMS_MODELS.items()
        },
        param_choices={kind: choices_of(model) for kind, model in schemas.PARAMS_MODELS.items()},
    )
