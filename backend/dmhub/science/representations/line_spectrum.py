"""Line spectrum of one axis (§6.3.1.2(1), eq. 6.3.1.2-1): f_k [Hz], A_k and what A means."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    convert_lines,
)
from dmhub.science.representations.line_based import LineBased
from dmhub.science.representations.quantities import (
    AMPLITUDE_MEANINGS,
    AmplitudeMeaning,
    LineQuantityKind,
    SpectralQuantity,
    line_quantity,
)
from dmhub.science.representations.schema import (
    JsonFields,
    VariationRecord,
)
from dmhub.science.validate import check_choice, check_name, float_tuple, optional_float_tuple


@dataclass(frozen=True)
class LineSpectrum(LineBased, JsonFields):
    """Line spectrum of one axis, T_D(t) = Σ A_k sin(2π f_k t + φ_k) (§6.3.1.2(1), eq. 6.3.1.2-1).

    Attributes
    ----------
    axis : str
        Component (``"Fx"`` … ``"Mz"``).
    unit : str
        ``"N"`` or ``"N m"``.
    freq_hz : tuple[float, ...]
        Line frequencies f_k [Hz] (> 0, strictly increasing).
    amplitude : tuple[float, ...]
        A_k [unit] (≥ 0) in the sense of ``amplitude_meaning``.
    amplitude_meaning : str
        ``"0-p worst window"`` (0-p in the worst time window), ``"3sigma"`` (3σ of a fluctuating 0-p
        amplitude) or ``"rms"`` — §6.3.1.2(1) asks that this be explicit.
    phase_rad : tuple[float, ...] | None
        φ_k [rad], or ``None`` when the phases are not specified (often the case).
    labels : tuple[str, ...]
        Optional per-line labels (``"1N"``, ``"cage"``).
    variation : VariationRecord | None
        How unit/run variation was covered, if the model was built across several.
    """

    kind: ClassVar[str] = "line_spectrum"

    axis: str
    unit: str
    freq_hz: tuple[float, ...]
    amplitude: tuple[float, ...]
    amplitude_meaning: AmplitudeMeaning
    phase_rad: tuple[float, ...] | None = None
    labels: tuple[str, ...] = ()
    variation: VariationRecord | None = None

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        freq = float_tuple("freq_hz", self.freq_hz, positive=True, increasing=True)
        amp = float_tuple("amplitude", self.amplitude, non_negative=True)
        if len(amp) != len(freq):
            raise ValueError(f"amplitude has {len(amp)} values but freq_hz has {len(freq)}")
        check_choice("amplitude_meaning", self.amplitude_meaning, AMPLITUDE_MEANINGS)
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "phase_rad", optional_float_tuple("phase_rad", self.phase_rad, len(freq)))
        labels = tuple(str(s) for s in self.labels)
        if labels and len(labels) != len(freq):
            raise ValueError(f"labels has {len(labels)} entries but there are {len(freq)} lines")
        object.__setattr__(self, "labels", labels)

    @property
    def quantity(self) -> SpectralQuantity:
        return line_quantity(self.amplitude_meaning, self.unit)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        """The lines in ``quantity`` (0-p ↔ rms by √2). ``f_max_hz`` is not needed (the list is finite)."""
        lines = EvaluatedLines(
            axis=self.axis,
            quantity=self.quantity,
            freq_hz=np.array(self.freq_hz),
            amplitude=np.array(self.amplitude),
            phase_rad=None if self.phase_rad is None else np.array(self.phase_rad),
            amplitude_meaning=self.amplitude_meaning,
            labels=self.labels,
            source_kind=self.kind,
        )
        return convert_lines(lines, quantity)
