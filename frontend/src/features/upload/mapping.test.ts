import { describe, expect, it } from "vitest";
import type { RawChannel } from "../../api/problem";
import { fieldReasonKey, hasIssues, initialMapping, mappingBody, mappingReducer, placeProblem, placeValidationErrors, reasonKey, validateMapping } from "./mapping";

const raw = (key: string, extra: Partial<RawChannel> = {}): RawChannel => ({
  key,
  name: key,
  unit: null,
  quantity: null,
  axis: null,
  sensor: null,
  n_samples: null,
  dtype: "float64",
  is_time: false,
  fs_hz: null,
  ...extra,
});

// What the server answers for "time,ch1,ch2" (a CSV without units).
const RAW = [raw("time", { unit: "s", quantity: "time", is_time: true }), raw("ch1"), raw("ch2"), raw("Fz [N]", { name: "Fz", unit: "N", quantity: "force", axis: "z" })];

describe("initialMapping", () => {
  it("lists the non-time channels, pre-filled with what the server inferred", () => {
    const s = initialMapping(RAW, ["ch1", "ch2"]);
    expect(s.timeKeys).toEqual(["time"]);
    expect(s.rows.map((r) => [r.key, r.name, r.quantity, r.unit, r.axis, r.unresolved])).toEqual([
      ["ch1", "ch1", "", "", "", true],
      ["ch2", "ch2", "", "", "", true],
      ["Fz [N]", "Fz", "force", "N", "z", false],
    ]);
  });

  it("drops an axis the form does not offer", () => {
    expect(initialMapping([raw("a", { axis: "w" })]).rows[0].axis).toBe("");
  });
});

describe("mappingReducer", () => {
  it("edits one field of one row and skips rows", () => {
    let s = initialMapping(RAW, ["ch1", "ch2"]);
    s = mappingReducer(s, { type: "set", key: "ch1", field: "unit", value: "N" });
    s = mappingReducer(s, { type: "set", key: "ch1", field: "name", value: "Fx" });
    s = mappingReducer(s, { type: "skip", key: "ch2", skip: true });
    expect(s.rows[0]).toMatchObject({ name: "Fx", unit: "N" });
    expect(s.rows[1].skip).toBe(true);
    expect(s.rows[2]).toMatchObject({ name: "Fz", unit: "N" }); // untouched
  });
});

describe("validateMapping", () => {
  it("asks for a unit and a name for every kept channel and refuses duplicate names", () => {
    let s = initialMapping(RAW, ["ch1", "ch2"]);
    expect(validateMapping(s)).toEqual({ ch1: { unit: "mapping.needUnit" }, ch2: { unit: "mapping.needUnit" } });
    s = mappingReducer(s, { type: "set", key: "ch1", field: "unit", value: "N" });
    s = mappingReducer(s, { type: "set", key: "ch1", field: "name", value: "fz" }); // same as Fz, case-folded
    s = mappingReducer(s, { type: "skip", key: "ch2", skip: true });
    const issues = validateMapping(s);
    expect(issues).toEqual({ "Fz [N]": { name: "mapping.duplicateName" } });
    expect(hasIssues(issues)).toBe(true);
    s = mappingReducer(s, { type: "set", key: "ch1", field: "name", value: "Fx" });
    expect(hasIssues(validateMapping(s))).toBe(false);
  });

  it("needs at least one channel kept", () => {
    let s = initialMapping([raw("a")]);
    s = mappingReducer(s, { type: "skip", key: "a", skip: true });
    expect(validateMapping(s)).toEqual({ a: { row: "mapping.nothingKept" } });
  });
});

describe("mappingBody", () => {
  it("sends every channel, empty fields as null, skipped ones as skip", () => {
    let s = initialMapping(RAW, ["ch1", "ch2"]);
    s = mappingReducer(s, { type: "set", key: "ch1", field: "name", value: " Fx " });
    s = mappingReducer(s, { type: "set", key: "ch1", field: "unit", value: "mN" });
    s = mappingReducer(s, { type: "set", key: "ch1", field: "axis", value: "x" });
    s = mappingReducer(s, { type: "skip", key: "ch2", skip: true });
    expect(mappingBody(s)).toEqual([
      { key: "ch1", name: "Fx", quantity: null, unit: "mN", axis: "x", sensor: null, skip: false },
      { key: "ch2", skip: true },
      { key: "Fz [N]", name: "Fz", quantity: "force", unit: "N", axis: "z", sensor: null, skip: false },
    ]);
  });
});

