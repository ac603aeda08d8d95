/**
 * Interaction on the figures the server builds (backend/dmhub/figures/, ``GET …/analyses/{id}/figure``):
 * the browser never redraws a figure from scratch, it changes what the figure dict says — axis scales,
 * which channels' panels are shown, which order lines are visible (from the traces' ``meta``), the shading
 * of not-assessable bins — and hands the result to ``Plotly.react``. The spectrum at one waterfall speed is
 * the server's figure too (``…/figure?speed_index=``, the stored spectrum of that row); the page only
 * picks the row (a click on the heatmap, the speed picker) and greys out the markers of hidden order lines.
 */
import { asText } from "../format/text";

export type Json = Record<string, unknown>;

export interface Trace extends Json {
  type?: string;
  name?: string;
  meta?: Json;
  visible?: boolean | "legendonly";
  x?: unknown[];
  y?: unknown[];
  z?: unknown[][];
  xaxis?: string;
  yaxis?: string;
}

export interface Figure {
  data: Trace[];
  layout: Json;
}

export type Scale = "log" | "linear";
export type AxisLetter = "x" | "y";

const AXIS_RE = { x: /^xaxis(\d*)$/, y: /^yaxis(\d*)$/ };

/** Layout keys of the x (or y) axes in order: ``xaxis``, ``xaxis2`` … */
export function axisNames(layout: Json, letter: AxisLetter): string[] {
  return Object.keys(layout)
    .filter((k) => AXIS_RE[letter].test(k))
    .sort((a, b) => Number(a.slice(5) || 1) - Number(b.slice(5) || 1));
}

/** ``x2`` → ``xaxis2``, ``x`` → ``xaxis``. */
export function axisKey(ref: string | undefined, letter: AxisLetter): string {
  const r = ref ?? letter;
  const n = r.slice(1);
  return `${letter}axis${n === "1" ? "" : n}`;
}

/** ``xaxis2`` → ``x2``. */
export function axisRef(key: string): string {
  return `${key[0]}${key.slice(5)}`;
}

const metaOf = (t: Trace | undefined): Json => (t && typeof t.meta === "object" && t.meta ? t.meta : {});
export const layoutMeta = (fig: Figure): Json => (typeof fig.layout.meta === "object" && fig.layout.meta ? (fig.layout.meta as Json) : {});

/**
 * The figure as the page draws it: the width follows the page (the server's figures carry the 900 px of
 * the PDF), the legend's clicks are the page's (the checkboxes stay the one source of truth).
 */
export function forBrowser(fig: Figure): Figure {
  const layout: Json = { ...fig.layout, autosize: true };
  delete layout.width;
  return { data: fig.data, layout };
}

/** The scale of the first x (or y) axis. */
export function axisScale(fig: Figure, letter: AxisLetter): Scale {
  const first = axisNames(fig.layout, letter)[0];
  const axis = (first ? fig.layout[first] : undefined) as Json | undefined;
  return axis?.type === "log" ? "log" : "linear";
}

/** Every x (or y) axis on ``scale``; ranges (in the old scale's units) are dropped for autorange. */
export function withAxisScale(fig: Figure, letter: AxisLetter, scale: Scale): Figure {
  const layout: Json = { ...fig.layout };
  const names = axisNames(layout, letter);
  // Already on that scale: the figure as the server made it (its ranges included).
  if (names.length > 0 && names.every((n) => ((layout[n] as Json)?.type ?? "linear") === scale)) return fig;
  for (const name of names.length ? names : [`${letter}axis`]) {
    const axis: Json = { ...((layout[name] as Json) ?? {}), type: scale, autorange: true };
    delete axis.range;
    layout[name] = axis;
  }
  return { data: fig.data, layout };
}

// --- spectrum panels (one per channel) -----------------------------------------------------------------

export interface Panel {
  channel: string;
  xaxis: string; // layout key
  yaxis: string;
}

/** The spectrum's panels in order, from the traces with ``meta.role = "spectrum"``. */
export function spectrumPanels(fig: Figure): Panel[] {
  const panels: Panel[] = [];
  for (const t of fig.data) {
    const m = metaOf(t);
    if (m.role !== "spectrum" || typeof m.channel !== "string") continue;
    if (panels.some((p) => p.channel === m.channel)) continue;
    panels.push({ channel: m.channel, xaxis: axisKey(t.xaxis, "x"), yaxis: axisKey(t.yaxis, "y") });
  }
  return panels;
}

