/** RFC 9457 problem details, as every error of the API is returned. */
export interface ProblemItem {
  loc: (string | number)[];
  msg: string;
}

/** A raw channel of an uploaded file, as the ingest inspection reports it (the mapping step's input). */
export interface RawChannel {
  key: string;
  name: string | null;
  unit: string | null;
  quantity: string | null;
  axis: string | null;
  sensor: string | null;
  n_samples: number | null;
  dtype: string;
  is_time: boolean;
  fs_hz: number | null;
}

export interface Problem {
  type: string;
  title: string;
  status: number;
  detail?: string;
  errors?: ProblemItem[];
  request_id?: string;
  /** Ingest problems: a machine-readable code (needs_mapping, unit_mismatch, nan_values …). */
  code?: string;
  /** Ingest problems: the file and the channel concerned, if any. */
  file?: string | null;
  channel?: string | null;
  /** needs_mapping: every raw channel of the file and the keys that still need a description. */
  raw_channels?: RawChannel[];
  unresolved?: string[];
  /** Refusals a mapping can fix: the first values of each raw channel (by key) as the file stores them. */
  preview?: Record<string, (number | null)[]>;
  /** Refusals a mapping can fix: the sample rate the file states (null: none). */
  file_fs_hz?: number | null;
  upload_id?: string;
  /** Ingest refusals: ``needs_mapping`` when the upload waits on the server for a mapping or a sample rate. */
  upload_state?: string;
  /** A resumable upload that was sent from the wrong offset: where to continue. */
  received_bytes?: number;
  recording_id?: string;
}

export class ApiError extends Error {
  readonly problem: Problem;
  constructor(problem: Problem) {
    super(problem.detail ?? problem.title);
    this.name = "ApiError";
    this.problem = problem;
  }
}

/** A request that never got an answer (connection refused, dropped, aborted). */
export class NetworkError extends Error {
  constructor(message = "the server could not be reached") {
    super(message);
    this.name = "NetworkError";
  }
}

/** Build the problem from a parsed body (JSON or not) and the response's status and headers. */
export function problemFromBody(
  body: unknown,
  status: number,
  statusText: string,
  requestId: string | null,
): Problem {
  if (body !== null && typeof body === "object" && !Array.isArray(body)) {
    const b = body as Partial<Problem> & { detail?: unknown };
    // FastAPI's own (non-problem) shape {"detail": [...]} is still turned into something readable.
    const detail = typeof b.detail === "string" ? b.detail : b.detail !== undefined ? JSON.stringify(b.detail) : undefined;
    const problem: Problem = {
      ...(b as object),
      type: b.type ?? "about:blank",
      title: b.title ?? (statusText || "Error"),
      status: b.status ?? status,
      detail,
      errors: b.errors,
      request_id: b.request_id ?? requestId ?? undefined,
    };
    return problem;
  }
  return { type: "about:blank", title: statusText || "Error", status };
}

/** Turn a non-2xx response into an ApiError carrying the server's problem document. */
export async function problemFromResponse(res: Response): Promise<ApiError> {
  const type = res.headers.get("content-type") ?? "";
  if (type.includes("json")) {
    let body: unknown = null;
    try {
      body = await res.json();
    } catch {
      body = null;
    }
    return new ApiError(problemFromBody(body, res.status, res.statusText, res.headers.get("x-request-id")));
  }
  return new ApiError({ type: "about:blank", title: res.statusText || "Error", status: res.status });
}

/** A field name as words when no label table is at hand ("speed_min_rad_s" → "Speed min rad s"). */
function humanize(field: string): string {
  const text = field.replace(/_/g, " ");
  return text.charAt(0).toUpperCase() + text.slice(1);
}

/** One line a person can read: "title: detail — field: message; ...". */
export function describeProblem(p: Problem): string {
  const parts = [p.detail ? `${p.title}: ${p.detail}` : p.title];
  if (p.errors && p.errors.length > 0) {
    parts.push(p.errors.map((e) => `${locLabel(e.loc, humanize)}: ${e.msg}`).join("; "));
  }
  return parts.join(" — ");
}

