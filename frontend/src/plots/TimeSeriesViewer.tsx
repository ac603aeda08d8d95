import { useEffect, useId, useRef, useState, type FormEvent } from "react";
import { api } from "../api/http";
import type { PreviewRead, RecordingRead } from "../api/types";
import { formatNumber, formatQuantity, parseNumber } from "../format/units";
import { useI18n } from "../i18n/i18n";
import { ProblemMessage } from "../views/common";
import { loadPlotly } from "./plotly";
import {
  FULL_RECORD,
  clampWindow,
  previewQuery,
  sameWindow,
  timeSeriesFigure,
  windowFromRelayout,
  type RecordBounds,
  type TimeWindow,
} from "./timeseries";

const capitalise = (s: string) => s.charAt(0).toUpperCase() + s.slice(1);

/**
 * A recording's time series: the server's min/max preview of a window, drawn with plotly. Zooming (drag,
 * double click to reset, or the From/To fields) asks the server for a decimated window at the new range;
 * the browser never receives the whole record.
 */
export function TimeSeriesViewer({ projectId, recording }: { projectId: string; recording: RecordingRead }) {
  const { t, label, locale, lang } = useI18n();
  const bounds: RecordBounds = { start: recording.t0_s, end: recording.t0_s + recording.duration_s };
  const allNames = recording.channels.map((c) => c.name);
  const [selected, setSelected] = useState<string[]>(allNames);
  const [win, setWin] = useState<TimeWindow>(FULL_RECORD);
  const [preview, setPreview] = useState<PreviewRead | null>(null);
  const [error, setError] = useState<unknown>(null);
  const [loading, setLoading] = useState(false);
  const [requests, setRequests] = useState(0);
  const [plotError, setPlotError] = useState<string | null>(null);
  const plotRef = useRef<HTMLDivElement>(null);
  const winRef = useRef(win);
  winRef.current = win;
  const boundsRef = useRef(bounds);
  boundsRef.current = bounds;
  const listening = useRef(false);
  const debounce = useRef<number | undefined>(undefined);
  const [fromText, setFromText] = useState("");
  const [toText, setToText] = useState("");
  const fromId = useId();
  const toId = useId();

  // Ask the server for the window (a newer request cancels an older one).
  useEffect(() => {
    if (selected.length === 0) {
      setPreview(null);
      return;
    }
    const ctl = new AbortController();
    const width = plotRef.current?.clientWidth || 1000;
    const query = previewQuery(win, selected.length === allNames.length ? null : selected, width);
    setLoading(true);
    setError(null);
    api("get", "/api/v1/projects/{project_id}/recordings/{recording_id}/preview", {
      path: { project_id: projectId, recording_id: recording.id },
      query,
      signal: ctl.signal,
    })
      .then((p) => {
        setPreview(p);
        setRequests((n) => n + 1);
        setLoading(false);
      })
      .catch((e: unknown) => {
        if (!ctl.signal.aborted) {
          setError(e);
          setLoading(false);
        }
      });
    return () => ctl.abort();
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [win, selected.join("\n"), recording.id]);

  // Keep the From/To fields on the shown window.
  useEffect(() => {
    setFromText(formatNumber(win.tStart ?? bounds.start, "en", { digits: 8 }).replace(/,/g, ""));
    setToText(formatNumber(win.tEnd ?? bounds.end, "en", { digits: 8 }).replace(/,/g, ""));
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [win, recording.id]);

  // Draw (and redraw when the data or the language change).
  useEffect(() => {
    const el = plotRef.current;
    if (!el || !preview) return;
    let cancelled = false;
    loadPlotly()
      .then(async (Plotly) => {
        if (cancelled) return;
        const fig = timeSeriesFigure(preview, recording.channels, winRef.current, boundsRef.current, {
          time: t("plot.time"),
          quantity: (q) => capitalise(label("quantity", q)),
        });
        const gd = await Plotly.react(el, fig.data, fig.layout, {
          responsive: true,
          displaylogo: false,
          scrollZoom: false,
          toImageButtonOptions: { format: "png", filename: recording.original_filename.replace(/\.[^.]+$/, "") },
        });
        if (!listening.current) {
          listening.current = true;
          gd.on("plotly_relayout", (ev) => {
            const next = windowFromRelayout(ev, boundsRef.current);
            if (!next || sameWindow(next, winRef.current, boundsRef.current)) return;
            window.clearTimeout(debounce.current);
            debounce.current = window.setTimeout(() => setWin(next), 150);
          });
        }
        el.dataset.rendered = String(Number(el.dataset.rendered ?? "0") + 1);
      })
      .catch((e: unknown) => setPlotError(String(e)));
    return () => {
      cancelled = true;
    };
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [preview, lang]);

  useEffect(() => {
    const el = plotRef.current;
    return () => {
      window.clearTimeout(debounce.current);
      if (el) void loadPlotly().then((P) => P.purge(el));
    };
  }, []);

  const apply = (e: FormEvent) => {
    e.preventDefault();
    const a = parseNumber(fromText);
    const b = parseNumber(toText);
    if (typeof a !== "number" || typeof b !== "number" || !(b > a)) {
      setError(new Error(t("plot.badWindow")));
      return;
    }
    setWin(clampWindow({ tStart: a, tEnd: b }, bounds));
  };

  const toggle = (name: string, on: boolean) =>
    setSelected((s) => (on ? allNames.filter((n) => n === name || s.includes(n)) : s.filter((n) => n !== name)));

  const points = preview?.channels[0]?.values.length ?? 0;
  return (
    <section className="card viewer" aria-labelledby="viewer-title" data-testid="timeseries-viewer">
      <h2 id="viewer-title">{t("plot.title")}</h2>
      <fieldset className="channel-picker">
        <legend>{t("plot.channels")}</legend>
        {recording.channels.map((c) => (
          <label key={c.name} className="check">
            <input type="checkbox" checked={selected.includes(c.name)} onChange={(e) => toggle(c.name, e.target.checked)} />
            {c.name} [{c.unit}]
          </label>
        ))}
      </fieldset>
      <form className="window-form" onSubmit={apply} aria-label={t("plot.window")}>
        <label htmlFor={fromId}>{t("plot.from")} [s]</label>
        <input id={fromId} inputMode="decimal" value={fromText} onChange={(e) => setFromText(e.target.value)} />
        <label htmlFor={toId}>{t("plot.to")} [s]</label>
        <input id={toId} inputMode="decimal" value={toText} onChange={(e) => setToText(e.target.value)} />
        <button type="submit">{t("plot.apply")}</button>
        <button type="button" onClick={() => setWin(FULL_RECORD)} disabled={win.tStart === null && win.tEnd === null}>
          {t("plot.whole")}
        </button>
        <span className="muted">{t("plot.zoomHint")}</span>
      </form>
      <ProblemMessage error={error} compact />
      {plotError && <p className="bad">{plotError}</p>}
      <div
        ref={plotRef}
        className="plot"
        data-testid="timeseries-plot"
        role="img"
        aria-label={t("plot.aria", { channels: selected.join(", ") })}
      />
      <p className="muted preview-status" data-testid="preview-status" aria-live="polite">
        {loading
          ? t("common.loading")
          : preview
            ? t(preview.bucket_samples <= 1 ? "plot.statusRaw" : "plot.status", {
                from: formatQuantity(preview.t_start_s, "s", locale, { digits: 6 }),
                to: formatQuantity(preview.t_end_s, "s", locale, { digits: 6 }),
                bucket: formatNumber(preview.bucket_samples, locale),
                points: formatNumber(points, locale),
                requests: formatNumber(requests, locale),
              })
            : ""}
      </p>
    </section>
  );
}
