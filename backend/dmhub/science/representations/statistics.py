"""Statistics as a model (§6.3.4): the values of table 6.3.4-1."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science.representations.evaluated import EvaluatedLines, EvaluatedSpectrum, EvaluatedTimeSeries
from dmhub.science.representations.line_based import _n_samples
from dmhub.science.representations.quantities import BinQuantityKind, LineQuantityKind
from dmhub.science.representations.schema import JsonFields
from dmhub.science.stats import SigmaForm, StatisticsResult, time_statistics
from dmhub.science.validate import check_choice, check_finite, check_name, check_non_negative, check_positive


@dataclass(frozen=True)
class StatisticsModel(JsonFields):
    """Statistics representation (§6.3.4, table 6.3.4-1) of one axis.

    ``three_sigma`` must be 3 × ``sigma`` and ``peak_to_peak`` 2 × ``zero_to_peak`` (③ = 3×②, ⑦ = 2×⑥).
    ``sigma_form`` says whether σ is the set form (1/(N−1)) or the time-series form (1/N);
    ``spike_exclusion`` describes any exclusion applied to ⑥/⑦ (``"none"`` otherwise). A statistics model
    does not fix a spectrum or a waveform: those evaluations are refused.
    """

    kind: ClassVar[str] = "statistics"

    axis: str
    unit: str
    mean: float
    sigma: float
    three_sigma: float
    rms: float
    time_rate_value: float
    zero_to_peak: float
    peak_to_peak: float
    sigma_form: SigmaForm = "time-series"
    time_rate_fraction: float = 0.997
    n_samples: int | None = None
    spike_exclusion: str = "none"

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        check_choice("sigma_form", self.sigma_form, ("time-series", "set"))
        object.__setattr__(self, "mean", check_finite("mean", self.mean))
        for name in ("sigma", "three_sigma", "rms", "time_rate_value", "zero_to_peak", "peak_to_peak"):
            object.__setattr__(self, name, check_non_negative(name, getattr(self, name)))
        if not math.isclose(self.three_sigma, 3.0 * self.sigma, rel_tol=1e-12, abs_tol=1e-300):
            raise ValueError(f"three_sigma={self.three_sigma!r} must be 3 × sigma = {3.0 * self.sigma!r}")
        if not math.isclose(self.peak_to_peak, 2.0 * self.zero_to_peak, rel_tol=1e-12, abs_tol=1e-300):
            raise ValueError(f"peak_to_peak={self.peak_to_peak!r} must be 2 × zero_to_peak")
        frac = check_positive("time_rate_fraction", self.time_rate_fraction)
        if frac >= 1.0:
            raise ValueError(f"time_rate_fraction={frac!r} must be < 1")
        object.__setattr__(self, "time_rate_fraction", frac)
        if self.n_samples is not None and (
            isinstance(self.n_samples, bool) or not isinstance(self.n_samples, int) or self.n_samples < 1
        ):
            raise ValueError(f"n_samples={self.n_samples!r} must be a positive integer")
        check_name("spike_exclusion", self.spike_exclusion)

    @classmethod
    def from_result(
        cls,
        result: StatisticsResult,
        *,
        axis: str,
        channel: tuple[int, ...] | int = (),
        unit: str | None = None,
    ) -> StatisticsModel:
        """One channel of a :class:`~dmhub.science.stats.StatisticsResult` (``unit`` defaults to its unit)."""
        index = (channel,) if isinstance(channel, int) else tuple(channel)
        sigma = result.sigma_time if result.sigma_form == "time-series" else result.sigma_set
        spikes = "none"
        if result.spikes is not None:
            s = result.spikes
            spikes = f"{s.method} (threshold {s.threshold_sigma:g} σ, scope {s.scope})"
        return cls(
            axis=axis,
            unit=unit if unit is not None else result.unit,
            mean=float(result.mean[index]),
            sigma=float(sigma[index]),
            three_sigma=float(result.three_sigma[index]),
            rms=float(result.rms[index]),
            time_rate_value=float(result.time_rate_value[index]),
            zero_to_peak=float(result.zero_to_peak[index]),
            peak_to_peak=float(result.peak_to_peak[index]),
            sigma_form=result.sigma_form,  # type: ignore[arg-type]
            time_rate_fraction=result.time_rate_fraction,
            n_samples=int(result.n_samples[index]),
            spike_exclusion=spikes,
        )

    @classmethod
    def from_samples(
        cls, x: ArrayLike, fs: float, *, axis: str, unit: str, sigma_form: SigmaForm = "time-series"
    ) -> StatisticsModel:
        """Table 6.3.4-1 of a record (:func:`dmhub.science.stats.time_statistics`, no spike exclusion)."""
        result = time_statistics(np.asarray(x, dtype=np.float64), fs, sigma_form=sigma_form, unit=unit)
        return cls.from_result(result, axis=axis)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(f"a statistics model has no spectrum: {quantity} is not defined")

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        raise ValueError(
            f"a statistics model has no spectrum: {quantity} is not defined (σ does not fix a PSD)"
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        raise ValueError(
            "a statistics model does not fix a waveform; for a stand-in record with its mean and σ call "
            "white_gaussian_series(seed=...), which states that assumption"
        )

    def white_gaussian_series(self, *, fs_hz: float, duration_s: float, seed: int) -> EvaluatedTimeSeries:
        """A stand-in record under an explicit assumption: white Gaussian noise with the model's mean and σ
        (band-limited to fs/2), from ``seed``. The other statistics are not imposed."""
        fs, n = _n_samples(fs_hz, duration_s)
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
            raise ValueError(f"seed={seed!r} must be an integer")
        rng = np.random.default_rng(int(seed))
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=self.mean + self.sigma * rng.standard_normal(n),
            phase_source="random",
            phase_seed=int(seed),
            source_kind=self.kind,
            note="assumption: white Gaussian noise with the stated mean and sigma",
        )
