/**
 * Comment anchors (issues 9 and 19): a comment may point at an axis ("Mx"), a frequency range ("100–200
 * Hz"), a line ("line 42.5 Hz"), a section of the description document ("section ③") or a point clicked in
 * one of the version's figures ("Fx · 20 Hz · line plot"). Anchors are made by clicking (a figure point:
 * :func:`anchorFromClick`; a section's "Comment" button) — nobody has to type one. This module turns the
 * API's anchor into its chip text, says where a chip leads (:func:`anchorTarget`), and still reads a typed
 * chip back (:func:`parseAnchor`, for the older text anchors and tests).
 */
import { FIGURE_NAMES, SECTIONS, type Anchor, type AnchorKind, type FigureName, type SectionName } from "../models/types";

export const SECTION_MARKS: Record<SectionName, string> = {
  overview: "①",
  requirements: "②",
  representation: "③",
  usage: "④",
};

const MARK_TO_SECTION: Record<string, SectionName> = { "①": "overview", "②": "requirements", "③": "representation", "④": "usage" };

/** The words of the chips, in the interface language. */
export interface ChipWords {
  line: string;
  section: string;
  /** the figures' names in chips ("line plot", "spectrum" …) */
  figures?: Partial<Record<FigureName, string>>;
}

export const ENGLISH_FIGURE_WORDS: Record<FigureName, string> = { lines: "line plot", spectrum: "spectrum", speed: "speed spectrum", speed_map: "speed map" };
export const ENGLISH_CHIP_WORDS: ChipWords = { line: "line", section: "section", figures: ENGLISH_FIGURE_WORDS };

/** A frequency as people write it: up to 6 significant digits, no grouping ("42.5", "1000"). */
export function formatHz(f: number): string {
  if (!Number.isFinite(f)) return String(f);
  return String(Number(f.toPrecision(6)));
}

/** The chip of an anchor: "Mx", "100–200 Hz", "line 42.5 Hz", "section ③". */
export function anchorChip(anchor: Anchor | null | undefined, words: ChipWords = ENGLISH_CHIP_WORDS): string | null {
  if (!anchor) return null;
  const axis = anchor.axis ? `${anchor.axis} · ` : "";
  switch (anchor.kind) {
    case "axis":
      return anchor.axis ?? "—";
    case "frequency_range":
      return `${axis}${formatHz(anchor.f_min_hz ?? 0)}–${formatHz(anchor.f_max_hz ?? 0)} Hz`;
    case "line":
      return `${axis}${words.line} ${formatHz(anchor.freq_hz ?? 0)} Hz`;
    case "section":
      return `${words.section} ${SECTION_MARKS[anchor.section as SectionName] ?? "?"}`;
    case "figure": {
      const fig = words.figures?.[anchor.figure as FigureName] ?? ENGLISH_FIGURE_WORDS[anchor.figure as FigureName] ?? anchor.figure ?? "";
      return `${axis}${formatHz(anchor.freq_hz ?? 0)} Hz · ${fig}`;
    }
  }
}

/** A stable key of an anchor (threads on the same spot group together). */
export function anchorKey(anchor: Anchor | null | undefined): string {
  if (!anchor) return "";
  switch (anchor.kind) {
    case "axis":
      return `axis:${anchor.axis ?? ""}`;
    case "frequency_range":
      return `range:${anchor.axis ?? ""}:${anchor.f_min_hz}:${anchor.f_max_hz}`;
    case "line":
      return `line:${anchor.axis ?? ""}:${anchor.freq_hz}`;
    case "section":
      return `section:${anchor.section ?? ""}`;
    case "figure":
      return `figure:${anchor.figure ?? ""}:${anchor.axis ?? ""}:${anchor.freq_hz}`;
  }
}

/** A plotly click point, as much of it as an anchor needs. */
export interface ClickedPoint {
  x?: unknown;
  data?: { name?: unknown; xaxis?: unknown; yaxis?: unknown; legendgroup?: unknown; meta?: unknown };
}

