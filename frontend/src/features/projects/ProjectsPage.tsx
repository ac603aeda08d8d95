import { apiList } from "../../api/http";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, routePath } from "../../router";
import { Loading, ProblemMessage, useLoad } from "../../ui/common";

/** The caller's projects. */
export function ProjectsPage() {
  const { t, label, locale } = useI18n();
  const projects = useLoad((signal) => apiList("/api/v1/projects", { signal }), []);
  return (
    <section aria-labelledby="projects-title">
      <h1 id="projects-title">{t("projects.title")}</h1>
      {projects.loading && <Loading />}
      <ProblemMessage error={projects.error} />
      {projects.data && projects.data.length === 0 && <p>{t("projects.none")}</p>}
      {projects.data && projects.data.length > 0 && (
        <ul className="cards" data-testid="projects">
          {projects.data.map((p) => (
            <li key={p.id} className="card project-card">
              <h2>
                <Link to={routePath({ name: "project", projectId: p.id })}>{p.name}</Link>
              </h2>
              <p>{p.description}</p>
              <p className="muted">
                {t("projects.myRole")}: {p.my_role ? label("role", p.my_role) : t("role.site_admin")} · {t("common.created")}{" "}
                {formatDateTime(p.created_at, locale)}
              </p>
            </li>
          ))}
        </ul>
      )}
    </section>
  );
}
