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

from ..models.lines_build_missing import LinesBuildMissing
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.conditions import Conditions
    from ..models.lines_build_axis_names import LinesBuildAxisNames
    from ..models.variation_spec import VariationSpec


T = TypeVar("T", bound="LinesBuild")


@_attrs_define
class LinesBuild:
    """Line spectrum per axis from ``lines`` analyses (band-power rms of each line); several analyses
    (units, runs) are combined line by line, matched by frequency.

        Attributes:
            analysis_ids (list[UUID]):
            source (Literal['lines']):
            channels (list[str] | None | Unset): channels to model (default every channel of the result)
            axis_names (LinesBuildAxisNames | Unset): axis name per channel (default the channel name: Fx … Mz)
            conditions (Conditions | None | Unset): conditions of use (default: the speed range of the runs analysed)
            notes (str | Unset):  Default: ''.
            variation (None | Unset | VariationSpec): required with several analyses
            tolerance_hz (float | Unset): line matching: |Δf| ≤ max(tol_hz, tol_rel·f) Default: 0.5.
            tolerance_rel (float | Unset):  Default: 0.0.
            missing (LinesBuildMissing | Unset):  Default: LinesBuildMissing.SKIP.
            f_min_hz (float | None | Unset):
            f_max_hz (float | None | Unset):
    """

    analysis_ids: list[UUID]
    source: Literal["lines"]
    channels: list[str] | None | Unset = UNSET
    axis_names: LinesBuildAxisNames | Unset = UNSET
    conditions: Conditions | None | Unset = UNSET
    notes: str | Unset = ""
    variation: None | Unset | VariationSpec = UNSET
    tolerance_hz: float | Unset = 0.5
    tolerance_rel: float | Unset = 0.0
    missing: LinesBuildMissing | Unset = LinesBuildMissing.SKIP
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.conditions import Conditions
        from ..models.variation_spec import VariationSpec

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

        variation: dict[str, Any] | None | Unset
        if isinstance(self.variation, Unset):
            variation = UNSET
        elif isinstance(self.variation, VariationSpec):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        tolerance_hz = self.tolerance_hz

        tolerance_rel = self.tolerance_rel

        missing: str | Unset = UNSET
        if not isinstance(self.missing, Unset):
            missing = self.missing.value

        f_min_hz: float | None | Unset
        if isinstance(self.f_min_hz, Unset):
            f_min_hz = UNSET
        else:
            f_min_hz = self.f_min_hz

        f_max_hz: float | None | Unset
        if isinstance(self.f_max_hz, Unset):
            f_max_hz = UNSET
        else:
            f_max_hz = self.f_max_hz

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
        if variation is not UNSET:
            field_dict["variation"] = variation
        if tolerance_hz is not UNSET:
            field_dict["tolerance_hz"] = tolerance_hz
        if tolerance_rel is not UNSET:
            field_dict["tolerance_rel"] = tolerance_rel
        if missing is not UNSET:
            field_dict["missing"] = missing
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.conditions import Conditions
        from ..models.lines_build_axis_names import LinesBuildAxisNames
        from ..models.variation_spec import VariationSpec

        d = dict(src_dict)
        analysis_ids = []
        _analysis_ids = d.pop("analysis_ids")
        for analysis_ids_item_data in _analysis_ids:
            analysis_ids_item = UUID(analysis_ids_item_data)

            analysis_ids.append(analysis_ids_item)

        source = cast(Literal["lines"], d.pop("source"))
        if source != "lines":
            raise ValueError(f"source must match const 'lines', got '{source}'")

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
        axis_names: LinesBuildAxisNames | Unset
        if isinstance(_axis_names, Unset):
            axis_names = UNSET
        else:
            axis_names = LinesBuildAxisNames.from_dict(_axis_names)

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

        def _parse_variation(data: object) -> None | Unset | VariationSpec:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = VariationSpec.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | VariationSpec, data)

        variation = _parse_variation(d.pop("variation", UNSET))

        tolerance_hz = d.pop("tolerance_hz", UNSET)

        tolerance_rel = d.pop("tolerance_rel", UNSET)

        _missing = d.pop("missing", UNSET)
        missing: LinesBuildMissing | Unset
        if isinstance(_missing, Unset):
            missing = UNSET
        else:
            missing = LinesBuildMissing(_missing)

        def _parse_f_min_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_min_hz = _parse_f_min_hz(d.pop("f_min_hz", UNSET))

        def _parse_f_max_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_max_hz = _parse_f_max_hz(d.pop("f_max_hz", UNSET))

        lines_build = cls(
            analysis_ids=analysis_ids,
            source=source,
            channels=channels,
            axis_names=axis_names,
            conditions=conditions,
            notes=notes,
            variation=variation,
            tolerance_hz=tolerance_hz,
            tolerance_rel=tolerance_rel,
            missing=missing,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
        )

        return lines_build
