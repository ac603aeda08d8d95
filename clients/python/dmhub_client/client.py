"""The convenience layer over the generated ``dmhub_api``: sign in with a token, resumable uploads with
progress, start an analysis and wait on its event stream, approved models as numpy arrays and exports.

Every call goes through :meth:`Client.call` (a generated operation's ``sync_detailed``; an error answer
raises :class:`DmhubProblem`) and every list answer through :func:`items` — so that a regenerated
``dmhub_api`` (new body models, paginated lists) changes those two places, not every method. Request
bodies are built with the generated models' ``from_dict`` from plain dicts for the same reason.
"""

from __future__ import annotations

import json
import os
import time
import uuid
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import dmhub_api.models as api_models
import httpx
import numpy as np
from dmhub_api import AuthenticatedClient
from dmhub_api.api.equipment import equipment_list
from dmhub_api.api.jobs import jobs_create, jobs_get
from dmhub_api.api.measurements import (
    measurements_campaigns_get,
    measurements_runs_create,
    measurements_runs_list,
    measurements_uploads_append,
    measurements_uploads_create,
    measurements_uploads_get,
    measurements_uploads_ingest,
)
from dmhub_api.api.models import models_list, models_versions_export, models_versions_get
from dmhub_api.api.projects import projects_list
from dmhub_api.api.reviews import reviews_approved_models
from dmhub_api.models import IngestOptions, RunCreate, UploadCreate
from dmhub_api.types import File

from dmhub_client.errors import DmhubProblem, JobFailed
from dmhub_client.progress import Progress

#: Bytes sent in one ``PUT …/content`` request at most. The server makes the received bytes durable every
#: 16 MiB (its checkpoint), so a part cut off midway resumes from the last checkpoint, not from its start:
#: the part size only bounds one request (each part ends with a fsync and a commit on the server).
PART_BYTES = 1024 * 2**20
READ_BYTES = 2**20
FINISHED = ("succeeded", "failed", "cancelled")
EXPORT_FORMATS = {"json": "json", "csv": "csv", "mat": "mat", "hdf5": "h5", "h5": "h5"}


def items(listed: Any) -> list[Any]:
    """The items of a list answer: a plain list, or a page (``items`` / ``total`` / ``next``)."""
    if isinstance(listed, list):
        return listed
    inner = getattr(listed, "items", None)
    if isinstance(inner, list):
        return inner
    raise TypeError(f"not a list answer: {type(listed).__name__}")


def job_body(kind: str, params: dict[str, Any]) -> Any:
    """The ``JobCreate`` of ``kind``: the generated model of that kind (``SpectrumJobCreate`` …), its
    ``params`` parsed by the kind's parameter model (the server checks them again: a bad one is a 422)."""
    name = "".join(part.capitalize() for part in kind.replace("-", "_").split("_")) + "JobCreate"
    model = getattr(api_models, name, None)
    if model is None or not kind:
        known = sorted(
            n[: -len("JobCreate")] for n in dir(api_models) if n.endswith("JobCreate") and n != "JobCreate"
        )
        raise DmhubProblem(
            422, "Unprocessable Content", f"unknown job kind {kind!r} (this client knows {', '.join(known)})"
        )
    return model.from_dict({"kind": kind, "params": params})


def _uuid(value: str | uuid.UUID) -> uuid.UUID:
    return value if isinstance(value, uuid.UUID) else uuid.UUID(str(value))


def _is_uuid(value: str | uuid.UUID) -> bool:
    try:
        _uuid(value)
    except ValueError:
        return False
    return True


@dataclass
class UploadResult:
    """One uploaded file: its recording (``dmhub_api.models.RecordingRead``), the upload id and the
    offsets it resumed from after a broken connection (empty when none broke)."""

    path: Path
    upload_id: uuid.UUID
    recording: Any
    resumed_from: list[int] = field(default_factory=list)


