import { describe, expect, it } from "vitest";
import { anchorChip, anchorFromClick, anchorFromForm, anchorKey, anchorTarget, apiAnchor, EMPTY_ANCHOR_FORM, formFromAnchor, parseAnchor, targetFromQuery, targetQuery } from "./anchors";
import type { Anchor } from "../models/types";

const AXES = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"];

describe("anchor chips", () => {
  it("print the four kinds as the review page shows them", () => {
    expect(anchorChip({ kind: "axis", axis: "Mx" })).toBe("Mx");
    expect(anchorChip({ kind: "frequency_range", f_min_hz: 100, f_max_hz: 200 })).toBe("100–200 Hz");
    expect(anchorChip({ kind: "frequency_range", axis: "My", f_min_hz: 10.5, f_max_hz: 99 })).toBe("My · 10.5–99 Hz");
    expect(anchorChip({ kind: "line", freq_hz: 42.5 })).toBe("line 42.5 Hz");
    expect(anchorChip({ kind: "line", axis: "Fx", freq_hz: 33.333333333 })).toBe("Fx · line 33.3333 Hz");
    expect(anchorChip({ kind: "section", section: "representation" })).toBe("section ③");
    expect(anchorChip({ kind: "section", section: "overview" }, { line: "線", section: "節" })).toBe("節 ①");
    expect(anchorChip(null)).toBeNull();
  });

  it("read back what they print (chip → API anchor → chip)", () => {
    const anchors: Anchor[] = [
      { kind: "axis", axis: "Mx" },
      { kind: "frequency_range", axis: null, f_min_hz: 100, f_max_hz: 200 },
      { kind: "frequency_range", axis: "My", f_min_hz: 0, f_max_hz: 12.5 },
      { kind: "line", axis: null, freq_hz: 42.5 },
      { kind: "line", axis: "Fz", freq_hz: 1000 },
      { kind: "section", section: "usage" },
    ];
    for (const a of anchors) {
      const parsed = parseAnchor(anchorChip(a)!, AXES);
      expect(parsed).toEqual({ ok: true, anchor: a });
    }
  });

  it("read the ways people type them", () => {
    expect(parseAnchor("mx", AXES)).toEqual({ ok: true, anchor: { kind: "axis", axis: "Mx" } });
    expect(parseAnchor(" 100-200 ", AXES)).toEqual({ ok: true, anchor: { kind: "frequency_range", axis: null, f_min_hz: 100, f_max_hz: 200 } });
    expect(parseAnchor("100 Hz – 200 Hz", AXES)).toEqual({ ok: true, anchor: { kind: "frequency_range", axis: null, f_min_hz: 100, f_max_hz: 200 } });
    expect(parseAnchor("Mx 1e2..2e2 Hz", AXES)).toEqual({ ok: true, anchor: { kind: "frequency_range", axis: "Mx", f_min_hz: 100, f_max_hz: 200 } });
    expect(parseAnchor("42.5 Hz", AXES)).toEqual({ ok: true, anchor: { kind: "line", axis: null, freq_hz: 42.5 } });
    expect(parseAnchor("線 42.5 Hz", AXES)).toEqual({ ok: true, anchor: { kind: "line", axis: null, freq_hz: 42.5 } });
    expect(parseAnchor("section 3", AXES)).toEqual({ ok: true, anchor: { kind: "section", section: "representation" } });
    expect(parseAnchor("§2", AXES)).toEqual({ ok: true, anchor: { kind: "section", section: "requirements" } });
    expect(parseAnchor("④", AXES)).toEqual({ ok: true, anchor: { kind: "section", section: "usage" } });
    expect(parseAnchor("節 ①", AXES)).toEqual({ ok: true, anchor: { kind: "section", section: "overview" } });
    expect(parseAnchor("Overview", AXES)).toEqual({ ok: true, anchor: { kind: "section", section: "overview" } });
    expect(parseAnchor("", AXES)).toEqual({ ok: true, anchor: null });
  });

  it("refuse what the server would refuse, saying why", () => {
    expect(parseAnchor("Tx", AXES)).toEqual({ ok: false, problem: "axisUnknown" });
    expect(parseAnchor("Tx 10-20 Hz", AXES)).toEqual({ ok: false, problem: "axisUnknown" });
    expect(parseAnchor("200-100 Hz", AXES)).toEqual({ ok: false, problem: "rangeOrder" });
    expect(parseAnchor("50-50", AXES)).toEqual({ ok: false, problem: "rangeOrder" });
    expect(parseAnchor("-5 Hz", AXES)).toEqual({ ok: false, problem: "negative" });
    expect(parseAnchor("section 5", AXES)).toEqual({ ok: false, problem: "sectionUnknown" });
    expect(parseAnchor("the big peak", AXES)).toEqual({ ok: false, problem: "unreadable" });
  });

  it("send only the fields of their kind", () => {
    expect(apiAnchor({ kind: "axis", axis: "Mx", f_min_hz: 3 })).toEqual({ kind: "axis", axis: "Mx" });
    expect(apiAnchor({ kind: "frequency_range", axis: null, f_min_hz: 100, f_max_hz: 200 })).toEqual({ kind: "frequency_range", f_min_hz: 100, f_max_hz: 200 });
    expect(apiAnchor({ kind: "line", axis: "Fx", freq_hz: 42.5 })).toEqual({ kind: "line", axis: "Fx", freq_hz: 42.5 });
    expect(apiAnchor({ kind: "section", axis: "Mx", section: "usage" })).toEqual({ kind: "section", section: "usage" });
    expect(apiAnchor(null)).toBeNull();
  });

  it("group the same spot under one key", () => {
    expect(anchorKey({ kind: "axis", axis: "Mx" })).toBe(anchorKey({ kind: "axis", axis: "Mx" }));
    expect(anchorKey({ kind: "axis", axis: "Mx" })).not.toBe(anchorKey({ kind: "axis", axis: "My" }));
    expect(anchorKey(null)).toBe("");
  });
});

