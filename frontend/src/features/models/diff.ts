/**
 * What the diff page draws from ``GET …/diff?against=`` (issue 9): the document's unified diffs as rows
 * with their kind and old/new line numbers (+ green, − red), the line-table changes of each axis as one
 * table sorted by frequency (added / removed / changed, with the amplitude change in dB), and scalar field
 * changes as old → new.
 */
import type { AxisDiff, ChangedLine, DiffLine, FieldChange } from "./types";

export type DiffRowKind = "header" | "hunk" | "add" | "del" | "context" | "note";

export interface DiffRow {
  kind: DiffRowKind;
  text: string;
  oldNo: number | null;
  newNo: number | null;
}

/** A unified diff (``--- a``, ``+++ b``, ``@@ -l,s +l,s @@``, ``+``/``-``/`` `` lines) as rows. */
export function parseUnifiedDiff(text: string): DiffRow[] {
  const rows: DiffRow[] = [];
  let oldNo = 0;
  let newNo = 0;
  const lines = text.split("\n");
  if (lines.length > 0 && lines[lines.length - 1] === "") lines.pop();
  for (const line of lines) {
    if (line.startsWith("--- ") || line.startsWith("+++ ")) {
      rows.push({ kind: "header", text: line, oldNo: null, newNo: null });
      continue;
    }
    const hunk = /^@@ -(\d+)(?:,\d+)? \+(\d+)(?:,\d+)? @@/.exec(line);
    if (hunk) {
      oldNo = Number(hunk[1]);
      newNo = Number(hunk[2]);
      rows.push({ kind: "hunk", text: line, oldNo: null, newNo: null });
      continue;
    }
    if (line.startsWith("\\")) {
      rows.push({ kind: "note", text: line, oldNo: null, newNo: null });
      continue;
    }
    if (line.startsWith("+")) {
      rows.push({ kind: "add", text: line.slice(1), oldNo: null, newNo: newNo++ });
    } else if (line.startsWith("-")) {
      rows.push({ kind: "del", text: line.slice(1), oldNo: oldNo++, newNo: null });
    } else {
      rows.push({ kind: "context", text: line.startsWith(" ") ? line.slice(1) : line, oldNo: oldNo++, newNo: newNo++ });
    }
  }
  return rows;
}

export function diffStats(rows: readonly DiffRow[]): { added: number; removed: number } {
  return { added: rows.filter((r) => r.kind === "add").length, removed: rows.filter((r) => r.kind === "del").length };
}

export type LineStatus = "added" | "removed" | "changed";

export interface LineRow {
  status: LineStatus;
  freqOld: number | null;
  freqNew: number | null;
  ampOld: number | null;
  ampNew: number | null;
  labelOld: string | null;
  labelNew: string | null;
  /** 20·log10(new/old) for a changed amplitude; null otherwise. */
  deltaDb: number | null;
}

function changedRow(c: ChangedLine): LineRow {
  const ratio = c.amplitude_old > 0 && c.amplitude_new > 0 ? c.amplitude_new / c.amplitude_old : null;
  return {
    status: "changed",
    freqOld: c.freq_hz_old,
    freqNew: c.freq_hz_new,
    ampOld: c.amplitude_old,
    ampNew: c.amplitude_new,
    labelOld: c.label_old,
    labelNew: c.label,
    deltaDb: ratio === null ? null : 20 * Math.log10(ratio),
  };
}

/** One table of a line spectrum's changes, by frequency. */
export function lineRows(lines: AxisDiff["lines"]): LineRow[] {
  if (!lines) return [];
  const rows: LineRow[] = [
    ...lines.added.map((l: DiffLine): LineRow => ({ status: "added", freqOld: null, freqNew: l.freq_hz, ampOld: null, ampNew: l.amplitude, labelOld: null, labelNew: l.label, deltaDb: null })),
    ...lines.removed.map((l: DiffLine): LineRow => ({ status: "removed", freqOld: l.freq_hz, freqNew: null, ampOld: l.amplitude, ampNew: null, labelOld: l.label, labelNew: null, deltaDb: null })),
    ...lines.changed.map(changedRow),
  ];
  const f = (r: LineRow) => r.freqNew ?? r.freqOld ?? 0;
  const order: Record<LineStatus, number> = { removed: 0, changed: 1, added: 2 };
  return rows.sort((a, b) => f(a) - f(b) || order[a.status] - order[b.status]);
}

export function lineCounts(lines: AxisDiff["lines"]): Record<LineStatus, number> {
  return { added: lines?.added.length ?? 0, removed: lines?.removed.length ?? 0, changed: lines?.changed.length ?? 0 };
}

/** A value of a field change as text: numbers as given, null "—", lists and objects as compact JSON. */
export function changeText(value: unknown): string {
  if (value === null || value === undefined || value === "") return "—";
  if (typeof value === "number") return String(value);
  if (typeof value === "string") return value;
  if (typeof value === "boolean") return value ? "true" : "false";
  const json = JSON.stringify(value);
  return json.length > 200 ? `${json.slice(0, 199)}…` : json;
}

export interface ChangeRow {
  field: string;
  old: string;
  new: string;
}

export function changeRows(changes: readonly FieldChange[] | null | undefined): ChangeRow[] {
  return (changes ?? []).map((c) => ({ field: c.field, old: changeText(c.old), new: changeText(c.new) }));
}

/** Does anything differ? (the page says "no differences" instead of empty tables) */
export function hasChanges(diff: { conditions: readonly FieldChange[]; axes: readonly AxisDiff[]; document: readonly { diff: string }[] }): boolean {
  return diff.conditions.length > 0 || diff.axes.some((a) => a.status !== "unchanged") || diff.document.some((d) => d.diff.trim() !== "");
}
