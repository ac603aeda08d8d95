import { describe, expect, it } from "vitest";
import {
  axisLevelErrors,
  coefficientText,
  coefficientUnit,
  copyAxis,
  displayUnit,
  errorsUnder,
  formFromLines,
  linesFromForm,
  newAxis,
  newRequirementForm,
  nextAxisName,
  parseEngineering,
  parseList,
  powerLawText,
  saveBody,
  segmentSummary,
} from "./envelopeForm";
import { withEmphasis } from "./figure";
import { canWriteRequirements } from "./access";
import type { MeRead } from "../../api/types";

/** The TYPE-M torque axis as the server stores it (backend/dmhub/science/envelope.py, table 10.1.1-1). */
const TYPE_M_MX = {
  axis: "Mx",
  quantity: { kind: "narrowband_rms", unit: "N m", delta_f_hz: 1.0, band: null },
  segments: [
    { kind: "power_law", c: 4e-5, p: 2.0, f_min_hz: 10.0, f_max_hz: 100.0, include_min: true, include_max: true },
    { kind: "power_law", c: 0.4, p: 0.0, f_min_hz: 100.0, f_max_hz: 200.0, include_min: false, include_max: true },
  ],
  allow_gaps: false,
  allow_overlaps: false,
};
const LINE = { name: "specification", description: "TYPE-M", axes: [TYPE_M_MX] };

describe("numbers as engineers write them", () => {
  it("reads plain, e-notation, ×10^ and superscript forms", () => {
    expect(parseEngineering("4e-5")).toBe(4e-5);
    expect(parseEngineering(" 4E-5 ")).toBe(4e-5);
    expect(parseEngineering("4×10^-5")).toBe(4e-5);
    expect(parseEngineering("4x10-5")).toBe(4e-5);
    expect(parseEngineering("4·10⁻⁵")).toBe(4e-5);
    expect(parseEngineering("4 × 10⁻⁵")).toBe(4e-5);
    expect(parseEngineering("2*10^-4")).toBe(2e-4);
    expect(parseEngineering("10^3")).toBe(1000);
    expect(parseEngineering("10³")).toBe(1000);
    expect(parseEngineering("\u22120.4")).toBe(-0.4);
    expect(parseEngineering("")).toBeNull();
    expect(parseEngineering("4e")).toBeUndefined();
    expect(parseEngineering("abc")).toBeUndefined();
    expect(parseEngineering("1,5")).toBeUndefined();
  });

  it("reads lists separated by commas, semicolons or spaces", () => {
    expect(parseList("10, 100; 1e3 2×10³")).toEqual([10, 100, 1000, 2000]);
    expect(parseList("10, x")).toBeUndefined();
    expect(parseList("")).toEqual([]);
  });

  it("writes coefficients and power laws as the manual does", () => {
    expect(coefficientText(4e-5)).toBe("4×10⁻⁵");
    expect(coefficientText(2e-4)).toBe("2×10⁻⁴");
    expect(coefficientText(0.4)).toBe("0.4");
    expect(coefficientText(1e-7)).toBe("10⁻⁷");
    expect(coefficientText(123456)).toBe("1.23456×10⁵");
    expect(powerLawText(4e-5, 2)).toBe("4×10⁻⁵·f²");
    expect(powerLawText(0.4, 0)).toBe("0.4");
    expect(powerLawText(2, 1)).toBe("2·f");
    expect(powerLawText(3, -1)).toBe("3·f⁻¹");
    expect(powerLawText(3, 1.5)).toBe("3·f^1.5");
  });

  it("states the units of the limits and of c", () => {
    expect(displayUnit("narrowband_rms", "N m")).toBe("N m rms");
    expect(displayUnit("line_0p", "N")).toBe("N 0-p");
    expect(displayUnit("psd", "N")).toBe("N²/Hz");
    expect(displayUnit("psd", "N m")).toBe("(N m)²/Hz");
    expect(coefficientUnit("narrowband_rms", "N m", 2)).toBe("N m rms/Hz²");
    expect(coefficientUnit("narrowband_rms", "N m", 1)).toBe("N m rms/Hz");
    expect(coefficientUnit("narrowband_rms", "N m", 0)).toBe("N m rms");
    expect(coefficientUnit("psd", "N", 0.5)).toBe("N²/Hz/Hz^0.5");
  });
});

