/** The audit page's query and paging. */
export interface AuditFilters {
  action: string;
  actorId: string;
}

export const AUDIT_PAGE_SIZE = 25;

/** The query of ``GET /projects/{id}/audit``: empty filters are left out; a bare prefix "run." means "run.*". */
export function auditQuery(filters: AuditFilters, page: number, pageSize = AUDIT_PAGE_SIZE): {
  action?: string;
  actor_id?: string;
  limit: number;
  offset: number;
} {
  const q: { action?: string; actor_id?: string; limit: number; offset: number } = {
    limit: pageSize,
    offset: Math.max(0, page) * pageSize,
  };
  let action = filters.action.trim();
  if (action.endsWith(".")) action = `${action}*`;
  if (action) q.action = action;
  if (filters.actorId) q.actor_id = filters.actorId;
  return q;
}

/** First and last item numbers (1-based) of a page, and whether there are pages before and after. */
export function pageRange(offset: number, count: number, total: number): { first: number; last: number; hasPrev: boolean; hasNext: boolean } {
  return {
    first: count === 0 ? 0 : offset + 1,
    last: offset + count,
    hasPrev: offset > 0,
    hasNext: offset + count < total,
  };
}
