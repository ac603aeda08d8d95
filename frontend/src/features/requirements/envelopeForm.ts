/**
 * The requirements editor's form: envelope lines → axes → segments as the person types them (text, so
 * that "4×10⁻⁵", "4e-5" and a half-typed number all stay as typed), and the conversion to and from the
 * API's line dicts (backend/dmhub/requirements/schemas.py, dmhub.science.envelope):
 *
 *   {name, description, axes: [{axis, quantity: {kind, unit, delta_f_hz, band},
 *     segments: [{kind: "power_law", c, p, f_min_hz, f_max_hz, include_min, include_max} |
 *                {kind: "table", freq_hz: [...], limit_values: [...], include_min, include_max}],
 *     allow_gaps, allow_overlaps}]}
 *
 * Problems are keyed by the API field, as the server's 422 names them (``lines.0.axes.1.segments.0.c``,
 * see api/problem.ts ``fieldErrors``), so the client's own checks and the server's land on the same field.
 * The client only checks what it must to build a body (numbers that parse, required text); what a
 * requirement means (c > 0, bands that meet, no overlap …) is the server's to say.
 */

export type QuantityKind = "narrowband_rms" | "line_0p" | "line_rms" | "band_rms" | "psd";
export const QUANTITY_KINDS: QuantityKind[] = ["narrowband_rms", "line_0p", "line_rms", "band_rms", "psd"];

export const REQUIREMENT_ITEMS = ["disturbance_vibration", "ripple", "torque_variation", "imbalance", "loss_torque", "other"] as const;
export type RequirementItem = (typeof REQUIREMENT_ITEMS)[number];

export interface PowerLawRow {
  key: string;
  kind: "power_law";
  c: string;
  p: string;
  fMin: string;
  fMax: string;
  includeMin: boolean;
  includeMax: boolean;
}

export interface TableRow {
  key: string;
  kind: "table";
  /** Frequencies [Hz], separated by commas, semicolons or spaces. */
  freqs: string;
  /** Limits in the quantity's unit, as many as frequencies. */
  limits: string;
  includeMin: boolean;
  includeMax: boolean;
}

export type SegmentRow = PowerLawRow | TableRow;

export interface AxisForm {
  key: string;
  axis: string;
  kind: QuantityKind;
  unit: string;
  deltaF: string;
  band: string;
  allowGaps: boolean;
  allowOverlaps: boolean;
  segments: SegmentRow[];
}

export interface LineForm {
  key: string;
  name: string;
  description: string;
  axes: AxisForm[];
}

export interface RequirementForm {
  item: RequirementItem;
  name: string;
  description: string;
  source: string;
  lines: LineForm[];
}

/** Message keys of the client's own checks (translated where they are shown). */
export type FormProblem = "required" | "notNumber" | "listNotNumbers" | "listLengths" | "listTooShort";
export type Problems = Record<string, FormProblem>;

// --- keys for React lists ---------------------------------------------------------------------------------

let counter = 0;
export function newKey(): string {
  counter += 1;
  return `k${counter}`;
}

// --- numbers ----------------------------------------------------------------------------------------------

const SUPER: Record<string, string> = { "⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8", "⁹": "9", "⁻": "-", "⁺": "+" };
const TO_SUPER: Record<string, string> = { "0": "⁰", "1": "¹", "2": "²", "3": "³", "4": "⁴", "5": "⁵", "6": "⁶", "7": "⁷", "8": "⁸", "9": "⁹", "-": "⁻" };

/**
 * A number as engineers write it: ``4e-5``, ``4E-5``, ``4×10^-5``, ``4x10-5``, ``4·10⁻⁵``, ``4*10^-5``,
 * ``−0.4`` (a minus sign), ``10^3``. "" → null; anything else that is not a number → undefined.
 */
export function parseEngineering(text: string): number | null | undefined {
  let s = text.trim().replace(/\u2212/g, "-").replace(/\s+/g, "");
  if (s === "") return null;
  s = s.replace(/[⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺]+/g, (m) => "^" + [...m].map((ch) => SUPER[ch]).join(""));
  const plain = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/;
  if (plain.test(s)) return Number(s);
  const m = /^([-+]?(?:\d+\.?\d*|\.\d+))?(?:[×x*·])?10\^?([-+]?\d+)$/.exec(s);
  if (m) {
    const mantissa = m[1] === undefined ? 1 : Number(m[1]);
    const value = Number(`${mantissa}e${m[2]}`);
    return Number.isFinite(value) ? value : undefined;
  }
  return undefined;
}

