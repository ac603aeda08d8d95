from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.line_summary_band_hz import LineSummaryBandHz
    from ..models.line_summary_continuous import LineSummaryContinuous
    from ..models.line_summary_quantities import LineSummaryQuantities


T = TypeVar("T", bound="LineSummary")


@_attrs_define
class LineSummary:
    """
    Attributes:
        name (str):
        axes (list[str]):
        quantities (LineSummaryQuantities): per axis: the bounded quantity, e.g. narrowband_rms (Δf = 1 Hz) [N rms]
        band_hz (LineSummaryBandHz):
        continuous (LineSummaryContinuous): per axis: no gap or jump at any join
    """

    name: str
    axes: list[str]
    quantities: LineSummaryQuantities
    band_hz: LineSummaryBandHz
    continuous: LineSummaryContinuous
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        name = self.name

        axes = self.axes

        quantities = self.quantities.to_dict()

        band_hz = self.band_hz.to_dict()

        continuous = self.continuous.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "name": name,
                "axes": axes,
                "quantities": quantities,
                "band_hz": band_hz,
                "continuous": continuous,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.line_summary_band_hz import LineSummaryBandHz
        from ..models.line_summary_continuous import LineSummaryContinuous
        from ..models.line_summary_quantities import LineSummaryQuantities

        d = dict(src_dict)
        name = d.pop("name")

        axes = cast(list[str], d.pop("axes"))

        quantities = LineSummaryQuantities.from_dict(d.pop("quantities"))

        band_hz = LineSummaryBandHz.from_dict(d.pop("band_hz"))

        continuous = LineSummaryContinuous.from_dict(d.pop("continuous"))

        line_summary = cls(
            name=name,
            axes=axes,
            quantities=quantities,
            band_hz=band_hz,
            continuous=continuous,
        )

        line_summary.additional_properties = d
        return line_summary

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