describe("form ↔ API lines", () => {
  it("round-trips the TYPE-M axis exactly", () => {
    const form = formFromLines([LINE]);
    expect(form[0].axes[0]).toMatchObject({ axis: "Mx", kind: "narrowband_rms", unit: "N m", deltaF: "1", band: "" });
    expect(form[0].axes[0].segments[0]).toMatchObject({ kind: "power_law", c: "0.00004", p: "2", fMin: "10", fMax: "100", includeMin: true });
    expect(form[0].axes[0].segments[1]).toMatchObject({ c: "0.4", p: "0", includeMin: false, includeMax: true });
    const { lines, problems } = linesFromForm(form);
    expect(problems).toEqual({});
    expect(lines).toEqual([LINE]);
  });

  it("accepts what the person types: 4×10⁻⁵ is 4e-5", () => {
    const form = formFromLines([LINE]);
    const seg = form[0].axes[0].segments[0];
    if (seg.kind !== "power_law") throw new Error("power law expected");
    seg.c = "4×10⁻⁵";
    expect(linesFromForm(form).lines[0]).toEqual(LINE);
  });

  it("keys its problems by the API field the server would name", () => {
    const form = formFromLines([LINE]);
    const axis = form[0].axes[0];
    const seg = axis.segments[0];
    if (seg.kind !== "power_law") throw new Error("power law expected");
    seg.c = "4e";
    seg.fMax = "";
    axis.deltaF = "one";
    form[0].name = " ";
    const { problems } = linesFromForm(form);
    expect(problems).toEqual({
      "lines.0.name": "required",
      "lines.0.axes.0.segments.0.c": "notNumber",
      "lines.0.axes.0.segments.0.f_max_hz": "required",
      "lines.0.axes.0.quantity.delta_f_hz": "notNumber",
    });
  });

  it("reads and checks table segments", () => {
    const line = {
      name: "table",
      description: "",
      axes: [
        {
          axis: "Fz",
          quantity: { kind: "psd", unit: "N", delta_f_hz: null, band: null },
          segments: [{ kind: "table", freq_hz: [10, 100, 1000], limit_values: [0.01, 1, 1], include_min: true, include_max: false }],
          allow_gaps: true,
          allow_overlaps: false,
        },
      ],
    };
    const form = formFromLines([line]);
    expect(form[0].axes[0].segments[0]).toMatchObject({ kind: "table", freqs: "10, 100, 1000", limits: "0.01, 1, 1", includeMax: false });
    expect(linesFromForm(form).lines).toEqual([line]);
    const seg = form[0].axes[0].segments[0];
    if (seg.kind !== "table") throw new Error("table expected");
    seg.limits = "0.01, 1";
    expect(linesFromForm(form).problems).toEqual({ "lines.0.axes.0.segments.0.limit_values": "listLengths" });
    seg.freqs = "10";
    expect(linesFromForm(form).problems["lines.0.axes.0.segments.0.freq_hz"]).toBe("listTooShort");
    seg.freqs = "10, ten";
    expect(linesFromForm(form).problems["lines.0.axes.0.segments.0.freq_hz"]).toBe("listNotNumbers");
  });

  it("sends the band of a band RMS and no Δf", () => {
    const axis = newAxis("Fx", { kind: "band_rms", band: "" });
    const form = [{ key: "l", name: "x", description: "", axes: [axis] }];
    expect(linesFromForm(form).problems).toEqual({ "lines.0.axes.0.quantity.band": "required" });
    axis.band = "1/3-octave, base 10";
    const out = linesFromForm(form).lines[0] as { axes: { quantity: unknown }[] };
    expect(out.axes[0].quantity).toEqual({ kind: "band_rms", unit: "N", delta_f_hz: null, band: "1/3-octave, base 10" });
  });

  it("builds the POST body with the item and the PATCH body without it", () => {
    const form = newRequirementForm();
    expect(saveBody(form, true).problems).toEqual({ name: "required" });
    form.name = "RW disturbance";
    const created = saveBody(form, true).body!;
    expect(created.item).toBe("disturbance_vibration");
    expect(created.lines).toHaveLength(1);
    expect("item" in saveBody(form, false).body!).toBe(false);
  });

  it("names new axes and copies them with fresh keys", () => {
    expect(nextAxisName(["Fx", "Fy"])).toBe("Fz");
    expect(nextAxisName(["Fx", "Fy", "Fz", "Mx", "My", "Mz"])).toBe("axis 7");
    const a = newAxis("Mx");
    expect(a.unit).toBe("N m");
    const b = copyAxis(a, "My");
    expect(b.axis).toBe("My");
    expect(b.key).not.toBe(a.key);
    expect(b.segments[0].key).not.toBe(a.segments[0].key);
  });

  it("summarises a row for reading", () => {
    const [line] = formFromLines([LINE]);
    const [low, high] = line.axes[0].segments;
    expect(segmentSummary(low, "narrowband_rms", "N m")).toEqual({ kind: "power_law", law: "4×10⁻⁵·f²", unit: "N m rms", interval: "[10, 100] Hz" });
    expect(segmentSummary(high, "narrowband_rms", "N m")).toMatchObject({ law: "0.4", interval: "(100, 200] Hz" });
  });
});

