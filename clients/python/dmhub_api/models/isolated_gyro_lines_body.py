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

T = TypeVar("T", bound="IsolatedGyroLinesBody")


@_attrs_define
class IsolatedGyroLinesBody:
    """``isolated_gyro_lines``: Gyro-speed lines of one axis carried through the IRU's shock isolator (§10.2.2.2, §10.2.3).

    Attributes:
        kind (Literal['isolated_gyro_lines']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component
        unit (str): N
        spin_rate_hz (list[float]): list: spin frequency of each gyro [Hz], increasing
        imbalance_force_n (list[float]): list: imbalance force of each gyro along this axis before the isolator [N 0-p]
        natural_freq_hz (float): isolator natural frequency f_n = sqrt(k/m)/2π [Hz]
        damping_ratio (float): isolator damping ratio ζ = c/(2 sqrt(km)), 0 <= ζ < 1
        phase_rad (list[float] | None): list or null: sine phases before the isolator [rad]
        labels (list[str]): list of strings (may be empty)
    """

    kind: Literal["isolated_gyro_lines"]
    axis: str
    unit: str
    spin_rate_hz: list[float]
    imbalance_force_n: list[float]
    natural_freq_hz: float
    damping_ratio: float
    phase_rad: list[float] | None
    labels: list[str]
    version: int = 1

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        spin_rate_hz = self.spin_rate_hz

        imbalance_force_n = self.imbalance_force_n

        natural_freq_hz = self.natural_freq_hz

        damping_ratio = self.damping_ratio

        phase_rad: list[float] | None
        if isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels = self.labels

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "spin_rate_hz": spin_rate_hz,
                "imbalance_force_n": imbalance_force_n,
                "natural_freq_hz": natural_freq_hz,
                "damping_ratio": damping_ratio,
                "phase_rad": phase_rad,
                "labels": labels,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["isolated_gyro_lines"], d.pop("kind"))
        if kind != "isolated_gyro_lines":
            raise ValueError(
                f"kind must match const 'isolated_gyro_lines', got '{kind}'"
            )

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        spin_rate_hz = cast(list[float], d.pop("spin_rate_hz"))

        imbalance_force_n = cast(list[float], d.pop("imbalance_force_n"))

        natural_freq_hz = d.pop("natural_freq_hz")

        damping_ratio = d.pop("damping_ratio")

        def _parse_phase_rad(data: object) -> list[float] | None:
            if data is None:
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad"))

        labels = cast(list[str], d.pop("labels"))

        isolated_gyro_lines_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            spin_rate_hz=spin_rate_hz,
            imbalance_force_n=imbalance_force_n,
            natural_freq_hz=natural_freq_hz,
            damping_ratio=damping_ratio,
            phase_rad=phase_rad,
            labels=labels,
        )

        return isolated_gyro_lines_body
