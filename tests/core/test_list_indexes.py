"""Every paged list reads through an index that serves its filter and its sort order (migration 0013):
SQLite's ``EXPLAIN QUERY PLAN`` of the very statements the list routes run (captured from the engine)
searches an index and sorts nothing in a temporary B-tree (PostgreSQL plans by statistics: SQLite only)."""

from __future__ import annotations

import re
from typing import Any

import pytest
from sqlalchemy import event

from tests.conftest import BACKEND
from tests.measurements.conftest import wheel_setup  # noqa: F401  (the fixture)

pytestmark = pytest.mark.skipif(BACKEND != "sqlite", reason="EXPLAIN QUERY PLAN is SQLite's")

# route (after the project) → the index its page query must use
LISTS = {
    "equipment": "uq_equipment_name_serial|sqlite_autoindex_equipment",
    "models": "ix_disturbance_models_project_created",
    "requirement-sets": "ix_requirement_sets_project_created",
    "jobs": "ix_jobs_project_id_created_at",
    "analyses": "ix_analyses_project_created",
    "dynamics/results": "ix_dynamics_results_project_created",
    "compliance": "ix_compliance_results_project_created",
    "audit": "ix_audit_events_project_time",
}
NESTED = {
    "equipment/{equipment_id}/campaigns": "ix_campaigns_equipment_date",
    "campaigns/{campaign_id}/runs": "ix_runs_campaign_created",
    "runs/{run_id}/recordings": "ix_recordings_run_created",
    "campaigns/{campaign_id}/jig-corrections": "ix_jig_corrections_campaign_created",
}


def _page_queries(app: Any, call: Any) -> list[tuple[str, Any]]:
    """The SELECT … LIMIT statements (with their parameters) that ``call()`` runs."""
    seen: list[tuple[str, Any]] = []

    def record(_conn: Any, _cursor: Any, statement: str, parameters: Any, _context: Any, _many: bool) -> None:
        if statement.lstrip().upper().startswith("SELECT") and " LIMIT " in statement.upper():
            seen.append((statement, parameters))

    engine = app.state.db.engine
    event.listen(engine, "before_cursor_execute", record)
    try:
        call()
    finally:
        event.remove(engine, "before_cursor_execute", record)
    return seen


def _plan(app: Any, statement: str, parameters: Any) -> str:
    with app.state.db.engine.connect() as conn:
        raw = conn.connection.dbapi_connection
        assert raw is not None
        rows = raw.execute(f"EXPLAIN QUERY PLAN {statement}", parameters).fetchall()
    return "\n".join(str(r[-1]) for r in rows)


def _assert_indexed(app: Any, client: Any, url: str, index: str) -> None:
    queries = _page_queries(app, lambda: client.get(url, params={"limit": 10}).raise_for_status())
    assert queries, url
    statement, parameters = queries[-1]  # the page (the others: the permission look-ups)
    plan = _plan(app, statement, parameters)
    assert re.search(rf"USING (COVERING )?INDEX ({index})", plan), (url, plan)
    assert "TEMP B-TREE FOR ORDER BY" not in plan, (url, plan)


def test_project_lists_read_through_their_index(app, bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    admin = bearer_as("admin")
    for route, index in LISTS.items():
        _assert_indexed(app, admin, f"/api/v1/projects/{demo.project_id}/{route}", index)


def test_nested_lists_read_through_their_index(app, bearer_as, demo, wheel_setup) -> None:  # type: ignore[no-untyped-def]  # noqa: F811
    ids = {
        "equipment_id": wheel_setup.equipment_id,
        "campaign_id": wheel_setup.campaign_id,
        "run_id": wheel_setup.run_id,
    }
    supplier = bearer_as("supplier_a")
    for route, index in NESTED.items():
        _assert_indexed(app, supplier, f"/api/v1/projects/{demo.project_id}/{route.format(**ids)}", index)
