from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.version_read_kinds_item import VersionReadKindsItem
from ..models.version_read_state import VersionReadState
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.conditions import Conditions
    from ..models.continuous_spectrum_body import ContinuousSpectrumBody
    from ..models.cross_spectra_summary import CrossSpectraSummary
    from ..models.cryocooler_pair_model_body import CryocoolerPairModelBody
    from ..models.fourier_series_body import FourierSeriesBody
    from ..models.harmonic_model_body import HarmonicModelBody
    from ..models.ideal_waveform_model_body import IdealWaveformModelBody
    from ..models.isolated_gyro_lines_body import IsolatedGyroLinesBody
    from ..models.line_spectrum_body import LineSpectrumBody
    from ..models.measured_waveform_body import MeasuredWaveformBody
    from ..models.sine_series_body import SineSeriesBody
    from ..models.speed_spectrum_body import SpeedSpectrumBody
    from ..models.statistics_model_body import StatisticsModelBody
    from ..models.stepper_drive_model_body import StepperDriveModelBody
    from ..models.version_read_provenance import VersionReadProvenance
    from ..models.version_read_variation_type_0 import VersionReadVariationType0
    from ..models.wheel_analytical_model_body import WheelAnalyticalModelBody


T = TypeVar("T", bound="VersionRead")


