import { apiList } from "../../api/http";
import { formatBytes, formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { Link, routePath } from "../../router";
import { Loading, ProblemMessage, useLoad } from "../../ui/common";

/** The analysis results of one equipment, newest first. */
export function AnalysesList({ projectId, equipmentId }: { projectId: string; equipmentId: string }) {
  const { t, locale } = useI18n();
  const list = useLoad(
    (signal) =>
      apiList("/api/v1/projects/{project_id}/analyses", {
        path: { project_id: projectId },
        query: { equipment_id: equipmentId, limit: 20 },
        signal,
      }),
    [equipmentId],
  );
  return (
    <section className="card" aria-labelledby="analyses-title" data-testid="analyses">
      <h2 id="analyses-title">{t("analysis.results")}</h2>
      {list.loading && !list.data && <Loading />}
      <ProblemMessage error={list.error} compact />
      {list.data && list.data.length === 0 && <p className="muted">{t("analysis.noResults")}</p>}
      {list.data && list.data.length > 0 && (
        <div className="table-wrap">
          <table data-testid="analyses-table">
            <thead>
              <tr>
                <th scope="col">{t("analysis.kind")}</th>
                <th scope="col">{t("common.created")}</th>
                <th scope="col" className="num">
                  {t("recording.size")}
                </th>
              </tr>
            </thead>
            <tbody>
              {list.data.map((a) => (
                <tr key={a.id}>
                  <th scope="row">
                    <Link to={routePath({ name: "analysis", projectId, analysisId: a.id })}>{t(`analysisKind.${a.kind}` as MessageKey)}</Link>
                  </th>
                  <td>{formatDateTime(a.created_at, locale)}</td>
                  <td className="num">{formatBytes(a.result_size_bytes, locale)}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
    </section>
  );
}
