"""Delimited text (CSV, TSV, semicolon, whitespace) → :class:`~dmhub.ingest.base.RecordingData`.

Layout understood::

    # fs = 1000 Hz            optional comment lines (#, % or //) with "key = value" / "key: value";
    # sensor: Kistler 9253B   fs / sample_rate / sampling_rate / dt give the sample rate, the rest
    #                         goes to the metadata as csv.<key>
    t [s],Fx [N],Fy (N),Fz    header: names, units in [...] or (...) ...
    s,N,N,N                   ... or in a second row of units (for columns without a bracketed unit)
    0.000,1.5,2.0,3.1         data rows
    0.001,1.6,2.1,3.0

* Dialects: the delimiter is tab, ``;``, ``,`` (first of these found in the header row) or runs of
  whitespace; with ``;``, tab or whitespace delimiters a decimal comma (``1,5``) is recognised.
  UTF-8 (with or without BOM), Windows-1252/Latin-1 headers; quoted fields (``"Fx [N]"``).
* A time column is the first column named ``t``/``time`` (any case; unit s, ms or µs; none = s) or
  any column whose unit is a time. Without one the sample rate must be stated (comment or ``fs_hz``).
* Values are parsed to float64 (decimal text has no float32 meaning). Empty fields and ``NA``,
  ``N/A``, ``#N/A``, ``NULL`` count as missing: trailing ones make a channel shorter
  (``unequal_lengths``), others are ``missing_values``; ``nan``/``inf`` text is ``nan_values``/
  ``inf_values``.
* Header cells: ``Fx [N]``, ``Fx[N]``, ``Fx (N)``, ``Fx in N``, ``Fx/N``, ``Fx_N``, ``Mz_Nm``,
  ``time_s`` (:func:`dmhub.ingest.units.split_name_unit`: the ``in``/``/``/``_`` forms only when what
  follows is a unit of the quantity the name suggests, so ``Fx_1``, ``acc_x`` stay names).
* Numbers: plain ASCII decimal or scientific notation with an optional sign (``1.5``, ``-.5``,
  ``+2e-3``), and ``nan``/``inf``/``infinity`` in any case (reported later as NaN/Inf values). Refused
  with the line and column: ``1_000``, non-ASCII digits (``٣``, ``３``), hexadecimal, and values that
  underflow to 0 (``1e-400``) or overflow to infinity (``1e400``) in float64.
* Time column: checked to be uniform to the column's own resolution: the finest decimal step printed
  among the first rows (the first 256 KiB) and among the last rows (the last 64 KiB), the coarser of the
  two (a column printed with ``%g`` gets coarser as time grows; one printed with trailing zeros dropped
  shows its full resolution in both). A leading ``0`` or ``1.5`` does not widen it. Gaps, repeated rows
  and jitter beyond that resolution are refused with the line of the file.
* Streaming: :func:`open` reads the header and makes one pass over the raw bytes without parsing them
  (newline count, blank-line check, first and last row → number of samples and sample rate); the
  samples are parsed when the recording is iterated, in chunks of about :data:`CHUNK_BYTES` of whole
  lines, each by ``pyarrow.csv`` (multi-threaded C++ parser, strict float conversion), so memory stays
  at one chunk whatever the file size. A chunk that pyarrow refuses, or whose parsed values hold 0 or
  ±inf that could be an underflow/overflow, is re-read line by line (``_slow``) to name the exact line,
  column and problem. Whitespace-delimited files (runs of blanks, which pyarrow does not split) are
  parsed by ``numpy.loadtxt`` with the same checks.
"""

from __future__ import annotations

import builtins
import math
import os
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from datetime import datetime
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .base import ChannelMapping, IngestError, MetadataValue, RawChannel, RawLayout, RecordingData, TimeAxis
from .csv_header import (
    HEAD_BYTES,
    MISSING_TOKENS,
    Header,
    display_name,
    parse_number,
    read_header,
    split_fields,
    token_resolution,
)
from .naming import infer_from_name, looks_like_time
from .resolve import resolve_layout
from .safety import check_file
from .start_time import parse_iso
from .units import lookup_unit

