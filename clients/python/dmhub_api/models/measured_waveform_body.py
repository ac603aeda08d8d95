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

T = TypeVar("T", bound="MeasuredWaveformBody")


@_attrs_define
class MeasuredWaveformBody:
    """``measured_waveform``: Disturbance time waveform at the interface (§6.3.2 <擾乱時間波形>), with its max and max rate.

    Attributes:
        kind (Literal['measured_waveform']): the representation kind (the discriminator)
        version (int): layout of the object Default: 1.
        axis (str): component
        unit (str): unit
        fs_hz (float): sampling rate [Hz]
        samples (list[float]): list: the record [unit]
        t0_s (float): time of the first sample [s] Default: 0.0.
        max_abs (float): derived: max |x| [unit] (written by the export, ignored on import)
        max_rate_per_s (float): derived: max |dx/dt| [unit/s] (written by the export, ignored on import)
    """

    kind: Literal["measured_waveform"]
    axis: str
    unit: str
    fs_hz: float
    samples: list[float]
    max_abs: float
    max_rate_per_s: float
    version: int = 1
    t0_s: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        version = self.version

        axis = self.axis

        unit = self.unit

        fs_hz = self.fs_hz

        samples = self.samples

        t0_s = self.t0_s

        max_abs = self.max_abs

        max_rate_per_s = self.max_rate_per_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "version": version,
                "axis": axis,
                "unit": unit,
                "fs_hz": fs_hz,
                "samples": samples,
                "t0_s": t0_s,
                "max_abs": max_abs,
                "max_rate_per_s": max_rate_per_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["measured_waveform"], d.pop("kind"))
        if kind != "measured_waveform":
            raise ValueError(f"kind must match const 'measured_waveform', got '{kind}'")

        version = d.pop("version")

        axis = d.pop("axis")

        unit = d.pop("unit")

        fs_hz = d.pop("fs_hz")

        samples = cast(list[float], d.pop("samples"))

        t0_s = d.pop("t0_s")

        max_abs = d.pop("max_abs")

        max_rate_per_s = d.pop("max_rate_per_s")

        measured_waveform_body = cls(
            kind=kind,
            version=version,
            axis=axis,
            unit=unit,
            fs_hz=fs_hz,
            samples=samples,
            t0_s=t0_s,
            max_abs=max_abs,
            max_rate_per_s=max_rate_per_s,
        )

        return measured_waveform_body
