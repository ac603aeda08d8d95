import type { MeRead } from "../../api/types";
import { membershipIn } from "../../permissions";

/** budget:write (and running budget.analyse): the system engineers — reviewers (docs/budget.md). */
export function canEditBudget(me: MeRead | null, projectId: string): boolean {
  return membershipIn(me, projectId)?.role === "reviewer";
}
