/**
 * The time-series viewer's logic: which window to ask the server for (zoom → ``t_start``/``t_end``),
 * how many points (the plot's width), and the plotly figure of a min/max preview — one panel per unit
 * (forces in N, torques in N m …) sharing the time axis.
 */
import type { ChannelRead, PreviewRead } from "../api/types";
import { prettyUnit } from "../format/units";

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

/**
 * The window a plotly relayout event asks for, or null when the event does not change the time axis
 * (a y-only zoom, a legend click, a resize). Handles ``xaxis.range[0]``/``[1]``, ``xaxis.range`` and
 * ``xaxis.autorange`` (double click = the whole record).
 */
export function windowFromRelayout(event: Record<string, unknown>, bounds: RecordBounds): TimeWindow | null {
  if (event["xaxis.autorange"] === true) return FULL_RECORD;
  let a = asNumber(event["xaxis.range[0]"]);
  let b = asNumber(event["xaxis.range[1]"]);
  const range = event["xaxis.range"];
  if ((a === null || b === null) && Array.isArray(range) && range.length === 2) {
    a = asNumber(range[0]);
    b = asNumber(range[1]);
  }
  if (a === null || b === null) return null;
  return clampWindow({ tStart: a, tEnd: b }, bounds);
}

export function sameWindow(x: TimeWindow, y: TimeWindow, bounds: RecordBounds): boolean {
  const tol = (bounds.end - bounds.start) * 1e-6;
  const eq = (p: number | null, q: number | null) => (p === null || q === null ? p === q : Math.abs(p - q) <= tol);
  return eq(x.tStart, y.tStart) && eq(x.tEnd, y.tEnd);
}

export interface PreviewQuery {
  t_start?: number;
  t_end?: number;
  channels?: string[];
  max_points: number;
}

/** The query of ``GET …/recordings/{id}/preview`` for a window, the chosen channels and the plot width. */
export function previewQuery(w: TimeWindow, channels: string[] | null, widthPx: number): PreviewQuery {
  const q: PreviewQuery = { max_points: maxPointsFor(widthPx) };
  if (w.tStart !== null) q.t_start = w.tStart;
  if (w.tEnd !== null) q.t_end = w.tEnd;
  if (channels && channels.length > 0) q.channels = channels;
  return q;
}

const COLOURS = ["#1f5fa8", "#c2451e", "#2e8540", "#8a3ffc", "#b28600", "#007d79", "#9f1853", "#4d5358"];

export interface FigureLabels {
  time: string; // "Time"
  quantity: (quantity: string) => string; // "force" → "Force"
}

export interface Figure {
  data: Record<string, unknown>[];
  layout: Record<string, unknown>;
}

/** Group the preview's channels by unit, in the order they first appear. */
export function unitGroups(preview: PreviewRead): { unit: string; names: string[] }[] {
  const groups: { unit: string; names: string[] }[] = [];
  for (const ch of preview.channels) {
    const g = groups.find((x) => x.unit === ch.unit);
    if (g) g.names.push(ch.name);
    else groups.push({ unit: ch.unit, names: [ch.name] });
  }
  return groups;
}

/**
 * The plotly figure of a preview: one panel per unit, stacked, sharing the time axis; the time axis shows
 * ``w`` (or the whole record) so that a zoom stays where the user put it while the finer data arrive.
 */
export function timeSeriesFigure(
  preview: PreviewRead,
  channels: ChannelRead[],
  w: TimeWindow,
  bounds: RecordBounds,
  labels: FigureLabels,
): Figure {
  const groups = unitGroups(preview);
  const n = Math.max(1, groups.length);
  const gap = n > 1 ? 0.06 : 0;
  const height = (1 - gap * (n - 1)) / n;
  const quantityOf = (name: string) => channels.find((c) => c.name === name)?.quantity ?? "other";
  const data: Record<string, unknown>[] = [];
  const layout: Record<string, unknown> = {
    margin: { l: 72, r: 24, t: 16, b: 48 },
    showlegend: true,
    legend: { orientation: "h", y: -0.12 },
    hovermode: "x unified",
    dragmode: "zoom",
    font: { family: "system-ui, 'Noto Sans JP', sans-serif", size: 12 },
    xaxis: {
      title: { text: `${labels.time} [s]` },
      range: [w.tStart ?? bounds.start, w.tEnd ?? bounds.end],
      autorange: false,
      anchor: `y${n > 1 ? n : ""}`,
      zeroline: false,
    },
  };
  groups.forEach((g, i) => {
    // The first group on top: plotly's domains count from the bottom.
    const top = 1 - i * (height + gap);
    const axis = i === 0 ? "yaxis" : `yaxis${i + 1}`;
    const quantities = [...new Set(g.names.map(quantityOf))].map(labels.quantity).join(", ");
    layout[axis] = {
      domain: [Math.max(0, top - height), top],
      title: { text: `${quantities} [${prettyUnit(g.unit)}]` },
      anchor: "x",
      autorange: true,
      exponentformat: "power",
      zeroline: false,
    };
    for (const name of g.names) {
      const ch = preview.channels.find((c) => c.name === name)!;
      const colour = COLOURS[preview.channels.indexOf(ch) % COLOURS.length];
      data.push({
        type: "scatter",
        mode: "lines",
        name: `${ch.name} [${prettyUnit(ch.unit)}]`,
        x: ch.time_s,
        y: ch.values,
        yaxis: i === 0 ? "y" : `y${i + 1}`,
        xaxis: "x",
        line: { width: 1, color: colour },
        hovertemplate: `%{y:.4g} ${prettyUnit(ch.unit)}<extra>${ch.name}</extra>`,
      });
    }
  });
  return { data, layout };
}
