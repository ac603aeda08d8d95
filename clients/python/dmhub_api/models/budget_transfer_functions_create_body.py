from __future__ import annotations

from collections.abc import Mapping
from io import BytesIO
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from .. import types
from ..types import UNSET, File, Unset

T = TypeVar("T", bound="BudgetTransferFunctionsCreateBody")


@_attrs_define
class BudgetTransferFunctionsCreateBody:
    """
    Attributes:
        file (File): HDF5, MAT or UFF 58
        name (str):
        description (str | Unset):  Default: ''.
        uff_nodes (str | Unset): UFF only, JSON: {"inputs": {"<node>": "<label>"}, "outputs": {"<node>:<dir>":
            "<point>.<output>"}}
    """

    file: File
    name: str
    description: str | Unset = ""
    uff_nodes: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        file = self.file.to_tuple()

        name = self.name

        description = self.description

        uff_nodes = self.uff_nodes

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "file": file,
                "name": name,
            }
        )
        if description is not UNSET:
            field_dict["description"] = description
        if uff_nodes is not UNSET:
            field_dict["uff_nodes"] = uff_nodes

        return field_dict

    def to_multipart(self) -> types.RequestFiles:
        files: types.RequestFiles = []

        files.append(("file", self.file.to_tuple()))

        files.append(("name", (None, str(self.name).encode(), "text/plain")))

        if not isinstance(self.description, Unset):
            files.append(
                ("description", (None, str(self.description).encode(), "text/plain"))
            )

        if not isinstance(self.uff_nodes, Unset):
            files.append(
                ("uff_nodes", (None, str(self.uff_nodes).encode(), "text/plain"))
            )

        for prop_name, prop in self.additional_properties.items():
            files.append((prop_name, (None, str(prop).encode(), "text/plain")))

        return files

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        file = File(payload=BytesIO(d.pop("file")))

        name = d.pop("name")

        description = d.pop("description", UNSET)

        uff_nodes = d.pop("uff_nodes", UNSET)

        budget_transfer_functions_create_body = cls(
            file=file,
            name=name,
            description=description,
            uff_nodes=uff_nodes,
        )

        budget_transfer_functions_create_body.additional_properties = d
        return budget_transfer_functions_create_body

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
