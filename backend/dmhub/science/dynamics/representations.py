"""Dynamics models as disturbance-model representations (§6.3.3, App. V, §10.2–§10.4).

They live in the representations package (:mod:`dmhub.science.representations.rotor_lines` and
:mod:`dmhub.science.representations.drives`) and are listed in its registry; this module names them under
their former path.
"""

from __future__ import annotations

from dmhub.science.representations import (
    DYNAMICS_CLASSES,
    DYNAMICS_KINDS,
    FIELD_DESCRIPTIONS,
    WHEEL_AXES,
    CryocoolerPairModel,
    DynamicsRepresentation,
    IsolatedGyroLines,
    StepperDriveModel,
    WheelAnalyticalModel,
)

__all__ = [
    "DYNAMICS_CLASSES",
    "DYNAMICS_KINDS",
    "FIELD_DESCRIPTIONS",
    "WHEEL_AXES",
    "CryocoolerPairModel",
    "DynamicsRepresentation",
    "IsolatedGyroLines",
    "StepperDriveModel",
    "WheelAnalyticalModel",
]
