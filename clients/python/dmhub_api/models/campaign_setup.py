from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.kistler_geometry import KistlerGeometry
    from ..models.mass_properties import MassProperties
    from ..models.sensitivity import Sensitivity


T = TypeVar("T", bound="CampaignSetup")


@_attrs_define
class CampaignSetup:
    """
    Attributes:
        dynamometer_type (str | Unset): e.g. Kistler 9253B Default: ''.
        sensor_count (int | None | Unset):
        sensor_positions_m (list[list[float]] | None | Unset): sensor positions r_i [m] from the interface reference
            point
        geometry (KistlerGeometry | None | Unset):
        sensitivities (list[Sensitivity] | Unset):
        amplifier_gain_mv_per_pc (float | None | Unset):
        lowpass_hz (float | None | Unset):
        mounting (str | Unset): e.g. SAH / SAV on the air table Default: ''.
        jig (str | Unset):  Default: ''.
        table_mass_properties (MassProperties | None | Unset): spring-suspended table (§7.2.2.1): the table's mass,
            centre of mass and inertia, with the centre of mass from the interface reference point at which the
            accelerations are measured (ᵀM_S of eq. 7.2.2.1-2)
    """

    dynamometer_type: str | Unset = ""
    sensor_count: int | None | Unset = UNSET
    sensor_positions_m: list[list[float]] | None | Unset = UNSET
    geometry: KistlerGeometry | None | Unset = UNSET
    sensitivities: list[Sensitivity] | Unset = UNSET
    amplifier_gain_mv_per_pc: float | None | Unset = UNSET
    lowpass_hz: float | None | Unset = UNSET
    mounting: str | Unset = ""
    jig: str | Unset = ""
    table_mass_properties: MassProperties | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.kistler_geometry import KistlerGeometry
        from ..models.mass_properties import MassProperties

        dynamometer_type = self.dynamometer_type

        sensor_count: int | None | Unset
        if isinstance(self.sensor_count, Unset):
            sensor_count = UNSET
        else:
            sensor_count = self.sensor_count

        sensor_positions_m: list[list[float]] | None | Unset
        if isinstance(self.sensor_positions_m, Unset):
            sensor_positions_m = UNSET
        elif isinstance(self.sensor_positions_m, list):
            sensor_positions_m = []
            for sensor_positions_m_type_0_item_data in self.sensor_positions_m:
                sensor_positions_m_type_0_item = sensor_positions_m_type_0_item_data

                sensor_positions_m.append(sensor_positions_m_type_0_item)

        else:
            sensor_positions_m = self.sensor_positions_m

        geometry: dict[str, Any] | None | Unset
        if isinstance(self.geometry, Unset):
            geometry = UNSET
        elif isinstance(self.geometry, KistlerGeometry):
            geometry = self.geometry.to_dict()
        else:
            geometry = self.geometry

        sensitivities: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.sensitivities, Unset):
            sensitivities = []
            for sensitivities_item_data in self.sensitivities:
                sensitivities_item = sensitivities_item_data.to_dict()
                sensitivities.append(sensitivities_item)

        amplifier_gain_mv_per_pc: float | None | Unset
        if isinstance(self.amplifier_gain_mv_per_pc, Unset):
            amplifier_gain_mv_per_pc = UNSET
        else:
            amplifier_gain_mv_per_pc = self.amplifier_gain_mv_per_pc

        lowpass_hz: float | None | Unset
        if isinstance(self.lowpass_hz, Unset):
            lowpass_hz = UNSET
        else:
            lowpass_hz = self.lowpass_hz

        mounting = self.mounting

        jig = self.jig

        table_mass_properties: dict[str, Any] | None | Unset
        if isinstance(self.table_mass_properties, Unset):
            table_mass_properties = UNSET
        elif isinstance(self.table_mass_properties, MassProperties):
            table_mass_properties = self.table_mass_properties.to_dict()
        else:
            table_mass_properties = self.table_mass_properties

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if dynamometer_type is not UNSET:
            field_dict["dynamometer_type"] = dynamometer_type
        if sensor_count is not UNSET:
            field_dict["sensor_count"] = sensor_count
        if sensor_positions_m is not UNSET:
            field_dict["sensor_positions_m"] = sensor_positions_m
        if geometry is not UNSET:
            field_dict["geometry"] = geometry
        if sensitivities is not UNSET:
            field_dict["sensitivities"] = sensitivities
        if amplifier_gain_mv_per_pc is not UNSET:
            field_dict["amplifier_gain_mv_per_pc"] = amplifier_gain_mv_per_pc
        if lowpass_hz is not UNSET:
            field_dict["lowpass_hz"] = lowpass_hz
        if mounting is not UNSET:
            field_dict["mounting"] = mounting
        if jig is not UNSET:
            field_dict["jig"] = jig
        if table_mass_properties is not UNSET:
            field_dict["table_mass_properties"] = table_mass_properties

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.kistler_geometry import KistlerGeometry
        from ..models.mass_properties import MassProperties
        from ..models.sensitivity import Sensitivity

        d = dict(src_dict)
        dynamometer_type = d.pop("dynamometer_type", UNSET)

        def _parse_sensor_count(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        sensor_count = _parse_sensor_count(d.pop("sensor_count", UNSET))

        def _parse_sensor_positions_m(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                sensor_positions_m_type_0 = []
                _sensor_positions_m_type_0 = data
                for sensor_positions_m_type_0_item_data in _sensor_positions_m_type_0:
                    sensor_positions_m_type_0_item = cast(
                        list[float], sensor_positions_m_type_0_item_data
                    )

                    sensor_positions_m_type_0.append(sensor_positions_m_type_0_item)

                return sensor_positions_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        sensor_positions_m = _parse_sensor_positions_m(
            d.pop("sensor_positions_m", UNSET)
        )

        def _parse_geometry(data: object) -> KistlerGeometry | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                geometry_type_0 = KistlerGeometry.from_dict(data)

                return geometry_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(KistlerGeometry | None | Unset, data)

        geometry = _parse_geometry(d.pop("geometry", UNSET))

        _sensitivities = d.pop("sensitivities", UNSET)
        sensitivities: list[Sensitivity] | Unset = UNSET
        if _sensitivities is not UNSET:
            sensitivities = []
            for sensitivities_item_data in _sensitivities:
                sensitivities_item = Sensitivity.from_dict(sensitivities_item_data)

                sensitivities.append(sensitivities_item)

        def _parse_amplifier_gain_mv_per_pc(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        amplifier_gain_mv_per_pc = _parse_amplifier_gain_mv_per_pc(
            d.pop("amplifier_gain_mv_per_pc", UNSET)
        )

        def _parse_lowpass_hz(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        lowpass_hz = _parse_lowpass_hz(d.pop("lowpass_hz", UNSET))

        mounting = d.pop("mounting", UNSET)

        jig = d.pop("jig", UNSET)

        def _parse_table_mass_properties(data: object) -> MassProperties | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                table_mass_properties_type_0 = MassProperties.from_dict(data)

                return table_mass_properties_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MassProperties | None | Unset, data)

        table_mass_properties = _parse_table_mass_properties(
            d.pop("table_mass_properties", UNSET)
        )

        campaign_setup = cls(
            dynamometer_type=dynamometer_type,
            sensor_count=sensor_count,
            sensor_positions_m=sensor_positions_m,
            geometry=geometry,
            sensitivities=sensitivities,
            amplifier_gain_mv_per_pc=amplifier_gain_mv_per_pc,
            lowpass_hz=lowpass_hz,
            mounting=mounting,
            jig=jig,
            table_mass_properties=table_mass_properties,
        )

        return campaign_setup