@dataclass
class ApprovedModel:
    """The current approved version of a disturbance model (``version``: the generated
    ``ApprovedVersionRead``), with its representations as numpy arrays."""

    version: Any

    @property
    def model_id(self) -> uuid.UUID:
        return self.version.model_id

    @property
    def version_id(self) -> uuid.UUID:
        return self.version.id

    @property
    def name(self) -> str:
        return str(self.version.model_name)

    @property
    def representations(self) -> list[dict[str, Any]]:
        return [r.to_dict() if hasattr(r, "to_dict") else dict(r) for r in self.version.representations]

    def arrays(self) -> dict[str, dict[str, Any]]:
        """Axis → the representation's fields, number lists (and lists of equal-length number lists,
        e.g. a speed spectrum's ``values``) as float64 arrays, strings and scalars as they are."""
        return {rep["axis"]: {k: _as_array(v) for k, v in rep.items()} for rep in self.representations}


def _as_array(value: Any) -> Any:
    if isinstance(value, list) and value and all(isinstance(v, (int, float)) for v in value):
        return np.asarray(value, dtype=np.float64)
    if (
        isinstance(value, list)
        and value
        and all(isinstance(row, list) and all(isinstance(v, (int, float)) for v in row) for row in value)
        and len({len(row) for row in value}) == 1
    ):
        return np.asarray(value, dtype=np.float64)
    if isinstance(value, list) and not value:
        return np.zeros(0)
    return value


class _Part:
    """``length`` bytes of a file from ``offset``, as an iterable of 1 MiB pieces (httpx streams it as
    the request body) counted on ``progress``. Not file-like on purpose: httpx reads a file-like body
    in 64 KiB pieces."""

    def __init__(self, path: Path, offset: int, length: int, progress: Progress) -> None:
        self.file = path.open("rb")
        self.file.seek(offset)
        self.left = length
        self.progress = progress

    def __iter__(self) -> Iterator[bytes]:
        while self.left > 0 and (chunk := self.file.read(min(READ_BYTES, self.left))):
            self.left -= len(chunk)
            self.progress.update(len(chunk))
            yield chunk

    def close(self) -> None:
        self.file.close()


