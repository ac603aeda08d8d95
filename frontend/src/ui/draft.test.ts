import { describe, expect, it } from "vitest";
import { DRAFT_MAX_AGE_MS, clearDraft, readDraft, writeDraft } from "./draft";

function memory() {
  const m = new Map<string, string>();
  return { getItem: (k: string) => m.get(k) ?? null, setItem: (k: string, v: string) => void m.set(k, v), removeItem: (k: string) => void m.delete(k), m };
}

describe("drafts of unsent text", () => {
  it("keep what was typed until it is sent", () => {
    const s = memory();
    writeDraft("comment.v1", "Fx line at 4.4 Hz looks high", s, 1000);
    expect(readDraft("comment.v1", s, 2000)).toBe("Fx line at 4.4 Hz looks high");
    expect(readDraft("comment.v2", s, 2000)).toBe("");
    clearDraft("comment.v1", s);
    expect(readDraft("comment.v1", s, 2000)).toBe("");
  });
  it("forget an emptied field, an old draft and what is not theirs", () => {
    const s = memory();
    writeDraft("c", "x", s, 0);
    writeDraft("c", "   ", s, 1);
    expect(s.m.size).toBe(0);
    writeDraft("c", "x", s, 0);
    expect(readDraft("c", s, DRAFT_MAX_AGE_MS + 1)).toBe("");
    s.setItem("dmhub.draft.c", "not json");
    expect(readDraft("c", s)).toBe("");
    expect(readDraft("c", null)).toBe("");
  });
});
