/**
 * The requirements editor (``/projects/:p/requirements/:id``, ``…/requirements/new?from=``): the envelope
 * segments of each axis of each line in a table (power laws c·f^p and log-log tables, band ends open or
 * closed), a live plot of the envelopes — the server's requirement figure from a debounced
 * ``POST …/envelopes/evaluate`` while typing, the axis being edited drawn bold — and the server's 422
 * shown at the field it names. Reviewers (``requirement:write``) save (POST / PATCH); everyone else reads.
 */
import "../compliance/compliance.css";
import { useEffect, useMemo, useReducer, useRef, type FormEvent } from "react";
import { api } from "../../api/http";
import { ApiError, fieldErrors } from "../../api/problem";
import { forBrowser, withAxisScale, type Figure } from "../../plots/figures";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { canWriteRequirements } from "./access";
import { currentIndices, editorReducer, initialEditorState, visibleErrors } from "./editorState";
import { EnvelopeFields } from "./EnvelopeFields";
import { EnvelopePlot } from "./EnvelopePlot";
import { REQUIREMENT_ITEMS, formFromLines, linesFromForm, newRequirementForm, saveBody, type RequirementForm, type RequirementItem } from "./envelopeForm";
import { withEmphasis } from "./figure";
import { SetFields } from "./SetFields";
import { navigate, routePath, useSearchParams } from "../../router";
import { useSession } from "../../session";
import { ProjectBreadcrumbs, Loading, ProblemMessage, useLoad } from "../../ui/common";

/** Wait this long after the last keystroke before asking the server for the envelope. */
export const PREVIEW_DEBOUNCE_MS = 350;

type SetRead = {
  id: string;
  item: string;
  name: string;
  description: string;
  source: string;
  lines: Record<string, unknown>[];
  updated_at: string;
};

function formOf(s: SetRead, copy = false): RequirementForm {
  return {
    item: (REQUIREMENT_ITEMS as readonly string[]).includes(s.item) ? (s.item as RequirementItem) : "other",
    name: copy ? `${s.name} (copy)` : s.name,
    description: s.description,
    source: s.source,
    lines: formFromLines(s.lines),
  };
}

export function RequirementEditorPage({ projectId, requirementSetId }: { projectId: string; requirementSetId: string | null }) {
  const { t } = useI18n();
  const search = useSearchParams();
  const fromId = requirementSetId ? null : search.get("from");
  const loaded = useLoad(
    async (signal) => {
      const id = requirementSetId ?? fromId;
      const [project, set] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        id ? api("get", "/api/v1/projects/{project_id}/requirement-sets/{requirement_set_id}", { path: { project_id: projectId, requirement_set_id: id }, signal }) : Promise.resolve(null),
      ]);
      return { project, set: set as SetRead | null };
    },
    [requirementSetId, fromId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { project, set } = loaded.data;
  const initial = set ? formOf(set, !requirementSetId) : newRequirementForm();
  return (
    <Editor
      key={`${requirementSetId ?? "new"}-${fromId ?? ""}`}
      projectId={projectId}
      projectName={project.name}
      setId={requirementSetId}
      initial={initial}
      updatedAt={requirementSetId ? (set?.updated_at ?? null) : null}
      heading={requirementSetId ? (set?.name ?? "") : t("requirements.newTitle")}
    />
  );
}

