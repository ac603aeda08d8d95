"""Disturbance-model representations of §6.3 / §9.2 and their evaluation to spectra and time series.

Every representation is one component (axis: ``"Fx"`` … ``"Mz"``) of one requirement item, a frozen
dataclass holding only Python floats, ints, strings and tuples, with a ``kind`` string and a lossless
``to_dict()`` / ``from_dict()`` (JSON types only; a float goes through :mod:`json` unchanged because its
``repr`` is the shortest text that reads back to the same double). Non-finite numbers are refused so the
dicts stay standard JSON.

================================ ===============================================================================
module                 what it holds
====================== ===============================================================================
``quantities``         the quantity kinds and :class:`SpectralQuantity` (what a number is, its unit)
``schema``             the dict version, the kind check, :class:`VariationRecord` (§6.3.5), speed ranges,
                       and ``JsonFields`` (``to_dict`` / ``from_dict`` of a kind whose dict is its fields)
``evaluated``          :class:`EvaluatedLines` / :class:`EvaluatedSpectrum` / :class:`EvaluatedTimeSeries`
                       and the conversions between quantities
``adapters``           representations from analysis results (a Welch PSD, a line table)
``line_based``         sums of sines, ``LineBased`` (spectrum and time series of any kind made of lines),
                       :class:`LineSpectrum`, :class:`SineSeries`, :class:`FourierSeries`
``spectra``            :class:`ContinuousSpectrum`, :class:`SpeedSpectrum`
``waveforms``          :class:`IdealWaveformModel`, :class:`MeasuredWaveform`
``statistics``         :class:`StatisticsModel`
``harmonic``           :class:`HarmonicModel`
``rotor_lines``        :class:`WheelAnalyticalModel` (App. V), :class:`IsolatedGyroLines` (§10.2)
``drives``             :class:`CryocoolerPairModel` (§10.3), :class:`StepperDriveModel` (§10.4)
``_dynamics``          field checks shared by the dynamics-model kinds
``dynamics_fields``    what each field of a dynamics-model kind means
``registry``           the explicit list of kinds and :func:`representation_from_dict`
====================== ===============================================================================

Input checks come from :mod:`dmhub.science.validate`, unit conversions from :mod:`dmhub.science.units`.
"""

from __future__ import annotations

from dmhub.science.representations.adapters import lines_from_table, spectrum_from_psd
from dmhub.science.representations.drives import CryocoolerPairModel, StepperDriveModel
from dmhub.science.representations.dynamics_fields import FIELD_DESCRIPTIONS
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    convert_lines,
    convert_spectrum,
    lines_to_narrowband,
)
from dmhub.science.representations.harmonic import HarmonicModel
from dmhub.science.representations.line_based import FourierSeries, LineSpectrum, SineSeries
from dmhub.science.representations.quantities import (
    AMPLITUDE_MEANINGS,
    BinQuantityKind,
    LineQuantityKind,
    SpectralQuantity,
    line_quantity,
)
from dmhub.science.representations.registry import (
    ALL_KINDS,
    CORE_CLASSES,
    DYNAMICS_CLASSES,
    DYNAMICS_KINDS,
    REPRESENTATION_KINDS,
    DynamicsRepresentation,
    Representation,
    representation_class,
    representation_from_dict,
    representation_kinds,
)
from dmhub.science.representations.rotor_lines import WHEEL_AXES, IsolatedGyroLines, WheelAnalyticalModel
from dmhub.science.representations.schema import SCHEMA_VERSION, VariationRecord, speed_in_range
from dmhub.science.representations.spectra import ContinuousSpectrum, SpeedSpectrum
from dmhub.science.representations.statistics import StatisticsModel
from dmhub.science.representations.waveforms import IdealWaveformModel, MeasuredWaveform

__all__ = [
    "ALL_KINDS",
    "AMPLITUDE_MEANINGS",
    "CORE_CLASSES",
    "DYNAMICS_CLASSES",
    "DYNAMICS_KINDS",
    "FIELD_DESCRIPTIONS",
    "REPRESENTATION_KINDS",
    "SCHEMA_VERSION",
    "WHEEL_AXES",
    "BinQuantityKind",
    "ContinuousSpectrum",
    "CryocoolerPairModel",
    "DynamicsRepresentation",
    "EvaluatedLines",
    "EvaluatedSpectrum",
    "EvaluatedTimeSeries",
    "FourierSeries",
    "HarmonicModel",
    "IdealWaveformModel",
    "IsolatedGyroLines",
    "LineQuantityKind",
    "LineSpectrum",
    "MeasuredWaveform",
    "Representation",
    "SineSeries",
    "SpectralQuantity",
    "SpeedSpectrum",
    "StatisticsModel",
    "StepperDriveModel",
    "VariationRecord",
    "WheelAnalyticalModel",
    "convert_lines",
    "convert_spectrum",
    "line_quantity",
    "lines_from_table",
    "lines_to_narrowband",
    "representation_class",
    "representation_from_dict",
    "representation_kinds",
    "spectrum_from_psd",
    "speed_in_range",
]
