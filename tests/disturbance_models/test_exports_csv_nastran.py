"""The one-file CSV (an ``axis`` column; read by ``np.genfromtxt(names=True, delimiter=",")`` and
``pandas.read_csv`` without options) and the NASTRAN bulk data (TABLED1 + RLOAD2/DAREA for lines at a
speed, TABRND1 + RANDPS for PSDs and cross spectra), read back with an independent small-field card parser
written here (pyNastran 1.4.1 would downgrade numpy 2 → 1.26 in the venv, so it is not used): the numbers
equal the model's to the 8-character field's precision."""

from __future__ import annotations

import io
import math
import re
from typing import Any

import numpy as np
import pytest

from dmhub.disturbance_models.export_csv import TABLE_COLUMNS
from dmhub.disturbance_models.nastran import nastran_real
from dmhub.science.cross_spectra import cross_spectral_matrix
from dmhub.science.representations import (
    ContinuousSpectrum,
    HarmonicModel,
    LineSpectrum,
    StatisticsModel,
    representation_from_dict,
)
from tests.disturbance_models.test_versions_api import examples
from tests.disturbance_models.world import World, new_model, new_version, problem_locs

RPM = 2 * math.pi / 60
FX = LineSpectrum(
    axis="Fx",
    unit="N",
    freq_hz=(50.0, 100.0, 163.7),
    amplitude=(0.012, 2.5e-3, 7.77e-5),
    amplitude_meaning="0-p worst window",
    phase_rad=(0.3, -1.0, 3.0),
    labels=("1N", "2N, harmonic", "# cage"),  # a comma and a hash: the CSV must stay readable
)
MZ = LineSpectrum(
    axis="Mz", unit="N m", freq_hz=(50.0, 75.0), amplitude=(1e-4, 3e-6), amplitude_meaning="rms"
)
MY = HarmonicModel(
    axis="My",
    unit="N m",
    h=(1.0, 2.0, 5.42),
    coefficient=(2.4e-6, 1.1e-7, 3.3e-8),
    phase_rad=(0.0, 1.1, -0.4),
    labels=("1N", "2N", "bearing"),
    speed_min_rad_s=0.0,
    speed_max_rad_s=6000 * RPM,
)


def _url(world: World, ids: dict[str, str]) -> str:
    return f"{world.base}/models/{ids['model_id']}/versions/{ids['version_id']}/export"


@pytest.fixture(scope="module")
def lines_model(world: World) -> dict[str, str]:
    model_id = new_model(world, name="lines for NASTRAN")
    v = new_version(world, model_id, {"representations": [FX.to_dict(), MY.to_dict(), MZ.to_dict()]})
    return {"model_id": model_id, "version_id": v["id"]}


@pytest.fixture(scope="module")
def every_kind(world: World) -> dict[str, Any]:
    model_id = new_model(world, name="one CSV of every kind")
    v = new_version(world, model_id, {"representations": [m.to_dict() for m in examples()]})
    return {"model_id": model_id, "version_id": v["id"]}


# --- the one CSV ----------------------------------------------------------------------------------------------


def test_one_csv_with_an_axis_column_reads_with_genfromtxt_without_options(
    world: World, lines_model: dict[str, str]
) -> None:
    r = world.a.get(_url(world, lines_model), params={"format": "csv"})
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    assert 'rel="describedby"' in r.headers["link"] and "format=json" in r.headers["link"]
    text = r.text
    assert not any(line.startswith("#") for line in text.splitlines())
    assert text.splitlines()[0].split(",") == list(TABLE_COLUMNS)
    table = np.genfromtxt(io.StringIO(text), names=True, delimiter=",")
    assert table.dtype.names == TABLE_COLUMNS
    fx = table[table["axis_index"] == 0]
    assert np.array_equal(fx["frequency_hz"], FX.freq_hz) and np.array_equal(fx["value"], FX.amplitude)
    assert np.array_equal(fx["phase_rad"], FX.phase_rad)
    my = table[(table["axis_index"] == 1) & np.isfinite(table["h"])]
    assert np.array_equal(my["h"], MY.h) and np.array_equal(my["value"], MY.coefficient)
    scalars = table[(table["axis_index"] == 1) & np.isnan(table["h"])]
    assert sorted(scalars["value"]) == sorted([0.0, 6000 * RPM])  # speed_min_rad_s, speed_max_rad_s
    mz = table[table["axis_index"] == 2]
    assert np.array_equal(mz["value"], MZ.amplitude) and np.all(np.isnan(mz["phase_rad"]))
    # the string columns, read as text
    rows = np.genfromtxt(io.StringIO(text), names=True, delimiter=",", dtype=None, encoding="utf-8")
    assert list(rows["axis"][:3]) == ["Fx"] * 3 and list(rows["unit"][:3]) == ["N 0-p worst window"] * 3
    assert list(rows["label"][:3]) == ["1N", "2N; harmonic", "No. cage"]
    assert set(rows["unit"][rows["axis"] == "Mz"]) == {"N m rms"}
    # the per-axis layout is still there with axis (the web page's per-axis links use it)
    legacy = world.a.get(_url(world, lines_model), params={"format": "csv", "axis": "Fx"}).text
    assert legacy.startswith("# schema:")
    bad = world.a.get(_url(world, lines_model), params={"format": "csv", "axis": "Fq"})
    assert bad.status_code == 422 and problem_locs(bad.json()) == [["query", "axis"]]


