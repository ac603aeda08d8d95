import { describe, expect, it } from "vitest";
import { asText } from "./text";

describe("asText", () => {
  it("writes primitives as String() does", () => {
    for (const v of ["TDMS", "", 0, -1.5, 1e-7, true, false, null, undefined, 10n]) expect(asText(v)).toBe(String(v));
  });

  it("writes objects and arrays as JSON, not [object Object]", () => {
    expect(asText({ kind: "csv", version: 2 })).toBe('{"kind":"csv","version":2}');
    expect(asText([1, "a"])).toBe('[1,"a"]');
  });
});
