from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.wheel_fit_params_average import WheelFitParamsAverage
from ..models.wheel_fit_params_mode_gain import WheelFitParamsModeGain
from ..models.wheel_fit_params_mode_model import WheelFitParamsModeModel
from ..models.wheel_fit_params_window_type_0 import WheelFitParamsWindowType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="WheelFitParams")


@_attrs_define
class WheelFitParams:
    """``wheel_fit``: the empirical harmonic model m(t) = Σ C_i·Ω²·sin(h_i·Ω·t + φ_i) per component and the
    static / dynamic imbalance from a waterfall of constant-speed runs (App. V, §10.1.2).

    Give ``waterfall_analysis_id`` (a ``waterfall`` analysis of the equipment) or ``run_ids`` (constant-speed
    runs; the waterfall is then computed in the job with the preprocessing and spectral parameters, which
    take the defaults of the equipment kind when left out).

        Attributes:
            window (None | Unset | WheelFitParamsWindowType0): window of table VI.1-1
            resolution_hz (float | None | Unset): frequency resolution 1/T_segment [Hz] (segment = 1/resolution)
            segment_s (float | None | Unset): segment duration t_ave [s]
            segment_samples (int | None | Unset): segment length [samples]
            overlap (float | None | Unset): overlap ratio r, 0 <= r < 1
            nfft (int | None | Unset): FFT length >= segment (zero padding)
            zero_pad_pow2 (bool | None | Unset): zero-pad each segment to the next power of two
            average (WheelFitParamsAverage | Unset): segment averaging Default: WheelFitParamsAverage.MEAN.
            remove_mean (bool | None | Unset): ① subtract the mean of each channel
            detrend_order (int | None | Unset): ② remove a least-squares polynomial trend of this order
            highpass_hz (float | None | Unset): zero-phase high-pass cut-off [Hz]
            lowpass_hz (float | None | Unset): zero-phase low-pass cut-off [Hz]
            filter_order (int | None | Unset): Butterworth order of the filters (default 8 low, 4 high)
            waterfall_analysis_id (None | Unset | UUID): a waterfall analysis
            run_ids (list[UUID] | None | Unset): constant-speed runs of one equipment
            components (list[str] | None | Unset): channels to fit (default every force / torque channel of the waterfall)
            mode_freq_hz (list[float] | Unset): structural modes whose crossings are excluded [Hz]
            mode_tolerance (float | Unset): relative half-width of the band excluded around each mode Default: 0.1.
            detection_snr (float | Unset): peak height over the median floor Default: 10.0.
            line_half_width_bins (int | Unset): bins each side of a line Default: 3.
            floor_half_width_bins (int | Unset): bins of the floor median Default: 25.
            cluster_tolerance (float | Unset): relative h clustering width Default: 0.01.
            min_runs (int | Unset): runs a ridge must be seen in Default: 3.
            h_min (float | Unset): lowest harmonic number searched Default: 0.1.
            h_max (float | None | Unset): highest harmonic number searched
            noise_floor_correction (bool | Unset): subtract the floor from the band power Default: True.
            mode_model (WheelFitParamsModeModel | Unset): structural modes in the harmonic fit: auto = detect amplification
                shared by the harmonics and fit A = C·Ω²·Π|G| jointly when found (exactly the Ω² fit otherwise; declared modes
                are still excluded); fit = fit the declared mode_freq_hz as start values (or detect); exclude = only exclude the
                crossings of the declared modes (the fit before issue #20) Default: WheelFitParamsModeModel.AUTO.
            mode_gain (WheelFitParamsModeGain | Unset): gain shape of a mode: 1/(1 − r² + 2jζr) or (1 + 2jζr)/(1 − r² +
                2jζr), r = f/f_n Default: WheelFitParamsModeGain.COMPLIANCE.
            max_modes (int | Unset): most structural modes detected per component Default: 2.
            whirl_inertia_ratios (list[float] | Unset): I_zz/I_rr start values: also try each detected mode as a rocking
                whirl branch (App. V)
            static_imbalance_components (list[str] | Unset): radial force channels whose 1N lines give U_s (those present
                are used)
            dynamic_imbalance_components (list[str] | Unset): radial torque channels whose 1N lines give U_d (those present
                are used)
    """

    window: None | Unset | WheelFitParamsWindowType0 = UNSET
    resolution_hz: float | None | Unset = UNSET
    segment_s: float | None | Unset = UNSET
    segment_samples: int | None | Unset = UNSET
    overlap: float | None | Unset = UNSET
    nfft: int | None | Unset = UNSET
    zero_pad_pow2: bool | None | Unset = UNSET
    average: WheelFitParamsAverage | Unset = WheelFitParamsAverage.MEAN
    remove_mean: bool | None | Unset = UNSET
    detrend_order: int | None | Unset = UNSET
    highpass_hz: float | None | Unset = UNSET
    lowpass_hz: float | None | Unset = UNSET
    filter_order: int | None | Unset = UNSET
    waterfall_analysis_id: None | Unset | UUID = UNSET
    run_ids: list[UUID] | None | Unset = UNSET
    components: list[str] | None | Unset = UNSET
    mode_freq_hz: list[float] | Unset = UNSET
    mode_tolerance: float | Unset = 0.1
    detection_snr: float | Unset = 10.0
    line_half_width_bins: int | Unset = 3
    floor_half_width_bins: int | Unset = 25
    cluster_tolerance: float | Unset = 0.01
    min_runs: int | Unset = 3
    h_min: float | Unset = 0.1
    h_max: float | None | Unset = UNSET
    noise_floor_correction: bool | Unset = True
    mode_model: WheelFitParamsModeModel | Unset = WheelFitParamsModeModel.AUTO
    mode_gain: WheelFitParamsModeGain | Unset = WheelFitParamsModeGain.COMPLIANCE
    max_modes: int | Unset = 2
    whirl_inertia_ratios: list[float] | Unset = UNSET
    static_imbalance_components: list[str] | Unset = UNSET
    dynamic_imbalance_components: list[str] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        window: None | str | Unset
        if isinstance(self.window, Unset):
            window = UNSET
        elif isinstance(self.window, WheelFitParamsWindowType0):
            window = self.window.value
        else:
            window = self.window

        resolution_hz: float | None | Unset
        if isinstance(self.resolution_hz, Unset):
            resolution_hz = UNSET
        else:
            resolution_hz = self.resolution_hz

        segment_s: float | None | Unset
        if isinstance(self.segment_s, Unset):
            segment_s = UNSET
        else:
            segment_s = self.segment_s

        segment_samples: int | None | Unset
        if isinstance(self.segment_samples, Unset):
            segment_samples = UNSET
        else:
            segment_samples = self.segment_samples

        overlap: float | None | Unset
        if isinstance(self.overlap, Unset):
            overlap = UNSET
        else:
            overlap = self.overlap

        nfft: int | None | Unset
        if isinstance(self.nfft, Unset):
            nfft = UNSET
        else:
            nfft = self.nfft

        zero_pad_pow2: bool | None | Unset
        if isinstance(self.zero_pad_pow2, Unset):
            zero_pad_pow2 = UNSET
        else:
            zero_pad_pow2 = self.zero_pad_pow2

        average: str | Unset = UNSET
        if not isinstance(self.average, Unset):
            average = self.average.value

        remove_mean: bool | None | Unset
        if isinstance(self.remove_mean, Unset):
            remove_mean = UNSET
        else:
            remove_mean = self.remove_mean

        detrend_order: int | None | Unset
        if isinstance(self.detrend_order, Unset):
            detrend_order = UNSET
        else:
            detrend_order = self.detrend_order

        highpass_hz: float | None | Unset
        if isinstance(self.highpass_hz, Unset):
            highpass_hz = UNSET
        else:
            highpass_hz = self.highpass_hz

        lowpass_hz: float | None | Unset
        if isinstance(self.lowpass_hz, Unset):
            lowpass_hz = UNSET
        else:
            lowpass_hz = self.lowpass_hz

        filter_order: int | None | Unset
        if isinstance(self.filter_order, Unset):
            filter_order = UNSET
        else:
            filter_order = self.filter_order

        waterfall_analysis_id: None | str | Unset
        if isinstance(self.waterfall_analysis_id, Unset):
            waterfall_analysis_id = UNSET
        elif isinstance(self.waterfall_analysis_id, UUID):
            waterfall_analysis_id = str(self.waterfall_analysis_id)
        else:
            waterfall_analysis_id = self.waterfall_analysis_id

        run_ids: list[str] | None | Unset
        if isinstance(self.run_ids, Unset):
            run_ids = UNSET
        elif isinstance(self.run_ids, list):
            run_ids = []
            for run_ids_type_0_item_data in self.run_ids:
                run_ids_type_0_item = str(run_ids_type_0_item_data)
                run_ids.append(run_ids_type_0_item)

        else:
            run_ids = self.run_ids

        components: list[str] | None | Unset
        if isinstance(self.components, Unset):
            components = UNSET
        elif isinstance(self.components, list):
            components = self.components

        else:
            components = self.components

        mode_freq_hz: list[float] | Unset = UNSET
        if not isinstance(self.mode_freq_hz, Unset):
            mode_freq_hz = self.mode_freq_hz

        mode_tolerance = self.mode_tolerance

        detection_snr = self.detection_snr

        line_half_width_bins = self.line_half_width_bins

        floor_half_width_bins = self.floor_half_width_bins

        cluster_tolerance = self.cluster_tolerance

        min_runs = self.min_runs

        h_min = self.h_min

        h_max: float | None | Unset
        if isinstance(self.h_max, Unset):
            h_max = UNSET
        else:
            h_max = self.h_max

        noise_floor_correction = self.noise_floor_correction

        mode_model: str | Unset = UNSET
        if not isinstance(self.mode_model, Unset):
            mode_model = self.mode_model.value

        mode_gain: str | Unset = UNSET
        if not isinstance(self.mode_gain, Unset):
            mode_gain = self.mode_gain.value

        max_modes = self.max_modes

        whirl_inertia_ratios: list[float] | Unset = UNSET
        if not isinstance(self.whirl_inertia_ratios, Unset):
            whirl_inertia_ratios = self.whirl_inertia_ratios

        static_imbalance_components: list[str] | Unset = UNSET
        if not isinstance(self.static_imbalance_components, Unset):
            static_imbalance_components = self.static_imbalance_components

        dynamic_imbalance_components: list[str] | Unset = UNSET
        if not isinstance(self.dynamic_imbalance_components, Unset):
            dynamic_imbalance_components = self.dynamic_imbalance_components

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if window is not UNSET:
            field_dict["window"] = window
        if resolution_hz is not UNSET:
            field_dict["resolution_hz"] = resolution_hz
        if segment_s is not UNSET:
            field_dict["segment_s"] = segment_s
        if segment_samples is not UNSET:
            field_dict["segment_samples"] = segment_samples
        if overlap is not UNSET:
            field_dict["overlap"] = overlap
        if nfft is not UNSET:
            field_dict["nfft"] = nfft
        if zero_pad_pow2 is not UNSET:
            field_dict["zero_pad_pow2"] = zero_pad_pow2
        if average is not UNSET:
            field_dict["average"] = average
        if remove_mean is not UNSET:
            field_dict["remove_mean"] = remove_mean
        if detrend_order is not UNSET:
            field_dict["detrend_order"] = detrend_order
        if highpass_hz is not UNSET:
            field_dict["highpass_hz"] = highpass_hz
        if lowpass_hz is not UNSET:
            field_dict["lowpass_hz"] = lowpass_hz
        if filter_order is not UNSET:
            field_dict["filter_order"] = filter_order
        if waterfall_analysis_id is not UNSET:
            field_dict["waterfall_analysis_id"] = waterfall_analysis_id
        if run_ids is not UNSET:
            field_dict["run_ids"] = run_ids
        if components is not UNSET:
            field_dict["components"] = components
        if mode_freq_hz is not UNSET:
            field_dict["mode_freq_hz"] = mode_freq_hz
        if mode_tolerance is not UNSET:
            field_dict["mode_tolerance"] = mode_tolerance
        if detection_snr is not UNSET:
            field_dict["detection_snr"] = detection_snr
        if line_half_width_bins is not UNSET:
            field_dict["line_half_width_bins"] = line_half_width_bins
        if floor_half_width_bins is not UNSET:
            field_dict["floor_half_width_bins"] = floor_half_width_bins
        if cluster_tolerance is not UNSET:
            field_dict["cluster_tolerance"] = cluster_tolerance
        if min_runs is not UNSET:
            field_dict["min_runs"] = min_runs
        if h_min is not UNSET:
            field_dict["h_min"] = h_min
        if h_max is not UNSET:
            field_dict["h_max"] = h_max
        if noise_floor_correction is not UNSET:
            field_dict["noise_floor_correction"] = noise_floor_correction
        if mode_model is not UNSET:
            field_dict["mode_model"] = mode_model
        if mode_gain is not UNSET:
            field_dict["mode_gain"] = mode_gain
        if max_modes is not UNSET:
            field_dict["max_modes"] = max_modes
        if whirl_inertia_ratios is not UNSET:
            field_dict["whirl_inertia_ratios"] = whirl_inertia_ratios
        if static_imbalance_components is not UNSET:
            field_dict["static_imbalance_components"] = static_imbalance_components
        if dynamic_imbalance_components is not UNSET:
            field_dict["dynamic_imbalance_components"] = dynamic_imbalance_components

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)

        def _parse_window(data: object) -> None | Unset | WheelFitParamsWindowType0:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                window_type_0 = WheelFitParamsWindowType0(data)

                return window_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WheelFitParamsWindowType0, data)

        window = _parse_window(d.pop("window", UNSET))

        def _parse_resolution_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resolution_hz = _parse_resolution_hz(d.pop("resolution_hz", UNSET))

        def _parse_segment_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        segment_s = _parse_segment_s(d.pop("segment_s", UNSET))

        def _parse_segment_samples(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        segment_samples = _parse_segment_samples(d.pop("segment_samples", UNSET))

        def _parse_overlap(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        overlap = _parse_overlap(d.pop("overlap", UNSET))

        def _parse_nfft(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        nfft = _parse_nfft(d.pop("nfft", UNSET))

        def _parse_zero_pad_pow2(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        zero_pad_pow2 = _parse_zero_pad_pow2(d.pop("zero_pad_pow2", UNSET))

        _average = d.pop("average", UNSET)
        average: WheelFitParamsAverage | Unset
        if isinstance(_average, Unset):
            average = UNSET
        else:
            average = WheelFitParamsAverage(_average)

        def _parse_remove_mean(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        remove_mean = _parse_remove_mean(d.pop("remove_mean", UNSET))

        def _parse_detrend_order(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        detrend_order = _parse_detrend_order(d.pop("detrend_order", UNSET))

        def _parse_highpass_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        highpass_hz = _parse_highpass_hz(d.pop("highpass_hz", UNSET))

        def _parse_lowpass_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        lowpass_hz = _parse_lowpass_hz(d.pop("lowpass_hz", UNSET))

        def _parse_filter_order(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        filter_order = _parse_filter_order(d.pop("filter_order", UNSET))

        def _parse_waterfall_analysis_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                waterfall_analysis_id_type_0 = UUID(data)

                return waterfall_analysis_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        waterfall_analysis_id = _parse_waterfall_analysis_id(
            d.pop("waterfall_analysis_id", UNSET)
        )

        def _parse_run_ids(data: object) -> list[UUID] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                run_ids_type_0 = []
                _run_ids_type_0 = data
                for run_ids_type_0_item_data in _run_ids_type_0:
                    run_ids_type_0_item = UUID(run_ids_type_0_item_data)

                    run_ids_type_0.append(run_ids_type_0_item)

                return run_ids_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[UUID] | None | Unset, data)

        run_ids = _parse_run_ids(d.pop("run_ids", UNSET))

        def _parse_components(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                components_type_0 = cast(list[str], data)

                return components_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        components = _parse_components(d.pop("components", UNSET))

        mode_freq_hz = cast(list[float], d.pop("mode_freq_hz", UNSET))

        mode_tolerance = d.pop("mode_tolerance", UNSET)

        detection_snr = d.pop("detection_snr", UNSET)

        line_half_width_bins = d.pop("line_half_width_bins", UNSET)

        floor_half_width_bins = d.pop("floor_half_width_bins", UNSET)

        cluster_tolerance = d.pop("cluster_tolerance", UNSET)

        min_runs = d.pop("min_runs", UNSET)

        h_min = d.pop("h_min", UNSET)

        def _parse_h_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        h_max = _parse_h_max(d.pop("h_max", UNSET))

        noise_floor_correction = d.pop("noise_floor_correction", UNSET)

        _mode_model = d.pop("mode_model", UNSET)
        mode_model: WheelFitParamsModeModel | Unset
        if isinstance(_mode_model, Unset):
            mode_model = UNSET
        else:
            mode_model = WheelFitParamsModeModel(_mode_model)

        _mode_gain = d.pop("mode_gain", UNSET)
        mode_gain: WheelFitParamsModeGain | Unset
        if isinstance(_mode_gain, Unset):
            mode_gain = UNSET
        else:
            mode_gain = WheelFitParamsModeGain(_mode_gain)

        max_modes = d.pop("max_modes", UNSET)

        whirl_inertia_ratios = cast(list[float], d.pop("whirl_inertia_ratios", UNSET))

        static_imbalance_components = cast(
            list[str], d.pop("static_imbalance_components", UNSET)
        )

        dynamic_imbalance_components = cast(
            list[str], d.pop("dynamic_imbalance_components", UNSET)
        )

        wheel_fit_params = cls(
            window=window,
            resolution_hz=resolution_hz,
            segment_s=segment_s,
            segment_samples=segment_samples,
            overlap=overlap,
            nfft=nfft,
            zero_pad_pow2=zero_pad_pow2,
            average=average,
            remove_mean=remove_mean,
            detrend_order=detrend_order,
            highpass_hz=highpass_hz,
            lowpass_hz=lowpass_hz,
            filter_order=filter_order,
            waterfall_analysis_id=waterfall_analysis_id,
            run_ids=run_ids,
            components=components,
            mode_freq_hz=mode_freq_hz,
            mode_tolerance=mode_tolerance,
            detection_snr=detection_snr,
            line_half_width_bins=line_half_width_bins,
            floor_half_width_bins=floor_half_width_bins,
            cluster_tolerance=cluster_tolerance,
            min_runs=min_runs,
            h_min=h_min,
            h_max=h_max,
            noise_floor_correction=noise_floor_correction,
            mode_model=mode_model,
            mode_gain=mode_gain,
            max_modes=max_modes,
            whirl_inertia_ratios=whirl_inertia_ratios,
            static_imbalance_components=static_imbalance_components,
            dynamic_imbalance_components=dynamic_imbalance_components,
        )

        return wheel_fit_params
