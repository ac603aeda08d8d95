from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.isolator_request_spacing import IsolatorRequestSpacing
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.gyro_sum_request import GyroSumRequest
    from ..models.isolator_line import IsolatorLine


T = TypeVar("T", bound="IsolatorRequest")


@_attrs_define
class IsolatorRequest:
    """A spring–mass–damper isolator given by ω_n and ζ, or by m, k, c (eqs. 10.2.2.2-5 … -8).

    Attributes:
        natural_freq_hz (float | None | Unset):
        damping_ratio (float | None | Unset):
        mass_kg (float | None | Unset):
        stiffness_n_m (float | None | Unset):
        damping_n_s_m (float | None | Unset):
        f_min_hz (float | Unset): lowest frequency of the curve [Hz] Default: 1.0.
        f_max_hz (float | Unset): highest frequency of the curve [Hz] Default: 1000.0.
        n_points (int | Unset):  Default: 400.
        spacing (IsolatorRequestSpacing | Unset):  Default: IsolatorRequestSpacing.LOG.
        lines (list[IsolatorLine] | Unset): lines to carry through
        gyro_sum (GyroSumRequest | None | Unset):
    """

    natural_freq_hz: float | None | Unset = UNSET
    damping_ratio: float | None | Unset = UNSET
    mass_kg: float | None | Unset = UNSET
    stiffness_n_m: float | None | Unset = UNSET
    damping_n_s_m: float | None | Unset = UNSET
    f_min_hz: float | Unset = 1.0
    f_max_hz: float | Unset = 1000.0
    n_points: int | Unset = 400
    spacing: IsolatorRequestSpacing | Unset = IsolatorRequestSpacing.LOG
    lines: list[IsolatorLine] | Unset = UNSET
    gyro_sum: GyroSumRequest | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.gyro_sum_request import GyroSumRequest

        natural_freq_hz: float | None | Unset
        if isinstance(self.natural_freq_hz, Unset):
            natural_freq_hz = UNSET
        else:
            natural_freq_hz = self.natural_freq_hz

        damping_ratio: float | None | Unset
        if isinstance(self.damping_ratio, Unset):
            damping_ratio = UNSET
        else:
            damping_ratio = self.damping_ratio

        mass_kg: float | None | Unset
        if isinstance(self.mass_kg, Unset):
            mass_kg = UNSET
        else:
            mass_kg = self.mass_kg

        stiffness_n_m: float | None | Unset
        if isinstance(self.stiffness_n_m, Unset):
            stiffness_n_m = UNSET
        else:
            stiffness_n_m = self.stiffness_n_m

        damping_n_s_m: float | None | Unset
        if isinstance(self.damping_n_s_m, Unset):
            damping_n_s_m = UNSET
        else:
            damping_n_s_m = self.damping_n_s_m

        f_min_hz = self.f_min_hz

        f_max_hz = self.f_max_hz

        n_points = self.n_points

        spacing: str | Unset = UNSET
        if not isinstance(self.spacing, Unset):
            spacing = self.spacing.value

        lines: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.lines, Unset):
            lines = []
            for lines_item_data in self.lines:
                lines_item = lines_item_data.to_dict()
                lines.append(lines_item)

        gyro_sum: dict[str, Any] | None | Unset
        if isinstance(self.gyro_sum, Unset):
            gyro_sum = UNSET
        elif isinstance(self.gyro_sum, GyroSumRequest):
            gyro_sum = self.gyro_sum.to_dict()
        else:
            gyro_sum = self.gyro_sum

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if natural_freq_hz is not UNSET:
            field_dict["natural_freq_hz"] = natural_freq_hz
        if damping_ratio is not UNSET:
            field_dict["damping_ratio"] = damping_ratio
        if mass_kg is not UNSET:
            field_dict["mass_kg"] = mass_kg
        if stiffness_n_m is not UNSET:
            field_dict["stiffness_n_m"] = stiffness_n_m
        if damping_n_s_m is not UNSET:
            field_dict["damping_n_s_m"] = damping_n_s_m
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz
        if n_points is not UNSET:
            field_dict["n_points"] = n_points
        if spacing is not UNSET:
            field_dict["spacing"] = spacing
        if lines is not UNSET:
            field_dict["lines"] = lines
        if gyro_sum is not UNSET:
            field_dict["gyro_sum"] = gyro_sum

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.gyro_sum_request import GyroSumRequest
        from ..models.isolator_line import IsolatorLine

        d = dict(src_dict)

        def _parse_natural_freq_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        natural_freq_hz = _parse_natural_freq_hz(d.pop("natural_freq_hz", UNSET))

        def _parse_damping_ratio(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        damping_ratio = _parse_damping_ratio(d.pop("damping_ratio", UNSET))

        def _parse_mass_kg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mass_kg = _parse_mass_kg(d.pop("mass_kg", UNSET))

        def _parse_stiffness_n_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        stiffness_n_m = _parse_stiffness_n_m(d.pop("stiffness_n_m", UNSET))

        def _parse_damping_n_s_m(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        damping_n_s_m = _parse_damping_n_s_m(d.pop("damping_n_s_m", UNSET))

        f_min_hz = d.pop("f_min_hz", UNSET)

        f_max_hz = d.pop("f_max_hz", UNSET)

        n_points = d.pop("n_points", UNSET)

        _spacing = d.pop("spacing", UNSET)
        spacing: IsolatorRequestSpacing | Unset
        if isinstance(_spacing, Unset):
            spacing = UNSET
        else:
            spacing = IsolatorRequestSpacing(_spacing)

        _lines = d.pop("lines", UNSET)
        lines: list[IsolatorLine] | Unset = UNSET
        if _lines is not UNSET:
            lines = []
            for lines_item_data in _lines:
                lines_item = IsolatorLine.from_dict(lines_item_data)

                lines.append(lines_item)

        def _parse_gyro_sum(data: object) -> GyroSumRequest | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                gyro_sum_type_0 = GyroSumRequest.from_dict(data)

                return gyro_sum_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GyroSumRequest | None | Unset, data)

        gyro_sum = _parse_gyro_sum(d.pop("gyro_sum", UNSET))

        isolator_request = cls(
            natural_freq_hz=natural_freq_hz,
            damping_ratio=damping_ratio,
            mass_kg=mass_kg,
            stiffness_n_m=stiffness_n_m,
            damping_n_s_m=damping_n_s_m,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            n_points=n_points,
            spacing=spacing,
            lines=lines,
            gyro_sum=gyro_sum,
        )

        return isolator_request
