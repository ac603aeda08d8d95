/**
 * The compliance results of a version (the version as the subject of a check): per result the verdict,
 * and per axis the verdict, worst margin and frequency from the results table; links to the compliance
 * page (``/projects/:p/compliance/:id``, built by the compliance views).
 */
import { api, apiList } from "../../api/http";
import { formatDateTime, formatNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, routePath } from "../../router";
import { Loading, ProblemMessage, useLoad } from "../../ui/common";
import { VerdictBadge } from "../compliance/VerdictBadge";
import { Card } from "./parts";

/** ``compact``: for the review page's side column (one envelope named once, no exceedance column). */
export function ComplianceCard({ projectId, versionId, compact = false }: { projectId: string; versionId: string; compact?: boolean }) {
  const { t, locale } = useI18n();
  const loaded = useLoad(
    async (signal) => {
      const list = await apiList("/api/v1/projects/{project_id}/compliance", { path: { project_id: projectId }, query: { subject_id: versionId, limit: 20 }, signal });
      const latest = list[0];
      const rows = latest
        ? await api("get", "/api/v1/projects/{project_id}/compliance/{compliance_id}/table", { path: { project_id: projectId, compliance_id: latest.id }, signal })
        : [];
      return { list, rows: rows };
    },
    [versionId],
  );
  const latest = loaded.data?.list[0];
  const lines = [...new Set((loaded.data?.rows ?? []).map((r) => r.line))];
  const showLine = !compact || lines.length > 1;
  return (
    <Card
      id="compliance-title"
      title={t("versionCompliance.ofVersion")}
      testId="version-compliance"
      actions={latest ? <VerdictBadge verdict={latest.verdict} testId="compliance-verdict" /> : undefined}
    >
      <ProblemMessage error={loaded.error} compact />
      {loaded.loading && !loaded.data && <Loading />}
      {loaded.data && loaded.data.list.length === 0 && <p className="muted">{t("versionCompliance.none")}</p>}
      {latest && (
        <>
          <p className="muted">
            {t("versionCompliance.latest", { when: formatDateTime(latest.created_at, locale) })}
            {!showLine && lines.length === 1 ? ` ${t("versionCompliance.envelope", { line: lines[0] })}` : ""}{" "}
            <Link to={routePath({ name: "compliance", projectId, complianceId: latest.id })} data-testid="compliance-link">
              {t("versionCompliance.open")}
            </Link>
          </p>
          <div className="table-wrap">
            <table data-testid="compliance-axes">
              <thead>
                <tr>
                  {showLine && <th scope="col">{t("versionCompliance.line")}</th>}
                  <th scope="col">{t("versionCompliance.axis")}</th>
                  <th scope="col">{t("versionCompliance.verdict")}</th>
                  <th scope="col" className="num">{t("versionCompliance.margin")} [dB]</th>
                  <th scope="col" className="num">{t("versionCompliance.worstFreq")} [Hz]</th>
                  {!compact && <th scope="col">{t("versionCompliance.exceedances")}</th>}
                </tr>
              </thead>
              <tbody>
                {loaded.data!.rows.map((r, i) => (
                  <tr key={i} data-axis={r.axis} data-verdict={r.verdict} className={r.verdict === "fail" ? "row-fail" : undefined}>
                    {showLine && <td>{r.line}</td>}
                    <th scope="row">{r.axis}</th>
                    <td>
                      <VerdictBadge verdict={r.verdict} />
                    </td>
                    <td className="num">{formatNumber(r.worst_margin_db, locale, { digits: 3 })}</td>
                    <td className="num">{formatNumber(r.worst_freq_hz, locale, { digits: 5 })}</td>
                    {!compact && <td className="exceedances">{r.exceedances || "—"}</td>}
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
          {loaded.data!.list.length > 1 && (
            <details>
              <summary>{t("versionCompliance.earlier", { n: loaded.data!.list.length - 1 })}</summary>
              <ul className="plain-list">
                {loaded.data!.list.slice(1).map((c) => (
                  <li key={c.id}>
                    <Link to={routePath({ name: "compliance", projectId, complianceId: c.id })}>{formatDateTime(c.created_at, locale)}</Link> <VerdictBadge verdict={c.verdict} />
                  </li>
                ))}
              </ul>
            </details>
          )}
        </>
      )}
    </Card>
  );
}
