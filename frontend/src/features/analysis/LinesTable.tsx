import { useEffect, useMemo, useState } from "react";
import { api, apiList } from "../../api/http";
import type { AnalysisRead } from "../../api/types";
import { formatNumber, formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { canRunAnalysis } from "../../permissions";
import { canWriteModel } from "../models/permissions";
import { Link, navigate, routePath, useSearchParams, withQuery } from "../../router";
import { useSession } from "../../session";
import { Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { CsvLink } from "./controls";
import { JobProgressView, useJob } from "./JobProgress";

interface Line {
  frequency_hz: number;
  rms: { value: number | null; unit: string };
  amplitude_0p: { value: number | null; unit: string };
  prominence_db: number | null;
  label: string | null;
  order_h: number | null;
  reference_hz: number | null;
  /** With background runs only: S/N at the line's peak bin [dB] and whether it reaches the threshold. */
  snr_db?: number | null;
  assessable?: boolean;
}

interface LinesSummary {
  labelled?: boolean;
  references?: { shaft_hz?: number; speed_from?: string };
  prominence_db?: number;
  backgrounds?: number;
  snr_threshold_db?: number | null;
  channels?: { name: string; unit: string; n_lines: number; lines: Line[]; lines_listed: number }[];
}

/** The params of a line extraction on the same recording and grid as a spectrum: those of its fields that
 * ``lines`` takes (``allowed``: the fields of the kind's schema, from ``GET …/job-kinds``). */
export function linesParamsFrom(spectrumParams: Record<string, unknown>, allowedFields: string[]): Record<string, unknown> {
  const allowed = new Set(allowedFields);
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(spectrumParams)) if (allowed.has(k) && v !== null && v !== undefined) out[k] = v;
  return out;
}

/** The labelled line table of a ``lines`` result (§6.3.1.2(1)): frequency, rms, 0-p, prominence, label;
 * with background runs also each line's S/N and whether it is assessable (§7.3.1). */
export function LinesTable({ projectId, analysis }: { projectId: string; analysis: AnalysisRead }) {
  const { t, locale } = useI18n();
  const summary = analysis.summary as LinesSummary;
  const channels = useMemo(() => summary.channels ?? [], [summary.channels]);
  const [channel, setChannel] = useState<string>("");
  const rows = useMemo(
    () =>
      channels
        .filter((c) => !channel || c.name === channel)
        .flatMap((c) => c.lines.map((l) => ({ channel: c.name, unit: c.unit, ...l }))),
    [channels, channel],
  );
  const truncated = channels.filter((c) => c.n_lines > c.lines_listed);
  const withBackground = (summary.backgrounds ?? 0) > 0;
  return (
    <div data-testid="lines-panel">
      <div className="plot-controls">
        <SelectField
          label={t("lines.channel")}
          value={channel}
          onChange={setChannel}
          options={[{ value: "", label: t("lines.allChannels") }, ...channels.map((c) => ({ value: c.name, label: `${c.name} (${c.n_lines})` }))]}
        />
        <p className="hint">
          {summary.references?.shaft_hz
            ? t("lines.references", { f: formatQuantity(summary.references.shaft_hz, "Hz", locale, { digits: 5 }), rpm: formatQuantity(summary.references.shaft_hz * 60, "rpm", locale, { digits: 5 }) })
            : t("lines.noReferences")}{" "}
          {summary.prominence_db !== undefined && t("lines.prominenceUsed", { db: formatNumber(summary.prominence_db, locale) })}{" "}
          {withBackground && t("lines.backgroundUsed", { n: summary.backgrounds ?? 0, db: formatNumber(summary.snr_threshold_db ?? null, locale) })}
        </p>
      </div>
      <div className="table-wrap">
        <table data-testid="lines-table">
          <caption className="sr-only">{t("lines.title")}</caption>
          <thead>
            <tr>
              <th scope="col">{t("analysis.channel")}</th>
              <th scope="col" className="num">{t("lines.frequency")} [Hz]</th>
              <th scope="col" className="num">{t("lines.rms")}</th>
              <th scope="col" className="num">{t("lines.zeroPeak")}</th>
              <th scope="col" className="num">{t("lines.prominence")} [dB]</th>
              <th scope="col">{t("lines.label")}</th>
              <th scope="col" className="num">{t("lines.order")} h [1]</th>
              <th scope="col" className="num">{t("lines.reference")} [Hz]</th>
              {withBackground && <th scope="col" className="num">{t("lines.snr")} [dB]</th>}
              {withBackground && <th scope="col">{t("lines.assessable")}</th>}
            </tr>
          </thead>
          <tbody>
            {rows.length === 0 && (
              <tr>
                <td colSpan={withBackground ? 10 : 8} className="muted">
                  {t("lines.none")}
                </td>
              </tr>
            )}
            {rows.map((l, i) => (
              <tr key={`${l.channel}-${i}`} data-label={l.label ?? ""} data-assessable={withBackground ? String(l.assessable ?? false) : undefined}>
                <th scope="row">{l.channel}</th>
                <td className="num">{formatNumber(l.frequency_hz, locale, { digits: 6 })}</td>
                <td className="num">{formatQuantity(l.rms.value, `${l.rms.unit} rms`, locale, { digits: 4 })}</td>
                <td className="num">{formatQuantity(l.amplitude_0p.value, `${l.amplitude_0p.unit} 0-p`, locale, { digits: 4 })}</td>
                <td className="num">{formatNumber(l.prominence_db, locale, { digits: 3 })}</td>
                <td>{l.label ? <span className="line-label">{l.label}</span> : <span className="muted">—</span>}</td>
                <td className="num">{formatNumber(l.order_h, locale, { digits: 4 })}</td>
                <td className="num">{formatNumber(l.reference_hz, locale, { digits: 6 })}</td>
                {withBackground && <td className="num">{formatNumber(l.snr_db ?? null, locale, { digits: 3 })}</td>}
                {withBackground && (
                  <td>{l.assessable ? t("lines.assessableYes") : <span className="muted">{t("lines.assessableNo")}</span>}</td>
                )}
              </tr>
            ))}
          </tbody>
        </table>
      </div>
      {truncated.length > 0 && (
        <p className="hint">
          {t("lines.truncated", { channels: truncated.map((c) => `${c.name} (${c.lines_listed}/${c.n_lines})`).join(", ") })}
        </p>
      )}
      <div className="actions">
        <CsvLink projectId={projectId} analysisId={analysis.id} table="lines" label={t("export.csvLines")} />
      </div>
    </div>
  );
}

/**
 * The line table beside a spectrum: a ``lines`` job on the same recording, channels and grid, started
 * from here; the table appears when it is done (and the address keeps it: ``?lines=<analysis>``).
 */
export function LinesPanel({ projectId, spectrum }: { projectId: string; spectrum: AnalysisRead }) {
  const { t } = useI18n();
  const { me } = useSession();
  const search = useSearchParams();
  const linesId = search.get("lines");
  const job = useJob(projectId);
  const [startError, setStartError] = useState<unknown>(null);
  const lines = useLoad(
    (signal) =>
      linesId
        ? api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", { path: { project_id: projectId, analysis_id: linesId }, signal })
        : Promise.resolve(null),
    [linesId],
  );
  const done = job.state.phase === "succeeded" ? job.state.analysisId : null;
  useEffect(() => {
    if (done && done !== linesId) {
      navigate(withQuery(routePath({ name: "analysis", projectId, analysisId: spectrum.id }), { lines: done }), { replace: true });
    }
  }, [done, linesId, projectId, spectrum.id]);
  const canRun = canRunAnalysis(me, projectId, spectrum.organisation_id);
  const running = job.state.phase === "starting" || job.state.phase === "queued" || job.state.phase === "running";
  const start = async () => {
    setStartError(null);
    const kinds = await apiList("/api/v1/projects/{project_id}/job-kinds", { path: { project_id: projectId } });
    const schema = kinds.find((k) => k.name === "lines")?.params_schema as { properties?: Record<string, unknown> } | undefined;
    const err = await job.start("lines", linesParamsFrom(spectrum.params, Object.keys(schema?.properties ?? {})));
    if (err) setStartError(err);
  };
  return (
    <section className="card" aria-labelledby="lines-title" data-testid="lines-section">
      <div className="page-head">
        <h2 id="lines-title">{t("lines.title")}</h2>
        {lines.data && (
          <div className="page-actions">
            <Link to={routePath({ name: "analysis", projectId, analysisId: lines.data.id })}>{t("lines.openResult")}</Link>
            {canWriteModel(me, projectId, lines.data.organisation_id) && (
              <Link
                className="button"
                to={withQuery(routePath({ name: "buildModel", projectId, equipmentId: lines.data.equipment_id }), { analysis: lines.data.id })}
                data-testid="build-line-model"
              >
                {t("buildModel.open")}
              </Link>
            )}
          </div>
        )}
      </div>
      {!linesId && (
        <>
          <p className="hint">{t("lines.lead")}</p>
          {canRun ? (
            <div className="actions">
              <button type="button" className="button-primary" onClick={() => void start()} disabled={running} data-testid="find-lines">
                {t("lines.find")}
              </button>
            </div>
          ) : (
            <p className="muted">{t("analysis.readOnly")}</p>
          )}
          <ProblemMessage error={startError} compact />
          <JobProgressView state={job.state} onCancel={() => void job.cancel()} />
        </>
      )}
      <ProblemMessage error={lines.error} compact />
      {linesId && !lines.data && lines.loading && <Loading />}
      {lines.data && <LinesTable projectId={projectId} analysis={lines.data} />}
    </section>
  );
}
