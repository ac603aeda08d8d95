"""Measured spectra: UFF dataset 58 PSDs, auto/cross spectra, spectra and FRFs → :class:`SpectrumData`
→ the canonical spectrum HDF5 (``dmhub.spectrum`` version 1).

Suppliers often deliver spectra rather than time data. A UFF file whose datasets 58 all have one of the
function types 2 (auto spectrum), 3 (cross spectrum), 4 (FRF), 9 (PSD) or 12 (spectrum) — and no time
response — is a *measured spectrum* (:func:`is_spectrum_file`); the time-series readers keep refusing it
(``not_time_data``), the upload service routes it here instead.

What is read, per dataset 58 (one channel each):

* **kind** from the function type and the unit label: ``psd`` (9, or 2 with a per-Hz unit: a density),
  ``autospectrum`` (2, in unit², mean square per line), ``cross_spectrum`` (3, complex), ``spectrum``
  (12, linear amplitude; whether 0-p, rms or p-p must be written in the ordinate label or an ID line,
  else the file is refused: a value of unknown meaning is not stored), ``frf`` (4, complex). All
  datasets of one file must be of one kind and share one frequency grid.
* **units** from the ordinate units label (record 9) and the ordinate denominator label (record 10):
  ``g^2/Hz``, ``g²/Hz``, ``(m/s^2)^2/Hz``, ``N^2/Hz`` …; FRFs ``N/N``, ``m/s^2/N``, ``(1/N)*(m/s²)``
  (Testlab). Values are converted to SI: squared scale for PSDs and auto spectra (g²/Hz → (m/s²)²/Hz is
  × 9.80665²), numerator / denominator scale for FRFs. A character the UFF text decoder could not read
  in a label (pyuff gives U+FFFD) is read as ``²`` only when the file holds the Latin-1 byte ``0xB2``.
  Labels that are missing or not in the unit table are refused (``unknown_unit``) naming the dataset.
* **abscissa** must be frequency in Hz (label ``Hz`` or none; a time abscissa — specific data type 17 or
  a time unit — is refused); it must be finite, non-negative and strictly increasing. The grid is
  recorded as uniform (with its Δf) when every step equals Δf within the printed resolution.
* **names**: the response entity name, else ID line 1 (without a trailing ``" : unit"``); when names
  repeat, node and direction: ``N12+X`` (FRFs ``N12+X/N3+Z``, response/reference).
* **validation**: finite values, a non-negative PSD / auto spectrum, real values where the kind is real
  (an imaginary part that is not zero is refused), the declared size (``num_pts`` × datasets ×
  itemsize) at most ``max_data_bytes`` before any value is read.

Nothing here imports a web framework or an ORM.
"""

from __future__ import annotations

import builtins
import json
import os
import re
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

import h5py
import numpy as np
import pyuff
from numpy.typing import NDArray

from .base import IngestError
from .safety import check_file
from .uff import FUNCTION_TYPES, _count_tags, _read
from .units import UnitInfo, lookup_unit

SPECTRUM_FORMAT = "dmhub.spectrum"
SPECTRUM_VERSION = 1

#: UFF 58 function types read as measured spectra → the kind they are read as (before the unit label
#: refines an auto spectrum with a per-Hz unit into a PSD).
SPECTRUM_FUNCTION_TYPES: dict[int, str] = {
    2: "autospectrum",
    3: "cross_spectrum",
    4: "frf",
    9: "psd",
    12: "spectrum",
}
SPECTRUM_KINDS = ("psd", "autospectrum", "cross_spectrum", "spectrum", "frf")
COMPLEX_KINDS = frozenset({"cross_spectrum", "frf"})

GRID_RTOL = 1e-5
"""Steps of a grid printed in ASCII (E13.5: six significant digits) may deviate from Δf by this much of
the largest frequency and still count as uniform; two channels' grids must agree as closely."""

