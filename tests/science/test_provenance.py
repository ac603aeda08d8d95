"""Every result of dmhub.science is a frozen dataclass (issue 5: "every function returns a frozen
dataclass with units and the parameters it used").

The result types are found, not listed: every public dataclass defined in a module of the package, and
every class of the package named in a public function's return annotation (through ``X | None``,
``tuple[X, ...]`` …). Each must be a dataclass whose instances refuse attribute assignment with
``dataclasses.FrozenInstanceError``.
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pkgutil
import typing
from types import ModuleType

import numpy as np
import pytest

import dmhub.science
from dmhub.science.spectra import band_power, band_rms, octave_band_power, psd_welch


def _modules() -> list[ModuleType]:
    names = [
        info.name
        for info in pkgutil.walk_packages(dmhub.science.__path__, prefix="dmhub.science.")
        if not info.name.rsplit(".", 1)[-1].startswith("_")
    ]
    return [importlib.import_module(name) for name in sorted(names)]


def _classes_in(annotation: object) -> set[type]:
    """Classes of dmhub.science named anywhere in a (resolved) type annotation."""
    found: set[type] = set()
    if isinstance(annotation, type) and annotation.__module__.startswith("dmhub.science"):
        found.add(annotation)
    for arg in typing.get_args(annotation):
        found |= _classes_in(arg)
    return found


def _result_types() -> dict[str, type]:
    types: dict[str, type] = {}
    for module in _modules():
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
                continue
            if inspect.isclass(obj) and dataclasses.is_dataclass(obj):
                types[f"{module.__name__}.{name}"] = obj
            elif inspect.isfunction(obj):
                hints = typing.get_type_hints(obj)
                for cls in _classes_in(hints.get("return")):
                    types[f"{cls.__module__}.{cls.__qualname__}"] = cls
    return types


RESULT_TYPES = _result_types()


def test_the_walk_finds_the_result_types() -> None:
    names = {name.rsplit(".", 1)[-1] for name in RESULT_TYPES}
    expected = {
        "PsdResult",
        "BandPowerResult",
        "OctaveBandResult",
        "MeanRemovalResult",
        "DetrendResult",
        "WhiteningResult",
        "FilterResult",
        "DecimationResult",
        "AngleResampled",
        "BackgroundComparison",
        "LineExtraction",
    }
    assert expected <= names, sorted(expected - names)
    assert len(RESULT_TYPES) > 50


@pytest.mark.parametrize("name", sorted(RESULT_TYPES))
def test_result_dataclass_is_frozen(name: str) -> None:
    cls = RESULT_TYPES[name]
    assert dataclasses.is_dataclass(cls), f"{name} is returned by a public function but is not a dataclass"
    fields = dataclasses.fields(cls)
    assert fields, f"{name} has no fields"
    instance = object.__new__(cls)  # the frozen __setattr__ does not need an initialised instance
    with pytest.raises(dataclasses.FrozenInstanceError):
        setattr(instance, fields[0].name, None)
    with pytest.raises(dataclasses.FrozenInstanceError):
        instance.not_a_field = 1  # type: ignore[attr-defined]


def test_computed_results_refuse_assignment_and_carry_units() -> None:
    rng = np.random.default_rng(1)
    psd = psd_welch(rng.standard_normal((2, 4096)), 100.0, segment_samples=256, unit="N")
    for result in (
        psd,
        band_power(psd, 5.0, 20.0),
        band_rms(psd, 5.0, 20.0),
        octave_band_power(psd, fraction=1),
    ):
        assert result.unit == "N"
        with pytest.raises(dataclasses.FrozenInstanceError):
            result.unit = "m"  # type: ignore[misc]
