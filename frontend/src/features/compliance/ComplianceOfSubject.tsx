/** The compliance results of one subject (an analysis or a model version) and the way to check it. */
import "./compliance.css";
import { apiList } from "../../api/http";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, routePath, withQuery } from "../../router";
import { ProblemMessage, useLoad } from "../../ui/common";
import { VerdictBadge } from "./VerdictBadge";

export function ComplianceOfSubject({ projectId, subjectId, canCheck }: { projectId: string; subjectId: string; canCheck: boolean }) {
  const { t, locale } = useI18n();
  const list = useLoad(
    (signal) => apiList("/api/v1/projects/{project_id}/compliance", { path: { project_id: projectId }, query: { subject_id: subjectId, limit: 10 }, signal }),
    [subjectId],
  );
  const sets = useLoad((signal) => apiList("/api/v1/projects/{project_id}/requirement-sets", { path: { project_id: projectId }, signal }), [projectId]);
  const setName = (id: string | null | undefined) => sets.data?.find((s) => s.id === id)?.name ?? "—";
  return (
    <section className="card" aria-labelledby="subject-compliance-title" data-testid="subject-compliance">
      <div className="page-head">
        <h2 id="subject-compliance-title">{t("compliance.ofSubject")}</h2>
        {canCheck && (
          <Link className="button" to={withQuery(routePath({ name: "complianceNew", projectId }), { analysis: subjectId })} data-testid="check-compliance">
            {t("compliance.check")}
          </Link>
        )}
      </div>
      <ProblemMessage error={list.error} compact />
      {list.data && list.data.length === 0 && <p className="muted">{t("compliance.noneForSubject")}</p>}
      {list.data && list.data.length > 0 && (
        <ul className="plain-list">
          {list.data.map((r) => (
            <li key={r.id}>
              <VerdictBadge verdict={r.verdict} />{" "}
              <Link to={routePath({ name: "compliance", projectId, complianceId: r.id })}>
                {t("compliance.against", { requirement: setName(r.requirement_set_id) })}
              </Link>{" "}
              <span className="muted">{formatDateTime(r.created_at, locale)}</span>
            </li>
          ))}
        </ul>
      )}
    </section>
  );
}
