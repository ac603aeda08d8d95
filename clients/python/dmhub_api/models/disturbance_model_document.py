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
    from ..models.conditions import Conditions
    from ..models.disturbance_model_document_cross_spectra_type_0 import (
        DisturbanceModelDocumentCrossSpectraType0,
    )
    from ..models.disturbance_model_document_provenance_type_0 import (
        DisturbanceModelDocumentProvenanceType0,
    )
    from ..models.disturbance_model_document_representations_item import (
        DisturbanceModelDocumentRepresentationsItem,
    )
    from ..models.disturbance_model_document_variation_type_0 import (
        DisturbanceModelDocumentVariationType0,
    )
    from ..models.disturbance_model_document_version_type_0 import (
        DisturbanceModelDocumentVersionType0,
    )
    from ..models.document_model_info import DocumentModelInfo


T = TypeVar("T", bound="DisturbanceModelDocument")


@_attrs_define
class DisturbanceModelDocument:
    """An exported version to import (``dmhub.disturbance-model/1``); ``model``, ``version`` and the
    other descriptive keys are informative — the new version takes ``conditions``, ``representations``
    and ``variation``, and records the rest in its provenance.

        Attributes:
            schema (Literal['dmhub.disturbance-model/1']):
            representations (list[DisturbanceModelDocumentRepresentationsItem]):
            model (DocumentModelInfo | None | Unset):
            version (DisturbanceModelDocumentVersionType0 | None | Unset):
            conditions (Conditions | Unset): Conditions of use (§9.1 ④): the model is valid in these conditions only.
            variation (DisturbanceModelDocumentVariationType0 | None | Unset):
            cross_spectra (DisturbanceModelDocumentCrossSpectraType0 | None | Unset): the cross-spectral matrix (layout in
                the module docstring) or absent
            provenance (DisturbanceModelDocumentProvenanceType0 | None | Unset):
            software_version (None | str | Unset):
            content_sha256 (None | str | Unset): checked when given: the content is unchanged
    """

    schema: Literal["dmhub.disturbance-model/1"]
    representations: list[DisturbanceModelDocumentRepresentationsItem]
    model: DocumentModelInfo | None | Unset = UNSET
    version: DisturbanceModelDocumentVersionType0 | None | Unset = UNSET
    conditions: Conditions | Unset = UNSET
    variation: DisturbanceModelDocumentVariationType0 | None | Unset = UNSET
    cross_spectra: DisturbanceModelDocumentCrossSpectraType0 | None | Unset = UNSET
    provenance: DisturbanceModelDocumentProvenanceType0 | None | Unset = UNSET
    software_version: None | str | Unset = UNSET
    content_sha256: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.disturbance_model_document_cross_spectra_type_0 import (
            DisturbanceModelDocumentCrossSpectraType0,
        )
        from ..models.disturbance_model_document_provenance_type_0 import (
            DisturbanceModelDocumentProvenanceType0,
        )
        from ..models.disturbance_model_document_variation_type_0 import (
            DisturbanceModelDocumentVariationType0,
        )
        from ..models.disturbance_model_document_version_type_0 import (
            DisturbanceModelDocumentVersionType0,
        )
        from ..models.document_model_info import DocumentModelInfo

        schema = self.schema

        representations = []
        for representations_item_data in self.representations:
            representations_item = representations_item_data.to_dict()
            representations.append(representations_item)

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
        if model is not UNSET:
            field_dict["model"] = model
        if version is not UNSET:
            field_dict["version"] = version
        if conditions is not UNSET:
            field_dict["conditions"] = conditions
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
        from ..models.conditions import Conditions
        from ..models.disturbance_model_document_cross_spectra_type_0 import (
            DisturbanceModelDocumentCrossSpectraType0,
        )
        from ..models.disturbance_model_document_provenance_type_0 import (
            DisturbanceModelDocumentProvenanceType0,
        )
        from ..models.disturbance_model_document_representations_item import (
            DisturbanceModelDocumentRepresentationsItem,
        )
        from ..models.disturbance_model_document_variation_type_0 import (
            DisturbanceModelDocumentVariationType0,
        )
        from ..models.disturbance_model_document_version_type_0 import (
            DisturbanceModelDocumentVersionType0,
        )
        from ..models.document_model_info import DocumentModelInfo

        d = dict(src_dict)
        schema = cast(Literal["dmhub.disturbance-model/1"], d.pop("schema"))
        if schema != "dmhub.disturbance-model/1":
            raise ValueError(
                f"schema must match const 'dmhub.disturbance-model/1', got '{schema}'"
            )

        representations = []
        _representations = d.pop("representations")
        for representations_item_data in _representations:
            representations_item = (
                DisturbanceModelDocumentRepresentationsItem.from_dict(
                    representations_item_data
                )
            )

            representations.append(representations_item)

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
        conditions: Conditions | Unset
        if isinstance(_conditions, Unset):
            conditions = UNSET
        else:
            conditions = Conditions.from_dict(_conditions)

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
            model=model,
            version=version,
            conditions=conditions,
            variation=variation,
            cross_spectra=cross_spectra,
            provenance=provenance,
            software_version=software_version,
            content_sha256=content_sha256,
        )

        return disturbance_model_document
