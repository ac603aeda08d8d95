"""Rendering a description document: Markdown → HTML with the model's tables and figures filled in, as
the JSON form for the UI, a standalone HTML page and a PDF.

Markdown
========

CommonMark with tables and strikethrough (markdown-it-py), **raw HTML off**: ``<script>`` or any other
tag a user types is shown as text, never interpreted; links with ``javascript:``-like schemes are not
made links (markdown-it's own URL check). HTML comments are the template's guidance and are removed
before rendering. Every value taken from the model (names, labels, units) is escaped here.

Directives
==========

A directive alone on a line is replaced by generated HTML:

=================== =====================================================================================
directive           inserts
=================== =====================================================================================
``{{parameters}}``  per axis: kind, unit, the scalar parameters with units, and the table of the kind
                    (lines: frequency, amplitude, phase, label) with units in the headers
``{{conditions}}``  the conditions of use (speed range, mode, temperature range, notes)
``{{fields}}``      the field definitions of this document (name, definition, unit)
``{{provenance}}``  how the version was made: method, sources with content hashes, software, hash
``{{compliance}}``  the latest compliance result of this version per requirement set: verdict per axis,
                    worst margin [dB] and where
``{{figure:lines}}`` the version's standard stem plot (0-p, or rms when every axis is rms)
``{{figure:spectrum}}`` the version's standard spectrum figure (narrowband RMS per 1 Hz, or the PSD)
=================== =====================================================================================

An unknown directive is refused when the document is saved (:func:`unknown_directives`). Directives are
found with a per-render random placeholder, so text a user writes can never pose as generated HTML.

Outputs
=======

* JSON (``format=json``): the HTML fragment and the figures by id; where a figure goes the fragment has
  ``<div class="dmhub-figure" data-figure="fig-1"></div>`` and the UI draws it with its FigureView.
* A standalone HTML page (``format=html``): the same fragment with a screen stylesheet, the figures as
  JSON and plotly.js **inlined** (from the plotly Python package, ~4.6 MB). Inlined rather than served by
  a route: the page is a deliverable that gets saved, mailed and archived with the review record, and
  must keep working offline and away from this server (no CDN — there is no network here, and a
  reference to an authenticated route would break outside a session).
* PDF (``format=pdf``): WeasyPrint with a print stylesheet (A4, a title block with model, version,
  equipment, state and content hash, sections ①–④, running header and page numbers); the figures are the
  same plotly figures exported to **SVG** by kaleido with Debian's Chromium (:mod:`dmhub.figures.export`)
  and drawn by WeasyPrint as vector paths and text (axis titles stay searchable text).
"""

from __future__ import annotations

import base64
import functools
import html
import json
import math
import re
import secrets
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from typing import Any

from markdown_it import MarkdownIt
from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.compliance.models import ComplianceResult
from dmhub.compliance.service import table_rows
from dmhub.core.errors import ProblemError
from dmhub.core.i18n import DEFAULT_LANGUAGE, message
from dmhub.core.security_headers import sandboxed_document_csp, script_hash
from dmhub.disturbance_models import figures as version_figures
from dmhub.disturbance_models import service as model_service
from dmhub.disturbance_models.export_csv import CSV_COLUMNS
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.equipment.models import Equipment
from dmhub.figures.localize import localize_figure
from dmhub.figures.style import PLOTLY_CONFIG
from dmhub.model_documents.models import ModelAttachment
from dmhub.model_documents.service import (
    KIND_NAMES,
    NO_UNIT,
    PURE_NUMBER,
    SECTIONS,
    EffectiveDocument,
    effective,
    field_unit,
    kind_descriptions,
    model_and_equipment,
)

DIRECTIVES: tuple[str, ...] = (
    "parameters",
    "conditions",
    "fields",
    "provenance",
    "compliance",
    "figure:spectrum",
    "figure:lines",
)
DIRECTIVE_LINE = re.compile(r"^ {0,3}\{\{\s*([a-z]+(?::[a-z_]+)?)\s*\}\}[ \t]*$")
FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
ANY_DIRECTIVE = re.compile(r"\{\{\s*([a-z]+(?::[a-z_]+)?)\s*\}\}")
GUIDANCE = re.compile(r"<!--.*?(?:-->|\Z)", re.S)
MAX_TABLE_ROWS = 200
PDF_FIGURE_WIDTH_PX = 900
PDF_FIGURE_MAX_HEIGHT_PX = 1200

_MARKDOWN = MarkdownIt("commonmark", {"html": False, "linkify": False, "typographer": False}).enable(
    ["table", "strikethrough"]
)


