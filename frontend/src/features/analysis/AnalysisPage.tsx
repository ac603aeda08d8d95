import { fieldWithUnit } from "../../i18n/labels";
import { useMemo, useRef, useState, type ReactNode } from "react";
import { api, downloadUrl } from "../../api/http";
import type { AnalysisRead } from "../../api/types";
import { axisScale, exportName, forBrowser, withAxisScale, type Figure, type Scale } from "../../plots/figures";
import { formatBytes, formatDateTime, formatQuantity, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { canRunAnalysis } from "../../permissions";
import { canWriteModel } from "../models/permissions";
import { Link, routePath, withQuery } from "../../router";
import { useSession } from "../../session";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { usePlotlyPreload } from "../../plots/plotly";
import { ProjectBreadcrumbs, Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { CsvLink, ScaleToggle } from "./controls";
import { LinesTable } from "./LinesTable";
import { SpectrumResult, fetchFigure } from "./SpectrumResult";
import { StatisticsResult } from "./StatisticsResult";
import { WaterfallResult } from "./WaterfallResult";
import { ComplianceOfSubject } from "../compliance/ComplianceOfSubject";
import { asText } from "../../format/text";

/** An analysis result: what was computed from what, its plots and tables, and their export. */
export function AnalysisPage({ projectId, analysisId }: { projectId: string; analysisId: string }) {
  const { t, locale } = useI18n();
  const { me } = useSession();
  usePlotlyPreload(); // with the result's request, not after its figures arrive
  const loaded = useLoad(
    async (signal) => {
      const analysis = await api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", {
        path: { project_id: projectId, analysis_id: analysisId },
        signal,
      });
      const resolved = analysis.resolved as { run_id?: string; runs?: { run_id: string }[] };
      const runId = resolved.run_id ?? resolved.runs?.[0]?.run_id ?? null;
      const [equipment, project, run] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: analysis.equipment_id }, signal }),
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        runId
          ? api("get", "/api/v1/projects/{project_id}/runs/{run_id}", { path: { project_id: projectId, run_id: runId }, signal }).catch(() => null)
          : Promise.resolve(null),
      ]);
      // A waterfall's result is titled as its form was ("Waterfall of <campaign>"): the campaign of its runs.
      const campaign =
        analysis.kind === "waterfall" && run
          ? await api("get", "/api/v1/projects/{project_id}/campaigns/{campaign_id}", {
              path: { project_id: projectId, campaign_id: run.campaign_id },
              signal,
            }).catch(() => null)
          : null;
      return { analysis, equipment, project, run, campaign };
    },
    [analysisId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { analysis, equipment, project, run, campaign } = loaded.data;
  const kind = analysis.kind;
  const summary = analysis.summary as { run?: string };
  const kindLabel = t(`analysisKind.${kind}` as MessageKey);
  const title =
    kind === "waterfall"
      ? campaign
        ? t("waterfall.title", { campaign: campaign.name })
        : t("analysis.resultTitleWaterfall", { kind: kindLabel, equipment: equipment.name })
      : t("analysis.resultTitle", { kind: kindLabel, run: summary.run ?? run?.name ?? "" });
  const canRun = canRunAnalysis(me, projectId, analysis.organisation_id);
  const canBuildModel = ["lines", "spectrum", "statistics", "waterfall"].includes(kind) && canWriteModel(me, projectId, analysis.organisation_id);
  const again =
    !canRun || !run
      ? null
      : kind === "waterfall"
        ? withQuery(routePath({ name: "waterfallForm", projectId, campaignId: run.campaign_id }), { from: analysis.id })
        : kind === "transfer"
          ? null
          : withQuery(routePath({ name: "analyse", projectId, runId: run.id }), { from: analysis.id });
  let body: ReactNode;
  if (kind === "spectrum") body = <SpectrumResult projectId={projectId} analysis={analysis} />;
  else if (kind === "waterfall") body = <WaterfallResult projectId={projectId} analysis={analysis} />;
  else if (kind === "lines") body = <LinesResult projectId={projectId} analysis={analysis} />;
  else if (kind === "spectrogram") body = <SpectrogramResult projectId={projectId} analysis={analysis} />;
  else if (kind === "statistics") body = <StatisticsResult projectId={projectId} analysis={analysis} />;
  else body = <p className="muted">{t("analysis.noView")}</p>;
  return (
    <section aria-labelledby="result-title" data-testid={`analysis-${kind}`}>
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          ...(run && kind !== "waterfall" ? [{ label: run.name, to: routePath({ name: "run", projectId, runId: run.id }) }] : []),
          { label: kindLabel },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="result-title">{title}</h1>
          <p className="muted">
            {t("analysis.resultMeta", {
              created: formatDateTime(analysis.created_at, locale),
              version: analysis.software_version,
              size: formatBytes(analysis.result_size_bytes, locale),
            })}
          </p>
        </div>
        <div className="page-actions">
          {canBuildModel && (
            <Link
              className="button"
              to={withQuery(routePath({ name: "buildModel", projectId, equipmentId: equipment.id }), { analysis: analysis.id })}
              data-testid="build-model"
            >
              {t("buildModel.open")}
            </Link>
          )}
          {canRun && (kind === "spectrum" || kind === "lines") && (
            <Link className="button" to={withQuery(routePath({ name: "complianceNew", projectId }), { analysis: analysis.id })} data-testid="check-compliance-head">
              {t("compliance.check")}
            </Link>
          )}
          {again && (
            <Link className="button" to={again} data-testid="run-again">
              {t("analysis.runAgain")}
            </Link>
          )}
          <a
            className="button"
            href={downloadUrl("/api/v1/projects/{project_id}/analyses/{analysis_id}/data", { project_id: projectId, analysis_id: analysis.id })}
            download
          >
            {t("export.hdf5")}
          </a>
        </div>
      </div>
      {body}
      {(kind === "spectrum" || kind === "lines") && <ComplianceOfSubject projectId={projectId} subjectId={analysis.id} canCheck={canRun} />}
      <ParametersCard projectId={projectId} analysis={analysis} />
    </section>
  );
}