/**
 * The anchor of a point clicked in one of the version's figures, or null when the point says no axis of
 * the version or no finite frequency. The axis is the clicked trace's name (or legend group) when it is one
 * of ``axes`` ("Fx", "envelope Fx" …: the first axis named in it), else the subplot's order (``y2`` → the
 * second axis): the server draws one row per axis, in the version's order.
 */
export function anchorFromClick(figure: FigureName, point: ClickedPoint, axes: readonly string[]): Anchor | null {
  const f = typeof point.x === "number" ? point.x : Number(point.x);
  if (!Number.isFinite(f) || f < 0) return null;
  const names = [point.data?.name, point.data?.legendgroup].filter((n): n is string => typeof n === "string");
  let axis: string | undefined;
  for (const n of names) {
    axis = axes.find((a) => a === n) ?? axes.find((a) => new RegExp(`(^|[^A-Za-z0-9])${a}([^A-Za-z0-9]|$)`).test(n));
    if (axis) break;
  }
  if (!axis) {
    const ref = typeof point.data?.yaxis === "string" ? point.data.yaxis : "y";
    const index = ref === "y" ? 0 : Number(ref.slice(1)) - 1;
    axis = Number.isInteger(index) ? axes[index] : undefined;
  }
  if (!axis) return null;
  return { kind: "figure", figure, axis, freq_hz: Number(f.toPrecision(6)) };
}

/** Where a chip leads: the model tab at a figure (and a frequency or range), or the review tab at a section. */
export type AnchorTarget =
  | { tab: "model"; figure: FigureName | null; axis: string | null; fHz: number | null; fMinHz: number | null; fMaxHz: number | null }
  | { tab: "review"; section: SectionName };

export function anchorTarget(anchor: Anchor | null | undefined): AnchorTarget | null {
  if (!anchor) return null;
  const axis = anchor.axis ?? null;
  const figure = FIGURE_NAMES.includes(anchor.figure as FigureName) ? (anchor.figure as FigureName) : null;
  switch (anchor.kind) {
    case "section":
      return (SECTIONS as string[]).includes(anchor.section ?? "") ? { tab: "review", section: anchor.section as SectionName } : null;
    case "figure":
      return { tab: "model", figure, axis, fHz: anchor.freq_hz ?? null, fMinHz: null, fMaxHz: null };
    case "line":
      return { tab: "model", figure: "lines", axis, fHz: anchor.freq_hz ?? null, fMinHz: null, fMaxHz: null };
    case "frequency_range":
      return { tab: "model", figure: null, axis, fHz: null, fMinHz: anchor.f_min_hz ?? null, fMaxHz: anchor.f_max_hz ?? null };
    case "axis":
      return { tab: "model", figure: null, axis, fHz: null, fMinHz: null, fMaxHz: null };
  }
}

/** The query of the model tab that opens a figure at a target (read back by :func:`targetFromQuery`). */
export function targetQuery(target: AnchorTarget): Record<string, string | null> {
  if (target.tab === "review") return { section: target.section };
  const n = (v: number | null) => (v === null ? null : formatHz(v));
  return { figure: target.figure, axis: target.axis, f: n(target.fHz), fmin: n(target.fMinHz), fmax: n(target.fMaxHz) };
}

export function targetFromQuery(query: URLSearchParams): Extract<AnchorTarget, { tab: "model" }> | null {
  const num = (k: string) => {
    const v = query.get(k);
    const x = v === null || v === "" ? NaN : Number(v);
    return Number.isFinite(x) ? x : null;
  };
  const fig = query.get("figure");
  const figure = FIGURE_NAMES.includes(fig as FigureName) ? (fig as FigureName) : null;
  const t = { tab: "model" as const, figure, axis: query.get("axis"), fHz: num("f"), fMinHz: num("fmin"), fMaxHz: num("fmax") };
  return t.figure || t.axis || t.fHz !== null || t.fMinHz !== null ? t : null;
}

export type AnchorProblem = "axisUnknown" | "rangeOrder" | "negative" | "notNumber" | "sectionUnknown" | "unreadable";

