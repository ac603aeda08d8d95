import { useCallback, useEffect, useMemo, useState } from "react";
import { fetchReadiness, readinessSummary, type Readiness } from "./api/health";
import { api, onUnauthenticated, setCsrfToken } from "./api/http";
import { ApiError, describeProblem } from "./api/problem";
import type { MeRead, SessionRead } from "./api/types";
import { I18nProvider, useI18n } from "./i18n/i18n";
import { navigate, parseRoute, routePath, usePathname, type Route } from "./router";
import { SessionContext, type SessionState } from "./session";
import { TopBar } from "./ui/TopBar";
import { SignIn } from "./features/auth/SignIn";
import { ProjectsPage } from "./features/projects/ProjectsPage";
import { ProjectDashboard } from "./features/projects/ProjectDashboard";
import { EquipmentPage } from "./features/equipment/EquipmentPage";
import { RunPage } from "./features/measurements/RunPage";
import { RecordingPage } from "./features/measurements/RecordingPage";
import { TokensPage } from "./features/auth/TokensPage";
import { AuditPage } from "./features/audit/AuditPage";
import { AnalysePage } from "./features/analysis/AnalysePage";
import { WaterfallFormPage } from "./features/analysis/WaterfallFormPage";
import { AnalysisPage } from "./features/analysis/AnalysisPage";
import { ModelsPage } from "./features/models/ModelsPage";
import { ModelPage } from "./features/models/ModelPage";
import { VersionPage } from "./features/models/VersionPage";
import { DiffPage } from "./features/models/DiffPage";
import { BuildModelPage } from "./features/models/BuildModelPage";
import { InboxPage } from "./features/reviews/InboxPage";
import { BudgetConfigPage } from "./features/budget/BudgetConfigPage";
import { BudgetPage } from "./features/budget/BudgetPage";
import { ComplianceListPage } from "./features/compliance/ComplianceListPage";
import { CompliancePage } from "./features/compliance/CompliancePage";
import { ComplianceStartPage } from "./features/compliance/ComplianceStartPage";
import { RequirementsListPage } from "./features/requirements/RequirementsListPage";
import { RequirementEditorPage } from "./features/requirements/RequirementEditorPage";
import { CampbellPage } from "./features/dynamics/CampbellPage";
import { WheelFitPage } from "./features/dynamics/WheelFitPage";
import { Loading } from "./ui/common";

export function App() {
  return (
    <I18nProvider>
      <Shell />
    </I18nProvider>
  );
}

type Auth =
  | { status: "loading" }
  | { status: "anonymous"; ended: boolean }
  | { status: "signed-in"; session: SessionRead; me: MeRead };

function Shell() {
  const { t } = useI18n();
  const pathname = usePathname();
  const route = useMemo(() => parseRoute(pathname), [pathname]);
  const [auth, setAuth] = useState<Auth>({ status: "loading" });

  const enter = useCallback(async (session: SessionRead) => {
    setCsrfToken(session.csrf_token);
    const me = await api("get", "/api/v1/me");
    setAuth({ status: "signed-in", session, me });
  }, []);

  useEffect(() => {
    onUnauthenticated(() => {
      setCsrfToken(null);
      setAuth({ status: "anonymous", ended: true });
    });
    api("get", "/api/v1/auth/session")
      .then(enter)
      .catch(() => setAuth({ status: "anonymous", ended: false }));
    return () => onUnauthenticated(null);
  }, [enter]);

  const signOut = useCallback(async () => {
    try {
      await api("post", "/api/v1/auth/sign-out");
    } finally {
      setCsrfToken(null);
      setAuth({ status: "anonymous", ended: false });
      navigate("/sign-in");
    }
  }, []);

  const sessionState: SessionState | null = useMemo(
    () => (auth.status === "signed-in" ? { session: auth.session, me: auth.me, signOut } : null),
    [auth, signOut],
  );

  useEffect(() => {
    // After signing in on /sign-in, go to the projects.
    if (auth.status === "signed-in" && route.name === "signin") navigate("/", { replace: true });
  }, [auth.status, route.name]);

  let body;
  if (auth.status === "loading") body = <Loading />;
  else if (auth.status === "anonymous")
    body = <SignIn ended={auth.ended} onSignedIn={(s) => enter(s)} />;
  else body = <RouteView route={route} />;

  return (
    <SessionContext.Provider value={sessionState}>
      <div className="shell">
        <a className="skip-link" href="#main">
          {t("nav.skip")}
        </a>
        <TopBar route={route} />
        <main id="main" tabIndex={-1}>
          {body}
        </main>
        <StatusFooter />
      </div>
    </SessionContext.Provider>
  );
}

