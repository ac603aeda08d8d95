"""CSV text before the samples: number tokens, encoding (UTF-8, UTF-16, Shift-JIS, Latin-1), the dialect
(delimiter, decimal mark) and the header block — names, units, key/value comment lines with the sample
rate or interval. :mod:`.csv_reader` reads the samples that follow."""

from __future__ import annotations

import builtins
import math
import os
import re
from dataclasses import dataclass

from .base import IngestError, MetadataValue
from .naming import infer_from_name
from .units import split_name_unit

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
_NUMBER = re.compile(r"^[+-]?(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$", re.ASCII)
_STRICT_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", re.ASCII)
_NON_FINITE = re.compile(r"[+-]?(?:nan|inf|infinity)", re.ASCII | re.IGNORECASE)
_MANTISSA_NONZERO = re.compile(r"^[^eE]*[1-9]", re.ASCII)
_UNIT_IN_NAME = re.compile(r"^(.*?)\s*[\[(]([^\[\]()]*)[\])]\s*$")


def parse_number(token: str) -> float:
    """One field as float64, strictly (see the module docstring); raises ValueError with the reason."""
    t = token.strip()
    if _STRICT_NUMBER.fullmatch(t):
        value = float(t)
        if value == 0.0 and _MANTISSA_NONZERO.match(t):
            raise ValueError("underflows to 0 in float64 (smaller than 2.2e-308)")
        if math.isinf(value):
            raise ValueError("overflows float64 (larger than 1.8e308)")
        return value
    if _NON_FINITE.fullmatch(t):
        return float(t)
    raise ValueError("is not a number (plain ASCII digits, an optional sign, '.' and e-notation)")


@dataclass(frozen=True)
class _Dialect:
    delimiter: str | None  # None: runs of whitespace
    decimal: str
    encoding: str
    trailing_delimiter: bool = False  # every row ends with a delimiter (some spreadsheet exports)


def display_name(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


def split_fields(line: str, delimiter: str | None) -> list[str]:
    fields = line.split(delimiter) if delimiter is not None else line.split()
    return [f.strip().strip('"').strip() for f in fields]


def _split_header(line: str, delimiter: str | None) -> list[str]:
    """Like split_fields, but with whitespace delimiters a bracketed unit stays with its name (``Fx [N]``)."""
    fields = split_fields(line, delimiter)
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
    return bool(_STRICT_NUMBER.fullmatch(t) or _NON_FINITE.fullmatch(t))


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


def _looks_shift_jis(raw: bytes) -> str | None:
    """``raw`` as Shift-JIS (cp932) text when it reads as Japanese: strict cp932, at least one double-byte
    character whose lead byte is 0x81–0x9F (kana and level-1 kanji; in Windows-1252 those bytes are
    punctuation that rarely stands before a letter), and no half-width katakana (``°``, ``µ`` and ``²`` of
    a Latin-1 header would read as those). Else None."""
    try:
        text = raw.decode("cp932")
    except UnicodeDecodeError:
        return None
    if any("\uff61" <= ch <= "\uff9f" for ch in text):
        return None
    i, n = 0, len(raw)
    while i < n:
        b = raw[i]
        if 0x81 <= b <= 0x9F or 0xE0 <= b <= 0xFC:
            if b <= 0x9F:
                return text
            i += 2
        else:
            i += 1
    return None


def _decode(raw: bytes) -> tuple[str, str]:
    try:
        return raw.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        pass
    japanese = _looks_shift_jis(raw)
    if japanese is not None:
        return japanese, "cp932"
    for encoding in ("cp1252", "latin-1"):
        try:
            return raw.decode(encoding), encoding
        except UnicodeDecodeError:
            continue
    raise AssertionError("latin-1 decodes every byte string")


@dataclass
class Header:
    dialect: _Dialect
    names: list[str | None]
    units: list[str | None]
    data_offset: int
    data_first_line: int  # 1-based line number of the first data row
    comments: dict[str, MetadataValue]
    fs_hz: float | None
    has_header: bool


def read_header(
    path: str | os.PathLike[str], file: str, delimiter: str | None, decimal: str | None
) -> Header:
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
        return Header(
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
        fields = split_fields(next_lines[0][0], delimiter)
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
        row_unit = (
            units_row[i].strip().strip("[]()").strip() if units_row is not None and i < len(units_row) else ""
        )
        if m:
            name, unit = m.group(1).strip(), m.group(2).strip()
        elif row_unit:
            name, unit = header.strip(), ""
        else:
            split_name, split_unit = split_name_unit(header, name_quantity=lambda n: infer_from_name(n)[0])
            name, unit = split_name, split_unit or ""
        if not unit:
            unit = row_unit
        if not name:
            raise IngestError(
                "bad_header",
                f"{file}: column {i + 1} of the header has no name; name every column",
                file=file,
            )
        names.append(name)
        units.append(unit or None)
    return Header(
        _Dialect(delimiter, decimal, encoding, trailing),
        names,
        units,
        data_offset,
        data_first_line,
        comments,
        fs_hz,
        True,
    )
