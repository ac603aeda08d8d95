/**
 * The interaction of a measurement tool on the server's figures, as changes of the figure dict (the page
 * hands the result to ``Plotly.react``): one crosshair spanning stacked panels (unified hover, spikes
 * across, one shared frequency axis), the value axis in dB re 1 unit beside linear and log, typed axis
 * ranges, and the marks of the harmonic cursor, the delta cursor and the peak readout. The numbers are
 * cursors.ts; the wiring is InteractivePlot.tsx. Tested in interaction.test.ts.
 */
import { asText } from "../format/text";
import { dbUnit, isPowerUnit, levelDb, type Harmonic, type Peak } from "./cursors";
import { axisKey, axisNames, axisRef, isShown, layoutMeta, withAxisScale, type Figure, type Json, type Trace } from "./figures";

export type ValueScale = "linear" | "log" | "db";

const metaOf = (t: Trace | undefined): Json => (t && typeof t.meta === "object" && t.meta ? t.meta : {});

/** Traces the readouts and the peak finder look at: a spectrum, an order cut, a time series. */
export const MAIN_ROLES = new Set(["spectrum", "order-cut", "series"]);

const isLine = (t: Trace) => (t.type === undefined || t.type === "scatter" || t.type === "scattergl") && Array.isArray(t.y);

/** The unit of a trace's values: its ``meta.unit``, else the figure's ``meta.units.y``. */
export function traceUnit(fig: Figure, t: Trace | undefined): string {
  const m = metaOf(t);
  if (typeof m.unit === "string") return m.unit;
  const units = layoutMeta(fig).units as Json | undefined;
  const y = units?.y;
  if (typeof y === "string") return y;
  if (Array.isArray(y) && typeof m.channel === "string") {
    const channels = layoutMeta(fig).channels;
    const i = Array.isArray(channels) ? channels.indexOf(m.channel) : -1;
    if (i >= 0 && typeof y[i] === "string") return y[i];
  }
  return "";
}

/** Unit of the x axis (``meta.units.x``: Hz, rpm, s). */
export function xUnit(fig: Figure): string {
  const units = layoutMeta(fig).units as Json | undefined;
  return typeof units?.x === "string" ? units.x : "Hz";
}

/** A PSD (10·log10) rather than an amplitude (20·log10): the figure's quantity, else its first trace's unit. */
export function isPowerFigure(fig: Figure): boolean {
  const q = layoutMeta(fig).quantity;
  if (q === "psd") return true;
  if (q === "narrowband_rms" || q === "amplitude") return false;
  const main = fig.data.find((t) => MAIN_ROLES.has(String(metaOf(t).role)));
  return isPowerUnit(traceUnit(fig, main));
}

/** The value axis as the figure has it (``db`` once :func:`withValueScale` converted it). */
export function valueScaleOf(fig: Figure): ValueScale {
  if (layoutMeta(fig).value_scale === "db") return "db";
  const first = axisNames(fig.layout, "y")[0];
  return ((first ? (fig.layout[first] as Json | undefined) : undefined)?.type ?? "linear") === "log" ? "log" : "linear";
}

/**
 * The value axis linear, log, or in dB: every line's y as ``10·log10`` (power) or ``20·log10`` (amplitude)
 * re 1 of its unit, the axis titles ``PSD [dB re 1 N²/Hz]``, the hover text and ``meta.unit`` of each
 * trace in dB too (the readout uses them); zero and negative values become gaps.
 */
