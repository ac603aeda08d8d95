import type { components } from "../../client/schema";
import { useCallback, useEffect, useReducer, useRef } from "react";
import { api, buildUrl } from "../../api/http";
import { describeError } from "../../api/problem";
import type { JobRead } from "../../api/types";
import {
  IDLE,
  browserDeps,
  isFinished,
  jobReducer,
  percent,
  watchJob,
  type JobSnapshot,
  type JobState,
} from "./jobProgress";
import { useI18n } from "../../i18n/i18n";

/** A random key, so that a retried POST …/jobs returns the job it already started (Idempotency-Key). */
type JobCreate = components["schemas"]["JobCreate"];

export function newIdempotencyKey(): string {
  const bytes = new Uint8Array(16);
  crypto.getRandomValues(bytes);
  return Array.from(bytes, (b) => b.toString(16).padStart(2, "0")).join("");
}

export function snapshotOf(job: JobRead): JobSnapshot {
  return {
    id: job.id,
    status: job.status,
    progress: job.progress,
    message: job.message,
    attempts: job.attempts,
    max_attempts: job.max_attempts,
    cancel_requested: job.cancel_requested,
    error: job.error,
    result: job.result,
  };
}

export interface JobControl {
  state: JobState;
  /** Start a job; resolves to null, or to the error (a 422 names the fields) when it was refused. */
  start: (kind: string, params: Record<string, unknown>) => Promise<unknown>;
  cancel: () => Promise<void>;
  reset: () => void;
}

/** Start a job and follow it: the events stream, polling when the stream is not there. */
export function useJob(projectId: string): JobControl {
  const [state, dispatch] = useReducer(jobReducer, IDLE);
  const stop = useRef<(() => void) | null>(null);
  const jobId = useRef<string | null>(null);

  useEffect(
    () => () => {
      stop.current?.();
    },
    [],
  );

  const start = useCallback(
    async (kind: string, params: Record<string, unknown>) => {
      stop.current?.();
      stop.current = null;
      dispatch({ type: "start" });
      try {
        const job = await api("post", "/api/v1/projects/{project_id}/jobs", {
          path: { project_id: projectId },
          // the forms build params from their fields; the server checks them against the kind's schema
          // (the JobCreate union) and answers a 422 naming the field
          body: { kind, params } as JobCreate,
          headers: { "Idempotency-Key": newIdempotencyKey() },
        });
        jobId.current = job.id;
        const snap = snapshotOf(job);
        dispatch({ type: "accepted", job: snap });
        const url = buildUrl("/api/v1/projects/{project_id}/jobs/{job_id}", { project_id: projectId, job_id: job.id });
        stop.current = watchJob(url, browserDeps(url), dispatch);
        return null;
      } catch (e) {
        dispatch({ type: "failedToStart", error: describeError(e) });
        return e;
      }
    },
    [projectId],
  );

  const cancel = useCallback(async () => {
    if (!jobId.current) return;
    dispatch({ type: "cancelRequested" });
    try {
      const job = await api("post", "/api/v1/projects/{project_id}/jobs/{job_id}/cancel", {
        path: { project_id: projectId, job_id: jobId.current },
      });
      dispatch({ type: "update", job: snapshotOf(job), transport: "poll" });
    } catch {
      /* the stream or the polls still report what happens */
    }
  }, [projectId]);

  const reset = useCallback(() => {
    stop.current?.();
    stop.current = null;
    jobId.current = null;
    dispatch({ type: "reset" });
  }, []);

  return { state, start, cancel, reset };
}

/** The job's live progress: a bar with its percentage and message, the transport, and Cancel. */
export function JobProgressView({ state, onCancel, doneText }: { state: JobState; onCancel: () => void; doneText?: string }) {
  const { t } = useI18n();
  if (state.phase === "idle") return null;
  const pct = percent(state.progress);
  const finished = isFinished(state);
  const statusText =
    state.phase === "starting"
      ? t("job.starting")
      : state.phase === "succeeded"
        ? (doneText ?? t("job.succeeded"))
        : state.phase === "failed"
          ? t("job.failed", { error: state.error ?? "" })
          : state.phase === "cancelled"
            ? t("job.cancelled")
            : state.cancelRequested
              ? t("job.cancelling")
              : t(state.phase === "queued" ? "job.queued" : "job.running", { message: state.message || "…" });
  return (
    <div
      className={`job-progress job-${state.phase}`}
      data-testid="job-progress"
      data-status={state.phase}
      data-transport={state.transport ?? ""}
      data-updates={state.updates}
    >
      <div className="progress">
        <progress max={100} value={pct} aria-label={t("job.progress")} aria-valuetext={`${pct} %`} />
        <span className="job-percent" aria-hidden="true">
          {pct} %
        </span>
        {!finished && state.phase !== "starting" && (
          <button type="button" className="button-danger" onClick={onCancel} disabled={state.cancelRequested}>
            {t("job.cancel")}
          </button>
        )}
      </div>
      <p className={state.phase === "failed" ? "bad" : "muted"} role="status" aria-live="polite">
        {statusText}
        {state.transport && !finished && (
          <span className="job-transport"> · {t(state.transport === "sse" ? "job.viaSse" : "job.viaPoll")}</span>
        )}
        {state.attempts > 1 && !finished && <span> · {t("job.attempt", { n: state.attempts, max: state.maxAttempts })}</span>}
      </p>
    </div>
  );
}