_DIR_LABEL = {1: "+X", 2: "+Y", 3: "+Z", 4: "+RX", 5: "+RY", 6: "+RZ", 0: "S"}
_DIR_LABEL.update({-k: "-" + v[1:] for k, v in list(_DIR_LABEL.items()) if k > 0})
_AXES = {1: "x", 2: "y", 3: "z", 4: "rx", 5: "ry", 6: "rz"}
_NONE = {"", "NONE", "none", "None"}
_PER_HZ = re.compile(r"\s*/\s*\(?\s*hz\s*\)?\s*$", re.IGNORECASE)
_SQUARED = re.compile(r"^(?:\((?P<paren>.+)\)|(?P<bare>.+?))\s*(?:\^2|\*\*2|²)$")
_TESTLAB_FRF = re.compile(r"^\(\s*1\s*/\s*(?P<den>.+?)\s*\)\s*[*·]?\s*\(\s*(?P<num>.+)\s*\)$")
_RMS = re.compile(r"\brms\b", re.IGNORECASE)
_PEAK_PEAK = re.compile(r"\b(?:p-p|pk-pk|peak-peak|peak-to-peak)\b", re.IGNORECASE)
_PEAK = re.compile(r"(?:\b0-p\b|\b0-pk\b|\bpeak\b|\bpk\b|\bzero-to-peak\b)", re.IGNORECASE)
_TIME_UNITS = {"s", "sec", "ms", "us", "min"}


@dataclass(frozen=True)
class SpectrumChannel:
    """One measured spectrum (one UFF dataset 58).

    ``unit`` is the SI unit of the stored values (``(m/s^2)^2/Hz``, ``N/N``), ``base_unit`` the SI unit
    of the measured quantity (``m/s^2``; for an FRF the response's), ``reference_unit`` an FRF's
    excitation unit (``N``); ``original_unit`` the label as read and ``scale_to_si`` the factor applied.
    """

    name: str
    quantity: str
    unit: str
    base_unit: str
    original_unit: str
    scale_to_si: float
    axis: str | None
    response_node: int
    response_dir: int
    reference_node: int
    reference_dir: int
    reference_unit: str | None
    record: int
    ids: tuple[str, ...]

    def to_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "quantity": self.quantity,
            "unit": self.unit,
            "base_unit": self.base_unit,
            "original_unit": self.original_unit,
            "scale_to_si": self.scale_to_si,
            "axis": self.axis,
            "response_node": self.response_node,
            "response_dir": self.response_dir,
            "reference_node": self.reference_node,
            "reference_dir": self.reference_dir,
            "reference_unit": self.reference_unit,
            "record": self.record,
            "ids": list(self.ids),
        }


@dataclass(frozen=True)
class SpectrumData:
    """Measured spectra of one file, in SI, on one frequency grid.

    ``values`` is ``(n_channels, n_freq)``: float64 for PSDs, auto spectra and spectra, complex128 for
    FRFs and cross spectra. ``df_hz`` is the grid step when ``uniform`` (else the mean step).
    ``amplitude_scaling`` is ``rms``, ``peak`` (0-p), ``peak_to_peak`` or ``None`` (not an amplitude:
    PSDs are densities of the mean square, FRFs ratios)."""

    file: str
    source_format: str
    kind: str
    function_type: int
    freq_hz: NDArray[np.float64]
    df_hz: float
    uniform: bool
    channels: tuple[SpectrumChannel, ...]
    values: NDArray[Any]
    amplitude_scaling: str | None
    amplitude_scaling_source: str | None
    metadata: dict[str, str | int | float] = field(default_factory=dict)

    @property
    def n_freq(self) -> int:
        return int(self.freq_hz.size)

    @property
    def recording_kind(self) -> str:
        """The kind of the recording row: ``frf`` for FRFs, ``spectrum`` for everything else."""
        return "frf" if self.kind == "frf" else "spectrum"

    @property
    def channel_names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.channels)

    def summary(self) -> dict[str, Any]:
        """The small description kept with the recording row (``provenance["spectrum"]``)."""
        return {
            "kind": self.kind,
            "function_type": self.function_type,
            "function_name": FUNCTION_TYPES.get(self.function_type, str(self.function_type)),
            "n_freq": self.n_freq,
            "f_min_hz": float(self.freq_hz[0]),
            "f_max_hz": float(self.freq_hz[-1]),
            "df_hz": self.df_hz,
            "uniform": self.uniform,
            "complex": bool(np.iscomplexobj(self.values)),
            "amplitude_scaling": self.amplitude_scaling,
            "amplitude_scaling_source": self.amplitude_scaling_source,
        }