const ROW_HEIGHT = 230;

/** Height of a figure of ``n`` stacked panels (``style.default_height``). */
export function panelsHeight(n: number): number {
  return n <= 1 ? 480 : Math.min(ROW_HEIGHT * n + 120, 1600);
}

/**
 * Only the panels of ``channels`` (in the figure's order), stacked again over the whole height: the
 * others' traces, axes, titles and shapes are left out; the bottom panel carries the frequency axis.
 */
export function withChannels(fig: Figure, channels: string[]): Figure {
  const panels = spectrumPanels(fig);
  if (panels.length <= 1) return fig;
  const kept = panels.filter((p) => channels.includes(p.channel));
  if (kept.length === panels.length) return fig;
  const keptX = new Set(kept.map((p) => p.xaxis));
  const keptRefs = new Set(kept.flatMap((p) => [axisRef(p.xaxis), axisRef(p.yaxis)]));
  const data = fig.data.filter((t) => {
    const xk = axisKey(t.xaxis, "x");
    return !panels.some((p) => p.xaxis === xk) || keptX.has(xk);
  });
  const layout: Json = { ...fig.layout };
  const bottomTitle = ((fig.layout[panels[panels.length - 1].xaxis] as Json)?.title ?? { text: "Frequency [Hz]" }) as Json;
  const k = kept.length;
  const gap = k > 1 ? Math.min(0.08, 0.3 / (k - 1)) : 0;
  const h = k > 0 ? (1 - gap * (k - 1)) / k : 1;
  const bottom = kept[kept.length - 1];
  const tops: Record<string, number> = {};
  for (const p of panels) {
    const i = kept.indexOf(p);
    const x: Json = { ...((layout[p.xaxis] as Json) ?? {}) };
    const y: Json = { ...((layout[p.yaxis] as Json) ?? {}) };
    delete x.matches;
    if (i < 0) {
      x.visible = false;
      y.visible = false;
    } else {
      const top = 1 - i * (h + gap);
      y.domain = [Math.max(0, top - h), top];
      x.visible = true;
      y.visible = true;
      tops[p.channel] = top;
      if (p === bottom) {
        x.showticklabels = true;
        x.title = bottomTitle;
      } else {
        x.showticklabels = false;
        x.title = { text: "" };
        x.matches = axisRef(bottom.xaxis);
      }
    }
    layout[p.xaxis] = x;
    layout[p.yaxis] = y;
  }
  const names = new Set(panels.map((p) => p.channel));
  if (Array.isArray(fig.layout.annotations)) {
    // Subplot titles are paper annotations whose text is the channel's name.
    const title = (a: Json) => (a.yref === "paper" && typeof a.text === "string" && names.has(a.text) ? a.text : null);
    layout.annotations = (fig.layout.annotations as Json[])
      .filter((a) => {
        const ch = title(a);
        return ch === null || ch in tops;
      })
      .map((a) => {
        const ch = title(a);
        return ch === null ? a : { ...a, y: tops[ch] };
      });
  }
  if (Array.isArray(fig.layout.shapes)) {
    layout.shapes = (fig.layout.shapes as Json[]).filter((s) => {
      const xr = typeof s.xref === "string" ? s.xref.split(" ")[0] : "x";
      return !panels.some((p) => axisRef(p.xaxis) === xr) || keptRefs.has(xr);
    });
  }
  layout.height = panelsHeight(k);
  return { data, layout };
}

// --- order lines (waterfall, Campbell) -----------------------------------------------------------------

export interface OrderLine {
  index: number;
  label: string;
  order: number;
  visible: boolean;
  inRange: boolean;
}

export function isShown(t: Trace): boolean {
  return t.visible === undefined || t.visible === true;
}

/** The order lines of a figure, from the traces' ``meta = {role: "order-line", order, label}``. */
export function orderLines(fig: Figure): OrderLine[] {
  const out: OrderLine[] = [];
  fig.data.forEach((t, index) => {
    const m = metaOf(t);
    if (m.role !== "order-line") return;
    out.push({
      index,
      label: asText(m.label ?? t.name ?? ""),
      order: Number(m.order),
      visible: isShown(t),
      inRange: m.in_range !== false,
    });
  });
  return out;
}

