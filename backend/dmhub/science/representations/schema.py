"""The dict layout shared by every representation: its version, the kind check, the variation record
(§6.3.5, table 6.3.5-1) and the speed range of a speed-dependent model.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import MISSING, dataclass, fields
from typing import Any, ClassVar, Final, Self

from dmhub.science.validate import check_non_negative

#: Version of the dict layout written by ``to_dict`` (``"version"`` key).
SCHEMA_VERSION: Final[int] = 1


def speed_in_range(
    speed_rad_s: float | None, speed_min_rad_s: float | None, speed_max_rad_s: float | None, *, model: str
) -> float:
    """The evaluation speed of a speed-dependent model, checked against the model's range of validity."""
    if speed_rad_s is None:
        raise ValueError(f"{model} depends on speed: give speed_rad_s")
    speed = check_non_negative("speed_rad_s", speed_rad_s)
    if speed_min_rad_s is not None and speed < speed_min_rad_s * (1 - 1e-12):
        raise ValueError(f"speed_rad_s={speed:g} is below the model's range ({speed_min_rad_s:g} rad/s)")
    if speed_max_rad_s is not None and speed > speed_max_rad_s * (1 + 1e-12):
        raise ValueError(f"speed_rad_s={speed:g} is above the model's range ({speed_max_rad_s:g} rad/s)")
    return speed


def _check_version(cls_kind: str, data: Mapping[str, Any]) -> None:
    if data.get("kind") != cls_kind:
        raise ValueError(f"kind={data.get('kind')!r} in the dict, expected {cls_kind!r}")
    version = data.get("version", SCHEMA_VERSION)
    if not isinstance(version, int) or isinstance(version, bool) or not 1 <= version <= SCHEMA_VERSION:
        raise ValueError(f"version={version!r} is not supported (this software reads 1 … {SCHEMA_VERSION})")


def _list_or_none(values: tuple[float, ...] | None) -> list[float] | None:
    return None if values is None else list(values)


@dataclass(frozen=True)
class VariationRecord:
    """How a model's values cover the variation across units and runs (§6.3.5, table 6.3.5-1).

    ``method`` is ``"worst-case"`` (max), ``"margin"`` (nominal × ``factor`` or × (1 + ``percent``/100),
    ``nominal`` says what the nominal is), ``"mean+k-sigma"`` (mean + ``k_sigma``·σ, σ with 1/(N−1)) or
    ``"rms"`` (sqrt of the mean square). ``n_inputs`` units/runs were combined; line sets were matched by
    frequency within ``max(match_tolerance_hz, match_tolerance_rel·f)`` and lines missing in a set were
    treated by ``missing`` (``"skip"`` or ``"zero"``).
    """

    method: str
    n_inputs: int
    k_sigma: float | None = None
    factor: float | None = None
    percent: float | None = None
    nominal: str | None = None
    basis: str = "bins"
    match_tolerance_hz: float | None = None
    match_tolerance_rel: float | None = None
    missing: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "method": self.method,
            "n_inputs": self.n_inputs,
            "k_sigma": self.k_sigma,
            "factor": self.factor,
            "percent": self.percent,
            "nominal": self.nominal,
            "basis": self.basis,
            "match_tolerance_hz": self.match_tolerance_hz,
            "match_tolerance_rel": self.match_tolerance_rel,
            "missing": self.missing,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> VariationRecord:
        return cls(
            method=str(data["method"]),
            n_inputs=int(data["n_inputs"]),
            k_sigma=data.get("k_sigma"),
            factor=data.get("factor"),
            percent=data.get("percent"),
            nominal=data.get("nominal"),
            basis=str(data.get("basis", "bins")),
            match_tolerance_hz=data.get("match_tolerance_hz"),
            match_tolerance_rel=data.get("match_tolerance_rel"),
            missing=data.get("missing"),
        )


def _variation_dict(v: VariationRecord | None) -> dict[str, Any] | None:
    return None if v is None else v.to_dict()


def _variation_from(data: Mapping[str, Any]) -> VariationRecord | None:
    raw = data.get("variation")
    return None if raw is None else VariationRecord.from_dict(raw)


def _json(value: Any) -> Any:
    """A field value in JSON types: tuples (also nested) as lists, a variation record as its dict."""
    if isinstance(value, tuple):
        return [_json(v) for v in value]
    if isinstance(value, VariationRecord):
        return value.to_dict()
    return value


def _stored(value: Any) -> Any:
    """A JSON value as a field holds it: lists (also nested) as tuples."""
    return tuple(_stored(v) for v in value) if isinstance(value, list) else value


def fields_to_dict(rep: Any) -> dict[str, Any]:
    """``kind``, ``version`` and every field of a representation in declaration order, in JSON types."""
    out: dict[str, Any] = {"kind": rep.kind, "version": SCHEMA_VERSION}
    for f in fields(rep):
        out[f.name] = _json(getattr(rep, f.name))
    return out


def fields_from_dict(cls: Any, data: Mapping[str, Any]) -> Any:
    """The representation of class ``cls`` that :func:`fields_to_dict` wrote: every field from its key
    (lists as tuples, ``variation`` as a :class:`VariationRecord`), an absent field with a default at
    its default; an absent field without one raises ``KeyError`` (its name). Other keys are ignored."""
    _check_version(cls.kind, data)
    kwargs: dict[str, Any] = {}
    for f in fields(cls):
        if f.name not in data:
            if f.default is MISSING and f.default_factory is MISSING:
                raise KeyError(f.name)
            continue
        value = data[f.name]
        if f.name == "variation":
            kwargs[f.name] = None if value is None else VariationRecord.from_dict(value)
        else:
            kwargs[f.name] = _stored(value)
    return cls(**kwargs)


class JsonFields:
    """``to_dict`` / ``from_dict`` of a representation whose dict is its fields (:func:`fields_to_dict`)."""

    kind: ClassVar[str]

    def to_dict(self) -> dict[str, Any]:
        """The lossless dict: ``kind``, ``version`` and the fields (JSON types only)."""
        return fields_to_dict(self)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Self:
        """The representation a :meth:`to_dict` came from."""
        out: Self = fields_from_dict(cls, data)
        return out
