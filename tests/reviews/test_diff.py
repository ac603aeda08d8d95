"""The diff of two versions: exactly the changed lines of a line spectrum (one added, one removed, one
amplitude changed, one relabelled, the rest equal), scalar fields, conditions, other arrays, axes added or
removed, the document text, and the overlay figure through the API."""

from __future__ import annotations

import difflib
import math
import uuid
from typing import Any

import pytest

from dmhub.model_documents.models import ModelDocument
from dmhub.science.representations import ContinuousSpectrum, LineSpectrum
from tests.disturbance_models.world import World
from tests.reviews.helpers import SECTION_TEXT, complete_document, lines, new_model, new_version, version_path

# v1: six lines on Fx; v2: 37 Hz removed, 250 Hz added, 120 Hz amplitude changed, 60 Hz relabelled,
# 10, 180 and 300 Hz equal (300 Hz written as 300 + 3e-11 Hz: the same line within round-off, not bit for bit)
V1_FX = lines(
    "Fx",
    (10.0, 37.0, 60.0, 120.0, 180.0, 300.0),
    (0.1, 0.03, 0.02, 0.05, 0.004, 0.001),
    ("1N", "", "a", "2N", "3N", "5N"),
)
V2_FX = lines(
    "Fx",
    (10.0, 60.0, 120.0, 180.0, 250.0, 300.0 + 3e-11),
    (0.1, 0.02, 0.055, 0.004, 0.007, 0.001),
    ("1N", "cage", "2N", "3N", "", "5N"),
)
FZ = lines("Fz", (10.0,), (0.05,))


@pytest.fixture(scope="module")
def two(world: World) -> dict[str, str]:
    model_id = new_model(world, "diffed")
    v1 = new_version(
        world,
        model_id,
        [V1_FX, FZ],
        conditions={"speed_min_rpm": 3000, "speed_max_rpm": 3000, "mode": "constant speed"},
    )
    v2 = new_version(
        world,
        model_id,
        [V2_FX, FZ],
        conditions={"speed_min_rpm": 2900, "speed_max_rpm": 3000, "mode": "constant speed"},
    )
    return {"model": model_id, "v1": v1, "v2": v2}


def _diff(
    world: World, two: dict[str, str], of: str = "v2", against: str = "v1", client: Any = None
) -> dict[str, Any]:
    c = client or world.reviewer
    r = c.get(f"{version_path(world, two['model'], two[of])}/diff", params={"against": two[against]})
    assert r.status_code == 200, r.text
    body: dict[str, Any] = r.json()
    return body


def test_the_diff_lists_exactly_the_changed_lines(world: World, two: dict[str, str]) -> None:
    d = _diff(world, two)
    assert d["from"] == {"version_id": two["v1"], "number": 1}
    assert d["to"] == {"version_id": two["v2"], "number": 2}
    fx, fz = d["axes"]
    assert (fx["axis"], fx["status"], fx["kind_old"], fx["kind_new"]) == (
        "Fx",
        "changed",
        "line_spectrum",
        "line_spectrum",
    )
    assert fx["lines"] == {
        "added": [{"freq_hz": 250.0, "amplitude": 0.007, "label": ""}],
        "removed": [{"freq_hz": 37.0, "amplitude": 0.03, "label": ""}],
        "changed": [
            {
                "freq_hz_old": 60.0,
                "freq_hz_new": 60.0,
                "amplitude_old": 0.02,
                "amplitude_new": 0.02,
                "label": "cage",
                "label_old": "a",
            },
            {
                "freq_hz_old": 120.0,
                "freq_hz_new": 120.0,
                "amplitude_old": 0.05,
                "amplitude_new": 0.055,
                "label": "2N",
                "label_old": "2N",
            },
        ],
        "n_unchanged": 3,  # 10, 180 and 300 Hz (the last equal within round-off only)
    }
    assert V2_FX["freq_hz"][5] != 300.0
    assert fx["fields"] == [] and fx["changed_arrays"] == []
    assert fz == {
        "axis": "Fz",
        "status": "unchanged",
        "kind_old": "line_spectrum",
        "kind_new": "line_spectrum",
        "fields": [],
        "changed_arrays": [],
        "lines": {"added": [], "removed": [], "changed": [], "n_unchanged": 1},
        "unit": "N rms",
    }
    assert fx["unit"] == "N rms"
    assert d["conditions"] == [{"field": "speed_min_rpm", "old": 3000.0, "new": 2900.0}]


