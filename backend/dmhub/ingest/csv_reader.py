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
* Streaming: :func:`open` reads the header and makes one pass over the raw lines without parsing them
  (line count, first and last row → number of samples and sample rate); the samples are parsed block
  by block (``numpy.loadtxt`` on at most ``max_samples`` lines at a time) when the recording is
  iterated, so memory stays at one block whatever the file size.
"""

from __future__ import annotations

import builtins
import os
import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .base import (
    ChannelMapping,
    IngestError,
    MetadataValue,
    RawChannel,
    RawLayout,
    RecordingData,
    TimeAxis,
    infer_from_name,
    looks_like_time,
    resolve_layout,
)
from .safety import check_file
from .units import lookup_unit

HEAD_BYTES = 256 * 1024
MISSING_TOKENS = {"", "na", "n/a", "#n/a", "null", "none", "-", "--"}
_FS_KEYS = {
    "fs",
    "fs_hz",
    "sample_rate",
    "samplerate",
    "sampling_rate",
    "sampling_frequency",
    "sample rate",
    "sampling rate",
    "sample_rate_hz",
    "sampling frequency",
    "rate",
}
_DT_KEYS = {"dt", "dt_s", "sample_interval", "sampling_interval", "time_step", "increment"}
_NUMBER = re.compile(r"^[+-]?(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$")
_UNIT_IN_NAME = re.compile(r"^(.*?)\s*[\[(]([^\[\]()]*)[\])]\s*$")


@dataclass(frozen=True)
class _Dialect:
    delimiter: str | None  # None: runs of whitespace
    decimal: str
    encoding: str
    trailing_delimiter: bool = False  # every row ends with a delimiter (some spreadsheet exports)


def _display(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


def _split(line: str, delimiter: str | None) -> list[str]:
    fields = line.split(delimiter) if delimiter is not None else line.split()
    return [f.strip().strip('"').strip() for f in fields]


def _split_header(line: str, delimiter: str | None) -> list[str]:
    """Like _split, but with whitespace delimiters a bracketed unit stays with its name (``Fx [N]``)."""
    fields = _split(line, delimiter)
    if delimiter is not None:
        return fields
    merged: list[str] = []
    for token in fields:
        if merged and token[:1] in "[(" and token[-1:] in "])":
            merged[-1] = f"{merged[-1]} {token}"
        else:
            merged.append(token)
    return merged


def _is_number(token: str, decimal: str) -> bool:
    t = token.strip()
    if decimal == ",":
        t = t.replace(",", ".")
    if not t:
        return False
    try:
        float(t)
    except ValueError:
        return False
    return True


def token_resolution(token: str, decimal: str = ".") -> float:
    """Value of one unit in the last printed digit of a number (``"0.0125"`` → 1e-4, ``"1.5E-03"`` → 1e-4)."""
    t = token.strip().replace(",", ".") if decimal == "," else token.strip()
    m = _NUMBER.match(t)
    if not m:
        return 0.0
    frac = len(m.group(2) or "")
    exp = int(m.group(3) or 0)
    return float(10.0 ** (exp - frac))


def _parse_value(text: str) -> tuple[float, str] | None:
    """'1000', '1000 Hz', '2.5 kHz', '1e-3 s' → (value, unit)."""
    m = re.match(r"^\s*([+-]?[\d.]+(?:[eE][+-]?\d+)?)\s*([A-Za-z]*)\s*$", text)
    if not m:
        return None
    try:
        return float(m.group(1)), m.group(2)
    except ValueError:
        return None


def _decode(raw: bytes) -> tuple[str, str]:
    for encoding in ("utf-8", "cp1252", "latin-1"):
        try:
            return raw.decode(encoding), encoding
        except UnicodeDecodeError:
            continue
    raise AssertionError("latin-1 decodes every byte string")


@dataclass
class _Header:
    dialect: _Dialect
    names: list[str | None]
    units: list[str | None]
    data_offset: int
    data_first_line: int  # 1-based line number of the first data row
    comments: dict[str, MetadataValue]
    fs_hz: float | None
    has_header: bool


def _read_header(
    path: str | os.PathLike[str], file: str, delimiter: str | None, decimal: str | None
) -> _Header:
    with builtins.open(path, "rb") as fh:
        head = fh.read(HEAD_BYTES)
    if head.startswith((b"\xff\xfe", b"\xfe\xff")):
        raise IngestError(
            "unsupported_format", f"{file}: the text is UTF-16 encoded; save it as UTF-8 CSV", file=file
        )
    if b"\x00" in head:
        raise IngestError(
            "corrupt_file",
            f"{file}: the file contains binary (NUL) bytes and is not a text table;"
            " check that it is the exported CSV",
            file=file,
        )
    offset = 3 if head.startswith(b"\xef\xbb\xbf") else 0
    raw_lines = head[offset:].split(b"\n")
    if len(head) == HEAD_BYTES:
        raw_lines = raw_lines[:-1]  # the last one may be cut by the head limit
    comments: dict[str, MetadataValue] = {}
    fs_hz: float | None = None
    encoding = "utf-8"
    line_no = 0
    pos = offset
    header_text: str | None = None
    header_end = 0
    units_row: list[str] | None = None
    index = 0
    while index < len(raw_lines):
        raw = raw_lines[index]
        line_no += 1
        start = pos
        pos += len(raw) + 1
        index += 1
        text, enc = _decode(raw.rstrip(b"\r"))
        if enc != "utf-8":
            encoding = enc
        stripped = text.strip()
        if not stripped:
            continue
        if stripped.startswith(("#", "%", "//")):
            body = stripped.lstrip("#%/").strip()
            m = re.match(r"^([^=:]+?)\s*[=:]\s*(.*)$", body)
            if m and len(comments) < 100:
                key = m.group(1).strip().lower()
                value = m.group(2).strip()[:200]
                parsed = _parse_value(value)
                if key in _FS_KEYS and parsed:
                    scale = {"": 1.0, "hz": 1.0, "khz": 1e3, "mhz": 1e6}.get(parsed[1].lower())
                    if scale is not None:
                        fs_hz = parsed[0] * scale
                elif key in _DT_KEYS and parsed:
                    scale = {"": 1.0, "s": 1.0, "ms": 1e-3, "us": 1e-6}.get(parsed[1].lower())
                    if scale is not None and parsed[0] > 0:
                        fs_hz = 1.0 / (parsed[0] * scale)
                comments[f"csv.{key}"] = parsed[0] if parsed and not parsed[1] else value
            continue
        header_text = text
        header_line_no = line_no
        header_start = start
        header_end = pos
        break
    if header_text is None:
        raise IngestError(
            "empty_channel",
            f"{file}: the file has no header and no data rows; upload the exported table",
            file=file,
        )

    # dialect
    if delimiter is None:
        for candidate in ("\t", ";", ","):
            if candidate in header_text:
                delimiter = candidate
                break
        else:
            delimiter = None if len(_split_header(header_text, None)) > 1 else ","
    header_fields = _split_header(header_text, delimiter)
    trailing = delimiter is not None and len(header_fields) > 1 and header_fields[-1] == ""
    if trailing:
        header_fields = header_fields[:-1]
    has_header = any(f and not (_is_number(f, ".") or _is_number(f, ",")) for f in header_fields)

    # peek at the next non-blank lines for a unit row and the decimal mark
    next_lines: list[tuple[str, int, int]] = []  # (text, line_no, byte start)
    scan_pos = header_end
    scan_no = header_line_no
    for raw in raw_lines[index : index + 6]:
        scan_no += 1
        text, enc = _decode(raw.rstrip(b"\r"))
        if enc != "utf-8":
            encoding = enc
        if text.strip():
            next_lines.append((text, scan_no, scan_pos))
        scan_pos += len(raw) + 1
    if decimal is None:
        decimal = "."
        if delimiter != "," and next_lines:
            sample_text = " ".join(t for t, _, _ in next_lines)
            if re.search(r"\d,\d", sample_text) and not re.search(r"\d\.\d", sample_text):
                decimal = ","
    if not has_header:
        names: list[str | None] = [None] * len(header_fields)
        units: list[str | None] = [None] * len(header_fields)
        return _Header(
            _Dialect(delimiter, decimal, encoding, trailing),
            names,
            units,
            header_start,
            header_line_no,
            comments,
            fs_hz,
            False,
        )
    data_offset = header_end
    data_first_line = header_line_no + 1
    if next_lines:
        fields = _split(next_lines[0][0], delimiter)
        if any(fields) and not any(_is_number(f, decimal) for f in fields if f.lower() not in MISSING_TOKENS):
            units_row = fields
            data_offset = next_lines[1][2] if len(next_lines) > 1 else scan_pos
            data_first_line = next_lines[1][1] if len(next_lines) > 1 else next_lines[0][1] + 1
        else:
            data_offset = next_lines[0][2]
            data_first_line = next_lines[0][1]
    names = []
    units = []
    for i, header in enumerate(header_fields):
        m = _UNIT_IN_NAME.match(header)
        name, unit = (m.group(1).strip(), m.group(2).strip()) if m else (header.strip(), "")
        if not unit and units_row is not None and i < len(units_row):
            unit = units_row[i].strip().strip("[]()").strip()
        if not name:
            raise IngestError(
                "bad_header",
                f"{file}: column {i + 1} of the header has no name; name every column",
                file=file,
            )
        names.append(name)
        units.append(unit or None)
    return _Header(
        _Dialect(delimiter, decimal, encoding, trailing),
        names,
        units,
        data_offset,
        data_first_line,
        comments,
        fs_hz,
        True,
    )


@dataclass
class _Extent:
    n_rows: int
    first_line: bytes
    last_line: bytes
    ends_with_newline: bool


def _scan(path: str | os.PathLike[str], offset: int, file: str, first_line_no: int) -> _Extent:
    """One pass over the raw lines: count the data rows (blank lines only at the end)."""
    n_rows = 0
    first = b""
    last = b""
    blank_at: int | None = None
    ends_nl = True
    with builtins.open(path, "rb") as fh:
        fh.seek(offset)
        for line in fh:
            ends_nl = line.endswith(b"\n")
            if not line.strip():
                if blank_at is None:
                    blank_at = first_line_no + n_rows
                continue
            if blank_at is not None:
                raise IngestError(
                    "corrupt_file",
                    f"{file}: line {blank_at} is empty but data follow it; remove the"
                    " blank line (or split the file)",
                    file=file,
                )
            if n_rows == 0:
                first = line
            last = line
            n_rows += 1
    return _Extent(n_rows, first, last, ends_nl)


class _CsvSource:
    def __init__(
        self,
        path: str | os.PathLike[str],
        file: str,
        header: _Header,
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

    def _lines(self, start: int, stop: int, max_samples: int) -> Iterator[list[str]]:
        encoding = self.header.dialect.encoding
        chunk: list[str] = []
        with builtins.open(self.path, "rb") as fh:
            fh.seek(self.header.data_offset)
            row = 0
            for raw in fh:
                if row >= stop:
                    break
                if not raw.strip():
                    continue
                if row >= start:
                    chunk.append(raw.decode(encoding, errors="replace"))
                    if len(chunk) == max_samples:
                        yield chunk
                        chunk = []
                row += 1
        if chunk:
            yield chunk

    def iter_raw(
        self, rows: Sequence[int], max_samples: int, start: int, stop: int
    ) -> Iterator[NDArray[Any]]:
        dialect = self.header.dialect
        cols = list(rows)
        empties = _EmptyTracker(len(cols))
        position = start
        for chunk in self._lines(start, stop, max_samples):
            text_lines = [ln.replace(",", ".") for ln in chunk] if dialect.decimal == "," else chunk
            if dialect.trailing_delimiter:
                d = dialect.delimiter or ","
                text_lines = [ln.rstrip("\r\n ").removesuffix(d) for ln in text_lines]
            try:
                block = np.loadtxt(
                    text_lines,
                    delimiter=dialect.delimiter,
                    dtype=np.float64,
                    ndmin=2,
                    comments=None,
                    quotechar='"',
                    encoding=None,
                )
                if block.shape[1] != self.n_fields:
                    raise ValueError("field count")
                data = np.ascontiguousarray(block[:, cols].T)
                empties.full(data.shape[1])
            except ValueError:
                data = self._slow(text_lines, cols, position, empties)
            yield data
            position += data.shape[1]
        empties.raise_if_any(self, [self.names[c] for c in cols])

    def _slow(
        self, lines: Sequence[str], cols: Sequence[int], position: int, empties: _EmptyTracker
    ) -> NDArray[Any]:
        """Line-by-line parse of a block the fast parser refused: finds the exact line and field."""
        n = len(lines)
        out = np.empty((len(cols), n), dtype=np.float64)
        missing = np.zeros((len(cols), n), dtype=bool)
        delimiter = self.header.dialect.delimiter
        for i, line in enumerate(lines):
            fields = _split(line.rstrip("\r\n"), delimiter)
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
                try:
                    out[j, i] = float(token)
                except ValueError:
                    raise IngestError(
                        "bad_number",
                        f"{self.file}: {self.line_of(k)}, column '{self.names[c]}': "
                        f"{token[:40]!r} is not a number; fix the value (decimal mark "
                        f"'{self.header.dialect.decimal}')",
                        file=self.file,
                        channel=self.names[c],
                    ) from None
        empties.update(missing, position)
        return out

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
                    "channels over the same time span",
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
    file = _display(path, filename)
    check_file(path, max_bytes=max_bytes, file=file)
    if delimiter is not None and delimiter not in ("\t", ";", ",", " "):
        raise ValueError(f"delimiter={delimiter!r} must be tab, ';', ',' or ' '")
    if decimal is not None and decimal not in (".", ","):
        raise ValueError(f"decimal={decimal!r} must be '.' or ','")
    header = _read_header(path, file, None if delimiter == " " else delimiter, decimal)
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
        unit = raws[time_index].unit or "s"
        info = lookup_unit(unit)
        factor = info.factor if info is not None else 1.0
        first_tok = _split(
            extent.first_line.decode(header.dialect.encoding, "replace"), header.dialect.delimiter
        )
        last_tok = _split(
            extent.last_line.decode(header.dialect.encoding, "replace"), header.dialect.delimiter
        )
        try:
            t_first = float(
                first_tok[time_index].replace(",", ".")
                if header.dialect.decimal == ","
                else first_tok[time_index]
            )
            t_last = float(
                last_tok[time_index].replace(",", ".")
                if header.dialect.decimal == ","
                else last_tok[time_index]
            )
        except (ValueError, IndexError):
            raise IngestError(
                "non_uniform_time",
                f"{file}: the first or last value of the time column "
                f"'{names[time_index]}' is missing or not a number",
                file=file,
            ) from None
        resolution = (
            max(
                token_resolution(first_tok[time_index], header.dialect.decimal),
                token_resolution(last_tok[time_index], header.dialect.decimal),
            )
            * factor
        )
        time = TimeAxis(
            index=time_index,
            first_s=t_first * factor,
            last_s=t_last * factor,
            resolution_s=resolution,
            factor=factor,
        )
    last_fields = (
        _split(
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
    )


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
