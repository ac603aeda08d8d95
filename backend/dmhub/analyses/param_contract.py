"""What each analysis kind's parameter model says about its fields, for the analysis forms: the fixed
default, the numeric bounds and the choices of every field, read off the pydantic models themselves
(:data:`dmhub.analyses.schemas.PARAMS_MODELS`), so a form never copies a server value."""

from __future__ import annotations

import types
import typing
from typing import Any, Literal, Union

import annotated_types
from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

_BOUNDS = {
    annotated_types.Ge: "ge",
    annotated_types.Gt: "gt",
    annotated_types.Le: "le",
    annotated_types.Lt: "lt",
}


def field_default(info: FieldInfo) -> tuple[bool, Any]:
    """(has a fixed default, its JSON value): a default given by a factory counts when it makes the same
    value every time (an empty list)."""
    if info.default is not PydanticUndefined:
        return True, info.default
    if info.default_factory is not None:
        made = info.default_factory()  # type: ignore[call-arg]
        return True, list(made) if isinstance(made, tuple) else made
    return False, None


def field_bounds(info: FieldInfo) -> dict[str, float]:
    """``ge`` / ``gt`` / ``le`` / ``lt`` of a numeric field (of the number itself, not of list items)."""
    out: dict[str, float] = {}
    for item in info.metadata:
        for cls, name in _BOUNDS.items():
            if isinstance(item, cls):
                out[name] = float(getattr(item, name))
    return out


def _literals(annotation: Any) -> list[str]:
    if typing.get_origin(annotation) is Literal:
        return [str(a) for a in typing.get_args(annotation)]
    if typing.get_origin(annotation) in (Union, types.UnionType):
        return [choice for arg in typing.get_args(annotation) for choice in _literals(arg)]
    return []


def field_choices(info: FieldInfo) -> list[str]:
    """The values a ``Literal`` field (or an optional one) may take, in the model's order."""
    return _literals(info.annotation)


def defaults_of(model: type[BaseModel]) -> dict[str, Any]:
    """Field → its fixed default (``null``: the processing default of the case applies)."""
    out: dict[str, Any] = {}
    for name, info in model.model_fields.items():
        fixed, value = field_default(info)
        if fixed:
            out[name] = value
    return out


def bounds_of(model: type[BaseModel]) -> dict[str, dict[str, float]]:
    return {name: b for name, info in model.model_fields.items() if (b := field_bounds(info))}


def choices_of(model: type[BaseModel]) -> dict[str, list[str]]:
    return {name: c for name, info in model.model_fields.items() if (c := field_choices(info))}
