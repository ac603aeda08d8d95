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
    from ..models.transfer_params import TransferParams


T = TypeVar("T", bound="TransferJobCreate")


@_attrs_define
class TransferJobCreate:
    """Start a 'transfer' job. H1 FRFs and coherence; jig correction Q = S·R#

    Attributes:
        kind (Literal['transfer']): the job kind
        params (TransferParams): ``transfer``: H1 FRFs and coherence from excitation to response channels of a
            recording, and
            optionally the jig correction Q from excitation tests, applied to an operating spectrum.
    """

    kind: Literal["transfer"]
    params: TransferParams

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
        from ..models.transfer_params import TransferParams

        d = dict(src_dict)
        kind = cast(Literal["transfer"], d.pop("kind"))
        if kind != "transfer":
            raise ValueError(f"kind must match const 'transfer', got '{kind}'")

        params = TransferParams.from_dict(d.pop("params"))

        transfer_job_create = cls(
            kind=kind,
            params=params,
        )

        return transfer_job_create
