"""Units of the ingest layer: unit text as found in files → (quantity, SI unit, factor to SI).

Data are converted to SI on ingest (ARCHITECTURE.md convention 3): ``value_si = value · factor``.
The parsing and the conversion factors come from **pint** (its default registry, built once, lazily, on
the first lookup: ``import dmhub.ingest`` does not pay for it). What this module adds is the lab's
spellings and a vetted set of units:

1. *Normalisation*: surrounding ``[...]``/``(...)``, ``µ``/``μ``/``u``, ``²``/``^2``/``**2``/a trailing
   ``2`` (``m/s2``), separators ``·``, ``*``, ``.``, ``-`` or a space between factors (``N.m``,
   ``in-lb``), ``Nm``/``mNm``/``Nmm`` (pint would read ``Nm`` as a "number metre").
2. *Lab aliases* (:data:`ALIASES`), decided for micro-vibration data:

   * ``g``, ``gn``, ``g0``, ``G`` are the standard acceleration of gravity 9.80665 m/s² (pint reads
     ``g`` as a gram and ``G`` as a gauss; neither mass nor magnetic flux density is ever a channel
     here); ``mg``/``µg`` are milli-/micro-g.
   * ``lb``/``lbs`` are pound-force and ``oz`` ounce-force (``in-lb`` is a torque), ``mil`` is a
     thousandth of an inch (pint: an angular mil), ``ips`` is in/s.
   * ``rpm``/``RPM``/``r/min``/``rev/min``/``U/min``/``1/min``/``min^-1`` are revolutions per minute;
     ``rps``/``rev/s`` revolutions per second.
   * ``Volts``, ``Newtons``: spelled-out words match in any letter case; symbols keep their case
     (``mN`` is a millinewton, ``MN`` a meganewton and refused, ``nm`` a nanometre, ``Nm`` a newton
     metre); ``RPM``, ``HZ``, ``KHZ``, ``MV``-style shouting is folded only where it is unambiguous
     (``RPM``, ``HZ``, ``KHZ``, ``DEG``, ``RAD``, ``LBF``).
   * a bare ``C`` is refused as ambiguous (coulomb or degree Celsius); charge is written ``pC``/``nC``.
3. *Vetted units*: a parsed unit is accepted only when every factor is one of :data:`_BASE_UNITS`, with
   an SI prefix from pico to kilo on SI units only (no furlongs, attoseconds for ``asec``, megapascals).
4. *Quantity* from pint's dimensionality (plus whether an angle is involved, pint's radian being
   dimensionless): force N, torque N m (an energy unit such as J is refused), acceleration m/s²
   (rad/s² for angular), displacement m, velocity m/s, voltage V, speed rad/s, angle rad, other
   (charge C, pressure Pa, current A, counts 1), time s (time columns only).

Two quantities are recognised but are not channel quantities (:data:`CHANNEL_QUANTITIES`):

* ``frequency`` (Hz, kHz, 1/s): a rotation *speed* given in Hz is revolutions per second. A channel
  whose quantity is speed (from the mapping, or a name containing ``speed``/``rpm``) with a frequency
  unit is stored as ``2π · value`` rad/s (:func:`as_quantity`); any other channel in Hz is refused
  (a frequency is not a time series the hub stores), with that advice.
* ``temperature`` (°C, degC, deg C, K, °F): affine units (an offset, not just a factor). Temperature
  channels are **not stored**: the ingest refuses them and tells the user to skip the channel.

A sensitivity (``pC/N``, ``mV/g``) or a spectral unit (``g²/Hz``, ``N/Hz``) is not a channel unit:
:func:`explain_unknown` says so instead of suggesting look-alike spellings.
"""

from __future__ import annotations

import difflib
import math
import re
import threading
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any, Literal, get_args

if TYPE_CHECKING:  # pint is imported lazily (import time)
    import pint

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
    "frequency",
    "temperature",
    "other",
]
"""Physical quantity of a unit. ``time`` is used only for time columns; ``frequency`` and
``temperature`` are recognised so that the refusal can say what to do, but are never stored."""

CHANNEL_QUANTITIES: tuple[str, ...] = tuple(
    q for q in get_args(Quantity) if q not in ("time", "frequency", "temperature")
)

STANDARD_GRAVITY_M_S2 = 9.80665
LBF_N = 4.4482216152605  # pound-force, exact by definition (0.45359237 kg · 9.80665 m/s²)
INCH_M = 0.0254
FOOT_M = 0.3048