CHUNK_BYTES = 4 << 20
"""Bytes of whole lines parsed at a time (pyarrow parses them on all cores, in blocks of 1 MiB). The
parse of one chunk holds about 5× its size (text, pyarrow's columns, the float64 values and the blocks
cut from them); 8 MiB was no faster here and raised the server's peak by ~30 MB."""
TAIL_BYTES = 64 * 1024
_PA_NULLS = sorted({v for t in MISSING_TOKENS for v in (t, t.upper(), t.capitalize())})


@dataclass
class _Extent:
    n_rows: int
    first_line: bytes
    last_line: bytes
    ends_with_newline: bool


_BLANK_LINE = re.compile(rb"\n[ \t\r]*\n")
_BLANK_LINE_STARTS = (b"\n\n", b"\n\r", b"\n ", b"\n\t")
"""A blank line starts with one of these (a memchr-fast test before the slower regular expression)."""
_SCAN_BYTES = 4 << 20


def _scan(path: str | os.PathLike[str], offset: int, file: str, first_line_no: int) -> _Extent:
    """One pass over the raw bytes (no decoding, no parsing): count the data rows, refuse a blank line
    followed by data (blank lines only at the end), and keep the first and last rows."""
    size = os.path.getsize(path)
    with builtins.open(path, "rb") as fh:
        # the end of the data: the file's end less trailing blank lines
        end = size
        while end > offset:
            fh.seek(max(offset, end - TAIL_BYTES))
            tail = fh.read(end - max(offset, end - TAIL_BYTES))
            stripped = tail.rstrip(b" \t\r\n")
            end = end - len(tail) + len(stripped)
            if stripped:
                break
        ends_nl = False
        if size:
            fh.seek(size - 1)
            ends_nl = fh.read(1) == b"\n"
        if end <= offset:
            return _Extent(0, b"", b"", ends_nl)
        fh.seek(offset)
        newlines = 0
        pos = offset
        carry = b""  # the last partial line of the previous piece, with its leading newline
        first = b""
        while pos < end:
            piece = fh.read(min(_SCAN_BYTES, end - pos))
            if not piece:
                break
            head_end = piece.find(b"\n")
            if not first:
                first = piece[:head_end] if head_end >= 0 else piece
            # a blank line across the boundary (the carried partial line + this piece's first line), then
            # one inside this piece (no copy of the piece)
            boundary = carry + (piece[: head_end + 1] if head_end >= 0 else piece)
            m = _BLANK_LINE.search(boundary)
            before = None
            if m:
                before = newlines - carry.count(b"\n") + boundary.count(b"\n", 0, m.start() + 1)
            elif any(pair in piece for pair in _BLANK_LINE_STARTS):  # else no line can be blank
                m = _BLANK_LINE.search(piece)
                if m:
                    before = newlines + piece.count(b"\n", 0, m.start() + 1)
            if before is not None:
                raise IngestError(
                    "corrupt_file",
                    f"{file}: line {first_line_no + before} is empty but data follow it; remove the"
                    " blank line (or split the file)",
                    file=file,
                )
            newlines += piece.count(b"\n")
            cut = piece.rfind(b"\n")
            carry = piece[cut:] if cut >= 0 else carry + piece
            pos += len(piece)
        fh.seek(max(offset, end - TAIL_BYTES))
        last_piece = fh.read(end - max(offset, end - TAIL_BYTES))
        last = last_piece.rsplit(b"\n", 1)[-1].lstrip(b"\r")
    return _Extent(newlines + 1, first, last, ends_nl)


