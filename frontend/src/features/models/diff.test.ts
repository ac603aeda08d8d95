import { describe, expect, it } from "vitest";
import { changeRows, changeText, diffStats, hasChanges, lineCounts, lineRows, parseUnifiedDiff } from "./diff";

describe("unified diff rows", () => {
  it("number the old and new lines and mark + and −", () => {
    const text = "--- v1 overview\n+++ v2 overview\n@@ -1,3 +1,3 @@\n The wheel RW-A.\n-Measured on the Kistler table.\n+Measured on the 6-axis dynamometer.\n Serial 001.\n@@ -10,2 +10,3 @@\n end\n+added line\n+another\n";
    const rows = parseUnifiedDiff(text);
    expect(rows.map((r) => r.kind)).toEqual(["header", "header", "hunk", "context", "del", "add", "context", "hunk", "context", "add", "add"]);
    expect(rows[3]).toEqual({ kind: "context", text: "The wheel RW-A.", oldNo: 1, newNo: 1 });
    expect(rows[4]).toEqual({ kind: "del", text: "Measured on the Kistler table.", oldNo: 2, newNo: null });
    expect(rows[5]).toEqual({ kind: "add", text: "Measured on the 6-axis dynamometer.", oldNo: null, newNo: 2 });
    expect(rows[6]).toEqual({ kind: "context", text: "Serial 001.", oldNo: 3, newNo: 3 });
    expect(rows[8]).toMatchObject({ oldNo: 10, newNo: 10 });
    expect(rows[10]).toMatchObject({ kind: "add", text: "another", newNo: 12 });
    expect(diffStats(rows)).toEqual({ added: 3, removed: 1 });
  });

  it("keep the no-newline marker and treat an empty diff as no rows", () => {
    const rows = parseUnifiedDiff("@@ -1 +1 @@\n-a\n\\ No newline at end of file\n+b\n");
    expect(rows.map((r) => r.kind)).toEqual(["hunk", "del", "note", "add"]);
    expect(parseUnifiedDiff("")).toEqual([]);
  });
});

describe("line-table changes", () => {
  const lines = {
    added: [{ freq_hz: 150, amplitude: 0.01, label: "3N" }],
    removed: [{ freq_hz: 42.5, amplitude: 0.2, label: "" }],
    changed: [{ freq_hz_old: 50, freq_hz_new: 50, amplitude_old: 0.1, amplitude_new: 0.2, label: "1N", label_old: "1N" }],
    n_unchanged: 3,
  };
  it("make one table by frequency with the change in dB", () => {
    const rows = lineRows(lines);
    expect(rows.map((r) => [r.status, r.freqOld, r.freqNew])).toEqual([
      ["removed", 42.5, null],
      ["changed", 50, 50],
      ["added", null, 150],
    ]);
    expect(rows[1].deltaDb).toBeCloseTo(20 * Math.log10(2), 12);
    expect(rows[0].deltaDb).toBeNull();
    expect(rows[0].labelOld).toBe("");
    expect(lineCounts(lines)).toEqual({ added: 1, removed: 1, changed: 1 });
    expect(lineRows(null)).toEqual([]);
  });

  it("show a relabelled line as old → new", () => {
    const [r] = lineRows({ added: [], removed: [], changed: [{ freq_hz_old: 66.6, freq_hz_new: 66.6, amplitude_old: 1, amplitude_new: 1, label: "2N", label_old: "" }], n_unchanged: 0 });
    expect([r.labelOld, r.labelNew, r.deltaDb]).toEqual(["", "2N", 0]);
  });
});

describe("field changes", () => {
  it("print values people can read", () => {
    expect(changeText(null)).toBe("—");
    expect(changeText(3000)).toBe("3000");
    expect(changeText("rms")).toBe("rms");
    expect(changeText([1, 2])).toBe("[1,2]");
    expect(changeText("x".repeat(5))).toBe("xxxxx");
    expect(changeText({ a: "y".repeat(300) }).length).toBe(200);
    expect(changeRows([{ field: "speed_max_rpm", old: 3000, new: 4000 }])).toEqual([{ field: "speed_max_rpm", old: "3000", new: "4000" }]);
  });

  it("tell whether anything differs", () => {
    expect(hasChanges({ conditions: [], axes: [{ status: "unchanged" } as never], document: [{ diff: "" }] })).toBe(false);
    expect(hasChanges({ conditions: [], axes: [{ status: "changed" } as never], document: [] })).toBe(true);
    expect(hasChanges({ conditions: [], axes: [], document: [{ diff: "@@ -1 +1 @@\n-a\n+b\n" }] })).toBe(true);
  });
});
