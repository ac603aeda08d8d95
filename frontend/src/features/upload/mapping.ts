/**
 * The channel-mapping step's state: one row per raw channel of the file, pre-filled with what the server
 * inferred, edited by the user, checked here for the obvious (a unit, a name, no duplicates) and posted as
 * the ``mapping`` of ``POST …/uploads/{id}/ingest``. The server stays the authority: its answer names the
 * channel (``channel``) and the kind of problem (``code``), which :func:`placeProblem` puts on a row and
 * field.
 */
import type { Problem, RawChannel } from "../../api/problem";
import type { ChannelMappingIn } from "../../api/types";

export const QUANTITIES = [
  "force",
  "torque",
  "acceleration",
  "displacement",
  "velocity",
  "voltage",
  "speed",
  "tach_pulse",
  "angle",
  "other",
] as const;

/** The quantities a column can be mapped to: those of a stored channel, and ``time`` (the time axis: the
 * sample rate is derived from it, it is not stored as a channel). */
export const MAPPING_QUANTITIES = [...QUANTITIES, "time"] as const;

export const AXES = ["x", "y", "z", "rx", "ry", "rz"] as const;
export type AxisValue = (typeof AXES)[number];

/** Suggestions for the unit field (the server's unit table knows more spellings). */
export const UNIT_SUGGESTIONS: Record<string, string[]> = {
  force: ["N", "mN", "kN", "uN", "lbf", "kgf"],
  torque: ["N m", "mN m", "uN m", "N mm", "lbf in"],
  acceleration: ["m/s^2", "g", "mg", "ug", "rad/s^2"],
  displacement: ["m", "mm", "um", "nm"],
  velocity: ["m/s", "mm/s", "um/s"],
  voltage: ["V", "mV", "uV"],
  speed: ["rad/s", "rpm", "Hz", "deg/s"],
  tach_pulse: ["V", "1"],
  angle: ["rad", "mrad", "urad", "deg", "arcsec"],
  other: ["1", "pC", "A", "Pa"],
  time: ["s", "ms", "us"],
};

export type MappingField = "name" | "quantity" | "unit" | "axis" | "sensor";

export interface MappingRow {
  key: string;
  name: string;
  quantity: string; // "" = from the unit
  unit: string;
  axis: string; // "" = none
  sensor: string;
  skip: boolean;
  /** The server could not describe this channel on its own. */
  unresolved: boolean;
  nSamples: number | null;
}

/** The first values of each raw channel as the file stores them (null: not a finite number), by key. */
export type ValuePreview = Record<string, (number | null)[]>;

export interface MappingState {
  /** Every raw channel of the file, the time column too (quantity ``time``), in the file's order. */
  rows: MappingRow[];
  /** The rows mapped as time and kept (derived from ``rows``: the sample rate comes from it). */
  timeKeys: string[];
  preview: ValuePreview;
}

export const isTimeRow = (r: MappingRow): boolean => r.quantity === "time";

function withTimeKeys(state: Omit<MappingState, "timeKeys"> & { timeKeys?: string[] }): MappingState {
  return { ...state, timeKeys: state.rows.filter((r) => isTimeRow(r) && !r.skip).map((r) => r.key) };
}

export const EMPTY_MAPPING: MappingState = { rows: [], timeKeys: [], preview: {} };

export function initialMapping(raw: RawChannel[], unresolved: string[] = [], preview: ValuePreview = {}): MappingState {
  const open = new Set(unresolved);
  return withTimeKeys({
    rows: raw.map((c) => ({
      key: c.key,
      name: c.name ?? c.key,
      quantity: c.is_time ? "time" : (c.quantity ?? ""),
      unit: c.unit ?? (c.is_time ? "s" : ""),
      axis: !c.is_time && c.axis && (AXES as readonly string[]).includes(c.axis) ? c.axis : "",
      sensor: c.is_time ? "" : (c.sensor ?? ""),
      skip: false,
      unresolved: open.has(c.key),
      nSamples: c.n_samples,
    })),
    preview,
  });
}

/** One-click descriptions of the data columns in their order (the time column and skipped ones aside). */
export const PRESETS = {
  /** Six columns: the forces and moments of a six-axis dynamometer. */
  forces6: [
    { name: "Fx", quantity: "force", unit: "N", axis: "x" },
    { name: "Fy", quantity: "force", unit: "N", axis: "y" },
    { name: "Fz", quantity: "force", unit: "N", axis: "z" },
    { name: "Mx", quantity: "torque", unit: "N m", axis: "rx" },
    { name: "My", quantity: "torque", unit: "N m", axis: "ry" },
    { name: "Mz", quantity: "torque", unit: "N m", axis: "rz" },
  ],
  /** Three columns: a triaxial accelerometer. */
  accel3: [
    { name: "ax", quantity: "acceleration", unit: "m/s^2", axis: "x" },
    { name: "ay", quantity: "acceleration", unit: "m/s^2", axis: "y" },
    { name: "az", quantity: "acceleration", unit: "m/s^2", axis: "z" },
  ],
} as const;
export type PresetName = keyof typeof PRESETS;

