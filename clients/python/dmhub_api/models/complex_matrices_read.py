from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="ComplexMatricesRead")


@_attrs_define
class ComplexMatricesRead:
    """
    Attributes:
        re (list[list[list[float]]]):
        im (list[list[list[float]]]):
        abs_ (list[list[list[float]]]):
        phase_deg (list[list[list[float]]]):
    """

    re: list[list[list[float]]]
    im: list[list[list[float]]]
    abs_: list[list[list[float]]]
    phase_deg: list[list[list[float]]]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        re = []
        for re_item_data in self.re:
            re_item = []
            for re_item_item_data in re_item_data:
                re_item_item = re_item_item_data

                re_item.append(re_item_item)

            re.append(re_item)

        im = []
        for im_item_data in self.im:
            im_item = []
            for im_item_item_data in im_item_data:
                im_item_item = im_item_item_data

                im_item.append(im_item_item)

            im.append(im_item)

        abs_ = []
        for abs_item_data in self.abs_:
            abs_item = []
            for abs_item_item_data in abs_item_data:
                abs_item_item = abs_item_item_data

                abs_item.append(abs_item_item)

            abs_.append(abs_item)

        phase_deg = []
        for phase_deg_item_data in self.phase_deg:
            phase_deg_item = []
            for phase_deg_item_item_data in phase_deg_item_data:
                phase_deg_item_item = phase_deg_item_item_data

                phase_deg_item.append(phase_deg_item_item)

            phase_deg.append(phase_deg_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "re": re,
                "im": im,
                "abs": abs_,
                "phase_deg": phase_deg,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        re = []
        _re = d.pop("re")
        for re_item_data in _re:
            re_item = []
            _re_item = re_item_data
            for re_item_item_data in _re_item:
                re_item_item = cast(list[float], re_item_item_data)

                re_item.append(re_item_item)

            re.append(re_item)

        im = []
        _im = d.pop("im")
        for im_item_data in _im:
            im_item = []
            _im_item = im_item_data
            for im_item_item_data in _im_item:
                im_item_item = cast(list[float], im_item_item_data)

                im_item.append(im_item_item)

            im.append(im_item)

        abs_ = []
        _abs_ = d.pop("abs")
        for abs_item_data in _abs_:
            abs_item = []
            _abs_item = abs_item_data
            for abs_item_item_data in _abs_item:
                abs_item_item = cast(list[float], abs_item_item_data)

                abs_item.append(abs_item_item)

            abs_.append(abs_item)

        phase_deg = []
        _phase_deg = d.pop("phase_deg")
        for phase_deg_item_data in _phase_deg:
            phase_deg_item = []
            _phase_deg_item = phase_deg_item_data
            for phase_deg_item_item_data in _phase_deg_item:
                phase_deg_item_item = cast(list[float], phase_deg_item_item_data)

                phase_deg_item.append(phase_deg_item_item)

            phase_deg.append(phase_deg_item)

        complex_matrices_read = cls(
            re=re,
            im=im,
            abs_=abs_,
            phase_deg=phase_deg,
        )

        complex_matrices_read.additional_properties = d
        return complex_matrices_read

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
