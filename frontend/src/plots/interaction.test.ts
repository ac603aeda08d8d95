import { describe, expect, it } from "vitest";
import type { Figure } from "./figures";
import {
  cursorXRef,
  decimations,
  eventPoints,
  isPowerFigure,
  valueScaleOf,
  withCrosshair,
  withDeltaMarks,
  withHarmonicMarks,
  withRange,
  withValueScale,
} from "./interaction";
import { harmonics } from "./cursors";

/** Two stacked panels as the server's make_subplots(shared_xaxes=True) draws them. */
function twoPanels(): Figure {
  return {
    data: [
      {
        type: "scatter",
        x: [1, 10, 100],
        y: [1e-6, 1e-4, 0],
        xaxis: "x",
        yaxis: "y",
        name: "Fx",
        hovertemplate: "%{x:.5g} Hz<br>%{y:.4g} N²/Hz<extra>Fx</extra>",
        meta: { role: "spectrum", channel: "Fx", unit: "N²/Hz", points: { shown: 3, original: 48001 } },
      },
      {
        type: "scatter",
        x: [1, 10, 100],
        y: [1, 10, 100],
        xaxis: "x2",
        yaxis: "y2",
        name: "Fy",
        meta: { role: "spectrum", channel: "Fy", unit: "N²/Hz", points: { shown: 3, original: 3 } },
      },
    ],
    layout: {
      xaxis: { type: "log", matches: "x2", showticklabels: false },
      xaxis2: { type: "log", title: { text: "Frequency [Hz]" } },
      yaxis: { type: "log", anchor: "x", title: { text: "PSD [N²/Hz]" }, domain: [0.54, 1] },
      yaxis2: { type: "log", anchor: "x2", title: { text: "PSD [N²/Hz]" }, domain: [0, 0.46] },
      shapes: [{ type: "rect", xref: "x", yref: "y domain", x0: 1, x1: 2, y0: 0, y1: 1 }],
      meta: { kind: "spectrum", quantity: "psd", units: { x: "Hz", y: ["N²/Hz", "N²/Hz"] }, channels: ["Fx", "Fy"] },
    },
  };
}

describe("crosshair", () => {
  it("puts every panel on the bottom frequency axis with unified hover and spikes across", () => {
    const fig = withCrosshair(twoPanels());
    expect(fig.layout.hovermode).toBe("x unified");
    expect(fig.layout.hoversubplots).toBe("axis");
    expect(fig.data.map((t) => [t.xaxis, t.yaxis])).toEqual([
      ["x2", "y"],
      ["x2", "y2"],
    ]);
    expect((fig.layout.xaxis as Record<string, unknown>).visible).toBe(false);
    expect(fig.layout.xaxis2).toMatchObject({ showspikes: true, spikemode: "across", spikesnap: "cursor" });
    expect((fig.layout.yaxis as Record<string, unknown>).anchor).toBe("x2");
    expect((fig.layout.shapes as Record<string, unknown>[])[0].xref).toBe("x2");
    expect(cursorXRef(fig)).toBe("x2");
  });
});

