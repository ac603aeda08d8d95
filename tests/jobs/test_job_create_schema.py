"""The OpenAPI ``JobCreate`` is the job registry: a union discriminated on ``kind`` whose members carry
each kind's parameter model with its defaults and bounds (issue #17)."""

from __future__ import annotations

from typing import Any

from fastapi.testclient import TestClient

from dmhub.jobs.registry import registered_kinds


def _resolve(document: dict[str, Any], ref: str) -> dict[str, Any]:
    assert ref.startswith("#/components/schemas/"), ref
    return document["components"]["schemas"][ref.rsplit("/", 1)[1]]  # type: ignore[no-any-return]


def test_job_create_is_a_union_of_every_registered_kind(client: TestClient) -> None:
    document = client.get("/api/v1/openapi.json").json()
    union = document["components"]["schemas"]["JobCreate"]
    assert union["discriminator"]["propertyName"] == "kind"
    mapping = union["discriminator"]["mapping"]
    kinds = registered_kinds()
    assert set(mapping) == set(kinds) and len(kinds) >= 5
    assert sorted(m["$ref"] for m in union["oneOf"]) == sorted(mapping.values())
    for name, ref in mapping.items():
        member = _resolve(document, ref)
        assert member["properties"]["kind"]["const"] == name
        assert member["additionalProperties"] is False
        params = _resolve(document, member["properties"]["params"]["$ref"])
        expected = kinds[name].params_model.model_json_schema()
        # every field of the kind's model, with its default and bounds
        assert set(params["properties"]) == set(expected["properties"]), name
        for field, schema in expected["properties"].items():
            for key in ("default", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "maxLength"):
                if key in schema:
                    assert params["properties"][field].get(key) == schema[key], (name, field, key)
    body = document["paths"]["/api/v1/projects/{project_id}/jobs"]["post"]["requestBody"]
    assert body["content"]["application/json"]["schema"] == {"$ref": "#/components/schemas/JobCreate"}


def test_a_bad_param_still_names_body_params_field(bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    r = bearer_as("supplier_a").post(
        f"/api/v1/projects/{demo.project_id}/jobs",
        json={"kind": "spectrum", "params": {"recording_ids": [], "overlap": 1.5}},
    )
    assert r.status_code == 422, r.text
    assert ["body", "params", "overlap"] in [e["loc"] for e in r.json()["errors"]]
    unknown = bearer_as("supplier_a").post(f"/api/v1/projects/{demo.project_id}/jobs", json={"kind": "nope"})
    assert unknown.status_code == 422
    assert unknown.json()["errors"][0]["loc"] == ["body", "kind"]
