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
    from ..models.spectrum_params import SpectrumParams


T = TypeVar("T", bound="SpectrumJobCreate")


@_attrs_define
class SpectrumJobCreate:
    """Start a 'spectrum' job. PSD, narrowband RMS, amplitude and phase per channel, with background S/N

    Attributes:
        kind (Literal['spectrum']): the job kind
        params (SpectrumParams): ``spectrum``: PSD, narrowband RMS, amplitude and relative phase per channel (§6.3.1.1),
            optionally
            against background runs of the same equipment (§7.3.1).
    """

    kind: Literal["spectrum"]
    params: SpectrumParams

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
        from ..models.spectrum_params import SpectrumParams

        d = dict(src_dict)
        kind = cast(Literal["spectrum"], d.pop("kind"))
        if kind != "spectrum":
            raise ValueError(f"kind must match const 'spectrum', got '{kind}'")

        params = SpectrumParams.from_dict(d.pop("params"))

        spectrum_job_create = cls(
            kind=kind,
            params=params,
        )

        return spectrum_job_create
