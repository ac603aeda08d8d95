"""The representation bodies of the OpenAPI (dmhub.disturbance_models.representation_bodies) against their
references: the science's ``to_dict()`` of every kind (its keys, and the bytes it serialises to), the
OpenAPI document (a discriminated union on ``kind`` wherever representations travel), and the generated
Python client (clients/python/dmhub_api), which parses a real served version of every kind into the
kind's own class rather than into a dict."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import pytest
from pydantic import TypeAdapter

from dmhub.demo.models import load_demo_models
from dmhub.disturbance_models.document import ExportedDocument
from dmhub.disturbance_models.representation_bodies import (
    REPRESENTATION_BODIES,
    SENT_BODIES,
    RepresentationRead,
)
from dmhub.science.representations import representation_class, representation_kinds
from tests.disturbance_models.world import World, new_model, new_version
from tests.science.dynamics.test_representations import _examples as dynamics_examples
from tests.science.test_representations import _examples as core_examples

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "clients" / "python"))

from dmhub_api.models import VersionRead as ClientVersionRead

READ = TypeAdapter(RepresentationRead)


def every_example() -> list[Any]:
    return [*core_examples(), *dynamics_examples()]


def test_every_kind_of_the_registry_has_a_body_and_every_example_is_covered() -> None:
    assert list(REPRESENTATION_BODIES) == list(representation_kinds()) == list(SENT_BODIES)
    assert {m.kind for m in every_example()} == set(representation_kinds())


@pytest.mark.parametrize("model", every_example(), ids=lambda m: m.kind)
def test_a_body_has_exactly_the_keys_its_science_dict_has(model: Any) -> None:
    keys = set(model.to_dict())
    assert set(REPRESENTATION_BODIES[model.kind].model_fields) == keys
    assert set(SENT_BODIES[model.kind].model_fields) == keys


@pytest.mark.parametrize("model", every_example(), ids=lambda m: m.kind)
def test_a_stored_dict_is_served_byte_for_byte_through_its_body(model: Any) -> None:
    text = json.dumps(model.to_dict(), allow_nan=False)
    body = READ.validate_python(json.loads(text))
    assert type(body) is REPRESENTATION_BODIES[model.kind]
    served = READ.dump_json(body).decode()
    assert json.dumps(json.loads(served), allow_nan=False) == text  # same keys, same order, same numbers
    assert representation_class(model.kind).from_dict(json.loads(served)) == model


def test_the_openapi_types_representations_as_a_union_on_kind(world: World) -> None:
    document = world.app.openapi()
    schemas = document["components"]["schemas"]

    def union_of(schema: dict[str, Any], suffix: str) -> None:
        items = schema["items"]
        refs = [entry["$ref"].rsplit("/", 1)[1] for entry in items["oneOf"]]
        assert refs == [f"{representation_class(k).__name__}{suffix}" for k in representation_kinds()]
        assert items["discriminator"]["propertyName"] == "kind"
        assert set(items["discriminator"]["mapping"]) == set(representation_kinds())

    union_of(schemas["VersionRead"]["properties"]["representations"], "Body")
    union_of(schemas["VersionCreate"]["properties"]["representations"], "Sent")
    union_of(schemas["DisturbanceModelDocument"]["properties"]["representations"], "Sent")
    union_of(schemas["ExportedDocument"]["properties"]["representations"], "Body")
    for kind in representation_kinds():
        served = schemas[f"{representation_class(kind).__name__}Body"]
        assert served["properties"]["kind"]["const"] == kind
        assert set(served["required"]) == set(served["properties"])  # every key is always sent
        sent = schemas[f"{representation_class(kind).__name__}Sent"]
        assert {"kind", "axis", "unit"} <= set(sent["required"]) < set(sent["properties"]) | {"kind"}
    export = document["paths"]["/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/export"]
    json_200 = export["get"]["responses"]["200"]["content"]["application/json"]["schema"]
    assert json_200 == {"$ref": "#/components/schemas/ExportedDocument"}


@pytest.fixture(scope="module")
def one_version_per_kind(world: World) -> list[tuple[Any, str, str]]:
    """(science example, model id, version id) of a version holding one example of each kind."""
    out = []
    for i, model in enumerate(every_example()):
        model_id = new_model(world, name=f"body {i} {model.kind}")
        version = new_version(world, model_id, {"representations": [model.to_dict()]})
        out.append((model, model_id, version["id"]))
    return out


def test_the_generated_client_parses_a_served_version_of_every_kind_into_its_class(
    world: World, one_version_per_kind: list[tuple[Any, str, str]]
) -> None:
    for model, model_id, version_id in one_version_per_kind:
        served = world.a.get(f"{world.base}/models/{model_id}/versions/{version_id}").json()
        assert served["representations"] == [model.to_dict()]
        parsed = ClientVersionRead.from_dict(served)
        (rep,) = parsed.representations
        assert type(rep).__name__ == f"{type(model).__name__}Body", model.kind
        assert rep.kind == model.kind and rep.axis == model.axis
        assert rep.to_dict() == model.to_dict()  # the typed object gives the served dict back
        assert parsed.to_dict()["representations"] == served["representations"]


def test_the_generated_client_parses_the_demo_versions(world: World) -> None:
    with world.app.state.db.session() as s:
        demo = load_demo_models(
            s,
            settings=world.app.state.settings,
            project_id=world.demo.project_id,
            campaign=world.campaign,
            supplier_id=world.demo.user_ids["supplier_a"],
            reviewer_id=world.demo.user_ids["reviewer"],
            requirement_set_id=world.requirement_set_id,
        )
    listed = world.a.get(f"{world.base}/models/{demo.model_id}/versions").json()["items"]
    assert listed
    for summary in listed:
        served = world.a.get(f"{world.base}/models/{demo.model_id}/versions/{summary['id']}").json()
        parsed = ClientVersionRead.from_dict(served)
        assert parsed.representations and all(
            type(rep).__name__ == f"{representation_class(raw['kind']).__name__}Body"
            for rep, raw in zip(parsed.representations, served["representations"], strict=True)
        )


def test_the_json_export_of_every_kind_is_an_exported_document(
    world: World, one_version_per_kind: list[tuple[Any, str, str]]
) -> None:
    adapter = TypeAdapter(ExportedDocument)
    for model, model_id, version_id in one_version_per_kind:
        r = world.a.get(
            f"{world.base}/models/{model_id}/versions/{version_id}/export", params={"format": "json"}
        )
        assert r.status_code == 200, r.text
        doc = adapter.validate_json(r.content)
        assert adapter.dump_python(doc, mode="json", by_alias=True, exclude_unset=True) == r.json(), (
            model.kind
        )
