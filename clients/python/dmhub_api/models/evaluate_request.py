from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.evaluate_request_output import EvaluateRequestOutput
from ..models.evaluate_request_quantity_type_0 import EvaluateRequestQuantityType0
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.evaluate_request_representation import EvaluateRequestRepresentation


T = TypeVar("T", bound="EvaluateRequest")


@_attrs_define
class EvaluateRequest:
    """Evaluate any representation dict (§6.3 kinds and the dynamics models) without storing it.

    Attributes:
        representation (EvaluateRequestRepresentation): a representation's to_dict() (with its kind)
        output (EvaluateRequestOutput | Unset):  Default: EvaluateRequestOutput.LINES.
        speed_rpm (float | None | Unset): for speed-dependent models [rpm]
        quantity (EvaluateRequestQuantityType0 | None | Unset): lines: line_0p (default) / line_rms; spectrum:
            narrowband_rms (default) / psd
        f_max_hz (float | None | Unset): lines: highest line (where needed)
        f_min_hz (float | Unset): spectrum: first bin centre [Hz] Default: 0.0.
        delta_f_hz (float | None | Unset): spectrum: bin width Δf [Hz]
        n_bins (int | Unset): spectrum: number of bins (at most 200000 here; more in a dynamics_evaluate job) Default:
            1000.
        fs_hz (float | None | Unset): time series: sampling [Hz]
        duration_s (float | None | Unset): time series: length [s]
        phase_seed (int | None | Unset): time series: seed of random phases
        max_points (int | Unset): time series: points returned Default: 4000.
    """

    representation: EvaluateRequestRepresentation
    output: EvaluateRequestOutput | Unset = EvaluateRequestOutput.LINES
    speed_rpm: float | None | Unset = UNSET
    quantity: EvaluateRequestQuantityType0 | None | Unset = UNSET
    f_max_hz: float | None | Unset = UNSET
    f_min_hz: float | Unset = 0.0
    delta_f_hz: float | None | Unset = UNSET
    n_bins: int | Unset = 1000
    fs_hz: float | None | Unset = UNSET
    duration_s: float | None | Unset = UNSET
    phase_seed: int | None | Unset = UNSET
    max_points: int | Unset = 4000

    def to_dict(self) -> dict[str, Any]:
        representation = self.representation.to_dict()

        output: str | Unset = UNSET
        if not isinstance(self.output, Unset):
            output = self.output.value

        speed_rpm: float | None | Unset
        if isinstance(self.speed_rpm, Unset):
            speed_rpm = UNSET
        else:
            speed_rpm = self.speed_rpm

        quantity: None | str | Unset
        if isinstance(self.quantity, Unset):
            quantity = UNSET
        elif isinstance(self.quantity, EvaluateRequestQuantityType0):
            quantity = self.quantity.value
        else:
            quantity = self.quantity

        f_max_hz: float | None | Unset
        if isinstance(self.f_max_hz, Unset):
            f_max_hz = UNSET
        else:
            f_max_hz = self.f_max_hz

        f_min_hz = self.f_min_hz

        delta_f_hz: float | None | Unset
        if isinstance(self.delta_f_hz, Unset):
            delta_f_hz = UNSET
        else:
            delta_f_hz = self.delta_f_hz

        n_bins = self.n_bins

        fs_hz: float | None | Unset
        if isinstance(self.fs_hz, Unset):
            fs_hz = UNSET
        else:
            fs_hz = self.fs_hz

        duration_s: float | None | Unset
        if isinstance(self.duration_s, Unset):
            duration_s = UNSET
        else:
            duration_s = self.duration_s

        phase_seed: int | None | Unset
        if isinstance(self.phase_seed, Unset):
            phase_seed = UNSET
        else:
            phase_seed = self.phase_seed

        max_points = self.max_points

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "representation": representation,
            }
        )
        if output is not UNSET:
            field_dict["output"] = output
        if speed_rpm is not UNSET:
            field_dict["speed_rpm"] = speed_rpm
        if quantity is not UNSET:
            field_dict["quantity"] = quantity
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if delta_f_hz is not UNSET:
            field_dict["delta_f_hz"] = delta_f_hz
        if n_bins is not UNSET:
            field_dict["n_bins"] = n_bins
        if fs_hz is not UNSET:
            field_dict["fs_hz"] = fs_hz
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if phase_seed is not UNSET:
            field_dict["phase_seed"] = phase_seed
        if max_points is not UNSET:
            field_dict["max_points"] = max_points

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.evaluate_request_representation import (
            EvaluateRequestRepresentation,
        )

        d = dict(src_dict)
        representation = EvaluateRequestRepresentation.from_dict(
            d.pop("representation")
        )

        _output = d.pop("output", UNSET)
        output: EvaluateRequestOutput | Unset
        if isinstance(_output, Unset):
            output = UNSET
        else:
            output = EvaluateRequestOutput(_output)

        def _parse_speed_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm", UNSET))

        def _parse_quantity(
            data: object,
        ) -> EvaluateRequestQuantityType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                quantity_type_0 = EvaluateRequestQuantityType0(data)

                return quantity_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EvaluateRequestQuantityType0 | None | Unset, data)

        quantity = _parse_quantity(d.pop("quantity", UNSET))

        def _parse_f_max_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_max_hz = _parse_f_max_hz(d.pop("f_max_hz", UNSET))

        f_min_hz = d.pop("f_min_hz", UNSET)

        def _parse_delta_f_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz", UNSET))

        n_bins = d.pop("n_bins", UNSET)

        def _parse_fs_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fs_hz = _parse_fs_hz(d.pop("fs_hz", UNSET))

        def _parse_duration_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        duration_s = _parse_duration_s(d.pop("duration_s", UNSET))

        def _parse_phase_seed(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        phase_seed = _parse_phase_seed(d.pop("phase_seed", UNSET))

        max_points = d.pop("max_points", UNSET)

        evaluate_request = cls(
            representation=representation,
            output=output,
            speed_rpm=speed_rpm,
            quantity=quantity,
            f_max_hz=f_max_hz,
            f_min_hz=f_min_hz,
            delta_f_hz=delta_f_hz,
            n_bins=n_bins,
            fs_hz=fs_hz,
            duration_s=duration_s,
            phase_seed=phase_seed,
            max_points=max_points,
        )

        return evaluate_request
