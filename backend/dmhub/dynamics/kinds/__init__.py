"""The dynamics job kinds (issue 8): ``wheel_fit``, ``gyro_validity`` and ``dynamics_evaluate``.

``wheel_fit`` identifies the empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) of every component
from a waterfall of constant-speed runs (:func:`dmhub.science.dynamics.wheel.fit_harmonic_model`) and the
static and dynamic imbalance from the 1N lines (:func:`~dmhub.science.dynamics.wheel.imbalance_from_1n_lines`,
U_s = F/Ω², U_d = T/Ω², Ω in rad/s; kg m and kg m², also g·cm and g·cm²). Its input is a ``waterfall``
analysis (read from its immutable result blob) or the runs themselves (the waterfall is then computed in the
job, with the analyses' preprocessing and spectral defaults of the equipment kind).

``gyro_validity`` maps E_s of Craig's linear gyro solution (TM-568 eq. 3.5) over φ₀ × f for each axis angle
β (:func:`dmhub.science.dynamics.gyro.validity_map`), reporting progress after every grid point; its figure
is the heatmap of :func:`dmhub.figures.gyro.validity_figure`.

``dynamics_evaluate`` evaluates a representation (any kind of §6.3 or a dynamics model) or the axes of a
disturbance-model version with the science's own ``to_time_series`` / ``to_spectrum`` / ``to_lines`` — the
numbers of the instant ``POST …/dynamics/evaluate`` at the same parameters, bit for bit — for what is too
large for it (:data:`~dmhub.dynamics.schemas.JOB_SERIES_SAMPLES` samples,
:data:`~dmhub.dynamics.schemas.JOB_SPECTRUM_BINS` bins). The request is checked by evaluating a few samples
and bins of every axis (so the science's refusals are 422s naming the field, not failed jobs); the job
reports progress before every axis × output and, while one science call runs (the stepper drive integrates
sample by sample, about 7 s per million samples), checks for a cancel request every 0.2 s
(:func:`interruptible`). Result tables: ``time_series`` (channel × ``time_s``), ``spectrum`` (channel ×
``freq_hz``, NaN where the representation does not define it) and ``lines`` (one row per line: channel,
freq_hz, amplitude, phase_rad, label, unit); the summary has per axis the rms, extremes, phase source and
seed, the spectrum's maximum and the number of lines.

All store their arrays as one deterministic HDF5 blob in the layout of :mod:`dmhub.analyses.results` and a
:class:`~dmhub.dynamics.models.DynamicsResult` row written by ``commit`` in the transaction that marks the
job succeeded (its scope — project, equipment, organisation — is the job's).
"""

from __future__ import annotations

from dmhub.jobs.registry import JobKind, register

from ..schemas import DynamicsEvaluateParams, GyroValidityParams, WheelFitParams
from .common import EVALUATE_KIND
from .evaluate import interruptible, prepare_dynamics_evaluate, run_dynamics_evaluate
from .gyro_validity import prepare_gyro_validity, run_gyro_validity
from .wheel_fit import Waterfall, prepare_wheel_fit, run_wheel_fit, wheel_fit_result

KINDS = (
    JobKind(
        "wheel_fit",
        WheelFitParams,
        prepare_wheel_fit,
        run_wheel_fit,
        "harmonic model (h_i, C_i) per component and static / dynamic imbalance from a waterfall",
    ),
    JobKind(
        "gyro_validity",
        GyroValidityParams,
        prepare_gyro_validity,
        run_gyro_validity,
        "E_s of Craig's linear gyro solution over φ₀ × f for each β (TM-568)",
    ),
    JobKind(
        EVALUATE_KIND,
        DynamicsEvaluateParams,
        prepare_dynamics_evaluate,
        run_dynamics_evaluate,
        "a representation or a disturbance-model version evaluated to a long time series, a spectrum "
        "and / or lines",
    ),
)
for _kind in KINDS:
    register(_kind)


__all__ = [
    "KINDS",
    "Waterfall",
    "interruptible",
    "run_dynamics_evaluate",
    "run_gyro_validity",
    "wheel_fit_result",
]
