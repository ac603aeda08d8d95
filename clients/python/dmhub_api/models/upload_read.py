from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.upload_read_state import UploadReadState
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.upload_read_inspection_type_0 import UploadReadInspectionType0


T = TypeVar("T", bound="UploadRead")


@_attrs_define
class UploadRead:
    """
    Attributes:
        id (UUID):
        run_id (UUID):
        filename (str):
        size_bytes (int | None):
        received_bytes (int):
        state (UploadReadState):
        inspection (None | UploadReadInspectionType0): for needs_mapping: raw_channels (what the file says of each),
            preview (the first values of each raw channel by key, as stored in the file; null for a value that is not a
            finite number), file_fs_hz (the sample rate the file states, null if none), unresolved (keys that need a mapping
            entry), code and detail of the refusal a mapping can fix
        recording_id (None | UUID):
        created_at (datetime.datetime):
        resumable (bool | Unset): false for a single-request upload (its bytes cannot be continued) Default: True.
        updated_at (datetime.datetime | None | Unset):
    """

    id: UUID
    run_id: UUID
    filename: str
    size_bytes: int | None
    received_bytes: int
    state: UploadReadState
    inspection: None | UploadReadInspectionType0
    recording_id: None | UUID
    created_at: datetime.datetime
    resumable: bool | Unset = True
    updated_at: datetime.datetime | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.upload_read_inspection_type_0 import UploadReadInspectionType0

        id = str(self.id)

        run_id = str(self.run_id)

        filename = self.filename

        size_bytes: int | None
        size_bytes = self.size_bytes

        received_bytes = self.received_bytes

        state = self.state.value

        inspection: dict[str, Any] | None
        if isinstance(self.inspection, UploadReadInspectionType0):
            inspection = self.inspection.to_dict()
        else:
            inspection = self.inspection

        recording_id: None | str
        if isinstance(self.recording_id, UUID):
            recording_id = str(self.recording_id)
        else:
            recording_id = self.recording_id

        created_at = self.created_at.isoformat()

        resumable = self.resumable

        updated_at: None | str | Unset
        if isinstance(self.updated_at, Unset):
            updated_at = UNSET
        elif isinstance(self.updated_at, datetime.datetime):
            updated_at = self.updated_at.isoformat()
        else:
            updated_at = self.updated_at

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "run_id": run_id,
                "filename": filename,
                "size_bytes": size_bytes,
                "received_bytes": received_bytes,
                "state": state,
                "inspection": inspection,
                "recording_id": recording_id,
                "created_at": created_at,
            }
        )
        if resumable is not UNSET:
            field_dict["resumable"] = resumable
        if updated_at is not UNSET:
            field_dict["updated_at"] = updated_at

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.upload_read_inspection_type_0 import UploadReadInspectionType0

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        run_id = UUID(d.pop("run_id"))

        filename = d.pop("filename")

        def _parse_size_bytes(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        size_bytes = _parse_size_bytes(d.pop("size_bytes"))

        received_bytes = d.pop("received_bytes")

        state = UploadReadState(d.pop("state"))

        def _parse_inspection(data: object) -> None | UploadReadInspectionType0:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                inspection_type_0 = UploadReadInspectionType0.from_dict(data)

                return inspection_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UploadReadInspectionType0, data)

        inspection = _parse_inspection(d.pop("inspection"))

        def _parse_recording_id(data: object) -> None | UUID:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                recording_id_type_0 = UUID(data)

                return recording_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | UUID, data)

        recording_id = _parse_recording_id(d.pop("recording_id"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        resumable = d.pop("resumable", UNSET)

        def _parse_updated_at(data: object) -> datetime.datetime | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                updated_at_type_0 = datetime.datetime.fromisoformat(data)

                return updated_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None | Unset, data)

        updated_at = _parse_updated_at(d.pop("updated_at", UNSET))

        upload_read = cls(
            id=id,
            run_id=run_id,
            filename=filename,
            size_bytes=size_bytes,
            received_bytes=received_bytes,
            state=state,
            inspection=inspection,
            recording_id=recording_id,
            created_at=created_at,
            resumable=resumable,
            updated_at=updated_at,
        )

        upload_read.additional_properties = d
        return upload_read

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