def test_one_csv_reads_with_pandas_without_options(world: World, lines_model: dict[str, str]) -> None:
    pandas = pytest.importorskip("pandas")
    text = world.a.get(_url(world, lines_model), params={"format": "csv"}).text
    frame = pandas.read_csv(io.StringIO(text))
    assert list(frame.columns) == list(TABLE_COLUMNS)
    fx = frame[frame["axis"] == "Fx"]
    assert np.allclose(fx["value"], FX.amplitude, rtol=1e-15, atol=0)
    assert list(fx["label"]) == ["1N", "2N; harmonic", "No. cage"]
    assert list(frame[frame["axis"] == "Mz"]["unit"].unique()) == ["N m rms"]


def test_every_kind_is_in_the_one_csv_with_its_numbers(world: World, every_kind: dict[str, Any]) -> None:
    url = _url(world, every_kind)
    doc = world.a.get(url).json()
    rows = np.genfromtxt(
        io.StringIO(world.a.get(url, params={"format": "csv"}).text),
        names=True,
        delimiter=",",
        dtype=None,
        encoding="utf-8",
    )
    value = rows["value"].astype(float)
    for index, rep in enumerate(doc["representations"]):
        mine = rows["axis_index"] == index
        if not np.any(mine):  # an axis without a single number (a line spectrum with no lines)
            assert rep["kind"] == "line_spectrum" and rep["freq_hz"] == [], rep["axis"]
            continue
        assert set(rows["kind"][mine]) == {rep["kind"]}, rep["axis"]
        got = value[mine]
        kind = rep["kind"]
        if kind == "line_spectrum":
            assert np.array_equal(got, rep["amplitude"])
        elif kind in ("continuous_spectrum", "speed_spectrum"):
            table = rows["quantity"][mine] == rep["form"]
            assert np.array_equal(got[table], np.ravel(rep["values"]))
            if kind == "speed_spectrum":
                speeds = rows["speed_rad_s"][mine][table].astype(float)
                assert np.array_equal(np.unique(speeds), rep["speeds_rad_s"])
            if rep.get("delta_f_hz") is not None:
                assert got[rows["quantity"][mine] == "delta_f_hz"].tolist() == [rep["delta_f_hz"]]
        elif kind == "measured_waveform":
            samples = got[rows["quantity"][mine] == "sample"]
            assert np.array_equal(samples, rep["samples"])
            t = rows["time_s"][mine][rows["quantity"][mine] == "sample"].astype(float)
            assert np.allclose(t, rep["t0_s"] + np.arange(len(samples)) / rep["fs_hz"], rtol=0, atol=1e-15)
        elif kind == "fourier_series":
            q = rows["quantity"][mine]
            assert np.array_equal(got[q == "a_n"], rep["a_n"]) and np.array_equal(got[q == "b_n"], rep["b_n"])
            assert got[q == "a0"].tolist() == [rep["a0"]] and got[q == "period_s"].tolist() == [
                rep["period_s"]
            ]
        elif kind == "statistics":
            q = list(rows["quantity"][mine])
            for name in ("mean", "sigma", "three_sigma", "rms", "zero_to_peak", "peak_to_peak"):
                assert got[q.index(name)] == rep[name]
        elif kind == "sine_series":
            omega = rows["omega_rad_s"][mine].astype(float)
            assert np.array_equal(omega, rep["omega_rad_s"])
            f = rows["frequency_hz"][mine].astype(float)
            assert np.allclose(f, np.array(rep["omega_rad_s"]) / (2 * np.pi), rtol=1e-15)
        assert all(u != "" for u in rows["unit"][mine]), rep["axis"]


