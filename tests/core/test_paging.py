"""The bounded paging parameters of every list route (issue #15: ``offset`` ≥ 2⁶³ was a 500)."""

from __future__ import annotations

import pytest

from dmhub.core.paging import MAX_OFFSET

LIST_ROUTES = [
    "/api/v1/audit",
    "/api/v1/projects/{p}/audit",
    "/api/v1/projects/{p}/jobs",
    "/api/v1/projects/{p}/job-kinds",
    "/api/v1/projects/{p}/analyses",
    "/api/v1/projects/{p}/dynamics/results",
    "/api/v1/projects/{p}/compliance",
    "/api/v1/projects/{p}/equipment",
    "/api/v1/projects/{p}/models",
    "/api/v1/projects/{p}/members",
    "/api/v1/projects/{p}/requirement-sets",
    "/api/v1/projects",
    "/api/v1/organisations",
    "/api/v1/users",
    "/api/v1/me/tokens",
]
PAGE_FIELDS = {"items", "total", "limit", "offset", "next"}
#: result tables (rows of one result, also served as CSV), not collections
TABLES = {
    "/api/v1/projects/{project_id}/compliance/{compliance_id}/table",
    "/api/v1/projects/{project_id}/compliance/{compliance_id}/speed-sweep",
}


def test_every_list_operation_answers_one_page_shape(client) -> None:  # type: ignore[no-untyped-def]
    document = client.get("/api/v1/openapi.json").json()
    schemas = document["components"]["schemas"]
    pages = 0
    for path, operations in document["paths"].items():
        get = operations.get("get")
        if get is None:
            continue
        schema = get["responses"]["200"].get("content", {}).get("application/json", {}).get("schema", {})
        if schema.get("type") == "array":
            assert path in TABLES, f"{path} answers a bare array: answer a Page"
            continue
        name = schema.get("$ref", "").rsplit("/", 1)[-1]
        if not name.endswith("Page"):
            continue
        pages += 1
        assert set(schemas[name]["properties"]) == PAGE_FIELDS, name
        query = {p["name"]: p["schema"] for p in get["parameters"] if p["in"] == "query"}
        assert query["limit"]["maximum"] == 500 and query["offset"]["maximum"] == MAX_OFFSET, path
    assert pages >= 25


def test_next_walks_every_row_once(bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    admin = bearer_as("site_admin")
    url = f"/api/v1/projects/{demo.project_id}/audit"
    whole = admin.get(url, params={"limit": 500}).json()
    assert whole["total"] >= 3 and whole["next"] is None
    seen: list[str] = []
    offset: int | None = 0
    while offset is not None:
        page = admin.get(url, params={"limit": 2, "offset": offset}).json()
        assert page["total"] == whole["total"] and len(page["items"]) <= 2 and page["offset"] == offset
        seen += [e["id"] for e in page["items"]]
        offset = page["next"]
    assert seen == [e["id"] for e in whole["items"]]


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
    assert r.json()["items"] == [] and r.json()["next"] is None
    assert (
        bearer_as("site_admin").get(route.format(p=demo.project_id), params={"limit": 501}).status_code == 422
    )
