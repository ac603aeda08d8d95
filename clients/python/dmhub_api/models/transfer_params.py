from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.transfer_params_average import TransferParamsAverage
from ..models.transfer_params_window_type_0 import TransferParamsWindowType0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.jig_params import JigParams


T = TypeVar("T", bound="TransferParams")


@_attrs_define
class TransferParams:
    """``transfer``: H1 FRFs and coherence from excitation to response channels of a recording, and
    optionally the jig correction Q from excitation tests, applied to an operating spectrum.

        Attributes:
            response_channels (list[str]):
            window (None | TransferParamsWindowType0 | Unset): window of table VI.1-1
            resolution_hz (float | None | Unset): frequency resolution 1/T_segment [Hz] (segment = 1/resolution)
            segment_s (float | None | Unset): segment duration t_ave [s]
            segment_samples (int | None | Unset): segment length [samples]
            overlap (float | None | Unset): overlap ratio r, 0 <= r < 1
            nfft (int | None | Unset): FFT length >= segment (zero padding)
            zero_pad_pow2 (bool | None | Unset): zero-pad each segment to the next power of two
            average (TransferParamsAverage | Unset): segment averaging Default: TransferParamsAverage.MEAN.
            recording_id (None | Unset | UUID): recording with excitation and responses
            excitation_channels (list[str] | None | Unset):
            jig (JigParams | None | Unset):
    """

    response_channels: list[str]
    window: None | TransferParamsWindowType0 | Unset = UNSET
    resolution_hz: float | None | Unset = UNSET
    segment_s: float | None | Unset = UNSET
    segment_samples: int | None | Unset = UNSET
    overlap: float | None | Unset = UNSET
    nfft: int | None | Unset = UNSET
    zero_pad_pow2: bool | None | Unset = UNSET
    average: TransferParamsAverage | Unset = TransferParamsAverage.MEAN
    recording_id: None | Unset | UUID = UNSET
    excitation_channels: list[str] | None | Unset = UNSET
    jig: JigParams | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.jig_params import JigParams

        response_channels = self.response_channels

        window: None | str | Unset
        if isinstance(self.window, Unset):
            window = UNSET
        elif isinstance(self.window, TransferParamsWindowType0):
            window = self.window.value
        else:
            window = self.window

        resolution_hz: float | None | Unset
        if isinstance(self.resolution_hz, Unset):
            resolution_hz = UNSET
        else:
            resolution_hz = self.resolution_hz

        segment_s: float | None | Unset
        if isinstance(self.segment_s, Unset):
            segment_s = UNSET
        else:
            segment_s = self.segment_s

        segment_samples: int | None | Unset
        if isinstance(self.segment_samples, Unset):
            segment_samples = UNSET
        else:
            segment_samples = self.segment_samples

        overlap: float | None | Unset
        if isinstance(self.overlap, Unset):
            overlap = UNSET
        else:
            overlap = self.overlap

        nfft: int | None | Unset
        if isinstance(self.nfft, Unset):
            nfft = UNSET
        else:
            nfft = self.nfft

        zero_pad_pow2: bool | None | Unset
        if isinstance(self.zero_pad_pow2, Unset):
            zero_pad_pow2 = UNSET
        else:
            zero_pad_pow2 = self.zero_pad_pow2

        average: str | Unset = UNSET
        if not isinstance(self.average, Unset):
            average = self.average.value

        recording_id: None | str | Unset
        if isinstance(self.recording_id, Unset):
            recording_id = UNSET
        elif isinstance(self.recording_id, UUID):
            recording_id = str(self.recording_id)
        else:
            recording_id = self.recording_id

        excitation_channels: list[str] | None | Unset
        if isinstance(self.excitation_channels, Unset):
            excitation_channels = UNSET
        elif isinstance(self.excitation_channels, list):
            excitation_channels = self.excitation_channels

        else:
            excitation_channels = self.excitation_channels

        jig: dict[str, Any] | None | Unset
        if isinstance(self.jig, Unset):
            jig = UNSET
        elif isinstance(self.jig, JigParams):
            jig = self.jig.to_dict()
        else:
            jig = self.jig

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "response_channels": response_channels,
            }
        )
        if window is not UNSET:
            field_dict["window"] = window
        if resolution_hz is not UNSET:
            field_dict["resolution_hz"] = resolution_hz
        if segment_s is not UNSET:
            field_dict["segment_s"] = segment_s
        if segment_samples is not UNSET:
            field_dict["segment_samples"] = segment_samples
        if overlap is not UNSET:
            field_dict["overlap"] = overlap
        if nfft is not UNSET:
            field_dict["nfft"] = nfft
        if zero_pad_pow2 is not UNSET:
            field_dict["zero_pad_pow2"] = zero_pad_pow2
        if average is not UNSET:
            field_dict["average"] = average
        if recording_id is not UNSET:
            field_dict["recording_id"] = recording_id
        if excitation_channels is not UNSET:
            field_dict["excitation_channels"] = excitation_channels
        if jig is not UNSET:
            field_dict["jig"] = jig

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.jig_params import JigParams

        d = dict(src_dict)
        response_channels = cast(list[str], d.pop("response_channels"))

        def _parse_window(data: object) -> None | TransferParamsWindowType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                window_type_0 = TransferParamsWindowType0(data)

                return window_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TransferParamsWindowType0 | Unset, data)

        window = _parse_window(d.pop("window", UNSET))

        def _parse_resolution_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resolution_hz = _parse_resolution_hz(d.pop("resolution_hz", UNSET))

        def _parse_segment_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        segment_s = _parse_segment_s(d.pop("segment_s", UNSET))

        def _parse_segment_samples(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        segment_samples = _parse_segment_samples(d.pop("segment_samples", UNSET))

        def _parse_overlap(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        overlap = _parse_overlap(d.pop("overlap", UNSET))

        def _parse_nfft(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        nfft = _parse_nfft(d.pop("nfft", UNSET))

        def _parse_zero_pad_pow2(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        zero_pad_pow2 = _parse_zero_pad_pow2(d.pop("zero_pad_pow2", UNSET))

        _average = d.pop("average", UNSET)
        average: TransferParamsAverage | Unset
        if isinstance(_average, Unset):
            average = UNSET
        else:
            average = TransferParamsAverage(_average)

        def _parse_recording_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                recording_id_type_0 = UUID(data)

                return recording_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        recording_id = _parse_recording_id(d.pop("recording_id", UNSET))

        def _parse_excitation_channels(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                excitation_channels_type_0 = cast(list[str], data)

                return excitation_channels_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        excitation_channels = _parse_excitation_channels(
            d.pop("excitation_channels", UNSET)
        )

        def _parse_jig(data: object) -> JigParams | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                jig_type_0 = JigParams.from_dict(data)

                return jig_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JigParams | None | Unset, data)

        jig = _parse_jig(d.pop("jig", UNSET))

        transfer_params = cls(
            response_channels=response_channels,
            window=window,
            resolution_hz=resolution_hz,
            segment_s=segment_s,
            segment_samples=segment_samples,
            overlap=overlap,
            nfft=nfft,
            zero_pad_pow2=zero_pad_pow2,
            average=average,
            recording_id=recording_id,
            excitation_channels=excitation_channels,
            jig=jig,
        )

        return transfer_params
