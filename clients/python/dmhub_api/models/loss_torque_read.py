from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.loss_torque_read_i_zz_source import LossTorqueReadIZzSource
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.decimated_read import DecimatedRead


T = TypeVar("T", bound="LossTorqueRead")


@_attrs_define
class LossTorqueRead:
    """
    Attributes:
        recording_id (UUID):
        tach_channel (str):
        n_pulses (int):
        pulses_per_rev (int):
        i_zz_kg_m2 (float):
        i_zz_source (LossTorqueReadIZzSource):
        band_hz (list[float] | None):
        filter_order (int):
        edge_trim_s (float):
        fs_hz (float): sampling of the resampled speed and torque [Hz]
        mean_speed_rad_s (float):
        mean_speed_rpm (float):
        max_minus_min_n_m (float): max − min of ΔT over the trimmed record [N m]
        rms_n_m (float): rms of ΔT over the trimmed record [N m]
        torque_n_m (DecimatedRead):
        speed_rad_s (DecimatedRead):
        spectrum_n_m (DecimatedRead):
        amplitude_kind (str):
        equation (str):
        unit (str | Unset):  Default: 'N m'.
    """

    recording_id: UUID
    tach_channel: str
    n_pulses: int
    pulses_per_rev: int
    i_zz_kg_m2: float
    i_zz_source: LossTorqueReadIZzSource
    band_hz: list[float] | None
    filter_order: int
    edge_trim_s: float
    fs_hz: float
    mean_speed_rad_s: float
    mean_speed_rpm: float
    max_minus_min_n_m: float
    rms_n_m: float
    torque_n_m: DecimatedRead
    speed_rad_s: DecimatedRead
    spectrum_n_m: DecimatedRead
    amplitude_kind: str
    equation: str
    unit: str | Unset = "N m"
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        recording_id = str(self.recording_id)

        tach_channel = self.tach_channel

        n_pulses = self.n_pulses

        pulses_per_rev = self.pulses_per_rev

        i_zz_kg_m2 = self.i_zz_kg_m2

        i_zz_source = self.i_zz_source.value

        band_hz: list[float] | None
        if isinstance(self.band_hz, list):
            band_hz = self.band_hz

        else:
            band_hz = self.band_hz

        filter_order = self.filter_order

        edge_trim_s = self.edge_trim_s

        fs_hz = self.fs_hz

        mean_speed_rad_s = self.mean_speed_rad_s

        mean_speed_rpm = self.mean_speed_rpm

        max_minus_min_n_m = self.max_minus_min_n_m

        rms_n_m = self.rms_n_m

        torque_n_m = self.torque_n_m.to_dict()

        speed_rad_s = self.speed_rad_s.to_dict()

        spectrum_n_m = self.spectrum_n_m.to_dict()

        amplitude_kind = self.amplitude_kind

        equation = self.equation

        unit = self.unit

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "recording_id": recording_id,
                "tach_channel": tach_channel,
                "n_pulses": n_pulses,
                "pulses_per_rev": pulses_per_rev,
                "i_zz_kg_m2": i_zz_kg_m2,
                "i_zz_source": i_zz_source,
                "band_hz": band_hz,
                "filter_order": filter_order,
                "edge_trim_s": edge_trim_s,
                "fs_hz": fs_hz,
                "mean_speed_rad_s": mean_speed_rad_s,
                "mean_speed_rpm": mean_speed_rpm,
                "max_minus_min_n_m": max_minus_min_n_m,
                "rms_n_m": rms_n_m,
                "torque_n_m": torque_n_m,
                "speed_rad_s": speed_rad_s,
                "spectrum_n_m": spectrum_n_m,
                "amplitude_kind": amplitude_kind,
                "equation": equation,
            }
        )
        if unit is not UNSET:
            field_dict["unit"] = unit

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.decimated_read import DecimatedRead

        d = dict(src_dict)
        recording_id = UUID(d.pop("recording_id"))

        tach_channel = d.pop("tach_channel")

        n_pulses = d.pop("n_pulses")

        pulses_per_rev = d.pop("pulses_per_rev")

        i_zz_kg_m2 = d.pop("i_zz_kg_m2")

        i_zz_source = LossTorqueReadIZzSource(d.pop("i_zz_source"))

        def _parse_band_hz(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                band_hz_type_0 = cast(list[float], data)

                return band_hz_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        band_hz = _parse_band_hz(d.pop("band_hz"))

        filter_order = d.pop("filter_order")

        edge_trim_s = d.pop("edge_trim_s")

        fs_hz = d.pop("fs_hz")

        mean_speed_rad_s = d.pop("mean_speed_rad_s")

        mean_speed_rpm = d.pop("mean_speed_rpm")

        max_minus_min_n_m = d.pop("max_minus_min_n_m")

        rms_n_m = d.pop("rms_n_m")

        torque_n_m = DecimatedRead.from_dict(d.pop("torque_n_m"))

        speed_rad_s = DecimatedRead.from_dict(d.pop("speed_rad_s"))

        spectrum_n_m = DecimatedRead.from_dict(d.pop("spectrum_n_m"))

        amplitude_kind = d.pop("amplitude_kind")

        equation = d.pop("equation")

        unit = d.pop("unit", UNSET)

        loss_torque_read = cls(
            recording_id=recording_id,
            tach_channel=tach_channel,
            n_pulses=n_pulses,
            pulses_per_rev=pulses_per_rev,
            i_zz_kg_m2=i_zz_kg_m2,
            i_zz_source=i_zz_source,
            band_hz=band_hz,
            filter_order=filter_order,
            edge_trim_s=edge_trim_s,
            fs_hz=fs_hz,
            mean_speed_rad_s=mean_speed_rad_s,
            mean_speed_rpm=mean_speed_rpm,
            max_minus_min_n_m=max_minus_min_n_m,
            rms_n_m=rms_n_m,
            torque_n_m=torque_n_m,
            speed_rad_s=speed_rad_s,
            spectrum_n_m=spectrum_n_m,
            amplitude_kind=amplitude_kind,
            equation=equation,
            unit=unit,
        )

        loss_torque_read.additional_properties = d
        return loss_torque_read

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
