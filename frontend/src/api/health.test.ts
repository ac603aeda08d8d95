import { describe, expect, it } from "vitest";
import { readinessSummary } from "./health";
import { describeProblem, problemFromResponse } from "./problem";

describe("readinessSummary", () => {
  it("reports ready when every check passes", () => {
    const s = readinessSummary({
      status: "ready",
      version: "0.1.0",
      checks: [
        { name: "database", ok: true, detail: "sqlite" },
        { name: "blob store", ok: true, detail: "writable" },
      ],
    });
    expect(s).toEqual({ ok: true, text: "All systems ready (v0.1.0)" });
  });

  it("names the failing checks", () => {
    const s = readinessSummary({
      status: "not ready",
      version: "0.1.0",
      checks: [
        { name: "database", ok: true, detail: "sqlite" },
        { name: "job backend", ok: false, detail: "redis unreachable" },
      ],
    });
    expect(s.ok).toBe(false);
    expect(s.text).toBe("Not ready: job backend (redis unreachable)");
  });
});

describe("problems", () => {
  it("parses a problem+json response", async () => {
    const body = {
      type: "https://dmhub.example/problems/validation",
      title: "Invalid request",
      status: 422,
      detail: "1 field is invalid",
      errors: [{ loc: ["body", "overlap"], msg: "must be < 1" }],
    };
    const res = new Response(JSON.stringify(body), {
      status: 422,
      headers: { "content-type": "application/problem+json", "x-request-id": "abc" },
    });
    const err = await problemFromResponse(res);
    expect(err.problem.status).toBe(422);
    expect(err.problem.request_id).toBe("abc");
    expect(describeProblem(err.problem)).toBe("Invalid request: 1 field is invalid — body.overlap: must be < 1");
  });

  it("falls back to the status text for non-JSON errors", async () => {
    const res = new Response("oops", { status: 502, statusText: "Bad Gateway" });
    const err = await problemFromResponse(res);
    expect(err.problem).toEqual({ type: "about:blank", title: "Bad Gateway", status: 502 });
  });
});
