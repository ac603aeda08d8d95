/**
 * The project's requirement sets (``/projects/:p/requirements``): what each bounds (lines, axes,
 * quantities, bands); reviewers create, duplicate and edit them, everyone else reads them.
 */
import "../compliance/compliance.css";
import { api, apiList } from "../../api/http";
import { formatDateTime, formatRange } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { canWriteRequirements } from "./access";
import { Link, routePath, withQuery } from "../../router";
import { useSession } from "../../session";
import { Breadcrumbs, Loading, ProblemMessage, useLoad } from "../../ui/common";

export function RequirementsListPage({ projectId }: { projectId: string }) {
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const loaded = useLoad(
    async (signal) => {
      const [project, sets] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/requirement-sets", { path: { project_id: projectId }, signal }),
      ]);
      return { project, sets };
    },
    [projectId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { project, sets } = loaded.data;
  const canWrite = canWriteRequirements(me, projectId);
  return (
    <section aria-labelledby="requirements-title">
      <Breadcrumbs items={[{ label: t("nav.projects"), to: "/" }, { label: project.name, to: routePath({ name: "project", projectId }) }, { label: t("requirements.title") }]} />
      <div className="page-head">
        <div>
          <h1 id="requirements-title">{t("requirements.title")}</h1>
          <p className="lead">{t("requirements.lead")}</p>
        </div>
        <div className="page-actions">
          <Link to={routePath({ name: "complianceList", projectId })}>{t("compliance.results")}</Link>
          {canWrite && (
            <Link className="button button-primary" to={routePath({ name: "requirementNew", projectId })} data-testid="new-requirement">
              {t("requirements.new")}
            </Link>
          )}
        </div>
      </div>
      {!canWrite && <p className="notice">{t("requirements.readOnly")}</p>}
      {sets.length === 0 ? (
        <p>{t("requirements.none")}</p>
      ) : (
        <div className="table-wrap">
          <table data-testid="requirements-table">
            <caption className="sr-only">{t("requirements.title")}</caption>
            <thead>
              <tr>
                <th scope="col">{t("requirements.name")}</th>
                <th scope="col">{t("requirements.item")}</th>
                <th scope="col">{t("requirements.lines")}</th>
                <th scope="col">{t("requirements.band")}</th>
                <th scope="col">{t("requirements.updated")}</th>
                {canWrite && <th scope="col"><span className="sr-only">{t("requirements.actions")}</span></th>}
              </tr>
            </thead>
            <tbody>
              {sets.map((s) => {
                const bands = s.summary.flatMap((l) => Object.values(l.band_hz));
                const lo = bands.length ? Math.min(...bands.map((b) => b[0])) : null;
                const hi = bands.length ? Math.max(...bands.map((b) => b[1])) : null;
                return (
                  <tr key={s.id}>
                    <th scope="row">
                      <Link to={routePath({ name: "requirement", projectId, requirementSetId: s.id })}>{s.name}</Link>
                    </th>
                    <td>{label("reqItem", s.item)}</td>
                    <td>
                      <ul className="plain-list">
                        {s.summary.map((l) => (
                          <li key={l.name}>
                            <strong>{l.name}</strong>: {l.axes.join(", ")}
                            <span className="muted"> — {[...new Set(Object.values(l.quantities))].join("; ")}</span>
                          </li>
                        ))}
                      </ul>
                    </td>
                    <td className="nowrap">{formatRange(lo, hi, "Hz", locale)}</td>
                    <td className="nowrap">{formatDateTime(s.updated_at, locale)}</td>
                    {canWrite && (
                      <td>
                        <Link to={withQuery(routePath({ name: "requirementNew", projectId }), { from: s.id })}>{t("requirements.duplicate")}</Link>
                      </td>
                    )}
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
