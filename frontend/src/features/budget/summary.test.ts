import { describe, expect, it } from "vitest";
import { allocationAdvice, allocationTable, marginRatio, rankedContributions, readSummary, verdictRows } from "./summary";

// the numbers of the demo's nominal scenario (docs/budget.md "The demo"): σ_total ≈ 4.6 µrad, the
// cryocooler ≈ 99.9 % of σ², its scale ≈ 0.21 brings it to the 1 µrad limit
const summary = readSummary({
  verdict: "fail",
  outputs: [
    { name: "camera.los_x", unit: "rad", rms: 5e-6 },
    { name: "camera.los_y", unit: "rad", rms: 1e-6 },
  ],
  metrics: [
    { output: "camera.los_y", metric: "jitter", window_s: 1, averaging_window_s: null, value: 0.5e-6, limit: 1e-6, verdict: "pass", worst_speeds_rpm: null, pass_at_every_speed: true },
    { output: "camera.los_x", metric: "jitter", window_s: 1, averaging_window_s: null, value: 4.6e-6, limit: 1e-6, verdict: "fail", worst_speeds_rpm: null, pass_at_every_speed: false },
  ],
  contributions: [
    { source: "RW1", output: "camera.los_x", metric: "jitter", sigma: 0.1e-6, share: 0.0005 },
    { source: "CC1", output: "camera.los_x", metric: "jitter", sigma: 4.598e-6, share: 0.999 },
    { source: "RW2", output: "camera.los_x", metric: "jitter", sigma: 0.1e-6, share: 0.0005 },
    { source: "CC1", output: "camera.los_y", metric: "jitter", sigma: 0.5e-6, share: 1.0 },
    { source: "RW1", output: "camera.los_y", metric: "jitter", sigma: 0, share: 0 },
  ],
  allocation: [
    { source: "RW1", output: "camera.los_x", metric: "jitter", scale: 0 },
    { source: "CC1", output: "camera.los_x", metric: "jitter", scale: 0.2174 },
    { source: "RW1", output: "camera.los_y", metric: "jitter", scale: null },
    { source: "CC1", output: "camera.los_y", metric: "jitter", scale: 2.0 },
  ],
});

describe("budget tables", () => {
  it("ranks contributions by share, ties by source, and filters by output", () => {
    const x = rankedContributions(summary, { output: "camera.los_x" });
    expect(x.map((c) => [c.rank, c.source])).toEqual([
      [1, "CC1"],
      [2, "RW1"],
      [3, "RW2"],
    ]);
    expect(rankedContributions(summary)).toHaveLength(5);
  });

  it("the allocation table: smallest scale first, allowed σ = k·σ, ∞ last", () => {
    const rows = allocationTable(summary);
    expect(rows.map((r) => [r.source, r.output, r.advice])).toEqual([
      ["RW1", "camera.los_x", "zero"],
      ["CC1", "camera.los_x", "tighten"],
      ["CC1", "camera.los_y", "ok"],
      ["RW1", "camera.los_y", "unlimited"],
    ]);
    expect(rows[1].allowedSigma).toBeCloseTo(0.2174 * 4.598e-6, 18);
    expect(rows[3].allowedSigma).toBeNull();
    expect(allocationAdvice(1)).toBe("ok");
    expect(allocationAdvice(0.999)).toBe("tighten");
  });

  it("verdict rows: the failing, tightest metric first; margins limit/value", () => {
    expect(verdictRows(summary).map((m) => m.output)).toEqual(["camera.los_x", "camera.los_y"]);
    expect(marginRatio({ value: 4e-6, limit: 1e-6 })).toBeCloseTo(0.25, 12);
    expect(marginRatio({ value: 0, limit: 1e-6 })).toBe(Infinity);
  });

  it("reads a partial summary with empty tables", () => {
    const s = readSummary({});
    expect(s.verdict).toBe("fail");
    expect(s.metrics).toEqual([]);
    expect(s.sweep).toBeNull();
  });
});
