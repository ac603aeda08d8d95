"""Channel names and units read as hints: the quantity, axis and sensor a name suggests, and whether a
column is the time axis. Only hints: a unit always decides the quantity (see :mod:`.resolve`)."""

from __future__ import annotations

import re

from .units import lookup_unit

# ----------------------------------------------------------------------------------------------------
# inference from names


_NAME_PATTERNS: tuple[tuple[re.Pattern[str], str | None], ...] = (
    (re.compile(r"^(?:F|force)[ _.\-]?([xyzXYZ])[ _.\-]?(\d*)$"), "force"),
    (re.compile(r"^(?:T|M|torque|moment)[ _.\-]?([xyzXYZ])[ _.\-]?(\d*)$"), "torque"),
    (
        re.compile(r"^(?:A|a|acc|accel|Acc|Accel|acceleration)[ _.\-]?([xyzXYZ])[ _.\-]?(\d*)$"),
        "acceleration",
    ),
    (re.compile(r"^(?:d|disp|D|X)[ _.\-]?([xyzXYZ])[ _.\-]?(\d*)$"), "displacement"),
)
_SENSOR_AXIS = re.compile(r"^(\d+)[ _.\-]?([xyzXYZ])$")
_TRAILING_AXIS = re.compile(r"[ _.\-:]([+]?)([xyzXYZ])$")


def infer_from_name(name: str) -> tuple[str | None, str | None, str | None]:
    """Guess (quantity, axis, sensor) from a channel name: ``Fx`` → force x, ``Mz2`` → torque rz sensor 2,
    ``1x`` → axis x sensor 1, ``tach`` → tach_pulse. Only a hint: a unit always decides the quantity."""
    text = name.strip()
    for pattern, pattern_quantity in _NAME_PATTERNS:
        m = pattern.match(text)
        if m:
            axis = m.group(1).lower()
            if pattern_quantity == "torque":
                axis = "r" + axis
            return pattern_quantity, axis, (m.group(2) or None)
    m = _SENSOR_AXIS.match(text)
    if m:
        return None, m.group(2).lower(), m.group(1)
    lowered = text.lower()
    quantity: str | None = None
    if "tach" in lowered or "pulse" in lowered:
        quantity = "tach_pulse"
    elif "speed" in lowered or "rpm" in lowered:
        quantity = "speed"
    m2 = _TRAILING_AXIS.search(text)
    axis = m2.group(2).lower() if m2 else None
    return quantity, axis, None


_TIME_NAMES = {"t", "time", "zeit", "temps", "timestamp", "time_s", "t_s", "x_time"}


def looks_like_time(name: str | None, unit: str | None) -> bool:
    """A time column: named t/time (any case) with a time unit or none, or any name with unit s/ms/us."""
    info = lookup_unit(unit) if unit else None
    if info is not None and info.quantity == "time":
        return name is None or name.strip().lower() in _TIME_NAMES or "time" in name.strip().lower()
    if unit is None and name is not None:
        return name.strip().lower() in _TIME_NAMES
    return False
