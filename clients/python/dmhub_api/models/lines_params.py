from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.lines_params_average import LinesParamsAverage
from ..models.lines_params_floor_estimator import LinesParamsFloorEstimator
from ..models.lines_params_method import LinesParamsMethod
from ..models.lines_params_refine import LinesParamsRefine
from ..models.lines_params_window_type_0 import LinesParamsWindowType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="LinesParams")


@_attrs_define
class LinesParams:
    """``lines``: the labelled line table per channel (§6.3.1.2(1), §10.1.2.2), optionally with each line's
    S/N against background runs of the same equipment and whether it is assessable (§7.3.1).

        Attributes:
            recording_id (UUID): the recording to analyse
            window (LinesParamsWindowType0 | None | Unset): window of table VI.1-1
            resolution_hz (float | None | Unset): frequency resolution 1/T_segment [Hz] (segment = 1/resolution)
            segment_s (float | None | Unset): segment duration t_ave [s]
            segment_samples (int | None | Unset): segment length [samples]
            overlap (float | None | Unset): overlap ratio r, 0 <= r < 1
            nfft (int | None | Unset): FFT length >= segment (zero padding)
            zero_pad_pow2 (bool | None | Unset): zero-pad each segment to the next power of two
            average (LinesParamsAverage | Unset): segment averaging Default: LinesParamsAverage.MEAN.
            remove_mean (bool | None | Unset): ① subtract the mean of each channel
            detrend_order (int | None | Unset): ② remove a least-squares polynomial trend of this order
            highpass_hz (float | None | Unset): zero-phase high-pass cut-off [Hz]
            lowpass_hz (float | None | Unset): zero-phase low-pass cut-off [Hz]
            filter_order (int | None | Unset): Butterworth order of the filters (default 8 low, 4 high)
            channels (list[str] | None | Unset): channels to analyse (default: every force/torque/motion channel)
            background_run_ids (list[UUID] | Unset): background-noise runs of the same equipment
            use_linked_backgrounds (bool | Unset): add the run's own background runs (background_before_id /
                background_after_id) Default: False.
            snr_threshold_db (float | Unset): S/N a bin needs to be assessable against the background runs [dB] (default 6
                dB) Default: 6.0.
            prominence_db (float | Unset):  Default: 10.0.
            floor_window_hz (float | None | Unset):
            half_width_bins (int | None | Unset):
            refine (LinesParamsRefine | Unset):  Default: LinesParamsRefine.CENTROID.
            subtract_floor (bool | Unset): take the noise floor under each line off its band power (unbiased amplitude)
                Default: True.
            floor_estimator (LinesParamsFloorEstimator | Unset): noise floor: mean of the bins outside the lines (unbiased)
                or running median (reads low) Default: LinesParamsFloorEstimator.MEAN.
            method (LinesParamsMethod | Unset): line amplitudes from the PSD band power, or refined by a least-squares sine
                fit on the time data (frequency, amplitude and phase) Default: LinesParamsMethod.PSD.
            f_min_hz (float | None | Unset):
            f_max_hz (float | None | Unset):
            speed_rpm (float | None | Unset): shaft speed for 1N… and bearing labels [rpm]; default the run's speed
            n_harmonics (int | Unset):  Default: 10.
            tolerance_hz (float | None | Unset):
            tolerance_rel (float | None | Unset):
            sum_difference (bool | Unset):  Default: True.
    """

    recording_id: UUID
    window: LinesParamsWindowType0 | None | Unset = UNSET
    resolution_hz: float | None | Unset = UNSET
    segment_s: float | None | Unset = UNSET
    segment_samples: int | None | Unset = UNSET
    overlap: float | None | Unset = UNSET
    nfft: int | None | Unset = UNSET
    zero_pad_pow2: bool | None | Unset = UNSET
    average: LinesParamsAverage | Unset = LinesParamsAverage.MEAN
    remove_mean: bool | None | Unset = UNSET
    detrend_order: int | None | Unset = UNSET
    highpass_hz: float | None | Unset = UNSET
    lowpass_hz: float | None | Unset = UNSET
    filter_order: int | None | Unset = UNSET
    channels: list[str] | None | Unset = UNSET
    background_run_ids: list[UUID] | Unset = UNSET
    use_linked_backgrounds: bool | Unset = False
    snr_threshold_db: float | Unset = 6.0
    prominence_db: float | Unset = 10.0
    floor_window_hz: float | None | Unset = UNSET
    half_width_bins: int | None | Unset = UNSET
    refine: LinesParamsRefine | Unset = LinesParamsRefine.CENTROID
    subtract_floor: bool | Unset = True
    floor_estimator: LinesParamsFloorEstimator | Unset = LinesParamsFloorEstimator.MEAN
    method: LinesParamsMethod | Unset = LinesParamsMethod.PSD
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET
    speed_rpm: float | None | Unset = UNSET
    n_harmonics: int | Unset = 10
    tolerance_hz: float | None | Unset = UNSET
    tolerance_rel: float | None | Unset = UNSET
    sum_difference: bool | Unset = True

    def to_dict(self) -> dict[str, Any]:
        recording_id = str(self.recording_id)

        window: None | str | Unset
        if isinstance(self.window, Unset):
            window = UNSET
        elif isinstance(self.window, LinesParamsWindowType0):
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

        channels: list[str] | None | Unset
        if isinstance(self.channels, Unset):
            channels = UNSET
        elif isinstance(self.channels, list):
            channels = self.channels

        else:
            channels = self.channels

        background_run_ids: list[str] | Unset = UNSET
        if not isinstance(self.background_run_ids, Unset):
            background_run_ids = []
            for background_run_ids_item_data in self.background_run_ids:
                background_run_ids_item = str(background_run_ids_item_data)
                background_run_ids.append(background_run_ids_item)

        use_linked_backgrounds = self.use_linked_backgrounds

        snr_threshold_db = self.snr_threshold_db

        prominence_db = self.prominence_db

        floor_window_hz: float | None | Unset
        if isinstance(self.floor_window_hz, Unset):
            floor_window_hz = UNSET
        else:
            floor_window_hz = self.floor_window_hz

        half_width_bins: int | None | Unset
        if isinstance(self.half_width_bins, Unset):
            half_width_bins = UNSET
        else:
            half_width_bins = self.half_width_bins

        refine: str | Unset = UNSET
        if not isinstance(self.refine, Unset):
            refine = self.refine.value

        subtract_floor = self.subtract_floor

        floor_estimator: str | Unset = UNSET
        if not isinstance(self.floor_estimator, Unset):
            floor_estimator = self.floor_estimator.value

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        f_min_hz: float | None | Unset
        if isinstance(self.f_min_hz, Unset):
            f_min_hz = UNSET
        else:
            f_min_hz = self.f_min_hz

        f_max_hz: float | None | Unset
        if isinstance(self.f_max_hz, Unset):
            f_max_hz = UNSET
        else:
            f_max_hz = self.f_max_hz

        speed_rpm: float | None | Unset
        if isinstance(self.speed_rpm, Unset):
            speed_rpm = UNSET
        else:
            speed_rpm = self.speed_rpm

        n_harmonics = self.n_harmonics

        tolerance_hz: float | None | Unset
        if isinstance(self.tolerance_hz, Unset):
            tolerance_hz = UNSET
        else:
            tolerance_hz = self.tolerance_hz

        tolerance_rel: float | None | Unset
        if isinstance(self.tolerance_rel, Unset):
            tolerance_rel = UNSET
        else:
            tolerance_rel = self.tolerance_rel

        sum_difference = self.sum_difference

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "recording_id": recording_id,
            }
        )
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
        if channels is not UNSET:
            field_dict["channels"] = channels
        if background_run_ids is not UNSET:
            field_dict["background_run_ids"] = background_run_ids
        if use_linked_backgrounds is not UNSET:
            field_dict["use_linked_backgrounds"] = use_linked_backgrounds
        if snr_threshold_db is not UNSET:
            field_dict["snr_threshold_db"] = snr_threshold_db
        if prominence_db is not UNSET:
            field_dict["prominence_db"] = prominence_db
        if floor_window_hz is not UNSET:
            field_dict["floor_window_hz"] = floor_window_hz
        if half_width_bins is not UNSET:
            field_dict["half_width_bins"] = half_width_bins
        if refine is not UNSET:
            field_dict["refine"] = refine
        if subtract_floor is not UNSET:
            field_dict["subtract_floor"] = subtract_floor
        if floor_estimator is not UNSET:
            field_dict["floor_estimator"] = floor_estimator
        if method is not UNSET:
            field_dict["method"] = method
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if speed_rpm is not UNSET:
            field_dict["speed_rpm"] = speed_rpm
        if n_harmonics is not UNSET:
            field_dict["n_harmonics"] = n_harmonics
        if tolerance_hz is not UNSET:
            field_dict["tolerance_hz"] = tolerance_hz
        if tolerance_rel is not UNSET:
            field_dict["tolerance_rel"] = tolerance_rel
        if sum_difference is not UNSET:
            field_dict["sum_difference"] = sum_difference

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        recording_id = UUID(d.pop("recording_id"))

        def _parse_window(data: object) -> LinesParamsWindowType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                window_type_0 = LinesParamsWindowType0(data)

                return window_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(LinesParamsWindowType0 | None | Unset, data)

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
        average: LinesParamsAverage | Unset
        if isinstance(_average, Unset):
            average = UNSET
        else:
            average = LinesParamsAverage(_average)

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

        def _parse_channels(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                channels_type_0 = cast(list[str], data)

                return channels_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        channels = _parse_channels(d.pop("channels", UNSET))

        _background_run_ids = d.pop("background_run_ids", UNSET)
        background_run_ids: list[UUID] | Unset = UNSET
        if _background_run_ids is not UNSET:
            background_run_ids = []
            for background_run_ids_item_data in _background_run_ids:
                background_run_ids_item = UUID(background_run_ids_item_data)

                background_run_ids.append(background_run_ids_item)

        use_linked_backgrounds = d.pop("use_linked_backgrounds", UNSET)

        snr_threshold_db = d.pop("snr_threshold_db", UNSET)

        prominence_db = d.pop("prominence_db", UNSET)

        def _parse_floor_window_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        floor_window_hz = _parse_floor_window_hz(d.pop("floor_window_hz", UNSET))

        def _parse_half_width_bins(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        half_width_bins = _parse_half_width_bins(d.pop("half_width_bins", UNSET))

        _refine = d.pop("refine", UNSET)
        refine: LinesParamsRefine | Unset
        if isinstance(_refine, Unset):
            refine = UNSET
        else:
            refine = LinesParamsRefine(_refine)

        subtract_floor = d.pop("subtract_floor", UNSET)

        _floor_estimator = d.pop("floor_estimator", UNSET)
        floor_estimator: LinesParamsFloorEstimator | Unset
        if isinstance(_floor_estimator, Unset):
            floor_estimator = UNSET
        else:
            floor_estimator = LinesParamsFloorEstimator(_floor_estimator)

        _method = d.pop("method", UNSET)
        method: LinesParamsMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = LinesParamsMethod(_method)

        def _parse_f_min_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_min_hz = _parse_f_min_hz(d.pop("f_min_hz", UNSET))

        def _parse_f_max_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_max_hz = _parse_f_max_hz(d.pop("f_max_hz", UNSET))

        def _parse_speed_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm", UNSET))

        n_harmonics = d.pop("n_harmonics", UNSET)

        def _parse_tolerance_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tolerance_hz = _parse_tolerance_hz(d.pop("tolerance_hz", UNSET))

        def _parse_tolerance_rel(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tolerance_rel = _parse_tolerance_rel(d.pop("tolerance_rel", UNSET))

        sum_difference = d.pop("sum_difference", UNSET)

        lines_params = cls(
            recording_id=recording_id,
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
            channels=channels,
            background_run_ids=background_run_ids,
            use_linked_backgrounds=use_linked_backgrounds,
            snr_threshold_db=snr_threshold_db,
            prominence_db=prominence_db,
            floor_window_hz=floor_window_hz,
            half_width_bins=half_width_bins,
            refine=refine,
            subtract_floor=subtract_floor,
            floor_estimator=floor_estimator,
            method=method,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            speed_rpm=speed_rpm,
            n_harmonics=n_harmonics,
            tolerance_hz=tolerance_hz,
            tolerance_rel=tolerance_rel,
            sum_difference=sum_difference,
        )

        return lines_params