def _time_resolution(
    path: str | os.PathLike[str], header: Header, index: int, n_fields: int, file: str
) -> float:
    """The time column's resolution (raw units): the finest decimal step among the first rows and among
    the last rows, the coarser of the two (see the module docstring)."""
    dialect = header.dialect
    size = os.path.getsize(path)
    with builtins.open(path, "rb") as fh:
        fh.seek(header.data_offset)
        head = fh.read(HEAD_BYTES)
        fh.seek(max(header.data_offset, size - TAIL_BYTES))
        tail = fh.read(TAIL_BYTES)
    finest: list[float] = []
    for text, drop_first in ((head, False), (tail, size - TAIL_BYTES > header.data_offset)):
        lines = text.split(b"\n")
        lines = lines[1 if drop_first else 0 : -1] if len(lines) > 1 else lines
        best = math.inf
        for raw in lines:
            fields = split_fields(raw.decode(dialect.encoding, "replace").rstrip("\r"), dialect.delimiter)
            if index < len(fields):
                q = token_resolution(fields[index], dialect.decimal)
                if q > 0:
                    best = min(best, q)
        if math.isfinite(best):
            finest.append(best)
    return max(finest) if finest else 0.0


class _CsvSource:
    def __init__(
        self,
        path: str | os.PathLike[str],
        file: str,
        header: Header,
        n_fields: int,
        n_rows: int,
        names: Sequence[str],
    ):
        self.path = path
        self.file = file
        self.header = header
        self.n_fields = n_fields
        self.n_rows = n_rows
        self.names = list(names)

    def line_of(self, sample: int) -> str:
        return f"line {self.header.data_first_line + sample}"

    def _chunks(self, start: int, stop: int, max_samples: int) -> Iterator[tuple[int, bytes]]:
        """(row of the first line, bytes of whole lines) from the chunk holding row ``start`` to the one
        holding row ``stop - 1``; a chunk holds about ``max_samples`` lines (at most :data:`CHUNK_BYTES`).
        Blank lines occur only at the end of the data (:func:`_scan` refused others), so rows are counted
        by newlines."""
        size = os.path.getsize(self.path) - self.header.data_offset
        line_bytes = max(1.0, size / max(1, self.n_rows))
        chunk_bytes = int(min(CHUNK_BYTES, max(64 * 1024, max_samples * line_bytes)))
        with builtins.open(self.path, "rb") as fh:
            fh.seek(self.header.data_offset)
            row = 0
            rest = b""
            while row < stop:
                piece = fh.read(chunk_bytes)
                if not piece:
                    if rest.strip():
                        yield row, rest
                    return
                cut = piece.rfind(b"\n")
                if cut < 0:
                    rest += piece
                    continue
                # one copy: the carried partial line and this piece's whole lines
                body = b"".join((rest, memoryview(piece)[: cut + 1]))
                rest = piece[cut + 1 :]
                del piece
                n = body.count(b"\n")
                if row + n > start:
                    yield row, body
                row += n

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]:
        cols = list(rows)
        empties = _EmptyTracker(len(cols))
        # blocks of exactly max_samples (the canonical file's chunk length) cut from the parsed chunks:
        # the parts of the next block are gathered and joined once
        parts: list[NDArray[np.float64]] = []
        have = 0
        for first_row, body in self._chunks(start, stop, max_samples):
            data, missing = self._parse(body, cols, first_row)
            m = data.shape[1]
            lo = max(start, first_row) - first_row
            hi = min(stop, first_row + m) - first_row
            if lo >= hi:
                continue
            if lo or hi < m:
                data = data[:, lo:hi]
                missing = missing[:, lo:hi] if missing is not None else None
            if missing is None:
                empties.full(data.shape[1])
            else:
                empties.update(missing, first_row + lo)
            pos, m = 0, data.shape[1]
            while pos < m:
                take = min(max_samples - have, m - pos)
                parts.append(data[:, pos : pos + take])
                have += take
                pos += take
                if have == max_samples:
                    yield parts[0] if len(parts) == 1 else np.concatenate(parts, axis=1)
                    parts, have = [], 0
        if parts:
            yield parts[0] if len(parts) == 1 else np.concatenate(parts, axis=1)
        empties.raise_if_any(self, [self.names[c] for c in cols])

    def _parse(
        self, body: bytes, cols: Sequence[int], first_row: int
    ) -> tuple[NDArray[np.float64], NDArray[np.bool_] | None]:
        """Parse one chunk: ``(values (len(cols), rows), missing mask or None)``, exact errors via
        :meth:`_slow`."""
        dialect = self.header.dialect
        try:
            if dialect.delimiter is not None:
                data, missing = self._parse_arrow(body, cols)
            else:
                data, missing = self._parse_loadtxt(body, cols), None
        except ValueError:  # pyarrow.ArrowInvalid is a ValueError
            return self._slow(self._text_lines(body), cols, first_row)
        # a 0 may be an underflow (1e-400), an inf an overflow (1e400): check those fields' text
        suspicious = np.isinf(data)
        if b"e-" in body or b"E-" in body:
            suspicious |= data == 0.0
        if suspicious.any():
            self._verify(body, np.flatnonzero(suspicious.any(axis=0)), cols, first_row)
        return data, missing

    def _parse_arrow(
        self, body: bytes, cols: Sequence[int]
    ) -> tuple[NDArray[np.float64], NDArray[np.bool_] | None]:
        import pyarrow as pa
        import pyarrow.csv as pacsv

        dialect = self.header.dialect
        names = [f"c{i}" for i in range(self.n_fields + (1 if dialect.trailing_delimiter else 0))]
        need = [names[c] for c in dict.fromkeys(cols)]
        table = pacsv.read_csv(
            pa.py_buffer(body),
            read_options=pacsv.ReadOptions(column_names=names, use_threads=True, block_size=1 << 20),
            parse_options=pacsv.ParseOptions(
                delimiter=dialect.delimiter, quote_char='"', double_quote=True, ignore_empty_lines=True
            ),
            convert_options=pacsv.ConvertOptions(
                column_types={n: pa.float64() for n in need},
                include_columns=need,
                null_values=_PA_NULLS,
                strings_can_be_null=False,
                quoted_strings_can_be_null=True,
                decimal_point=dialect.decimal,
            ),
            memory_pool=pa.system_memory_pool(),  # malloc gives chunks back; mimalloc keeps its peak in RSS
        )
        data = np.empty((len(cols), table.num_rows), dtype=np.float64)
        missing: NDArray[np.bool_] | None = None
        for j, c in enumerate(cols):
            column = table.column(names[c])
            data[j] = column.to_numpy()
            if column.null_count:
                if missing is None:
                    missing = np.zeros(data.shape, dtype=bool)
                missing[j] = column.is_null().to_numpy()
        return data, missing

    def _parse_loadtxt(self, body: bytes, cols: Sequence[int]) -> NDArray[np.float64]:
        dialect = self.header.dialect
        text_lines = self._text_lines(body)
        if dialect.decimal == ",":
            text_lines = [ln.replace(",", ".") for ln in text_lines]
        block = np.loadtxt(
            text_lines, delimiter=None, dtype=np.float64, ndmin=2, comments=None, encoding=None
        )
        if block.shape[1] != self.n_fields:
            raise ValueError("field count")
        return np.ascontiguousarray(block[:, list(cols)].T)

    def _text_lines(self, body: bytes) -> list[str]:
        encoding = self.header.dialect.encoding
        return [ln.decode(encoding, errors="replace") for ln in body.split(b"\n") if ln.strip()]

    def _fields(self, line: str) -> list[str]:
        dialect = self.header.dialect
        line = line.rstrip("\r\n")
        if dialect.trailing_delimiter:
            line = line.rstrip(" ").removesuffix(dialect.delimiter or ",")
        return split_fields(line, dialect.delimiter)

    def _bad_number(self, k: int, column: int, token: str, why: str) -> IngestError:
        return IngestError(
            "bad_number",
            f"{self.file}: {self.line_of(k)}, column '{self.names[column]}': {token[:40]!r} {why}; fix the"
            f" value (decimal mark '{self.header.dialect.decimal}')",
            file=self.file,
            channel=self.names[column],
        )

    def _token_value(self, k: int, column: int, token: str) -> float:
        text = token.replace(",", ".") if self.header.dialect.decimal == "," else token
        try:
            return parse_number(text)
        except ValueError as exc:
            raise self._bad_number(k, column, token, str(exc)) from None

    def _verify(self, body: bytes, rows: NDArray[np.intp], cols: Sequence[int], first_row: int) -> None:
        """Re-read the fields of ``rows`` of the chunk whose values are 0 or ±inf (underflow/overflow)."""
        ends = np.flatnonzero(np.frombuffer(body, dtype=np.uint8) == 10)
        encoding = self.header.dialect.encoding
        for i in rows.tolist():
            lo = int(ends[i - 1]) + 1 if i > 0 else 0
            hi = int(ends[i]) if i < ends.size else len(body)
            fields = self._fields(body[lo:hi].decode(encoding, errors="replace"))
            for c in cols:
                token = fields[c] if c < len(fields) else ""
                if token.lower() not in MISSING_TOKENS:
                    self._token_value(first_row + i, c, token)

    def _slow(
        self, lines: Sequence[str], cols: Sequence[int], position: int
    ) -> tuple[NDArray[np.float64], NDArray[np.bool_] | None]:
        """Line-by-line parse of a chunk the fast parser refused: finds the exact line and field."""
        n = len(lines)
        out = np.empty((len(cols), n), dtype=np.float64)
        missing = np.zeros((len(cols), n), dtype=bool)
        for i, line in enumerate(lines):
            fields = self._fields(line)
            k = position + i
            if len(fields) > self.n_fields:
                raise IngestError(
                    "corrupt_file",
                    f"{self.file}: {self.line_of(k)} has {len(fields)} fields but the "
                    f"header has {self.n_fields}; check the delimiter and the decimal mark",
                    file=self.file,
                )
            if len(fields) < self.n_fields and k == self.n_rows - 1 and not self._ends_with_newline():
                raise IngestError(
                    "truncated_file",
                    f"{self.file}: the last row ({self.line_of(k)}) has {len(fields)} "
                    f"of {self.n_fields} fields and no line end: the file looks cut off; upload the "
                    "complete file",
                    file=self.file,
                )
            for j, c in enumerate(cols):
                token = fields[c] if c < len(fields) else ""
                if token.lower() in MISSING_TOKENS:
                    out[j, i] = np.nan
                    missing[j, i] = True
                    continue
                out[j, i] = self._token_value(k, c, token)
        return out, (missing if missing.any() else None)

    def _ends_with_newline(self) -> bool:
        with builtins.open(self.path, "rb") as fh:
            fh.seek(0, os.SEEK_END)
            if fh.tell() == 0:
                return False
            fh.seek(-1, os.SEEK_END)
            return fh.read(1) == b"\n"


