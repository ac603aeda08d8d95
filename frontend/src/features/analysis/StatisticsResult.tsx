import { useMemo, useRef, useState } from "react";
import type { AnalysisRead } from "../../api/types";
import { exportName, forBrowser } from "./figures";
import { formatNumber, formatQuantity, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { CsvLink } from "./controls";
import { fetchFigure } from "./SpectrumResult";

const STAT_FIELDS = ["mean", "sigma_set", "sigma_time", "three_sigma", "rms", "time_rate_value", "zero_to_peak", "peak_to_peak"] as const;

interface StatisticsSummary {
  run?: string;
  sigma_form?: string;
  time_rate_fraction?: number;
  spike_method?: string;
  moving?: { window_s: number; step_s: number } | null;
  channels?: ({ name: string; unit: string; n_samples: number; n_spikes_excluded?: number; moving_max?: Record<string, { value: number | null; unit: string }> } & Record<
    string,
    unknown
  >)[];
}

/**
 * A statistics result (table 6.3.4-1): the server's figures of one channel — the analysed series with the
 * stored mean, ±σ / ±3σ bands and time-rate value (``…/figure?view=series``), and the moving-window
 * statistics (``view=moving``) when the result has them — and the numbers of every channel.
 */
export function StatisticsResult({ projectId, analysis }: { projectId: string; analysis: AnalysisRead }) {
  const { t } = useI18n();
  const s = analysis.summary as StatisticsSummary;
  const channels = s.channels ?? [];
  const [channel, setChannel] = useState(channels[0]?.name ?? "");
  const seriesRef = useRef<HTMLDivElement | null>(null);
  const movingRef = useRef<HTMLDivElement | null>(null);
  const series = useLoad(
    (signal) => fetchFigure(projectId, analysis.id, { channel: channel || undefined, view: "series" }, signal),
    [analysis.id, channel],
  );
  const moving = useLoad(
    (signal) => (s.moving ? fetchFigure(projectId, analysis.id, { channel: channel || undefined, view: "moving" }, signal) : Promise.resolve(null)),
    [analysis.id, channel, Boolean(s.moving)],
  );
  const seriesShown = useMemo(() => (series.data ? forBrowser(series.data) : null), [series.data]);
  const movingShown = useMemo(() => (moving.data ? forBrowser(moving.data) : null), [moving.data]);
  return (
    <>
      <section className="card" aria-labelledby="stats-plot-title">
        <div className="page-head">
          <h2 id="stats-plot-title">{t("statistics.plotTitle", { channel })}</h2>
          <ExportImageButtons target={seriesRef} filename={exportName("statistics", s.run, channel)} testId="export-statistics" />
        </div>
        <div className="plot-controls" role="group" aria-label={t("plot.display")}>
          <SelectField
            label={t("analysis.channel")}
            value={channel}
            onChange={setChannel}
            options={channels.map((c) => ({ value: c.name, label: `${c.name} [${prettyUnit(c.unit)}]` }))}
            data-testid="statistics-channel"
          />
        </div>
        <p className="hint">{t("statistics.plotHint")}</p>
        <ProblemMessage error={series.error} compact />
        {!series.data && series.loading && <Loading />}
        <FigureView figure={seriesShown} testId="statistics-plot" label={t("statistics.plotAria", { channel })} elementRef={seriesRef} />
        {s.moving && (
          <>
            <div className="page-head">
              <h3 id="stats-moving-plot-title">{t("statistics.movingTitle", { channel })}</h3>
              <ExportImageButtons target={movingRef} filename={exportName("statistics-moving", s.run, channel)} testId="export-statistics-moving" />
            </div>
            <ProblemMessage error={moving.error} compact />
            {!moving.data && moving.loading && <Loading />}
            <FigureView figure={movingShown} testId="statistics-moving-plot" label={t("statistics.movingAria", { channel })} elementRef={movingRef} />
          </>
        )}
      </section>
      <StatisticsTables projectId={projectId} analysis={analysis} summary={s} />
    </>
  );
}

function StatisticsTables({ projectId, analysis, summary: s }: { projectId: string; analysis: AnalysisRead; summary: StatisticsSummary }) {
  const { t, locale } = useI18n();
  const value = (c: Record<string, unknown>, f: string) => {
    const q = c[f] as { value: number | null; unit: string } | undefined;
    return formatQuantity(q?.value, q?.unit ?? "", locale, { digits: 5 });
  };
  return (
    <section className="card" aria-labelledby="stats-title">
      <h2 id="stats-title">{t("statistics.title")}</h2>
      <p className="muted">
        {t("statistics.lead", {
          sigma: t(s.sigma_form === "set" ? "analysis.sigma.set" : "analysis.sigma.timeSeries"),
          rate: formatQuantity((s.time_rate_fraction ?? 0.997) * 100, "%", locale),
          spikes: s.spike_method ?? "none",
        })}
      </p>
      <div className="table-wrap">
        <table data-testid="statistics-table">
          <thead>
            <tr>
              <th scope="col">{t("analysis.channel")}</th>
              {STAT_FIELDS.map((f) => (
                <th key={f} scope="col" className="num">
                  {t(`stat.${f}`)}
                </th>
              ))}
              <th scope="col" className="num">{t("statistics.samples")}</th>
            </tr>
          </thead>
          <tbody>
            {(s.channels ?? []).map((c) => (
              <tr key={c.name}>
                <th scope="row">{c.name}</th>
                {STAT_FIELDS.map((f) => (
                  <td key={f} className="num">
                    {value(c, f)}
                  </td>
                ))}
                <td className="num">{formatNumber(c.n_samples, locale, { digits: 21 })}</td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
      {s.moving && (
        <>
          <h3>{t("statistics.moving", { window: formatQuantity(s.moving.window_s, "s", locale), step: formatQuantity(s.moving.step_s, "s", locale) })}</h3>
          <div className="table-wrap">
            <table data-testid="statistics-moving">
              <thead>
                <tr>
                  <th scope="col">{t("analysis.channel")}</th>
                  <th scope="col" className="num">{t("stat.rms")} max</th>
                  <th scope="col" className="num">{t("stat.zero_to_peak")} max</th>
                  <th scope="col" className="num">{t("stat.peak_to_peak")} max</th>
                </tr>
              </thead>
              <tbody>
                {(s.channels ?? []).map((c) => (
                  <tr key={c.name}>
                    <th scope="row">{c.name}</th>
                    {(["rms", "zero_to_peak", "peak_to_peak"] as const).map((f) => (
                      <td key={f} className="num">
                        {formatQuantity(c.moving_max?.[f]?.value, c.moving_max?.[f]?.unit ?? "", locale, { digits: 5 })}
                      </td>
                    ))}
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
        </>
      )}
      <div className="actions">
        <CsvLink projectId={projectId} analysisId={analysis.id} table="whole" label={t("export.csvWhole")} />
        {s.moving && <CsvLink projectId={projectId} analysisId={analysis.id} table="moving" label={t("export.csvMoving")} />}
      </div>
    </section>
  );
}
