from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

T = TypeVar("T", bound="KistlerGeometry")


@_attrs_define
class KistlerGeometry:
    """Four 3-component sensors at (±a, ±b), sensor plane h below the table top, jig thickness d
    (eq. 7.2.1.1-1).

        Attributes:
            a_m (float):
            b_m (float):
            h_m (float):
            d_m (float):
    """

    a_m: float
    b_m: float
    h_m: float
    d_m: float

    def to_dict(self) -> dict[str, Any]:
        a_m = self.a_m

        b_m = self.b_m

        h_m = self.h_m

        d_m = self.d_m

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "a_m": a_m,
                "b_m": b_m,
                "h_m": h_m,
                "d_m": d_m,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        a_m = d.pop("a_m")

        b_m = d.pop("b_m")

        h_m = d.pop("h_m")

        d_m = d.pop("d_m")

        kistler_geometry = cls(
            a_m=a_m,
            b_m=b_m,
            h_m=h_m,
            d_m=d_m,
        )

        return kistler_geometry