class _EmptyTracker:
    """Empty fields per column: counts, first positions, last non-empty row."""

    def __init__(self, n: int):
        self.count = [0] * n
        self.first: list[list[int]] = [[] for _ in range(n)]
        self.last_filled = [-1] * n
        self.seen = 0
        self.start: int | None = None

    def full(self, n_rows: int) -> None:
        self.last_filled = [self.seen + n_rows - 1] * len(self.count)
        self.seen += n_rows

    def update(self, missing: NDArray[np.bool_], position: int) -> None:
        if self.start is None:
            self.start = position - self.seen
        n_rows = missing.shape[1]
        for j in range(missing.shape[0]):
            idx = np.flatnonzero(missing[j])
            self.count[j] += idx.size
            self.first[j].extend(int(i) + self.seen for i in idx[: 3 - len(self.first[j])])
            filled = np.flatnonzero(~missing[j])
            if filled.size:
                self.last_filled[j] = self.seen + int(filled[-1])
        self.seen += n_rows

    def raise_if_any(self, source: _CsvSource, names: Sequence[str]) -> None:
        if not any(self.count):
            return
        offset = self.start or 0
        total = self.seen
        # trailing empties = a shorter channel
        for j, name in enumerate(names):
            if self.count[j] and self.count[j] == total - (self.last_filled[j] + 1):
                if self.last_filled[j] < 0:
                    raise IngestError(
                        "empty_channel",
                        f"{source.file}: channel '{name}' has no values (every field of "
                        "its column is empty); fill it or remove the column",
                        file=source.file,
                        channel=name,
                    )
                longest = max(range(len(names)), key=lambda i: self.last_filled[i])
                raise IngestError(
                    "unequal_lengths",
                    f"{source.file}: channel '{name}' has {self.last_filled[j] + 1} "
                    f"values but '{names[longest]}' has {self.last_filled[longest] + 1} (its column is "
                    f"empty from {source.line_of(offset + self.last_filled[j] + 1)} on); export all "
                    "channels over the same time span, or skip the shorter channel in the channel mapping",
                    file=source.file,
                    channel=name,
                )
        for j, name in enumerate(names):
            if self.count[j]:
                where = ", ".join(source.line_of(offset + p) for p in self.first[j])
                raise IngestError(
                    "missing_values",
                    f"{source.file}: channel '{name}' has {self.count[j]} empty "
                    f"field(s) (first at {where}); fill or interpolate them before uploading",
                    file=source.file,
                    channel=name,
                )


