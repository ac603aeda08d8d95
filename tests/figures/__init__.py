"""Tests of dmhub.figures (a package, so module names do not clash with tests/science)."""
