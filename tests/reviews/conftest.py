"""The shared model world (tests/disturbance_models/world.py) for the review tests."""

from tests.disturbance_models.world import world  # noqa: F401  (the module-scoped fixture)
