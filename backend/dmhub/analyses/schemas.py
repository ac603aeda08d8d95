"""Parameters of the analysis job kinds and the results API's bodies.

Every parameter model is validated by the jobs API *before* a job exists, so a bad value answers 422 with
the field named (``["body", "params", "overlap"]``). Checks that need the recording (segment longer than
the record, a frequency above Nyquist, unknown channel names, a background run of another equipment) are
made by each kind's ``prepare`` with the same locations (:mod:`dmhub.analyses.kinds`).

Units are in the field names (``_hz``, ``_s``, ``_rpm``, ``_db``); frequencies are in Hz, speeds at the API
in rpm (stored and computed in rad/s).
"""

from __future__ import annotations

import math
import uuid
from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    SerializerFunctionWrapHandler,
    ValidationInfo,
    field_validator,
    model_serializer,
    model_validator,
)

from dmhub.core.bounds import MAX_FREQUENCY_HZ
from dmhub.core.paging import Page
from dmhub.equipment.schemas import EquipmentKind
from dmhub.measurements.schemas import Method
from dmhub.science.spectra import AverageName
from dmhub.science.windows import WindowName

AnalysisKind = Literal["spectrum", "statistics", "waterfall", "spectrogram", "lines", "transfer"]
ANALYSIS_KINDS: tuple[str, ...] = ("spectrum", "statistics", "waterfall", "spectrogram", "lines", "transfer")

ChannelName = Annotated[str, Field(min_length=1, max_length=128)]
Vector3 = Annotated[list[float], Field(min_length=3, max_length=3)]


class _Params(BaseModel):
    model_config = ConfigDict(extra="forbid")


class PreprocessingParams(_Params):
    """§8.2 [3]: ① mean removal, ② least-squares trend removal, then zero-phase Butterworth filters.

    ``None`` takes the default of the equipment kind (:mod:`dmhub.analyses.defaults`); the defaults used
    are recorded in the result's ``resolved`` parameters."""

    remove_mean: bool | None = Field(default=None, description="① subtract the mean of each channel")
    detrend_order: int | None = Field(
        default=None, ge=0, le=5, description="② remove a least-squares polynomial trend of this order"
    )
    highpass_hz: float | None = Field(default=None, gt=0, description="zero-phase high-pass cut-off [Hz]")
    lowpass_hz: float | None = Field(default=None, gt=0, description="zero-phase low-pass cut-off [Hz]")
    filter_order: int | None = Field(
        default=None, ge=1, le=16, description="Butterworth order of the filters (default 8 low, 4 high)"
    )


class SpectralParams(_Params):
    """Segment grid and window of the Welch / periodogram estimate (App. VI.2). Give at most one of
    ``resolution_hz``, ``segment_s`` and ``segment_samples``."""

    window: WindowName | None = Field(default=None, description="window of table VI.1-1")
    resolution_hz: float | None = Field(
        default=None, gt=0, description="frequency resolution 1/T_segment [Hz] (segment = 1/resolution)"
    )
    segment_s: float | None = Field(default=None, gt=0, description="segment duration t_ave [s]")
    segment_samples: int | None = Field(default=None, ge=2, le=2**31, description="segment length [samples]")
    overlap: float | None = Field(default=None, ge=0, lt=1, description="overlap ratio r, 0 <= r < 1")
    nfft: int | None = Field(default=None, ge=2, le=2**40, description="FFT length >= segment (zero padding)")
    zero_pad_pow2: bool | None = Field(
        default=None, description="zero-pad each segment to the next power of two"
    )
    average: AverageName = Field(default="mean", description="segment averaging")


class RecordingInput(_Params):
    recording_id: uuid.UUID = Field(description="the recording to analyse")
    channels: list[ChannelName] | None = Field(
        default=None,
        min_length=1,
        description="channels to analyse (default: every force/torque/motion channel)",
    )


#: S/N [dB] a bin or line needs above the background to be assessable, when none is given (§7.3.1 practice).
DEFAULT_SNR_THRESHOLD_DB = 6.0