@dataclass(frozen=True)
class UnitInfo:
    """A recognised unit.

    Attributes
    ----------
    symbol : canonical spelling of the unit (``"N m"``, ``"m/s^2"``, ``"mN m"`` …).
    quantity : physical quantity measured in this unit.
    si_unit : SI unit the data are converted to.
    factor : multiply a value in ``symbol`` by this to get ``si_unit``.
    offset : added after the factor (temperatures only: °C → K is ``+273.15``); 0 for every unit
        that can be stored.
    """

    symbol: str
    quantity: Quantity
    si_unit: str
    factor: float
    offset: float = 0.0


# ----------------------------------------------------------------------------------------------------
# the lab's spellings

ALIASES: dict[str, str] = {
    # acceleration of gravity (pint: g = gram, G = gauss)
    "g": "standard_gravity",
    "G": "standard_gravity",
    "gn": "standard_gravity",
    "g0": "standard_gravity",
    "g_n": "standard_gravity",
    "mg": "1e-3 * standard_gravity",
    "mgn": "1e-3 * standard_gravity",
    "milli-g": "1e-3 * standard_gravity",
    "ug": "1e-6 * standard_gravity",
    "micro-g": "1e-6 * standard_gravity",
    # force / torque in US units (pint: lb = pound mass)
    "lb": "force_pound",
    "lbs": "force_pound",
    "oz": "force_ounce",
    # displacement / velocity
    "mil": "thou",
    "mils": "thou",
    "microns": "micron",
    "ips": "inch / second",
    # rotation
    "rpm": "revolutions_per_minute",
    "RPM": "revolutions_per_minute",
    "Rpm": "revolutions_per_minute",
    "r/min": "revolutions_per_minute",
    "rev/min": "revolutions_per_minute",
    "U/min": "revolutions_per_minute",
    "1/min": "revolutions_per_minute",
    "min^-1": "revolutions_per_minute",
    "rps": "revolutions_per_second",
    "r/s": "revolutions_per_second",
    "rev/s": "revolutions_per_second",
    "rev": "turn",
    "asec": "arcsecond",
    "°": "degree",
    # temperature (refused downstream, but recognised: "deg C" is not degree·coulomb)
    "deg C": "degree_Celsius",
    "° C": "degree_Celsius",
    "degrees C": "degree_Celsius",
    "deg F": "degree_Fahrenheit",
    "° F": "degree_Fahrenheit",
    "°K": "kelvin",
    "deg_C": "degree_Celsius",
    # counts
    "counts": "count",
    "-": "dimensionless",
}
"""Lab spelling (after normalisation) → pint expression. Matched on the whole unit text, then on each
factor of a product or quotient (``lb in`` → ``force_pound * inch``)."""

_FOLDED_ALIASES = {"rpm": "revolutions_per_minute", "hz": "hertz", "khz": "kilohertz", "deg": "degree",
                   "rad": "radian", "lbf": "force_pound", "rps": "revolutions_per_second",
                   "degc": "degree_Celsius", "°c": "degree_Celsius", "degf": "degree_Fahrenheit"}  # fmt: skip
"""Symbols matched in any letter case (``RPM``, ``HZ``, ``Deg``): no other unit is spelled alike."""

_AMBIGUOUS = {
    "C": "'C' is a coulomb in SI but is often written for degrees Celsius; write 'pC' or 'nC' for a charge"
    " (temperature channels are not stored: skip the channel)",
}

_SI_PREFIXES = {"", "pico", "nano", "micro", "milli", "centi", "kilo"}
_BASE_UNITS: dict[str, bool] = {
    # name: SI prefixes allowed
    "newton": True,
    "meter": True,
    "second": True,
    "volt": True,
    "radian": True,
    "hertz": True,
    "coulomb": True,
    "pascal": True,
    "ampere": True,
    "force_pound": False,
    "force_ounce": False,
    "force_kilogram": False,
    "inch": False,
    "foot": False,
    "thou": False,
    "micron": False,
    "standard_gravity": False,
    "minute": False,
    "hour": False,
    "degree": False,
    "arcminute": False,
    "arcsecond": False,
    "turn": False,
    "revolutions_per_minute": False,
    "revolutions_per_second": False,
    "count": False,
    "degree_Celsius": False,
    "degree_Fahrenheit": False,
    "kelvin": False,
}
"""pint unit names a channel may be measured in; the flag says whether SI prefixes are allowed."""

_ENERGY_UNITS = {"joule", "erg", "calorie", "electron_volt", "watt_hour", "british_thermal_unit"}

