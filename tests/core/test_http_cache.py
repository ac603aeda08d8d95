"""The byte-bounded LRU and the ETag helpers of :mod:`dmhub.core.http_cache`; the routes' 304s, gzip and
asset headers are in tests/analyses/test_figure_cache.py."""

from __future__ import annotations

import gzip
from pathlib import Path

from fastapi import FastAPI
from fastapi.testclient import TestClient
from starlette.responses import Response

from dmhub.core.cache import ByteLRU, CachedBody
from dmhub.core.http_cache import ConditionalGetMiddleware, etag_matches, gzip_etag, strong_etag
from dmhub.main import mount_frontend


def test_the_cache_stays_within_its_byte_budget_and_evicts_the_least_recently_used() -> None:
    cache = ByteLRU(1000)
    for i in range(20):
        cache.put(f"k{i}", CachedBody(bytes(100)))
        assert cache.stats().bytes <= 1000
    assert cache.stats().items == 10
    assert cache.get("k0") is None and cache.get("k19") is not None
    cache.get("k10")  # used: now the most recent
    cache.put("new", CachedBody(bytes(100)))
    assert cache.get("k10") is not None and cache.get("k11") is None
    stats = cache.stats()
    assert stats.evictions == 11 and stats.bytes == 1000


def test_an_entry_larger_than_a_quarter_of_the_budget_is_not_kept() -> None:
    cache = ByteLRU(1000)
    cache.put("small", CachedBody(bytes(100)))
    cache.put("big", CachedBody(bytes(251)))
    assert cache.get("big") is None and cache.get("small") is not None
    replaced = CachedBody(bytes(100), gzip=bytes(50))
    cache.put("small", replaced)
    assert cache.stats().bytes == 150


def test_etags_are_strong_quoted_and_compared_weakly_as_rfc_9110_says() -> None:
    tag = strong_etag("sha", "psd", "en")
    assert tag.startswith('"') and tag.endswith('"') and tag != strong_etag("sha", "psd", "de")
    assert etag_matches(tag, tag)
    assert etag_matches(f'"other", W/{tag}', tag)
    assert etag_matches("*", tag)
    assert not etag_matches('"other"', tag) and not etag_matches(None, tag)
    assert gzip_etag(tag) != tag and gzip_etag(tag).endswith('-gz"')


def test_any_route_with_an_etag_answers_304_to_if_none_match() -> None:
    app = FastAPI()

    @app.get("/x")
    def x() -> Response:
        return Response(b"payload", media_type="text/plain", headers={"ETag": '"v1"'})

    app.add_middleware(ConditionalGetMiddleware)
    client = TestClient(app)
    assert client.get("/x").status_code == 200
    r = client.get("/x", headers={"If-None-Match": '"v1"'})
    assert r.status_code == 304 and r.content == b"" and r.headers["etag"] == '"v1"'
    assert client.get("/x", headers={"If-None-Match": '"v0"'}).content == b"payload"


def test_hashed_assets_are_immutable_gzipped_once_and_index_html_is_no_cache(tmp_path: Path) -> None:
    (tmp_path / "assets").mkdir()
    script = b"console.log('plotly');\n" * 2000
    (tmp_path / "assets" / "plotly-abc123.js").write_bytes(script)
    (tmp_path / "index.html").write_text("<!doctype html><title>dmhub</title>")
    app = FastAPI()
    cache = ByteLRU(1024**2)
    mount_frontend(app, tmp_path, asset_cache=cache)
    client = TestClient(app)
    r = client.get("/assets/plotly-abc123.js", headers={"Accept-Encoding": "gzip"})
    assert r.status_code == 200 and r.content == script
    assert r.headers["content-encoding"] == "gzip"
    assert r.headers["cache-control"] == "public, max-age=31536000, immutable"
    assert int(r.headers["content-length"]) == len(gzip.compress(script, compresslevel=9, mtime=0))
    client.get("/assets/plotly-abc123.js", headers={"Accept-Encoding": "gzip"})
    assert cache.stats().hits == 1 and cache.stats().items == 1
    plain = client.get("/assets/plotly-abc123.js", headers={"Accept-Encoding": "identity"})
    assert "content-encoding" not in plain.headers and plain.content == script
    again = client.get("/assets/plotly-abc123.js", headers={"If-None-Match": r.headers["etag"]})
    assert again.status_code == 304 and again.headers["cache-control"].endswith("immutable")
    page = client.get("/some/page")
    assert page.headers["cache-control"] == "no-cache"