describe("server errors on the form", () => {
  const errors = {
    "lines.0.axes.1.segments.0.c": "c=-1 must be > 0",
    "lines.0.axes.2": "axis 'Fz': … leave a gap of 20 Hz",
    "lines.0.axes.2.segments": "segments must be a non-empty list",
    "lines.0.axes.2.quantity.unit": "unit is required",
    "lines.1.name": "line name 'x' is used twice",
  };
  it("gathers the errors inside a field", () => {
    expect(errorsUnder(errors, "lines.0.axes.1")).toEqual(["c=-1 must be > 0"]);
    expect(errorsUnder(errors, "lines.0.axes.2")).toHaveLength(3);
    expect(errorsUnder(errors, "lines.1")).toEqual(["line name 'x' is used twice"]);
    expect(errorsUnder(errors, "lines.0.axes.10")).toEqual([]);
  });
  it("lists the axis errors no cell shows", () => {
    expect(axisLevelErrors(errors, 0, 1)).toEqual([]);
    expect(axisLevelErrors(errors, 0, 2)).toEqual(["axis 'Fz': … leave a gap of 20 Hz", "segments: segments must be a non-empty list"]);
  });
});

describe("the figure", () => {
  it("emphasises the axis being edited and draws it on top", () => {
    const trace = (line: string, axis: string, role = "envelope") => ({ name: axis, meta: { role, line, axis }, line: { width: 2.2, color: "#000" } });
    const fig = { data: [trace("spec", "Fx"), trace("spec", "Fy"), trace("spec", "Fx", "envelope-vertex"), { name: "other", meta: { role: "x" } }], layout: {} };
    const out = withEmphasis(fig, "spec", "Fx");
    expect(out.data.map((t) => t.name)).toEqual(["Fy", "other", "Fx", "Fx"]);
    expect(out.data[0]).toMatchObject({ opacity: 0.35, line: { width: 1.6, color: "#000" } });
    expect(out.data[2]).toMatchObject({ opacity: 1, line: { width: 3.6 } });
    expect(out.data[1]).toEqual({ name: "other", meta: { role: "x" } });
    expect(withEmphasis(fig, null, null)).toBe(fig);
  });
});

describe("who edits", () => {
  const me = (role: string): MeRead =>
    ({ memberships: [{ project_id: "p", role, organisation_id: "o", organisation_name: "O", project_name: "P" }], is_site_admin: false }) as unknown as MeRead;
  it("is the reviewer only", () => {
    expect(canWriteRequirements(me("reviewer"), "p")).toBe(true);
    for (const role of ["supplier", "viewer", "admin"]) expect(canWriteRequirements(me(role), "p")).toBe(false);
    expect(canWriteRequirements(me("reviewer"), "q")).toBe(false);
    expect(canWriteRequirements(null, "p")).toBe(false);
  });
});

describe("editing", () => {
  it("switches a row between a power law and a table, keeping what it says", async () => {
    const { convertSegment, newPowerLaw, newTable } = await import("./envelopeForm");
    const law = newPowerLaw({ c: "4e-5", p: "2", fMin: "10", fMax: "100", includeMin: false });
    const table = convertSegment(law, "table");
    expect(table).toMatchObject({ kind: "table", key: law.key, freqs: "10, 100", limits: "0.004, 0.4", includeMin: false });
    const back = convertSegment(table, "power_law");
    expect(back).toMatchObject({ kind: "power_law", c: "0.00004", p: "2", fMin: "10", fMax: "100", includeMin: false });
    expect(convertSegment(newTable({ freqs: "x" }), "power_law")).toMatchObject({ kind: "power_law", c: "1" });
    expect(convertSegment(law, "power_law")).toBe(law);
  });

  it("copies an axis's segments to the other axes of its unit", async () => {
    const { copySegmentsToSameUnit } = await import("./envelopeForm");
    const [line] = formFromLines([{ ...LINE, axes: [TYPE_M_MX, { ...TYPE_M_MX, axis: "My", segments: [TYPE_M_MX.segments[1]] }, { ...TYPE_M_MX, axis: "Fx", quantity: { ...TYPE_M_MX.quantity, unit: "N" } }] }]);
    const { line: out, copied } = copySegmentsToSameUnit(line, 0);
    expect(copied).toEqual(["My"]);
    expect(linesFromForm([out]).lines[0]).toMatchObject({ axes: [TYPE_M_MX, { ...TYPE_M_MX, axis: "My" }, { axis: "Fx" }] });
    expect(out.axes[1].segments[0].key).not.toBe(line.axes[0].segments[0].key);
  });
});
