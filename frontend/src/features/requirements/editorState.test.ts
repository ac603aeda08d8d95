import { describe, expect, it } from "vitest";
import { currentIndices, editorReducer, initialEditorState, nextSegment, visibleErrors, type EditorAction, type EditorState, type Evaluation } from "./editorState";
import { newAxis, newPowerLaw, newRequirementForm, newTable, type PowerLawRow, type RequirementForm, type TableRow } from "./envelopeForm";

/** A state as the editor starts on a saved set: one line "specification" with the axis Fx. */
function start(form: RequirementForm = newRequirementForm()): EditorState {
  return initialEditorState(form, "TYPE-M", "2026-01-02T03:04:05Z");
}

function run(state: EditorState, ...actions: EditorAction[]): EditorState {
  return actions.reduce(editorReducer, state);
}

function deepFreeze<T>(v: T): T {
  if (typeof v === "object" && v !== null) {
    Object.values(v).forEach(deepFreeze);
    Object.freeze(v);
  }
  return v;
}

const EVALUATION: Evaluation = { lines: [{ name: "specification", axes: [{ axis: "Fx", unit: "N", band_hz: [10, 200], continuous: true, description: "", joins: [] }] }], figure: null };

describe("editorReducer: edits", () => {
  it("starts clean, on the first line and axis, with the saved title and time", () => {
    const s = start();
    expect(s).toMatchObject({ dirty: false, lineIndex: 0, axisIndex: 0, title: "TYPE-M", savedAt: "2026-01-02T03:04:05Z", status: "pending", submitted: false, saving: false });
  });

  it("marks the form dirty and drops the last save's field problems on every edit", () => {
    const s = { ...start(), saveErrors: { name: "taken" } };
    const next = editorReducer(s, { type: "setFields", patch: { name: "TYPE-M (copy)" } });
    expect(next.form.name).toBe("TYPE-M (copy)");
    expect(next.dirty).toBe(true);
    expect(next.saveErrors).toEqual({});
  });

  it("edits the line and the axis shown, and a segment of that axis", () => {
    const s = run(
      start(),
      { type: "updateLine", patch: { name: "operational" } },
      { type: "updateAxis", patch: { kind: "psd", unit: "N" } },
      { type: "updateSegment", index: 0, patch: { c: "4e-5", p: "2" } },
    );
    const line = s.form.lines[0];
    expect(line.name).toBe("operational");
    expect(line.axes[0]).toMatchObject({ axis: "Fx", kind: "psd", unit: "N" });
    expect(line.axes[0].segments[0]).toMatchObject({ kind: "power_law", c: "4e-5", p: "2" });
  });

  it("does not change the state it is given (a pure function)", () => {
    const s = deepFreeze(start());
    const before = JSON.stringify(s);
    run(s, { type: "addLine", name: "line 2" }, { type: "addAxis" }, { type: "updateSegment", index: 0, patch: { fMax: "300" } }, { type: "copyToSameUnit" });
    editorReducer(s, { type: "addSegment", kind: "table" });
    expect(JSON.stringify(s)).toBe(before);
  });

  it("changes a segment's kind in place, keeping its row key", () => {
    const s = start();
    const key = s.form.lines[0].axes[0].segments[0].key;
    const next = editorReducer(s, { type: "convertSegment", index: 0, kind: "table" });
    const row = next.form.lines[0].axes[0].segments[0];
    expect(row.kind).toBe("table");
    expect(row.key).toBe(key);
  });

  it("adds rows continuing after the axis's last band end, and removes them", () => {
    // the new form's power law ends at 200 Hz
    let s = run(start(), { type: "addSegment", kind: "power_law" }, { type: "addSegment", kind: "table" });
    const [, law, table] = s.form.lines[0].axes[0].segments as [PowerLawRow, PowerLawRow, TableRow];
    expect(law).toMatchObject({ kind: "power_law", fMin: "200", fMax: "400", includeMin: false });
    expect(table).toMatchObject({ kind: "table", freqs: "400, 4000", includeMin: false });
    s = editorReducer(s, { type: "removeSegment", index: 1 });
    expect(s.form.lines[0].axes[0].segments.map((r) => r.kind)).toEqual(["power_law", "table"]);
  });

  it("starts a new row at 10 Hz, closed at its start, on an axis without a power law", () => {
    const axis = newAxis("Fx", { segments: [newTable()] });
    expect(nextSegment(axis, "power_law")).toMatchObject({ fMin: "10", fMax: "20", includeMin: true });
    expect(nextSegment(axis, "table")).toMatchObject({ freqs: "10, 100", includeMin: true });
    // a band end that does not parse yet is skipped
    const typing = newAxis("Fx", { segments: [newPowerLaw({ fMax: "1e" }), newPowerLaw({ fMax: "50" })] });
    expect(nextSegment(typing, "power_law")).toMatchObject({ fMin: "50", fMax: "100" });
  });
});

