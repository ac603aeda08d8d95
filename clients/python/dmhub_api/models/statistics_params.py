from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.statistics_params_sigma_form import StatisticsParamsSigmaForm
from ..models.statistics_params_spike_method import StatisticsParamsSpikeMethod
from ..models.statistics_params_spike_scope import StatisticsParamsSpikeScope
from ..types import UNSET, Unset

T = TypeVar("T", bound="StatisticsParams")


@_attrs_define
class StatisticsParams:
    """``statistics``: table 6.3.4-1 per channel, whole record and moving window. No preprocessing unless
    asked for (removing the mean would erase statistic ①).

        Attributes:
            recording_id (UUID): the recording to analyse
            remove_mean (bool | None | Unset): ① subtract the mean of each channel
            detrend_order (int | None | Unset): ② remove a least-squares polynomial trend of this order
            highpass_hz (float | None | Unset): zero-phase high-pass cut-off [Hz]
            lowpass_hz (float | None | Unset): zero-phase low-pass cut-off [Hz]
            filter_order (int | None | Unset): Butterworth order of the filters (default 8 low, 4 high)
            channels (list[str] | None | Unset): channels to analyse (default: every force/torque/motion channel)
            sigma_form (StatisticsParamsSigmaForm | Unset):  Default: StatisticsParamsSigmaForm.TIME_SERIES.
            time_rate_fraction (float | Unset):  Default: 0.997.
            spike_method (StatisticsParamsSpikeMethod | Unset):  Default: StatisticsParamsSpikeMethod.NONE.
            spike_window_s (float | None | Unset):
            spike_threshold_sigma (float | Unset):  Default: 5.0.
            spike_scope (StatisticsParamsSpikeScope | Unset):  Default: StatisticsParamsSpikeScope.PEAKS.
            moving_window_s (float | None | Unset): moving-window length [s]; null for the whole record only Default: 1.0.
            moving_step_s (float | None | Unset): step [s]; default half the window
    """

    recording_id: UUID
    remove_mean: bool | None | Unset = UNSET
    detrend_order: int | None | Unset = UNSET
    highpass_hz: float | None | Unset = UNSET
    lowpass_hz: float | None | Unset = UNSET
    filter_order: int | None | Unset = UNSET
    channels: list[str] | None | Unset = UNSET
    sigma_form: StatisticsParamsSigmaForm | Unset = (
        StatisticsParamsSigmaForm.TIME_SERIES
    )
    time_rate_fraction: float | Unset = 0.997
    spike_method: StatisticsParamsSpikeMethod | Unset = StatisticsParamsSpikeMethod.NONE
    spike_window_s: float | None | Unset = UNSET
    spike_threshold_sigma: float | Unset = 5.0
    spike_scope: StatisticsParamsSpikeScope | Unset = StatisticsParamsSpikeScope.PEAKS
    moving_window_s: float | None | Unset = 1.0
    moving_step_s: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        recording_id = str(self.recording_id)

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

        sigma_form: str | Unset = UNSET
        if not isinstance(self.sigma_form, Unset):
            sigma_form = self.sigma_form.value

        time_rate_fraction = self.time_rate_fraction

        spike_method: str | Unset = UNSET
        if not isinstance(self.spike_method, Unset):
            spike_method = self.spike_method.value

        spike_window_s: float | None | Unset
        if isinstance(self.spike_window_s, Unset):
            spike_window_s = UNSET
        else:
            spike_window_s = self.spike_window_s

        spike_threshold_sigma = self.spike_threshold_sigma

        spike_scope: str | Unset = UNSET
        if not isinstance(self.spike_scope, Unset):
            spike_scope = self.spike_scope.value

        moving_window_s: float | None | Unset
        if isinstance(self.moving_window_s, Unset):
            moving_window_s = UNSET
        else:
            moving_window_s = self.moving_window_s

        moving_step_s: float | None | Unset
        if isinstance(self.moving_step_s, Unset):
            moving_step_s = UNSET
        else:
            moving_step_s = self.moving_step_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "recording_id": recording_id,
            }
        )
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
        if sigma_form is not UNSET:
            field_dict["sigma_form"] = sigma_form
        if time_rate_fraction is not UNSET:
            field_dict["time_rate_fraction"] = time_rate_fraction
        if spike_method is not UNSET:
            field_dict["spike_method"] = spike_method
        if spike_window_s is not UNSET:
            field_dict["spike_window_s"] = spike_window_s
        if spike_threshold_sigma is not UNSET:
            field_dict["spike_threshold_sigma"] = spike_threshold_sigma
        if spike_scope is not UNSET:
            field_dict["spike_scope"] = spike_scope
        if moving_window_s is not UNSET:
            field_dict["moving_window_s"] = moving_window_s
        if moving_step_s is not UNSET:
            field_dict["moving_step_s"] = moving_step_s

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        recording_id = UUID(d.pop("recording_id"))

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

        _sigma_form = d.pop("sigma_form", UNSET)
        sigma_form: StatisticsParamsSigmaForm | Unset
        if isinstance(_sigma_form, Unset):
            sigma_form = UNSET
        else:
            sigma_form = StatisticsParamsSigmaForm(_sigma_form)

        time_rate_fraction = d.pop("time_rate_fraction", UNSET)

        _spike_method = d.pop("spike_method", UNSET)
        spike_method: StatisticsParamsSpikeMethod | Unset
        if isinstance(_spike_method, Unset):
            spike_method = UNSET
        else:
            spike_method = StatisticsParamsSpikeMethod(_spike_method)

        def _parse_spike_window_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        spike_window_s = _parse_spike_window_s(d.pop("spike_window_s", UNSET))

        spike_threshold_sigma = d.pop("spike_threshold_sigma", UNSET)

        _spike_scope = d.pop("spike_scope", UNSET)
        spike_scope: StatisticsParamsSpikeScope | Unset
        if isinstance(_spike_scope, Unset):
            spike_scope = UNSET
        else:
            spike_scope = StatisticsParamsSpikeScope(_spike_scope)

        def _parse_moving_window_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        moving_window_s = _parse_moving_window_s(d.pop("moving_window_s", UNSET))

        def _parse_moving_step_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        moving_step_s = _parse_moving_step_s(d.pop("moving_step_s", UNSET))

        statistics_params = cls(
            recording_id=recording_id,
            remove_mean=remove_mean,
            detrend_order=detrend_order,
            highpass_hz=highpass_hz,
            lowpass_hz=lowpass_hz,
            filter_order=filter_order,
            channels=channels,
            sigma_form=sigma_form,
            time_rate_fraction=time_rate_fraction,
            spike_method=spike_method,
            spike_window_s=spike_window_s,
            spike_threshold_sigma=spike_threshold_sigma,
            spike_scope=spike_scope,
            moving_window_s=moving_window_s,
            moving_step_s=moving_step_s,
        )

        return statistics_params
