"""Every API operation documents its error statuses with the one problem schema (ARCHITECTURE 11)."""

from __future__ import annotations

import json
from pathlib import Path

DOCUMENT = Path(__file__).resolve().parents[2] / "frontend" / "src" / "client" / "openapi.json"


def test_every_api_operation_documents_problem_responses() -> None:
    document = json.loads(DOCUMENT.read_text("utf-8"))
    assert "HTTPValidationError" not in document["components"]["schemas"]
    for path, item in document["paths"].items():
        for method, operation in item.items():
            responses = operation["responses"]
            if path.startswith("/api/v1"):
                assert {"401", "403", "404", "422"} <= set(responses), f"{method} {path}"
            for status, response in responses.items():
                if status.startswith("4"):
                    assert response["content"] == {
                        "application/problem+json": {"schema": {"$ref": "#/components/schemas/Problem"}}
                    }, f"{method} {path} {status}"
