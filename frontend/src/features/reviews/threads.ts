/**
 * The comment thread of a version: threads (a root comment and its replies) oldest first, replies oldest
 * first, resolved threads after the open ones when asked, filtered by state or anchor. The server answers
 * threads already nested; a flat list with ``parent_id`` (e.g. from the audit log) is nested here the same
 * way, and a reply whose root is missing becomes a thread of its own rather than being lost.
 */
import { anchorKey } from "./anchors";
import type { CommentBase, CommentThread } from "../models/types";

const byTime = (a: CommentBase, b: CommentBase) => a.created_at.localeCompare(b.created_at) || a.id.localeCompare(b.id);

/** Nest and order: accepts threads with ``replies`` or a flat list with ``parent_id``. */
export function buildThreads(items: readonly (CommentBase | CommentThread)[]): CommentThread[] {
  const roots = new Map<string, CommentThread>();
  const replies: CommentBase[] = [];
  for (const c of items) {
    if (c.parent_id && !("replies" in c && c.replies.length > 0)) {
      replies.push(c);
      continue;
    }
    const nested = "replies" in c ? c.replies : [];
    roots.set(c.id, { ...c, replies: [...nested] });
  }
  for (const r of replies) {
    const root = r.parent_id ? roots.get(r.parent_id) : undefined;
    if (root) root.replies.push(r);
    else roots.set(r.id, { ...r, replies: [] });
  }
  const out = [...roots.values()].map((t) => ({ ...t, replies: [...t.replies].sort(byTime) }));
  return out.sort(byTime);
}

export function isResolved(t: CommentBase): boolean {
  return Boolean(t.resolved_at);
}

export interface ThreadCounts {
  open: number;
  resolved: number;
  comments: number;
}

export function threadCounts(threads: readonly CommentThread[]): ThreadCounts {
  let open = 0;
  let resolved = 0;
  let comments = 0;
  for (const t of threads) {
    if (isResolved(t)) resolved += 1;
    else open += 1;
    comments += 1 + t.replies.length;
  }
  return { open, resolved, comments };
}

export type ThreadFilter = "all" | "open" | "resolved";

/** The threads shown: by state, by anchor (its ``anchorKey``; "" = any), open ones first. */
export function visibleThreads(threads: readonly CommentThread[], filter: ThreadFilter, anchor = ""): CommentThread[] {
  return threads
    .filter((t) => (filter === "all" ? true : filter === "open" ? !isResolved(t) : isResolved(t)))
    .filter((t) => anchor === "" || anchorKey(t.anchor) === anchor)
    .sort((a, b) => Number(isResolved(a)) - Number(isResolved(b)) || byTime(a, b));
}

/** The distinct anchors of the threads, in order of first use (for the anchor filter). */
export function threadAnchors(threads: readonly CommentThread[]): { key: string; thread: CommentThread }[] {
  const seen = new Map<string, CommentThread>();
  for (const t of threads) {
    const k = anchorKey(t.anchor);
    if (k && !seen.has(k)) seen.set(k, t);
  }
  return [...seen.entries()].map(([key, thread]) => ({ key, thread }));
}

/** The last activity of a thread (its newest reply, or itself). */
export function lastActivity(t: CommentThread): string {
  return t.replies.reduce((latest, r) => (r.created_at > latest ? r.created_at : latest), t.updated_at ?? t.created_at);
}
