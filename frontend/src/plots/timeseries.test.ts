import { describe, expect, it } from "vitest";
import type { ChannelRead, PreviewRead } from "../api/types";
import { FULL_RECORD, clampWindow, maxPointsFor, previewQuery, sameWindow, timeSeriesFigure, unitGroups, windowFromRelayout } from "./timeseries";

const BOUNDS = { start: 0, end: 8 };

describe("zoom → request", () => {
  it("reads the new range of a zoom or pan", () => {
    expect(windowFromRelayout({ "xaxis.range[0]": 1.25, "xaxis.range[1]": 2.5 }, BOUNDS)).toEqual({ tStart: 1.25, tEnd: 2.5 });
    expect(windowFromRelayout({ "xaxis.range": [3, 4] }, BOUNDS)).toEqual({ tStart: 3, tEnd: 4 });
    expect(windowFromRelayout({ "xaxis.range[0]": "1.5", "xaxis.range[1]": "2" }, BOUNDS)).toEqual({ tStart: 1.5, tEnd: 2 });
  });

  it("takes a double click (autorange) as the whole record", () => {
    expect(windowFromRelayout({ "xaxis.autorange": true, "yaxis.autorange": true }, BOUNDS)).toEqual(FULL_RECORD);
  });

  it("ignores events that do not change the time axis", () => {
    expect(windowFromRelayout({ "yaxis.range[0]": 0, "yaxis.range[1]": 1 }, BOUNDS)).toBeNull();
    expect(windowFromRelayout({ autosize: true }, BOUNDS)).toBeNull();
    expect(windowFromRelayout({ "xaxis.range[0]": "x", "xaxis.range[1]": 2 }, BOUNDS)).toBeNull();
  });

  it("clamps to the record: a pan past the end stops at the end, a window over all of it is the full record", () => {
    expect(windowFromRelayout({ "xaxis.range[0]": 7, "xaxis.range[1]": 9 }, BOUNDS)).toEqual({ tStart: 7, tEnd: null });
    expect(windowFromRelayout({ "xaxis.range[0]": -1, "xaxis.range[1]": 9 }, BOUNDS)).toEqual(FULL_RECORD);
    expect(clampWindow({ tStart: 5, tEnd: 2 }, BOUNDS)).toEqual({ tStart: 2, tEnd: 5 });
  });

  it("builds the preview query from the window, the channels and the plot width", () => {
    expect(previewQuery({ tStart: 1.25, tEnd: 2.5 }, ["Fx", "Mz"], 800)).toEqual({ t_start: 1.25, t_end: 2.5, channels: ["Fx", "Mz"], max_points: 1600 });
    expect(previewQuery(FULL_RECORD, null, 1000)).toEqual({ max_points: 2000 });
    expect(previewQuery({ tStart: 2, tEnd: null }, [], 1000)).toEqual({ t_start: 2, max_points: 2000 });
  });

  it("asks for two points per pixel, within the server's limits", () => {
    expect(maxPointsFor(640)).toBe(1280);
    expect(maxPointsFor(10)).toBe(200);
    expect(maxPointsFor(50000)).toBe(20000);
    expect(maxPointsFor(Number.NaN)).toBe(200);
  });

  it("compares windows with a tolerance", () => {
    expect(sameWindow({ tStart: 1, tEnd: 2 }, { tStart: 1 + 1e-9, tEnd: 2 }, BOUNDS)).toBe(true);
    expect(sameWindow({ tStart: 1, tEnd: 2 }, { tStart: 1.1, tEnd: 2 }, BOUNDS)).toBe(false);
    expect(sameWindow(FULL_RECORD, { tStart: 0.5, tEnd: null }, BOUNDS)).toBe(false);
  });
});

const ch = (name: string, quantity: string, unit: string, index: number): ChannelRead => ({
  index,
  name,
  quantity,
  unit,
  original_unit: unit,
  scale_to_si: 1,
  sensor: null,
  axis: null,
});

const PREVIEW: PreviewRead = {
  recording_id: "r",
  t_start_s: 1,
  t_end_s: 2,
  bucket_samples: 10,
  channels: [
    { name: "Fx", unit: "N", time_s: [1, 1.5, 2], values: [-1, 1, 0] },
    { name: "Mz", unit: "N m", time_s: [1, 1.5, 2], values: [0.1, -0.1, 0] },
    { name: "Fz", unit: "N", time_s: [1, 1.5, 2], values: [2, -2, 0] },
  ],
};
const CHANNELS = [ch("Fx", "force", "N", 0), ch("Fz", "force", "N", 1), ch("Mz", "torque", "N m", 2)];
const LABELS = { time: "Time", quantity: (q: string) => q[0].toUpperCase() + q.slice(1) };

describe("timeSeriesFigure", () => {
  it("puts one panel per unit, with the unit on its axis, and the time axis in seconds", () => {
    expect(unitGroups(PREVIEW)).toEqual([
      { unit: "N", names: ["Fx", "Fz"] },
      { unit: "N m", names: ["Mz"] },
    ]);
    const fig = timeSeriesFigure(PREVIEW, CHANNELS, { tStart: 1, tEnd: 2 }, BOUNDS, LABELS);
    expect(fig.data.map((d) => [d.name, d.yaxis])).toEqual([
      ["Fx [N]", "y"],
      ["Fz [N]", "y"],
      ["Mz [N m]", "y2"],
    ]);
    const layout = fig.layout as Record<string, { title: { text: string }; domain?: number[]; range?: number[] }>;
    expect(layout.xaxis.title.text).toBe("Time [s]");
    expect(layout.yaxis.title.text).toBe("Force [N]");
    expect(layout.yaxis2.title.text).toBe("Torque [N m]");
    expect(layout.yaxis.domain![0]).toBeGreaterThan(layout.yaxis2.domain![1]); // forces on top
    expect(layout.xaxis.range).toEqual([1, 2]);
  });

  it("shows the whole record when no window is set", () => {
    const fig = timeSeriesFigure(PREVIEW, CHANNELS, FULL_RECORD, BOUNDS, LABELS);
    expect((fig.layout.xaxis as { range: number[] }).range).toEqual([0, 8]);
  });

  it("passes the preview's points through unchanged (min/max pairs)", () => {
    const fig = timeSeriesFigure(PREVIEW, CHANNELS, FULL_RECORD, BOUNDS, LABELS);
    expect(fig.data[0].x).toEqual([1, 1.5, 2]);
    expect(fig.data[0].y).toEqual([-1, 1, 0]);
  });
});