def strip_guidance(markdown: str) -> str:
    """The text without the template's guidance (HTML comments)."""
    return GUIDANCE.sub("", markdown or "")


def unknown_directives(markdown: str) -> list[str]:
    """Directives in the text that do not exist (``{{paramters}}``)."""
    return [d for d in dict.fromkeys(ANY_DIRECTIVE.findall(strip_guidance(markdown))) if d not in DIRECTIVES]


def _e(value: Any) -> str:
    return html.escape(str(value), quote=True)


def _num(value: Any) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            return str(value)
        return f"{value:.6g}"
    return _e(value)


def _when(value: datetime | None) -> str:
    """A time as people read it (``2026-12-25 12:18 UTC``), not ISO 8601 with seconds and offset."""
    if value is None:
        return "—"
    return value.astimezone(UTC).strftime("%Y-%m-%d %H:%M UTC")


def _setting_rows(value: Any, prefix: str = "") -> list[list[str]]:
    """A nested mapping as rows of (setting, value): ``window`` → ``hann``, ``band_hz`` → ``[1, 500]``;
    nested keys are joined with " › " so nothing is shown as JSON."""
    rows: list[list[str]] = []
    if isinstance(value, Mapping):
        for key in sorted(value, key=str):
            name = f"{prefix} › {key}" if prefix else str(key)
            child = value[key]
            if isinstance(child, Mapping) and child:
                rows.extend(_setting_rows(child, name))
            else:
                rows.append([_e(name), _setting_value(child)])
    return rows


def _setting_value(value: Any) -> str:
    if isinstance(value, Mapping):
        return "—" if not value else "; ".join(f"{_e(k)} = {_setting_value(v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        shown = ", ".join(_setting_value(v) for v in value[:20])
        return f"{shown}{', …' if len(value) > 20 else ''}" if value else "—"
    return _num(value)


def _unit_label(unit: str) -> str:
    return "" if unit in ("", NO_UNIT, PURE_NUMBER) else f" [{_e(unit)}]"


# --- what a render reads ---------------------------------------------------------------------------------


@dataclass
class RenderInput:
    version: ModelVersion
    model: DisturbanceModel
    equipment: Equipment
    document: EffectiveDocument
    compliance: list[Any] = field(default_factory=list)  # ComplianceResult rows, newest per requirement
    attachments: list[ModelAttachment] = field(default_factory=list)
    lang: str = DEFAULT_LANGUAGE  # the headings' and figures' language (core/i18n.py)


def latest_compliance(session: Session, version: ModelVersion) -> list[Any]:
    """The newest compliance result of this version per requirement set (or requirement snapshot)."""
    rows = session.scalars(
        select(ComplianceResult)
        .where(ComplianceResult.subject_kind == "model_version", ComplianceResult.subject_id == version.id)
        .order_by(ComplianceResult.created_at.desc(), ComplianceResult.id)
    ).all()
    seen: set[str] = set()
    out = []
    for row in rows:
        key = str(row.requirement_set_id or row.requirement_sha256)
        if key not in seen:
            seen.add(key)
            out.append(row)
    return out


def load(session: Session, version: ModelVersion) -> RenderInput:
    model, equipment = model_and_equipment(session, version)
    attachments = session.scalars(
        select(ModelAttachment)
        .where(ModelAttachment.version_id == version.id)
        .order_by(ModelAttachment.created_at, ModelAttachment.id)
    ).all()
    return RenderInput(
        version=version,
        model=model,
        equipment=equipment,
        document=effective(session, version, model, equipment),
        compliance=latest_compliance(session, version),
        attachments=list(attachments),
    )


# --- figures ---------------------------------------------------------------------------------------------


def _nice_ceiling(x: float) -> float:
    if not x > 0:
        return 1000.0
    exponent = math.floor(math.log10(x))
    for step in (1.0, 2.0, 2.5, 5.0, 10.0):
        if step * 10**exponent >= x:
            return step * 10**exponent
    return 10.0 ** (exponent + 1)


def _speed_rpm(version: ModelVersion) -> float | None:
    conditions = version.conditions or {}
    for key in ("speed_max_rpm", "speed_min_rpm"):
        value = conditions.get(key)
        if isinstance(value, (int, float)) and value:
            return abs(float(value))
    return None


def _band_hz(version: ModelVersion) -> float:
    """Upper end of the figure: 10 % above the highest line or the last frequency of a spectrum."""
    top = 0.0
    speed = _speed_rpm(version)
    for rep in version.representations:
        freq = rep.get("freq_hz")
        if isinstance(freq, list) and freq:
            top = max(top, float(max(freq)) * (1.1 if rep.get("kind") != "continuous_spectrum" else 1.0))
        h = rep.get("h")
        if isinstance(h, list) and h and speed:
            top = max(top, float(max(h)) * speed / 60.0 * 1.1)
        for key in ("spin_rate_hz",):
            values = rep.get(key)
            if isinstance(values, list) and values:
                top = max(top, float(max(values)) * 1.1)
    return _nice_ceiling(top) if top > 0 else 1000.0


def figure_of(version: ModelVersion, model: DisturbanceModel, which: str) -> dict[str, Any] | str:
    """The version's standard figure (``lines`` or ``spectrum``) as a plotly dict, or why there is none."""
    reps = version.representations
    delta_f = 1.0
    if which == "lines":
        meanings = {r.get("amplitude_meaning") for r in reps if r.get("kind") == "line_spectrum"}
        quantity = "line_rms" if meanings == {"rms"} else "line_0p"
    else:
        # a PSD when every axis is one, else the narrowband RMS (per the model's own Δf when it has one)
        psd = bool(reps) and all(
            r.get("kind") == "continuous_spectrum" and r.get("form") == "psd" for r in reps
        )
        quantity = "psd" if psd else "narrowband_rms"
        dfs = {r.get("delta_f_hz") for r in reps if r.get("form") == "narrowband_rms"}
        if len(dfs) == 1:
            only = next(iter(dfs))
            delta_f = float(only) if isinstance(only, (int, float)) and only > 0 else 1.0
    try:
        evaluation = model_service.evaluate_spectrum(
            version,
            quantity=quantity,
            f_min_hz=0.0,
            f_max_hz=_band_hz(version),
            delta_f_hz=delta_f,
            speed_rpm=_speed_rpm(version),
            axes=None,
        )
        return version_figures.version_figure(
            evaluation, title=f"{model.name} v{version.number}", envelopes=[], max_points=2000
        )
    except ProblemError as exc:
        return f"no {which} figure for this version: {exc.detail}"
    except ValueError as exc:
        return f"no {which} figure for this version: {exc}"


# --- directive HTML --------------------------------------------------------------------------------------


def _table(headers: Sequence[str], rows: Sequence[Sequence[str]], css: str = "") -> str:
    head = "".join(f"<th>{h}</th>" for h in headers)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in rows)
    cls = f"dmhub-table {css}".strip()
    return f'<table class="{cls}"><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'