/** Flatten ``{spectral: {window: …}}`` into rows ``spectral.window``. */
export function flattenParams(value: unknown, prefix = ""): [string, unknown][] {
  if (value === null || typeof value !== "object" || Array.isArray(value)) return [[prefix, value]];
  const out: [string, unknown][] = [];
  for (const [k, v] of Object.entries(value as Record<string, unknown>)) {
    const key = prefix ? `${prefix}.${k}` : k;
    if (v !== null && typeof v === "object" && !Array.isArray(v)) out.push(...flattenParams(v, key));
    else out.push([key, v]);
  }
  return out;
}

/** The unit of a parameter, from its name (``_hz``, ``_s``, ``_rpm``, ``_db``, ``_rad_s``). */
export function paramUnit(name: string): string {
  const last = name.split(".").pop() ?? name;
  if (/_rad_s$/.test(last)) return "rad/s";
  if (/_hz$/.test(last)) return "Hz";
  if (/_rpm$/.test(last)) return "rpm";
  if (/_db$/.test(last)) return "dB";
  if (/_s$/.test(last)) return "s";
  if (/_m$/.test(last)) return "m";
  if (/samples$|^nfft$/.test(last)) return "samples";
  return "";
}

function ParamValue({ name, value }: { name: string; value: unknown }) {
  const { locale } = useI18n();
  if (typeof value === "number") return <>{formatQuantity(value, paramUnit(name), locale, { digits: 8 })}</>;
  if (value === null || value === undefined) return <span className="muted">—</span>;
  if (Array.isArray(value)) {
    if (value.every((v) => typeof v !== "object" || v === null)) return <>{value.map((v) => String(v)).join(", ")}</>;
    return <code className="wrap">{JSON.stringify(value)}</code>;
  }
  return <>{asText(value)}</>;
}

function ParametersCard({ projectId, analysis }: { projectId: string; analysis: AnalysisRead }) {
  const { t, lang } = useI18n();
  const rows = flattenParams(analysis.resolved);
  const requested = new Set(Object.keys(analysis.params));
  return (
    <section className="card" aria-labelledby="params-title">
      <details data-testid="parameters">
        <summary>
          <h2 id="params-title" className="inline-heading">
            {t("analysis.parameters")}
          </h2>
        </summary>
        <p className="hint">{t("analysis.parametersHint")}</p>
        <div className="table-wrap">
          <table className="params">
            <thead>
              <tr>
                <th scope="col">{t("analysis.parameter")}</th>
                <th scope="col">{t("analysis.used")}</th>
                <th scope="col">{t("analysis.requested")}</th>
              </tr>
            </thead>
            <tbody>
              {rows.map(([k, v]) => {
                const leaf = k.split(".").pop() ?? k;
                return (
                  <tr key={k}>
                    <th scope="row" title={k}>
                      {k
                        .split(".")
                        .map((part) => fieldWithUnit(lang, part))
                        .join(" › ")}
                    </th>
                    <td>
                      <ParamValue name={k} value={v} />
                    </td>
                    <td>{requested.has(leaf) ? <ParamValue name={leaf} value={analysis.params[leaf]} /> : <span className="muted">{t("analysis.byDefault")}</span>}</td>
                  </tr>
                );
              })}
            </tbody>
          </table>
        </div>
        <h3>{t("analysis.inputs")}</h3>
        <ul className="plain-list">
          {analysis.inputs.map((i) => (
            <li key={i.id}>
              {i.kind} <code>{i.id}</code> · SHA-256 <code title={i.sha256}>{i.sha256.slice(0, 16)}…</code>
            </li>
          ))}
        </ul>
        <div className="actions">
          {Object.keys(analysis.tables).map((table) => (
            <CsvLink key={table} projectId={projectId} analysisId={analysis.id} table={table} />
          ))}
        </div>
      </details>
    </section>
  );
}