describe("editorReducer: lines and axes", () => {
  it("adds a line as a copy of the one shown, with fresh keys, and shows it", () => {
    const s = run(start(), { type: "updateAxis", patch: { unit: "mN" } }, { type: "addLine", name: "line 2" });
    expect(s.form.lines.map((l) => l.name)).toEqual(["specification", "line 2"]);
    expect(s.lineIndex).toBe(1);
    const [a, b] = s.form.lines;
    expect(b.axes[0].unit).toBe("mN");
    expect(b.key).not.toBe(a.key);
    expect(b.axes[0].key).not.toBe(a.axes[0].key);
    expect(b.axes[0].segments[0].key).not.toBe(a.axes[0].segments[0].key);
  });

  it("removes the line shown and shows the one before; the last line stays", () => {
    const one = start();
    expect(editorReducer(one, { type: "removeLine" })).toBe(one);
    const s = run(one, { type: "addLine", name: "line 2" }, { type: "addLine", name: "line 3" }, { type: "selectLine", index: 1 }, { type: "removeLine" });
    expect(s.form.lines.map((l) => l.name)).toEqual(["specification", "line 3"]);
    expect(s.lineIndex).toBe(0);
  });

  it("adds the next free axis name with the unit its name suggests, and shows it", () => {
    let s = run(start(), { type: "addAxis" });
    expect(s.form.lines[0].axes.map((a) => [a.axis, a.unit])).toEqual([
      ["Fx", "N"],
      ["Fy", "N"],
    ]);
    expect(s.axisIndex).toBe(1);
    s = run(s, { type: "addAxis" }, { type: "addAxis" });
    expect(s.form.lines[0].axes.map((a) => [a.axis, a.unit])).toEqual([
      ["Fx", "N"],
      ["Fy", "N"],
      ["Fz", "N"],
      ["Mx", "N m"],
    ]);
  });

  it("removes the axis shown and shows the one before; the last axis stays", () => {
    const one = start();
    expect(editorReducer(one, { type: "removeAxis" })).toBe(one);
    const s = run(one, { type: "addAxis" }, { type: "addAxis" }, { type: "removeAxis" });
    expect(s.form.lines[0].axes.map((a) => a.axis)).toEqual(["Fx", "Fy"]);
    expect(s.axisIndex).toBe(1);
  });

  it("shows the last line or axis when the pick is past the end", () => {
    const s = run(start(), { type: "addAxis" }, { type: "addAxis" }, { type: "addLine", name: "two" });
    // the new line is a copy of the first (three axes); the pick of axis 2 stays when showing line 0
    expect(currentIndices(s)).toEqual({ li: 1, ai: 2 });
    expect(currentIndices({ ...s, lineIndex: 7, axisIndex: 9 })).toEqual({ li: 1, ai: 2 });
  });

  it("copies the axis's segments to the axes in the same unit and says which; another axis hides the message", () => {
    let s = run(start(), { type: "addAxis" }, { type: "addAxis" }, { type: "addAxis" }, { type: "selectAxis", index: 0 });
    s = run(s, { type: "updateSegment", index: 0, patch: { c: "7" } }, { type: "copyToSameUnit" });
    expect(s.copiedTo).toEqual(["Fy", "Fz"]);
    const axes = s.form.lines[0].axes;
    expect(axes.map((a) => (a.segments[0] as PowerLawRow).c)).toEqual(["7", "7", "7", "1"]);
    expect(s.dirty).toBe(true);
    // an edit on the same axis keeps the message, picking the same axis again too
    expect(run(s, { type: "updateAxis", patch: { deltaF: "2" } }, { type: "selectAxis", index: 0 }).copiedTo).toEqual(["Fy", "Fz"]);
    expect(editorReducer(s, { type: "selectAxis", index: 1 }).copiedTo).toBeNull();
    expect(editorReducer(s, { type: "addLine", name: "two" }).copiedTo).toBeNull();
  });
});

