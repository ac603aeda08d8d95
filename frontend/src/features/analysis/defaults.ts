/**
 * The processing defaults come from the server, ``GET …/analysis-defaults`` (backend/dmhub/analyses/
 * defaults.py, by equipment kind and measurement method): the form says what the server will use before
 * the job runs. This module resolves them for one sampling rate and record length exactly as
 * ``resolve_spectral`` / ``resolve_preprocessing`` do, to show the segment grid and the refusals before
 * the run; the result's ``resolved`` parameters stay the truth. No server value is copied here.
 */
import { api } from "../../api/http";
import type { components, paths } from "../../client/schema";
import type { MessageKey } from "../../i18n/messages";

/** The defaults of one equipment kind and method, with the windows, averages and parameter fields. */
export type ProcessingDefaults = components["schemas"]["AnalysisDefaultsRead"];
export type WindowName = ProcessingDefaults["window"];
export type AverageName = ProcessingDefaults["averages"][number];

/** ``GET …/analysis-defaults``: the server's defaults for this equipment kind and campaign method. */
export function loadDefaults(
  projectId: string,
  equipmentKind: DefaultsQuery["equipment_kind"],
  method: string | null | undefined,
  signal?: AbortSignal,
): Promise<ProcessingDefaults> {
  // a campaign's method is one of the server's (it answers 422 naming ``method`` otherwise)
  const query: DefaultsQuery = { equipment_kind: equipmentKind, method: (method ?? null) as DefaultsQuery["method"] };
  return api("get", "/api/v1/projects/{project_id}/analysis-defaults", { path: { project_id: projectId }, query, signal });
}

type DefaultsQuery = NonNullable<paths["/api/v1/projects/{project_id}/analysis-defaults"]["get"]["parameters"]["query"]>;

/** The windows of table VI.1-1, in the server's order. */
export function windowsOf(defaults: ProcessingDefaults): WindowName[] {
  return Object.keys(defaults.windows) as WindowName[];
}

/** Parameter fields of a kind's model (``PARAMS_MODELS``): nothing else may be sent. */
export function paramFields(defaults: ProcessingDefaults, kind: string): string[] {
  return defaults.params[kind] ?? [];
}

/** The default of a kind's parameter field (``param_defaults``: the parameter model's own; null: the
 * processing default of the case applies; undefined: the field has none or the kind does not have it). */
export function paramDefault(defaults: ProcessingDefaults, kind: string, field: string): unknown {
  return defaults.param_defaults[kind]?.[field];
}

/** The bounds the server checks on a numeric field (``param_bounds``), scaled by ``scale`` (100: a form
 * field in % of a fraction). */
export function paramBounds(defaults: ProcessingDefaults, kind: string, field: string, scale = 1): { min?: number; above?: number; below?: number; max?: number } {
  const b = defaults.param_bounds[kind]?.[field];
  const s = (v: number | null | undefined) => (v === null || v === undefined ? undefined : v * scale);
  return { min: s(b?.ge), above: s(b?.gt), below: s(b?.lt), max: s(b?.le) };
}

/** The values a field may take (``param_choices``), in the server's order. */
export function paramChoices(defaults: ProcessingDefaults, kind: string, field: string): string[] {
  return defaults.param_choices[kind]?.[field] ?? [];
}

/** A problem with a parameter (an i18n key and its values), named by the API field it concerns. */
export interface Issue {
  field: string;
  key: MessageKey;
  params?: Record<string, string | number>;
}

export interface SpectralRequest {
  window?: string | null;
  resolution_hz?: number | null;
  segment_s?: number | null;
  segment_samples?: number | null;
  overlap?: number | null;
  nfft?: number | null;
  zero_pad_pow2?: boolean | null;
  average?: string | null;
}

export interface PreprocessingRequest {
  remove_mean?: boolean | null;
  detrend_order?: number | null;
  highpass_hz?: number | null;
  lowpass_hz?: number | null;
  filter_order?: number | null;
}

export interface ResolvedSpectral {
  window: string;
  segment_samples: number;
  segment_s: number;
  nfft: number;
  df_hz: number;
  overlap: number;
  average: string;
}

