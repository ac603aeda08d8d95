"""The evaluation shared by every kind made of lines (§6.3.1.2(1), eq. 6.3.1.2-1; §6.3.2, eq. 6.3.2-1).

A kind that states its lines (:meth:`LineBased.to_lines`) gets from :class:`LineBased` the narrowband RMS per
bin of Δf — each line's rms in the bin whose cell ``[f_i − Δf/2, f_i + Δf/2)`` holds it, lines in one bin
adding in power (``sqrt(PSD·Δf)`` of eq. 6.3.1.1-11 has no meaning for δ functions, so a PSD is refused) —
and the time series ``Σ A_k sin(2π f_k t + φ_k)`` with the lines' phases or phases drawn uniformly in
[0, 2π) from a recorded seed. A kind whose waveform is not a free sum of sines overrides
:meth:`LineBased.to_time_series`.
"""

from __future__ import annotations

from typing import ClassVar

from numpy.typing import ArrayLike

from dmhub.science.representations.evaluated import EvaluatedLines, EvaluatedSpectrum, EvaluatedTimeSeries
from dmhub.science.representations.quantities import BinQuantityKind, LineQuantityKind
from dmhub.science.representations.synthesis import _lines_time_series, _narrowband_from_lines


class LineBased:
    """Spectrum and time series of a representation from its lines (a mixin of the frozen dataclasses)."""

    kind: ClassVar[str]

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise NotImplementedError

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """Narrowband RMS per bin of ``delta_f_hz`` (each line's rms in its cell); ``psd`` is refused."""
        return _narrowband_from_lines(
            self.kind,
            self.to_lines,
            quantity=quantity,
            freq_hz=freq_hz,
            delta_f_hz=delta_f_hz,
            speed_rad_s=speed_rad_s,
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """Σ A_k sin(2π f_k t + φ_k) at t = k/fs; A_k as 0-p (rms × √2). Random phases if ``phase_seed``."""
        lines = self.to_lines()
        return _lines_time_series(
            lines,
            fs_hz=fs_hz,
            duration_s=duration_s,
            given_phase=lines.phase_rad,
            phase_seed=phase_seed,
            source_kind=self.kind,
        )


__all__ = ["LineBased"]