/** The rows a preset describes: the kept data columns (not time), in the file's order. */
export function presetTargets(state: MappingState): MappingRow[] {
  return state.rows.filter((r) => !r.skip && !isTimeRow(r));
}

export type MappingAction =
  | { type: "set"; key: string; field: MappingField; value: string }
  | { type: "skip"; key: string; skip: boolean }
  | { type: "preset"; preset: PresetName }
  | { type: "reset"; state: MappingState };

export function mappingReducer(state: MappingState, action: MappingAction): MappingState {
  switch (action.type) {
    case "reset":
      return withTimeKeys(action.state);
    case "set":
      return withTimeKeys({
        ...state,
        rows: state.rows.map((r) => {
          if (r.key !== action.key) return r;
          const next = { ...r, [action.field]: action.value };
          // a column becoming time: seconds unless a time unit is given; no axis or sensor
          if (action.field === "quantity" && action.value === "time") {
            return { ...next, unit: UNIT_SUGGESTIONS.time.includes(r.unit.trim()) ? r.unit : "s", axis: "", sensor: "" };
          }
          return next;
        }),
      });
    case "skip":
      return withTimeKeys({ ...state, rows: state.rows.map((r) => (r.key === action.key ? { ...r, skip: action.skip } : r)) });
    case "preset": {
      const spec = PRESETS[action.preset];
      const targets = presetTargets(state).slice(0, spec.length).map((r) => r.key);
      return withTimeKeys({
        ...state,
        rows: state.rows.map((r) => {
          const i = targets.indexOf(r.key);
          return i < 0 ? r : { ...r, ...spec[i] };
        }),
      });
    }
  }
}

/** Message keys of the client-side checks, by row key and field (empty: nothing to say). */
export type MappingIssues = Record<string, Partial<Record<MappingField | "row", MappingIssue>>>;
export type MappingIssue =
  | "mapping.needUnit"
  | "mapping.needName"
  | "mapping.duplicateName"
  | "mapping.nothingKept"
  | "mapping.oneTime"
  | "mapping.timeUnit";

export function validateMapping(state: MappingState): MappingIssues {
  const issues: MappingIssues = {};
  const put = (key: string, field: MappingField | "row", issue: MappingIssue) => {
    issues[key] = { ...(issues[key] ?? {}), [field]: issue };
  };
  const times = state.rows.filter((r) => !r.skip && isTimeRow(r));
  times.slice(1).forEach((r) => put(r.key, "quantity", "mapping.oneTime"));
  for (const r of times) if (!UNIT_SUGGESTIONS.time.includes(r.unit.trim()) && !["µs", "sec"].includes(r.unit.trim())) put(r.key, "unit", "mapping.timeUnit");
  const kept = state.rows.filter((r) => !r.skip && !isTimeRow(r));
  if (kept.length === 0 && state.rows.length > 0) put((state.rows.find((r) => !isTimeRow(r)) ?? state.rows[0]).key, "row", "mapping.nothingKept");
  const seen = new Map<string, string>();
  for (const r of kept) {
    const name = r.name.trim();
    if (!name) put(r.key, "name", "mapping.needName");
    if (!r.unit.trim()) put(r.key, "unit", "mapping.needUnit");
    const folded = name.toLowerCase();
    if (name && seen.has(folded)) put(r.key, "name", "mapping.duplicateName");
    else if (name) seen.set(folded, r.key);
  }
  return issues;
}

export function hasIssues(issues: MappingIssues): boolean {
  return Object.values(issues).some((f) => Object.keys(f).length > 0);
}

const orNull = (s: string) => (s.trim() === "" ? null : s.trim());

/** The ``mapping`` body: every raw channel in order, skipped ones with ``skip: true``, the time column as
 * ``quantity: "time"`` with its unit. */
export function mappingBody(state: MappingState): ChannelMappingIn[] {
  return state.rows.map((r) =>
    r.skip
      ? { key: r.key, skip: true }
      : isTimeRow(r)
        ? { key: r.key, quantity: "time", unit: orNull(r.unit) ?? "s", skip: false }
        : {
          key: r.key,
          name: orNull(r.name),
          quantity: orNull(r.quantity),
          unit: orNull(r.unit),
          axis: (orNull(r.axis) as AxisValue | null) ?? null,
          sensor: orNull(r.sensor),
          skip: false,
        },
  );
}

const FIELD_OF_CODE: Record<string, MappingField | "row"> = {
  unit_mismatch: "unit",
  unknown_unit: "unit",
  duplicate_channel: "name",
  bad_channel_name: "name",
  needs_mapping: "unit",
  bad_mapping: "row",
  empty_channel: "row",
  unequal_lengths: "row",
  nan_values: "row",
  inf_values: "row",
  missing_values: "row",
  bad_number: "row",
};

