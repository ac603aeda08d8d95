/**
 * The version page's time series: the request's query from the form, and what the server's figure says
 * about the evaluation. ``META`` is the ``layout.meta`` of ``GET …/time-series/figure`` as the server
 * answers it (backend/dmhub/figures/timeseries.py plus the route's ``axes``; the route itself is tested in
 * tests/disturbance_models/test_time_series_figure.py).
 */
import { describe, expect, it } from "vitest";
import type { Figure } from "../analysis/figures";
import { timeSeriesQuery, timeSeriesSummary } from "./timeseries";

const META = {
  kind: "timeseries",
  units: { x: "s", y: ["N", "N m"] },
  channels: ["Fx", "Mz"],
  arrangement: "units",
  fs_hz: 2000.0,
  n_samples: 4000,
  window_samples: [0, 4000],
  time_range_s: [0.0, 1.9995],
  bucket_samples: 2,
  decimated: true,
  max_points: 4000,
  phase_seed: 7,
  axes: [
    { axis: "Fx", unit: "N", t0_s: 0.0, n_samples: 4000, phase_source: "random", phase_seed: 7 },
    { axis: "Mz", unit: "N m", t0_s: 0.0, n_samples: 4000, phase_source: "random", phase_seed: 8 },
  ],
};

describe("the time-series request", () => {
  const fields = { fs: "2000", duration: "1.5", seed: "", rpm: "3000" };

  it("sends the numbers of the form, the seed only when given, the speed only when a model needs it", () => {
    expect(timeSeriesQuery(fields, false)).toEqual({ fs_hz: 2000, duration_s: 1.5, phase_seed: undefined, speed_rpm: undefined, max_points: undefined });
    expect(timeSeriesQuery({ ...fields, seed: " 7 " }, true, 2400)).toEqual({ fs_hz: 2000, duration_s: 1.5, phase_seed: 7, speed_rpm: 3000, max_points: 2400 });
    expect(timeSeriesQuery({ ...fields, rpm: "−1e3" }, true).speed_rpm).toBe(-1000);
  });

  it("sends 0 for a sample rate or duration that is not a number, so the server's 422 names the field", () => {
    expect(timeSeriesQuery({ ...fields, fs: "fast", duration: "" }, false)).toMatchObject({ fs_hz: 0, duration_s: 0 });
    expect(timeSeriesQuery({ ...fields, seed: "x" }, false).phase_seed).toBeUndefined();
  });
});

describe("the server figure's evaluation summary", () => {
  it("reads the sample rate, the decimation and each axis's samples and phases from layout.meta", () => {
    const fig: Figure = { data: [], layout: { meta: META } };
    expect(timeSeriesSummary(fig)).toEqual({
      fsHz: 2000,
      bucketSamples: 2,
      axes: [
        { axis: "Fx", unit: "N", n_samples: 4000, phase_source: "random", phase_seed: 7 },
        { axis: "Mz", unit: "N m", n_samples: 4000, phase_source: "random", phase_seed: 8 },
      ],
    });
  });

  it("says nothing it cannot read (a figure without the route's meta)", () => {
    expect(timeSeriesSummary({ data: [], layout: {} })).toEqual({ fsHz: null, bucketSamples: 1, axes: [] });
    const odd: Figure = { data: [], layout: { meta: { fs_hz: "2000", axes: [null, { axis: "Fz", phase_seed: null }] } } };
    expect(timeSeriesSummary(odd)).toEqual({
      fsHz: null,
      bucketSamples: 1,
      axes: [{ axis: "Fz", unit: "", n_samples: 0, phase_source: "none", phase_seed: null }],
    });
  });
});
