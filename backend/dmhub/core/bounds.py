"""Physical bounds of numeric request parameters (issue #15: every limit is checked before work).

Generous for spacecraft micro-vibration (reaction wheels, gyros, cryocoolers, drives, their tests and
structures), finite so that no arithmetic on them overflows: a number beyond them is a 422 naming the
field, never an infinity or a 500 later. The types are for JSON bodies and strict: a number, never
``true``/``false`` or a numeric string (which pydantic would otherwise coerce); query parameters use the
``MAX_*`` constants.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import AwareDatetime, BeforeValidator, Field

#: 1 MHz: above the sampling rate of any micro-vibration measurement (≤ 100 kHz in practice).
MAX_FREQUENCY_HZ = 1e6
#: 10⁶ rpm (≈ 17 kHz shaft frequency): above any wheel, gyro or cryocooler compressor.
MAX_SPEED_RPM = 1e6
#: 10⁶ kg / kg m² / N: far above any spacecraft device, its inertia or its forces.
MAX_MASS_KG = 1e6
MAX_INERTIA_KG_M2 = 1e6
MAX_FORCE_N = 1e6
MAX_TORQUE_N_M = 1e6
#: 10¹⁵ N/m (or N m/rad): stiffer than any bearing, hinge or mount.
MAX_STIFFNESS = 1e15
#: 10¹² N s/m (or N m s/rad).
MAX_DAMPING = 1e12
#: 10⁵ s (about a day): longer than any test record or simulation.
MAX_DURATION_S = 1e5

FrequencyHz = Annotated[float, Field(gt=0, le=MAX_FREQUENCY_HZ, allow_inf_nan=False, strict=True)]
FrequencyOrZeroHz = Annotated[float, Field(ge=0, le=MAX_FREQUENCY_HZ, allow_inf_nan=False, strict=True)]
SpeedRpm = Annotated[float, Field(ge=-MAX_SPEED_RPM, le=MAX_SPEED_RPM, allow_inf_nan=False, strict=True)]
MassKg = Annotated[float, Field(gt=0, le=MAX_MASS_KG, allow_inf_nan=False, strict=True)]
InertiaKgM2 = Annotated[float, Field(gt=0, le=MAX_INERTIA_KG_M2, allow_inf_nan=False, strict=True)]
Stiffness = Annotated[float, Field(gt=0, le=MAX_STIFFNESS, allow_inf_nan=False, strict=True)]
StiffnessOrZero = Annotated[float, Field(ge=0, le=MAX_STIFFNESS, allow_inf_nan=False, strict=True)]
Damping = Annotated[float, Field(ge=0, le=MAX_DAMPING, allow_inf_nan=False, strict=True)]
ForceN = Annotated[float, Field(ge=0, le=MAX_FORCE_N, allow_inf_nan=False, strict=True)]
TorqueNm = Annotated[float, Field(ge=0, le=MAX_TORQUE_N_M, allow_inf_nan=False, strict=True)]
DurationS = Annotated[float, Field(gt=0, le=MAX_DURATION_S, allow_inf_nan=False, strict=True)]


def _iso_only(value: Any) -> Any:
    """pydantic reads a number (or a numeric string such as ``"0.5"``) as Unix time; the OpenAPI says
    ``format: date-time``, so only an RFC 3339 text is a date-time here."""
    if isinstance(value, (bool, int, float)) or (isinstance(value, str) and _NUMBER.fullmatch(value.strip())):
        raise ValueError(
            "must be an ISO 8601 / RFC 3339 date-time with a time zone, e.g. 2026-01-31T12:00:00Z"
        )
    return value


_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")

#: An RFC 3339 date-time with a time zone (never Unix time).
IsoDatetime = Annotated[AwareDatetime, BeforeValidator(_iso_only)]
