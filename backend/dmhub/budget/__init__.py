"""The system disturbance budget of a project (issue #21): spacecraft configuration, transfer functions,
the ``budget.analyse`` job and its results."""