_COLUMN_TITLES = {
    "freq_hz": "Frequency",
    "amplitude": "Amplitude",
    "phase_rad": "Phase",
    "labels": "Label",
    "values": "Value",
    "omega_rad_s": "ω",
    "a_n": "a_n",
    "b_n": "b_n",
    "h": "Harmonic h",
    "coefficient": "Coefficient C",
    "samples": "Sample",
    "spin_rate_hz": "Spin rate",
    "imbalance_force_n": "Imbalance force",
}


def _variation_summary(value: Any) -> str:
    if not isinstance(value, Mapping):
        return "—"
    parts = [str(value.get("method", "?")), f"of {value.get('n_inputs', '?')} inputs"]
    for key in ("k_sigma", "factor", "percent"):
        if value.get(key) is not None:
            parts.append(f"{key} = {value[key]:g}")
    return _e(" ".join(parts))


def _scalar_value(name: str, value: Any) -> str:
    if name == "variation":
        return _variation_summary(value)
    if isinstance(value, list):
        shown = ", ".join(_num(v) for v in value[:20])
        return f"[{shown}{', …' if len(value) > 20 else ''}]"
    if isinstance(value, Mapping):
        return _setting_value(value)
    return _num(value)


def _list_columns(rep: Mapping[str, Any]) -> list[str]:
    kind = str(rep.get("kind"))
    if kind not in CSV_COLUMNS:
        return []
    return [f for _, f in CSV_COLUMNS[kind] if isinstance(rep.get(f), list) and rep.get(f)]


