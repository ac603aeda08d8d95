/**
 * Following a job: its state, fed by the Server-Sent Events of ``GET …/jobs/{id}/events`` (``progress``
 * events while it runs, one ``end`` event when it has finished), falling back to polling
 * ``GET …/jobs/{id}`` when the stream is not available or breaks. The state machine is pure
 * (``jobReducer``); ``watchJob`` wires a transport to it with injectable EventSource, fetch and timers, so
 * both are tested without a browser.
 */

export type JobStatus = "queued" | "running" | "succeeded" | "failed" | "cancelled";
export type Phase = "idle" | "starting" | JobStatus;
export type Transport = "sse" | "poll";

export const FINISHED: ReadonlySet<string> = new Set(["succeeded", "failed", "cancelled"]);

/** What the server says about the job (a JobEvent of the stream, or the relevant part of a JobRead). */
export interface JobSnapshot {
  id: string;
  status: JobStatus;
  progress: number;
  message: string;
  attempts?: number;
  max_attempts?: number;
  cancel_requested?: boolean;
  error?: string | null;
  result?: Record<string, unknown> | null;
}

export interface JobState {
  phase: Phase;
  jobId: string | null;
  /** 0 … 1 */
  progress: number;
  message: string;
  attempts: number;
  maxAttempts: number;
  cancelRequested: boolean;
  error: string | null;
  analysisId: string | null;
  transport: Transport | null;
  /** Updates received (events of the stream or answers of the polls). */
  updates: number;
}

export type JobAction =
  | { type: "start" }
  | { type: "accepted"; job: JobSnapshot }
  | { type: "update"; job: JobSnapshot; transport: Transport }
  | { type: "transport"; transport: Transport }
  | { type: "cancelRequested" }
  | { type: "failedToStart"; error: string }
  | { type: "reset" };

export const IDLE: JobState = {
  phase: "idle",
  jobId: null,
  progress: 0,
  message: "",
  attempts: 0,
  maxAttempts: 0,
  cancelRequested: false,
  error: null,
  analysisId: null,
  transport: null,
  updates: 0,
};

function clamp01(x: number): number {
  return Number.isFinite(x) ? Math.min(1, Math.max(0, x)) : 0;
}

function fromSnapshot(state: JobState, job: JobSnapshot): JobState {
  const attempts = job.attempts ?? state.attempts;
  // A new attempt starts again from its own progress; within one attempt progress never goes back.
  const progress = attempts > state.attempts ? clamp01(job.progress) : Math.max(state.progress, clamp01(job.progress));
  const analysisId =
    job.result && typeof job.result.analysis_id === "string" ? (job.result.analysis_id as string) : state.analysisId;
  return {
    ...state,
    phase: job.status,
    jobId: job.id,
    progress: job.status === "succeeded" ? 1 : progress,
    message: job.message ?? state.message,
    attempts,
    maxAttempts: job.max_attempts ?? state.maxAttempts,
    cancelRequested: job.cancel_requested ?? state.cancelRequested,
    error: job.error ?? null,
    analysisId,
  };
}

export function isFinished(state: JobState): boolean {
  return FINISHED.has(state.phase);
}

export function jobReducer(state: JobState, action: JobAction): JobState {
  switch (action.type) {
    case "reset":
      return IDLE;
    case "start":
      return { ...IDLE, phase: "starting" };
    case "failedToStart":
      return { ...IDLE, phase: "idle", error: action.error };
    case "accepted":
      return fromSnapshot({ ...state, jobId: action.job.id }, action.job);
    case "update":
      if (isFinished(state) || (state.jobId !== null && action.job.id !== state.jobId)) return state;
      return { ...fromSnapshot(state, action.job), transport: action.transport, updates: state.updates + 1 };
    case "transport":
      return isFinished(state) ? state : { ...state, transport: action.transport };
    case "cancelRequested":
      return isFinished(state) ? state : { ...state, cancelRequested: true };
  }
}

// --- transport -------------------------------------------------------------------------------------------

/** The part of EventSource used here. */
export interface EventSourceLike {
  addEventListener(type: string, listener: (e: MessageEvent) => void): void;
  close(): void;
  onerror: ((e: Event) => void) | null;
}

export interface WatchDeps {
  /** Open the event stream, or null when EventSource is not available. */
  openEvents: (url: string) => EventSourceLike | null;
  /** GET the job (polling). */
  fetchJob: () => Promise<JobSnapshot>;
  setTimer: (fn: () => void, ms: number) => unknown;
  clearTimer: (handle: unknown) => void;
  pollMs?: number;
}

export const POLL_MS = 700;

/**
 * Follow the job at ``jobUrl``: the events stream first; on any stream error (the server closes the
 * stream after ``end``, so an error before it means the stream broke), polling until the job has
 * finished. Returns a function that stops following.
 */
export function watchJob(jobUrl: string, deps: WatchDeps, dispatch: (a: JobAction) => void): () => void {
  let stopped = false;
  let finished = false;
  let source: EventSourceLike | null = null;
  let timer: unknown = null;
  const pollMs = deps.pollMs ?? POLL_MS;

  const handle = (job: JobSnapshot, transport: Transport) => {
    if (stopped || finished) return;
    dispatch({ type: "update", job, transport });
    if (FINISHED.has(job.status)) {
      finished = true;
      source?.close();
      source = null;
    }
  };

  const poll = () => {
    if (stopped || finished) return;
    deps
      .fetchJob()
      .then((job) => handle(job, "poll"))
      .catch(() => undefined) // a failed poll is retried at the next tick
      .finally(() => {
        if (!stopped && !finished) timer = deps.setTimer(poll, pollMs);
      });
  };

  const startPolling = () => {
    if (stopped || finished) return;
    source?.close();
    source = null;
    dispatch({ type: "transport", transport: "poll" });
    poll();
  };

  const parse = (e: MessageEvent): JobSnapshot | null => {
    try {
      return JSON.parse(String(e.data)) as JobSnapshot;
    } catch {
      return null;
    }
  };

  try {
    source = deps.openEvents(`${jobUrl}/events`);
  } catch {
    source = null;
  }
  if (source) {
    dispatch({ type: "transport", transport: "sse" });
    for (const type of ["progress", "end"]) {
      source.addEventListener(type, (e) => {
        const job = parse(e);
        if (job) handle(job, "sse");
      });
    }
    source.onerror = () => {
      if (!finished) startPolling();
    };
  } else startPolling();

  return () => {
    stopped = true;
    source?.close();
    source = null;
    if (timer !== null) deps.clearTimer(timer);
  };
}

/** The browser's transport: EventSource with the session cookie, and fetch for the polls. */
export function browserDeps(jobUrl: string): WatchDeps {
  return {
    openEvents: (url) =>
      typeof EventSource === "undefined" ? null : (new EventSource(url, { withCredentials: true }) as unknown as EventSourceLike),
    fetchJob: async () => {
      const res = await fetch(jobUrl, { credentials: "same-origin", headers: { Accept: "application/json" } });
      if (!res.ok) throw new Error(`GET ${jobUrl}: ${res.status}`);
      return (await res.json()) as JobSnapshot;
    },
    setTimer: (fn, ms) => window.setTimeout(fn, ms),
    clearTimer: (h) => window.clearTimeout(h as number),
  };
}

/** "42 %" (rounded down so 100 % means done). */
export function percent(progress: number): number {
  return Math.floor(clamp01(progress) * 100 + 1e-9);
}
