/**
 * The processing-design calculator of §8.2 [1] beside the analysis form.
 *
 * Forward (the server, ``POST …/design``): f_h, σ/m and B_e → Δt, T, N, L, n (eqs. 8.2-1 … 8.2-6).
 * Reverse (here, the same equations solved the other way, as ``dmhub.science.design`` does): a record
 * (fs and T, or N samples) and B_e → the σ/m it achieves, σ/m ≅ 1/sqrt(B_e T) (eq. 8.2-3), with N, L and
 * the smoothing n of eq. 8.2-6 and the accuracy after smoothing, 1/sqrt((2n+1)·N/(N+L)).
 */
import { parseNumber } from "../../format/units";
import { nextPowerOfTwo, segmentCount } from "./defaults";
import type { FormProblems } from "./params";

export interface DesignForm {
  fHighHz: string;
  accuracyPct: string;
  bandwidthHz: string;
  fsHz: string; // optional
  margin: string; // optional, fs / f_h
}

export interface DesignRequestBody {
  f_high_hz: number;
  accuracy: number;
  effective_bandwidth_hz: number;
  fs_hz?: number;
  sampling_margin?: number;
}

function positive(text: string, field: string, errors: FormProblems, required: boolean): number | undefined {
  const v = parseNumber(text);
  if (v === null) {
    if (required) errors[field] = { key: "form.required" };
    return undefined;
  }
  if (v === undefined) {
    errors[field] = { key: "form.notNumber" };
    return undefined;
  }
  if (!(v > 0)) {
    errors[field] = { key: "form.positive" };
    return undefined;
  }
  return v;
}

/** The body of ``POST …/design`` (σ/m typed in %), and the problems keyed by its fields. */
export function designRequest(form: DesignForm): { body: DesignRequestBody | null; errors: FormProblems } {
  const errors: FormProblems = {};
  const fh = positive(form.fHighHz, "f_high_hz", errors, true);
  const pct = positive(form.accuracyPct, "accuracy", errors, true);
  if (pct !== undefined && pct > 100) errors.accuracy = { key: "form.atMost", params: { max: 100 } };
  const be = positive(form.bandwidthHz, "effective_bandwidth_hz", errors, true);
  const fs = positive(form.fsHz, "fs_hz", errors, false);
  const margin = positive(form.margin, "sampling_margin", errors, false);
  if (fs !== undefined && fh !== undefined && !(fs > 2 * fh)) errors.fs_hz = { key: "design.fsAboveTwice", params: { min: 2 * fh } };
  if (margin !== undefined && !(margin > 2)) errors.sampling_margin = { key: "form.above", params: { min: 2 } };
  if (Object.keys(errors).length > 0 || fh === undefined || pct === undefined || be === undefined) return { body: null, errors };
  const body: DesignRequestBody = { f_high_hz: fh, accuracy: pct / 100, effective_bandwidth_hz: be };
  if (fs !== undefined) body.fs_hz = fs;
  else if (margin !== undefined) body.sampling_margin = margin;
  return { body, errors };
}

export interface ReverseForm {
  fsHz: string;
  recordS: string;
  bandwidthHz: string;
}

export interface ReverseDesign {
  fs_hz: number;
  dt_s: number;
  /** Highest frequency the sampling allows, f_h < fs/2 (eq. 8.2-1). */
  nyquist_hz: number;
  record_s: number;
  effective_bandwidth_hz: number;
  /** σ/m ≅ 1/sqrt(B_e T) (eq. 8.2-3), at most 1. */
  accuracy: number;
  n_samples: number;
  n_zeros: number;
  nfft: number;
  smoothing_n: number;
  smoothing_count: number;
  bin_width_hz: number;
  achieved_bandwidth_hz: number;
  /** 1/sqrt((2n+1)·N/(N+L)) after smoothing the zero-padded transform. */
  achieved_accuracy: number;
  /** Welch equivalent: segments of 1/B_e with 50 % overlap over the record (K), 1/sqrt(K) without overlap. */
  welch_segments: number;
}

const TOLERANCE = 1e-9;
const ceilTolerant = (v: number) => Math.ceil(v - TOLERANCE * Math.max(1, Math.abs(v)));

/** σ/m of a record of ``T`` seconds at an effective bandwidth ``B_e`` (eq. 8.2-3), capped at 1. */
export function accuracyFromRecord(recordS: number, bandwidthHz: number): number {
  return Math.min(1, 1 / Math.sqrt(bandwidthHz * recordS));
}

/** ``accuracy_from_smoothing``: σ/m = 1/sqrt((2n+1)·N/(N+L)), capped at 1. */
export function accuracyFromSmoothing(nSamples: number, nZeros: number, smoothingN: number): number {
  return Math.min(1, 1 / Math.sqrt(((2 * smoothingN + 1) * nSamples) / (nSamples + nZeros)));
}

/** The reverse design of a record; problems keyed ``fs_hz``, ``record_s``, ``effective_bandwidth_hz``. */
export function reverseDesign(form: ReverseForm): { value: ReverseDesign | null; errors: FormProblems } {
  const errors: FormProblems = {};
  const fs = positive(form.fsHz, "fs_hz", errors, true);
  const t = positive(form.recordS, "record_s", errors, true);
  const be = positive(form.bandwidthHz, "effective_bandwidth_hz", errors, true);
  if (fs !== undefined && be !== undefined && !(be < fs / 2))
    errors.effective_bandwidth_hz = { key: "form.below", params: { max: fs / 2 } };
  if (Object.keys(errors).length > 0 || fs === undefined || t === undefined || be === undefined) return { value: null, errors };
  const n = Math.max(1, ceilTolerant(t * fs));
  const nfft = nextPowerOfTwo(n);
  const needed = (be * nfft) / fs; // 2n + 1 (eq. 8.2-6 with T = N Δt)
  const smoothing = Math.max(0, ceilTolerant((needed - 1) / 2));
  const count = 2 * smoothing + 1;
  const segment = Math.floor(fs / be + 1e-9);
  return {
    value: {
      fs_hz: fs,
      dt_s: 1 / fs,
      nyquist_hz: fs / 2,
      record_s: t,
      effective_bandwidth_hz: be,
      accuracy: accuracyFromRecord(t, be),
      n_samples: n,
      n_zeros: nfft - n,
      nfft,
      smoothing_n: smoothing,
      smoothing_count: count,
      bin_width_hz: fs / nfft,
      achieved_bandwidth_hz: (count * fs) / nfft,
      achieved_accuracy: accuracyFromSmoothing(n, nfft - n, smoothing),
      welch_segments: segmentCount(n, segment, 0.5),
    },
    errors,
  };
}
