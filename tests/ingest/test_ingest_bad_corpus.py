"""Every broken input in tests/data/bad/ is refused with its IngestError code and a detail naming the
problem (the same corpus is later sent through the HTTP upload; tests/data/README.md describes it)."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest

from dmhub.ingest import ERROR_CODES, ChannelMapping, IngestError, open_recording

BAD = Path(__file__).resolve().parents[2] / "tests/data/bad"
README = BAD.parent / "README.md"

# (file, expected code, phrase the detail must contain, keyword arguments of open_recording)
CORPUS: list[tuple[str, str, str, dict[str, Any]]] = [
    ("bad..name.csv", "unsafe_filename", "contains '..'", {}),
    ("bad_number.csv", "bad_number", "line 3, column 'Fx': 'abc' is not a number", {}),
    ("bomb_char.mat", "too_large", "char variable 'notes' declares 200,000,000 bytes", {}),
    ("bomb_fill_value.h5", "decompression_bomb", "only 0 of its 763 chunks written", {}),
    ("bomb_npy_shape.npz", "decompression_bomb", "member holds only 80 bytes", {}),
    ("bomb_num_pts.uff", "decompression_bomb", "declares 1,000,000,000 points", {}),
    ("binary.csv", "corrupt_file", "unrecognised binary data", {}),
    ("blank_line_inside.csv", "corrupt_file", "line 3 is empty but data follow it", {}),
    ("canonical_future_version.h5", "unsupported_format", "version 99 is not supported", {}),
    ("complex.npz", "not_time_data", "array 'H' is complex", {}),
    ("contradictory_sample_rate.csv", "contradictory_sample_rate", "500 Hz", {}),
    (
        "contradictory_sample_rate.tdms",
        "contradictory_sample_rate",
        "'Fx' is sampled at 1000 Hz but 'Fy' at 500 Hz",
        {},
    ),
    ("duplicate_channel.csv", "duplicate_channel", "two channels are named 'Fx'", {}),
    ("empty.csv", "corrupt_file", "the file is empty", {}),
    ("empty_channel.csv", "empty_channel", "channel 'Fz' has no values", {}),
    ("external_link.h5", "unsafe_file", "external link", {}),
    ("garbage.tdms", "corrupt_file", "version 0", {}),
    ("hdf5_named.csv", "format_mismatch", "rename it to .h5", {}),
    ("header_only.csv", "empty_channel", "no data rows", {}),
    ("inf_values.csv", "inf_values", "channel 'Fx' has 1 infinite value (first at sample 1", {}),
    ("missing_sample_rate.csv", "missing_sample_rate", "no sample rate", {}),
    ("missing_sample_rate.tdms", "missing_sample_rate", "no sample rate", {}),
    ("missing_values.csv", "missing_values", "channel 'Fx' has 1 empty field(s) (first at line 3)", {}),
    ("nan_values.csv", "nan_values", "channel 'Fz' has 3 NaN values (first at samples 1, 2, 4", {}),
    ("needs_mapping.csv", "needs_mapping", "3 channel(s) have no name or unit", {}),
    (
        "needs_mapping.csv",
        "unit_mismatch",
        "'Fx' is a force but its unit 'V' measures voltage",
        {
            "fs_hz": 100.0,
            "mapping": [
                ChannelMapping("column 1", name="Fx", quantity="force", unit="V"),
                ChannelMapping("column 2", skip=True),
                ChannelMapping("column 3", skip=True),
            ],
        },
    ),
    ("needs_mapping.csv", "bad_mapping", "not in the file", {"mapping": [ChannelMapping("Fx", unit="N")]}),
    ("no_header.mat", "corrupt_file", "not a MATLAB .mat file", {}),
    ("non_uniform_time.csv", "non_uniform_time", "not uniform", {}),
    ("not_a_uff.uff", "format_mismatch", "says a UFF file but the content is a text table", {}),
    ("pickle_object.npz", "unsafe_file", "pickle", {}),
    ("psd_not_time.uff", "not_time_data", "power spectral density", {}),
    ("spectrum_only.h5", "not_time_data", "only complex datasets", {}),
    ("spreadsheet.xlsx", "unsupported_format", "'.xlsx' is not supported", {}),
    ("text_named.h5", "format_mismatch", "rename it to .csv", {}),
    ("time_not_increasing.csv", "non_uniform_time", "time does not increase at sample 2 (line 4)", {}),
    ("too_large.csv", "too_large", "more than the limit of 200 bytes", {"max_bytes": 200}),
    ("too_many_fields.csv", "corrupt_file", "line 3 has 3 fields but the header has 2", {}),
    ("truncated.csv", "truncated_file", "looks cut off", {}),
    ("truncated.h5", "truncated_file", "truncated", {}),
    ("truncated.mat", "truncated_file", "ends too early", {}),
    ("truncated.npz", "truncated_file", "cannot be opened", {}),
    ("truncated.tdms", "truncated_file", "the file is truncated", {}),
    ("unequal_lengths.csv", "unequal_lengths", "channel 'Fz' has 2 values but 'Fx' has 4", {}),
    ("unequal_lengths.h5", "unequal_lengths", "'/Fy' has 6 samples but '/Fx' has 8", {}),
    ("unequal_lengths.npz", "unequal_lengths", "'Fy' has 7 samples but 'Fx' has 8", {}),
    ("unknown_unit.csv", "unknown_unit", "unit 'furlong'", {}),
    ("unterminated.uff", "truncated_file", "no closing '    -1' line", {}),
    ("utf16.csv", "unsupported_format", "UTF-16", {}),
]


def _ids() -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for name, code, _, _ in CORPUS:
        seen[name] = seen.get(name, 0) + 1
        out.append(f"{name}-{code}")
    return out


@pytest.mark.parametrize("name, code, phrase, kwargs", CORPUS, ids=_ids())
def test_broken_input_is_refused(name, code, phrase, kwargs):
    path = BAD / name
    assert path.is_file(), f"corpus file {name} is missing; run tests/data/make_bad_corpus.py"
    assert path.stat().st_size < 8192, f"{name} should be tiny"
    with pytest.raises(IngestError) as err:
        rec = open_recording(path, filename=name, **kwargs)
        rec.validate(max_samples=2)  # the streaming checks, across block boundaries
    e = err.value
    assert e.code == code, f"{name}: got {e.code}: {e.detail}"
    assert phrase in e.detail, e.detail
    assert e.file is not None and name[:20] in e.detail, "the detail must name the file"
    assert e.code in ERROR_CODES


def test_corpus_is_large_and_covers_the_codes():
    files = {p.name for p in BAD.iterdir() if p.is_file() and p.name != ".gitattributes"}
    assert len(files) >= 25
    assert files == {name for name, *_ in CORPUS}, "every corpus file is in the table and vice versa"
    covered = {code for _, code, _, _ in CORPUS}
    for code in (
        "nan_values",
        "unequal_lengths",
        "unknown_unit",
        "non_uniform_time",
        "missing_sample_rate",
        "contradictory_sample_rate",
        "empty_channel",
        "duplicate_channel",
        "unsupported_format",
        "corrupt_file",
        "truncated_file",
        "unsafe_filename",
        "needs_mapping",
        "too_large",
        "decompression_bomb",
    ):
        assert code in covered, code


def test_readme_describes_every_corpus_file():
    text = README.read_text(encoding="utf-8")
    rows = dict(re.findall(r"^\| `([^`]+)` \| `([a-z_]+)`", text, flags=re.M))
    for name, code, _, kwargs in CORPUS:
        if not kwargs or name == "too_large.csv":
            assert rows.get(name) == code, f"README row for {name} should give {code}"
