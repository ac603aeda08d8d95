// The part of plotly.js-dist-min's API the views use (the package ships no types).
declare module "plotly.js-dist-min" {
  export interface PlotlyElement extends HTMLElement {
    /** A handler returning false cancels plotly's default (e.g. the legend's own toggling). */
    on(event: string, handler: (event: Record<string, unknown>) => void | boolean): void;
    removeAllListeners?(event: string): void;
  }
  export function react(
    root: HTMLElement,
    data: Record<string, unknown>[],
    layout?: Record<string, unknown>,
    config?: Record<string, unknown>,
  ): Promise<PlotlyElement>;
  export function purge(root: HTMLElement): void;
  export function downloadImage(
    root: HTMLElement,
    options: { format: "png" | "svg" | "jpeg" | "webp"; filename?: string; width?: number; height?: number; scale?: number },
  ): Promise<string>;
  export const Plots: { resize(root: HTMLElement): void };
  const Plotly: {
    react: typeof react;
    purge: typeof purge;
    downloadImage: typeof downloadImage;
    Plots: typeof Plots;
  };
  export default Plotly;
}
