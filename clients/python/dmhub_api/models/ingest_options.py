from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.channel_mapping_in import ChannelMappingIn


T = TypeVar("T", bound="IngestOptions")


@_attrs_define
class IngestOptions:
    """
    Attributes:
        fs_hz (float | None | Unset): sample rate [Hz] when the file does not state it
        mapping (list[ChannelMappingIn] | None | Unset):
    """

    fs_hz: float | None | Unset = UNSET
    mapping: list[ChannelMappingIn] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        fs_hz: float | None | Unset
        if isinstance(self.fs_hz, Unset):
            fs_hz = UNSET
        else:
            fs_hz = self.fs_hz

        mapping: list[dict[str, Any]] | None | Unset
        if isinstance(self.mapping, Unset):
            mapping = UNSET
        elif isinstance(self.mapping, list):
            mapping = []
            for mapping_type_0_item_data in self.mapping:
                mapping_type_0_item = mapping_type_0_item_data.to_dict()
                mapping.append(mapping_type_0_item)

        else:
            mapping = self.mapping

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if fs_hz is not UNSET:
            field_dict["fs_hz"] = fs_hz
        if mapping is not UNSET:
            field_dict["mapping"] = mapping

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.channel_mapping_in import ChannelMappingIn

        d = dict(src_dict)

        def _parse_fs_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fs_hz = _parse_fs_hz(d.pop("fs_hz", UNSET))

        def _parse_mapping(data: object) -> list[ChannelMappingIn] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                mapping_type_0 = []
                _mapping_type_0 = data
                for mapping_type_0_item_data in _mapping_type_0:
                    mapping_type_0_item = ChannelMappingIn.from_dict(
                        mapping_type_0_item_data
                    )

                    mapping_type_0.append(mapping_type_0_item)

                return mapping_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[ChannelMappingIn] | None | Unset, data)

        mapping = _parse_mapping(d.pop("mapping", UNSET))

        ingest_options = cls(
            fs_hz=fs_hz,
            mapping=mapping,
        )

        return ingest_options