def parameters_html(version: ModelVersion, lang: str = DEFAULT_LANGUAGE) -> str:
    parts = []
    for rep in version.representations:
        kind = str(rep.get("kind"))
        axis = str(rep.get("axis"))
        unit = str(rep.get("unit") or "")
        descriptions = kind_descriptions(kind)
        columns = _list_columns(rep)
        scalars = [k for k in rep if k not in ("kind", "version", "axis") and k not in columns]
        rows = []
        for name in scalars:
            u = field_unit(kind, name, rep, descriptions.get(name, ""))
            rows.append([f"<code>{_e(name)}</code>", _scalar_value(name, rep.get(name)), _e(u or "")])
        block = [
            f'<h4 class="dmhub-axis">{_e(axis)} — {_e(KIND_NAMES.get(kind, kind))}'
            f"{f' [{_e(unit)}]' if unit else ''}</h4>",
            _table(
                [message(f"document.col.{c}", lang) for c in ("parameter", "value", "unit")],
                rows,
                "dmhub-scalars",
            ),
        ]
        if columns:
            n = max(len(rep[c]) for c in columns)
            headers = ["#"] + [
                f"{_e(_COLUMN_TITLES.get(c, c))}{_unit_label(field_unit(kind, c, rep, descriptions.get(c, '')))}"
                for c in columns
            ]
            shown = min(n, MAX_TABLE_ROWS)
            body = [
                [str(i + 1)] + [_num(rep[c][i]) if i < len(rep[c]) else "" for c in columns]
                for i in range(shown)
            ]
            block.append(_table(headers, body, "dmhub-lines"))
            if n > shown:
                block.append(
                    f'<p class="dmhub-note">{n - shown} more rows of {n} are in the electronic data '
                    "(JSON / CSV / MAT / HDF5 export).</p>"
                )
        parts.append('<div class="dmhub-axis-block">' + "".join(block) + "</div>")
    return '<div class="dmhub-parameters">' + "".join(parts) + "</div>"


def conditions_html(version: ModelVersion, lang: str = DEFAULT_LANGUAGE) -> str:
    c = version.conditions or {}

    def rng(lo: Any, hi: Any) -> str:
        if lo is None and hi is None:
            return "not stated"
        if lo == hi:
            return _num(lo)
        return f"{_num(lo)} to {_num(hi)}"

    rows = [
        [
            message("document.cond.speed", lang),
            "<code>speed_min_rpm</code>, <code>speed_max_rpm</code>",
            rng(c.get("speed_min_rpm"), c.get("speed_max_rpm")),
            "rpm",
        ],
        [
            message("document.cond.mode", lang),
            "<code>mode</code>",
            _e(c.get("mode") or "not stated"),
            NO_UNIT,
        ],
        [
            message("document.cond.temperature", lang),
            "<code>temperature_min_c</code>, <code>temperature_max_c</code>",
            rng(c.get("temperature_min_c"), c.get("temperature_max_c")),
            "°C",
        ],
        [message("document.cond.notes", lang), "<code>notes</code>", _e(c.get("notes") or "—"), NO_UNIT],
    ]
    headers = [message(f"document.col.{c}", lang) for c in ("condition", "field", "value", "unit")]
    return _table(headers, rows, "dmhub-conditions")


def fields_html(doc: EffectiveDocument, lang: str = DEFAULT_LANGUAGE) -> str:
    rows = []
    for f in doc.fields:
        definition = f.get("definition") or ""
        unit = f.get("unit") or ""
        rows.append(
            [
                f"<code>{_e(f.get('name', ''))}</code>",
                _e(definition) if definition.strip() else '<span class="dmhub-missing">not defined</span>',
                _e(unit) if unit.strip() else '<span class="dmhub-missing">not given</span>',
            ]
        )
    if not rows:
        return '<p class="dmhub-note">No field definitions yet.</p>'
    headers = [message(f"document.col.{c}", lang) for c in ("data_field", "definition", "unit")]
    return _table(headers, rows, "dmhub-fields")


def provenance_html(version: ModelVersion, lang: str = DEFAULT_LANGUAGE) -> str:
    p = version.provenance or {}
    rows = [
        [message("document.prov.made_by", lang), _e(p.get("method", "—"))],
        [message("document.prov.software", lang), _e(version.software_version)],
        [message("document.prov.created", lang), _e(_when(version.created_at))],
        [
            message("document.meta.sha256", lang),
            f'<code class="dmhub-hash">{_e(version.content_sha256)}</code>',
        ],
    ]
    out = [_table([message("document.col.provenance", lang), ""], rows, "dmhub-provenance")]
    sources = p.get("sources") or []
    if sources:
        src_rows = [
            [
                _e(s.get("kind", "")),
                _e(s.get("analysis_kind") or ("read by the analysis" if s.get("via") else "")),
                f"<code>{_e(s.get('id', ''))}</code>",
                f'<code class="dmhub-hash">{_e(s.get("sha256", ""))}</code>',
            ]
            for s in sources
            if isinstance(s, Mapping)
        ]
        headers = [message(f"document.col.{c}", lang) for c in ("source", "analysis", "id")]
        out.append(_table([*headers, message("document.meta.sha256", lang)], src_rows, "dmhub-sources"))
    params = p.get("parameters")
    if params:
        # the build's parameters as a table of settings (nested keys joined), never a JSON dump
        rows = _setting_rows(params if isinstance(params, Mapping) else {"parameters": params})
        shown = rows[:MAX_TABLE_ROWS]
        headers = [message("document.prov.parameters", lang), message("document.col.value", lang)]
        out.append(_table(headers, shown, "dmhub-settings"))
    return "".join(out)