describe("dB value axis", () => {
  it("converts a PSD with 10·log10 and states the reference on the axis", () => {
    const fig = withValueScale(twoPanels(), "db");
    expect(isPowerFigure(twoPanels())).toBe(true);
    expect(fig.data[0].y).toEqual([-60, -40, null]); // 0 N²/Hz is a gap
    expect(fig.data[1].y).toEqual([0, 10, 20]);
    expect((fig.layout.yaxis as Record<string, Record<string, unknown>>).title.text).toBe("PSD [dB re 1 N²/Hz]");
    expect((fig.layout.yaxis as Record<string, unknown>).type).toBe("linear");
    expect(fig.data[0].hovertemplate).toBe("%{x:.5g} Hz<br>%{y:.2f} dB re 1 N²/Hz<extra>Fx</extra>");
    expect(fig.data[0].meta?.unit).toBe("dB re 1 N²/Hz");
    expect(valueScaleOf(fig)).toBe("db");
    expect(withValueScale(fig, "db")).toBe(fig);
  });

  it("converts an amplitude with 20·log10", () => {
    const base = twoPanels();
    base.layout.meta = { quantity: "narrowband_rms" };
    base.data[1].meta = { ...base.data[1].meta, unit: "N rms" };
    base.layout.yaxis2 = { type: "log", title: { text: "Narrowband RMS [N rms]" } };
    const fig = withValueScale(base, "db");
    expect(fig.data[1].y).toEqual([0, 20, 40]);
    expect((fig.layout.yaxis2 as Record<string, Record<string, unknown>>).title.text).toBe("Narrowband RMS [dB re 1 N rms]");
  });
});

describe("typed ranges", () => {
  it("sets log ranges as log10 and refuses a non-positive one", () => {
    const fig = withRange(twoPanels(), "x", [2, 200])!;
    expect((fig.layout.xaxis2 as Record<string, unknown>).range).toEqual([Math.log10(2), Math.log10(200)]);
    expect(withRange(twoPanels(), "x", [0, 200])).toBeNull();
    expect(withRange(twoPanels(), "y", [5, 1])).toBeNull();
    const lin = withRange(withValueScale(twoPanels(), "db"), "y", [-80, 0])!;
    expect((lin.layout.yaxis as Record<string, unknown>).range).toEqual([-80, 0]);
    const auto = withRange(fig, "x", null)!;
    expect((auto.layout.xaxis2 as Record<string, unknown>).autorange).toBe(true);
  });
});

describe("cursor marks", () => {
  it("draws the harmonic lines at h·f₀ and labels them (log10 positions on a log axis)", () => {
    const fig = withHarmonicMarks(withCrosshair(twoPanels()), harmonics(10, 3));
    const lines = (fig.layout.shapes as Record<string, unknown>[]).filter((s) => s.name === "cursor:harmonic");
    expect(lines.map((s) => s.x0)).toEqual([10, 20, 30]);
    const labels = (fig.layout.annotations as Record<string, unknown>[]).filter((a) => a.name === "cursor:harmonic");
    expect(labels.map((a) => a.text)).toEqual(["1×", "2×", "3×"]);
    expect(labels[1].x).toBeCloseTo(Math.log10(20), 12);
    // switched off: no harmonic mark left, the other shapes untouched
    const off = withHarmonicMarks(fig, []);
    expect((off.layout.shapes as unknown[]).length).toBe(1);
  });

  it("marks A and B of the delta cursor on the panel clicked", () => {
    const fig = withDeltaMarks(withCrosshair(twoPanels()), {
      A: { x: 10, y: 1e-4, yref: "y", trace: "Fx", unit: "N²/Hz" },
      B: { x: 100, y: 100, yref: "y2", trace: "Fy", unit: "N²/Hz" },
    });
    const marks = (fig.layout.annotations as Record<string, unknown>[]).filter((a) => a.name === "cursor:delta");
    expect(marks.map((a) => [a.text, a.yref, a.x, a.y])).toEqual([
      ["A", "y", 1, -4],
      ["B", "y2", 2, 2],
    ]);
  });

  it("reads a click's point with its unit and value axis, the main trace first", () => {
    const fig = twoPanels();
    const points = eventPoints(fig, { points: [{ curveNumber: 1, x: 10, y: 10, yaxis: { _id: "y2" } }] });
    expect(points).toEqual([{ x: 10, y: 10, yref: "y2", trace: "Fy", unit: "N²/Hz" }]);
  });
});

describe("decimation note", () => {
  it("lists the traces shown with fewer points than they stand for", () => {
    expect(decimations(twoPanels())).toEqual([{ trace: "Fx", shown: 3, original: 48001 }]);
  });
});
