"""Property-based fuzzing of every API operation against a live server (issue #15): no request answers a
server error, and every response conforms to the OpenAPI document (statuses, content types, bodies,
headers), as a site administrator and as a supplier, each with a bearer token.

Bounded and deterministic for CI (both callers in under 5 minutes on two cores): seed 15, a few examples
per operation (``DMHUB_FUZZ_EXAMPLES``, default 2), derandomized, every check of schemathesis on; the
coverage phase for the site administrator only (see ``_schema``); a one-line summary per caller at the
end (tests/fuzz/conftest.py). Marked ``fuzz``; ``make test`` runs it once, in the SQLite pass (the
PostgreSQL pass runs ``-m "uses_db and not fuzz"``; ``DMHUB_TEST_BACKEND=postgresql pytest -m fuzz
tests/fuzz`` runs it there).

To hunt for new failures locally: ``DMHUB_FUZZ_EXAMPLES=50 HYPOTHESIS_PROFILE=explore pytest -m fuzz``.
The one relaxation: ``positive_data_acceptance`` also accepts 422, because some rules span several fields
(speed_min < speed_max, "give this or that", a referenced id that must exist), which a JSON Schema cannot
state; such a 422 is still checked to be a problem document naming the field.
"""

from __future__ import annotations

import json
import os
import uuid
from pathlib import Path
from typing import Any

import pytest
import schemathesis

from tests.fuzz.conftest import FuzzServer

pytestmark = pytest.mark.fuzz

EXAMPLES = int(os.environ.get("DMHUB_FUZZ_EXAMPLES", "2"))
DERANDOMIZE = os.environ.get("HYPOTHESIS_PROFILE", "ci") != "explore"

# Routes left out, each for a reason outside what fuzzing can judge:
SKIPPED_OPERATIONS = (
    # the PDF of a description document starts Chromium for its figures (seconds per request)
    "GET /api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/document/render",
)


# An HDF5 request body (``POST …/dynamics/coupled-response/hdf5``) is bytes like any binary upload:
# schemathesis has no serializer for application/x-hdf5 and would error before sending anything.
schemathesis.serializer.alias("application/x-hdf5", "application/octet-stream")

OPENAPI_DOCUMENT = Path(__file__).resolve().parents[2] / "frontend" / "src" / "client" / "openapi.json"


def config(*, coverage: bool) -> schemathesis.Config:
    return schemathesis.Config.from_dict(
        {
            "seed": 15,
            "phases": {
                "examples": {"enabled": True},
                "coverage": {"enabled": coverage},
                "fuzzing": {"enabled": True},
            },
            "generation": {"max-examples": EXAMPLES, "deterministic": DERANDOMIZE, "database": "none"},
            "checks": {
                "positive_data_acceptance": {
                    "expected-statuses": ["2xx", "3xx", "401", "403", "404", "409", "422", "429"]
                }
            },
            "request-timeout": 60,
        }
    )


# The committed document (tests/test_openapi_client.py keeps it equal to the backend's): the operations are
# known when the tests are collected, one test per operation and caller; the server starts with the first.
#
# Within the CI budget (both callers in under 5 minutes on two cores): the site administrator runs every
# phase (examples, coverage — boundary values, negative data, undeclared methods, missing auth — and
# fuzzing); the supplier runs examples and fuzzing only, because the coverage phase's cases test what does
# not depend on the caller (validation, routing, 405s happen before the permission check), while what does
# (404 for what a supplier may not see, 403 for what it may not do) is reached by every positive case.
def _schema(*, coverage: bool) -> Any:
    document = json.loads(OPENAPI_DOCUMENT.read_text("utf-8"))
    loaded = schemathesis.openapi.from_dict(document, config=config(coverage=coverage))
    for label in SKIPPED_OPERATIONS:
        method, path = label.split(" ", 1)
        loaded = loaded.exclude(method=method, path=path)
    return loaded


schema_all_phases = _schema(coverage=True)
schema_without_coverage = _schema(coverage=False)


def _call(case: Any, server: FuzzServer, caller: str) -> None:
    # Generated project ids are random: aim the well-formed ones at the demo project, so that the calls
    # reach past the project lookup; a malformed one (a negative case) is sent as generated.
    project_id = (case.path_parameters or {}).get("project_id")
    if isinstance(project_id, str) and _is_uuid(project_id):
        case.path_parameters["project_id"] = server.project_id
    case.call_and_validate(
        base_url=server.base_url, headers={"Authorization": f"Bearer {server.tokens[caller]}"}
    )


def _is_uuid(value: str) -> bool:
    try:
        uuid.UUID(value)
    except ValueError:
        return False
    return True


@schema_all_phases.parametrize()
def test_api_as_site_admin(case: Any, fuzz_server: FuzzServer) -> None:
    _call(case, fuzz_server, "site_admin")


@schema_without_coverage.parametrize()
def test_api_as_supplier(case: Any, fuzz_server: FuzzServer) -> None:
    _call(case, fuzz_server, "supplier_a")
