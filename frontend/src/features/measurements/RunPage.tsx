import type { ReactNode } from "react";
import { api, downloadUrl, apiList } from "../../api/http";
import type { RecordingRead } from "../../api/types";
import { formatBytes, formatDateTime, formatQuantity, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { canRunAnalysis, canWriteMeasurements } from "../../permissions";
import { Link, routePath } from "../../router";
import { useSession } from "../../session";
import { ProjectBreadcrumbs, Loading, ProblemMessage, Properties, Truncated, useLoad } from "../../ui/common";
import { Uploader } from "../upload/Uploader";

/** A run: its operating condition, the upload of its files, and its recordings. */
export function RunPage({ projectId, runId }: { projectId: string; runId: string }) {
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const context = useLoad(
    async (signal) => {
      const run = await api("get", "/api/v1/projects/{project_id}/runs/{run_id}", { path: { project_id: projectId, run_id: runId }, signal });
      const campaign = await api("get", "/api/v1/projects/{project_id}/campaigns/{campaign_id}", {
        path: { project_id: projectId, campaign_id: run.campaign_id },
        signal,
      });
      const [equipment, project, siblings] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: campaign.equipment_id }, signal }),
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/campaigns/{campaign_id}/runs", { path: { project_id: projectId, campaign_id: campaign.id }, signal }),
      ]);
      return { run, campaign, equipment, project, siblings };
    },
    [runId],
  );
  const recordings = useLoad(
    (signal) => apiList("/api/v1/projects/{project_id}/runs/{run_id}/recordings", { path: { project_id: projectId, run_id: runId }, signal }),
    [runId],
  );

  if (context.error) return <ProblemMessage error={context.error} />;
  if (!context.data) return <Loading />;
  const { run, campaign, equipment, project, siblings } = context.data;
  const canWrite = canWriteMeasurements(me, projectId, equipment.organisation_id);
  const canAnalyse = canRunAnalysis(me, projectId, equipment.organisation_id) && (recordings.data?.length ?? 0) > 0;
  const runLink = (id: string | null | undefined) => {
    const r = siblings.find((x) => x.id === id);
    return id ? (
      <Link to={routePath({ name: "run", projectId, runId: id })}>
        <Truncated text={r?.name ?? id} />
      </Link>
    ) : (
      "—"
    );
  };
  const c = run.condition;
  const a = run.acquisition;
  return (
    <section aria-labelledby="run-title">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: campaign.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: run.name },
        ]}
      />
      <div className="page-head">
        <div className="page-title">
          <h1 id="run-title">
            <Truncated text={run.name} testId="run-name" />
          </h1>
          <p className="muted">
            {label("runRole", run.role ?? "operating")} · {campaign.name}
          </p>
        </div>
        {canAnalyse && (
          <div className="page-actions">
            <Link className="button button-primary" to={routePath({ name: "analyse", projectId, runId })} data-testid="analyse">
              {t("analysis.analyse")}
            </Link>
          </div>
        )}
      </div>
      <div className="grid grid-2">
        <section className="card" aria-labelledby="run-condition">
          <h2 id="run-condition">{t("run.condition")}</h2>
          <Properties
            testId="run-properties"
            items={[
              [t("run.role"), label("runRole", run.role ?? "operating")],
              [t("run.speed"), formatQuantity(c?.speed_rpm, "rpm", locale)],
              [t("run.direction"), label("direction", c?.direction)],
              [t("run.mode"), label("mode", c?.mode ?? "operating")],
              [t("run.temperature"), formatQuantity(c?.temperature_c, "°C", locale)],
              [t("run.phase"), label("phase", c?.environment_phase ?? "initial")],
              ...(run.role === "background"
                ? []
                : ([
                    [t("run.backgroundBefore"), runLink(run.background_before_id)],
                    [t("run.backgroundAfter"), runLink(run.background_after_id)],
                  ] as [string, ReactNode][])),
            ]}
          />
        </section>
        <section className="card" aria-labelledby="run-acquisition">
          <h2 id="run-acquisition">{t("run.acquisition")}</h2>
          <Properties
            items={[
              [t("run.fs"), formatQuantity(a?.fs_hz, "Hz", locale)],
              [t("run.duration"), formatQuantity(a?.duration_s, "s", locale)],
              [t("run.lowpass"), formatQuantity(a?.lowpass_hz, "Hz", locale)],
              [t("run.highpass"), formatQuantity(a?.highpass_hz, "Hz", locale)],
              ...(run.notes ? ([[t("common.notes"), run.notes]] as [string, string][]) : []),
            ]}
          />
        </section>
      </div>

      {canWrite && <Uploader projectId={projectId} runId={runId} runFsHz={a?.fs_hz} onRecording={() => recordings.reload()} />}

      <h2>{t("recording.title")}</h2>
      {recordings.loading && !recordings.data && <Loading />}
      <ProblemMessage error={recordings.error} />
      {recordings.data && recordings.data.length === 0 && <p data-testid="no-recordings">{t("recording.none")}</p>}
      {recordings.data && recordings.data.length > 0 && <RecordingsTable projectId={projectId} recordings={recordings.data} />}
    </section>
  );
}

export function channelSummary(r: RecordingRead): string {
  return r.channels.map((c) => `${c.name} [${prettyUnit(c.unit)}]`).join(", ");
}

function RecordingsTable({ projectId, recordings }: { projectId: string; recordings: RecordingRead[] }) {
  const { t, locale } = useI18n();
  return (
    <div className="table-wrap">
      <table data-testid="recordings-table">
        <caption className="sr-only">{t("recording.title")}</caption>
        <thead>
          <tr>
            <th scope="col">{t("recording.file")}</th>
            <th scope="col">{t("recording.channels")}</th>
            <th scope="col" className="num">
              {t("recording.fs")} [Hz]
            </th>
            <th scope="col" className="num">
              {t("recording.duration")} [s]
            </th>
            <th scope="col" className="num">
              {t("recording.samples")}
            </th>
            <th scope="col" className="num">
              {t("recording.size")}
            </th>
            <th scope="col">{t("common.created")}</th>
            <th scope="col">{t("recording.downloads")}</th>
          </tr>
        </thead>
        <tbody>
          {recordings.map((r) => {
            const ids = { project_id: projectId, recording_id: r.id };
            return (
              <tr key={r.id}>
                <th scope="row">
                  <Link to={routePath({ name: "recording", projectId, recordingId: r.id })}>{r.original_filename}</Link>
                  {r.kind === "interface" && <span className="badge">{t("recording.derived")}</span>}
                </th>
                <td>{channelSummary(r)}</td>
                <td className="num">{formatQuantity(r.fs_hz, "", locale)}</td>
                <td className="num">{formatQuantity(r.duration_s, "", locale)}</td>
                <td className="num">{formatQuantity(r.n_samples, "", locale, { digits: 21 })}</td>
                <td className="num">{formatBytes(r.size_bytes, locale)}</td>
                <td>{formatDateTime(r.created_at, locale)}</td>
                <td className="downloads">
                  {r.original_sha256 && (
                    <a href={downloadUrl("/api/v1/projects/{project_id}/recordings/{recording_id}/original", ids)} download>
                      {t("recording.original")}
                    </a>
                  )}
                  <a href={downloadUrl("/api/v1/projects/{project_id}/recordings/{recording_id}/canonical", ids)} download>
                    {t("recording.canonical")}
                  </a>
                </td>
              </tr>
            );
          })}
        </tbody>
      </table>
    </div>
  );
}
