/** A disturbance model (``/projects/:p/models/:m``): its versions, a diff of two, and its history. */
import { useState } from "react";
import { api, apiList } from "../../api/http";
import { modelHistory } from "./api";
import { canWriteModel } from "./permissions";
import { provenanceMethod } from "./representation";
import type { HistoryEvent, VersionRead } from "./types";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, navigate, routePath, withQuery } from "../../router";
import { useSession } from "../../session";
import { ProjectBreadcrumbs, Loading, ProblemMessage, Properties, SelectField, useLoad } from "../../ui/common";
import { Card, ShortHash, StateBadge, itemLabel } from "./parts";
import { asText } from "../../format/text";

export function ModelPage({ projectId, modelId }: { projectId: string; modelId: string }) {
  const { t, locale, label } = useI18n();
  const { me } = useSession();
  const loaded = useLoad(
    async (signal) => {
      const path = { project_id: projectId, model_id: modelId };
      const model = (await api("get", "/api/v1/projects/{project_id}/models/{model_id}", { path, signal }));
      const [project, equipment, summaries] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: model.equipment_id }, signal }),
        apiList("/api/v1/projects/{project_id}/models/{model_id}/versions", { path, signal }),
      ]);
      // The summaries have no provenance: read each version (a model has a handful).
      const versions = (await Promise.all(
        summaries.map((v) => api("get", "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}", { path: { ...path, version_id: v.id }, signal })),
      ));
      versions.sort((a, b) => b.number - a.number);
      return { model, project, equipment, versions };
    },
    [modelId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { model, project, equipment, versions } = loaded.data;
  const canBuild = canWriteModel(me, projectId, model.organisation_id);
  return (
    <section aria-labelledby="model-title" data-testid="model-page">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: model.name },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="model-title">{model.name}</h1>
          <p className="muted">
            {itemLabel(t, model.item)} · {equipment.name}
          </p>
          {model.description && <p className="lead">{model.description}</p>}
        </div>
        <div className="page-actions">
          {canBuild && (
            <Link className="button button-primary" to={withQuery(routePath({ name: "buildModel", projectId, equipmentId: equipment.id }), { model: model.id })} data-testid="new-version-link">
              {t("buildModel.newVersion")}
            </Link>
          )}
        </div>
      </div>
      <Properties
        items={[
          [t("models.item"), itemLabel(t, model.item)],
          [t("models.equipment"), <Link key="e" to={routePath({ name: "equipment", projectId, equipmentId: equipment.id })}>{equipment.name}</Link>],
          [t("models.approved"), model.approved_version_number ? `v${model.approved_version_number}` : "—"],
          [t("common.created"), formatDateTime(model.created_at, locale)],
        ]}
      />
      <Card id="versions-title" title={t("version.list")} testId="versions">
        {versions.length === 0 ? (
          <p className="muted">{t("version.none")}</p>
        ) : (
          <div className="table-wrap">
            <table data-testid="versions-table">
              <thead>
                <tr>
                  <th scope="col">{t("version.number")}</th>
                  <th scope="col">{t("version.state")}</th>
                  <th scope="col">{t("common.created")}</th>
                  <th scope="col">{t("version.axes")}</th>
                  <th scope="col">{t("version.hash")}</th>
                  <th scope="col">{t("version.method")}</th>
                  <th scope="col">{t("version.compare")}</th>
                </tr>
              </thead>
              <tbody>
                {versions.map((v, i) => {
                  const previous = versions[i + 1];
                  return (
                    <tr key={v.id} data-version={v.number}>
                      <th scope="row">
                        <Link to={routePath({ name: "modelVersion", projectId, modelId, versionId: v.id })}>v{v.number}</Link>
                      </th>
                      <td>
                        <StateBadge state={v.state} />
                      </td>
                      <td className="nowrap">{formatDateTime(v.created_at, locale)}</td>
                      <td>{v.axes.join(", ")}</td>
                      <td>
                        <ShortHash sha={v.content_sha256} />
                      </td>
                      <td>{label("provenance", provenanceMethod(v.provenance))}</td>
                      <td>
                        {previous ? (
                          <Link to={withQuery(routePath({ name: "modelDiff", projectId, modelId }), { from: previous.id, to: v.id })}>
                            {t("version.diffPrevious", { from: previous.number, to: v.number })}
                          </Link>
                        ) : (
                          <span className="muted">—</span>
                        )}
                      </td>
                    </tr>
                  );
                })}
              </tbody>
            </table>
          </div>
        )}
        {versions.length >= 2 && <DiffPicker projectId={projectId} modelId={modelId} versions={versions} />}
      </Card>
      <ModelHistory projectId={projectId} modelId={modelId} />
    </section>
  );
}

function DiffPicker({ projectId, modelId, versions }: { projectId: string; modelId: string; versions: VersionRead[] }) {
  const { t } = useI18n();
  const [from, setFrom] = useState(versions[1].id);
  const [to, setTo] = useState(versions[0].id);
  const options = versions.map((v) => ({ value: v.id, label: `v${v.number}` }));
  return (
    <form
      className="plot-controls diff-picker"
      aria-label={t("diff.pick")}
      onSubmit={(e) => {
        e.preventDefault();
        navigate(withQuery(routePath({ name: "modelDiff", projectId, modelId }), { from, to }));
      }}
    >
      <SelectField label={t("diff.from")} value={from} onChange={setFrom} options={options} />
      <SelectField label={t("diff.to")} value={to} onChange={setTo} options={options} />
      <button type="submit" disabled={from === to}>
        {t("diff.show")}
      </button>
    </form>
  );
}

/** The model's history: versions created, documents edited, transitions, comments (oldest first). */
export function ModelHistory({ projectId, modelId }: { projectId: string; modelId: string }) {
  const { t, locale, label } = useI18n();
  const history = useLoad((signal) => modelHistory(projectId, modelId, signal), [modelId]);
  return (
    <Card id="model-history-title" title={t("history.model")} testId="model-history">
      <ProblemMessage error={history.error} compact />
      {history.loading && !history.data && <Loading />}
      {history.data && history.data.length === 0 && <p className="muted">{t("history.none")}</p>}
      {history.data && history.data.length > 0 && (
        <ol className="timeline">
          {history.data.map((h: HistoryEvent, i) => (
            <li key={i}>
              <time dateTime={h.at}>{formatDateTime(h.at, locale)}</time>{" "}
              <strong>{label("historyEvent", h.event)}</strong>
              {h.version_number !== null && h.version_number !== undefined && <> · v{h.version_number}</>}
              {h.actor && <> · {h.actor.display_name}</>}
              <HistoryDetails details={h.details} />
            </li>
          ))}
        </ol>
      )}
    </Card>
  );
}

function HistoryDetails({ details }: { details: Record<string, unknown> | null }) {
  const { label } = useI18n();
  if (!details) return null;
  const parts: string[] = [];
  if (typeof details.from_state === "string" || typeof details.to_state === "string")
    parts.push(`${label("versionState", asText(details.from_state ?? ""))} → ${label("versionState", asText(details.to_state ?? ""))}`);
  if (typeof details.reason === "string" && details.reason) parts.push(`“${details.reason}”`);
  if (typeof details.body === "string" && details.body) parts.push(`“${details.body.length > 120 ? `${details.body.slice(0, 119)}…` : details.body}”`);
  if (parts.length === 0) return null;
  return <span className="muted"> — {parts.join(" · ")}</span>;
}