/** A server figure with log/linear toggles on its axes and PNG/SVG export. */
function ScaledFigure({
  figure,
  testId,
  label,
  filename,
  axes,
  extraControls,
}: {
  figure: Figure | null;
  testId: string;
  label: string;
  filename: string;
  axes: { letter: "x" | "y"; label: string }[];
  extraControls?: ReactNode;
}) {
  const [scales, setScales] = useState<Record<string, Scale | null>>({ x: null, y: null });
  const ref = useRef<HTMLDivElement | null>(null);
  const shown = useMemo(() => {
    if (!figure) return null;
    let fig = forBrowser(figure);
    for (const a of axes) {
      const s = scales[a.letter];
      if (s) fig = withAxisScale(fig, a.letter, s);
    }
    return fig;
  }, [figure, scales, axes]);
  return (
    <>
      <div className="plot-controls">
        {extraControls}
        {figure &&
          axes.map((a) => (
            <ScaleToggle
              key={a.letter}
              label={a.label}
              value={scales[a.letter] ?? axisScale(figure, a.letter)}
              onChange={(s) => setScales((x) => ({ ...x, [a.letter]: s }))}
              testId={`${a.letter}-scale`}
            />
          ))}
        <ExportImageButtons target={ref} filename={filename} />
      </div>
      <FigureView figure={shown} testId={testId} label={label} elementRef={ref} />
    </>
  );
}

function LinesResult({ projectId, analysis }: { projectId: string; analysis: AnalysisRead }) {
  const { t } = useI18n();
  const figure = useLoad((signal) => fetchFigure(projectId, analysis.id, {}, signal), [analysis.id]);
  const axes = useMemo(() => [{ letter: "y" as const, label: t("plot.valueAxis") }, { letter: "x" as const, label: t("plot.frequencyAxis") }], [t]);
  const summary = analysis.summary as { run?: string };
  return (
    <>
      <section className="card" aria-labelledby="stems-title">
        <h2 id="stems-title">{t("lines.stems")}</h2>
        <ProblemMessage error={figure.error} compact />
        <ScaledFigure
          figure={figure.data}
          testId="lines-plot"
          label={t("lines.stemsAria")}
          filename={exportName("lines", summary.run)}
          axes={axes}
        />
      </section>
      <section className="card" aria-labelledby="lines-table-title">
        <h2 id="lines-table-title">{t("lines.title")}</h2>
        <LinesTable projectId={projectId} analysis={analysis} />
      </section>
    </>
  );
}

function SpectrogramResult({ projectId, analysis }: { projectId: string; analysis: AnalysisRead }) {
  const { t } = useI18n();
  const summary = analysis.summary as { run?: string; channels?: { name: string; unit: string }[]; n_segments?: number };
  const channels = summary.channels ?? [];
  const [channel, setChannel] = useState(channels[0]?.name ?? "");
  const figure = useLoad((signal) => fetchFigure(projectId, analysis.id, { channel: channel || undefined }, signal), [analysis.id, channel]);
  const axes = useMemo(() => [{ letter: "y" as const, label: t("plot.frequencyAxis") }], [t]);
  return (
    <section className="card" aria-labelledby="spectrogram-title">
      <h2 id="spectrogram-title">{t("spectrogram.title", { channel })}</h2>
      <ProblemMessage error={figure.error} compact />
      <ScaledFigure
        figure={figure.data}
        testId="spectrogram-plot"
        label={t("spectrogram.aria", { channel })}
        filename={exportName("spectrogram", summary.run, channel)}
        axes={axes}
        extraControls={
          <SelectField
            label={t("analysis.channel")}
            value={channel}
            onChange={setChannel}
            options={channels.map((c) => ({ value: c.name, label: `${c.name} [${prettyUnit(c.unit)}]` }))}
          />
        }
      />
      <div className="actions">
        <CsvLink projectId={projectId} analysisId={analysis.id} table="spectrogram" label={t("export.csv")} />
      </div>
    </section>
  );
}