export interface ResolvedPreprocessing {
  remove_mean: boolean;
  detrend_order: number | null;
  highpass_hz: number | null;
  lowpass_hz: number | null;
  filter_order: number | null;
}

export interface Resolution<T> {
  value: T | null;
  /** Defaults adapted to the record (a note in the result too). */
  notes: Issue[];
  /** What the server will refuse with a 422 naming the field. */
  errors: Issue[];
}

export function nextPowerOfTwo(n: number): number {
  let p = 1;
  while (p < n) p *= 2;
  return p;
}

const given = (v: unknown): boolean => v !== null && v !== undefined;

/** ``resolve_preprocessing``: ``defaults = null`` means none unless asked for (statistics). */
export function resolvePreprocessing(
  params: PreprocessingRequest,
  defaults: ProcessingDefaults | null,
  fsHz: number,
): Resolution<ResolvedPreprocessing> {
  const nyquist = fsHz / 2;
  const notes: Issue[] = [];
  const errors: Issue[] = [];
  let removeMean = params.remove_mean ?? null;
  let detrend = params.detrend_order ?? null;
  const highpass = params.highpass_hz ?? null;
  let lowpass = params.lowpass_hz ?? null;
  for (const [name, value] of [
    ["highpass_hz", highpass],
    ["lowpass_hz", lowpass],
  ] as const) {
    if (value !== null && value >= nyquist) {
      errors.push({ field: name, key: "resolve.aboveNyquist", params: { value, nyquist, fs: fsHz } });
    }
  }
  if (highpass !== null && lowpass !== null && highpass >= lowpass) {
    errors.push({ field: "highpass_hz", key: "resolve.highAboveLow", params: { high: highpass, low: lowpass } });
  }
  let high = highpass;
  if (defaults) {
    if (removeMean === null) removeMean = defaults.remove_mean;
    if (detrend === null) detrend = defaults.detrend_order;
    if (lowpass === null && defaults.lowpass_hz !== null) {
      if (defaults.lowpass_hz < nyquist && (highpass === null || highpass < defaults.lowpass_hz)) {
        lowpass = defaults.lowpass_hz;
      } else {
        notes.push({ field: "lowpass_hz", key: "resolve.noteLowpassDropped", params: { value: defaults.lowpass_hz, nyquist } });
      }
    }
    if (high === null && defaults.highpass_hz !== null && defaults.highpass_hz < nyquist) high = defaults.highpass_hz;
  }
  return {
    value: errors.length
      ? null
      : { remove_mean: Boolean(removeMean), detrend_order: detrend, highpass_hz: high, lowpass_hz: lowpass, filter_order: params.filter_order ?? null },
    notes,
    errors,
  };
}

const SEGMENT_FIELDS = ["resolution_hz", "segment_s", "segment_samples"] as const;

