"""Imports deferred to first use, for heavy libraries that most requests never need.

scipy's ``signal``/``stats``/``integrate``/``fft`` stack adds ~70 MB to every server and worker process
when imported at start-up, though only analyses, models and readers of MATLAB files call it. The
science modules name it through these proxies instead, so a process pays for it when it first computes.
(Standard library only, so that ``dmhub.science`` stays numpy/scipy-pure; the ingest layer uses it too.)
"""

from __future__ import annotations

import importlib
import types
from collections.abc import Callable
from typing import Any


class LazyModule(types.ModuleType):
    """Stands for module ``name``, which is imported at the first attribute access."""

    def __getattr__(self, attr: str) -> Any:
        if attr.startswith("__"):
            raise AttributeError(attr)
        return getattr(importlib.import_module(self.__name__), attr)


def lazy_module(name: str) -> Any:
    """``import name`` at the first attribute access (``sp_signal = lazy_module("scipy.signal")``)."""
    return LazyModule(name)


def lazy_callable(module: str, attr: str) -> Callable[..., Any]:
    """``from module import attr`` at the first call, for a function or class that is only called."""

    def call(*args: Any, **kwargs: Any) -> Any:
        return getattr(importlib.import_module(module), attr)(*args, **kwargs)

    call.__name__ = call.__qualname__ = attr
    call.__doc__ = f"``{module}.{attr}``, imported at the first call."
    return call
