/**
 * API helpers of the models, reviews and documents views. The disturbance-model routes that exist go
 * through the typed ``api()`` of src/api/http.ts; the review and document routes of issue 9 are called by
 * their contract paths through ``request()`` — the same CSRF header, problem+json errors and 401 handling
 * — so the views work as soon as the routes land (the shapes are in ./types.ts).
 */
import { MAX_PAGE, buildUrl, csrfHeaders, languageHeaders, reportUnauthenticated, withLanguage } from "../../api/http";
import { NetworkError, problemFromResponse } from "../../api/problem";
import type {
  Action,
  AttachmentKind,
  AttachmentRead,
  CommentCreate,
  CommentThread,
  DocumentRead,
  DocumentWrite,
  HistoryEvent,
  Inbox,
  RenderedDocument,
  TransitionRead,
  VersionDiff,
  VersionRead,
} from "./types";

const BASE = "/api/v1/projects/{project_id}";
const VERSION = `${BASE}/models/{model_id}/versions/{version_id}`;

export interface VersionIds {
  project_id: string;
  model_id: string;
  version_id: string;
}

interface RequestOptions {
  path?: Record<string, string>;
  query?: Record<string, unknown>;
  body?: unknown;
  form?: FormData;
  signal?: AbortSignal;
}

/** A request by path template; resolves to the JSON answer (undefined for a 204). */
export async function request<T>(method: "get" | "post" | "put" | "patch" | "delete", template: string, options: RequestOptions = {}): Promise<T> {
  const url = buildUrl(template, options.path, withLanguage(method, template, options.query));
  const verb = method.toUpperCase();
  const headers: Record<string, string> = { Accept: "application/json", ...languageHeaders(), ...csrfHeaders(verb) };
  let body: BodyInit | undefined;
  if (options.form) body = options.form;
  else if (options.body !== undefined) {
    headers["Content-Type"] = "application/json";
    body = JSON.stringify(options.body);
  }
  let res: Response;
  try {
    res = await fetch(url, { method: verb, headers, body, credentials: "same-origin", signal: options.signal });
  } catch (e) {
    if (e instanceof DOMException && e.name === "AbortError") throw e;
    throw new NetworkError();
  }
  if (!res.ok) {
    const err = await problemFromResponse(res);
    if (res.status === 401) reportUnauthenticated(url);
    throw err;
  }
  if (res.status === 204) return undefined as T;
  const text = await res.text();
  return (text ? JSON.parse(text) : undefined) as T;
}

/** Every item of a list route (one page of ``limit = 500`` after another, following ``next``). */
export async function requestAll<T>(template: string, options: RequestOptions = {}): Promise<T[]> {
  const items: T[] = [];
  let offset: number | null = 0;
  while (offset !== null) {
    const page: { items: T[]; next: number | null } = await request("get", template, {
      ...options,
      query: { ...options.query, limit: MAX_PAGE, offset },
    });
    items.push(...page.items);
    offset = page.next;
  }
  return items;
}

/** A URL for a plain link (exports, the rendered document, attachment content). */
export function linkUrl(template: string, path: Record<string, string>, query?: Record<string, unknown>): string {
  return buildUrl(template, path, query);
}

// --- workflow ------------------------------------------------------------------------------------------

export const transition = (ids: VersionIds, action: Action, reason: string, acknowledgeVerdict = false) =>
  request<VersionRead>("post", `${VERSION}/transitions`, {
    path: { ...ids },
    body: acknowledgeVerdict ? { action, reason, acknowledge_verdict: true } : { action, reason },
  });

export const transitions = (ids: VersionIds, signal?: AbortSignal) =>
  requestAll<TransitionRead>(`${VERSION}/transitions`, { path: { ...ids }, signal });

export const modelHistory = (projectId: string, modelId: string, signal?: AbortSignal) =>
  requestAll<HistoryEvent>(`${BASE}/models/{model_id}/history`, { path: { project_id: projectId, model_id: modelId }, signal });

export const inbox = (projectId: string, signal?: AbortSignal) =>
  request<Inbox>("get", `${BASE}/inbox`, { path: { project_id: projectId }, signal });

// --- comments ------------------------------------------------------------------------------------------