def compliance_html(results: Sequence[Any], lang: str = DEFAULT_LANGUAGE) -> str:
    if not results:
        return '<p class="dmhub-note">No compliance check of this version has been run yet.</p>'
    out = []
    for row in results:
        summary = row.summary or {}
        requirement = (summary.get("requirement") or {}).get("name") or "requirement"
        speed = summary.get("speed_rpm")
        head = (
            f'<p class="dmhub-compliance-head">{_e(requirement)}: overall '
            f'<span class="dmhub-verdict dmhub-verdict-{_e(row.verdict)}">{_e(row.verdict.upper())}</span>'
            f"{f' at {speed:g} rpm' if isinstance(speed, (int, float)) else ''}"
            f" (checked {_e(row.created_at.date().isoformat() if row.created_at else '')})</p>"
        )
        rows = []
        for r in table_rows(row):
            verdict = str(r["verdict"])
            margin = r["worst_margin_db"]
            freq = r["worst_freq_hz"]
            rows.append(
                [
                    _e(r["line"]),
                    _e(r["axis"]),
                    f'<span class="dmhub-verdict dmhub-verdict-{_e(verdict)}">'
                    f"{_e(verdict.replace('_', ' ').upper())}</span>",
                    "—" if margin is None else f"{margin:+.2f}",
                    "—" if freq is None else f"{freq:g}",
                    _e(r["exceedances"] or "—"),
                ]
            )
        out.append(
            head
            + _table(
                [
                    message(f"document.col.{c}", lang)
                    for c in ("envelope", "axis", "verdict", "worst_margin", "at_hz", "exceeding")
                ],
                rows,
                "dmhub-compliance",
            )
            + '<p class="dmhub-note">Margin = 20·log10(limit / value) (10·log10 for a PSD): negative fails.</p>'
        )
    return "".join(out)


# --- the document ----------------------------------------------------------------------------------------


