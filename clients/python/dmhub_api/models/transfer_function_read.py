from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="TransferFunctionRead")


@_attrs_define
class TransferFunctionRead:
    """
    Attributes:
        id (UUID):
        name (str):
        description (str):
        source_format (str): hdf5, mat or uff
        filename (str):
        sha256 (str): SHA-256 of the stored canonical HDF5
        size_bytes (int):
        n_freq (int):
        f_min_hz (float):
        f_max_hz (float):
        outputs (list[str]): '<point>.<output>', H's rows
        inputs (list[str]): '<label>.<DOF>', H's columns
        units (list[list[str]]):
        has_structure_mass (bool): ˢM(f) was uploaded
        has_source_mass (bool): ᴰM(f) was uploaded
        created_at (datetime.datetime):
    """

    id: UUID
    name: str
    description: str
    source_format: str
    filename: str
    sha256: str
    size_bytes: int
    n_freq: int
    f_min_hz: float
    f_max_hz: float
    outputs: list[str]
    inputs: list[str]
    units: list[list[str]]
    has_structure_mass: bool
    has_source_mass: bool
    created_at: datetime.datetime
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        id = str(self.id)

        name = self.name

        description = self.description

        source_format = self.source_format

        filename = self.filename

        sha256 = self.sha256

        size_bytes = self.size_bytes

        n_freq = self.n_freq

        f_min_hz = self.f_min_hz

        f_max_hz = self.f_max_hz

        outputs = self.outputs

        inputs = self.inputs

        units = []
        for units_item_data in self.units:
            units_item = units_item_data

            units.append(units_item)

        has_structure_mass = self.has_structure_mass

        has_source_mass = self.has_source_mass

        created_at = self.created_at.isoformat()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "name": name,
                "description": description,
                "source_format": source_format,
                "filename": filename,
                "sha256": sha256,
                "size_bytes": size_bytes,
                "n_freq": n_freq,
                "f_min_hz": f_min_hz,
                "f_max_hz": f_max_hz,
                "outputs": outputs,
                "inputs": inputs,
                "units": units,
                "has_structure_mass": has_structure_mass,
                "has_source_mass": has_source_mass,
                "created_at": created_at,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        id = UUID(d.pop("id"))

        name = d.pop("name")

        description = d.pop("description")

        source_format = d.pop("source_format")

        filename = d.pop("filename")

        sha256 = d.pop("sha256")

        size_bytes = d.pop("size_bytes")

        n_freq = d.pop("n_freq")

        f_min_hz = d.pop("f_min_hz")

        f_max_hz = d.pop("f_max_hz")

        outputs = cast(list[str], d.pop("outputs"))

        inputs = cast(list[str], d.pop("inputs"))

        units = []
        _units = d.pop("units")
        for units_item_data in _units:
            units_item = cast(list[str], units_item_data)

            units.append(units_item)

        has_structure_mass = d.pop("has_structure_mass")

        has_source_mass = d.pop("has_source_mass")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        transfer_function_read = cls(
            id=id,
            name=name,
            description=description,
            source_format=source_format,
            filename=filename,
            sha256=sha256,
            size_bytes=size_bytes,
            n_freq=n_freq,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            outputs=outputs,
            inputs=inputs,
            units=units,
            has_structure_mass=has_structure_mass,
            has_source_mass=has_source_mass,
            created_at=created_at,
        )

        transfer_function_read.additional_properties = d
        return transfer_function_read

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
