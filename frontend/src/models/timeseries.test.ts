import { describe, expect, it } from "vitest";
import { decimate, timeSeriesFigure } from "./timeseries";

describe("the time-series figure", () => {
  it("keeps every sample of a short record and the extremes of a long one", () => {
    expect(decimate([1, 2, 3], 10)).toEqual({ index: [0, 1, 2], value: [1, 2, 3] });
    const data = Array.from({ length: 10_000 }, (_, i) => Math.sin(i / 50));
    data[4321] = 7;
    data[8765] = -9;
    const d = decimate(data, 1000);
    expect(d.value.length).toBeLessThanOrEqual(1000);
    expect(d.value).toContain(7);
    expect(d.value).toContain(-9);
    expect([...d.index].sort((a, b) => a - b)).toEqual(d.index);
  });

  it("draws one panel per axis with the unit on its value axis and time below", () => {
    const fig = timeSeriesFigure(
      [
        { axis: "Fx", unit: "N", fs_hz: 100, t0_s: 0, data: [0, 1, 0, -1] },
        { axis: "Mx", unit: "N m", fs_hz: 100, t0_s: 0, data: [0, 2, 0, -2] },
      ],
      "RW v1",
    );
    expect(fig.data.map((t) => [t.name, t.xaxis, t.yaxis])).toEqual([
      ["Fx", "x", "y"],
      ["Mx", "x2", "y2"],
    ]);
    expect(fig.data[1].x).toEqual([0, 0.01, 0.02, 0.03]);
    expect((fig.layout.yaxis as { title: { text: string } }).title.text).toBe("Fx [N]");
    expect((fig.layout.yaxis2 as { title: { text: string } }).title.text).toBe("Mx [N m]");
    expect((fig.layout.xaxis2 as { title: { text: string } }).title.text).toBe("Time [s]");
  });
});
