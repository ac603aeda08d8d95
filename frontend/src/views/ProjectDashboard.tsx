import { useState } from "react";
import { api } from "../api/http";
import { useI18n } from "../i18n/i18n";
import { canReadAudit, canWriteMeasurements } from "../permissions";
import { Link, navigate, routePath } from "../router";
import { useSession } from "../session";
import { Breadcrumbs, Loading, Placeholder, ProblemMessage, useLoad } from "./common";
import { EquipmentForm } from "./equipment/EquipmentForm";

/** A project: its equipment (a supplier sees only its own organisation's). */
export function ProjectDashboard({ projectId }: { projectId: string }) {
  const { t, label } = useI18n();
  const { me } = useSession();
  const [creating, setCreating] = useState(false);
  const project = useLoad((signal) => api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }), [projectId]);
  const equipment = useLoad(
    (signal) => api("get", "/api/v1/projects/{project_id}/equipment", { path: { project_id: projectId }, signal }),
    [projectId],
  );
  const canWrite = canWriteMeasurements(me, projectId);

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
                  <td>
                    <Placeholder>{t("equipment.noModel")}</Placeholder>
                  </td>
                  <td>
                    <Placeholder>{t("equipment.noVerdict")}</Placeholder>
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
