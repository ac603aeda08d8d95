from __future__ import annotations

from collections.abc import Mapping
from typing import (
    TYPE_CHECKING,
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)
from uuid import UUID

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.conditions import Conditions
    from ..models.statistics_build_axis_names import StatisticsBuildAxisNames


T = TypeVar("T", bound="StatisticsBuild")


@_attrs_define
class StatisticsBuild:
    """Statistics model per axis (table 6.3.4-1) from one ``statistics`` analysis.

    Attributes:
        analysis_ids (list[UUID]):
        source (Literal['statistics']):
        channels (list[str] | None | Unset): channels to model (default every channel of the result)
        axis_names (StatisticsBuildAxisNames | Unset): axis name per channel (default the channel name: Fx … Mz)
        conditions (Conditions | None | Unset): conditions of use (default: the speed range of the runs analysed)
        notes (str | Unset):  Default: ''.
    """

    analysis_ids: list[UUID]
    source: Literal["statistics"]
    channels: list[str] | None | Unset = UNSET
    axis_names: StatisticsBuildAxisNames | Unset = UNSET
    conditions: Conditions | None | Unset = UNSET
    notes: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        from ..models.conditions import Conditions

        analysis_ids = []
        for analysis_ids_item_data in self.analysis_ids:
            analysis_ids_item = str(analysis_ids_item_data)
            analysis_ids.append(analysis_ids_item)

        source = self.source

        channels: list[str] | None | Unset
        if isinstance(self.channels, Unset):
            channels = UNSET
        elif isinstance(self.channels, list):
            channels = self.channels

        else:
            channels = self.channels

        axis_names: dict[str, Any] | Unset = UNSET
        if not isinstance(self.axis_names, Unset):
            axis_names = self.axis_names.to_dict()

        conditions: dict[str, Any] | None | Unset
        if isinstance(self.conditions, Unset):
            conditions = UNSET
        elif isinstance(self.conditions, Conditions):
            conditions = self.conditions.to_dict()
        else:
            conditions = self.conditions

        notes = self.notes

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "analysis_ids": analysis_ids,
                "source": source,
            }
        )
        if channels is not UNSET:
            field_dict["channels"] = channels
        if axis_names is not UNSET:
            field_dict["axis_names"] = axis_names
        if conditions is not UNSET:
            field_dict["conditions"] = conditions
        if notes is not UNSET:
            field_dict["notes"] = notes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.conditions import Conditions
        from ..models.statistics_build_axis_names import StatisticsBuildAxisNames

        d = dict(src_dict)
        analysis_ids = []
        _analysis_ids = d.pop("analysis_ids")
        for analysis_ids_item_data in _analysis_ids:
            analysis_ids_item = UUID(analysis_ids_item_data)

            analysis_ids.append(analysis_ids_item)

        source = cast(Literal["statistics"], d.pop("source"))
        if source != "statistics":
            raise ValueError(f"source must match const 'statistics', got '{source}'")

        def _parse_channels(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                channels_type_0 = cast(list[str], data)

                return channels_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        channels = _parse_channels(d.pop("channels", UNSET))

        _axis_names = d.pop("axis_names", UNSET)
        axis_names: StatisticsBuildAxisNames | Unset
        if isinstance(_axis_names, Unset):
            axis_names = UNSET
        else:
            axis_names = StatisticsBuildAxisNames.from_dict(_axis_names)

        def _parse_conditions(data: object) -> Conditions | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                conditions_type_0 = Conditions.from_dict(data)

                return conditions_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Conditions | None | Unset, data)

        conditions = _parse_conditions(d.pop("conditions", UNSET))

        notes = d.pop("notes", UNSET)

        statistics_build = cls(
            analysis_ids=analysis_ids,
            source=source,
            channels=channels,
            axis_names=axis_names,
            conditions=conditions,
            notes=notes,
        )

        return statistics_build
