"""Disturbance models: per equipment and requirement item, numbered versions of per-axis representations
(issue 7)."""
