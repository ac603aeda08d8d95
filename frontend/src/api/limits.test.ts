/** The forms' length limits are the server's: MAX_LENGTH equals the maxLength of every string property
 *  of the generated OpenAPI document (regenerate with scripts/write_limits.py after `make client`). */
import { describe, expect, it } from "vitest";
import spec from "../client/openapi.json";
import { MAX_LENGTH, maxLengthOf } from "./limits";

type Prop = { maxLength?: number; anyOf?: { maxLength?: number }[] };

describe("length limits", () => {
  it("are the generated schema's", () => {
    const schemas = (spec as unknown as { components: { schemas: Record<string, { properties?: Record<string, Prop> }> } }).components.schemas;
    const expected: Record<string, Record<string, number>> = {};
    for (const [name, schema] of Object.entries(schemas)) {
      for (const [field, p] of Object.entries(schema.properties ?? {})) {
        const m = p.maxLength ?? p.anyOf?.find((a) => a.maxLength !== undefined)?.maxLength;
        if (m !== undefined) (expected[name] ??= {})[field] = m;
      }
    }
    expect(MAX_LENGTH).toEqual(expected);
  });
  it("answers the limit of a field", () => {
    expect(maxLengthOf("RunCreate", "name")).toBe(200);
  });
});
