from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.spectrum_summary_amplitude_scaling_type_0 import (
    SpectrumSummaryAmplitudeScalingType0,
)
from ..models.spectrum_summary_kind import SpectrumSummaryKind
from ..types import UNSET, Unset

T = TypeVar("T", bound="SpectrumSummary")


@_attrs_define
class SpectrumSummary:
    """What a measured-spectrum recording (kind ``spectrum`` or ``frf``) holds, instead of samples.

    Attributes:
        kind (SpectrumSummaryKind):
        function_type (int): UFF 58 function type (9 PSD, 2 auto spectrum, 4 FRF …)
        function_name (str):
        n_freq (int): number of spectral lines (also the recording's n_samples)
        f_min_hz (float):
        f_max_hz (float): highest line; the recording's fs_hz is 2·f_max_hz
        df_hz (float): line spacing (the mean step when the grid is not uniform)
        uniform (bool):
        complex_ (bool):
        amplitude_scaling (None | SpectrumSummaryAmplitudeScalingType0): for amplitude and auto spectra, as the file
            states it; null for PSDs and FRFs
        amplitude_scaling_source (None | str | Unset):
    """

    kind: SpectrumSummaryKind
    function_type: int
    function_name: str
    n_freq: int
    f_min_hz: float
    f_max_hz: float
    df_hz: float
    uniform: bool
    complex_: bool
    amplitude_scaling: None | SpectrumSummaryAmplitudeScalingType0
    amplitude_scaling_source: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind.value

        function_type = self.function_type

        function_name = self.function_name

        n_freq = self.n_freq

        f_min_hz = self.f_min_hz

        f_max_hz = self.f_max_hz

        df_hz = self.df_hz

        uniform = self.uniform

        complex_ = self.complex_

        amplitude_scaling: None | str
        if isinstance(self.amplitude_scaling, SpectrumSummaryAmplitudeScalingType0):
            amplitude_scaling = self.amplitude_scaling.value
        else:
            amplitude_scaling = self.amplitude_scaling

        amplitude_scaling_source: None | str | Unset
        if isinstance(self.amplitude_scaling_source, Unset):
            amplitude_scaling_source = UNSET
        else:
            amplitude_scaling_source = self.amplitude_scaling_source

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "kind": kind,
                "function_type": function_type,
                "function_name": function_name,
                "n_freq": n_freq,
                "f_min_hz": f_min_hz,
                "f_max_hz": f_max_hz,
                "df_hz": df_hz,
                "uniform": uniform,
                "complex": complex_,
                "amplitude_scaling": amplitude_scaling,
            }
        )
        if amplitude_scaling_source is not UNSET:
            field_dict["amplitude_scaling_source"] = amplitude_scaling_source

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = SpectrumSummaryKind(d.pop("kind"))

        function_type = d.pop("function_type")

        function_name = d.pop("function_name")

        n_freq = d.pop("n_freq")

        f_min_hz = d.pop("f_min_hz")

        f_max_hz = d.pop("f_max_hz")

        df_hz = d.pop("df_hz")

        uniform = d.pop("uniform")

        complex_ = d.pop("complex")

        def _parse_amplitude_scaling(
            data: object,
        ) -> None | SpectrumSummaryAmplitudeScalingType0:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                amplitude_scaling_type_0 = SpectrumSummaryAmplitudeScalingType0(data)

                return amplitude_scaling_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpectrumSummaryAmplitudeScalingType0, data)

        amplitude_scaling = _parse_amplitude_scaling(d.pop("amplitude_scaling"))

        def _parse_amplitude_scaling_source(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        amplitude_scaling_source = _parse_amplitude_scaling_source(
            d.pop("amplitude_scaling_source", UNSET)
        )

        spectrum_summary = cls(
            kind=kind,
            function_type=function_type,
            function_name=function_name,
            n_freq=n_freq,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            df_hz=df_hz,
            uniform=uniform,
            complex_=complex_,
            amplitude_scaling=amplitude_scaling,
            amplitude_scaling_source=amplitude_scaling_source,
        )

        spectrum_summary.additional_properties = d
        return spectrum_summary

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
