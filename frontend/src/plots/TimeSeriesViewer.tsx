import { useEffect, useId, useMemo, useRef, useState, type FormEvent } from "react";
import { api } from "../api/http";
import type { RecordingRead } from "../api/types";
import { exportName, forBrowser, type Figure } from "./figures";
import { formatNumber, formatQuantity, parseNumber } from "../format/units";
import { useI18n } from "../i18n/i18n";
import { ProblemMessage } from "../ui/common";
import { ExportImageButtons, FigureView } from "./FigureView";
import {
  FULL_RECORD,
  clampWindow,
  figureQuery,
  sameWindow,
  shownWindow,
  windowFromRelayout,
  withTimeRange,
  type RecordBounds,
  type TimeWindow,
} from "./timeseries";

/** Wait this long after the last zoom / pan step before asking the server (a drag fires several). */
const ZOOM_DEBOUNCE_MS = 150;

/**
 * A recording's time series: the server's standard figure of a window (``GET …/recordings/{id}/figure``,
 * min/max envelopes, one panel per unit), drawn as it comes. Zooming (drag, double click to reset, or the
 * From/To fields) asks the server for the new window, decimated again; the browser never receives the
 * whole record and builds no figure of its own.
 */
export function TimeSeriesViewer({ projectId, recording }: { projectId: string; recording: RecordingRead }) {
  const { t, locale, lang } = useI18n();
  const bounds: RecordBounds = { start: recording.t0_s, end: recording.t0_s + recording.duration_s };
  const allNames = recording.channels.map((c) => c.name);
  const [selected, setSelected] = useState<string[]>(allNames);
  const [win, setWin] = useState<TimeWindow>(FULL_RECORD);
  const [figure, setFigure] = useState<Figure | null>(null);
  const [error, setError] = useState<unknown>(null);
  const [loading, setLoading] = useState(false);
  const [requests, setRequests] = useState(0);
  const plotRef = useRef<HTMLDivElement | null>(null);
  const winRef = useRef(win);
  winRef.current = win;
  const boundsRef = useRef(bounds);
  boundsRef.current = bounds;
  const debounce = useRef<number | undefined>(undefined);
  const [fromText, setFromText] = useState("");
  const [toText, setToText] = useState("");
  const fromId = useId();
  const toId = useId();

  // Ask the server for the window's figure (a newer request cancels an older one).
  useEffect(() => {
    if (selected.length === 0) {
      setFigure(null);
      return;
    }
    const ctl = new AbortController();
    const width = plotRef.current?.clientWidth || 1000;
    const query = figureQuery(win, selected.length === allNames.length ? null : selected, width);
    setLoading(true);
    setError(null);
    api("get", "/api/v1/projects/{project_id}/recordings/{recording_id}/figure", {
      path: { project_id: projectId, recording_id: recording.id },
      query,
      signal: ctl.signal,
    })
      .then((fig) => {
        setFigure(fig as unknown as Figure);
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
  }, [win, selected.join("\n"), recording.id, lang]);

  // Keep the From/To fields on the shown window.
  useEffect(() => {
    setFromText(formatNumber(win.tStart ?? bounds.start, "en", { digits: 8 }).replace(/,/g, ""));
    setToText(formatNumber(win.tEnd ?? bounds.end, "en", { digits: 8 }).replace(/,/g, ""));
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [win, recording.id]);

  useEffect(() => () => window.clearTimeout(debounce.current), []);

  // The server's figure, the width following the page, the time axis held on the window asked for.
  const shown = useMemo(() => (figure ? withTimeRange(forBrowser(figure), winRef.current, boundsRef.current) : null), [figure]);
  const events = {
    onRelayout: (ev: Record<string, unknown>) => {
      const next = windowFromRelayout(ev, boundsRef.current);
      if (!next || sameWindow(next, winRef.current, boundsRef.current)) return;
      window.clearTimeout(debounce.current);
      debounce.current = window.setTimeout(() => setWin(next), ZOOM_DEBOUNCE_MS);
    },
  };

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

  const status = figure ? shownWindow(figure) : null;
  return (
    <section className="card viewer" aria-labelledby="viewer-title" data-testid="timeseries-viewer">
      <div className="page-head">
        <h2 id="viewer-title">{t("plot.title")}</h2>
        <ExportImageButtons target={plotRef} filename={exportName(recording.original_filename.replace(/\.[^.]+$/, ""))} testId="export-timeseries" />
      </div>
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
      {selected.length > 0 && (
        <FigureView
          figure={shown}
          testId="timeseries-plot"
          label={t("plot.aria", { channels: selected.join(", ") })}
          events={events}
          elementRef={plotRef}
          className="plot figure figure-timeseries"
        />
      )}
      <p className="muted preview-status" data-testid="preview-status" aria-live="polite">
        {loading
          ? t("common.loading")
          : status
            ? t(status.bucketSamples <= 1 ? "plot.statusRaw" : "plot.status", {
                from: formatQuantity(status.from, "s", locale, { digits: 6 }),
                to: formatQuantity(status.to, "s", locale, { digits: 6 }),
                bucket: formatNumber(status.bucketSamples, locale),
                points: formatNumber(status.points, locale),
                requests: formatNumber(requests, locale),
              })
            : ""}
      </p>
    </section>
  );
}
