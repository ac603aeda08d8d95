/** plotly.js is large: it is loaded on first use, in its own chunk, not with the rest of the app. */
import { useEffect } from "react";

type PlotlyModule = typeof import("plotly.js-dist-min");
export type PlotlyApi = PlotlyModule["default"];

let loading: Promise<PlotlyApi> | null = null;

export function loadPlotly(): Promise<PlotlyApi> {
  loading ??= import("plotly.js-dist-min").then((m) => (m.default ?? m));
  return loading;
}

/**
 * Start fetching plotly.js when a page that draws figures mounts, so the 4.6 MB chunk downloads in
 * parallel with the page's first figure request instead of after its data arrives. A failed preload is
 * ignored here: the figure's own ``loadPlotly()`` reports it.
 */
export function usePlotlyPreload(): void {
  useEffect(() => {
    loadPlotly().catch(() => {
      loading = null; // let the figure's own load try again (and show its error)
    });
  }, []);
}
