/**
 * The analysis form ↔ the job's ``params`` (backend/dmhub/analyses/schemas.py).
 *
 * The form is pre-filled with the device's defaults; a field left at its default is *not* sent (the
 * server applies the same default and records it in ``resolved``), a changed one is sent explicitly.
 * Units are the interface's: overlap and fractions in %, the shaft speed in rpm or rad/s (the API takes
 * rpm), frequencies in Hz, durations in s. Problems are keyed by the API field they concern
 * (``overlap``, ``snr_threshold_db``, ``run_ids.3``), the same keys the server's 422 names, so both are
 * shown at the same field.
 *
 * Server knowledge comes from ``GET …/analysis-defaults``: the case's processing defaults, and per kind the
 * parameter fields (``params``), their defaults (``param_defaults``), bounds (``param_bounds``) and choices
 * (``param_choices``). What this module still knows of the server, for feedback before the request (the
 * server's 422 stays the truth): which fields take whole numbers; that statistics remove nothing unless
 * asked; that a matrix jig correction needs mean averaging; that the Hampel filter needs a window; that
 * f_min < f_max; that extra orders are positive. The kinds the form offers (``RECORDING_KINDS``) and the
 * pre-selected jig mode are the form's own choices.
 */
import type { Problem } from "../../api/problem";
import type { components } from "../../client/schema";
import { fieldErrors } from "../../api/problem";
import { parseNumber } from "../../format/units";
import type { MessageKey } from "../../i18n/messages";
import { paramBounds, paramChoices, paramDefault, paramFields, type ProcessingDefaults } from "./defaults";

export type RecordingKind = "spectrum" | "statistics" | "spectrogram" | "lines";
export type FormKind = RecordingKind | "waterfall";
export const RECORDING_KINDS: RecordingKind[] = ["spectrum", "statistics", "spectrogram", "lines"];

export type SegmentBy = "resolution_hz" | "segment_s" | "segment_samples";
export type YesNo = "yes" | "no";
export type SpeedUnit = "rpm" | "rad/s";
/** How a stored jig correction Q(ω) is applied (``JigCorrectionMode``): Q S_FF Qᴴ, or |Q_ii|² per axis. */
export type JigCorrectionMode = NonNullable<components["schemas"]["SpectrumParams"]["jig_correction"]>;

/** The ways of applying a jig correction, in the server's order (``param_choices`` of the spectrum). */
export function jigCorrectionModes(d: ProcessingDefaults): JigCorrectionMode[] {
  return paramChoices(d, "spectrum", "jig_correction") as JigCorrectionMode[];
}

export const RPM_PER_RAD_S = 60 / (2 * Math.PI);

export function rpmToRadS(rpm: number): number {
  return rpm / RPM_PER_RAD_S;
}

export function radSToRpm(radS: number): number {
  return radS * RPM_PER_RAD_S;
}

/** A speed typed in ``unit`` as rpm (the API's unit). */
export function speedToRpm(value: number, unit: SpeedUnit): number {
  return unit === "rpm" ? value : radSToRpm(value);
}

/** An rpm value shown in ``unit``. */
export function rpmToUnit(rpm: number, unit: SpeedUnit): number {
  return unit === "rpm" ? rpm : rpmToRadS(rpm);
}

export interface AnalysisForm {
  kind: FormKind;
  recordingId: string;
  channels: string[];
  // spectral (App. VI.2)
  window: string;
  segmentBy: SegmentBy;
  segment: string;
  overlapPct: string;
  nfft: string;
  zeroPad: YesNo;
  average: string;
  // preprocessing (§8.2 [3])
  removeMean: YesNo;
  detrendOrder: string; // "" = none
  highpassHz: string;
  lowpassHz: string;
  filterOrder: string;
  // spectrum and lines: background runs (``BackgroundParams``)
  backgroundRunIds: string[];
  snrThresholdDb: string;
  // spectrum
  phase: boolean;
  referenceHz: string;
  jigCorrectionId: string; // "" = none
  jigCorrection: JigCorrectionMode;
  // lines
  prominenceDb: string;
  fMinHz: string;
  fMaxHz: string;
  speed: string;
  speedUnit: SpeedUnit;
  nHarmonics: string;
  toleranceHz: string;
  tolerancePct: string;
  refine: string;
  subtractFloor: boolean;
  sumDifference: boolean;
  // statistics (table 6.3.4-1)
  sigmaForm: string;
  timeRatePct: string;
  spikeMethod: string;
  spikeWindowS: string;
  spikeThresholdSigma: string;
  spikeScope: string;
  movingWindow: boolean;
  movingWindowS: string;
  movingStepS: string;
  // waterfall
  runIds: string[];
  orderHarmonics: string;
  extraOrders: string;
  bearingOrders: boolean;
}

