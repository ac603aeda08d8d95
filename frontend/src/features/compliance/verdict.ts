/**
 * Reading a compliance report (``GET …/compliance/{id}``, backend/dmhub/compliance/service.py ``summary``):
 * the verdict of each axis of an envelope line as a badge (pass / fail / not assessable — an axis the
 * requirement names but the measurement lacks is not assessable, "not measured"), margins in dB with
 * their sign (20·log10(limit/measured), 10·log10 for a PSD: negative = above the limit), the exceeding
 * ranges, and the latest verdict of each equipment for the dashboard.
 */

import { formatNumber } from "../../format/units";

export type Verdict = "pass" | "fail" | "not_assessable";
export const VERDICTS: Verdict[] = ["pass", "fail", "not_assessable"];

export function asVerdict(v: unknown): Verdict {
  return v === "pass" || v === "fail" ? v : "not_assessable";
}

export interface Quantity {
  kind: string;
  unit: string;
  delta_f_hz?: number | null;
  band?: string | null;
}

export interface Exceedance {
  f_start_hz: number;
  f_end_hz: number;
  n_points: number;
  worst_margin_db: number | null;
  worst_freq_hz: number | null;
}

export interface AxisSummary {
  axis: string;
  line_name: string;
  basis?: string;
  quantity: Quantity;
  verdict: string;
  worst_margin_db: number | null;
  worst_freq_hz: number | null;
  exceedances: Exceedance[];
  counts: { pass: number; fail: number; not_assessable: number; outside?: number };
  band_hz?: number[];
  margin_factor_db?: number;
  conversions?: string[];
}

export interface LineSummary {
  line_name: string;
  verdict: string;
  missing_axes: string[];
  axes: AxisSummary[];
}

export interface ReportSummary {
  verdict?: string;
  requirement?: { requirement_set_id?: string; name?: string; item?: string; lines?: string[] };
  subject?: { kind?: string; id?: string; analysis_kind?: string; run?: string | null; model_id?: string; model_name?: string; version_number?: number };
  speed_rpm?: number | null;
  /** Set when a model was judged at every speed of a range (issue #20). */
  speed_range_rpm?: [number, number] | null;
  speed_sweep?: { source?: string; lines: SpeedSweepLine[] } | null;
  background_used?: boolean;
  lines?: LineSummary[];
  model_comparison?: unknown;
  notes?: string[];
}

/** The margin against speed of one envelope line, as the server summarises it. */
export interface SpeedSweepLine {
  line_name: string;
  verdict: string;
  worst_margin_db: number | null;
  worst_speed_rpm: number | null;
  worst_freq_hz: number | null;
  worst_axis: string | null;
  grid?: { n_points?: number; n_uniform?: number; crossings?: unknown[] };
}

/** The sweep of the chosen line (or the first), null when the result was judged at one speed. */
export function sweepOf(summary: ReportSummary, line: string | null): SpeedSweepLine | null {
  const lines = summary.speed_sweep?.lines ?? [];
  return lines.find((l) => l.line_name === line) ?? lines[0] ?? null;
}

export interface AxisBadge {
  axis: string;
  verdict: Verdict;
  /** The requirement names the axis but the subject has no such channel. */
  missing: boolean;
  worstMarginDb: number | null;
  worstFreqHz: number | null;
  counts: { pass: number; fail: number; not_assessable: number };
  unit: string;
}

export function lineNames(summary: ReportSummary): string[] {
  return (summary.lines ?? []).map((l) => l.line_name);
}

export function lineOf(summary: ReportSummary, name: string | null): LineSummary | null {
  const lines = summary.lines ?? [];
  return lines.find((l) => l.line_name === name) ?? lines[0] ?? null;
}

/** The displayed unit of a quantity (``N m rms``, ``(N m)²/Hz``, ``N 0-p``), as the server's figures write it. */
export function quantityUnit(q: Quantity): string {
  const u = q.unit.trim();
  if (q.kind === "psd") return `${u.includes(" ") ? `(${u})` : u}²/Hz`;
  if (q.kind === "line_0p" || q.kind === "amplitude_0p") return `${u} 0-p`;
  return `${u} rms`;
}

/** One badge per axis of the line, in the requirement's order; the missing axes after. */
export function axisBadges(line: LineSummary | null): AxisBadge[] {
  if (!line) return [];
  const judged = line.axes.map(
    (a): AxisBadge => ({
      axis: a.axis,
      verdict: asVerdict(a.verdict),
      missing: false,
      worstMarginDb: a.worst_margin_db ?? null,
      worstFreqHz: a.worst_freq_hz ?? null,
      counts: { pass: a.counts.pass, fail: a.counts.fail, not_assessable: a.counts.not_assessable },
      unit: quantityUnit(a.quantity),
    }),
  );
  const missing = line.missing_axes.map(
    (axis): AxisBadge => ({
      axis,
      verdict: "not_assessable",
      missing: true,
      worstMarginDb: null,
      worstFreqHz: null,
      counts: { pass: 0, fail: 0, not_assessable: 0 },
      unit: "",
    }),
  );
  return [...judged, ...missing];
}

