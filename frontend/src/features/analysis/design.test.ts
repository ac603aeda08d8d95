import { describe, expect, it } from "vitest";
import { accuracyFromRecord, accuracyFromSmoothing, designRequest, reverseDesign } from "./design";

describe("the design calculator's inputs (POST …/design)", () => {
  it("sends σ/m as a ratio and fs or the margin", () => {
    expect(designRequest({ fHighHz: "1000", accuracyPct: "10", bandwidthHz: "1", fsHz: "", margin: "" })).toEqual({
      body: { f_high_hz: 1000, accuracy: 0.1, effective_bandwidth_hz: 1 },
      errors: {},
    });
    expect(designRequest({ fHighHz: "1000", accuracyPct: "5", bandwidthHz: "0.5", fsHz: "3000", margin: "4" }).body).toEqual({
      f_high_hz: 1000,
      accuracy: 0.05,
      effective_bandwidth_hz: 0.5,
      fs_hz: 3000,
    });
    expect(designRequest({ fHighHz: "1000", accuracyPct: "5", bandwidthHz: "0.5", fsHz: "", margin: "4" }).body?.sampling_margin).toBe(4);
  });

  it("names the fields it refuses, as the server would (eq. 8.2-1: fs > 2 f_h)", () => {
    const r = designRequest({ fHighHz: "1000", accuracyPct: "150", bandwidthHz: "-1", fsHz: "1500", margin: "" });
    expect(r.body).toBeNull();
    expect(r.errors).toEqual({
      accuracy: { key: "form.atMost", params: { max: 100 } },
      effective_bandwidth_hz: { key: "form.positive" },
      fs_hz: { key: "design.fsAboveTwice", params: { min: 2000 } },
    });
    expect(designRequest({ fHighHz: "", accuracyPct: "10", bandwidthHz: "1", fsHz: "", margin: "2" }).errors).toEqual({
      f_high_hz: { key: "form.required" },
      sampling_margin: { key: "form.above", params: { min: 2 } },
    });
  });
});

describe("the reverse design (a record → its accuracy)", () => {
  it("gives back the forward design's N, L, n and σ/m (the server's 1 kHz, 10 %, 1 Hz case)", () => {
    // POST …/design {f_high_hz: 1000, accuracy: 0.1, effective_bandwidth_hz: 1} answered fs 2500 Hz, T 100 s,
    // N 250000, L 12144, n 52 (2n+1 = 105), achieved σ/m 0.09993216746992979.
    const { value, errors } = reverseDesign({ fsHz: "2500", recordS: "100", bandwidthHz: "1" });
    expect(errors).toEqual({});
    expect(value).toMatchObject({ n_samples: 250000, n_zeros: 12144, nfft: 262144, smoothing_n: 52, smoothing_count: 105, nyquist_hz: 1250 });
    expect(value!.accuracy).toBeCloseTo(0.1, 12);
    expect(value!.achieved_accuracy).toBeCloseTo(0.09993216746992979, 12);
    expect(value!.achieved_bandwidth_hz).toBeCloseTo((105 * 2500) / 262144, 12);
  });

  it("gives the demo recording's accuracy at 1 Hz: 8 s → σ/m = 1/√8", () => {
    const { value } = reverseDesign({ fsHz: "3000", recordS: "8", bandwidthHz: "1" });
    expect(value!.accuracy).toBeCloseTo(1 / Math.sqrt(8), 12);
    expect(value!.n_samples).toBe(24000);
    expect(value!.welch_segments).toBe(15);
  });

  it("caps σ/m at 1 (one raw estimate) and checks B_e < fs/2", () => {
    expect(accuracyFromRecord(0.5, 1)).toBe(1);
    expect(accuracyFromSmoothing(1000, 24, 0)).toBe(1);
    expect(accuracyFromSmoothing(1024, 0, 4)).toBeCloseTo(1 / 3, 12);
    expect(reverseDesign({ fsHz: "100", recordS: "10", bandwidthHz: "60" }).errors).toEqual({
      effective_bandwidth_hz: { key: "form.below", params: { max: 50 } },
    });
  });
});
