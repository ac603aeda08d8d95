from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.cryocooler_read_closed_form import CryocoolerReadClosedForm
    from ..models.cryocooler_read_representation import CryocoolerReadRepresentation
    from ..models.lines_read import LinesRead


T = TypeVar("T", bound="CryocoolerRead")


@_attrs_define
class CryocoolerRead:
    """
    Attributes:
        closed_form (CryocoolerReadClosedForm): linear residual at the drive frequency (fig. 10.3.1.2-2);
            cancellation_ratio (|F̂_res|/|F̂_a|) is null when force_amplitude_n is 0
        lines (LinesRead):
        representation (CryocoolerReadRepresentation):
    """

    closed_form: CryocoolerReadClosedForm
    lines: LinesRead
    representation: CryocoolerReadRepresentation
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        closed_form = self.closed_form.to_dict()

        lines = self.lines.to_dict()

        representation = self.representation.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "closed_form": closed_form,
                "lines": lines,
                "representation": representation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.cryocooler_read_closed_form import CryocoolerReadClosedForm
        from ..models.cryocooler_read_representation import CryocoolerReadRepresentation
        from ..models.lines_read import LinesRead

        d = dict(src_dict)
        closed_form = CryocoolerReadClosedForm.from_dict(d.pop("closed_form"))

        lines = LinesRead.from_dict(d.pop("lines"))

        representation = CryocoolerReadRepresentation.from_dict(d.pop("representation"))

        cryocooler_read = cls(
            closed_form=closed_form,
            lines=lines,
            representation=representation,
        )

        cryocooler_read.additional_properties = d
        return cryocooler_read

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
