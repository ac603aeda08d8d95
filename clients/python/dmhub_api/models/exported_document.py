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
    from ..models.continuous_spectrum_body import ContinuousSpectrumBody
    from ..models.cryocooler_pair_model_body import CryocoolerPairModelBody
    from ..models.exported_document_conditions import ExportedDocumentConditions
    from ..models.exported_document_cross_spectra_type_0 import (
        ExportedDocumentCrossSpectraType0,
    )
    from ..models.exported_document_model import ExportedDocumentModel
    from ..models.exported_document_phases_item import ExportedDocumentPhasesItem
    from ..models.exported_document_provenance import ExportedDocumentProvenance
    from ..models.exported_document_units import ExportedDocumentUnits
    from ..models.exported_document_variation_type_0 import (
        ExportedDocumentVariationType0,
    )
    from ..models.exported_document_version import ExportedDocumentVersion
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
    from ..models.wheel_analytical_model_body import WheelAnalyticalModelBody


T = TypeVar("T", bound="ExportedDocument")


@_attrs_define
class ExportedDocument:
    """The ``dmhub.disturbance-model/1`` document ``…/export?format=json`` sends (the JSON Schema served at
    ``/api/v1/schemas/disturbance-model-1.json`` is the full contract; the layout is in the module
    docstring). Only the OpenAPI uses this model: the export writes the document's bytes itself.

        Attributes:
            schema (Literal['dmhub.disturbance-model/1']):
            schema_url (str): the JSON Schema's URL
            model (ExportedDocumentModel): id, name, item, description, equipment (frame, mass properties)
            version (ExportedDocumentVersion): id, number, state, created_at, notes
            conditions (ExportedDocumentConditions): conditions of use, in SI and as stored, with their units
            representations (list[ContinuousSpectrumBody | CryocoolerPairModelBody | FourierSeriesBody | HarmonicModelBody |
                IdealWaveformModelBody | IsolatedGyroLinesBody | LineSpectrumBody | MeasuredWaveformBody | SineSeriesBody |
                SpeedSpectrumBody | StatisticsModelBody | StepperDriveModelBody | WheelAnalyticalModelBody]): one per axis
                (discriminator ``kind``)
            units (ExportedDocumentUnits): field → unit of every representation (and of the matrix)
            phases (list[ExportedDocumentPhasesItem]): per axis: the phase, its reference, or why none
            variation (ExportedDocumentVariationType0 | None):
            provenance (ExportedDocumentProvenance):
            software_version (str):
            content_sha256 (str):
            cross_spectra (ExportedDocumentCrossSpectraType0 | None | Unset): only with a continuous model built with the
                cross-spectral matrix
    """

    schema: Literal["dmhub.disturbance-model/1"]
    schema_url: str
    model: ExportedDocumentModel
    version: ExportedDocumentVersion
    conditions: ExportedDocumentConditions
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
    units: ExportedDocumentUnits
    phases: list[ExportedDocumentPhasesItem]
    variation: ExportedDocumentVariationType0 | None
    provenance: ExportedDocumentProvenance
    software_version: str
    content_sha256: str
    cross_spectra: ExportedDocumentCrossSpectraType0 | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.continuous_spectrum_body import ContinuousSpectrumBody
        from ..models.cryocooler_pair_model_body import CryocoolerPairModelBody
        from ..models.exported_document_cross_spectra_type_0 import (
            ExportedDocumentCrossSpectraType0,
        )
        from ..models.exported_document_variation_type_0 import (
            ExportedDocumentVariationType0,
        )
        from ..models.fourier_series_body import FourierSeriesBody
        from ..models.harmonic_model_body import HarmonicModelBody
        from ..models.ideal_waveform_model_body import IdealWaveformModelBody
        from ..models.isolated_gyro_lines_body import IsolatedGyroLinesBody
        from ..models.line_spectrum_body import LineSpectrumBody
        from ..models.measured_waveform_body import MeasuredWaveformBody
        from ..models.sine_series_body import SineSeriesBody
        from ..models.speed_spectrum_body import SpeedSpectrumBody
        from ..models.statistics_model_body import StatisticsModelBody
        from ..models.wheel_analytical_model_body import WheelAnalyticalModelBody

        schema = self.schema

        schema_url = self.schema_url

        model = self.model.to_dict()

        version = self.version.to_dict()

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

        units = self.units.to_dict()

        phases = []
        for phases_item_data in self.phases:
            phases_item = phases_item_data.to_dict()
            phases.append(phases_item)

        variation: dict[str, Any] | None
        if isinstance(self.variation, ExportedDocumentVariationType0):
            variation = self.variation.to_dict()
        else:
            variation = self.variation

        provenance = self.provenance.to_dict()

        software_version = self.software_version

        content_sha256 = self.content_sha256

        cross_spectra: dict[str, Any] | None | Unset
        if isinstance(self.cross_spectra, Unset):
            cross_spectra = UNSET
        elif isinstance(self.cross_spectra, ExportedDocumentCrossSpectraType0):
            cross_spectra = self.cross_spectra.to_dict()
        else:
            cross_spectra = self.cross_spectra

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "schema": schema,
                "schema_url": schema_url,
                "model": model,
                "version": version,
                "conditions": conditions,
                "representations": representations,
                "units": units,
                "phases": phases,
                "variation": variation,
                "provenance": provenance,
                "software_version": software_version,
                "content_sha256": content_sha256,
            }
        )
        if cross_spectra is not UNSET:
            field_dict["cross_spectra"] = cross_spectra

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.continuous_spectrum_body import ContinuousSpectrumBody
        from ..models.cryocooler_pair_model_body import CryocoolerPairModelBody
        from ..models.exported_document_conditions import ExportedDocumentConditions
        from ..models.exported_document_cross_spectra_type_0 import (
            ExportedDocumentCrossSpectraType0,
        )
        from ..models.exported_document_model import ExportedDocumentModel
        from ..models.exported_document_phases_item import ExportedDocumentPhasesItem
        from ..models.exported_document_provenance import ExportedDocumentProvenance
        from ..models.exported_document_units import ExportedDocumentUnits
        from ..models.exported_document_variation_type_0 import (
            ExportedDocumentVariationType0,
        )
        from ..models.exported_document_version import ExportedDocumentVersion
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
        from ..models.wheel_analytical_model_body import WheelAnalyticalModelBody

        d = dict(src_dict)
        schema = cast(Literal["dmhub.disturbance-model/1"], d.pop("schema"))
        if schema != "dmhub.disturbance-model/1":
            raise ValueError(
                f"schema must match const 'dmhub.disturbance-model/1', got '{schema}'"
            )

        schema_url = d.pop("schema_url")

        model = ExportedDocumentModel.from_dict(d.pop("model"))

        version = ExportedDocumentVersion.from_dict(d.pop("version"))

        conditions = ExportedDocumentConditions.from_dict(d.pop("conditions"))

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

        units = ExportedDocumentUnits.from_dict(d.pop("units"))

        phases = []
        _phases = d.pop("phases")
        for phases_item_data in _phases:
            phases_item = ExportedDocumentPhasesItem.from_dict(phases_item_data)

            phases.append(phases_item)

        def _parse_variation(data: object) -> ExportedDocumentVariationType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                variation_type_0 = ExportedDocumentVariationType0.from_dict(data)

                return variation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ExportedDocumentVariationType0 | None, data)

        variation = _parse_variation(d.pop("variation"))

        provenance = ExportedDocumentProvenance.from_dict(d.pop("provenance"))

        software_version = d.pop("software_version")

        content_sha256 = d.pop("content_sha256")

        def _parse_cross_spectra(
            data: object,
        ) -> ExportedDocumentCrossSpectraType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                cross_spectra_type_0 = ExportedDocumentCrossSpectraType0.from_dict(data)

                return cross_spectra_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(ExportedDocumentCrossSpectraType0 | None | Unset, data)

        cross_spectra = _parse_cross_spectra(d.pop("cross_spectra", UNSET))

        exported_document = cls(
            schema=schema,
            schema_url=schema_url,
            model=model,
            version=version,
            conditions=conditions,
            representations=representations,
            units=units,
            phases=phases,
            variation=variation,
            provenance=provenance,
            software_version=software_version,
            content_sha256=content_sha256,
            cross_spectra=cross_spectra,
        )

        return exported_document
