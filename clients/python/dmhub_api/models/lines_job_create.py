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
    from ..models.lines_params import LinesParams


T = TypeVar("T", bound="LinesJobCreate")


@_attrs_define
class LinesJobCreate:
    """Start a 'lines' job. the labelled line table per channel

    Attributes:
        kind (Literal['lines']): the job kind
        params (LinesParams): ``lines``: the labelled line table per channel (§6.3.1.2(1), §10.1.2.2), optionally with
            each line's
            S/N against background runs of the same equipment and whether it is assessable (§7.3.1).
    """

    kind: Literal["lines"]
    params: LinesParams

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
        from ..models.lines_params import LinesParams

        d = dict(src_dict)
        kind = cast(Literal["lines"], d.pop("kind"))
        if kind != "lines":
            raise ValueError(f"kind must match const 'lines', got '{kind}'")

        params = LinesParams.from_dict(d.pop("params"))

        lines_job_create = cls(
            kind=kind,
            params=params,
        )

        return lines_job_create