/** What the form needs to know about the device and the run to fill in the defaults. */
export interface FormContext {
  defaults: ProcessingDefaults;
  /** The channels the server analyses when none are named (force/torque/motion channels). */
  defaultChannels: string[];
  /** The run's speed from its condition [rpm] (lines: the 1N reference). */
  runSpeedRpm: number | null;
  /** The run's own backgrounds (before / after), pre-selected for a spectrum and a line table. */
  linkedBackgroundIds: string[];
}

/**
 * The defaults of the fields that are not processing defaults: the kinds' parameter models' own
 * (``param_defaults`` of ``GET …/analysis-defaults``), so the form shows and leaves out exactly what the
 * server would use. A number the server does not state is null (the field is then always sent).
 */
export function fieldDefaults(d: ProcessingDefaults) {
  const num = (kind: string, field: string): number | null => {
    const v = paramDefault(d, kind, field);
    return typeof v === "number" ? v : null;
  };
  const text = (kind: string, field: string): string => {
    const v = paramDefault(d, kind, field);
    return typeof v === "string" ? v : "";
  };
  const flag = (kind: string, field: string): boolean => paramDefault(d, kind, field) === true;
  return {
    snrThresholdDb: num("spectrum", "snr_threshold_db"),
    prominenceDb: num("lines", "prominence_db"),
    nHarmonics: num("lines", "n_harmonics"),
    refine: text("lines", "refine"),
    sigmaForm: text("statistics", "sigma_form"),
    timeRateFraction: num("statistics", "time_rate_fraction"),
    spikeMethod: text("statistics", "spike_method"),
    spikeThresholdSigma: num("statistics", "spike_threshold_sigma"),
    spikeScope: text("statistics", "spike_scope"),
    movingWindowS: num("statistics", "moving_window_s"),
    waterfallHarmonics: num("waterfall", "n_harmonics"),
    average: text("spectrum", "average"),
    phase: flag("spectrum", "phase"),
    subtractFloor: flag("lines", "subtract_floor"),
    sumDifference: flag("lines", "sum_difference"),
    bearingOrders: flag("waterfall", "bearing_orders"),
  };
}

export type FieldDefaults = ReturnType<typeof fieldDefaults>;

/** A number as typed in a field (plain, no grouping), "" for none. */
export function numberText(v: number | null | undefined): string {
  if (v === null || v === undefined || !Number.isFinite(v)) return "";
  return String(Number(v.toPrecision(12)));
}

/** Statistics are computed with no preprocessing unless asked for (removing the mean would erase ①). */
function preprocessingDefaults(kind: FormKind, d: ProcessingDefaults) {
  return kind === "statistics"
    ? { remove_mean: false, detrend_order: null, lowpass_hz: null, highpass_hz: null }
    : { remove_mean: d.remove_mean, detrend_order: d.detrend_order, lowpass_hz: d.lowpass_hz, highpass_hz: d.highpass_hz };
}

function defaultSegment(d: ProcessingDefaults): { by: SegmentBy; text: string } {
  if (d.segment_s !== null) return { by: "segment_s", text: numberText(d.segment_s) };
  return { by: "resolution_hz", text: numberText(d.resolution_hz ?? 1) };
}

