/**
 * The time-series viewer's logic: which window to ask the server for (zoom → ``t_start_s``/``t_end_s``),
 * how many points (the plot's width), and what the server's figure says it shows. The figure itself is
 * built on the server (``GET …/recordings/{id}/figure``, backend/dmhub/figures/timeseries.py: min/max
 * envelopes, one panel per unit sharing the time axis); the browser only draws it and asks again on zoom.
 */
import type { Figure, Json } from "../features/analysis/figures";

/** A time window in seconds; null ends mean "from the start" / "to the end" of the record. */
export interface TimeWindow {
  tStart: number | null;
  tEnd: number | null;
}

export const FULL_RECORD: TimeWindow = { tStart: null, tEnd: null };

export interface RecordBounds {
  start: number;
  end: number;
}

export const MIN_POINTS = 200;
export const MAX_POINTS = 20000; // the server's limit

/** Points per channel for a plot ``widthPx`` wide: two (a min and a max) per pixel column. */
export function maxPointsFor(widthPx: number): number {
  const n = Math.round(2 * (Number.isFinite(widthPx) ? widthPx : 0));
  return Math.min(MAX_POINTS, Math.max(MIN_POINTS, n));
}

function asNumber(v: unknown): number | null {
  if (typeof v === "number" && Number.isFinite(v)) return v;
  if (typeof v === "string" && v.trim() !== "" && Number.isFinite(Number(v))) return Number(v);
  return null;
}

/** Clamp a window to the record; a window covering the whole record is the full record. */
export function clampWindow(w: TimeWindow, bounds: RecordBounds): TimeWindow {
  let a = w.tStart === null ? bounds.start : Math.max(bounds.start, Math.min(bounds.end, w.tStart));
  let b = w.tEnd === null ? bounds.end : Math.max(bounds.start, Math.min(bounds.end, w.tEnd));
  if (a > b) [a, b] = [b, a];
  const span = bounds.end - bounds.start;
  const eps = span * 1e-9;
  if (a <= bounds.start + eps && b >= bounds.end - eps) return FULL_RECORD;
  return { tStart: a <= bounds.start + eps ? null : a, tEnd: b >= bounds.end - eps ? null : b };
}

const X_RANGE = /^xaxis(\d*)\.range(?:\[([01])\])?$/;
const X_AUTO = /^xaxis\d*\.autorange$/;

/**
 * The window a plotly relayout event asks for, or null when the event does not change the time axis
 * (a y-only zoom, a legend click, a resize). The panels share the time axis, so a zoom on any of them
 * counts: ``xaxis2.range[0]``/``[1]``, ``xaxis.range`` and ``xaxisN.autorange`` (double click = the whole
 * record).
 */
export function windowFromRelayout(event: Record<string, unknown>, bounds: RecordBounds): TimeWindow | null {
  if (Object.keys(event).some((k) => X_AUTO.test(k) && event[k] === true)) return FULL_RECORD;
  const byAxis = new Map<string, [number | null, number | null]>();
  for (const [key, value] of Object.entries(event)) {
    const m = X_RANGE.exec(key);
    if (!m) continue;
    const pair = byAxis.get(m[1]) ?? [null, null];
    if (m[2] === undefined) {
      if (Array.isArray(value) && value.length === 2) {
        pair[0] = asNumber(value[0]);
        pair[1] = asNumber(value[1]);
      }
    } else pair[Number(m[2])] = asNumber(value);
    byAxis.set(m[1], pair);
  }
  for (const [a, b] of byAxis.values()) if (a !== null && b !== null) return clampWindow({ tStart: a, tEnd: b }, bounds);
  return null;
}

export function sameWindow(x: TimeWindow, y: TimeWindow, bounds: RecordBounds): boolean {
  const tol = (bounds.end - bounds.start) * 1e-6;
  const eq = (p: number | null, q: number | null) => (p === null || q === null ? p === q : Math.abs(p - q) <= tol);
  return eq(x.tStart, y.tStart) && eq(x.tEnd, y.tEnd);
}

export interface FigureQuery {
  t_start_s?: number;
  t_end_s?: number;
  channel?: string[];
  max_points: number;
}

/** The query of ``GET …/recordings/{id}/figure`` for a window, the chosen channels and the plot width. */
export function figureQuery(w: TimeWindow, channels: string[] | null, widthPx: number): FigureQuery {
  const q: FigureQuery = { max_points: maxPointsFor(widthPx) };
  if (w.tStart !== null) q.t_start_s = w.tStart;
  if (w.tEnd !== null) q.t_end_s = w.tEnd;
  if (channels && channels.length > 0) q.channel = channels;
  return q;
}

export interface ShownWindow {
  from: number;
  to: number;
  bucketSamples: number;
  points: number; // of the first channel
}

/** What a server time-series figure shows, from its ``layout.meta`` (window, samples per bucket). */
export function shownWindow(fig: Figure): ShownWindow | null {
  const meta = (fig.layout.meta ?? {}) as Json;
  const range = meta.time_range_s;
  if (!Array.isArray(range) || range.length !== 2) return null;
  return {
    from: Number(range[0]),
    to: Number(range[1]),
    bucketSamples: Number(meta.bucket_samples ?? 1),
    points: (fig.data[0]?.x ?? []).length,
  };
}

/**
 * The server's figure with its time axes held on ``w`` (or the whole record): while the finer data of a
 * zoom are on their way, and after they arrive, the view stays where the user put it. Every x axis (the
 * panels share time) gets the range; nothing else changes.
 */
export function withTimeRange(fig: Figure, w: TimeWindow, bounds: RecordBounds): Figure {
  const range = [w.tStart ?? bounds.start, w.tEnd ?? bounds.end];
  const layout: Json = { ...fig.layout };
  const keys = Object.keys(layout).filter((k) => /^xaxis\d*$/.test(k));
  for (const key of keys.length ? keys : ["xaxis"]) layout[key] = { ...((layout[key] as Json) ?? {}), range, autorange: false };
  return { data: fig.data, layout };
}
