import { useMemo, useRef, useState } from "react";
import { api } from "../../api/http";
import type { AnalysisRead } from "../../api/types";
import {
  exportName,
  forBrowser,
  notAssessableCount,
  spectrumPanels,
  withAxisScale,
  withChannels,
  withNotAssessableShown,
  type Figure,
  type Scale,
} from "../../plots/figures";
import { formatNumber, formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { ExportImageButtons } from "../../plots/FigureView";
import { InteractivePlot } from "../../plots/InteractivePlot";
import { Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { Checkbox } from "./FormFields";
import { ChannelChecks, CsvLink, ScaleToggle } from "./controls";
import { LinesPanel } from "./LinesTable";

type Quantity = "psd" | "narrowband_rms" | "amplitude";

interface Summary {
  grid?: Record<string, number | string | null>;
  backgrounds?: number;
  snr_threshold_db?: number | null;
  run?: string;
  channels?: {
    name: string;
    unit: string;
    psd_unit: string;
    rms_total?: { value: number | null; unit: string };
    peak?: {
      frequency_hz: number;
      psd: { value: number | null; unit: string };
      narrowband_rms: { value: number | null; unit: string };
      amplitude: { value: number | null; unit: string };
    };
    assessable_fraction?: number;
  }[];
}

export async function fetchFigure(
  projectId: string,
  analysisId: string,
  query: {
    quantity?: string;
    channel?: string;
    max_points?: number;
    speed_index?: number;
    view?: "series" | "moving";
    wheel_fit_id?: string;
    wheel_fit_component?: string;
    order?: string;
  },
  signal?: AbortSignal,
): Promise<Figure> {
  const fig = await api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}/figure", {
    path: { project_id: projectId, analysis_id: analysisId },
    query,
    signal,
  });
  return fig as unknown as Figure;
}

/** A spectrum result: log-log PSD (or narrowband RMS, amplitude) per channel with its background. */
export function SpectrumResult({ projectId, analysis }: { projectId: string; analysis: AnalysisRead }) {
  const { t, locale } = useI18n();
  const summary = analysis.summary as Summary;
  const threshold = summary.snr_threshold_db ?? null;
  const [quantity, setQuantity] = useState<Quantity>("psd");
  const [xScale, setXScale] = useState<Scale>("log");
  const [shade, setShade] = useState(true);
  const allChannels = (summary.channels ?? []).map((c) => c.name);
  const [channels, setChannels] = useState<string[]>(allChannels);
  const plotRef = useRef<HTMLDivElement | null>(null);

  const figure = useLoad((signal) => fetchFigure(projectId, analysis.id, { quantity }, signal), [analysis.id, quantity]);
  // The server shades the bins that are not assessable (S/N under the threshold); the page shows or hides it.
  const shaded = figure.data ? notAssessableCount(figure.data) : 0;
  const shown = useMemo(() => {
    if (!figure.data) return null;
    let fig = withNotAssessableShown(forBrowser(figure.data), shade);
    fig = withChannels(fig, channels);
    // the value axis (linear, log, dB) is InteractivePlot's
    fig = withAxisScale(fig, "x", xScale);
    return fig;
  }, [figure.data, shade, channels, xScale]);

  const panels = figure.data ? spectrumPanels(figure.data) : [];
  const q = (k: Quantity) => t(`quantityLabel.${k}`);
  return (
    <>
      <section className="card" aria-labelledby="spectrum-plot-title">
        <div className="page-head">
          <h2 id="spectrum-plot-title">{t("spectrum.plotTitle", { quantity: q(quantity) })}</h2>
          <ExportImageButtons target={plotRef} filename={exportName(analysis.kind, summary.run, quantity)} testId="export-spectrum" />
        </div>
        <div className="plot-controls" role="group" aria-label={t("plot.display")}>
          <SelectField
            label={t("plot.quantity")}
            value={quantity}
            onChange={(v) => setQuantity(v as Quantity)}
            options={(["psd", "narrowband_rms", "amplitude"] as Quantity[]).map((k) => ({ value: k, label: q(k) }))}
          />
          <ScaleToggle label={t("plot.frequencyAxis")} value={xScale} onChange={setXScale} testId="x-scale" />
          {panels.length > 1 && (
            <ChannelChecks channels={panels.map((p) => ({ name: p.channel }))} value={channels} onChange={setChannels} legend={t("plot.channelsShown")} />
          )}
          {threshold !== null && (shaded > 0 || quantity === "amplitude") && (
            <Checkbox
              label={t("spectrum.shadeNotAssessable", { db: formatNumber(threshold, locale) })}
              checked={shade}
              onChange={setShade}
              disabled={shaded === 0}
              testId="shade-not-assessable"
            />
          )}
        </div>
        {summary.backgrounds ? (
          <p className="hint" data-testid="background-note">
            {t("spectrum.backgroundNote", { n: summary.backgrounds, db: formatNumber(threshold, locale) })}
          </p>
        ) : null}
        <ProblemMessage error={figure.error} compact />
        {!figure.data && figure.loading && <Loading />}
        <InteractivePlot
          figure={shown}
          testId="spectrum-plot"
          label={t("spectrum.aria", { quantity: q(quantity), channels: channels.join(", ") })}
          elementRef={plotRef}
        />
        <div className="actions">
          <CsvLink projectId={projectId} analysisId={analysis.id} table="spectrum" label={t("export.csv")} />
        </div>
      </section>
      <SpectrumSummary summary={summary} />
      <LinesPanel projectId={projectId} spectrum={analysis} />
    </>
  );
}

