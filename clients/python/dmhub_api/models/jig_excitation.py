from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar
from uuid import UUID

from attrs import define as _attrs_define

from ..models.jig_excitation_axis import JigExcitationAxis

T = TypeVar("T", bound="JigExcitation")


@_attrs_define
class JigExcitation:
    """One hammer / shaker test: a recording with the excitation force at one point along one axis and
    the six dynamometer outputs.

        Attributes:
            recording_id (UUID):
            channel (str): the excitation-force channel of that recording
            point (int): index into points_m
            axis (JigExcitationAxis):
    """

    recording_id: UUID
    channel: str
    point: int
    axis: JigExcitationAxis

    def to_dict(self) -> dict[str, Any]:
        recording_id = str(self.recording_id)

        channel = self.channel

        point = self.point

        axis = self.axis.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "recording_id": recording_id,
                "channel": channel,
                "point": point,
                "axis": axis,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        recording_id = UUID(d.pop("recording_id"))

        channel = d.pop("channel")

        point = d.pop("point")

        axis = JigExcitationAxis(d.pop("axis"))

        jig_excitation = cls(
            recording_id=recording_id,
            channel=channel,
            point=point,
            axis=axis,
        )

        return jig_excitation