/** Any thrown value as a readable sentence. */
export function describeError(e: unknown): string {
  if (e instanceof ApiError) return describeProblem(e.problem);
  if (e instanceof Error) return e.message;
  return String(e);
}

const UNION_TAGS = new Set(["wheel", "gyro", "cryocooler", "drive", "other"]);

/**
 * Validation errors by form field: the ``loc`` without its leading ``body`` (and without the tag
 * pydantic adds inside a discriminated union, e.g. ``properties.wheel.speed_max_rpm`` →
 * ``properties.speed_max_rpm``), joined with dots. Several messages for one field are joined with "; ".
 */
export function fieldErrors(p: Problem | null | undefined): Record<string, string> {
  const out: Record<string, string> = {};
  for (const e of p?.errors ?? []) {
    const loc = [...e.loc];
    if (loc[0] === "body" || loc[0] === "query" || loc[0] === "path") loc.shift();
    const parts = loc.filter((part, i) => !(i > 0 && loc[i - 1] === "properties" && UNION_TAGS.has(String(part))));
    const key = parts.join(".") || "_";
    const msg = e.msg.replace(/^Value error, /, "");
    out[key] = out[key] ? `${out[key]}; ${msg}` : msg;
  }
  return out;
}

export async function getJson<T>(url: string, init?: RequestInit): Promise<T> {
  const res = await fetch(url, {
    credentials: "same-origin",
    ...init,
    headers: { Accept: "application/json", ...(init?.headers ?? {}) },
  });
  if (!res.ok) throw await problemFromResponse(res);
  return (await res.json()) as T;
}

// --- errors in the words of the form (issue #19 item 5) ---------------------------------------------------

/** Parts of an error's ``loc`` that are how the API nests a body, not a field a person fills in. */
const WRAPPERS = new Set(["body", "query", "path", "header", "params"]);

/** The parts of ``loc`` a person knows: without the wrappers and the union tags pydantic adds. */
export function locParts(loc: readonly (string | number)[]): (string | number)[] {
  const parts = loc.filter((p, i) => !(typeof p === "string" && WRAPPERS.has(p) && i < 2));
  return parts.filter((p, i) => !(i > 0 && parts[i - 1] === "properties" && UNION_TAGS.has(String(p))) && p !== "properties");
}

/**
 * The field an error concerns, in words: ``["body", "params", "analysis_id"]`` → "Analysis",
 * ``["body", "channels", 2, "unit"]`` → "Channels 3 › Unit". ``label`` turns a field name into its label
 * (``fieldLabel`` of i18n/labels.ts); an index is counted from 1.
 */
export function locLabel(loc: readonly (string | number)[], label: (field: string) => string): string {
  const parts = locParts(loc);
  const words: string[] = [];
  for (const p of parts) {
    if (typeof p === "number" || /^\d+$/.test(p)) {
      if (words.length) words[words.length - 1] = `${words[words.length - 1]} ${Number(p) + 1}`;
      else words.push(`#${Number(p) + 1}`);
    } else words.push(label(p));
  }
  return words.join(" › ");
}

const API_PATH = /\b(?:body|query|path)(?:\.[A-Za-z_]\w*|\.\d+|\[\d+\])+/g;

/**
 * A problem's ``detail`` without API paths: every ``body.params.analysis_id`` (and the dotted ``loc`` of
 * each of its errors, with or without the leading ``body``) becomes the field's label.
 */
export function plainDetail(detail: string, errors: readonly ProblemItem[] | undefined, label: (field: string) => string): string {
  let text = detail;
  const paths = new Map<string, string>();
  for (const e of errors ?? []) {
    const words = locLabel(e.loc, label);
    for (let i = 0; i < e.loc.length - 1; i++) paths.set(e.loc.slice(i).join("."), words); // body.params.x, params.x
    const inner = locParts(e.loc).join(".");
    if (inner.includes(".") || inner.includes("_")) paths.set(inner, words);
  }
  for (const [path, words] of [...paths].sort((a, b) => b[0].length - a[0].length)) {
    if (path) text = text.split(path).join(words);
  }
  return text.replace(API_PATH, (m) => locLabel(m.replace(/\[(\d+)\]/g, ".$1").split("."), label));
}
