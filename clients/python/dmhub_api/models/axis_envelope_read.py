from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.axis_envelope_read_quantity import AxisEnvelopeReadQuantity
    from ..models.join_read import JoinRead


T = TypeVar("T", bound="AxisEnvelopeRead")


@_attrs_define
class AxisEnvelopeRead:
    """
    Attributes:
        axis (str):
        quantity (AxisEnvelopeReadQuantity):
        description (str):
        unit (str): unit of the limits as displayed (N rms, N m 0-p, N²/Hz)
        band_hz (list[float]):
        freq_hz (list[float]):
        limit (list[float | None]): null outside the band and in gaps
        vertices_freq_hz (list[float | None]): segment end points (null separates segments)
        vertices_limit (list[float | None]):
        joins (list[JoinRead]):
        continuous (bool):
    """

    axis: str
    quantity: AxisEnvelopeReadQuantity
    description: str
    unit: str
    band_hz: list[float]
    freq_hz: list[float]
    limit: list[float | None]
    vertices_freq_hz: list[float | None]
    vertices_limit: list[float | None]
    joins: list[JoinRead]
    continuous: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        axis = self.axis

        quantity = self.quantity.to_dict()

        description = self.description

        unit = self.unit

        band_hz = self.band_hz

        freq_hz = self.freq_hz

        limit = []
        for limit_item_data in self.limit:
            limit_item: float | None
            limit_item = limit_item_data
            limit.append(limit_item)

        vertices_freq_hz = []
        for vertices_freq_hz_item_data in self.vertices_freq_hz:
            vertices_freq_hz_item: float | None
            vertices_freq_hz_item = vertices_freq_hz_item_data
            vertices_freq_hz.append(vertices_freq_hz_item)

        vertices_limit = []
        for vertices_limit_item_data in self.vertices_limit:
            vertices_limit_item: float | None
            vertices_limit_item = vertices_limit_item_data
            vertices_limit.append(vertices_limit_item)

        joins = []
        for joins_item_data in self.joins:
            joins_item = joins_item_data.to_dict()
            joins.append(joins_item)

        continuous = self.continuous

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "axis": axis,
                "quantity": quantity,
                "description": description,
                "unit": unit,
                "band_hz": band_hz,
                "freq_hz": freq_hz,
                "limit": limit,
                "vertices_freq_hz": vertices_freq_hz,
                "vertices_limit": vertices_limit,
                "joins": joins,
                "continuous": continuous,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.axis_envelope_read_quantity import AxisEnvelopeReadQuantity
        from ..models.join_read import JoinRead

        d = dict(src_dict)
        axis = d.pop("axis")

        quantity = AxisEnvelopeReadQuantity.from_dict(d.pop("quantity"))

        description = d.pop("description")

        unit = d.pop("unit")

        band_hz = cast(list[float], d.pop("band_hz"))

        freq_hz = cast(list[float], d.pop("freq_hz"))

        limit = []
        _limit = d.pop("limit")
        for limit_item_data in _limit:

            def _parse_limit_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            limit_item = _parse_limit_item(limit_item_data)

            limit.append(limit_item)

        vertices_freq_hz = []
        _vertices_freq_hz = d.pop("vertices_freq_hz")
        for vertices_freq_hz_item_data in _vertices_freq_hz:

            def _parse_vertices_freq_hz_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            vertices_freq_hz_item = _parse_vertices_freq_hz_item(
                vertices_freq_hz_item_data
            )

            vertices_freq_hz.append(vertices_freq_hz_item)

        vertices_limit = []
        _vertices_limit = d.pop("vertices_limit")
        for vertices_limit_item_data in _vertices_limit:

            def _parse_vertices_limit_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            vertices_limit_item = _parse_vertices_limit_item(vertices_limit_item_data)

            vertices_limit.append(vertices_limit_item)

        joins = []
        _joins = d.pop("joins")
        for joins_item_data in _joins:
            joins_item = JoinRead.from_dict(joins_item_data)

            joins.append(joins_item)

        continuous = d.pop("continuous")

        axis_envelope_read = cls(
            axis=axis,
            quantity=quantity,
            description=description,
            unit=unit,
            band_hz=band_hz,
            freq_hz=freq_hz,
            limit=limit,
            vertices_freq_hz=vertices_freq_hz,
            vertices_limit=vertices_limit,
            joins=joins,
            continuous=continuous,
        )

        axis_envelope_read.additional_properties = d
        return axis_envelope_read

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
