"""The registry of ``dmhub`` sub-commands and the unit of work of an administration command.

Domain packages (``dmhub.auth.cli``, ``dmhub.projects.cli``…) register their sub-commands with
:func:`extension`; ``dmhub.cli`` (the program, at the top of the layers) imports them and builds the
parser. Here, in ``core``, so the domains never import the program.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable

Handler = Callable[[argparse.Namespace], int]
_EXTENSIONS: list[Callable[[argparse._SubParsersAction], None]] = []  # type: ignore[type-arg]


def extension(
    fn: Callable[[argparse._SubParsersAction], None],
) -> Callable[[argparse._SubParsersAction], None]:  # type: ignore[type-arg]
    """Register a function that adds sub-commands (used by domain modules)."""
    _EXTENSIONS.append(fn)
    return fn


def registered_extensions() -> list[Callable[[argparse._SubParsersAction], None]]:  # type: ignore[type-arg]
    """The registered sub-command adders, in registration order."""
    return list(_EXTENSIONS)


class CommandError(Exception):
    """A refusal of an administration command: printed as ``dmhub <command>: <message>``, exit code 2."""


def admin_command(name: str, work: Callable[..., list[str]]) -> int:
    """Run ``work(session, settings)`` in one unit of work against ``DMHUB_DATABASE_URL`` (committed only if
    it returns: nothing is half-done) and print the lines it returns. A refusal — unknown account, bad
    value, database unreachable — is one line on stderr and exit code 2, never a traceback."""
    from sqlalchemy.exc import SQLAlchemyError

    from dmhub.core.config import get_settings
    from dmhub.core.db import Database
    from dmhub.core.errors import ProblemError

    try:
        settings = get_settings()
        db = Database(settings.database_url)
        try:
            with db.session() as session:
                lines = work(session, settings)
        finally:
            db.dispose()
    except ProblemError as exc:
        return _refuse(name, exc.detail or exc.title)
    except (CommandError, ValueError, LookupError) as exc:
        return _refuse(name, str(exc))
    except SQLAlchemyError as exc:
        return _refuse(
            name, f"database error ({type(exc).__name__}); is DMHUB_DATABASE_URL right and migrated?"
        )
    for line in lines:
        print(line)
    return 0


def _refuse(name: str, message: str) -> int:
    print(f"dmhub {name}: {message}", file=sys.stderr)
    return 2
