"""The shared model world (tests/disturbance_models/world.py): the demo accounts, wheel campaign and
TYPE-M requirement, signed-in clients."""

from tests.disturbance_models.world import world  # noqa: F401  (the module-scoped fixture)