describe("placeProblem", () => {
  const base = { type: "x", title: "t", status: 422 };
  it("puts the server's problem on the row it names, by key or by mapped name, and on the field of its code", () => {
    let s = initialMapping(RAW, ["ch1", "ch2"]);
    s = mappingReducer(s, { type: "set", key: "ch1", field: "name", value: "Fx" });
    expect(placeProblem(s, { ...base, code: "unit_mismatch", channel: "Fx" })).toEqual({ rowKey: "ch1", field: "unit" });
    expect(placeProblem(s, { ...base, code: "unknown_unit", channel: "ch2" })).toEqual({ rowKey: "ch2", field: "unit" });
    expect(placeProblem(s, { ...base, code: "duplicate_channel", channel: "fz" })).toEqual({ rowKey: "Fz [N]", field: "name" });
    expect(placeProblem(s, { ...base, code: "nan_values", channel: "Fx" })).toEqual({ rowKey: "ch1", field: "row" });
    expect(placeProblem(s, { ...base, code: "missing_sample_rate", channel: null })).toEqual({ rowKey: null, field: null });
    expect(placeProblem(s, { ...base, code: "unit_mismatch", channel: "nowhere" })).toEqual({ rowKey: null, field: null });
  });
});

// What the server answers for duplicate_channel.csv ("t [s],Fx [N],Fx [N]"): the repeated header gets keys of its own.
const TWICE = [
  raw("t", { unit: "s", quantity: "time", is_time: true }),
  raw("Fx (column 2)", { name: "Fx", unit: "N", quantity: "force", axis: "x" }),
  raw("Fx (column 3)", { name: "Fx", unit: "N", quantity: "force", axis: "x" }),
];

describe("repeated channel names", () => {
  const base = { type: "x", title: "t", status: 422 };
  it("are two rows with distinct keys; the problem is placed on the last of them, and renaming one clears it", () => {
    let s = initialMapping(TWICE);
    expect(s.rows.map((r) => [r.key, r.name])).toEqual([
      ["Fx (column 2)", "Fx"],
      ["Fx (column 3)", "Fx"],
    ]);
    expect(placeProblem(s, { ...base, code: "duplicate_channel", channel: "Fx" })).toEqual({ rowKey: "Fx (column 3)", field: "name" });
    expect(validateMapping(s)).toEqual({ "Fx (column 3)": { name: "mapping.duplicateName" } });
    s = mappingReducer(s, { type: "set", key: "Fx (column 3)", field: "name", value: "Fx2" });
    expect(hasIssues(validateMapping(s))).toBe(false);
    expect(mappingBody(s).map((m) => [m.key, m.name])).toEqual([
      ["Fx (column 2)", "Fx"],
      ["Fx (column 3)", "Fx2"],
    ]);
  });
});

describe("placeValidationErrors", () => {
  const s = initialMapping(RAW, ["ch1", "ch2"]);
  const problem = (...locs: (string | number)[][]) => ({
    type: "x",
    title: "Invalid request",
    status: 422,
    detail: `${locs.length} invalid field: body.mapping.0.axis`,
    errors: locs.map((loc) => ({ loc, msg: "Input should be 'x', 'y', 'z', 'rx', 'ry' or 'rz'" })),
  });

  it("puts body.mapping.<i>.<field> on the i-th row's field and body.fs_hz on the sample rate", () => {
    const e = placeValidationErrors(s, problem(["body", "mapping", 0, "axis"], ["body", "mapping", 2, "name"], ["body", "fs_hz"]));
    expect(e.rows).toEqual({ ch1: { axis: "mapping.invalid.axis" }, "Fz [N]": { name: "mapping.invalid.name" } });
    expect(e.fs).toBe("upload.fsInvalid");
    expect(e.other).toEqual([]);
  });

  it("puts an entry refused as a whole on its row, and what belongs to no field apart", () => {
    const e = placeValidationErrors(s, problem(["body", "mapping", 1], ["body", "mapping", 1, "skip"], ["body", "mapping", 9, "unit"], ["body", "mapping"], ["body", "extra"]));
    expect(e.rows).toEqual({ ch2: { row: "mapping.invalid.row" } });
    expect(e.other).toEqual(["mapping.invalid.other"]);
  });

  it("has nothing to say about an answer without errors", () => {
    expect(placeValidationErrors(s, null)).toEqual({ rows: {}, fs: null, other: [] });
    expect(placeValidationErrors(s, { type: "x", title: "t", status: 422, code: "unknown_unit", channel: "ch1" })).toEqual({ rows: {}, fs: null, other: [] });
  });
});

describe("reason keys", () => {
  it("name every code a mapping can fix, and fall back for the others", () => {
    for (const c of ["needs_mapping", "bad_mapping", "unit_mismatch", "unknown_unit", "duplicate_channel", "bad_channel_name", "no_channels", "missing_sample_rate"]) {
      expect(reasonKey(c)).toBe(`reason.${c}`);
    }
    expect(reasonKey("nan_values")).toBe("reason.other");
    expect(reasonKey(undefined)).toBe("reason.other");
    expect(fieldReasonKey("unknown_unit")).toBe("fieldReason.unknown_unit");
    expect(fieldReasonKey("bad_mapping")).toBe("fieldReason.row");
  });
});
