/**
 * Interaction on the server's requirement figure (``POST …/envelopes/evaluate`` with ``figure: true``,
 * backend/dmhub/figures/envelope.py): the axis being edited is drawn bold and the others faded, from the
 * traces' ``meta.line`` / ``meta.axis``, and moved on top (identical envelopes of Fx, Fy, Fz overlap);
 * nothing is recomputed here.
 */
import type { Figure, Trace } from "../analysis/figures";

export function withEmphasis(fig: Figure, line: string | null, axis: string | null): Figure {
  if (line === null || axis === null) return fig;
  const data = fig.data.map((t, i): Trace => {
    const m = (t.meta ?? {}) as { role?: string; line?: string; axis?: string };
    if (m.role !== "envelope" && m.role !== "envelope-vertex") return t;
    const chosen = m.line === line && m.axis === axis;
    const lineStyle = (t.line ?? {}) as Record<string, unknown>;
    return {
      ...t,
      // the legend keeps the figure's order although the chosen traces are drawn last
      legendrank: i + 1,
      opacity: chosen ? 1 : 0.35,
      ...(m.role === "envelope" ? { line: { ...lineStyle, width: chosen ? 3.6 : 1.6 } } : {}),
    };
  });
  const isChosen = (t: Trace) => {
    const m = (t.meta ?? {}) as { line?: string; axis?: string };
    return m.line === line && m.axis === axis;
  };
  return { data: [...data.filter((t) => !isChosen(t)), ...data.filter(isChosen)], layout: fig.layout };
}
