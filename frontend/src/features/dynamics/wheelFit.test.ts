import { describe, expect, it } from "vitest";
import {
  NO_MODES,
  defaultComponent,
  fitOptions,
  fittedComponents,
  fittedModeCount,
  flagKinds,
  modeBody,
  modeChoiceFromQuery,
  modeChoiceQuery,
  modeQuery,
  relativeUncertainty,
  type FittedHarmonic,
} from "./wheelFit";

const harmonic = (over: Partial<FittedHarmonic>): FittedHarmonic => ({
  label: "2N",
  h: 2,
  coefficient: { value: 3e-7, unit: "kg m" },
  ...over,
});

const SUMMARY = {
  components: [
    { name: "Fx", unit: "N", coefficient_unit: "kg m", harmonics: [], modes: [] },
    { name: "Fy", unit: "N", coefficient_unit: "kg m", harmonics: [], modes: [{ kind: "fixed", freq_hz: 150, damping_ratio: 0.03 }] },
  ],
};

describe("the wheel-fit summary", () => {
  it("reads the components, and none from a summary without them", () => {
    expect(fittedComponents(SUMMARY).map((c) => c.name)).toEqual(["Fx", "Fy"]);
    expect(fittedComponents({})).toEqual([]);
    expect(fittedComponents(null)).toEqual([]);
  });

  it("names what a flag says", () => {
    expect(flagKinds(harmonic({ flagged: false, flag_reason: "" }))).toEqual([]);
    expect(flagKinds(harmonic({ flagged: true, flag_reason: "relative residual 0.31 > 0.1" }))).toEqual(["residual"]);
    expect(flagKinds(harmonic({ flagged: true, flag_reason: "amplitude grows as Ω^3.02, not Ω²" }))).toEqual(["exponent"]);
    expect(
      flagKinds(harmonic({ flagged: true, flag_reason: "relative residual 0.2 > 0.1; amplitude grows as Ω^2.9, not Ω²" })),
    ).toEqual(["residual", "exponent"]);
    expect(flagKinds(harmonic({ flagged: true, flag_reason: null }))).toEqual(["other"]);
  });

  it("gives relative uncertainties only when both numbers are there", () => {
    expect(relativeUncertainty(150, 0.3)).toBeCloseTo(0.002);
    expect(relativeUncertainty(-2, 0.1)).toBeCloseTo(0.05);
    expect(relativeUncertainty(0, 0.1)).toBeNull();
    expect(relativeUncertainty(1, null)).toBeNull();
    expect(relativeUncertainty(1, Number.NaN)).toBeNull();
  });

  it("picks the waterfall's channel, else the first component with a mode", () => {
    const components = fittedComponents(SUMMARY);
    expect(defaultComponent(components, "Fx")).toBe("Fx");
    expect(defaultComponent(components, "Mz")).toBe("Fy");
    expect(defaultComponent(components)).toBe("Fy");
    expect(defaultComponent([])).toBeNull();
  });
});

describe("show fitted modes from …", () => {
  it("asks the server for nothing without a choice", () => {
    expect(modeQuery(NO_MODES)).toEqual({});
    expect(modeQuery({ fitId: null, component: "Fx" })).toEqual({});
  });

  it("sends the fit and the component (the server's default when none)", () => {
    expect(modeQuery({ fitId: "f1", component: null })).toEqual({ wheel_fit_id: "f1" });
    expect(modeQuery({ fitId: "f1", component: "Fy" })).toEqual({ wheel_fit_id: "f1", wheel_fit_component: "Fy" });
    expect(modeBody({ fitId: "f1", component: "Fy" })).toEqual({ wheel_fit_id: "f1", wheel_fit_component: "Fy" });
  });

  it("keeps the choice in the page's query", () => {
    const choice = { fitId: "f1", component: "Fy" };
    const q = new URLSearchParams(Object.entries(modeChoiceQuery(choice)).filter(([, v]) => v !== null) as [string, string][]);
    expect(modeChoiceFromQuery(q)).toEqual(choice);
    expect(modeChoiceFromQuery(new URLSearchParams())).toEqual(NO_MODES);
    expect(modeChoiceQuery(NO_MODES)).toEqual({ modes_from: null, modes_component: null });
  });

  it("offers the wheel fits newest first", () => {
    const items = [
      { id: "aaaaaaaa-1", kind: "wheel_fit", equipment_id: "e", created_at: "2026-01-01T10:00:00Z" },
      { id: "bbbbbbbb-2", kind: "gyro_validity", equipment_id: "e", created_at: "2026-01-03T10:00:00Z" },
      { id: "cccccccc-3", kind: "wheel_fit", equipment_id: "e", created_at: "2026-01-02T10:00:00Z" },
    ];
    expect(fitOptions(items, (d) => d.slice(0, 10))).toEqual([
      { value: "cccccccc-3", label: "2026-01-02 · cccccccc" },
      { value: "aaaaaaaa-1", label: "2026-01-01 · aaaaaaaa" },
    ]);
  });

  it("counts the fitted-mode lines the server drew", () => {
    expect(fittedModeCount({ data: [{ meta: { role: "heatmap" } }, { meta: { role: "fitted-mode" } }, {}] })).toBe(1);
    expect(fittedModeCount(null)).toBe(0);
  });
});