export const comments = (ids: VersionIds, signal?: AbortSignal) =>
  requestAll<CommentThread>(`${VERSION}/comments`, { path: { ...ids }, signal });

export const addComment = (ids: VersionIds, body: CommentCreate) =>
  request<unknown>("post", `${VERSION}/comments`, { path: { ...ids }, body });

export const editComment = (projectId: string, commentId: string, body: string) =>
  request<unknown>("patch", `${BASE}/comments/{comment_id}`, { path: { project_id: projectId, comment_id: commentId }, body: { body } });

export const setResolved = (projectId: string, commentId: string, resolved: boolean) =>
  request<unknown>("post", `${BASE}/comments/{comment_id}/${resolved ? "resolve" : "reopen"}`, {
    path: { project_id: projectId, comment_id: commentId },
  });

// --- continuing and approving --------------------------------------------------------------------------

export interface ApprovalPreflight {
  verdict: "pass" | "fail" | "not_assessable" | null;
  needs_acknowledgement: boolean;
  results: { compliance_id: string; requirement_set_id: string | null; requirement_name: string; verdict: "pass" | "fail" | "not_assessable"; created_at: string }[];
}

export const approvalPreflight = (ids: VersionIds, signal?: AbortSignal) =>
  request<ApprovalPreflight>("get", `${VERSION}/approval-preflight`, { path: { ...ids }, signal });

export const newDraft = (ids: VersionIds) => request<VersionRead>("post", `${VERSION}/new-draft`, { path: { ...ids } });

// --- diff ----------------------------------------------------------------------------------------------

export const diff = (ids: VersionIds, against: string, signal?: AbortSignal) =>
  request<VersionDiff>("get", `${VERSION}/diff`, { path: { ...ids }, query: { against }, signal });

export const diffFigure = (ids: VersionIds, against: string, signal?: AbortSignal) =>
  request<{ data: Record<string, unknown>[]; layout: Record<string, unknown> }>("get", `${VERSION}/diff/figure`, {
    path: { ...ids },
    query: { against },
    signal,
  });

// --- the description document ---------------------------------------------------------------------------

export const getDocument = (ids: VersionIds, signal?: AbortSignal) =>
  request<DocumentRead>("get", `${VERSION}/document`, { path: { ...ids }, signal });

export const putDocument = (ids: VersionIds, doc: DocumentWrite) =>
  request<DocumentRead>("put", `${VERSION}/document`, { path: { ...ids }, body: doc });

export const renderDocument = (ids: VersionIds, signal?: AbortSignal) =>
  request<RenderedDocument>("get", `${VERSION}/document/render`, { path: { ...ids }, query: { format: "json" }, signal });

export const documentUrl = (ids: VersionIds, format: "html" | "pdf") =>
  linkUrl(`${VERSION}/document/render`, { ...ids }, withLanguage("get", `${VERSION}/document/render`, { format }));

export const attachments = (ids: VersionIds, signal?: AbortSignal) =>
  requestAll<AttachmentRead>(`${VERSION}/attachments`, { path: { ...ids }, signal });

export function uploadAttachment(ids: VersionIds, file: File, kind: AttachmentKind, description: string): Promise<AttachmentRead> {
  const form = new FormData();
  form.append("file", file, file.name);
  form.append("kind", kind);
  form.append("description", description);
  return request<AttachmentRead>("post", `${VERSION}/attachments`, { path: { ...ids }, form });
}

export const deleteAttachment = (ids: VersionIds, attachmentId: string) =>
  request<void>("delete", `${VERSION}/attachments/{attachment_id}`, { path: { ...ids, attachment_id: attachmentId } });

export const attachmentUrl = (ids: VersionIds, attachmentId: string, inline = true) =>
  linkUrl(`${VERSION}/attachments/{attachment_id}/content`, { ...ids, attachment_id: attachmentId }, { inline: inline ? "true" : undefined });

// --- exports of the electronic data -------------------------------------------------------------------

export type ExportFormat = "json" | "csv" | "mat" | "h5";

export const exportUrl = (ids: VersionIds, format: ExportFormat, axis?: string) =>
  linkUrl(`${VERSION}/export`, { ...ids }, { format, axis });
