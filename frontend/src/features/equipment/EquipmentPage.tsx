import { useState, type ReactNode } from "react";
import { api, apiList } from "../../api/http";
import type { CampaignRead, RunRead } from "../../api/types";
import { formatDate, formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { canRunAnalysis, canWriteMeasurements } from "../../permissions";
import { Link, navigate, routePath, withQuery } from "../../router";
import { useSession } from "../../session";
import { Breadcrumbs, ProjectBreadcrumbs, Loading, ProblemMessage, Properties, Truncated, useLoad } from "../../ui/common";
import { CampaignForm, RunForm } from "./CampaignForms";
import { EquipmentProperties } from "./EquipmentProperties";
import { AnalysesList } from "../analysis/AnalysesList";
import { EquipmentModels } from "../models/ModelsPage";

interface CampaignWithRuns {
  campaign: CampaignRead;
  runs: RunRead[];
}

/** A device: its properties, its test campaigns and their runs. */
export function EquipmentPage({ projectId, equipmentId }: { projectId: string; equipmentId: string }) {
  const { t } = useI18n();
  const { me } = useSession();
  const ids = { project_id: projectId, equipment_id: equipmentId };
  const project = useLoad((signal) => api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }), [projectId]);
  const equipment = useLoad((signal) => api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: ids, signal }), [equipmentId]);
  const campaigns = useLoad(async (signal): Promise<CampaignWithRuns[]> => {
    const list = await apiList("/api/v1/projects/{project_id}/equipment/{equipment_id}/campaigns", { path: ids, signal });
    return Promise.all(
      list.map(async (campaign) => ({
        campaign,
        runs: await apiList("/api/v1/projects/{project_id}/campaigns/{campaign_id}/runs", {
          path: { project_id: projectId, campaign_id: campaign.id },
          signal,
        }),
      })),
    );
  }, [equipmentId]);
  const [newCampaign, setNewCampaign] = useState(false);
  const [runFormFor, setRunFormFor] = useState<string | null>(null);

  if (equipment.error) {
    return (
      <section>
        <Breadcrumbs items={[{ label: t("nav.projects"), to: "/" }, { label: project.data?.name ?? "…", to: routePath({ name: "project", projectId }) }, { label: t("equipment.title") }]} />
        <ProblemMessage error={equipment.error} />
      </section>
    );
  }
  if (!equipment.data) return <Loading />;
  const e = equipment.data;
  const canWrite = canWriteMeasurements(me, projectId, e.organisation_id);
  const canAnalyse = canRunAnalysis(me, projectId, e.organisation_id);
  const allRuns = (campaigns.data ?? []).flatMap((c) => c.runs);
  const backgroundRuns = allRuns.filter((r) => r.role === "background");

  return (
    <section aria-labelledby="equipment-title">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.data?.name ?? "…"}
        items={[
          { label: e.name },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="equipment-title">{e.name}</h1>
          <p className="muted">
            {[e.type_designation, e.serial, e.build].filter(Boolean).join(" · ")}
          </p>
        </div>
        <div className="page-actions">
          <Link to={withQuery(routePath({ name: "complianceList", projectId }), { equipment: e.id })} data-testid="equipment-compliance">
            {t("compliance.results")}
          </Link>
          {e.kind === "reaction_wheel" && (
            <Link className="button" to={routePath({ name: "campbell", projectId, equipmentId: e.id })} data-testid="campbell-link">
              {t("campbell.title")}
            </Link>
          )}
        </div>
      </div>
      <EquipmentProperties equipment={e} />

      <EquipmentModels projectId={projectId} equipmentId={equipmentId} organisationId={e.organisation_id} />

      <div className="page-head">
        <h2>{t("campaign.title")}</h2>
        {canWrite && !newCampaign && (
          <button type="button" className="button-primary" onClick={() => setNewCampaign(true)}>
            {t("campaign.new")}
          </button>
        )}
      </div>
      {newCampaign && (
        <CampaignForm
          projectId={projectId}
          equipmentId={equipmentId}
          onCancel={() => setNewCampaign(false)}
          onCreated={() => {
            setNewCampaign(false);
            campaigns.reload();
          }}
        />
      )}
      {campaigns.loading && !campaigns.data && <Loading />}
      <ProblemMessage error={campaigns.error} />
      {campaigns.data && campaigns.data.length === 0 && <p>{t("campaign.none")}</p>}
      {campaigns.data?.map(({ campaign, runs }) => (
        <CampaignSection
          key={campaign.id}
          projectId={projectId}
          campaign={campaign}
          runs={runs}
          allRuns={allRuns}
          canWrite={canWrite}
          canAnalyse={canAnalyse}
          onNewRun={() => setRunFormFor(campaign.id)}
          runForm={
            runFormFor === campaign.id ? (
              <RunForm
                projectId={projectId}
                campaign={campaign}
                backgroundRuns={backgroundRuns}
                onCancel={() => setRunFormFor(null)}
                onCreated={(r) => {
                  setRunFormFor(null);
                  navigate(routePath({ name: "run", projectId, runId: r.id }));
                }}
              />
            ) : null
          }
        />
      ))}
      <AnalysesList projectId={projectId} equipmentId={equipmentId} />
    </section>
  );
}