/** A list of numbers ("10, 100; 1e3" or "10 100 1000"): the values, or undefined if one is not a number. */
export function parseList(text: string): number[] | undefined {
  const parts = text
    .split(/[,;\s]+/)
    .map((p) => p.trim())
    .filter((p) => p !== "");
  const out: number[] = [];
  for (const p of parts) {
    const v = parseEngineering(p);
    if (v === null || v === undefined) return undefined;
    out.push(v);
  }
  return out;
}

/** The text a loaded number is shown as (round-trips exactly: JavaScript's shortest representation). */
export function numberText(v: unknown): string {
  return typeof v === "number" && Number.isFinite(v) ? String(v) : "";
}

function superscript(n: number): string {
  return [...String(n)].map((ch) => TO_SUPER[ch] ?? ch).join("");
}

/** ``4e-5`` → ``4×10⁻⁵``, ``0.4`` → ``0.4``, ``2000`` → ``2000``, ``1.5e-7`` → ``1.5×10⁻⁷``. */
export function coefficientText(c: number): string {
  if (!Number.isFinite(c)) return String(c);
  const abs = Math.abs(c);
  if (abs === 0 || (abs >= 1e-3 && abs < 1e5)) return String(Number(c.toPrecision(6)));
  const exp = Math.floor(Math.log10(abs));
  let mantissa = Number((c / 10 ** exp).toPrecision(6));
  let e = exp;
  if (Math.abs(mantissa) >= 10) {
    mantissa /= 10;
    e += 1;
  }
  return mantissa === 1 ? `10${superscript(e)}` : `${mantissa}×10${superscript(e)}`;
}

/** ``c·f^p`` as read: ``4×10⁻⁵·f²``, ``0.4`` (p = 0), ``2·f``, ``3·f^1.5``. */
export function powerLawText(c: number, p: number): string {
  const law = coefficientText(c);
  if (p === 0) return law;
  const f = p === 1 ? "f" : Number.isInteger(p) ? `f${superscript(p)}` : `f^${p}`;
  return `${law}·${f}`;
}

/** ``[10, 100] Hz``, ``(100, 200] Hz``. */
export function intervalText(lo: number, hi: number, includeMin: boolean, includeMax: boolean): string {
  return `${includeMin ? "[" : "("}${lo}, ${hi}${includeMax ? "]" : ")"} Hz`;
}

// --- units ------------------------------------------------------------------------------------------------

/** The unit the limits are in (as the server's ``SpectralQuantity.display_unit``, with ² for PSDs). */
export function displayUnit(kind: QuantityKind, unit: string): string {
  const u = unit.trim();
  if (kind === "psd") return `${u.includes(" ") ? `(${u})` : u}²/Hz`;
  if (kind === "line_0p") return `${u} 0-p`;
  return `${u} rms`;
}

/** The unit of the coefficient c of c·f^p: the limit's unit per Hz^p (``N m rms/Hz²``). */
export function coefficientUnit(kind: QuantityKind, unit: string, p: number | null | undefined): string {
  const limit = displayUnit(kind, unit);
  if (p === null || p === undefined || !Number.isFinite(p) || p === 0) return limit;
  const hz = p === 1 ? "Hz" : Number.isInteger(p) ? `Hz${superscript(p)}` : `Hz^${p}`;
  return `${limit}/${hz}`;
}

/** The disturbance unit an axis name suggests: forces Fx… in N, torques Mx…/Tx… in N m. */
export function unitForAxis(axis: string): string {
  return /^[MT]/i.test(axis.trim()) ? "N m" : "N";
}

// --- new forms ------------------------------------------------------------------------------------------

export function newPowerLaw(partial: Partial<PowerLawRow> = {}): PowerLawRow {
  return { key: newKey(), kind: "power_law", c: "1", p: "0", fMin: "10", fMax: "200", includeMin: true, includeMax: true, ...partial };
}

