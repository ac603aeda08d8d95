from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.jig_correction_read_provenance import JigCorrectionReadProvenance
    from ..models.jig_correction_read_summary import JigCorrectionReadSummary


T = TypeVar("T", bound="JigCorrectionRead")


@_attrs_define
class JigCorrectionRead:
    """
    Attributes:
        id (UUID):
        campaign_id (UUID):
        name (str):
        original_filename (str):
        source_format (str):
        frf_sha256 (str): SHA-256 of the uploaded FRF set
        q_sha256 (str): SHA-256 of the HDF5 with freq_hz and Q (n_freq, 6, 6)
        n_points (int):
        n_freq (int):
        f_min_hz (float):
        f_max_hz (float):
        summary (JigCorrectionReadSummary): rank_min, condition_number_max, quasi_static_max_hz (Q within 10 % of I),
            full_rank
        provenance (JigCorrectionReadProvenance):
        created_at (datetime.datetime):
    """

    id: UUID
    campaign_id: UUID
    name: str
    original_filename: str
    source_format: str
    frf_sha256: str
    q_sha256: str
    n_points: int
    n_freq: int
    f_min_hz: float
    f_max_hz: float
    summary: JigCorrectionReadSummary
    provenance: JigCorrectionReadProvenance
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        campaign_id = str(self.campaign_id)

        name = self.name

        original_filename = self.original_filename

        source_format = self.source_format

        frf_sha256 = self.frf_sha256

        q_sha256 = self.q_sha256

        n_points = self.n_points

        n_freq = self.n_freq

        f_min_hz = self.f_min_hz

        f_max_hz = self.f_max_hz

        summary = self.summary.to_dict()

        provenance = self.provenance.to_dict()

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "campaign_id": campaign_id,
                "name": name,
                "original_filename": original_filename,
                "source_format": source_format,
                "frf_sha256": frf_sha256,
                "q_sha256": q_sha256,
                "n_points": n_points,
                "n_freq": n_freq,
                "f_min_hz": f_min_hz,
                "f_max_hz": f_max_hz,
                "summary": summary,
                "provenance": provenance,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.jig_correction_read_provenance import JigCorrectionReadProvenance
        from ..models.jig_correction_read_summary import JigCorrectionReadSummary

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        campaign_id = UUID(d.pop("campaign_id"))

        name = d.pop("name")

        original_filename = d.pop("original_filename")

        source_format = d.pop("source_format")

        frf_sha256 = d.pop("frf_sha256")

        q_sha256 = d.pop("q_sha256")

        n_points = d.pop("n_points")

        n_freq = d.pop("n_freq")

        f_min_hz = d.pop("f_min_hz")

        f_max_hz = d.pop("f_max_hz")

        summary = JigCorrectionReadSummary.from_dict(d.pop("summary"))

        provenance = JigCorrectionReadProvenance.from_dict(d.pop("provenance"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        jig_correction_read = cls(
            id=id,
            campaign_id=campaign_id,
            name=name,
            original_filename=original_filename,
            source_format=source_format,
            frf_sha256=frf_sha256,
            q_sha256=q_sha256,
            n_points=n_points,
            n_freq=n_freq,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            summary=summary,
            provenance=provenance,
            created_at=created_at,
        )

        jig_correction_read.additional_properties = d
        return jig_correction_read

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
