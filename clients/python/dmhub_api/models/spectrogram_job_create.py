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
    from ..models.spectrogram_params import SpectrogramParams


T = TypeVar("T", bound="SpectrogramJobCreate")


@_attrs_define
class SpectrogramJobCreate:
    """Start a 'spectrogram' job. STFT as a one-sided PSD

    Attributes:
        kind (Literal['spectrogram']): the job kind
        params (SpectrogramParams): ``spectrogram``: STFT scaled as a one-sided PSD (table 8.1-1).
    """

    kind: Literal["spectrogram"]
    params: SpectrogramParams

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
        from ..models.spectrogram_params import SpectrogramParams

        d = dict(src_dict)
        kind = cast(Literal["spectrogram"], d.pop("kind"))
        if kind != "spectrogram":
            raise ValueError(f"kind must match const 'spectrogram', got '{kind}'")

        params = SpectrogramParams.from_dict(d.pop("params"))

        spectrogram_job_create = cls(
            kind=kind,
            params=params,
        )

        return spectrogram_job_create