def test_the_reverse_diff_swaps_added_and_removed(world: World, two: dict[str, str]) -> None:
    d = _diff(world, two, of="v1", against="v2")
    lines_ = d["axes"][0]["lines"]
    assert [x["freq_hz"] for x in lines_["added"]] == [37.0]
    assert [x["freq_hz"] for x in lines_["removed"]] == [250.0]
    assert [(c["amplitude_old"], c["amplitude_new"]) for c in lines_["changed"]] == [
        (0.02, 0.02),
        (0.055, 0.05),
    ]
    same = _diff(world, two, of="v1", against="v1")
    assert all(a["status"] == "unchanged" for a in same["axes"]) and same["conditions"] == []
    assert all(s["diff"] == "" for s in same["document"])


def test_scalars_other_arrays_and_axes_added_or_removed(world: World) -> None:
    model_id = new_model(world, "kinds changed")
    psd = ContinuousSpectrum(
        axis="Fy", unit="N", form="psd", freq_hz=(1.0, 10.0, 100.0), values=(1e-6, 1e-7, 1e-8)
    ).to_dict()
    psd2 = ContinuousSpectrum(
        axis="Fy",
        unit="N",
        form="psd",
        freq_hz=(1.0, 10.0, 100.0),
        values=(1e-6, 2e-7, 1e-8),
        interpolation="log-log",
    ).to_dict()
    rms = LineSpectrum(
        axis="Mz", unit="N m", freq_hz=(5.0,), amplitude=(1e-3,), amplitude_meaning="rms"
    ).to_dict()
    peak = LineSpectrum(
        axis="Mz", unit="N m", freq_hz=(5.0,), amplitude=(1e-3,), amplitude_meaning="0-p worst window"
    ).to_dict()
    v1 = new_version(world, model_id, [psd, rms, FZ])
    v2 = new_version(world, model_id, [psd2, peak, V1_FX])
    d = _diff(world, {"model": model_id, "v1": v1, "v2": v2})
    axes = {a["axis"]: a for a in d["axes"]}
    assert [a["axis"] for a in d["axes"]] == [
        "Fy",
        "Mz",
        "Fx",
        "Fz",
    ]  # the newer version's order, then removed
    assert axes["Fy"]["status"] == "changed" and axes["Fy"]["lines"] is None
    assert axes["Fy"]["fields"] == [{"field": "interpolation", "old": "linear", "new": "log-log"}]
    assert axes["Fy"]["changed_arrays"] == ["values"]
    assert axes["Mz"]["fields"] == [{"field": "amplitude_meaning", "old": "rms", "new": "0-p worst window"}]
    assert axes["Mz"]["unit"] == "N m 0-p (worst window)"  # the amplitudes' unit, of the newer version
    assert axes["Mz"]["lines"]["n_unchanged"] == 1 and axes["Mz"]["status"] == "changed"
    assert axes["Fx"]["status"] == "added" and axes["Fx"]["kind_old"] is None
    assert (
        len(axes["Fx"]["lines"]["added"]) == 6
        and {"field": "unit", "old": None, "new": "N"} in axes["Fx"]["fields"]
    )
    assert axes["Fz"]["status"] == "removed" and axes["Fz"]["kind_new"] is None
    assert [x["freq_hz"] for x in axes["Fz"]["lines"]["removed"]] == [10.0]


def test_the_document_text_is_diffed_section_by_section(world: World) -> None:
    model_id = new_model(world, "documented")
    v1 = new_version(world, model_id)
    v2 = new_version(world, model_id)
    v3 = new_version(world, model_id)  # no document at all
    complete_document(world, v1)
    usage = SECTION_TEXT["usage"] + "\nAbove 3500 rpm use the v2 lines."
    complete_document(world, v2, usage=usage)
    d = _diff(world, {"model": model_id, "v1": v1, "v2": v2})
    sections = {s["section"]: s["diff"] for s in d["document"]}
    assert list(sections)[:5] == ["title", "overview", "requirements", "representation", "usage"]
    assert sections["overview"] == sections["requirements"] == sections["representation"] == ""
    want = "".join(
        line + "\n"
        for line in difflib.unified_diff(
            SECTION_TEXT["usage"].splitlines(),
            usage.splitlines(),
            fromfile="v1/usage",
            tofile="v2/usage",
            lineterm="",
        )
    )
    assert sections["usage"] == want and "+Above 3500 rpm use the v2 lines." in want
    assert sections["title"].startswith("--- v1/title\n+++ v2/title\n")
    # a version without a document diffs as empty text
    empty = _diff(world, {"model": model_id, "v1": v1, "v3": v3}, of="v3", against="v1")
    removed = {s["section"]: s["diff"] for s in empty["document"]}
    assert all(line.startswith("-") for line in removed["overview"].splitlines()[3:])
    with world.app.state.db.session() as s:
        assert s.query(ModelDocument).filter_by(version_id=uuid.UUID(v3)).count() == 0


