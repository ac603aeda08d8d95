import { describe, expect, it } from "vitest";
import { basisOf, columnUnit, defaultSpeed, plotGroups, scalarParams, speedDependence, tableOf, type Rep } from "./representation";

const lines: Rep = {
  kind: "line_spectrum",
  version: 1,
  axis: "Mx",
  unit: "N m",
  freq_hz: [33.3, 66.7],
  amplitude: [0.01, 0.002],
  amplitude_meaning: "rms",
  phase_rad: null,
  labels: ["1N", "2N"],
  variation: null,
};
const psd: Rep = { kind: "continuous_spectrum", version: 1, axis: "Fx", unit: "N", form: "psd", freq_hz: [1, 2], values: [1e-6, 2e-6], delta_f_hz: null, phase_rad: null, interpolation: "log-log", variation: null };
const harmonic: Rep = { kind: "harmonic_model", version: 1, axis: "Fz", unit: "N", h: [1, 2], coefficient: [1e-6, 2e-7], coefficient_unit: "kg m", speed_unit: "rad/s", phase_rad: null, labels: [], speed_min_rad_s: 104.71975511965977, speed_max_rad_s: 418.8790204786391 };
const stats: Rep = { kind: "statistics", version: 1, axis: "Mz", unit: "N m", mean: 0.001, sigma: 0.002, rms: 0.0022, time_rate_fraction: 0.997, sigma_form: "time-series" };

describe("parameters with units", () => {
  it("leave the table's lists out of the scalars and give each scalar its unit", () => {
    expect(scalarParams(lines)).toEqual([
      { field: "amplitude_meaning", value: "rms", unit: "" },
      { field: "variation", value: null, unit: "" },
    ]);
    expect(scalarParams(stats)).toContainEqual({ field: "sigma", value: 0.002, unit: "N m" });
    expect(scalarParams(stats)).toContainEqual({ field: "time_rate_fraction", value: 0.997, unit: "1" });
    expect(scalarParams(harmonic)).toContainEqual({ field: "speed_max_rad_s", value: 418.8790204786391, unit: "rad/s" });
    const perSpeed: Rep = { kind: "speed_spectrum", version: 1, axis: "Fx", unit: "N", form: "psd", speeds_rad_s: [100, 200, 300], freq_hz: [1, 2], values: [[1, 2], [3, 4], [5, 6]], delta_f_hz: null, sources: null };
    expect(scalarParams(perSpeed)).toEqual([
      { field: "form", value: "psd", unit: "" },
      { field: "n_speeds", value: 3, unit: "" },
      { field: "n_bins", value: 2, unit: "" },
      { field: "delta_f_hz", value: null, unit: "Hz" },
      { field: "sources", value: null, unit: "" },
    ]);
    expect(scalarParams({ kind: "ideal_waveform", axis: "Mz", unit: "N m", shape: "impulse", amplitude: 2, h_m: null, tau_m_s: 0.1 })).toEqual([
      { field: "shape", value: "impulse", unit: "" },
      { field: "amplitude", value: 2, unit: "N m s" },
      { field: "h_m", value: null, unit: "N m s" },
      { field: "tau_m_s", value: 0.1, unit: "s" },
    ]);
    expect(scalarParams({ kind: "measured_waveform", axis: "Fx", unit: "N", fs_hz: 1000, samples: [1, 2, 3], t0_s: 0 })).toContainEqual({ field: "n_samples", value: 3, unit: "" });
  });

  it("make the table of the kind with the export's units", () => {
    const t = tableOf(lines)!;
    expect(t.columns.map((c) => [c.field, c.unit])).toEqual([
      ["freq_hz", "Hz"],
      ["amplitude", "N m rms"],
      ["labels", ""],
    ]);
    expect(t.rows).toEqual([
      [33.3, 0.01, "1N"],
      [66.7, 0.002, "2N"],
    ]);
    expect(columnUnit(psd, "values")).toBe("N^2/Hz");
    expect(columnUnit({ ...psd, unit: "N m" }, "values")).toBe("(N m)^2/Hz");
    expect(columnUnit({ ...psd, form: "narrowband_rms" }, "values")).toBe("N rms");
    expect(columnUnit(harmonic, "coefficient")).toBe("kg m");
    expect(tableOf(stats)).toBeNull();
  });
});

describe("plots", () => {
  it("group line-like axes as stems and continuous ones as spectra, in the quantity they state", () => {
    expect(basisOf(lines)).toBe("lines");
    expect(basisOf(harmonic)).toBe("lines");
    expect(basisOf(psd)).toBe("bins");
    expect(basisOf(stats)).toBe("none");
    expect(basisOf({ kind: "ideal_waveform", axis: "x", unit: "N", shape: "step" })).toBe("none");
    expect(basisOf({ kind: "ideal_waveform", axis: "x", unit: "N", shape: "trapezoidal" })).toBe("lines");
    const groups = plotGroups([lines, psd, stats, { ...lines, axis: "My" }]);
    expect(groups.map((g) => [g.basis, g.axes, g.quantity])).toEqual([
      ["lines", ["Mx", "My"], "line_rms"],
      ["bins", ["Fx"], "psd"],
    ]);
    expect(plotGroups([harmonic])[0].quantity).toBe("line_0p");
    expect(plotGroups([{ ...psd, form: "narrowband_rms" }])[0].quantity).toBe("narrowband_rms");
    expect(plotGroups([stats])).toEqual([]);
  });

  it("ask for a speed when a model depends on it, inside its range", () => {
    expect(speedDependence([lines]).needed).toBe(false);
    const dep = speedDependence([harmonic]);
    expect(dep.needed).toBe(true);
    expect(dep.minRpm).toBeCloseTo(1000, 9);
    expect(dep.maxRpm).toBeCloseTo(4000, 9);
    expect(defaultSpeed(dep)).toBe(2500);
    expect(defaultSpeed({ minRpm: null, maxRpm: null })).toBe(3000);
  });
});