export type ParsedAnchor = { ok: true; anchor: Anchor | null } | { ok: false; problem: AnchorProblem };

const NUM = String.raw`[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?`;
const HZ = String.raw`\s*(?:hz)?`;

/**
 * Read a typed chip back into an anchor: "Mx", "100-200 Hz", "100–200", "Mx 100–200 Hz", "line 42.5 Hz",
 * "42.5 Hz", "Fx line 42.5", "section ③", "section 3", "§3", "③", or a section's name. Empty text is no
 * anchor. ``axes`` are the version's axes (case-insensitive; the chip is normalised to their spelling).
 */
export function parseAnchor(text: string, axes: readonly string[]): ParsedAnchor {
  let s = text.trim().replace(/\u2212/g, "-");
  if (s === "") return { ok: true, anchor: null };
  const lower = s.toLowerCase();
  // A section: "section ③", "section 3", "§3", "③", "overview", "節 ③".
  const sectionMatch = /^(?:section|§|節|セクション)?\s*([①②③④]|[1-4])$/i.exec(s);
  if (sectionMatch) {
    const m = sectionMatch[1];
    const name = MARK_TO_SECTION[m] ?? SECTIONS[Number(m) - 1];
    return { ok: true, anchor: { kind: "section", section: name } };
  }
  if ((SECTIONS as string[]).includes(lower)) return { ok: true, anchor: { kind: "section", section: lower } };
  if (/^(section|§|節)/i.test(s)) return { ok: false, problem: "sectionUnknown" };

  // An optional leading axis: "Mx", "Mx 100–200 Hz", "Fx · line 42.5 Hz".
  let axis: string | null = null;
  const head = /^([A-Za-z][A-Za-z0-9_]*)\b\s*(?:·|:)?\s*(.*)$/.exec(s);
  if (head && !/^(line|hz)$/i.test(head[1])) {
    const found = axes.find((a) => a.toLowerCase() === head[1].toLowerCase());
    if (!found) {
      // Not an axis of this version: a bare word is an unknown axis; other text cannot be read.
      return { ok: false, problem: head[2] === "" || /^\d|^line|^線/i.test(head[2]) ? "axisUnknown" : "unreadable" };
    }
    axis = found;
    s = head[2];
    if (s === "") return { ok: true, anchor: { kind: "axis", axis } };
  }
  const range = new RegExp(`^(${NUM})${HZ}\\s*(?:-|–|—|~|〜|to|…|\\.\\.)\\s*(${NUM})${HZ}$`, "i").exec(s);
  if (range) {
    const lo = Number(range[1]);
    const hi = Number(range[2]);
    const problem = checkRange(lo, hi);
    if (problem) return { ok: false, problem };
    return { ok: true, anchor: { kind: "frequency_range", axis, f_min_hz: lo, f_max_hz: hi } };
  }
  const line = new RegExp(`^(?:line|線)?\\s*(${NUM})${HZ}$`, "i").exec(s);
  if (line) {
    const f = Number(line[1]);
    if (f < 0) return { ok: false, problem: "negative" };
    return { ok: true, anchor: { kind: "line", axis, freq_hz: f } };
  }
  return { ok: false, problem: "unreadable" };
}

function checkRange(lo: number, hi: number): AnchorProblem | null {
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return "notNumber";
  if (lo < 0 || hi < 0) return "negative";
  if (!(lo < hi)) return "rangeOrder";
  return null;
}

/** The anchor form's fields (text as typed). */
export interface AnchorForm {
  kind: AnchorKind | "";
  axis: string;
  fMin: string;
  fMax: string;
  freq: string;
  section: SectionName | "";
}

export const EMPTY_ANCHOR_FORM: AnchorForm = { kind: "", axis: "", fMin: "", fMax: "", freq: "", section: "" };

export type AnchorFormResult = { ok: true; anchor: Anchor | null } | { ok: false; errors: Partial<Record<keyof AnchorForm, AnchorProblem>> };

