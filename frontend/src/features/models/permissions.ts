/**
 * Who the model views offer what (the server stays the authority; it answers 403/404 as it decides, and
 * the workflow actions come from the version's ``allowed_actions``): suppliers build and edit their own
 * organisation's models and documents; reviewers and suppliers comment.
 */
import type { MeRead } from "../../api/types";
import { membershipIn } from "../../permissions";

export function canWriteModel(me: MeRead | null, projectId: string, organisationId?: string): boolean {
  const m = membershipIn(me, projectId);
  if (!m || m.role !== "supplier") return false;
  return organisationId === undefined || m.organisation_id === organisationId;
}

export function canComment(me: MeRead | null, projectId: string): boolean {
  const role = membershipIn(me, projectId)?.role;
  return role === "supplier" || role === "reviewer";
}

export function isReviewer(me: MeRead | null, projectId: string): boolean {
  return membershipIn(me, projectId)?.role === "reviewer";
}