def probe(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    delimiter: str | None = None,
    decimal: str | None = None,
    max_bytes: int | None = None,
) -> RawLayout:
    """Read the header and count the rows: the raw channels and what could be inferred (no parsing of
    the samples)."""
    file = display_name(path, filename)
    check_file(path, max_bytes=max_bytes, file=file)
    if delimiter is not None and delimiter not in ("\t", ";", ",", " "):
        raise ValueError(f"delimiter={delimiter!r} must be tab, ';', ',' or ' '")
    if decimal is not None and decimal not in (".", ","):
        raise ValueError(f"decimal={decimal!r} must be '.' or ','")
    header = read_header(path, file, None if delimiter == " " else delimiter, decimal)
    n_fields = len(header.names)
    extent = _scan(path, header.data_offset, file, header.data_first_line)
    if extent.n_rows == 0:
        raise IngestError(
            "empty_channel",
            f"{file}: the file has a header but no data rows; upload a file with data",
            file=file,
        )

    names = [n if n is not None else f"column {i + 1}" for i, n in enumerate(header.names)]
    time_index: int | None = None
    for i, (name, unit) in enumerate(zip(header.names, header.units, strict=True)):
        if name is not None and looks_like_time(name, unit):
            time_index = i
            break
    raws: list[RawChannel] = []
    for i, (name, unit) in enumerate(zip(header.names, header.units, strict=True)):
        quantity, axis, sensor = infer_from_name(name) if name else (None, None, None)
        # a repeated header keeps its name (refused as a duplicate channel unless a mapping renames it)
        # but gets a key of its own, so that the mapping can say which column it means
        key = names[i] if names.count(names[i]) == 1 else f"{names[i]} (column {i + 1})"
        raws.append(
            RawChannel(
                key=key,
                name=name,
                unit=unit if i != time_index else (unit or "s"),
                quantity="time" if i == time_index else quantity,
                axis=axis,
                sensor=sensor,
                n_samples=None,
                dtype="float64",
                is_time=i == time_index,
            )
        )

    source = _CsvSource(path, file, header, n_fields, extent.n_rows, names)
    time: TimeAxis | None = None
    if time_index is not None and extent.n_rows > 0:
        info = lookup_unit(raws[time_index].unit or "s")
        time = _time_axis(
            path, file, header, extent, names, time_index, info.factor if info is not None else 1.0
        )
    last_fields = (
        split_fields(
            extent.last_line.decode(header.dialect.encoding, "replace").rstrip("\r\n"),
            header.dialect.delimiter,
        )
        if extent.n_rows
        else []
    )
    if extent.n_rows and len(last_fields) < n_fields and not extent.ends_with_newline:
        raise IngestError(
            "truncated_file",
            f"{file}: the last row (line {header.data_first_line + extent.n_rows - 1}) "
            f"has {len(last_fields)} of {n_fields} fields and no line end: the file looks cut off; upload"
            " the complete file",
            file=file,
        )

    metadata: dict[str, MetadataValue] = dict(header.comments)
    metadata["csv.delimiter"] = {"\t": "tab", None: "whitespace"}.get(
        header.dialect.delimiter, header.dialect.delimiter or ""
    )
    metadata["csv.decimal"] = header.dialect.decimal
    metadata["csv.encoding"] = header.dialect.encoding
    metadata["value_parsing"] = "decimal text parsed to float64"
    start_time = _comment_start_time(header.comments, metadata)
    return RawLayout(
        file=file,
        format="csv",
        raw_channels=tuple(raws),
        source=source,
        n_samples=extent.n_rows,
        fs_hz=header.fs_hz,
        fs_origin="a comment line in the file" if header.fs_hz else "",
        t0_s=None,
        time=time,
        metadata=metadata,
        position_hint=source.line_of,
        start_time=start_time,
        time_axis_of=lambda index, factor: _time_axis(path, file, header, extent, names, index, factor),
    )


