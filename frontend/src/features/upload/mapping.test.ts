// @vitest-environment jsdom
import { describe, expect, it } from "vitest";
import type { RawChannel } from "../../api/problem";
import { fieldReasonKey, hasIssues, initialMapping, mappingBody, mappingReducer, placeProblem, placeValidationErrors, reasonKey, validateMapping } from "./mapping";
import { loadDraft, restoredRows, saveDraft, clearDraft } from "./draft";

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
  it("lists every channel, the time column as time, pre-filled with what the server inferred", () => {
    const s = initialMapping(RAW, ["ch1", "ch2"]);
    expect(s.timeKeys).toEqual(["time"]);
    expect(s.rows.map((r) => [r.key, r.name, r.quantity, r.unit, r.axis, r.unresolved])).toEqual([
      ["time", "time", "time", "s", "", false],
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
    expect(s.rows[1]).toMatchObject({ name: "Fx", unit: "N" });
    expect(s.rows[2].skip).toBe(true);
    expect(s.rows[3]).toMatchObject({ name: "Fz", unit: "N" }); // untouched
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
      { key: "time", quantity: "time", unit: "s", skip: false },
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
      ["t", "t"],
      ["Fx (column 2)", "Fx"],
      ["Fx (column 3)", "Fx"],
    ]);
    expect(placeProblem(s, { ...base, code: "duplicate_channel", channel: "Fx" })).toEqual({ rowKey: "Fx (column 3)", field: "name" });
    expect(validateMapping(s)).toEqual({ "Fx (column 3)": { name: "mapping.duplicateName" } });
    s = mappingReducer(s, { type: "set", key: "Fx (column 3)", field: "name", value: "Fx2" });
    expect(hasIssues(validateMapping(s))).toBe(false);
    expect(mappingBody(s).map((m) => [m.key, m.name])).toEqual([
      ["t", undefined],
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
    const e = placeValidationErrors(s, problem(["body", "mapping", 1, "axis"], ["body", "mapping", 3, "name"], ["body", "fs_hz"]));
    expect(e.rows).toEqual({ ch1: { axis: "mapping.invalid.axis" }, "Fz [N]": { name: "mapping.invalid.name" } });
    expect(e.fs).toBe("upload.fsInvalid");
    expect(e.other).toEqual([]);
  });

  it("puts an entry refused as a whole on its row, and what belongs to no field apart", () => {
    const e = placeValidationErrors(s, problem(["body", "mapping", 2], ["body", "mapping", 2, "skip"], ["body", "mapping", 9, "unit"], ["body", "mapping"], ["body", "extra"]));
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
    for (const c of ["needs_mapping", "bad_mapping", "unit_mismatch", "unknown_unit", "duplicate_channel", "bad_channel_name", "no_channels", "missing_sample_rate", "contradictory_sample_rate", "unequal_lengths", "empty_channel"]) {
      expect(reasonKey(c)).toBe(`reason.${c}`);
    }
    expect(reasonKey("nan_values")).toBe("reason.other");
    expect(reasonKey(undefined)).toBe("reason.other");
    expect(fieldReasonKey("unknown_unit")).toBe("fieldReason.unknown_unit");
    expect(fieldReasonKey("bad_mapping")).toBe("fieldReason.row");
  });
});

// The CSV of the issue's journey: "t, a, b, c, d, e, f" (t recognised as time, the others without units).
const SEVEN = [raw("t", { unit: "s", quantity: "time", is_time: true }), ..."abcdef".split("").map((k) => raw(k))];

