/**
 * Unsent text kept across a re-sign-in (issue #19 item 7): a comment being typed when the session ends
 * is still there after signing in again (and after a reload). Drafts live in localStorage under
 * ``dmhub.draft.<key>``, are removed when the text is sent or emptied, and expire after a week.
 */
import { useCallback, useState } from "react";

const PREFIX = "dmhub.draft.";
export const DRAFT_MAX_AGE_MS = 7 * 24 * 3600 * 1000;

type Store = Pick<Storage, "getItem" | "setItem" | "removeItem">;

function store(): Store | null {
  try {
    return typeof localStorage === "undefined" ? null : localStorage;
  } catch {
    return null; // storage disabled: drafts last as long as the page
  }
}

export function readDraft(key: string, s: Store | null = store(), now = Date.now()): string {
  try {
    const raw = s?.getItem(PREFIX + key);
    if (!raw) return "";
    const { text, at } = JSON.parse(raw) as { text?: unknown; at?: unknown };
    if (typeof text !== "string" || typeof at !== "number" || now - at > DRAFT_MAX_AGE_MS) {
      s?.removeItem(PREFIX + key);
      return "";
    }
    return text;
  } catch {
    return "";
  }
}

export function writeDraft(key: string, text: string, s: Store | null = store(), now = Date.now()): void {
  try {
    if (text.trim()) s?.setItem(PREFIX + key, JSON.stringify({ text, at: now }));
    else s?.removeItem(PREFIX + key);
  } catch {
    /* full or disabled: the draft stays in the page only */
  }
}

export function clearDraft(key: string, s: Store | null = store()): void {
  try {
    s?.removeItem(PREFIX + key);
  } catch {
    /* nothing kept */
  }
}

/** ``useState`` for a text field whose value outlives the page: [text, set, clear (after sending)]. */
export function useDraft(key: string): [string, (text: string) => void, () => void] {
  const [text, setText] = useState(() => readDraft(key));
  const set = useCallback(
    (next: string) => {
      setText(next);
      writeDraft(key, next);
    },
    [key],
  );
  const clear = useCallback(() => {
    setText("");
    clearDraft(key);
  }, [key]);
  return [text, set, clear];
}
