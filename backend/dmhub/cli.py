"""The ``dmhub`` command: serve, migrate, worker (and the account/demo commands of later modules)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from dmhub import __version__

#: Largest request line + headers ``dmhub serve`` reads (uvicorn's default is 16 KiB, which refused —
#: as a bare 400 before the app — the documented query parameters at their maxLength, e.g. a
#: single-request upload's ``mapping`` of 100 000 characters, three times as long percent-encoded).
MAX_REQUEST_HEAD_BYTES = 1024 * 1024

Handler = Callable[[argparse.Namespace], int]
_EXTENSIONS: list[Callable[[argparse._SubParsersAction], None]] = []  # type: ignore[type-arg]


def extension(
    fn: Callable[[argparse._SubParsersAction], None],
) -> Callable[[argparse._SubParsersAction], None]:  # type: ignore[type-arg]
    """Register a function that adds sub-commands (used by domain modules)."""
    _EXTENSIONS.append(fn)
    return fn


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


def cmd_serve(args: argparse.Namespace) -> int:
    import uvicorn

    from dmhub.core.config import get_settings
    from dmhub.core.logging import configure_logging

    settings = get_settings()
    configure_logging(settings.log_level, settings.log_format)
    if args.migrate:
        from dmhub.core.migrate import upgrade

        upgrade(settings.database_url)
    host = args.host or settings.host
    port = args.port or settings.port
    print(
        f"Disturbance Model Hub {__version__} serving on http://{host}:{port}/  (API docs: /api/docs)",
        flush=True,
    )
    uvicorn.run(
        "dmhub.main:create_app",
        factory=True,
        host=host,
        port=port,
        log_config=None,
        access_log=False,
        h11_max_incomplete_event_size=MAX_REQUEST_HEAD_BYTES,
    )
    return 0


def cmd_migrate(args: argparse.Namespace) -> int:
    from dmhub.core.config import get_settings
    from dmhub.core.migrate import downgrade, upgrade

    url = get_settings().database_url
    if args.downgrade:
        downgrade(url, args.downgrade)
        print(f"downgraded to {args.downgrade}")
    else:
        upgrade(url, args.revision)
        print(f"database at {args.revision}")
    return 0


def cmd_worker(args: argparse.Namespace) -> int:
    from dmhub.core.config import get_settings
    from dmhub.core.logging import configure_logging
    from dmhub.jobs.celery_app import make_celery
    from dmhub.jobs.registry import load_job_modules

    settings = get_settings()
    configure_logging(settings.log_level, settings.log_format)
    kinds = load_job_modules(settings.extra_job_modules)  # the same job kinds as the API, by name
    app = make_celery(settings.redis_url, queue=settings.celery_queue)
    argv = [
        "worker",
        "--loglevel",
        args.loglevel,
        "--concurrency",
        str(args.concurrency),
        "--pool",
        args.pool,
        "--queues",
        settings.celery_queue,
    ]
    if args.hostname:
        argv += ["--hostname", args.hostname]
    print(f"dmhub worker {__version__}: job modules {', '.join(kinds) or 'none'}", flush=True)
    app.worker_main(argv)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="dmhub", description="Disturbance Model Hub")
    parser.add_argument("--version", action="version", version=f"dmhub {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("serve", help="serve the API and the web interface")
    p.add_argument("--host", default=None)
    p.add_argument("--port", type=int, default=None)
    p.add_argument("--migrate", action="store_true", help="apply migrations before serving")
    p.set_defaults(handler=cmd_serve)

    p = sub.add_parser("migrate", help="apply database migrations (default: to the latest)")
    p.add_argument("revision", nargs="?", default="head")
    p.add_argument("--downgrade", metavar="REVISION", help="downgrade to REVISION instead")
    p.set_defaults(handler=cmd_migrate)

    p = sub.add_parser("worker", help="run a Celery worker of the distributed job backend")
    p.add_argument("--concurrency", type=int, default=1)
    p.add_argument("--pool", default="prefork", choices=["prefork", "solo", "threads"])
    p.add_argument("--loglevel", default="INFO")
    p.add_argument("--hostname", default=None)
    p.set_defaults(handler=cmd_worker)

    for add in _EXTENSIONS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    _load_extensions()
    args = build_parser().parse_args(argv)
    handler: Handler = args.handler
    return handler(args)


def _load_extensions() -> None:
    """Import the modules that register sub-commands."""
    import importlib

    for name in CLI_MODULES:
        importlib.import_module(name)


CLI_MODULES: tuple[str, ...] = ("dmhub.auth.cli", "dmhub.projects.cli", "dmhub.jobs.cli", "dmhub.demo.cli")

if __name__ == "__main__":
    sys.exit(main())
