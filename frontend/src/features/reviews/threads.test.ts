import { describe, expect, it } from "vitest";
import { anchorKey } from "./anchors";
import { buildThreads, lastActivity, threadAnchors, threadCounts, visibleThreads } from "./threads";
import type { CommentBase, CommentThread } from "../models/types";

const c = (id: string, at: string, extra: Partial<CommentBase> = {}): CommentBase => ({
  id,
  body: id,
  anchor: null,
  author: { id: "u1", display_name: "Rei" },
  created_at: at,
  updated_at: at,
  resolved_at: null,
  parent_id: null,
  ...extra,
});

describe("threads", () => {
  it("nest a flat list by parent, oldest first, replies oldest first", () => {
    const flat = [
      c("r2", "2026-01-01T10:05:00Z", { parent_id: "t1" }),
      c("t2", "2026-01-01T11:00:00Z"),
      c("t1", "2026-01-01T10:00:00Z", { anchor: { kind: "axis", axis: "Mx" } }),
      c("r1", "2026-01-01T10:01:00Z", { parent_id: "t1" }),
    ];
    const threads = buildThreads(flat);
    expect(threads.map((t) => t.id)).toEqual(["t1", "t2"]);
    expect(threads[0].replies.map((r) => r.id)).toEqual(["r1", "r2"]);
    expect(lastActivity(threads[0])).toBe("2026-01-01T10:05:00Z");
  });

  it("take the server's nested threads as they are, and keep an orphan reply", () => {
    const nested: CommentThread[] = [{ ...c("t1", "2026-01-02T00:00:00Z"), replies: [c("r2", "2026-01-02T02:00:00Z", { parent_id: "t1" }), c("r1", "2026-01-02T01:00:00Z", { parent_id: "t1" })] }];
    const threads = buildThreads([...nested, c("lost", "2026-01-03T00:00:00Z", { parent_id: "gone" })]);
    expect(threads.map((t) => t.id)).toEqual(["t1", "lost"]);
    expect(threads[0].replies.map((r) => r.id)).toEqual(["r1", "r2"]);
  });

  it("count, filter and order open threads before resolved ones", () => {
    const threads = buildThreads([
      { ...c("a", "2026-01-01T00:00:00Z", { resolved_at: "2026-01-02T00:00:00Z", anchor: { kind: "axis", axis: "Mx" } }), replies: [c("a1", "2026-01-01T01:00:00Z", { parent_id: "a" })] },
      { ...c("b", "2026-01-01T02:00:00Z", { anchor: { kind: "frequency_range", f_min_hz: 100, f_max_hz: 200 } }), replies: [] },
      { ...c("d", "2026-01-01T03:00:00Z", { anchor: { kind: "axis", axis: "Mx" } }), replies: [] },
    ]);
    expect(threadCounts(threads)).toEqual({ open: 2, resolved: 1, comments: 4 });
    expect(visibleThreads(threads, "all").map((t) => t.id)).toEqual(["b", "d", "a"]);
    expect(visibleThreads(threads, "open").map((t) => t.id)).toEqual(["b", "d"]);
    expect(visibleThreads(threads, "resolved").map((t) => t.id)).toEqual(["a"]);
    const mx = anchorKey({ kind: "axis", axis: "Mx" });
    expect(visibleThreads(threads, "all", mx).map((t) => t.id)).toEqual(["d", "a"]);
    expect(threadAnchors(threads).map((a) => a.key)).toEqual([mx, anchorKey({ kind: "frequency_range", f_min_hz: 100, f_max_hz: 200 })]);
  });
});