describe("presets", () => {
  it("Fx…Mz describes the six data columns in order as forces and moments, leaving the time column", () => {
    const s = mappingReducer(initialMapping(SEVEN, ["a", "b", "c", "d", "e", "f"]), { type: "preset", preset: "forces6" });
    expect(s.rows.map((r) => [r.key, r.name, r.quantity, r.unit, r.axis])).toEqual([
      ["t", "t", "time", "s", ""],
      ["a", "Fx", "force", "N", "x"],
      ["b", "Fy", "force", "N", "y"],
      ["c", "Fz", "force", "N", "z"],
      ["d", "Mx", "torque", "N m", "rx"],
      ["e", "My", "torque", "N m", "ry"],
      ["f", "Mz", "torque", "N m", "rz"],
    ]);
    expect(hasIssues(validateMapping(s))).toBe(false);
    expect(mappingBody(s)[0]).toEqual({ key: "t", quantity: "time", unit: "s", skip: false });
    expect(mappingBody(s)[6]).toEqual({ key: "f", name: "Mz", quantity: "torque", unit: "N m", axis: "rz", sensor: null, skip: false });
  });

  it("accelerations describe the first three kept data columns; skipped columns are passed over", () => {
    let s = initialMapping(SEVEN);
    s = mappingReducer(s, { type: "skip", key: "a", skip: true });
    s = mappingReducer(s, { type: "preset", preset: "accel3" });
    expect(s.rows.filter((r) => r.name.startsWith("a") && r.name.length === 2).map((r) => [r.key, r.name, r.unit, r.axis])).toEqual([
      ["b", "ax", "m/s^2", "x"],
      ["c", "ay", "m/s^2", "y"],
      ["d", "az", "m/s^2", "z"],
    ]);
    expect(s.rows.find((r) => r.key === "e")).toMatchObject({ name: "e", unit: "" }); // beyond the preset: untouched
  });
});

describe("a column mapped as time", () => {
  it("takes seconds, loses axis and sensor, and is the one time column (a second is refused)", () => {
    let s = initialMapping([raw("n"), raw("clock", { axis: "x" }), raw("x")]);
    expect(s.timeKeys).toEqual([]);
    s = mappingReducer(s, { type: "set", key: "clock", field: "quantity", value: "time" });
    expect(s.timeKeys).toEqual(["clock"]);
    expect(s.rows[1]).toMatchObject({ quantity: "time", unit: "s", axis: "" });
    s = mappingReducer(s, { type: "set", key: "clock", field: "unit", value: "ms" });
    s = mappingReducer(s, { type: "set", key: "x", field: "unit", value: "N" });
    s = mappingReducer(s, { type: "skip", key: "n", skip: true });
    expect(validateMapping(s)).toEqual({});
    expect(mappingBody(s)).toEqual([
      { key: "n", skip: true },
      { key: "clock", quantity: "time", unit: "ms", skip: false },
      { key: "x", name: "x", quantity: null, unit: "N", axis: null, sensor: null, skip: false },
    ]);
    s = mappingReducer(s, { type: "skip", key: "n", skip: false });
    s = mappingReducer(s, { type: "set", key: "n", field: "quantity", value: "time" });
    expect(validateMapping(s)).toEqual({ clock: { quantity: "mapping.oneTime" } }); // the second in the file's order
    s = mappingReducer(s, { type: "set", key: "n", field: "quantity", value: "" });
    s = mappingReducer(s, { type: "set", key: "clock", field: "unit", value: "V" });
    expect(validateMapping(s).clock).toEqual({ unit: "mapping.timeUnit" });
  });

  it("does not count as a kept data channel", () => {
    let s = initialMapping(SEVEN);
    for (const k of "abcdef") s = mappingReducer(s, { type: "skip", key: k, skip: true });
    expect(validateMapping(s)).toEqual({ a: { row: "mapping.nothingKept" } });
  });
});

describe("the draft of a mapping (a reload of the tab)", () => {
  it("is kept per run in sessionStorage and restores the edits onto the same raw channels only", () => {
    const edited = mappingReducer(initialMapping(SEVEN, ["a"]), { type: "preset", preset: "forces6" });
    saveDraft("run1", { uploadId: "u1", filename: "six.csv", rows: edited.rows, fsText: "" });
    const d = loadDraft("run1")!;
    expect(d.uploadId).toBe("u1");
    expect(loadDraft("run2")).toBeNull();
    const fresh = initialMapping(SEVEN, ["a"]).rows;
    expect(restoredRows(fresh, d).map((r) => r.name)).toEqual(["t", "Fx", "Fy", "Fz", "Mx", "My", "Mz"]);
    expect(restoredRows(fresh, d)[1].unresolved).toBe(true); // what the server says now
    const other = initialMapping([raw("x")]).rows;
    expect(restoredRows(other, d)).toBe(other);
    clearDraft("run1");
    expect(loadDraft("run1")).toBeNull();
    sessionStorage.setItem("dmhub.mapping.run1", "{not json");
    expect(loadDraft("run1")).toBeNull();
  });
});
