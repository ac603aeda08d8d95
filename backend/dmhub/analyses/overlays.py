"""Fitted structural modes drawn over an analysis figure (issue #20 item 1: ``…/analyses/{id}/figure?
wheel_fit_id=``), from a result of a package above this one.

The ``wheel_fit`` results live in :mod:`dmhub.dynamics`, which imports this package, not the other way round
(ARCHITECTURE, convention 12): the dynamics package registers a :data:`FittedModeLoader` here when it is
imported, and the analyses router asks for the modes through :func:`load_fitted_modes` without knowing where
they are stored. Without a registered loader the parameter is refused (422), never silently ignored.
"""

from __future__ import annotations

import uuid
from collections.abc import Callable
from dataclasses import dataclass

from sqlalchemy.orm import Session

from dmhub.projects.access import ProjectAccess
from dmhub.science.dynamics.wheel_modes import FittedMode


@dataclass(frozen=True)
class FittedModes:
    """The modes of one component of one fit, and where they come from (for the figure's ``meta``)."""

    source_id: str
    component: str
    modes: tuple[FittedMode, ...]


class FittedModesRefused(ValueError):
    """The id names no readable fit, or the component is not in it (answered 422 at the parameter)."""

    def __init__(self, parameter: str, message: str) -> None:
        super().__init__(message)
        self.parameter = parameter


#: (session, access, fit id, component asked for or None, channel of the figure or None) → the modes; raises
#: :class:`FittedModesRefused`. A fit the caller may not see is refused exactly like one that does not exist.
FittedModeLoader = Callable[[Session, ProjectAccess, uuid.UUID, str | None, str | None], FittedModes]

_loaders: dict[str, FittedModeLoader] = {}


def register_fitted_mode_loader(name: str, loader: FittedModeLoader) -> None:
    _loaders[name] = loader


def load_fitted_modes(
    session: Session,
    access: ProjectAccess,
    fit_id: uuid.UUID,
    *,
    component: str | None,
    channel: str | None,
    source: str = "wheel_fit",
) -> FittedModes:
    loader = _loaders.get(source)
    if loader is None:
        raise FittedModesRefused("wheel_fit_id", f"fitted modes from {source} results are not available here")
    return loader(session, access, fit_id, component, channel)
