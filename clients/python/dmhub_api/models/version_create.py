from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.conditions import Conditions
    from ..models.continuous_spectrum_sent import ContinuousSpectrumSent
    from ..models.cryocooler_pair_model_sent import CryocoolerPairModelSent
    from ..models.fourier_series_sent import FourierSeriesSent
    from ..models.harmonic_model_sent import HarmonicModelSent
    from ..models.ideal_waveform_model_sent import IdealWaveformModelSent
    from ..models.isolated_gyro_lines_sent import IsolatedGyroLinesSent
    from ..models.line_spectrum_sent import LineSpectrumSent
    from ..models.measured_waveform_sent import MeasuredWaveformSent
    from ..models.sine_series_sent import SineSeriesSent
    from ..models.speed_spectrum_sent import SpeedSpectrumSent
    from ..models.statistics_model_sent import StatisticsModelSent
    from ..models.stepper_drive_model_sent import StepperDriveModelSent
    from ..models.version_create_variation_type_0 import VersionCreateVariationType0
    from ..models.wheel_analytical_model_sent import WheelAnalyticalModelSent


T = TypeVar("T", bound="VersionCreate")


@_attrs_define
class VersionCreate:
    """A new draft version with one representation per axis.

    Attributes:
        representations (list[ContinuousSpectrumSent | CryocoolerPairModelSent | FourierSeriesSent | HarmonicModelSent |
            IdealWaveformModelSent | IsolatedGyroLinesSent | LineSpectrumSent | MeasuredWaveformSent | SineSeriesSent |
            SpeedSpectrumSent | StatisticsModelSent | StepperDriveModelSent | WheelAnalyticalModelSent]): one science dict
            per axis (kind, version, axis, unit and the kind's fields), checked by the science (a bad field answers 422
            naming it)
        conditions (Conditions | Unset): Conditions of use (§9.1 ④): the model is valid in these conditions only.
        variation (None | Unset | VersionCreateVariationType0): how unit/run variation was covered (a VariationRecord:
            method, n_inputs, k_sigma, factor, percent, nominal, basis …), if it was
        source_analysis_ids (list[UUID] | Unset): analyses the model was made from (provenance)
        notes (str | Unset):  Default: ''.
    """

    representations: list[
        ContinuousSpectrumSent
        | CryocoolerPairModelSent
        | FourierSeriesSent
        | HarmonicModelSent
        | IdealWaveformModelSent
        | IsolatedGyroLinesSent
        | LineSpectrumSent
        | MeasuredWaveformSent
        | SineSeriesSent
        | SpeedSpectrumSent
        | StatisticsModelSent
        | StepperDriveModelSent
        | WheelAnalyticalModelSent
    ]
    conditions: Conditions | Unset = UNSET
    variation: None | Unset | VersionCreateVariationType0 = UNSET
    source_analysis_ids: list[UUID] | Unset = UNSET
    notes: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        from ..models.continuous_spectrum_sent import ContinuousSpectrumSent
        from ..models.cryocooler_pair_model_sent import CryocoolerPairModelSent
        from ..models.fourier_series_sent import FourierSeriesSent
        from ..models.harmonic_model_sent import HarmonicModelSent
        from ..models.ideal_waveform_model_sent import IdealWaveformModelSent
        from ..models.isolated_gyro_lines_sent import IsolatedGyroLinesSent
        from ..models.line_spectrum_sent import LineSpectrumSent
        from ..models.measured_waveform_sent import MeasuredWaveformSent
        from ..models.sine_series_sent import SineSeriesSent
        from ..models.speed_spectrum_sent import SpeedSpectrumSent
        from ..models.statistics_model_sent import StatisticsModelSent
        from ..models.version_create_variation_type_0 import VersionCreateVariationType0
        from ..models.wheel_analytical_model_sent import WheelAnalyticalModelSent

        representations = []
        for representations_item_data in self.representations:
            representations_item: dict[str, Any]
            if (
                isinstance(representations_item_data, LineSpectrumSent)
                or isinstance(representations_item_data, ContinuousSpectrumSent)
                or isinstance(representations_item_data, SineSeriesSent)
                or isinstance(representations_item_data, FourierSeriesSent)
                or isinstance(representations_item_data, IdealWaveformModelSent)
                or isinstance(representations_item_data, MeasuredWaveformSent)
                or isinstance(representations_item_data, StatisticsModelSent)
                or isinstance(representations_item_data, HarmonicModelSent)
                or isinstance(representations_item_data, SpeedSpectrumSent)
                or isinstance(representations_item_data, WheelAnalyticalModelSent)
                or isinstance(representations_item_data, IsolatedGyroLinesSent)
                or isinstance(representations_item_data, CryocoolerPairModelSent)
            ):
                representations_item = representations_item_data.to_dict()
            else:
                representations_item = representations_item_data.to_dict()

            representations.append(representations_item)

        conditions: dict[str, Any] | Unset = UNSET
        if not isinstance(self.conditions, Unset):
            conditions = self.conditions.to_dict()

        variation: dict[str, Any] | None | Unset
        if isinstance(self.variation, Unset):
            variation = UNSET
        elif isinstance(self.variation, VersionCreateVariationType0):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        source_analysis_ids: list[str] | Unset = UNSET
        if not isinstance(self.source_analysis_ids, Unset):
            source_analysis_ids = []
            for source_analysis_ids_item_data in self.source_analysis_ids:
                source_analysis_ids_item = str(source_analysis_ids_item_data)
                source_analysis_ids.append(source_analysis_ids_item)

        notes = self.notes

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "representations": representations,
            }
        )
        if conditions is not UNSET:
            field_dict["conditions"] = conditions
        if variation is not UNSET:
            field_dict["variation"] = variation
        if source_analysis_ids is not UNSET:
            field_dict["source_analysis_ids"] = source_analysis_ids
        if notes is not UNSET:
            field_dict["notes"] = notes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.conditions import Conditions
        from ..models.continuous_spectrum_sent import ContinuousSpectrumSent
        from ..models.cryocooler_pair_model_sent import CryocoolerPairModelSent
        from ..models.fourier_series_sent import FourierSeriesSent
        from ..models.harmonic_model_sent import HarmonicModelSent
        from ..models.ideal_waveform_model_sent import IdealWaveformModelSent
        from ..models.isolated_gyro_lines_sent import IsolatedGyroLinesSent
        from ..models.line_spectrum_sent import LineSpectrumSent
        from ..models.measured_waveform_sent import MeasuredWaveformSent
        from ..models.sine_series_sent import SineSeriesSent
        from ..models.speed_spectrum_sent import SpeedSpectrumSent
        from ..models.statistics_model_sent import StatisticsModelSent
        from ..models.stepper_drive_model_sent import StepperDriveModelSent
        from ..models.version_create_variation_type_0 import VersionCreateVariationType0
        from ..models.wheel_analytical_model_sent import WheelAnalyticalModelSent

        d = dict(src_dict)
        representations = []
        _representations = d.pop("representations")
        for representations_item_data in _representations:

            def _parse_representations_item(
                data: object,
            ) -> (
                ContinuousSpectrumSent
                | CryocoolerPairModelSent
                | FourierSeriesSent
                | HarmonicModelSent
                | IdealWaveformModelSent
                | IsolatedGyroLinesSent
                | LineSpectrumSent
                | MeasuredWaveformSent
                | SineSeriesSent
                | SpeedSpectrumSent
                | StatisticsModelSent
                | StepperDriveModelSent
                | WheelAnalyticalModelSent
            ):
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_0 = LineSpectrumSent.from_dict(data)

                    return representations_item_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_1 = ContinuousSpectrumSent.from_dict(data)

                    return representations_item_type_1
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_2 = SineSeriesSent.from_dict(data)

                    return representations_item_type_2
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_3 = FourierSeriesSent.from_dict(data)

                    return representations_item_type_3
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_4 = IdealWaveformModelSent.from_dict(data)

                    return representations_item_type_4
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_5 = MeasuredWaveformSent.from_dict(data)

                    return representations_item_type_5
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_6 = StatisticsModelSent.from_dict(data)

                    return representations_item_type_6
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_7 = HarmonicModelSent.from_dict(data)

                    return representations_item_type_7
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_8 = SpeedSpectrumSent.from_dict(data)

                    return representations_item_type_8
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_9 = WheelAnalyticalModelSent.from_dict(
                        data
                    )

                    return representations_item_type_9
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_10 = IsolatedGyroLinesSent.from_dict(data)

                    return representations_item_type_10
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_11 = CryocoolerPairModelSent.from_dict(
                        data
                    )

                    return representations_item_type_11
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                representations_item_type_12 = StepperDriveModelSent.from_dict(data)

                return representations_item_type_12

            representations_item = _parse_representations_item(
                representations_item_data
            )

            representations.append(representations_item)

        _conditions = d.pop("conditions", UNSET)
        conditions: Conditions | Unset
        if isinstance(_conditions, Unset):
            conditions = UNSET
        else:
            conditions = Conditions.from_dict(_conditions)

        def _parse_variation(
            data: object,
        ) -> None | Unset | VersionCreateVariationType0:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = VersionCreateVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | VersionCreateVariationType0, data)

        variation = _parse_variation(d.pop("variation", UNSET))

        _source_analysis_ids = d.pop("source_analysis_ids", UNSET)
        source_analysis_ids: list[UUID] | Unset = UNSET
        if _source_analysis_ids is not UNSET:
            source_analysis_ids = []
            for source_analysis_ids_item_data in _source_analysis_ids:
                source_analysis_ids_item = UUID(source_analysis_ids_item_data)

                source_analysis_ids.append(source_analysis_ids_item)

        notes = d.pop("notes", UNSET)

        version_create = cls(
            representations=representations,
            conditions=conditions,
            variation=variation,
            source_analysis_ids=source_analysis_ids,
            notes=notes,
        )

        return version_create
