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
    from ..models.gyro_validity_params import GyroValidityParams


T = TypeVar("T", bound="GyroValidityJobCreate")


@_attrs_define
class GyroValidityJobCreate:
    """Start a 'gyro_validity' job. E_s of Craig's linear gyro solution over φ₀ × f for each β (TM-568)

    Attributes:
        kind (Literal['gyro_validity']): the job kind
        params (GyroValidityParams): ``gyro_validity``: E_s of Craig's linear solution (TM-568 eq. 3.5) over case-
            vibration amplitude φ₀
            × frequency f for each axis angle β, against the memo's nonlinear model or the rigorous Lagrangian one.
            One point is one ``solve_ivp`` simulation of ``duration_s`` (about a second for the memo's 2 s).
    """

    kind: Literal["gyro_validity"]
    params: GyroValidityParams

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
        from ..models.gyro_validity_params import GyroValidityParams

        d = dict(src_dict)
        kind = cast(Literal["gyro_validity"], d.pop("kind"))
        if kind != "gyro_validity":
            raise ValueError(f"kind must match const 'gyro_validity', got '{kind}'")

        params = GyroValidityParams.from_dict(d.pop("params"))

        gyro_validity_job_create = cls(
            kind=kind,
            params=params,
        )

        return gyro_validity_job_create
