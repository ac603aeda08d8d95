from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.recording_read_kind import RecordingReadKind
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.channel_read import ChannelRead
    from ..models.recording_read_metadata import RecordingReadMetadata
    from ..models.recording_read_provenance import RecordingReadProvenance
    from ..models.spectrum_summary import SpectrumSummary


T = TypeVar("T", bound="RecordingRead")


@_attrs_define
class RecordingRead:
    """
    Attributes:
        id (UUID):
        run_id (UUID):
        kind (RecordingReadKind): uploaded / interface: time series; spectrum (PSD, auto spectrum …) / frf: measured
            spectra on a frequency grid (see spectrum), fs_hz = 2·f_max and n_samples = number of lines
        original_filename (str):
        source_format (str):
        fs_hz (float):
        n_samples (int):
        duration_s (float):
        t0_s (float): time of the first sample on the recording's own time axis [s]
        content_sha256 (str): SHA-256 of the canonical HDF5 blob
        original_sha256 (None | str): SHA-256 of the uploaded file
        size_bytes (int):
        channels (list[ChannelRead]):
        metadata (RecordingReadMetadata):
        provenance (RecordingReadProvenance):
        created_at (datetime.datetime):
        start_time (datetime.datetime | None | Unset): absolute time of the first sample (UTC, ISO 8601) when the file
            states it; null otherwise
        spectrum (None | SpectrumSummary | Unset): for kind spectrum / frf: what the measured spectra are
    """

    id: UUID
    run_id: UUID
    kind: RecordingReadKind
    original_filename: str
    source_format: str
    fs_hz: float
    n_samples: int
    duration_s: float
    t0_s: float
    content_sha256: str
    original_sha256: None | str
    size_bytes: int
    channels: list[ChannelRead]
    metadata: RecordingReadMetadata
    provenance: RecordingReadProvenance
    created_at: datetime.datetime
    start_time: datetime.datetime | None | Unset = UNSET
    spectrum: None | SpectrumSummary | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.spectrum_summary import SpectrumSummary

        id = str(self.id)

        run_id = str(self.run_id)

        kind = self.kind.value

        original_filename = self.original_filename

        source_format = self.source_format

        fs_hz = self.fs_hz

        n_samples = self.n_samples

        duration_s = self.duration_s

        t0_s = self.t0_s

        content_sha256 = self.content_sha256

        original_sha256: None | str
        original_sha256 = self.original_sha256

        size_bytes = self.size_bytes

        channels = []
        for channels_item_data in self.channels:
            channels_item = channels_item_data.to_dict()
            channels.append(channels_item)

        metadata = self.metadata.to_dict()

        provenance = self.provenance.to_dict()

        created_at = self.created_at.isoformat()

        start_time: None | str | Unset
        if isinstance(self.start_time, Unset):
            start_time = UNSET
        elif isinstance(self.start_time, datetime.datetime):
            start_time = self.start_time.isoformat()
        else:
            start_time = self.start_time

        spectrum: dict[str, Any] | None | Unset
        if isinstance(self.spectrum, Unset):
            spectrum = UNSET
        elif isinstance(self.spectrum, SpectrumSummary):
            spectrum = self.spectrum.to_dict()
        else:
            spectrum = self.spectrum

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "id": id,
                "run_id": run_id,
                "kind": kind,
                "original_filename": original_filename,
                "source_format": source_format,
                "fs_hz": fs_hz,
                "n_samples": n_samples,
                "duration_s": duration_s,
                "t0_s": t0_s,
                "content_sha256": content_sha256,
                "original_sha256": original_sha256,
                "size_bytes": size_bytes,
                "channels": channels,
                "metadata": metadata,
                "provenance": provenance,
                "created_at": created_at,
            }
        )
        if start_time is not UNSET:
            field_dict["start_time"] = start_time
        if spectrum is not UNSET:
            field_dict["spectrum"] = spectrum

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.channel_read import ChannelRead
        from ..models.recording_read_metadata import RecordingReadMetadata
        from ..models.recording_read_provenance import RecordingReadProvenance
        from ..models.spectrum_summary import SpectrumSummary

        d = dict(src_dict)
        id = UUID(d.pop("id"))

        run_id = UUID(d.pop("run_id"))

        kind = RecordingReadKind(d.pop("kind"))

        original_filename = d.pop("original_filename")

        source_format = d.pop("source_format")

        fs_hz = d.pop("fs_hz")

        n_samples = d.pop("n_samples")

        duration_s = d.pop("duration_s")

        t0_s = d.pop("t0_s")

        content_sha256 = d.pop("content_sha256")

        def _parse_original_sha256(data: object) -> None | str:
            if data is None:
                return data
            return cast(None | str, data)

        original_sha256 = _parse_original_sha256(d.pop("original_sha256"))

        size_bytes = d.pop("size_bytes")

        channels = []
        _channels = d.pop("channels")
        for channels_item_data in _channels:
            channels_item = ChannelRead.from_dict(channels_item_data)

            channels.append(channels_item)

        metadata = RecordingReadMetadata.from_dict(d.pop("metadata"))

        provenance = RecordingReadProvenance.from_dict(d.pop("provenance"))

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        def _parse_start_time(data: object) -> datetime.datetime | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                start_time_type_0 = datetime.datetime.fromisoformat(data)

                return start_time_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None | Unset, data)

        start_time = _parse_start_time(d.pop("start_time", UNSET))

        def _parse_spectrum(data: object) -> None | SpectrumSummary | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                spectrum_type_0 = SpectrumSummary.from_dict(data)

                return spectrum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpectrumSummary | Unset, data)

        spectrum = _parse_spectrum(d.pop("spectrum", UNSET))

        recording_read = cls(
            id=id,
            run_id=run_id,
            kind=kind,
            original_filename=original_filename,
            source_format=source_format,
            fs_hz=fs_hz,
            n_samples=n_samples,
            duration_s=duration_s,
            t0_s=t0_s,
            content_sha256=content_sha256,
            original_sha256=original_sha256,
            size_bytes=size_bytes,
            channels=channels,
            metadata=metadata,
            provenance=provenance,
            created_at=created_at,
            start_time=start_time,
            spectrum=spectrum,
        )

        recording_read.additional_properties = d
        return recording_read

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
