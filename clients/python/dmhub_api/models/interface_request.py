from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.interface_request_method import InterfaceRequestMethod
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.air_bearing_axis import AirBearingAxis
    from ..models.channel_sensitivity import ChannelSensitivity
    from ..models.kistler_geometry import KistlerGeometry
    from ..models.mass_properties import MassProperties


T = TypeVar("T", bound="InterfaceRequest")


@_attrs_define
class InterfaceRequest:
    """How to combine the sensor channels of a recording into the interface's components.

    Attributes:
        method (InterfaceRequestMethod): kistler: four 3-axis sensors, eq. 7.2.1.1-1; sensors: N 3-axis sensors at
            stated positions (F = Σf_i, T = Σ r_i × f_i); plane_shift: a dynamometer's sensor-plane output moved to the
            interface, eq. 7.2.1.1-3; spring_table: six interface accelerations, ᴰW = (ᵀM_S + ᴰM_S)·A, eq. 7.2.2.1-2;
            air_bearing: displacements per axis, ᴰW = −ω²(ᴰM + ᴬM)X + jωC·X + K·X, eq. 7.2.2.2-3 (whole record, at most
            4194304 samples per channel; only the requested axes are output)
        sensor_channels (list[list[str]] | None | Unset): per sensor the channel names of its x, y, z forces (kistler,
            sensors)
        plane_channels (list[str] | None | Unset): channels Fxp, Fyp, Fzp [N] (quantity force), Txp, Typ, Tzp [N m]
            (quantity torque) (plane_shift)
        geometry (KistlerGeometry | None | Unset): a, b, h, d; default: the campaign's
        positions_m (list[list[float]] | None | Unset): sensor positions; default: the campaign's
        reference_m (list[float] | Unset): torque reference point [m]
        sensitivities (list[ChannelSensitivity] | Unset): volts → newtons for sensor channels recorded as voltages
            (kistler, sensors; refused with the other methods); a voltage channel not listed takes the campaign set-up's
            sensitivity of its sensor and axis
        acceleration_channels (list[str] | None | Unset): spring_table: channels A_x, A_y, A_z [m/s²], α_x, α_y, α_z
            [rad/s²] of the table interface (quantity acceleration)
        table_mass_properties (MassProperties | None | Unset): spring_table: the table's mass, centre of mass and
            inertia about the interface reference point's axes (ᵀM_S); default: the campaign set-up's table_mass_properties
        source_mass_properties (MassProperties | None | Unset): spring_table, air_bearing: the device's mass properties
            (ᴰM_S); default: the equipment's mass_properties
        air_bearing_axes (list[AirBearingAxis] | None | Unset): air_bearing: the measured axes (1-D table: one; 2-D
            table: e.g. x, y, rz)
    """

    method: InterfaceRequestMethod
    sensor_channels: list[list[str]] | None | Unset = UNSET
    plane_channels: list[str] | None | Unset = UNSET
    geometry: KistlerGeometry | None | Unset = UNSET
    positions_m: list[list[float]] | None | Unset = UNSET
    reference_m: list[float] | Unset = UNSET
    sensitivities: list[ChannelSensitivity] | Unset = UNSET
    acceleration_channels: list[str] | None | Unset = UNSET
    table_mass_properties: MassProperties | None | Unset = UNSET
    source_mass_properties: MassProperties | None | Unset = UNSET
    air_bearing_axes: list[AirBearingAxis] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.kistler_geometry import KistlerGeometry
        from ..models.mass_properties import MassProperties

        method = self.method.value

        sensor_channels: list[list[str]] | None | Unset
        if isinstance(self.sensor_channels, Unset):
            sensor_channels = UNSET
        elif isinstance(self.sensor_channels, list):
            sensor_channels = []
            for sensor_channels_type_0_item_data in self.sensor_channels:
                sensor_channels_type_0_item = sensor_channels_type_0_item_data

                sensor_channels.append(sensor_channels_type_0_item)

        else:
            sensor_channels = self.sensor_channels

        plane_channels: list[str] | None | Unset
        if isinstance(self.plane_channels, Unset):
            plane_channels = UNSET
        elif isinstance(self.plane_channels, list):
            plane_channels = self.plane_channels

        else:
            plane_channels = self.plane_channels

        geometry: dict[str, Any] | None | Unset
        if isinstance(self.geometry, Unset):
            geometry = UNSET
        elif isinstance(self.geometry, KistlerGeometry):
            geometry = self.geometry.to_dict()
        else:
            geometry = self.geometry

        positions_m: list[list[float]] | None | Unset
        if isinstance(self.positions_m, Unset):
            positions_m = UNSET
        elif isinstance(self.positions_m, list):
            positions_m = []
            for positions_m_type_0_item_data in self.positions_m:
                positions_m_type_0_item = positions_m_type_0_item_data

                positions_m.append(positions_m_type_0_item)

        else:
            positions_m = self.positions_m

        reference_m: list[float] | Unset = UNSET
        if not isinstance(self.reference_m, Unset):
            reference_m = self.reference_m

        sensitivities: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.sensitivities, Unset):
            sensitivities = []
            for sensitivities_item_data in self.sensitivities:
                sensitivities_item = sensitivities_item_data.to_dict()
                sensitivities.append(sensitivities_item)

        acceleration_channels: list[str] | None | Unset
        if isinstance(self.acceleration_channels, Unset):
            acceleration_channels = UNSET
        elif isinstance(self.acceleration_channels, list):
            acceleration_channels = self.acceleration_channels

        else:
            acceleration_channels = self.acceleration_channels

        table_mass_properties: dict[str, Any] | None | Unset
        if isinstance(self.table_mass_properties, Unset):
            table_mass_properties = UNSET
        elif isinstance(self.table_mass_properties, MassProperties):
            table_mass_properties = self.table_mass_properties.to_dict()
        else:
            table_mass_properties = self.table_mass_properties

        source_mass_properties: dict[str, Any] | None | Unset
        if isinstance(self.source_mass_properties, Unset):
            source_mass_properties = UNSET
        elif isinstance(self.source_mass_properties, MassProperties):
            source_mass_properties = self.source_mass_properties.to_dict()
        else:
            source_mass_properties = self.source_mass_properties

        air_bearing_axes: list[dict[str, Any]] | None | Unset
        if isinstance(self.air_bearing_axes, Unset):
            air_bearing_axes = UNSET
        elif isinstance(self.air_bearing_axes, list):
            air_bearing_axes = []
            for air_bearing_axes_type_0_item_data in self.air_bearing_axes:
                air_bearing_axes_type_0_item = (
                    air_bearing_axes_type_0_item_data.to_dict()
                )
                air_bearing_axes.append(air_bearing_axes_type_0_item)

        else:
            air_bearing_axes = self.air_bearing_axes

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "method": method,
            }
        )
        if sensor_channels is not UNSET:
            field_dict["sensor_channels"] = sensor_channels
        if plane_channels is not UNSET:
            field_dict["plane_channels"] = plane_channels
        if geometry is not UNSET:
            field_dict["geometry"] = geometry
        if positions_m is not UNSET:
            field_dict["positions_m"] = positions_m
        if reference_m is not UNSET:
            field_dict["reference_m"] = reference_m
        if sensitivities is not UNSET:
            field_dict["sensitivities"] = sensitivities
        if acceleration_channels is not UNSET:
            field_dict["acceleration_channels"] = acceleration_channels
        if table_mass_properties is not UNSET:
            field_dict["table_mass_properties"] = table_mass_properties
        if source_mass_properties is not UNSET:
            field_dict["source_mass_properties"] = source_mass_properties
        if air_bearing_axes is not UNSET:
            field_dict["air_bearing_axes"] = air_bearing_axes

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.air_bearing_axis import AirBearingAxis
        from ..models.channel_sensitivity import ChannelSensitivity
        from ..models.kistler_geometry import KistlerGeometry
        from ..models.mass_properties import MassProperties

        d = dict(src_dict)
        method = InterfaceRequestMethod(d.pop("method"))

        def _parse_sensor_channels(data: object) -> list[list[str]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                sensor_channels_type_0 = []
                _sensor_channels_type_0 = data
                for sensor_channels_type_0_item_data in _sensor_channels_type_0:
                    sensor_channels_type_0_item = cast(
                        list[str], sensor_channels_type_0_item_data
                    )

                    sensor_channels_type_0.append(sensor_channels_type_0_item)

                return sensor_channels_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[str]] | None | Unset, data)

        sensor_channels = _parse_sensor_channels(d.pop("sensor_channels", UNSET))

        def _parse_plane_channels(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                plane_channels_type_0 = cast(list[str], data)

                return plane_channels_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        plane_channels = _parse_plane_channels(d.pop("plane_channels", UNSET))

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

        def _parse_positions_m(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                positions_m_type_0 = []
                _positions_m_type_0 = data
                for positions_m_type_0_item_data in _positions_m_type_0:
                    positions_m_type_0_item = cast(
                        list[float], positions_m_type_0_item_data
                    )

                    positions_m_type_0.append(positions_m_type_0_item)

                return positions_m_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        positions_m = _parse_positions_m(d.pop("positions_m", UNSET))

        reference_m = cast(list[float], d.pop("reference_m", UNSET))

        _sensitivities = d.pop("sensitivities", UNSET)
        sensitivities: list[ChannelSensitivity] | Unset = UNSET
        if _sensitivities is not UNSET:
            sensitivities = []
            for sensitivities_item_data in _sensitivities:
                sensitivities_item = ChannelSensitivity.from_dict(
                    sensitivities_item_data
                )

                sensitivities.append(sensitivities_item)

        def _parse_acceleration_channels(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                acceleration_channels_type_0 = cast(list[str], data)

                return acceleration_channels_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        acceleration_channels = _parse_acceleration_channels(
            d.pop("acceleration_channels", UNSET)
        )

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

        def _parse_source_mass_properties(
            data: object,
        ) -> MassProperties | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                source_mass_properties_type_0 = MassProperties.from_dict(data)

                return source_mass_properties_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MassProperties | None | Unset, data)

        source_mass_properties = _parse_source_mass_properties(
            d.pop("source_mass_properties", UNSET)
        )

        def _parse_air_bearing_axes(
            data: object,
        ) -> list[AirBearingAxis] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                air_bearing_axes_type_0 = []
                _air_bearing_axes_type_0 = data
                for air_bearing_axes_type_0_item_data in _air_bearing_axes_type_0:
                    air_bearing_axes_type_0_item = AirBearingAxis.from_dict(
                        air_bearing_axes_type_0_item_data
                    )

                    air_bearing_axes_type_0.append(air_bearing_axes_type_0_item)

                return air_bearing_axes_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[AirBearingAxis] | None | Unset, data)

        air_bearing_axes = _parse_air_bearing_axes(d.pop("air_bearing_axes", UNSET))

        interface_request = cls(
            method=method,
            sensor_channels=sensor_channels,
            plane_channels=plane_channels,
            geometry=geometry,
            positions_m=positions_m,
            reference_m=reference_m,
            sensitivities=sensitivities,
            acceleration_channels=acceleration_channels,
            table_mass_properties=table_mass_properties,
            source_mass_properties=source_mass_properties,
            air_bearing_axes=air_bearing_axes,
        )

        return interface_request
