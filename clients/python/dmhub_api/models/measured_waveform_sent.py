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

T = TypeVar("T", bound="MeasuredWaveformSent")


@_attrs_define
class MeasuredWaveformSent:
    """``measured_waveform``: Disturbance time waveform at the interface (§6.3.2 <擾乱時間波形>), with its max and max rate.

    Attributes:
        kind (Literal['measured_waveform']): the representation kind (the discriminator)
        axis (str): component
        unit (str): unit
        fs_hz (float): sampling rate [Hz]
        samples (list[float]): list: the record [unit]
        version (int | Unset): layout of the object Default: 1.
        t0_s (float | Unset): time of the first sample [s] Default: 0.0.
        max_abs (float | None | Unset): derived: max |x| [unit] (written by the export, ignored on import) (ignored when
            sent)
        max_rate_per_s (float | None | Unset): derived: max |dx/dt| [unit/s] (written by the export, ignored on import)
            (ignored when sent)
    """

    kind: Literal["measured_waveform"]
    axis: str
    unit: str
    fs_hz: float
    samples: list[float]
    version: int | Unset = 1
    t0_s: float | Unset = 0.0
    max_abs: float | None | Unset = UNSET
    max_rate_per_s: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        fs_hz = self.fs_hz

        samples = self.samples

        version = self.version

        t0_s = self.t0_s

        max_abs: float | None | Unset
        if isinstance(self.max_abs, Unset):
            max_abs = UNSET
        else:
            max_abs = self.max_abs

        max_rate_per_s: float | None | Unset
        if isinstance(self.max_rate_per_s, Unset):
            max_rate_per_s = UNSET
        else:
            max_rate_per_s = self.max_rate_per_s

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "fs_hz": fs_hz,
                "samples": samples,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version
        if t0_s is not UNSET:
            field_dict["t0_s"] = t0_s
        if max_abs is not UNSET:
            field_dict["max_abs"] = max_abs
        if max_rate_per_s is not UNSET:
            field_dict["max_rate_per_s"] = max_rate_per_s

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["measured_waveform"], d.pop("kind"))
        if kind != "measured_waveform":
            raise ValueError(f"kind must match const 'measured_waveform', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        fs_hz = d.pop("fs_hz")

        samples = cast(list[float], d.pop("samples"))

        version = d.pop("version", UNSET)

        t0_s = d.pop("t0_s", UNSET)

        def _parse_max_abs(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_abs = _parse_max_abs(d.pop("max_abs", UNSET))

        def _parse_max_rate_per_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_rate_per_s = _parse_max_rate_per_s(d.pop("max_rate_per_s", UNSET))

        measured_waveform_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            fs_hz=fs_hz,
            samples=samples,
            version=version,
            t0_s=t0_s,
            max_abs=max_abs,
            max_rate_per_s=max_rate_per_s,
        )

        return measured_waveform_sent
