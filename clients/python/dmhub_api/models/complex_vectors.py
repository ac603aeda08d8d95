from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="ComplexVectors")


@_attrs_define
class ComplexVectors:
    """Complex (n_freq, n) arrays as real and imaginary parts (im omitted: real).

    Attributes:
        re (list[list[float]]):
        im (list[list[float]] | None | Unset):
    """

    re: list[list[float]]
    im: list[list[float]] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        re = []
        for re_item_data in self.re:
            re_item = re_item_data

            re.append(re_item)

        im: list[list[float]] | None | Unset
        if isinstance(self.im, Unset):
            im = UNSET
        elif isinstance(self.im, list):
            im = []
            for im_type_0_item_data in self.im:
                im_type_0_item = im_type_0_item_data

                im.append(im_type_0_item)

        else:
            im = self.im

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "re": re,
            }
        )
        if im is not UNSET:
            field_dict["im"] = im

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        re = []
        _re = d.pop("re")
        for re_item_data in _re:
            re_item = cast(list[float], re_item_data)

            re.append(re_item)

        def _parse_im(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                im_type_0 = []
                _im_type_0 = data
                for im_type_0_item_data in _im_type_0:
                    im_type_0_item = cast(list[float], im_type_0_item_data)

                    im_type_0.append(im_type_0_item)

                return im_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        im = _parse_im(d.pop("im", UNSET))

        complex_vectors = cls(
            re=re,
            im=im,
        )

        return complex_vectors
