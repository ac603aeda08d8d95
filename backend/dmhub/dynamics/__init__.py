"""Dynamics models on the web (issue 8): instant evaluations (bearings, whirl and Campbell, isolator,
cryocooler, stepper, static mass, any representation) and the fit / validity jobs (``wheel_fit``,
``gyro_validity``) with their stored results."""
