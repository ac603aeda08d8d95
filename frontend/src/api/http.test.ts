import { afterEach, describe, expect, it, vi } from "vitest";
import { api, buildUrl, csrfHeaders, onUnauthenticated, setCsrfToken } from "./http";
import { ApiError, NetworkError } from "./problem";

function jsonResponse(body: unknown, status = 200, type = "application/json"): Response {
  return new Response(status === 204 ? null : JSON.stringify(body), { status, headers: { "content-type": type } });
}

afterEach(() => {
  vi.unstubAllGlobals();
  setCsrfToken(null);
  onUnauthenticated(null);
});

describe("buildUrl", () => {
  it("fills and encodes path parameters", () => {
    expect(buildUrl("/api/v1/projects/{project_id}/runs/{run_id}", { project_id: "p 1", run_id: "r/2" })).toBe(
      "/api/v1/projects/p%201/runs/r%2F2",
    );
  });

  it("repeats array query values and leaves out null and undefined", () => {
    expect(buildUrl("/x", null, { channels: ["Fx", "Fz"], t_start: 1.5, t_end: null, max_points: 2000, skip: undefined })).toBe(
      "/x?channels=Fx&channels=Fz&t_start=1.5&max_points=2000",
    );
  });

  it("refuses a missing path parameter", () => {
    expect(() => buildUrl("/p/{project_id}", {})).toThrow("missing path parameter project_id");
  });
});

describe("CSRF header", () => {
  it("is sent on state-changing methods only, once a token is known", () => {
    expect(csrfHeaders("POST")).toEqual({});
    setCsrfToken("tok");
    expect(csrfHeaders("POST")).toEqual({ "X-CSRF-Token": "tok" });
    expect(csrfHeaders("put")).toEqual({ "X-CSRF-Token": "tok" });
    expect(csrfHeaders("DELETE")).toEqual({ "X-CSRF-Token": "tok" });
    expect(csrfHeaders("GET")).toEqual({});
    expect(csrfHeaders("HEAD")).toEqual({});
  });

  it("goes with api() requests", async () => {
    const fetchMock = vi.fn(async (_url: string, _init?: RequestInit) => jsonResponse({ id: "1" }, 201));
    vi.stubGlobal("fetch", fetchMock);
    setCsrfToken("secret-csrf");
    await api("post", "/api/v1/me/tokens", { body: { name: "ci", scope: "read", expires_days: 30 } });
    await api("get", "/api/v1/me/tokens");
    const [postUrl, postInit] = fetchMock.mock.calls[0];
    expect(postUrl).toBe("/api/v1/me/tokens");
    expect(postInit?.method).toBe("POST");
    expect((postInit?.headers as Record<string, string>)["X-CSRF-Token"]).toBe("secret-csrf");
    expect((postInit?.headers as Record<string, string>)["Content-Type"]).toBe("application/json");
    expect(JSON.parse(postInit?.body as string)).toEqual({ name: "ci", scope: "read", expires_days: 30 });
    const getHeaders = fetchMock.mock.calls[1][1]?.headers as Record<string, string>;
    expect(getHeaders["X-CSRF-Token"]).toBeUndefined();
  });
});

describe("api()", () => {
  it("builds the URL from the path and query of the operation", async () => {
    const fetchMock = vi.fn(async (_url: string) => jsonResponse({ channels: [] }));
    vi.stubGlobal("fetch", fetchMock);
    await api("get", "/api/v1/projects/{project_id}/recordings/{recording_id}/preview", {
      path: { project_id: "p", recording_id: "r" },
      query: { t_start: 1, t_end: 2, max_points: 400, channels: ["Fx"] },
    });
    expect(fetchMock.mock.calls[0][0]).toBe("/api/v1/projects/p/recordings/r/preview?t_start=1&t_end=2&max_points=400&channels=Fx");
  });

  it("resolves a 204 to undefined", async () => {
    vi.stubGlobal("fetch", vi.fn(async () => new Response(null, { status: 204 })));
    await expect(api("delete", "/api/v1/me/tokens/{token_id}", { path: { token_id: "t" } })).resolves.toBeUndefined();
  });

  it("throws the server's problem, with its ingest fields", async () => {
    const body = {
      type: "https://dmhub.dev/problems/ingest/unit-mismatch",
      title: "A unit does not measure the channel's quantity",
      status: 422,
      detail: "raw.csv: channel 'Fx' is a force but its unit 'N m' measures torque",
      code: "unit_mismatch",
      file: "raw.csv",
      channel: "Fx",
      request_id: "rid",
    };
    vi.stubGlobal("fetch", vi.fn(async () => jsonResponse(body, 422, "application/problem+json")));
    const err = await api("post", "/api/v1/projects/{project_id}/uploads/{upload_id}/ingest", {
      path: { project_id: "p", upload_id: "u" },
      body: {},
    }).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(ApiError);
    const p = (err as ApiError).problem;
    expect([p.status, p.code, p.channel, p.file, p.request_id]).toEqual([422, "unit_mismatch", "Fx", "raw.csv", "rid"]);
  });

  it("reports a 401 as the end of the session, except for the session probe", async () => {
    const ended = vi.fn();
    onUnauthenticated(ended);
    vi.stubGlobal("fetch", vi.fn(async () => jsonResponse({ title: "Not signed in", status: 401 }, 401, "application/problem+json")));
    await expect(api("get", "/api/v1/auth/session")).rejects.toBeInstanceOf(ApiError);
    expect(ended).not.toHaveBeenCalled();
    await expect(api("get", "/api/v1/projects")).rejects.toBeInstanceOf(ApiError);
    expect(ended).toHaveBeenCalledTimes(1);
  });

  it("turns a failed connection into a NetworkError", async () => {
    vi.stubGlobal("fetch", vi.fn(async () => Promise.reject(new TypeError("Failed to fetch"))));
    await expect(api("get", "/api/v1/projects")).rejects.toBeInstanceOf(NetworkError);
  });
});