export function withValueScale(fig: Figure, scale: ValueScale): Figure {
  if (scale !== "db") return withAxisScale(fig, "y", scale);
  if (valueScaleOf(fig) === "db") return fig;
  const power = isPowerFigure(fig);
  const data = fig.data.map((t) => {
    if (!isLine(t)) return t;
    const unit = traceUnit(fig, t);
    const y = (t.y as unknown[]).map((v) => (typeof v === "number" ? nullIfNaN(levelDb(v, power)) : v));
    const out: Trace = { ...t, y, meta: { ...metaOf(t), unit: dbUnit(unit), linear_unit: unit, db: true } };
    if (typeof t.hovertemplate === "string")
      out.hovertemplate = t.hovertemplate.replace(/%\{y:[^}]*\}\s*([^<]*)/, (_w, u: string) => `%{y:.2f} ${dbUnit(u.trim() || unit)}`);
    return out;
  });
  const layout: Json = { ...fig.layout, meta: { ...layoutMeta(fig), value_scale: "db", db_power: power } };
  for (const name of axisNames(layout, "y").length ? axisNames(layout, "y") : ["yaxis"]) {
    const axis: Json = { ...((layout[name] as Json) ?? {}), type: "linear", autorange: true };
    delete axis.range;
    const title = axis.title as Json | undefined;
    if (title && typeof title.text === "string" && title.text)
      axis.title = { ...title, text: title.text.replace(/\[([^\]]*)\]\s*$/, (_w, u: string) => `[${dbUnit(u === "1" ? "" : u)}]`) };
    layout[name] = axis;
  }
  return { data, layout };
}

const nullIfNaN = (v: number): number | null => (Number.isFinite(v) ? v : null);

/** Visible x axes in order, and the one that carries the tick labels (the bottom panel's). */
function visibleXAxes(layout: Json): { names: string[]; bottom: string | undefined } {
  const names = axisNames(layout, "x").filter((n) => (layout[n] as Json | undefined)?.visible !== false);
  const labelled = names.filter((n) => (layout[n] as Json | undefined)?.showticklabels !== false);
  return { names, bottom: labelled[labelled.length - 1] ?? names[names.length - 1] };
}

/** The x axis the cursors' marks refer to (``x``, or the bottom panel's ``x3``). */
export function cursorXRef(fig: Figure): string {
  const { bottom } = visibleXAxes(fig.layout);
  return bottom ? axisRef(bottom) : "x";
}

const SPIKES: Json = {
  showspikes: true,
  spikemode: "across",
  spikesnap: "cursor",
  spikethickness: 1,
  spikedash: "dot",
  spikecolor: "#555555",
};

/**
 * The crosshair of a line figure: one hover box listing every trace at the cursor's frequency
 * (``hovermode: "x unified"``) over all stacked panels — their traces are moved onto the bottom panel's
 * frequency axis (each keeps its own value axis), so ``hoversubplots: "axis"`` spans them and the spike
 * runs across all of them.
 */
export function withCrosshair(fig: Figure): Figure {
  const layout: Json = { ...fig.layout, hovermode: "x unified", hoversubplots: "axis", spikedistance: -1, hoverdistance: -1 };
  const { names, bottom } = visibleXAxes(layout);
  // the box's title states the frequency once, with its unit; each row the trace's value and unit
  const title = { unifiedhovertitle: { text: `%{x:.5g} ${xUnit(fig)}` } };
  const stripX = (t: Trace): Trace =>
    typeof t.hovertemplate === "string" ? { ...t, hovertemplate: t.hovertemplate.replace(/^%\{x[^}]*\}[^<]*<br>/, "") } : t;
  if (!bottom) {
    layout.xaxis = { ...((layout.xaxis) ?? {}), ...SPIKES, ...title };
    return { data: fig.data.map(stripX), layout };
  }
  const ref = axisRef(bottom);
  const others = new Set(names.filter((n) => n !== bottom).map(axisRef));
  const remap = (r: unknown) => (typeof r === "string" && others.has(r.split(" ")[0]) ? r.replace(/^x\d*/, ref) : r);
  const data = fig.data.map((t) => stripX(others.has(t.xaxis ?? "x") ? { ...t, xaxis: ref } : t));
  for (const n of names) {
    const axis: Json = { ...((layout[n] as Json) ?? {}), ...SPIKES, ...title };
    if (n !== bottom) {
      axis.visible = false;
      delete axis.matches;
    }
    layout[n] = axis;
  }
  if (others.size) {
    for (const y of axisNames(layout, "y")) {
      const axis = layout[y] as Json | undefined;
      if (axis && others.has(String(axis.anchor))) layout[y] = { ...axis, anchor: ref };
    }
    for (const key of ["shapes", "annotations"] as const) {
      if (Array.isArray(layout[key])) layout[key] = (layout[key] as Json[]).map((s) => ("xref" in s ? { ...s, xref: remap(s.xref) } : s));
    }
  }
  return { data, layout };
}

