/**
 * The time-series evaluation of a version, drawn by the server: ``GET …/versions/{v}/time-series/figure``
 * answers the standard time-series figure (backend/dmhub/figures/timeseries.py: one row per unit, time [s]
 * below, min/max envelopes decimated on the server). The page builds no figure; it turns the form's
 * fields into the request's query and reads what ``layout.meta`` says about the evaluation (samples and
 * phases per axis) to state it beside the plot.
 */
import { layoutMeta, type Figure, type Json } from "../analysis/figures";
import { parseNumber } from "../../format/units";

export interface TimeSeriesFields {
  fs: string;
  duration: string;
  seed: string;
  rpm: string;
}

export interface TimeSeriesQuery {
  fs_hz: number;
  duration_s: number;
  phase_seed?: number;
  speed_rpm?: number;
  max_points?: number;
}

/**
 * The query of ``…/time-series/figure`` from the form's text fields. A field that is not a number is sent
 * as 0 (sample rate, duration: the server's 422 names it) or left out (seed: the model's own phases;
 * speed: only sent when a model depends on it). ``maxPoints``: points per axis the server keeps (two per
 * pixel column of the plot, :func:`maxPointsFor`); the server's default when not given.
 */
export function timeSeriesQuery(fields: TimeSeriesFields, speedNeeded: boolean, maxPoints?: number): TimeSeriesQuery {
  const n = (s: string) => {
    const v = parseNumber(s);
    return typeof v === "number" ? v : undefined;
  };
  return {
    fs_hz: n(fields.fs) ?? 0,
    duration_s: n(fields.duration) ?? 0,
    phase_seed: n(fields.seed),
    speed_rpm: speedNeeded ? n(fields.rpm) : undefined,
    max_points: maxPoints,
  };
}

export interface EvaluatedAxis {
  axis: string;
  unit: string;
  n_samples: number;
  phase_source: string;
  phase_seed: number | null;
}

export interface TimeSeriesSummary {
  fsHz: number | null;
  /** Samples per min/max bucket (1: every sample is drawn). */
  bucketSamples: number;
  axes: EvaluatedAxis[];
}

const num = (v: unknown): number | null => (typeof v === "number" && Number.isFinite(v) ? v : null);

/** What the server's figure says about the evaluation (``layout.meta``: ``fs_hz``, ``axes``, …). */
export function timeSeriesSummary(fig: Figure): TimeSeriesSummary {
  const meta = layoutMeta(fig);
  const axes = Array.isArray(meta.axes) ? (meta.axes as unknown[]) : [];
  return {
    fsHz: num(meta.fs_hz),
    bucketSamples: num(meta.bucket_samples) ?? 1,
    axes: axes
      .filter((a): a is Json => typeof a === "object" && a !== null)
      .map((a) => ({
        axis: String(a.axis ?? ""),
        unit: String(a.unit ?? ""),
        n_samples: num(a.n_samples) ?? 0,
        phase_source: String(a.phase_source ?? "none"),
        phase_seed: num(a.phase_seed),
      })),
  };
}
