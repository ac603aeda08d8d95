/**
 * The numbers behind the plot cursors, as a measurement tool computes them (Simcenter Testlab, Dewesoft):
 * levels in dB, the harmonic cursor's h·f₀, the delta cursor's Δf and Δvalue, the largest peaks with
 * their S/N against the local floor. Plain functions, no plotly and no DOM (tested in cursors.test.ts).
 *
 * A level in dB is ``10·log10(v / v_ref)`` for a *power* quantity (PSD in unit²/Hz, a squared unit) and
 * ``20·log10(v / v_ref)`` for an *amplitude* quantity (narrowband RMS, 0-p amplitude), with
 * ``v_ref = 1`` of the quantity's own unit — stated on the axis as "dB re 1 N²/Hz".
 */

/** True for a power quantity (10·log10): a PSD (``…/Hz``) or any squared unit (``N²``, ``(N m)²``). */
export function isPowerUnit(unit: string): boolean {
  return /\/Hz\b/.test(unit) || unit.includes("²") || /\^2/.test(unit);
}

/** ``10·log10(v)`` (power) or ``20·log10(v)`` (amplitude), re 1 unit; NaN for v ≤ 0 or not finite. */
export function levelDb(value: number, power: boolean): number {
  if (!(value > 0) || !Number.isFinite(value)) return Number.NaN;
  return (power ? 10 : 20) * Math.log10(value);
}

/** The inverse of :func:`levelDb`. */
export function fromDb(db: number, power: boolean): number {
  return 10 ** (db / (power ? 10 : 20));
}

/** ``"dB re 1 N²/Hz"`` (``"dB"`` for a dimensionless quantity). */
export function dbUnit(unit: string): string {
  const u = unit.trim();
  return u && u !== "1" ? `dB re 1 ${u}` : "dB";
}

export interface Harmonic {
  h: number;
  freq: number;
  label: string;
}

/** The harmonic cursor: ``h·f₀`` for h = 1 … n, stopping above ``fMax`` (when given). */
export function harmonics(f0: number, n: number, fMax = Number.POSITIVE_INFINITY): Harmonic[] {
  if (!(f0 > 0) || !Number.isFinite(f0)) return [];
  const out: Harmonic[] = [];
  const count = Math.max(0, Math.floor(n));
  for (let h = 1; h <= count; h++) {
    const freq = h * f0;
    if (freq > fMax) break;
    out.push({ h, freq, label: `${h}×` });
  }
  return out;
}

export interface Point {
  x: number;
  y: number;
}

export interface Delta {
  /** x(B) − x(A) (Δf). */
  dx: number;
  /** y(B) − y(A), in the plotted unit (dB when the axis is in dB). */
  dy: number;
  /** y(B) / y(A) (linear values; NaN on a dB axis or for a non-positive value). */
  ratio: number;
  /** The level difference in dB: 10·log10 (power) or 20·log10 (amplitude) of the ratio; B − A on a dB axis. */
  db: number;
}

/**
 * The delta cursor between A and B. ``inDb``: the y values are already levels in dB (the difference is
 * then B − A), else they are linear values of a power (10·log10) or amplitude (20·log10) quantity.
 */
export function delta(a: Point, b: Point, { power, inDb = false }: { power: boolean; inDb?: boolean }): Delta {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  if (inDb) return { dx, dy, ratio: Number.NaN, db: dy };
  const ratio = a.y > 0 && b.y > 0 ? b.y / a.y : Number.NaN;
  return { dx, dy, ratio, db: Number.isNaN(ratio) ? Number.NaN : (power ? 10 : 20) * Math.log10(ratio) };
}

/** Median of the finite values (NaN for none). */
export function median(values: readonly number[]): number {
  const v = values.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (v.length === 0) return Number.NaN;
  const m = v.length >> 1;
  return v.length % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

export interface Peak {
  index: number;
  x: number;
  y: number;
  /** Median of the ``neighbours`` points on each side (the peak itself left out). */
  floor: number;
  /** Level of the peak over the floor in dB (10·log10 for power, 20·log10 for amplitude; y − floor in dB). */
  snrDb: number;
  /** ``P1`` for the largest, ``P2`` … */
  label: string;
}

export interface PeakOptions {
  /** How many peaks (the largest first). */
  count?: number;
  /** Points on each side whose median is the local floor. */
  neighbours?: number;
  /** A power quantity (10·log10) or an amplitude (20·log10). */
  power: boolean;
  /** The y values are levels in dB already. */
  inDb?: boolean;
  /** Peaks closer than this many points to a larger one are left out (the skirt of one line). */
  minSeparation?: number;
}

/**
 * The largest local maxima of ``y`` (``y[i-1] < y[i] >= y[i+1]``), each with its S/N against the local
 * floor: the median of the ``neighbours`` points on each side. Largest first, labelled P1, P2 …
 */
export function findPeaks(x: readonly number[], y: readonly number[], options: PeakOptions): Peak[] {
  const { count = 5, neighbours = 10, power, inDb = false, minSeparation = 3 } = options;
  const n = Math.min(x.length, y.length);
  const candidates: number[] = [];
  for (let i = 0; i < n; i++) {
    const v = y[i];
    if (!Number.isFinite(v) || (!inDb && !(v > 0))) continue;
    if (i === 0 || i === n - 1) continue; // an end point is no peak: its floor is one-sided
    const finite = (w: number) => (Number.isFinite(w) ? w : Number.NEGATIVE_INFINITY);
    if (v > finite(y[i - 1]) && v >= finite(y[i + 1]))
      candidates.push(i);
  }
  candidates.sort((a, b) => y[b] - y[a]);
  const chosen: number[] = [];
  for (const i of candidates) {
    if (chosen.length >= count) break;
    if (chosen.some((j) => Math.abs(j - i) < minSeparation)) continue;
    chosen.push(i);
  }
  return chosen.map((i, k) => {
    const around: number[] = [];
    for (let j = Math.max(0, i - neighbours); j <= Math.min(n - 1, i + neighbours); j++) if (j !== i) around.push(y[j]);
    const floor = median(around);
    const snrDb = inDb ? y[i] - floor : floor > 0 ? (power ? 10 : 20) * Math.log10(y[i] / floor) : Number.NaN;
    return { index: i, x: x[i], y: y[i], floor, snrDb, label: `P${k + 1}` };
  });
}
