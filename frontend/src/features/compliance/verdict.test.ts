import { describe, expect, it } from "vitest";
import {
  axisBadges,
  combinedVerdict,
  exceedanceParts,
  formatHz,
  formatMarginDb,
  formatRangeHz,
  latestByEquipment,
  limitAt,
  lineNames,
  lineOf,
  modelStates,
  quantityUnit,
  sweepOf,
  type ReportSummary,
} from "./verdict";
import { complianceIdOf, complianceParams, initialComplianceForm, startProblems } from "./startForm";
import demo from "./fixtures/demo3000rpm.json";

/** The demo wheel's 3000 rpm spectrum against TYPE-M, as the server reported it (a real report). */
const summary = demo.report.summary as unknown as ReportSummary;

describe("axis badges", () => {
  it("give FAIL on Mx and My of the demo at 3000 rpm, PASS elsewhere", () => {
    const badges = axisBadges(lineOf(summary, null));
    expect(badges.map((b) => `${b.axis}:${b.verdict}`)).toEqual(["Fx:pass", "Fy:pass", "Fz:pass", "Mx:fail", "My:fail", "Mz:pass"]);
    const mx = badges[3];
    expect(mx.unit).toBe("N m rms");
    expect(mx.worstFreqHz).toBe(50);
    expect(mx.worstMarginDb).toBeCloseTo(-2.7279, 4);
    expect(mx.counts).toEqual({ pass: 20, fail: 1, not_assessable: 170 });
    expect(combinedVerdict(badges)).toBe("fail");
    expect(lineNames(summary)).toEqual(["specification"]);
  });

  it("mark an axis the subject lacks as not assessable", () => {
    const line = { line_name: "spec", verdict: "not_assessable", missing_axes: ["Mz"], axes: [{ ...summary.lines![0].axes[0] }] };
    const badges = axisBadges(line);
    expect(badges.map((b) => [b.axis, b.verdict, b.missing])).toEqual([
      ["Fx", "pass", false],
      ["Mz", "not_assessable", true],
    ]);
    expect(combinedVerdict(badges)).toBe("not_assessable");
    expect(combinedVerdict(badges.slice(0, 1))).toBe("pass");
    expect(combinedVerdict([])).toBe("not_assessable");
  });

  it("pick a line by name, else the first", () => {
    const two: ReportSummary = { lines: [{ line_name: "a", verdict: "pass", missing_axes: [], axes: [] }, { line_name: "b", verdict: "fail", missing_axes: [], axes: [] }] };
    expect(lineOf(two, "b")?.line_name).toBe("b");
    expect(lineOf(two, "zzz")?.line_name).toBe("a");
    expect(lineOf({}, null)).toBeNull();
    expect(axisBadges(null)).toEqual([]);
  });
});

describe("numbers with units", () => {
  it("write margins in dB with their sign", () => {
    expect(formatMarginDb(-2.727880351114433)).toBe("\u22122.73\u00a0dB");
    expect(formatMarginDb(10.896)).toBe("+10.90\u00a0dB");
    expect(formatMarginDb(0.001)).toBe("0.00\u00a0dB");
    expect(formatMarginDb(-0.004)).toBe("0.00\u00a0dB");
    expect(formatMarginDb(null)).toBe("—");
    expect(formatMarginDb(1234.5, "ja-JP")).toBe("+1,234.50\u00a0dB");
  });

  it("write frequencies and ranges in Hz", () => {
    expect(formatHz(50)).toBe("50\u00a0Hz");
    expect(formatHz(123.456789)).toBe("123.46\u00a0Hz");
    expect(formatHz(null)).toBe("—");
    expect(formatRangeHz(50, 50)).toBe("50\u00a0Hz");
    expect(formatRangeHz(120, 135)).toBe("120–135\u00a0Hz");
    const ex = summary.lines![0].axes[3].exceedances[0];
    expect(exceedanceParts(ex)).toEqual({ range: "50\u00a0Hz", worst: "\u22122.73\u00a0dB", at: "50\u00a0Hz" });
  });

  it("state the unit of the judged quantity", () => {
    expect(quantityUnit({ kind: "narrowband_rms", unit: "N m" })).toBe("N m rms");
    expect(quantityUnit({ kind: "psd", unit: "N m" })).toBe("(N m)²/Hz");
    expect(quantityUnit({ kind: "psd", unit: "N" })).toBe("N²/Hz");
    expect(quantityUnit({ kind: "line_0p", unit: "N" })).toBe("N 0-p");
  });

  it("recover the limit from the margin (20·log10 for amplitudes, 10·log10 for a PSD)", () => {
    // TYPE-M at 50 Hz: 4e-5·50² = 0.1 N m; the demo's Mx there was 0.13690 N m rms, −2.728 dB.
    expect(limitAt(0.13689702728862216, -2.727880351114433)).toBeCloseTo(0.1, 10);
    expect(limitAt(2, 10 * Math.log10(0.5), 10)).toBeCloseTo(1, 12);
  });
});

