/**
 * The speed spectrum (``kind: "speed_spectrum"``, backend/dmhub/science/representations.py
 * SpeedSpectrum): one continuous spectrum per measured speed of a waterfall. The version page shows it at
 * a speed (``…/figure?speed_rpm=``, interpolated in power between the measured speeds, refused outside
 * them) and as a heatmap of its rows (``…/speed-figure``). These helpers add it to the generic ones of
 * ``models/representation.ts``, which know the harmonic model only.
 */
import type { PlotGroup, Quantity, Rep, RepOf } from "./representation";

export const SPEED_SPECTRUM = "speed_spectrum";

export interface SpeedDependence {
  needed: boolean;
  minRpm: number | null;
  maxRpm: number | null;
}

const RAD_S_TO_RPM = 60 / (2 * Math.PI);

export function isSpeedSpectrum(rep: Rep): rep is RepOf<"speed_spectrum"> {
  return rep.kind === SPEED_SPECTRUM;
}

/** The measured speeds of a speed spectrum [rpm] (empty for any other kind). */
export function measuredRpm(rep: Rep): number[] {
  if (!isSpeedSpectrum(rep)) return [];
  return rep.speeds_rad_s.map((v) => v * RAD_S_TO_RPM);
}

/** Where the speed spectra of these axes are all defined: the intersection of their measured ranges. */
export function speedSpectrumDependence(reps: readonly Rep[]): SpeedDependence {
  const ranges = reps.filter(isSpeedSpectrum).map(measuredRpm).filter((s) => s.length > 0);
  if (ranges.length === 0) return { needed: false, minRpm: null, maxRpm: null };
  return { needed: true, minRpm: Math.max(...ranges.map((s) => s[0])), maxRpm: Math.min(...ranges.map((s) => s[s.length - 1])) };
}

/** Two speed dependences together: needed if either is; the range both allow. */
export function mergeSpeed(a: SpeedDependence, b: SpeedDependence): SpeedDependence {
  if (!a.needed) return b;
  if (!b.needed) return a;
  const pick = (x: number | null, y: number | null, f: (...v: number[]) => number) => (x === null ? y : y === null ? x : f(x, y));
  return { needed: true, minRpm: pick(a.minRpm, b.minRpm, Math.max), maxRpm: pick(a.maxRpm, b.maxRpm, Math.min) };
}

/** The speed to show first: the measured speed nearest the middle of the range (a row as measured). */
export function defaultMeasuredSpeed(reps: readonly Rep[]): number | null {
  const dep = speedSpectrumDependence(reps);
  const speeds = reps.filter(isSpeedSpectrum).flatMap(measuredRpm);
  if (!dep.needed || dep.minRpm === null || dep.maxRpm === null || speeds.length === 0) return null;
  const mid = (dep.minRpm + dep.maxRpm) / 2;
  const inside = speeds.filter((s) => s >= dep.minRpm! - 1e-6 && s <= dep.maxRpm! + 1e-6);
  const pool = inside.length > 0 ? inside : speeds;
  const best = pool.reduce((x, y) => (Math.abs(y - mid) < Math.abs(x - mid) ? y : x));
  return Math.round(best * 1e6) / 1e6;
}

/** The plot group of the speed spectra (null when there are none): spectra at a speed, in the quantity the
 * model stores by default. */
export function speedSpectrumGroup(reps: readonly Rep[]): PlotGroup | null {
  const speed = reps.filter(isSpeedSpectrum);
  if (speed.length === 0) return null;
  const quantity: Quantity = speed.every((r) => r.form === "psd") ? "psd" : "narrowband_rms";
  return { basis: "bins", axes: speed.map((r) => r.axis), quantities: ["narrowband_rms", "psd"], quantity };
}