# --- NASTRAN: an independent small-field reader ------------------------------------------------------------

_REAL = re.compile(r"^([+-]?(?:\d+\.\d*|\.\d+))(?:[eEdD]?([+-]\d+))?$")


def read_nastran_real(text: str) -> float:
    """A NASTRAN real: a decimal point is required; the exponent letter may be left out (1.2-5)."""
    match = _REAL.match(text.strip())
    assert match, f"not a NASTRAN real: {text!r}"
    mantissa, exponent = match.groups()
    return float(mantissa) * (10.0 ** int(exponent) if exponent else 1.0)


def parse_cards(text: str) -> list[tuple[str, list[str]]]:
    """Small-field cards: field 1 (8 columns) names the card, fields 2–9 (8 columns each) hold data, a line
    whose field 1 is blank continues the card before; ``$`` lines are comments."""
    cards: list[tuple[str, list[str]]] = []
    for line in text.splitlines():
        if line.startswith("$") or line == "ENDDATA":
            continue
        assert len(line) <= 72, f"beyond field 9: {line!r}"
        assert "\t" not in line and "," not in line
        fields = [line[i : i + 8].strip() for i in range(8, 72, 8)]
        if line[:8].strip():
            cards.append((line[:8].strip(), fields))
        else:
            assert cards, "a continuation without a parent"
            cards[-1][1].extend(fields)
    for _, fields in cards:
        while fields and fields[-1] == "":
            fields.pop()
    return cards


def by_name(cards: list[tuple[str, list[str]]], name: str) -> list[list[str]]:
    return [f for n, f in cards if n == name]


def table_points(fields: list[str]) -> tuple[int, list[tuple[str, str]]]:
    """TABLED1/TABRND1: TID, XAXIS, YAXIS, 5 blanks, then x y pairs up to ENDT."""
    assert fields[1:3] == ["LINEAR", "LINEAR"] and fields[3:8] == [""] * 5
    data = fields[8 : fields.index("ENDT")]
    assert len(data) % 2 == 0
    return int(fields[0]), list(zip(data[::2], data[1::2], strict=True))


def last_digit(text: str) -> float:
    """The unit of the last digit an 8-character real holds (1.2345-5 → 1e-9, 314.1593 → 1e-4)."""
    match = _REAL.match(text.strip())
    assert match
    mantissa, exponent = match.groups()
    decimals = len(mantissa.split(".")[1])
    return 10.0 ** ((int(exponent) if exponent else 0) - decimals)


def close8(texts: Any, values: Any) -> bool:
    """Each field reads back within half a unit of its last digit of the value: equal to the format's
    precision (whatever digits 8 characters leave)."""
    texts, values = list(texts), [float(v) for v in values]
    assert len(texts) == len(values)
    return all(
        abs(read_nastran_real(t) - v) <= 0.5 * last_digit(t) * (1 + 1e-9)
        for t, v in zip(texts, values, strict=True)
    )


@pytest.mark.parametrize(
    "value",
    [
        1.0,
        -1.2345678e-5,
        123456789.0,
        0.1 + 0.2,
        1e-300,
        2 / 3,
        -0.5,
        1e10,
        50.0,
        314.159265,
        7.77e-5,
        -9.87654e12,
    ],
)
def test_a_real_fits_eight_characters_with_the_most_digits(value: float) -> None:
    text = nastran_real(value)
    assert len(text) <= 8 and "." in text
    back = read_nastran_real(text)
    assert close8([text], [value])
    exponent = math.floor(math.log10(abs(value)))
    # at least as precise as the plain exponent form with the mantissa digits that fit
    room = 8 - len(f"{'-' if value < 0 else ''}1.{exponent:+d}")
    assert abs(back - value) <= 0.5 * 10.0 ** (exponent - room) * (1 + 1e-9)


