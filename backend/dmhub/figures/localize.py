"""A built figure in the reader's language: every text a person reads — figure, axis and colour-bar
titles, legend names, annotations (verdicts, "not assessable", order-line labels), hover templates and
the words of hover data — goes through :func:`dmhub.core.i18n.localize_text`.

The builders draw English; the routes localize the JSON dict they send (after :func:`to_json_dict`), so
one table (``core/i18n.py``) holds every translation and no builder needs a language argument. What the
browser's code reads stays as it is: ``meta`` (roles, kinds, units, labels), ``legendgroup``, ``uid``,
the template, and a text equal to a channel name (the interface finds subplot titles by channel).
"""

from __future__ import annotations

from typing import Any

from dmhub.core.i18n import DEFAULT_LANGUAGE, localize_text

#: Keys whose string values are read by a person.
TEXT_KEYS = frozenset({"text", "name", "hovertemplate", "title", "customdata", "ticktext"})
#: Subtrees the interface reads as data, never shown as they are.
SKIPPED_KEYS = frozenset({"meta", "legendgroup", "uid", "template", "uirevision", "xref", "yref"})


def _channels(figure: dict[str, Any]) -> frozenset[str]:
    meta = (figure.get("layout") or {}).get("meta") or {}
    names: set[str] = set()
    for key in ("channels", "channel", "axes", "components", "component"):
        value = meta.get(key) if isinstance(meta, dict) else None
        if isinstance(value, str):
            names.add(value)
        elif isinstance(value, list):
            names.update(v for v in value if isinstance(v, str))
    return frozenset(names)


def _walk(value: Any, lang: str, keep: frozenset[str], text: bool) -> Any:
    if isinstance(value, dict):
        return {
            k: v if k in SKIPPED_KEYS else _walk(v, lang, keep, text or k in TEXT_KEYS)
            for k, v in value.items()
        }
    if isinstance(value, list):
        return [_walk(v, lang, keep, text) for v in value]
    if text and isinstance(value, str) and value not in keep:
        return localize_text(value, lang)
    return value


def localize_figure(figure: dict[str, Any], lang: str) -> dict[str, Any]:
    """A copy of the JSON figure ``figure`` with its text in ``lang`` (``figure`` itself in English)."""
    if lang == DEFAULT_LANGUAGE:
        return figure
    out = _walk(figure, lang, _channels(figure), False)
    layout = out.get("layout")
    if isinstance(layout, dict):
        meta = layout.get("meta")
        if isinstance(meta, dict):
            layout["meta"] = {**meta, "language": lang}
    return out  # type: ignore[no-any-return]
