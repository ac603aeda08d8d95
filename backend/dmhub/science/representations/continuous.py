"""Continuous spectrum of one axis (§6.3.1.2(2), §9.2): a one-sided PSD, a narrowband RMS per bin, or an
amplitude |Y(f_i)| with phase ∠Y(f_i) (the cosine form of eq. 6.3.1.1-3).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike

from dmhub.science._lazy import lazy_module
from dmhub.science.representations.evaluated import (
    EvaluatedLines,
    EvaluatedSpectrum,
    EvaluatedTimeSeries,
    _grid,
    _uniform_spacing,
)
from dmhub.science.representations.quantities import (
    _SQRT2,
    BIN_QUANTITY_KINDS,
    CONTINUOUS_FORMS,
    GRID_RTOL,
    BinQuantityKind,
    ContinuousForm,
    FloatArray,
    Interpolation,
    LineQuantityKind,
    QuantityKind,
    SpectralQuantity,
    _same_df,
)
from dmhub.science.representations.schema import (
    JsonFields,
    VariationRecord,
)
from dmhub.science.representations.synthesis import _check_below_nyquist, _n_samples, _phases, _sum_sinusoids
from dmhub.science.validate import check_choice, check_name, check_positive, float_tuple, optional_float_tuple

sp_fft = lazy_module("scipy.fft")


@dataclass(frozen=True)
class ContinuousSpectrum(JsonFields):
    """Continuous spectrum of one axis (§6.3.1.2(2), §9.2).

    ``form`` says what ``values`` are:

    * ``"psd"`` — one-sided PSD E(f_i) [unit²/Hz] (eq. 6.3.1.1-9);
    * ``"narrowband_rms"`` — RMS in each bin of width ``delta_f_hz`` [unit rms] (``sqrt(PSD·Δf)``);
    * ``"amplitude_phase"`` — one-sided amplitude |Y(f_i)| [unit 0-p] of the component in each bin of
      width ``delta_f_hz`` (``A_o = 2|X|·Δf`` in the terms of eq. 6.3.1.1-3/-4) with the optional phase
      ∠Y(f_i) [rad]: x(t) = Σ |Y_i| cos(2π f_i t + ∠Y_i).

    Between the given frequencies the spectrum is interpolated (``interpolation``: ``"linear"`` in the
    value, or ``"log-log"``); outside ``[f_1, f_n]`` it is not defined (NaN in a spectrum, 0 in a time
    series).

    Conversions on evaluation: PSD ↔ narrowband RMS by ``rms² = PSD·Δf`` (the PSD of a narrowband model is
    ``rms²/Δf_model``, its mean density over the bin); amplitude → PSD by ``A²/(2Δf)``.
    """

    kind: ClassVar[str] = "continuous_spectrum"

    axis: str
    unit: str
    form: ContinuousForm
    freq_hz: tuple[float, ...]
    values: tuple[float, ...]
    delta_f_hz: float | None = None
    phase_rad: tuple[float, ...] | None = None
    interpolation: Interpolation = "linear"
    variation: VariationRecord | None = None

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        check_choice("form", self.form, CONTINUOUS_FORMS)
        check_choice("interpolation", self.interpolation, ("linear", "log-log"))
        freq = float_tuple("freq_hz", self.freq_hz, min_size=1, non_negative=True, increasing=True)
        values = float_tuple("values", self.values, non_negative=True)
        if len(values) != len(freq):
            raise ValueError(f"values has {len(values)} entries but freq_hz has {len(freq)}")
        if self.interpolation == "log-log" and (freq[0] <= 0.0 or min(values) <= 0.0):
            raise ValueError("log-log interpolation needs frequencies and values > 0")
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "values", values)
        if self.form == "psd":
            if self.delta_f_hz is not None:
                raise ValueError("a PSD is a density: delta_f_hz does not apply to form='psd'")
        else:
            if self.delta_f_hz is None:
                raise ValueError(f"form={self.form!r} needs delta_f_hz, the bin width the values refer to")
            object.__setattr__(self, "delta_f_hz", check_positive("delta_f_hz", self.delta_f_hz))
        if self.phase_rad is not None and self.form != "amplitude_phase":
            raise ValueError("phase_rad belongs to form='amplitude_phase'")
        object.__setattr__(self, "phase_rad", optional_float_tuple("phase_rad", self.phase_rad, len(freq)))

    @property
    def quantity(self) -> SpectralQuantity:
        kind: QuantityKind = {
            "psd": "psd",
            "narrowband_rms": "narrowband_rms",
            "amplitude_phase": "amplitude_0p",
        }[self.form]  # type: ignore[assignment]
        return SpectralQuantity(kind, self.unit, delta_f_hz=self.delta_f_hz)

    def psd_values(self) -> FloatArray:
        """The model's values as a one-sided PSD [unit²/Hz] at its own frequencies."""
        v = np.asarray(self.values, dtype=np.float64)
        if self.form == "psd":
            return v
        assert self.delta_f_hz is not None
        rms = v if self.form == "narrowband_rms" else v / _SQRT2
        return rms**2 / self.delta_f_hz

    def psd_at(self, freq_hz: ArrayLike) -> FloatArray:
        """The PSD [unit²/Hz] interpolated at ``freq_hz``; NaN outside ``[f_1, f_n]``."""
        f = np.asarray(freq_hz, dtype=np.float64)
        model_f = np.asarray(self.freq_hz, dtype=np.float64)
        psd = self.psd_values()
        if model_f.size == 1:
            out = np.where(np.isclose(f, model_f[0], rtol=GRID_RTOL, atol=0.0), psd[0], np.nan)
            return np.asarray(out, dtype=np.float64)
        inside = (f >= model_f[0] * (1 - 1e-12)) & (f <= model_f[-1] * (1 + 1e-12))
        if self.interpolation == "linear":
            value = np.interp(f, model_f, psd)
        else:
            with np.errstate(divide="ignore"):
                value = np.exp(np.interp(np.log(np.maximum(f, 1e-300)), np.log(model_f), np.log(psd)))
        return np.asarray(np.where(inside, value, np.nan), dtype=np.float64)

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(
            f"a continuous spectrum ({self.quantity.describe()}) has no lines: {quantity} is not defined; "
            "evaluate it as psd or narrowband_rms"
        )

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """PSD [unit²/Hz] or narrowband RMS per bin of ``delta_f_hz`` [unit rms] at ``freq_hz``.

        ``narrowband_rms = sqrt(PSD(f)·Δf)`` (eq. 6.3.1.1-11, midpoint rule); Δf defaults to the spacing of a
        uniform grid. NaN outside the model's frequency range.
        """
        check_choice("quantity", quantity, BIN_QUANTITY_KINDS)
        grid = _grid(freq_hz)
        psd = self.psd_at(grid)
        if quantity == "psd":
            return EvaluatedSpectrum(
                axis=self.axis,
                quantity=SpectralQuantity("psd", self.unit),
                freq_hz=grid,
                value=psd,
                source_kind=self.kind,
                conversions=() if self.form == "psd" else (f"{self.quantity.kind} -> psd",),
            )
        df = delta_f_hz if delta_f_hz is not None else _uniform_spacing(grid)
        if df is None:
            raise ValueError("give delta_f_hz (or a uniform freq_hz grid) for a narrowband RMS")
        df = check_positive("delta_f_hz", df)
        same = self.form == "narrowband_rms" and self.delta_f_hz is not None and _same_df(df, self.delta_f_hz)
        return EvaluatedSpectrum(
            axis=self.axis,
            quantity=SpectralQuantity("narrowband_rms", self.unit, delta_f_hz=df),
            freq_hz=grid,
            value=np.sqrt(psd * df),
            source_kind=self.kind,
            conversions=()
            if same
            else (f"{self.quantity.kind} -> narrowband_rms (sqrt(PSD·Δf), Δf = {df:g} Hz)",),
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """A record whose spectrum is the model's.

        PSD / narrowband forms (no phases): on the record's own FFT grid ``f_k = k·fs/N`` each bin gets a
        cosine of amplitude ``sqrt(2·PSD(f_k)·fs/N)`` and a random phase (``phase_seed`` required), summed
        by an inverse real FFT, so that ``mean(x²) = Σ PSD(f_k)·Δf`` exactly (DC and Nyquist left at 0,
        content above Nyquist dropped). Amplitude/phase form: ``Σ |Y_i| cos(2π f_i t + ∠Y_i)`` with the
        given phases (or random ones from ``phase_seed``).
        """
        fs, n = _n_samples(fs_hz, duration_s)
        if self.form == "amplitude_phase":
            f = np.asarray(self.freq_hz, dtype=np.float64)
            _check_below_nyquist(f, fs)
            phase, source, seed = _phases(self.phase_rad, f.size, phase_seed)
            t = np.arange(n, dtype=np.float64) / fs
            data = _sum_sinusoids(f, np.asarray(self.values, dtype=np.float64), phase, t, cosine=True)
            return EvaluatedTimeSeries(
                axis=self.axis,
                unit=self.unit,
                fs_hz=fs,
                t0_s=0.0,
                data=data,
                phase_source=source,
                phase_seed=seed,
                phase_rad=phase,
                source_kind=self.kind,
                note="x(t) = Σ |Y_i| cos(2π f_i t + ∠Y_i)",
            )
        if phase_seed is None:
            raise ValueError(f"a {self.form} model has no phases: give phase_seed to draw random phases")
        phase, source, seed = _phases(None, n // 2 + 1, phase_seed)
        df = fs / n
        grid = np.arange(n // 2 + 1, dtype=np.float64) * df
        psd = np.nan_to_num(self.psd_at(grid), nan=0.0)
        psd[0] = 0.0
        if n % 2 == 0:
            psd[-1] = 0.0
        amplitude = np.sqrt(2.0 * psd * df)
        spectrum = 0.5 * n * amplitude * np.exp(1j * phase)
        data = np.asarray(sp_fft.irfft(spectrum, n=n), dtype=np.float64)
        return EvaluatedTimeSeries(
            axis=self.axis,
            unit=self.unit,
            fs_hz=fs,
            t0_s=0.0,
            data=data,
            phase_source=source,
            phase_seed=seed,
            phase_rad=phase,
            source_kind=self.kind,
            note=f"random-phase multisine on the record's FFT grid (Δf = {df:g} Hz)",
        )