def test_lines_at_a_speed_are_tabled1_rload2_darea_with_phases(
    world: World, lines_model: dict[str, str]
) -> None:
    url = _url(world, lines_model)
    r = world.a.get(url, params={"format": "bdf"})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "speed_rpm"]]  # My needs the speed
    r = world.a.get(url, params={"format": "bdf", "speed_rpm": 3000, "grid_id": 1234, "first_id": 500})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("text/plain") and ".bdf" in r.headers["content-disposition"]
    cards = parse_cards(r.text)
    tables = {table_points(f)[0]: table_points(f)[1] for f in by_name(cards, "TABLED1")}
    dareas = {int(f[0]): (int(f[1]), int(f[2]), read_nastran_real(f[3])) for f in by_name(cards, "DAREA")}
    rloads = {int(f[0]): f for f in by_name(cards, "RLOAD2")}
    (dload,) = by_name(cards, "DLOAD")
    assert int(dload[0]) == 500
    (freq,) = by_name(cards, "FREQ")
    omega = 3000 * RPM
    my_freq = [h * omega / (2 * math.pi) for h in MY.h]
    union = sorted({*FX.freq_hz, *MZ.freq_hz, *my_freq})
    assert int(freq[0]) == 500 and close8(freq[1:], union)
    expected = {
        "Fx": (1, FX.freq_hz, FX.amplitude, FX.phase_rad),
        "My": (5, my_freq, [c * omega**2 for c in MY.coefficient], MY.phase_rad),
        "Mz": (6, MZ.freq_hz, [math.sqrt(2) * a for a in MZ.amplitude], None),
    }
    # DLOAD SID S S1 L1 S2 L2 …: every scale 1.0
    loads = [int(v) for v in dload[3::2]]
    assert [read_nastran_real(v) for v in [dload[1], *dload[2::2]]] == [1.0] * (len(loads) + 1)
    assert len(loads) == 3
    seen = set()
    for rload in loads:
        f = rloads[rload]
        grid, dof, scale = dareas[int(f[1])]
        assert grid == 1234 and scale == 1.0 and f[6] == "0"  # TYPE 0: a force/moment load
        axis = next(a for a, e in expected.items() if e[0] == dof)
        seen.add(axis)
        _, f_hz, amp, phase = expected[axis]
        b, p = tables[int(f[4])], tables[int(f[5])]
        assert close8([x for x, _ in b], union) and close8([x for x, _ in p], union)
        # on the union of the lines: this axis's lines where it has them, zero elsewhere
        mine = [any(abs(read_nastran_real(x) - g) <= 1e-4 * g for g in f_hz) for x, _ in b]
        assert close8([y for (_, y), m in zip(b, mine, strict=True) if m], amp)
        assert [read_nastran_real(y) for (_, y), m in zip(b, mine, strict=True) if not m] == [0.0] * (
            len(union) - len(f_hz)
        )
        want = [-90.0] * len(f_hz) if phase is None else [math.degrees(v) - 90.0 for v in phase]
        assert close8([y for (_, y), m in zip(p, mine, strict=True) if m], want)
    assert seen == {"Fx", "My", "Mz"}
    assert "no phases in the model" in r.text and "GRID 1234" in r.text
    assert r.content.isascii() and "?" not in r.text  # a deck is ASCII: no symbol replaced


@pytest.fixture(scope="module")
def psd_model(world: World) -> dict[str, Any]:
    rng = np.random.default_rng(5)
    fs, n = 200.0, 4000
    common = rng.standard_normal(n + 4)
    x = np.stack([(k + 1) * common[4 - k : 4 - k + n] + 0.2 * rng.standard_normal(n) for k in range(3)])
    matrix = cross_spectral_matrix(
        x, fs, channels=("Fx", "Fy", "Mz"), units=("N", "N", "N m"), segment_samples=64
    )
    reps = [
        ContinuousSpectrum(
            axis=a,
            unit=u,
            form="psd",
            freq_hz=tuple(map(float, matrix.freq_hz)),
            values=tuple(map(float, matrix.psd[i])),
        ).to_dict()
        for i, (a, u) in enumerate((("Fx", "N"), ("Fy", "N"), ("Mz", "N m")))
    ]
    nb = ContinuousSpectrum(
        axis="Fz",
        unit="N",
        form="narrowband_rms",
        freq_hz=(1.0, 2.0, 4.0),
        values=(1e-3, 2e-3, 5e-4),
        delta_f_hz=0.5,
    )
    stats = StatisticsModel.from_samples(rng.standard_normal(100), 100.0, axis="Mx", unit="N m")
    model_id = new_model(world, name="PSDs for NASTRAN")
    body = {
        "schema": "dmhub.disturbance-model/1",
        "representations": [*reps, nb.to_dict(), stats.to_dict()],
        "cross_spectra": matrix.to_dict(),
    }
    r = world.a.post(f"{world.base}/models/{model_id}/import-version", json=body)
    assert r.status_code == 201, r.text
    return {"model_id": model_id, "version_id": r.json()["id"], "matrix": matrix, "nb": nb}


