from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.spectrogram_params_average import SpectrogramParamsAverage
from ..models.spectrogram_params_window_type_0 import SpectrogramParamsWindowType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="SpectrogramParams")


@_attrs_define
class SpectrogramParams:
    """``spectrogram``: STFT scaled as a one-sided PSD (table 8.1-1).

    Attributes:
        recording_id (UUID): the recording to analyse
        window (None | SpectrogramParamsWindowType0 | Unset): window of table VI.1-1
        resolution_hz (float | None | Unset): frequency resolution 1/T_segment [Hz] (segment = 1/resolution)
        segment_s (float | None | Unset): segment duration t_ave [s]
        segment_samples (int | None | Unset): segment length [samples]
        overlap (float | None | Unset): overlap ratio r, 0 <= r < 1
        nfft (int | None | Unset): FFT length >= segment (zero padding)
        zero_pad_pow2 (bool | None | Unset): zero-pad each segment to the next power of two
        average (SpectrogramParamsAverage | Unset): segment averaging Default: SpectrogramParamsAverage.MEAN.
        remove_mean (bool | None | Unset): ① subtract the mean of each channel
        detrend_order (int | None | Unset): ② remove a least-squares polynomial trend of this order
        highpass_hz (float | None | Unset): zero-phase high-pass cut-off [Hz]
        lowpass_hz (float | None | Unset): zero-phase low-pass cut-off [Hz]
        filter_order (int | None | Unset): Butterworth order of the filters (default 8 low, 4 high)
        channels (list[str] | None | Unset): channels to analyse (default: every force/torque/motion channel)
    """

    recording_id: UUID
    window: None | SpectrogramParamsWindowType0 | Unset = UNSET
    resolution_hz: float | None | Unset = UNSET
    segment_s: float | None | Unset = UNSET
    segment_samples: int | None | Unset = UNSET
    overlap: float | None | Unset = UNSET
    nfft: int | None | Unset = UNSET
    zero_pad_pow2: bool | None | Unset = UNSET
    average: SpectrogramParamsAverage | Unset = SpectrogramParamsAverage.MEAN
    remove_mean: bool | None | Unset = UNSET
    detrend_order: int | None | Unset = UNSET
    highpass_hz: float | None | Unset = UNSET
    lowpass_hz: float | None | Unset = UNSET
    filter_order: int | None | Unset = UNSET
    channels: list[str] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        recording_id = str(self.recording_id)

        window: None | str | Unset
        if isinstance(self.window, Unset):
            window = UNSET
        elif isinstance(self.window, SpectrogramParamsWindowType0):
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

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        recording_id = UUID(d.pop("recording_id"))

        def _parse_window(data: object) -> None | SpectrogramParamsWindowType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                window_type_0 = SpectrogramParamsWindowType0(data)

                return window_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpectrogramParamsWindowType0 | Unset, data)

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
        average: SpectrogramParamsAverage | Unset
        if isinstance(_average, Unset):
            average = UNSET
        else:
            average = SpectrogramParamsAverage(_average)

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

        spectrogram_params = cls(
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
        )

        return spectrogram_params
