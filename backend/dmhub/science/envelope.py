"""Requirement envelopes: per axis, segments ``c·f^p`` or log-log tables over frequency bands (§7; DOMAIN §7).

An :class:`AxisEnvelope` bounds one stated quantity (:class:`~dmhub.science.representations.SpectralQuantity`:
narrowband RMS per bin with its Δf, line amplitude 0-p or rms, band RMS, or PSD) of one component. It is
made of segments, each either

* a power law ``limit(f) = c·f^p`` (f in Hz, the limit in the quantity's unit, c > 0) over
  ``[f_min, f_max]`` — :class:`PowerLawSegment`; or
* a table ``(f_i, L_i)`` interpolated log-log, i.e. a power law between consecutive points —
  :class:`TableSegment`.

**Boundaries.** Each segment says whether it includes its ends (``include_min`` / ``include_max``). A
frequency within a relative 1e-12 of an end counts as on it (so ``k·Δf`` grids that land on 100 Hz up to
rounding are treated as 100 Hz). Consecutive segments must meet: at a shared end exactly one of them may
own the point — both owning it is an overlap, neither a (one-point) gap — and ``f_max`` of one must not
pass ``f_min`` of the next. ``allow_gaps`` / ``allow_overlaps`` permit them; where segments overlap the
envelope is the smallest of their limits (the most stringent), and in a gap it is undefined.

**Evaluation** on a grid gives NaN outside the defined band (no requirement there, nothing judged).
:meth:`AxisEnvelope.joins` lists the left and right limits at every join and
:meth:`AxisEnvelope.is_continuous` checks them.

Several named lines make a requirement (:class:`EnvelopeLine` in a :class:`Requirement`), e.g. the wheel's
manufacturing target (dotted in fig. 10.1.3.1-2) and the target after the environmental tests (solid).
:func:`type_m_wheel_requirement` is the TYPE-M wheel's specification of table 10.1.1-1:

* torque (Mx, My, Mz): ``4×10⁻⁵·f² N m`` over [10, 100] Hz, ``0.4 N m`` over (100, 200] Hz;
* force (Fx, Fy, Fz): ``2×10⁻⁴·f² N`` over [10, 100] Hz, ``2 N`` over (100, 200] Hz.

The table writes the bands ``[10~100Hz]`` and ``[100<200Hz]``: the first closed, the second open at
100 Hz (and closed at 200 Hz); the two meet continuously at 100 Hz (0.4 N m, 2 N).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any, ClassVar, Final, Literal, TypeAlias, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from dmhub.science.representations import SCHEMA_VERSION, SpectralQuantity
from dmhub.science.validate import check_finite, check_name

FloatArray = NDArray[np.float64]

#: Quantities an envelope can bound.
ENVELOPE_QUANTITY_KINDS: Final[tuple[str, ...]] = ("narrowband_rms", "line_0p", "line_rms", "band_rms", "psd")
#: Relative distance within which a frequency counts as on a segment end.
BOUNDARY_RTOL: Final[float] = 1e-12
#: Default relative jump tolerated by :meth:`AxisEnvelope.is_continuous`.
CONTINUITY_RTOL: Final[float] = 1e-9


def _bool(name: str, value: object) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name}={value!r} must be True or False")
    return bool(value)


def _near(f: FloatArray, edge: float) -> NDArray[np.bool_]:
    return np.asarray(np.abs(f - edge) <= BOUNDARY_RTOL * max(abs(edge), 1e-300), dtype=np.bool_)


def _inside(f: FloatArray, lo: float, hi: float, include_min: bool, include_max: bool) -> NDArray[np.bool_]:
    near_lo, near_hi = _near(f, lo), _near(f, hi)
    lo_ok = ((f > lo) & ~near_lo) | (near_lo & include_min)
    hi_ok = ((f < hi) & ~near_hi) | (near_hi & include_max)
    return np.asarray(lo_ok & hi_ok, dtype=np.bool_)


def _interval(lo: float, hi: float, include_min: bool, include_max: bool) -> str:
    return f"{'[' if include_min else '('}{lo:g}, {hi:g}{']' if include_max else ')'} Hz"


# ------------------------------------------------------------------------------------------------ segments


_Named = TypeVar("_Named")


def _unique_by_name(
    items: tuple[_Named, ...], names: list[str], owner: str, one: str, plural: str
) -> tuple[_Named, ...]:
    """``items`` if there is at least one and their ``names`` are unique (an envelope's lines, a line's axes)."""
    if not items:
        raise ValueError(f"{owner} needs at least one {one}")
    if len(set(names)) != len(names):
        raise ValueError(f"{owner}: {plural} {names} must be unique")
    return items


def _named(items: tuple[_Named, ...], names: tuple[str, ...], name: str, missing: str) -> _Named:
    """The item called ``name``; a ``ValueError`` starting with ``missing`` that lists the names otherwise."""
    for item, item_name in zip(items, names, strict=True):
        if item_name == name:
            return item
    raise ValueError(f"{missing} (it has {', '.join(names)})")


@dataclass(frozen=True)
class PowerLawSegment:
    """``limit(f) = c·f^p`` for f in the band (f in Hz; the limit in the envelope quantity's unit).

    Attributes
    ----------
    c : float
        Coefficient (> 0), in unit / Hz^p (``4e-5`` for 4×10⁻⁵·f² N m).
    p : float
        Exponent (finite; 0 for a constant).
    f_min_hz, f_max_hz : float
        Band ends, ``0 <= f_min < f_max`` (``f_min > 0`` when ``p < 0``).
    include_min, include_max : bool
        Whether the band includes its ends.
    """

    kind: ClassVar[str] = "power_law"

    c: float
    p: float
    f_min_hz: float
    f_max_hz: float
    include_min: bool = True
    include_max: bool = True

    def __post_init__(self) -> None:
        c = check_finite("c", self.c)
        if c <= 0.0:
            raise ValueError(f"c={self.c!r} must be > 0 (a limit c·f^p is positive)")
        p = check_finite("p", self.p)
        lo = check_finite("f_min_hz", self.f_min_hz)
        hi = check_finite("f_max_hz", self.f_max_hz)
        if lo < 0.0 or not lo < hi:
            raise ValueError(f"f_min_hz={lo!r} and f_max_hz={hi!r} must satisfy 0 <= f_min_hz < f_max_hz")
        if lo == 0.0 and p < 0.0:
            raise ValueError(f"p={p!r} < 0 is infinite at f_min_hz=0: start the band above 0 Hz")
        object.__setattr__(self, "c", c)
        object.__setattr__(self, "p", p)
        object.__setattr__(self, "f_min_hz", lo)
        object.__setattr__(self, "f_max_hz", hi)
        object.__setattr__(self, "include_min", _bool("include_min", self.include_min))
        object.__setattr__(self, "include_max", _bool("include_max", self.include_max))

    def limit(self, freq_hz: ArrayLike) -> FloatArray:
        """``c·f^p`` (without regard to the band)."""
        f = np.asarray(freq_hz, dtype=np.float64)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.asarray(self.c * np.power(f, self.p), dtype=np.float64)

    def contains(self, freq_hz: ArrayLike) -> NDArray[np.bool_]:
        return _inside(
            np.asarray(freq_hz, dtype=np.float64),
            self.f_min_hz,
            self.f_max_hz,
            self.include_min,
            self.include_max,
        )

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        """End points (a power law is straight on log-log axes); 33 log-spaced points if it starts at 0 Hz."""
        if self.f_min_hz == 0.0:
            f = np.concatenate(([0.0], np.geomspace(self.f_max_hz * 1e-3, self.f_max_hz, 32)))
        else:
            f = np.array([self.f_min_hz, self.f_max_hz])
        return f, self.limit(f)

    def describe(self) -> str:
        law = f"{self.c:g}" if self.p == 0.0 else f"{self.c:g}·f^{self.p:g}"
        return f"{law} over {_interval(self.f_min_hz, self.f_max_hz, self.include_min, self.include_max)}"

    def scaled(self, factor: float) -> PowerLawSegment:
        return replace(self, c=self.c * factor)

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "c": self.c,
            "p": self.p,
            "f_min_hz": self.f_min_hz,
            "f_max_hz": self.f_max_hz,
            "include_min": self.include_min,
            "include_max": self.include_max,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> PowerLawSegment:
        return cls(
            c=data["c"],
            p=data["p"],
            f_min_hz=data["f_min_hz"],
            f_max_hz=data["f_max_hz"],
            include_min=data.get("include_min", True),
            include_max=data.get("include_max", True),
        )


@dataclass(frozen=True)
class TableSegment:
    """A table ``(f_i, L_i)`` interpolated log-log: between points ``L = L_i·(f/f_i)^p_i`` with
    ``p_i = ln(L_{i+1}/L_i) / ln(f_{i+1}/f_i)``. At least two points, ``0 < f_1 < … < f_n``, ``L_i > 0``;
    the band is ``[f_1, f_n]`` with the stated end inclusion."""

    kind: ClassVar[str] = "table"

    freq_hz: tuple[float, ...]
    limit_values: tuple[float, ...]
    include_min: bool = True
    include_max: bool = True

    def __post_init__(self) -> None:
        f = np.asarray(self.freq_hz, dtype=np.float64)
        v = np.asarray(self.limit_values, dtype=np.float64)
        if f.ndim != 1 or f.size < 2 or f.shape != v.shape:
            raise ValueError(
                f"a table needs at least two (freq_hz, limit_values) pairs of equal length, got {f.size} and {v.size}"
            )
        if not (np.all(np.isfinite(f)) and np.all(np.isfinite(v))):
            raise ValueError("table frequencies and limits must be finite")
        if np.any(f <= 0.0) or np.any(np.diff(f) <= 0.0):
            raise ValueError("table freq_hz must be > 0 and strictly increasing (log-log interpolation)")
        if np.any(v <= 0.0):
            raise ValueError("table limit_values must be > 0 (log-log interpolation)")
        object.__setattr__(self, "freq_hz", tuple(float(x) for x in f))
        object.__setattr__(self, "limit_values", tuple(float(x) for x in v))
        object.__setattr__(self, "include_min", _bool("include_min", self.include_min))
        object.__setattr__(self, "include_max", _bool("include_max", self.include_max))

    @property
    def f_min_hz(self) -> float:
        return self.freq_hz[0]

    @property
    def f_max_hz(self) -> float:
        return self.freq_hz[-1]

    def limit(self, freq_hz: ArrayLike) -> FloatArray:
        """Log-log interpolation (clamped to the end values outside the table)."""
        f = np.asarray(freq_hz, dtype=np.float64)
        log_f = np.log(np.maximum(f, 1e-300))
        out = np.exp(np.interp(log_f, np.log(self.freq_hz), np.log(self.limit_values)))
        return np.asarray(out, dtype=np.float64)

    def contains(self, freq_hz: ArrayLike) -> NDArray[np.bool_]:
        return _inside(
            np.asarray(freq_hz, dtype=np.float64),
            self.f_min_hz,
            self.f_max_hz,
            self.include_min,
            self.include_max,
        )

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        return np.array(self.freq_hz), np.array(self.limit_values)

    def describe(self) -> str:
        interval = _interval(self.f_min_hz, self.f_max_hz, self.include_min, self.include_max)
        return f"table of {len(self.freq_hz)} points (log-log) over {interval}"

    def scaled(self, factor: float) -> TableSegment:
        return replace(self, limit_values=tuple(v * factor for v in self.limit_values))

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "freq_hz": list(self.freq_hz),
            "limit_values": list(self.limit_values),
            "include_min": self.include_min,
            "include_max": self.include_max,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> TableSegment:
        return cls(
            freq_hz=tuple(data["freq_hz"]),
            limit_values=tuple(data["limit_values"]),
            include_min=data.get("include_min", True),
            include_max=data.get("include_max", True),
        )


Segment: TypeAlias = PowerLawSegment | TableSegment


def _segment_from_dict(data: Mapping[str, Any]) -> Segment:
    kind = data.get("kind")
    if kind == PowerLawSegment.kind:
        return PowerLawSegment.from_dict(data)
    if kind == TableSegment.kind:
        return TableSegment.from_dict(data)
    raise ValueError(f"segment kind={kind!r} is not 'power_law' or 'table'")


# --------------------------------------------------------------------------------------------------- axes


@dataclass(frozen=True)
class EnvelopeJoin:
    """Where segment ``left`` ends and segment ``right`` starts.

    ``left_limit`` / ``right_limit`` are the two segments' limits at the join frequency (for a gap: at
    their own ends); ``relative_jump = |right − left| / max(left, right)``; ``owner`` says which segment
    includes the point (``"left"``, ``"right"``, ``"both"`` (an allowed overlap), ``"none"`` (a gap)).
    """

    left: int
    right: int
    freq_hz: float
    gap_hz: float
    left_limit: float
    right_limit: float
    relative_jump: float
    owner: Literal["left", "right", "both", "none"]


@dataclass(frozen=True)
class AxisEnvelope:
    """The envelope of one axis: segments over frequency bounding ``quantity``.

    Attributes
    ----------
    axis : str
        Component (``"Fx"`` … ``"Mz"``).
    quantity : SpectralQuantity
        Bounded quantity and its unit (kind in :data:`ENVELOPE_QUANTITY_KINDS`; a narrowband RMS carries
        its Δf). ``amplitude_0p`` (a continuous amplitude series) is not a requirement quantity.
    segments : tuple[PowerLawSegment | TableSegment, ...]
        Sorted by ``f_min_hz`` on construction.
    allow_gaps, allow_overlaps : bool
        Permit undefined stretches / overlapping segments (the smallest limit applies in an overlap).
    """

    axis: str
    quantity: SpectralQuantity
    segments: tuple[Segment, ...]
    allow_gaps: bool = False
    allow_overlaps: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.axis, str) or not self.axis.strip():
            raise ValueError(f"axis={self.axis!r} must be a non-empty string")
        if not isinstance(self.quantity, SpectralQuantity):
            raise ValueError(f"quantity={self.quantity!r} must be a SpectralQuantity")
        if self.quantity.kind not in ENVELOPE_QUANTITY_KINDS:
            raise ValueError(
                f"an envelope bounds one of {', '.join(ENVELOPE_QUANTITY_KINDS)}, not {self.quantity.kind}"
            )
        segments = tuple(self.segments)
        if not segments:
            raise ValueError(f"axis {self.axis!r}: an envelope needs at least one segment")
        for s in segments:
            if not isinstance(s, (PowerLawSegment, TableSegment)):
                raise ValueError(f"axis {self.axis!r}: {s!r} is not a PowerLawSegment or TableSegment")
        segments = tuple(sorted(segments, key=lambda s: (s.f_min_hz, s.f_max_hz)))
        object.__setattr__(self, "segments", segments)
        object.__setattr__(self, "allow_gaps", _bool("allow_gaps", self.allow_gaps))
        object.__setattr__(self, "allow_overlaps", _bool("allow_overlaps", self.allow_overlaps))
        for join in self.joins():
            a, b = segments[join.left], segments[join.right]
            where = f"axis {self.axis!r}: {a.describe()} and {b.describe()}"
            if join.gap_hz < 0.0 and not self.allow_overlaps:
                raise ValueError(f"{where} overlap by {-join.gap_hz:g} Hz (allow_overlaps=True permits it)")
            if join.gap_hz > 0.0 and not self.allow_gaps:
                raise ValueError(f"{where} leave a gap of {join.gap_hz:g} Hz (allow_gaps=True permits it)")
            if join.gap_hz == 0.0 and join.owner == "both" and not self.allow_overlaps:
                raise ValueError(
                    f"{where} both include {join.freq_hz:g} Hz: make one end open (allow_overlaps=True permits it)"
                )
            if join.gap_hz == 0.0 and join.owner == "none" and not self.allow_gaps:
                raise ValueError(
                    f"{where} both exclude {join.freq_hz:g} Hz: make one end closed (allow_gaps=True permits it)"
                )

    @property
    def f_min_hz(self) -> float:
        return min(s.f_min_hz for s in self.segments)

    @property
    def f_max_hz(self) -> float:
        return max(s.f_max_hz for s in self.segments)

    @property
    def unit(self) -> str:
        return self.quantity.unit

    def joins(self) -> tuple[EnvelopeJoin, ...]:
        """Each pair of consecutive segments: where they meet, the limits there and who owns the point."""
        out: list[EnvelopeJoin] = []
        for i in range(len(self.segments) - 1):
            a, b = self.segments[i], self.segments[i + 1]
            gap = b.f_min_hz - a.f_max_hz
            if abs(gap) <= BOUNDARY_RTOL * max(a.f_max_hz, 1e-300):
                gap = 0.0
            f_join = a.f_max_hz if gap >= 0.0 else b.f_min_hz
            left = float(a.limit(a.f_max_hz if gap >= 0.0 else f_join))
            right = float(b.limit(b.f_min_hz))
            owner: Literal["left", "right", "both", "none"]
            if gap != 0.0:
                owner = "none" if gap > 0.0 else "both"
            elif a.include_max and b.include_min:
                owner = "both"
            elif a.include_max:
                owner = "left"
            elif b.include_min:
                owner = "right"
            else:
                owner = "none"
            jump = abs(right - left) / max(abs(left), abs(right), 1e-300)
            out.append(EnvelopeJoin(i, i + 1, float(f_join), float(gap), left, right, float(jump), owner))
        return tuple(out)

    def is_continuous(self, *, rtol: float = CONTINUITY_RTOL) -> bool:
        """No gap and a relative jump ≤ ``rtol`` at every join."""
        return all(j.gap_hz == 0.0 and j.relative_jump <= rtol for j in self.joins())

    def check_continuous(self, *, rtol: float = CONTINUITY_RTOL) -> None:
        """Raise ``ValueError`` listing every discontinuous join."""
        bad = [j for j in self.joins() if not (j.gap_hz == 0.0 and j.relative_jump <= rtol)]
        if bad:
            text = "; ".join(
                f"{j.freq_hz:g} Hz: {j.left_limit:.6g} → {j.right_limit:.6g} (gap {j.gap_hz:g} Hz)"
                for j in bad
            )
            raise ValueError(f"axis {self.axis!r}: the envelope is discontinuous at {text}")

    def evaluate(self, freq_hz: ArrayLike) -> FloatArray:
        """The limit at each frequency [quantity unit]; NaN outside the defined band (and in gaps)."""
        f = np.asarray(freq_hz, dtype=np.float64)
        out = np.full(f.shape, np.nan, dtype=np.float64)
        for s in self.segments:
            mask = s.contains(f)
            if not np.any(mask):
                continue
            value = s.limit(f)
            out = np.where(mask, np.where(np.isnan(out), value, np.minimum(out, value)), out)
        return out

    def contains(self, freq_hz: ArrayLike) -> NDArray[np.bool_]:
        """Frequencies the envelope is defined at."""
        return np.asarray(np.isfinite(self.evaluate(freq_hz)), dtype=np.bool_)

    def vertices(self) -> tuple[FloatArray, FloatArray]:
        """Points to draw the envelope (segment ends; NaN between segments that do not meet)."""
        fs: list[FloatArray] = []
        vs: list[FloatArray] = []
        joins = self.joins()
        for i, s in enumerate(self.segments):
            f, v = s.vertices()
            fs.append(f)
            vs.append(v)
            if i < len(joins) and joins[i].gap_hz != 0.0:
                fs.append(np.array([np.nan]))
                vs.append(np.array([np.nan]))
        return np.concatenate(fs), np.concatenate(vs)

    def scaled(self, factor: float) -> AxisEnvelope:
        """The same envelope with every limit × ``factor`` (> 0)."""
        k = check_finite("factor", factor)
        if k <= 0.0:
            raise ValueError(f"factor={factor!r} must be > 0")
        return replace(self, segments=tuple(s.scaled(k) for s in self.segments))

    def describe(self) -> str:
        parts = "; ".join(s.describe() for s in self.segments)
        return f"{self.axis}: {self.quantity.describe()} ≤ {parts}"

    def to_dict(self) -> dict[str, Any]:
        return {
            "axis": self.axis,
            "quantity": self.quantity.to_dict(),
            "segments": [s.to_dict() for s in self.segments],
            "allow_gaps": self.allow_gaps,
            "allow_overlaps": self.allow_overlaps,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> AxisEnvelope:
        return cls(
            axis=data["axis"],
            quantity=SpectralQuantity.from_dict(data["quantity"]),
            segments=tuple(_segment_from_dict(s) for s in data["segments"]),
            allow_gaps=data.get("allow_gaps", False),
            allow_overlaps=data.get("allow_overlaps", False),
        )


# ------------------------------------------------------------------------------------- lines, requirement


@dataclass(frozen=True)
class EnvelopeLine:
    """One named line of a requirement (e.g. ``"manufacturing target"``), one envelope per axis."""

    name: str
    axes: tuple[AxisEnvelope, ...]
    description: str = ""

    def __post_init__(self) -> None:
        check_name("name", self.name)
        axes = _unique_by_name(
            tuple(self.axes), [a.axis for a in self.axes], f"line {self.name!r}", "axis envelope", "axes"
        )
        object.__setattr__(self, "axes", axes)

    @property
    def axis_names(self) -> tuple[str, ...]:
        return tuple(a.axis for a in self.axes)

    def axis(self, name: str) -> AxisEnvelope:
        return _named(
            self.axes, self.axis_names, name, f"line {self.name!r} has no envelope for axis {name!r}"
        )

    def scaled(self, factor: float, *, name: str, description: str = "") -> EnvelopeLine:
        """A new line with every limit × ``factor`` (e.g. a tighter manufacturing target)."""
        return EnvelopeLine(
            name=name, axes=tuple(a.scaled(factor) for a in self.axes), description=description
        )

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "description": self.description, "axes": [a.to_dict() for a in self.axes]}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> EnvelopeLine:
        return cls(
            name=data["name"],
            axes=tuple(AxisEnvelope.from_dict(a) for a in data["axes"]),
            description=data.get("description", ""),
        )


@dataclass(frozen=True)
class Requirement:
    """A requirement item (``"disturbance"``, ``"ripple"`` …) with one or more named envelope lines."""

    kind: ClassVar[str] = "requirement"

    name: str
    item: str
    lines: tuple[EnvelopeLine, ...]
    source: str = ""

    def __post_init__(self) -> None:
        check_name("name", self.name)
        check_name("item", self.item)
        lines = _unique_by_name(
            tuple(self.lines),
            [line.name for line in self.lines],
            f"requirement {self.name!r}",
            "envelope line",
            "line names",
        )
        object.__setattr__(self, "lines", lines)

    @property
    def line_names(self) -> tuple[str, ...]:
        return tuple(line.name for line in self.lines)

    def line(self, name: str) -> EnvelopeLine:
        return _named(self.lines, self.line_names, name, f"requirement {self.name!r} has no line {name!r}")

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "version": SCHEMA_VERSION,
            "name": self.name,
            "item": self.item,
            "source": self.source,
            "lines": [line.to_dict() for line in self.lines],
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Requirement:
        if data.get("kind") != cls.kind:
            raise ValueError(f"kind={data.get('kind')!r} in the dict, expected {cls.kind!r}")
        return cls(
            name=data["name"],
            item=data["item"],
            lines=tuple(EnvelopeLine.from_dict(line) for line in data["lines"]),
            source=data.get("source", ""),
        )


# ------------------------------------------------------------------------------------------ the TYPE-M wheel

TYPE_M_FORCE_AXES: Final[tuple[str, ...]] = ("Fx", "Fy", "Fz")
TYPE_M_TORQUE_AXES: Final[tuple[str, ...]] = ("Mx", "My", "Mz")


def _type_m_axis(axis: str, quantity: SpectralQuantity, c: float, plateau: float) -> AxisEnvelope:
    return AxisEnvelope(
        axis=axis,
        quantity=quantity,
        segments=(
            PowerLawSegment(c=c, p=2.0, f_min_hz=10.0, f_max_hz=100.0, include_min=True, include_max=True),
            PowerLawSegment(
                c=plateau, p=0.0, f_min_hz=100.0, f_max_hz=200.0, include_min=False, include_max=True
            ),
        ),
    )


def type_m_wheel_requirement(
    *,
    quantity: Literal["narrowband_rms", "line_0p", "line_rms"] = "narrowband_rms",
    delta_f_hz: float | None = 1.0,
    manufacturing_margin_db: float | None = None,
    axes: Sequence[str] = (*TYPE_M_FORCE_AXES, *TYPE_M_TORQUE_AXES),
) -> Requirement:
    """The TYPE-M reaction wheel's disturbance specification (table 10.1.1-1, §10.1.1).

    Torque ≤ 4×10⁻⁵·f² N m over [10, 100] Hz and ≤ 0.4 N m over (100, 200] Hz; force ≤ 2×10⁻⁴·f² N over
    [10, 100] Hz and ≤ 2 N over (100, 200] Hz.

    Parameters
    ----------
    quantity : {"narrowband_rms", "line_0p", "line_rms"}
        What the numbers bound. The table does not say; the wheel's results are plotted as narrowband
        power [N rms] (fig. 6.3.1.2-2, fig. 10.1.3.1-2), hence the default.
    delta_f_hz : float or None
        Bin width of the narrowband RMS (default 1 Hz, the Kistler-table processing default; the manual
        does not state it). Must be ``None`` for line quantities.
    manufacturing_margin_db : float, optional
        Adds a ``"manufacturing target"`` line this many dB below the specification (the dotted line of
        fig. 10.1.3.1-2, whose values the seed does not give). ≥ 0.
    axes : sequence of str
        Components to include (default all six).

    Returns
    -------
    Requirement
        Item ``"disturbance"`` with the line ``"specification"`` (and the manufacturing target if asked).
    """
    if quantity not in ("narrowband_rms", "line_0p", "line_rms"):
        raise ValueError(f"quantity={quantity!r} must be 'narrowband_rms', 'line_0p' or 'line_rms'")
    if quantity != "narrowband_rms" and delta_f_hz is not None:
        raise ValueError(f"delta_f_hz applies to narrowband_rms only; give delta_f_hz=None for {quantity}")
    chosen = tuple(axes)
    unknown = [a for a in chosen if a not in TYPE_M_FORCE_AXES + TYPE_M_TORQUE_AXES]
    if unknown or not chosen:
        raise ValueError(f"axes={chosen!r}: choose among {TYPE_M_FORCE_AXES + TYPE_M_TORQUE_AXES}")
    envelopes: list[AxisEnvelope] = []
    for axis in chosen:
        if axis in TYPE_M_TORQUE_AXES:
            q = SpectralQuantity(quantity, "N m", delta_f_hz=delta_f_hz)
            envelopes.append(_type_m_axis(axis, q, 4e-5, 0.4))
        else:
            q = SpectralQuantity(quantity, "N", delta_f_hz=delta_f_hz)
            envelopes.append(_type_m_axis(axis, q, 2e-4, 2.0))
    spec = EnvelopeLine(
        name="specification",
        axes=tuple(envelopes),
        description="TYPE-M table 10.1.1-1: torque 4e-5·f² N m [10, 100] Hz, 0.4 N m (100, 200] Hz; "
        "force 2e-4·f² N [10, 100] Hz, 2 N (100, 200] Hz",
    )
    lines = [spec]
    if manufacturing_margin_db is not None:
        margin = check_finite("manufacturing_margin_db", manufacturing_margin_db)
        if margin < 0.0:
            raise ValueError(f"manufacturing_margin_db={margin!r} must be >= 0 (a target below the spec)")
        lines.insert(
            0,
            spec.scaled(
                10.0 ** (-margin / 20.0),
                name="manufacturing target",
                description=f"specification lowered by {margin:g} dB (value chosen by the user, not in the manual)",
            ),
        )
    return Requirement(
        name="TYPE-M reaction wheel disturbance",
        item="disturbance",
        lines=tuple(lines),
        source="JAXA disturbance measurement manual, table 10.1.1-1 (§10.1.1); fig. 10.1.3.1-2",
    )


__all__ = [
    "ENVELOPE_QUANTITY_KINDS",
    "AxisEnvelope",
    "EnvelopeJoin",
    "EnvelopeLine",
    "PowerLawSegment",
    "Requirement",
    "Segment",
    "TableSegment",
    "type_m_wheel_requirement",
]