/** The form of ``kind`` filled with the defaults of the device. */
export function initialForm(kind: FormKind, ctx: FormContext, recordingId = ""): AnalysisForm {
  const d = ctx.defaults;
  const fd = fieldDefaults(d);
  const pre = preprocessingDefaults(kind, d);
  const seg = defaultSegment(d);
  return {
    kind,
    recordingId,
    channels: [...ctx.defaultChannels],
    window: d.window,
    segmentBy: seg.by,
    segment: seg.text,
    overlapPct: numberText(d.overlap * 100),
    nfft: "",
    zeroPad: d.zero_pad_pow2 ? "yes" : "no",
    average: fd.average,
    removeMean: pre.remove_mean ? "yes" : "no",
    detrendOrder: pre.detrend_order === null ? "" : String(pre.detrend_order),
    highpassHz: numberText(pre.highpass_hz),
    lowpassHz: numberText(pre.lowpass_hz),
    filterOrder: "",
    backgroundRunIds: [...ctx.linkedBackgroundIds],
    snrThresholdDb: numberText(fd.snrThresholdDb),
    phase: fd.phase,
    referenceHz: "",
    jigCorrectionId: "",
    jigCorrection: "matrix",
    prominenceDb: numberText(fd.prominenceDb),
    fMinHz: "",
    fMaxHz: "",
    speed: numberText(ctx.runSpeedRpm),
    speedUnit: "rpm",
    nHarmonics: numberText(fd.nHarmonics),
    toleranceHz: "",
    tolerancePct: "",
    refine: fd.refine,
    subtractFloor: fd.subtractFloor,
    sumDifference: fd.sumDifference,
    sigmaForm: fd.sigmaForm,
    timeRatePct: fd.timeRateFraction === null ? "" : numberText(fd.timeRateFraction * 100),
    spikeMethod: fd.spikeMethod,
    spikeWindowS: "",
    spikeThresholdSigma: numberText(fd.spikeThresholdSigma),
    spikeScope: fd.spikeScope,
    movingWindow: true,
    movingWindowS: numberText(fd.movingWindowS),
    movingStepS: "",
    runIds: [],
    orderHarmonics: numberText(fd.waterfallHarmonics),
    extraOrders: "",
    bearingOrders: fd.bearingOrders,
  };
}

export interface FieldProblem {
  key: MessageKey;
  params?: Record<string, string | number>;
}

export type FormProblems = Record<string, FieldProblem>;

export interface ParamsResult {
  params: Record<string, unknown>;
  errors: FormProblems;
}

const same = (a: number, b: number | null | undefined) =>
  b !== null && b !== undefined && Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b));

interface NumberRule {
  integer?: boolean;
  min?: number; // inclusive
  above?: number; // exclusive
  below?: number; // exclusive
  max?: number; // inclusive
}

/**
 * Parse a field: ``undefined`` when empty, the number when valid; a problem is recorded under ``field``
 * otherwise. ``required`` makes an empty field a problem.
 */
function readNumber(
  text: string,
  field: string,
  errors: FormProblems,
  rule: NumberRule = {},
  required = false,
): number | undefined {
  const v = parseNumber(text);
  if (v === null) {
    if (required) errors[field] = { key: "form.required" };
    return undefined;
  }
  if (v === undefined) {
    errors[field] = { key: "form.notNumber" };
    return undefined;
  }
  if (rule.integer && !Number.isInteger(v)) errors[field] = { key: "form.notInteger" };
  else if (rule.above !== undefined && !(v > rule.above)) errors[field] = { key: "form.above", params: { min: rule.above } };
  else if (rule.min !== undefined && !(v >= rule.min)) errors[field] = { key: "form.atLeast", params: { min: rule.min } };
  else if (rule.below !== undefined && !(v < rule.below)) errors[field] = { key: "form.below", params: { max: rule.below } };
  else if (rule.max !== undefined && !(v <= rule.max)) errors[field] = { key: "form.atMost", params: { max: rule.max } };
  else return v;
  return undefined;
}

function sameSet(a: string[], b: string[]): boolean {
  return a.length === b.length && a.every((x) => b.includes(x));
}

/** ``"1.5, 2 3"`` → [1.5, 2, 3]; undefined and a problem for anything that is not a positive number. */
function readList(text: string, field: string, errors: FormProblems): number[] | undefined {
  const parts = text.split(/[\s,;]+/).filter(Boolean);
  const out: number[] = [];
  for (const p of parts) {
    const v = parseNumber(p);
    if (typeof v !== "number" || !(v > 0)) {
      errors[field] = { key: "form.positiveList" };
      return undefined;
    }
    out.push(v);
  }
  return out;
}

