"""``dmhub-client``: the pipeline's command line over :class:`dmhub_client.Client`.

Reads ``DMHUB_URL`` (default http://127.0.0.1:8000), ``DMHUB_TOKEN`` and, when ``--project`` is not
given, ``DMHUB_PROJECT`` (an id or a name). Results go to stdout (one line per object, tab-separated, or
``--json``); progress bars and errors to stderr. An error answer exits 1 with the problem's detail.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any

import httpx

from dmhub_client.client import EXPORT_FORMATS, Client
from dmhub_client.errors import DmhubProblem, JobFailed


def _param(text: str) -> tuple[str, Any]:
    key, sep, value = text.partition("=")
    if not sep or not key:
        raise argparse.ArgumentTypeError(f"--param {text!r}: write it as key=value")
    try:
        return key, json.loads(value)
    except ValueError:
        return key, value


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="dmhub-client", description="dmhub for analysis pipelines")
    p.add_argument("--url", default=os.environ.get("DMHUB_URL", "http://127.0.0.1:8000"), help="$DMHUB_URL")
    p.add_argument("--project", default=os.environ.get("DMHUB_PROJECT"), help="id or name ($DMHUB_PROJECT)")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.add_argument("--json", action="store_true", help="print JSON objects instead of tab-separated lines")
    # the same options after the command too (`dmhub-client models --project X --json`)
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--project", default=argparse.SUPPRESS, help="id or name ($DMHUB_PROJECT)")
    common.add_argument("--quiet", action="store_true", default=argparse.SUPPRESS, help="no progress bars")
    common.add_argument("--json", action="store_true", default=argparse.SUPPRESS, help="JSON objects")
    sub = p.add_subparsers(dest="command", required=True)

    up = sub.add_parser(
        "upload", parents=[common], help="upload a file or every file of a folder into a run (resumable)"
    )
    up.add_argument("path", type=Path)
    up.add_argument("--run", required=True, help="a run id, or a run name within --campaign (created if new)")
    up.add_argument("--campaign", help="the campaign id of a run given by name")

    an = sub.add_parser("analyse", parents=[common], help="start an analysis of a recording and wait for it")
    an.add_argument("--kind", required=True, help="spectrum, lines, waterfall … (GET …/job-kinds)")
    an.add_argument("--recording", required=True, help="recording id")
    an.add_argument("--param", action="append", type=_param, default=[], help="k=v (v as JSON, else text)")
    an.add_argument("--no-wait", action="store_true", help="print the job id and return")

    wt = sub.add_parser("wait", parents=[common], help="follow a job until it has finished")
    wt.add_argument("job")

    md = sub.add_parser("models", parents=[common], help="list the project's disturbance models")
    md.add_argument("--state", help="approved, or the state of the newest version (draft, submitted …)")
    md.add_argument("--equipment", help="only this equipment's (id)")
    md.add_argument(
        "--requirement-item", help="only this requirement item's (disturbance_vibration, ripple …)"
    )

    ex = sub.add_parser("export", parents=[common], help="download a model version in an exchange format")
    ex.add_argument("version", help="version id")
    ex.add_argument("--format", choices=sorted(EXPORT_FORMATS), default="json")
    ex.add_argument("--axis", help="csv: the axis (required when the version has several)")
    ex.add_argument("--model", help="the version's model id (looked up when left out)")
    ex.add_argument("-o", "--output", type=Path, required=True, help="file to write ('-' for stdout)")
    return p


def _emit(args: argparse.Namespace, row: dict[str, Any]) -> None:
    print(json.dumps(row, default=str) if args.json else "\t".join(str(v) for v in row.values()))


def _job_row(job: Any) -> dict[str, Any]:
    result = job.result.to_dict() if hasattr(job.result, "to_dict") else {}
    return {"job_id": job.id, "status": job.status, "analysis_id": result.get("analysis_id", "")}


def run(args: argparse.Namespace, client: Client) -> int:
    project = args.project
    if not project:
        raise SystemExit("dmhub-client: give --project (or set DMHUB_PROJECT)")
    if args.command == "upload":
        for r in client.upload(args.path, project=project, run=args.run, campaign=args.campaign):
            _emit(args, {"recording_id": r.recording.id, "file": r.path.name, "upload_id": r.upload_id})
    elif args.command == "analyse":
        params = {"recording_id": args.recording, **dict(args.param)}
        job = client.start(project, args.kind, params)
        if args.no_wait:
            _emit(args, {"job_id": job.id, "status": job.status})
        else:
            _emit(args, _job_row(client.wait(project, job.id)))
    elif args.command == "wait":
        _emit(args, _job_row(client.wait(project, args.job)))
    elif args.command == "models":
        approved = (
            {str(a.model_id): a for a in client.approved_models(project)} if args.state == "approved" else {}
        )
        for m in client.models(
            project, state=args.state, equipment=args.equipment, requirement_item=args.requirement_item
        ):
            row = {"model_id": m.id, "name": m.name, "item": m.item, "latest_state": m.latest_state}
            if str(m.id) in approved:
                row["approved_version_id"] = approved[str(m.id)].version_id
            _emit(args, row)
    elif args.command == "export":
        content = client.export(project, args.version, format=args.format, model=args.model, axis=args.axis)
        if str(args.output) == "-":
            sys.stdout.buffer.write(content)
        else:
            args.output.write_bytes(content)
            print(f"wrote {args.output} ({len(content)} bytes)", file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    token = os.environ.get("DMHUB_TOKEN", "")
    if not token:
        print("dmhub-client: set DMHUB_TOKEN to an API token (dmhub token create)", file=sys.stderr)
        return 2
    try:
        with Client(args.url, token, progress=not args.quiet) as client:
            return run(args, client)
    except DmhubProblem as problem:
        print(f"dmhub-client: {problem}", file=sys.stderr)
        return 1
    except JobFailed as failed:
        _emit(args, _job_row(failed.job))
        print(f"dmhub-client: {failed}", file=sys.stderr)
        return 1
    except (httpx.HTTPError, OSError, ValueError) as error:
        print(f"dmhub-client: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
