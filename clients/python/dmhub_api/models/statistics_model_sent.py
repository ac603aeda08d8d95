from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..models.statistics_model_sent_sigma_form import StatisticsModelSentSigmaForm
from ..types import UNSET, Unset

T = TypeVar("T", bound="StatisticsModelSent")


@_attrs_define
class StatisticsModelSent:
    """``statistics``: Statistics representation (§6.3.4, table 6.3.4-1) of one axis.

    Attributes:
        kind (Literal['statistics']): the representation kind (the discriminator)
        axis (str): component
        unit (str): unit
        mean (float): ① mean [unit]
        sigma (float): ② σ [unit]
        three_sigma (float): ③ 3σ [unit]
        rms (float): ④ RMS [unit]
        time_rate_value (float): ⑤ value not exceeded for time_rate_fraction of the time [unit]
        zero_to_peak (float): ⑥ (max − min)/2 [unit]
        peak_to_peak (float): ⑦ max − min [unit]
        version (int | Unset): layout of the object Default: 1.
        sigma_form (StatisticsModelSentSigmaForm | Unset): 'time-series' (1/N) or 'set' (1/(N−1)) Default:
            StatisticsModelSentSigmaForm.TIME_SERIES.
        time_rate_fraction (float | Unset): fraction of ⑤ (0.997) Default: 0.997.
        n_samples (int | None | Unset): samples used, or null
        spike_exclusion (str | Unset): how spikes were excluded ('none' …) Default: 'none'.
    """

    kind: Literal["statistics"]
    axis: str
    unit: str
    mean: float
    sigma: float
    three_sigma: float
    rms: float
    time_rate_value: float
    zero_to_peak: float
    peak_to_peak: float
    version: int | Unset = 1
    sigma_form: StatisticsModelSentSigmaForm | Unset = (
        StatisticsModelSentSigmaForm.TIME_SERIES
    )
    time_rate_fraction: float | Unset = 0.997
    n_samples: int | None | Unset = UNSET
    spike_exclusion: str | Unset = "none"

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        mean = self.mean

        sigma = self.sigma

        three_sigma = self.three_sigma

        rms = self.rms

        time_rate_value = self.time_rate_value

        zero_to_peak = self.zero_to_peak

        peak_to_peak = self.peak_to_peak

        version = self.version

        sigma_form: str | Unset = UNSET
        if not isinstance(self.sigma_form, Unset):
            sigma_form = self.sigma_form.value

        time_rate_fraction = self.time_rate_fraction

        n_samples: int | None | Unset
        if isinstance(self.n_samples, Unset):
            n_samples = UNSET
        else:
            n_samples = self.n_samples

        spike_exclusion = self.spike_exclusion

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "mean": mean,
                "sigma": sigma,
                "three_sigma": three_sigma,
                "rms": rms,
                "time_rate_value": time_rate_value,
                "zero_to_peak": zero_to_peak,
                "peak_to_peak": peak_to_peak,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if sigma_form is not UNSET:
            field_dict["sigma_form"] = sigma_form
        if time_rate_fraction is not UNSET:
            field_dict["time_rate_fraction"] = time_rate_fraction
        if n_samples is not UNSET:
            field_dict["n_samples"] = n_samples
        if spike_exclusion is not UNSET:
            field_dict["spike_exclusion"] = spike_exclusion

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["statistics"], d.pop("kind"))
        if kind != "statistics":
            raise ValueError(f"kind must match const 'statistics', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        mean = d.pop("mean")

        sigma = d.pop("sigma")

        three_sigma = d.pop("three_sigma")

        rms = d.pop("rms")

        time_rate_value = d.pop("time_rate_value")

        zero_to_peak = d.pop("zero_to_peak")

        peak_to_peak = d.pop("peak_to_peak")

        version = d.pop("version", UNSET)

        _sigma_form = d.pop("sigma_form", UNSET)
        sigma_form: StatisticsModelSentSigmaForm | Unset
        if isinstance(_sigma_form, Unset):
            sigma_form = UNSET
        else:
            sigma_form = StatisticsModelSentSigmaForm(_sigma_form)

        time_rate_fraction = d.pop("time_rate_fraction", UNSET)

        def _parse_n_samples(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        n_samples = _parse_n_samples(d.pop("n_samples", UNSET))

        spike_exclusion = d.pop("spike_exclusion", UNSET)

        statistics_model_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            mean=mean,
            sigma=sigma,
            three_sigma=three_sigma,
            rms=rms,
            time_rate_value=time_rate_value,
            zero_to_peak=zero_to_peak,
            peak_to_peak=peak_to_peak,
            version=version,
            sigma_form=sigma_form,
            time_rate_fraction=time_rate_fraction,
            n_samples=n_samples,
            spike_exclusion=spike_exclusion,
        )

        return statistics_model_sent