/** The rule of a numeric form field: the server's bounds of ``field`` for the form's kind (scaled for a %
 * field), and whether the field takes whole numbers (the form's input). */
function bounds(form: AnalysisForm, d: ProcessingDefaults, field: string, extra: NumberRule = {}, scale = 1): NumberRule {
  const kind = form.kind;
  return { ...paramBounds(d, kind, field, scale), ...extra };
}

function spectralParams(form: AnalysisForm, d: ProcessingDefaults, errors: FormProblems, out: Record<string, unknown>) {
  if (form.window !== d.window) out.window = form.window;
  const rule: NumberRule =
    form.segmentBy === "segment_samples" ? bounds(form, d, "segment_samples", { integer: true }) : bounds(form, d, form.segmentBy);
  const seg = readNumber(form.segment, form.segmentBy, errors, rule);
  const defaultSeg = defaultSegment(d);
  let segmentGiven = false;
  if (seg !== undefined) {
    const isDefault = form.segmentBy === defaultSeg.by && same(seg, parseNumber(defaultSeg.text));
    if (!isDefault) {
      out[form.segmentBy] = seg;
      segmentGiven = true;
    }
  }
  const pct = readNumber(form.overlapPct, "overlap", errors, bounds(form, d, "overlap", {}, 100));
  if (pct !== undefined && !same(pct / 100, d.overlap)) out.overlap = pct / 100;
  const nfft = readNumber(form.nfft, "nfft", errors, bounds(form, d, "nfft", { integer: true }));
  if (nfft !== undefined) out.nfft = nfft;
  const padByDefault = d.zero_pad_pow2 && !segmentGiven && nfft === undefined;
  if ((form.zeroPad === "yes") !== padByDefault) out.zero_pad_pow2 = form.zeroPad === "yes";
  const average = fieldDefaults(d).average;
  if (form.average && form.average !== average) out.average = form.average;
}

function preprocessingParams(form: AnalysisForm, d: ProcessingDefaults, errors: FormProblems, out: Record<string, unknown>) {
  const pre = preprocessingDefaults(form.kind, d);
  if ((form.removeMean === "yes") !== pre.remove_mean) out.remove_mean = form.removeMean === "yes";
  const detrend = form.detrendOrder === "" ? null : Number(form.detrendOrder);
  if (detrend !== pre.detrend_order && detrend !== null) out.detrend_order = detrend;
  const high = readNumber(form.highpassHz, "highpass_hz", errors, bounds(form, d, "highpass_hz"));
  if (high !== undefined && !same(high, pre.highpass_hz)) out.highpass_hz = high;
  const low = readNumber(form.lowpassHz, "lowpass_hz", errors, bounds(form, d, "lowpass_hz"));
  if (low !== undefined && !same(low, pre.lowpass_hz)) out.lowpass_hz = low;
  const order = readNumber(form.filterOrder, "filter_order", errors, bounds(form, d, "filter_order", { integer: true }));
  if (order !== undefined) out.filter_order = order;
}

