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

from ..types import UNSET, Unset

T = TypeVar("T", bound="IsolatedGyroLinesSent")


@_attrs_define
class IsolatedGyroLinesSent:
    """``isolated_gyro_lines``: Gyro-speed lines of one axis carried through the IRU's shock isolator (§10.2.2.2, §10.2.3).

    Attributes:
        kind (Literal['isolated_gyro_lines']): the representation kind (the discriminator)
        axis (str): component
        unit (str): N
        spin_rate_hz (list[float]): list: spin frequency of each gyro [Hz], increasing
        imbalance_force_n (list[float]): list: imbalance force of each gyro along this axis before the isolator [N 0-p]
        natural_freq_hz (float): isolator natural frequency f_n = sqrt(k/m)/2π [Hz]
        damping_ratio (float): isolator damping ratio ζ = c/(2 sqrt(km)), 0 <= ζ < 1
        version (int | Unset): layout of the object Default: 1.
        phase_rad (list[float] | None | Unset): list or null: sine phases before the isolator [rad]
        labels (list[str] | Unset): list of strings (may be empty)
    """

    kind: Literal["isolated_gyro_lines"]
    axis: str
    unit: str
    spin_rate_hz: list[float]
    imbalance_force_n: list[float]
    natural_freq_hz: float
    damping_ratio: float
    version: int | Unset = 1
    phase_rad: list[float] | None | Unset = UNSET
    labels: list[str] | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        spin_rate_hz = self.spin_rate_hz

        imbalance_force_n = self.imbalance_force_n

        natural_freq_hz = self.natural_freq_hz

        damping_ratio = self.damping_ratio

        version = self.version

        phase_rad: list[float] | None | Unset
        if isinstance(self.phase_rad, Unset):
            phase_rad = UNSET
        elif isinstance(self.phase_rad, list):
            phase_rad = self.phase_rad

        else:
            phase_rad = self.phase_rad

        labels: list[str] | Unset = UNSET
        if not isinstance(self.labels, Unset):
            labels = self.labels

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "spin_rate_hz": spin_rate_hz,
                "imbalance_force_n": imbalance_force_n,
                "natural_freq_hz": natural_freq_hz,
                "damping_ratio": damping_ratio,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if phase_rad is not UNSET:
            field_dict["phase_rad"] = phase_rad
        if labels is not UNSET:
            field_dict["labels"] = labels

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["isolated_gyro_lines"], d.pop("kind"))
        if kind != "isolated_gyro_lines":
            raise ValueError(
                f"kind must match const 'isolated_gyro_lines', got '{kind}'"
            )

        axis = d.pop("axis")

        unit = d.pop("unit")

        spin_rate_hz = cast(list[float], d.pop("spin_rate_hz"))

        imbalance_force_n = cast(list[float], d.pop("imbalance_force_n"))

        natural_freq_hz = d.pop("natural_freq_hz")

        damping_ratio = d.pop("damping_ratio")

        version = d.pop("version", UNSET)

        def _parse_phase_rad(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phase_rad_type_0 = cast(list[float], data)

                return phase_rad_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        phase_rad = _parse_phase_rad(d.pop("phase_rad", UNSET))

        labels = cast(list[str], d.pop("labels", UNSET))

        isolated_gyro_lines_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            spin_rate_hz=spin_rate_hz,
            imbalance_force_n=imbalance_force_n,
            natural_freq_hz=natural_freq_hz,
            damping_ratio=damping_ratio,
            version=version,
            phase_rad=phase_rad,
            labels=labels,
        )

        return isolated_gyro_lines_sent
