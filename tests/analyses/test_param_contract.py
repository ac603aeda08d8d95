"""``GET …/analysis-defaults``'s ``param_defaults`` / ``param_bounds`` / ``param_choices`` against their
reference: the JSON Schema of each kind's parameter model in the OpenAPI document (what a generated client
sees), so the forms that read them hold what the server checks."""

from __future__ import annotations

from typing import Any

import pytest

from dmhub.analyses.schemas import PARAMS_MODELS
from dmhub.analyses.service import analysis_defaults

_BOUND_KEYS = {"minimum": "ge", "exclusiveMinimum": "gt", "maximum": "le", "exclusiveMaximum": "lt"}


def _number_schema(prop: dict[str, Any]) -> dict[str, Any]:
    """The numeric branch of a property (``anyOf: [number, null]`` for an optional one)."""
    for branch in prop.get("anyOf", [prop]):
        if branch.get("type") in ("number", "integer"):
            return dict(branch)
    return {}


def _choices(prop: dict[str, Any]) -> list[str]:
    for branch in prop.get("anyOf", [prop]):
        if "enum" in branch:
            return [str(v) for v in branch["enum"]]
        if "const" in branch:
            return [str(branch["const"])]
    return []


@pytest.mark.parametrize("kind", sorted(PARAMS_MODELS))
def test_the_contract_of_each_kind_is_its_json_schema(kind: str) -> None:
    answer = analysis_defaults(equipment_kind="reaction_wheel", method="dynamometer_6axis").model_dump(
        mode="json"
    )
    schema = PARAMS_MODELS[kind].model_json_schema()
    props = schema["properties"]
    required = set(schema.get("required", []))
    assert set(answer["param_defaults"][kind]) == set(props) - required
    for name, prop in props.items():
        if name not in required and "default" in prop:
            assert answer["param_defaults"][kind][name] == prop["default"], name
        elif name not in required:  # a default_factory (the schema states none): an empty list
            assert prop["type"] == "array" and answer["param_defaults"][kind][name] == [], name
        bounds = {_BOUND_KEYS[k]: float(v) for k, v in _number_schema(prop).items() if k in _BOUND_KEYS}
        got = {k: v for k, v in answer["param_bounds"][kind].get(name, {}).items() if v is not None}
        assert got == bounds, name
        assert answer["param_choices"][kind].get(name, []) == _choices(prop), name


def test_the_numbers_a_form_shows_are_there() -> None:
    answer = analysis_defaults(equipment_kind="paddle_drive", method=None)
    assert answer.param_defaults["lines"]["prominence_db"] == 10.0
    assert answer.param_bounds["lines"]["n_harmonics"].le == 200
    assert answer.param_choices["spectrum"]["jig_correction"] == ["matrix", "per-axis-gain"]
