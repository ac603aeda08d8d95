"""The server's words in the reader's language: the one message table (English and Japanese) and the
language of a request.

* :data:`MESSAGES` holds every text the server draws for a person — the figures' titles, axis titles,
  legend names, annotations and hover templates (keys ``figure.…``) and the headings of the generated
  description document (keys ``document.…``). Each key has both languages (``tests/core/test_i18n.py``).
  An English text may hold ``{placeholders}``; the Japanese one holds the same ones.
* :func:`message` is one entry in one language with its placeholders filled.
* :func:`localize_text` turns an English text drawn by a builder into the reader's language: every
  ``figure.…`` entry is a pattern (its placeholders match any text without ``<`` or ``>``), applied
  longest first, so a template (``worst margin {margin} dB at {freq} Hz``) wins over the words it
  contains and what a placeholder caught is translated by the shorter entries after it. Matching is
  case-sensitive and on word boundaries, so a user's name that merely contains a word is left alone.
  Units and symbols (Hz, rpm, dB, N m, PSD, RMS, σ) are not words of the table and stay as they are.
* :func:`language_of` is the language of a request: the ``lang`` query parameter when given, else the
  first language of ``Accept-Language`` that the server has, else English. :data:`LangQuery` is that
  parameter for the routes that draw text (figures, documents).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from functools import lru_cache
from typing import Annotated, Final, Literal

from fastapi import Query
from starlette.datastructures import Headers

Language = Literal["en", "ja"]
LANGUAGES: Final[tuple[Language, ...]] = ("en", "ja")
DEFAULT_LANGUAGE: Final[Language] = "en"

LangQuery = Annotated[
    str | None,
    Query(
        max_length=2,
        pattern="^(en|ja)$",
        description="the language of the text drawn (en or ja); default the first of Accept-Language the "
        "server has, else en",
    ),
]

_M = dict[Language, str]

#: The one table. Keys group by where the text appears; the order inside a group does not matter.
MESSAGES: Final[Mapping[str, _M]] = {
    # --- figures: axis and figure titles ---------------------------------------------------------------
    "figure.frequency": {"en": "Frequency", "ja": "周波数"},
    "figure.line_frequency": {"en": "Line frequency", "ja": "ライン周波数"},
    "figure.rotation_frequency": {"en": "Rotation frequency", "ja": "回転周波数"},
    "figure.speed": {"en": "Speed", "ja": "回転数"},
    "figure.time": {"en": "Time", "ja": "時間"},
    "figure.time_window_centre": {"en": "Time (window centre)", "ja": "時間（窓の中心）"},
    "figure.time_series": {"en": "Time series", "ja": "時系列"},
    "figure.value": {"en": "Value", "ja": "値"},
    "figure.amplitude": {"en": "Amplitude", "ja": "振幅"},
    "figure.line_amplitude": {"en": "Line amplitude", "ja": "ライン振幅"},
    "figure.narrowband_rms": {"en": "Narrowband RMS", "ja": "狭帯域 RMS"},
    "figure.narrowband_or_line": {"en": "Narrowband RMS / line amplitude", "ja": "狭帯域 RMS / ライン振幅"},
    "figure.margin_title": {"en": "Margin", "ja": "マージン"},
    "figure.margin": {"en": "margin", "ja": "マージン"},
    "figure.margin_worst_axis": {"en": "margin (worst axis)", "ja": "マージン（最悪の軸）"},
    "figure.margin_against_speed": {"en": "Margin against speed", "ja": "回転数に対するマージン"},
    "figure.campbell": {"en": "Campbell diagram", "ja": "キャンベル線図"},
    "figure.requirement_envelopes": {"en": "Requirement envelopes", "ja": "要求エンベロープ"},
    "figure.line_spectrum": {"en": "Line spectrum ({amplitude})", "ja": "ラインスペクトル（{amplitude}）"},
    "figure.waterfall": {"en": "waterfall — {quantity}", "ja": "ウォーターフォール — {quantity}"},
    "figure.spectrum_at": {"en": "spectrum at {speed} rpm", "ja": "{speed} rpm のスペクトル"},
    "figure.spectrogram": {"en": "spectrogram", "ja": "スペクトログラム"},
    "figure.compliance": {"en": "Compliance — {verdict}", "ja": "適合性 — {verdict}"},
    "figure.evaluated_lines": {"en": "Evaluated lines: {axes}", "ja": "評価したライン: {axes}"},
    "figure.evaluated_spectrum": {"en": "Evaluated spectrum: {axes}", "ja": "評価したスペクトル: {axes}"},
    "figure.evaluated_time_series": {"en": "Evaluated time series: {axes}", "ja": "評価した時系列: {axes}"},
    "figure.harmonic_model": {"en": "Harmonic model of {component}:", "ja": "{component} の調和モデル:"},
    "figure.angular_momentum": {"en": "Angular momentum", "ja": "角運動量"},
    "figure.torque": {"en": "Torque", "ja": "トルク"},
    "figure.torque_lower": {"en": "torque", "ja": "トルク"},
    "figure.disturbance_torque": {"en": "Disturbance torque", "ja": "擾乱トルク"},
    "figure.ideal_waveform": {"en": "Ideal {shape} waveform", "ja": "理想{shape}波形"},
    "figure.torque_lines_ideal": {
        "en": "Torque lines of the ideal {shape} waveform",
        "ja": "理想{shape}波形のトルクライン",
    },
    "figure.rectangular": {"en": "rectangular", "ja": "矩形"},
    "figure.trapezoidal": {"en": "trapezoidal", "ja": "台形"},
    "figure.fig_ref": {"en": " (fig. {ref})", "ja": "（図 {ref}）"},
    "figure.eq_ref": {"en": " (eq. {ref})", "ja": "（式 {ref}）"},
    "figure.craig_error": {
        "en": "Craig solution error E_s (valid below {limit})",
        "ja": "Craig 解の誤差 E_s（{limit} 未満で有効）",
    },
    "figure.structural_amplification": {
        "en": "structural amplification of the harmonics",
        "ja": "高調波の構造増幅",
    },
    "figure.amplification": {"en": "Amplification", "ja": "増幅率"},
    "figure.no_mode": {"en": "no mode (Ω² law)", "ja": "モードなし（Ω² 則）"},
    "figure.fitted": {"en": "fitted", "ja": "フィット"},
    "figure.moving_statistics": {
        "en": "moving statistics ({window} s windows)",
        "ja": "移動統計（{window} s 窓）",
    },
    "figure.statistics_summary": {
        "en": "statistics: mean {mean}, σ {sigma}, 3σ {three_sigma}",
        "ja": "統計: 平均 {mean}、σ {sigma}、3σ {three_sigma}",
    },
    "figure.only_in": {"en": "only in {version}", "ja": "{version} のみ"},
    # --- figures: titles the routes write ----------------------------------------------------------
    "figure.time_series_at": {"en": "time series at {fs} Hz, ", "ja": "時系列（{fs} Hz）、"},
    "figure.time_series_lower": {"en": "time series", "ja": "時系列"},
    "figure.model_phases": {"en": "the model's phases", "ja": "モデルの位相"},
    "figure.random_phases": {"en": "random phases, seed {seed}", "ja": "ランダム位相（シード {seed}）"},
    "figure.per_speed": {"en": "{axis} per speed", "ja": "回転数ごとの {axis}"},
    "figure.no_speed_spectrum": {
        "en": "this version has no speed spectrum (axes: {axes})",
        "ja": "この版には回転数スペクトルがありません（軸: {axes}）",
    },
    "figure.one_speed": {
        "en": "judged at one speed (no speed range)",
        "ja": "1 つの回転数で判定（回転数範囲なし）",
    },
    "figure.margin_against_speed_lower": {"en": "margin against speed", "ja": "回転数に対するマージン"},
    "figure.verdict_na_long": {"en": "NOT ASSESSABLE", "ja": "評価不能"},
    # --- figures: legends, annotations and hover text -------------------------------------------------
    "figure.measured": {"en": "measured", "ja": "測定値"},
    "figure.requirement": {"en": "requirement", "ja": "要求"},
    "figure.specification": {"en": "specification", "ja": "仕様"},
    "figure.exceeding": {"en": "exceeding", "ja": "超過"},
    "figure.failing": {"en": "failing", "ja": "不適合"},
    "figure.background": {"en": "background", "ja": "バックグラウンド"},
    "figure.not_assessable": {"en": "not assessable", "ja": "評価不能"},
    "figure.not_assessable_sn": {
        "en": "not assessable (S/N < {limit} dB)",
        "ja": "評価不能（S/N < {limit} dB）",
    },
    "figure.bins_not_assessable": {"en": "({count} bins not assessable)", "ja": "（評価不能 {count} ビン）"},
    "figure.worst_margin_at": {
        "en": "worst margin {margin} dB at {freq} Hz",
        "ja": "最悪マージン {margin} dB（{freq} Hz）",
    },
    "figure.worst_margin_db": {"en": "worst margin {margin} dB", "ja": "最悪マージン {margin} dB"},
    "figure.worst_margin": {"en": "worst margin", "ja": "最悪マージン"},
    "figure.worst_at_speed": {
        "en": "worst {margin} dB at {speed} rpm, {freq} Hz ({axis})",
        "ja": "最悪 {margin} dB（{speed} rpm、{freq} Hz、{axis}）",
    },
    "figure.worst_case": {"en": "worst case", "ja": "最悪ケース"},
    "figure.verdict_pass": {"en": "PASS", "ja": "適合"},
    "figure.verdict_fail": {"en": "FAIL", "ja": "不適合"},
    "figure.verdict_na": {"en": "N/A", "ja": "評価不能"},
    "figure.line_crossings": {"en": "line crossings", "ja": "ライン交差"},
    "figure.crossings": {"en": "crossings", "ja": "交差"},
    "figure.crossing": {"en": "{what} crossing", "ja": "{what} の交差"},
    "figure.breakpoint": {"en": "breakpoint", "ja": "折れ点"},
    "figure.segment_ends": {"en": "segment ends", "ja": "区間端"},
    "figure.segment_end": {"en": "segment end", "ja": "区間端"},
    "figure.lines": {"en": "lines", "ja": "ライン"},
    "figure.forward_whirl": {"en": "forward whirl", "ja": "前進ふれまわり"},
    "figure.backward_whirl": {"en": "backward whirl", "ja": "後退ふれまわり"},
    "figure.whirl": {"en": "whirl", "ja": "ふれまわり"},
    "figure.forward": {"en": "forward", "ja": "前進"},
    "figure.backward": {"en": "backward", "ja": "後退"},
    "figure.radial_mode": {"en": "radial mode", "ja": "径方向モード"},
    "figure.structural_mode": {"en": "structural mode", "ja": "構造モード"},
    "figure.mean_pm_value": {"en": "mean ± {p} value", "ja": "平均 ± {p} 値"},
    "figure.mean_sign_value": {"en": "mean {sign} {p} value", "ja": "平均 {sign} {p} 値"},
    "figure.mean": {"en": "mean", "ja": "平均"},
    "figure.series": {"en": "series", "ja": "系列"},
    "figure.spectrum": {"en": "Spectrum", "ja": "スペクトル"},
    # --- figures: waterfall order cuts ------------------------------------------------------------------
    "figure.order_rms": {"en": "Order {label} RMS", "ja": "次数 {label} の RMS"},
    "figure.order_against_speed": {
        "en": "order {label} (h = {h}) against speed",
        "ja": "回転数に対する次数 {label}（h = {h}）",
    },
    "figure.outline": {"en": "{label} outline", "ja": "{label} の縁取り"},
    # --- figures: the system budget ----------------------------------------------------------------------
    "figure.contributions_per_source": {"en": "Contributions per source", "ja": "発生源ごとの寄与"},
    "figure.contribution_to_metric": {"en": "Contribution to the metric", "ja": "指標への寄与"},
    "figure.output_and_metric": {"en": "Output and metric", "ja": "出力と指標"},
    "figure.share_of_sigma2": {"en": "share of σ²", "ja": "σ² に占める割合"},
    "figure.requirement_title": {"en": "Requirement", "ja": "要求"},
    "figure.limit": {"en": "limit", "ja": "上限"},
    "figure.cumulative_rms": {"en": "Cumulative RMS", "ja": "累積 RMS"},
    "figure.total_title": {"en": "Total", "ja": "合計"},
    "figure.total": {"en": "total", "ja": "合計"},
    "figure.metrics_against_wheel_speed": {
        "en": "Metrics against wheel speed",
        "ja": "ホイール回転数に対する指標",
    },
    "figure.speed_of": {"en": "Speed of {group}", "ja": "{group} の回転数"},
    # the sweep's axis title with its unit: the unit stays after the translated words
    "figure.speed_of_rpm": {"en": "Speed of {group} [rpm]", "ja": "{group} の回転数 [rpm]"},
    "figure.the_sources": {"en": "the sources", "ja": "各発生源"},
    "figure.speed_combination": {"en": "Speed combination ({groups})", "ja": "回転数の組合せ（{groups}）"},
    "figure.log_metric_over_limit": {"en": "log₁₀(metric / limit)", "ja": "log₁₀(指標 / 上限)"},
    "figure.log_value_over_limit": {"en": "log₁₀ of value / limit", "ja": "値 / 上限 の log₁₀"},
    "figure.metric_windowed_mean": {"en": "Windowed mean", "ja": "窓平均"},
    "figure.metric_jitter": {"en": "Jitter", "ja": "ジッタ"},
    "figure.metric_stability": {"en": "Stability", "ja": "安定度"},
    "figure.metric_windowed_stability": {"en": "Windowed stability", "ja": "窓付き安定度"},
    # --- the description document (model_documents/render.py) -----------------------------------------
    "document.kicker": {
        "en": "Disturbance model description document (§9.1 B)",
        "ja": "擾乱モデル説明書（§9.1 B）",
    },
    "document.default_title": {
        "en": "{model} — disturbance model description",
        "ja": "{model} — 擾乱モデル説明書",
    },
    "document.section.overview": {"en": "① Device overview", "ja": "① 機器の概要"},
    "document.section.requirements": {"en": "② Requirement items answered", "ja": "② 対応する要求項目"},
    "document.section.representation": {"en": "③ Representation per item", "ja": "③ 項目ごとの表現"},
    "document.section.usage": {"en": "④ How to use the model", "ja": "④ モデルの使い方"},
    "document.attachments": {"en": "Attachments", "ja": "添付資料"},
    "document.meta.model": {"en": "Model", "ja": "モデル"},
    "document.meta.item": {"en": "Requirement item", "ja": "要求項目"},
    "document.meta.version": {"en": "Version", "ja": "版"},
    "document.meta.equipment": {"en": "Equipment", "ja": "機器"},
    "document.meta.axes": {"en": "Axes", "ja": "軸"},
    "document.meta.sha256": {"en": "Content SHA-256", "ja": "内容の SHA-256"},
    "document.meta.saved": {"en": "Document saved", "ja": "説明書の保存日時"},
    "document.meta.document": {"en": "Document", "ja": "説明書"},
    "document.meta.not_saved": {"en": "not saved yet (proposal)", "ja": "未保存（提案）"},
    "document.col.parameter": {"en": "Parameter", "ja": "パラメータ"},
    "document.col.value": {"en": "Value", "ja": "値"},
    "document.col.unit": {"en": "Unit", "ja": "単位"},
    "document.col.condition": {"en": "Condition of use", "ja": "使用条件"},
    "document.col.field": {"en": "Field", "ja": "フィールド"},
    "document.col.data_field": {"en": "Field of the electronic data", "ja": "電子データのフィールド"},
    "document.col.definition": {"en": "Definition", "ja": "定義"},
    "document.col.provenance": {"en": "Provenance", "ja": "来歴"},
    "document.col.source": {"en": "Source", "ja": "入力元"},
    "document.col.analysis": {"en": "Analysis", "ja": "解析"},
    "document.col.id": {"en": "Id", "ja": "ID"},
    "document.col.envelope": {"en": "Envelope", "ja": "エンベロープ"},
    "document.col.axis": {"en": "Axis", "ja": "軸"},
    "document.col.verdict": {"en": "Verdict", "ja": "判定"},
    "document.col.worst_margin": {"en": "Worst margin [dB]", "ja": "最悪マージン [dB]"},
    "document.col.at_hz": {"en": "at [Hz]", "ja": "周波数 [Hz]"},
    "document.col.exceeding": {"en": "Exceeding ranges", "ja": "超過範囲"},
    "document.col.file": {"en": "File", "ja": "ファイル"},
    "document.col.kind": {"en": "Kind", "ja": "種類"},
    "document.col.type": {"en": "Type", "ja": "形式"},
    "document.col.bytes": {"en": "Bytes", "ja": "バイト数"},
    "document.col.description": {"en": "Description", "ja": "説明"},
    "document.col.setting": {"en": "Setting", "ja": "設定"},
    "document.cond.speed": {"en": "Speed range", "ja": "回転数範囲"},
    "document.cond.mode": {"en": "Operating mode", "ja": "運転モード"},
    "document.cond.temperature": {"en": "Temperature range", "ja": "温度範囲"},
    "document.cond.notes": {"en": "Notes", "ja": "備考"},
    "document.prov.made_by": {"en": "Made by", "ja": "作成方法"},
    "document.prov.software": {"en": "Software", "ja": "ソフトウェア"},
    "document.prov.created": {"en": "Created", "ja": "作成日時"},
    "document.prov.parameters": {"en": "Parameters of the build", "ja": "作成時のパラメータ"},
    "document.figure_caption": {
        "en": "Figure {n}. {what} of {model} version {version}",
        "ja": "図 {n}. {model} 第 {version} 版の{what}",
    },
    "document.figure.lines": {"en": "Line spectrum", "ja": "ラインスペクトル"},
    "document.figure.spectrum": {"en": "Spectrum", "ja": "スペクトル"},
}


def message(key: str, lang: str = DEFAULT_LANGUAGE, **params: object) -> str:
    """The entry ``key`` in ``lang`` (English for a language the table lacks), placeholders filled."""
    entry = MESSAGES[key]
    text = entry.get(lang if lang in LANGUAGES else DEFAULT_LANGUAGE, entry[DEFAULT_LANGUAGE])
    return text.format(**params) if params else text


_PLACEHOLDER = re.compile(r"\{(\w+)\}")


def _pattern(en: str) -> re.Pattern[str]:
    parts: list[str] = []
    pos = 0
    holes = list(_PLACEHOLDER.finditer(en))
    for i, hole in enumerate(holes):
        parts.append(re.escape(en[pos : hole.start()]))
        # a leading placeholder is one word (the name before "per speed"); the last one takes all it
        # can (up to a tag), so "(axes: Fx (lines))" closes at its own bracket; the others the least
        if hole.start() == 0:
            parts.append(f"(?P<{hole.group(1)}>[^<>\\s]+)")
        elif i == len(holes) - 1:
            parts.append(f"(?P<{hole.group(1)}>[^<>]+)")
        else:
            parts.append(f"(?P<{hole.group(1)}>[^<>]+?)")
        pos = hole.end()
    parts.append(re.escape(en[pos:]))
    body = "".join(parts)
    head = r"(?<![A-Za-z])" if en[:1].isalpha() else ""
    tail = r"(?![A-Za-z])" if en[-1:].isalpha() else ""
    return re.compile(head + body + tail)


@lru_cache(maxsize=len(LANGUAGES))
def _rules(lang: str) -> tuple[tuple[re.Pattern[str], str], ...]:
    entries = [(e["en"], e[lang]) for k, e in MESSAGES.items() if k.startswith("figure.")]  # type: ignore[index]
    entries.sort(key=lambda pair: len(_PLACEHOLDER.sub("", pair[0])), reverse=True)
    return tuple((_pattern(en), ja) for en, ja in entries)


def localize_text(text: str, lang: str) -> str:
    """An English text of a figure in ``lang`` (see the module docstring); English is returned as is."""
    if lang == DEFAULT_LANGUAGE or lang not in LANGUAGES or not text:
        return text
    for pattern, target in _rules(lang):
        if pattern.search(text):
            text = pattern.sub(lambda m, t=target: t.format(**m.groupdict()), text)  # type: ignore[misc]
    return text


def accept_language(headers: Headers) -> Language:
    """The first language of ``Accept-Language`` (by its q-values) that the server has, else English."""
    ranked: list[tuple[float, int, str]] = []
    for i, part in enumerate(headers.get("accept-language", "").split(",")[:32]):
        tag, _, params = part.strip().partition(";")
        q = 1.0
        if params.strip().startswith("q="):
            try:
                q = float(params.strip()[2:])
            except ValueError:
                q = 0.0
        ranked.append((-q, i, tag.strip().lower().split("-")[0]))
    for neg_q, _, primary in sorted(ranked):
        if neg_q < 0 and primary in LANGUAGES:
            return primary
    return DEFAULT_LANGUAGE


def language_of(headers: Headers, lang: str | None = None) -> Language:
    """The language of a request: ``lang`` (already checked by :data:`LangQuery`) or its
    ``Accept-Language``."""
    if lang in LANGUAGES:
        return lang
    return accept_language(headers)
