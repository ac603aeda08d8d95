from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="LossTorqueRequest")


@_attrs_define
class LossTorqueRequest:
    """Loss-torque variation ΔT = I_zz·dω/dt from a tachometer channel of the recording (§10.1.3.3).

    Attributes:
        tach_channel (str): the tachometer pulse channel
        pulses_per_rev (int): tachometer pulses per revolution P
        threshold (float | None | Unset): crossing level in the channel's stored unit (default midway min–max)
        i_zz_kg_m2 (float | None | Unset): rotor polar inertia [kg m²] (default: the wheel's rotor_izz_kgm2)
        band_hz (list[float] | None | Unset): pass band [low, high] [Hz]; null keeps the unfiltered derivative (mean
            removed)
        filter_order (int | Unset): Butterworth order of the band-pass Default: 4.
        resample_hz (float | None | Unset): uniform grid of ω [Hz] (default the mean revolution rate)
        edge_trim_s (float | Unset): trimmed at each end [s] Default: 0.0.
        max_points (int | Unset): points of the series and spectrum Default: 4000.
    """

    tach_channel: str
    pulses_per_rev: int
    threshold: float | None | Unset = UNSET
    i_zz_kg_m2: float | None | Unset = UNSET
    band_hz: list[float] | None | Unset = UNSET
    filter_order: int | Unset = 4
    resample_hz: float | None | Unset = UNSET
    edge_trim_s: float | Unset = 0.0
    max_points: int | Unset = 4000

    def to_dict(self) -> dict[str, Any]:
        tach_channel = self.tach_channel

        pulses_per_rev = self.pulses_per_rev

        threshold: float | None | Unset
        if isinstance(self.threshold, Unset):
            threshold = UNSET
        else:
            threshold = self.threshold

        i_zz_kg_m2: float | None | Unset
        if isinstance(self.i_zz_kg_m2, Unset):
            i_zz_kg_m2 = UNSET
        else:
            i_zz_kg_m2 = self.i_zz_kg_m2

        band_hz: list[float] | None | Unset
        if isinstance(self.band_hz, Unset):
            band_hz = UNSET
        elif isinstance(self.band_hz, list):
            band_hz = self.band_hz

        else:
            band_hz = self.band_hz

        filter_order = self.filter_order

        resample_hz: float | None | Unset
        if isinstance(self.resample_hz, Unset):
            resample_hz = UNSET
        else:
            resample_hz = self.resample_hz

        edge_trim_s = self.edge_trim_s

        max_points = self.max_points

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "tach_channel": tach_channel,
                "pulses_per_rev": pulses_per_rev,
            }
        )
        if threshold is not UNSET:
            field_dict["threshold"] = threshold
        if i_zz_kg_m2 is not UNSET:
            field_dict["i_zz_kg_m2"] = i_zz_kg_m2
        if band_hz is not UNSET:
            field_dict["band_hz"] = band_hz
        if filter_order is not UNSET:
            field_dict["filter_order"] = filter_order
        if resample_hz is not UNSET:
            field_dict["resample_hz"] = resample_hz
        if edge_trim_s is not UNSET:
            field_dict["edge_trim_s"] = edge_trim_s
        if max_points is not UNSET:
            field_dict["max_points"] = max_points

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        tach_channel = d.pop("tach_channel")

        pulses_per_rev = d.pop("pulses_per_rev")

        def _parse_threshold(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        threshold = _parse_threshold(d.pop("threshold", UNSET))

        def _parse_i_zz_kg_m2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        i_zz_kg_m2 = _parse_i_zz_kg_m2(d.pop("i_zz_kg_m2", UNSET))

        def _parse_band_hz(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                band_hz_type_0 = cast(list[float], data)

                return band_hz_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        band_hz = _parse_band_hz(d.pop("band_hz", UNSET))

        filter_order = d.pop("filter_order", UNSET)

        def _parse_resample_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resample_hz = _parse_resample_hz(d.pop("resample_hz", UNSET))

        edge_trim_s = d.pop("edge_trim_s", UNSET)

        max_points = d.pop("max_points", UNSET)

        loss_torque_request = cls(
            tach_channel=tach_channel,
            pulses_per_rev=pulses_per_rev,
            threshold=threshold,
            i_zz_kg_m2=i_zz_kg_m2,
            band_hz=band_hz,
            filter_order=filter_order,
            resample_hz=resample_hz,
            edge_trim_s=edge_trim_s,
            max_points=max_points,
        )

        return loss_torque_request
