from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="CrossSpectraSummary")


@_attrs_define
class CrossSpectraSummary:
    """What a version's cross-spectral matrix holds (the matrix itself is in the exports).

    Attributes:
        channels (list[str]): the axes of the matrix, in order
        units (list[str]):
        n_freq (int):
        f_min_hz (float):
        f_max_hz (float):
        df_hz (float):
        rule (str): how it was combined over the analyses and scaled to the auto spectra
        n_averaged (int):
    """

    channels: list[str]
    units: list[str]
    n_freq: int
    f_min_hz: float
    f_max_hz: float
    df_hz: float
    rule: str
    n_averaged: int
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        channels = self.channels

        units = self.units

        n_freq = self.n_freq

        f_min_hz = self.f_min_hz

        f_max_hz = self.f_max_hz

        df_hz = self.df_hz

        rule = self.rule

        n_averaged = self.n_averaged

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "channels": channels,
                "units": units,
                "n_freq": n_freq,
                "f_min_hz": f_min_hz,
                "f_max_hz": f_max_hz,
                "df_hz": df_hz,
                "rule": rule,
                "n_averaged": n_averaged,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        channels = cast(list[str], d.pop("channels"))

        units = cast(list[str], d.pop("units"))

        n_freq = d.pop("n_freq")

        f_min_hz = d.pop("f_min_hz")

        f_max_hz = d.pop("f_max_hz")

        df_hz = d.pop("df_hz")

        rule = d.pop("rule")

        n_averaged = d.pop("n_averaged")

        cross_spectra_summary = cls(
            channels=channels,
            units=units,
            n_freq=n_freq,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            df_hz=df_hz,
            rule=rule,
            n_averaged=n_averaged,
        )

        cross_spectra_summary.additional_properties = d
        return cross_spectra_summary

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
