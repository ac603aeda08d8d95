import { api, downloadUrl } from "../../api/http";
import { formatBytes, formatDateTime, formatNumber, formatQuantity, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { TimeSeriesViewer } from "../../plots/TimeSeriesViewer";
import { canRunAnalysis } from "../../permissions";
import { Link, routePath, withQuery } from "../../router";
import { useSession } from "../../session";
import { Breadcrumbs, Loading, ProblemMessage, Properties, useLoad } from "../../ui/common";

/** A recording: what it holds (channels with units, sample rate, duration), its downloads, its time series. */
export function RecordingPage({ projectId, recordingId }: { projectId: string; recordingId: string }) {
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const loaded = useLoad(
    async (signal) => {
      const recording = await api("get", "/api/v1/projects/{project_id}/recordings/{recording_id}", {
        path: { project_id: projectId, recording_id: recordingId },
        signal,
      });
      const run = await api("get", "/api/v1/projects/{project_id}/runs/{run_id}", { path: { project_id: projectId, run_id: recording.run_id }, signal });
      const campaign = await api("get", "/api/v1/projects/{project_id}/campaigns/{campaign_id}", {
        path: { project_id: projectId, campaign_id: run.campaign_id },
        signal,
      });
      const [equipment, project] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: campaign.equipment_id }, signal }),
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
      ]);
      return { recording, run, campaign, equipment, project };
    },
    [recordingId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { recording: r, run, equipment, project } = loaded.data;
  const ids = { project_id: projectId, recording_id: r.id };
  return (
    <section aria-labelledby="recording-title">
      <Breadcrumbs
        items={[
          { label: t("nav.projects"), to: "/" },
          { label: project.name, to: routePath({ name: "project", projectId }) },
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: run.name, to: routePath({ name: "run", projectId, runId: run.id }) },
          { label: r.original_filename },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="recording-title">{r.original_filename}</h1>
          <p className="muted">
            {t("recording.ofRun", { run: run.name })} · {formatQuantity(r.fs_hz, "Hz", locale)} · {formatQuantity(r.duration_s, "s", locale)}
          </p>
        </div>
        <div className="page-actions downloads">
          {canRunAnalysis(me, projectId, equipment.organisation_id) && (
            <Link
              className="button button-primary"
              to={withQuery(routePath({ name: "analyse", projectId, runId: run.id }), { recording: r.id })}
              data-testid="analyse"
            >
              {t("analysis.analyse")}
            </Link>
          )}
          {r.original_sha256 && (
            <a className="button" href={downloadUrl("/api/v1/projects/{project_id}/recordings/{recording_id}/original", ids)} download>
              {t("recording.downloadOriginal")}
            </a>
          )}
          <a className="button" href={downloadUrl("/api/v1/projects/{project_id}/recordings/{recording_id}/canonical", ids)} download>
            {t("recording.downloadCanonical")}
          </a>
        </div>
      </div>
      <TimeSeriesViewer projectId={projectId} recording={r} />
      <div className="grid recording-grid">
        <section className="card" aria-labelledby="recording-meta">
          <h2 id="recording-meta">{t("recording.about")}</h2>
          <Properties
            testId="recording-properties"
            items={[
              [t("recording.kind"), label("recordingKind", r.kind)],
              [t("recording.format"), String(r.metadata?.format ?? r.source_format)],
              [t("recording.fs"), formatQuantity(r.fs_hz, "Hz", locale)],
              [t("recording.samples"), formatNumber(r.n_samples, locale, { digits: 21 })],
              [t("recording.duration"), formatQuantity(r.duration_s, "s", locale)],
              [t("recording.t0"), formatQuantity(r.t0_s, "s", locale)],
              [t("recording.size"), formatBytes(r.size_bytes, locale)],
              [t("recording.sha"), <code key="sha" title={r.content_sha256}>{r.content_sha256.slice(0, 16)}…</code>],
              [t("common.created"), formatDateTime(r.created_at, locale)],
            ]}
          />
        </section>
        <section className="card" aria-labelledby="recording-channels">
          <h2 id="recording-channels">{t("recording.channels")}</h2>
          <div className="table-wrap">
            <table data-testid="channels-table">
              <thead>
                <tr>
                  <th scope="col">{t("mapping.name")}</th>
                  <th scope="col">{t("mapping.quantity")}</th>
                  <th scope="col">{t("recording.siUnit")}</th>
                  <th scope="col">{t("recording.fileUnit")}</th>
                  <th scope="col" className="num">
                    {t("recording.scale")}
                  </th>
                  <th scope="col">{t("mapping.axis")}</th>
                  <th scope="col">{t("mapping.sensor")}</th>
                </tr>
              </thead>
              <tbody>
                {r.channels.map((c) => (
                  <tr key={c.index}>
                    <th scope="row">{c.name}</th>
                    <td>{label("quantity", c.quantity)}</td>
                    <td>{prettyUnit(c.unit)}</td>
                    <td>{prettyUnit(c.original_unit)}</td>
                    <td className="num">{formatNumber(c.scale_to_si, locale)}</td>
                    <td>{c.axis ?? "—"}</td>
                    <td>{c.sensor ?? "—"}</td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
        </section>
      </div>
    </section>
  );
}
