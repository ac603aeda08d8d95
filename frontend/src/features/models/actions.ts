/**
 * The workflow actions the version page offers: the server says which the caller may take
 * (``allowed_actions`` on the version, computed from the caller's role and the version's state); this
 * module orders them, says which need a reason (approve, request changes, withdraw — the server answers
 * 422 to a blank one), and reads a refusal (409: the state moved on, or a submit refused because the
 * description document is incomplete).
 */
import type { Problem } from "../../api/problem";
import type { Action, ProblemLoc, VersionState } from "./types";

export const ACTIONS: Action[] = ["submit", "start_review", "approve", "request_changes", "withdraw"];

export const REASON_REQUIRED: ReadonlySet<Action> = new Set<Action>(["approve", "request_changes", "withdraw"]);

export const REASON_MAX = 10_000;

export type Tone = "primary" | "danger" | "default";

export interface ActionButton {
  action: Action;
  reasonRequired: boolean;
  tone: Tone;
}

const TONE: Record<Action, Tone> = {
  submit: "primary",
  start_review: "primary",
  approve: "primary",
  request_changes: "danger",
  withdraw: "default",
};

export function isAction(a: string): a is Action {
  return (ACTIONS as string[]).includes(a);
}

/** The buttons of the actions the caller may take, in workflow order; unknown names are left out. */
export function actionButtons(allowed: readonly string[] | null | undefined): ActionButton[] {
  const set = new Set(allowed ?? []);
  return ACTIONS.filter((a) => set.has(a)).map((action) => ({ action, reasonRequired: REASON_REQUIRED.has(action), tone: TONE[action] }));
}

export type ReasonProblem = "reasonRequired" | "reasonTooLong";

/** What is wrong with the reason typed for ``action``, if anything (the server's rule). */
export function reasonProblem(action: Action, reason: string): ReasonProblem | null {
  if (reason.length > REASON_MAX) return "reasonTooLong";
  if (REASON_REQUIRED.has(action) && reason.trim() === "") return "reasonRequired";
  return null;
}

export const STATES: VersionState[] = ["draft", "submitted", "in_review", "approved", "changes_requested", "withdrawn", "superseded"];

/** The badge colour of a state. */
export function stateTone(state: string | null | undefined): "draft" | "waiting" | "ok" | "bad" | "closed" {
  switch (state) {
    case "draft":
      return "draft";
    case "submitted":
    case "in_review":
      return "waiting";
    case "approved":
      return "ok";
    case "changes_requested":
      return "bad";
    default:
      return "closed";
  }
}

/** What a refused transition says: what is missing (a refused submit), the current state and actions. */
export interface Refusal {
  status: number;
  missing: ProblemLoc[];
  state: string | null;
  allowedActions: string[] | null;
}

export function readRefusal(problem: Problem | null | undefined): Refusal | null {
  if (!problem) return null;
  const extra = problem as Problem & { state?: unknown; allowed_actions?: unknown };
  const missing = (problem.errors ?? []).filter((e) => e.loc[0] === "document" || e.loc[0] === "attachments");
  return {
    status: problem.status,
    missing,
    state: typeof extra.state === "string" ? extra.state : null,
    allowedActions: Array.isArray(extra.allowed_actions) ? extra.allowed_actions.map(String) : null,
  };
}
