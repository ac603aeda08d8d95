"""The ``dmhub`` command: serve, migrate, worker (and the account/demo commands of later modules)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from dmhub import __version__
from dmhub.core.commands import Handler, registered_extensions

#: Largest request line + headers ``dmhub serve`` reads (uvicorn's default is 16 KiB, which refused —
#: as a bare 400 before the app — the documented query parameters at their maxLength, e.g. a
#: single-request upload's ``mapping`` of 100 000 characters, three times as long percent-encoded).
MAX_REQUEST_HEAD_BYTES = 1024 * 1024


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

    for add in registered_extensions():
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
