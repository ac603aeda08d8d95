/** The disturbance models of a project (``/projects/:p/models``) and the models section of an equipment. */
import { useState } from "react";
import { api, apiList } from "../../api/http";
import type { ModelRead } from "./types";
import { canWriteModel } from "./permissions";
import { useI18n } from "../../i18n/i18n";
import { Link, routePath } from "../../router";
import { useSession } from "../../session";
import { ProjectBreadcrumbs, Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { ModelsTable, itemLabel } from "./parts";

type RequirementItem = NonNullable<ModelRead["item"]>;
/** The filter's choices, in the order the form shows them. The type is the generated one, and the check
 * below fails to compile when the server gains (or loses) an item this list does not have. */
const REQUIREMENT_ITEMS = ["disturbance_vibration", "ripple", "torque_variation", "imbalance", "loss_torque", "other"] as const satisfies readonly RequirementItem[];
type Unlisted = Exclude<RequirementItem, (typeof REQUIREMENT_ITEMS)[number]>;
const everyItemListed: [Unlisted] extends [never] ? true : Unlisted = true;
void everyItemListed;

export function ModelsPage({ projectId }: { projectId: string }) {
  const { t } = useI18n();
  const [equipmentId, setEquipmentId] = useState("");
  const [item, setItem] = useState("");
  const project = useLoad((signal) => api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }), [projectId]);
  const equipment = useLoad((signal) => apiList("/api/v1/projects/{project_id}/equipment", { path: { project_id: projectId }, signal }), [projectId]);
  const models = useLoad(
    async (signal) =>
      (await apiList("/api/v1/projects/{project_id}/models", {
        path: { project_id: projectId },
        query: { equipment_id: equipmentId || undefined, requirement_item: (item || undefined) as ModelRead["item"] | undefined },
        signal,
      })),
    [projectId, equipmentId, item],
  );
  const names = Object.fromEntries((equipment.data ?? []).map((e) => [e.id, e.name]));
  const items = REQUIREMENT_ITEMS;
  return (
    <section aria-labelledby="models-page-title">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.data?.name ?? "…"}
        items={[
          { label: t("models.title") },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="models-page-title">{t("models.title")}</h1>
          <p className="lead">{t("models.lead")}</p>
        </div>
        <div className="page-actions">
          <Link to={routePath({ name: "inbox", projectId })}>{t("inbox.title")}</Link>
        </div>
      </div>
      <div className="plot-controls" role="group" aria-label={t("models.filters")}>
        <SelectField
          label={t("models.equipment")}
          value={equipmentId}
          onChange={setEquipmentId}
          options={[{ value: "", label: t("models.allEquipment") }, ...(equipment.data ?? []).map((e) => ({ value: e.id, label: e.name }))]}
        />
        <SelectField
          label={t("models.item")}
          value={item}
          onChange={setItem}
          options={[{ value: "", label: t("models.allItems") }, ...items.map((i) => ({ value: i, label: itemLabel(t, i) }))]}
        />
      </div>
      <ProblemMessage error={models.error} />
      {models.loading && !models.data && <Loading />}
      {models.data && models.data.length === 0 && <p data-testid="no-models">{t("models.none")}</p>}
      {models.data && models.data.length > 0 && <ModelsTable projectId={projectId} models={models.data} equipmentNames={names} />}
    </section>
  );
}

/** The models of one equipment, on its page: the table and "Build a model". */
export function EquipmentModels({ projectId, equipmentId, organisationId }: { projectId: string; equipmentId: string; organisationId: string }) {
  const { t } = useI18n();
  const { me } = useSession();
  const models = useLoad(
    async (signal) =>
      (await apiList("/api/v1/projects/{project_id}/models", { path: { project_id: projectId }, query: { equipment_id: equipmentId }, signal })),
    [equipmentId],
  );
  const canBuild = canWriteModel(me, projectId, organisationId);
  return (
    <section aria-labelledby="models-title" className="card" data-testid="equipment-models">
      <div className="page-head card-head">
        <h2 id="models-title">{t("equipment.models")}</h2>
        <div className="page-actions">
          <Link to={routePath({ name: "models", projectId })}>{t("models.all")}</Link>
          {canBuild && (
            <Link className="button button-primary" to={routePath({ name: "buildModel", projectId, equipmentId })} data-testid="build-model-link">
              {t("buildModel.open")}
            </Link>
          )}
        </div>
      </div>
      <ProblemMessage error={models.error} compact />
      {models.loading && !models.data && <Loading />}
      {models.data && models.data.length === 0 && <p className="muted">{t("equipment.noModel")}</p>}
      {models.data && models.data.length > 0 && <ModelsTable projectId={projectId} models={models.data} testId="equipment-models-table" />}
    </section>
  );
}