class _Builder:
    """Builds the HTML fragment of one document; collects the figures it places."""

    def __init__(self, inp: RenderInput) -> None:
        self.inp = inp
        self.figures: dict[str, dict[str, Any]] = {}
        self.captions: dict[str, str] = {}
        self._figure_cache: dict[str, dict[str, Any] | str] = {}
        self._nonce = secrets.token_hex(8)

    def figure(self, which: str) -> str:
        if which not in self._figure_cache:
            self._figure_cache[which] = figure_of(self.inp.version, self.inp.model, which)
        fig = self._figure_cache[which]
        if isinstance(fig, str):
            return f'<p class="dmhub-note">{_e(fig)}</p>'
        lang = self.inp.lang
        fig_id = f"fig-{len(self.figures) + 1}"
        self.figures[fig_id] = localize_figure(fig, lang)
        what = message("document.figure.lines" if which == "lines" else "document.figure.spectrum", lang)
        caption = message(
            "document.figure_caption",
            lang,
            n=len(self.figures),
            what=what,
            model=self.inp.model.name,
            version=self.inp.version.number,
        )
        self.captions[fig_id] = caption
        return (
            f'<figure class="dmhub-figure-box"><div class="dmhub-figure" data-figure="{fig_id}"></div>'
            f"<figcaption>{_e(caption)}</figcaption></figure>"
        )

    def directive(self, name: str) -> str:
        inp = self.inp
        if name == "parameters":
            return parameters_html(inp.version, inp.lang)
        if name == "conditions":
            return conditions_html(inp.version, inp.lang)
        if name == "fields":
            return fields_html(inp.document, inp.lang)
        if name == "provenance":
            return provenance_html(inp.version, inp.lang)
        if name == "compliance":
            return compliance_html(inp.compliance, inp.lang)
        if name.startswith("figure:"):
            return self.figure(name.split(":", 1)[1])
        return f'<p class="dmhub-missing">unknown directive {{{{{_e(name)}}}}}</p>'

    def markdown(self, text: str) -> str:
        placeholders: dict[str, str] = {}

        lines = []
        fence: str | None = None  # the opening fence while inside a fenced code block
        for line in strip_guidance(text).split("\n"):
            opening = FENCE.match(line)
            if fence is None and opening is not None:
                fence = opening.group(1)
            elif fence is not None and line.strip().startswith(fence):
                fence = None
            directive = DIRECTIVE_LINE.match(line) if fence is None else None
            if directive is None:
                lines.append(line)
                continue
            token = f"DMHUBDIRECTIVE{self._nonce}X{len(placeholders)}"
            placeholders[token] = directive.group(1)
            lines.extend(["", token, ""])  # a paragraph of its own
        source = "\n".join(lines)
        rendered = _MARKDOWN.render(source)
        for token, name in placeholders.items():
            rendered = rendered.replace(f"<p>{token}</p>", self.directive(name))
            rendered = rendered.replace(token, _e("{{" + name + "}}"))  # inside code: shown as written
        return rendered

    def title_block(self) -> str:
        inp = self.inp
        v, m, eq = inp.version, inp.model, inp.equipment
        equipment = " · ".join(
            _e(p) for p in (eq.name, eq.type_designation, eq.serial and f"S/N {eq.serial}", eq.build) if p
        )
        lang = inp.lang

        def t(key: str) -> str:
            return _e(message(f"document.meta.{key}", lang))

        rows = [
            (t("model"), _e(m.name)),
            (t("item"), _e(m.item.replace("_", " "))),
            (t("version"), f'{v.number} — <span class="dmhub-state">{_e(v.state.replace("_", " "))}</span>'),
            (t("equipment"), equipment),
            (t("axes"), _e(", ".join(str(r.get("axis")) for r in v.representations))),
            (t("sha256"), f'<code class="dmhub-hash">{_e(v.content_sha256)}</code>'),
        ]
        if inp.document.updated_at is not None:
            rows.append((t("saved"), _e(_when(inp.document.updated_at))))
        elif not inp.document.stored:
            rows.append((t("document"), t("not_saved")))
        body = "".join(f"<tr><th>{k}</th><td>{val}</td></tr>" for k, val in rows)
        title = inp.document.title or message("document.default_title", lang, model=m.name)
        return (
            f'<header class="dmhub-title-block"><p class="dmhub-kicker">{_e(message("document.kicker", lang))}'
            f'</p><h1>{_e(title)}</h1><table class="dmhub-meta">{body}</table></header>'
        )

    def attachments(self) -> str:
        if not self.inp.attachments:
            return ""
        lang = self.inp.lang
        headers = [
            *(message(f"document.col.{c}", lang) for c in ("file", "kind", "type", "bytes", "description")),
            "SHA-256",
        ]
        rows = [
            [
                _e(a.filename),
                _e(a.kind),
                _e(a.media_type),
                f"{a.size_bytes:,}".replace(",", " "),
                _e(a.description or ""),
                f'<code class="dmhub-hash">{_e(a.sha256)}</code>',
            ]
            for a in self.inp.attachments
        ]
        return (
            f'<section class="dmhub-section dmhub-attachments"><h2>{_e(message("document.attachments", lang))}</h2>'
            + _table(headers, rows)
            + "</section>"
        )

    def body(self) -> str:
        parts = [self.title_block()]
        for name in SECTIONS:
            text = self.inp.document.sections.get(name, "")
            parts.append(
                f'<section class="dmhub-section" data-section="{name}" id="section-{name}">'
                f"<h2>{_e(message(f'document.section.{name}', self.inp.lang))}</h2>"
                f"{self.markdown(text)}</section>"
            )
        parts.append(self.attachments())
        return '<article class="dmhub-document">' + "".join(parts) + "</article>"


def render_fragment(inp: RenderInput) -> tuple[str, dict[str, dict[str, Any]], dict[str, str]]:
    """(HTML fragment, figures by id, captions by id)."""
    builder = _Builder(inp)
    body = builder.body()
    return body, builder.figures, builder.captions


def render_json(inp: RenderInput) -> dict[str, Any]:
    body, figures, _ = render_fragment(inp)
    return {"html": body, "figures": figures}


# --- stylesheets -----------------------------------------------------------------------------------------