class Client:
    """A dmhub API client signed in with a personal API token (``dmhub token create`` or the web
    interface's "API tokens"): ``Client("https://dmhub.example", os.environ["DMHUB_TOKEN"])``.

    ``api`` is the generated ``dmhub_api.AuthenticatedClient`` for every other operation:
    ``client.call(some_operation, project_id, ...)``. ``progress=False`` silences the stderr bars.
    """

    def __init__(
        self, base_url: str, token: str, *, timeout: float = 60.0, progress: bool = True, retries: int = 5
    ) -> None:
        if not token:
            raise ValueError(
                "a token is needed: create one with `dmhub token create` or in the web interface"
            )
        self.base_url = base_url.rstrip("/")
        self.progress = progress
        self.retries = retries
        self.api = AuthenticatedClient(
            base_url=self.base_url,
            token=token,
            timeout=httpx.Timeout(timeout, connect=10.0),
            raise_on_unexpected_status=False,
        )

    @classmethod
    def from_env(cls, **kwargs: Any) -> Client:
        """``DMHUB_URL`` (default http://127.0.0.1:8000) and ``DMHUB_TOKEN``."""
        return cls(
            os.environ.get("DMHUB_URL", "http://127.0.0.1:8000"), os.environ.get("DMHUB_TOKEN", ""), **kwargs
        )

    def close(self) -> None:
        self.api.get_httpx_client().close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- the one call path ------------------------------------------------------------------------

    def call(self, operation: Any, *args: Any, **kwargs: Any) -> Any:
        """``operation.sync_detailed(*args, client=…, **kwargs)``'s parsed answer; an error status raises
        :class:`DmhubProblem` (the API's problem document)."""
        response = operation.sync_detailed(*args, client=self.api, **kwargs)
        if int(response.status_code) >= 400:
            raise DmhubProblem.from_response(int(response.status_code), response.content)
        return response.parsed if response.parsed is not None else response.content

    def list_all(self, operation: Any, *args: Any, **kwargs: Any) -> list[Any]:
        """Every item of a list operation: its pages (``items``, ``next`` the offset of the next page) read
        one after the other, 500 rows a request, from ``offset`` (default 0)."""
        offset = int(kwargs.pop("offset", 0))
        kwargs.setdefault("limit", 500)
        out: list[Any] = []
        while True:
            page = self.call(operation, *args, offset=offset, **kwargs)
            out.extend(items(page))
            following = getattr(page, "next_", None)
            if not isinstance(following, int) or following <= offset:
                return out
            offset = following

    def raw(self, operation: Any, *args: Any, **kwargs: Any) -> bytes:
        """The answer's bytes (file downloads); errors as in :meth:`call`. The request is the operation's
        own (``_get_kwargs``) but its answer is not parsed: an export is CSV, MAT, HDF5 or BDF as often as
        the JSON document its OpenAPI schema describes."""
        response = self.api.get_httpx_client().request(**operation._get_kwargs(*args, **kwargs))
        if int(response.status_code) >= 400:
            raise DmhubProblem.from_response(int(response.status_code), response.content)
        return bytes(response.content)

    # --- lookups -----------------------------------------------------------------------------------

    def project_id(self, project: str | uuid.UUID) -> uuid.UUID:
        """A project by id or by its exact name."""
        if _is_uuid(project):
            return _uuid(project)
        found = [p for p in self.list_all(projects_list) if p.name == project]
        if len(found) != 1:
            raise DmhubProblem(404, "Not Found", f"no project named {project!r} (or several)")
        return _uuid(found[0].id)

    def run_id(self, project: str | uuid.UUID, *, run: str, campaign: str | None = None) -> uuid.UUID:
        """A run by id, or by name within ``campaign`` (an id); a run of that name is created if missing."""
        if _is_uuid(run):
            return _uuid(run)
        if campaign is None:
            raise ValueError("a run given by name needs its campaign (an id)")
        pid, cid = self.project_id(project), _uuid(campaign)
        self.call(measurements_campaigns_get, pid, cid)
        for r in self.list_all(measurements_runs_list, pid, cid):
            if r.name == run:
                return _uuid(r.id)
        created = self.call(measurements_runs_create, pid, cid, body=RunCreate.from_dict({"name": run}))
        return _uuid(created.id)

    # --- uploads -----------------------------------------------------------------------------------

    def upload(
        self, path: str | Path, *, project: str | uuid.UUID, run: str | uuid.UUID, campaign: str | None = None
    ) -> list[UploadResult]:
        """Upload a file, or every file of a folder (sorted, hidden files left out, not recursive), into
        the run; each becomes a recording. Stops at the first file the server refuses."""
        root = Path(path)
        files = (
            sorted(p for p in root.iterdir() if p.is_file() and not p.name.startswith("."))
            if root.is_dir()
            else [root]
        )
        if not files:
            raise ValueError(f"{root} holds no file to upload")
        pid = self.project_id(project)
        rid = self.run_id(pid, run=str(run), campaign=campaign)
        return [self.upload_file(f, project=pid, run=rid) for f in files]

    def upload_file(
        self,
        path: str | Path,
        *,
        project: str | uuid.UUID,
        run: str | uuid.UUID,
        upload_id: str | uuid.UUID | None = None,
        part_bytes: int = PART_BYTES,
        ingest: dict[str, Any] | None = None,
    ) -> UploadResult:
        """Upload one file through the resumable protocol: create the upload, send the bytes in parts
        from the server's ``received_bytes`` (after a broken connection: ask again and continue from
        there, up to ``retries`` times in a row), then ingest (``ingest``: ``IngestOptions`` fields such
        as ``fs_hz`` or ``mapping``). ``upload_id`` continues an earlier upload of this file."""
        path = Path(path)
        size = path.stat().st_size
        pid = self.project_id(project)
        if upload_id is None:
            body = UploadCreate.from_dict({"filename": path.name, "size_bytes": size})
            up = self.call(measurements_uploads_create, pid, _uuid(run), body=body)
        else:
            up = self.call(measurements_uploads_get, pid, _uuid(upload_id))
        uid = _uuid(up.id)
        offset = int(up.received_bytes)
        resumed: list[int] = []
        bar = Progress(size, path.name, enabled=self.progress)
        bar.set(offset)
        failures = 0
        try:
            while offset < size:
                part = _Part(path, offset, min(part_bytes, size - offset), bar)
                try:
                    up = self.call(
                        measurements_uploads_append,
                        pid,
                        uid,
                        body=File(payload=part),  # type: ignore[arg-type]  # httpx streams any iterable of bytes
                        upload_offset=offset,
                    )
                    offset = int(up.received_bytes)
                    failures = 0
                    continue
                except (httpx.TransportError, DmhubProblem) as error:
                    retryable = isinstance(error, httpx.TransportError) or error.status in (409, 503)
                    failures += 1
                    if not retryable or failures > self.retries:
                        raise
                finally:
                    part.close()
                time.sleep(min(0.2 * 2**failures, 5.0))
                offset = int(self.call(measurements_uploads_get, pid, uid).received_bytes)
                resumed.append(offset)
                bar.set(offset)
        finally:
            bar.close()
        options = IngestOptions.from_dict(ingest or {})
        recording = self.call(measurements_uploads_ingest, pid, uid, body=options)
        return UploadResult(path=path, upload_id=uid, recording=recording, resumed_from=resumed)

    # --- jobs --------------------------------------------------------------------------------------

    def start(self, project: str | uuid.UUID, kind: str, params: dict[str, Any]) -> Any:
        """Start a job (an analysis: ``kind="spectrum"``, ``params={"recording_id": …}``); the queued
        ``JobRead``."""
        return self.call(jobs_create, self.project_id(project), body=job_body(kind, params))

    def events(
        self, project: str | uuid.UUID, job_id: str | uuid.UUID
    ) -> Iterator[tuple[str, dict[str, Any]]]:
        """The job's Server-Sent Events as (event, data) until its ``end`` event; a broken stream is
        opened again (the server sends the current state first)."""
        pid, jid = self.project_id(project), _uuid(job_id)
        url = f"/api/v1/projects/{pid}/jobs/{jid}/events"
        http = self.api.get_httpx_client()
        failures = 0
        while True:
            try:
                with http.stream("GET", url, timeout=httpx.Timeout(60.0, read=None)) as response:
                    if response.status_code >= 400:
                        raise DmhubProblem.from_response(response.status_code, response.read())
                    for event, data in _sse(response.iter_lines()):
                        failures = 0
                        yield event, data
                        if event == "end":
                            return
                return  # the stream closed without an end: the job is gone
            except httpx.TransportError:
                failures += 1
                if failures > self.retries:
                    raise
                time.sleep(min(0.2 * 2**failures, 5.0))

    def wait(self, project: str | uuid.UUID, job_id: str | uuid.UUID, *, check: bool = True) -> Any:
        """Follow the job's event stream with a progress bar until it has finished; its final ``JobRead``.
        ``check``: raise :class:`JobFailed` unless it succeeded."""
        pid, jid = self.project_id(project), _uuid(job_id)
        bar = Progress(1.0, f"job {str(jid)[:8]}", unit="", enabled=self.progress)
        try:
            for _event, data in self.events(pid, jid):
                bar.set(
                    float(data.get("progress") or 0.0), f"{data.get('status')} {data.get('message') or ''}"
                )
        finally:
            bar.close()
        job = self.call(jobs_get, pid, jid)
        if str(job.status) not in FINISHED:  # the stream ended early (e.g. the server restarted): poll
            while str(job.status) not in FINISHED:
                time.sleep(0.5)
                job = self.call(jobs_get, pid, jid)
        if check and str(job.status) != "succeeded":
            raise JobFailed(job)
        return job

    def analyse(self, project: str | uuid.UUID, kind: str, params: dict[str, Any]) -> Any:
        """Start an analysis and wait for it; the finished ``JobRead`` (``result["analysis_id"]``)."""
        job = self.start(project, kind, params)
        return self.wait(project, job.id)

    # --- models ------------------------------------------------------------------------------------

    def models(
        self,
        project: str | uuid.UUID,
        *,
        state: str | None = None,
        equipment: str | uuid.UUID | None = None,
        requirement_item: str | None = None,
    ) -> list[Any]:
        """The project's models (``ModelRead``); ``state="approved"``: those with an approved version,
        another state: those whose newest version is in it; ``requirement_item`` (``ripple`` …): only the
        models of that item (filtered by the server, ``?requirement_item=``)."""
        from dmhub_api.models import ModelsListRequirementItemType0

        pid = self.project_id(project)
        kwargs: dict[str, Any] = {"equipment_id": _uuid(equipment)} if equipment else {}
        if requirement_item:
            kwargs["requirement_item"] = ModelsListRequirementItemType0(requirement_item)
        found = self.list_all(models_list, pid, **kwargs)
        if state == "approved":
            return [m for m in found if m.approved_version_number is not None]
        if state:
            return [m for m in found if str(m.latest_state) == state]
        return found

    def approved_models(
        self, project: str | uuid.UUID, *, equipment: str | uuid.UUID | None = None
    ) -> list[ApprovedModel]:
        """The current approved version of every model of the project (or of one equipment), with the
        representations as numpy arrays (:meth:`ApprovedModel.arrays`)."""
        pid = self.project_id(project)
        equipment_ids = (
            [_uuid(equipment)] if equipment else [_uuid(e.id) for e in self.list_all(equipment_list, pid)]
        )
        out: list[ApprovedModel] = []
        for eid in equipment_ids:
            out.extend(ApprovedModel(v) for v in self.list_all(reviews_approved_models, pid, eid))
        return out

    def version(
        self, project: str | uuid.UUID, version: str | uuid.UUID, *, model: str | uuid.UUID | None = None
    ) -> Any:
        """A model version (``VersionRead``); without ``model`` it is looked up among the project's models."""
        pid = self.project_id(project)
        mid = _uuid(model) if model else self._model_of(pid, _uuid(version))
        return self.call(models_versions_get, pid, mid, _uuid(version))

    def _model_of(self, pid: uuid.UUID, vid: uuid.UUID) -> uuid.UUID:
        from dmhub_api.api.models import models_versions_list

        for m in self.list_all(models_list, pid):
            if any(_uuid(v.id) == vid for v in self.list_all(models_versions_list, pid, _uuid(m.id))):
                return _uuid(m.id)
        raise DmhubProblem(
            404, "Not Found", f"no model version {vid} in this project (or not visible to you)"
        )

    def export(
        self,
        project: str | uuid.UUID,
        version: str | uuid.UUID,
        *,
        format: str = "json",
        model: str | uuid.UUID | None = None,
        axis: str | None = None,
    ) -> bytes:
        """A version's export file: ``json`` (the ``dmhub.disturbance-model/1`` document), ``csv`` (one
        ``axis``), ``mat`` or ``hdf5``."""
        from dmhub_api.models import ModelsVersionsExportFormat

        if format not in EXPORT_FORMATS:
            raise ValueError(f"format {format!r}: one of {', '.join(sorted(EXPORT_FORMATS))}")
        pid = self.project_id(project)
        mid = _uuid(model) if model else self._model_of(pid, _uuid(version))
        kwargs: dict[str, Any] = {"format_": ModelsVersionsExportFormat(EXPORT_FORMATS[format])}
        if axis:
            kwargs["axis"] = axis
        return self.raw(models_versions_export, pid, mid, _uuid(version), **kwargs)

    def export_document(
        self, project: str | uuid.UUID, version: str | uuid.UUID, *, model: str | uuid.UUID | None = None
    ) -> dict[str, Any]:
        """The version as the JSON document ``dmhub.disturbance-model/1``."""
        doc: dict[str, Any] = json.loads(self.export(project, version, format="json", model=model))
        return doc


def _sse(lines: Iterator[str] | Sequence[str]) -> Iterator[tuple[str, dict[str, Any]]]:
    """(event, JSON data) of a ``text/event-stream``: fields up to each blank line (comments ignored)."""
    event, data = "message", list[str]()
    for line in lines:
        if not line:
            if data:
                yield event, json.loads("\n".join(data))
            event, data = "message", []
        elif line.startswith(":"):
            continue
        else:
            name, _, value = line.partition(":")
            value = value[1:] if value.startswith(" ") else value
            if name == "event":
                event = value
            elif name == "data":
                data.append(value)
    if data:
        yield event, json.loads("\n".join(data))