/** ``resolve_spectral``: the explicit segment grid for a record of ``nSamples`` at ``fsHz``. */
export function resolveSpectral(
  params: SpectralRequest,
  defaults: ProcessingDefaults,
  fsHz: number,
  nSamples: number,
): Resolution<ResolvedSpectral> {
  const notes: Issue[] = [];
  const errors: Issue[] = [];
  const named = SEGMENT_FIELDS.filter((n) => given(params[n]));
  if (named.length > 1) {
    errors.push({ field: named[1], key: "resolve.oneSegment", params: { given: named.join(", ") } });
    return { value: null, notes, errors };
  }
  const window = params.window || defaults.window;
  const overlap = given(params.overlap) ? Number(params.overlap) : defaults.overlap;
  const recordS = nSamples / fsHz;
  let segment: number;
  if (named.length === 1) {
    const name = named[0];
    const value = Number(params[name]);
    if (name === "segment_samples") segment = Math.trunc(value);
    else {
      const seconds = name === "resolution_hz" ? 1 / value : value;
      segment = Math.floor(seconds * fsHz + 1e-9);
      if (segment < 2) {
        errors.push({ field: name, key: "resolve.segmentTooShort", params: { value, segment, fs: fsHz } });
        return { value: null, notes, errors };
      }
    }
    if (segment > nSamples) {
      errors.push({
        field: name,
        key: "resolve.segmentTooLong",
        params: { value, segment, seconds: segment / fsHz, n: nSamples, record: recordS },
      });
      return { value: null, notes, errors };
    }
  } else {
    const seconds = defaults.segment_s !== null ? defaults.segment_s : 1 / (defaults.resolution_hz || 1);
    segment = Math.floor(seconds * fsHz + 1e-9);
    if (segment > nSamples) {
      notes.push({ field: "segment", key: "resolve.noteWholeRecord", params: { seconds, record: recordS } });
      segment = nSamples;
    }
  }
  const nfft = params.nfft ?? null;
  let pad = params.zero_pad_pow2 ?? null;
  if (pad === null) pad = defaults.zero_pad_pow2 && named.length === 0 && nfft === null;
  let nfftValue: number;
  if (nfft !== null) {
    if (nfft < segment) {
      errors.push({ field: "nfft", key: "resolve.nfftShort", params: { nfft, segment } });
      return { value: null, notes, errors };
    }
    nfftValue = Math.trunc(nfft);
  } else nfftValue = pad ? nextPowerOfTwo(segment) : segment;
  return {
    value: {
      window,
      segment_samples: segment,
      segment_s: segment / fsHz,
      nfft: nfftValue,
      df_hz: fsHz / nfftValue,
      overlap,
      average: params.average || "mean",
    },
    notes,
    errors,
  };
}

/**
 * Segments of a Welch estimate over the record (``make_segment_grid``: overlap ``⌊r·n⌋`` samples, at most
 * ``n − 1``; step ``s = n − overlap``; ``K = ⌊(N − overlap)/s⌋``), for the accuracy shown beside the form.
 */
export function segmentCount(nSamples: number, segmentSamples: number, overlap: number): number {
  if (segmentSamples > nSamples || segmentSamples < 1) return 0;
  const nOverlap = Math.min(Math.floor(overlap * segmentSamples + 1e-9), segmentSamples - 1);
  return Math.floor((nSamples - nOverlap) / (segmentSamples - nOverlap));
}

/**
 * The symmetric window of table VI.1-1 (``windows.get_window``, ``N − 1`` in the denominators):
 * ``W(n) = a0 − a1 cos(2πn/(N−1)) + a2 cos(4πn/(N−1)) − …``.
 */
export function windowValues(name: string, n: number, coefficients: Record<string, number[]>): Float64Array {
  const a = coefficients[name] ?? [1];
  const w = new Float64Array(n);
  if (n === 1 || a.length === 1) return w.fill(1);
  for (let i = 0; i < n; i++) {
    let v = 0;
    for (let k = 0; k < a.length; k++) v += (k % 2 === 0 ? 1 : -1) * a[k] * Math.cos((2 * Math.PI * k * i) / (n - 1));
    w[i] = v;
  }
  return w;
}

/**
 * σ/m of a mean-averaged Welch PSD of Gaussian noise over ``K`` segments (``design.accuracy_from_segments``,
 * Welch 1967): ``(σ/m)² = (1/K)[1 + 2 Σ_j (1 − j/K) ρ(jS)²]``, ρ the window's overlap correlation.
 */
export function accuracyFromSegments(
  nSegments: number,
  segmentSamples: number,
  overlap: number,
  window: string,
  coefficients: Record<string, number[]>,
): number {
  const k = nSegments;
  if (k < 1) return NaN;
  if (overlap === 0 || k === 1) return 1 / Math.sqrt(k);
  const n = segmentSamples;
  const w = windowValues(window, n, coefficients);
  const step = n - Math.min(Math.floor(overlap * n + 1e-9), n - 1);
  let power = 0;
  for (let i = 0; i < n; i++) power += w[i] * w[i];
  let total = 1;
  for (let j = 1; j < k; j++) {
    const shift = j * step;
    if (shift >= n) break;
    let dot = 0;
    for (let i = 0; i < n - shift; i++) dot += w[i] * w[i + shift];
    const rho = dot / power;
    total += 2 * (1 - j / k) * rho * rho;
  }
  return Math.sqrt(total / k);
}
