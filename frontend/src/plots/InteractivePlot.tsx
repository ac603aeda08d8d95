/**
 * A line figure of the server with the tools of a measurement program (Testlab, Dewesoft): a crosshair
 * over all stacked panels with a readout of frequency and values with their units, the value axis
 * linear / log / dB (re 1 unit, stated on the axis), typed axis ranges, a harmonic cursor (click a line:
 * h·f₀ marked), a delta cursor (two clicks: Δf, Δvalue and the ratio in dB), the largest peaks with their
 * S/N against the local floor, and a note for every trace the server decimated. The math is cursors.ts,
 * the figure changes interaction.ts; this component holds the state and draws FigureView.
 */
import { useId, useMemo, useRef, useState, type MutableRefObject } from "react";
import { delta, findPeaks, harmonics } from "./cursors";
import { FigureView, type FigureEvents } from "./FigureView";
import type { Figure } from "./figures";
import {
  decimations,
  eventPoints,
  isPowerFigure,
  peakSources,
  valueScaleOf,
  withCrosshair,
  withDeltaMarks,
  withHarmonicMarks,
  withPeakMarks,
  withRange,
  withValueScale,
  xUnit,
  type CursorPoint,
  type Range,
  type ValueScale,
} from "./interaction";
import { formatNumber, formatQuantity } from "../format/units";
import { useI18n } from "../i18n/i18n";

type CursorMode = "off" | "harmonic" | "delta";

const PEAK_NEIGHBOURS = 10;

const parse = (s: string): number => (s.trim() === "" ? Number.NaN : Number(s.trim().replace(",", ".").replace("−", "-")));

