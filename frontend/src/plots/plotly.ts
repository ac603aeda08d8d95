/** plotly.js is large: it is loaded on first use, in its own chunk, not with the rest of the app. */
type PlotlyModule = typeof import("plotly.js-dist-min");
export type PlotlyApi = PlotlyModule["default"];

let loading: Promise<PlotlyApi> | null = null;

export function loadPlotly(): Promise<PlotlyApi> {
  loading ??= import("plotly.js-dist-min").then((m) => (m.default ?? m));
  return loading;
}
