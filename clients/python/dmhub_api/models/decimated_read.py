from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="DecimatedRead")


@_attrs_define
class DecimatedRead:
    """
    Attributes:
        x (list[float]): abscissa (time [s] or frequency [Hz]; min/max envelope if decimated)
        value (list[float]):
        n_points (int): points before decimation
        decimated (bool):
    """

    x: list[float]
    value: list[float]
    n_points: int
    decimated: bool
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        x = self.x

        value = self.value

        n_points = self.n_points

        decimated = self.decimated

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "x": x,
                "value": value,
                "n_points": n_points,
                "decimated": decimated,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        x = cast(list[float], d.pop("x"))

        value = cast(list[float], d.pop("value"))

        n_points = d.pop("n_points")

        decimated = d.pop("decimated")

        decimated_read = cls(
            x=x,
            value=value,
            n_points=n_points,
            decimated=decimated,
        )

        decimated_read.additional_properties = d
        return decimated_read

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
