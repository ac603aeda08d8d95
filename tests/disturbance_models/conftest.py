"""The shared model / requirement / compliance world (tests/disturbance_models/world.py)."""

from tests.disturbance_models.world import world  # noqa: F401  (the module-scoped fixture)