# (dimensionality, radian exponent) → (quantity, SI unit as shown, SI unit for pint)
_CLASSES: dict[tuple[frozenset[tuple[str, float]], float], tuple[Quantity, str, str]] = {}


def _cls(dims: dict[str, int], rad: int, quantity: Quantity, si: str, pint_si: str) -> None:
    _CLASSES[(frozenset((k, float(v)) for k, v in dims.items()), float(rad))] = (quantity, si, pint_si)


_cls({"[mass]": 1, "[length]": 1, "[time]": -2}, 0, "force", "N", "newton")
_cls({"[mass]": 1, "[length]": 2, "[time]": -2}, 0, "torque", "N m", "newton * meter")
_cls({"[length]": 1, "[time]": -2}, 0, "acceleration", "m/s^2", "meter / second ** 2")
_cls({"[time]": -2}, 1, "acceleration", "rad/s^2", "radian / second ** 2")
_cls({"[length]": 1}, 0, "displacement", "m", "meter")
_cls({"[length]": 1, "[time]": -1}, 0, "velocity", "m/s", "meter / second")
_cls({"[mass]": 1, "[length]": 2, "[time]": -3, "[current]": -1}, 0, "voltage", "V", "volt")
_cls({"[time]": -1}, 1, "speed", "rad/s", "radian / second")
_cls({"[time]": -1}, 0, "frequency", "Hz", "hertz")
_cls({}, 1, "angle", "rad", "radian")
_cls({}, 0, "other", "1", "dimensionless")
_cls({"[current]": 1, "[time]": 1}, 0, "other", "C", "coulomb")
_cls({"[mass]": 1, "[length]": -1, "[time]": -2}, 0, "other", "Pa", "pascal")
_cls({"[current]": 1}, 0, "other", "A", "ampere")
_cls({"[time]": 1}, 0, "time", "s", "second")
_cls({"[temperature]": 1}, 0, "temperature", "K", "kelvin")

_EXAMPLES: dict[str, tuple[str, ...]] = {
    "force": ("N", "mN", "kN", "lbf"),
    "torque": ("N m", "mN m", "N mm", "lbf in"),
    "acceleration": ("m/s^2", "g", "mg", "rad/s^2"),
    "displacement": ("m", "mm", "um", "nm", "in"),
    "velocity": ("m/s", "mm/s", "in/s"),
    "voltage": ("V", "mV", "uV"),
    "speed": ("rad/s", "rpm", "deg/s"),
    "tach_pulse": ("V", "mV"),
    "angle": ("rad", "mrad", "urad", "deg", "arcsec"),
    "other": ("pC", "Pa", "A", "1"),
    "time": ("s", "ms", "us"),
    "temperature": ("°C", "degC", "K"),
}
"""Common spellings per quantity (suggestions, :func:`units_for`, :func:`known_units`)."""

_lock = threading.Lock()


@lru_cache(maxsize=1)
def _registry() -> pint.UnitRegistry[Any]:
    """pint's default registry, built once (≈0.3 s for the import, 0.25 s for the build)."""
    with _lock:
        import pint

        return pint.UnitRegistry(autoconvert_offset_to_baseunit=False)


# ----------------------------------------------------------------------------------------------------
# normalisation


def normalise_unit_text(text: str) -> str:
    """Canonical spelling used for the lookup (see the module docstring, step 1)."""
    s = text.strip()
    while len(s) >= 2 and ((s[0], s[-1]) in {("[", "]"), ("(", ")"), ("{", "}")}):
        s = s[1:-1].strip()
    s = s.replace("\u00b5", "u").replace("\u03bc", "u")
    s = s.replace("\u00b2", "^2").replace("\u00b3", "^3").replace("**", "^").replace("\u207b\u00b9", "^-1")
    s = s.replace("\u2212", "-").replace("\u00b7", " ").replace("\u22c5", " ").replace("*", " ")
    s = re.sub(r"\s+", " ", s)
    s = re.sub(r"\s*/\s*", "/", s)
    s = re.sub(r"\s*\^\s*", "^", s)
    s = re.sub(r"(?<=[A-Za-z])2$", "^2", s) if re.fullmatch(r"[A-Za-z]+/[A-Za-z]+2", s) else s
    # "N.m", "in-lb": a dot or hyphen between two letters separates factors (not "m s^-2", "1e-3")
    s = re.sub(r"(?<=[A-Za-z])[.\-](?=[A-Za-z])", " ", s)
    return s.strip()


