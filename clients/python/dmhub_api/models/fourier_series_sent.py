from __future__ import annotations

from collections.abc import Mapping
from typing import (
    Any,
    Literal,
    Self,
    TypeVar,
    cast,
)

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="FourierSeriesSent")


@_attrs_define
class FourierSeriesSent:
    """``fourier_series``: Fourier series f(t) = a_0/2 + Σ_{n=1}^{N} (a_n cos ω_n t + b_n sin ω_n t), ω_n = 2πn/T (eq.
    6.3.2-2).

        Attributes:
            kind (Literal['fourier_series']): the representation kind (the discriminator)
            axis (str): component
            unit (str): unit
            period_s (float): T [s]; ω_n = 2πn/T
            a0 (float): a_0 [unit] (the mean is a_0/2)
            a_n (list[float]): list: a_1 … a_N [unit] (cosine terms)
            b_n (list[float]): list: b_1 … b_N [unit] (sine terms)
            version (int | Unset): layout of the object Default: 1.
    """

    kind: Literal["fourier_series"]
    axis: str
    unit: str
    period_s: float
    a0: float
    a_n: list[float]
    b_n: list[float]
    version: int | Unset = 1

    def to_dict(self) -> dict[str, Any]:
        kind = self.kind

        axis = self.axis

        unit = self.unit

        period_s = self.period_s

        a0 = self.a0

        a_n = self.a_n

        b_n = self.b_n

        version = self.version

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "kind": kind,
                "axis": axis,
                "unit": unit,
                "period_s": period_s,
                "a0": a0,
                "a_n": a_n,
                "b_n": b_n,
            }
        )
        if version is not UNSET:
            field_dict["version"] = version

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        kind = cast(Literal["fourier_series"], d.pop("kind"))
        if kind != "fourier_series":
            raise ValueError(f"kind must match const 'fourier_series', got '{kind}'")

        axis = d.pop("axis")

        unit = d.pop("unit")

        period_s = d.pop("period_s")

        a0 = d.pop("a0")

        a_n = cast(list[float], d.pop("a_n"))

        b_n = cast(list[float], d.pop("b_n"))

        version = d.pop("version", UNSET)

        fourier_series_sent = cls(
            kind=kind,
            axis=axis,
            unit=unit,
            period_s=period_s,
            a0=a0,
            a_n=a_n,
            b_n=b_n,
            version=version,
        )

        return fourier_series_sent
