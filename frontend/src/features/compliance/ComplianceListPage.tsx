/**
 * The compliance results of a project (``/projects/:p/compliance?equipment=``), newest first: what was
 * judged against which requirement set, and the verdict; the way to start another check.
 */
import "./compliance.css";
import { api, apiList } from "../../api/http";
import type { ReportSummary } from "./verdict";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { canRunAnalysis } from "../../permissions";
import { Link, navigate, routePath, useSearchParams, withQuery } from "../../router";
import { useSession } from "../../session";
import { Breadcrumbs, Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { VerdictBadge } from "./VerdictBadge";

const PAGE = 25;

export function ComplianceListPage({ projectId }: { projectId: string }) {
  const { t, locale } = useI18n();
  const { me } = useSession();
  const search = useSearchParams();
  const equipmentId = search.get("equipment") ?? "";
  const context = useLoad(
    async (signal) => {
      const [project, equipment, sets] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/equipment", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/requirement-sets", { path: { project_id: projectId }, signal }),
      ]);
      return { project, equipment, sets };
    },
    [projectId],
  );
  const results = useLoad(
    async (signal) => {
      const list = await apiList("/api/v1/projects/{project_id}/compliance", {
        path: { project_id: projectId },
        query: { equipment_id: equipmentId || undefined, limit: PAGE },
        signal,
      });
      // The list does not say what was judged: read each report of the page for its subject.
      return Promise.all(
        list.map((r) => api("get", "/api/v1/projects/{project_id}/compliance/{compliance_id}", { path: { project_id: projectId, compliance_id: r.id }, signal })),
      );
    },
    [projectId, equipmentId],
  );
  if (context.error) return <ProblemMessage error={context.error} />;
  if (!context.data) return <Loading />;
  const { project, equipment, sets } = context.data;
  const equipmentName = (id: string) => equipment.find((e) => e.id === id)?.name ?? "—";
  const setName = (id: string | null | undefined) => sets.find((s) => s.id === id)?.name;
  const canRun = canRunAnalysis(me, projectId);
  return (
    <section aria-labelledby="compliance-list-title">
      <Breadcrumbs items={[{ label: t("nav.projects"), to: "/" }, { label: project.name, to: routePath({ name: "project", projectId }) }, { label: t("compliance.results") }]} />
      <div className="page-head">
        <h1 id="compliance-list-title">{t("compliance.results")}</h1>
        <div className="page-actions">
          <Link to={routePath({ name: "requirements", projectId })}>{t("requirements.title")}</Link>
          {canRun && (
            <Link className="button button-primary" to={withQuery(routePath({ name: "complianceNew", projectId }), {})} data-testid="new-compliance">
              {t("compliance.check")}
            </Link>
          )}
        </div>
      </div>
      <div className="filters grid grid-3">
        <SelectField
          label={t("equipment.title")}
          value={equipmentId}
          onChange={(v) => navigate(withQuery(routePath({ name: "complianceList", projectId }), { equipment: v || null }), { replace: true })}
          options={[{ value: "", label: t("compliance.allEquipment") }, ...equipment.map((e) => ({ value: e.id, label: e.name }))]}
        />
      </div>
      {results.loading && !results.data && <Loading />}
      <ProblemMessage error={results.error} />
      {results.data && results.data.length === 0 && <p data-testid="no-compliance">{t("compliance.none")}</p>}
      {results.data && results.data.length > 0 && (
        <div className="table-wrap">
          <table data-testid="compliance-table">
            <caption className="sr-only">{t("compliance.results")}</caption>
            <thead>
              <tr>
                <th scope="col">{t("compliance.verdict")}</th>
                <th scope="col">{t("compliance.subject")}</th>
                <th scope="col">{t("equipment.title")}</th>
                <th scope="col">{t("compliance.requirement")}</th>
                <th scope="col">{t("common.created")}</th>
              </tr>
            </thead>
            <tbody>
              {results.data.map((r) => {
                const s = (r.summary as ReportSummary).subject ?? {};
                const subject =
                  s.kind === "analysis"
                    ? t("compliance.subjectAnalysis", { kind: t(`analysisKind.${s.analysis_kind ?? "spectrum"}` as MessageKey), run: s.run ?? "" })
                    : t("compliance.subjectModel", { model: s.model_name ?? "", version: s.version_number ?? "" });
                return (
                  <tr key={r.id}>
                    <td>
                      <VerdictBadge verdict={r.verdict} />
                    </td>
                    <th scope="row">
                      <Link to={routePath({ name: "compliance", projectId, complianceId: r.id })} data-testid="compliance-link">
                        {subject}
                      </Link>
                    </th>
                    <td>{equipmentName(r.equipment_id)}</td>
                    <td>{setName(r.requirement_set_id) ?? (r.requirement as { name?: string }).name ?? "—"}</td>
                    <td className="nowrap">{formatDateTime(r.created_at, locale)}</td>
                  </tr>
                );
              })}
            </tbody>
          </table>
        </div>
      )}
    </section>
  );
}
