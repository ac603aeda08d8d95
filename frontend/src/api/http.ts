/**
 * The typed fetch helper: every call is checked against the types generated from the backend's OpenAPI
 * document (src/client/schema.d.ts, `make client`). Path parameters, query, JSON body and the success
 * response all come from the operation, e.g.
 *
 *   const eq = await api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}",
 *                        { path: { project_id, equipment_id } });   // eq: EquipmentRead
 *
 * State-changing requests carry the session's CSRF token as ``X-CSRF-Token``; a 401 on any request other
 * than the session probe calls the handler set with ``onUnauthenticated`` (the app shows the sign-in).
 */
import type { paths } from "../client/schema";
import { ApiError, NetworkError, problemFromResponse } from "./problem";

export type Method = "get" | "post" | "put" | "patch" | "delete";

type Operation<P extends keyof paths, M extends Method> = NonNullable<paths[P][M]>;

/** The paths that have an operation for this method. */
export type PathsFor<M extends Method> = {
  [P in keyof paths]: [Operation<P, M>] extends [never] ? never : P;
}[keyof paths];

type Parameters<O> = O extends { parameters: infer Q } ? Q : never;
type PathParams<O> = Parameters<O> extends { path: infer X } ? X : never;
type QueryParams<O> = Parameters<O> extends { query?: infer X } ? NonNullable<X> : never;
type JsonBody<O> = O extends { requestBody?: { content: { "application/json": infer B } } } ? B : never;
type Responses<O> = O extends { responses: infer R } ? R : never;
type JsonOf<R> = R extends { content: { "application/json": infer T } } ? T : undefined;
type SuccessStatus = 200 | 201 | 202 | 204;

/** The JSON of the operation's success answer (undefined for a 204). */
export type Success<O> = {
  [K in keyof Responses<O>]: K extends SuccessStatus ? JsonOf<Responses<O>[K]> : never;
}[keyof Responses<O>];

export interface RequestOptions<O> {
  path?: PathParams<O>;
  query?: QueryParams<O>;
  body?: JsonBody<O>;
  signal?: AbortSignal;
  headers?: Record<string, string>;
}

export type ResponseOf<M extends Method, P extends PathsFor<M>> = Success<Operation<P, M>>;

// --- session state: the CSRF token lives in memory only ------------------------------------------------

let csrfToken: string | null = null;
let unauthenticatedHandler: (() => void) | null = null;

export function setCsrfToken(token: string | null): void {
  csrfToken = token;
}

export function getCsrfToken(): string | null {
  return csrfToken;
}

export function onUnauthenticated(handler: (() => void) | null): void {
  unauthenticatedHandler = handler;
}

// --- the reader's language: sent with every request, and as ``lang`` to the routes that draw text ------

let requestLanguage: string | null = null;

/** The interface language (set by the i18n provider): ``Accept-Language`` of every request. */
export function setRequestLanguage(lang: string | null): void {
  requestLanguage = lang;
}

export function getRequestLanguage(): string | null {
  return requestLanguage;
}

/** GET routes whose answer holds text drawn by the server (figures, the rendered document). */
const DRAWN = /(\/figure|-figure|\/document\/render)$/;

/** The query with ``lang`` added for a route that draws text (so the URL, and any cache, names it). */
export function withLanguage(method: string, template: string, query?: Record<string, unknown> | null): Record<string, unknown> | undefined {
  if (!requestLanguage || method.toUpperCase() !== "GET" || !DRAWN.test(template)) return query ?? undefined;
  if (query && query.lang !== undefined && query.lang !== null) return query;
  return { ...(query ?? {}), lang: requestLanguage };
}

/** Headers every request carries: the reader's language. */
export function languageHeaders(): Record<string, string> {
  return requestLanguage ? { "Accept-Language": requestLanguage } : {};
}

const SAFE = new Set(["GET", "HEAD", "OPTIONS"]);

/** Headers a request of this method needs for the session: the CSRF token on state-changing methods. */
export function csrfHeaders(method: string): Record<string, string> {
  return !SAFE.has(method.toUpperCase()) && csrfToken ? { "X-CSRF-Token": csrfToken } : {};
}