def test_against_must_be_a_version_of_the_same_model(world: World, two: dict[str, str]) -> None:
    other_model = new_model(world, "unrelated")
    other = new_version(world, other_model)
    path = f"{version_path(world, two['model'], two['v2'])}/diff"
    for against in (other, str(uuid.uuid4()), "not-a-uuid"):
        r = world.reviewer.get(path, params={"against": against})
        assert r.status_code == 422, r.text
        assert r.json()["errors"][0]["loc"] == ["query", "against"]
    assert world.reviewer.get(path).status_code == 422  # against is required
    assert world.clients["supplier_b"].get(path, params={"against": two["v1"]}).status_code == 404
    assert _diff(world, two, client=world.clients["viewer"])["to"]["number"] == 2


def test_the_overlay_figure(world: World, two: dict[str, str]) -> None:
    path = f"{version_path(world, two['model'], two['v2'])}/diff/figure"
    r = world.a.get(path, params={"against": two["v1"], "f_max_hz": 500})
    assert r.status_code == 200, r.text
    fig = r.json()
    meta = fig["layout"]["meta"]
    assert meta["kind"] == "version-diff" and meta["channels"] == ["Fx", "Fz"]
    assert (meta["from"], meta["to"]) == ("v1", "v2")
    assert meta["units"] == {"x": "Hz", "y": ["N rms", "N rms"]}
    assert meta["from_version_id"] == two["v1"] and meta["not_drawn"] == []
    tips = {
        (t["meta"]["channel"], t["meta"]["version"]): t
        for t in fig["data"]
        if t["meta"]["role"] == "stem-tip"
    }
    assert set(tips) == {("Fx", "from"), ("Fx", "to"), ("Fz", "from"), ("Fz", "to")}
    assert tips[("Fx", "from")]["x"] == [10.0, 37.0, 60.0, 120.0, 180.0, 300.0]
    assert tips[("Fx", "to")]["x"][4] == 250.0 and tips[("Fx", "to")]["y"][2] == 0.055
    assert fig["layout"]["yaxis"]["title"]["text"] == "Amplitude [N rms]"
    assert fig["layout"]["xaxis2"]["title"]["text"] == "Frequency [Hz]"
    assert fig["layout"]["yaxis"]["type"] == "log" and fig["layout"]["xaxis"]["type"] == "linear"


def test_the_overlay_of_a_continuous_spectrum(world: World) -> None:
    model_id = new_model(world, "continuous overlay")
    f = [1.0, 10.0, 100.0]
    v1 = new_version(
        world,
        model_id,
        [ContinuousSpectrum(axis="Fy", unit="N", form="psd", freq_hz=f, values=(1e-6, 1e-7, 1e-8)).to_dict()],
    )
    v2 = new_version(
        world,
        model_id,
        [ContinuousSpectrum(axis="Fy", unit="N", form="psd", freq_hz=f, values=(2e-6, 1e-7, 1e-8)).to_dict()],
    )
    r = world.reviewer.get(
        f"{version_path(world, model_id, v2)}/diff/figure",
        params={"against": v1, "f_min_hz": 1, "f_max_hz": 100, "delta_f_hz": 0.5},
    )
    assert r.status_code == 200, r.text
    fig = r.json()
    traces = {t["meta"]["version"]: t for t in fig["data"]}
    assert set(traces) == {"from", "to"} and all(t["meta"]["role"] == "spectrum" for t in traces.values())
    assert traces["from"]["line"]["dash"] == "dash"
    # narrowband RMS per bin of Δf = 0.5 Hz: sqrt(PSD · Δf) at 1 Hz
    assert math.isclose(traces["to"]["y"][0], math.sqrt(2e-6 * 0.5), rel_tol=1e-12)
    assert math.isclose(traces["from"]["y"][0], math.sqrt(1e-6 * 0.5), rel_tol=1e-12)
    assert (
        fig["layout"]["xaxis"]["type"] == "log"
        and fig["layout"]["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    )
    assert fig["layout"]["meta"]["delta_f_hz"] == 0.5


def test_text_diff_keeps_a_last_line_without_newline_on_its_own_line() -> None:
    from dmhub.reviews.diff import text_diff

    assert text_diff("a\nb", "a\nc", old_name="v1", new_name="v2") == (
        "--- v1\n+++ v2\n@@ -1,2 +1,2 @@\n a\n-b\n+c\n"
    )
    assert text_diff("RW-1", "RW-2", old_name="v1", new_name="v2").splitlines()[-2:] == ["-RW-1", "+RW-2"]
    assert text_diff("same", "same", old_name="v1", new_name="v2") == ""
