"""Caching of derived artefacts (issue #18 item 1): a figure is built once per (result hash, parameters,
language), sent again from the cache, revalidated by its ETag (304), gzip-compressed when asked; result
reads and downloads answer 304 too; the event stream is never compressed; the cache stays bounded."""

from __future__ import annotations

import gzip
import json
from typing import Any

import httpx
import pytest

from dmhub.core.cache import ByteLRU
from tests.analyses.conftest import World, analyse, start


@pytest.fixture(scope="module")
def spectrum(world: World) -> dict[str, Any]:
    return analyse(world, "spectrum", {"recording_id": world.rec("2000 rpm")})


def url(world: World, analysis_id: str) -> str:
    return f"{world.base}/analyses/{analysis_id}/figure"


def test_a_figure_revalidates_with_304_and_its_etag_names_parameters_and_language(
    world: World, spectrum: dict[str, Any]
) -> None:
    c = world.a
    first = c.get(url(world, spectrum["id"]), params={"max_points": 500})
    assert first.status_code == 200, first.text
    tag = first.headers["etag"]
    assert first.headers["cache-control"] == "private, no-cache"
    again = c.get(url(world, spectrum["id"]), params={"max_points": 500}, headers={"If-None-Match": tag})
    assert again.status_code == 304 and again.content == b"" and again.headers["etag"] == tag
    same = c.get(url(world, spectrum["id"]), params={"max_points": 500})
    assert same.headers["etag"] == tag and same.json() == first.json()
    other_points = c.get(url(world, spectrum["id"]), params={"max_points": 600})
    other_quantity = c.get(url(world, spectrum["id"]), params={"max_points": 500, "quantity": "amplitude"})
    other_language = c.get(
        url(world, spectrum["id"]), params={"max_points": 500}, headers={"Accept-Language": "ja-JP,ja;q=0.9"}
    )
    # a language the server does not have is English: the same figure, the same tag
    unknown_language = c.get(
        url(world, spectrum["id"]), params={"max_points": 500}, headers={"Accept-Language": "de-DE,de;q=0.9"}
    )
    assert unknown_language.headers["etag"] == tag
    tags = {tag, other_points.headers["etag"], other_quantity.headers["etag"], other_language.headers["etag"]}
    assert len(tags) == 4
    stale = c.get(url(world, spectrum["id"]), params={"max_points": 600}, headers={"If-None-Match": tag})
    assert stale.status_code == 200 and stale.json()["data"]


def test_a_figure_is_drawn_in_the_language_asked_for(world: World, spectrum: dict[str, Any]) -> None:
    c = world.a
    path = url(world, spectrum["id"])
    en = c.get(path, params={"max_points": 400}).json()
    by_header = c.get(path, params={"max_points": 400}, headers={"Accept-Language": "ja"})
    by_param = c.get(path, params={"max_points": 400, "lang": "ja"}, headers={"Accept-Language": "en"})
    assert by_header.status_code == by_param.status_code == 200
    assert by_header.json() == by_param.json()
    assert (
        by_param.headers["etag"]
        == by_header.headers["etag"]
        != c.get(path, params={"max_points": 400}).headers["etag"]
    )
    ja = by_param.json()

    def titles(fig: dict[str, Any]) -> set[str]:
        return {
            v["title"]["text"] for k, v in fig["layout"].items() if k.startswith("xaxis") and v.get("title")
        }

    assert (
        "Frequency [Hz]" in titles(en) and "周波数 [Hz]" in titles(ja) and "Frequency [Hz]" not in titles(ja)
    )
    assert ja["layout"]["meta"]["language"] == "ja" and ja["data"][0]["x"] == en["data"][0]["x"]
    forced = c.get(path, params={"max_points": 400, "lang": "en"}, headers={"Accept-Language": "ja"})
    assert forced.json() == en
    for bad in ("de", "japanese", ""):
        refused = c.get(path, params={"lang": bad})
        assert refused.status_code == 422, (bad, refused.text)
        assert refused.json()["errors"][0]["loc"] == ["query", "lang"]


def test_a_figure_is_served_from_the_cache_and_the_cache_is_bounded(
    world: World, spectrum: dict[str, Any]
) -> None:
    cache: ByteLRU = world.app.state.figure_cache
    before = cache.stats()
    world.a.get(url(world, spectrum["id"]), params={"max_points": 700})
    world.a.get(url(world, spectrum["id"]), params={"max_points": 700})
    after = cache.stats()
    assert after.hits >= before.hits + 1 and after.items >= 1
    assert after.bytes <= after.budget_bytes == world.app.state.settings.figure_cache_bytes


def test_a_figure_is_gzipped_when_asked_and_plain_otherwise(world: World, spectrum: dict[str, Any]) -> None:
    path = url(world, spectrum["id"])
    with httpx.Client(
        transport=world.a._transport, base_url="http://127.0.0.1", cookies=world.a.cookies
    ) as raw:
        zipped = raw.get(path, headers={"Accept-Encoding": "gzip"})
        plain = raw.get(path, headers={"Accept-Encoding": "identity"})
        # decode=False: read the bytes as sent
        with raw.stream("GET", path, headers={"Accept-Encoding": "gzip"}) as r:
            sent = b"".join(r.iter_raw())
    assert zipped.headers["content-encoding"] == "gzip" and "content-encoding" not in plain.headers
    assert json.loads(gzip.decompress(sent)) == plain.json()
    assert len(sent) < len(plain.content) / 2  # figure JSON is mostly digits: ≈ 2.4× smaller
    assert zipped.headers["etag"] != plain.headers["etag"]  # two byte sequences, two strong tags
    assert "Accept-Encoding" in zipped.headers["vary"]


def test_result_reads_and_downloads_answer_304(world: World, spectrum: dict[str, Any]) -> None:
    base = f"{world.base}/analyses/{spectrum['id']}"
    for path, params in ((base, {}), (f"{base}/data", {}), (f"{base}/data", {"format": "csv"})):
        r = world.a.get(path, params=params)
        assert r.status_code == 200, (path, r.text)
        tag = r.headers["etag"]
        again = world.a.get(path, params=params, headers={"If-None-Match": tag})
        assert again.status_code == 304, (path, params)
        assert again.content == b""


def test_json_lists_are_compressed_but_the_event_stream_never_is(world: World) -> None:
    lists = world.a.get(f"{world.base}/analyses", headers={"Accept-Encoding": "gzip"})
    assert lists.status_code == 200
    if len(lists.content) >= 1024:
        assert lists.headers["content-encoding"] == "gzip"
    job = start(world.a, world, "spectrum", {"recording_id": world.rec("1000 rpm")})
    with world.a.stream(
        "GET", f"{world.base}/jobs/{job['id']}/events", headers={"Accept-Encoding": "gzip"}
    ) as events:
        assert events.headers["content-type"].startswith("text/event-stream")
        assert "content-encoding" not in events.headers
        body = b"".join(events.iter_raw())
    assert b"event: end" in body


def test_binary_downloads_are_not_compressed(world: World, spectrum: dict[str, Any]) -> None:
    r = world.a.get(f"{world.base}/analyses/{spectrum['id']}/data", headers={"Accept-Encoding": "gzip"})
    assert r.status_code == 200 and r.headers["content-type"] == "application/x-hdf5"
    assert "content-encoding" not in r.headers  # float arrays gain little; a recording can be 100s of MB