@_attrs_define
class VersionRead:
    """
    Attributes:
        id (UUID):
        model_id (UUID):
        number (int):
        state (VersionReadState): the review state (dmhub.disturbance_models.lifecycle)
        axes (list[str]):
        kinds (list[VersionReadKindsItem]):
        content_sha256 (str): SHA-256 of the canonical JSON of the delivered content
        created_by_id (None | UUID):
        created_at (datetime.datetime):
        conditions (Conditions): Conditions of use (§9.1 ④): the model is valid in these conditions only.
        representations (list[ContinuousSpectrumBody | CryocoolerPairModelBody | FourierSeriesBody | HarmonicModelBody |
            IdealWaveformModelBody | IsolatedGyroLinesBody | LineSpectrumBody | MeasuredWaveformBody | SineSeriesBody |
            SpeedSpectrumBody | StatisticsModelBody | StepperDriveModelBody | WheelAnalyticalModelBody]): one per axis, as
            stored: the science dict of its kind (discriminator ``kind``)
        variation (None | VersionReadVariationType0):
        provenance (VersionReadProvenance):
        notes (str):
        software_version (str):
        state_changed_at (datetime.datetime | None | Unset): when the state last changed
        allowed_actions (list[str] | Unset): the review transitions the caller may apply now
        cross_spectra (CrossSpectraSummary | None | Unset): the 6×6 (n×n) cross-spectral matrix stored with a continuous
            model, or null
    """

    id: UUID
    model_id: UUID
    number: int
    state: VersionReadState
    axes: list[str]
    kinds: list[VersionReadKindsItem]
    content_sha256: str
    created_by_id: None | UUID
    created_at: datetime.datetime
    conditions: Conditions
    representations: list[
        ContinuousSpectrumBody
        | CryocoolerPairModelBody
        | FourierSeriesBody
        | HarmonicModelBody
        | IdealWaveformModelBody
        | IsolatedGyroLinesBody
        | LineSpectrumBody
        | MeasuredWaveformBody
        | SineSeriesBody
        | SpeedSpectrumBody
        | StatisticsModelBody
        | StepperDriveModelBody
        | WheelAnalyticalModelBody
    ]
    variation: None | VersionReadVariationType0
    provenance: VersionReadProvenance
    notes: str
    software_version: str
    state_changed_at: datetime.datetime | None | Unset = UNSET
    allowed_actions: list[str] | Unset = UNSET
    cross_spectra: CrossSpectraSummary | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.continuous_spectrum_body import ContinuousSpectrumBody
        from ..models.cross_spectra_summary import CrossSpectraSummary
        from ..models.cryocooler_pair_model_body import CryocoolerPairModelBody
        from ..models.fourier_series_body import FourierSeriesBody
        from ..models.harmonic_model_body import HarmonicModelBody
        from ..models.ideal_waveform_model_body import IdealWaveformModelBody
        from ..models.isolated_gyro_lines_body import IsolatedGyroLinesBody
        from ..models.line_spectrum_body import LineSpectrumBody
        from ..models.measured_waveform_body import MeasuredWaveformBody
        from ..models.sine_series_body import SineSeriesBody
        from ..models.speed_spectrum_body import SpeedSpectrumBody
        from ..models.statistics_model_body import StatisticsModelBody
        from ..models.version_read_variation_type_0 import VersionReadVariationType0
        from ..models.wheel_analytical_model_body import WheelAnalyticalModelBody

        id = str(self.id)

        model_id = str(self.model_id)

        number = self.number

        state = self.state.value

        axes = self.axes

        kinds = []
        for kinds_item_data in self.kinds:
            kinds_item = kinds_item_data.value
            kinds.append(kinds_item)

        content_sha256 = self.content_sha256

        created_by_id: None | str
        if isinstance(self.created_by_id, UUID):
            created_by_id = str(self.created_by_id)
        else:
            created_by_id = self.created_by_id

        created_at = self.created_at.isoformat()

        conditions = self.conditions.to_dict()

        representations = []
        for representations_item_data in self.representations:
            representations_item: dict[str, Any]
            if (
                isinstance(representations_item_data, LineSpectrumBody)
                or isinstance(representations_item_data, ContinuousSpectrumBody)
                or isinstance(representations_item_data, SineSeriesBody)
                or isinstance(representations_item_data, FourierSeriesBody)
                or isinstance(representations_item_data, IdealWaveformModelBody)
                or isinstance(representations_item_data, MeasuredWaveformBody)
                or isinstance(representations_item_data, StatisticsModelBody)
                or isinstance(representations_item_data, HarmonicModelBody)
                or isinstance(representations_item_data, SpeedSpectrumBody)
                or isinstance(representations_item_data, WheelAnalyticalModelBody)
                or isinstance(representations_item_data, IsolatedGyroLinesBody)
                or isinstance(representations_item_data, CryocoolerPairModelBody)
            ):
                representations_item = representations_item_data.to_dict()
            else:
                representations_item = representations_item_data.to_dict()

            representations.append(representations_item)

        variation: dict[str, Any] | None
        if isinstance(self.variation, VersionReadVariationType0):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        provenance = self.provenance.to_dict()

        notes = self.notes

        software_version = self.software_version

        state_changed_at: None | str | Unset
        if isinstance(self.state_changed_at, Unset):
            state_changed_at = UNSET
        elif isinstance(self.state_changed_at, datetime.datetime):
            state_changed_at = self.state_changed_at.isoformat()
        else:
            state_changed_at = self.state_changed_at

        allowed_actions: list[str] | Unset = UNSET
        if not isinstance(self.allowed_actions, Unset):
            allowed_actions = self.allowed_actions

        cross_spectra: dict[str, Any] | None | Unset
        if isinstance(self.cross_spectra, Unset):
            cross_spectra = UNSET
        elif isinstance(self.cross_spectra, CrossSpectraSummary):
            cross_spectra = self.cross_spectra.to_dict()
        else:
            cross_spectra = self.cross_spectra

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "model_id": model_id,
                "number": number,
                "state": state,
                "axes": axes,
                "kinds": kinds,
                "content_sha256": content_sha256,
                "created_by_id": created_by_id,
                "created_at": created_at,
                "conditions": conditions,
                "representations": representations,
                "variation": variation,
                "provenance": provenance,
                "notes": notes,
                "software_version": software_version,
            }
        )
        if state_changed_at is not UNSET:
            field_dict["state_changed_at"] = state_changed_at
        if allowed_actions is not UNSET:
            field_dict["allowed_actions"] = allowed_actions
        if cross_spectra is not UNSET:
            field_dict["cross_spectra"] = cross_spectra

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.conditions import Conditions
        from ..models.continuous_spectrum_body import ContinuousSpectrumBody
        from ..models.cross_spectra_summary import CrossSpectraSummary
        from ..models.cryocooler_pair_model_body import CryocoolerPairModelBody
        from ..models.fourier_series_body import FourierSeriesBody
        from ..models.harmonic_model_body import HarmonicModelBody
        from ..models.ideal_waveform_model_body import IdealWaveformModelBody
        from ..models.isolated_gyro_lines_body import IsolatedGyroLinesBody
        from ..models.line_spectrum_body import LineSpectrumBody
        from ..models.measured_waveform_body import MeasuredWaveformBody
        from ..models.sine_series_body import SineSeriesBody
        from ..models.speed_spectrum_body import SpeedSpectrumBody
        from ..models.statistics_model_body import StatisticsModelBody
        from ..models.stepper_drive_model_body import StepperDriveModelBody
        from ..models.version_read_provenance import VersionReadProvenance
        from ..models.version_read_variation_type_0 import VersionReadVariationType0
        from ..models.wheel_analytical_model_body import WheelAnalyticalModelBody

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        model_id = UUID(d.pop("model_id"))

        number = d.pop("number")

        state = VersionReadState(d.pop("state"))

        axes = cast(list[str], d.pop("axes"))

        kinds = []
        _kinds = d.pop("kinds")
        for kinds_item_data in _kinds:
            kinds_item = VersionReadKindsItem(kinds_item_data)

            kinds.append(kinds_item)

        content_sha256 = d.pop("content_sha256")

        def _parse_created_by_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                created_by_id_type_0 = UUID(data)

                return created_by_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        created_by_id = _parse_created_by_id(d.pop("created_by_id"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        conditions = Conditions.from_dict(d.pop("conditions"))

        representations = []
        _representations = d.pop("representations")
        for representations_item_data in _representations:

            def _parse_representations_item(
                data: object,
            ) -> (
                ContinuousSpectrumBody
                | CryocoolerPairModelBody
                | FourierSeriesBody
                | HarmonicModelBody
                | IdealWaveformModelBody
                | IsolatedGyroLinesBody
                | LineSpectrumBody
                | MeasuredWaveformBody
                | SineSeriesBody
                | SpeedSpectrumBody
                | StatisticsModelBody
                | StepperDriveModelBody
                | WheelAnalyticalModelBody
            ):
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_0 = LineSpectrumBody.from_dict(data)

                    return representations_item_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_1 = ContinuousSpectrumBody.from_dict(data)

                    return representations_item_type_1
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_2 = SineSeriesBody.from_dict(data)

                    return representations_item_type_2
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_3 = FourierSeriesBody.from_dict(data)

                    return representations_item_type_3
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_4 = IdealWaveformModelBody.from_dict(data)

                    return representations_item_type_4
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_5 = MeasuredWaveformBody.from_dict(data)

                    return representations_item_type_5
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_6 = StatisticsModelBody.from_dict(data)

                    return representations_item_type_6
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_7 = HarmonicModelBody.from_dict(data)

                    return representations_item_type_7
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_8 = SpeedSpectrumBody.from_dict(data)

                    return representations_item_type_8
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_9 = WheelAnalyticalModelBody.from_dict(
                        data
                    )

                    return representations_item_type_9
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_10 = IsolatedGyroLinesBody.from_dict(data)

                    return representations_item_type_10
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    representations_item_type_11 = CryocoolerPairModelBody.from_dict(
                        data
                    )

                    return representations_item_type_11
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                representations_item_type_12 = StepperDriveModelBody.from_dict(data)

                return representations_item_type_12

            representations_item = _parse_representations_item(
                representations_item_data
            )

            representations.append(representations_item)

        def _parse_variation(data: object) -> None | VersionReadVariationType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = VersionReadVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | VersionReadVariationType0, data)

        variation = _parse_variation(d.pop("variation"))

        provenance = VersionReadProvenance.from_dict(d.pop("provenance"))

        notes = d.pop("notes")

        software_version = d.pop("software_version")

        def _parse_state_changed_at(data: object) -> datetime.datetime | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                state_changed_at_type_0 = datetime.datetime.fromisoformat(data)

                return state_changed_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None | Unset, data)

        state_changed_at = _parse_state_changed_at(d.pop("state_changed_at", UNSET))

        allowed_actions = cast(list[str], d.pop("allowed_actions", UNSET))

        def _parse_cross_spectra(data: object) -> CrossSpectraSummary | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                cross_spectra_type_0 = CrossSpectraSummary.from_dict(data)

                return cross_spectra_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(CrossSpectraSummary | None | Unset, data)

        cross_spectra = _parse_cross_spectra(d.pop("cross_spectra", UNSET))

        version_read = cls(
            id=id,
            model_id=model_id,
            number=number,
            state=state,
            axes=axes,
            kinds=kinds,
            content_sha256=content_sha256,
            created_by_id=created_by_id,
            created_at=created_at,
            conditions=conditions,
            representations=representations,
            variation=variation,
            provenance=provenance,
            notes=notes,
            software_version=software_version,
            state_changed_at=state_changed_at,
            allowed_actions=allowed_actions,
            cross_spectra=cross_spectra,
        )

        version_read.additional_properties = d
        return version_read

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