_FACTOR = re.compile(r"^([A-Za-z°_%]+|1)(\^-?\d+)?$")
_COMPACT_TORQUE = re.compile(r"^([pnumk]?)N(m|mm|cm|um)$")


def _pint_expression(text: str, ureg: pint.UnitRegistry[Any]) -> str | None:
    """The normalised text as a pint expression with the lab aliases applied, or None if its shape is
    not a product/quotient of unit symbols."""
    s = normalise_unit_text(text)
    if not s:
        return None
    if s in ALIASES:
        return ALIASES[s]
    if s.lower() in _FOLDED_ALIASES:
        return _FOLDED_ALIASES[s.lower()]
    out: list[str] = []
    # split into factors, keeping the operators: "mN m/s^2" → mN, *, m, /, s^2
    for i, part in enumerate(s.split("/")):
        if i > 0:
            out.append("/")
        factors = part.split(" ")
        if i == 0 and part == "1" and len(s.split("/")) > 1:
            out.append("1")
            continue
        for j, factor in enumerate(factors):
            m = _FACTOR.match(factor)
            if not m:
                return None
            symbol, power = m.group(1), m.group(2) or ""
            compact = _COMPACT_TORQUE.match(symbol)
            if compact:
                name = f"({compact.group(1)}N * {compact.group(2)})"
            elif symbol in ALIASES:
                name = f"({ALIASES[symbol]})"
            elif symbol.lower() in _FOLDED_ALIASES:
                name = _FOLDED_ALIASES[symbol.lower()]
            elif len(symbol) > 3 and symbol.isalpha() and not ureg.parse_unit_name(symbol):
                name = symbol.lower()  # spelled-out words: Volts, Newton, Seconds
            else:
                name = symbol
            if j > 0:
                out.append("*")
            out.append(name + (power.replace("^", "**") if power else ""))
    return " ".join(out)


def _check_vetted(ureg: pint.UnitRegistry[Any], q: Any) -> str | None:
    """None if every factor of ``q``'s unit is a vetted unit, else why not."""
    for key in q.units._units:
        parsed = ureg.parse_unit_name(key)
        if not parsed:
            return f"'{key}' is not a unit used for test data"
        prefix, base, _suffix = parsed[0]
        allows_prefix = _BASE_UNITS.get(base)
        if allows_prefix is None:
            if base in _ENERGY_UNITS:
                return f"'{key}' is an energy, not a torque; write torques as N m"
            return f"'{key}' is not a unit used for micro-vibration test data"
        if prefix and (not allows_prefix or prefix not in _SI_PREFIXES):
            return (
                f"it reads as {key} (prefix {prefix}-), which is not plausible for test data;"
                " check the letter case (m = milli, M = mega, u or µ = micro)"
            )
    return None


@dataclass(frozen=True)
class _Refusal:
    reason: str
    suggest: bool = True
    """False when the reason already says what the text measures (a mass, a sensitivity …)."""


_PER_HZ = re.compile(r"/\s*(?:k?Hz|√Hz|sqrt\(Hz\))|Hz\^-1|Hz\*\*-1", re.IGNORECASE)
_UNREADABLE = _Refusal("it is not a unit spelling the hub reads")


@lru_cache(maxsize=4096)
def _lookup(text: str) -> UnitInfo | _Refusal:
    """The :class:`UnitInfo` for ``text``, or why it is not one."""
    normalised = normalise_unit_text(text)
    if not normalised:
        return _Refusal("the unit is empty", suggest=False)
    if normalised in _AMBIGUOUS:
        return _Refusal(_AMBIGUOUS[normalised], suggest=False)
    if _PER_HZ.search(normalised):
        return _Refusal(
            "it is a spectral density or transfer function unit (per Hz): the file holds spectra, not"
            " time series; upload the time histories",
            suggest=False,
        )
    ureg = _registry()
    expression = _pint_expression(text, ureg)
    if expression is None:
        return _UNREADABLE
    import pint

    try:
        q = ureg.Quantity(expression)
    except (pint.errors.PintError, ValueError, TypeError, AttributeError, SyntaxError, KeyError):
        return _UNREADABLE
    if not isinstance(q, ureg.Quantity):  # a bare number
        return _Refusal("it is a number, not a unit", suggest=False)
    try:
        root = q.to_root_units()
    except pint.errors.PintError:
        return _UNREADABLE
    rad = float(root.units._units.get("radian", 0))
    dims = frozenset((k, float(v)) for k, v in q.dimensionality.items())
    found = _CLASSES.get((dims, rad))
    if found is None:
        return _why_unclassified(dict(q.dimensionality))
    why = _check_vetted(ureg, q)
    if why is not None:
        return _Refusal(why)
    quantity, si_label, pint_si = found
    offset = 0.0
    if quantity == "temperature":
        scale = float(ureg.Quantity(1.0, q.units).to("kelvin").magnitude)
        zero = float(ureg.Quantity(0.0, q.units).to("kelvin").magnitude)
        factor, offset = scale - zero, zero
    else:
        factor = float(q.to(pint_si).magnitude)
    if not (math.isfinite(factor) and factor > 0):
        return _Refusal("it has no positive conversion factor", suggest=False)
    return UnitInfo(symbol=normalised, quantity=quantity, si_unit=si_label, factor=factor, offset=offset)