describe("editorReducer: the live preview", () => {
  it("keeps the last good plot while the form is invalid or the server refuses it", () => {
    let s = run(start(), { type: "previewPending" }, { type: "previewOk", evaluation: EVALUATION });
    expect(s).toMatchObject({ status: "ok", evaluation: EVALUATION, evalErrors: {}, evalProblem: null });
    s = editorReducer(s, { type: "previewInvalid" });
    expect(s.status).toBe("invalid");
    expect(s.evaluation).toBe(EVALUATION);
    s = editorReducer(s, { type: "previewRejected", errors: { "lines.0.axes.0.segments.0.c": "must be > 0" } });
    expect(s).toMatchObject({ status: "invalid", evaluation: EVALUATION, evalErrors: { "lines.0.axes.0.segments.0.c": "must be > 0" } });
  });

  it("shows another failure as a problem, and a later answer clears it", () => {
    const failure = new Error("offline");
    let s = run(start(), { type: "previewFailed", problem: failure });
    expect(s).toMatchObject({ status: "error", evalProblem: failure });
    s = editorReducer(s, { type: "previewOk", evaluation: EVALUATION });
    expect(s).toMatchObject({ status: "ok", evalProblem: null });
  });
});

describe("editorReducer: saving", () => {
  it("marks the first submit, and a blocked save names the missing name", () => {
    const s = run({ ...start(), saveError: new Error("before") }, { type: "submit" }, { type: "saveBlocked", nameError: "Required" });
    expect(s).toMatchObject({ submitted: true, saveError: null, saveErrors: { name: "Required" }, saving: false });
    // blocked for another reason: the field problems shown stay as they were
    const other = { ...start(), saveErrors: { source: "too long" } };
    expect(editorReducer(other, { type: "saveBlocked", nameError: null })).toBe(other);
  });

  it("a saved set replaces the form, the title and the time and is clean", () => {
    const savedForm = { ...newRequirementForm(), name: "TYPE-M rev B" };
    const s = run(start(), { type: "setFields", patch: { name: "TYPE-M rev B" } }, { type: "saveStart" });
    expect(s.saving).toBe(true);
    const done = editorReducer(s, { type: "saved", form: savedForm, title: "TYPE-M rev B", savedAt: "2026-02-03T00:00:00Z" });
    expect(done).toMatchObject({ saving: false, dirty: false, title: "TYPE-M rev B", savedAt: "2026-02-03T00:00:00Z" });
    expect(done.form).toBe(savedForm);
    expect(run(s, { type: "created" })).toMatchObject({ saving: false, dirty: false });
  });

  it("a failed save keeps the edits and shows the server's problems (or keeps the shown ones without any)", () => {
    const s = run(start(), { type: "setFields", patch: { name: "dup" } }, { type: "saveStart" });
    const conflict = run(s, { type: "saveFailed", error: "409", errors: { name: "a set of this name exists" } });
    expect(conflict).toMatchObject({ saving: false, dirty: true, saveError: "409", saveErrors: { name: "a set of this name exists" } });
    const network = run(conflict, { type: "saveStart" }, { type: "saveFailed", error: "offline", errors: null });
    expect(network.saveErrors).toEqual({ name: "a set of this name exists" });
    expect(network.saveError).toBe("offline");
  });
});

describe("visibleErrors", () => {
  const message = (p: string) => `«${p}»`;
  it("merges the preview's and the save's problems with the client's, translated", () => {
    const shown = visibleErrors({ evalErrors: { a: "server a" }, saveErrors: { b: "server b" }, submitted: false }, { c: "notNumber" }, message);
    expect(shown).toEqual({ a: "server a", b: "server b", c: "«notNumber»" });
  });

  it("shows a missing name only once save was pressed; the client's check wins over the server's", () => {
    expect(visibleErrors({ evalErrors: {}, saveErrors: {}, submitted: false }, { name: "required" }, message)).toEqual({});
    expect(visibleErrors({ evalErrors: { x: "old" }, saveErrors: {}, submitted: true }, { name: "required", x: "notNumber" }, message)).toEqual({ name: "«required»", x: "«notNumber»" });
  });
});
