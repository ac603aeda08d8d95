/**
 * A small path router: the server answers every non-API path with index.html, so the app reads
 * ``location.pathname``, and links push history entries without reloading.
 */
import { useEffect, useState, type AnchorHTMLAttributes, type MouseEvent } from "react";

export type Route =
  | { name: "projects" }
  | { name: "project"; projectId: string }
  | { name: "equipment"; projectId: string; equipmentId: string }
  | { name: "run"; projectId: string; runId: string }
  | { name: "recording"; projectId: string; recordingId: string }
  | { name: "audit"; projectId: string }
  | { name: "analyse"; projectId: string; runId: string }
  | { name: "waterfallForm"; projectId: string; campaignId: string }
  | { name: "analysis"; projectId: string; analysisId: string }
  | { name: "complianceList"; projectId: string }
  | { name: "complianceNew"; projectId: string }
  | { name: "compliance"; projectId: string; complianceId: string }
  | { name: "requirements"; projectId: string }
  | { name: "budget"; projectId: string }
  | { name: "budgetConfig"; projectId: string }
  | { name: "requirementNew"; projectId: string }
  | { name: "requirement"; projectId: string; requirementSetId: string }
  | { name: "campbell"; projectId: string; equipmentId: string }
  | { name: "wheelFit"; projectId: string; resultId: string }
  | { name: "models"; projectId: string }
  | { name: "model"; projectId: string; modelId: string }
  | { name: "modelVersion"; projectId: string; modelId: string; versionId: string }
  | { name: "versionReview"; projectId: string; modelId: string; versionId: string }
  | { name: "modelDiff"; projectId: string; modelId: string }
  | { name: "buildModel"; projectId: string; equipmentId: string }
  | { name: "inbox"; projectId: string }
  | { name: "tokens" }
  | { name: "signin" }
  | { name: "notFound"; path: string };

