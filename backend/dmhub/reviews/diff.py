"""What changed between two versions of a model: conditions of use, each axis's representation (its scalar
parameters, its line table, its other arrays) and the text of the description document.

- **Conditions**: every key whose value differs.
- **Axes**, matched by name: ``added`` / ``removed`` / ``changed`` / ``unchanged``, the kinds on both sides,
  the scalar fields that differ, the list/object fields that differ, and for line tables (``line_spectrum``;
  ``sine_series`` with f = ω/2π) the lines matched by frequency: two lines are the same line when
  |f_old − f_new| ≤ 1e-9·max(1, f) — the tables are exact data, so only round-off is forgiven; a matched
  line whose amplitude or label differs is ``changed``, the others ``added`` / ``removed``.
- **Document**: a unified diff (:mod:`difflib`) of the title, each of the four sections and the field
  definitions, read from the ``model_documents`` rows; a version without a document diffs as empty text.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping, Sequence
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.disturbance_models.models import ModelVersion
from dmhub.model_documents.models import ModelDocument
from dmhub.model_documents.service import amplitude_unit
from dmhub.reviews.schemas import (
    DOCUMENT_SECTIONS,
    AxisDiff,
    DiffLineRead,
    FieldChange,
    LineChange,
    LinesDiff,
    SectionDiff,
    VersionDiff,
    VersionRef,
)

#: Relative tolerance of "the same line" (f in Hz): round-off only.
LINE_MATCH_REL = 1e-9
_META = ("kind", "version", "axis")


def _scalar(value: Any) -> bool:
    return value is None or isinstance(value, (str, int, float, bool))


def field_changes(old: Mapping[str, Any] | None, new: Mapping[str, Any] | None) -> list[FieldChange]:
    """``{field, old, new}`` for every key whose value differs (absent reads as null), in key order."""
    a, b = dict(old or {}), dict(new or {})
    keys = list(dict.fromkeys([*a, *b]))
    return [FieldChange(field=k, old=a.get(k), new=b.get(k)) for k in keys if a.get(k) != b.get(k)]


# --- line tables -----------------------------------------------------------------------------------------


def line_table(rep: Mapping[str, Any] | None) -> list[DiffLineRead] | None:
    """The lines of a representation with a line table, or None for other kinds."""
    if rep is None:
        return None
    kind = rep.get("kind")
    if kind == "line_spectrum":
        freq = [float(f) for f in rep.get("freq_hz") or []]
        labels = list(rep.get("labels") or [])
    elif kind == "sine_series":
        freq = [float(w) / (2.0 * math.pi) for w in rep.get("omega_rad_s") or []]
        labels = []
    else:
        return None
    amp = [float(a) for a in rep.get("amplitude") or []]
    labels = labels + [""] * (len(freq) - len(labels))
    return [
        DiffLineRead(freq_hz=f, amplitude=a, label=str(lab))
        for f, a, lab in zip(freq, amp, labels, strict=False)
    ]


def same_line(f_old: float, f_new: float) -> bool:
    return abs(f_old - f_new) <= LINE_MATCH_REL * max(1.0, abs(f_old), abs(f_new))


def diff_lines(old: Sequence[DiffLineRead], new: Sequence[DiffLineRead]) -> LinesDiff:
    """Merge the two tables by frequency (both sorted; line frequencies are strictly increasing)."""
    a = sorted(old, key=lambda line: line.freq_hz)
    b = sorted(new, key=lambda line: line.freq_hz)
    added: list[DiffLineRead] = []
    removed: list[DiffLineRead] = []
    changed: list[LineChange] = []
    unchanged = 0
    i = j = 0
    while i < len(a) or j < len(b):
        if i < len(a) and j < len(b) and same_line(a[i].freq_hz, b[j].freq_hz):
            x, y = a[i], b[j]
            if x.amplitude != y.amplitude or x.label != y.label:
                changed.append(
                    LineChange(
                        freq_hz_old=x.freq_hz,
                        freq_hz_new=y.freq_hz,
                        amplitude_old=x.amplitude,
                        amplitude_new=y.amplitude,
                        label=y.label,
                        label_old=x.label,
                    )
                )
            else:
                unchanged += 1
            i += 1
            j += 1
        elif j >= len(b) or (i < len(a) and a[i].freq_hz < b[j].freq_hz):
            removed.append(a[i])
            i += 1
        else:
            added.append(b[j])
            j += 1
    return LinesDiff(added=added, removed=removed, changed=changed, n_unchanged=unchanged)


# --- axes ------------------------------------------------------------------------------------------------


def diff_axis(axis: str, old: Mapping[str, Any] | None, new: Mapping[str, Any] | None) -> AxisDiff:
    old_lines, new_lines = line_table(old), line_table(new)
    lines = None
    table_fields: set[str] = set()
    if old_lines is not None or new_lines is not None:
        lines = diff_lines(old_lines or [], new_lines or [])
        table_fields = {"freq_hz", "omega_rad_s", "amplitude", "labels"}
    a, b = dict(old or {}), dict(new or {})
    scalars = {k: v for k, v in a.items() if k not in _META and _scalar(v)}
    scalars_new = {k: v for k, v in b.items() if k not in _META and _scalar(v)}
    fields = field_changes(scalars, scalars_new)
    arrays = [
        k
        for k in dict.fromkeys([*a, *b])
        if k not in _META
        and k not in table_fields
        and not (_scalar(a.get(k)) and _scalar(b.get(k)))
        and a.get(k) != b.get(k)
    ]
    if old is None:
        status = "added"
    elif new is None:
        status = "removed"
    elif dict(old) == dict(new):
        status = "unchanged"
    else:
        status = "changed"
    return AxisDiff(
        axis=axis,
        status=status,  # type: ignore[arg-type]
        kind_old=a.get("kind") if old is not None else None,
        kind_new=b.get("kind") if new is not None else None,
        fields=fields,
        changed_arrays=arrays,
        lines=lines,
        unit=_amplitude_unit(b if new is not None else a) if lines is not None else None,
    )


def _amplitude_unit(rep: Mapping[str, Any]) -> str | None:
    unit = rep.get("unit")
    if not unit:
        return None
    meaning = rep.get("amplitude_meaning")
    return amplitude_unit(str(unit), meaning) if meaning else str(unit)


# --- document --------------------------------------------------------------------------------------------


def _document_texts(session: Session, version: ModelVersion) -> dict[str, str]:
    doc = session.scalar(sa.select(ModelDocument).where(ModelDocument.version_id == version.id))
    texts = {"title": "", **{s: "" for s in DOCUMENT_SECTIONS}, "fields": ""}
    if doc is None:
        return texts
    texts["title"] = doc.title or ""
    for s in DOCUMENT_SECTIONS:
        texts[s] = str((doc.sections or {}).get(s) or "")
    texts["fields"] = "".join(
        f"{f.get('name', '')} | {f.get('definition', '')} | {f.get('unit', '')}\n" for f in doc.fields or []
    )
    return texts


def text_diff(old: str, new: str, *, old_name: str, new_name: str) -> str:
    """Unified diff, line by line; every line is compared without its ending (so a last line without a
    newline is not glued to the next hunk line) and written with ``\n``."""
    if old == new:
        return ""
    return "".join(
        line if line.endswith("\n") else line + "\n"
        for line in difflib.unified_diff(
            old.splitlines(), new.splitlines(), fromfile=old_name, tofile=new_name, lineterm=""
        )
    )


# --- two versions ----------------------------------------------------------------------------------------


def diff_versions(session: Session, old: ModelVersion, new: ModelVersion) -> VersionDiff:
    """The changes from ``old`` to ``new`` (see the module)."""
    old_reps = {str(d.get("axis")): d for d in old.representations}
    new_reps = {str(d.get("axis")): d for d in new.representations}
    axes = list(dict.fromkeys([*new_reps, *old_reps]))
    old_texts, new_texts = _document_texts(session, old), _document_texts(session, new)
    return VersionDiff.model_validate(
        {
            "from": VersionRef(version_id=old.id, number=old.number),
            "to": VersionRef(version_id=new.id, number=new.number),
            "conditions": field_changes(old.conditions, new.conditions),
            "axes": [diff_axis(a, old_reps.get(a), new_reps.get(a)) for a in axes],
            "document": [
                SectionDiff(
                    section=name,
                    diff=text_diff(
                        old_texts[name],
                        new_texts[name],
                        old_name=f"v{old.number}/{name}",
                        new_name=f"v{new.number}/{name}",
                    ),
                )
                for name in old_texts
            ],
        }
    )
