/**
 * The interaction on the server's figures. The fixtures are real figure dicts of the demo, from
 * ``GET …/analyses/{id}/figure?max_points=48`` (a spectrum with two background runs, its not-assessable bins
 * shaded; the waterfall of the 8 demo runs, channel Fx; and ``&speed_index=3``, its spectrum at 2000 rpm).
 */
import { describe, expect, it } from "vitest";
import spectrumJson from "./fixtures/spectrum-figure.json";
import waterfallJson from "./fixtures/waterfall-figure.json";
import sliceJson from "./fixtures/waterfall-slice-figure.json";
import {
  axisNames,
  axisScale,
  exportName,
  forBrowser,
  nearestRow,
  notAssessableCount,
  orderLines,
  rowOfClick,
  speedUnit,
  spectrumPanels,
  tracesWithRole,
  waterfallSpeeds,
  withAxisScale,
  withChannels,
  withNotAssessableShown,
  withOrderLine,
  withOrderLines,
  type Figure,
  type Json,
} from "./figures";

const spectrum = spectrumJson as unknown as Figure;
const waterfall = waterfallJson as unknown as Figure;
const slice = sliceJson as unknown as Figure;
const axis = (fig: Figure, key: string) => fig.layout[key] as Json;

describe("a server figure in the page", () => {
  it("follows the page's width and keeps its height", () => {
    const f = forBrowser(spectrum);
    expect(f.layout.width).toBeUndefined();
    expect(f.layout.autosize).toBe(true);
    expect(f.layout.height).toBe(spectrum.layout.height);
    expect(f.data).toBe(spectrum.data);
    expect(spectrum.layout.width).toBe(900); // the original is untouched
  });

  it("has PSD traces named by channel and axis titles with units", () => {
    const psd = tracesWithRole(spectrum, "spectrum");
    expect(psd.map((t) => t.name)).toEqual(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]);
    expect(tracesWithRole(spectrum, "background")).toHaveLength(6);
    expect((axis(spectrum, "yaxis").title as Json).text).toBe("PSD [N²/Hz]");
    expect((axis(spectrum, "yaxis4").title as Json).text).toBe("PSD [(N m)²/Hz]");
    expect((axis(spectrum, "xaxis6").title as Json).text).toBe("Frequency [Hz]");
  });
});

describe("log / linear", () => {
  it("switches every axis of one letter and drops ranges of the old scale", () => {
    expect(axisScale(spectrum, "x")).toBe("log");
    const lin = withAxisScale(spectrum, "y", "linear");
    for (const k of axisNames(lin.layout, "y")) expect(axis(lin, k)).toMatchObject({ type: "linear", autorange: true });
    for (const k of axisNames(lin.layout, "x")) expect(axis(lin, k).type).toBe("log");
    expect(axisScale(lin, "y")).toBe("linear");
    expect(axisNames(lin.layout, "y")).toEqual(["yaxis", "yaxis2", "yaxis3", "yaxis4", "yaxis5", "yaxis6"]);
  });

  it("leaves a figure already on that scale as the server made it (ranges included)", () => {
    expect(withAxisScale(spectrum, "x", "log")).toBe(spectrum);
    expect(axis(waterfall, "xaxis").range).toEqual([0, 1500]);
    expect(withAxisScale(waterfall, "x", "linear")).toBe(waterfall);
    const logged = withAxisScale(waterfall, "x", "log");
    expect(axis(logged, "xaxis").range).toBeUndefined();
    expect(axis(logged, "xaxis").type).toBe("log");
  });
});

