"""``GET …/analysis-defaults``: the server's processing defaults per equipment kind and method, the one
source the web interface takes them from (issue #17 replaced the frontend's mirror of defaults.py)."""

from __future__ import annotations

import dataclasses
from typing import get_args

from dmhub.analyses import defaults
from dmhub.analyses.schemas import PARAMS_MODELS
from dmhub.equipment.schemas import EquipmentKind
from dmhub.measurements.schemas import Method
from dmhub.science.windows import COSINE_COEFFICIENTS


def test_every_kind_and_method_answers_the_case_of_defaults_for(bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    reader = bearer_as("viewer")
    url = f"/api/v1/projects/{demo.project_id}/analysis-defaults"
    for kind in get_args(EquipmentKind):
        for method in [*get_args(Method), None]:
            query = {"equipment_kind": kind, **({"method": method} if method else {})}
            r = reader.get(url, params=query)
            assert r.status_code == 200, r.text
            body = r.json()
            expected = dataclasses.asdict(defaults.defaults_for(kind, method))
            expected["band_hz"] = list(expected["band_hz"])
            assert {k: body[k] for k in expected} == expected, (kind, method)
            assert body["equipment_kind"] == kind and body["method"] == method
    # the manual's cases, by hand (§10.1.3.2 air table 0.05 Hz with a linear trend; §10.4 drive 2 s → 2¹³)
    air = reader.get(url, params={"equipment_kind": "reaction_wheel", "method": "air_bearing_1d"}).json()
    assert (air["key"], air["resolution_hz"], air["detrend_order"]) == ("wheel_air", 0.05, 1)
    drive = reader.get(url, params={"equipment_kind": "paddle_drive"}).json()
    assert (drive["segment_s"], drive["zero_pad_pow2"], drive["lowpass_hz"]) == (2.0, True, 250.0)
    assert drive["windows"]["hanning"] == list(COSINE_COEFFICIENTS["hanning"]) == [0.5, 0.5]
    assert drive["averages"] == ["mean", "median", "max-hold"]
    assert drive["params"]["spectrum"] == sorted(PARAMS_MODELS["spectrum"].model_fields)


def test_an_unknown_kind_or_method_is_a_422_naming_it(bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    url = f"/api/v1/projects/{demo.project_id}/analysis-defaults"
    reader = bearer_as("viewer")
    assert reader.get(url).json()["errors"][0]["loc"] == ["query", "equipment_kind"]
    bad = reader.get(url, params={"equipment_kind": "toaster"})
    assert bad.status_code == 422 and bad.json()["errors"][0]["loc"] == ["query", "equipment_kind"]
    bad = reader.get(url, params={"equipment_kind": "cryocooler", "method": "guess"})
    assert bad.status_code == 422 and bad.json()["errors"][0]["loc"] == ["query", "method"]
