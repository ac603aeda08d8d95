"""Requirement sets: envelopes per axis for one requirement item of a project (issue 7)."""