function SpectrumSummary({ summary }: { summary: Summary }) {
  const { t, label, locale } = useI18n();
  const g = summary.grid ?? {};
  const num = (v: unknown, unit: string, digits = 4) => formatQuantity(typeof v === "number" ? v : null, unit, locale, { digits });
  return (
    <section className="card" aria-labelledby="spectrum-summary-title">
      <h2 id="spectrum-summary-title">{t("spectrum.summary")}</h2>
      <p className="muted" data-testid="grid-summary">
        {t("spectrum.grid", {
          fs: num(g.fs_hz, "Hz"),
          df: num(g.df_hz, "Hz"),
          n: formatNumber(typeof g.n_segments === "number" ? g.n_segments : null, locale),
          window: label("window", typeof g.window === "string" ? g.window : null),
          overlap: num(typeof g.overlap === "number" ? g.overlap * 100 : null, "%", 3),
          accuracy: num(typeof g.normalised_random_error === "number" ? g.normalised_random_error * 100 : null, "%", 3),
        })}
      </p>
      <div className="table-wrap">
        <table data-testid="spectrum-summary">
          <thead>
            <tr>
              <th scope="col">{t("analysis.channel")}</th>
              <th scope="col" className="num">{t("spectrum.rmsTotal")}</th>
              <th scope="col" className="num">{t("spectrum.peakFrequency")} [Hz]</th>
              <th scope="col" className="num">{t("spectrum.peakPsd")}</th>
              <th scope="col" className="num">{t("spectrum.peakRms")}</th>
              <th scope="col" className="num">{t("spectrum.peakAmplitude")}</th>
              {summary.backgrounds ? <th scope="col" className="num">{t("spectrum.assessable")} [%]</th> : null}
            </tr>
          </thead>
          <tbody>
            {(summary.channels ?? []).map((c) => (
              <tr key={c.name}>
                <th scope="row">{c.name}</th>
                <td className="num">{num(c.rms_total?.value, `${c.unit} rms`)}</td>
                <td className="num">{num(c.peak?.frequency_hz, "")}</td>
                <td className="num">{num(c.peak?.psd.value, c.psd_unit)}</td>
                <td className="num">{num(c.peak?.narrowband_rms.value, `${c.unit} rms`)}</td>
                <td className="num">{num(c.peak?.amplitude.value, `${c.unit} 0-p`)}</td>
                {summary.backgrounds ? <td className="num">{num(c.assessable_fraction !== undefined ? c.assessable_fraction * 100 : null, "", 3)}</td> : null}
              </tr>
            ))}
          </tbody>
        </table>
      </div>
    </section>
  );
}