_BASE_CSS = """
.dmhub-document { font-family: "DejaVu Sans", "Noto Sans CJK JP", "Liberation Sans", Arial, sans-serif;
  color: #1d2329; line-height: 1.45; }
.dmhub-document h1 { font-size: 1.6em; margin: 0.2em 0 0.5em; }
.dmhub-document h2 { font-size: 1.3em; border-bottom: 2px solid #2b5797; padding-bottom: 0.15em;
  margin-top: 1.4em; color: #1f3f6e; }
.dmhub-document h3 { font-size: 1.1em; margin-top: 1.1em; }
.dmhub-document h4 { font-size: 1em; margin: 1em 0 0.3em; }
.dmhub-kicker { text-transform: uppercase; letter-spacing: 0.06em; font-size: 0.75em; color: #5b6770;
  margin: 0; }
.dmhub-table, .dmhub-document table { border-collapse: collapse; margin: 0.5em 0 0.9em; font-size: 0.86em; }
.dmhub-document th, .dmhub-document td { border: 1px solid #c9d1d9; padding: 0.22em 0.5em;
  text-align: left; vertical-align: top; }
.dmhub-document thead th { background: #eef2f7; }
.dmhub-lines td:not(:last-child), .dmhub-lines th { text-align: right; }
.dmhub-meta th { width: 11em; background: #f5f7fa; }
.dmhub-hash { font-size: 0.85em; word-break: break-all; }
.dmhub-note { color: #5b6770; font-size: 0.85em; }
.dmhub-missing { color: #b42318; font-style: italic; }
.dmhub-verdict { font-weight: bold; padding: 0 0.3em; border-radius: 3px; }
.dmhub-verdict-pass { color: #1a7f37; }
.dmhub-verdict-fail { color: #ffffff; background: #c62828; }
.dmhub-verdict-not_assessable { color: #57606a; }
.dmhub-json { font-size: 0.75em; background: #f6f8fa; padding: 0.5em; white-space: pre-wrap; }
.dmhub-figure-box { margin: 0.8em 0; }
.dmhub-figure-box figcaption { font-size: 0.85em; color: #5b6770; text-align: center; }
.dmhub-document code { font-family: "DejaVu Sans Mono", monospace; font-size: 0.9em; }
"""

_SCREEN_CSS = """
body { margin: 0; background: #f3f5f8; }
.dmhub-document { max-width: 60rem; margin: 1.5rem auto; background: #fff; padding: 2rem 2.5rem;
  box-shadow: 0 1px 4px rgba(0,0,0,.12); }
.dmhub-figure { width: 100%; min-height: 420px; }
"""

_PRINT_CSS = """
@page { size: A4; margin: 20mm 17mm 18mm 17mm;
  @top-left { content: string(model); font: 8pt "DejaVu Sans", sans-serif; color: #5b6770; }
  @top-right { content: "Disturbance model description (§9.1 B)"; font: 8pt "DejaVu Sans", sans-serif;
    color: #5b6770; }
  @bottom-left { content: string(hash); font: 6.5pt "DejaVu Sans Mono", monospace; color: #8b949e; }
  @bottom-right { content: "page " counter(page) " of " counter(pages); font: 8pt "DejaVu Sans", sans-serif;
    color: #5b6770; } }
html { font-size: 9.5pt; }
.dmhub-title-block { string-set: model attr(data-model), hash attr(data-hash); border: 1.5px solid #2b5797;
  padding: 4mm 5mm; margin-bottom: 6mm; }
.dmhub-title-block .dmhub-meta { width: 100%; }
.dmhub-document h2 { break-after: avoid; }
.dmhub-document h4 { break-after: avoid; }
.dmhub-document table { width: 100%; }
.dmhub-document tr { break-inside: avoid; }
.dmhub-figure-box { break-inside: avoid; text-align: center; }
.dmhub-figure-box img { width: 100%; }
.dmhub-document a { color: #1f3f6e; }
"""


def _page(inp: RenderInput, body: str, css: str, head_extra: str = "", tail: str = "") -> str:
    title = inp.document.title or inp.model.name
    return (
        f'<!DOCTYPE html>\n<html lang="{_e(inp.lang)}"><head><meta charset="utf-8">'
        f"<title>{_e(title)} — v{inp.version.number}</title>"
        f"<style>{_BASE_CSS}{css}</style>{head_extra}</head><body>{body}{tail}</body></html>"
    )


def _json_for_script(value: Any) -> str:
    """JSON safe inside <script>: no "</" can close the element, no "<!--" can open a comment."""
    text = json.dumps(value, ensure_ascii=False, allow_nan=False, separators=(",", ":"))
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


