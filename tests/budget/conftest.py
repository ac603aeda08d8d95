"""The budget world (tests/budget/world.py)."""

from tests.budget.world import world  # noqa: F401  (the module-scoped fixture)