const ID = "([^/]+)";
const PATTERNS: [RegExp, (m: string[]) => Route][] = [
  [/^\/?$/, () => ({ name: "projects" })],
  [/^\/projects\/?$/, () => ({ name: "projects" })],
  [new RegExp(`^/projects/${ID}/?$`), (m) => ({ name: "project", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/equipment/${ID}/?$`), (m) => ({ name: "equipment", projectId: m[1], equipmentId: m[2] })],
  [new RegExp(`^/projects/${ID}/runs/${ID}/?$`), (m) => ({ name: "run", projectId: m[1], runId: m[2] })],
  [new RegExp(`^/projects/${ID}/recordings/${ID}/?$`), (m) => ({ name: "recording", projectId: m[1], recordingId: m[2] })],
  [new RegExp(`^/projects/${ID}/audit/?$`), (m) => ({ name: "audit", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/runs/${ID}/analyse/?$`), (m) => ({ name: "analyse", projectId: m[1], runId: m[2] })],
  [new RegExp(`^/projects/${ID}/campaigns/${ID}/waterfall/?$`), (m) => ({ name: "waterfallForm", projectId: m[1], campaignId: m[2] })],
  [new RegExp(`^/projects/${ID}/analyses/${ID}/?$`), (m) => ({ name: "analysis", projectId: m[1], analysisId: m[2] })],
  [new RegExp(`^/projects/${ID}/compliance/?$`), (m) => ({ name: "complianceList", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/compliance/new/?$`), (m) => ({ name: "complianceNew", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/compliance/${ID}/?$`), (m) => ({ name: "compliance", projectId: m[1], complianceId: m[2] })],
  [new RegExp(`^/projects/${ID}/requirements/?$`), (m) => ({ name: "requirements", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/budget/?$`), (m) => ({ name: "budget", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/budget/config/?$`), (m) => ({ name: "budgetConfig", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/requirements/new/?$`), (m) => ({ name: "requirementNew", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/requirements/${ID}/?$`), (m) => ({ name: "requirement", projectId: m[1], requirementSetId: m[2] })],
  [new RegExp(`^/projects/${ID}/equipment/${ID}/campbell/?$`), (m) => ({ name: "campbell", projectId: m[1], equipmentId: m[2] })],
  [new RegExp(`^/projects/${ID}/dynamics/results/${ID}/?$`), (m) => ({ name: "wheelFit", projectId: m[1], resultId: m[2] })],
  [new RegExp(`^/projects/${ID}/models/?$`), (m) => ({ name: "models", projectId: m[1] })],
  [new RegExp(`^/projects/${ID}/models/${ID}/?$`), (m) => ({ name: "model", projectId: m[1], modelId: m[2] })],
  [new RegExp(`^/projects/${ID}/models/${ID}/versions/${ID}/?$`), (m) => ({ name: "modelVersion", projectId: m[1], modelId: m[2], versionId: m[3] })],
  [new RegExp(`^/projects/${ID}/models/${ID}/versions/${ID}/review/?$`), (m) => ({ name: "versionReview", projectId: m[1], modelId: m[2], versionId: m[3] })],
  [new RegExp(`^/projects/${ID}/models/${ID}/diff/?$`), (m) => ({ name: "modelDiff", projectId: m[1], modelId: m[2] })],
  [new RegExp(`^/projects/${ID}/equipment/${ID}/build-model/?$`), (m) => ({ name: "buildModel", projectId: m[1], equipmentId: m[2] })],
  [new RegExp(`^/projects/${ID}/inbox/?$`), (m) => ({ name: "inbox", projectId: m[1] })],
  [/^\/tokens\/?$/, () => ({ name: "tokens" })],
  [/^\/sign-in\/?$/, () => ({ name: "signin" })],
];

export function parseRoute(pathname: string): Route {
  for (const [re, make] of PATTERNS) {
    const m = re.exec(pathname);
    if (m) return make(m.map((part, i) => (i === 0 ? part : decodeURIComponent(part))));
  }
  return { name: "notFound", path: pathname };
}

const enc = encodeURIComponent;

export function routePath(route: Route): string {
  switch (route.name) {
    case "projects":
      return "/";
    case "project":
      return `/projects/${enc(route.projectId)}`;
    case "equipment":
      return `/projects/${enc(route.projectId)}/equipment/${enc(route.equipmentId)}`;
    case "run":
      return `/projects/${enc(route.projectId)}/runs/${enc(route.runId)}`;
    case "recording":
      return `/projects/${enc(route.projectId)}/recordings/${enc(route.recordingId)}`;
    case "audit":
      return `/projects/${enc(route.projectId)}/audit`;
    case "analyse":
      return `/projects/${enc(route.projectId)}/runs/${enc(route.runId)}/analyse`;
    case "waterfallForm":
      return `/projects/${enc(route.projectId)}/campaigns/${enc(route.campaignId)}/waterfall`;
    case "analysis":
      return `/projects/${enc(route.projectId)}/analyses/${enc(route.analysisId)}`;
    case "complianceList":
      return `/projects/${enc(route.projectId)}/compliance`;
    case "complianceNew":
      return `/projects/${enc(route.projectId)}/compliance/new`;
    case "compliance":
      return `/projects/${enc(route.projectId)}/compliance/${enc(route.complianceId)}`;
    case "requirements":
      return `/projects/${enc(route.projectId)}/requirements`;
    case "requirementNew":
      return `/projects/${enc(route.projectId)}/requirements/new`;
    case "budget":
      return `/projects/${enc(route.projectId)}/budget`;
    case "budgetConfig":
      return `/projects/${enc(route.projectId)}/budget/config`;
    case "requirement":
      return `/projects/${enc(route.projectId)}/requirements/${enc(route.requirementSetId)}`;
    case "campbell":
      return `/projects/${enc(route.projectId)}/equipment/${enc(route.equipmentId)}/campbell`;
    case "wheelFit":
      return `/projects/${enc(route.projectId)}/dynamics/results/${enc(route.resultId)}`;
    case "models":
      return `/projects/${enc(route.projectId)}/models`;
    case "model":
      return `/projects/${enc(route.projectId)}/models/${enc(route.modelId)}`;
    case "modelVersion":
      return `/projects/${enc(route.projectId)}/models/${enc(route.modelId)}/versions/${enc(route.versionId)}`;
    case "versionReview":
      return `/projects/${enc(route.projectId)}/models/${enc(route.modelId)}/versions/${enc(route.versionId)}/review`;
    case "modelDiff":
      return `/projects/${enc(route.projectId)}/models/${enc(route.modelId)}/diff`;
    case "buildModel":
      return `/projects/${enc(route.projectId)}/equipment/${enc(route.equipmentId)}/build-model`;
    case "inbox":
      return `/projects/${enc(route.projectId)}/inbox`;
    case "tokens":
      return "/tokens";
    case "signin":
      return "/sign-in";
    case "notFound":
      return route.path;
  }
}

/** The project a route is in, if any (for the role shown in the top bar). */
export function routeProject(route: Route): string | null {
  return "projectId" in route ? route.projectId : null;
}

const CHANGE = "dmhub:navigate";

export function navigate(to: string, options: { replace?: boolean } = {}): void {
  if (to === window.location.pathname + window.location.search) return;
  rememberScroll();
  if (options.replace) window.history.replaceState(null, "", to);
  else window.history.pushState(null, "", to);
  window.dispatchEvent(new Event(CHANGE));
  window.scrollTo?.(0, 0);
}

// --- the scroll position on Back / Forward (issue #19 item 7) ------------------------------------------

const SCROLL_KEY = "dmhubScrollY";
/** How long a page may take to grow tall enough (its data loading) for the position to be restored. */
export const RESTORE_WITHIN_MS = 3000;

/** The scroll position kept in the current history entry's state (read on Back). */
export function scrollOf(state: unknown): number | null {
  const y = state && typeof state === "object" ? (state as Record<string, unknown>)[SCROLL_KEY] : undefined;
  return typeof y === "number" && Number.isFinite(y) && y >= 0 ? y : null;
}

function rememberScroll(): void {
  try {
    const state = (window.history.state as Record<string, unknown> | null) ?? {};
    window.history.replaceState({ ...state, [SCROLL_KEY]: window.scrollY }, "");
  } catch {
    /* a state that cannot be cloned: the position is not kept */
  }
}

/**
 * Back and Forward return to where the page was scrolled: the position is kept in each history entry
 * (when leaving it by a link, and as the page is scrolled), and restored once the page is tall enough —
 * its data arrive after the navigation — or given up after RESTORE_WITHIN_MS.
 */
export function installScrollRestoration(): () => void {
  if ("scrollRestoration" in window.history) window.history.scrollRestoration = "manual";
  let timer = 0;
  let frame = 0;
  const onScroll = () => {
    window.clearTimeout(timer);
    timer = window.setTimeout(rememberScroll, 150);
  };
  const onPop = (e: PopStateEvent) => {
    const y = scrollOf(e.state);
    window.cancelAnimationFrame(frame);
    if (y === null) return;
    const until = Date.now() + RESTORE_WITHIN_MS;
    const attempt = () => {
      const reachable = document.documentElement.scrollHeight - window.innerHeight >= y;
      if (reachable || Date.now() > until) window.scrollTo(0, y);
      else frame = window.requestAnimationFrame(attempt);
    };
    frame = window.requestAnimationFrame(attempt);
  };
  window.addEventListener("scroll", onScroll, { passive: true });
  window.addEventListener("popstate", onPop);
  return () => {
    window.removeEventListener("scroll", onScroll);
    window.removeEventListener("popstate", onPop);
    window.clearTimeout(timer);
    window.cancelAnimationFrame(frame);
  };
}

/** A path with a query: ``withQuery("/a", {kind: "lines", x: null})`` → ``/a?kind=lines``. */
export function withQuery(path: string, query: Record<string, string | null | undefined>): string {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(query)) if (v !== null && v !== undefined && v !== "") q.set(k, v);
  const s = q.toString();
  return s ? `${path}?${s}` : path;
}

/** The current query string's parameters; re-renders when navigation changes them. */
export function useSearchParams(): URLSearchParams {
  const [search, setSearch] = useState(() => window.location.search);
  useEffect(() => {
    const update = () => setSearch(window.location.search);
    window.addEventListener("popstate", update);
    window.addEventListener(CHANGE, update);
    return () => {
      window.removeEventListener("popstate", update);
      window.removeEventListener(CHANGE, update);
    };
  }, []);
  return new URLSearchParams(search);
}

/** The current path; re-renders on navigation and on the browser's back/forward. */
export function usePathname(): string {
  const [path, setPath] = useState(() => window.location.pathname);
  useEffect(() => {
    const update = () => setPath(window.location.pathname);
    window.addEventListener("popstate", update);
    window.addEventListener(CHANGE, update);
    return () => {
      window.removeEventListener("popstate", update);
      window.removeEventListener(CHANGE, update);
    };
  }, []);
  return path;
}

type LinkProps = AnchorHTMLAttributes<HTMLAnchorElement> & { to: string };

/** A link that navigates inside the app (a modified click or middle click still opens a new tab). */
export function Link({ to, onClick, ...rest }: LinkProps) {
  const handle = (e: MouseEvent<HTMLAnchorElement>) => {
    onClick?.(e);
    if (e.defaultPrevented || e.button !== 0 || e.metaKey || e.ctrlKey || e.shiftKey || e.altKey) return;
    e.preventDefault();
    navigate(to);
  };
  return <a href={to} onClick={handle} {...rest} />;
}
