"""Unit conversions of rotation speed and frequency, defined once.

SI inside (architecture convention 3): speeds are computed in rad/s, frequencies in Hz. People give wheel
speeds in rpm; the edges (API, figures, documents) convert with these. Ω [rad/s] = 2π/60 · n [rpm];
f [Hz] = Ω / 2π = n / 60.

Each conversion is one multiplication by the constant, so an array or a float converts to the same
double as ``value * CONSTANT`` written at the call site.
"""

from __future__ import annotations

import math
from typing import Final, TypeVar

import numpy as np
from numpy.typing import NDArray

#: rad/s per rpm, 2π / 60.
RAD_S_PER_RPM: Final[float] = 2.0 * math.pi / 60.0
#: rpm per rad/s, 60 / (2π).
RPM_PER_RAD_S: Final[float] = 60.0 / (2.0 * math.pi)
#: rad/s per Hz, 2π.
RAD_S_PER_HZ: Final[float] = 2.0 * math.pi
#: Hz per rpm, 1 / 60.
HZ_PER_RPM: Final[float] = 1.0 / 60.0

Value = TypeVar("Value", float, NDArray[np.float64])


def rpm_to_rad_s(speed_rpm: Value) -> Value:
    """Ω [rad/s] = n [rpm] · 2π/60."""
    return speed_rpm * RAD_S_PER_RPM


def rad_s_to_rpm(speed_rad_s: Value) -> Value:
    """n [rpm] = Ω [rad/s] · 60/(2π)."""
    return speed_rad_s * RPM_PER_RAD_S


def rad_s_to_hz(speed_rad_s: Value) -> Value:
    """f [Hz] = Ω [rad/s] / 2π."""
    return speed_rad_s / RAD_S_PER_HZ


def hz_to_rad_s(freq_hz: Value) -> Value:
    """Ω [rad/s] = 2π · f [Hz]."""
    return freq_hz * RAD_S_PER_HZ


def rpm_to_hz(speed_rpm: Value) -> Value:
    """f [Hz] = n [rpm] / 60 (the shaft frequency)."""
    return speed_rpm / 60.0


__all__ = [
    "HZ_PER_RPM",
    "RAD_S_PER_HZ",
    "RAD_S_PER_RPM",
    "RPM_PER_RAD_S",
    "hz_to_rad_s",
    "rad_s_to_hz",
    "rad_s_to_rpm",
    "rpm_to_hz",
    "rpm_to_rad_s",
]