# --- detection --------------------------------------------------------------------------------------------


def _display(path: str | os.PathLike[str], filename: str | None) -> str:
    return filename if filename else os.path.basename(os.fspath(path))


def _open_uff(path: str | os.PathLike[str], file: str) -> Any:
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            uff = pyuff.UFF(os.fspath(path))
            uff.get_set_types()
    except Exception as exc:  # pyuff raises bare Exception
        raise IngestError(
            "corrupt_file", f"{file}: the UFF file cannot be parsed ({exc})", file=file
        ) from None
    return uff


def is_spectrum_file(path: str | os.PathLike[str], *, filename: str | None = None) -> bool:
    """Whether ``path`` (uploaded as ``filename``) is a UFF file holding measured spectra only: at least
    one dataset 58, every one of a function type of :data:`SPECTRUM_FUNCTION_TYPES`, none a time
    response. Anything else — other formats, damaged files, time data, a mix — is False and left to the
    time-series readers (which refuse or skip the spectra with their own message)."""
    from .detect import detect_format

    try:
        if detect_format(path, filename=filename) != "uff":
            return False
        tags = _count_tags(path)
        if tags == 0 or tags % 2:
            return False
        uff = _open_uff(path, _display(path, filename))
        types = [int(t) for t in uff.get_set_types()]
        funcs = [
            int(_read(uff, i, "", header_only=True).get("func_type", -1))
            for i, t in enumerate(types)
            if t == 58
        ]
    except (IngestError, OSError):
        return False
    return bool(funcs) and all(f in SPECTRUM_FUNCTION_TYPES for f in funcs)


# --- units --------------------------------------------------------------------------------------------


def _clean(value: Any) -> str:
    return str(value).strip() if value is not None else ""


def _label(value: Any, latin1_square: bool) -> str:
    text = _clean(value)
    if text in _NONE:
        return ""
    if "\ufffd" in text and latin1_square:
        text = text.replace("\ufffd", "²")
    return text


def _unit(text: str) -> UnitInfo | None:
    if "\ufffd" in text:
        return None
    return lookup_unit(text)


def _squared(text: str) -> UnitInfo | None:
    m = _SQUARED.match(text.strip())
    if m is None:
        return None
    return _unit(m.group("paren") or m.group("bare") or "")


def _ratio(text: str) -> tuple[UnitInfo, UnitInfo] | None:
    """``num/den`` (split at each ``/`` from the right until both parts are units) or ``(1/den)*(num)``."""
    m = _TESTLAB_FRF.match(text.strip())
    if m is not None:
        num, den = _unit(m.group("num")), _unit(m.group("den"))
        return (num, den) if num is not None and den is not None else None
    parts = text.split("/")
    for k in range(len(parts) - 1, 0, -1):
        num, den = _unit("/".join(parts[:k])), _unit("/".join(parts[k:]))
        if num is not None and den is not None:
            return num, den
    return None


@dataclass(frozen=True)
class _Units:
    kind: str
    quantity: str
    unit: str
    base_unit: str
    original: str
    scale: float
    reference_unit: str | None


def _squared_si(si: str) -> str:
    return f"{si}^2" if all(c not in si for c in " /*·^") else f"({si})^2"


