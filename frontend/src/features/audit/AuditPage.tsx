import { useState, type FormEvent } from "react";
import { api, apiList } from "../../api/http";
import { formatDateTime, formatNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { ProjectBreadcrumbs, Loading, ProblemMessage, SelectField, TextField, useLoad } from "../../ui/common";
import { auditQuery, pageRange, type AuditFilters } from "./audit";

const COMMON_ACTIONS = ["equipment.*", "campaign.*", "run.*", "recording.*", "membership.*", "project.*"];

/** The project's audit log (reviewers and admins): filter by action and actor, newest first, in pages. */
export function AuditPage({ projectId }: { projectId: string }) {
  const { t, locale } = useI18n();
  const [draft, setDraft] = useState<AuditFilters>({ action: "", actorId: "" });
  const [filters, setFilters] = useState<AuditFilters>({ action: "", actorId: "" });
  const [page, setPage] = useState(0);
  const project = useLoad((signal) => api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }), [projectId]);
  const members = useLoad(
    (signal) => apiList("/api/v1/projects/{project_id}/members", { path: { project_id: projectId }, signal }),
    [projectId],
  );
  const events = useLoad(
    (signal) =>
      api("get", "/api/v1/projects/{project_id}/audit", {
        path: { project_id: projectId },
        query: auditQuery(filters, page),
        signal,
      }),
    [projectId, filters.action, filters.actorId, page],
  );

  const apply = (e: FormEvent) => {
    e.preventDefault();
    setFilters(draft);
    setPage(0);
  };
  const data = events.data;
  const range = data ? pageRange(data.offset, data.items.length, data.total) : null;

  return (
    <section aria-labelledby="audit-title">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.data?.name ?? "…"}
        items={[
          { label: t("nav.audit") },
        ]}
      />
      <h1 id="audit-title">{t("audit.title")}</h1>
      <form className="card form filters" onSubmit={apply} aria-label={t("audit.filters")}>
        <div className="grid grid-3">
          <TextField
            label={t("audit.action")}
            value={draft.action}
            onChange={(v) => setDraft((d) => ({ ...d, action: v }))}
            hint={t("audit.actionHint")}
            list="audit-actions"
          />
          <datalist id="audit-actions">
            {COMMON_ACTIONS.map((a) => (
              <option key={a} value={a} />
            ))}
          </datalist>
          <SelectField
            label={t("audit.actor")}
            value={draft.actorId}
            onChange={(v) => setDraft((d) => ({ ...d, actorId: v }))}
            options={[
              { value: "", label: t("audit.anyone") },
              ...(members.data ?? []).map((m) => ({ value: m.user.id, label: `${m.user.display_name} <${m.user.email}>` })),
            ]}
          />
          <div className="actions actions-inline">
            <button type="submit" className="button-primary">
              {t("audit.apply")}
            </button>
            <button
              type="button"
              onClick={() => {
                setDraft({ action: "", actorId: "" });
                setFilters({ action: "", actorId: "" });
                setPage(0);
              }}
            >
              {t("audit.clear")}
            </button>
          </div>
        </div>
      </form>
      <ProblemMessage error={events.error} />
      {events.loading && !data && <Loading />}
      {data && (
        <>
          <p className="muted" data-testid="audit-count" aria-live="polite">
            {data.total === 0
              ? t("audit.none")
              : t("audit.showing", { first: formatNumber(range!.first, locale), last: formatNumber(range!.last, locale), total: formatNumber(data.total, locale) })}
          </p>
          {data.items.length > 0 && (
            <div className="table-wrap">
              <table data-testid="audit-table" className="audit">
                <thead>
                  <tr>
                    <th scope="col">{t("audit.when")}</th>
                    <th scope="col">{t("audit.actor")}</th>
                    <th scope="col">{t("audit.action")}</th>
                    <th scope="col">{t("audit.object")}</th>
                    <th scope="col">{t("audit.via")}</th>
                    <th scope="col">{t("audit.details")}</th>
                  </tr>
                </thead>
                <tbody>
                  {data.items.map((ev) => (
                    <tr key={ev.id}>
                      <td>{formatDateTime(ev.occurred_at, locale)}</td>
                      <td>{ev.actor_email ?? "—"}</td>
                      <th scope="row">
                        <code>{ev.action}</code>
                      </th>
                      <td>
                        {ev.object_type ?? "—"}
                        {ev.object_id && <code className="muted"> {ev.object_id.slice(0, 8)}</code>}
                      </td>
                      <td>{ev.auth_method ?? "—"}</td>
                      <td className="details">
                        <code>{Object.keys(ev.details ?? {}).length ? JSON.stringify(ev.details) : ""}</code>
                      </td>
                    </tr>
                  ))}
                </tbody>
              </table>
            </div>
          )}
          <nav className="pager" aria-label={t("audit.pages")}>
            <button type="button" disabled={!range?.hasPrev} onClick={() => setPage((p) => Math.max(0, p - 1))}>
              {t("audit.previous")}
            </button>
            <button type="button" disabled={!range?.hasNext} onClick={() => setPage((p) => p + 1)}>
              {t("audit.next")}
            </button>
          </nav>
        </>
      )}
    </section>
  );
}
