"""Imports every domain's ORM models so that ``Base.metadata`` is complete (for Alembic and tests)."""

from __future__ import annotations

import importlib

# Each domain package with tables adds its models module here.
MODEL_MODULES: tuple[str, ...] = (
    "dmhub.auth.models",
    "dmhub.projects.models",
    "dmhub.audit.models",
    "dmhub.equipment.models",
    "dmhub.measurements.models",
    "dmhub.jobs.models",
    "dmhub.analyses.models",
    "dmhub.dynamics.models",
    "dmhub.disturbance_models.models",
    "dmhub.requirements.models",
    "dmhub.compliance.models",
    "dmhub.reviews.models",
    "dmhub.model_documents.models",
    "dmhub.budget.models",
)


def import_all_models() -> None:
    for name in MODEL_MODULES:
        importlib.import_module(name)