/** Log axes take their range (and annotation positions) as log10 of the value. */
function isLogAxis(layout: Json, ref: string, letter: "x" | "y"): boolean {
  return ((layout[axisKey(ref, letter)] as Json | undefined)?.type ?? "linear") === "log";
}

export type Range = [number, number];

/**
 * Every x (or y) axis shown over ``range`` (in the axis's units: Hz, the value, or dB), or back to
 * autorange for null; a log axis needs a positive range (``null`` is returned for one that is not).
 */
export function withRange(fig: Figure, letter: "x" | "y", range: Range | null): Figure | null {
  const layout: Json = { ...fig.layout };
  const names = axisNames(layout, letter);
  for (const name of names.length ? names : [`${letter}axis`]) {
    const axis: Json = { ...((layout[name] as Json) ?? {}) };
    if (range === null) {
      axis.autorange = true;
      delete axis.range;
    } else {
      const [lo, hi] = range;
      if (!(Number.isFinite(lo) && Number.isFinite(hi) && lo < hi)) return null;
      if (axis.type === "log") {
        if (!(lo > 0)) return null;
        axis.range = [Math.log10(lo), Math.log10(hi)];
      } else axis.range = [lo, hi];
      axis.autorange = false;
    }
    layout[name] = axis;
  }
  return { data: fig.data, layout };
}

export const HARMONIC_COLOUR = "#6a3d9a";
export const DELTA_COLOURS = { A: "#b35806", B: "#1b7837" } as const;

function withMarks(fig: Figure, name: string, shapes: Json[], annotations: Json[]): Figure {
  const keep = (items: unknown) => (Array.isArray(items) ? (items as Json[]).filter((s) => s.name !== name) : []);
  return {
    data: fig.data,
    layout: { ...fig.layout, shapes: [...keep(fig.layout.shapes), ...shapes], annotations: [...keep(fig.layout.annotations), ...annotations] },
  };
}

const vline = (name: string, xref: string, x: number, colour: string, dash = "dash"): Json => ({
  type: "line",
  name,
  xref,
  yref: "paper",
  x0: x,
  x1: x,
  y0: 0,
  y1: 1,
  line: { color: colour, width: 1.2, dash },
  layer: "above",
});

/** The harmonic cursor's marks: a dashed line at each h·f₀, labelled ``1×``, ``2×`` … at the top (stagger: odd/even). */
export function withHarmonicMarks(fig: Figure, marks: Harmonic[]): Figure {
  const xref = cursorXRef(fig);
  const log = isLogAxis(fig.layout, xref, "x");
  const shapes = marks.map((m) => vline("cursor:harmonic", xref, m.freq, HARMONIC_COLOUR));
  const annotations = marks.map((m, i) => ({
    name: "cursor:harmonic",
    xref,
    yref: "paper",
    x: log ? Math.log10(m.freq) : m.freq,
    y: i % 2 ? 0.96 : 1,
    yanchor: "top",
    xanchor: "left",
    showarrow: false,
    text: m.label,
    font: { color: HARMONIC_COLOUR, size: 11 },
    bgcolor: "rgba(255,255,255,0.85)",
  }));
  return withMarks(fig, "cursor:harmonic", shapes, annotations);
}

export interface CursorPoint {
  x: number;
  y: number;
  /** The value axis of the panel clicked (``y``, ``y2`` …). */
  yref: string;
  trace: string;
  unit: string;
}