describe("the dashboard", () => {
  it("keeps the newest result of each equipment", () => {
    const r = (id: string, eq: string, at: string, verdict = "pass") => ({ id, equipment_id: eq, created_at: at, verdict });
    const latest = latestByEquipment([r("a", "e1", "2026-01-02T00:00:00Z"), r("b", "e1", "2026-01-03T00:00:00Z", "fail"), r("c", "e2", "2026-01-01T00:00:00Z")]);
    expect(latest.get("e1")?.id).toBe("b");
    expect(latest.get("e2")?.id).toBe("c");
    expect(latest.get("e3")).toBeUndefined();
  });

  it("shows the state of the most recently changed model, and its approved version when known", () => {
    const m = (id: string, eq: string, updated: string, extra: Record<string, unknown> = {}) => ({
      id,
      equipment_id: eq,
      name: `model ${id}`,
      n_versions: 2,
      latest_version: 2,
      updated_at: updated,
      ...extra,
    });
    const states = modelStates([
      m("a", "e1", "2026-01-01T00:00:00Z"),
      m("b", "e1", "2026-02-01T00:00:00Z", { latest_state: "in_review", approved_version_number: 1 }),
      m("c", "e2", "2026-01-01T00:00:00Z"),
    ]);
    expect(states.get("e1")).toEqual({ models: 2, name: "model b", modelId: "b", latestVersion: 2, latestState: "in_review", approvedVersion: 1 });
    expect(states.get("e2")).toMatchObject({ models: 1, latestState: null, approvedVersion: null });
  });
});

describe("starting a check", () => {
  it("sends only what differs from the server's defaults", () => {
    const form = initialComplianceForm({ analysis: "an-1", requirementSet: "set-1" });
    expect(complianceParams(form)).toEqual({ params: { requirement_set_id: "set-1", analysis_id: "an-1" }, problems: {} });
    form.useBackground = false;
    form.measuredQuantity = "psd";
    form.lines = ["specification"];
    form.convert = true;
    expect(complianceParams(form).params).toEqual({
      requirement_set_id: "set-1",
      analysis_id: "an-1",
      use_background: false,
      measured_quantity: "psd",
      lines: ["specification"],
      convert: true,
    });
  });

  it("judges a model version at a speed", () => {
    const form = initialComplianceForm({ version: "v-1" });
    expect(form.subject).toBe("model_version");
    form.speedRpm = "3000";
    expect(complianceParams(form)).toEqual({ params: { model_version_id: "v-1", speed_rpm: 3000 }, problems: { requirement_set_id: "required" } });
    form.speedRpm = "fast";
    expect(complianceParams(form).problems.speed_rpm).toBe("notNumber");
    form.modelVersionId = "";
    expect(complianceParams(form).problems.model_version_id).toBe("required");
  });

  it("puts the server's refusals at their field", () => {
    const problem = {
      type: "x",
      title: "Invalid",
      status: 422,
      errors: [
        { loc: ["body", "params", "analysis_id"], msg: "analysis a is a waterfall result" },
        { loc: ["body", "params"], msg: "Value error, give analysis_id or model_version_id, not both" },
      ],
    };
    expect(startProblems(problem)).toEqual({ analysis_id: "analysis a is a waterfall result", _: "give analysis_id or model_version_id, not both" });
    expect(startProblems({ type: "x", title: "t", status: 422, detail: "PSD against rms" })).toEqual({ _: "PSD against rms" });
    expect(startProblems(null)).toEqual({});
  });

  it("reads the result the job made", () => {
    expect(complianceIdOf({ compliance_id: "c-1", verdict: "fail" })).toBe("c-1");
    expect(complianceIdOf({})).toBeNull();
    expect(complianceIdOf(null)).toBeNull();
  });
});

describe("speed sweep", () => {
  it("is null for a result judged at one speed and picks the chosen line's worst case otherwise", () => {
    expect(sweepOf(summary, null)).toBeNull();
    const swept: ReportSummary = {
      speed_range_rpm: [6000, 9000],
      speed_sweep: {
        lines: [
          { line_name: "specification", verdict: "pass", worst_margin_db: 2.09, worst_speed_rpm: 9000, worst_freq_hz: 150, worst_axis: "Fx" },
          { line_name: "target", verdict: "fail", worst_margin_db: -1, worst_speed_rpm: 7000, worst_freq_hz: 116.7, worst_axis: "Fy" },
        ],
      },
    };
    expect(sweepOf(swept, null)?.worst_speed_rpm).toBe(9000);
    expect(sweepOf(swept, "target")?.worst_axis).toBe("Fy");
  });
});