def _units(file: str, record: int, func: int, s: dict[str, Any], latin1_square: bool) -> _Units:
    num = _label(s.get("ordinate_axis_units_lab"), latin1_square)
    den = _label(s.get("orddenom_axis_units_lab"), latin1_square)
    text = f"{num}/{den}" if num and den else num
    where = f"{file}: dataset 58 #{record} ({FUNCTION_TYPES.get(func, func)})"
    if not text:
        raise IngestError(
            "unknown_unit",
            f"{where} has no ordinate unit label (record 9); export the spectra with their units "
            "(e.g. 'g^2/Hz' for a PSD, 'N/N' for an FRF)",
            file=file,
        )
    kind = SPECTRUM_FUNCTION_TYPES[func]
    if func == 4:
        pair = _ratio(text)
        if pair is None:
            raise IngestError(
                "unknown_unit",
                f"{where}: the FRF unit '{text}' is not a ratio of known units (write it as "
                "'response/excitation', e.g. 'N/N', 'm/s^2/N')",
                file=file,
            )
        n, d = pair
        unit = "1" if n.si_unit == d.si_unit else f"{n.si_unit}/{d.si_unit}"
        return _Units(kind, n.quantity, unit, n.si_unit, text, n.factor / d.factor, d.si_unit)
    per_hz = _PER_HZ.search(text) is not None
    body = _PER_HZ.sub("", text) if per_hz else text
    if func == 12:
        base = _unit(body)
        if base is None or per_hz:
            raise IngestError(
                "unknown_unit",
                f"{where}: the spectrum unit '{text}' is not a known amplitude unit (e.g. 'N', 'g')",
                file=file,
            )
        return _Units(kind, base.quantity, base.si_unit, base.si_unit, text, base.factor, None)
    base = _squared(body)
    if base is None:
        raise IngestError(
            "unknown_unit",
            f"{where}: the unit '{text}' is not a squared known unit"
            + (" per Hz" if func == 9 else "")
            + " (e.g. 'g^2/Hz', '(m/s^2)^2/Hz', 'N^2/Hz')",
            file=file,
        )
    if func == 9 and not per_hz:
        raise IngestError(
            "unknown_unit",
            f"{where}: a power spectral density is per Hz, but its unit is '{text}'; export it in unit²/Hz",
            file=file,
        )
    if func == 2 and per_hz:
        kind = "psd"  # an auto spectrum scaled as a density
    unit = _squared_si(base.si_unit) + ("/Hz" if per_hz else "")
    return _Units(kind, base.quantity, unit, base.si_unit, text, base.factor**2, None)


def _amplitude_scaling(kind: str, sets: Sequence[dict[str, Any]], file: str) -> tuple[str | None, str | None]:
    if kind not in ("spectrum", "autospectrum"):
        return None, None
    found: set[str] = set()
    for s in sets:
        texts = [_clean(s.get(k)) for k in ("ordinate_axis_lab", "id1", "id2", "id3", "id4", "id5")]
        joined = " ".join(t for t in texts if t not in _NONE)
        if _RMS.search(joined):
            found.add("rms")
        elif _PEAK_PEAK.search(joined):
            found.add("peak_to_peak")
        elif _PEAK.search(joined):
            found.add("peak")
    if len(found) > 1:
        raise IngestError(
            "corrupt_file",
            f"{file}: the spectra are labelled with different amplitude scalings ({', '.join(sorted(found))}); "
            "export them with one",
            file=file,
        )
    if found:
        return found.pop(), "the ordinate label / ID lines"
    if kind == "autospectrum":
        return "rms", "the definition of an auto spectrum (mean square per line)"
    raise IngestError(
        "corrupt_file",
        f"{file}: the amplitude spectra (function type 12) do not say whether they are 0-peak, rms or "
        "peak-peak amplitudes (neither the ordinate label nor an ID line says 'rms', 'peak' or 'p-p'); "
        "export them as PSDs, or with the amplitude scaling in the ordinate label",
        file=file,
    )


# --- reading --------------------------------------------------------------------------------------------