/** The job's params for the form, and the problems found (keyed by API field). */
export function toParams(form: AnalysisForm, ctx: FormContext): ParamsResult {
  const errors: FormProblems = {};
  const out: Record<string, unknown> = {};
  const d = ctx.defaults;
  const fd = fieldDefaults(d);
  const kind = form.kind;
  const rule = (field: string, extra: NumberRule = {}, scale = 1) => bounds(form, d, field, extra, scale);

  if (kind === "waterfall") {
    if (form.runIds.length === 0) errors.run_ids = { key: "analysis.needRuns" };
    else out.run_ids = [...form.runIds];
  } else if (!form.recordingId) errors.recording_id = { key: "form.required" };
  else out.recording_id = form.recordingId;

  if (form.channels.length === 0) errors.channels = { key: "analysis.needChannels" };
  else if (!sameSet(form.channels, ctx.defaultChannels)) out.channels = [...form.channels];

  if (kind !== "statistics") spectralParams(form, d, errors, out);
  preprocessingParams(form, d, errors, out);

  if ((kind === "spectrum" || kind === "lines") && form.backgroundRunIds.length > 0) {
    out.background_run_ids = [...form.backgroundRunIds];
    const snr = readNumber(form.snrThresholdDb, "snr_threshold_db", errors, rule("snr_threshold_db"), true);
    if (snr !== undefined) out.snr_threshold_db = snr;
  }
  if (kind === "spectrum") {
    if (form.phase !== fd.phase) out.phase = form.phase;
    const ref = readNumber(form.referenceHz, "reference_hz", errors, rule("reference_hz"));
    if (ref !== undefined) out.reference_hz = ref;
    // Without a correction neither field is sent: the stored params stay as they were before these existed.
    if (form.jigCorrectionId) {
      out.jig_correction_id = form.jigCorrectionId;
      out.jig_correction = form.jigCorrection;
      // The matrix form works on the cross-spectral matrix of mean-averaged segments (the server's check).
      if (form.jigCorrection === "matrix" && (form.average || fd.average) !== "mean") errors.average = { key: "analysis.jigNeedsMean" };
    }
  }
  if (kind === "lines") {
    const prom = readNumber(form.prominenceDb, "prominence_db", errors, rule("prominence_db"));
    if (prom !== undefined && !same(prom, fd.prominenceDb)) out.prominence_db = prom;
    const lo = readNumber(form.fMinHz, "f_min_hz", errors, rule("f_min_hz"));
    if (lo !== undefined) out.f_min_hz = lo;
    const hi = readNumber(form.fMaxHz, "f_max_hz", errors, rule("f_max_hz"));
    if (hi !== undefined) out.f_max_hz = hi;
    if (lo !== undefined && hi !== undefined && !(lo < hi)) errors.f_min_hz = { key: "analysis.minBelowMax" };
    const speed = readNumber(form.speed, "speed_rpm", errors);
    if (speed !== undefined) {
      const rpm = speedToRpm(speed, form.speedUnit);
      if (!same(rpm, ctx.runSpeedRpm)) out.speed_rpm = rpm;
    }
    const n = readNumber(form.nHarmonics, "n_harmonics", errors, rule("n_harmonics", { integer: true }));
    if (n !== undefined && n !== fd.nHarmonics) out.n_harmonics = n;
    const tolHz = readNumber(form.toleranceHz, "tolerance_hz", errors, rule("tolerance_hz"));
    if (tolHz !== undefined) out.tolerance_hz = tolHz;
    const tolPct = readNumber(form.tolerancePct, "tolerance_rel", errors, rule("tolerance_rel", {}, 100));
    if (tolPct !== undefined) out.tolerance_rel = tolPct / 100;
    if (form.refine !== fd.refine) out.refine = form.refine;
    if (form.subtractFloor !== fd.subtractFloor) out.subtract_floor = form.subtractFloor;
    if (form.sumDifference !== fd.sumDifference) out.sum_difference = form.sumDifference;
  }
  if (kind === "statistics") {
    if (form.sigmaForm !== fd.sigmaForm) out.sigma_form = form.sigmaForm;
    const rate = readNumber(form.timeRatePct, "time_rate_fraction", errors, rule("time_rate_fraction", {}, 100));
    if (rate !== undefined && !same(rate / 100, fd.timeRateFraction)) out.time_rate_fraction = rate / 100;
    if (form.spikeMethod !== fd.spikeMethod) out.spike_method = form.spikeMethod;
    const sw = readNumber(form.spikeWindowS, "spike_window_s", errors, rule("spike_window_s"), form.spikeMethod === "hampel");
    if (sw !== undefined) out.spike_window_s = sw;
    const st = readNumber(form.spikeThresholdSigma, "spike_threshold_sigma", errors, rule("spike_threshold_sigma"));
    if (st !== undefined && !same(st, fd.spikeThresholdSigma)) out.spike_threshold_sigma = st;
    if (form.spikeScope !== fd.spikeScope) out.spike_scope = form.spikeScope;
    if (!form.movingWindow) out.moving_window_s = null;
    else {
      const mw = readNumber(form.movingWindowS, "moving_window_s", errors, rule("moving_window_s"), true);
      if (mw !== undefined && !same(mw, fd.movingWindowS)) out.moving_window_s = mw;
      const ms = readNumber(form.movingStepS, "moving_step_s", errors, rule("moving_step_s"));
      if (ms !== undefined) out.moving_step_s = ms;
    }
  }
  if (kind === "waterfall") {
    const n = readNumber(form.orderHarmonics, "n_harmonics", errors, rule("n_harmonics", { integer: true }));
    if (n !== undefined && n !== fd.waterfallHarmonics) out.n_harmonics = n;
    const extra = readList(form.extraOrders, "extra_orders", errors);
    if (extra && extra.length > 0) out.extra_orders = extra;
    if (form.bearingOrders !== fd.bearingOrders) out.bearing_orders = form.bearingOrders;
  }
  // Only what the kind's parameter model has (extra="forbid" on the server).
  const allowed = new Set(paramFields(ctx.defaults, kind));
  const params: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(out)) if (allowed.has(k)) params[k] = v;
  return { params, errors };
}

