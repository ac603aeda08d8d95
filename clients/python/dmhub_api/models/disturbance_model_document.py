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

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.continuous_spectrum_sent import ContinuousSpectrumSent
    from ..models.cryocooler_pair_model_sent import CryocoolerPairModelSent
    from ..models.disturbance_model_document_cross_spectra_type_0 import (
        DisturbanceModelDocumentCrossSpectraType0,
    )
    from ..models.disturbance_model_document_phases_type_0_item import (
        DisturbanceModelDocumentPhasesType0Item,
    )
    from ..models.disturbance_model_document_provenance_type_0 import (
        DisturbanceModelDocumentProvenanceType0,
    )
    from ..models.disturbance_model_document_units_type_0 import (
        DisturbanceModelDocumentUnitsType0,
    )
    from ..models.disturbance_model_document_variation_type_0 import (
        DisturbanceModelDocumentVariationType0,
    )
    from ..models.disturbance_model_document_version_type_0 import (
        DisturbanceModelDocumentVersionType0,
    )
    from ..models.document_model_info import DocumentModelInfo
    from ..models.exported_conditions import ExportedConditions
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
    from ..models.wheel_analytical_model_sent import WheelAnalyticalModelSent


T = TypeVar("T", bound="DisturbanceModelDocument")


@_attrs_define
class DisturbanceModelDocument:
    """An exported version to import (``dmhub.disturbance-model/1``); ``model``, ``version`` and the
    other descriptive keys are informative — the new version takes ``conditions``, ``representations``,
    ``variation`` and ``cross_spectra``, and records the rest in its provenance. The derived keys
    (``schema_url``, ``units``, ``phases``, the conditions' ``speed_*_rad_s`` and ``units``) are
    accepted and recomputed on export.

        Attributes:
            schema (Literal['dmhub.disturbance-model/1']):
            representations (list[ContinuousSpectrumSent | CryocoolerPairModelSent | FourierSeriesSent | HarmonicModelSent |
                IdealWaveformModelSent | IsolatedGyroLinesSent | LineSpectrumSent | MeasuredWaveformSent | SineSeriesSent |
                SpeedSpectrumSent | StatisticsModelSent | StepperDriveModelSent | WheelAnalyticalModelSent]): one per axis
                (checked by the science on import)
            schema_url (None | str | Unset): derived: the JSON Schema's URL
            model (DocumentModelInfo | None | Unset):
            version (DisturbanceModelDocumentVersionType0 | None | Unset):
            conditions (ExportedConditions | Unset): The conditions as exported: the stored fields (rpm, °C) plus the
                derived ``speed_*_rad_s`` and
                ``units``. Stored are the rpm values when given (exact), else the rad/s ones converted.
            units (DisturbanceModelDocumentUnitsType0 | None | Unset): derived: units of the fields
            phases (list[DisturbanceModelDocumentPhasesType0Item] | None | Unset): derived: per axis, the phase and its
                reference or why none
            variation (DisturbanceModelDocumentVariationType0 | None | Unset):
            cross_spectra (DisturbanceModelDocumentCrossSpectraType0 | None | Unset): the cross-spectral matrix (layout in
                the module docstring) or absent
            provenance (DisturbanceModelDocumentProvenanceType0 | None | Unset):
            software_version (None | str | Unset):
            content_sha256 (None | str | Unset): checked when given: the content is unchanged
    """

    schema: Literal["dmhub.disturbance-model/1"]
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
    schema_url: None | str | Unset = UNSET
    model: DocumentModelInfo | None | Unset = UNSET
    version: DisturbanceModelDocumentVersionType0 | None | Unset = UNSET
    conditions: ExportedConditions | Unset = UNSET
    units: DisturbanceModelDocumentUnitsType0 | None | Unset = UNSET
    phases: list[DisturbanceModelDocumentPhasesType0Item] | None | Unset = UNSET
    variation: DisturbanceModelDocumentVariationType0 | None | Unset = UNSET
    cross_spectra: DisturbanceModelDocumentCrossSpectraType0 | None | Unset = UNSET
    provenance: DisturbanceModelDocumentProvenanceType0 | None | Unset = UNSET
    software_version: None | str | Unset = UNSET
    content_sha256: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.continuous_spectrum_sent import ContinuousSpectrumSent
        from ..models.cryocooler_pair_model_sent import CryocoolerPairModelSent
        from ..models.disturbance_model_document_cross_spectra_type_0 import (
            DisturbanceModelDocumentCrossSpectraType0,
        )
        from ..models.disturbance_model_document_provenance_type_0 import (
            DisturbanceModelDocumentProvenanceType0,
        )
        from ..models.disturbance_model_document_units_type_0 import (
            DisturbanceModelDocumentUnitsType0,
        )
        from ..models.disturbance_model_document_variation_type_0 import (
            DisturbanceModelDocumentVariationType0,
        )
        from ..models.disturbance_model_document_version_type_0 import (
            DisturbanceModelDocumentVersionType0,
        )
        from ..models.document_model_info import DocumentModelInfo
        from ..models.fourier_series_sent import FourierSeriesSent
        from ..models.harmonic_model_sent import HarmonicModelSent
        from ..models.ideal_waveform_model_sent import IdealWaveformModelSent
        from ..models.isolated_gyro_lines_sent import IsolatedGyroLinesSent
        from ..models.line_spectrum_sent import LineSpectrumSent
        from ..models.measured_waveform_sent import MeasuredWaveformSent
        from ..models.sine_series_sent import SineSeriesSent
        from ..models.speed_spectrum_sent import SpeedSpectrumSent
        from ..models.statistics_model_sent import StatisticsModelSent
        from ..models.wheel_analytical_model_sent import WheelAnalyticalModelSent

        schema = self.schema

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

        schema_url: None | str | Unset
        if isinstance(self.schema_url, Unset):
            schema_url = UNSET
        else:
            schema_url = self.schema_url

        model: dict[str, Any] | None | Unset
        if isinstance(self.model, Unset):
            model = UNSET
        elif isinstance(self.model, DocumentModelInfo):
            model = self.model.to_dict()
        else:
            model = self.model

        version: dict[str, Any] | None | Unset
        if isinstance(self.version, Unset):
            version = UNSET
        elif isinstance(self.version, DisturbanceModelDocumentVersionType0):
            version = self.version.to_dict()
        else:
            version = self.version

        conditions: dict[str, Any] | Unset = UNSET
        if not isinstance(self.conditions, Unset):
            conditions = self.conditions.to_dict()

        units: dict[str, Any] | None | Unset
        if isinstance(self.units, Unset):
            units = UNSET
        elif isinstance(self.units, DisturbanceModelDocumentUnitsType0):
            units = self.units.to_dict()
        else:
            units = self.units

        phases: list[dict[str, Any]] | None | Unset
        if isinstance(self.phases, Unset):
            phases = UNSET
        elif isinstance(self.phases, list):
            phases = []
            for phases_type_0_item_data in self.phases:
                phases_type_0_item = phases_type_0_item_data.to_dict()
                phases.append(phases_type_0_item)

        else:
            phases = self.phases

        variation: dict[str, Any] | None | Unset
        if isinstance(self.variation, Unset):
            variation = UNSET
        elif isinstance(self.variation, DisturbanceModelDocumentVariationType0):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        cross_spectra: dict[str, Any] | None | Unset
        if isinstance(self.cross_spectra, Unset):
            cross_spectra = UNSET
        elif isinstance(self.cross_spectra, DisturbanceModelDocumentCrossSpectraType0):
            cross_spectra = self.cross_spectra.to_dict()
        else:
            cross_spectra = self.cross_spectra

        provenance: dict[str, Any] | None | Unset
        if isinstance(self.provenance, Unset):
            provenance = UNSET
        elif isinstance(self.provenance, DisturbanceModelDocumentProvenanceType0):
            provenance = self.provenance.to_dict()
        else:
            provenance = self.provenance

        software_version: None | str | Unset
        if isinstance(self.software_version, Unset):
            software_version = UNSET
        else:
            software_version = self.software_version

        content_sha256: None | str | Unset
        if isinstance(self.content_sha256, Unset):
            content_sha256 = UNSET
        else:
            content_sha256 = self.content_sha256

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "schema": schema,
                "representations": representations,
            }
        )
        if schema_url is not UNSET:
            field_dict["schema_url"] = schema_url
        if model is not UNSET:
            field_dict["model"] = model
        if version is not UNSET:
            field_dict["version"] = version
        if conditions is not UNSET:
            field_dict["conditions"] = conditions
        if units is not UNSET:
            field_dict["units"] = units
        if phases is not UNSET:
            field_dict["phases"] = phases
        if variation is not UNSET:
            field_dict["variation"] = variation
        if cross_spectra is not UNSET:
            field_dict["cross_spectra"] = cross_spectra
        if provenance is not UNSET:
            field_dict["provenance"] = provenance
        if software_version is not UNSET:
            field_dict["software_version"] = software_version
        if content_sha256 is not UNSET:
            field_dict["content_sha256"] = content_sha256

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.continuous_spectrum_sent import ContinuousSpectrumSent
        from ..models.cryocooler_pair_model_sent import CryocoolerPairModelSent
        from ..models.disturbance_model_document_cross_spectra_type_0 import (
            DisturbanceModelDocumentCrossSpectraType0,
        )
        from ..models.disturbance_model_document_phases_type_0_item import (
            DisturbanceModelDocumentPhasesType0Item,
        )
        from ..models.disturbance_model_document_provenance_type_0 import (
            DisturbanceModelDocumentProvenanceType0,
        )
        from ..models.disturbance_model_document_units_type_0 import (
            DisturbanceModelDocumentUnitsType0,
        )
        from ..models.disturbance_model_document_variation_type_0 import (
            DisturbanceModelDocumentVariationType0,
        )
        from ..models.disturbance_model_document_version_type_0 import (
            DisturbanceModelDocumentVersionType0,
        )
        from ..models.document_model_info import DocumentModelInfo
        from ..models.exported_conditions import ExportedConditions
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
        from ..models.wheel_analytical_model_sent import WheelAnalyticalModelSent

        d = dict(src_dict)
        schema = cast(Literal["dmhub.disturbance-model/1"], d.pop("schema"))
        if schema != "dmhub.disturbance-model/1":
            raise ValueError(
                f"schema must match const 'dmhub.disturbance-model/1', got '{schema}'"
            )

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

        def _parse_schema_url(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        schema_url = _parse_schema_url(d.pop("schema_url", UNSET))

        def _parse_model(data: object) -> DocumentModelInfo | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                model_type_0 = DocumentModelInfo.from_dict(data)

                return model_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DocumentModelInfo | None | Unset, data)

        model = _parse_model(d.pop("model", UNSET))

        def _parse_version(
            data: object,
        ) -> DisturbanceModelDocumentVersionType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                version_type_0 = DisturbanceModelDocumentVersionType0.from_dict(data)

                return version_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DisturbanceModelDocumentVersionType0 | None | Unset, data)

        version = _parse_version(d.pop("version", UNSET))

        _conditions = d.pop("conditions", UNSET)
        conditions: ExportedConditions | Unset
        if isinstance(_conditions, Unset):
            conditions = UNSET
        else:
            conditions = ExportedConditions.from_dict(_conditions)

        def _parse_units(
            data: object,
        ) -> DisturbanceModelDocumentUnitsType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                units_type_0 = DisturbanceModelDocumentUnitsType0.from_dict(data)

                return units_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DisturbanceModelDocumentUnitsType0 | None | Unset, data)

        units = _parse_units(d.pop("units", UNSET))

        def _parse_phases(
            data: object,
        ) -> list[DisturbanceModelDocumentPhasesType0Item] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                phases_type_0 = []
                _phases_type_0 = data
                for phases_type_0_item_data in _phases_type_0:
                    phases_type_0_item = (
                        DisturbanceModelDocumentPhasesType0Item.from_dict(
                            phases_type_0_item_data
                        )
                    )

                    phases_type_0.append(phases_type_0_item)

                return phases_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(
                list[DisturbanceModelDocumentPhasesType0Item] | None | Unset, data
            )

        phases = _parse_phases(d.pop("phases", UNSET))

        def _parse_variation(
            data: object,
        ) -> DisturbanceModelDocumentVariationType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = DisturbanceModelDocumentVariationType0.from_dict(
                    data
                )

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DisturbanceModelDocumentVariationType0 | None | Unset, data)

        variation = _parse_variation(d.pop("variation", UNSET))

        def _parse_cross_spectra(
            data: object,
        ) -> DisturbanceModelDocumentCrossSpectraType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                cross_spectra_type_0 = (
                    DisturbanceModelDocumentCrossSpectraType0.from_dict(data)
                )

                return cross_spectra_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DisturbanceModelDocumentCrossSpectraType0 | None | Unset, data)

        cross_spectra = _parse_cross_spectra(d.pop("cross_spectra", UNSET))

        def _parse_provenance(
            data: object,
        ) -> DisturbanceModelDocumentProvenanceType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                provenance_type_0 = DisturbanceModelDocumentProvenanceType0.from_dict(
                    data
                )

                return provenance_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DisturbanceModelDocumentProvenanceType0 | None | Unset, data)

        provenance = _parse_provenance(d.pop("provenance", UNSET))

        def _parse_software_version(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        software_version = _parse_software_version(d.pop("software_version", UNSET))

        def _parse_content_sha256(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        content_sha256 = _parse_content_sha256(d.pop("content_sha256", UNSET))

        disturbance_model_document = cls(
            schema=schema,
            representations=representations,
            schema_url=schema_url,
            model=model,
            version=version,
            conditions=conditions,
            units=units,
            phases=phases,
            variation=variation,
            cross_spectra=cross_spectra,
            provenance=provenance,
            software_version=software_version,
            content_sha256=content_sha256,
        )

        return disturbance_model_document