/** The verdict of several axes: fail if one fails, pass only if every one passes, else not assessable. */
export function combinedVerdict(badges: { verdict: Verdict }[]): Verdict {
  if (badges.some((b) => b.verdict === "fail")) return "fail";
  if (badges.length > 0 && badges.every((b) => b.verdict === "pass")) return "pass";
  return "not_assessable";
}

// --- numbers --------------------------------------------------------------------------------------------

const NBSP = "\u00a0";

/** ``−2.73 dB``, ``+10.90 dB``, ``0.00 dB``; null → ``—``. Two decimals: 0.01 dB is 0.1 % in amplitude. */
export function formatMarginDb(db: number | null | undefined, locale = "en-GB"): string {
  if (db === null || db === undefined || !Number.isFinite(db)) return "—";
  return `${formatNumber(db, locale, { decimals: 2, signed: true })}${NBSP}dB`;
}

/** A frequency with its unit, to 5 significant digits: ``50 Hz``, ``123.46 Hz``. */
export function formatHz(f: number | null | undefined, locale = "en-GB"): string {
  if (f === null || f === undefined || !Number.isFinite(f)) return "—";
  return `${new Intl.NumberFormat(locale, { maximumSignificantDigits: 5 }).format(f)}${NBSP}Hz`;
}

/** ``50 Hz`` for a one-bin range, ``120–135 Hz`` otherwise. */
export function formatRangeHz(lo: number, hi: number, locale = "en-GB"): string {
  if (lo === hi) return formatHz(lo, locale);
  const nf = new Intl.NumberFormat(locale, { maximumSignificantDigits: 5 });
  return `${nf.format(lo)}–${nf.format(hi)}${NBSP}Hz`;
}

/** ``120–135 Hz (worst −2.73 dB at 128 Hz)``. */
export function exceedanceParts(e: Exceedance, locale = "en-GB"): { range: string; worst: string; at: string } {
  return {
    range: formatRangeHz(e.f_start_hz, e.f_end_hz, locale),
    worst: formatMarginDb(e.worst_margin_db, locale),
    at: formatHz(e.worst_freq_hz, locale),
  };
}

/**
 * The limit where the margin is smallest, from the measured value there: margin = k·log10(limit/measured)
 * with k = 20 (amplitudes) or 10 (a PSD), so limit = measured·10^(margin/k).
 */
export function limitAt(measured: number, marginDb: number, factorDb = 20): number {
  return measured * 10 ** (marginDb / factorDb);
}

// --- the dashboard --------------------------------------------------------------------------------------

export interface ListedResult {
  id: string;
  equipment_id: string;
  verdict: string;
  created_at: string;
}

/** The newest result of each equipment (the list comes newest first, but do not rely on it). */
export function latestByEquipment<T extends ListedResult>(results: T[]): Map<string, T> {
  const out = new Map<string, T>();
  for (const r of results) {
    const seen = out.get(r.equipment_id);
    if (!seen || Date.parse(r.created_at) > Date.parse(seen.created_at)) out.set(r.equipment_id, r);
  }
  return out;
}

export interface ModelListed {
  id: string;
  equipment_id: string;
  name: string;
  n_versions: number;
  latest_version: number | null;
  updated_at: string;
  /** Being added to ModelRead by the review workflow: the newest version's state, the approved version. */
  latest_state?: string | null;
  approved_version_number?: number | null;
}

export interface ModelState {
  models: number;
  /** The model whose version changed last. */
  name: string;
  modelId: string;
  latestVersion: number | null;
  latestState: string | null;
  approvedVersion: number | null;
}

/** Per equipment: how many models, and the state of the most recently updated one. */
export function modelStates(models: ModelListed[]): Map<string, ModelState> {
  const byEquipment = new Map<string, ModelListed[]>();
  for (const m of models) byEquipment.set(m.equipment_id, [...(byEquipment.get(m.equipment_id) ?? []), m]);
  const out = new Map<string, ModelState>();
  for (const [equipmentId, list] of byEquipment) {
    const newest = [...list].sort((a, b) => Date.parse(b.updated_at) - Date.parse(a.updated_at))[0];
    const approved = list.map((m) => m.approved_version_number).filter((v): v is number => typeof v === "number");
    out.set(equipmentId, {
      models: list.length,
      name: newest.name,
      modelId: newest.id,
      latestVersion: newest.latest_version,
      latestState: newest.latest_state ?? null,
      approvedVersion: newest.approved_version_number ?? (approved.length ? Math.max(...approved) : null),
    });
  }
  return out;
}