def test_psds_are_tabrnd1_randps_with_the_cross_spectra(world: World, psd_model: dict[str, Any]) -> None:
    r = world.a.get(_url(world, psd_model), params={"format": "bdf", "grid_id": 7})
    assert r.status_code == 200, r.text
    cards = parse_cards(r.text)
    assert "not in NASTRAN form: axis Mx is a statistics" in r.text
    tabrnd = {table_points(f)[0]: table_points(f)[1] for f in by_name(cards, "TABRND1")}
    dareas = {int(f[0]): (int(f[1]), int(f[2])) for f in by_name(cards, "DAREA")}
    rloads = {int(f[0]): f for f in by_name(cards, "RLOAD2")}
    randps = by_name(cards, "RANDPS")
    assert {int(f[0]) for f in randps} == {1100}
    matrix = psd_model["matrix"]
    # the subcase of each DOF: the DLOAD it names in the comments is the RLOAD2 with that DOF's DAREA
    subcase_dof = {}
    for line in r.text.splitlines():
        m = re.match(r"\$ SUBCASE (\d+): DLOAD = (\d+)", line)
        if m:
            rload = rloads[int(m.group(2))]
            grid, dof = dareas[int(rload[1])]
            assert grid == 7
            subcase_dof[int(m.group(1))] = dof
    assert sorted(subcase_dof.values()) == [1, 2, 3, 6]
    autos = {subcase_dof[int(f[1])]: f for f in randps if f[1] == f[2]}
    names = {1: 0, 2: 1, 6: 2}
    for dof, i in names.items():
        f = autos[dof]
        assert (read_nastran_real(f[3]), read_nastran_real(f[4])) == (1.0, 0.0)
        points = tabrnd[int(f[5])]
        assert close8([x for x, _ in points], matrix.freq_hz) and close8(
            [y for _, y in points], matrix.psd[i]
        )
    nb = psd_model["nb"]
    points = tabrnd[int(autos[3][5])]
    assert close8([y for _, y in points], np.array(nb.values) ** 2 / nb.delta_f_hz)  # rms²/Δf
    # cross spectra: Re on X = 1, Im on Y = 1, pairs J < K
    cross = [f for f in randps if f[1] != f[2]]
    assert len(cross) == 2 * 3
    for f in cross:
        j, k = subcase_dof[int(f[1])], subcase_dof[int(f[2])]
        assert int(f[1]) < int(f[2])
        i1, i2 = names[j], names[k]
        x, y = read_nastran_real(f[3]), read_nastran_real(f[4])
        texts = [y for _, y in tabrnd[int(f[5])]]
        part = matrix.csd[:, i1, i2].real if (x, y) == (1.0, 0.0) else matrix.csd[:, i1, i2].imag
        assert (x, y) in ((1.0, 0.0), (0.0, 1.0))
        assert close8(texts, part)


def test_what_nastran_cannot_take_is_a_422_that_says_why(world: World, lines_model: dict[str, str]) -> None:
    # My is a harmonic model valid up to 6000 rpm
    r = world.a.get(_url(world, lines_model), params={"format": "bdf", "speed_rpm": 7000})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "speed_rpm"]], r.text
    model_id = new_model(world, name="statistics only")
    stats = StatisticsModel.from_samples(np.linspace(-1, 1, 50), 100.0, axis="Fx", unit="N")
    v = new_version(world, model_id, {"representations": [stats.to_dict()]})
    url = f"{world.base}/models/{model_id}/versions/{v['id']}/export"
    r = world.a.get(url, params={"format": "bdf"})
    assert r.status_code == 422 and "no axis of this version has a NASTRAN form" in r.json()["detail"]
    r = world.a.get(url, params={"format": "bdf", "grid_id": 0})
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "grid_id"]]


def test_a_harmonic_model_read_back_from_bdf_matches_its_science_evaluation(
    world: World, lines_model: dict[str, str]
) -> None:
    """The B(f) of My equals the science's own 0-p lines at the speed (HarmonicModel.to_lines)."""
    text = world.a.get(_url(world, lines_model), params={"format": "bdf", "speed_rpm": 1500}).text
    cards = parse_cards(text)
    dareas = {int(f[0]): int(f[2]) for f in by_name(cards, "DAREA")}
    rload = next(f for f in by_name(cards, "RLOAD2") if dareas[int(f[1])] == 5)
    table = next(table_points(f)[1] for f in by_name(cards, "TABLED1") if int(f[0]) == int(rload[4]))
    lines = representation_from_dict(MY.to_dict()).to_lines(quantity="line_0p", speed_rad_s=1500 * RPM)
    got = [y for _, y in table if read_nastran_real(y) != 0.0]
    assert close8(got, lines.amplitude)
