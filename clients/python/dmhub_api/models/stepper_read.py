from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.lines_read import LinesRead
    from ..models.series_read import SeriesRead
    from ..models.stepper_read_representation import StepperReadRepresentation


T = TypeVar("T", bound="StepperRead")


@_attrs_define
class StepperRead:
    """
    Attributes:
        waveform (SeriesRead):
        lines (LinesRead):
        gear_torsion_freq_hz (float):
        representation (StepperReadRepresentation):
    """

    waveform: SeriesRead
    lines: LinesRead
    gear_torsion_freq_hz: float
    representation: StepperReadRepresentation
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        waveform = self.waveform.to_dict()

        lines = self.lines.to_dict()

        gear_torsion_freq_hz = self.gear_torsion_freq_hz

        representation = self.representation.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "waveform": waveform,
                "lines": lines,
                "gear_torsion_freq_hz": gear_torsion_freq_hz,
                "representation": representation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.lines_read import LinesRead
        from ..models.series_read import SeriesRead
        from ..models.stepper_read_representation import StepperReadRepresentation

        d = dict(src_dict)
        waveform = SeriesRead.from_dict(d.pop("waveform"))

        lines = LinesRead.from_dict(d.pop("lines"))

        gear_torsion_freq_hz = d.pop("gear_torsion_freq_hz")

        representation = StepperReadRepresentation.from_dict(d.pop("representation"))

        stepper_read = cls(
            waveform=waveform,
            lines=lines,
            gear_torsion_freq_hz=gear_torsion_freq_hz,
            representation=representation,
        )

        stepper_read.additional_properties = d
        return stepper_read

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
