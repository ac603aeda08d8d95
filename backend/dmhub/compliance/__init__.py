"""Compliance of measured analyses and disturbance models with requirement sets, as a job (issue 7)."""
