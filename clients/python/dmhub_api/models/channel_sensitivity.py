from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ChannelSensitivity")


@_attrs_define
class ChannelSensitivity:
    """Volts → newtons for one voltage channel (§7.2.1.1): F = V / (S·1e-3·gain) for a voltage sensor
    [mV/N], F = V / (S_q·G·1e-3·gain) for a piezo sensor [pC/N] with a charge amplifier [mV/pC]. A
    sensitivity may be negative (its sign is the sensor's polarity, e.g. −7.8 pC/N for Fx of a Kistler
    9253B): it flips the sign of the force; zero is refused.

        Attributes:
            channel (str):
            sensitivity_mv_per_n (float | None | Unset): voltage sensor [mV/N]; finite, non-zero, the sign is the polarity
            sensitivity_pc_per_n (float | None | Unset): piezo sensor [pC/N]; finite, non-zero, the sign is the polarity
                (e.g. -7.8 pC/N)
            charge_gain_mv_per_pc (float | None | Unset):
            gain (float | Unset):  Default: 1.0.
    """

    channel: str
    sensitivity_mv_per_n: float | None | Unset = UNSET
    sensitivity_pc_per_n: float | None | Unset = UNSET
    charge_gain_mv_per_pc: float | None | Unset = UNSET
    gain: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        channel = self.channel

        sensitivity_mv_per_n: float | None | Unset
        if isinstance(self.sensitivity_mv_per_n, Unset):
            sensitivity_mv_per_n = UNSET
        else:
            sensitivity_mv_per_n = self.sensitivity_mv_per_n

        sensitivity_pc_per_n: float | None | Unset
        if isinstance(self.sensitivity_pc_per_n, Unset):
            sensitivity_pc_per_n = UNSET
        else:
            sensitivity_pc_per_n = self.sensitivity_pc_per_n

        charge_gain_mv_per_pc: float | None | Unset
        if isinstance(self.charge_gain_mv_per_pc, Unset):
            charge_gain_mv_per_pc = UNSET
        else:
            charge_gain_mv_per_pc = self.charge_gain_mv_per_pc

        gain = self.gain

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "channel": channel,
            }
        )
        if sensitivity_mv_per_n is not UNSET:
            field_dict["sensitivity_mv_per_n"] = sensitivity_mv_per_n
        if sensitivity_pc_per_n is not UNSET:
            field_dict["sensitivity_pc_per_n"] = sensitivity_pc_per_n
        if charge_gain_mv_per_pc is not UNSET:
            field_dict["charge_gain_mv_per_pc"] = charge_gain_mv_per_pc
        if gain is not UNSET:
            field_dict["gain"] = gain

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        channel = d.pop("channel")

        def _parse_sensitivity_mv_per_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sensitivity_mv_per_n = _parse_sensitivity_mv_per_n(
            d.pop("sensitivity_mv_per_n", UNSET)
        )

        def _parse_sensitivity_pc_per_n(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        sensitivity_pc_per_n = _parse_sensitivity_pc_per_n(
            d.pop("sensitivity_pc_per_n", UNSET)
        )

        def _parse_charge_gain_mv_per_pc(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        charge_gain_mv_per_pc = _parse_charge_gain_mv_per_pc(
            d.pop("charge_gain_mv_per_pc", UNSET)
        )

        gain = d.pop("gain", UNSET)

        channel_sensitivity = cls(
            channel=channel,
            sensitivity_mv_per_n=sensitivity_mv_per_n,
            sensitivity_pc_per_n=sensitivity_pc_per_n,
            charge_gain_mv_per_pc=charge_gain_mv_per_pc,
            gain=gain,
        )

        return channel_sensitivity
