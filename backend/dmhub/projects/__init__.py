"""Organisations (suppliers and the system integrator), projects and per-project memberships with a role."""