def _abscissa(file: str, record: int, s: dict[str, Any]) -> None:
    label = _clean(s.get("abscissa_axis_units_lab"))
    spec = int(s.get("abscissa_spec_data_type", 0))
    if spec == 17 or label in _TIME_UNITS or _clean(s.get("abscissa_axis_lab")).lower() == "time":
        raise IngestError(
            "corrupt_file",
            f"{file}: dataset 58 #{record} is a {FUNCTION_TYPES.get(int(s.get('func_type', 0)))} but its "
            f"abscissa is time ('{_clean(s.get('abscissa_axis_lab'))}' in '{label}'); a spectrum's abscissa "
            "is frequency in Hz — check the export",
            file=file,
        )
    if label not in _NONE and label.lower() != "hz":
        raise IngestError(
            "unknown_unit",
            f"{file}: dataset 58 #{record}: the abscissa unit is '{label}'; spectra must be given over "
            "frequency in Hz",
            file=file,
        )


def _grid(freq: NDArray[np.float64], spacing: int, inc: float) -> tuple[float, bool]:
    if freq.size < 2:
        return (inc if spacing == 1 and inc > 0 else 0.0), True
    steps = np.diff(freq)
    df = inc if spacing == 1 and inc > 0 else float((freq[-1] - freq[0]) / (freq.size - 1))
    uniform = bool(np.max(np.abs(steps - df)) <= GRID_RTOL * max(float(freq[-1]), df))
    return df, uniform


