from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ComplexRead")


@_attrs_define
class ComplexRead:
    """
    Attributes:
        re (list[list[float]]):
        im (list[list[float]]):
        abs_ (list[list[float]]):
    """

    re: list[list[float]]
    im: list[list[float]]
    abs_: list[list[float]]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        re = []
        for re_item_data in self.re:
            re_item = re_item_data

            re.append(re_item)

        im = []
        for im_item_data in self.im:
            im_item = im_item_data

            im.append(im_item)

        abs_ = []
        for abs_item_data in self.abs_:
            abs_item = abs_item_data

            abs_.append(abs_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "re": re,
                "im": im,
                "abs": abs_,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        re = []
        _re = d.pop("re")
        for re_item_data in _re:
            re_item = cast(list[float], re_item_data)

            re.append(re_item)

        im = []
        _im = d.pop("im")
        for im_item_data in _im:
            im_item = cast(list[float], im_item_data)

            im.append(im_item)

        abs_ = []
        _abs_ = d.pop("abs")
        for abs_item_data in _abs_:
            abs_item = cast(list[float], abs_item_data)

            abs_.append(abs_item)

        complex_read = cls(
            re=re,
            im=im,
            abs_=abs_,
        )

        complex_read.additional_properties = d
        return complex_read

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
