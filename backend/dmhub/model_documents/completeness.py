"""Is a version's description document complete enough to submit? (§9.1 B; issue 9)

:func:`missing` lists what is missing as ``{"loc": [...], "msg": ...}`` items (empty when complete); the
submit transition refuses with that list. Complete means:

* each of the four sections (① overview, ② requirement items, ③ representation, ④ how to use) has text
  of its own once the template's guidance — HTML comments ``<!-- … -->`` — and the directives
  (``{{parameters}}`` …, which only insert the model's tables and figures) are taken out;
* every field of the electronic data (:func:`dmhub.model_documents.service.electronic_fields`) is in
  ``fields`` with a non-blank definition and a non-blank unit (``—`` for text, ``1`` for a pure number);
  loc ``["document", "fields", name]``.

Fields the supplier defines besides those are allowed and not checked.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import Any

from sqlalchemy.orm import Session

from dmhub.disturbance_models.models import ModelVersion
from dmhub.model_documents.service import (
    SECTION_TITLES,
    SECTIONS,
    EffectiveDocument,
    effective,
    field_names,
    model_and_equipment,
)

GUIDANCE = re.compile(r"<!--.*?(?:-->|\Z)", re.S)
DIRECTIVE = re.compile(r"\{\{\s*[a-z]+(?::[a-z_]+)?\s*\}\}")

__all__ = ["SECTIONS", "missing", "missing_in", "missing_of", "own_text"]


def own_text(markdown: str) -> str:
    """The author's own text of a section: without guidance comments, directives and blank space."""
    return DIRECTIVE.sub("", GUIDANCE.sub("", markdown or "")).strip()


def missing_in(
    sections: Mapping[str, Any], fields: Sequence[Mapping[str, Any]], required_fields: Sequence[str]
) -> list[dict[str, Any]]:
    """What a document with these sections and field definitions lacks for a version whose electronic
    data has ``required_fields``."""
    out: list[dict[str, Any]] = []
    for name in SECTIONS:
        text = str(sections.get(name) or "")
        if not own_text(text):
            only = "only the template's guidance and directives" if text.strip() else "nothing"
            out.append(
                {
                    "loc": ["document", "sections", name],
                    "msg": f"section {SECTION_TITLES[name]} has {only}: write it",
                }
            )
    defined = {str(f.get("name")): f for f in fields if isinstance(f, Mapping)}
    for name in required_fields:
        entry = defined.get(name)
        if entry is None:
            out.append(
                {"loc": ["document", "fields", name], "msg": "not defined: add its definition and unit"}
            )
            continue
        blank = [part for part in ("definition", "unit") if not str(entry.get(part) or "").strip()]
        if blank:
            hint = " (— for text, 1 for a pure number)" if "unit" in blank else ""
            out.append(
                {
                    "loc": ["document", "fields", name],
                    "msg": f"{' and '.join(blank)} {'is' if len(blank) == 1 else 'are'} blank{hint}",
                }
            )
    return out


def missing_of(doc: EffectiveDocument, version: ModelVersion) -> list[dict[str, Any]]:
    """What ``doc`` (stored, or the proposal shown for a version without one) lacks; an unsaved proposal
    also lacks being saved, so the refusal of a submit and ``GET …/document`` list the same items."""
    out = missing_in(doc.sections, doc.fields, field_names(version))
    if not doc.stored:
        out.insert(
            0,
            {
                "loc": ["document"],
                "msg": f"not saved yet: this is the {doc.source.replace('_', ' ')} "
                "proposal; complete it and save it",
            },
        )
    return out


def missing(session: Session, version: ModelVersion) -> list[dict[str, Any]]:
    """What the document of ``version`` lacks (a version without a saved one: the proposal's gaps too)."""
    model, equipment = model_and_equipment(session, version)
    return missing_of(effective(session, version, model, equipment), version)