const asNumber = (v: unknown): number | null => (typeof v === "number" && Number.isFinite(v) ? v : null);

/** The form that gives back ``params`` (to run an analysis again with changes). */
export function formFromParams(kind: FormKind, params: Record<string, unknown>, ctx: FormContext): AnalysisForm {
  const f = initialForm(kind, ctx, typeof params.recording_id === "string" ? params.recording_id : "");
  const num = (name: string) => asNumber(params[name]);
  if (Array.isArray(params.channels)) f.channels = params.channels.map(String);
  if (typeof params.window === "string") f.window = params.window;
  for (const by of ["resolution_hz", "segment_s", "segment_samples"] as const) {
    const v = num(by);
    if (v !== null) {
      f.segmentBy = by;
      f.segment = numberText(v);
    }
  }
  if (num("overlap") !== null) f.overlapPct = numberText(num("overlap")! * 100);
  if (num("nfft") !== null) f.nfft = numberText(num("nfft"));
  if (typeof params.zero_pad_pow2 === "boolean") f.zeroPad = params.zero_pad_pow2 ? "yes" : "no";
  else if (params.resolution_hz != null || params.segment_s != null || params.segment_samples != null || params.nfft != null)
    f.zeroPad = "no"; // the default pads only when no segment and no nfft are given
  if (typeof params.average === "string") f.average = params.average;
  if (typeof params.remove_mean === "boolean") f.removeMean = params.remove_mean ? "yes" : "no";
  if (num("detrend_order") !== null) f.detrendOrder = String(num("detrend_order"));
  if (num("highpass_hz") !== null) f.highpassHz = numberText(num("highpass_hz"));
  if (num("lowpass_hz") !== null) f.lowpassHz = numberText(num("lowpass_hz"));
  if (num("filter_order") !== null) f.filterOrder = numberText(num("filter_order"));
  if (Array.isArray(params.background_run_ids)) f.backgroundRunIds = params.background_run_ids.map(String);
  else if (kind === "spectrum" || kind === "lines") f.backgroundRunIds = params.use_linked_backgrounds ? [...ctx.linkedBackgroundIds] : [];
  if (params.use_linked_backgrounds === true)
    for (const id of ctx.linkedBackgroundIds) if (!f.backgroundRunIds.includes(id)) f.backgroundRunIds.push(id);
  if (num("snr_threshold_db") !== null) f.snrThresholdDb = numberText(num("snr_threshold_db"));
  if (typeof params.phase === "boolean") f.phase = params.phase;
  if (num("reference_hz") !== null) f.referenceHz = numberText(num("reference_hz"));
  if (typeof params.jig_correction_id === "string") f.jigCorrectionId = params.jig_correction_id;
  if (params.jig_correction === "matrix" || params.jig_correction === "per-axis-gain") f.jigCorrection = params.jig_correction;
  if (num("prominence_db") !== null) f.prominenceDb = numberText(num("prominence_db"));
  if (num("f_min_hz") !== null) f.fMinHz = numberText(num("f_min_hz"));
  if (num("f_max_hz") !== null) f.fMaxHz = numberText(num("f_max_hz"));
  if (num("speed_rpm") !== null) {
    f.speed = numberText(num("speed_rpm"));
    f.speedUnit = "rpm";
  }
  if (num("n_harmonics") !== null) {
    if (kind === "waterfall") f.orderHarmonics = numberText(num("n_harmonics"));
    else f.nHarmonics = numberText(num("n_harmonics"));
  }
  if (num("tolerance_hz") !== null) f.toleranceHz = numberText(num("tolerance_hz"));
  if (num("tolerance_rel") !== null) f.tolerancePct = numberText(num("tolerance_rel")! * 100);
  if (typeof params.refine === "string") f.refine = params.refine;
  if (typeof params.subtract_floor === "boolean") f.subtractFloor = params.subtract_floor;
  if (typeof params.sum_difference === "boolean") f.sumDifference = params.sum_difference;
  if (typeof params.sigma_form === "string") f.sigmaForm = params.sigma_form;
  if (num("time_rate_fraction") !== null) f.timeRatePct = numberText(num("time_rate_fraction")! * 100);
  if (typeof params.spike_method === "string") f.spikeMethod = params.spike_method;
  if (num("spike_window_s") !== null) f.spikeWindowS = numberText(num("spike_window_s"));
  if (num("spike_threshold_sigma") !== null) f.spikeThresholdSigma = numberText(num("spike_threshold_sigma"));
  if (typeof params.spike_scope === "string") f.spikeScope = params.spike_scope;
  if ("moving_window_s" in params && params.moving_window_s === null) f.movingWindow = false;
  if (num("moving_window_s") !== null) f.movingWindowS = numberText(num("moving_window_s"));
  if (num("moving_step_s") !== null) f.movingStepS = numberText(num("moving_step_s"));
  if (Array.isArray(params.run_ids)) f.runIds = params.run_ids.map(String);
  if (Array.isArray(params.extra_orders)) f.extraOrders = params.extra_orders.map((v) => numberText(Number(v))).join(", ");
  if (typeof params.bearing_orders === "boolean") f.bearingOrders = params.bearing_orders;
  return f;
}

