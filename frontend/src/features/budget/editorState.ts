/**
 * The configuration editor's forms (installations, scenarios, evaluation points) as plain state: a
 * reducer, client-side checks that mirror the server's (docs/budget.md "Spacecraft configuration"), and
 * the request bodies. Errors are keyed like ``fieldErrors`` of a 422 (``position_m.0``,
 * ``entries.0.speed_step_rpm``, ``outputs.0.requirements.0.window_s``), so the server's messages land on
 * the same fields as the client's.
 */
import { parseNumber } from "../../format/units";

export const IDENT = /^[A-Za-z0-9_-]+$/;
export const METRICS = ["rms", "windowed_mean", "jitter", "stability", "windowed_stability"] as const;
export type Metric = (typeof METRICS)[number];
export const QUANTITY_UNITS = { los_angle: "rad", acceleration: "m/s^2" } as const;
export type Quantity = keyof typeof QUANTITY_UNITS;
export const ORDERS = ["ZYX", "XYZ", "ZXY", "YXZ", "XZY", "YZX"] as const;

export type Errors = Record<string, string>;
/** Message keys of the client-side checks (budget.err.*), filled in by the page. */
export type ErrorCode = "required" | "ident" | "number" | "positive" | "range" | "order" | "unique" | "duty" | "window" | "lowHigh";

// --- installation ---------------------------------------------------------------------------------------

export interface InstallationForm {
  label: string;
  group: string;
  model_id: string;
  model_version_id: string; // "" = the approved version when the analysis runs
  position: [string, string, string];
  roll: string;
  pitch: string;
  yaw: string;
  order: (typeof ORDERS)[number];
  description: string;
}

export const NEW_INSTALLATION: InstallationForm = {
  label: "",
  group: "",
  model_id: "",
  model_version_id: "",
  position: ["0", "0", "0"],
  roll: "0",
  pitch: "0",
  yaw: "0",
  order: "ZYX",
  description: "",
};

export type InstallationAction =
  | { type: "set"; field: Exclude<keyof InstallationForm, "position">; value: string }
  | { type: "position"; index: 0 | 1 | 2; value: string }
  | { type: "load"; form: InstallationForm };

export function installationReducer(state: InstallationForm, action: InstallationAction): InstallationForm {
  switch (action.type) {
    case "set":
      // a different model cannot keep the other model's version
      if (action.field === "model_id" && action.value !== state.model_id) return { ...state, model_id: action.value, model_version_id: "" };
      return { ...state, [action.field]: action.value };
    case "position": {
      const position = [...state.position] as [string, string, string];
      position[action.index] = action.value;
      return { ...state, position };
    }
    case "load":
      return action.form;
  }
}

function num(errors: Record<string, ErrorCode>, key: string, text: string, check?: (v: number) => ErrorCode | null): number | null {
  const v = parseNumber(text);
  if (v === null) {
    errors[key] = "required";
    return null;
  }
  if (v === undefined || !Number.isFinite(v)) {
    errors[key] = "number";
    return null;
  }
  const bad = check?.(v) ?? null;
  if (bad) {
    errors[key] = bad;
    return null;
  }
  return v;
}

export function checkInstallation(f: InstallationForm): Record<string, ErrorCode> {
  const e: Record<string, ErrorCode> = {};
  if (!f.label) e.label = "required";
  else if (!IDENT.test(f.label)) e.label = "ident";
  if (!f.model_id) e.model_id = "required";
  f.position.forEach((p, i) => num(e, `position_m.${i}`, p, (v) => (Math.abs(v) > 1e3 ? "range" : null)));
  for (const k of ["roll", "pitch", "yaw"] as const) num(e, `euler_deg.${k}_deg`, f[k], (v) => (Math.abs(v) > 360 ? "range" : null));
  return e;
}