describe("the channel selector", () => {
  it("finds one panel per channel", () => {
    expect(spectrumPanels(spectrum)).toEqual([
      { channel: "Fx", xaxis: "xaxis", yaxis: "yaxis" },
      { channel: "Fy", xaxis: "xaxis2", yaxis: "yaxis2" },
      { channel: "Fz", xaxis: "xaxis3", yaxis: "yaxis3" },
      { channel: "Mx", xaxis: "xaxis4", yaxis: "yaxis4" },
      { channel: "My", xaxis: "xaxis5", yaxis: "yaxis5" },
      { channel: "Mz", xaxis: "xaxis6", yaxis: "yaxis6" },
    ]);
  });

  it("stacks the chosen panels over the whole height; the bottom one carries the frequency axis", () => {
    const f = withChannels(spectrum, ["Fy", "Mz"]);
    expect(new Set(f.data.map((t) => t.xaxis))).toEqual(new Set(["x2", "x6"]));
    expect(tracesWithRole(f, "spectrum").map((t) => t.name)).toEqual(["Fy", "Mz"]);
    const d2 = axis(f, "yaxis2").domain as number[];
    const d6 = axis(f, "yaxis6").domain as number[];
    expect(d2[0]).toBeCloseTo(0.54, 12);
    expect(d2[1]).toBe(1);
    expect(d6[0]).toBe(0);
    expect(d6[1]).toBeCloseTo(0.46, 12);
    expect(axis(f, "xaxis6")).toMatchObject({ showticklabels: true, visible: true, title: { text: "Frequency [Hz]" } });
    expect(axis(f, "xaxis6").matches).toBeUndefined();
    expect(axis(f, "xaxis2")).toMatchObject({ showticklabels: false, matches: "x6" });
    expect(axis(f, "yaxis")).toMatchObject({ visible: false });
    const titles = (f.layout.annotations as Json[]).map((a) => [a.text, a.y]);
    expect(titles.map(([t]) => t)).toEqual(["Fy", "Mz"]);
    expect(titles[1][1]).toBeCloseTo(0.46, 12);
    expect(f.layout.height).toBe(230 * 2 + 120);
    expect(withChannels(spectrum, ["Fx"]).layout.height).toBe(480);
    expect(withChannels(spectrum, ["Fx", "Fy", "Fz", "Mx", "My", "Mz"])).toBe(spectrum);
  });

  it("moves the bottom axis when the last channel is left out", () => {
    const f = withChannels(spectrum, ["Fx", "Fy"]);
    expect(axis(f, "xaxis2")).toMatchObject({ showticklabels: true, title: { text: "Frequency [Hz]" } });
    expect(axis(f, "xaxis")).toMatchObject({ matches: "x2" });
    expect(axis(f, "xaxis6")).toMatchObject({ visible: false });
  });
});

describe("order lines from the traces' meta", () => {
  it("lists every order line with its order h", () => {
    const lines = orderLines(waterfall);
    expect(lines.map((l) => l.label)).toEqual(["1N", "2N", "3N", "4N", "5N", "6N", "FTF", "BSF", "2BSF", "BPFO", "BPFI"]);
    expect(lines.every((l) => l.visible)).toBe(true);
    expect(lines[1]).toMatchObject({ label: "2N", order: 2, index: 2 });
    expect(lines.find((l) => l.label === "FTF")!.order).toBeCloseTo(0.4014203699570128, 12);
  });

  it("toggles one line off and on (visible ↔ legendonly), leaving the others untouched", () => {
    const off = withOrderLine(waterfall, "2N", false);
    const i = orderLines(waterfall).find((l) => l.label === "2N")!.index;
    expect(off.data[i].visible).toBe("legendonly");
    expect(off.data.filter((_, k) => k !== i).every((tr, k) => tr === waterfall.data[k < i ? k : k + 1])).toBe(true);
    expect(orderLines(off).filter((l) => !l.visible).map((l) => l.label)).toEqual(["2N"]);
    const on = withOrderLine(off, "2N", true);
    expect(on.data[i].visible).toBe(true);
    expect(withOrderLine(waterfall, "2N", true)).toBe(waterfall); // nothing to change
    const some = withOrderLines(waterfall, (l) => l.endsWith("N") && l.length === 2);
    expect(orderLines(some).filter((l) => l.visible).map((l) => l.label)).toEqual(["1N", "2N", "3N", "4N", "5N", "6N"]);
  });
});

