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

from ..models.waterfall_build_mode import WaterfallBuildMode
from ..models.waterfall_build_quantity import WaterfallBuildQuantity
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.conditions import Conditions
    from ..models.variation_spec import VariationSpec
    from ..models.waterfall_build_axis_names import WaterfallBuildAxisNames


T = TypeVar("T", bound="WaterfallBuild")


@_attrs_define
class WaterfallBuild:
    """A speed-dependent model per axis from ``waterfall`` analyses, ``mode``:

    * ``per_order`` (default): the harmonic model m(t) = Σ C_i Ω² sin(h_i Ω t + φ_i) from one waterfall of
      constant-speed runs (ridges through the origin, C_i by least squares against Ω²);
    * ``per_speed``: a speed spectrum — the waterfall's narrowband RMS (or PSD) at each measured speed,
      interpolated in power between them and refused outside them; several waterfalls (units of one
      design, measured at the same speeds) are combined per speed and bin (``variation``, table 6.3.5-1).

        Attributes:
            analysis_ids (list[UUID]): one waterfall (per_order); one or more (per_speed)
            source (Literal['waterfall']):
            channels (list[str] | None | Unset): channels to model (default every channel of the result)
            axis_names (WaterfallBuildAxisNames | Unset): axis name per channel (default the channel name: Fx … Mz)
            conditions (Conditions | None | Unset): conditions of use (default: the speed range of the runs analysed)
            notes (str | Unset):  Default: ''.
            mode (WaterfallBuildMode | Unset): per_order: harmonic model (one analysis); per_speed: a spectrum at each
                measured speed Default: WaterfallBuildMode.PER_ORDER.
            quantity (WaterfallBuildQuantity | Unset): per_speed: the waterfall quantity the model stores Default:
                WaterfallBuildQuantity.NARROWBAND_RMS.
            variation (None | Unset | VariationSpec): per_speed: how several waterfalls are combined (required with several)
            f_min_hz (float | None | Unset): per_speed: lowest frequency kept [Hz]
            f_max_hz (float | None | Unset): per_speed: highest frequency kept [Hz]
            speed_tolerance_rpm (float | Unset): per_speed with several waterfalls: their speeds must agree within this
                [rpm] Default: 0.5.
            mode_freq_hz (list[float] | Unset): structural modes whose crossings are not fitted
            mode_tolerance (float | Unset):  Default: 0.1.
            detection_snr (float | Unset): peak above the running-median floor Default: 10.0.
            min_runs (int | Unset): speeds a ridge must be seen at Default: 3.
            cluster_tolerance (float | Unset):  Default: 0.01.
            line_half_width_bins (int | Unset):  Default: 3.
            h_max (float | None | Unset): highest harmonic number searched
            phase_max_spread_rad (float | Unset): per_order: a harmonic's phase (weighted circular mean of φ_h − h·φ_1 over
                the fit speeds) is kept when the circular standard deviation over the speeds is at most this [rad] Default:
                0.35.
    """

    analysis_ids: list[UUID]
    source: Literal["waterfall"]
    channels: list[str] | None | Unset = UNSET
    axis_names: WaterfallBuildAxisNames | Unset = UNSET
    conditions: Conditions | None | Unset = UNSET
    notes: str | Unset = ""
    mode: WaterfallBuildMode | Unset = WaterfallBuildMode.PER_ORDER
    quantity: WaterfallBuildQuantity | Unset = WaterfallBuildQuantity.NARROWBAND_RMS
    variation: None | Unset | VariationSpec = UNSET
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET
    speed_tolerance_rpm: float | Unset = 0.5
    mode_freq_hz: list[float] | Unset = UNSET
    mode_tolerance: float | Unset = 0.1
    detection_snr: float | Unset = 10.0
    min_runs: int | Unset = 3
    cluster_tolerance: float | Unset = 0.01
    line_half_width_bins: int | Unset = 3
    h_max: float | None | Unset = UNSET
    phase_max_spread_rad: float | Unset = 0.35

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

        mode: str | Unset = UNSET
        if not isinstance(self.mode, Unset):
            mode = self.mode.value

        quantity: str | Unset = UNSET
        if not isinstance(self.quantity, Unset):
            quantity = self.quantity.value

        variation: dict[str, Any] | None | Unset
        if isinstance(self.variation, Unset):
            variation = UNSET
        elif isinstance(self.variation, VariationSpec):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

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

        speed_tolerance_rpm = self.speed_tolerance_rpm

        mode_freq_hz: list[float] | Unset = UNSET
        if not isinstance(self.mode_freq_hz, Unset):
            mode_freq_hz = self.mode_freq_hz

        mode_tolerance = self.mode_tolerance

        detection_snr = self.detection_snr

        min_runs = self.min_runs

        cluster_tolerance = self.cluster_tolerance

        line_half_width_bins = self.line_half_width_bins

        h_max: float | None | Unset
        if isinstance(self.h_max, Unset):
            h_max = UNSET
        else:
            h_max = self.h_max

        phase_max_spread_rad = self.phase_max_spread_rad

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
        if mode is not UNSET:
            field_dict["mode"] = mode
        if quantity is not UNSET:
            field_dict["quantity"] = quantity
        if variation is not UNSET:
            field_dict["variation"] = variation
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if speed_tolerance_rpm is not UNSET:
            field_dict["speed_tolerance_rpm"] = speed_tolerance_rpm
        if mode_freq_hz is not UNSET:
            field_dict["mode_freq_hz"] = mode_freq_hz
        if mode_tolerance is not UNSET:
            field_dict["mode_tolerance"] = mode_tolerance
        if detection_snr is not UNSET:
            field_dict["detection_snr"] = detection_snr
        if min_runs is not UNSET:
            field_dict["min_runs"] = min_runs
        if cluster_tolerance is not UNSET:
            field_dict["cluster_tolerance"] = cluster_tolerance
        if line_half_width_bins is not UNSET:
            field_dict["line_half_width_bins"] = line_half_width_bins
        if h_max is not UNSET:
            field_dict["h_max"] = h_max
        if phase_max_spread_rad is not UNSET:
            field_dict["phase_max_spread_rad"] = phase_max_spread_rad

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.conditions import Conditions
        from ..models.variation_spec import VariationSpec
        from ..models.waterfall_build_axis_names import WaterfallBuildAxisNames

        d = dict(src_dict)
        analysis_ids = []
        _analysis_ids = d.pop("analysis_ids")
        for analysis_ids_item_data in _analysis_ids:
            analysis_ids_item = UUID(analysis_ids_item_data)

            analysis_ids.append(analysis_ids_item)

        source = cast(Literal["waterfall"], d.pop("source"))
        if source != "waterfall":
            raise ValueError(f"source must match const 'waterfall', got '{source}'")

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
        axis_names: WaterfallBuildAxisNames | Unset
        if isinstance(_axis_names, Unset):
            axis_names = UNSET
        else:
            axis_names = WaterfallBuildAxisNames.from_dict(_axis_names)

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

        _mode = d.pop("mode", UNSET)
        mode: WaterfallBuildMode | Unset
        if isinstance(_mode, Unset):
            mode = UNSET
        else:
            mode = WaterfallBuildMode(_mode)

        _quantity = d.pop("quantity", UNSET)
        quantity: WaterfallBuildQuantity | Unset
        if isinstance(_quantity, Unset):
            quantity = UNSET
        else:
            quantity = WaterfallBuildQuantity(_quantity)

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

        speed_tolerance_rpm = d.pop("speed_tolerance_rpm", UNSET)

        mode_freq_hz = cast(list[float], d.pop("mode_freq_hz", UNSET))

        mode_tolerance = d.pop("mode_tolerance", UNSET)

        detection_snr = d.pop("detection_snr", UNSET)

        min_runs = d.pop("min_runs", UNSET)

        cluster_tolerance = d.pop("cluster_tolerance", UNSET)

        line_half_width_bins = d.pop("line_half_width_bins", UNSET)

        def _parse_h_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        h_max = _parse_h_max(d.pop("h_max", UNSET))

        phase_max_spread_rad = d.pop("phase_max_spread_rad", UNSET)

        waterfall_build = cls(
            analysis_ids=analysis_ids,
            source=source,
            channels=channels,
            axis_names=axis_names,
            conditions=conditions,
            notes=notes,
            mode=mode,
            quantity=quantity,
            variation=variation,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            speed_tolerance_rpm=speed_tolerance_rpm,
            mode_freq_hz=mode_freq_hz,
            mode_tolerance=mode_tolerance,
            detection_snr=detection_snr,
            min_runs=min_runs,
            cluster_tolerance=cluster_tolerance,
            line_half_width_bins=line_half_width_bins,
            h_max=h_max,
            phase_max_spread_rad=phase_max_spread_rad,
        )

        return waterfall_build