export function InteractivePlot({
  figure,
  testId,
  label,
  elementRef,
  className,
  events,
}: {
  figure: Figure | null;
  testId: string;
  label: string;
  elementRef?: MutableRefObject<HTMLDivElement | null>;
  className?: string;
  events?: FigureEvents;
}) {
  const { t, locale } = useI18n();
  const name = useId();
  const [scaleChoice, setScaleChoice] = useState<ValueScale | null>(null);
  const [mode, setMode] = useState<CursorMode>("off");
  const [nText, setNText] = useState("10");
  const [f0, setF0] = useState<CursorPoint | null>(null);
  const [pair, setPair] = useState<{ A?: CursorPoint; B?: CursorPoint }>({});
  const [showPeaks, setShowPeaks] = useState(false);
  const [peakText, setPeakText] = useState("5");
  const [inputs, setInputs] = useState({ xMin: "", xMax: "", yMin: "", yMax: "" });
  const [ranges, setRanges] = useState<{ x: Range | null; y: Range | null }>({ x: null, y: null });
  const [rangeError, setRangeError] = useState(false);
  const [hover, setHover] = useState<CursorPoint[] | null>(null);

  const scale: ValueScale = scaleChoice ?? (figure ? valueScaleOf(figure) : "log");
  const power = figure ? isPowerFigure(figure) : true;
  const lineFigure = figure ? !figure.data.some((tr) => tr.type === "heatmap" || tr.type === "surface") : false;
  const nHarmonics = Math.min(Math.max(Math.floor(parse(nText)) || 0, 0), 50);
  const peakCount = Math.min(Math.max(Math.floor(parse(peakText)) || 0, 0), 20);

  const prepared = useMemo(() => {
    if (!figure) return null;
    let fig = withValueScale(figure, scale);
    if (lineFigure) fig = withCrosshair(fig);
    fig = withRange(fig, "x", ranges.x) ?? fig;
    fig = withRange(fig, "y", ranges.y) ?? fig;
    // a zoom of the user's survives a redraw (cursor marks) until the value scale changes
    return { data: fig.data, layout: { ...fig.layout, uirevision: scale } };
  }, [figure, scale, lineFigure, ranges]);

  const peaks = useMemo(() => {
    if (!prepared || !showPeaks || peakCount === 0) return [];
    return peakSources(prepared).map((s) => ({
      trace: s.trace,
      yref: s.yref,
      unit: s.unit,
      peaks: findPeaks(s.x, s.y, { count: peakCount, neighbours: PEAK_NEIGHBOURS, power, inDb: scale === "db" }),
    }));
  }, [prepared, showPeaks, peakCount, power, scale]);

  const xMax = useMemo(() => {
    if (!prepared) return Number.POSITIVE_INFINITY;
    let top = Number.NEGATIVE_INFINITY;
    for (const s of peakSources(prepared)) for (const v of s.x) if (v > top) top = v;
    return Number.isFinite(top) ? top : Number.POSITIVE_INFINITY;
  }, [prepared]);
  const marks = useMemo(() => (mode === "harmonic" && f0 ? harmonics(f0.x, nHarmonics, xMax) : []), [mode, f0, nHarmonics, xMax]);

  const shown = useMemo(() => {
    if (!prepared) return null;
    let fig = withHarmonicMarks(prepared, marks);
    fig = withDeltaMarks(fig, mode === "delta" ? pair : {});
    fig = withPeakMarks(fig, peaks);
    return fig;
  }, [prepared, marks, mode, pair, peaks]);
  const shownRef = useRef<Figure | null>(shown);
  shownRef.current = shown;

  const pickScale = (s: ValueScale) => {
    setScaleChoice(s);
    setPair({}); // the values were in the old scale's units
    setRanges((r) => ({ ...r, y: null }));
    setInputs((i) => ({ ...i, yMin: "", yMax: "" }));
  };

  const plotEvents: FigureEvents = {
    ...events,
    onClick: (e) => {
      events?.onClick?.(e);
      const fig = shownRef.current;
      if (!fig) return;
      const p = eventPoints(fig, e)[0];
      if (!p) return;
      if (mode === "harmonic") setF0(p);
      else if (mode === "delta") setPair((cur) => (!cur.A || cur.B ? { A: p } : { A: cur.A, B: p }));
    },
    onHover: (e) => {
      events?.onHover?.(e);
      const fig = shownRef.current;
      if (fig) setHover(eventPoints(fig, e));
    },
    onUnhover: (e) => {
      events?.onUnhover?.(e);
      setHover(null);
    },
  };

  const xu = figure ? xUnit(figure) : "Hz";
  const fx = (x: number) => formatQuantity(x, xu, locale, { digits: 5 });
  const fy = (y: number, unit: string) => formatQuantity(y, unit, locale, { digits: 4 });
  const applyRanges = () => {
    const pairOf = (lo: string, hi: string): Range | null | "bad" => {
      if (lo.trim() === "" && hi.trim() === "") return null;
      const r: Range = [parse(lo), parse(hi)];
      return Number.isFinite(r[0]) && Number.isFinite(r[1]) && r[0] < r[1] ? r : "bad";
    };
    const x = pairOf(inputs.xMin, inputs.xMax);
    const y = pairOf(inputs.yMin, inputs.yMax);
    const base = figure ? withValueScale(figure, scale) : null;
    const bad =
      x === "bad" || y === "bad" || (base && ((x && !withRange(base, "x", x)) || (y && !withRange(base, "y", y))));
    setRangeError(Boolean(bad));
    if (!bad) setRanges({ x: x, y: y });
  };
  const autoRanges = () => {
    setInputs({ xMin: "", xMax: "", yMin: "", yMax: "" });
    setRanges({ x: null, y: null });
    setRangeError(false);
  };
  const rangeInput = (key: keyof typeof inputs) => (
    <label className="field range-input">
      <span className="label">{t(`plotTools.${key}` as const)}</span>
      <input
        type="text"
        inputMode="decimal"
        maxLength={32}
        value={inputs[key]}
        onChange={(e) => setInputs((i) => ({ ...i, [key]: e.target.value }))}
        onKeyDown={(e) => e.key === "Enter" && applyRanges()}
        data-testid={`range-${key}`}
        aria-invalid={rangeError || undefined}
      />
    </label>
  );

  const notes = figure ? decimations(figure) : [];
  const d = pair.A && pair.B ? delta(pair.A, pair.B, { power, inDb: scale === "db" }) : null;
  const allPeaks = peaks.flatMap((tp) => tp.peaks.map((p) => ({ ...p, trace: tp.trace, unit: tp.unit })));

  return (
    <>
      {figure && lineFigure && (
        <div className="plot-tools" role="group" aria-label={t("plotTools.group")} data-testid={`${testId}-tools`}>
          <fieldset className="toggle" data-testid="y-scale" title={t("plotTools.dbHint")}>
            <legend>{t("plotTools.valueAxis")}</legend>
            {(["linear", "log", "db"] as ValueScale[]).map((s) => (
              <label key={s} className="check">
                <input type="radio" name={`${name}-scale`} value={s} checked={scale === s} onChange={() => pickScale(s)} />
                {s === "db" ? t("plotTools.db") : t(s === "log" ? "plot.log" : "plot.linear")}
              </label>
            ))}
          </fieldset>
          <fieldset className="toggle" data-testid="cursor-mode">
            <legend>{t("plotTools.cursor")}</legend>
            {(["off", "harmonic", "delta"] as CursorMode[]).map((m) => (
              <label key={m} className="check">
                <input type="radio" name={`${name}-cursor`} value={m} checked={mode === m} onChange={() => setMode(m)} />
                {t(m === "off" ? "plotTools.cursorOff" : m === "harmonic" ? "plotTools.harmonic" : "plotTools.delta")}
              </label>
            ))}
          </fieldset>
          {mode === "harmonic" && (
            <label className="field range-input">
              <span className="label">{t("plotTools.harmonicCount")}</span>
              <input type="text" inputMode="numeric" maxLength={2} value={nText} onChange={(e) => setNText(e.target.value)} data-testid="harmonic-count" />
            </label>
          )}
          <fieldset className="toggle">
            <legend>{t("plotTools.peaks")}</legend>
            <label className="check">
              <input type="checkbox" checked={showPeaks} onChange={(e) => setShowPeaks(e.target.checked)} data-testid="show-peaks" />
              {t("plotTools.peakCount")}
            </label>
            <input
              type="text"
              inputMode="numeric"
              maxLength={2}
              className="narrow"
              value={peakText}
              onChange={(e) => setPeakText(e.target.value)}
              aria-label={t("plotTools.peakCount")}
              data-testid="peak-count"
            />
          </fieldset>
          <fieldset className="ranges" data-testid="axis-ranges">
            <legend>{t("plotTools.ranges")}</legend>
            {rangeInput("xMin")}
            {rangeInput("xMax")}
            {rangeInput("yMin")}
            {rangeInput("yMax")}
            <button type="button" onClick={applyRanges} data-testid="range-apply">
              {t("plotTools.apply")}
            </button>
            <button type="button" onClick={autoRanges} data-testid="range-auto">
              {t("plotTools.auto")}
            </button>
          </fieldset>
        </div>
      )}
      {rangeError && (
        <p className="bad" role="alert" data-testid="range-error">
          {t("plotTools.badRange")}
        </p>
      )}
      {figure && lineFigure && (
        <p className="readout" data-testid="plot-readout" aria-live="polite">
          {hover && hover.length > 0 ? (
            <>
              <b>{fx(hover[0].x)}</b>
              {hover.map((p, i) => (
                <span key={`${p.trace}-${i}`}>
                  {" · "}
                  {p.trace}: {fy(p.y, p.unit)}
                </span>
              ))}
            </>
          ) : (
            <span className="muted">{t("plotTools.readoutHint")}</span>
          )}
        </p>
      )}
      {mode === "harmonic" && (
        <p className="hint cursor-readout" data-testid="harmonic-readout">
          {f0 && marks.length > 0
            ? t("plotTools.harmonicReadout", { f0: fx(f0.x), trace: f0.trace, n: marks.length, top: fx(marks[marks.length - 1].freq) })
            : t("plotTools.harmonicHint")}
          {f0 && (
            <button type="button" className="link" onClick={() => setF0(null)} data-testid="harmonic-clear">
              {t("plotTools.clear")}
            </button>
          )}
        </p>
      )}
      {mode === "delta" && (
        <p className="hint cursor-readout" data-testid="delta-readout">
          {d
            ? t("plotTools.deltaReadout", {
                dx: formatQuantity(d.dx, xu, locale, { digits: 5 }),
                dy: scale === "db" ? `${formatNumber(d.dy, locale, { digits: 4 })} dB` : fy(d.dy, pair.B!.unit),
                db: Number.isFinite(d.db) ? `${formatNumber(d.db, locale, { digits: 4 })} dB` : "—",
              })
            : pair.A
              ? t("plotTools.deltaA", { x: fx(pair.A.x), y: fy(pair.A.y, pair.A.unit), trace: pair.A.trace })
              : t("plotTools.deltaHint")}
          {pair.A && (
            <button type="button" className="link" onClick={() => setPair({})} data-testid="delta-clear">
              {t("plotTools.clear")}
            </button>
          )}
        </p>
      )}
      <FigureView figure={shown} testId={testId} label={label} elementRef={elementRef} className={className} events={plotEvents} />
      {notes.length > 0 && (
        <p className="hint" data-testid="decimation-note">
          {notes.map((n, i) => (
            <span key={`${n.trace}-${i}`} className="decimation">
              {t("plotTools.decimated", { trace: n.trace, shown: formatNumber(n.shown, locale), original: formatNumber(n.original, locale) })}{" "}
            </span>
          ))}
        </p>
      )}
      {showPeaks && allPeaks.length > 0 && (
        <div className="table-wrap">
          <table data-testid="peak-table">
            <caption>{t("plotTools.peakTable")}</caption>
            <thead>
              <tr>
                <th scope="col">{t("plotTools.peakLabel")}</th>
                <th scope="col">{t("plotTools.peakTrace")}</th>
                <th scope="col" className="num">
                  {t("plotTools.peakFrequency")} [{xu}]
                </th>
                <th scope="col" className="num">
                  {t("plotTools.peakValue")}
                </th>
                <th scope="col" className="num">
                  {t("plotTools.peakFloor")}
                </th>
                <th scope="col" className="num">
                  {t("plotTools.peakSnr")}
                </th>
              </tr>
            </thead>
            <tbody>
              {allPeaks.map((p) => (
                <tr key={`${p.trace}-${p.label}`}>
                  <th scope="row">{p.label}</th>
                  <td>{p.trace}</td>
                  <td className="num">{formatNumber(p.x, locale, { digits: 6 })}</td>
                  <td className="num">{fy(p.y, p.unit)}</td>
                  <td className="num">{fy(p.floor, p.unit)}</td>
                  <td className="num">{formatNumber(p.snrDb, locale, { digits: 3 })}</td>
                </tr>
              ))}
            </tbody>
          </table>
          <p className="hint">{t("plotTools.peakNote", { n: PEAK_NEIGHBOURS })}</p>
        </div>
      )}
    </>
  );
}