def _time_axis(
    path: str | os.PathLike[str],
    file: str,
    header: Header,
    extent: _Extent,
    names: Sequence[str],
    index: int,
    factor: float,
) -> TimeAxis:
    """The time axis of column ``index`` (raw values × ``factor`` = seconds): its first and last rows, and
    the resolution of the printed values (:func:`_time_resolution`)."""
    dialect = header.dialect

    def value(line: bytes) -> float:
        token = split_fields(line.decode(dialect.encoding, "replace"), dialect.delimiter)[index]
        return float(token.replace(",", ".") if dialect.decimal == "," else token)

    try:
        t_first, t_last = value(extent.first_line), value(extent.last_line)
    except (ValueError, IndexError):
        raise IngestError(
            "non_uniform_time",
            f"{file}: the first or last value of the time column '{names[index]}' is missing or not a number",
            file=file,
        ) from None
    resolution = _time_resolution(path, header, index, len(header.names), file) * factor
    return TimeAxis(
        index=index, first_s=t_first * factor, last_s=t_last * factor, resolution_s=resolution, factor=factor
    )


_START_KEYS = ("start_time", "start_time_utc", "t0_utc", "start", "datetime", "date_time", "recorded")


def _comment_start_time(
    comments: dict[str, MetadataValue], metadata: dict[str, MetadataValue]
) -> datetime | None:
    """The absolute start time from a comment line ``# start_time = 2026-11-02T09:30:15Z`` (ISO 8601; a
    time without a zone is taken as UTC and ``csv.start_time_zone`` says so)."""
    for key in _START_KEYS:
        value = comments.get(f"csv.{key}")
        if isinstance(value, str):
            parsed = parse_iso(value)
            if parsed is not None:
                when, note = parsed
                if note:
                    metadata["csv.start_time_zone"] = note
                return when
    return None


def open(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    mapping: Sequence[ChannelMapping] | Mapping[str, ChannelMapping] | None = None,
    fs_hz: float | None = None,
    t0_s: float | None = None,
    delimiter: str | None = None,
    decimal: str | None = None,
    max_bytes: int | None = None,
    max_data_bytes: int | None = None,
) -> RecordingData:
    """Open a delimited text file (see the module docstring); raises :class:`IngestError`."""
    layout = probe(path, filename=filename, delimiter=delimiter, decimal=decimal, max_bytes=max_bytes)
    return resolve_layout(layout, mapping=mapping, fs_hz=fs_hz, t0_s=t0_s, max_data_bytes=max_data_bytes)


__all__ = ["open", "probe", "token_resolution"]
