import { useMemo, useRef, useState } from "react";
import type { AnalysisRead } from "../../api/types";
import {
  asSurface,
  exportName,
  forBrowser,
  orderLines,
  rowOfClick,
  speedUnit,
  waterfallSpeeds,
  withAxisScale,
  withOrderLines,
  type Scale,
} from "../../plots/figures";
import { rpmToRadS } from "./params";
import { formatNumber, formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { InteractivePlot } from "../../plots/InteractivePlot";
import { Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { FittedModesPicker } from "../dynamics/FittedModesPicker";
import { fittedModeCount, modeChoiceFromQuery, modeQuery, type ModeChoice } from "../dynamics/wheelFit";
import { keepInQuery } from "../dynamics/keepInQuery";
import { CsvLink, ScaleToggle } from "./controls";
import { fetchFigure } from "./SpectrumResult";

type Quantity = "narrowband_rms" | "psd";
type View = "map" | "surface";

interface WaterfallSummary {
  speeds_rpm?: number[];
  rows?: string[];
  order_lines?: string[];
  grid?: Record<string, number | string | null>;
  channels?: { name: string; unit: string; max_narrowband_rms?: { value: number | null; unit: string; speed_rpm: number; frequency_hz: number } }[];
}

/**
 * A waterfall: speed × frequency heatmap of one channel with its order lines (1N, 2N …, cage, ball pass),
 * each shown or hidden by a checkbox driven by the traces' meta; a click on a speed row (or the speed
 * picker) asks the server for that speed's spectrum (``…/figure?speed_index=``: the stored spectrum of the
 * row, order frequencies marked) and draws it; the markers of hidden order lines are greyed out.
 */
export function WaterfallResult({ projectId, analysis }: { projectId: string; analysis: AnalysisRead }) {
  const { t, locale } = useI18n();
  const summary = analysis.summary as WaterfallSummary;
  const channels = summary.channels ?? [];
  const [channel, setChannel] = useState(channels[0]?.name ?? "");
  const [quantity, setQuantity] = useState<Quantity>("narrowband_rms");
  const [xScale, setXScale] = useState<Scale>("linear");
  const [hidden, setHidden] = useState<Set<string>>(new Set());
  const [row, setRow] = useState<number | null>(null);
  const [sliceX, setSliceX] = useState<Scale>("log");
  const [view, setView] = useState<View>("map");
  const [cutOrder, setCutOrder] = useState<string>("");
  const cutRef = useRef<HTMLDivElement | null>(null);
  const [modes, setModes] = useState<ModeChoice>(() => modeChoiceFromQuery(new URLSearchParams(window.location.search)));
  const plotRef = useRef<HTMLDivElement | null>(null);
  const sliceRef = useRef<HTMLDivElement | null>(null);
  const pickModes = (choice: ModeChoice) => {
    setModes(choice);
    keepInQuery(choice);
  };

  const figure = useLoad(
    (signal) => fetchFigure(projectId, analysis.id, { channel: channel || undefined, quantity, ...modeQuery(modes) }, signal),
    [analysis.id, channel, quantity, modes.fitId, modes.component],
  );
  const modeLines = fittedModeCount(figure.data);
  const lines = figure.data ? orderLines(figure.data) : [];
  const shown = useMemo(() => {
    if (!figure.data) return null;
    const fig = withAxisScale(withOrderLines(forBrowser(figure.data), (label) => !hidden.has(label)), "x", xScale);
    return view === "surface" ? asSurface(fig) : fig;
  }, [figure.data, hidden, xScale, view]);
  const speeds = figure.data ? waterfallSpeeds(figure.data) : [];
  const unit = figure.data ? speedUnit(figure.data) : "rpm";
  const sliceFigure = useLoad(
    (signal) =>
      row === null
        ? Promise.resolve(null)
        : fetchFigure(projectId, analysis.id, { channel: channel || undefined, quantity, speed_index: row }, signal),
    [analysis.id, channel, quantity, row],
  );
  // Redrawn when the server's figure of the row arrives (not when the row is picked: the last one stays
  // on screen until then), and on the page's own changes (order lines shown, axis scales).
  const drawnSlice = useMemo(() => {
    if (!sliceFigure.data) return null;
    const fig = withOrderLines(forBrowser(sliceFigure.data), (label) => !hidden.has(label));
    return withAxisScale(fig, "x", sliceX); // the value axis (linear, log, dB) is InteractivePlot's
  }, [sliceFigure.data, hidden, sliceX]);
  const slice = row === null ? null : drawnSlice;
  // The order cut: one order's RMS against speed, computed on the server from the stored PSD.
  const cutFigure = useLoad(
    (signal) =>
      cutOrder === "" ? Promise.resolve(null) : fetchFigure(projectId, analysis.id, { channel: channel || undefined, order: cutOrder }, signal),
    [analysis.id, channel, cutOrder],
  );
  const cut = useMemo(() => (cutOrder !== "" && cutFigure.data ? forBrowser(cutFigure.data) : null), [cutFigure.data, cutOrder]);

  const toggle = (label: string, on: boolean) =>
    setHidden((h) => {
      const next = new Set(h);
      if (on) next.delete(label);
      else next.add(label);
      return next;
    });
  const setAll = (on: boolean) => setHidden(on ? new Set() : new Set(lines.map((l) => l.label)));

  const events = {
    onClick: (e: Record<string, unknown>) => {
      const clicked = rowOfClick(e, speeds);
      if (clicked !== null) setRow(clicked);
    },
    onLegendClick: (e: Record<string, unknown>) => {
      const index = Number(e.curveNumber);
      const line = lines.find((l) => l.index === index);
      if (line) toggle(line.label, hidden.has(line.label));
      return false; // the checkboxes are the one source of truth
    },
  };

  const q = (k: Quantity) => t(`quantityLabel.${k}`);
  const runName = (i: number) => summary.rows?.[i] ?? "";
  return (
    <>
      <section className="card" aria-labelledby="waterfall-plot-title">
        <div className="page-head">
          <h2 id="waterfall-plot-title">{t("waterfall.plotTitle", { channel, quantity: q(quantity) })}</h2>
          <ExportImageButtons target={plotRef} filename={exportName("waterfall", channel, quantity)} testId="export-waterfall" />
        </div>
        <div className="plot-controls" role="group" aria-label={t("plot.display")}>
          <SelectField
            label={t("analysis.channel")}
            value={channel}
            onChange={(v) => setChannel(v)}
            options={channels.map((c) => ({ value: c.name, label: `${c.name} [${c.unit}]` }))}
            data-testid="waterfall-channel"
          />
          <SelectField
            label={t("plot.quantity")}
            value={quantity}
            onChange={(v) => setQuantity(v as Quantity)}
            options={(["narrowband_rms", "psd"] as Quantity[]).map((k) => ({ value: k, label: q(k) }))}
          />
          <ScaleToggle label={t("plot.frequencyAxis")} value={xScale} onChange={setXScale} testId="x-scale" />
          <fieldset className="toggle" data-testid="waterfall-view">
            <legend>{t("waterfall.view")}</legend>
            {(["map", "surface"] as View[]).map((v) => (
              <label key={v} className="check">
                <input type="radio" name="waterfall-view" value={v} checked={view === v} onChange={() => setView(v)} />
                {t(v === "map" ? "waterfall.viewMap" : "waterfall.view3d")}
              </label>
            ))}
          </fieldset>
        </div>
        <FittedModesPicker
          projectId={projectId}
          equipmentId={analysis.equipment_id}
          value={modes}
          onChange={pickModes}
          preferredComponent={channel}
        />
        {modes.fitId && figure.data && (
          <p className="hint" data-testid="fitted-modes-shown">
            {t("modes.drawn", { n: formatNumber(modeLines, locale) })}
          </p>
        )}
        {lines.length > 0 && (
          <fieldset className="channel-picker order-lines" data-testid="order-lines">
            <legend>{t("waterfall.orderLines")}</legend>
            {lines.map((l) => (
              <label key={l.label} className="check" title={t("waterfall.orderTitle", { order: formatNumber(l.order, locale, { digits: 5 }) })}>
                <input type="checkbox" checked={!hidden.has(l.label)} onChange={(e) => toggle(l.label, e.target.checked)} data-order={l.label} />
                {l.label}
                <span className="muted"> (h = {formatNumber(l.order, locale, { digits: 4 })})</span>
              </label>
            ))}
            <span className="order-all">
              <button type="button" onClick={() => setAll(true)}>
                {t("waterfall.allOn")}
              </button>
              <button type="button" onClick={() => setAll(false)}>
                {t("waterfall.allOff")}
              </button>
            </span>
          </fieldset>
        )}
        <ProblemMessage error={figure.error} compact />
        {!figure.data && figure.loading && <Loading />}
        <p className="hint">{t(view === "surface" ? "waterfall.surfaceNote" : "waterfall.clickHint")}</p>
        <FigureView
          figure={shown}
          testId="waterfall-plot"
          label={t("waterfall.aria", { channel })}
          events={events}
          elementRef={plotRef}
          className="plot figure figure-waterfall"
        />
        <div className="actions">
          <CsvLink projectId={projectId} analysisId={analysis.id} table="waterfall" label={t("export.csv")} />
          <CsvLink projectId={projectId} analysisId={analysis.id} table="rows" label={t("export.csvRows")} />
        </div>
      </section>
      <section className="card" aria-labelledby="slice-title" data-testid="slice-section">
        <div className="page-head">
          <h2 id="slice-title">{t("waterfall.sliceHeading")}</h2>
          {slice && <ExportImageButtons target={sliceRef} filename={exportName("waterfall", channel, `${speeds[row!]}${unit}`)} testId="export-slice" />}
        </div>
        <div className="plot-controls">
          <SelectField
            label={t("waterfall.speed", { unit })}
            value={row === null ? "" : String(row)}
            onChange={(v) => setRow(v === "" ? null : Number(v))}
            options={[
              { value: "", label: t("waterfall.pickSpeed") },
              ...speeds.map((s, i) => ({
                value: String(i),
                label: `${formatQuantity(s, unit, locale, { digits: 5 })}${runName(i) && !sameSpeedName(runName(i), s) ? ` · ${runName(i)}` : ""}`,
              })),
            ]}
            data-testid="slice-speed"
          />
          {slice && <ScaleToggle label={t("plot.frequencyAxis")} value={sliceX} onChange={setSliceX} />}
        </div>
        <ProblemMessage error={sliceFigure.error} compact />
        {row !== null && !slice && sliceFigure.loading && <Loading />}
        {slice ? (
          <>
            <InteractivePlot
              figure={slice}
              testId="waterfall-slice"
              label={t("waterfall.sliceAria", { channel, speed: formatQuantity(speeds[row!], unit, locale) })}
              elementRef={sliceRef}
              className="plot figure figure-slice"
            />
            <p className="hint">{t("waterfall.sliceNote")}</p>
          </>
        ) : (
          <p className="muted">{t("waterfall.noSlice")}</p>
        )}
      </section>
      <section className="card" aria-labelledby="cut-title" data-testid="order-cut-section">
        <div className="page-head">
          <h2 id="cut-title">{t("waterfall.cutHeading")}</h2>
          {cut && <ExportImageButtons target={cutRef} filename={exportName("order-cut", channel, cutOrder)} testId="export-order-cut" />}
        </div>
        <div className="plot-controls">
          <SelectField
            label={t("waterfall.cutOrder")}
            value={cutOrder}
            onChange={setCutOrder}
            options={[{ value: "", label: t("waterfall.cutPick") }, ...lines.map((l) => ({ value: l.label, label: `${l.label} (h = ${formatNumber(l.order, locale, { digits: 4 })})` }))]}
            data-testid="order-cut-order"
          />
        </div>
        <ProblemMessage error={cutFigure.error} compact />
        {cutOrder !== "" && !cut && cutFigure.loading && <Loading />}
        {cut ? (
          <>
            <InteractivePlot
              figure={cut}
              testId="order-cut-plot"
              label={t("waterfall.cutAria", { channel, order: cutOrder })}
              elementRef={cutRef}
              className="plot figure figure-slice"
            />
            <p className="hint">{t("waterfall.cutNote")}</p>
          </>
        ) : (
          <p className="muted">{t("waterfall.cutNone")}</p>
        )}
      </section>
      <WaterfallSummaryCard summary={summary} />
    </>
  );
}

/** A row named after its speed ("2500 rpm") needs no second mention of it. */
function sameSpeedName(name: string, speed: number): boolean {
  return name.replace(/[^\d.]/g, "") === String(Math.round(speed));
}

function WaterfallSummaryCard({ summary }: { summary: WaterfallSummary }) {
  const { t, label, locale } = useI18n();
  const g = summary.grid ?? {};
  return (
    <section className="card" aria-labelledby="wf-summary-title">
      <h2 id="wf-summary-title">{t("waterfall.summary")}</h2>
      <p className="muted">
        {t("waterfall.grid", {
          n: formatNumber(summary.speeds_rpm?.length ?? 0, locale),
          fs: formatQuantity(typeof g.fs_hz === "number" ? g.fs_hz : null, "Hz", locale),
          df: formatQuantity(typeof g.df_hz === "number" ? g.df_hz : null, "Hz", locale),
          window: label("window", typeof g.window === "string" ? g.window : null),
        })}
      </p>
      <div className="table-wrap">
        <table data-testid="waterfall-max">
          <thead>
            <tr>
              <th scope="col">{t("analysis.channel")}</th>
              <th scope="col" className="num">{t("waterfall.maxRms")}</th>
              <th scope="col" className="num">{t("run.speed")} [rpm]</th>
              <th scope="col" className="num">Ω [rad/s]</th>
              <th scope="col" className="num">{t("lines.frequency")} [Hz]</th>
            </tr>
          </thead>
          <tbody>
            {(summary.channels ?? []).map((c) => (
              <tr key={c.name}>
                <th scope="row">{c.name}</th>
                <td className="num">{formatQuantity(c.max_narrowband_rms?.value, `${c.unit} rms`, locale, { digits: 4 })}</td>
                <td className="num">{formatNumber(c.max_narrowband_rms?.speed_rpm, locale, { digits: 5 })}</td>
                <td className="num">
                  {formatNumber(c.max_narrowband_rms ? rpmToRadS(c.max_narrowband_rms.speed_rpm) : null, locale, { digits: 5 })}
                </td>
                <td className="num">{formatNumber(c.max_narrowband_rms?.frequency_hz, locale, { digits: 6 })}</td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
    </section>
  );
}