/** The server's 422 by API field: ``params.overlap`` → ``overlap``; the model's own errors under ``_``. */
export function serverProblems(problem: Problem | null | undefined): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [key, msg] of Object.entries(fieldErrors(problem))) {
    const k = key === "params" || key === "_" || key === "kind" ? "_" : key.replace(/^params\./, "");
    out[k] = out[k] ? `${out[k]}; ${msg}` : msg;
  }
  return out;
}

/** The problems of one list field (``run_ids``: ``run_ids``, ``run_ids.0`` …) for the item ``index``. */
export function itemProblem(problems: Record<string, string>, field: string, index: number): string | undefined {
  return problems[`${field}.${index}`];
}

/** The problem of a segment length, whichever of the three fields the server named. */
export function segmentProblem(problems: Record<string, string>): string | undefined {
  return problems.resolution_hz ?? problems.segment_s ?? problems.segment_samples;
}

/**
 * The form after choosing another kind: what the kinds share is kept (between spectrum and lines: the
 * spectral grid, the preprocessing, the background runs and the S/N threshold; fields of one kind only,
 * such as the spectrum's jig correction, stay in the form but are sent for their own kind only); the
 * preprocessing is reset to the new kind's defaults when switching to or from statistics (which removes
 * nothing unless asked).
 */
export function switchKind(form: AnalysisForm, kind: FormKind, ctx: FormContext): AnalysisForm {
  if (form.kind === kind) return form;
  const next = { ...form, kind };
  if ((form.kind === "statistics") !== (kind === "statistics")) {
    const fresh = initialForm(kind, ctx, form.recordingId);
    next.removeMean = fresh.removeMean;
    next.detrendOrder = fresh.detrendOrder;
    next.highpassHz = fresh.highpassHz;
    next.lowpassHz = fresh.lowpassHz;
    next.filterOrder = fresh.filterOrder;
  }
  return next;
}
