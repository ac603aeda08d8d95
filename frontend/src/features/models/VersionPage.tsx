/**
 * A model version (``/projects/:p/models/:m/versions/:v``) with two tabs: the model (plots per
 * representation, parameters with units, conditions, provenance, exports, compliance, time series) and
 * the review (``…/review``: the description document, comments, attachments, history). The state badge
 * and the workflow actions the caller may take are above both.
 */
import { useEffect, useState } from "react";
import { api, apiList } from "../../api/http";
import type { Refusal } from "./actions";
import type { VersionIds } from "./api";
import { provenanceMethod } from "./representation";
import type { VersionRead } from "./types";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, navigate, routePath, withQuery } from "../../router";
import { ProjectBreadcrumbs, Loading, ProblemMessage, useLoad } from "../../ui/common";
import { ActionsBar, NewDraftButton, RefusalNotice } from "../reviews/ActionsBar";
import { AnchorPickerProvider } from "../reviews/anchorContext";
import { canComment, canWriteModel } from "./permissions";
import { useSession } from "../../session";
import { ReviewTab } from "../reviews/ReviewTab";
import { ComplianceCard } from "./ComplianceCard";
import { ShortHash, StateBadge, itemLabel } from "./parts";
import { TimeSeriesCard } from "./TimeSeriesCard";
import { ConditionsCard, ExportsCard, ParametersCard, ProvenanceCard } from "./VersionDetails";
import { VersionPlots } from "./VersionPlots";

export type VersionTab = "model" | "review";

export function VersionPage({ projectId, modelId, versionId, tab }: { projectId: string; modelId: string; versionId: string; tab: VersionTab }) {
  const { t, locale, label } = useI18n();
  const { me } = useSession();
  const ids: VersionIds = { project_id: projectId, model_id: modelId, version_id: versionId };
  const loaded = useLoad(
    async (signal) => {
      const [model, version, versions, project] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}/models/{model_id}", { path: { project_id: projectId, model_id: modelId }, signal }),
        api("get", "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}", { path: ids, signal }),
        apiList("/api/v1/projects/{project_id}/models/{model_id}/versions", { path: { project_id: projectId, model_id: modelId }, signal }),
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
      ]);
      const equipment = await api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: model.equipment_id }, signal });
      return { model, version, versions, project, equipment };
    },
    [versionId],
  );
  const [version, setVersion] = useState<VersionRead | null>(null);
  const [refusal, setRefusal] = useState<Refusal | null>(null);
  const [editorOpen, setEditorOpen] = useState(false);
  const [changes, setChanges] = useState(0); // bumps the review tab's reloads after a transition
  useEffect(() => {
    if (loaded.data) setVersion(loaded.data.version);
  }, [loaded.data]);

  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data || !version) return <Loading />;
  const { model, versions, project, equipment } = loaded.data;
  const previous = versions.filter((v) => v.number < version.number).sort((a, b) => b.number - a.number)[0];
  const modelPath = routePath({ name: "modelVersion", projectId, modelId, versionId });
  const reviewPath = routePath({ name: "versionReview", projectId, modelId, versionId });
  const closed = ["approved", "changes_requested", "withdrawn", "superseded"].includes(version.state);
  const mayContinue = closed && canWriteModel(me, projectId, model.organisation_id);
  const mayComment = !closed && canComment(me, projectId);
  const openEditor = () => {
    setEditorOpen(true);
    if (tab !== "review") navigate(reviewPath);
  };
  return (
    <AnchorPickerProvider ids={ids} enabled={mayComment}>
    <section aria-labelledby="version-title" data-testid="version-page" data-state={version.state}>
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: model.name, to: routePath({ name: "model", projectId, modelId }) },
          { label: `v${version.number}` },
        ]}
      />
      <div className="page-head version-head">
        <div>
          <h1 id="version-title">
            {model.name} <span className="version-number">v{version.number}</span> <StateBadge state={version.state} testId="version-state" />
          </h1>
          <p className="muted">
            {itemLabel(t, model.item)} · {equipment.name} · {t("common.created")} {formatDateTime(version.created_at, locale)}
            {version.state_changed_at ? ` · ${t("version.stateSince", { when: formatDateTime(version.state_changed_at, locale) })}` : ""} · {label("provenance", provenanceMethod(version.provenance))} ·{" "}
            <ShortHash sha={version.content_sha256} />
          </p>
        </div>
        <div className="page-actions">
          {previous && (
            <Link to={withQuery(routePath({ name: "modelDiff", projectId, modelId }), { from: previous.id, to: version.id })} data-testid="diff-previous">
              {t("version.diffPrevious", { from: previous.number, to: version.number })}
            </Link>
          )}
          {mayContinue && (
            <NewDraftButton
              ids={ids}
              onCreated={(v) => navigate(routePath({ name: "versionReview", projectId, modelId, versionId: v.id }))}
            />
          )}
          <ActionsBar
            ids={ids}
            version={version}
            onChanged={(v) => {
              setVersion(v);
              setRefusal(null);
              setChanges((n) => n + 1);
            }}
            onRefused={(r) => {
              setRefusal(r);
              openEditor();
            }}
          />
        </div>
      </div>
      {refusal && <RefusalNotice refusal={refusal} onOpenEditor={editorOpen && tab === "review" ? undefined : openEditor} />}
      <nav className="tabs" aria-label={t("version.tabs")}>
        <Link to={modelPath} aria-current={tab === "model" ? "page" : undefined} data-testid="tab-model">
          {t("version.tabModel")}
        </Link>
        <Link to={reviewPath} aria-current={tab === "review" ? "page" : undefined} data-testid="tab-review">
          {t("version.tabReview")}
        </Link>
      </nav>
      {tab === "model" ? (
        <>
          <VersionPlots projectId={projectId} version={version} modelName={model.name} />
          <div className="grid grid-2 version-grid">
            <ConditionsCard version={version} />
            <ProvenanceCard projectId={projectId} version={version} />
          </div>
          <ComplianceCard projectId={projectId} versionId={version.id} />
          <ParametersCard version={version} />
          <ExportsCard ids={ids} version={version} />
          <TimeSeriesCard projectId={projectId} version={version} modelName={model.name} />
        </>
      ) : (
        <ReviewTab
          refresh={changes}
          ids={ids}
          version={version}
          model={model}
          refusal={refusal}
          editorOpen={editorOpen}
          onEditorOpen={setEditorOpen}
          onDocumentSaved={() => setRefusal(null)}
        />
      )}
    </section>
    </AnchorPickerProvider>
  );
}
