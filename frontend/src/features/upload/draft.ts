/**
 * A mapping in progress, kept in the tab's sessionStorage (one per run): which upload waits on the server,
 * the rows as edited and the sample rate typed. A reloaded page finds the upload among the run's pending
 * ones (the server keeps its staged bytes until it is stored, discarded or expires) and reopens the
 * mapping step with these edits, without sending the file again.
 */
import type { MappingRow } from "./mapping";

export interface MappingDraft {
  uploadId: string;
  filename: string;
  rows: MappingRow[];
  fsText: string;
}

export const draftKey = (runId: string): string => `dmhub.mapping.${runId}`;

function storage(): Storage | null {
  try {
    return typeof sessionStorage === "undefined" ? null : sessionStorage;
  } catch {
    return null;
  }
}

export function saveDraft(runId: string, draft: MappingDraft): void {
  try {
    storage()?.setItem(draftKey(runId), JSON.stringify(draft));
  } catch {
    /* storage full or refused: a reload then offers the pending upload without the edits */
  }
}

function isRow(v: unknown): v is MappingRow {
  const r = v as Record<string, unknown>;
  return (
    !!r &&
    typeof r.key === "string" &&
    ["name", "quantity", "unit", "axis", "sensor"].every((f) => typeof r[f] === "string") &&
    typeof r.skip === "boolean"
  );
}

export function loadDraft(runId: string): MappingDraft | null {
  let parsed: unknown;
  try {
    parsed = JSON.parse(storage()?.getItem(draftKey(runId)) ?? "null");
  } catch {
    return null;
  }
  const d = parsed as Record<string, unknown> | null;
  if (!d || typeof d.uploadId !== "string" || !Array.isArray(d.rows) || !d.rows.every(isRow)) return null;
  return {
    uploadId: d.uploadId,
    filename: typeof d.filename === "string" ? d.filename : "",
    rows: d.rows,
    fsText: typeof d.fsText === "string" ? d.fsText : "",
  };
}

export function clearDraft(runId: string): void {
  storage()?.removeItem(draftKey(runId));
}

/** The draft's rows when they describe the same raw channels as ``fresh`` (else the fresh rows). */
export function restoredRows(fresh: MappingRow[], draft: MappingDraft | null): MappingRow[] {
  if (!draft || draft.rows.map((r) => r.key).join("\n") !== fresh.map((r) => r.key).join("\n")) return fresh;
  return fresh.map((r, i) => ({ ...draft.rows[i], unresolved: r.unresolved, nSamples: r.nSamples }));
}
