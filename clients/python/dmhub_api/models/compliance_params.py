from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.compliance_params_measured_quantity import (
    ComplianceParamsMeasuredQuantity,
)
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.compliance_params_channel_axes import ComplianceParamsChannelAxes


T = TypeVar("T", bound="ComplianceParams")


@_attrs_define
class ComplianceParams:
    """``compliance``: judge a measured analysis (a ``spectrum`` result — with its background S/N mask
    when it has one — or a ``lines`` table), a model version, or a model version at a speed, against the
    envelope lines of a requirement set; optionally compare the measurement with a model version
    (flight model vs model).

    Quantities must match the envelope's (kind, unit, Δf): ``measured_quantity="auto"`` picks the
    envelope's from a spectrum (PSD or narrowband RMS of the analysis's own bins); anything else that does
    not match is refused before the job exists, unless ``convert`` allows a defined conversion
    (sqrt(PSD·Δf), 0-p ↔ rms by √2), which the report records.

        Attributes:
            requirement_set_id (UUID):
            lines (list[str] | None | Unset): envelope lines to judge against (default all)
            analysis_id (None | Unset | UUID): a spectrum or lines analysis
            model_version_id (None | Unset | UUID): a model version
            speed_rpm (float | None | Unset): speed [rpm] to evaluate speed-dependent models at (default the analysed run's
                speed)
            speed_range_rpm (list[float] | None | Unset): model subject: judge at every speed of [lo, hi] rpm (a uniform
                grid of speed_points plus every speed where a line h·Ω crosses an envelope breakpoint or a wheel mode); default,
                when the model is speed dependent and speed_rpm is not given: the model's own speed range
            speed_points (int | Unset): uniform points of the speed grid (both ends included) Default: 201.
            measured_quantity (ComplianceParamsMeasuredQuantity | Unset): which quantity of the analysis to judge (auto: the
                envelope's) Default: ComplianceParamsMeasuredQuantity.AUTO.
            convert (bool | Unset): allow a defined conversion to the envelope's quantity Default: False.
            use_background (bool | Unset): bins below the analysis's background S/N threshold are not assessable Default:
                True.
            compare_model_version_id (None | Unset | UUID): flight model vs model: flag where the measurement is above this
                model
            channel_axes (ComplianceParamsChannelAxes | Unset): requirement axis of each measured channel (default the same
                name)
            delta_f_hz (float | Unset): model subject against a PSD envelope: the grid spacing k·Δf Default: 1.0.
            match_tolerance_hz (float | Unset): line matching (model comparison) Default: 0.5.
            match_tolerance_rel (float | Unset):  Default: 0.0.
    """

    requirement_set_id: UUID
    lines: list[str] | None | Unset = UNSET
    analysis_id: None | Unset | UUID = UNSET
    model_version_id: None | Unset | UUID = UNSET
    speed_rpm: float | None | Unset = UNSET
    speed_range_rpm: list[float] | None | Unset = UNSET
    speed_points: int | Unset = 201
    measured_quantity: ComplianceParamsMeasuredQuantity | Unset = (
        ComplianceParamsMeasuredQuantity.AUTO
    )
    convert: bool | Unset = False
    use_background: bool | Unset = True
    compare_model_version_id: None | Unset | UUID = UNSET
    channel_axes: ComplianceParamsChannelAxes | Unset = UNSET
    delta_f_hz: float | Unset = 1.0
    match_tolerance_hz: float | Unset = 0.5
    match_tolerance_rel: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        requirement_set_id = str(self.requirement_set_id)

        lines: list[str] | None | Unset
        if isinstance(self.lines, Unset):
            lines = UNSET
        elif isinstance(self.lines, list):
            lines = self.lines

        else:
            lines = self.lines

        analysis_id: None | str | Unset
        if isinstance(self.analysis_id, Unset):
            analysis_id = UNSET
        elif isinstance(self.analysis_id, UUID):
            analysis_id = str(self.analysis_id)
        else:
            analysis_id = self.analysis_id

        model_version_id: None | str | Unset
        if isinstance(self.model_version_id, Unset):
            model_version_id = UNSET
        elif isinstance(self.model_version_id, UUID):
            model_version_id = str(self.model_version_id)
        else:
            model_version_id = self.model_version_id

        speed_rpm: float | None | Unset
        if isinstance(self.speed_rpm, Unset):
            speed_rpm = UNSET
        else:
            speed_rpm = self.speed_rpm

        speed_range_rpm: list[float] | None | Unset
        if isinstance(self.speed_range_rpm, Unset):
            speed_range_rpm = UNSET
        elif isinstance(self.speed_range_rpm, list):
            speed_range_rpm = []
            for speed_range_rpm_type_0_item_data in self.speed_range_rpm:
                speed_range_rpm_type_0_item: float
                speed_range_rpm_type_0_item = speed_range_rpm_type_0_item_data
                speed_range_rpm.append(speed_range_rpm_type_0_item)

        else:
            speed_range_rpm = self.speed_range_rpm

        speed_points = self.speed_points

        measured_quantity: str | Unset = UNSET
        if not isinstance(self.measured_quantity, Unset):
            measured_quantity = self.measured_quantity.value

        convert = self.convert

        use_background = self.use_background

        compare_model_version_id: None | str | Unset
        if isinstance(self.compare_model_version_id, Unset):
            compare_model_version_id = UNSET
        elif isinstance(self.compare_model_version_id, UUID):
            compare_model_version_id = str(self.compare_model_version_id)
        else:
            compare_model_version_id = self.compare_model_version_id

        channel_axes: dict[str, Any] | Unset = UNSET
        if not isinstance(self.channel_axes, Unset):
            channel_axes = self.channel_axes.to_dict()

        delta_f_hz = self.delta_f_hz

        match_tolerance_hz = self.match_tolerance_hz

        match_tolerance_rel = self.match_tolerance_rel

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "requirement_set_id": requirement_set_id,
            }
        )
        if lines is not UNSET:
            field_dict["lines"] = lines
        if analysis_id is not UNSET:
            field_dict["analysis_id"] = analysis_id
        if model_version_id is not UNSET:
            field_dict["model_version_id"] = model_version_id
        if speed_rpm is not UNSET:
            field_dict["speed_rpm"] = speed_rpm
        if speed_range_rpm is not UNSET:
            field_dict["speed_range_rpm"] = speed_range_rpm
        if speed_points is not UNSET:
            field_dict["speed_points"] = speed_points
        if measured_quantity is not UNSET:
            field_dict["measured_quantity"] = measured_quantity
        if convert is not UNSET:
            field_dict["convert"] = convert
        if use_background is not UNSET:
            field_dict["use_background"] = use_background
        if compare_model_version_id is not UNSET:
            field_dict["compare_model_version_id"] = compare_model_version_id
        if channel_axes is not UNSET:
            field_dict["channel_axes"] = channel_axes
        if delta_f_hz is not UNSET:
            field_dict["delta_f_hz"] = delta_f_hz
        if match_tolerance_hz is not UNSET:
            field_dict["match_tolerance_hz"] = match_tolerance_hz
        if match_tolerance_rel is not UNSET:
            field_dict["match_tolerance_rel"] = match_tolerance_rel

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.compliance_params_channel_axes import ComplianceParamsChannelAxes

        d = dict(src_dict)
        requirement_set_id = UUID(d.pop("requirement_set_id"))

        def _parse_lines(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                lines_type_0 = cast(list[str], data)

                return lines_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        lines = _parse_lines(d.pop("lines", UNSET))

        def _parse_analysis_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                analysis_id_type_0 = UUID(data)

                return analysis_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        analysis_id = _parse_analysis_id(d.pop("analysis_id", UNSET))

        def _parse_model_version_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                model_version_id_type_0 = UUID(data)

                return model_version_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        model_version_id = _parse_model_version_id(d.pop("model_version_id", UNSET))

        def _parse_speed_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm", UNSET))

        def _parse_speed_range_rpm(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                speed_range_rpm_type_0 = []
                _speed_range_rpm_type_0 = data
                for speed_range_rpm_type_0_item_data in _speed_range_rpm_type_0:

                    def _parse_speed_range_rpm_type_0_item(data: object) -> float:
                        return cast(float, data)

                    speed_range_rpm_type_0_item = _parse_speed_range_rpm_type_0_item(
                        speed_range_rpm_type_0_item_data
                    )

                    speed_range_rpm_type_0.append(speed_range_rpm_type_0_item)

                return speed_range_rpm_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        speed_range_rpm = _parse_speed_range_rpm(d.pop("speed_range_rpm", UNSET))

        speed_points = d.pop("speed_points", UNSET)

        _measured_quantity = d.pop("measured_quantity", UNSET)
        measured_quantity: ComplianceParamsMeasuredQuantity | Unset
        if isinstance(_measured_quantity, Unset):
            measured_quantity = UNSET
        else:
            measured_quantity = ComplianceParamsMeasuredQuantity(_measured_quantity)

        convert = d.pop("convert", UNSET)

        use_background = d.pop("use_background", UNSET)

        def _parse_compare_model_version_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                compare_model_version_id_type_0 = UUID(data)

                return compare_model_version_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        compare_model_version_id = _parse_compare_model_version_id(
            d.pop("compare_model_version_id", UNSET)
        )

        _channel_axes = d.pop("channel_axes", UNSET)
        channel_axes: ComplianceParamsChannelAxes | Unset
        if isinstance(_channel_axes, Unset):
            channel_axes = UNSET
        else:
            channel_axes = ComplianceParamsChannelAxes.from_dict(_channel_axes)

        delta_f_hz = d.pop("delta_f_hz", UNSET)

        match_tolerance_hz = d.pop("match_tolerance_hz", UNSET)

        match_tolerance_rel = d.pop("match_tolerance_rel", UNSET)

        compliance_params = cls(
            requirement_set_id=requirement_set_id,
            lines=lines,
            analysis_id=analysis_id,
            model_version_id=model_version_id,
            speed_rpm=speed_rpm,
            speed_range_rpm=speed_range_rpm,
            speed_points=speed_points,
            measured_quantity=measured_quantity,
            convert=convert,
            use_background=use_background,
            compare_model_version_id=compare_model_version_id,
            channel_axes=channel_axes,
            delta_f_hz=delta_f_hz,
            match_tolerance_hz=match_tolerance_hz,
            match_tolerance_rel=match_tolerance_rel,
        )

        return compliance_params
