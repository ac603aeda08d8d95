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

from ..models.spectrum_build_quantity import SpectrumBuildQuantity
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.conditions import Conditions
    from ..models.spectrum_build_axis_names import SpectrumBuildAxisNames
    from ..models.variation_spec import VariationSpec


T = TypeVar("T", bound="SpectrumBuild")


@_attrs_define
class SpectrumBuild:
    """Continuous spectrum per axis (PSD or narrowband RMS) from ``spectrum`` analyses; several analyses are
    combined bin by bin (envelope: worst-case; or margin, mean + kσ, RMS).

        Attributes:
            analysis_ids (list[UUID]):
            source (Literal['spectrum']):
            channels (list[str] | None | Unset): channels to model (default every channel of the result)
            axis_names (SpectrumBuildAxisNames | Unset): axis name per channel (default the channel name: Fx … Mz)
            conditions (Conditions | None | Unset): conditions of use (default: the speed range of the runs analysed)
            notes (str | Unset):  Default: ''.
            quantity (SpectrumBuildQuantity | Unset):  Default: SpectrumBuildQuantity.PSD.
            variation (None | Unset | VariationSpec): required with several analyses
            f_min_hz (float | None | Unset): lowest frequency kept [Hz]
            f_max_hz (float | None | Unset): highest frequency kept [Hz]
            cross_spectra (bool | None | Unset): store the cross-spectral matrix of the modelled axes (mean over the
                analyses, rescaled to the model's auto spectra): true requires every analysis to have one (spectrum with
                cross_spectra), false leaves it out, null (default) stores it when every analysis has one
    """

    analysis_ids: list[UUID]
    source: Literal["spectrum"]
    channels: list[str] | None | Unset = UNSET
    axis_names: SpectrumBuildAxisNames | Unset = UNSET
    conditions: Conditions | None | Unset = UNSET
    notes: str | Unset = ""
    quantity: SpectrumBuildQuantity | Unset = SpectrumBuildQuantity.PSD
    variation: None | Unset | VariationSpec = UNSET
    f_min_hz: float | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET
    cross_spectra: bool | None | Unset = UNSET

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

        cross_spectra: bool | None | Unset
        if isinstance(self.cross_spectra, Unset):
            cross_spectra = UNSET
        else:
            cross_spectra = self.cross_spectra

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
        if quantity is not UNSET:
            field_dict["quantity"] = quantity
        if variation is not UNSET:
            field_dict["variation"] = variation
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if cross_spectra is not UNSET:
            field_dict["cross_spectra"] = cross_spectra

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.conditions import Conditions
        from ..models.spectrum_build_axis_names import SpectrumBuildAxisNames
        from ..models.variation_spec import VariationSpec

        d = dict(src_dict)
        analysis_ids = []
        _analysis_ids = d.pop("analysis_ids")
        for analysis_ids_item_data in _analysis_ids:
            analysis_ids_item = UUID(analysis_ids_item_data)

            analysis_ids.append(analysis_ids_item)

        source = cast(Literal["spectrum"], d.pop("source"))
        if source != "spectrum":
            raise ValueError(f"source must match const 'spectrum', got '{source}'")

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
        axis_names: SpectrumBuildAxisNames | Unset
        if isinstance(_axis_names, Unset):
            axis_names = UNSET
        else:
            axis_names = SpectrumBuildAxisNames.from_dict(_axis_names)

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

        _quantity = d.pop("quantity", UNSET)
        quantity: SpectrumBuildQuantity | Unset
        if isinstance(_quantity, Unset):
            quantity = UNSET
        else:
            quantity = SpectrumBuildQuantity(_quantity)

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

        def _parse_cross_spectra(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        cross_spectra = _parse_cross_spectra(d.pop("cross_spectra", UNSET))

        spectrum_build = cls(
            analysis_ids=analysis_ids,
            source=source,
            channels=channels,
            axis_names=axis_names,
            conditions=conditions,
            notes=notes,
            quantity=quantity,
            variation=variation,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            cross_spectra=cross_spectra,
        )

        return spectrum_build