export function newTable(partial: Partial<TableRow> = {}): TableRow {
  return { key: newKey(), kind: "table", freqs: "10, 100", limits: "1, 1", includeMin: true, includeMax: true, ...partial };
}

export function newAxis(axis: string, partial: Partial<AxisForm> = {}): AxisForm {
  return {
    key: newKey(),
    axis,
    kind: "narrowband_rms",
    unit: unitForAxis(axis),
    deltaF: "1",
    band: "",
    allowGaps: false,
    allowOverlaps: false,
    segments: [newPowerLaw()],
    ...partial,
  };
}

/** A copy with fresh keys (a new axis or line made from an existing one). */
export function copyAxis(a: AxisForm, axis: string): AxisForm {
  return { ...a, key: newKey(), axis, segments: a.segments.map((s) => ({ ...s, key: newKey() })) };
}

export function copyLine(l: LineForm, name: string): LineForm {
  return { ...l, key: newKey(), name, axes: l.axes.map((a) => copyAxis(a, a.axis)) };
}

/** The next free axis name among Fx, Fy, Fz, Mx, My, Mz (then "axis 7" …). */
export function nextAxisName(existing: string[]): string {
  for (const n of ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]) if (!existing.includes(n)) return n;
  let i = existing.length + 1;
  while (existing.includes(`axis ${i}`)) i += 1;
  return `axis ${i}`;
}

export function newRequirementForm(): RequirementForm {
  return {
    item: "disturbance_vibration",
    name: "",
    description: "",
    source: "",
    lines: [{ key: newKey(), name: "specification", description: "", axes: [newAxis("Fx")] }],
  };
}

// --- API dicts → form -----------------------------------------------------------------------------------

type Dict = Record<string, unknown>;
const isDict = (v: unknown): v is Dict => typeof v === "object" && v !== null && !Array.isArray(v);
const str = (v: unknown): string => (typeof v === "string" ? v : "");
const bool = (v: unknown, dflt: boolean): boolean => (typeof v === "boolean" ? v : dflt);

function segmentFromDict(d: Dict): SegmentRow {
  if (d.kind === "table") {
    return newTable({
      freqs: Array.isArray(d.freq_hz) ? d.freq_hz.map(numberText).join(", ") : "",
      limits: Array.isArray(d.limit_values) ? d.limit_values.map(numberText).join(", ") : "",
      includeMin: bool(d.include_min, true),
      includeMax: bool(d.include_max, true),
    });
  }
  return newPowerLaw({
    c: numberText(d.c),
    p: numberText(d.p),
    fMin: numberText(d.f_min_hz),
    fMax: numberText(d.f_max_hz),
    includeMin: bool(d.include_min, true),
    includeMax: bool(d.include_max, true),
  });
}

/** The form of lines as the API returns them (a saved set's ``lines``). */
export function formFromLines(lines: unknown[]): LineForm[] {
  return lines.filter(isDict).map((l) => ({
    key: newKey(),
    name: str(l.name),
    description: str(l.description),
    axes: (Array.isArray(l.axes) ? l.axes : []).filter(isDict).map((a) => {
      const q = isDict(a.quantity) ? a.quantity : {};
      const kind = (QUANTITY_KINDS as string[]).includes(str(q.kind)) ? (q.kind as QuantityKind) : "narrowband_rms";
      return {
        key: newKey(),
        axis: str(a.axis),
        kind,
        unit: str(q.unit),
        deltaF: numberText(q.delta_f_hz),
        band: str(q.band),
        allowGaps: bool(a.allow_gaps, false),
        allowOverlaps: bool(a.allow_overlaps, false),
        segments: (Array.isArray(a.segments) ? a.segments : []).filter(isDict).map(segmentFromDict),
      };
    }),
  }));
}

// --- form → API dicts -----------------------------------------------------------------------------------

function numberAt(text: string, key: string, problems: Problems): number | null {
  const v = parseEngineering(text);
  if (v === null) problems[key] = "required";
  else if (v === undefined) problems[key] = "notNumber";
  return v ?? null;
}

