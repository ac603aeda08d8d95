// The part of plotly.js-dist-min's API the views use (the package ships no types).
declare module "plotly.js-dist-min" {
  export interface PlotlyElement extends HTMLElement {
    on(event: string, handler: (event: Record<string, unknown>) => void): void;
    removeAllListeners?(event: string): void;
  }
  export function react(
    root: HTMLElement,
    data: Record<string, unknown>[],
    layout?: Record<string, unknown>,
    config?: Record<string, unknown>,
  ): Promise<PlotlyElement>;
  export function purge(root: HTMLElement): void;
  export const Plots: { resize(root: HTMLElement): void };
  const Plotly: { react: typeof react; purge: typeof purge; Plots: typeof Plots };
  export default Plotly;
}
