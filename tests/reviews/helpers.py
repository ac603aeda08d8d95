"""Helpers of the review tests: models and versions through the API, complete description documents
written straight into ``model_documents`` (the documents API is someone else's), transitions."""

from __future__ import annotations

import uuid
from collections.abc import Sequence
from typing import Any

import httpx
from fastapi.testclient import TestClient

from dmhub.disturbance_models.models import ModelVersion
from dmhub.model_documents import completeness
from dmhub.model_documents.models import ModelDocument
from dmhub.science.representations import LineSpectrum
from tests.disturbance_models.world import World, add_equipment

SECTION_TEXT = {
    "overview": "The demo reaction wheel RW-1: a 6 N m s wheel on ball bearings, 0–4000 rpm.",
    "requirements": "Answers the disturbance-vibration item of TYPE-M: Fx, Fz lines up to 1 kHz.",
    "representation": "Line spectrum per axis: f_k [Hz] and rms amplitude A_k [N] (eq. 6.3.1.2-1).",
    "usage": "Valid at 3000 rpm in constant-speed mode; amplitudes are rms per line.",
}


def lines(
    axis: str, freq_hz: Sequence[float], amplitude: Sequence[float], labels: Sequence[str] = ()
) -> dict[str, Any]:
    return LineSpectrum(
        axis=axis,
        unit="N",
        freq_hz=tuple(freq_hz),
        amplitude=tuple(amplitude),
        amplitude_meaning="rms",
        labels=tuple(labels),
    ).to_dict()


DEFAULT_REPS = [lines("Fx", (10.0, 20.0), (0.1, 0.02)), lines("Fz", (10.0,), (0.05,))]


def new_model(
    world: World, name: str, *, item: str = "disturbance_vibration", equipment_id: Any = None
) -> str:
    eq = equipment_id or world.campaign.equipment_id
    r = world.a.post(f"{world.base}/equipment/{eq}/models", json={"item": item, "name": name})
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def new_version(
    world: World, model_id: str, reps: Sequence[dict[str, Any]] | None = None, **body: Any
) -> str:
    r = world.a.post(
        f"{world.base}/models/{model_id}/versions",
        json={"representations": list(reps or DEFAULT_REPS), **body},
    )
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def version_path(world: World, model_id: str, version_id: str) -> str:
    return f"{world.base}/models/{model_id}/versions/{version_id}"


def complete_document(world: World, version_id: str, **sections: str) -> None:
    """A description document for the version that :func:`completeness.missing` accepts: the four
    sections (``sections`` overrides their text) and whatever else it reports missing (field
    definitions) filled in, asking again until nothing is missing."""
    with world.app.state.db.session() as s:
        version = s.get(ModelVersion, uuid.UUID(version_id))
        assert version is not None
        doc = ModelDocument(
            id=uuid.uuid4(),
            version_id=version.id,
            title=f"Model description of version {version.number}",
            sections={**SECTION_TEXT, **sections},
            fields=[],
        )
        s.add(doc)
        s.flush()
        for _ in range(5):
            missing = completeness.missing(s, version)
            if not missing:
                return
            sections_now = dict(doc.sections)
            fields_now = list(doc.fields)
            for item in missing:
                loc = list(item["loc"])
                if loc[:2] == ["document", "sections"]:
                    sections_now[loc[2]] = SECTION_TEXT.get(loc[2], f"The {loc[2]} of the model.")
                elif loc[:2] == ["document", "fields"]:
                    name = str(loc[2])
                    fields_now = [f for f in fields_now if f.get("name") != name]
                    fields_now.append({"name": name, "definition": f"the {name} of the model", "unit": "1"})
                elif loc == ["document", "title"]:
                    doc.title = "Model description"
                else:
                    raise AssertionError(f"the test document cannot fill {item}")
            doc.sections = sections_now
            doc.fields = fields_now
            s.flush()
        raise AssertionError(f"the document is still incomplete: {completeness.missing(s, version)}")


def transition(
    client: TestClient | httpx.Client,
    world: World,
    model_id: str,
    version_id: str,
    action: str,
    reason: str = "",
) -> Any:
    return client.post(
        f"{version_path(world, model_id, version_id)}/transitions", json={"action": action, "reason": reason}
    )


def apply(world: World, model_id: str, version_id: str, *actions: str) -> dict[str, Any]:
    """Apply the actions through the API with the role that may (supplier A or the reviewer), each with a
    reason; a submit first gets a complete document when the version has none."""
    body: dict[str, Any] = {}
    for action in actions:
        client = world.reviewer if action in ("start_review", "approve", "request_changes") else world.a
        if action == "submit":
            with world.app.state.db.session() as s:
                has_doc = s.query(ModelDocument).filter_by(version_id=uuid.UUID(version_id)).count()
            if not has_doc:
                complete_document(world, version_id)
        r = transition(client, world, model_id, version_id, action, f"because of {action}")
        assert r.status_code == 200, (action, r.text)
        body = r.json()
    return body


def version_in_state(world: World, state: str, name: str) -> tuple[str, str]:
    """A new model (``name``, of a new equipment of its own, so that no other approval supersedes it) with
    one version in ``state``, reached through the API; superseded by approving a second version."""
    model_id = new_model(world, name, equipment_id=add_equipment(world, name=f"{name} equipment"))
    version_id = new_version(world, model_id)
    paths = {
        "draft": (),
        "submitted": ("submit",),
        "in_review": ("submit", "start_review"),
        "approved": ("submit", "start_review", "approve"),
        "changes_requested": ("submit", "start_review", "request_changes"),
        "withdrawn": ("withdraw",),
        "superseded": ("submit", "start_review", "approve"),
    }
    apply(world, model_id, version_id, *paths[state])
    if state == "superseded":
        second = new_version(world, model_id)
        apply(world, model_id, second, "submit", "start_review", "approve")
    return model_id, version_id
