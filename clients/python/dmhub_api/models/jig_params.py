from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.jig_params_correction import JigParamsCorrection
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.jig_excitation import JigExcitation


T = TypeVar("T", bound="JigParams")


@_attrs_define
class JigParams:
    """Jig / dynamometer correction Q(ω) = S·R#(ω) (§7.2.1.1(2), App. III) from 3N excitation tests.

    Attributes:
        points_m (list[list[float]]): excitation points r_i [m]
        excitations (list[JigExcitation]):
        reference_m (list[float] | Unset):
        apply_to_recording_id (None | Unset | UUID): an operating recording whose spectrum is corrected with Q
        correction (JigParamsCorrection | Unset): matrix: S_WW = Q S_FF Qᴴ on the 6×6 cross-spectral matrix; per-axis-
            gain: |Q_ii|² on each axis's PSD (the paddle-drive case, §10.4.3.3) Default: JigParamsCorrection.MATRIX.
        rcond (float | Unset):  Default: 1e-10.
    """

    points_m: list[list[float]]
    excitations: list[JigExcitation]
    reference_m: list[float] | Unset = UNSET
    apply_to_recording_id: None | Unset | UUID = UNSET
    correction: JigParamsCorrection | Unset = JigParamsCorrection.MATRIX
    rcond: float | Unset = 1e-10

    def to_dict(self) -> dict[str, Any]:
        points_m = []
        for points_m_item_data in self.points_m:
            points_m_item = points_m_item_data

            points_m.append(points_m_item)

        excitations = []
        for excitations_item_data in self.excitations:
            excitations_item = excitations_item_data.to_dict()
            excitations.append(excitations_item)

        reference_m: list[float] | Unset = UNSET
        if not isinstance(self.reference_m, Unset):
            reference_m = self.reference_m

        apply_to_recording_id: None | str | Unset
        if isinstance(self.apply_to_recording_id, Unset):
            apply_to_recording_id = UNSET
        elif isinstance(self.apply_to_recording_id, UUID):
            apply_to_recording_id = str(self.apply_to_recording_id)
        else:
            apply_to_recording_id = self.apply_to_recording_id

        correction: str | Unset = UNSET
        if not isinstance(self.correction, Unset):
            correction = self.correction.value

        rcond = self.rcond

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "points_m": points_m,
                "excitations": excitations,
            }
        )
        if reference_m is not UNSET:
            field_dict["reference_m"] = reference_m
        if apply_to_recording_id is not UNSET:
            field_dict["apply_to_recording_id"] = apply_to_recording_id
        if correction is not UNSET:
            field_dict["correction"] = correction
        if rcond is not UNSET:
            field_dict["rcond"] = rcond

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.jig_excitation import JigExcitation

        d = dict(src_dict)
        points_m = []
        _points_m = d.pop("points_m")
        for points_m_item_data in _points_m:
            points_m_item = cast(list[float], points_m_item_data)

            points_m.append(points_m_item)

        excitations = []
        _excitations = d.pop("excitations")
        for excitations_item_data in _excitations:
            excitations_item = JigExcitation.from_dict(excitations_item_data)

            excitations.append(excitations_item)

        reference_m = cast(list[float], d.pop("reference_m", UNSET))

        def _parse_apply_to_recording_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                apply_to_recording_id_type_0 = UUID(data)

                return apply_to_recording_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        apply_to_recording_id = _parse_apply_to_recording_id(
            d.pop("apply_to_recording_id", UNSET)
        )

        _correction = d.pop("correction", UNSET)
        correction: JigParamsCorrection | Unset
        if isinstance(_correction, Unset):
            correction = UNSET
        else:
            correction = JigParamsCorrection(_correction)

        rcond = d.pop("rcond", UNSET)

        jig_params = cls(
            points_m=points_m,
            excitations=excitations,
            reference_m=reference_m,
            apply_to_recording_id=apply_to_recording_id,
            correction=correction,
            rcond=rcond,
        )

        return jig_params
