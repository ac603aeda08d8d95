"""What a spectral number is (§6.3.1.1, §6.3.1.2): the quantity kinds of a model's values and units.

``psd`` one-sided PSD [unit²/Hz]; ``narrowband_rms`` RMS per bin of Δf, ``sqrt(PSD·Δf)`` (eq. 6.3.1.1-11);
``band_rms``; ``amplitude_0p`` one-sided amplitude |Y(f)| (eq. 6.3.1.1-3); line amplitudes ``line_0p`` and
``line_rms`` (``rms = 0-p / √2``, eq. 6.3.1.2-1).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Final, Literal, get_args

import numpy as np
from numpy.typing import NDArray

from dmhub.science.validate import check_choice, check_name, check_positive

FloatArray = NDArray[np.float64]

QuantityKind = Literal["psd", "narrowband_rms", "band_rms", "amplitude_0p", "line_0p", "line_rms"]
QUANTITY_KINDS: Final[tuple[str, ...]] = get_args(QuantityKind)
LineQuantityKind = Literal["line_0p", "line_rms"]
LINE_QUANTITY_KINDS: Final[tuple[str, ...]] = get_args(LineQuantityKind)
BinQuantityKind = Literal["psd", "narrowband_rms"]
BIN_QUANTITY_KINDS: Final[tuple[str, ...]] = get_args(BinQuantityKind)

AmplitudeMeaning = Literal["0-p worst window", "3sigma", "rms"]
AMPLITUDE_MEANINGS: Final[tuple[str, ...]] = get_args(AmplitudeMeaning)
ContinuousForm = Literal["psd", "narrowband_rms", "amplitude_phase"]
CONTINUOUS_FORMS: Final[tuple[str, ...]] = get_args(ContinuousForm)
Interpolation = Literal["linear", "log-log"]
IdealShape = Literal["step", "impulse", "ramp", "rectangular", "trapezoidal"]
IDEAL_SHAPES: Final[tuple[str, ...]] = get_args(IdealShape)
IdealOutput = Literal["torque", "angular_momentum"]
SpeedSpectrumForm = Literal["psd", "narrowband_rms"]
SPEED_SPECTRUM_FORMS: Final[tuple[str, ...]] = get_args(SpeedSpectrumForm)

#: Relative tolerance for "the same Δf" and "a uniform grid".
GRID_RTOL: Final[float] = 1e-9
_SQRT2: Final[float] = math.sqrt(2.0)


def _same_df(a: float, b: float, rtol: float = 1e-6) -> bool:
    """Whether two bin widths are the same within ``rtol``."""
    return abs(a - b) <= rtol * max(abs(a), abs(b))


@dataclass(frozen=True)
class SpectralQuantity:
    """What a spectral number is: the bounded / compared quantity and its unit.

    Attributes
    ----------
    kind : str
        ``"psd"`` one-sided PSD [unit²/Hz]; ``"narrowband_rms"`` RMS in each bin of width ``delta_f_hz``
        [unit rms] (``sqrt(PSD·Δf)``); ``"band_rms"`` RMS over a stated band (``band``) [unit rms];
        ``"amplitude_0p"`` one-sided amplitude per bin of width ``delta_f_hz`` [unit 0-p];
        ``"line_0p"`` / ``"line_rms"`` line amplitudes [unit 0-p / unit rms].
    unit : str
        Unit of the disturbance itself (``"N"``, ``"N m"``).
    delta_f_hz : float | None
        Bin width Δf [Hz] for ``narrowband_rms`` and ``amplitude_0p`` (required there, ``None``
        elsewhere).
    band : str | None
        Band definition of ``band_rms`` (e.g. ``"1/3-octave, base 10"``; required there only).
    """

    kind: QuantityKind
    unit: str
    delta_f_hz: float | None = None
    band: str | None = None

    def __post_init__(self) -> None:
        check_choice("quantity kind", self.kind, QUANTITY_KINDS)
        check_name("unit", self.unit)
        if self.kind in ("narrowband_rms", "amplitude_0p"):
            if self.delta_f_hz is None:
                raise ValueError(f"a {self.kind} quantity needs delta_f_hz, the bin width [Hz]")
            object.__setattr__(self, "delta_f_hz", check_positive("delta_f_hz", self.delta_f_hz))
        elif self.delta_f_hz is not None:
            raise ValueError(
                f"delta_f_hz={self.delta_f_hz!r} applies to narrowband_rms/amplitude_0p, not {self.kind}"
            )
        if self.kind == "band_rms":
            check_name("band", self.band)
        elif self.band is not None:
            raise ValueError(f"band={self.band!r} applies to band_rms, not {self.kind}")

    @property
    def is_line(self) -> bool:
        return self.kind in LINE_QUANTITY_KINDS

    @property
    def is_power(self) -> bool:
        """True for a power quantity (PSD): margins in dB use 10·log10."""
        return self.kind == "psd"

    @property
    def display_unit(self) -> str:
        u = self.unit if " " not in self.unit else f"({self.unit})"
        if self.kind == "psd":
            return f"{u}^2/Hz"
        if self.kind in ("narrowband_rms", "band_rms", "line_rms"):
            return f"{self.unit} rms"
        return f"{self.unit} 0-p"

    @property
    def label(self) -> str:
        return {
            "psd": "PSD",
            "narrowband_rms": "Narrowband RMS",
            "band_rms": "Band RMS",
            "amplitude_0p": "Amplitude",
            "line_0p": "Line amplitude",
            "line_rms": "Line amplitude",
        }[self.kind]

    def describe(self) -> str:
        """E.g. ``"narrowband_rms (Δf = 1 Hz) [N rms]"``."""
        extra = ""
        if self.delta_f_hz is not None:
            extra = f" (Δf = {self.delta_f_hz:g} Hz)"
        elif self.band is not None:
            extra = f" ({self.band})"
        return f"{self.kind}{extra} [{self.display_unit}]"

    def matches(self, other: SpectralQuantity, *, rtol: float = 1e-6) -> bool:
        """Same kind, unit, band and (within ``rtol``) Δf."""
        if (self.kind, self.unit, self.band) != (other.kind, other.unit, other.band):
            return False
        if self.delta_f_hz is None or other.delta_f_hz is None:
            return self.delta_f_hz is None and other.delta_f_hz is None
        return _same_df(self.delta_f_hz, other.delta_f_hz, rtol)

    def to_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "unit": self.unit, "delta_f_hz": self.delta_f_hz, "band": self.band}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> SpectralQuantity:
        return cls(
            kind=data["kind"], unit=data["unit"], delta_f_hz=data.get("delta_f_hz"), band=data.get("band")
        )


def line_quantity(meaning: str, unit: str) -> SpectralQuantity:
    """Line quantity of an amplitude meaning: ``"rms"`` → ``line_rms``, ``"0-p worst window"`` and
    ``"3sigma"`` → ``line_0p`` (both are peak amplitudes of the sine; the statistic is kept apart)."""
    check_choice("amplitude_meaning", meaning, AMPLITUDE_MEANINGS)
    return SpectralQuantity("line_rms" if meaning == "rms" else "line_0p", unit)
