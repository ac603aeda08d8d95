import { describe, expect, it } from "vitest";
import { readinessSummary } from "./health";
import { describeProblem, problemFromResponse } from "./problem";

describe("readinessSummary", () => {
  it("reports ready when every check passes", () => {
    const s = readinessSummary({
      status: "ready",
      version: "0.1.0",
      checks: [
        { name: "database", ok: true, detail: "sqlite", required: true },
        { name: "blob store", ok: true, detail: "writable", required: true },
      ],
    });
    expect(s).toEqual({ ok: true, text: "All systems ready (v0.1.0)" });
  });

  it("names the failing checks", () => {
    const s = readinessSummary({
      status: "not ready",
      version: "0.1.0",
      checks: [
        { name: "database", ok: false, detail: "OperationalError", required: true },
        { name: "job backend", ok: true, detail: "embedded", required: false },
      ],
    });
    expect(s.ok).toBe(false);
    expect(s.text).toBe("Not ready: database (OperationalError)");
  });

  it("says degraded when only the job capacity is missing", () => {
    const s = readinessSummary({
      status: "degraded",
      version: "0.1.0",
      checks: [
        { name: "database", ok: true, detail: "sqlite", required: true },
        { name: "job workers", ok: false, detail: "no Celery worker heard", required: false },
      ],
    });
    expect(s).toEqual({ ok: false, text: "Degraded: job workers (no Celery worker heard)" });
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
    expect(describeProblem(err.problem)).toBe("Invalid request: 1 field is invalid — Overlap: must be < 1");
  });

  it("falls back to the status text for non-JSON errors", async () => {
    const res = new Response("oops", { status: 502, statusText: "Bad Gateway" });
    const err = await problemFromResponse(res);
    expect(err.problem).toEqual({ type: "about:blank", title: "Bad Gateway", status: 502 });
  });
});