function listAt(text: string, key: string, problems: Problems): number[] | null {
  const v = parseList(text);
  if (v === undefined) {
    problems[key] = "listNotNumbers";
    return null;
  }
  if (v.length < 2) {
    problems[key] = "listTooShort";
    return null;
  }
  return v;
}

function segmentDict(s: SegmentRow, at: string, problems: Problems): Dict {
  if (s.kind === "power_law") {
    return {
      kind: "power_law",
      c: numberAt(s.c, `${at}.c`, problems),
      p: numberAt(s.p, `${at}.p`, problems),
      f_min_hz: numberAt(s.fMin, `${at}.f_min_hz`, problems),
      f_max_hz: numberAt(s.fMax, `${at}.f_max_hz`, problems),
      include_min: s.includeMin,
      include_max: s.includeMax,
    };
  }
  const freq = listAt(s.freqs, `${at}.freq_hz`, problems);
  const limits = listAt(s.limits, `${at}.limit_values`, problems);
  if (freq && limits && freq.length !== limits.length) problems[`${at}.limit_values`] = "listLengths";
  return { kind: "table", freq_hz: freq ?? [], limit_values: limits ?? [], include_min: s.includeMin, include_max: s.includeMax };
}

function axisDict(a: AxisForm, at: string, problems: Problems): Dict {
  if (!a.axis.trim()) problems[`${at}.axis`] = "required";
  if (!a.unit.trim()) problems[`${at}.quantity.unit`] = "required";
  const quantity: Dict = { kind: a.kind, unit: a.unit.trim(), delta_f_hz: null, band: null };
  if (a.kind === "narrowband_rms") quantity.delta_f_hz = numberAt(a.deltaF, `${at}.quantity.delta_f_hz`, problems);
  if (a.kind === "band_rms") {
    if (!a.band.trim()) problems[`${at}.quantity.band`] = "required";
    quantity.band = a.band.trim();
  }
  return {
    axis: a.axis.trim(),
    quantity,
    segments: a.segments.map((s, k) => segmentDict(s, `${at}.segments.${k}`, problems)),
    allow_gaps: a.allowGaps,
    allow_overlaps: a.allowOverlaps,
  };
}

/** The API's line dicts, and the problems (keyed by API field) that keep the form from being sent. */
export function linesFromForm(lines: LineForm[]): { lines: Dict[]; problems: Problems } {
  const problems: Problems = {};
  const out = lines.map((l, i) => {
    const at = `lines.${i}`;
    if (!l.name.trim()) problems[`${at}.name`] = "required";
    return { name: l.name.trim(), description: l.description, axes: l.axes.map((a, j) => axisDict(a, `${at}.axes.${j}`, problems)) };
  });
  return { lines: out, problems };
}

export interface SaveBody {
  item?: RequirementItem;
  name: string;
  description: string;
  source: string;
  lines: Dict[];
}

/** POST (new: with the item) or PATCH (existing: the item cannot change) body, or the problems. */
export function saveBody(form: RequirementForm, isNew: boolean): { body: SaveBody | null; problems: Problems } {
  const { lines, problems } = linesFromForm(form.lines);
  if (!form.name.trim()) problems.name = "required";
  if (Object.keys(problems).length > 0) return { body: null, problems };
  const body: SaveBody = { name: form.name.trim(), description: form.description, source: form.source, lines };
  if (isNew) body.item = form.item;
  return { body, problems };
}

// --- errors on the form ---------------------------------------------------------------------------------

/** Errors whose field is ``prefix`` or inside it (``lines.0.axes.1`` holds ``lines.0.axes.1.segments.0.c``). */
export function errorsUnder(errors: Record<string, string>, prefix: string): string[] {
  return Object.entries(errors)
    .filter(([k]) => k === prefix || k.startsWith(`${prefix}.`))
    .map(([, v]) => v);
}

/**
 * The errors of an axis that belong to no single cell of its segment table: the axis itself (gaps,
 * overlaps, joins), its segment list and its quantity — the ones a segment row does not show.
 */
