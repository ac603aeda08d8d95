/**
 * A chip's target drawn on a figure: a dashed vertical line at the frequency (a line or a clicked point),
 * or a shaded band over a frequency range, on the subplot of the anchor's axis (the row whose trace is
 * named after it; the whole figure when it has none).
 */
import type { Figure } from "../../plots/figures";
import type { AnchorTarget } from "./anchors";

type ModelTarget = Extract<AnchorTarget, { tab: "model" }>;

function subplotOf(fig: Figure, axis: string | null): { xref: string; yref: string } {
  const trace = axis ? (fig.data as unknown as Record<string, unknown>[]).find((t) => t.name === axis) : undefined;
  if (!trace) return { xref: "x", yref: "paper" };
  const x = typeof trace.xaxis === "string" ? trace.xaxis : "x";
  const y = typeof trace.yaxis === "string" ? trace.yaxis : "y";
  return { xref: x, yref: `${y} domain` };
}

export function withMarker(fig: Figure, target: ModelTarget): Figure {
  const { xref, yref } = subplotOf(fig, target.axis);
  const layout = fig.layout as unknown as Record<string, unknown>;
  const shapes = [...((layout.shapes as unknown[]) ?? [])];
  const colour = "#d9480f";
  if (target.fHz !== null) {
    shapes.push({ type: "line", xref, yref, x0: target.fHz, x1: target.fHz, y0: 0, y1: 1, line: { color: colour, width: 2, dash: "dash" }, name: "anchor" });
  } else if (target.fMinHz !== null && target.fMaxHz !== null) {
    shapes.push({ type: "rect", xref, yref, x0: target.fMinHz, x1: target.fMaxHz, y0: 0, y1: 1, fillcolor: colour, opacity: 0.15, line: { width: 0 }, name: "anchor" });
  } else {
    return fig;
  }
  return { ...fig, layout: { ...layout, shapes } };
}