_SENSOR_OUTPUT = ({"[current]": 1, "[time]": 1}, {"[mass]": 1, "[length]": 2, "[time]": -3, "[current]": -1})
_PHYSICAL_INPUT = ({"[mass]": 1, "[length]": 1, "[time]": -2}, {"[length]": 1, "[time]": -2})


def _why_unclassified(dims: dict[str, Any]) -> _Refusal:
    dims = {k: v for k, v in dims.items() if v}
    if dims == {"[mass]": 1}:
        return _Refusal(
            "it is a mass, which is never a recorded channel (in a lab file 'g' is read as standard"
            " gravity; kg and milligram are refused)",
            suggest=False,
        )
    for out in _SENSOR_OUTPUT:
        for phys in _PHYSICAL_INPUT:
            ratio = {k: out.get(k, 0) - phys.get(k, 0) for k in set(out) | set(phys)}
            if dims == {k: v for k, v in ratio.items() if v}:
                return _Refusal(
                    "it is a sensor sensitivity (output per input, e.g. pC/N or mV/g), not the unit of a"
                    " recorded channel; give the channel's unit (pC, mV, N, g) and convert with the"
                    " sensitivity",
                    suggest=False,
                )
    return _Refusal("it does not measure a quantity the hub stores", suggest=False)


# ----------------------------------------------------------------------------------------------------
# public API


def lookup_unit(text: str) -> UnitInfo | None:
    """The :class:`UnitInfo` for ``text`` or None when the unit is not known (see :func:`explain_unknown`).

    >>> lookup_unit("N·m").symbol, lookup_unit("N·m").quantity
    ('N m', 'torque')
    >>> lookup_unit("[mV]").factor
    0.001
    """
    if not text or not text.strip():
        return None
    found = _lookup(text.strip())
    return found if isinstance(found, UnitInfo) else None


def explain_unknown(text: str, *, quantity: str | None = None) -> str:
    """Why ``text`` is not a usable unit, with the closest spellings of ``quantity`` (the channel's
    quantity if known, e.g. from its name) or of every quantity. For error messages."""
    found = _lookup(text.strip()) if text.strip() else _Refusal("the unit is empty", suggest=False)
    if isinstance(found, UnitInfo):
        return f"it measures {found.quantity}"
    near = suggest_units(text, quantity=quantity) if found.suggest else []
    hint = f"; did you mean {', '.join(repr(u) for u in near)}?" if near else ""
    return found.reason + hint


def as_quantity(info: UnitInfo, quantity: str | None) -> UnitInfo:
    """``info`` as a unit of ``quantity``: a frequency unit (Hz, kHz, 1/s) on a speed channel is
    revolutions per that time, ``2π · factor`` rad/s; everything else is returned unchanged (the quantity
    check is the caller's)."""
    if quantity == "speed" and info.quantity == "frequency":
        return UnitInfo(info.symbol, "speed", "rad/s", 2.0 * math.pi * info.factor)
    return info


def not_stored_reason(info: UnitInfo, unit_text: str) -> str | None:
    """For a unit of a quantity that is never stored (frequency, temperature): what to do."""
    if info.quantity == "temperature":
        return (
            f"its unit {unit_text!r} is a temperature; temperature channels are not stored (the hub keeps "
            "micro-vibration channels): skip the channel in the mapping"
        )
    if info.quantity == "frequency":
        return (
            f"its unit {unit_text!r} is a frequency; if the channel is a rotation speed, name it 'speed'"
            " or 'rpm' or map it with quantity speed (a speed in Hz is read as revolutions per second,"
            " ×2π rad/s), else skip it"
        )
    return None


