"""The bounded paging parameters of every list route (issue #15: ``offset`` ≥ 2⁶³ was a 500)."""

from __future__ import annotations

import pytest

from dmhub.core.paging import MAX_OFFSET

LIST_ROUTES = [
    "/api/v1/audit",
    "/api/v1/projects/{p}/audit",
    "/api/v1/projects/{p}/jobs",
    "/api/v1/projects/{p}/analyses",
    "/api/v1/projects/{p}/dynamics/results",
    "/api/v1/projects/{p}/compliance",
]


@pytest.mark.parametrize("route", LIST_ROUTES)
@pytest.mark.parametrize("offset", [2**63, MAX_OFFSET + 1, -1])
def test_out_of_range_offset_is_a_422_naming_it(bearer_as, demo, route, offset) -> None:  # type: ignore[no-untyped-def]
    r = bearer_as("site_admin").get(route.format(p=demo.project_id), params={"offset": offset})
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert r.json()["errors"][0]["loc"] == ["query", "offset"]


@pytest.mark.parametrize("route", LIST_ROUTES)
def test_largest_offset_and_limit_are_accepted(bearer_as, demo, route) -> None:  # type: ignore[no-untyped-def]
    r = bearer_as("site_admin").get(
        route.format(p=demo.project_id), params={"offset": MAX_OFFSET, "limit": 500}
    )
    assert r.status_code == 200, r.text
    assert r.json() == [] or r.json().get("items") == []
    assert (
        bearer_as("site_admin").get(route.format(p=demo.project_id), params={"limit": 501}).status_code == 422
    )
