"""Absolute start times as the file formats write them → timezone-aware UTC datetimes.

Every reader that finds the absolute time of the first sample fills :attr:`RawLayout.start_time` through
:func:`parse_start_time` (or one of the converters below) and records how it read it in the metadata:

* ISO 8601 text (``2024-03-01T12:00:00Z``, ``2024-03-01 12:00:00.25+01:00``, ``2024-03-01T12:00:00``);
* UFF ID-line dates ``DD-MMM-YY HH:MM:SS`` (``18-Apr-16 13:49:58``; also a 4-digit year), see
  :func:`parse_uff_date`;
* a POSIX time (seconds since 1970-01-01 UTC, 1980–2100; HDF5 attributes);
* a MATLAB ``datenum`` (days since year 0, ``datenum(2024,3,1) = 739312``; MAT files);
* a ``numpy.datetime64`` (npTDMS returns TDMS timestamps as UTC ``datetime64``).

A time without a zone (naive ISO text, UFF dates, ``datenum``) is taken as UTC; the converters return
a note saying so (:data:`NAIVE_NOTE`), which the readers put into the metadata
(``<format>.start_time_zone``). Resolution is one microsecond (Python's :class:`datetime`).
"""

from __future__ import annotations

import math
import re
from datetime import UTC, datetime, timedelta
from typing import Any, Literal

import numpy as np

NAIVE_NOTE = "the file states no time zone; the local time was taken as UTC"

DATENUM_RANGE = (693962.0, 767011.0)
"""MATLAB datenums accepted as absolute times: 1900-01-01 … 2100-01-01."""

POSIX_RANGE = (315532800.0, 4102444800.0)
"""POSIX times accepted: 1980-01-01 … 2100-01-01 (smaller numbers are relative times, not dates)."""

_UFF_DATE = re.compile(
    r"^\s*(\d{1,2})-([A-Za-z]{3})-(\d{2}|\d{4})\s+(\d{1,2}):(\d{2}):(\d{2})(?:\.(\d{1,6}))?\s*$"
)
_MONTHS = {
    m: i + 1
    for i, m in enumerate(
        ["jan", "feb", "mar", "apr", "may", "jun", "jul", "aug", "sep", "oct", "nov", "dec"]
    )
}


def _aware(value: datetime) -> tuple[datetime, str]:
    if value.tzinfo is None:
        return value.replace(tzinfo=UTC), NAIVE_NOTE
    return value.astimezone(UTC), ""


def parse_iso(text: str) -> tuple[datetime, str] | None:
    """ISO 8601 text → (UTC datetime, note); None if it is not ISO 8601 (``Z`` and offsets accepted)."""
    clean = text.strip()
    if not clean or not clean[:4].isdigit():
        return None
    try:
        value = datetime.fromisoformat(clean)
    except ValueError:
        return None
    return _aware(value)


def parse_uff_date(text: str) -> tuple[datetime, str] | None:
    """A UFF ID-line date ``DD-MMM-YY HH:MM:SS`` (2-digit years 00–68 → 20xx, 69–99 → 19xx, as
    ``strptime %y``) or ISO 8601 text → (UTC datetime, note); None if neither."""
    m = _UFF_DATE.match(text)
    if m is None:
        return parse_iso(text)
    day, month_text, year_text, hh, mm, ss, frac = m.groups()
    month = _MONTHS.get(month_text.lower())
    if month is None:
        return None
    year = int(year_text)
    if len(year_text) == 2:
        year += 2000 if year < 69 else 1900
    try:
        value = datetime(year, month, int(day), int(hh), int(mm), int(ss), int((frac or "0").ljust(6, "0")))
    except ValueError:
        return None
    return _aware(value)


def from_posix(seconds: float) -> datetime | None:
    """POSIX seconds → UTC datetime; None outside :data:`POSIX_RANGE` or not finite."""
    if not (math.isfinite(seconds) and POSIX_RANGE[0] <= seconds <= POSIX_RANGE[1]):
        return None
    return datetime(1970, 1, 1, tzinfo=UTC) + timedelta(seconds=seconds)


def from_datenum(days: float) -> datetime | None:
    """MATLAB datenum → UTC datetime (the datenum's local time taken as UTC); None outside
    :data:`DATENUM_RANGE` or not finite."""
    if not (math.isfinite(days) and DATENUM_RANGE[0] <= days <= DATENUM_RANGE[1]):
        return None
    whole = math.floor(days)
    value = datetime.fromordinal(int(whole) - 366) + timedelta(days=days - whole)
    return value.replace(tzinfo=UTC)


def from_datetime64(value: Any) -> datetime | None:
    """A ``numpy.datetime64`` (UTC, as npTDMS returns TDMS timestamps) → UTC datetime (µs)."""
    arr = np.asarray(value)
    if arr.dtype.kind != "M" or np.isnat(arr):
        return None
    micro = int(arr.astype("datetime64[us]").astype(np.int64))
    return datetime(1970, 1, 1, tzinfo=UTC) + timedelta(microseconds=micro)


def parse_start_time(value: Any, *, numbers: Literal["posix", "datenum"]) -> tuple[datetime, str] | None:
    """A start time as stored in a file → (UTC datetime, note), or None if ``value`` is not one.

    Text is ISO 8601; bytes are decoded as UTF-8; a number is a POSIX time or a MATLAB datenum as
    ``numbers`` says; a ``datetime`` is taken as it is (naive = UTC); a ``datetime64`` is UTC.
    """
    if isinstance(value, bytes | np.bytes_):
        value = bytes(value).decode("utf-8", "replace")
    if isinstance(value, np.ndarray):
        if value.size != 1:
            return None
        value = value.ravel()[0]
    if isinstance(value, str | np.str_):
        return parse_iso(str(value))
    if isinstance(value, datetime):
        return _aware(value)
    if isinstance(value, np.datetime64):
        converted = from_datetime64(value)
        return (converted, "") if converted is not None else None
    if isinstance(value, bool | np.bool_):
        return None
    if isinstance(value, int | float | np.integer | np.floating):
        number = float(value)
        if numbers == "posix":
            converted = from_posix(number)
            return (converted, "") if converted is not None else None
        converted = from_datenum(number)
        return (converted, NAIVE_NOTE) if converted is not None else None
    return None