def known_units() -> tuple[str, ...]:
    """Common spellings of every quantity (for forms and messages)."""
    out: list[str] = []
    for spellings in _EXAMPLES.values():
        out.extend(s for s in spellings if s not in out)
    return tuple(out)


def units_for(quantity: str) -> tuple[str, ...]:
    """Common spellings of the units of one quantity."""
    return _EXAMPLES.get(quantity, ())


def suggest_units(text: str, *, n: int = 3, quantity: str | None = None) -> list[str]:
    """Common spellings close to ``text`` (for error messages): of ``quantity`` when it is known, else of
    every quantity; compared without regard to letter case."""
    candidates = list(units_for(quantity)) if quantity in _EXAMPLES else list(known_units())
    if quantity in _EXAMPLES:
        candidates += [a for a, target in ALIASES.items() if _target_quantity(target) == quantity]
    folded = {c.lower(): c for c in reversed(candidates)}
    key = normalise_unit_text(text).lower()
    matches = difflib.get_close_matches(key, list(folded), n=n, cutoff=0.5)
    if not matches and quantity in _EXAMPLES:
        return list(units_for(quantity)[:n])
    return [folded[m] for m in matches]


def _target_quantity(expression: str) -> str | None:
    for quantity, spellings in _EXAMPLES.items():
        if expression in spellings:
            return quantity
    return {
        "standard_gravity": "acceleration",
        "force_pound": "force",
        "force_ounce": "force",
        "revolutions_per_minute": "speed",
        "revolutions_per_second": "speed",
        "thou": "displacement",
        "micron": "displacement",
    }.get(expression)


# ----------------------------------------------------------------------------------------------------
# header cells: name and unit


_BRACKETED = re.compile(r"^(.*?)\s*[\[(]([^\[\]()]*(?:\([^\[\]()]*\)[^\[\]()]*)?)[\])]\s*$")
_IN_UNIT = re.compile(r"^(.+?)\s+in\s+(\S.*)$")
_SLASH_UNIT = re.compile(r"^(.+?)\s*/\s*(\S.*)$")
_UNDERSCORE_UNIT = re.compile(r"^(.+)_([^_]+)$")
_SHORT_OK = {"N", "V", "g", "s", "m"}


def split_name_unit(header: str, *, name_quantity: Any = None) -> tuple[str, str | None]:
    """Split a column header into (name, unit): ``Fx [N]``, ``Fx[N]``, ``Fx (N)``, ``Mz (N.m)``, ``Fx in
    N``, ``Fx/N`` (ISO 80000 quantity/unit), ``Fx_N``, ``Mz_Nm``, ``time_s``, ``t [ms]``.

    A bracketed unit is always taken (even if unknown: the unit check then names it). The ``in``, ``/``
    and ``_`` forms are taken only when the part after them is a unit this module knows, measuring the
    quantity the name suggests (``name_quantity(name)``, e.g. ``Fx`` → force) or, for names that suggest
    none, any channel quantity or time, so that names which legitimately hold ``_`` or ``/`` stay whole:
    ``Fx_1`` (sensor 1), ``acc_x`` (axis x), ``Fx_A`` (sensor A), ``F/T sensor``.
    """
    text = header.strip()
    m = _BRACKETED.match(text)
    if m and m.group(1).strip():
        return m.group(1).strip(), (m.group(2).strip() or None)
    for pattern in (_IN_UNIT, _SLASH_UNIT, _UNDERSCORE_UNIT):
        m = pattern.match(text)
        if not m:
            continue
        name, unit = m.group(1).strip(), m.group(2).strip()
        if name and _fits(name, unit, name_quantity):
            return name, unit
    return text, None


def _fits(name: str, unit: str, name_quantity: Any) -> bool:
    if unit.isdigit() or len(unit) > 24:
        return False
    info = lookup_unit(unit)
    if info is None:
        return False
    suggested = name_quantity(name) if name_quantity is not None else None
    if suggested == "speed":
        return info.quantity in ("speed", "frequency")
    if suggested == "tach_pulse":
        return info.quantity in ("voltage", "other")
    if suggested is not None:
        return info.quantity == suggested
    if len(unit) == 1 and unit not in _SHORT_OK:
        return False  # a single letter is more often a sensor label (Fx_A) than a unit
    if lookup_unit(name) is not None:
        return False  # "m/s": the whole header is a unit, not name/unit
    return info.quantity in CHANNEL_QUANTITIES or info.quantity in ("time", "temperature")
