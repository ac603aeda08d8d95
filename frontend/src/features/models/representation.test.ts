import { describe, expect, it } from "vitest";
import { basisOf, columnUnit, defaultSpeed, plotGroups, scalarParams, speedDependence, tableOf, type RepOf } from "./representation";

// Fixtures are whole bodies as the server sends them (the generated types: every key present).
const lines: RepOf<"line_spectrum"> = {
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
const psd: RepOf<"continuous_spectrum"> = { kind: "continuous_spectrum", version: 1, axis: "Fx", unit: "N", form: "psd", freq_hz: [1, 2], values: [1e-6, 2e-6], delta_f_hz: null, phase_rad: null, interpolation: "log-log", variation: null };
const harmonic: RepOf<"harmonic_model"> = { kind: "harmonic_model", version: 1, axis: "Fz", unit: "N", h: [1, 2], coefficient: [1e-6, 2e-7], coefficient_unit: "kg m", speed_unit: "rad/s", phase_rad: null, labels: [], speed_min_rad_s: 104.71975511965977, speed_max_rad_s: 418.8790204786391 };
const stats: RepOf<"statistics"> = {
  kind: "statistics",
  version: 1,
  axis: "Mz",
  unit: "N m",
  mean: 0.001,
  sigma: 0.002,
  three_sigma: 0.006,
  rms: 0.0022,
  time_rate_value: 0.0061,
  zero_to_peak: 0.007,
  peak_to_peak: 0.014,
  sigma_form: "time-series",
  time_rate_fraction: 0.997,
  n_samples: 1000,
  spike_exclusion: "none",
};
const ideal = (shape: RepOf<"ideal_waveform">["shape"], fields: Partial<RepOf<"ideal_waveform">> = {}): RepOf<"ideal_waveform"> => ({
  kind: "ideal_waveform",
  version: 1,
  axis: "Mz",
  unit: "N m",
  shape,
  amplitude: null,
  onset_s: 0,
  pulse_width_s: null,
  h_m: null,
  tau_m_s: null,
  tau_0_s: null,
  period_s: null,
  output: "torque",
  ...fields,
});

describe("parameters with units", () => {
  it("leave the table's lists out of the scalars and give each scalar its unit", () => {
    expect(scalarParams(lines)).toEqual([
      { field: "amplitude_meaning", value: "rms", unit: "" },
      { field: "variation", value: null, unit: "" },
    ]);
    expect(scalarParams(stats)).toContainEqual({ field: "sigma", value: 0.002, unit: "N m" });
    expect(scalarParams(stats)).toContainEqual({ field: "time_rate_fraction", value: 0.997, unit: "1" });
    expect(scalarParams(harmonic)).toContainEqual({ field: "speed_max_rad_s", value: 418.8790204786391, unit: "rad/s" });
    const perSpeed: RepOf<"speed_spectrum"> = { kind: "speed_spectrum", version: 1, axis: "Fx", unit: "N", form: "psd", speeds_rad_s: [100, 200, 300], freq_hz: [1, 2], values: [[1, 2], [3, 4], [5, 6]], delta_f_hz: null, sources: [], variation: null };
    expect(scalarParams(perSpeed)).toEqual([
      { field: "form", value: "psd", unit: "" },
      { field: "n_speeds", value: 3, unit: "" },
      { field: "n_bins", value: 2, unit: "" },
      { field: "delta_f_hz", value: null, unit: "Hz" },
      { field: "variation", value: null, unit: "" },
    ]);
    expect(scalarParams(ideal("impulse", { amplitude: 2, onset_s: 0.01, pulse_width_s: 0.002 }))).toEqual([
      { field: "shape", value: "impulse", unit: "" },
      { field: "amplitude", value: 2, unit: "N m s" },
      { field: "onset_s", value: 0.01, unit: "s" },
      { field: "pulse_width_s", value: 0.002, unit: "s" },
      { field: "h_m", value: null, unit: "N m s" },
      { field: "tau_m_s", value: null, unit: "s" },
      { field: "tau_0_s", value: null, unit: "s" },
      { field: "period_s", value: null, unit: "s" },
      { field: "output", value: "torque", unit: "" },
    ]);
    expect(scalarParams(ideal("rectangular", { h_m: 0.5, tau_m_s: 0.1, period_s: 1 }))).toContainEqual({ field: "h_m", value: 0.5, unit: "N m s" });
    const waveform: RepOf<"measured_waveform"> = { kind: "measured_waveform", version: 1, axis: "Fx", unit: "N", fs_hz: 1000, t0_s: 0, samples: [1, 2, 3], max_abs: 3, max_rate_per_s: 1000 };
    expect(scalarParams(waveform)).toContainEqual({ field: "n_samples", value: 3, unit: "" });
    expect(scalarParams(waveform)).toContainEqual({ field: "max_rate_per_s", value: 1000, unit: "N/s" });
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
    expect(basisOf(ideal("step", { amplitude: 1 }))).toBe("none");
    expect(basisOf(ideal("trapezoidal", { h_m: 1, tau_m_s: 0.1, tau_0_s: 0.01, period_s: 1 }))).toBe("lines");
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