def read_uff_spectra(
    path: str | os.PathLike[str],
    *,
    filename: str | None = None,
    max_bytes: int | None = None,
    max_data_bytes: int | None = None,
) -> SpectrumData:
    """Read a UFF file of measured spectra (see the module docstring); raises :class:`IngestError`."""
    file = _display(path, filename)
    check_file(path, max_bytes=max_bytes, file=file)
    tags = _count_tags(path)
    if tags == 0:
        raise IngestError(
            "corrupt_file", f"{file}: no UFF dataset delimiters ('    -1' lines) found", file=file
        )
    if tags % 2:
        raise IngestError(
            "truncated_file",
            f"{file}: the last UFF dataset has no closing '    -1' line; the file is truncated, upload "
            "the complete file",
            file=file,
        )
    with builtins.open(path, "rb") as fh:
        latin1_square = b"\xb2" in fh.read()
    uff = _open_uff(path, file)
    types = [int(t) for t in uff.get_set_types()]
    indices = [i for i, t in enumerate(types) if t == 58]
    headers = [_read(uff, i, file, header_only=True) for i in indices]
    if not headers:
        raise IngestError("not_time_data", f"{file}: the file holds no dataset 58 (no spectrum)", file=file)
    funcs = [int(h.get("func_type", -1)) for h in headers]
    for i, func in zip(indices, funcs, strict=True):
        if func not in SPECTRUM_FUNCTION_TYPES:
            raise IngestError(
                "unsupported_format",
                f"{file}: dataset 58 #{i + 1} is a {FUNCTION_TYPES.get(func, f'function type {func}')}; "
                "measured spectra are PSDs, auto/cross spectra, spectra and FRFs (function types 2, 3, 4, "
                "9, 12) — upload other functions separately",
                file=file,
            )
    if len(set(funcs)) > 1:
        k = next(k for k, f in enumerate(funcs) if f != funcs[0])
        raise IngestError(
            "corrupt_file",
            f"{file}: dataset 58 #{indices[k] + 1} is a {FUNCTION_TYPES[funcs[k]]} but dataset "
            f"58 #{indices[0] + 1} a {FUNCTION_TYPES[funcs[0]]}; upload one kind of spectrum per file",
            file=file,
        )
    func = funcs[0]
    complex_kind = SPECTRUM_FUNCTION_TYPES[func] in COMPLEX_KINDS
    itemsize = 16 if complex_kind else 8
    declared = sum(max(int(h.get("num_pts") or 0), 0) for h in headers) * itemsize
    if max_data_bytes is not None and declared > max_data_bytes:
        raise IngestError(
            "too_large",
            f"{file}: the spectra declare {declared} bytes of values ({len(headers)} datasets), more than "
            f"the limit of {max_data_bytes} bytes; split the file",
            file=file,
        )

    sets = [_read(uff, i, file, header_only=False) for i in indices]
    units = [_units(file, i + 1, func, s, latin1_square) for i, s in zip(indices, sets, strict=True)]
    kinds = {u.kind for u in units}
    if len(kinds) > 1:
        raise IngestError(
            "corrupt_file",
            f"{file}: the auto spectra mix densities (per Hz) and mean squares; export them with one scaling",
            file=file,
        )
    kind = kinds.pop()
    scaling, scaling_source = _amplitude_scaling(kind, sets, file)

    freq: NDArray[np.float64] | None = None
    rows: list[NDArray[Any]] = []
    for i, s, u in zip(indices, sets, units, strict=True):
        record = i + 1
        _abscissa(file, record, s)
        data = np.asarray(s.get("data"))
        x = np.asarray(s.get("x"), dtype=np.float64)
        if data.ndim != 1 or data.shape[0] != int(s.get("num_pts") or -1) or x.shape != data.shape:
            raise IngestError(
                "truncated_file",
                f"{file}: dataset 58 #{record} announces {s.get('num_pts')} points but holds "
                f"{data.shape[0] if data.ndim else 0} values and {x.shape[0] if x.ndim else 0} frequencies; "
                "the file is truncated or damaged",
                file=file,
            )
        if data.size < 2:
            raise IngestError(
                "empty_channel",
                f"{file}: dataset 58 #{record} has {data.size} spectral line(s); a spectrum needs at least two",
                file=file,
            )
        if not np.all(np.isfinite(x)) or x[0] < 0 or np.any(np.diff(x) <= 0):
            k = int(np.argmax(np.diff(x) <= 0)) + 1 if x.size > 1 and np.any(np.diff(x) <= 0) else 0
            raise IngestError(
                "corrupt_file",
                f"{file}: dataset 58 #{record}: the frequencies must be finite, non-negative and strictly "
                f"increasing (they are not at line {k + 1}: {x[k]:g} Hz)",
                file=file,
            )
        if freq is None:
            freq = x
        elif x.shape != freq.shape or not np.allclose(x, freq, rtol=0, atol=GRID_RTOL * float(freq[-1])):
            raise IngestError(
                "corrupt_file",
                f"{file}: dataset 58 #{record} has {x.size} lines from {x[0]:g} to {x[-1]:g} Hz but dataset "
                f"58 #{indices[0] + 1} {freq.size} lines from {freq[0]:g} to {freq[-1]:g} Hz; the spectra of "
                "one file must share one frequency grid — upload them separately",
                file=file,
            )
        values = data.astype(np.complex128 if complex_kind else data.dtype, copy=False)
        if not complex_kind and np.iscomplexobj(values):
            imag = np.abs(values.imag)
            if np.any(imag > 0):
                k = int(np.argmax(imag > 0))
                raise IngestError(
                    "corrupt_file",
                    f"{file}: dataset 58 #{record} is a {FUNCTION_TYPES[func]} with complex values (line "
                    f"{k + 1} at {x[k]:g} Hz has imaginary part {values.imag[k]:g}); a {kind} is real",
                    file=file,
                )
            values = values.real
        values = np.asarray(values, dtype=np.complex128 if complex_kind else np.float64)
        finite = np.isfinite(values)
        if not np.all(finite):
            k = int(np.argmin(finite))
            nan = bool(np.isnan(values[k]))
            raise IngestError(
                "nan_values" if nan else "inf_values",
                f"{file}: dataset 58 #{record} has {int((~finite).sum())} {'NaN' if nan else 'infinite'} "
                f"value(s) (first at line {k + 1}, {x[k]:g} Hz); fix the export",
                file=file,
            )
        if kind in ("psd", "autospectrum") and np.any(values < 0):
            k = int(np.argmax(values < 0))
            raise IngestError(
                "corrupt_file",
                f"{file}: dataset 58 #{record} is a {kind} with a negative value ({values[k]:g} at "
                f"{x[k]:g} Hz, line {k + 1}); a power spectrum cannot be negative",
                file=file,
            )
        rows.append(values * u.scale)
    assert freq is not None

    channels = _channels(file, indices, sets, units)
    spacing = int(sets[0].get("abscissa_spacing", 1))
    df, uniform = _grid(freq, spacing, float(sets[0].get("abscissa_inc", 0.0)))
    metadata: dict[str, str | int | float] = {
        "source_format": "uff",
        "uff.datasets": " ".join(str(t) for t in types),
        "uff.function_type": func,
        "uff.binary": int(sets[0].get("binary", 0)),
    }
    for key in ("id1", "id2", "id3", "id4", "id5"):
        if _clean(sets[0].get(key)) not in _NONE:
            metadata[f"uff.{key}"] = _clean(sets[0].get(key))[:200]
    return SpectrumData(
        file=file,
        source_format="uff",
        kind=kind,
        function_type=func,
        freq_hz=np.ascontiguousarray(freq, dtype=np.float64),
        df_hz=float(df),
        uniform=uniform,
        channels=channels,
        values=np.ascontiguousarray(np.vstack(rows)),
        amplitude_scaling=scaling,
        amplitude_scaling_source=scaling_source,
        metadata=metadata,
    )


