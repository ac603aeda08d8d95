/**
 * A version's representations (the science dicts of the server, one per axis) as the version page shows
 * them: the scalar parameters with their units, the table of the kind (the columns of the CSV export,
 * ``dmhub/disturbance_models/document.py`` CSV_COLUMNS, with the same unit rules), and how each axis is
 * plotted — lines as stems (line spectrum, harmonic model at a speed, sine and Fourier series, periodic
 * ideal waveforms), continuous spectra and measured waveforms as spectra, statistics not at all.
 *
 * A representation is the generated type (``VersionRead["representations"]``): a union discriminated on
 * ``kind`` of the server's bodies (``LineSpectrumBody`` …), so a check of ``kind`` narrows it to its fields.
 */
import type { VersionRead } from "./types";

/** A representation as the server sends it (one of the kinds' bodies, by ``kind``). */
export type Rep = VersionRead["representations"][number];
/** The kinds of the server's registry. */
export type RepKind = Rep["kind"];
/** The body of one kind. */
export type RepOf<K extends RepKind> = Extract<Rep, { kind: K }>;

/** The fields of a representation by name (the table and parameter views walk them generically). */
export function fieldsOf(rep: Rep): Readonly<Record<string, unknown>> {
  return rep;
}

export interface Column {
  field: string;
  label: string;
  unit: string;
}

const COLUMNS: Partial<Record<RepKind, [string, string][]>> = {
  line_spectrum: [["freq_hz", "frequency"], ["amplitude", "amplitude"], ["phase_rad", "phase"], ["labels", "label"]],
  continuous_spectrum: [["freq_hz", "frequency"], ["values", "value"], ["phase_rad", "phase"]],
  sine_series: [["omega_rad_s", "omega"], ["amplitude", "amplitude"], ["phase_rad", "phase"]],
  fourier_series: [["a_n", "a_n"], ["b_n", "b_n"]],
  harmonic_model: [["h", "h"], ["coefficient", "coefficient"], ["phase_rad", "phase"], ["labels", "label"]],
};

/** ``(N m)^2/Hz`` for a unit with a space, ``N^2/Hz`` otherwise (the server's spelling). */
export function squared(unit: string): string {
  return unit.includes(" ") ? `(${unit})^2/Hz` : `${unit}^2/Hz`;
}

/** The unit of a table column, as the CSV export writes it. */
export function columnUnit(rep: Rep, field: string): string {
  const unit = rep.unit;
  switch (field) {
    case "freq_hz":
      return "Hz";
    case "omega_rad_s":
      return "rad/s";
    case "phase_rad":
      return "rad";
    case "labels":
    case "h":
      return "";
  }
  if (rep.kind === "line_spectrum" && field === "amplitude") return `${unit} ${rep.amplitude_meaning}`.trim();
  if (rep.kind === "continuous_spectrum") {
    if (rep.form === "psd") return squared(unit);
    if (rep.form === "narrowband_rms") return `${unit} rms`;
    return `${unit} 0-p`;
  }
  if (rep.kind === "harmonic_model" && field === "coefficient") return rep.coefficient_unit;
  if (rep.kind === "sine_series" && field === "amplitude") return `${unit} 0-p`;
  return unit;
}

/** The table of a representation (null when the kind has none, or a measured waveform's samples). */
export function tableOf(rep: Rep): { columns: Column[]; rows: unknown[][] } | null {
  const spec = COLUMNS[rep.kind];
  if (!spec) return null;
  const fields = fieldsOf(rep);
  const list = (field: string): unknown[] => {
    const value = fields[field];
    return Array.isArray(value) ? (value as unknown[]) : [];
  };
  const present = spec.filter(([field]) => list(field).length > 0);
  if (present.length === 0) return null;
  const n = Math.max(...present.map(([field]) => list(field).length));
  const columns = present.map(([field, label]) => ({ field, label, unit: columnUnit(rep, field) }));
  const rows = Array.from({ length: n }, (_, i) => present.map(([field]) => list(field)[i] ?? null));
  return { columns, rows };
}

const TABLE_FIELDS = new Set(Object.values(COLUMNS).flatMap((c) => (c ?? []).map(([f]) => f)));
const SKIP = new Set(["kind", "version", "axis", "unit"]);
const IN_UNIT = new Set(["mean", "sigma", "three_sigma", "rms", "time_rate_value", "zero_to_peak", "peak_to_peak", "a0", "max_abs"]);

/** The unit of a scalar parameter, from the kind and the field's name. */
export function scalarUnit(rep: Rep, field: string): string {
  const unit = rep.unit;
  if (IN_UNIT.has(field)) return unit;
  if (rep.kind === "ideal_waveform") {
    if (field === "amplitude") {
      const shape = rep.shape;
      return shape === "impulse" ? `${unit} s` : shape === "ramp" ? `${unit}/s` : unit;
    }
    if (field === "h_m") return `${unit} s`;
  }
  if (field === "max_rate_per_s") return `${unit}/s`;
  if (field === "delta_f_hz" || /_hz$/.test(field)) return "Hz";
  if (/_rad_s$/.test(field)) return "rad/s";
  if (/_rpm$/.test(field)) return "rpm";
  if (/_rad$/.test(field)) return "rad";
  if (/_s$/.test(field)) return "s";
  if (/_c$/.test(field)) return "°C";
  if (/_kg$/.test(field)) return "kg";
  if (/_kg_m2$/.test(field)) return "kg m^2";
  if (/_n_m$/.test(field)) return "N m";
  if (/_m$/.test(field)) return "m";
  if (field === "time_rate_fraction") return "1";
  return "";
}