describe("the spectrum at one waterfall speed", () => {
  it("picks the row nearest a clicked speed", () => {
    const speeds = waterfallSpeeds(waterfall);
    expect(speeds).toHaveLength(8);
    expect(speedUnit(waterfall)).toBe("rpm");
    expect(nearestRow(speeds, 2100)).toBe(3);
    expect(nearestRow(speeds, -5)).toBe(0);
    expect(nearestRow(speeds, 9999)).toBe(7);
    expect(rowOfClick({ points: [{ x: 120, y: 2480 }] }, speeds)).toBe(4);
    expect(rowOfClick({ points: [{ x: 120, y: "1500" }] }, speeds)).toBe(2);
    expect(rowOfClick({ points: [] }, speeds)).toBeNull();
    expect(rowOfClick({}, speeds)).toBeNull();
    expect(rowOfClick({ points: [{ y: 2000 }] }, [])).toBeNull();
  });

  it("is the server's spectrum of that row, log-log, with the order frequencies marked", () => {
    expect(slice.layout.meta).toMatchObject({ kind: "waterfall-slice", speed_index: 3, speed: 2000, speed_unit: "rpm" });
    expect((slice.layout.title as Json).text).toBe("Fx at 2000 rpm");
    expect(axis(slice, "xaxis")).toMatchObject({ type: "log", title: { text: "Frequency [Hz]" } });
    expect(axis(slice, "yaxis")).toMatchObject({ type: "log", title: { text: "Narrowband RMS [N rms]" } });
    const [spectrum] = tracesWithRole(slice, "spectrum");
    expect((spectrum.x ?? []).length).toBeLessThanOrEqual(48);
    const twoN = tracesWithRole(slice, "order-marker").find((m) => (m.meta as Json).label === "2N")!;
    expect(twoN.x![0]).toBeCloseTo((2 * 2000) / 60, 9);
  });

  it("greys out the markers of the order lines switched off, and only those", () => {
    const markers = tracesWithRole(slice, "order-marker");
    expect(markers.map((m) => (m.meta as Json).label)).toEqual(orderLines(waterfall).map((l) => l.label));
    const hidden = new Set(["2N", "FTF"]);
    const shown = withOrderLines(slice, (label) => !hidden.has(label));
    const state = Object.fromEntries(tracesWithRole(shown, "order-marker").map((m) => [(m.meta as Json).label, m.visible ?? true]));
    expect(state["2N"]).toBe("legendonly");
    expect(state["FTF"]).toBe("legendonly");
    expect(Object.values(state).filter((v) => v === true)).toHaveLength(markers.length - 2);
    expect(tracesWithRole(shown, "spectrum")[0]).toBe(tracesWithRole(slice, "spectrum")[0]);
    expect(withOrderLines(slice, () => true)).toBe(slice); // all shown: the server's figure as it is
    expect(withAxisScale(withAxisScale(forBrowser(slice), "x", "log"), "y", "linear").layout.yaxis).toMatchObject({ type: "linear", autorange: true });
  });
});

describe("not-assessable bins", () => {
  it("are shaded by the server per channel panel; the page shows or hides the shading", () => {
    const n = notAssessableCount(spectrum);
    expect(n).toBeGreaterThan(6);
    const shapes = spectrum.layout.shapes as Json[];
    expect(shapes.filter((sh) => sh.showlegend)).toHaveLength(1);
    expect(new Set(shapes.map((sh) => sh.xref))).toEqual(new Set(["x", "x2", "x3", "x4", "x5", "x6"]));
    const hidden = withNotAssessableShown(spectrum, false);
    expect((hidden.layout.shapes as Json[]).every((sh) => sh.visible === false)).toBe(true);
    expect(notAssessableCount(hidden)).toBe(n);
    expect((withNotAssessableShown(hidden, true).layout.shapes as Json[]).every((sh) => sh.visible === true)).toBe(true);
    expect(spectrum.layout.shapes).toBe(shapes); // the server's figure is not changed
    expect(withNotAssessableShown(waterfall, false)).toBe(waterfall); // nothing to shade
    // A hidden channel's shading goes with it.
    const fy = withChannels(spectrum, ["Fy"]);
    expect((fy.layout.shapes as Json[]).every((sh) => sh.xref === "x2")).toBe(true);
    expect(notAssessableCount(fy)).toBe(shapes.filter((sh) => sh.xref === "x2").length);
  });
});

describe("export file names", () => {
  it("are plain", () => {
    expect(exportName("spectrum", "2000 rpm", "psd")).toBe("spectrum-2000-rpm-psd");
    expect(exportName("waterfall", null, "Fx")).toBe("waterfall-fx");
    expect(exportName()).toBe("figure");
  });
});
