/**
 * The "Build a model" form ↔ the server's ``BuildRequest`` (backend/dmhub/disturbance_models/schemas.py:
 * a union on ``source``: lines / spectrum / statistics / waterfall). Only what the person set is sent —
 * the server's defaults stay the server's (tolerance 0.5 Hz, every channel, axis = channel name, the
 * runs' speed range as conditions); a variation is sent only when several analyses are combined.
 */
import { parseNumber } from "../../format/units";

export const BUILD_SOURCES = ["lines", "spectrum", "statistics", "waterfall"] as const;
export type BuildSource = (typeof BUILD_SOURCES)[number];

export const REQUIREMENT_ITEMS = ["disturbance_vibration", "ripple", "torque_variation", "imbalance", "loss_torque", "other"] as const;

export const VARIATION_METHODS = ["worst-case", "margin", "mean+k-sigma", "rms"] as const;
export type VariationMethod = (typeof VARIATION_METHODS)[number];

export interface BuildForm {
  source: BuildSource;
  analysisIds: string[];
  modelId: string; // "" = a new model
  name: string;
  item: string;
  description: string;
  channels: string[] | null; // null = every channel
  axisNames: Record<string, string>;
  fMin: string;
  fMax: string;
  toleranceHz: string;
  quantity: "psd" | "narrowband_rms";
  variation: VariationMethod;
  kSigma: string;
  factor: string;
  percent: string;
  notes: string;
}

function num(text: string): number | undefined {
  const v = parseNumber(text);
  return typeof v === "number" ? v : undefined;
}

/** The body of ``POST …/models/{m}/build-version``. */
export function buildRequest(form: BuildForm, allChannels: readonly string[]): Record<string, unknown> {
  const body: Record<string, unknown> = { source: form.source, analysis_ids: [...form.analysisIds] };
  const channels = form.channels ?? [...allChannels];
  if (form.channels !== null && form.channels.length > 0) body.channels = [...form.channels];
  const axisNames: Record<string, string> = {};
  for (const c of channels) {
    const a = (form.axisNames[c] ?? "").trim();
    if (a && a !== c) axisNames[c] = a;
  }
  if (Object.keys(axisNames).length > 0) body.axis_names = axisNames;
  if (form.notes.trim()) body.notes = form.notes;
  if (form.source === "lines" || form.source === "spectrum") {
    const fMin = num(form.fMin);
    const fMax = num(form.fMax);
    if (fMin !== undefined) body.f_min_hz = fMin;
    if (fMax !== undefined) body.f_max_hz = fMax;
    if (form.source === "lines") {
      const tol = num(form.toleranceHz);
      if (tol !== undefined && tol !== 0.5) body.tolerance_hz = tol;
    } else if (form.quantity !== "psd") body.quantity = form.quantity;
    if (form.analysisIds.length > 1) {
      const v: Record<string, unknown> = { method: form.variation };
      if (form.variation === "mean+k-sigma") v.k_sigma = num(form.kSigma) ?? 3;
      if (form.variation === "margin") {
        const factor = num(form.factor);
        const percent = num(form.percent);
        if (factor !== undefined) v.factor = factor;
        if (percent !== undefined) v.percent = percent;
      }
      body.variation = v;
    }
  }
  return body;
}
