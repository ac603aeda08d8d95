"""The published JSON Schema of the export document (public: a system analysis validates against it
without an account)."""

from __future__ import annotations

import json

from fastapi import APIRouter, Request
from fastapi.responses import Response

from dmhub.auth.permissions import PUBLIC
from dmhub.core.http import etag
from dmhub.disturbance_models.json_schema import disturbance_model_schema

router = APIRouter(prefix="/schemas", tags=["schemas"])


def schema_url(request: Request) -> str:
    """The absolute URL the schema is served at, as the client reached this server."""
    return str(request.url_for("schemas_disturbance_model_1"))


@router.get(
    "/disturbance-model-1.json",
    dependencies=[PUBLIC],
    response_class=Response,
    responses={200: {"content": {"application/schema+json": {}}, "description": "JSON Schema draft 2020-12"}},
)
def schemas_disturbance_model_1(request: Request) -> Response:
    """The JSON Schema (draft 2020-12) of ``dmhub.disturbance-model/1``, the document of
    ``…/versions/{version_id}/export?format=json`` (its ``schema_url``). Cacheable for a day."""
    body = json.dumps(disturbance_model_schema(schema_url(request)), ensure_ascii=False, indent=1).encode()
    return Response(
        body,
        media_type="application/schema+json",
        headers={"Cache-Control": "public, max-age=86400", "ETag": etag(body.decode("utf-8"))},
    )
