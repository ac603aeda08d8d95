/**
 * Who edits requirement sets: the server grants ``requirement:write`` to reviewers only (the system side
 * owns the requirements; dmhub/auth/roles.py). Everyone else reads them. This only hides what would be
 * refused; the server stays the authority.
 */
import type { MeRead } from "../../api/types";
import { membershipIn } from "../../permissions";

export function canWriteRequirements(me: MeRead | null, projectId: string): boolean {
  return membershipIn(me, projectId)?.role === "reviewer";
}