export interface PlacedProblem {
  /** The row the server's answer is about (by raw key or by the name the mapping gave it), if any. */
  rowKey: string | null;
  field: MappingField | "row" | null;
}

/** Where on the mapping form the server's problem belongs. Two channels of one name
 * (``duplicate_channel``): the last of them, the one to rename. */
export function placeProblem(state: MappingState, problem: Problem): PlacedProblem {
  const channel = problem.channel ?? null;
  if (!channel) return { rowKey: null, field: null };
  const kept = state.rows.filter((r) => !r.skip);
  const pick = (rows: MappingRow[]) => (problem.code === "duplicate_channel" ? rows[rows.length - 1] : rows[0]);
  const row =
    state.rows.find((r) => r.key === channel) ??
    pick(kept.filter((r) => r.name.trim() === channel)) ??
    pick(kept.filter((r) => r.name.trim().toLowerCase() === channel.toLowerCase()));
  if (!row) return { rowKey: null, field: null };
  // "give it a unit": said of the values sent last; once the row has a unit it no longer applies
  if (problem.code === "needs_mapping" && row.unit.trim()) return { rowKey: null, field: null };
  return { rowKey: row.key, field: FIELD_OF_CODE[problem.code ?? ""] ?? "row" };
}

/** Codes with a sentence of their own (``reason.<code>``, ``fieldReason.<code>``). */
export const REASON_CODES = [
  "needs_mapping",
  "bad_mapping",
  "unit_mismatch",
  "unknown_unit",
  "duplicate_channel",
  "bad_channel_name",
  "no_channels",
  "missing_sample_rate",
  "contradictory_sample_rate",
  "unequal_lengths",
  "empty_channel",
] as const;
export type ReasonCode = (typeof REASON_CODES)[number];

export function reasonKey(code: string | null | undefined): `reason.${ReasonCode}` | "reason.other" {
  return code && (REASON_CODES as readonly string[]).includes(code) ? (`reason.${code}` as `reason.${ReasonCode}`) : "reason.other";
}

const FIELD_REASONS = new Set(["unit_mismatch", "unknown_unit", "duplicate_channel", "bad_channel_name", "needs_mapping"]);

export type FieldReasonKey =
  | "fieldReason.unit_mismatch"
  | "fieldReason.unknown_unit"
  | "fieldReason.duplicate_channel"
  | "fieldReason.bad_channel_name"
  | "fieldReason.needs_mapping"
  | "fieldReason.row";

/** The short sentence shown at the field the server's problem is placed on. */
export function fieldReasonKey(code: string | null | undefined): FieldReasonKey {
  return code && FIELD_REASONS.has(code) ? (`fieldReason.${code}` as FieldReasonKey) : "fieldReason.row";
}

export const SAMPLE_RATE_CODES = new Set(["missing_sample_rate", "contradictory_sample_rate"]);

// --- a 422 of the request body (errors[].loc) on the form's fields ------------------------------------

export type InvalidKey =
  | "mapping.invalid.name"
  | "mapping.invalid.quantity"
  | "mapping.invalid.unit"
  | "mapping.invalid.axis"
  | "mapping.invalid.sensor"
  | "mapping.invalid.row"
  | "mapping.invalid.other"
  | "upload.fsInvalid";

export interface FormErrors {
  /** By row key and field: the sentence to show there (never the API's path). */
  rows: Record<string, Partial<Record<MappingField | "row", InvalidKey>>>;
  fs: InvalidKey | null;
  /** Errors that belong to no field (shown above the form, in plain words). */
  other: InvalidKey[];
}

const FIELDS: readonly string[] = ["name", "quantity", "unit", "axis", "sensor"];

/**
 * The request's validation errors placed on the form: ``["body","mapping",i,field]`` is the row the
 * ``i``-th entry of :func:`mappingBody` came from (every row is sent, in order), ``["body","fs_hz"]`` the
 * sample rate field.
 */
export function placeValidationErrors(state: MappingState, problem: Problem | null | undefined): FormErrors {
  const out: FormErrors = { rows: {}, fs: null, other: [] };
  for (const e of problem?.errors ?? []) {
    const loc = [...e.loc];
    if (loc[0] === "body" || loc[0] === "query") loc.shift();
    if (loc[0] === "fs_hz") {
      out.fs = "upload.fsInvalid";
      continue;
    }
    if (loc[0] === "mapping" && typeof loc[1] === "number" && state.rows[loc[1]]) {
      const row = state.rows[loc[1]];
      const f = String(loc[2] ?? "");
      const field = (FIELDS.includes(f) ? f : "row") as MappingField | "row";
      const key = (field === "row" ? "mapping.invalid.row" : `mapping.invalid.${field}`) as InvalidKey;
      out.rows[row.key] = { ...(out.rows[row.key] ?? {}), [field]: key };
      continue;
    }
    if (!out.other.includes("mapping.invalid.other")) out.other.push("mapping.invalid.other");
  }
  return out;
}
