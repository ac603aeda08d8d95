from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.preview_channel import PreviewChannel


T = TypeVar("T", bound="PreviewRead")


@_attrs_define
class PreviewRead:
    """Min/max envelope of a time window: each bucket of ``bucket_samples`` samples contributes its
    minimum and maximum, in time order, so no peak is lost.

        Attributes:
            recording_id (UUID):
            t_start_s (float):
            t_end_s (float):
            bucket_samples (int):
            channels (list[PreviewChannel]):
    """

    recording_id: UUID
    t_start_s: float
    t_end_s: float
    bucket_samples: int
    channels: list[PreviewChannel]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        recording_id = str(self.recording_id)

        t_start_s = self.t_start_s

        t_end_s = self.t_end_s

        bucket_samples = self.bucket_samples

        channels = []
        for channels_item_data in self.channels:
            channels_item = channels_item_data.to_dict()
            channels.append(channels_item)

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "recording_id": recording_id,
                "t_start_s": t_start_s,
                "t_end_s": t_end_s,
                "bucket_samples": bucket_samples,
                "channels": channels,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.preview_channel import PreviewChannel

        d = dict(src_dict)
        recording_id = UUID(d.pop("recording_id"))

        t_start_s = d.pop("t_start_s")

        t_end_s = d.pop("t_end_s")

        bucket_samples = d.pop("bucket_samples")

        channels = []
        _channels = d.pop("channels")
        for channels_item_data in _channels:
            channels_item = PreviewChannel.from_dict(channels_item_data)

            channels.append(channels_item)

        preview_read = cls(
            recording_id=recording_id,
            t_start_s=t_start_s,
            t_end_s=t_end_s,
            bucket_samples=bucket_samples,
            channels=channels,
        )

        preview_read.additional_properties = d
        return preview_read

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