/** The figure with the order line ``label`` shown or hidden (``visible`` true / ``"legendonly"``). */
export function withOrderLine(fig: Figure, label: string, shown: boolean): Figure {
  return withOrderLines(fig, (l) => (l === label ? shown : undefined));
}

const ORDER_ROLES = new Set(["order-line", "order-marker", "order-outline"]);

/**
 * Set the visibility of several order lines — and of the order markers of a waterfall slice, which follow
 * their line's checkbox: ``decide(label)`` true / false, or undefined to leave it.
 */
export function withOrderLines(fig: Figure, decide: (label: string) => boolean | undefined): Figure {
  let changed = false;
  const data = fig.data.map((t) => {
    const m = metaOf(t);
    if (!ORDER_ROLES.has(String(m.role))) return t;
    const want = decide(asText(m.label ?? t.name ?? ""));
    if (want === undefined || want === isShown(t)) return t;
    changed = true;
    return { ...t, visible: want ? true : ("legendonly" as const) };
  });
  return changed ? { data, layout: fig.layout } : fig;
}

// --- waterfall: the speed rows -------------------------------------------------------------------------

export function heatmapTrace(fig: Figure): Trace | undefined {
  return fig.data.find((t) => t.type === "heatmap" || metaOf(t).role === "heatmap");
}

/** The speed of each row of the waterfall (the figure's ``meta.speeds``, else the heatmap's y). */
export function waterfallSpeeds(fig: Figure): number[] {
  const speeds = layoutMeta(fig).speeds;
  if (Array.isArray(speeds)) return speeds.map(Number);
  return (heatmapTrace(fig)?.y ?? []).map(Number);
}

/** Unit of the speed axis (``meta.units.y``: rpm, rad/s or Hz). */
export function speedUnit(fig: Figure): string {
  const units = layoutMeta(fig).units as Json | undefined;
  return typeof units?.y === "string" ? units.y : "rpm";
}

/** Row whose speed is closest to ``speed``. */
export function nearestRow(speeds: number[], speed: number): number {
  let best = 0;
  for (let i = 1; i < speeds.length; i++) if (Math.abs(speeds[i] - speed) < Math.abs(speeds[best] - speed)) best = i;
  return best;
}

/** The row a click on the heatmap points at (its y is the speed), or null for a click elsewhere. */
export function rowOfClick(event: Json, speeds: number[]): number | null {
  const point = (event.points as { y?: unknown }[] | undefined)?.[0];
  const y = Number(point?.y);
  return point && speeds.length > 0 && Number.isFinite(y) ? nearestRow(speeds, y) : null;
}

// --- not-assessable bins (spectrum with background) ----------------------------------------------------

/** The server shades the bins whose S/N is under the threshold with rectangles of this legend group. */
export const NOT_ASSESSABLE_GROUP = "not-assessable";

function isNotAssessable(shape: Json): boolean {
  return shape.legendgroup === NOT_ASSESSABLE_GROUP;
}

/** How many not-assessable ranges the figure shades. */
export function notAssessableCount(fig: Figure): number {
  return Array.isArray(fig.layout.shapes) ? (fig.layout.shapes as Json[]).filter(isNotAssessable).length : 0;
}

/** The figure with the not-assessable shading shown or hidden (the other shapes untouched). */
export function withNotAssessableShown(fig: Figure, shown: boolean): Figure {
  if (!Array.isArray(fig.layout.shapes) || notAssessableCount(fig) === 0) return fig;
  const shapes = (fig.layout.shapes as Json[]).map((sh) => (isNotAssessable(sh) ? { ...sh, visible: shown } : sh));
  return { data: fig.data, layout: { ...fig.layout, shapes } };
}

/** Names of the traces with ``meta.role === role`` (for tests and labels). */
export function tracesWithRole(fig: Figure, role: string): Trace[] {
  return fig.data.filter((t) => metaOf(t).role === role);
}

/** A file name for an export: ``spectrum-2000-rpm-psd``. */
export function exportName(...parts: (string | null | undefined)[]): string {
  return (
    parts
      .filter((p): p is string => Boolean(p))
      .join("-")
      .normalize("NFKD")
      .replace(/[^\w.-]+/g, "-")
      .replace(/-+/g, "-")
      .replace(/^-|-$/g, "")
      .toLowerCase() || "figure"
  );
}

// --- waterfall: the 3D surface view --------------------------------------------------------------------

const SURFACE_LINE_POINTS = 48;

