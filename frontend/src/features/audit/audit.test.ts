import { describe, expect, it } from "vitest";
import { auditQuery, pageRange } from "./audit";

describe("auditQuery", () => {
  it("leaves out empty filters and pages by limit and offset", () => {
    expect(auditQuery({ action: "", actorId: "" }, 0)).toEqual({ limit: 25, offset: 0 });
    expect(auditQuery({ action: " run.created ", actorId: "u1" }, 2)).toEqual({ action: "run.created", actor_id: "u1", limit: 25, offset: 50 });
  });

  it("turns a bare prefix into a prefix filter", () => {
    expect(auditQuery({ action: "recording.", actorId: "" }, 0).action).toBe("recording.*");
    expect(auditQuery({ action: "recording.*", actorId: "" }, 0).action).toBe("recording.*");
  });
});

describe("pageRange", () => {
  it("numbers the items of a page and tells whether there are more", () => {
    expect(pageRange(0, 25, 60)).toEqual({ first: 1, last: 25, hasPrev: false, hasNext: true });
    expect(pageRange(50, 10, 60)).toEqual({ first: 51, last: 60, hasPrev: true, hasNext: false });
    expect(pageRange(0, 0, 0)).toEqual({ first: 0, last: 0, hasPrev: false, hasNext: false });
  });
});