# Draws every figure of the standalone page from the JSON block; the plotly config is the app's (nothing
# offered that sends a figure elsewhere). A constant, so its CSP hash is too.
_DRAW_SCRIPT = (
    "(function(){var figs=JSON.parse(document.getElementById('dmhub-figures').textContent);"
    f"var config={json.dumps(PLOTLY_CONFIG, separators=(',', ':'))};"
    "document.querySelectorAll('.dmhub-figure').forEach(function(el){var f=figs[el.dataset.figure];"
    "if(f){Plotly.newPlot(el,f.data,f.layout||{},config);}});})();"
)


@functools.cache
def _plotly_script() -> tuple[str, str]:
    """plotly.js as shipped by the plotly package, and its CSP hash (≈4.6 MB: hashed once)."""
    from plotly.offline import get_plotlyjs  # type: ignore[import-untyped]

    source = str(get_plotlyjs())
    return source, script_hash(source)


def html_page_csp() -> str:
    """The Content-Security-Policy of :func:`render_html_page`'s page: sandboxed (an opaque origin, so its
    inline plotly can never reach the app's cookies or API), running only its two inline scripts."""
    return sandboxed_document_csp([_plotly_script()[1], script_hash(_DRAW_SCRIPT)])


def render_html_page(inp: RenderInput) -> str:
    """The standalone page: the fragment, the figures as JSON and plotly.js inlined (works offline).

    Serve it with :func:`html_page_csp`."""
    body, figures, _ = render_fragment(inp)
    tail = (
        f'<script type="application/json" id="dmhub-figures">{_json_for_script(figures)}</script>'
        f"<script>{_plotly_script()[0]}</script><script>{_DRAW_SCRIPT}</script>"
    )
    return _page(inp, body, _SCREEN_CSS, tail=tail)


def _pdf_size(fig: Mapping[str, Any]) -> tuple[int, int]:
    layout = fig.get("layout") or {}
    width = int(layout.get("width") or PDF_FIGURE_WIDTH_PX)
    height = int(layout.get("height") or 480)
    scale = PDF_FIGURE_WIDTH_PX / width
    return PDF_FIGURE_WIDTH_PX, min(int(height * scale), PDF_FIGURE_MAX_HEIGHT_PX)


def figure_svgs(
    figures: Mapping[str, Mapping[str, Any]], *, browser_path: str | None = None
) -> dict[str, bytes]:
    """SVG of each figure, all in one kaleido/Chromium session (one start-up for the whole document)."""
    from dmhub.figures.export import export_figures

    if not figures:
        return {}
    ids = list(figures)
    prepared = []
    for fig_id in ids:
        fig = dict(figures[fig_id])
        width, height = _pdf_size(fig)
        layout = dict(fig.get("layout") or {})
        layout.update(width=width, height=height)
        fig["layout"] = layout
        prepared.append(fig)
    images = export_figures(prepared, format="svg", browser_path=browser_path)
    return dict(zip(ids, images, strict=True))


def print_html(inp: RenderInput, *, browser_path: str | None = None) -> str:
    """The HTML WeasyPrint lays out: figures replaced by their SVG (as images, drawn as vectors)."""
    body, figures, _ = render_fragment(inp)
    svgs = figure_svgs(figures, browser_path=browser_path)

    def image(match: re.Match[str]) -> str:
        fig_id = match.group(1)
        svg = svgs.get(fig_id)
        if svg is None:
            return ""
        data = base64.b64encode(svg).decode("ascii")
        return f'<img alt="{_e(fig_id)}" src="data:image/svg+xml;base64,{data}">'

    body = re.sub(r'<div class="dmhub-figure" data-figure="(fig-\d+)"></div>', image, body)
    # running header and footer: the model, version and state; the content hash
    body = body.replace(
        '<header class="dmhub-title-block">',
        f'<header class="dmhub-title-block" data-model="{_e(inp.model.name)} v{inp.version.number} '
        f'({_e(inp.version.state.replace("_", " "))})" data-hash="content SHA-256 '
        f'{_e(inp.version.content_sha256)}">',
        1,
    )
    return _page(inp, body, _PRINT_CSS)


def render_pdf(inp: RenderInput, *, browser_path: str | None = None) -> bytes:
    """The PDF (WeasyPrint): A4, title block, sections ①–④, tables, vector figures.

    WeasyPrint may fetch only ``data:`` URLs: an image a user links in the Markdown (``http://…``,
    ``file:///…``) is left out rather than fetched from the network or read from the server's disk."""
    import weasyprint  # type: ignore[import-untyped]

    document = print_html(inp, browser_path=browser_path)
    fetcher = weasyprint.URLFetcher(allowed_protocols={"data"})
    pdf: bytes = weasyprint.HTML(string=document, url_fetcher=fetcher).write_pdf()
    return pdf