function CampaignSection({
  projectId,
  campaign: c,
  runs,
  allRuns,
  canWrite,
  canAnalyse,
  onNewRun,
  runForm,
}: {
  projectId: string;
  campaign: CampaignRead;
  runs: RunRead[];
  allRuns: RunRead[];
  canWrite: boolean;
  canAnalyse: boolean;
  onNewRun: () => void;
  runForm: ReactNode;
}) {
  const { t, label, locale } = useI18n();
  const runName = (id: string | null | undefined) => allRuns.find((r) => r.id === id);
  const bgLink = (id: string | null | undefined) => {
    const r = runName(id);
    return r ? (
      <Link to={routePath({ name: "run", projectId, runId: r.id })}>
        <Truncated text={r.name} className="cell-name" />
      </Link>
    ) : (
      "—"
    );
  };
  const headingId = `campaign-${c.id}`;
  return (
    <section className="card campaign" aria-labelledby={headingId} data-testid="campaign">
      <div className="page-head">
        <h3 id={headingId}>{c.name}</h3>
        <div className="page-actions">
          {canAnalyse && runs.some((r) => r.role !== "background" && r.condition?.speed_rpm != null) && (
            <Link className="button" to={routePath({ name: "waterfallForm", projectId, campaignId: c.id })} data-testid="waterfall-link">
              {t("waterfall.open")}
            </Link>
          )}
          {canWrite && !runForm && (
            <button type="button" onClick={onNewRun}>
              {t("run.new")}
            </button>
          )}
        </div>
      </div>
      <Properties
        items={[
          [t("campaign.date"), formatDate(c.date, locale)],
          [t("campaign.facility"), c.facility || "—"],
          [t("campaign.method"), label("method", c.method)],
          [t("campaign.dynamometer"), c.setup?.dynamometer_type || "—"],
          [t("campaign.lowpass"), formatQuantity(c.setup?.lowpass_hz, "Hz", locale)],
          ...(c.notes ? ([[t("common.notes"), c.notes]] as [string, string][]) : []),
        ]}
      />
      {runForm}
      {runs.length === 0 ? (
        <p>{t("run.none")}</p>
      ) : (
        <div className="table-wrap">
          <table className="runs" data-testid="runs-table">
            <caption className="sr-only">{t("run.title")}</caption>
            <thead>
              <tr>
                <th scope="col">{t("run.name")}</th>
                <th scope="col">{t("run.role")}</th>
                <th scope="col" className="num">
                  {t("run.speed")} [rpm]
                </th>
                <th scope="col">{t("run.direction")}</th>
                <th scope="col">{t("run.mode")}</th>
                <th scope="col" className="num">
                  {t("run.fs")} [Hz]
                </th>
                <th scope="col" className="num">
                  {t("run.duration")} [s]
                </th>
                <th scope="col">{t("run.backgroundBefore")}</th>
                <th scope="col">{t("run.backgroundAfter")}</th>
              </tr>
            </thead>
            <tbody>
              {runs.map((r) => (
                <tr key={r.id} className={r.role === "background" ? "row-background" : undefined}>
                  <th scope="row">
                    <Link to={routePath({ name: "run", projectId, runId: r.id })}>
                      <Truncated text={r.name} className="cell-name" />
                    </Link>
                  </th>
                  <td>{label("runRole", r.role ?? "operating")}</td>
                  <td className="num nowrap">{formatQuantity(r.condition?.speed_rpm, "", locale)}</td>
                  <td className="nowrap">{label("direction", r.condition?.direction)}</td>
                  <td className="nowrap">{label("mode", r.condition?.mode ?? "operating")}</td>
                  <td className="num nowrap">{formatQuantity(r.acquisition?.fs_hz, "", locale)}</td>
                  <td className="num nowrap">{formatQuantity(r.acquisition?.duration_s, "", locale)}</td>
                  <td>{r.role === "background" ? "" : bgLink(r.background_before_id)}</td>
                  <td>{r.role === "background" ? "" : bgLink(r.background_after_id)}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
    </section>
  );
}