def _node_dir(node: int, direction: int) -> str:
    return f"N{node}{_DIR_LABEL.get(direction, f'/{direction}')}"


def _channels(
    file: str, indices: Sequence[int], sets: Sequence[dict[str, Any]], units: Sequence[_Units]
) -> tuple[SpectrumChannel, ...]:
    base: list[str] = []
    for n, s in enumerate(sets):
        entity, id1 = _clean(s.get("rsp_ent_name")), _clean(s.get("id1"))
        if entity not in _NONE:
            base.append(entity)
        elif id1 not in _NONE:
            base.append(id1.split(" : ")[0].strip() if " : " in id1 else id1)
        else:
            base.append(f"channel {n + 1}")
    out: list[SpectrumChannel] = []
    for n, (i, s, u) in enumerate(zip(indices, sets, units, strict=True)):
        rsp_node, rsp_dir = int(s.get("rsp_node", 0)), int(s.get("rsp_dir", 0))
        ref_node, ref_dir = int(s.get("ref_node", 0)), int(s.get("ref_dir", 0))
        name = base[n]
        if base.count(name) > 1:
            name = _node_dir(rsp_node, rsp_dir)
            if u.kind in COMPLEX_KINDS:
                name += "/" + _node_dir(ref_node, ref_dir)
        out.append(
            SpectrumChannel(
                name=name[:128],
                quantity=u.quantity,
                unit=u.unit,
                base_unit=u.base_unit,
                original_unit=u.original[:32],
                scale_to_si=u.scale,
                axis=_AXES.get(rsp_dir),
                response_node=rsp_node,
                response_dir=rsp_dir,
                reference_node=ref_node,
                reference_dir=ref_dir,
                reference_unit=u.reference_unit,
                record=i + 1,
                ids=tuple(_clean(s.get(k))[:200] for k in ("id1", "id2", "id3", "id4", "id5")),
            )
        )
    names = [c.name for c in out]
    for c in out:
        if names.count(c.name) > 1:
            twin = next(o for o in out if o.name == c.name and o is not c)
            raise IngestError(
                "duplicate_channel",
                f"{file}: datasets 58 #{c.record} and #{twin.record} are both '{c.name}' (same name, node "
                "and direction); give the channels distinct names or nodes",
                file=file,
                channel=c.name,
            )
    return tuple(out)


# --- the canonical spectrum HDF5 ------------------------------------------------------------------------


