/**
 * The time-series evaluation of a version (``GET …/time-series``) drawn as a figure: one panel per axis,
 * time [s] below, each panel's value axis titled with its unit. The server has no figure builder for this
 * evaluation (its time-series figures are for recordings), so this small one is made here from the
 * evaluated samples, in the same style (``{data, layout}`` for FigureView).
 */
import type { Figure, Trace } from "../analysis/figures";

export interface SeriesAxis {
  axis: string;
  unit: string;
  fs_hz: number;
  t0_s: number;
  data: number[];
  phase_source?: string;
  phase_seed?: number | null;
}

/** Every ``step``-th sample, keeping each window's min and max (so peaks survive). */
export function decimate(data: readonly number[], maxPoints: number): { index: number[]; value: number[] } {
  if (data.length <= maxPoints) return { index: data.map((_, i) => i), value: [...data] };
  const buckets = Math.max(1, Math.floor(maxPoints / 2));
  const size = Math.ceil(data.length / buckets);
  const index: number[] = [];
  const value: number[] = [];
  for (let start = 0; start < data.length; start += size) {
    let lo = start;
    let hi = start;
    const end = Math.min(data.length, start + size);
    for (let i = start; i < end; i++) {
      if (data[i] < data[lo]) lo = i;
      if (data[i] > data[hi]) hi = i;
    }
    for (const i of lo <= hi ? [lo, hi] : [hi, lo]) {
      if (index[index.length - 1] !== i) {
        index.push(i);
        value.push(data[i]);
      }
    }
  }
  return { index, value };
}

export function timeSeriesFigure(axes: readonly SeriesAxis[], title: string, maxPoints = 4000): Figure {
  const n = Math.max(1, axes.length);
  const gap = 0.04;
  const height = (1 - gap * (n - 1)) / n;
  const data: Trace[] = [];
  const layout: Record<string, unknown> = {
    title: { text: title },
    height: Math.max(260, 130 * n + 90),
    margin: { l: 80, r: 20, t: 50, b: 50 },
    showlegend: false,
    template: { layout: { font: { family: "system-ui, sans-serif" } } },
  };
  axes.forEach((a, i) => {
    const k = i === 0 ? "" : String(i + 1);
    const { index, value } = decimate(a.data, maxPoints);
    data.push({
      type: "scatter",
      mode: "lines",
      name: a.axis,
      x: index.map((j) => a.t0_s + j / a.fs_hz),
      y: value,
      xaxis: `x${k}`,
      yaxis: `y${k}`,
      line: { width: 1 },
      meta: { role: "time-series", axis: a.axis },
    });
    const top = 1 - i * (height + gap);
    layout[`yaxis${k}`] = { title: { text: `${a.axis} [${a.unit}]` }, domain: [Math.max(0, top - height), top], zeroline: false };
    layout[`xaxis${k}`] = {
      anchor: `y${k}`,
      matches: i === 0 ? undefined : "x",
      showticklabels: i === n - 1,
      title: i === n - 1 ? { text: "Time [s]" } : undefined,
    };
  });
  return { data, layout };
}
