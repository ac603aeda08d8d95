"""The ``…/data`` answer of every job result row (analyses and dynamics results): the stored HDF5 blob as
it is, a smaller HDF5 of some channels, or one table as CSV with units in the header — one function for
both routes, so the formats, names, ETag and errors are the same."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Annotated, Any, Literal

from fastapi import Query
from fastapi.responses import FileResponse, Response, StreamingResponse

from dmhub.core.errors import ProblemError
from dmhub.core.http import content_disposition
from dmhub.core.http_cache import strong_etag
from dmhub.core.storage import BlobStore
from dmhub.jobs.results import ResultRow

from .results import hdf5_bytes, iter_csv
from .service import row_blob_path, row_data, select_channels

#: The ``responses`` of a ``…/data`` route: the arrays as HDF5 or CSV.
DATA_RESPONSES: dict[int | str, dict[str, Any]] = {
    200: {"content": {"application/x-hdf5": {}, "text/csv": {}}, "description": "the arrays"}
}
#: The ``format`` query parameter of a ``…/data`` route.
DataFormat = Annotated[Literal["h5", "csv"], Query(description="HDF5 (the stored blob) or CSV (one table)")]
#: The ``table`` query parameter of a ``…/data`` route.
DataTable = Annotated[str | None, Query(max_length=128, description="CSV: which table (default the first)")]


def data_response(
    blobs: BlobStore,
    row: ResultRow,
    *,
    stem: str,
    what: str,
    format: Literal["h5", "csv"],
    table: str | None,
    channel: Sequence[str] | None = None,
) -> Response:
    """``row``'s arrays: its blob (``format=h5``, ETag the content hash), a smaller HDF5 with only the
    ``channel``s, or ``table`` (default the first) as CSV; the file names start with ``stem``."""
    if format == "h5" and not channel:
        return FileResponse(
            row_blob_path(blobs, row, what),
            media_type="application/x-hdf5",
            filename=f"{stem}.h5",
            headers={"ETag": f'"{row.result_sha256}"'},
        )
    subset = select_channels(row_data(blobs, row, what), channel)
    if format == "h5":
        assert channel
        return Response(
            hdf5_bytes(subset),
            media_type="application/x-hdf5",
            headers={
                "Content-Disposition": content_disposition(f"{stem}-{'-'.join(channel)}.h5"),
                "ETag": strong_etag(row.result_sha256, "h5", *channel),
            },
        )
    if table is not None and table not in subset.tables:
        raise ProblemError(
            422,
            f"unknown table {table!r}; this result has {', '.join(subset.tables)}",
            errors=[{"loc": ["query", "table"], "msg": f"one of {', '.join(subset.tables)}"}],
        )
    name = table or next(iter(subset.tables))
    return StreamingResponse(
        iter_csv(subset, name),
        media_type="text/csv; charset=utf-8",
        headers={
            "Content-Disposition": content_disposition(f"{stem}-{name}.csv"),
            "ETag": strong_etag(row.result_sha256, "csv", name, *(channel or ())),
        },
    )
