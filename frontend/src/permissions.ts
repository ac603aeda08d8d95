/**
 * What the interface offers to whom. It mirrors the server's policy (dmhub/auth/roles.py) only to hide
 * actions that would be refused; the server stays the authority and its 403/404 are shown as they come.
 */
import type { MeRead, MyMembership } from "./api/types";

export type ProjectRole = MyMembership["role"];

export function membershipIn(me: MeRead | null, projectId: string | null): MyMembership | null {
  if (!me || !projectId) return null;
  return me.memberships.find((m) => m.project_id === projectId) ?? null;
}

/** Suppliers register equipment and upload measurements — of their own organisation only. */
export function canWriteMeasurements(me: MeRead | null, projectId: string, organisationId?: string): boolean {
  const m = membershipIn(me, projectId);
  if (!m || m.role !== "supplier") return false;
  return organisationId === undefined || m.organisation_id === organisationId;
}

/** Reviewers, project admins and site administrators read the project's audit log. */
export function canReadAudit(me: MeRead | null, projectId: string): boolean {
  if (me?.is_site_admin) return true;
  const role = membershipIn(me, projectId)?.role;
  return role === "reviewer" || role === "admin";
}

/**
 * Analyses run as jobs: a supplier on its own organisation's equipment, and reviewers (who re-run a
 * supplier's analysis to check it); viewers and admins only read results.
 */
export function canRunAnalysis(me: MeRead | null, projectId: string, organisationId?: string): boolean {
  const m = membershipIn(me, projectId);
  if (!m) return false;
  if (m.role === "reviewer") return true;
  return m.role === "supplier" && (organisationId === undefined || m.organisation_id === organisationId);
}
