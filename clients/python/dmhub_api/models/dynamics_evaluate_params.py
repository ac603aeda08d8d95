from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast
from uuid import UUID

from attrs import define as _attrs_define

from ..models.dynamics_evaluate_params_line_quantity import (
    DynamicsEvaluateParamsLineQuantity,
)
from ..models.dynamics_evaluate_params_outputs_item import (
    DynamicsEvaluateParamsOutputsItem,
)
from ..models.dynamics_evaluate_params_spectrum_quantity import (
    DynamicsEvaluateParamsSpectrumQuantity,
)
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.dynamics_evaluate_params_representation_type_0 import (
        DynamicsEvaluateParamsRepresentationType0,
    )


T = TypeVar("T", bound="DynamicsEvaluateParams")


@_attrs_define
class DynamicsEvaluateParams:
    """``dynamics_evaluate``: a representation (any kind of §6.3 or a dynamics model) or the axes of a
    disturbance-model version evaluated to a long time series, a spectrum and / or lines, stored as an HDF5
    result (``…/dynamics/results/{id}``). For what is too large for the instant ``POST …/dynamics/evaluate``:
    up to :data:`JOB_SERIES_SAMPLES` samples (:data:`JOB_STEPPER_SAMPLES` for a stepper drive) and
    :data:`JOB_SPECTRUM_BINS` bins.

    With a version, axis k of the evaluated axes takes the phase seed ``phase_seed + k`` (as
    ``GET …/versions/{id}/time-series``); a single representation takes ``phase_seed``.

        Attributes:
            representation (DynamicsEvaluateParamsRepresentationType0 | None | Unset): a representation's to_dict() (with
                its kind)
            model_version_id (None | Unset | UUID): a disturbance-model version
            axes (list[str] | None | Unset): version: the axes to evaluate (default all)
            equipment_id (None | Unset | UUID): representation: the equipment it is for (its organisation owns the result)
            outputs (list[DynamicsEvaluateParamsOutputsItem] | Unset): what to compute
            speed_rpm (float | None | Unset): for speed-dependent models [rpm]
            fs_hz (float | None | Unset): time series: sampling [Hz]
            duration_s (float | None | Unset): time series: length [s]
            phase_seed (int | None | Unset): time series: seed of random phases
            spectrum_quantity (DynamicsEvaluateParamsSpectrumQuantity | Unset): spectrum: the quantity of each bin Default:
                DynamicsEvaluateParamsSpectrumQuantity.NARROWBAND_RMS.
            f_min_hz (float | Unset): spectrum: first bin centre [Hz] Default: 0.0.
            delta_f_hz (float | None | Unset): spectrum: bin width Δf [Hz]
            n_bins (int | Unset): spectrum: number of bins Default: 1000.
            line_quantity (DynamicsEvaluateParamsLineQuantity | Unset): lines: amplitude Default:
                DynamicsEvaluateParamsLineQuantity.LINE_0P.
            f_max_hz (float | None | Unset): lines: highest line (where needed)
    """

    representation: DynamicsEvaluateParamsRepresentationType0 | None | Unset = UNSET
    model_version_id: None | Unset | UUID = UNSET
    axes: list[str] | None | Unset = UNSET
    equipment_id: None | Unset | UUID = UNSET
    outputs: list[DynamicsEvaluateParamsOutputsItem] | Unset = UNSET
    speed_rpm: float | None | Unset = UNSET
    fs_hz: float | None | Unset = UNSET
    duration_s: float | None | Unset = UNSET
    phase_seed: int | None | Unset = UNSET
    spectrum_quantity: DynamicsEvaluateParamsSpectrumQuantity | Unset = (
        DynamicsEvaluateParamsSpectrumQuantity.NARROWBAND_RMS
    )
    f_min_hz: float | Unset = 0.0
    delta_f_hz: float | None | Unset = UNSET
    n_bins: int | Unset = 1000
    line_quantity: DynamicsEvaluateParamsLineQuantity | Unset = (
        DynamicsEvaluateParamsLineQuantity.LINE_0P
    )
    f_max_hz: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.dynamics_evaluate_params_representation_type_0 import (
            DynamicsEvaluateParamsRepresentationType0,
        )

        representation: dict[str, Any] | None | Unset
        if isinstance(self.representation, Unset):
            representation = UNSET
        elif isinstance(self.representation, DynamicsEvaluateParamsRepresentationType0):
            representation = self.representation.to_dict()
        else:
            representation = self.representation

        model_version_id: None | str | Unset
        if isinstance(self.model_version_id, Unset):
            model_version_id = UNSET
        elif isinstance(self.model_version_id, UUID):
            model_version_id = str(self.model_version_id)
        else:
            model_version_id = self.model_version_id

        axes: list[str] | None | Unset
        if isinstance(self.axes, Unset):
            axes = UNSET
        elif isinstance(self.axes, list):
            axes = self.axes

        else:
            axes = self.axes

        equipment_id: None | str | Unset
        if isinstance(self.equipment_id, Unset):
            equipment_id = UNSET
        elif isinstance(self.equipment_id, UUID):
            equipment_id = str(self.equipment_id)
        else:
            equipment_id = self.equipment_id

        outputs: list[str] | Unset = UNSET
        if not isinstance(self.outputs, Unset):
            outputs = []
            for outputs_item_data in self.outputs:
                outputs_item = outputs_item_data.value
                outputs.append(outputs_item)

        speed_rpm: float | None | Unset
        if isinstance(self.speed_rpm, Unset):
            speed_rpm = UNSET
        else:
            speed_rpm = self.speed_rpm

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

        spectrum_quantity: str | Unset = UNSET
        if not isinstance(self.spectrum_quantity, Unset):
            spectrum_quantity = self.spectrum_quantity.value

        f_min_hz = self.f_min_hz

        delta_f_hz: float | None | Unset
        if isinstance(self.delta_f_hz, Unset):
            delta_f_hz = UNSET
        else:
            delta_f_hz = self.delta_f_hz

        n_bins = self.n_bins

        line_quantity: str | Unset = UNSET
        if not isinstance(self.line_quantity, Unset):
            line_quantity = self.line_quantity.value

        f_max_hz: float | None | Unset
        if isinstance(self.f_max_hz, Unset):
            f_max_hz = UNSET
        else:
            f_max_hz = self.f_max_hz

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if representation is not UNSET:
            field_dict["representation"] = representation
        if model_version_id is not UNSET:
            field_dict["model_version_id"] = model_version_id
        if axes is not UNSET:
            field_dict["axes"] = axes
        if equipment_id is not UNSET:
            field_dict["equipment_id"] = equipment_id
        if outputs is not UNSET:
            field_dict["outputs"] = outputs
        if speed_rpm is not UNSET:
            field_dict["speed_rpm"] = speed_rpm
        if fs_hz is not UNSET:
            field_dict["fs_hz"] = fs_hz
        if duration_s is not UNSET:
            field_dict["duration_s"] = duration_s
        if phase_seed is not UNSET:
            field_dict["phase_seed"] = phase_seed
        if spectrum_quantity is not UNSET:
            field_dict["spectrum_quantity"] = spectrum_quantity
        if f_min_hz is not UNSET:
            field_dict["f_min_hz"] = f_min_hz
        if delta_f_hz is not UNSET:
            field_dict["delta_f_hz"] = delta_f_hz
        if n_bins is not UNSET:
            field_dict["n_bins"] = n_bins
        if line_quantity is not UNSET:
            field_dict["line_quantity"] = line_quantity
        if f_max_hz is not UNSET:
            field_dict["f_max_hz"] = f_max_hz

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.dynamics_evaluate_params_representation_type_0 import (
            DynamicsEvaluateParamsRepresentationType0,
        )

        d = dict(src_dict)

        def _parse_representation(
            data: object,
        ) -> DynamicsEvaluateParamsRepresentationType0 | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                representation_type_0 = (
                    DynamicsEvaluateParamsRepresentationType0.from_dict(data)
                )

                return representation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(DynamicsEvaluateParamsRepresentationType0 | None | Unset, data)

        representation = _parse_representation(d.pop("representation", UNSET))

        def _parse_model_version_id(data: object) -> None | Unset | UUID:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                model_version_id_type_0 = UUID(data)

                return model_version_id_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | UUID, data)

        model_version_id = _parse_model_version_id(d.pop("model_version_id", UNSET))

        def _parse_axes(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                axes_type_0 = cast(list[str], data)

                return axes_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        axes = _parse_axes(d.pop("axes", UNSET))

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

        _outputs = d.pop("outputs", UNSET)
        outputs: list[DynamicsEvaluateParamsOutputsItem] | Unset = UNSET
        if _outputs is not UNSET:
            outputs = []
            for outputs_item_data in _outputs:
                outputs_item = DynamicsEvaluateParamsOutputsItem(outputs_item_data)

                outputs.append(outputs_item)

        def _parse_speed_rpm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        speed_rpm = _parse_speed_rpm(d.pop("speed_rpm", UNSET))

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

        _spectrum_quantity = d.pop("spectrum_quantity", UNSET)
        spectrum_quantity: DynamicsEvaluateParamsSpectrumQuantity | Unset
        if isinstance(_spectrum_quantity, Unset):
            spectrum_quantity = UNSET
        else:
            spectrum_quantity = DynamicsEvaluateParamsSpectrumQuantity(
                _spectrum_quantity
            )

        f_min_hz = d.pop("f_min_hz", UNSET)

        def _parse_delta_f_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        delta_f_hz = _parse_delta_f_hz(d.pop("delta_f_hz", UNSET))

        n_bins = d.pop("n_bins", UNSET)

        _line_quantity = d.pop("line_quantity", UNSET)
        line_quantity: DynamicsEvaluateParamsLineQuantity | Unset
        if isinstance(_line_quantity, Unset):
            line_quantity = UNSET
        else:
            line_quantity = DynamicsEvaluateParamsLineQuantity(_line_quantity)

        def _parse_f_max_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        f_max_hz = _parse_f_max_hz(d.pop("f_max_hz", UNSET))

        dynamics_evaluate_params = cls(
            representation=representation,
            model_version_id=model_version_id,
            axes=axes,
            equipment_id=equipment_id,
            outputs=outputs,
            speed_rpm=speed_rpm,
            fs_hz=fs_hz,
            duration_s=duration_s,
            phase_seed=phase_seed,
            spectrum_quantity=spectrum_quantity,
            f_min_hz=f_min_hz,
            delta_f_hz=delta_f_hz,
            n_bins=n_bins,
            line_quantity=line_quantity,
            f_max_hz=f_max_hz,
        )

        return dynamics_evaluate_params
