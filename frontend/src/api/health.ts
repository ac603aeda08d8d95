import { getJson } from "./problem";

export interface ReadinessCheck {
  name: string;
  ok: boolean;
  detail: string;
  /** a failing required check makes the server not ready (503); any other only degraded */
  required: boolean;
}

export interface Readiness {
  status: "ready" | "degraded" | "not ready";
  version: string;
  checks: ReadinessCheck[];
}

export function fetchReadiness(): Promise<Readiness> {
  return getJson<Readiness>("/readyz");
}

/** Summarise the readiness checks for the status bar. */
export function readinessSummary(r: Readiness): { ok: boolean; text: string } {
  const failing = r.checks.filter((c) => !c.ok);
  if (failing.length === 0) return { ok: true, text: `All systems ready (v${r.version})` };
  const label = r.status === "degraded" ? "Degraded" : "Not ready";
  return { ok: false, text: `${label}: ${failing.map((c) => `${c.name} (${c.detail})`).join(", ")}` };
}
