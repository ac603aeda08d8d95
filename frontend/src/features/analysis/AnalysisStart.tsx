/**
 * Starting an analysis job from a parameter form, shared by "Analyse" (AnalysePage) and the waterfall form
 * (WaterfallFormPage): the client's checks and the server's 422 by field, the refused start's problem and
 * focus on the first invalid field, the job's live progress, and opening the result when it has succeeded.
 */
import { useEffect, useRef, useState, type FormEvent, type ReactNode } from "react";
import { ApiError } from "../../api/problem";
import { useI18n } from "../../i18n/i18n";
import { Link, navigate, routePath } from "../../router";
import { ProblemMessage } from "../../ui/common";
import { useFieldText } from "./FormFields";
import { JobProgressView, useJob, type JobControl } from "./JobProgress";
import { serverProblems, toParams, type AnalysisForm, type FormContext, type FormProblems } from "./params";

/** After success, the result opens after this pause (the finished bar stays visible for a moment). */
export const OPEN_RESULT_DELAY_MS = 900;

/** Open the result when the job has succeeded. */
export function useOpenResult(projectId: string, analysisId: string | null, succeeded: boolean) {
  useEffect(() => {
    if (!succeeded || !analysisId) return;
    const timer = window.setTimeout(() => navigate(routePath({ name: "analysis", projectId, analysisId })), OPEN_RESULT_DELAY_MS);
    return () => window.clearTimeout(timer);
  }, [projectId, analysisId, succeeded]);
}

/** Focus the first field marked invalid (after a refused start), for keyboard and screen-reader users. */
export function useFocusFirstInvalid(container: React.RefObject<HTMLElement | null>, trigger: unknown) {
  useEffect(() => {
    if (!trigger) return;
    const el = container.current?.querySelector<HTMLElement>("[aria-invalid=true], .field-invalid input, .field-invalid select");
    el?.focus();
  }, [container, trigger]);
}

export interface AnalysisStart {
  job: JobControl;
  formRef: React.RefObject<HTMLFormElement | null>;
  /** The problem shown at a field (by API field name): the client's check, else the server's. */
  text: ReturnType<typeof useFieldText>;
  /** A job is starting, queued or running. */
  running: boolean;
  startError: unknown;
  /** The form's submit: check, start the job of ``form.kind``, or show why not. */
  submit: (e: FormEvent, form: AnalysisForm) => Promise<void>;
  /** Forget the problems shown and the job (the form back to its defaults). */
  reset: () => void;
}

export function useAnalysisStart(projectId: string, ctx: FormContext): AnalysisStart {
  const [problems, setProblems] = useState<FormProblems>({});
  const [server, setServer] = useState<Record<string, string>>({});
  const [startError, setStartError] = useState<unknown>(null);
  const [refusals, setRefusals] = useState(0);
  const job = useJob(projectId);
  const formRef = useRef<HTMLFormElement>(null);
  useOpenResult(projectId, job.state.analysisId, job.state.phase === "succeeded");
  useFocusFirstInvalid(formRef, refusals);
  const text = useFieldText(problems, server);
  const running = job.state.phase === "starting" || job.state.phase === "queued" || job.state.phase === "running";

  const submit = async (e: FormEvent, form: AnalysisForm) => {
    e.preventDefault();
    const { params, errors } = toParams(form, ctx);
    setProblems(errors);
    setServer({});
    setStartError(null);
    if (Object.keys(errors).length > 0) {
      setRefusals((n) => n + 1);
      return;
    }
    const err = await job.start(form.kind, params);
    if (err) {
      setStartError(err);
      if (err instanceof ApiError) setServer(serverProblems(err.problem));
      setRefusals((n) => n + 1);
    }
  };

  const reset = () => {
    setProblems({});
    setServer({});
    setStartError(null);
    job.reset();
  };

  return { job, formRef, text, running, startError, submit, reset };
}

/** The foot of the form: the refused start's problem, the start button (and ``children``), the job's
 * progress, and the link to the result. */
export function StartActions({
  projectId,
  start,
  canRun,
  startLabel,
  children,
}: {
  projectId: string;
  start: AnalysisStart;
  canRun: boolean;
  startLabel: string;
  children?: ReactNode;
}) {
  const { t } = useI18n();
  const { job, running } = start;
  return (
    <>
      <ProblemMessage error={start.startError} compact />
      <div className="actions">
        <button type="submit" className="button-primary" disabled={!canRun || running} data-testid="start-analysis">
          {startLabel}
        </button>
        {children}
      </div>
      <JobProgressView state={job.state} onCancel={() => void job.cancel()} doneText={t("analysis.opening")} />
      {job.state.phase === "succeeded" && job.state.analysisId && (
        <p>
          <Link to={routePath({ name: "analysis", projectId, analysisId: job.state.analysisId })} data-testid="open-result">
            {t("analysis.openResult")}
          </Link>
        </p>
      )}
    </>
  );
}