function RouteView({ route }: { route: Route }) {
  const { t } = useI18n();
  switch (route.name) {
    case "projects":
    case "signin":
      return <ProjectsPage />;
    case "project":
      return <ProjectDashboard key={route.projectId} projectId={route.projectId} />;
    case "equipment":
      return <EquipmentPage key={route.equipmentId} projectId={route.projectId} equipmentId={route.equipmentId} />;
    case "run":
      return <RunPage key={route.runId} projectId={route.projectId} runId={route.runId} />;
    case "recording":
      return <RecordingPage key={route.recordingId} projectId={route.projectId} recordingId={route.recordingId} />;
    case "audit":
      return <AuditPage key={route.projectId} projectId={route.projectId} />;
    case "analyse":
      return <AnalysePage key={route.runId} projectId={route.projectId} runId={route.runId} />;
    case "waterfallForm":
      return <WaterfallFormPage key={route.campaignId} projectId={route.projectId} campaignId={route.campaignId} />;
    case "analysis":
      return <AnalysisPage key={route.analysisId} projectId={route.projectId} analysisId={route.analysisId} />;
    case "models":
      return <ModelsPage key={route.projectId} projectId={route.projectId} />;
    case "model":
      return <ModelPage key={route.modelId} projectId={route.projectId} modelId={route.modelId} />;
    case "modelVersion":
    case "versionReview":
      return (
        <VersionPage
          key={route.versionId}
          projectId={route.projectId}
          modelId={route.modelId}
          versionId={route.versionId}
          tab={route.name === "versionReview" ? "review" : "model"}
        />
      );
    case "modelDiff":
      return <DiffPage key={route.modelId} projectId={route.projectId} modelId={route.modelId} />;
    case "buildModel":
      return <BuildModelPage key={route.equipmentId} projectId={route.projectId} equipmentId={route.equipmentId} />;
    case "inbox":
      return <InboxPage key={route.projectId} projectId={route.projectId} />;
    case "complianceList":
      return <ComplianceListPage key={route.projectId} projectId={route.projectId} />;
    case "complianceNew":
      return <ComplianceStartPage key={route.projectId} projectId={route.projectId} />;
    case "compliance":
      return <CompliancePage key={route.complianceId} projectId={route.projectId} complianceId={route.complianceId} />;
    case "budget":
      return <BudgetPage key={route.projectId} projectId={route.projectId} />;
    case "budgetConfig":
      return <BudgetConfigPage key={route.projectId} projectId={route.projectId} />;
    case "requirements":
      return <RequirementsListPage key={route.projectId} projectId={route.projectId} />;
    case "requirementNew":
      return <RequirementEditorPage key="new" projectId={route.projectId} requirementSetId={null} />;
    case "requirement":
      return <RequirementEditorPage key={route.requirementSetId} projectId={route.projectId} requirementSetId={route.requirementSetId} />;
    case "campbell":
      return <CampbellPage key={route.equipmentId} projectId={route.projectId} equipmentId={route.equipmentId} />;
    case "wheelFit":
      return <WheelFitPage key={route.resultId} projectId={route.projectId} resultId={route.resultId} />;
    case "tokens":
      return <TokensPage />;
    case "notFound":
      return (
        <section>
          <h1>{t("problem.pageNotFound")}</h1>
          <p>
            <code>{route.path}</code>
          </p>
          <p>
            <a href={routePath({ name: "projects" })}>{t("nav.projects")}</a>
          </p>
        </section>
      );
  }
}

/** The server's readiness, small, at the bottom of every page. */
function StatusFooter() {
  const { t } = useI18n();
  const [readiness, setReadiness] = useState<Readiness | null>(null);
  const [error, setError] = useState<string | null>(null);
  useEffect(() => {
    fetchReadiness()
      .then(setReadiness)
      .catch((e: unknown) => setError(e instanceof ApiError ? describeProblem(e.problem) : String(e)));
  }, []);
  const summary = readiness ? readinessSummary(readiness) : null;
  return (
    <footer className="status-footer" aria-label={t("footer.status")}>
      {summary && (
        <span className={summary.ok ? "ok" : "bad"} title={readiness?.checks.map((c) => `${c.name}: ${c.detail}`).join("\n")}>
          <span aria-hidden="true">{summary.ok ? "● " : "✕ "}</span>
          <span data-testid="readiness">
            {summary.ok
              ? t("footer.ready", { version: readiness?.version ?? "" })
              : t("footer.notReady", {
                  checks: (readiness?.checks ?? [])
                    .filter((c) => !c.ok)
                    .map((c) => `${c.name} (${c.detail})`)
                    .join(", "),
                })}
          </span>
        </span>
      )}
      {error && (
        <span data-testid="readiness" className="bad">
          {error}
        </span>
      )}
      {!summary && !error && <span data-testid="readiness">{t("footer.checking")}</span>}
    </footer>
  );
}