/** The delta cursor's marks: a line and a labelled arrow at A and at B. */
export function withDeltaMarks(fig: Figure, points: { A?: CursorPoint; B?: CursorPoint }): Figure {
  const xref = cursorXRef(fig);
  const xlog = isLogAxis(fig.layout, xref, "x");
  const shapes: Json[] = [];
  const annotations: Json[] = [];
  for (const key of ["A", "B"] as const) {
    const p = points[key];
    if (!p) continue;
    shapes.push(vline("cursor:delta", xref, p.x, DELTA_COLOURS[key], "dot"));
    const ylog = isLogAxis(fig.layout, p.yref, "y");
    annotations.push({
      name: "cursor:delta",
      xref,
      yref: p.yref,
      x: xlog ? Math.log10(p.x) : p.x,
      y: ylog ? Math.log10(p.y) : p.y,
      text: key,
      showarrow: true,
      arrowhead: 2,
      arrowcolor: DELTA_COLOURS[key],
      ax: key === "A" ? -24 : 24,
      ay: -28,
      font: { color: DELTA_COLOURS[key], size: 12 },
      bgcolor: "rgba(255,255,255,0.9)",
    });
  }
  return withMarks(fig, "cursor:delta", shapes, annotations);
}

export interface TracePeaks {
  trace: string;
  yref: string;
  unit: string;
  peaks: Peak[];
}

/** The peak readout's marks: an arrow labelled ``P1`` … at each peak of each panel. */
export function withPeakMarks(fig: Figure, found: TracePeaks[]): Figure {
  const xref = cursorXRef(fig);
  const xlog = isLogAxis(fig.layout, xref, "x");
  const annotations = found.flatMap((tp) => {
    const ylog = isLogAxis(fig.layout, tp.yref, "y");
    return tp.peaks.map((p) => ({
      name: "cursor:peak",
      xref,
      yref: tp.yref,
      x: xlog ? Math.log10(p.x) : p.x,
      y: ylog ? Math.log10(p.y) : p.y,
      text: p.label,
      showarrow: true,
      arrowhead: 0,
      arrowwidth: 1,
      arrowcolor: "#333333",
      ax: 0,
      ay: -18,
      font: { size: 10, color: "#222222" },
      bgcolor: "rgba(255,255,255,0.85)",
    }));
  });
  return withMarks(fig, "cursor:peak", [], annotations);
}

/** The traces the peak finder reads: shown, with a main role, their x and y as numbers. */
export function peakSources(fig: Figure): { trace: string; yref: string; unit: string; x: number[]; y: number[] }[] {
  return fig.data
    .filter((t) => isShown(t) && MAIN_ROLES.has(String(metaOf(t).role)) && Array.isArray(t.x) && Array.isArray(t.y))
    .map((t) => ({
      trace: asText(t.name ?? metaOf(t).channel ?? ""),
      yref: t.yaxis ?? "y",
      unit: traceUnit(fig, t),
      x: (t.x as unknown[]).map(num),
      y: (t.y as unknown[]).map(num),
    }));
}

const num = (v: unknown): number => (typeof v === "number" ? v : v === null || v === undefined ? Number.NaN : Number(v));

export interface Decimation {
  trace: string;
  shown: number;
  original: number;
}

/** The traces the server decimated (``meta.points``: shown < original), for the note under the plot. */
export function decimations(fig: Figure): Decimation[] {
  const out: Decimation[] = [];
  for (const t of fig.data) {
    const points = metaOf(t).points as Json | undefined;
    if (!points || !isShown(t)) continue;
    const shown = Number(points.shown);
    const original = Number(points.original);
    if (Number.isFinite(shown) && Number.isFinite(original) && shown < original)
      out.push({ trace: asText(t.name ?? metaOf(t).channel ?? ""), shown, original });
  }
  return out;
}

/** A point of a plotly click or hover event, with its trace's unit and value axis. */
export function eventPoints(fig: Figure, event: Json): CursorPoint[] {
  const points = (event.points as Json[] | undefined) ?? [];
  return points
    .map((p) => {
      const index = Number(p.curveNumber);
      const trace = fig.data[index];
      const yaxis = p.yaxis as Json | undefined;
      return {
        x: num(p.x),
        y: num(p.y),
        yref: typeof yaxis?._id === "string" ? yaxis._id : (trace?.yaxis ?? "y"),
        trace: String(trace?.name ?? ""),
        unit: traceUnit(fig, trace),
        role: asText(metaOf(trace).role ?? ""),
        index,
      };
    })
    .filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y))
    .sort((a, b) => Number(MAIN_ROLES.has(b.role)) - Number(MAIN_ROLES.has(a.role)) || a.index - b.index)
    .map(({ role: _role, index: _index, ...p }) => p);
}