def write_spectrum(spectrum: SpectrumData, target: str | os.PathLike[str] | IO[bytes]) -> None:
    """Write the canonical spectrum HDF5 (deterministic: the same spectra give the same bytes).

    Root attributes ``dmhub_format = "dmhub.spectrum"``, ``format_version = 1``, ``kind``,
    ``function_type``, ``df_hz``, ``uniform``, ``amplitude_scaling``, ``source_file``,
    ``channels_json`` (every :class:`SpectrumChannel`), ``metadata_json``; datasets ``/freq_hz``
    ``(n_freq,)`` [Hz] and ``/values`` ``(n_channels, n_freq)`` in SI (complex for FRFs and cross
    spectra) with attributes ``channel_names`` and ``units``."""
    with h5py.File(target, "w", track_order=False) as f:
        f.attrs["dmhub_format"] = SPECTRUM_FORMAT
        f.attrs["format_version"] = np.int64(SPECTRUM_VERSION)
        f.attrs["kind"] = spectrum.kind
        f.attrs["function_type"] = np.int64(spectrum.function_type)
        f.attrs["df_hz"] = np.float64(spectrum.df_hz)
        f.attrs["uniform"] = np.bool_(spectrum.uniform)
        f.attrs["amplitude_scaling"] = spectrum.amplitude_scaling or ""
        f.attrs["amplitude_scaling_source"] = spectrum.amplitude_scaling_source or ""
        f.attrs["source_file"] = spectrum.file
        f.attrs["source_format"] = spectrum.source_format
        f.attrs["channels_json"] = json.dumps([c.to_dict() for c in spectrum.channels], sort_keys=True)
        f.attrs["metadata_json"] = json.dumps(spectrum.metadata, sort_keys=True)
        f.create_dataset("freq_hz", data=spectrum.freq_hz, track_times=False)
        ds = f.create_dataset("values", data=spectrum.values, track_times=False)
        ds.attrs["channel_names"] = np.array([c.name for c in spectrum.channels], dtype=h5py.string_dtype())
        ds.attrs["units"] = np.array([c.unit for c in spectrum.channels], dtype=h5py.string_dtype())


def read_spectrum(path: str | os.PathLike[str] | Path) -> SpectrumData:
    """Read a canonical spectrum HDF5 written by :func:`write_spectrum`; ``ValueError`` when the file is
    not one (another format or version)."""
    with h5py.File(path, "r") as f:
        fmt = f.attrs.get("dmhub_format")
        fmt = fmt.decode() if isinstance(fmt, bytes) else str(fmt)
        if fmt != SPECTRUM_FORMAT or int(f.attrs.get("format_version", 0)) != SPECTRUM_VERSION:
            raise ValueError(f"{path}: not a {SPECTRUM_FORMAT} version {SPECTRUM_VERSION} file ({fmt!r})")
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        freq = np.asarray(f["freq_hz"][()], dtype=np.float64)
        values = np.asarray(f["values"][()])
    channels = tuple(
        SpectrumChannel(**{**c, "ids": tuple(c["ids"])}) for c in json.loads(str(attrs["channels_json"]))
    )
    return SpectrumData(
        file=str(attrs["source_file"]),
        source_format=str(attrs["source_format"]),
        kind=str(attrs["kind"]),
        function_type=int(attrs["function_type"]),
        freq_hz=freq,
        df_hz=float(attrs["df_hz"]),
        uniform=bool(attrs["uniform"]),
        channels=channels,
        values=values,
        amplitude_scaling=str(attrs["amplitude_scaling"]) or None,
        amplitude_scaling_source=str(attrs["amplitude_scaling_source"]) or None,
        metadata=json.loads(str(attrs["metadata_json"])),
    )


def nyquist_equivalent_fs_hz(spectrum: SpectrumData) -> float:
    """``2·f_max``: the sample rate a time record with this spectrum's highest line as its Nyquist
    frequency would have (stored as the recording's ``fs_hz``, which is not null)."""
    return 2.0 * float(spectrum.freq_hz[-1])
