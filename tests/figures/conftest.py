"""Shared helpers for the figure tests: every figure is checked in the form the browser receives."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

import plotly.graph_objects as go
import pytest

from dmhub.figures import to_json_dict


def browser_json(fig: go.Figure) -> dict[str, Any]:
    """``to_json_dict`` → strict JSON text (no NaN, no custom encoder) → parsed back."""
    text = json.dumps(to_json_dict(fig), allow_nan=False)
    parsed = json.loads(text)
    assert isinstance(parsed, dict)
    return parsed


@pytest.fixture
def as_json() -> Callable[[go.Figure], dict[str, Any]]:
    return browser_json


def traces_by_role(fig: dict[str, Any], role: str) -> list[dict[str, Any]]:
    return [t for t in fig["data"] if (t.get("meta") or {}).get("role") == role]


@pytest.fixture
def by_role() -> Callable[[dict[str, Any], str], list[dict[str, Any]]]:
    return traces_by_role
