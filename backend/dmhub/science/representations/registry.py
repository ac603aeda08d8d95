"""The registry of representation kinds: one explicit list of the classes a model can store.

A representation kind is a frozen dataclass with a ``kind`` class attribute, ``to_dict()`` /
``from_dict()`` and the evaluation methods ``to_lines``, ``to_spectrum`` and ``to_time_series`` (the
interface of :mod:`dmhub.science.representations`). The kinds of §6.3 (line and continuous spectra,
series sums, waveforms, statistics, the harmonic wheel model, the speed spectrum; §6.3.1–§6.3.4, App. V)
and the dynamics models of §6.3.3 (App. V, §10.2–§10.4) are listed here, nowhere else; to add a kind, write
its module in this package and add the class to :data:`CORE_CLASSES` or :data:`DYNAMICS_CLASSES` (and to
:data:`Representation`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Final, TypeAlias

from dmhub.science.representations.drives import CryocoolerPairModel, StepperDriveModel
from dmhub.science.representations.harmonic import HarmonicModel
from dmhub.science.representations.line_based import FourierSeries, LineSpectrum, SineSeries
from dmhub.science.representations.rotor_lines import IsolatedGyroLines, WheelAnalyticalModel
from dmhub.science.representations.spectra import ContinuousSpectrum, SpeedSpectrum
from dmhub.science.representations.statistics import StatisticsModel
from dmhub.science.representations.waveforms import IdealWaveformModel, MeasuredWaveform

#: A dynamics model (§6.3.3) as a representation.
DynamicsRepresentation: TypeAlias = (
    WheelAnalyticalModel | IsolatedGyroLines | CryocoolerPairModel | StepperDriveModel
)

Representation: TypeAlias = (
    LineSpectrum
    | ContinuousSpectrum
    | SineSeries
    | FourierSeries
    | IdealWaveformModel
    | MeasuredWaveform
    | StatisticsModel
    | HarmonicModel
    | SpeedSpectrum
    | DynamicsRepresentation
)

#: The kinds of §6.3 / §9.2 (spectra, series sums, waveforms, statistics, harmonic and speed models).
CORE_CLASSES: Final[tuple[type[Any], ...]] = (
    LineSpectrum,
    ContinuousSpectrum,
    SineSeries,
    FourierSeries,
    IdealWaveformModel,
    MeasuredWaveform,
    StatisticsModel,
    HarmonicModel,
    SpeedSpectrum,
)
#: The dynamics models of §6.3.3 (App. V, §10.2–§10.4): physical parameters that predict the disturbance.
DYNAMICS_CLASSES: Final[tuple[type[Any], ...]] = (
    WheelAnalyticalModel,
    IsolatedGyroLines,
    CryocoolerPairModel,
    StepperDriveModel,
)

_REGISTRY: Final[dict[str, type[Any]]] = {str(cls.kind): cls for cls in (*CORE_CLASSES, *DYNAMICS_CLASSES)}

#: The §6.3 kinds, as written in ``to_dict()["kind"]``.
REPRESENTATION_KINDS: Final[tuple[str, ...]] = tuple(str(cls.kind) for cls in CORE_CLASSES)
#: The dynamics-model kinds, as written in ``to_dict()["kind"]``.
DYNAMICS_KINDS: Final[tuple[str, ...]] = tuple(str(cls.kind) for cls in DYNAMICS_CLASSES)
#: Every kind a stored model may hold.
ALL_KINDS: Final[tuple[str, ...]] = tuple(_REGISTRY)


def representation_kinds() -> tuple[str, ...]:
    """Every kind a stored model may hold: the §6.3 kinds, then the dynamics models."""
    return ALL_KINDS


def representation_class(kind: str) -> type[Any]:
    """The class of ``kind``; a ``ValueError`` that lists the kinds for an unknown one."""
    cls = _REGISTRY.get(kind) if isinstance(kind, str) else None
    if cls is None:
        raise ValueError(f"kind={kind!r} is not one of {', '.join(ALL_KINDS)}")
    return cls


def representation_from_dict(data: Mapping[str, Any]) -> Representation:
    """The representation a ``to_dict()`` came from, by its ``kind``."""
    out: Representation = representation_class(data.get("kind")).from_dict(data)  # type: ignore[arg-type]
    return out


__all__ = [
    "ALL_KINDS",
    "CORE_CLASSES",
    "DYNAMICS_CLASSES",
    "DYNAMICS_KINDS",
    "REPRESENTATION_KINDS",
    "DynamicsRepresentation",
    "Representation",
    "representation_class",
    "representation_from_dict",
    "representation_kinds",
]
