import { useContext, useId } from "react";
import { LANGUAGES, useI18n, type Lang } from "../i18n/i18n";
import { canReadAudit, membershipIn } from "../permissions";
import { Link, routePath, routeProject, type Route } from "../router";
import { SessionContext } from "../session";

export function TopBar({ route }: { route: Route }) {
  const { t, lang, setLang, label } = useI18n();
  const session = useContext(SessionContext);
  const langId = useId();
  const projectId = routeProject(route);
  const me = session?.me ?? null;
  const membership = membershipIn(me, projectId) ?? (me && me.memberships.length === 1 ? me.memberships[0] : null);
  const roleText = membership
    ? `${label("role", membership.role)}${membership.organisation_name ? ` · ${membership.organisation_name}` : ""}`
    : me?.is_site_admin
      ? t("role.site_admin")
      : "";

  return (
    <header className="topbar">
      <Link to="/" className="brand">
        {t("app.name")}
      </Link>
      <nav aria-label={t("nav.main")} className="topnav">
        {session && (
          <>
            <Link to={routePath({ name: "projects" })} aria-current={route.name === "projects" ? "page" : undefined}>
              {t("nav.projects")}
            </Link>
            {projectId && (
              <Link to={routePath({ name: "inbox", projectId })} aria-current={route.name === "inbox" ? "page" : undefined} data-testid="inbox-link">
                {t("nav.inbox")}
              </Link>
            )}
            {projectId && canReadAudit(me, projectId) && (
              <Link to={routePath({ name: "audit", projectId })} aria-current={route.name === "audit" ? "page" : undefined}>
                {t("nav.audit")}
              </Link>
            )}
            <Link to={routePath({ name: "tokens" })} aria-current={route.name === "tokens" ? "page" : undefined}>
              {t("nav.tokens")}
            </Link>
          </>
        )}
        <a href="/api/docs">{t("nav.apiDocs")}</a>
      </nav>
      <div className="topbar-right">
        <label htmlFor={langId} className="lang-label">
          {t("nav.language")}
        </label>
        <select id={langId} value={lang} onChange={(e) => setLang(e.target.value as Lang)} data-testid="language">
          {LANGUAGES.map((l) => (
            <option key={l.code} value={l.code} lang={l.code}>
              {l.label}
            </option>
          ))}
        </select>
        {session && (
          <>
            <span className="whoami" data-testid="whoami">
              <span className="whoami-name">{session.me.display_name}</span>
              {roleText && <span className="whoami-role" data-testid="role">{roleText}</span>}
            </span>
            <button type="button" className="button-quiet" onClick={() => void session.signOut()}>
              {t("auth.signOut")}
            </button>
          </>
        )}
      </div>
    </header>
  );
}
