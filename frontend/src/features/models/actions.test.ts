import { describe, expect, it } from "vitest";
import type { Problem } from "../../api/problem";
import { actionButtons, readRefusal, reasonProblem, REASON_MAX, stateTone } from "./actions";

describe("allowed-action buttons", () => {
  it("follow the workflow's order, whatever order the server lists them in", () => {
    expect(actionButtons(["withdraw", "submit"]).map((b) => b.action)).toEqual(["submit", "withdraw"]);
    expect(actionButtons(["request_changes", "approve"]).map((b) => b.action)).toEqual(["approve", "request_changes"]);
  });

  it("leave out what the caller may not do and names they do not know", () => {
    expect(actionButtons([])).toEqual([]);
    expect(actionButtons(undefined)).toEqual([]);
    expect(actionButtons(["teleport", "start_review"]).map((b) => b.action)).toEqual(["start_review"]);
  });

  it("say which need a reason and how they look", () => {
    const byAction = Object.fromEntries(actionButtons(["submit", "start_review", "approve", "request_changes", "withdraw"]).map((b) => [b.action, b]));
    expect(byAction.submit).toEqual({ action: "submit", reasonRequired: false, tone: "primary" });
    expect(byAction.start_review.reasonRequired).toBe(false);
    expect(byAction.approve.reasonRequired).toBe(true);
    expect(byAction.request_changes).toEqual({ action: "request_changes", reasonRequired: true, tone: "danger" });
    expect(byAction.withdraw.reasonRequired).toBe(true);
  });
});

describe("the reason", () => {
  it("is required, non-blank, for approve, request changes and withdraw", () => {
    expect(reasonProblem("request_changes", "")).toBe("reasonRequired");
    expect(reasonProblem("approve", "   \n")).toBe("reasonRequired");
    expect(reasonProblem("withdraw", "superseded by v3")).toBeNull();
    expect(reasonProblem("submit", "")).toBeNull();
    expect(reasonProblem("start_review", "")).toBeNull();
  });

  it("is at most 10 000 characters", () => {
    expect(reasonProblem("approve", "x".repeat(REASON_MAX))).toBeNull();
    expect(reasonProblem("approve", "x".repeat(REASON_MAX + 1))).toBe("reasonTooLong");
    expect(reasonProblem("submit", "x".repeat(REASON_MAX + 1))).toBe("reasonTooLong");
  });
});

describe("refusals", () => {
  it("read a submit refused for an incomplete document", () => {
    const p = {
      type: "about:blank",
      title: "Conflict",
      status: 409,
      errors: [
        { loc: ["document", "sections", "usage"], msg: "this section is empty" },
        { loc: ["document", "fields", "freq_hz"], msg: "not defined" },
      ],
    } as Problem;
    const r = readRefusal(p)!;
    expect(r.status).toBe(409);
    expect(r.missing.map((m) => m.loc.join("."))).toEqual(["document.sections.usage", "document.fields.freq_hz"]);
  });

  it("read a wrong-state refusal's state and actions", () => {
    const p = { type: "about:blank", title: "Conflict", status: 409, state: "in_review", allowed_actions: ["approve", "request_changes"] } as unknown as Problem;
    expect(readRefusal(p)).toEqual({ status: 409, missing: [], state: "in_review", allowedActions: ["approve", "request_changes"] });
    expect(readRefusal(null)).toBeNull();
  });
});

describe("state badges", () => {
  it("colour the states", () => {
    expect(stateTone("draft")).toBe("draft");
    expect(stateTone("submitted")).toBe("waiting");
    expect(stateTone("in_review")).toBe("waiting");
    expect(stateTone("approved")).toBe("ok");
    expect(stateTone("changes_requested")).toBe("bad");
    expect(stateTone("superseded")).toBe("closed");
    expect(stateTone("withdrawn")).toBe("closed");
  });
});
