"""The body of each representation kind as a pydantic model, and their union on ``kind``, for the OpenAPI.

A representation travels as the science dict of its kind (:mod:`dmhub.science.representations`:
``kind``, ``version``, ``axis``, ``unit`` and the fields of the kind, in ``to_dict()`` order). The models
here are made from the science classes themselves — one per class of the registry
(:data:`~dmhub.science.representations.registry.CORE_CLASSES` and ``DYNAMICS_CLASSES``), a field per
dataclass field with its type (tuples as lists, a ``VariationRecord`` as its dict), its default and its
meaning from :data:`REPRESENTATION_FIELDS`, plus the derived keys ``to_dict()`` adds
(:data:`DERIVED_FIELDS`) — so a new kind is typed as soon as it is registered.

* :data:`RepresentationRead` (responses): the discriminated union ``Annotated[A | B | …,
  Field(discriminator="kind")]``; every key is always present in what the server sends (the schema marks
  them required), and dumping a stored dict through it gives back the same dict.
* :data:`RepresentationIn` (requests: a new version, an imported document): the same union in the
  OpenAPI (fields with a default may be left out, derived keys are ignored), but the value is passed on
  as the dict that was sent: the science checks it (``service.parse_representations``), so a bad field
  answers 422 naming ``["body", "representations", i, field]`` with the science's reason.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from typing import Annotated, Any, Literal, Union

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ModelWrapValidatorHandler,
    PrivateAttr,
    SerializerFunctionWrapHandler,
    WrapValidator,
    create_model,
    model_serializer,
    model_validator,
)

from dmhub.disturbance_models.document_fields import REPRESENTATION_FIELDS
from dmhub.science.representations import CORE_CLASSES, DYNAMICS_CLASSES
from dmhub.science.representations.schema import SCHEMA_VERSION, VariationRecord

#: Keys ``to_dict()`` writes that are not fields of the class (computed from them; ignored on import).
DERIVED_FIELDS: dict[str, dict[str, Any]] = {
    "measured_waveform": {"max_abs": float, "max_rate_per_s": float},
    "harmonic_model": {"coefficient_unit": str},
    "wheel_analytical_model": {"coefficient_unit": str},
}


class RepresentationBase(BaseModel):
    """What every representation body shares: unknown keys are refused, and a body validated from a dict
    dumps its keys in the order the dict had them (``to_dict()`` order), so what the server sends is byte
    for byte the stored dict."""

    model_config = ConfigDict(extra="forbid", json_schema_serialization_defaults_required=True)

    _order: tuple[str, ...] = PrivateAttr(default=())

    @model_validator(mode="wrap")
    @classmethod
    def _keep_order(cls, data: Any, handler: ModelWrapValidatorHandler[Any]) -> Any:
        out = handler(data)
        if isinstance(data, dict) and isinstance(out, RepresentationBase):
            out._order = tuple(data)
        return out

    @model_serializer(mode="wrap")
    def _in_order(self, handler: SerializerFunctionWrapHandler):  # type: ignore[no-untyped-def]  # no return annotation: it would replace the schema
        out = handler(self)
        if not self._order or not isinstance(out, dict):
            return out
        return {**{key: out[key] for key in self._order if key in out}, **out}


def _api_type(hint: Any) -> Any:
    """The pydantic type of a science field's type: tuples as lists, a VariationRecord as its dict."""
    if hint is VariationRecord:
        return dict[str, Any]
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin is tuple:
        return list[_api_type(args[0])]  # type: ignore[misc]
    if origin in (Union, types.UnionType):
        return Union[tuple(_api_type(a) for a in args)]  # noqa: UP007
    return hint


def _default(field: dataclasses.Field[Any]) -> Any:
    if field.default is not dataclasses.MISSING:
        value = field.default
        return list(value) if isinstance(value, tuple) else value
    if field.default_factory is not dataclasses.MISSING:
        made = field.default_factory()
        return list(made) if isinstance(made, tuple) else made
    return ...


def _body(cls: type[Any], *, sent: bool) -> type[RepresentationBase]:
    """The body of ``cls``: as the server sends it (every key; derived keys typed) or, ``sent``, as a
    request may send it (defaults may be left out, derived keys are optional and ignored)."""
    kind = str(cls.kind)
    meanings = REPRESENTATION_FIELDS.get(kind, {})
    hints = typing.get_type_hints(cls)
    fields: dict[str, Any] = {
        "kind": (Literal[kind], Field(description="the representation kind (the discriminator)")),  # type: ignore[valid-type]
        "version": (
            int,
            Field(default=SCHEMA_VERSION, ge=1, le=SCHEMA_VERSION, description="layout of the object"),
        ),
    }
    for f in dataclasses.fields(cls):
        if f.init:
            fields[f.name] = (
                _api_type(hints[f.name]),
                Field(default=_default(f), description=meanings.get(f.name)),
            )
    for name, hint in DERIVED_FIELDS.get(kind, {}).items():
        described = meanings.get(name, "derived")
        if sent:
            fields[name] = (hint | None, Field(default=None, description=f"{described} (ignored when sent)"))
        else:
            fields[name] = (hint, Field(description=described))
    doc = (cls.__doc__ or "").strip().split("\n\n")[0].replace("\n", " ")
    name = f"{cls.__name__}{'Sent' if sent else 'Body'}"
    return create_model(  # type: ignore[call-overload,no-any-return]
        name, __base__=RepresentationBase, __doc__=f"``{kind}``: {doc}", **fields
    )


_CLASSES = (*CORE_CLASSES, *DYNAMICS_CLASSES)
#: kind → its pydantic body as the server sends it, in the registry's order (§6.3 kinds, dynamics models).
REPRESENTATION_BODIES: dict[str, type[RepresentationBase]] = {
    str(c.kind): _body(c, sent=False) for c in _CLASSES
}
#: kind → its body as a request sends it (``…Sent``: fields with a default may be left out).
SENT_BODIES: dict[str, type[RepresentationBase]] = {str(c.kind): _body(c, sent=True) for c in _CLASSES}

#: A representation as the server sends it: one of the bodies, chosen by ``kind``.
RepresentationRead = Annotated[
    Union[tuple(REPRESENTATION_BODIES.values())],  # type: ignore[valid-type]  # noqa: UP007
    Field(discriminator="kind"),
]


def _as_sent(value: Any, _handler: Any) -> Any:
    """The dict as it was sent (the science validates it, naming the field): only the schema is typed."""
    return value


#: A representation in a request: documented as the union of the ``…Sent`` bodies, checked by the science.
RepresentationIn = Annotated[
    Union[tuple(SENT_BODIES.values())],  # type: ignore[valid-type]  # noqa: UP007
    Field(discriminator="kind"),
    WrapValidator(_as_sent),
]

__all__ = [
    "DERIVED_FIELDS",
    "REPRESENTATION_BODIES",
    "REPRESENTATION_FIELDS",
    "SENT_BODIES",
    "RepresentationBase",
    "RepresentationIn",
    "RepresentationRead",
]