class BackgroundParams(_Params):
    """Background-noise runs of the same equipment to compare the operating spectrum with (§7.3.1): the S/N
    per bin and whether it reaches ``snr_threshold_db`` (default 6 dB, the manual's practice). Shared by
    ``spectrum`` and ``lines``; checked by :func:`dmhub.analyses.kinds.background_runs`."""

    background_run_ids: list[uuid.UUID] = Field(
        default_factory=list, max_length=16, description="background-noise runs of the same equipment"
    )
    use_linked_backgrounds: bool = Field(
        default=False,
        description="add the run's own background runs (background_before_id / background_after_id)",
    )
    snr_threshold_db: float = Field(
        default=DEFAULT_SNR_THRESHOLD_DB,
        ge=-100,
        le=200,
        description="S/N a bin needs to be assessable against the background runs [dB] (default 6 dB)",
    )


JigCorrectionMode = Literal["matrix", "per-axis-gain"]
JIG_CORRECTION_MODES = (
    "matrix: S_WW = Q S_FF Qᴴ on the 6×6 cross-spectral matrix; per-axis-gain: |Q_ii|² on each axis's PSD "
    "(the paddle-drive case, §10.4.3.3)"
)


class SpectrumParams(BackgroundParams, RecordingInput, PreprocessingParams, SpectralParams):
    """``spectrum``: PSD, narrowband RMS, amplitude and relative phase per channel (§6.3.1.1), optionally
    against background runs of the same equipment (§7.3.1)."""

    phase: bool = Field(default=True, description="also compute the relative phase spectrum")
    reference_hz: float | None = Field(
        default=None, ge=0, description="phase reference f_b [Hz]; default the PSD maximum per channel"
    )
    jig_correction_id: uuid.UUID | None = Field(
        default=None,
        description="a stored jig correction Q(ω) = S·R#(ω) of the recording's equipment (uploaded FRF set, "
        "§7.2.1.1(2)) applied to the six interface channels Fx, Fy, Fz, Mx, My, Mz; bins outside Q's "
        "frequency range are left uncorrected and flagged (jig_corrected)",
    )
    jig_correction: JigCorrectionMode | None = Field(
        default=None,
        description="with jig_correction_id (default matrix): " + JIG_CORRECTION_MODES,
    )
    cross_spectra: bool = Field(
        default=False,
        description="also compute the n×n cross-spectral matrix of the channels (one-sided, ⟨X_i*·X_j⟩, on "
        "the PSD's grid; mean averaging, no jig correction)",
    )

    @field_validator("jig_correction")
    @classmethod
    def _mode_needs_a_correction(
        cls, value: JigCorrectionMode | None, info: ValidationInfo
    ) -> JigCorrectionMode | None:
        if value is not None and info.data.get("jig_correction_id") is None:
            raise ValueError("jig_correction applies only with jig_correction_id (the stored Q to apply)")
        return value

    @model_serializer(mode="wrap")
    def _without_unused_jig_fields(self, handler: SerializerFunctionWrapHandler) -> dict[str, Any]:
        """Without a jig correction the parameters are dumped as before these fields existed, so the
        stored parameters (and the result blob's bytes) of a plain spectrum do not change."""
        data: dict[str, Any] = handler(self)
        if self.jig_correction_id is None:
            data.pop("jig_correction_id", None)
            data.pop("jig_correction", None)
        if not self.cross_spectra:
            data.pop("cross_spectra", None)
        return data


class StatisticsParams(RecordingInput, PreprocessingParams):
    """``statistics``: table 6.3.4-1 per channel, whole record and moving window. No preprocessing unless
    asked for (removing the mean would erase statistic ①)."""

    sigma_form: Literal["time-series", "set"] = "time-series"
    time_rate_fraction: float = Field(default=0.997, gt=0, lt=1)
    spike_method: Literal["none", "hampel", "mad"] = "none"
    spike_window_s: float | None = Field(default=None, gt=0)
    spike_threshold_sigma: float = Field(default=5.0, gt=0)
    spike_scope: Literal["peaks", "all"] = "peaks"
    moving_window_s: float | None = Field(
        default=1.0, gt=0, description="moving-window length [s]; null for the whole record only"
    )
    moving_step_s: float | None = Field(default=None, gt=0, description="step [s]; default half the window")


