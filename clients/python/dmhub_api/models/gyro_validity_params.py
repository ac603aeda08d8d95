from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.gyro_validity_params_case_angles import GyroValidityParamsCaseAngles
from ..models.gyro_validity_params_method import GyroValidityParamsMethod
from ..models.gyro_validity_params_reference import GyroValidityParamsReference
from ..models.gyro_validity_params_start import GyroValidityParamsStart
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.etg_parameters_body import EtgParametersBody


T = TypeVar("T", bound="GyroValidityParams")


@_attrs_define
class GyroValidityParams:
    """``gyro_validity``: E_s of Craig's linear solution (TM-568 eq. 3.5) over case-vibration amplitude φ₀
    × frequency f for each axis angle β, against the memo's nonlinear model or the rigorous Lagrangian one.
    One point is one ``solve_ivp`` simulation of ``duration_s`` (about a second for the memo's 2 s).

        Attributes:
            amplitudes_deg (list[float]): case-vibration amplitudes φ₀ [deg]
            frequencies_hz (list[float]): case-vibration frequencies f [Hz]
            equipment_id (None | Unset | UUID): the IRU the map is for (its organisation owns the result)
            reference (GyroValidityParamsReference | Unset): the nonlinear model Default: GyroValidityParamsReference.MEMO.
            start (GyroValidityParamsStart | Unset): rotor inertially fixed, or at rest relative to the case Default:
                GyroValidityParamsStart.INERTIALLY_FIXED.
            parameters (EtgParametersBody | None | Unset): default: TM-568 table 1
            axis_angles_deg (list[float] | Unset): β [deg]
            phase_deg (float | Unset): initial phase of the case vibration [deg] Default: 0.0.
            spin_rpm (float | None | Unset): spin speed [rpm] (default: tuning speed)
            duration_s (float | Unset): simulated time T (eq. 3.4) [s] Default: 2.0.
            sample_interval_s (float | Unset): sampling of E_crms [s] Default: 0.001.
            case_angles (GyroValidityParamsCaseAngles | Unset): gimbal-to-case angle conversion Default:
                GyroValidityParamsCaseAngles.EQ_2_23.
            method (GyroValidityParamsMethod | Unset):  Default: GyroValidityParamsMethod.DOP853.
            rtol (float | Unset): solve_ivp relative tolerance Default: 1e-10.
            limit_percent (float | Unset): validity limit on E_s [%] (the memo: 1 %) Default: 1.0.
    """

    amplitudes_deg: list[float]
    frequencies_hz: list[float]
    equipment_id: None | Unset | UUID = UNSET
    reference: GyroValidityParamsReference | Unset = GyroValidityParamsReference.MEMO
    start: GyroValidityParamsStart | Unset = GyroValidityParamsStart.INERTIALLY_FIXED
    parameters: EtgParametersBody | None | Unset = UNSET
    axis_angles_deg: list[float] | Unset = UNSET
    phase_deg: float | Unset = 0.0
    spin_rpm: float | None | Unset = UNSET
    duration_s: float | Unset = 2.0
    sample_interval_s: float | Unset = 0.001
    case_angles: GyroValidityParamsCaseAngles | Unset = (
        GyroValidityParamsCaseAngles.EQ_2_23
    )
    method: GyroValidityParamsMethod | Unset = GyroValidityParamsMethod.DOP853
    rtol: float | Unset = 1e-10
    limit_percent: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        from ..models.etg_parameters_body import EtgParametersBody

        amplitudes_deg = self.amplitudes_deg

        frequencies_hz = self.frequencies_hz

        equipment_id: None | str | Unset
        if isinstance(self.equipment_id, Unset):
            equipment_id = UNSET
        elif isinstance(self.equipment_id, UUID):
            equipment_id = str(self.equipment_id)
        else:
            equipment_id = self.equipment_id

        reference: str | Unset = UNSET
        if not isinstance(self.reference, Unset):
            reference = self.reference.value

        start: str | Unset = UNSET
        if not isinstance(self.start, Unset):
            start = self.start.value

        parameters: dict[str, Any] | None | Unset
        if isinstance(self.parameters, Unset):
            parameters = UNSET
        elif isinstance(self.parameters, EtgParametersBody):
            parameters = self.parameters.to_dict()
        else:
            parameters = self.parameters

        axis_angles_deg: list[float] | Unset = UNSET
        if not isinstance(self.axis_angles_deg, Unset):
            axis_angles_deg = self.axis_angles_deg

        phase_deg = self.phase_deg

        spin_rpm: float | None | Unset
        if isinstance(self.spin_rpm, Unset):
            spin_rpm = UNSET
        else:
            spin_rpm = self.spin_rpm

        duration_s = self.duration_s

        sample_interval_s = self.sample_interval_s

        case_angles: str | Unset = UNSET
        if not isinstance(self.case_angles, Unset):
            case_angles = self.case_angles.value

        method: str | Unset = UNSET
        if not isinstance(self.method, Unset):
            method = self.method.value

        rtol = self.rtol

        limit_percent = self.limit_percent

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "amplitudes_deg": amplitudes_deg,
                "frequencies_hz": frequencies_hz,
            }
        )
        if equipment_id is not UNSET:
            field_dict["equipment_id"] = equipment_id
        if reference is not UNSET:
            field_dict["reference"] = reference
        if start is not UNSET:
            field_dict["start"] = start
        if parameters is not UNSET:
            field_dict["parameters"] = parameters
        if axis_angles_deg is not UNSET:
            field_dict["axis_angles_deg"] = axis_angles_deg
        if phase_deg is not UNSET:
            field_dict["phase_deg"] = phase_deg
        if spin_rpm is not UNSET:
            field_dict["spin_rpm"] = spin_rpm
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if sample_interval_s is not UNSET:
            field_dict["sample_interval_s"] = sample_interval_s
        if case_angles is not UNSET:
            field_dict["case_angles"] = case_angles
        if method is not UNSET:
            field_dict["method"] = method
        if rtol is not UNSET:
            field_dict["rtol"] = rtol
        if limit_percent is not UNSET:
            field_dict["limit_percent"] = limit_percent

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.etg_parameters_body import EtgParametersBody

        d = dict(src_dict)
        amplitudes_deg = cast(list[float], d.pop("amplitudes_deg"))

        frequencies_hz = cast(list[float], d.pop("frequencies_hz"))

        def _parse_equipment_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                equipment_id_type_0 = UUID(data)

                return equipment_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        equipment_id = _parse_equipment_id(d.pop("equipment_id", UNSET))

        _reference = d.pop("reference", UNSET)
        reference: GyroValidityParamsReference | Unset
        if isinstance(_reference, Unset):
            reference = UNSET
        else:
            reference = GyroValidityParamsReference(_reference)

        _start = d.pop("start", UNSET)
        start: GyroValidityParamsStart | Unset
        if isinstance(_start, Unset):
            start = UNSET
        else:
            start = GyroValidityParamsStart(_start)

        def _parse_parameters(data: object) -> EtgParametersBody | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                parameters_type_0 = EtgParametersBody.from_dict(data)

                return parameters_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(EtgParametersBody | None | Unset, data)

        parameters = _parse_parameters(d.pop("parameters", UNSET))

        axis_angles_deg = cast(list[float], d.pop("axis_angles_deg", UNSET))

        phase_deg = d.pop("phase_deg", UNSET)

        def _parse_spin_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        spin_rpm = _parse_spin_rpm(d.pop("spin_rpm", UNSET))

        duration_s = d.pop("duration_s", UNSET)

        sample_interval_s = d.pop("sample_interval_s", UNSET)

        _case_angles = d.pop("case_angles", UNSET)
        case_angles: GyroValidityParamsCaseAngles | Unset
        if isinstance(_case_angles, Unset):
            case_angles = UNSET
        else:
            case_angles = GyroValidityParamsCaseAngles(_case_angles)

        _method = d.pop("method", UNSET)
        method: GyroValidityParamsMethod | Unset
        if isinstance(_method, Unset):
            method = UNSET
        else:
            method = GyroValidityParamsMethod(_method)

        rtol = d.pop("rtol", UNSET)

        limit_percent = d.pop("limit_percent", UNSET)

        gyro_validity_params = cls(
            amplitudes_deg=amplitudes_deg,
            frequencies_hz=frequencies_hz,
            equipment_id=equipment_id,
            reference=reference,
            start=start,
            parameters=parameters,
            axis_angles_deg=axis_angles_deg,
            phase_deg=phase_deg,
            spin_rpm=spin_rpm,
            duration_s=duration_s,
            sample_interval_s=sample_interval_s,
            case_angles=case_angles,
            method=method,
            rtol=rtol,
            limit_percent=limit_percent,
        )

        return gyro_validity_params
