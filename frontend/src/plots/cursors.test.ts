import { describe, expect, it } from "vitest";
import { dbUnit, delta, findPeaks, fromDb, harmonics, isPowerUnit, levelDb, median } from "./cursors";

describe("dB", () => {
  it("is 10·log10 for a power quantity and 20·log10 for an amplitude", () => {
    // 1e-6 N²/Hz = −60 dB re 1 N²/Hz; 1e-3 N rms = −60 dB re 1 N rms; 2 N²/Hz = 3.0103 dB
    expect(levelDb(1e-6, true)).toBeCloseTo(-60, 12);
    expect(levelDb(1e-3, false)).toBeCloseTo(-60, 12);
    expect(levelDb(2, true)).toBeCloseTo(3.010299957, 8);
    expect(levelDb(2, false)).toBeCloseTo(6.020599913, 8);
    expect(levelDb(0, true)).toBeNaN();
    expect(levelDb(-1, false)).toBeNaN();
    expect(fromDb(-60, true)).toBeCloseTo(1e-6, 18);
    expect(fromDb(6.020599913, false)).toBeCloseTo(2, 8);
  });

  it("knows power units from amplitude units and states the reference", () => {
    expect(isPowerUnit("N²/Hz")).toBe(true);
    expect(isPowerUnit("(N m)²/Hz")).toBe(true);
    expect(isPowerUnit("1/Hz")).toBe(true);
    expect(isPowerUnit("N rms")).toBe(false);
    expect(isPowerUnit("N m 0-p")).toBe(false);
    expect(dbUnit("N²/Hz")).toBe("dB re 1 N²/Hz");
    expect(dbUnit("N rms")).toBe("dB re 1 N rms");
    expect(dbUnit("")).toBe("dB");
  });
});

describe("harmonic cursor", () => {
  it("marks h·f₀ for h = 1 … N below the top of the axis", () => {
    expect(harmonics(12.5, 4).map((h) => h.freq)).toEqual([12.5, 25, 37.5, 50]);
    expect(harmonics(12.5, 4).map((h) => h.label)).toEqual(["1×", "2×", "3×", "4×"]);
    expect(harmonics(100, 10, 350).map((h) => h.h)).toEqual([1, 2, 3]);
    expect(harmonics(0, 5)).toEqual([]);
    expect(harmonics(Number.NaN, 5)).toEqual([]);
  });
});

describe("delta cursor", () => {
  it("gives Δf, Δvalue and the ratio in dB", () => {
    // PSD from 1e-6 to 1e-4 at 10 → 30 Hz: Δf 20 Hz, ratio 100 = +20 dB (power)
    const p = delta({ x: 10, y: 1e-6 }, { x: 30, y: 1e-4 }, { power: true });
    expect(p.dx).toBe(20);
    expect(p.dy).toBeCloseTo(9.9e-5, 15);
    expect(p.ratio).toBeCloseTo(100, 9);
    expect(p.db).toBeCloseTo(20, 9);
    // amplitude ×10 = +20 dB, ×0.5 = −6.0206 dB
    expect(delta({ x: 1, y: 0.1 }, { x: 2, y: 1 }, { power: false }).db).toBeCloseTo(20, 9);
    expect(delta({ x: 1, y: 2 }, { x: 2, y: 1 }, { power: false }).db).toBeCloseTo(-6.020599913, 8);
    // on a dB axis the difference is B − A
    const d = delta({ x: 5, y: -60 }, { x: 9, y: -47.5 }, { power: true, inDb: true });
    expect(d.db).toBe(12.5);
    expect(d.ratio).toBeNaN();
  });
});

describe("peak readout", () => {
  it("finds the largest peaks with S/N against the median of the neighbouring points", () => {
    const x = Array.from({ length: 41 }, (_, i) => i * 0.5);
    // a floor of 1 with one neighbour at 2 (the median ignores it), a peak of 100 at index 10, 10 at index 30
    const y = x.map(() => 1);
    y[9] = 2;
    y[10] = 100;
    y[30] = 10;
    const peaks = findPeaks(x, y, { count: 2, neighbours: 5, power: true });
    expect(peaks.map((p) => [p.label, p.index, p.x, p.y])).toEqual([
      ["P1", 10, 5, 100],
      ["P2", 30, 15, 10],
    ]);
    expect(peaks[0].floor).toBe(1);
    expect(peaks[0].snrDb).toBeCloseTo(20, 12); // 10·log10(100 / 1)
    expect(peaks[1].snrDb).toBeCloseTo(10, 12);
    // an amplitude quantity: 20·log10
    expect(findPeaks(x, y, { count: 1, neighbours: 5, power: false })[0].snrDb).toBeCloseTo(40, 12);
    // on a dB axis: level − floor
    const db = y.map((v) => 10 * Math.log10(v));
    expect(findPeaks(x, db, { count: 1, neighbours: 5, power: true, inDb: true })[0].snrDb).toBeCloseTo(20, 12);
  });

  it("leaves out the end points and the skirt of a larger peak", () => {
    const y = [50, 1, 1, 8, 9, 1, 1, 1, 3, 1, 1];
    const x = y.map((_, i) => i);
    const peaks = findPeaks(x, y, { count: 3, neighbours: 3, power: false, minSeparation: 3 });
    expect(peaks.map((p) => p.index)).toEqual([4, 8]);
  });

  it("takes the median of an even or odd count, NaN ignored", () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 3, 2])).toBe(2.5);
    expect(median([Number.NaN, 5])).toBe(5);
    expect(median([])).toBeNaN();
  });
});