class WaterfallParams(PreprocessingParams, SpectralParams):
    """``waterfall``: spectra stacked against speed (§10.1.3.1, fig. 9.2-2) from constant-speed runs (speeds
    from the run conditions) or from one run-up / coast-down run (speed channel or tach pulses)."""

    run_ids: list[uuid.UUID] | None = Field(
        default=None, min_length=1, max_length=200, description="constant-speed runs of one equipment"
    )
    run_id: uuid.UUID | None = Field(default=None, description="one run-up / coast-down run")
    speed_channel: ChannelName | None = Field(default=None, description="channel with the speed [rad/s]")
    tach_channel: ChannelName | None = Field(default=None, description="channel with the tach pulses")
    pulses_per_rev: int = Field(default=1, ge=1, le=10000)
    tach_threshold: float | None = Field(
        default=None, description="tach level of a pulse edge (default midway between min and max)"
    )
    speed_bin_width_rpm: float = Field(default=60.0, gt=0, description="speed bin width [rpm]")
    channels: list[ChannelName] | None = Field(default=None, min_length=1)
    n_harmonics: int = Field(default=6, ge=1, le=50, description="order lines 1N … n_harmonics·N")
    extra_orders: list[Annotated[float, Field(gt=0)]] = Field(default_factory=list, max_length=50)
    bearing_orders: bool = Field(
        default=True, description="add the bearing orders when the geometry is known"
    )
    phases: bool = Field(
        default=True,
        description="constant-speed runs: fit the phases of the integer orders 1N … n_harmonics·N per run "
        "(against the tach pulses when tach_channel is given, else against the 1N line), kept where the "
        "phase σ is at most phase_max_std_rad",
    )
    phase_max_std_rad: float = Field(
        default=0.1, gt=0, le=math.pi, description="largest phase σ [rad] of a phase that is kept"
    )

    @model_validator(mode="after")
    def _one_source(self) -> WaterfallParams:
        if (self.run_ids is None) == (self.run_id is None):
            raise ValueError("give run_ids (constant-speed runs) or run_id (one run-up/coast-down run)")
        if self.run_id is not None and (self.speed_channel is None) == (self.tach_channel is None):
            raise ValueError("a run-up/coast-down run needs exactly one of speed_channel or tach_channel")
        if self.run_ids is not None and self.speed_channel:
            raise ValueError("speed_channel applies to run_id only; run_ids use the run speeds")
        if self.run_ids is not None and self.tach_channel and not self.phases:
            raise ValueError("with run_ids, tach_channel is the phase reference: it needs phases true")
        return self


class SpectrogramParams(RecordingInput, PreprocessingParams, SpectralParams):
    """``spectrogram``: STFT scaled as a one-sided PSD (table 8.1-1)."""


class LinesParams(BackgroundParams, RecordingInput, PreprocessingParams, SpectralParams):
    """``lines``: the labelled line table per channel (§6.3.1.2(1), §10.1.2.2), optionally with each line's
    S/N against background runs of the same equipment and whether it is assessable (§7.3.1)."""

    prominence_db: float = Field(default=10.0, gt=0, le=200)
    floor_window_hz: float | None = Field(default=None, gt=0)
    half_width_bins: int | None = Field(default=None, ge=1, le=1000)
    refine: Literal["centroid", "parabolic-log"] = "centroid"
    subtract_floor: bool = Field(
        default=True,
        description="take the noise floor under each line off its band power (unbiased amplitude)",
    )
    floor_estimator: Literal["mean", "median"] = Field(
        default="mean",
        description="noise floor: mean of the bins outside the lines (unbiased) or running median (reads low)",
    )
    method: Literal["psd", "lsq"] = Field(
        default="psd",
        description="line amplitudes from the PSD band power, or refined by a least-squares sine fit on the "
        "time data (frequency, amplitude and phase)",
    )
    f_min_hz: float | None = Field(default=None, ge=0)
    f_max_hz: float | None = Field(default=None, gt=0)
    speed_rpm: float | None = Field(
        default=None, description="shaft speed for 1N… and bearing labels [rpm]; default the run's speed"
    )
    n_harmonics: int = Field(default=10, ge=1, le=200)
    tolerance_hz: float | None = Field(default=None, ge=0)
    tolerance_rel: float | None = Field(default=None, ge=0, lt=1)
    sum_difference: bool = True