function Editor({
  projectId,
  projectName,
  setId,
  initial,
  updatedAt,
  heading,
}: {
  projectId: string;
  projectName: string;
  setId: string | null;
  initial: RequirementForm;
  updatedAt: string | null;
  heading: string;
}) {
  const { t, locale } = useI18n();
  const { me } = useSession();
  const canWrite = canWriteRequirements(me, projectId);
  const isNew = setId === null;
  const [state, dispatch] = useReducer(editorReducer, null, () => initialEditorState(initial, heading, updatedAt));
  const { form, title, dirty, savedAt, saving, status, evaluation, scales } = state;
  const formRef = useRef<HTMLFormElement>(null);
  const plotRef = useRef<HTMLDivElement | null>(null);

  const { li, ai } = currentIndices(state);
  const line = form.lines[li];
  const axis = line.axes[ai];

  // --- the client's own checks, the live evaluation -----------------------------------------------------
  const built = useMemo(() => linesFromForm(form.lines), [form.lines]);
  const linesKey = useMemo(() => JSON.stringify(built.lines), [built]);
  const clientProblems = built.problems;
  const hasClientProblems = Object.keys(clientProblems).length > 0;

  useEffect(() => {
    if (hasClientProblems) {
      dispatch({ type: "previewInvalid" });
      return;
    }
    const ctl = new AbortController();
    dispatch({ type: "previewPending" });
    const timer = window.setTimeout(() => {
      api("post", "/api/v1/projects/{project_id}/envelopes/evaluate", {
        path: { project_id: projectId },
        body: { lines: JSON.parse(linesKey) as Record<string, unknown>[], figure: true, n_points: 2, scale: "log" },
        signal: ctl.signal,
      })
        .then((r) => {
          if (ctl.signal.aborted) return;
          dispatch({ type: "previewOk", evaluation: r });
        })
        .catch((e: unknown) => {
          if (ctl.signal.aborted) return;
          if (e instanceof ApiError && e.problem.status === 422) dispatch({ type: "previewRejected", errors: fieldErrors(e.problem) });
          else dispatch({ type: "previewFailed", problem: e });
        });
    }, PREVIEW_DEBOUNCE_MS);
    return () => {
      window.clearTimeout(timer);
      ctl.abort();
    };
  }, [linesKey, hasClientProblems, projectId]);

  const { evalErrors, saveErrors, submitted } = state;
  const errors = useMemo(
    () => visibleErrors({ evalErrors, saveErrors, submitted }, clientProblems, (problem) => t(`requirements.problem.${problem}` as MessageKey)),
    [evalErrors, saveErrors, submitted, clientProblems, t],
  );

  const figure = useMemo(() => {
    const raw = evaluation?.figure as unknown as Figure | null | undefined;
    if (!raw) return null;
    let fig = forBrowser(raw);
    // beside the table, within a 800 px high window: the server's 230 px rows are made a little shorter
    const rows = Array.isArray((fig.layout.meta as { rows?: unknown[] } | undefined)?.rows) ? (fig.layout.meta as { rows: unknown[] }).rows.length : 1;
    fig = { data: fig.data, layout: { ...fig.layout, height: Math.min(Number(fig.layout.height) || 480, 200 * rows + 110), legend: { ...(fig.layout.legend as object), font: { size: 11 } } } };
    if (scales.x) fig = withAxisScale(fig, "x", scales.x);
    if (scales.y) fig = withAxisScale(fig, "y", scales.y);
    return withEmphasis(fig, line.name.trim(), axis.axis.trim());
  }, [evaluation, scales, line.name, axis.axis]);

  // --- saving ---------------------------------------------------------------------------------------------
  const focusFirstInvalid = () => window.setTimeout(() => formRef.current?.querySelector<HTMLElement>("[aria-invalid=true]")?.focus(), 0);
  const save = async (e: FormEvent) => {
    e.preventDefault();
    if (!canWrite) return;
    dispatch({ type: "submit" });
    const { body, problems } = saveBody(form, isNew);
    if (!body) {
      dispatch({ type: "saveBlocked", nameError: problems.name ? t("requirements.problem.required") : null });
      focusFirstInvalid();
      return;
    }
    dispatch({ type: "saveStart" });
    try {
      if (isNew) {
        const created = await api("post", "/api/v1/projects/{project_id}/requirement-sets", {
          path: { project_id: projectId },
          body: { ...body, item: form.item, lines: body.lines },
        });
        dispatch({ type: "created" });
        navigate(routePath({ name: "requirement", projectId, requirementSetId: created.id }), { replace: true });
      } else {
        const saved = await api("patch", "/api/v1/projects/{project_id}/requirement-sets/{requirement_set_id}", {
          path: { project_id: projectId, requirement_set_id: setId },
          body: { name: body.name, description: body.description, source: body.source, lines: body.lines },
        });
        dispatch({ type: "saved", form: formOf(saved), title: saved.name, savedAt: saved.updated_at });
      }
    } catch (err) {
      let found: Record<string, string> | null = null;
      if (err instanceof ApiError) {
        found = fieldErrors(err.problem);
        if (err.problem.status === 409) found.name = err.problem.detail ?? err.problem.title;
      }
      dispatch({ type: "saveFailed", error: err, errors: found });
      focusFirstInvalid();
    }
  };

  return (
    <section aria-labelledby="editor-title" data-testid="requirement-editor">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={projectName}
        items={[
          { label: t("requirements.title"), to: routePath({ name: "requirements", projectId }) },
          { label: title || t("requirements.newTitle") },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="editor-title">{title || t("requirements.newTitle")}</h1>
          <p className="muted save-status" role="status" data-testid="save-status">
            {dirty ? t("requirements.unsaved") : savedAt ? t("requirements.savedAt", { at: formatDateTime(savedAt, locale) }) : ""}
          </p>
        </div>
        {canWrite && (
          <div className="page-actions">
            <button type="submit" form="requirement-form" className="button-primary" disabled={saving} data-testid="save-requirement">
              {isNew ? t("requirements.create") : t("requirements.save")}
            </button>
          </div>
        )}
      </div>
      {!canWrite && <p className="notice readonly-note">{t("requirements.readOnly")}</p>}
      <div className="editor-layout">
        <form id="requirement-form" ref={formRef} className="form" onSubmit={(e) => void save(e)} noValidate aria-labelledby="editor-title">
          <SetFields form={form} errors={errors} isNew={isNew} canWrite={canWrite} dispatch={dispatch} />
          <EnvelopeFields form={form} li={li} ai={ai} errors={errors} copiedTo={state.copiedTo} canWrite={canWrite} dispatch={dispatch} />
          <ProblemMessage error={state.saveError} compact />
          {canWrite && (
            <div className="actions">
              <button type="submit" className="button-primary" disabled={saving}>
                {isNew ? t("requirements.create") : t("requirements.save")}
              </button>
            </div>
          )}
        </form>

        <EnvelopePlot
          figure={figure}
          status={status}
          evalProblem={state.evalProblem}
          scales={scales}
          currentEval={evaluation?.lines[li]?.axes[ai]}
          setName={form.name}
          lineName={line.name}
          axisName={axis.axis}
          plotRef={plotRef}
          dispatch={dispatch}
        />
      </div>
    </section>
  );
}
