from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.campbell_crossing_read import CampbellCrossingRead
    from ..models.campbell_read_figure_type_0 import CampbellReadFigureType0


T = TypeVar("T", bound="CampbellRead")


@_attrs_define
class CampbellRead:
    """
    Attributes:
        speeds_rpm (list[float]):
        forward_hz (list[float]):
        backward_hz (list[float]):
        radial_hz (float):
        harmonics (list[float]):
        rays_hz (list[list[float]]):
        crossings (list[CampbellCrossingRead]):
        figure (CampbellReadFigureType0 | None):
    """

    speeds_rpm: list[float]
    forward_hz: list[float]
    backward_hz: list[float]
    radial_hz: float
    harmonics: list[float]
    rays_hz: list[list[float]]
    crossings: list[CampbellCrossingRead]
    figure: CampbellReadFigureType0 | None
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.campbell_read_figure_type_0 import CampbellReadFigureType0

        speeds_rpm = self.speeds_rpm

        forward_hz = self.forward_hz

        backward_hz = self.backward_hz

        radial_hz = self.radial_hz

        harmonics = self.harmonics

        rays_hz = []
        for rays_hz_item_data in self.rays_hz:
            rays_hz_item = rays_hz_item_data

            rays_hz.append(rays_hz_item)

        crossings = []
        for crossings_item_data in self.crossings:
            crossings_item = crossings_item_data.to_dict()
            crossings.append(crossings_item)

        figure: dict[str, Any] | None
        if isinstance(self.figure, CampbellReadFigureType0):
            figure = self.figure.to_dict()
        else:
            figure = self.figure

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "speeds_rpm": speeds_rpm,
                "forward_hz": forward_hz,
                "backward_hz": backward_hz,
                "radial_hz": radial_hz,
                "harmonics": harmonics,
                "rays_hz": rays_hz,
                "crossings": crossings,
                "figure": figure,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.campbell_crossing_read import CampbellCrossingRead
        from ..models.campbell_read_figure_type_0 import CampbellReadFigureType0

        d = dict(src_dict)
        speeds_rpm = cast(list[float], d.pop("speeds_rpm"))

        forward_hz = cast(list[float], d.pop("forward_hz"))

        backward_hz = cast(list[float], d.pop("backward_hz"))

        radial_hz = d.pop("radial_hz")

        harmonics = cast(list[float], d.pop("harmonics"))

        rays_hz = []
        _rays_hz = d.pop("rays_hz")
        for rays_hz_item_data in _rays_hz:
            rays_hz_item = cast(list[float], rays_hz_item_data)

            rays_hz.append(rays_hz_item)

        crossings = []
        _crossings = d.pop("crossings")
        for crossings_item_data in _crossings:
            crossings_item = CampbellCrossingRead.from_dict(crossings_item_data)

            crossings.append(crossings_item)

        def _parse_figure(data: object) -> CampbellReadFigureType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                figure_type_0 = CampbellReadFigureType0.from_dict(data)

                return figure_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CampbellReadFigureType0 | None, data)

        figure = _parse_figure(d.pop("figure"))

        campbell_read = cls(
            speeds_rpm=speeds_rpm,
            forward_hz=forward_hz,
            backward_hz=backward_hz,
            radial_hz=radial_hz,
            harmonics=harmonics,
            rays_hz=rays_hz,
            crossings=crossings,
            figure=figure,
        )

        campbell_read.additional_properties = d
        return campbell_read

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
