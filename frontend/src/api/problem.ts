/** RFC 9457 problem details, as every error of the API is returned. */
export interface ProblemItem {
  loc: (string | number)[];
  msg: string;
}

export interface Problem {
  type: string;
  title: string;
  status: number;
  detail?: string;
  errors?: ProblemItem[];
  request_id?: string;
}

export class ApiError extends Error {
  readonly problem: Problem;
  constructor(problem: Problem) {
    super(problem.detail ?? problem.title);
    this.problem = problem;
  }
}

/** Turn a non-2xx response into an ApiError carrying the server's problem document. */
export async function problemFromResponse(res: Response): Promise<ApiError> {
  const type = res.headers.get("content-type") ?? "";
  if (type.includes("json")) {
    const body = (await res.json()) as Partial<Problem>;
    return new ApiError({
      type: body.type ?? "about:blank",
      title: body.title ?? res.statusText,
      status: body.status ?? res.status,
      detail: body.detail,
      errors: body.errors,
      request_id: body.request_id ?? res.headers.get("x-request-id") ?? undefined,
    });
  }
  return new ApiError({ type: "about:blank", title: res.statusText || "Error", status: res.status });
}

/** One line a person can read: "title: detail (field: message; ...)". */
export function describeProblem(p: Problem): string {
  const parts = [p.detail ? `${p.title}: ${p.detail}` : p.title];
  if (p.errors && p.errors.length > 0) {
    parts.push(p.errors.map((e) => `${e.loc.join(".")}: ${e.msg}`).join("; "));
  }
  return parts.join(" — ");
}

export async function getJson<T>(url: string, init?: RequestInit): Promise<T> {
  const res = await fetch(url, { credentials: "same-origin", ...init, headers: { Accept: "application/json", ...(init?.headers ?? {}) } });
  if (!res.ok) throw await problemFromResponse(res);
  return (await res.json()) as T;
}
