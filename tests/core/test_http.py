"""Headers built from text (issue #15: a non-Latin-1 ``axis`` in the export's ETag was a 500; CR/LF broke
the response)."""

from __future__ import annotations

from dmhub.core.http import content_disposition, etag


def test_etag_is_a_quoted_hash_whatever_the_text() -> None:
    for parts in [("abc", "csv", "Fx"), ("abc", "csv", "軸\r\nSet-Cookie: x"), ("abc", "json", "\udcff")]:
        tag = etag(*parts)
        tag.encode("ascii")
        assert tag.startswith('"') and tag.endswith('"') and len(tag) == 42
    assert etag("a", "b") == etag("a", "b") != etag("a", "c") != etag("ab", "")


def test_content_disposition_has_an_ascii_name_and_the_exact_one() -> None:
    header = content_disposition('ホイール "RW"\r\n-v1.csv')
    header.encode("latin-1")
    assert "\r" not in header and "\n" not in header
    assert header.startswith("attachment; filename=\"RW_-v1.csv\"; filename*=UTF-8''")
    assert content_disposition("a.h5", inline=True) == "inline; filename=\"a.h5\"; filename*=UTF-8''a.h5"
