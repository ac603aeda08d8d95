"""Disturbance-model representations of §6.3 / §9.2 and their evaluation to spectra and time series.

Every representation is one component (axis: ``"Fx"`` … ``"Mz"``) of one requirement item, a frozen
dataclass holding only Python floats, ints, strings and tuples, with a ``kind`` string and a lossless
``to_dict()`` / ``from_dict()`` (JSON types only; a float goes through :mod:`json` unchanged because its
``repr`` is the shortest text that reads back to the same double). Non-finite numbers are refused so the
dicts stay standard JSON.

================================ ============================================= =========================
kind                             what it stores                                source
================================ ============================================= =========================
``line_spectrum``                f_k [Hz], A_k [unit], optional φ_k [rad] and  §6.3.1.2(1),
                                 what A means ("0-p worst window", "3sigma",   eq. 6.3.1.2-1
                                 "rms")
``continuous_spectrum``          f_i and one of: one-sided PSD [unit²/Hz];     §6.3.1.2(2), §9.2
                                 narrowband RMS per bin [unit rms] with its
                                 Δf; one-sided amplitude |Y(f_i)| [unit 0-p]
                                 per bin of Δf with optional phase ∠Y(f_i)
``sine_series``                  f(t) = Σ A_i sin(ω_i t + φ_i), ω_i [rad/s]    eq. 6.3.2-1
``fourier_series``               f(t) = a_0/2 + Σ a_n cos ω_n t + b_n sin ω_n t eq. 6.3.2-2
                                 with ω_n = 2πn/T
``ideal_waveform``               step a·h(t), impulse a·δ(t), ramp a·t;        §6.3.2, fig. 9.2-3
                                 rectangular / trapezoidal h_D with h_M, τ_M,
                                 τ_0, T (torque = dh_D/dt)
``measured_waveform``            samples + fs, with max and max rate of change §6.3.2 <擾乱時間波形>
``statistics``                   the values of table 6.3.4-1                   §6.3.4
``harmonic_model``               C_i, h_i (Masterson) of a wheel: lines at     App. V, §10.1
                                 h_i·Ω/2π of 0-p amplitude C_i·Ω²
``speed_spectrum``               measured speeds Ω_j [rad/s], one grid f_i and §6.3.1.2(2) at each
                                 per speed a PSD [unit²/Hz] or narrowband RMS  speed; §10.1.3.1,
                                 [unit rms per Δf] row; optional per-speed     fig. 9.2-2 (waterfall)
                                 source (run id)
================================ ============================================= =========================

**Evaluation.** Each representation evaluates to

* *lines* (:meth:`to_lines` → :class:`EvaluatedLines`): line amplitudes, 0-p or rms
  (``rms = 0-p / √2``, the rms of a sine);
* a *binned spectrum* on a frequency grid (:meth:`to_spectrum` → :class:`EvaluatedSpectrum`): the
  one-sided PSD [unit²/Hz] or the narrowband RMS per bin of a stated Δf [unit rms]
  (``sqrt(PSD·Δf)``, eq. 6.3.1.1-11); a line contributes its rms to the bin whose cell
  ``[f_i − Δf/2, f_i + Δf/2)`` holds it (lines in one bin add in power). Lines have no PSD (they are δ
  functions) and continuous spectra have no lines: those requests raise a ``ValueError`` that names both
  quantities;
* a *time series* at ``fs_hz`` for ``duration_s`` (:meth:`to_time_series` →
  :class:`EvaluatedTimeSeries`), with the phases as given or drawn uniformly in [0, 2π) from a recorded
  seed.

Speed-independent representations accept and ignore ``speed_rad_s`` (the result records ``None``); the
harmonic model and the speed spectrum need it (without one they raise a ``ValueError`` that says so). A
speed spectrum is defined at its measured speeds only — between two of them each bin is interpolated
linearly in the power quantity (PSD or rms²), outside them it is refused (:class:`SpeedSpectrum`).

Phase conventions: lines and series sums are sines, ``A sin(2πft + φ)`` (eq. 6.3.1.2-1, 6.3.2-1); the
continuous amplitude/phase series is the cosine form of the one-sided spectrum, ``A cos(2πft + θ)``
(eq. 6.3.1.1-3, θ = arg X(f)).

**Fourier coefficients.** The seed prints ``a_n = (T/2)∫_0^T f cos ω_n t dt``; the Fourier series of
eq. 6.3.2-2 needs ``a_n = (2/T)∫_0^T f cos ω_n t dt`` (and the same for ``b_n``) — an OCR/typesetting slip,
corrected here (:meth:`FourierSeries.from_samples`). §9.2's table writes the series as
``a_n sin + b_n cos``, swapping the names; eq. 6.3.2-2 (``a_n cos + b_n sin``) is followed.

**The package**, one idea a module:

====================== ===============================================================================
module                 what it holds
====================== ===============================================================================
``quantities``         the quantity kinds and :class:`SpectralQuantity` (what a number is, its unit)
``schema``             the dict version, the kind check, :class:`VariationRecord` (§6.3.5), speed ranges
``evaluated``          :class:`EvaluatedLines` / :class:`EvaluatedSpectrum` / :class:`EvaluatedTimeSeries`
                       and the conversions between quantities
``adapters``           representations from analysis results (a Welch PSD, a line table)
``synthesis``          sums of sines as time series and narrowband spectra (shared by line-based kinds)
``line_spectrum``      :class:`LineSpectrum`
``continuous``         :class:`ContinuousSpectrum`
``series``             :class:`SineSeries`, :class:`FourierSeries`
``waveforms``          :class:`IdealWaveformModel`, :class:`MeasuredWaveform`
``statistics``         :class:`StatisticsModel`
``harmonic``           :class:`HarmonicModel`
``speed_spectrum``     :class:`SpeedSpectrum`
``wheel_model``        :class:`WheelAnalyticalModel` (App. V)
``gyro_lines``         :class:`IsolatedGyroLines` (§10.2)
``cryocooler_pair``    :class:`CryocoolerPairModel` (§10.3)
``stepper_drive``      :class:`StepperDriveModel` (§10.4)
``dynamics_fields``    what each field of a dynamics-model kind means
``registry``           the explicit list of kinds and :func:`representation_from_dict`
====================== ===============================================================================

Input checks come from :mod:`dmhub.science.validate`, unit conversions from :mod:`dmhub.science.units`.
"""

from __future__ import annotations

from dmhub.science.representations.adapters import lines_from_table, spectrum_from_psd
from dmhub.science.representations.continuous import ContinuousSpectrum
from dmhub.science.representations.cryocooler_pair import CryocoolerPairModel
from dmhub.science.representations.dynamics_fields import FIELD_DESCRIPTIONS
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    convert_lines,
    convert_spectrum,
    lines_to_narrowband,
)
from dmhub.science.representations.gyro_lines import IsolatedGyroLines
from dmhub.science.representations.harmonic import HarmonicModel
from dmhub.science.representations.line_spectrum import LineSpectrum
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
from dmhub.science.representations.schema import SCHEMA_VERSION, VariationRecord, speed_in_range
from dmhub.science.representations.series import FourierSeries, SineSeries
from dmhub.science.representations.speed_spectrum import SpeedSpectrum
from dmhub.science.representations.statistics import StatisticsModel
from dmhub.science.representations.stepper_drive import StepperDriveModel
from dmhub.science.representations.waveforms import IdealWaveformModel, MeasuredWaveform
from dmhub.science.representations.wheel_model import WHEEL_AXES, WheelAnalyticalModel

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
