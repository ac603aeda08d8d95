"""The server's message table (core/i18n.py): every key in both languages with the same placeholders, the
language of a request, and the translation of figure text by the table's patterns."""

from __future__ import annotations

import re

import pytest
from starlette.datastructures import Headers

from dmhub.core.i18n import LANGUAGES, MESSAGES, accept_language, language_of, localize_text, message

HOLE = re.compile(r"\{(\w+)\}")


@pytest.mark.parametrize("key", sorted(MESSAGES))
def test_every_key_has_every_language_with_the_same_placeholders(key: str) -> None:
    entry = MESSAGES[key]
    assert set(entry) == set(LANGUAGES), key
    assert all(entry[lang].strip() for lang in LANGUAGES), key
    assert sorted(HOLE.findall(entry["en"])) == sorted(HOLE.findall(entry["ja"])), key
    assert not re.search(r"[A-Za-z]{4,}", HOLE.sub("", entry["ja"]).replace("SHA-256", "")) or key in (
        "figure.craig_error",
    ), (key, entry["ja"])


def test_english_texts_are_unique_within_the_figure_table() -> None:
    texts = [e["en"] for k, e in MESSAGES.items() if k.startswith("figure.")]
    assert len(texts) == len(set(texts))


def test_message_fills_placeholders_and_falls_back_to_english() -> None:
    assert message("figure.spectrum_at", "ja", speed="1440") == "1440 rpm のスペクトル"
    assert message("figure.spectrum_at", "de", speed="1440") == "spectrum at 1440 rpm"


@pytest.mark.parametrize(
    ("header", "expected"),
    [
        ("", "en"),
        ("ja", "ja"),
        ("ja-JP,ja;q=0.9,en;q=0.8", "ja"),
        ("de-DE,de;q=0.9", "en"),
        ("de-DE,ja;q=0.5,en;q=0.4", "ja"),  # the first language the server has, by q
        ("en-GB,ja;q=0.9", "en"),
        ("ja;q=0", "en"),
        ("*", "en"),
        ("ja;q=abc", "en"),
    ],
)
def test_accept_language(header: str, expected: str) -> None:
    assert accept_language(Headers({"accept-language": header})) == expected


def test_the_lang_parameter_wins_over_the_header() -> None:
    assert language_of(Headers({"accept-language": "ja"}), "en") == "en"
    assert language_of(Headers({"accept-language": "en"}), "ja") == "ja"
    assert language_of(Headers({"accept-language": "ja"}), None) == "ja"


def test_templates_win_over_their_words_and_what_they_catch_is_translated() -> None:
    assert localize_text("<b>Fx: FAIL</b>  worst margin -40.0 dB at 1 Hz", "ja") == (
        "<b>Fx: 不適合</b>  最悪マージン -40.0 dB（1 Hz）"
    )
    assert localize_text("Ideal rectangular waveform (fig. 9.2-3)", "ja") == "理想矩形波形（図 9.2-3）"
    assert localize_text("%{x:.5g} Hz<br>%{y:.4g} N rms<extra>Fx measured</extra>", "ja") == (
        "%{x:.5g} Hz<br>%{y:.4g} N rms<extra>Fx 測定値</extra>"
    )
    assert localize_text("Compliance — PASS", "en") == "Compliance — PASS"


def test_words_inside_other_words_and_other_cases_are_left_alone() -> None:
    # a user's name that contains a word of the table is not translated piecemeal
    assert localize_text("Meantime wheel", "ja") == "Meantime wheel"
    assert localize_text("spectrum", "ja") == "spectrum"  # a channel's default name, not the title word
