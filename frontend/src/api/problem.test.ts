import { describe, expect, it } from "vitest";
import { ApiError, describeError, describeProblem, fieldErrors, problemFromBody } from "./problem";

describe("problemFromBody", () => {
  it("keeps the extra members of an ingest problem", () => {
    const p = problemFromBody(
      {
        type: "https://dmhub.dev/problems/ingest/needs-mapping",
        title: "The file does not describe its channels; a channel mapping is needed",
        status: 422,
        detail: "raw.csv: 2 channel(s) have no name or unit",
        code: "needs_mapping",
        channel: "ch1",
        raw_channels: [{ key: "ch1", name: "ch1", unit: null, quantity: null, axis: null, sensor: null, n_samples: null, dtype: "float64", is_time: false, fs_hz: null }],
        unresolved: ["ch1"],
        upload_id: "u1",
      },
      422,
      "Unprocessable Entity",
      "rid",
    );
    expect(p.code).toBe("needs_mapping");
    expect(p.raw_channels?.[0].key).toBe("ch1");
    expect(p.unresolved).toEqual(["ch1"]);
    expect(p.upload_id).toBe("u1");
    expect(p.request_id).toBe("rid");
  });

  it("makes FastAPI's plain {detail: [...]} readable", () => {
    const p = problemFromBody({ detail: [{ msg: "x" }] }, 422, "Unprocessable Entity", null);
    expect(p.title).toBe("Unprocessable Entity");
    expect(p.detail).toBe('[{"msg":"x"}]');
  });

  it("uses the status text for a body that is not an object", () => {
    expect(problemFromBody(null, 502, "Bad Gateway", null)).toEqual({ type: "about:blank", title: "Bad Gateway", status: 502 });
  });
});

describe("fieldErrors", () => {
  it("maps validation errors to form fields, dropping 'body' and the union tag", () => {
    const errors = fieldErrors({
      type: "x",
      title: "Invalid request",
      status: 422,
      errors: [
        { loc: ["body", "name"], msg: "String should have at least 1 character" },
        { loc: ["body", "mass_properties", "mass_kg"], msg: "Input should be greater than 0" },
        { loc: ["body", "properties", "wheel", "bearing", "ball_diameter_m"], msg: "Input should be greater than 0" },
        { loc: ["body", "properties", "wheel"], msg: "Value error, speed_min_rpm (100) must be below speed_max_rpm (50)" },
        { loc: ["body", "name"], msg: "second" },
      ],
    });
    expect(errors).toEqual({
      name: "String should have at least 1 character; second",
      "mass_properties.mass_kg": "Input should be greater than 0",
      "properties.bearing.ball_diameter_m": "Input should be greater than 0",
      properties: "speed_min_rpm (100) must be below speed_max_rpm (50)",
    });
  });

  it("is empty without a problem", () => {
    expect(fieldErrors(null)).toEqual({});
  });
});

describe("describeError", () => {
  it("describes problems, errors and anything else", () => {
    expect(describeError(new ApiError({ type: "x", title: "Not found", status: 404, detail: "run was not found" }))).toBe(
      "Not found: run was not found",
    );
    expect(describeError(new Error("boom"))).toBe("boom");
    expect(describeError(42)).toBe("42");
    expect(describeProblem({ type: "x", title: "Conflict", status: 409 })).toBe("Conflict");
  });
});