export interface ScalarParam {
  field: string;
  value: unknown;
  unit: string;
}

/** The representation's scalar parameters (lists of the kind's table and the common fields left out). */
export function scalarParams(rep: Rep): ScalarParam[] {
  const out: ScalarParam[] = [];
  for (const [field, value] of Object.entries(fieldsOf(rep))) {
    if (SKIP.has(field)) continue;
    if (COLUMNS[rep.kind] && TABLE_FIELDS.has(field) && (Array.isArray(value) || value === null)) continue;
    if (rep.kind === "measured_waveform" && field === "samples") {
      out.push({ field: "n_samples", value: Array.isArray(value) ? value.length : 0, unit: "" });
      continue;
    }
    if (rep.kind === "speed_spectrum" && Array.isArray(value)) {
      // its table is speeds × bins (drawn as a heatmap and at a speed): only its size is a parameter here
      if (field === "speeds_rad_s") out.push({ field: "n_speeds", value: value.length, unit: "" });
      if (field === "freq_hz") out.push({ field: "n_bins", value: value.length, unit: "" });
      continue;
    }
    out.push({ field, value, unit: scalarUnit(rep, field) });
  }
  return out;
}

// --- plotting ---------------------------------------------------------------------------------------------

export type Basis = "lines" | "bins" | "none";

const LINE_KINDS = new Set<RepKind>(["line_spectrum", "harmonic_model", "sine_series", "fourier_series"]);
const BIN_KINDS = new Set<RepKind>(["continuous_spectrum", "measured_waveform"]);

export function basisOf(rep: Rep): Basis {
  if (LINE_KINDS.has(rep.kind)) return "lines";
  if (rep.kind === "ideal_waveform") return rep.shape === "rectangular" || rep.shape === "trapezoidal" ? "lines" : "none";
  if (BIN_KINDS.has(rep.kind)) return "bins";
  return "none";
}

export type Quantity = "psd" | "narrowband_rms" | "line_0p" | "line_rms";

export interface PlotGroup {
  basis: "lines" | "bins";
  axes: string[];
  quantities: Quantity[];
  quantity: Quantity;
}

/**
 * The figures of a version: one per basis (all line-like axes in one stem figure, all spectra in one
 * spectrum figure), each with the quantities it can be drawn in and the default — the quantity the model
 * itself states (a line spectrum of rms lines → line_rms, a PSD → psd).
 */
export function plotGroups(reps: readonly Rep[]): PlotGroup[] {
  const groups: PlotGroup[] = [];
  const lines = reps.filter((r) => basisOf(r) === "lines");
  const bins = reps.filter((r) => basisOf(r) === "bins");
  if (lines.length > 0) {
    const rms = lines.every((r) => r.kind === "line_spectrum" && r.amplitude_meaning === "rms");
    groups.push({ basis: "lines", axes: lines.map((r) => r.axis), quantities: ["line_rms", "line_0p", "narrowband_rms"], quantity: rms ? "line_rms" : "line_0p" });
  }
  if (bins.length > 0) {
    const psd = bins.every((r) => r.kind === "measured_waveform" || (r.kind === "continuous_spectrum" && r.form === "psd"));
    groups.push({ basis: "bins", axes: bins.map((r) => r.axis), quantities: ["narrowband_rms", "psd"], quantity: psd ? "psd" : "narrowband_rms" });
  }
  return groups;
}

/** Does any axis need a speed to be evaluated (a harmonic model)? and its range in rpm, if stated. */
export function speedDependence(reps: readonly Rep[]): { needed: boolean; minRpm: number | null; maxRpm: number | null } {
  const harmonic = reps.filter((r): r is RepOf<"harmonic_model"> => r.kind === "harmonic_model");
  if (harmonic.length === 0) return { needed: false, minRpm: null, maxRpm: null };
  const toRpm = (v: number | null) => (v === null ? null : (v * 60) / (2 * Math.PI));
  const mins = harmonic.map((r) => toRpm(r.speed_min_rad_s)).filter((v): v is number => v !== null);
  const maxs = harmonic.map((r) => toRpm(r.speed_max_rad_s)).filter((v): v is number => v !== null);
  return { needed: true, minRpm: mins.length ? Math.max(...mins) : null, maxRpm: maxs.length ? Math.min(...maxs) : null };
}

/** A default speed to show a speed-dependent model at: the middle of its range, else 3000 rpm. */
export function defaultSpeed(dep: { minRpm: number | null; maxRpm: number | null }): number {
  if (dep.minRpm !== null && dep.maxRpm !== null) return Math.round((dep.minRpm + dep.maxRpm) / 2);
  if (dep.maxRpm !== null) return Math.round(dep.maxRpm / 2);
  return 3000;
}

/** The item of the electronic data a provenance says it came from: "lines", "spectrum", "manual" … */
export function provenanceMethod(provenance: Record<string, unknown> | null | undefined): string {
  const m = provenance?.method;
  return typeof m === "string" && m ? m : "—";
}