/** Tell the app the session is gone (unless the request was the sign-in or the session probe itself). */
export function reportUnauthenticated(url: string): void {
  if (!url.includes("/auth/session") && !url.includes("/auth/sign-in")) unauthenticatedHandler?.();
}

// --- URLs ----------------------------------------------------------------------------------------------

/**
 * Fill ``{name}`` placeholders (URL-encoded) and append the query: arrays repeat the key
 * (``channels=Fx&channels=Fz``, as FastAPI reads lists), null and undefined are left out.
 */
export function buildUrl(
  template: string,
  path?: Record<string, string | number> | null,
  query?: Record<string, unknown> | null,
): string {
  const url = template.replace(/\{([^}]+)\}/g, (_, name: string) => {
    const value = path?.[name];
    if (value === undefined || value === null || value === "") throw new Error(`missing path parameter ${name}`);
    return encodeURIComponent(String(value));
  });
  const search = new URLSearchParams();
  for (const [key, value] of Object.entries(query ?? {})) {
    if (value === undefined || value === null) continue;
    for (const v of Array.isArray(value) ? value : [value]) {
      if (v !== undefined && v !== null) search.append(key, String(v));
    }
  }
  const qs = search.toString();
  return qs ? `${url}?${qs}` : url;
}

// --- requests ------------------------------------------------------------------------------------------

/** A request to the API by its OpenAPI path and method; resolves to the typed success body. */
export async function api<M extends Method, P extends PathsFor<M>>(
  method: M,
  path: P,
  options: RequestOptions<Operation<P, M>> = {},
): Promise<ResponseOf<M, P>> {
  const url = buildUrl(
    path,
    options.path as Record<string, string> | undefined,
    withLanguage(method, path, options.query),
  );
  const verb = method.toUpperCase();
  const headers: Record<string, string> = {
    Accept: "application/json",
    ...languageHeaders(),
    ...csrfHeaders(verb),
    ...options.headers,
  };
  let body: string | undefined;
  if (options.body !== undefined) {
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
    const err: ApiError = await problemFromResponse(res);
    if (res.status === 401) reportUnauthenticated(url);
    throw err;
  }
  if (res.status === 204) return undefined as ResponseOf<M, P>;
  const text = await res.text();
  return (text ? JSON.parse(text) : undefined) as ResponseOf<M, P>;
}

/** The URL of a download route (original file, canonical HDF5), for a plain link. */
export function downloadUrl<P extends PathsFor<"get">>(path: P, params: Record<string, string>): string {
  return buildUrl(path, params);
}

// --- lists ---------------------------------------------------------------------------------------------

/** The paths whose GET answers one page of a list (``{items, total, limit, offset, next}``). */
export type ListPaths = {
  [P in PathsFor<"get">]: ResponseOf<"get", P> extends { items: unknown[]; next: number | null } ? P : never;
}[PathsFor<"get">];

/** The item type of a list path. */
export type ItemOf<P extends ListPaths> = ResponseOf<"get", P> extends { items: (infer I)[] } ? I : never;

/** Largest page the API gives (``core/paging.py`` MAX_LIMIT). */
export const MAX_PAGE = 500;

/**
 * Every item of a list: the pages of ``limit = 500`` one after another, following ``next`` until it is
 * null (docs/api.md, "Pagination"). ``max`` stops early (a view that shows at most so many rows).
 */
export async function apiList<P extends ListPaths>(
  path: P,
  options: RequestOptions<Operation<P, "get">> = {},
  max = Infinity,
): Promise<ItemOf<P>[]> {
  const items: ItemOf<P>[] = [];
  let offset: number | null = 0;
  while (offset !== null && items.length < max) {
    const query = { ...(options.query as Record<string, unknown> | undefined), limit: MAX_PAGE, offset };
    const page = (await api("get", path, { ...options, query } as unknown as RequestOptions<Operation<P, "get">>)) as {
      items: ItemOf<P>[];
      next: number | null;
    };
    items.push(...page.items);
    offset = page.next;
  }
  return items;
}
