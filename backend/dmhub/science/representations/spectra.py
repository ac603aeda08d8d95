"""Continuous spectra as models (§6.3.1.2(2), §9.2): :class:`ContinuousSpectrum` (a one-sided PSD, a narrowband
RMS per bin, or an amplitude |Y(f_i)| with phase ∠Y(f_i), the cosine form of eq. 6.3.1.1-3) and
:class:`SpeedSpectrum`, the same at each measured speed of a waterfall (§10.1.3.1, fig. 9.2-2),
interpolated linearly in the power quantity between two measured speeds and refused outside them.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import ClassVar, Final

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
from dmhub.science.representations.line_based import _check_below_nyquist, _n_samples, _phases, _sum_sinusoids
from dmhub.science.representations.quantities import (
    _SQRT2,
    BIN_QUANTITY_KINDS,
    CONTINUOUS_FORMS,
    GRID_RTOL,
    SPEED_SPECTRUM_FORMS,
    BinQuantityKind,
    ContinuousForm,
    FloatArray,
    Interpolation,
    LineQuantityKind,
    QuantityKind,
    SpectralQuantity,
    SpeedSpectrumForm,
    _same_df,
)
from dmhub.science.representations.schema import (
    JsonFields,
    VariationRecord,
)
from dmhub.science.units import RPM_PER_RAD_S
from dmhub.science.validate import (
    check_choice,
    check_name,
    check_non_negative,
    check_positive,
    float_tuple,
    optional_float_tuple,
)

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


#: Relative distance under which an evaluation speed is the measured speed of a row (:class:`SpeedSpectrum`).
SPEED_RTOL: Final[float] = 1e-9


def _matrix(name: str, values: object, n_rows: int, n_cols: int) -> tuple[tuple[float, ...], ...]:
    """A ``(n_rows, n_cols)`` table of finite numbers ≥ 0 as a tuple of row tuples."""
    try:
        arr = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be a table of numbers, one row per speed and one column per frequency"
        ) from None
    if arr.ndim != 2 or arr.shape != (n_rows, n_cols):
        raise ValueError(
            f"{name} has shape {arr.shape} but there are {n_rows} speeds × {n_cols} frequencies "
            "(one row per speed)"
        )
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (NaN/inf cannot be stored)")
    if np.any(arr < 0.0):
        raise ValueError(f"{name} must be >= 0, got min {float(arr.min())!r}")
    return tuple(tuple(row) for row in arr.tolist())


def _linear_inside(f: FloatArray, model_f: FloatArray, y: FloatArray) -> FloatArray:
    """``y`` interpolated linearly at ``f`` between the ``model_f``; NaN outside ``[f_1, f_n]``."""
    if model_f.size == 1:
        out = np.where(np.isclose(f, model_f[0], rtol=GRID_RTOL, atol=0.0), y[0], np.nan)
        return np.asarray(out, dtype=np.float64)
    inside = (f >= model_f[0] * (1 - 1e-12)) & (f <= model_f[-1] * (1 + 1e-12))
    return np.asarray(np.where(inside, np.interp(f, model_f, y), np.nan), dtype=np.float64)


@dataclass(frozen=True)
class SpeedSpectrum(JsonFields):
    """Speed-dependent continuous spectrum of one axis: one spectrum per measured speed — the continuous
    spectrum of §6.3.1.2(2) / §9.2 at each speed of a waterfall (§10.1.3.1, fig. 9.2-2).

    Attributes
    ----------
    axis : str
        Component (``"Fx"`` … ``"Mz"``).
    unit : str
        Unit of the disturbance (``"N"``, ``"N m"``).
    form : {"psd", "narrowband_rms"}
        What ``values`` are: the one-sided PSD E(f_i) [unit²/Hz] (eq. 6.3.1.1-9) or the RMS in each bin of
        width ``delta_f_hz`` [unit rms] (``sqrt(PSD·Δf)``, eq. 6.3.1.1-11) — the vocabulary of
        :class:`ContinuousSpectrum`.
    speeds_rad_s : tuple[float, ...]
        ``(n_speed,)`` the measured speeds Ω_j [rad/s] (≥ 0, strictly increasing; the unit of
        :class:`HarmonicModel`'s speed range).
    freq_hz : tuple[float, ...]
        ``(n_freq,)`` the frequency grid f_i [Hz] shared by every speed (≥ 0, strictly increasing).
    values : tuple[tuple[float, ...], ...]
        ``(n_speed, n_freq)``: row j is the spectrum at ``speeds_rad_s[j]`` in ``form`` (≥ 0).
    delta_f_hz : float | None
        Bin width Δf [Hz] of a narrowband RMS (``None`` for a PSD).
    sources : tuple[str, ...]
        Per speed, where the row came from (a run id, a speed bin; several joined by ``"; "`` when the
        row combines units); empty when not stated.
    variation : VariationRecord | None
        How unit/run variation was covered (§6.3.5), per bin and speed, if the rows combine several.

    **Evaluation at a speed Ω** (every evaluation needs one: the model depends on speed):

    * outside ``[Ω_1, Ω_n]`` the model is not defined — a ``ValueError`` names the measured range (the
      conditions of use; the spectrum is not extrapolated);
    * at a measured speed (within a relative :data:`SPEED_RTOL`) the spectrum is that row, as stored;
    * between two measured speeds Ω_j < Ω < Ω_{j+1}, with ``w = (Ω − Ω_j)/(Ω_{j+1} − Ω_j)``, each bin is
      interpolated **linearly in the power quantity**: ``E(Ω, f_i) = (1 − w)·E_j(f_i) + w·E_{j+1}(f_i)``
      for a PSD (eq. 6.3.1.1-9), and ``rms(Ω, f_i)² = (1 − w)·rms_j(f_i)² + w·rms_{j+1}(f_i)²`` for a
      narrowband RMS (eq. 6.3.1.1-11; the same rule, since ``rms² = PSD·Δf`` with one Δf). Mean squares
      add, amplitudes do not: interpolating the rms itself would under-state the power between rows. It
      is an interpolation between measurements, not a model of how lines move with speed — a line at
      h·Ω/2π appears as two weighted lines at the neighbouring rows' frequencies; the speed-tracking form
      is the harmonic model (App. V, :class:`HarmonicModel`);
    * then in frequency as :class:`ContinuousSpectrum` with ``interpolation="linear"`` (linear in the
      PSD between the f_i, NaN outside ``[f_1, f_n]``); on the model's own grid in the model's own
      quantity the values are returned as they are;
    * a time series: the spectrum at Ω as a :class:`ContinuousSpectrum` (:meth:`at_speed`), synthesised as
      a random-phase multisine from a recorded ``phase_seed``.
    """

    kind: ClassVar[str] = "speed_spectrum"

    axis: str
    unit: str
    form: SpeedSpectrumForm
    speeds_rad_s: tuple[float, ...]
    freq_hz: tuple[float, ...]
    values: tuple[tuple[float, ...], ...]
    delta_f_hz: float | None = None
    sources: tuple[str, ...] = ()
    variation: VariationRecord | None = None

    def __post_init__(self) -> None:
        check_name("axis", self.axis)
        check_name("unit", self.unit)
        check_choice("form", self.form, SPEED_SPECTRUM_FORMS)
        speeds = float_tuple(
            "speeds_rad_s", self.speeds_rad_s, min_size=1, non_negative=True, increasing=True
        )
        freq = float_tuple("freq_hz", self.freq_hz, min_size=1, non_negative=True, increasing=True)
        object.__setattr__(self, "speeds_rad_s", speeds)
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "values", _matrix("values", self.values, len(speeds), len(freq)))
        if self.form == "psd":
            if self.delta_f_hz is not None:
                raise ValueError("a PSD is a density: delta_f_hz does not apply to form='psd'")
        else:
            if self.delta_f_hz is None:
                raise ValueError(f"form={self.form!r} needs delta_f_hz, the bin width the values refer to")
            object.__setattr__(self, "delta_f_hz", check_positive("delta_f_hz", self.delta_f_hz))
        if isinstance(self.sources, str):
            raise ValueError("sources must be a list of strings, one per speed")
        sources = tuple(str(s) for s in self.sources)
        if sources and len(sources) != len(speeds):
            raise ValueError(f"sources has {len(sources)} entries but there are {len(speeds)} speeds")
        object.__setattr__(self, "sources", sources)

    @property
    def quantity(self) -> SpectralQuantity:
        return SpectralQuantity(self.form, self.unit, delta_f_hz=self.delta_f_hz)

    @property
    def speed_min_rad_s(self) -> float:
        return self.speeds_rad_s[0]

    @property
    def speed_max_rad_s(self) -> float:
        return self.speeds_rad_s[-1]

    def _range_text(self) -> str:
        lo, hi = self.speed_min_rad_s, self.speed_max_rad_s
        return f"{lo:.6g} … {hi:.6g} rad/s ({lo * RPM_PER_RAD_S:.6g} … {hi * RPM_PER_RAD_S:.6g} rpm)"

    def bracket(self, speed_rad_s: float | None) -> tuple[float, int, float]:
        """``(Ω, j, w)``: the evaluation speed, the measured row at or below it and the weight
        ``w ∈ [0, 1)`` of row ``j + 1`` (``w = 0``: Ω is the measured speed Ω_j).

        Raises ``ValueError`` without a speed and outside the measured range."""
        if speed_rad_s is None:
            raise ValueError(
                f"a speed spectrum depends on speed: give speed_rad_s (measured at {self._range_text()})"
            )
        speed = check_non_negative("speed_rad_s", speed_rad_s)
        s = np.asarray(self.speeds_rad_s, dtype=np.float64)
        near = np.abs(s - speed) <= SPEED_RTOL * np.maximum(s, speed) + 1e-12
        if np.any(near):
            return speed, int(np.argmin(np.abs(s - speed))), 0.0
        if speed < s[0] or speed > s[-1]:
            raise ValueError(
                f"speed_rad_s={speed:.6g} ({speed * RPM_PER_RAD_S:.6g} rpm) is outside the measured speeds "
                f"{self._range_text()}: a speed spectrum is not extrapolated"
            )
        j = int(np.searchsorted(s, speed, side="right")) - 1
        return speed, j, float((speed - s[j]) / (s[j + 1] - s[j]))

    def _row(self, j: int) -> FloatArray:
        return np.asarray(self.values[j], dtype=np.float64)

    def _power(self, j: int, w: float) -> FloatArray:
        """The power quantity (PSD, or rms²) at the speed on the model's own frequencies."""
        lower = self._row(j) if self.form == "psd" else self._row(j) ** 2
        if w == 0.0:
            return lower
        upper = self._row(j + 1) if self.form == "psd" else self._row(j + 1) ** 2
        return np.asarray((1.0 - w) * lower + w * upper, dtype=np.float64)

    def _values_at(self, j: int, w: float) -> FloatArray:
        """The spectrum at the speed in the model's own quantity (the stored row itself when w = 0)."""
        if w == 0.0:
            return self._row(j)
        power = self._power(j, w)
        return power if self.form == "psd" else np.sqrt(power)

    def _speed_note(self, j: int, w: float) -> tuple[str, ...]:
        if w == 0.0:
            return ()
        power = "PSD" if self.form == "psd" else "rms²"
        a, b = self.speeds_rad_s[j], self.speeds_rad_s[j + 1]
        return (f"speed: linear in {power} between the rows at {a:.6g} and {b:.6g} rad/s (w = {w:.6g})",)

    def at_speed(self, speed_rad_s: float | None) -> ContinuousSpectrum:
        """The spectrum at one speed as a :class:`ContinuousSpectrum` of the same form and grid (a measured
        row as stored; between rows the power interpolation of the class docstring)."""
        _, j, w = self.bracket(speed_rad_s)
        return ContinuousSpectrum(
            axis=self.axis,
            unit=self.unit,
            form=self.form,
            freq_hz=self.freq_hz,
            values=tuple(self._values_at(j, w).tolist()),
            delta_f_hz=self.delta_f_hz,
            variation=self.variation,
        )

    def to_lines(
        self,
        *,
        quantity: LineQuantityKind = "line_0p",
        speed_rad_s: float | None = None,
        f_max_hz: float | None = None,
    ) -> EvaluatedLines:
        raise ValueError(
            f"a speed spectrum ({self.quantity.describe()}) has no lines: {quantity} is not defined; "
            "evaluate it as psd or narrowband_rms at a speed"
        )

    def to_spectrum(
        self,
        *,
        quantity: BinQuantityKind,
        freq_hz: ArrayLike | None = None,
        delta_f_hz: float | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedSpectrum:
        """PSD [unit²/Hz] or narrowband RMS per bin of ``delta_f_hz`` [unit rms] at ``freq_hz`` and the
        speed (rules in the class docstring). ``narrowband_rms = sqrt(PSD(f)·Δf)`` (eq. 6.3.1.1-11) with Δf
        defaulting to the spacing of a uniform grid; NaN outside the model's frequency range."""
        check_choice("quantity", quantity, BIN_QUANTITY_KINDS)
        speed, j, w = self.bracket(speed_rad_s)
        grid = _grid(freq_hz)
        model_f = np.asarray(self.freq_hz, dtype=np.float64)
        df: float | None = None
        if quantity == "narrowband_rms":
            spacing = delta_f_hz if delta_f_hz is not None else _uniform_spacing(grid)
            if spacing is None:
                raise ValueError("give delta_f_hz (or a uniform freq_hz grid) for a narrowband RMS")
            df = check_positive("delta_f_hz", spacing)
        native = quantity == self.form and (
            self.form == "psd"
            or (df is not None and self.delta_f_hz is not None and _same_df(df, self.delta_f_hz))
        )
        same_grid = grid.shape == model_f.shape and bool(np.allclose(grid, model_f, rtol=GRID_RTOL, atol=0.0))
        conversions: tuple[str, ...] = ()
        if native and same_grid:
            value = self._values_at(j, w)
        else:
            power = _linear_inside(grid, model_f, self._power(j, w))
            if native:
                value = power if self.form == "psd" else np.sqrt(power)
            else:
                psd = power if self.form == "psd" else power / float(self.delta_f_hz)  # type: ignore[arg-type]
                if quantity == "psd":
                    value = psd
                    conversions = ("narrowband_rms -> psd (rms²/Δf)",)
                else:
                    assert df is not None
                    value = np.sqrt(psd * df)
                    conversions = (f"{self.form} -> narrowband_rms (sqrt(PSD·Δf), Δf = {df:g} Hz)",)
        return EvaluatedSpectrum(
            axis=self.axis,
            quantity=SpectralQuantity(quantity, self.unit, delta_f_hz=df),
            freq_hz=grid,
            value=value,
            speed_rad_s=speed,
            source_kind=self.kind,
            conversions=(*self._speed_note(j, w), *conversions),
        )

    def to_time_series(
        self,
        *,
        fs_hz: float,
        duration_s: float,
        phase_seed: int | None = None,
        speed_rad_s: float | None = None,
    ) -> EvaluatedTimeSeries:
        """A record whose spectrum is the model's at the speed: :meth:`at_speed` synthesised as
        :meth:`ContinuousSpectrum.to_time_series` does (a random-phase multisine on the record's FFT grid,
        ``phase_seed`` required and recorded)."""
        speed, _, _ = self.bracket(speed_rad_s)
        series = self.at_speed(speed).to_time_series(
            fs_hz=fs_hz, duration_s=duration_s, phase_seed=phase_seed
        )
        return replace(
            series,
            speed_rad_s=speed,
            source_kind=self.kind,
            note=f"{series.note}; spectrum at {speed:.6g} rad/s ({speed * RPM_PER_RAD_S:.6g} rpm)",
        )
