/**
 * The "check compliance" form ↔ the ``compliance`` job's params (backend/dmhub/compliance/schemas.py
 * ``ComplianceParams``): a requirement set, one subject — a measured analysis (spectrum or line table) or a
 * model version (at a speed, for speed-dependent models) — and the options. Defaults are not sent (the
 * server's are the defaults); problems are keyed by the params field as the server's 422 names it
 * (``["body", "params", "analysis_id"]`` → ``analysis_id``).
 */
import { parseNumber } from "../../format/units";
import type { Problem } from "../../api/problem";

export type SubjectKind = "analysis" | "model_version";
export type MeasuredQuantity = "auto" | "psd" | "narrowband_rms" | "amplitude" | "line_rms";
export const MEASURED_QUANTITIES: MeasuredQuantity[] = ["auto", "psd", "narrowband_rms", "amplitude", "line_rms"];

export interface ComplianceForm {
  requirementSetId: string;
  /** Envelope lines to judge against; empty = all of the set. */
  lines: string[];
  subject: SubjectKind;
  analysisId: string;
  modelVersionId: string;
  speedRpm: string;
  measuredQuantity: MeasuredQuantity;
  convert: boolean;
  useBackground: boolean;
}

export function initialComplianceForm(q: { analysis?: string | null; version?: string | null; requirementSet?: string | null }): ComplianceForm {
  return {
    requirementSetId: q.requirementSet ?? "",
    lines: [],
    subject: q.version && !q.analysis ? "model_version" : "analysis",
    analysisId: q.analysis ?? "",
    modelVersionId: q.version ?? "",
    speedRpm: "",
    measuredQuantity: "auto",
    convert: false,
    useBackground: true,
  };
}

export type StartProblem = "required" | "notNumber";

export function complianceParams(form: ComplianceForm): { params: Record<string, unknown>; problems: Record<string, StartProblem> } {
  const problems: Record<string, StartProblem> = {};
  const params: Record<string, unknown> = {};
  if (!form.requirementSetId) problems.requirement_set_id = "required";
  else params.requirement_set_id = form.requirementSetId;
  if (form.lines.length > 0) params.lines = form.lines;
  if (form.subject === "analysis") {
    if (!form.analysisId) problems.analysis_id = "required";
    else params.analysis_id = form.analysisId;
    if (form.measuredQuantity !== "auto") params.measured_quantity = form.measuredQuantity;
    if (!form.useBackground) params.use_background = false;
  } else {
    if (!form.modelVersionId) problems.model_version_id = "required";
    else params.model_version_id = form.modelVersionId;
  }
  const speed = parseNumber(form.speedRpm);
  if (speed === undefined) problems.speed_rpm = "notNumber";
  else if (speed !== null) params.speed_rpm = speed;
  if (form.convert) params.convert = true;
  return { params, problems };
}

/**
 * The server's 422 for the job's params by field: ``params.analysis_id`` → ``analysis_id``; a problem of
 * the params as a whole (one subject, not two) under ``_``.
 */
export function startProblems(p: Problem | null | undefined): Record<string, string> {
  const out: Record<string, string> = {};
  for (const e of p?.errors ?? []) {
    const loc = [...e.loc];
    if (loc[0] === "body") loc.shift();
    if (loc[0] === "params") loc.shift();
    const key = loc.length ? loc.join(".") : "_";
    const msg = e.msg.replace(/^Value error, /, "");
    out[key] = out[key] ? `${out[key]}; ${msg}` : msg;
  }
  if (Object.keys(out).length === 0 && p && p.status === 422 && p.detail) out._ = p.detail;
  return out;
}

/** What the job's result names: the compliance result to open. */
export function complianceIdOf(result: Record<string, unknown> | null | undefined): string | null {
  const id = result?.compliance_id;
  return typeof id === "string" ? id : null;
}