/** The heatmap cell value nearest ``(x, y)`` (columns on x, rows on y), or NaN. */
function cellValue(xs: number[], ys: number[], z: unknown[][], x: number, y: number): number {
  if (xs.length === 0 || ys.length === 0) return Number.NaN;
  const col = nearestRow(xs, x);
  const row = nearestRow(ys, y);
  const v = z[row]?.[col];
  return typeof v === "number" ? v : Number.NaN;
}

/**
 * The waterfall as a 3D surface: frequency × speed × level, the heatmap's colours kept; each order line
 * and fitted mode drawn on the surface (its level looked up in the nearest cell), their ``meta`` and
 * visibility kept so the order checkboxes still drive them. The white outlines of the 2D view are left out.
 */
export function asSurface(fig: Figure): Figure {
  const heat = heatmapTrace(fig);
  if (!heat || !Array.isArray(heat.z)) return fig;
  const xs = (heat.x ?? []).map(Number);
  const ys = (heat.y ?? []).map(Number);
  const z = heat.z;
  let zTop = Number.NEGATIVE_INFINITY;
  let zBottom = Number.POSITIVE_INFINITY;
  for (const row of z) for (const v of row) if (typeof v === "number") {
    if (v > zTop) zTop = v;
    if (v < zBottom) zBottom = v;
  }
  const lift = Number.isFinite(zTop - zBottom) ? (zTop - zBottom) * 0.01 : 0;
  const colorbar = heat.colorbar as Json | undefined;
  const surface: Trace = {
    type: "surface",
    x: heat.x,
    y: heat.y,
    z: heat.z,
    colorscale: heat.colorscale,
    cmin: heat.zmin,
    cmax: heat.zmax,
    colorbar,
    name: heat.name,
    showscale: true,
    hovertemplate: heat.hovertemplate,
    meta: { ...metaOf(heat), view: "surface" },
  };
  const lines: Trace[] = [];
  for (const t of fig.data) {
    const role = metaOf(t).role;
    if (t === heat || role === "order-outline") continue;
    if (!Array.isArray(t.x) || !Array.isArray(t.y) || t.x.length < 2) {
      if (role === "order-line") lines.push({ ...t, type: "scatter3d", x: [], y: [], z: [], mode: "lines", text: undefined });
      continue;
    }
    const px = t.x.map(Number);
    const py = t.y.map(Number);
    const x: number[] = [];
    const y: number[] = [];
    const zz: (number | null)[] = [];
    for (let seg = 0; seg + 1 < px.length; seg++) {
      for (let k = 0; k <= SURFACE_LINE_POINTS; k++) {
        if (seg > 0 && k === 0) continue;
        const u = k / SURFACE_LINE_POINTS;
        const xv = px[seg] + u * (px[seg + 1] - px[seg]);
        const yv = py[seg] + u * (py[seg + 1] - py[seg]);
        const v = cellValue(xs, ys, z, xv, yv);
        x.push(xv);
        y.push(yv);
        zz.push(Number.isFinite(v) ? v + lift : null);
      }
    }
    const line = (t.line as Json | undefined) ?? {};
    lines.push({
      type: "scatter3d",
      mode: "lines",
      x,
      y,
      z: zz as unknown as unknown[][],
      name: t.name,
      legendgroup: t.legendgroup,
      visible: t.visible,
      line: { color: line.color, width: 4 },
      hovertemplate: t.hovertemplate,
      meta: t.meta,
    });
  }
  const layout: Json = { ...fig.layout };
  const xTitle = ((fig.layout.xaxis as Json | undefined)?.title ?? {}) as Json;
  const yTitle = ((fig.layout.yaxis as Json | undefined)?.title ?? {}) as Json;
  const zTitle = ((colorbar?.title as Json | undefined) ?? {});
  delete layout.xaxis;
  delete layout.yaxis;
  layout.scene = {
    xaxis: { title: { text: asText(xTitle.text ?? "Frequency [Hz]") } },
    yaxis: { title: { text: asText(yTitle.text ?? "Speed") } },
    zaxis: { title: { text: asText(zTitle.text ?? "") } },
    camera: { eye: { x: 1.15, y: -1.3, z: 0.7 } },
    aspectmode: "manual",
    aspectratio: { x: 1.6, y: 1, z: 0.65 },
  };
  layout.meta = { ...layoutMeta(fig), view: "surface" };
  return { data: [surface, ...lines], layout };
}
