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

/** One line a person can read: "title: detail — field: message; ...". */
export function describeProblem(p: Problem): string {
  const parts = [p.detail ? `${p.title}: ${p.detail}` : p.title];
  if (p.errors && p.errors.length > 0) {
    parts.push(p.errors.map((e) => `${e.loc.join(".")}: ${e.msg}`).join("; "));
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
