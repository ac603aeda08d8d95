"""Reaction-wheel disturbance science (manual §10.1, App. V).

Contents
--------
* Bearing defect frequencies from the geometry, inner or outer ring rotating (eqs. 10.1.2-1 … 10.1.2-4).
* Static and dynamic imbalance from the 1N line amplitudes across speeds (eqs. 10.1.2-5 … 10.1.2-8).
* The empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) (App. V, Masterson 1999): the table,
  its evaluation at any speed and its identification from a waterfall of constant-speed PSDs.
* The analytical model of App. V: radial translation (M, k, c), rocking (I_rr, I_zz, k_θ, c_θ) with
  gyroscopic whirl, the transmitted force / torque of each harmonic and the Campbell diagram.
* Loss-torque variation from tachometer pulse times (§10.1.3.3) and the zero-crossing torque step and
  ripple from a torque-ripple-meter record (§10.1.3.4).

Units are SI throughout: speeds Ω in rad/s, frequencies in Hz, imbalance in kg m and kg m² (the g·cm and
g·cm² figures are reported alongside; 1 kg m = 1e5 g cm, 1 kg m² = 1e7 g cm²).

One topic a module: ``bearings``, ``imbalance``, ``harmonic`` (the empirical table and its fit),
``analytical`` (the App. V model, whirl, Campbell), ``torque`` (loss torque, zero-crossing torque);
shared names and checks in ``_common``.
"""

from __future__ import annotations

from dmhub.science.dynamics.wheel._common import (
    BEARING_LINE_KINDS,
    COMPONENT_UNITS,
    COMPONENTS,
    KG_M2_TO_G_CM2,
    KG_M_TO_G_CM,
    MODE_MODELS,
    BearingLineKind,
    ComplexArray,
    ExcitationSense,
    FloatArray,
    ModeModel,
    RotatingRing,
    SpeedUnit,
    Transmitted,
    WhirlSense,
)
from dmhub.science.dynamics.wheel.analytical import (
    CampbellCrossing,
    CampbellDiagram,
    HarmonicAmplification,
    TransmittedLines,
    WheelStructure,
    WhirlFrequencies,
    campbell_diagram,
    harmonic_amplification,
    radial_gain,
    rocking_gain,
    transmitted_lines,
    whirl_frequencies,
)
from dmhub.science.dynamics.wheel.bearings import BearingFrequencies, BearingGeometry, bearing_frequencies
from dmhub.science.dynamics.wheel.harmonic import (
    FittedHarmonic,
    HarmonicFitResult,
    HarmonicLineSpectrum,
    HarmonicTable,
    HarmonicTimeSeries,
    coefficient_unit,
    fit_harmonic_model,
    line_band_power,
)
from dmhub.science.dynamics.wheel.imbalance import ImbalanceResult, imbalance_from_1n_lines
from dmhub.science.dynamics.wheel.torque import (
    LossTorqueResult,
    ZeroCrossingResult,
    loss_torque_from_tach,
    zero_crossing_torque,
)

__all__ = [
    "BEARING_LINE_KINDS",
    "COMPONENTS",
    "COMPONENT_UNITS",
    "KG_M2_TO_G_CM2",
    "KG_M_TO_G_CM",
    "MODE_MODELS",
    "BearingFrequencies",
    "BearingGeometry",
    "BearingLineKind",
    "CampbellCrossing",
    "CampbellDiagram",
    "ComplexArray",
    "ExcitationSense",
    "FittedHarmonic",
    "FloatArray",
    "HarmonicAmplification",
    "HarmonicFitResult",
    "HarmonicLineSpectrum",
    "HarmonicTable",
    "HarmonicTimeSeries",
    "ImbalanceResult",
    "LossTorqueResult",
    "ModeModel",
    "RotatingRing",
    "SpeedUnit",
    "Transmitted",
    "TransmittedLines",
    "WheelStructure",
    "WhirlFrequencies",
    "WhirlSense",
    "ZeroCrossingResult",
    "bearing_frequencies",
    "campbell_diagram",
    "coefficient_unit",
    "fit_harmonic_model",
    "harmonic_amplification",
    "imbalance_from_1n_lines",
    "line_band_power",
    "loss_torque_from_tach",
    "radial_gain",
    "rocking_gain",
    "transmitted_lines",
    "whirl_frequencies",
    "zero_crossing_torque",
]
