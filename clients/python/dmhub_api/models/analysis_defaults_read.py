from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.analysis_defaults_read_averages_item import (
    AnalysisDefaultsReadAveragesItem,
)
from ..models.analysis_defaults_read_equipment_kind import (
    AnalysisDefaultsReadEquipmentKind,
)
from ..models.analysis_defaults_read_method_type_0 import (
    AnalysisDefaultsReadMethodType0,
)
from ..models.analysis_defaults_read_window import AnalysisDefaultsReadWindow

if TYPE_CHECKING:
    from ..models.analysis_defaults_read_param_bounds import (
        AnalysisDefaultsReadParamBounds,
    )
    from ..models.analysis_defaults_read_param_choices import (
        AnalysisDefaultsReadParamChoices,
    )
    from ..models.analysis_defaults_read_param_defaults import (
        AnalysisDefaultsReadParamDefaults,
    )
    from ..models.analysis_defaults_read_params import AnalysisDefaultsReadParams
    from ..models.analysis_defaults_read_windows import AnalysisDefaultsReadWindows


T = TypeVar("T", bound="AnalysisDefaultsRead")


@_attrs_define
class AnalysisDefaultsRead:
    """What the server uses for each processing parameter left out (``null``) for one equipment kind and
    measurement method (``analyses/defaults.py``: the case table of DOMAIN.md §4, manual §10), and the
    vocabularies of the analysis forms. A result's ``resolved`` parameters say what was computed.

        Attributes:
            equipment_kind (AnalysisDefaultsReadEquipmentKind):
            method (AnalysisDefaultsReadMethodType0 | None):
            key (str): the case's short name: wheel_kistler, wheel_air, iru, drive, other …
            case (str): the case, with the manual's section
            window (AnalysisDefaultsReadWindow):
            resolution_hz (float | None): frequency resolution [Hz]; null when segment_s is set
            segment_s (float | None): segment duration [s]; null when resolution_hz is set
            overlap (float):
            zero_pad_pow2 (bool): zero-pad a default segment to the next power of two
            remove_mean (bool):
            detrend_order (int | None):
            lowpass_hz (float | None):
            highpass_hz (float | None):
            band_hz (list[float | None]): band of interest [low, high] in Hz, null = open
            windows (AnalysisDefaultsReadWindows): every window of table VI.1-1 with its cosine coefficients a0, a1, …
            averages (list[AnalysisDefaultsReadAveragesItem]):
            params (AnalysisDefaultsReadParams): the parameter fields of each analysis kind (nothing else may be sent in its
                params)
            param_defaults (AnalysisDefaultsReadParamDefaults): per analysis kind: field → the default of the kind's
                parameter model (null: the processing default above applies); fields without one are required
            param_bounds (AnalysisDefaultsReadParamBounds): per analysis kind: field → the bounds the server checks (ge, gt,
                le, lt)
            param_choices (AnalysisDefaultsReadParamChoices): per analysis kind: field → the values it may take (a closed
                vocabulary)
    """

    equipment_kind: AnalysisDefaultsReadEquipmentKind
    method: AnalysisDefaultsReadMethodType0 | None
    key: str
    case: str
    window: AnalysisDefaultsReadWindow
    resolution_hz: float | None
    segment_s: float | None
    overlap: float
    zero_pad_pow2: bool
    remove_mean: bool
    detrend_order: int | None
    lowpass_hz: float | None
    highpass_hz: float | None
    band_hz: list[float | None]
    windows: AnalysisDefaultsReadWindows
    averages: list[AnalysisDefaultsReadAveragesItem]
    params: AnalysisDefaultsReadParams
    param_defaults: AnalysisDefaultsReadParamDefaults
    param_bounds: AnalysisDefaultsReadParamBounds
    param_choices: AnalysisDefaultsReadParamChoices
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        equipment_kind = self.equipment_kind.value

        method: None | str
        if isinstance(self.method, AnalysisDefaultsReadMethodType0):
            method = self.method.value
        else:
            method = self.method

        key = self.key

        case = self.case

        window = self.window.value

        resolution_hz: float | None
        resolution_hz = self.resolution_hz

        segment_s: float | None
        segment_s = self.segment_s

        overlap = self.overlap

        zero_pad_pow2 = self.zero_pad_pow2

        remove_mean = self.remove_mean

        detrend_order: int | None
        detrend_order = self.detrend_order

        lowpass_hz: float | None
        lowpass_hz = self.lowpass_hz

        highpass_hz: float | None
        highpass_hz = self.highpass_hz

        band_hz = []
        for band_hz_item_data in self.band_hz:
            band_hz_item: float | None
            band_hz_item = band_hz_item_data
            band_hz.append(band_hz_item)

        windows = self.windows.to_dict()

        averages = []
        for averages_item_data in self.averages:
            averages_item = averages_item_data.value
            averages.append(averages_item)

        params = self.params.to_dict()

        param_defaults = self.param_defaults.to_dict()

        param_bounds = self.param_bounds.to_dict()

        param_choices = self.param_choices.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "equipment_kind": equipment_kind,
                "method": method,
                "key": key,
                "case": case,
                "window": window,
                "resolution_hz": resolution_hz,
                "segment_s": segment_s,
                "overlap": overlap,
                "zero_pad_pow2": zero_pad_pow2,
                "remove_mean": remove_mean,
                "detrend_order": detrend_order,
                "lowpass_hz": lowpass_hz,
                "highpass_hz": highpass_hz,
                "band_hz": band_hz,
                "windows": windows,
                "averages": averages,
                "params": params,
                "param_defaults": param_defaults,
                "param_bounds": param_bounds,
                "param_choices": param_choices,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.analysis_defaults_read_param_bounds import (
            AnalysisDefaultsReadParamBounds,
        )
        from ..models.analysis_defaults_read_param_choices import (
            AnalysisDefaultsReadParamChoices,
        )
        from ..models.analysis_defaults_read_param_defaults import (
            AnalysisDefaultsReadParamDefaults,
        )
        from ..models.analysis_defaults_read_params import AnalysisDefaultsReadParams
        from ..models.analysis_defaults_read_windows import AnalysisDefaultsReadWindows

        d = dict(src_dict)
        equipment_kind = AnalysisDefaultsReadEquipmentKind(d.pop("equipment_kind"))

        def _parse_method(data: object) -> AnalysisDefaultsReadMethodType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                method_type_0 = AnalysisDefaultsReadMethodType0(data)

                return method_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(AnalysisDefaultsReadMethodType0 | None, data)

        method = _parse_method(d.pop("method"))

        key = d.pop("key")

        case = d.pop("case")

        window = AnalysisDefaultsReadWindow(d.pop("window"))

        def _parse_resolution_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        resolution_hz = _parse_resolution_hz(d.pop("resolution_hz"))

        def _parse_segment_s(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        segment_s = _parse_segment_s(d.pop("segment_s"))

        overlap = d.pop("overlap")

        zero_pad_pow2 = d.pop("zero_pad_pow2")

        remove_mean = d.pop("remove_mean")

        def _parse_detrend_order(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        detrend_order = _parse_detrend_order(d.pop("detrend_order"))

        def _parse_lowpass_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        lowpass_hz = _parse_lowpass_hz(d.pop("lowpass_hz"))

        def _parse_highpass_hz(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        highpass_hz = _parse_highpass_hz(d.pop("highpass_hz"))

        band_hz = []
        _band_hz = d.pop("band_hz")
        for band_hz_item_data in _band_hz:

            def _parse_band_hz_item(data: object) -> float | None:
                if data is None:
                    return data
                return cast(float | None, data)

            band_hz_item = _parse_band_hz_item(band_hz_item_data)

            band_hz.append(band_hz_item)

        windows = AnalysisDefaultsReadWindows.from_dict(d.pop("windows"))

        averages = []
        _averages = d.pop("averages")
        for averages_item_data in _averages:
            averages_item = AnalysisDefaultsReadAveragesItem(averages_item_data)

            averages.append(averages_item)

        params = AnalysisDefaultsReadParams.from_dict(d.pop("params"))

        param_defaults = AnalysisDefaultsReadParamDefaults.from_dict(
            d.pop("param_defaults")
        )

        param_bounds = AnalysisDefaultsReadParamBounds.from_dict(d.pop("param_bounds"))

        param_choices = AnalysisDefaultsReadParamChoices.from_dict(
            d.pop("param_choices")
        )

        analysis_defaults_read = cls(
            equipment_kind=equipment_kind,
            method=method,
            key=key,
            case=case,
            window=window,
            resolution_hz=resolution_hz,
            segment_s=segment_s,
            overlap=overlap,
            zero_pad_pow2=zero_pad_pow2,
            remove_mean=remove_mean,
            detrend_order=detrend_order,
            lowpass_hz=lowpass_hz,
            highpass_hz=highpass_hz,
            band_hz=band_hz,
            windows=windows,
            averages=averages,
            params=params,
            param_defaults=param_defaults,
            param_bounds=param_bounds,
            param_choices=param_choices,
        )

        analysis_defaults_read.additional_properties = d
        return analysis_defaults_read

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
