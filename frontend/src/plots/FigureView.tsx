import { useEffect, useRef, useState, type MutableRefObject } from "react";
import type { PlotlyElement } from "plotly.js-dist-min";
import type { Figure } from "./figures";
import { useI18n } from "../i18n/i18n";
import { PLOT_CONFIG } from "./config";
import { loadPlotly, usePlotlyPreload } from "./plotly";

export interface FigureEvents {
  /** A click on a data point (plotly's ``plotly_click``). */
  onClick?: (event: Record<string, unknown>) => void;
  /** A click on a legend item; return false to keep plotly from toggling the trace itself. */
  onLegendClick?: (event: Record<string, unknown>) => boolean;
  /** A zoom, pan or double click (plotly's ``plotly_relayout``): the new axis ranges. */
  onRelayout?: (event: Record<string, unknown>) => void;
  /** The cursor over a point (plotly's ``plotly_hover``; with unified hover, every trace at that x). */
  onHover?: (event: Record<string, unknown>) => void;
  /** The cursor left the plot. */
  onUnhover?: (event: Record<string, unknown>) => void;
}

/**
 * A figure of the server (``{data, layout}``) drawn with ``Plotly.react``: redrawn in place whenever the
 * figure object changes (plotly diffs it), purged when the view goes. ``data-rendered`` counts the draws
 * (the browser tests wait on it).
 */
export function FigureView({
  figure,
  testId,
  label,
  events,
  elementRef,
  className = "plot figure",
}: {
  figure: Figure | null;
  testId: string;
  label: string;
  events?: FigureEvents;
  elementRef?: MutableRefObject<HTMLDivElement | null>;
  className?: string;
}) {
  const ref = useRef<HTMLDivElement | null>(null);
  const handlers = useRef<FigureEvents | undefined>(events);
  handlers.current = events;
  const listening = useRef(false);
  const [error, setError] = useState<string | null>(null);
  usePlotlyPreload(); // mounted before its figure arrives: plotly downloads meanwhile

  useEffect(() => {
    const el = ref.current;
    if (!el || !figure) return;
    let cancelled = false;
    loadPlotly()
      .then(async (Plotly) => {
        if (cancelled) return;
        const gd: PlotlyElement = await Plotly.react(el, figure.data, figure.layout, { ...PLOT_CONFIG });
        if (!listening.current) {
          listening.current = true;
          gd.on("plotly_click", (e) => handlers.current?.onClick?.(e));
          gd.on("plotly_legendclick", (e) => (handlers.current?.onLegendClick ? handlers.current.onLegendClick(e) : true));
          gd.on("plotly_relayout", (e) => handlers.current?.onRelayout?.(e));
          gd.on("plotly_hover", (e) => handlers.current?.onHover?.(e));
          gd.on("plotly_unhover", (e) => handlers.current?.onUnhover?.(e));
        }
        el.dataset.rendered = String(Number(el.dataset.rendered ?? "0") + 1);
        setError(null);
      })
      .catch((e: unknown) => setError(String(e)));
    return () => {
      cancelled = true;
    };
  }, [figure]);

  useEffect(() => {
    const el = ref.current;
    return () => {
      if (el) void loadPlotly().then((P) => P.purge(el));
    };
  }, []);

  return (
    <>
      {error && <p className="bad">{error}</p>}
      <div
        ref={(node) => {
          ref.current = node;
          if (elementRef) elementRef.current = node;
        }}
        className={className}
        // The server's figures state their height (one panel per channel); the width follows the page.
        style={typeof figure?.layout.height === "number" ? { height: `${figure.layout.height}px` } : undefined}
        data-testid={testId}
        role="img"
        aria-label={label}
      />
    </>
  );
}

/** PNG and SVG of the figure as drawn (plotly's ``downloadImage``). */
export function ExportImageButtons({
  target,
  filename,
  testId,
}: {
  target: MutableRefObject<HTMLDivElement | null>;
  filename: string;
  testId?: string;
}) {
  const { t } = useI18n();
  const [error, setError] = useState<string | null>(null);
  const save = (format: "png" | "svg") => {
    const el = target.current;
    if (!el) return;
    loadPlotly()
      .then((Plotly) =>
        Plotly.downloadImage(el, {
          format,
          filename,
          width: Math.max(640, el.clientWidth),
          height: Math.max(360, el.clientHeight),
        }),
      )
      .then(() => setError(null))
      .catch((e: unknown) => setError(String(e)));
  };
  return (
    <span className="export" data-testid={testId}>
      <button type="button" onClick={() => save("png")} title={t("export.pngHint")}>
        {t("export.png")}
      </button>
      <button type="button" onClick={() => save("svg")} title={t("export.svgHint")}>
        {t("export.svg")}
      </button>
      {error && <span className="bad">{error}</span>}
    </span>
  );
}
