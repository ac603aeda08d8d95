"""Unit table of the ingest layer: unit text as found in files → (quantity, SI unit, factor to SI).

Data are converted to SI on ingest (ARCHITECTURE.md convention 3): ``value_si = value · factor``.
Speeds are stored in rad/s, so ``rpm`` and ``Hz`` (revolutions per second, as a speed) carry 2π
factors; ``g`` is the standard gravity 9.80665 m/s² (ISO 80000-3).

Unit symbols are case-sensitive (``nm`` is a nanometre, ``Nm`` a newton metre; ``mN`` a millinewton,
``MN`` would be a meganewton); only a short whitelist of unambiguous spellings (``RPM``, ``HZ``, ``MV``
…) is matched without regard to case. Spelling variants are normalised before the lookup: ``µ``
(micro sign or Greek mu) and ``u``, ``²``/``^2``/``**2``, ``·``/``*``/``.``/``-``/space between
factors, a surrounding ``[...]`` or ``(...)``.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass
from typing import Literal

Quantity = Literal[
    "force",
    "torque",
    "acceleration",
    "displacement",
    "velocity",
    "voltage",
    "speed",
    "tach_pulse",
    "angle",
    "time",
    "other",
]
"""Physical quantity of a channel. ``time`` is used only for time columns, never for a stored channel."""

CHANNEL_QUANTITIES: tuple[str, ...] = (
    "force",
    "torque",
    "acceleration",
    "displacement",
    "velocity",
    "voltage",
    "speed",
    "tach_pulse",
    "angle",
    "other",
)

STANDARD_GRAVITY_M_S2 = 9.80665
LBF_N = 4.4482216152605  # pound-force, exact by definition (0.45359237 kg · 9.80665 m/s²)
INCH_M = 0.0254
FOOT_M = 0.3048


@dataclass(frozen=True)
class UnitInfo:
    """One entry of the unit table.

    Attributes
    ----------
    symbol : canonical spelling of the unit (``"N m"``, ``"m/s^2"`` …).
    quantity : physical quantity measured in this unit.
    si_unit : SI unit the data are converted to.
    factor : multiply a value in ``symbol`` by this to get ``si_unit``.
    """

    symbol: str
    quantity: Quantity
    si_unit: str
    factor: float


_ENTRIES: list[tuple[str, Quantity, str, float, tuple[str, ...]]] = [
    # force
    ("N", "force", "N", 1.0, ("newton", "newtons")),
    ("kN", "force", "N", 1e3, ()),
    ("mN", "force", "N", 1e-3, ()),
    ("uN", "force", "N", 1e-6, ()),
    ("lbf", "force", "N", LBF_N, ("lb", "lbs")),
    ("ozf", "force", "N", LBF_N / 16.0, ()),
    ("kgf", "force", "N", STANDARD_GRAVITY_M_S2, ()),
    # torque
    ("N m", "torque", "N m", 1.0, ("Nm",)),
    ("mN m", "torque", "N m", 1e-3, ("mNm",)),
    ("uN m", "torque", "N m", 1e-6, ("uNm",)),
    ("kN m", "torque", "N m", 1e3, ("kNm",)),
    ("N mm", "torque", "N m", 1e-3, ("Nmm",)),
    ("N cm", "torque", "N m", 1e-2, ("Ncm",)),
    ("lbf in", "torque", "N m", LBF_N * INCH_M, ("in lbf", "lb in", "in lb", "lbfin", "inlb")),
    ("lbf ft", "torque", "N m", LBF_N * FOOT_M, ("ft lbf", "lb ft", "ft lb", "lbfft", "ftlb")),
    ("ozf in", "torque", "N m", LBF_N / 16.0 * INCH_M, ("in ozf", "oz in", "in oz")),
    # acceleration (linear; angular ones in rad/s² are tagged acceleration too, axis rx/ry/rz)
    ("m/s^2", "acceleration", "m/s^2", 1.0, ("m s^-2", "ms^-2", "m/s/s", "m/sec^2")),
    ("mm/s^2", "acceleration", "m/s^2", 1e-3, ("mm s^-2",)),
    ("um/s^2", "acceleration", "m/s^2", 1e-6, ()),
    ("g", "acceleration", "m/s^2", STANDARD_GRAVITY_M_S2, ("gn", "g0", "G")),
    # in vibration data "mg" is a milli-g (a mass never is a recorded channel)
    ("mg", "acceleration", "m/s^2", 1e-3 * STANDARD_GRAVITY_M_S2, ("milli-g", "mgn")),
    ("ug", "acceleration", "m/s^2", 1e-6 * STANDARD_GRAVITY_M_S2, ("micro-g",)),
    ("rad/s^2", "acceleration", "rad/s^2", 1.0, ()),
    # displacement
    ("m", "displacement", "m", 1.0, ("meter", "metre")),
    ("mm", "displacement", "m", 1e-3, ()),
    ("um", "displacement", "m", 1e-6, ("micron", "microns")),
    ("nm", "displacement", "m", 1e-9, ()),
    ("in", "displacement", "m", INCH_M, ("inch",)),
    ("mil", "displacement", "m", INCH_M * 1e-3, ()),
    # velocity
    ("m/s", "velocity", "m/s", 1.0, ("m s^-1",)),
    ("mm/s", "velocity", "m/s", 1e-3, ("mm s^-1",)),
    ("um/s", "velocity", "m/s", 1e-6, ()),
    ("in/s", "velocity", "m/s", INCH_M, ("ips",)),
    # voltage
    ("V", "voltage", "V", 1.0, ("volt", "volts")),
    ("mV", "voltage", "V", 1e-3, ()),
    ("uV", "voltage", "V", 1e-6, ()),
    # rotational speed (SI: rad/s)
    ("rad/s", "speed", "rad/s", 1.0, ("rad s^-1",)),
    ("rpm", "speed", "rad/s", 2.0 * math.pi / 60.0, ("r/min", "rev/min", "1/min", "min^-1")),
    ("Hz", "speed", "rad/s", 2.0 * math.pi, ("rps", "rev/s", "r/s")),
    ("deg/s", "speed", "rad/s", math.pi / 180.0, ()),
    # angle
    ("rad", "angle", "rad", 1.0, ()),
    ("mrad", "angle", "rad", 1e-3, ()),
    ("urad", "angle", "rad", 1e-6, ()),
    ("deg", "angle", "rad", math.pi / 180.0, ("degree", "degrees", "°")),
    ("arcsec", "angle", "rad", math.pi / (180.0 * 3600.0), ("asec",)),
    # other
    ("pC", "other", "C", 1e-12, ()),
    ("C", "other", "C", 1.0, ()),
    ("Pa", "other", "Pa", 1.0, ()),
    ("kPa", "other", "Pa", 1e3, ()),
    ("A", "other", "A", 1.0, ()),
    ("mA", "other", "A", 1e-3, ()),
    ("1", "other", "1", 1.0, ("counts", "count")),
    # time (time columns only)
    ("s", "time", "s", 1.0, ("sec", "second", "seconds")),
    ("ms", "time", "s", 1e-3, ("msec",)),
    ("us", "time", "s", 1e-6, ("usec",)),
    ("min", "time", "s", 60.0, ()),
]

_CASE_INSENSITIVE = {"rpm", "hz", "v", "mv", "deg", "rad", "rps", "lbf", "pc", "kpa", "pa", "newton", "volt"}

_TABLE: dict[str, UnitInfo] = {}
_FOLDED: dict[str, UnitInfo] = {}


def _squash(text: str) -> str:
    """Remove the separators between unit factors so that ``N m``, ``N·m`` and ``N-m`` match."""
    return re.sub(r"[ *·.\-]", "", text)


def normalise_unit_text(text: str) -> str:
    """Canonical spelling used for the lookup (see the module docstring)."""
    s = text.strip()
    while len(s) >= 2 and ((s[0], s[-1]) in {("[", "]"), ("(", ")"), ("{", "}")}):
        s = s[1:-1].strip()
    s = s.replace("\u00b5", "u").replace("\u03bc", "u")
    s = s.replace("\u00b2", "^2").replace("**2", "^2").replace("\u207b\u00b9", "^-1")
    s = s.replace("\u2212", "-")
    s = re.sub(r"(?<=[a-zA-Z])2$", "^2", s) if re.fullmatch(r"[a-zA-Z]+/[a-zA-Z]+2", s) else s
    s = re.sub(r"\s+", " ", s)
    s = re.sub(r"\s*/\s*", "/", s)
    return s


def _key(text: str) -> str:
    # keep "^-1" intact while squashing separators
    s = normalise_unit_text(text).replace("^-", "^~")
    return _squash(s).replace("^~", "^-")


for _symbol, _quantity, _si, _factor, _aliases in _ENTRIES:
    _info = UnitInfo(_symbol, _quantity, _si, _factor)
    for _spelling in (_symbol, *_aliases):
        _TABLE.setdefault(_key(_spelling), _info)
        if _spelling.lower() in _CASE_INSENSITIVE:
            _FOLDED[_key(_spelling).lower()] = _info


def lookup_unit(text: str) -> UnitInfo | None:
    """The table entry for ``text`` or None when the unit is not known.

    >>> lookup_unit("N·m").symbol
    'N m'
    >>> lookup_unit("[mV]").factor
    0.001
    """
    key = _key(text)
    if not key:
        return None
    found = _TABLE.get(key)
    if found is None:
        found = _FOLDED.get(key.lower())
    return found


def known_units() -> tuple[str, ...]:
    """Canonical symbols of every known unit, in table order."""
    return tuple(entry[0] for entry in _ENTRIES)


def suggest_units(text: str, *, n: int = 3) -> list[str]:
    """Known spellings close to ``text`` (for error messages)."""
    candidates = {symbol for symbol, *_ in _ENTRIES}
    return difflib.get_close_matches(normalise_unit_text(text), sorted(candidates), n=n, cutoff=0.5)


def units_for(quantity: str) -> tuple[str, ...]:
    """Canonical symbols of the units of one quantity."""
    return tuple(entry[0] for entry in _ENTRIES if entry[1] == quantity)
