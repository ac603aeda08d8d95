/**
 * The label table against the generated OpenAPI document: every string enum value and every parameter
 * of every job kind has a label in both languages, so nothing raw (``coefficient_unit``,
 * ``constant_speed``, ``speed_min_rad_s``) reaches the screen.
 */
import { describe, expect, it } from "vitest";
import spec from "../client/openapi.json";
import { FIELD_LABELS, VALUE_LABELS, fieldLabel, fieldWithUnit, humanize, valueLabel } from "./labels";

type Json = Record<string, unknown>;

function enumValues(node: unknown, out: Set<string>): Set<string> {
  if (Array.isArray(node)) node.forEach((n) => enumValues(n, out));
  else if (node && typeof node === "object") {
    const o = node as Json;
    if (Array.isArray(o.enum) && o.enum.every((v) => typeof v === "string")) o.enum.forEach((v) => out.add(v));
    Object.values(o).forEach((v) => enumValues(v, out));
  }
  return out;
}

const schemas = (spec as unknown as { components: { schemas: Record<string, Json> } }).components.schemas;

/** The job kinds' parameter models (``…Params``): what the analysis and dynamics forms show. */
function jobParams(): Set<string> {
  const out = new Set<string>();
  for (const [name, schema] of Object.entries(schemas)) {
    if (name.endsWith("Params")) Object.keys((schema.properties as Json | undefined) ?? {}).forEach((p) => out.add(p));
  }
  return out;
}

describe("the label table", () => {
  it("labels every enumerated value of the API in English and Japanese", () => {
    const values = enumValues(schemas, new Set());
    expect(values.size).toBeGreaterThan(150);
    const missing = [...values].filter((v) => !VALUE_LABELS[v]?.en || !VALUE_LABELS[v]?.ja);
    expect(missing).toEqual([]);
  });

  it("labels every parameter of every job kind in English and Japanese", () => {
    const params = jobParams();
    expect(params.size).toBeGreaterThan(100);
    const missing = [...params].filter((p) => !FIELD_LABELS[p]?.en || !FIELD_LABELS[p]?.ja);
    expect(missing).toEqual([]);
  });

  it("labels the representation fields the version page lists", () => {
    for (const f of ["coefficient_unit", "speed_min_rad_s", "speed_max_rad_s", "amplitude_meaning", "i_zz_kg_m2", "n_speeds", "n_bins", "n_samples"])
      expect(FIELD_LABELS[f], f).toBeDefined();
  });

  it("has no Japanese label left in English and no label that is its key", () => {
    for (const [k, v] of Object.entries(FIELD_LABELS)) {
      expect(v.en, k).not.toBe(k);
      expect(v.ja, k).not.toMatch(/^[a-z_]+$/);
    }
    for (const [k, v] of Object.entries(VALUE_LABELS)) {
      if (/^[a-z]+_[a-z_]+$/.test(k)) expect(v.en, k).not.toBe(k);
    }
  });

  it("shows labels with their units and never a raw key", () => {
    expect(fieldWithUnit("en", "speed_min_rad_s")).toBe("Lowest speed [rad/s]");
    expect(fieldWithUnit("ja", "speed_min_rad_s")).toBe("最低回転数 [rad/s]");
    expect(fieldLabel("en", "coefficient_unit")).toBe("Unit of the coefficient");
    expect(valueLabel("en", "constant_speed")).toBe("Constant speed");
    expect(valueLabel("ja", "constant_speed")).toBe("定速");
    expect(valueLabel("en", null)).toBe("—");
    // a key the table lacks is humanized, not shown as it is
    expect(humanize("brand_new_limit_hz")).toBe("Brand new limit");
    expect(fieldLabel("ja", "brand_new_limit_hz")).not.toContain("_");
    expect(valueLabel("en", "some_new_state")).toBe("Some new state");
  });
});