export function installationBody(f: InstallationForm) {
  return {
    label: f.label,
    group: f.group,
    model_id: f.model_id,
    model_version_id: f.model_version_id || null,
    position_m: f.position.map((p) => Number(p)) as [number, number, number],
    euler_deg: { roll_deg: Number(f.roll), pitch_deg: Number(f.pitch), yaw_deg: Number(f.yaw), order: f.order },
    description: f.description,
  };
}

// --- scenario -------------------------------------------------------------------------------------------

export type SpeedMode = "none" | "constant" | "range";

export interface EntryForm {
  installation_id: string;
  on: boolean;
  mode: SpeedMode;
  speed: string;
  low: string;
  high: string;
  step: string;
  duty: string;
}

export interface ScenarioForm {
  name: string;
  description: string;
  entries: EntryForm[];
}

export function newEntry(installation_id: string): EntryForm {
  return { installation_id, on: true, mode: "none", speed: "", low: "", high: "", step: "", duty: "1" };
}

export type ScenarioAction =
  | { type: "name" | "description"; value: string }
  | { type: "entry"; index: number; patch: Partial<EntryForm> }
  | { type: "addEntry"; installation_id: string }
  | { type: "removeEntry"; index: number }
  | { type: "load"; form: ScenarioForm };

export function scenarioReducer(state: ScenarioForm, action: ScenarioAction): ScenarioForm {
  switch (action.type) {
    case "name":
    case "description":
      return { ...state, [action.type]: action.value };
    case "entry":
      return { ...state, entries: state.entries.map((e, i) => (i === action.index ? { ...e, ...action.patch } : e)) };
    case "addEntry":
      if (state.entries.some((e) => e.installation_id === action.installation_id)) return state;
      return { ...state, entries: [...state.entries, newEntry(action.installation_id)] };
    case "removeEntry":
      return { ...state, entries: state.entries.filter((_, i) => i !== action.index) };
    case "load":
      return action.form;
  }
}

const positive = (v: number): ErrorCode | null => (v <= 0 ? "positive" : null);
const speed = (v: number): ErrorCode | null => (v < 0 || v > 1e6 ? "range" : null);

export function checkScenario(f: ScenarioForm): Record<string, ErrorCode> {
  const e: Record<string, ErrorCode> = {};
  if (!f.name.trim()) e.name = "required";
  if (f.entries.length === 0) e.entries = "required";
  f.entries.forEach((x, i) => {
    const at = `entries.${i}`;
    if (x.mode === "constant") num(e, `${at}.speed_rpm`, x.speed, speed);
    if (x.mode === "range") {
      const lo = num(e, `${at}.speed_range_rpm`, x.low, speed);
      const hi = lo === null ? null : num(e, `${at}.speed_range_rpm`, x.high, speed);
      if (lo !== null && hi !== null && !(lo < hi)) e[`${at}.speed_range_rpm`] = "lowHigh";
      num(e, `${at}.speed_step_rpm`, x.step, positive);
    }
    num(e, `${at}.duty`, x.duty, (v) => (v < 0 || v > 1 ? "duty" : null));
  });
  return e;
}

export function scenarioBody(f: ScenarioForm) {
  return {
    name: f.name.trim(),
    description: f.description,
    entries: f.entries.map((x) => ({
      installation_id: x.installation_id,
      on: x.on,
      duty: Number(x.duty),
      ...(x.mode === "constant" ? { speed_rpm: Number(x.speed) } : {}),
      ...(x.mode === "range" ? { speed_range_rpm: [Number(x.low), Number(x.high)] as [number, number], speed_step_rpm: Number(x.step) } : {}),
    })),
  };
}

// --- evaluation point -----------------------------------------------------------------------------------

export interface RequirementForm {
  metric: Metric;
  window: string;
  averaging: string;
  limit: string;
}

export interface OutputForm {
  name: string;
  quantity: Quantity;
  requirements: RequirementForm[];
}

export interface PointForm {
  name: string;
  description: string;
  outputs: OutputForm[];
}

