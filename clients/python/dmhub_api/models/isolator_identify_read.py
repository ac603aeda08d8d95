from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.isolator_identify_read_kind import IsolatorIdentifyReadKind
from ..models.isolator_identify_read_method import IsolatorIdentifyReadMethod

T = TypeVar("T", bound="IsolatorIdentifyRead")


@_attrs_define
class IsolatorIdentifyRead:
    """
    Attributes:
        natural_freq_hz (float):
        damping_ratio (float):
        peak_freq_hz (float):
        peak_transmissibility (float):
        method (IsolatorIdentifyReadMethod):
        kind (IsolatorIdentifyReadKind):
        relative_rms_residual (float): rms of log|T| (magnitude) or |ΔT|/|T| (complex)
        half_power_natural_freq_hz (float):
        half_power_damping_ratio (float):
        n_points (int):
        freq_hz (list[float]):
        fitted_transmissibility (list[float]): |T| of the fitted model at freq_hz
        fitted_phase_deg (list[float]):
        equation (str):
    """

    natural_freq_hz: float
    damping_ratio: float
    peak_freq_hz: float
    peak_transmissibility: float
    method: IsolatorIdentifyReadMethod
    kind: IsolatorIdentifyReadKind
    relative_rms_residual: float
    half_power_natural_freq_hz: float
    half_power_damping_ratio: float
    n_points: int
    freq_hz: list[float]
    fitted_transmissibility: list[float]
    fitted_phase_deg: list[float]
    equation: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        natural_freq_hz = self.natural_freq_hz

        damping_ratio = self.damping_ratio

        peak_freq_hz = self.peak_freq_hz

        peak_transmissibility = self.peak_transmissibility

        method = self.method.value

        kind = self.kind.value

        relative_rms_residual = self.relative_rms_residual

        half_power_natural_freq_hz = self.half_power_natural_freq_hz

        half_power_damping_ratio = self.half_power_damping_ratio

        n_points = self.n_points

        freq_hz = self.freq_hz

        fitted_transmissibility = self.fitted_transmissibility

        fitted_phase_deg = self.fitted_phase_deg

        equation = self.equation

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "natural_freq_hz": natural_freq_hz,
                "damping_ratio": damping_ratio,
                "peak_freq_hz": peak_freq_hz,
                "peak_transmissibility": peak_transmissibility,
                "method": method,
                "kind": kind,
                "relative_rms_residual": relative_rms_residual,
                "half_power_natural_freq_hz": half_power_natural_freq_hz,
                "half_power_damping_ratio": half_power_damping_ratio,
                "n_points": n_points,
                "freq_hz": freq_hz,
                "fitted_transmissibility": fitted_transmissibility,
                "fitted_phase_deg": fitted_phase_deg,
                "equation": equation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        natural_freq_hz = d.pop("natural_freq_hz")

        damping_ratio = d.pop("damping_ratio")

        peak_freq_hz = d.pop("peak_freq_hz")

        peak_transmissibility = d.pop("peak_transmissibility")

        method = IsolatorIdentifyReadMethod(d.pop("method"))

        kind = IsolatorIdentifyReadKind(d.pop("kind"))

        relative_rms_residual = d.pop("relative_rms_residual")

        half_power_natural_freq_hz = d.pop("half_power_natural_freq_hz")

        half_power_damping_ratio = d.pop("half_power_damping_ratio")

        n_points = d.pop("n_points")

        freq_hz = cast(list[float], d.pop("freq_hz"))

        fitted_transmissibility = cast(list[float], d.pop("fitted_transmissibility"))

        fitted_phase_deg = cast(list[float], d.pop("fitted_phase_deg"))

        equation = d.pop("equation")

        isolator_identify_read = cls(
            natural_freq_hz=natural_freq_hz,
            damping_ratio=damping_ratio,
            peak_freq_hz=peak_freq_hz,
            peak_transmissibility=peak_transmissibility,
            method=method,
            kind=kind,
            relative_rms_residual=relative_rms_residual,
            half_power_natural_freq_hz=half_power_natural_freq_hz,
            half_power_damping_ratio=half_power_damping_ratio,
            n_points=n_points,
            freq_hz=freq_hz,
            fitted_transmissibility=fitted_transmissibility,
            fitted_phase_deg=fitted_phase_deg,
            equation=equation,
        )

        isolator_identify_read.additional_properties = d
        return isolator_identify_read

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
