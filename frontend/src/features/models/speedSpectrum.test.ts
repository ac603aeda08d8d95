import { describe, expect, it } from "vitest";
import type { RepOf } from "./representation";
import { defaultMeasuredSpeed, measuredRpm, mergeSpeed, speedSpectrumDependence, speedSpectrumGroup } from "./speedSpectrum";

const RPM = (2 * Math.PI) / 60;
const nb: RepOf<"speed_spectrum"> = { kind: "speed_spectrum", version: 1, axis: "Fx", unit: "N", form: "narrowband_rms", speeds_rad_s: [1000 * RPM, 2000 * RPM, 3000 * RPM], freq_hz: [1, 2], values: [[1, 2], [3, 4], [5, 6]], delta_f_hz: 1, sources: [], variation: null };
const psd: RepOf<"speed_spectrum"> = { ...nb, axis: "Mz", unit: "N m", form: "psd", delta_f_hz: null, speeds_rad_s: [1500 * RPM, 4000 * RPM] };
const lines: RepOf<"line_spectrum"> = { kind: "line_spectrum", version: 1, axis: "Fy", unit: "N", freq_hz: [1], amplitude: [1], amplitude_meaning: "rms", phase_rad: null, labels: [], variation: null };

describe("speed spectra on the version page", () => {
  it("need a speed within the measured range of every axis", () => {
    expect(measuredRpm(nb).map(Math.round)).toEqual([1000, 2000, 3000]);
    expect(measuredRpm(lines)).toEqual([]);
    expect(speedSpectrumDependence([lines]).needed).toBe(false);
    const both = speedSpectrumDependence([nb, psd, lines]);
    expect(both.needed).toBe(true);
    expect(both.minRpm).toBeCloseTo(1500, 9);
    expect(both.maxRpm).toBeCloseTo(3000, 9);
  });

  it("merge with the harmonic model's range", () => {
    const harmonic = { needed: true, minRpm: 500, maxRpm: 2500 };
    const merged = mergeSpeed(harmonic, speedSpectrumDependence([nb]));
    expect(merged.needed).toBe(true);
    expect(merged.minRpm).toBeCloseTo(1000, 9);
    expect(merged.maxRpm).toBeCloseTo(2500, 9);
    expect(mergeSpeed({ needed: false, minRpm: null, maxRpm: null }, harmonic)).toEqual(harmonic);
  });

  it("start at a measured speed and in the model's quantity", () => {
    expect(defaultMeasuredSpeed([nb])).toBe(2000);
    expect(defaultMeasuredSpeed([lines])).toBeNull();
    expect(speedSpectrumGroup([nb, lines])).toEqual({ basis: "bins", axes: ["Fx"], quantities: ["narrowband_rms", "psd"], quantity: "narrowband_rms" });
    expect(speedSpectrumGroup([psd])?.quantity).toBe("psd");
    expect(speedSpectrumGroup([lines])).toBeNull();
  });
});
