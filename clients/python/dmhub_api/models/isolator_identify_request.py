from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.isolator_identify_request_method import IsolatorIdentifyRequestMethod
from ..types import UNSET, Unset

T = TypeVar("T", bound="IsolatorIdentifyRequest")


@_attrs_define
class IsolatorIdentifyRequest:
    """A measured transmissibility |T| or a complex FRF (re/im) → ω_n, ζ (§10.2.2.2).

    Attributes:
        freq_hz (list[float]): increasing frequencies [Hz]
        transmissibility (list[float] | None | Unset): |T| at freq_hz (give this or frf_re and frf_im)
        frf_re (list[float] | None | Unset): Re T(jω) at freq_hz
        frf_im (list[float] | None | Unset): Im T(jω) at freq_hz
        method (IsolatorIdentifyRequestMethod | Unset):  Default: IsolatorIdentifyRequestMethod.LEAST_SQUARES.
    """

    freq_hz: list[float]
    transmissibility: list[float] | None | Unset = UNSET
    frf_re: list[float] | None | Unset = UNSET
    frf_im: list[float] | None | Unset = UNSET
    method: IsolatorIdentifyRequestMethod | Unset = (
        IsolatorIdentifyRequestMethod.LEAST_SQUARES
    )

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        transmissibility: list[float] | None | Unset
        if isinstance(self.transmissibility, Unset):
            transmissibility = UNSET
        elif isinstance(self.transmissibility, list):
            transmissibility = self.transmissibility

        else:
            transmissibility = self.transmissibility

        frf_re: list[float] | None | Unset
        if isinstance(self.frf_re, Unset):
            frf_re = UNSET
        elif isinstance(self.frf_re, list):
            frf_re = self.frf_re

        else:
            frf_re = self.frf_re

        frf_im: list[float] | None | Unset
        if isinstance(self.frf_im, Unset):
            frf_im = UNSET
        elif isinstance(self.frf_im, list):
            frf_im = self.frf_im

        else:
            frf_im = self.frf_im

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "freq_hz": freq_hz,
            }
        )
        if transmissibility is not UNSET:
            field_dict["transmissibility"] = transmissibility
        if frf_re is not UNSET:
            field_dict["frf_re"] = frf_re
        if frf_im is not UNSET:
            field_dict["frf_im"] = frf_im
        if method is not UNSET:
            field_dict["method"] = method

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        freq_hz = cast(list[float], d.pop("freq_hz"))

        def _parse_transmissibility(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                transmissibility_type_0 = cast(list[float], data)

                return transmissibility_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        transmissibility = _parse_transmissibility(d.pop("transmissibility", UNSET))

        def _parse_frf_re(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                frf_re_type_0 = cast(list[float], data)

                return frf_re_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        frf_re = _parse_frf_re(d.pop("frf_re", UNSET))

        def _parse_frf_im(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                frf_im_type_0 = cast(list[float], data)

                return frf_im_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        frf_im = _parse_frf_im(d.pop("frf_im", UNSET))

        _method = d.pop("method", UNSET)
        method: IsolatorIdentifyRequestMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = IsolatorIdentifyRequestMethod(_method)

        isolator_identify_request = cls(
            freq_hz=freq_hz,
            transmissibility=transmissibility,
            frf_re=frf_re,
            frf_im=frf_im,
            method=method,
        )

        return isolator_identify_request