export function axisLevelErrors(errors: Record<string, string>, line: number, axis: number): string[] {
  const at = `lines.${line}.axes.${axis}`;
  const cell = /^\.segments\.\d+\.(c|p|f_min_hz|f_max_hz|freq_hz|limit_values|include_min|include_max)$/;
  const shownAtField = new Set([`${at}.axis`, `${at}.quantity.unit`, `${at}.quantity.delta_f_hz`, `${at}.quantity.band`, `${at}.quantity.kind`]);
  return Object.entries(errors)
    .filter(([k]) => (k === at || k.startsWith(`${at}.`)) && !cell.test(k.slice(at.length)) && !shownAtField.has(k))
    .map(([k, v]) => (k === at ? v : `${k.slice(at.length + 1)}: ${v}`));
}

export type SegmentSummary =
  | { kind: "power_law"; law: string; unit: string; interval: string }
  | { kind: "table"; points: number; unit: string; interval: string };

/** What a segment row says, language-neutral (the view puts it in words): null while it does not parse. */
export function segmentSummary(s: SegmentRow, kind: QuantityKind, unit: string): SegmentSummary | null {
  const shown = displayUnit(kind, unit);
  if (s.kind === "power_law") {
    const c = parseEngineering(s.c);
    const p = parseEngineering(s.p);
    const lo = parseEngineering(s.fMin);
    const hi = parseEngineering(s.fMax);
    if (c == null || p == null || lo == null || hi == null) return null;
    return { kind: "power_law", law: powerLawText(c, p), unit: shown, interval: intervalText(lo, hi, s.includeMin, s.includeMax) };
  }
  const f = parseList(s.freqs);
  if (!f || f.length < 2) return null;
  return { kind: "table", points: f.length, unit: shown, interval: intervalText(f[0], f[f.length - 1], s.includeMin, s.includeMax) };
}

// --- editing helpers ------------------------------------------------------------------------------------

function shortest(v: number): string {
  return String(Number(v.toPrecision(12)));
}

/**
 * A row switched between kinds, keeping what it says where it can: a power law becomes the table of its
 * two end points; a table becomes the power law through its first and last points (exact for a table of
 * two points, which is one log-log straight line).
 */
export function convertSegment(s: SegmentRow, kind: SegmentRow["kind"]): SegmentRow {
  if (s.kind === kind) return s;
  const ends = { includeMin: s.includeMin, includeMax: s.includeMax };
  if (s.kind === "power_law") {
    const c = parseEngineering(s.c);
    const p = parseEngineering(s.p);
    const lo = parseEngineering(s.fMin);
    const hi = parseEngineering(s.fMax);
    if (c == null || p == null || lo == null || hi == null || lo <= 0) return newTable({ key: s.key, ...ends });
    return newTable({ key: s.key, freqs: `${shortest(lo)}, ${shortest(hi)}`, limits: `${shortest(c * lo ** p)}, ${shortest(c * hi ** p)}`, ...ends });
  }
  const f = parseList(s.freqs);
  const v = parseList(s.limits);
  if (!f || !v || f.length < 2 || v.length !== f.length || f[0] <= 0 || v[0] <= 0 || v[v.length - 1] <= 0) return newPowerLaw({ key: s.key, ...ends });
  const f1 = f[0];
  const f2 = f[f.length - 1];
  const p = Math.log(v[v.length - 1] / v[0]) / Math.log(f2 / f1);
  const c = v[0] / f1 ** p;
  return newPowerLaw({ key: s.key, c: shortest(c), p: shortest(p), fMin: shortest(f1), fMax: shortest(f2), ...ends });
}

/** The other axes of the line with the same quantity and unit get copies of this axis's segments. */
export function copySegmentsToSameUnit(line: LineForm, from: number): { line: LineForm; copied: string[] } {
  const source = line.axes[from];
  const copied: string[] = [];
  const axes = line.axes.map((a, j) => {
    if (j === from || a.kind !== source.kind || a.unit.trim() !== source.unit.trim()) return a;
    copied.push(a.axis);
    return {
      ...a,
      deltaF: source.deltaF,
      band: source.band,
      allowGaps: source.allowGaps,
      allowOverlaps: source.allowOverlaps,
      segments: source.segments.map((s) => ({ ...s, key: newKey() })),
    };
  });
  return { line: { ...line, axes }, copied };
}
