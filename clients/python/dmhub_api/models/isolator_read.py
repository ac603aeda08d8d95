from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.isolator_read_gyro_sum_type_0 import IsolatorReadGyroSumType0
    from ..models.isolator_read_lines_item import IsolatorReadLinesItem


T = TypeVar("T", bound="IsolatorRead")


@_attrs_define
class IsolatorRead:
    """
    Attributes:
        natural_freq_hz (float):
        damping_ratio (float):
        peak_freq_hz (float): maximum of |T|
        peak_transmissibility (float):
        displacement_peak_freq_hz (float | None): the manual's ω_n sqrt(1 − 2ζ²)
        mass_kg (float | None):
        stiffness_n_m (float | None):
        damping_n_s_m (float | None):
        freq_hz (list[float]):
        transmissibility (list[float]):
        phase_deg (list[float]):
        lines (list[IsolatorReadLinesItem]):
        gyro_sum (IsolatorReadGyroSumType0 | None):
        equation (str):
    """

    natural_freq_hz: float
    damping_ratio: float
    peak_freq_hz: float
    peak_transmissibility: float
    displacement_peak_freq_hz: float | None
    mass_kg: float | None
    stiffness_n_m: float | None
    damping_n_s_m: float | None
    freq_hz: list[float]
    transmissibility: list[float]
    phase_deg: list[float]
    lines: list[IsolatorReadLinesItem]
    gyro_sum: IsolatorReadGyroSumType0 | None
    equation: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.isolator_read_gyro_sum_type_0 import IsolatorReadGyroSumType0

        natural_freq_hz = self.natural_freq_hz

        damping_ratio = self.damping_ratio

        peak_freq_hz = self.peak_freq_hz

        peak_transmissibility = self.peak_transmissibility

        displacement_peak_freq_hz: float | None
        displacement_peak_freq_hz = self.displacement_peak_freq_hz

        mass_kg: float | None
        mass_kg = self.mass_kg

        stiffness_n_m: float | None
        stiffness_n_m = self.stiffness_n_m

        damping_n_s_m: float | None
        damping_n_s_m = self.damping_n_s_m

        freq_hz = self.freq_hz

        transmissibility = self.transmissibility

        phase_deg = self.phase_deg

        lines = []
        for lines_item_data in self.lines:
            lines_item = lines_item_data.to_dict()
            lines.append(lines_item)

        gyro_sum: dict[str, Any] | None
        if isinstance(self.gyro_sum, IsolatorReadGyroSumType0):
            gyro_sum = self.gyro_sum.to_dict()
        else:
            gyro_sum = self.gyro_sum

        equation = self.equation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "natural_freq_hz": natural_freq_hz,
                "damping_ratio": damping_ratio,
                "peak_freq_hz": peak_freq_hz,
                "peak_transmissibility": peak_transmissibility,
                "displacement_peak_freq_hz": displacement_peak_freq_hz,
                "mass_kg": mass_kg,
                "stiffness_n_m": stiffness_n_m,
                "damping_n_s_m": damping_n_s_m,
                "freq_hz": freq_hz,
                "transmissibility": transmissibility,
                "phase_deg": phase_deg,
                "lines": lines,
                "gyro_sum": gyro_sum,
                "equation": equation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.isolator_read_gyro_sum_type_0 import IsolatorReadGyroSumType0
        from ..models.isolator_read_lines_item import IsolatorReadLinesItem

        d = dict(src_dict)
        natural_freq_hz = d.pop("natural_freq_hz")

        damping_ratio = d.pop("damping_ratio")

        peak_freq_hz = d.pop("peak_freq_hz")

        peak_transmissibility = d.pop("peak_transmissibility")

        def _parse_displacement_peak_freq_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        displacement_peak_freq_hz = _parse_displacement_peak_freq_hz(
            d.pop("displacement_peak_freq_hz")
        )

        def _parse_mass_kg(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        mass_kg = _parse_mass_kg(d.pop("mass_kg"))

        def _parse_stiffness_n_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        stiffness_n_m = _parse_stiffness_n_m(d.pop("stiffness_n_m"))

        def _parse_damping_n_s_m(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        damping_n_s_m = _parse_damping_n_s_m(d.pop("damping_n_s_m"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        transmissibility = cast(list[float], d.pop("transmissibility"))

        phase_deg = cast(list[float], d.pop("phase_deg"))

        lines = []
        _lines = d.pop("lines")
        for lines_item_data in _lines:
            lines_item = IsolatorReadLinesItem.from_dict(lines_item_data)

            lines.append(lines_item)

        def _parse_gyro_sum(data: object) -> IsolatorReadGyroSumType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                gyro_sum_type_0 = IsolatorReadGyroSumType0.from_dict(data)

                return gyro_sum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(IsolatorReadGyroSumType0 | None, data)

        gyro_sum = _parse_gyro_sum(d.pop("gyro_sum"))

        equation = d.pop("equation")

        isolator_read = cls(
            natural_freq_hz=natural_freq_hz,
            damping_ratio=damping_ratio,
            peak_freq_hz=peak_freq_hz,
            peak_transmissibility=peak_transmissibility,
            displacement_peak_freq_hz=displacement_peak_freq_hz,
            mass_kg=mass_kg,
            stiffness_n_m=stiffness_n_m,
            damping_n_s_m=damping_n_s_m,
            freq_hz=freq_hz,
            transmissibility=transmissibility,
            phase_deg=phase_deg,
            lines=lines,
            gyro_sum=gyro_sum,
            equation=equation,
        )

        isolator_read.additional_properties = d
        return isolator_read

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