class JigExcitation(_Params):
    """One hammer / shaker test: a recording with the excitation force at one point along one axis and
    the six dynamometer outputs."""

    recording_id: uuid.UUID
    channel: ChannelName = Field(description="the excitation-force channel of that recording")
    point: int = Field(ge=0, le=63, description="index into points_m")
    axis: Literal["x", "y", "z"]


class JigParams(_Params):
    """Jig / dynamometer correction Q(ω) = S·R#(ω) (§7.2.1.1(2), App. III) from 3N excitation tests."""

    points_m: list[Vector3] = Field(min_length=1, max_length=64, description="excitation points r_i [m]")
    reference_m: Vector3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    excitations: list[JigExcitation] = Field(min_length=3, max_length=192)
    apply_to_recording_id: uuid.UUID | None = Field(
        default=None, description="an operating recording whose spectrum is corrected with Q"
    )
    correction: JigCorrectionMode = Field(default="matrix", description=JIG_CORRECTION_MODES)
    rcond: float = Field(default=1e-10, gt=0, lt=1)


class TransferParams(SpectralParams):
    """``transfer``: H1 FRFs and coherence from excitation to response channels of a recording, and
    optionally the jig correction Q from excitation tests, applied to an operating spectrum."""

    recording_id: uuid.UUID | None = Field(
        default=None, description="recording with excitation and responses"
    )
    excitation_channels: list[ChannelName] | None = Field(default=None, min_length=1, max_length=64)
    response_channels: list[ChannelName] = Field(min_length=1, max_length=64)
    jig: JigParams | None = None

    @model_validator(mode="after")
    def _something_to_do(self) -> TransferParams:
        if self.recording_id is None and self.jig is None:
            raise ValueError("give recording_id with excitation_channels (FRFs), jig, or both")
        if self.recording_id is not None and self.excitation_channels is None:
            raise ValueError("recording_id needs excitation_channels")
        if self.jig is not None and len(self.response_channels) != 6:
            raise ValueError("the jig correction needs the six response channels Fx, Fy, Fz, Mx, My, Mz")
        return self


PARAMS_MODELS: dict[str, type[BaseModel]] = {
    "spectrum": SpectrumParams,
    "statistics": StatisticsParams,
    "waterfall": WaterfallParams,
    "spectrogram": SpectrogramParams,
    "lines": LinesParams,
    "transfer": TransferParams,
}


class ParamBounds(BaseModel):
    """The bounds of a numeric parameter: ``ge`` ≤ x, ``gt`` < x, x ≤ ``le``, x < ``lt`` (absent: none)."""

    ge: float | None = None
    gt: float | None = None
    le: float | None = None
    lt: float | None = None


