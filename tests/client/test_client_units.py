"""dmhub_client's pieces without a server: the event-stream parser (the server's own SSE encoding as the
reference), problem documents to DmhubProblem, list answers (plain lists and pages), the approved model's
arrays, the CLI's parameters and its refusal without a token."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from fastapi.sse import ServerSentEvent, format_sse_event

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "clients" / "python"))

from dmhub_client import DmhubProblem, items
from dmhub_client.cli import _param, _parser, main
from dmhub_client.client import ApprovedModel, _sse


def test_the_sse_parser_reads_what_the_server_writes() -> None:
    sent = [
        ServerSentEvent(data={"status": "running", "progress": 0.5}, event="progress", id="1", retry=2000),
        ServerSentEvent(
            data={"status": "succeeded", "progress": 1.0, "message": "a\nb"}, event="end", id="2"
        ),
    ]
    text = "".join(
        format_sse_event(data_str=json.dumps(e.data), event=e.event, id=e.id, retry=e.retry).decode()
        for e in sent
    )
    text = ": keep-alive\n\n" + text
    assert list(_sse(text.splitlines())) == [("progress", sent[0].data), ("end", sent[1].data)]


def test_a_problem_document_becomes_a_typed_error() -> None:
    body = {
        "type": "https://dmhub.dev/problems/validation",
        "title": "Unprocessable Content",
        "status": 422,
        "detail": "1 invalid field",
        "errors": [{"loc": ["body", "params", "overlap"], "msg": "at most 0.95"}],
        "request_id": "abc",
    }
    p = DmhubProblem.from_response(422, json.dumps(body).encode())
    assert (p.status, p.title, p.detail, p.request_id) == (
        422,
        "Unprocessable Content",
        "1 invalid field",
        "abc",
    )
    assert p.errors == body["errors"] and "body.params.overlap: at most 0.95" in str(p)
    plain = DmhubProblem.from_response(502, b"<html>bad gateway</html>", reason="Bad Gateway")
    assert (plain.status, plain.title, plain.detail) == (502, "Bad Gateway", "<html>bad gateway</html>")


def test_items_reads_lists_and_pages() -> None:
    class Page:
        def __init__(self) -> None:
            self.items, self.total, self.next = [1, 2], 2, None

    assert items([3]) == [3] and items(Page()) == [1, 2]
    with pytest.raises(TypeError):
        items({"a": 1})


def test_approved_model_arrays() -> None:
    class Rep:
        def __init__(self, d: dict[str, object]) -> None:
            self.d = d

        def to_dict(self) -> dict[str, object]:
            return self.d

    rep = {
        "axis": "Fx",
        "kind": "speed_spectrum",
        "freq_hz": [1, 2.5],
        "values": [[1, 2], [3, 4]],
        "labels": [],
    }
    version = SimpleNamespace(representations=[Rep(rep)])

    fx = ApprovedModel(version).arrays()["Fx"]
    assert fx["kind"] == "speed_spectrum" and fx["freq_hz"].dtype == np.float64
    np.testing.assert_array_equal(fx["values"], [[1.0, 2.0], [3.0, 4.0]])
    assert fx["labels"].shape == (0,)


def test_cli_params_and_token(capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    assert _param("resolution_hz=0.5") == ("resolution_hz", 0.5)
    assert _param("window=hann") == ("window", "hann")
    assert _param('channels=["Fx"]') == ("channels", ["Fx"])
    after = _parser().parse_args(["models", "--project", "X", "--json", "--state", "approved"])
    before = _parser().parse_args(["--project", "X", "--json", "models", "--state", "approved"])
    assert after == before
    monkeypatch.delenv("DMHUB_TOKEN", raising=False)
    assert main(["--project", "p", "wait", "j"]) == 2
    assert "DMHUB_TOKEN" in capsys.readouterr().err
