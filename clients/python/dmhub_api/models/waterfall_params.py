from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.waterfall_params_average import WaterfallParamsAverage
from ..models.waterfall_params_window_type_0 import WaterfallParamsWindowType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="WaterfallParams")


@_attrs_define
class WaterfallParams:
    """``waterfall``: spectra stacked against speed (§10.1.3.1, fig. 9.2-2) from constant-speed runs (speeds
    from the run conditions) or from one run-up / coast-down run (speed channel or tach pulses).

        Attributes:
            window (None | Unset | WaterfallParamsWindowType0): window of table VI.1-1
            resolution_hz (float | None | Unset): frequency resolution 1/T_segment [Hz] (segment = 1/resolution)
            segment_s (float | None | Unset): segment duration t_ave [s]
            segment_samples (int | None | Unset): segment length [samples]
            overlap (float | None | Unset): overlap ratio r, 0 <= r < 1
            nfft (int | None | Unset): FFT length >= segment (zero padding)
            zero_pad_pow2 (bool | None | Unset): zero-pad each segment to the next power of two
            average (WaterfallParamsAverage | Unset): segment averaging Default: WaterfallParamsAverage.MEAN.
            remove_mean (bool | None | Unset): ① subtract the mean of each channel
            detrend_order (int | None | Unset): ② remove a least-squares polynomial trend of this order
            highpass_hz (float | None | Unset): zero-phase high-pass cut-off [Hz]
            lowpass_hz (float | None | Unset): zero-phase low-pass cut-off [Hz]
            filter_order (int | None | Unset): Butterworth order of the filters (default 8 low, 4 high)
            run_ids (list[UUID] | None | Unset): constant-speed runs of one equipment
            run_id (None | Unset | UUID): one run-up / coast-down run
            speed_channel (None | str | Unset): channel with the speed [rad/s]
            tach_channel (None | str | Unset): channel with the tach pulses
            pulses_per_rev (int | Unset):  Default: 1.
            tach_threshold (float | None | Unset): tach level of a pulse edge (default midway between min and max)
            speed_bin_width_rpm (float | Unset): speed bin width [rpm] Default: 60.0.
            channels (list[str] | None | Unset):
            n_harmonics (int | Unset): order lines 1N … n_harmonics·N Default: 6.
            extra_orders (list[float] | Unset):
            bearing_orders (bool | Unset): add the bearing orders when the geometry is known Default: True.
            phases (bool | Unset): constant-speed runs: fit the phases of the integer orders 1N … n_harmonics·N per run
                (against the tach pulses when tach_channel is given, else against the 1N line), kept where the phase σ is at
                most phase_max_std_rad Default: True.
            phase_max_std_rad (float | Unset): largest phase σ [rad] of a phase that is kept Default: 0.1.
    """

    window: None | Unset | WaterfallParamsWindowType0 = UNSET
    resolution_hz: float | None | Unset = UNSET
    segment_s: float | None | Unset = UNSET
    segment_samples: int | None | Unset = UNSET
    overlap: float | None | Unset = UNSET
    nfft: int | None | Unset = UNSET
    zero_pad_pow2: bool | None | Unset = UNSET
    average: WaterfallParamsAverage | Unset = WaterfallParamsAverage.MEAN
    remove_mean: bool | None | Unset = UNSET
    detrend_order: int | None | Unset = UNSET
    highpass_hz: float | None | Unset = UNSET
    lowpass_hz: float | None | Unset = UNSET
    filter_order: int | None | Unset = UNSET
    run_ids: list[UUID] | None | Unset = UNSET
    run_id: None | Unset | UUID = UNSET
    speed_channel: None | str | Unset = UNSET
    tach_channel: None | str | Unset = UNSET
    pulses_per_rev: int | Unset = 1
    tach_threshold: float | None | Unset = UNSET
    speed_bin_width_rpm: float | Unset = 60.0
    channels: list[str] | None | Unset = UNSET
    n_harmonics: int | Unset = 6
    extra_orders: list[float] | Unset = UNSET
    bearing_orders: bool | Unset = True
    phases: bool | Unset = True
    phase_max_std_rad: float | Unset = 0.1

    def to_dict(self) -> dict[str, Any]:
        window: None | str | Unset
        if isinstance(self.window, Unset):
            window = UNSET
        elif isinstance(self.window, WaterfallParamsWindowType0):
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

        run_id: None | str | Unset
        if isinstance(self.run_id, Unset):
            run_id = UNSET
        elif isinstance(self.run_id, UUID):
            run_id = str(self.run_id)
        else:
            run_id = self.run_id

        speed_channel: None | str | Unset
        if isinstance(self.speed_channel, Unset):
            speed_channel = UNSET
        else:
            speed_channel = self.speed_channel

        tach_channel: None | str | Unset
        if isinstance(self.tach_channel, Unset):
            tach_channel = UNSET
        else:
            tach_channel = self.tach_channel

        pulses_per_rev = self.pulses_per_rev

        tach_threshold: float | None | Unset
        if isinstance(self.tach_threshold, Unset):
            tach_threshold = UNSET
        else:
            tach_threshold = self.tach_threshold

        speed_bin_width_rpm = self.speed_bin_width_rpm

        channels: list[str] | None | Unset
        if isinstance(self.channels, Unset):
            channels = UNSET
        elif isinstance(self.channels, list):
            channels = self.channels

        else:
            channels = self.channels

        n_harmonics = self.n_harmonics

        extra_orders: list[float] | Unset = UNSET
        if not isinstance(self.extra_orders, Unset):
            extra_orders = self.extra_orders

        bearing_orders = self.bearing_orders

        phases = self.phases

        phase_max_std_rad = self.phase_max_std_rad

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
        if run_ids is not UNSET:
            field_dict["run_ids"] = run_ids
        if run_id is not UNSET:
            field_dict["run_id"] = run_id
        if speed_channel is not UNSET:
            field_dict["speed_channel"] = speed_channel
        if tach_channel is not UNSET:
            field_dict["tach_channel"] = tach_channel
        if pulses_per_rev is not UNSET:
            field_dict["pulses_per_rev"] = pulses_per_rev
        if tach_threshold is not UNSET:
            field_dict["tach_threshold"] = tach_threshold
        if speed_bin_width_rpm is not UNSET:
            field_dict["speed_bin_width_rpm"] = speed_bin_width_rpm
        if channels is not UNSET:
            field_dict["channels"] = channels
        if n_harmonics is not UNSET:
            field_dict["n_harmonics"] = n_harmonics
        if extra_orders is not UNSET:
            field_dict["extra_orders"] = extra_orders
        if bearing_orders is not UNSET:
            field_dict["bearing_orders"] = bearing_orders
        if phases is not UNSET:
            field_dict["phases"] = phases
        if phase_max_std_rad is not UNSET:
            field_dict["phase_max_std_rad"] = phase_max_std_rad

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)

        def _parse_window(data: object) -> None | Unset | WaterfallParamsWindowType0:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                window_type_0 = WaterfallParamsWindowType0(data)

                return window_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | WaterfallParamsWindowType0, data)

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
        average: WaterfallParamsAverage | Unset
        if isinstance(_average, Unset):
            average = UNSET
        else:
            average = WaterfallParamsAverage(_average)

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

        def _parse_run_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                run_id_type_0 = UUID(data)

                return run_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        run_id = _parse_run_id(d.pop("run_id", UNSET))

        def _parse_speed_channel(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        speed_channel = _parse_speed_channel(d.pop("speed_channel", UNSET))

        def _parse_tach_channel(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        tach_channel = _parse_tach_channel(d.pop("tach_channel", UNSET))

        pulses_per_rev = d.pop("pulses_per_rev", UNSET)

        def _parse_tach_threshold(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        tach_threshold = _parse_tach_threshold(d.pop("tach_threshold", UNSET))

        speed_bin_width_rpm = d.pop("speed_bin_width_rpm", UNSET)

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

        n_harmonics = d.pop("n_harmonics", UNSET)

        extra_orders = cast(list[float], d.pop("extra_orders", UNSET))

        bearing_orders = d.pop("bearing_orders", UNSET)

        phases = d.pop("phases", UNSET)

        phase_max_std_rad = d.pop("phase_max_std_rad", UNSET)

        waterfall_params = cls(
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
            run_ids=run_ids,
            run_id=run_id,
            speed_channel=speed_channel,
            tach_channel=tach_channel,
            pulses_per_rev=pulses_per_rev,
            tach_threshold=tach_threshold,
            speed_bin_width_rpm=speed_bin_width_rpm,
            channels=channels,
            n_harmonics=n_harmonics,
            extra_orders=extra_orders,
            bearing_orders=bearing_orders,
            phases=phases,
            phase_max_std_rad=phase_max_std_rad,
        )

        return waterfall_params
