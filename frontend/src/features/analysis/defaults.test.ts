import { describe, expect, it } from "vitest";
import {
  accuracyFromSegments,
  nextPowerOfTwo,
  paramFields,
  resolvePreprocessing,
  resolveSpectral,
  segmentCount,
  windowValues,
  windowsOf,
} from "./defaults";
import { DRIVE, WHEEL_AIR, WHEEL_KISTLER } from "./testing/defaults";

const COEFFICIENTS = WHEEL_KISTLER.windows;

describe("the server's defaults (GET …/analysis-defaults)", () => {
  it("list the parameter fields of each kind and the windows of table VI.1-1", () => {
    expect(paramFields(WHEEL_KISTLER, "spectrum")).toContain("snr_threshold_db");
    expect(paramFields(WHEEL_KISTLER, "statistics")).not.toContain("window");
    expect(paramFields(WHEEL_KISTLER, "nonsense")).toEqual([]);
    expect(windowsOf(WHEEL_KISTLER)).toEqual(["rectangular", "hanning", "hamming", "blackman-harris", "flattop"]);
  });
});

describe("resolveSpectral (resolve_spectral)", () => {
  const wheel = WHEEL_KISTLER;
  const drive = DRIVE;

  it("takes the default resolution: 1 Hz at 3 kHz is 3000 samples", () => {
    const r = resolveSpectral({}, wheel, 3000, 24000);
    expect(r.errors).toEqual([]);
    expect(r.value).toEqual({ window: "hanning", segment_samples: 3000, segment_s: 1, nfft: 3000, df_hz: 1, overlap: 0.5, average: "mean" });
  });

  it("pads the paddle drive's 2 s segments to the next power of two (6000 → 8192 at 3 kHz)", () => {
    const r = resolveSpectral({}, drive, 3000, 540000);
    expect(r.value?.segment_samples).toBe(6000);
    expect(r.value?.nfft).toBe(8192);
    // A segment given explicitly is not padded by default.
    expect(resolveSpectral({ segment_samples: 8192 }, drive, 3000, 540000).value?.nfft).toBe(8192);
    expect(resolveSpectral({ segment_s: 2 }, drive, 3000, 540000).value?.nfft).toBe(6000);
  });

  it("shortens a default segment longer than the record, with a note", () => {
    const r = resolveSpectral({}, WHEEL_AIR, 200, 1000);
    expect(r.value?.segment_samples).toBe(1000); // 20 s default, 5 s record
    expect(r.notes.map((n) => n.key)).toEqual(["resolve.noteWholeRecord"]);
  });

  it("refuses what the server refuses, naming the field", () => {
    expect(resolveSpectral({ resolution_hz: 0.1 }, wheel, 3000, 24000).errors).toEqual([
      expect.objectContaining({ field: "resolution_hz", key: "resolve.segmentTooLong" }),
    ]);
    expect(resolveSpectral({ resolution_hz: 1, segment_s: 1 }, wheel, 3000, 24000).errors[0]).toMatchObject({
      field: "segment_s",
      key: "resolve.oneSegment",
    });
    expect(resolveSpectral({ nfft: 1024 }, wheel, 3000, 24000).errors[0]).toMatchObject({ field: "nfft", key: "resolve.nfftShort" });
    expect(resolveSpectral({ resolution_hz: 3000 }, wheel, 3000, 24000).errors[0]).toMatchObject({ key: "resolve.segmentTooShort" });
  });

  it("floors seconds × fs with the server's tolerance", () => {
    // 0.29 s at 100 Hz = 28.999999999999996 samples in binary: floor(x + 1e-9) = 29, as in Python.
    expect(0.29 * 100).toBeLessThan(29);
    expect(resolveSpectral({ segment_s: 0.29 }, wheel, 100, 1000).value?.segment_samples).toBe(29);
    expect(nextPowerOfTwo(3000)).toBe(4096);
    expect(nextPowerOfTwo(4096)).toBe(4096);
  });
});

describe("resolvePreprocessing (resolve_preprocessing)", () => {
  const drive = DRIVE;
  it("fills the device's defaults and drops a default low-pass above Nyquist", () => {
    expect(resolvePreprocessing({}, drive, 3000).value).toEqual({
      remove_mean: true,
      detrend_order: null,
      highpass_hz: null,
      lowpass_hz: 250,
      filter_order: null,
    });
    const low = resolvePreprocessing({}, drive, 400);
    expect(low.value?.lowpass_hz).toBeNull();
    expect(low.notes[0]).toMatchObject({ key: "resolve.noteLowpassDropped" });
  });

  it("applies no default for statistics and checks the cut-offs", () => {
    expect(resolvePreprocessing({}, null, 3000).value).toMatchObject({ remove_mean: false, lowpass_hz: null });
    expect(resolvePreprocessing({ lowpass_hz: 1500 }, null, 3000).errors[0]).toMatchObject({ field: "lowpass_hz", key: "resolve.aboveNyquist" });
    expect(resolvePreprocessing({ highpass_hz: 100, lowpass_hz: 50 }, null, 3000).errors[0]).toMatchObject({
      field: "highpass_hz",
      key: "resolve.highAboveLow",
    });
  });
});

describe("the accuracy of the segment grid", () => {
  it("counts the segments as make_segment_grid does", () => {
    expect(segmentCount(24000, 3000, 0.5)).toBe(15); // the demo's 8 s at 3 kHz, 1 s segments
    expect(segmentCount(24000, 3000, 0)).toBe(8);
    expect(segmentCount(1000, 3000, 0.5)).toBe(0);
  });

  it("gives the server's σ/m for the demo spectrum (Hanning, 50 %, K = 15)", () => {
    // summary.grid.normalised_random_error of the demo spectrum: 0.2647909468753956
    expect(accuracyFromSegments(15, 3000, 0.5, "hanning", COEFFICIENTS)).toBeCloseTo(0.2647909468753956, 9);
    expect(accuracyFromSegments(16, 256, 0, "hanning", COEFFICIENTS)).toBeCloseTo(0.25, 12);
  });

  it("evaluates the symmetric windows of table VI.1-1", () => {
    const w = windowValues("hanning", 5, COEFFICIENTS);
    expect(Array.from(w)).toEqual([0, 0.5, 1, 0.5, 0].map((v): unknown => expect.closeTo(v, 12)));
    const h = windowValues("hamming", 3, COEFFICIENTS);
    expect(h[0]).toBeCloseTo(0.08, 12);
    expect(h[1]).toBeCloseTo(1, 12);
    expect(Array.from(windowValues("rectangular", 3, COEFFICIENTS))).toEqual([1, 1, 1]);
    const f = windowValues("flattop", 5, COEFFICIENTS);
    expect(f[2]).toBeCloseTo(0.21557895 + 0.41663158 + 0.277263158 + 0.083578947 + 0.006947368, 9);
  });
});
