import { useState } from "react";
import { api, apiList } from "../../api/http";
import { useI18n } from "../../i18n/i18n";
import { canReadAudit, canWriteMeasurements } from "../../permissions";
import { Link, navigate, routePath } from "../../router";
import { useSession } from "../../session";
import { Breadcrumbs, Loading, Placeholder, ProblemMessage, useLoad } from "../../ui/common";
import { EquipmentForm } from "../equipment/EquipmentForm";
import { latestByEquipment, modelStates, type ListedResult, type ModelState } from "../compliance/verdict";
import { formatDate } from "../../format/units";
import { VerdictBadge } from "../compliance/VerdictBadge";
import "../compliance/compliance.css";

/** A project: its equipment (a supplier sees only its own organisation's). */
export function ProjectDashboard({ projectId }: { projectId: string }) {
  const { t, label } = useI18n();
  const { me } = useSession();
  const [creating, setCreating] = useState(false);
  const project = useLoad((signal) => api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }), [projectId]);
  const equipment = useLoad(
    (signal) => apiList("/api/v1/projects/{project_id}/equipment", { path: { project_id: projectId }, signal }),
    [projectId],
  );
  const canWrite = canWriteMeasurements(me, projectId);
  // The state of each equipment's models and its latest compliance verdict (newest first: one page is
  // enough for all but very large projects; the rest are asked for one by one).
  const status = useLoad(
    async (signal) => {
      const [models, results] = await Promise.all([
        apiList("/api/v1/projects/{project_id}/models", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/compliance", { path: { project_id: projectId }, query: { limit: 500 }, signal }),
      ]);
      const latest = latestByEquipment(results);
      if (results.length === 500 && equipment.data) {
        const missing = equipment.data.filter((e) => !latest.has(e.id));
        const more = await Promise.all(
          missing.map((e) =>
            apiList("/api/v1/projects/{project_id}/compliance", { path: { project_id: projectId }, query: { equipment_id: e.id, limit: 1 }, signal }),
          ),
        );
        for (const r of more.flat()) latest.set(r.equipment_id, r);
      }
      return { models: modelStates(models), latest };
    },
    [projectId, equipment.data],
  );

  if (project.error) return <ProblemMessage error={project.error} />;
  if (!project.data) return <Loading />;
  const p = project.data;
  return (
    <section aria-labelledby="project-title">
      <Breadcrumbs items={[{ label: t("nav.projects"), to: "/" }, { label: p.name }]} />
      <div className="page-head">
        <div>
          <h1 id="project-title">{p.name}</h1>
          <p className="lead">{p.description}</p>
        </div>
        <div className="page-actions">
          <Link to={routePath({ name: "requirements", projectId })} data-testid="requirements-link">
            {t("requirements.title")}
          </Link>
          <Link to={routePath({ name: "complianceList", projectId })} data-testid="compliance-link">
            {t("compliance.results")}
          </Link>
          {p.my_role !== "supplier" && (
            <Link to={routePath({ name: "budget", projectId })} data-testid="budget-link">
              {t("budget.link")}
            </Link>
          )}
          {canReadAudit(me, projectId) && <Link to={routePath({ name: "audit", projectId })}>{t("nav.audit")}</Link>}
          {canWrite && !creating && (
            <button type="button" className="button-primary" onClick={() => setCreating(true)}>
              {t("equipment.new")}
            </button>
          )}
        </div>
      </div>
      {creating && (
        <EquipmentForm
          projectId={projectId}
          onCancel={() => setCreating(false)}
          onCreated={(e) => navigate(routePath({ name: "equipment", projectId, equipmentId: e.id }))}
        />
      )}
      <h2>{t("equipment.title")}</h2>
      {equipment.loading && <Loading />}
      <ProblemMessage error={equipment.error} />
      {equipment.data && equipment.data.length === 0 && (
        <p data-testid="no-equipment">{canWrite ? t("equipment.noneSupplier") : t("equipment.none")}</p>
      )}
      {equipment.data && equipment.data.length > 0 && (
        <div className="table-wrap">
          <table data-testid="equipment-table">
            <caption className="sr-only">{t("equipment.title")}</caption>
            <thead>
              <tr>
                <th scope="col">{t("equipment.kind")}</th>
                <th scope="col">{t("equipment.name")}</th>
                <th scope="col">{t("equipment.type")}</th>
                <th scope="col">{t("equipment.serial")}</th>
                <th scope="col">{t("equipment.build")}</th>
                <th scope="col">{t("equipment.modelState")}</th>
                <th scope="col">{t("equipment.compliance")}</th>
              </tr>
            </thead>
            <tbody>
              {equipment.data.map((e) => (
                <tr key={e.id}>
                  <td>{label("kind", e.kind)}</td>
                  <th scope="row">
                    <Link to={routePath({ name: "equipment", projectId, equipmentId: e.id })}>{e.name}</Link>
                  </th>
                  <td>{e.type_designation || "—"}</td>
                  <td>{e.serial || "—"}</td>
                  <td>{e.build ? <abbr title={label("build", e.build)}>{e.build}</abbr> : "—"}</td>
                  <td data-testid="model-state">
                    <ModelStateCell projectId={projectId} state={status.data?.models.get(e.id) ?? null} loading={status.loading} />
                  </td>
                  <td data-testid="latest-verdict">
                    <VerdictCell projectId={projectId} result={status.data?.latest.get(e.id) ?? null} loading={status.loading} />
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
    </section>
  );
}

function ModelStateCell({ projectId, state, loading }: { projectId: string; state: ModelState | null; loading: boolean }) {
  const { t, label } = useI18n();
  if (!state) return <Placeholder>{loading ? t("common.loading") : t("equipment.noModel")}</Placeholder>;
  return (
    <span className="model-state">
      <Link to={routePath({ name: "model", projectId, modelId: state.modelId })}>{state.name}</Link>
      {state.latestVersion !== null ? ` v${state.latestVersion}` : ` (${t("dashboard.noVersion")})`}
      {state.latestState && <span className="badge">{label("versionState", state.latestState)}</span>}
      {state.approvedVersion !== null && <span className="badge badge-active">{t("dashboard.approved", { version: state.approvedVersion })}</span>}
      {state.models > 1 && <span className="muted"> {t("dashboard.moreModels", { n: state.models - 1 })}</span>}
    </span>
  );
}

function VerdictCell({ projectId, result, loading }: { projectId: string; result: ListedResult | null; loading: boolean }) {
  const { t, locale } = useI18n();
  if (!result) return <Placeholder>{loading ? t("common.loading") : t("equipment.noVerdict")}</Placeholder>;
  return (
    <span>
      <Link to={routePath({ name: "compliance", projectId, complianceId: result.id })} title={t("dashboard.verdictLink")}>
        <VerdictBadge verdict={result.verdict} />
      </Link>{" "}
      <span className="muted nowrap">{formatDate(result.created_at, locale)}</span>
    </span>
  );
}