export const NEW_REQUIREMENT: RequirementForm = { metric: "jitter", window: "1", averaging: "", limit: "" };
export const NEW_OUTPUT: OutputForm = { name: "", quantity: "los_angle", requirements: [] };

export type PointAction =
  | { type: "name" | "description"; value: string }
  | { type: "output"; index: number; patch: Partial<Omit<OutputForm, "requirements">> }
  | { type: "addOutput" }
  | { type: "removeOutput"; index: number }
  | { type: "requirement"; output: number; index: number; patch: Partial<RequirementForm> }
  | { type: "addRequirement"; output: number }
  | { type: "removeRequirement"; output: number; index: number }
  | { type: "load"; form: PointForm };

function withOutput(state: PointForm, index: number, change: (o: OutputForm) => OutputForm): PointForm {
  return { ...state, outputs: state.outputs.map((o, i) => (i === index ? change(o) : o)) };
}

export function pointReducer(state: PointForm, action: PointAction): PointForm {
  switch (action.type) {
    case "name":
    case "description":
      return { ...state, [action.type]: action.value };
    case "output":
      return withOutput(state, action.index, (o) => ({ ...o, ...action.patch }));
    case "addOutput":
      return { ...state, outputs: [...state.outputs, { ...NEW_OUTPUT, requirements: [] }] };
    case "removeOutput":
      return { ...state, outputs: state.outputs.filter((_, i) => i !== action.index) };
    case "requirement":
      return withOutput(state, action.output, (o) => ({
        ...o,
        requirements: o.requirements.map((r, i) => {
          if (i !== action.index) return r;
          const next = { ...r, ...action.patch };
          // the fields a metric does not take are cleared when the metric changes
          if (action.patch.metric === "rms") return { ...next, window: "", averaging: "" };
          if (action.patch.metric && action.patch.metric !== "windowed_stability") return { ...next, averaging: "" };
          return next;
        }),
      }));
    case "addRequirement":
      return withOutput(state, action.output, (o) => ({ ...o, requirements: [...o.requirements, { ...NEW_REQUIREMENT }] }));
    case "removeRequirement":
      return withOutput(state, action.output, (o) => ({ ...o, requirements: o.requirements.filter((_, i) => i !== action.index) }));
    case "load":
      return action.form;
  }
}

export function checkPoint(f: PointForm): Record<string, ErrorCode> {
  const e: Record<string, ErrorCode> = {};
  if (!f.name) e.name = "required";
  else if (!IDENT.test(f.name)) e.name = "ident";
  if (f.outputs.length === 0) e.outputs = "required";
  const seen = new Set<string>();
  f.outputs.forEach((o, i) => {
    const at = `outputs.${i}`;
    if (!o.name) e[`${at}.name`] = "required";
    else if (!IDENT.test(o.name)) e[`${at}.name`] = "ident";
    else if (seen.has(o.name)) e[`${at}.name`] = "unique";
    seen.add(o.name);
    o.requirements.forEach((r, j) => {
      const rq = `${at}.requirements.${j}`;
      if (r.metric !== "rms") num(e, `${rq}.window_s`, r.window, positive);
      else if (r.window.trim()) e[`${rq}.window_s`] = "window";
      if (r.metric === "windowed_stability") num(e, `${rq}.averaging_window_s`, r.averaging, positive);
      num(e, `${rq}.limit`, r.limit, positive);
    });
  });
  return e;
}

export function pointBody(f: PointForm) {
  return {
    name: f.name,
    description: f.description,
    outputs: f.outputs.map((o) => ({
      name: o.name,
      quantity: o.quantity,
      unit: QUANTITY_UNITS[o.quantity],
      requirements: o.requirements.map((r) => ({
        metric: r.metric,
        window_s: r.metric === "rms" ? null : Number(r.window),
        averaging_window_s: r.metric === "windowed_stability" ? Number(r.averaging) : null,
        limit: Number(r.limit),
      })),
    })),
  };
}