function num(text: string): number | null {
  const t = text.trim().replace(/\u2212/g, "-");
  if (t === "" || !new RegExp(`^${NUM}$`).test(t)) return null;
  return Number(t);
}

/** The form → the API's anchor, with the server's checks (an axis is optional on a frequency or line). */
export function anchorFromForm(form: AnchorForm, axes: readonly string[]): AnchorFormResult {
  const axis = form.axis.trim() || null;
  if (form.kind === "") return { ok: true, anchor: null };
  if (axis !== null && !axes.includes(axis)) return { ok: false, errors: { axis: "axisUnknown" } };
  switch (form.kind) {
    case "axis":
      if (axis === null) return { ok: false, errors: { axis: "axisUnknown" } };
      return { ok: true, anchor: { kind: "axis", axis } };
    case "frequency_range": {
      const lo = num(form.fMin);
      const hi = num(form.fMax);
      const errors: Partial<Record<keyof AnchorForm, AnchorProblem>> = {};
      if (lo === null) errors.fMin = "notNumber";
      if (hi === null) errors.fMax = "notNumber";
      if (lo !== null && lo < 0) errors.fMin = "negative";
      if (hi !== null && hi < 0) errors.fMax = "negative";
      if (Object.keys(errors).length === 0 && !(lo! < hi!)) errors.fMax = "rangeOrder";
      if (Object.keys(errors).length > 0) return { ok: false, errors };
      return { ok: true, anchor: { kind: "frequency_range", axis, f_min_hz: lo, f_max_hz: hi } };
    }
    case "line": {
      const f = num(form.freq);
      if (f === null) return { ok: false, errors: { freq: "notNumber" } };
      if (f < 0) return { ok: false, errors: { freq: "negative" } };
      return { ok: true, anchor: { kind: "line", axis, freq_hz: f } };
    }
    case "section":
      if (!form.section) return { ok: false, errors: { section: "sectionUnknown" } };
      return { ok: true, anchor: { kind: "section", section: form.section } };
    case "figure": {
      // a figure anchor comes from a click, not from the form; its frequency is the form's line field
      const f = num(form.freq);
      if (f === null) return { ok: false, errors: { freq: "notNumber" } };
      if (axis === null) return { ok: false, errors: { axis: "axisUnknown" } };
      return { ok: true, anchor: { kind: "line", axis, freq_hz: f } };
    }
  }
}

/** An anchor → the form (to edit a typed chip in the fields). */
export function formFromAnchor(anchor: Anchor | null): AnchorForm {
  if (!anchor) return { ...EMPTY_ANCHOR_FORM };
  return {
    kind: anchor.kind,
    axis: anchor.axis ?? "",
    fMin: anchor.f_min_hz === null || anchor.f_min_hz === undefined ? "" : formatHz(anchor.f_min_hz),
    fMax: anchor.f_max_hz === null || anchor.f_max_hz === undefined ? "" : formatHz(anchor.f_max_hz),
    freq: anchor.freq_hz === null || anchor.freq_hz === undefined ? "" : formatHz(anchor.freq_hz),
    section: (SECTIONS as string[]).includes(anchor.section ?? "") ? (anchor.section as SectionName) : "",
  };
}

/** The anchor as the API takes it: only the fields of its kind (no nulls the server would have to read). */
export function apiAnchor(anchor: Anchor | null): Anchor | null {
  if (!anchor) return null;
  const out: Anchor = { kind: anchor.kind };
  if (anchor.axis) out.axis = anchor.axis;
  if (anchor.kind === "frequency_range") {
    out.f_min_hz = anchor.f_min_hz ?? null;
    out.f_max_hz = anchor.f_max_hz ?? null;
  }
  if (anchor.kind === "line") out.freq_hz = anchor.freq_hz ?? null;
  if (anchor.kind === "figure") {
    out.figure = anchor.figure ?? null;
    out.freq_hz = anchor.freq_hz ?? null;
  }
  if (anchor.kind === "section") {
    delete out.axis;
    out.section = anchor.section ?? null;
  }
  return out;
}
