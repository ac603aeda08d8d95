/**
 * The time-series viewer's logic. The fixture is the server's standard figure (backend/dmhub/figures/
 * timeseries.py, ``arrangement="units"`` as ``GET …/recordings/{id}/figure`` draws it — the endpoint's
 * equality with the builder is tested in tests/measurements/test_recording_figure.py): Fx and Fz in N on
 * the top panel, Mz in N m below, the window 1 … 6 s of an 8 s record at 100 Hz, 40 points per channel.
 */
import { describe, expect, it } from "vitest";
import type { Figure, Json } from "../features/analysis/figures";
import figureJson from "./fixtures/timeseries-figure.json";
import { FULL_RECORD, clampWindow, figureQuery, maxPointsFor, sameWindow, shownWindow, windowFromRelayout, withTimeRange } from "./timeseries";

const FIGURE = figureJson as unknown as Figure;

const BOUNDS = { start: 0, end: 8 };

describe("zoom → request", () => {
  it("reads the new range of a zoom or pan", () => {
    expect(windowFromRelayout({ "xaxis.range[0]": 1.25, "xaxis.range[1]": 2.5 }, BOUNDS)).toEqual({ tStart: 1.25, tEnd: 2.5 });
    expect(windowFromRelayout({ "xaxis.range": [3, 4] }, BOUNDS)).toEqual({ tStart: 3, tEnd: 4 });
    expect(windowFromRelayout({ "xaxis.range[0]": "1.5", "xaxis.range[1]": "2" }, BOUNDS)).toEqual({ tStart: 1.5, tEnd: 2 });
  });

  it("takes a zoom on any panel: they share the time axis", () => {
    expect(windowFromRelayout({ "xaxis2.range[0]": 2, "xaxis2.range[1]": 3 }, BOUNDS)).toEqual({ tStart: 2, tEnd: 3 });
    expect(windowFromRelayout({ "xaxis2.range": [4, 5], "yaxis2.range": [0, 1] }, BOUNDS)).toEqual({ tStart: 4, tEnd: 5 });
    expect(windowFromRelayout({ "xaxis2.range[0]": 2 }, BOUNDS)).toBeNull(); // half a range says nothing
  });

  it("takes a double click (autorange) as the whole record", () => {
    expect(windowFromRelayout({ "xaxis.autorange": true, "yaxis.autorange": true }, BOUNDS)).toEqual(FULL_RECORD);
    expect(windowFromRelayout({ "xaxis2.autorange": true }, BOUNDS)).toEqual(FULL_RECORD);
    expect(windowFromRelayout({ "yaxis2.autorange": true }, BOUNDS)).toBeNull();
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

  it("builds the figure query from the window, the channels and the plot width", () => {
    expect(figureQuery({ tStart: 1.25, tEnd: 2.5 }, ["Fx", "Mz"], 800)).toEqual({ t_start_s: 1.25, t_end_s: 2.5, channel: ["Fx", "Mz"], max_points: 1600 });
    expect(figureQuery(FULL_RECORD, null, 1000)).toEqual({ max_points: 2000 });
    expect(figureQuery({ tStart: 2, tEnd: null }, [], 1000)).toEqual({ t_start_s: 2, max_points: 2000 });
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

describe("the server's figure in the viewer", () => {
  it("says which window it shows and how it was decimated", () => {
    expect(shownWindow(FIGURE)).toEqual({ from: 1, to: 6, bucketSamples: 26, points: 40 });
    expect(shownWindow({ data: [], layout: {} })).toBeNull();
  });

  it("has one panel per unit with the units on the axes", () => {
    expect(FIGURE.data.map((t) => [t.name, t.yaxis ?? "y"])).toEqual([
      ["Fx", "y"],
      ["Fz", "y"],
      ["Mz", "y2"],
    ]);
    expect(((FIGURE.layout.yaxis as Json).title as Json).text).toBe("Force [N]");
    expect(((FIGURE.layout.yaxis2 as Json).title as Json).text).toBe("Torque [N m]");
    expect(((FIGURE.layout.xaxis2 as Json).title as Json).text).toBe("Time [s]");
    // the spike of one sample survives the min/max decimation
    expect(Math.max(...(FIGURE.data[1].y as number[]))).toBe(3);
  });

  it("holds every time axis on the window asked for, changing nothing else", () => {
    const held = withTimeRange(FIGURE, { tStart: 2, tEnd: null }, BOUNDS);
    expect(held.layout.xaxis).toMatchObject({ range: [2, 8], autorange: false, matches: "x2" });
    expect(held.layout.xaxis2).toMatchObject({ range: [2, 8], autorange: false, title: { text: "Time [s]" } });
    expect(held.layout.yaxis).toBe(FIGURE.layout.yaxis);
    expect(held.data).toBe(FIGURE.data);
    expect((FIGURE.layout.xaxis as Json).range).toBeUndefined(); // the server's figure is not changed
    expect(withTimeRange({ data: [], layout: {} }, FULL_RECORD, BOUNDS).layout.xaxis).toEqual({ range: [0, 8], autorange: false });
  });
});