class AnalysisDefaultsRead(BaseModel):
    """What the server uses for each processing parameter left out (``null``) for one equipment kind and
    measurement method (``analyses/defaults.py``: the case table of DOMAIN.md §4, manual §10), and the
    vocabularies of the analysis forms. A result's ``resolved`` parameters say what was computed."""

    equipment_kind: EquipmentKind
    method: Method | None
    key: str = Field(description="the case's short name: wheel_kistler, wheel_air, iru, drive, other …")
    case: str = Field(description="the case, with the manual's section")
    window: WindowName
    resolution_hz: float | None = Field(description="frequency resolution [Hz]; null when segment_s is set")
    segment_s: float | None = Field(description="segment duration [s]; null when resolution_hz is set")
    overlap: float = Field(ge=0, lt=1)
    zero_pad_pow2: bool = Field(description="zero-pad a default segment to the next power of two")
    remove_mean: bool
    detrend_order: int | None
    lowpass_hz: float | None
    highpass_hz: float | None
    band_hz: list[float | None] = Field(
        min_length=2, max_length=2, description="band of interest [low, high] in Hz, null = open"
    )
    windows: dict[str, list[float]] = Field(
        description="every window of table VI.1-1 with its cosine coefficients a0, a1, …"
    )
    averages: list[AverageName]
    params: dict[str, list[str]] = Field(
        description="the parameter fields of each analysis kind (nothing else may be sent in its params)"
    )
    param_defaults: dict[str, dict[str, Any]] = Field(
        description="per analysis kind: field → the default of the kind's parameter model (null: the "
        "processing default above applies); fields without one are required"
    )
    param_bounds: dict[str, dict[str, ParamBounds]] = Field(
        description="per analysis kind: field → the bounds the server checks (ge, gt, le, lt)"
    )
    param_choices: dict[str, dict[str, list[str]]] = Field(
        description="per analysis kind: field → the values it may take (a closed vocabulary)"
    )


# --- results API ---------------------------------------------------------------------------------------


class InputRead(BaseModel):
    kind: str
    id: uuid.UUID
    sha256: str


class AnalysisListItem(BaseModel):
    model_config = ConfigDict(from_attributes=True)

    id: uuid.UUID
    project_id: uuid.UUID
    equipment_id: uuid.UUID
    organisation_id: uuid.UUID
    kind: AnalysisKind
    job_id: uuid.UUID | None
    result_sha256: str = Field(description="SHA-256 of the HDF5 result blob")
    result_size_bytes: int
    software_version: str
    created_at: datetime


class AnalysisPage(Page[AnalysisListItem]):
    """A page of analysis results."""


class AnalysisRead(AnalysisListItem):
    params: dict[str, Any] = Field(description="the parameters as requested (validated)")
    resolved: dict[str, Any] = Field(
        description="the parameters actually used: defaults of the equipment kind filled in, run speeds"
    )
    inputs: list[InputRead] = Field(description="recordings read, with the SHA-256 of their blobs")
    summary: dict[str, Any] = Field(description="small results, values with their units")
    tables: dict[str, list[str]] = Field(description="array tables of the result (data?table=…)")


class DesignRequest(BaseModel):
    """Processing design of §8.2 [1] (eqs. 8.2-1 … 8.2-6)."""

    model_config = ConfigDict(extra="forbid")

    f_high_hz: float = Field(
        ge=1e-3, le=MAX_FREQUENCY_HZ, description="highest frequency of interest f_h [Hz]"
    )
    accuracy: float = Field(ge=1e-3, le=1, description="required normalised random error σ/m (0.1 = 10 %)")
    effective_bandwidth_hz: float = Field(
        ge=1e-4, le=MAX_FREQUENCY_HZ, description="effective bandwidth B_e [Hz]"
    )
    fs_hz: float | None = Field(
        default=None, gt=0, le=10 * MAX_FREQUENCY_HZ, description="sampling frequency [Hz] (> 2 f_h)"
    )
    sampling_margin: float | None = Field(
        default=None, gt=2, le=1e3, description="fs / f_h when fs_hz is not given"
    )


class DesignRead(BaseModel):
    f_high_hz: float
    accuracy: float
    effective_bandwidth_hz: float
    fs_hz: float
    dt_s: float
    sampling_margin: float
    record_s: float = Field(description="T = 1/(B_e (σ/m)²) (eq. 8.2-4) [s]")
    recorded_s: float = Field(description="N Δt actually recorded [s]")
    n_samples: int = Field(description="N = T/Δt (eq. 8.2-5)")
    n_zeros: int = Field(description="L: zeros to the next power of two")
    nfft: int
    smoothing_n: int = Field(description="n of eq. 8.2-6 (2n+1 estimates averaged, eq. 8.2-7)")
    smoothing_count: int
    bin_width_hz: float
    achieved_bandwidth_hz: float
    achieved_accuracy: float
    equations: list[str]
