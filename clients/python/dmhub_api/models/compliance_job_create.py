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

if TYPE_CHECKING:
    from ..models.compliance_params import ComplianceParams


T = TypeVar("T", bound="ComplianceJobCreate")


@_attrs_define
class ComplianceJobCreate:
    """Start a 'compliance' job. a measured spectrum or line table, or a model (at a speed), against a requirement set:
    pass / fail / not assessable per axis, worst margin, exceeding ranges; flight model vs model

        Attributes:
            kind (Literal['compliance']): the job kind
            params (ComplianceParams): ``compliance``: judge a measured analysis (a ``spectrum`` result — with its
                background S/N mask
                when it has one — or a ``lines`` table), a model version, or a model version at a speed, against the
                envelope lines of a requirement set; optionally compare the measurement with a model version
                (flight model vs model).

                Quantities must match the envelope's (kind, unit, Δf): ``measured_quantity="auto"`` picks the
                envelope's from a spectrum (PSD or narrowband RMS of the analysis's own bins); anything else that does
                not match is refused before the job exists, unless ``convert`` allows a defined conversion
                (sqrt(PSD·Δf), 0-p ↔ rms by √2), which the report records.
    """

    kind: Literal["compliance"]
    params: ComplianceParams

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        params = self.params.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "params": params,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.compliance_params import ComplianceParams

        d = dict(src_dict)
        kind = cast(Literal["compliance"], d.pop("kind"))
        if kind != "compliance":
            raise ValueError(f"kind must match const 'compliance', got '{kind}'")

        params = ComplianceParams.from_dict(d.pop("params"))

        compliance_job_create = cls(
            kind=kind,
            params=params,
        )

        return compliance_job_create