describe("the anchor form", () => {
  it("builds the anchor and checks it", () => {
    expect(anchorFromForm(EMPTY_ANCHOR_FORM, AXES)).toEqual({ ok: true, anchor: null });
    expect(anchorFromForm({ ...EMPTY_ANCHOR_FORM, kind: "axis", axis: "Mx" }, AXES)).toEqual({ ok: true, anchor: { kind: "axis", axis: "Mx" } });
    expect(anchorFromForm({ ...EMPTY_ANCHOR_FORM, kind: "axis", axis: "" }, AXES)).toEqual({ ok: false, errors: { axis: "axisUnknown" } });
    expect(anchorFromForm({ ...EMPTY_ANCHOR_FORM, kind: "frequency_range", fMin: "200", fMax: "100" }, AXES)).toEqual({ ok: false, errors: { fMax: "rangeOrder" } });
    expect(anchorFromForm({ ...EMPTY_ANCHOR_FORM, kind: "frequency_range", fMin: "x", fMax: "" }, AXES)).toEqual({ ok: false, errors: { fMin: "notNumber", fMax: "notNumber" } });
    expect(anchorFromForm({ ...EMPTY_ANCHOR_FORM, kind: "line", freq: "42.5", axis: "Fx" }, AXES)).toEqual({ ok: true, anchor: { kind: "line", axis: "Fx", freq_hz: 42.5 } });
    expect(anchorFromForm({ ...EMPTY_ANCHOR_FORM, kind: "section", section: "" }, AXES)).toEqual({ ok: false, errors: { section: "sectionUnknown" } });
  });

  it("round-trips an anchor", () => {
    const a: Anchor = { kind: "frequency_range", axis: "Mz", f_min_hz: 10, f_max_hz: 20 };
    expect(anchorFromForm(formFromAnchor(a), AXES)).toEqual({ ok: true, anchor: a });
  });
});

describe("anchors by clicking, chips that lead somewhere", () => {
  it("make a figure anchor from a clicked point: the trace's axis, or the subplot's", () => {
    const axes = ["Fx", "Fz"];
    expect(anchorFromClick("lines", { x: 20, data: { name: "Fx", yaxis: "y" } }, axes)).toEqual({ kind: "figure", figure: "lines", axis: "Fx", freq_hz: 20 });
    expect(anchorFromClick("spectrum", { x: 123.4567891, data: { name: "envelope Fz", yaxis: "y2" } }, axes)).toEqual({
      kind: "figure",
      figure: "spectrum",
      axis: "Fz",
      freq_hz: 123.457,
    });
    expect(anchorFromClick("spectrum", { x: 50, data: { name: "specification", yaxis: "y2" } }, axes)?.axis).toBe("Fz");
    expect(anchorFromClick("spectrum", { x: "nope", data: { name: "Fx" } }, axes)).toBeNull();
    expect(anchorFromClick("spectrum", { x: 5, data: { name: "x", yaxis: "y7" } }, axes)).toBeNull();
  });

  it("print a figure chip and send only its fields", () => {
    const a = { kind: "figure" as const, figure: "lines", axis: "Fx", freq_hz: 20 };
    expect(anchorChip(a)).toBe("Fx · 20 Hz · line plot");
    expect(anchorChip(a, { line: "線", section: "節", figures: { lines: "線スペクトル図" } })).toBe("Fx · 20 Hz · 線スペクトル図");
    expect(apiAnchor({ ...a, section: "usage", f_min_hz: 3 })).toEqual(a);
    expect(anchorKey(a)).toBe("figure:lines:Fx:20");
  });

  it("lead to the figure at the frequency, or to the section, and back through the query", () => {
    expect(anchorTarget({ kind: "section", section: "usage" })).toEqual({ tab: "review", section: "usage" });
    const fig = anchorTarget({ kind: "figure", figure: "spectrum", axis: "Fz", freq_hz: 42.5 });
    expect(fig).toEqual({ tab: "model", figure: "spectrum", axis: "Fz", fHz: 42.5, fMinHz: null, fMaxHz: null });
    expect(anchorTarget({ kind: "line", axis: "Fx", freq_hz: 10 })).toMatchObject({ figure: "lines", fHz: 10 });
    expect(anchorTarget({ kind: "frequency_range", axis: null, f_min_hz: 100, f_max_hz: 200 })).toMatchObject({ figure: null, fMinHz: 100, fMaxHz: 200 });
    expect(anchorTarget(null)).toBeNull();
    const q = new URLSearchParams(Object.entries(targetQuery(fig!)).filter((e): e is [string, string] => e[1] !== null));
    expect(q.toString()).toBe("figure=spectrum&axis=Fz&f=42.5");
    expect(targetFromQuery(q)).toEqual(fig);
    expect(targetFromQuery(new URLSearchParams("figure=bogus"))).toBeNull();
  });
});
