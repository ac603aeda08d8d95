/**
 * The Campbell form ↔ ``POST …/dynamics/campbell`` (backend/dmhub/dynamics/schemas.py ``CampbellRequest``:
 * the App. V wheel structure, the speed range, the harmonic rays h), pre-filled from the wheel's own
 * properties (I_zz, I_rr, its speed range) and kept in the page's query so a diagram can be linked to and
 * survives a reload; the crossings as CSV with units in the header.
 */
import { parseNumber } from "../../format/units";

export type SpeedUnit = "rpm" | "rad/s" | "Hz";
export const SPEED_UNITS: SpeedUnit[] = ["rpm", "rad/s", "Hz"];

/** The structure's fields: API name, unit and whether it may be left empty (then the server's 0). */
export const STRUCTURE_FIELDS = [
  { name: "rotor_mass_kg", unit: "kg", optional: false },
  { name: "radial_stiffness_n_m", unit: "N/m", optional: false },
  { name: "radial_damping_n_s_m", unit: "N s/m", optional: true },
  { name: "i_rr_kg_m2", unit: "kg m^2", optional: false },
  { name: "i_zz_kg_m2", unit: "kg m^2", optional: false },
  { name: "rocking_stiffness_n_m_rad", unit: "N m/rad", optional: false },
  { name: "rocking_damping_n_m_s_rad", unit: "N m s/rad", optional: true },
] as const;
export type StructureField = (typeof STRUCTURE_FIELDS)[number]["name"];

export interface CampbellForm {
  structure: Record<StructureField, string>;
  speedMinRpm: string;
  speedMaxRpm: string;
  nSpeeds: string;
  harmonics: string;
  speedUnit: SpeedUnit;
}

const QUERY: Record<string, string> = {
  speedMinRpm: "speed_min_rpm",
  speedMaxRpm: "speed_max_rpm",
  nSpeeds: "n_speeds",
  harmonics: "harmonics",
  speedUnit: "speed_unit",
};

function text(v: number | null | undefined): string {
  return typeof v === "number" && Number.isFinite(v) ? String(v) : "";
}

/** The wheel's properties as far as they go (inertias, speed range); the query's values over them. */
export function initialCampbellForm(
  wheel: { rotor_izz_kgm2?: number | null; rotor_irr_kgm2?: number | null; speed_min_rpm?: number; speed_max_rpm?: number } | null,
  query: URLSearchParams,
): CampbellForm {
  const top = wheel && typeof wheel.speed_max_rpm === "number" ? Math.max(Math.abs(wheel.speed_max_rpm), Math.abs(wheel.speed_min_rpm ?? 0)) : null;
  const structure = Object.fromEntries(STRUCTURE_FIELDS.map((f) => [f.name, ""])) as Record<StructureField, string>;
  structure.i_zz_kg_m2 = text(wheel?.rotor_izz_kgm2);
  structure.i_rr_kg_m2 = text(wheel?.rotor_irr_kgm2);
  for (const f of STRUCTURE_FIELDS) {
    const q = query.get(f.name);
    if (q !== null) structure[f.name] = q;
  }
  const unit = query.get("speed_unit");
  return {
    structure,
    speedMinRpm: query.get(QUERY.speedMinRpm) ?? "0",
    speedMaxRpm: query.get(QUERY.speedMaxRpm) ?? text(top),
    nSpeeds: query.get(QUERY.nSpeeds) ?? "201",
    harmonics: query.get(QUERY.harmonics) ?? "1, 2, 3, 4",
    speedUnit: (SPEED_UNITS as string[]).includes(unit ?? "") ? (unit as SpeedUnit) : "rpm",
  };
}

/** The form as query parameters (empty fields left out). */
export function campbellQuery(form: CampbellForm): Record<string, string | null> {
  const out: Record<string, string | null> = {};
  for (const f of STRUCTURE_FIELDS) out[f.name] = form.structure[f.name].trim() || null;
  out.speed_min_rpm = form.speedMinRpm.trim() || null;
  out.speed_max_rpm = form.speedMaxRpm.trim() || null;
  out.n_speeds = form.nSpeeds.trim() || null;
  out.harmonics = form.harmonics.trim() || null;
  out.speed_unit = form.speedUnit === "rpm" ? null : form.speedUnit;
  return out;
}

export type CampbellProblem = "required" | "notNumber" | "notInteger" | "notList";

export interface CampbellBody {
  structure: Record<string, number>;
  speed_min_rpm?: number;
  speed_max_rpm: number;
  n_speeds?: number;
  harmonics?: number[];
  speed_unit?: SpeedUnit;
  figure: true;
}

/** The request body, or the problems keyed as the server's 422 (``structure.i_zz_kg_m2``, ``harmonics``). */
export function campbellBody(form: CampbellForm): { body: CampbellBody | null; problems: Record<string, CampbellProblem> } {
  const problems: Record<string, CampbellProblem> = {};
  const structure: Record<string, number> = {};
  for (const f of STRUCTURE_FIELDS) {
    const v = parseNumber(form.structure[f.name]);
    if (v === undefined) problems[`structure.${f.name}`] = "notNumber";
    else if (v === null) {
      if (!f.optional) problems[`structure.${f.name}`] = "required";
    } else structure[f.name] = v;
  }
  const body: CampbellBody = { structure, speed_max_rpm: NaN, figure: true };
  const lo = parseNumber(form.speedMinRpm);
  if (lo === undefined) problems.speed_min_rpm = "notNumber";
  else if (lo !== null && lo !== 0) body.speed_min_rpm = lo;
  const hi = parseNumber(form.speedMaxRpm);
  if (hi === undefined) problems.speed_max_rpm = "notNumber";
  else if (hi === null) problems.speed_max_rpm = "required";
  else body.speed_max_rpm = hi;
  const n = parseNumber(form.nSpeeds);
  if (n === undefined) problems.n_speeds = "notNumber";
  else if (n !== null && !Number.isInteger(n)) problems.n_speeds = "notInteger";
  else if (n !== null && n !== 201) body.n_speeds = n;
  const parts = form.harmonics.split(/[,;\s]+/).filter((p) => p.trim() !== "");
  const hs = parts.map((p) => parseNumber(p));
  if (hs.length === 0) problems.harmonics = "required";
  else if (hs.some((h) => h === null || h === undefined)) problems.harmonics = "notList";
  else body.harmonics = hs as number[];
  if (form.speedUnit !== "rpm") body.speed_unit = form.speedUnit;
  return Object.keys(problems).length ? { body: null, problems } : { body, problems };
}

export interface Crossing {
  h: number;
  branch: string;
  speed_rpm: number;
  speed_rad_s: number;
  speed_numerical_rpm: number | null;
  freq_hz: number;
  in_range: boolean;
}

function csvCell(v: unknown): string {
  if (v === null || v === undefined) return "";
  const s = String(v);
  return /[",\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** The crossing speeds as CSV, one row per (ray, branch), units in the header. */
export function crossingsCsv(crossings: Crossing[]): string {
  const header = ["h", "branch", "speed_closed_form [rpm]", "speed_closed_form [rad/s]", "speed_numerical [rpm]", "frequency [Hz]", "in_range"];
  const rows = crossings.map((c) => [c.h, c.branch, c.speed_rpm, c.speed_rad_s, c.speed_numerical_rpm, c.freq_hz, c.in_range]);
  return [header, ...rows].map((r) => r.map(csvCell).join(",")).join("\n") + "\n";
}
