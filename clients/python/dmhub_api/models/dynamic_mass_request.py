from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.dynamic_mass_request_dof_type_0_item import DynamicMassRequestDofType0Item
from ..models.dynamic_mass_request_role import DynamicMassRequestRole
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.mode_body import ModeBody


T = TypeVar("T", bound="DynamicMassRequest")


@_attrs_define
class DynamicMassRequest:
    """The dynamic mass M(ω) = M_S + Σ_i ω²·H_i(ω)·M_ei of eq. II.1-35 from modal data, on a frequency grid.

    Give the static mass M_S (eq. II.1-38, M(0)) or the residual mass M_R = M_S − Σ M_ei (the mass rigidly on
    the interface, M(∞)). ``?format=h5`` answers an HDF5 file holding ``freq_hz`` and
    ``<role>_dynamic_mass`` as ``POST …/dynamics/coupled-response/hdf5`` reads them.

        Attributes:
            freq_hz (list[float]): frequencies [Hz]
            static_mass (list[list[float]] | None | Unset): M_S (n × n) [kg, kg m, kg m²]
            residual_mass (list[list[float]] | None | Unset): M_R = M_S − Σ M_ei (n × n)
            modes (list[ModeBody] | Unset): the modes
            dof (list[DynamicMassRequestDofType0Item] | None | Unset): kind of each interface DOF, for the units (default: x
                y z translations and rotations for n = 6, translations otherwise)
            role (DynamicMassRequestRole | Unset): HDF5: store it as source_dynamic_mass (ᴰM) or structure_dynamic_mass (ˢM)
                Default: DynamicMassRequestRole.SOURCE.
    """

    freq_hz: list[float]
    static_mass: list[list[float]] | None | Unset = UNSET
    residual_mass: list[list[float]] | None | Unset = UNSET
    modes: list[ModeBody] | Unset = UNSET
    dof: list[DynamicMassRequestDofType0Item] | None | Unset = UNSET
    role: DynamicMassRequestRole | Unset = DynamicMassRequestRole.SOURCE

    def to_dict(self) -> dict[str, Any]:
        freq_hz = self.freq_hz

        static_mass: list[list[float]] | None | Unset
        if isinstance(self.static_mass, Unset):
            static_mass = UNSET
        elif isinstance(self.static_mass, list):
            static_mass = []
            for static_mass_type_0_item_data in self.static_mass:
                static_mass_type_0_item = static_mass_type_0_item_data

                static_mass.append(static_mass_type_0_item)

        else:
            static_mass = self.static_mass

        residual_mass: list[list[float]] | None | Unset
        if isinstance(self.residual_mass, Unset):
            residual_mass = UNSET
        elif isinstance(self.residual_mass, list):
            residual_mass = []
            for residual_mass_type_0_item_data in self.residual_mass:
                residual_mass_type_0_item = residual_mass_type_0_item_data

                residual_mass.append(residual_mass_type_0_item)

        else:
            residual_mass = self.residual_mass

        modes: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.modes, Unset):
            modes = []
            for modes_item_data in self.modes:
                modes_item = modes_item_data.to_dict()
                modes.append(modes_item)

        dof: list[str] | None | Unset
        if isinstance(self.dof, Unset):
            dof = UNSET
        elif isinstance(self.dof, list):
            dof = []
            for dof_type_0_item_data in self.dof:
                dof_type_0_item = dof_type_0_item_data.value
                dof.append(dof_type_0_item)

        else:
            dof = self.dof

        role: str | Unset = UNSET
        if not isinstance(self.role, Unset):
            role = self.role.value

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "freq_hz": freq_hz,
            }
        )
        if static_mass is not UNSET:
            field_dict["static_mass"] = static_mass
        if residual_mass is not UNSET:
            field_dict["residual_mass"] = residual_mass
        if modes is not UNSET:
            field_dict["modes"] = modes
        if dof is not UNSET:
            field_dict["dof"] = dof
        if role is not UNSET:
            field_dict["role"] = role

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.mode_body import ModeBody

        d = dict(src_dict)
        freq_hz = cast(list[float], d.pop("freq_hz"))

        def _parse_static_mass(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                static_mass_type_0 = []
                _static_mass_type_0 = data
                for static_mass_type_0_item_data in _static_mass_type_0:
                    static_mass_type_0_item = cast(
                        list[float], static_mass_type_0_item_data
                    )

                    static_mass_type_0.append(static_mass_type_0_item)

                return static_mass_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        static_mass = _parse_static_mass(d.pop("static_mass", UNSET))

        def _parse_residual_mass(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                residual_mass_type_0 = []
                _residual_mass_type_0 = data
                for residual_mass_type_0_item_data in _residual_mass_type_0:
                    residual_mass_type_0_item = cast(
                        list[float], residual_mass_type_0_item_data
                    )

                    residual_mass_type_0.append(residual_mass_type_0_item)

                return residual_mass_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        residual_mass = _parse_residual_mass(d.pop("residual_mass", UNSET))

        _modes = d.pop("modes", UNSET)
        modes: list[ModeBody] | Unset = UNSET
        if _modes is not UNSET:
            modes = []
            for modes_item_data in _modes:
                modes_item = ModeBody.from_dict(modes_item_data)

                modes.append(modes_item)

        def _parse_dof(
            data: object,
        ) -> list[DynamicMassRequestDofType0Item] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                dof_type_0 = []
                _dof_type_0 = data
                for dof_type_0_item_data in _dof_type_0:
                    dof_type_0_item = DynamicMassRequestDofType0Item(
                        dof_type_0_item_data
                    )

                    dof_type_0.append(dof_type_0_item)

                return dof_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[DynamicMassRequestDofType0Item] | None | Unset, data)

        dof = _parse_dof(d.pop("dof", UNSET))

        _role = d.pop("role", UNSET)
        role: DynamicMassRequestRole | Unset
        if isinstance(_role, Unset):
            role = UNSET
        else:
            role = DynamicMassRequestRole(_role)

        dynamic_mass_request = cls(
            freq_hz=freq_hz,
            static_mass=static_mass,
            residual_mass=residual_mass,
            modes=modes,
            dof=dof,
            role=role,
        )

        return dynamic_mass_request
