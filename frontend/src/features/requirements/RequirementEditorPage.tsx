/**
 * The requirements editor (``/projects/:p/requirements/:id``, ``…/requirements/new?from=``): the envelope
 * segments of each axis of each line in a table (power laws c·f^p and log-log tables, band ends open or
 * closed), a live plot of the envelopes — the server's requirement figure from a debounced
 * ``POST …/envelopes/evaluate`` while typing, the axis being edited drawn bold — and the server's 422
 * shown at the field it names. Reviewers (``requirement:write``) save (POST / PATCH); everyone else reads.
 */
import "../compliance/compliance.css";
import { useEffect, useMemo, useRef, useState, type FormEvent, type ReactNode } from "react";
import { api } from "../../api/http";
import { ApiError, fieldErrors } from "../../api/problem";
import { axisScale, forBrowser, withAxisScale, type Figure, type Scale } from "../analysis/figures";
import { formatDateTime, formatNumber, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { canWriteRequirements } from "./access";
import {
  QUANTITY_KINDS,
  REQUIREMENT_ITEMS,
  axisLevelErrors,
  coefficientUnit,
  convertSegment,
  copyAxis,
  copyLine,
  copySegmentsToSameUnit,
  displayUnit,
  errorsUnder,
  formFromLines,
  linesFromForm,
  newKey,
  newPowerLaw,
  newRequirementForm,
  newTable,
  nextAxisName,
  parseEngineering,
  saveBody,
  segmentSummary,
  type AxisForm,
  type LineForm,
  type QuantityKind,
  type RequirementForm,
  type RequirementItem,
  type SegmentRow,
} from "./envelopeForm";
import { withEmphasis } from "./figure";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { navigate, routePath, useSearchParams } from "../../router";
import { useSession } from "../../session";
import { ScaleToggle } from "../analysis/controls";
import { Checkbox } from "../analysis/FormFields";
import { Breadcrumbs, Loading, NumberField, ProblemMessage, SelectField, TextAreaField, TextField, useLoad } from "../../ui/common";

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

type Evaluation = {
  lines: { name: string; axes: { axis: string; unit: string; band_hz: number[]; continuous: boolean; description: string; joins: { freq_hz: number; gap_hz: number; left_limit: number; right_limit: number; relative_jump: number; owner: string }[] }[] }[];
  figure?: Record<string, unknown> | null;
};

type PreviewStatus = "pending" | "ok" | "invalid" | "error";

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
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const canWrite = canWriteRequirements(me, projectId);
  const isNew = setId === null;
  const [form, setForm] = useState<RequirementForm>(initial);
  const [lineIndex, setLineIndex] = useState(0);
  const [axisIndex, setAxisIndex] = useState(0);
  const [evaluation, setEvaluation] = useState<Evaluation | null>(null);
  const [evalErrors, setEvalErrors] = useState<Record<string, string>>({});
  const [evalProblem, setEvalProblem] = useState<unknown>(null);
  const [status, setStatus] = useState<PreviewStatus>("pending");
  const [saveErrors, setSaveErrors] = useState<Record<string, string>>({});
  const [saveError, setSaveError] = useState<unknown>(null);
  const [submitted, setSubmitted] = useState(false);
  const [saving, setSaving] = useState(false);
  const [savedAt, setSavedAt] = useState<string | null>(updatedAt);
  const [dirty, setDirty] = useState(false);
  const [title, setTitle] = useState(heading);
  const [scales, setScales] = useState<Record<"x" | "y", Scale | null>>({ x: null, y: null });
  const formRef = useRef<HTMLFormElement>(null);
  const plotRef = useRef<HTMLDivElement | null>(null);

  const line = form.lines[Math.min(lineIndex, form.lines.length - 1)];
  const li = form.lines.indexOf(line);
  const axis = line.axes[Math.min(axisIndex, line.axes.length - 1)];
  const ai = line.axes.indexOf(axis);

  // --- edits ---------------------------------------------------------------------------------------------
  const update = (fn: (f: RequirementForm) => RequirementForm) => {
    setForm(fn);
    setDirty(true);
    setSaveErrors({});
  };
  const updateLine = (patch: Partial<LineForm> | ((l: LineForm) => LineForm)) =>
    update((f) => ({ ...f, lines: f.lines.map((l, i) => (i === li ? (typeof patch === "function" ? patch(l) : { ...l, ...patch }) : l)) }));
  const updateAxis = (patch: Partial<AxisForm> | ((a: AxisForm) => AxisForm)) =>
    updateLine((l) => ({ ...l, axes: l.axes.map((a, j) => (j === ai ? (typeof patch === "function" ? patch(a) : { ...a, ...patch }) : a)) }));
  const updateSegment = (k: number, patch: Partial<SegmentRow> | ((s: SegmentRow) => SegmentRow)) =>
    updateAxis((a) => ({ ...a, segments: a.segments.map((s, j) => (j === k ? (typeof patch === "function" ? patch(s) : ({ ...s, ...patch } as SegmentRow)) : s)) }));

  // --- the client's own checks, the live evaluation -----------------------------------------------------
  const built = useMemo(() => linesFromForm(form.lines), [form.lines]);
  const linesKey = useMemo(() => JSON.stringify(built.lines), [built]);
  const clientProblems = built.problems;
  const hasClientProblems = Object.keys(clientProblems).length > 0;

  useEffect(() => {
    if (hasClientProblems) {
      setStatus("invalid");
      return;
    }
    const ctl = new AbortController();
    setStatus("pending");
    const timer = window.setTimeout(() => {
      api("post", "/api/v1/projects/{project_id}/envelopes/evaluate", {
        path: { project_id: projectId },
        body: { lines: JSON.parse(linesKey) as Record<string, unknown>[], figure: true, n_points: 2, scale: "log" },
        signal: ctl.signal,
      })
        .then((r) => {
          if (ctl.signal.aborted) return;
          setEvaluation(r as Evaluation);
          setEvalErrors({});
          setEvalProblem(null);
          setStatus("ok");
        })
        .catch((e: unknown) => {
          if (ctl.signal.aborted) return;
          if (e instanceof ApiError && e.problem.status === 422) {
            setEvalErrors(fieldErrors(e.problem));
            setEvalProblem(null);
            setStatus("invalid");
          } else {
            setEvalProblem(e);
            setStatus("error");
          }
        });
    }, PREVIEW_DEBOUNCE_MS);
    return () => {
      window.clearTimeout(timer);
      ctl.abort();
    };
  }, [linesKey, hasClientProblems, projectId]);

  const errors: Record<string, string> = useMemo(() => {
    const out: Record<string, string> = { ...evalErrors, ...saveErrors };
    for (const [k, v] of Object.entries(clientProblems)) {
      if (k === "name" && !submitted) continue;
      out[k] = t(`requirements.problem.${v}` as MessageKey);
    }
    return out;
  }, [evalErrors, saveErrors, clientProblems, submitted, t]);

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
  const save = async (e: FormEvent) => {
    e.preventDefault();
    if (!canWrite) return;
    setSubmitted(true);
    setSaveError(null);
    const { body, problems } = saveBody(form, isNew);
    if (!body) {
      if (problems.name) setSaveErrors({ name: t("requirements.problem.required") });
      window.setTimeout(() => formRef.current?.querySelector<HTMLElement>("[aria-invalid=true]")?.focus(), 0);
      return;
    }
    setSaving(true);
    try {
      if (isNew) {
        const created = await api("post", "/api/v1/projects/{project_id}/requirement-sets", {
          path: { project_id: projectId },
          body: { ...body, item: form.item, lines: body.lines },
        });
        setDirty(false);
        navigate(routePath({ name: "requirement", projectId, requirementSetId: created.id }), { replace: true });
      } else {
        const saved = await api("patch", "/api/v1/projects/{project_id}/requirement-sets/{requirement_set_id}", {
          path: { project_id: projectId, requirement_set_id: setId },
          body: { name: body.name, description: body.description, source: body.source, lines: body.lines },
        });
        setForm(formOf(saved as SetRead));
        setTitle(saved.name);
        setSavedAt(saved.updated_at);
        setDirty(false);
      }
    } catch (err) {
      setSaveError(err);
      if (err instanceof ApiError) {
        const found = fieldErrors(err.problem);
        if (err.problem.status === 409) found.name = err.problem.detail ?? err.problem.title;
        setSaveErrors(found);
      }
      window.setTimeout(() => formRef.current?.querySelector<HTMLElement>("[aria-invalid=true]")?.focus(), 0);
    } finally {
      setSaving(false);
    }
  };

  // --- lines and axes -------------------------------------------------------------------------------------
  const addLine = () => {
    update((f) => ({ ...f, lines: [...f.lines, copyLine(line, t("requirements.newLineName", { n: f.lines.length + 1 }))] }));
    setLineIndex(form.lines.length);
  };
  const removeLine = () => {
    if (form.lines.length < 2) return;
    update((f) => ({ ...f, lines: f.lines.filter((_, i) => i !== li) }));
    setLineIndex(Math.max(0, li - 1));
  };
  const addAxis = () => {
    const name = nextAxisName(line.axes.map((a) => a.axis));
    updateLine((l) => ({ ...l, axes: [...l.axes, { ...copyAxis(axis, name), unit: /^[MT]/i.test(name) ? "N m" : /^F/i.test(name) ? "N" : axis.unit }] }));
    setAxisIndex(line.axes.length);
  };
  const removeAxis = () => {
    if (line.axes.length < 2) return;
    updateLine((l) => ({ ...l, axes: l.axes.filter((_, j) => j !== ai) }));
    setAxisIndex(Math.max(0, ai - 1));
  };
  const [copiedTo, setCopiedTo] = useState<string[] | null>(null);
  const copyToSameUnit = () => {
    const { line: next, copied } = copySegmentsToSameUnit(line, ai);
    updateLine(() => next);
    setCopiedTo(copied);
  };
  useEffect(() => setCopiedTo(null), [li, ai]);

  const unitShown = displayUnit(axis.kind, axis.unit || "?");
  const currentEval = evaluation?.lines[li]?.axes[ai];
  const axisErrors = axisLevelErrors(errors, li, ai);

  return (
    <section aria-labelledby="editor-title" data-testid="requirement-editor">
      <Breadcrumbs
        items={[
          { label: t("nav.projects"), to: "/" },
          { label: projectName, to: routePath({ name: "project", projectId }) },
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
        <form id="requirement-form" ref={formRef} className="form" onSubmit={save} noValidate aria-labelledby="editor-title">
          <details className="card set-details" open={isNew || Boolean(errors.name || errors.source || errors.description || errors.item)}>
            <summary>
              {t("requirements.setTitle")}: <span className="muted">{[form.name || "…", label("reqItem", form.item), form.source].filter(Boolean).join(" · ")}</span>
            </summary>
            <fieldset className="plain-fieldset" disabled={!canWrite}>
              <legend className="sr-only">{t("requirements.setTitle")}</legend>
              <div className="grid grid-2">
                <TextField label={t("requirements.name")} value={form.name} onChange={(v) => update((f) => ({ ...f, name: v }))} required error={errors.name} name="name" />
                <SelectField
                  label={t("requirements.item")}
                  value={form.item}
                  onChange={(v) => update((f) => ({ ...f, item: v as RequirementItem }))}
                  options={REQUIREMENT_ITEMS.map((i) => ({ value: i, label: label("reqItem", i) }))}
                  disabled={!isNew}
                  hint={isNew ? undefined : t("requirements.itemFixed")}
                  error={errors.item}
                />
              </div>
              <TextField label={t("requirements.source")} value={form.source} onChange={(v) => update((f) => ({ ...f, source: v }))} error={errors.source} />
              <TextAreaField label={t("requirements.description")} value={form.description} onChange={(v) => update((f) => ({ ...f, description: v }))} rows={2} error={errors.description} />
            </fieldset>
          </details>

          <section className="card" aria-labelledby="lines-title">
            <h2 id="lines-title">{t("requirements.envelopes")}</h2>
            <Picker
              legend={t("requirements.line")}
              name="line"
              items={form.lines.map((l, i) => ({ key: l.key, label: l.name || t("requirements.unnamed"), invalid: errorsUnder(errors, `lines.${i}`).length > 0 }))}
              selected={li}
              onSelect={setLineIndex}
              testId="line-picker"
              actions={
                canWrite && (
                  <>
                    <button type="button" onClick={addLine}>
                      {t("requirements.addLine")}
                    </button>
                    <button type="button" onClick={removeLine} disabled={form.lines.length < 2}>
                      {t("requirements.removeLine")}
                    </button>
                  </>
                )
              }
            />
            <details className="line-details" open={Boolean(errors[`lines.${li}.name`] || errors[`lines.${li}.description`])}>
              <summary>{t("requirements.lineFields", { line: line.name || t("requirements.unnamed") })}</summary>
              <fieldset disabled={!canWrite} className="plain-fieldset">
                <legend className="sr-only">{t("requirements.lineFields", { line: line.name })}</legend>
                <div className="grid grid-2">
                  <TextField label={t("requirements.lineName")} value={line.name} onChange={(v) => updateLine({ name: v })} error={errors[`lines.${li}.name`]} />
                  <TextField label={t("requirements.lineDescription")} value={line.description} onChange={(v) => updateLine({ description: v })} error={errors[`lines.${li}.description`]} />
                </div>
              </fieldset>
            </details>
            {errors[`lines.${li}`] && (
              <p className="field-error" role="alert">
                {errors[`lines.${li}`]}
              </p>
            )}

            <Picker
              legend={t("requirements.axis")}
              name="axis"
              items={line.axes.map((a, j) => ({ key: a.key, label: a.axis || "?", invalid: errorsUnder(errors, `lines.${li}.axes.${j}`).length > 0 }))}
              selected={ai}
              onSelect={setAxisIndex}
              testId="axis-picker"
              actions={
                canWrite && (
                  <>
                    <button type="button" onClick={addAxis}>
                      {t("requirements.addAxis")}
                    </button>
                    <button type="button" onClick={removeAxis} disabled={line.axes.length < 2}>
                      {t("requirements.removeAxis")}
                    </button>
                    <button type="button" onClick={copyToSameUnit} disabled={line.axes.length < 2} title={t("requirements.copyToSameUnitHint")}>
                      {t("requirements.copyToSameUnit", { unit: prettyUnit(unitShown) })}
                    </button>
                  </>
                )
              }
            />
            {copiedTo && (
              <p className="hint" role="status">
                {copiedTo.length ? t("requirements.copied", { axes: copiedTo.join(", ") }) : t("requirements.copiedNone")}
              </p>
            )}
            <fieldset disabled={!canWrite} className="plain-fieldset" data-testid="axis-fields">
              <legend className="sr-only">{t("requirements.axisFields", { axis: axis.axis })}</legend>
              <div className="axis-grid">
                <TextField label={t("requirements.axisName")} value={axis.axis} onChange={(v) => updateAxis({ axis: v })} error={errors[`lines.${li}.axes.${ai}.axis`]} />
                <SelectField
                  label={t("requirements.quantity")}
                  value={axis.kind}
                  onChange={(v) => updateAxis({ kind: v as QuantityKind })}
                  options={QUANTITY_KINDS.map((k) => ({ value: k, label: t(`compliance.quantity.${k}` as MessageKey) }))}
                  error={errors[`lines.${li}.axes.${ai}.quantity.kind`] ?? errors[`lines.${li}.axes.${ai}.quantity`]}
                />
                <TextField
                  label={t("requirements.unit")}
                  value={axis.unit}
                  onChange={(v) => updateAxis({ unit: v })}
                  hint={t("requirements.unitHint", { shown: prettyUnit(unitShown) })}
                  className="unit-field"
                  error={errors[`lines.${li}.axes.${ai}.quantity.unit`]}
                />
                {axis.kind === "narrowband_rms" && (
                  <NumberField
                    label={t("requirements.deltaF")}
                    unit="Hz"
                    value={axis.deltaF}
                    onChange={(v) => updateAxis({ deltaF: v })}
                    error={errors[`lines.${li}.axes.${ai}.quantity.delta_f_hz`]}
                  />
                )}
                {axis.kind === "band_rms" && (
                  <TextField
                    label={t("requirements.bandDefinition")}
                    value={axis.band}
                    onChange={(v) => updateAxis({ band: v })}
                    placeholder="1/3-octave, base 10"
                    error={errors[`lines.${li}.axes.${ai}.quantity.band`]}
                  />
                )}
              </div>
              <div className="check-row">
                <Checkbox label={t("requirements.allowGaps")} checked={axis.allowGaps} onChange={(v) => updateAxis({ allowGaps: v })} disabled={!canWrite} />
                <Checkbox label={t("requirements.allowOverlaps")} checked={axis.allowOverlaps} onChange={(v) => updateAxis({ allowOverlaps: v })} disabled={!canWrite} />
              </div>
            </fieldset>
            {axisErrors.length > 0 && (
              <ul className="axis-errors" role="alert" data-testid="axis-errors">
                {axisErrors.map((m, i) => (
                  <li key={i}>{m}</li>
                ))}
              </ul>
            )}
            <SegmentsTable
              axis={axis}
              at={`lines.${li}.axes.${ai}`}
              errors={errors}
              readOnly={!canWrite}
              onChange={updateSegment}
              onRemove={(k) => updateAxis((a) => ({ ...a, segments: a.segments.filter((_, j) => j !== k) }))}
            />
            {canWrite && (
              <div className="actions">
                <button type="button" onClick={() => updateAxis((a) => ({ ...a, segments: [...a.segments, nextPowerLaw(a)] }))} data-testid="add-power-law">
                  {t("requirements.addPowerLaw")}
                </button>
                <button type="button" onClick={() => updateAxis((a) => ({ ...a, segments: [...a.segments, nextTable(a)] }))}>
                  {t("requirements.addTable")}
                </button>
              </div>
            )}
          </section>
          <ProblemMessage error={saveError} compact />
          {canWrite && (
            <div className="actions">
              <button type="submit" className="button-primary" disabled={saving}>
                {isNew ? t("requirements.create") : t("requirements.save")}
              </button>
            </div>
          )}
        </form>

        <aside className="editor-plot" aria-label={t("requirements.plotTitle")}>
          <section className="card" aria-labelledby="plot-title">
            <h2 id="plot-title">{t("requirements.plotTitle")}</h2>
            <div className="plot-controls">
              {figure && (
                <>
                  <ScaleToggle label={t("plot.frequencyAxis")} value={scales.x ?? axisScale(figure, "x")} onChange={(s) => setScales((v) => ({ ...v, x: s }))} testId="x-scale" />
                  <ScaleToggle label={t("plot.valueAxis")} value={scales.y ?? axisScale(figure, "y")} onChange={(s) => setScales((v) => ({ ...v, y: s }))} testId="y-scale" />
                </>
              )}
              <ExportImageButtons target={plotRef} filename={`requirement-${(form.name || "new").replace(/\s+/g, "-")}`} />
            </div>
            <p className={`plot-status ${status === "invalid" || status === "error" ? "stale" : ""}`} role="status" data-testid="plot-status" data-status={status}>
              {status === "pending" ? t("requirements.plotPending") : status === "ok" ? t("requirements.plotOk") : t("requirements.plotStale")}
            </p>
            <ProblemMessage error={evalProblem} compact />
            <FigureView figure={figure} testId="envelope-plot" label={t("requirements.plotAria", { line: line.name, axis: axis.axis })} elementRef={plotRef} />
            {currentEval && (
              <div className="joins" data-testid="envelope-facts">
                <p className="hint">
                  {t("requirements.band", {})}: {formatNumber(currentEval.band_hz[0], locale)}–{formatNumber(currentEval.band_hz[1], locale)} Hz ·{" "}
                  {currentEval.continuous ? t("requirements.continuous") : t("requirements.discontinuous")}
                </p>
                {currentEval.joins.length > 0 && (
                  <table>
                    <caption className="sr-only">{t("requirements.joins")}</caption>
                    <thead>
                      <tr>
                        <th scope="col">{t("requirements.joinAt")} [Hz]</th>
                        <th scope="col">
                          {t("requirements.joinLimits")} [{prettyUnit(currentEval.unit)}]
                        </th>
                        <th scope="col">{t("requirements.joinOwner")}</th>
                      </tr>
                    </thead>
                    <tbody>
                      {currentEval.joins.map((j, i) => (
                        <tr key={i}>
                          <td className="num">
                            {formatNumber(j.freq_hz, locale)}
                            {j.gap_hz !== 0 ? ` (${t(j.gap_hz > 0 ? "requirements.gap" : "requirements.overlap", { hz: formatNumber(Math.abs(j.gap_hz), locale) })})` : ""}
                          </td>
                          <td className="num">
                            {formatNumber(j.left_limit, locale)} → {formatNumber(j.right_limit, locale)}
                          </td>
                          <td>{t(`requirements.owner.${j.owner}` as MessageKey)}</td>
                        </tr>
                      ))}
                    </tbody>
                  </table>
                )}
              </div>
            )}
          </section>
        </aside>
      </div>
    </section>
  );
}

/** A new power-law row continuing after the axis's last band end. */
function nextPowerLaw(a: AxisForm): SegmentRow {
  const ends = a.segments.map((s) => (s.kind === "power_law" ? parseEngineering(s.fMax) : null)).filter((v): v is number => typeof v === "number");
  const start = ends.length ? Math.max(...ends) : 10;
  return newPowerLaw({ fMin: String(start), fMax: String(start * 2), includeMin: ends.length === 0 });
}

function nextTable(a: AxisForm): SegmentRow {
  const ends = a.segments.map((s) => (s.kind === "power_law" ? parseEngineering(s.fMax) : null)).filter((v): v is number => typeof v === "number");
  const start = ends.length ? Math.max(...ends) : 10;
  return newTable({ freqs: `${start}, ${start * 10}`, includeMin: ends.length === 0 });
}

/** Radio buttons styled as tabs: arrow keys move between them, as in any radio group. */
function Picker({
  legend,
  name,
  items,
  selected,
  onSelect,
  actions,
  testId,
}: {
  legend: string;
  name: string;
  items: { key: string; label: string; invalid: boolean }[];
  selected: number;
  onSelect: (i: number) => void;
  actions?: ReactNode;
  testId?: string;
}) {
  const { t } = useI18n();
  return (
    <fieldset className="picker" data-testid={testId}>
      <legend>
        <span className="picker-legend">{legend}</span>
      </legend>
      {items.map((it, i) => (
        <label key={it.key} className={`pick${it.invalid ? " has-error" : ""}`} title={it.invalid ? t("requirements.hasErrors") : undefined}>
          <input type="radio" name={name} checked={i === selected} onChange={() => onSelect(i)} aria-invalid={it.invalid || undefined} />
          {it.label}
          {it.invalid && <span className="sr-only"> ({t("requirements.hasErrors")})</span>}
        </label>
      ))}
      {actions && <span className="picker-actions">{actions}</span>}
    </fieldset>
  );
}

function Cell({
  value,
  onChange,
  label,
  error,
  colSpan,
  testId,
  readOnly,
}: {
  value: string;
  onChange: (v: string) => void;
  label: string;
  error?: string;
  colSpan?: number;
  testId?: string;
  readOnly: boolean;
}) {
  const id = useMemo(() => `cell-${newKey()}`, []);
  return (
    <td className={error ? "cell-invalid" : undefined} colSpan={colSpan}>
      <input
        type="text"
        inputMode="decimal"
        value={value}
        aria-label={label}
        aria-invalid={error ? true : undefined}
        aria-describedby={error ? `${id}-error` : undefined}
        onChange={(e) => onChange(e.target.value)}
        data-testid={testId}
        readOnly={readOnly}
      />
      {error && (
        <p className="cell-error" id={`${id}-error`}>
          {error}
        </p>
      )}
    </td>
  );
}

function SegmentsTable({
  axis,
  at,
  errors,
  readOnly,
  onChange,
  onRemove,
}: {
  axis: AxisForm;
  at: string;
  errors: Record<string, string>;
  readOnly: boolean;
  onChange: (k: number, patch: Partial<SegmentRow> | ((s: SegmentRow) => SegmentRow)) => void;
  onRemove: (k: number) => void;
}) {
  const { t } = useI18n();
  const limitUnit = prettyUnit(displayUnit(axis.kind, axis.unit || "?"));
  const columns = readOnly ? 7 : 8;
  return (
    <div className="table-wrap">
      <table className="segments-table" data-testid="segments-table">
        <caption className="sr-only">{t("requirements.segmentsOf", { axis: axis.axis })}</caption>
        <colgroup>
          <col className="col-kind" />
          <col className="col-num" />
          <col className="col-p" />
          <col className="col-num" />
          <col className="col-num" />
          <col className="col-check" />
          <col className="col-check" />
          {!readOnly && <col className="col-action" />}
        </colgroup>
        <thead>
          <tr>
            <th scope="col">{t("requirements.segmentKind")}</th>
            <th scope="col">
              c <span className="unit">[{limitUnit}/Hz^p]</span>
            </th>
            <th scope="col">p</th>
            <th scope="col">
              f<sub>min</sub> <span className="unit">[Hz]</span>
            </th>
            <th scope="col">
              f<sub>max</sub> <span className="unit">[Hz]</span>
            </th>
            <th scope="col" className="check-head" title={t("requirements.includeMinHint")}>
              {t("requirements.includeMin")}
            </th>
            <th scope="col" className="check-head" title={t("requirements.includeMaxHint")}>
              {t("requirements.includeMax")}
            </th>
            {!readOnly && (
              <th scope="col">
                <span className="sr-only">{t("requirements.actions")}</span>
              </th>
            )}
          </tr>
        </thead>
        <tbody>
          {axis.segments.map((s, k) => {
            const e = (field: string) => errors[`${at}.segments.${k}.${field}`];
            const n = k + 1;
            const p = s.kind === "power_law" ? parseEngineering(s.p) : null;
            const summary = segmentSummary(s, axis.kind, axis.unit || "?");
            const rowError = errors[`${at}.segments.${k}`] ?? errors[`${at}.segments.${k}.kind`];
            return [
              <tr key={s.key} className="segment-row" data-testid="segment-row">
                <td>
                  <select
                    value={s.kind}
                    aria-label={t("requirements.segmentKindOf", { n })}
                    onChange={(ev) => onChange(k, (old) => convertSegment(old, ev.target.value as SegmentRow["kind"]))}
                    disabled={readOnly}
                  >
                    <option value="power_law">{t("requirements.kind.power_law")}</option>
                    <option value="table">{t("requirements.kind.table")}</option>
                  </select>
                </td>
                {s.kind === "power_law" ? (
                  <>
                    <Cell
                      value={s.c}
                      onChange={(v) => onChange(k, { c: v })}
                      label={t("requirements.cOf", { n, unit: prettyUnit(coefficientUnit(axis.kind, axis.unit || "?", p)) })}
                      error={e("c")}
                      testId={`segment-${k}-c`}
                      readOnly={readOnly}
                    />
                    <Cell value={s.p} onChange={(v) => onChange(k, { p: v })} label={t("requirements.pOf", { n })} error={e("p")} testId={`segment-${k}-p`} readOnly={readOnly} />
                    <Cell value={s.fMin} onChange={(v) => onChange(k, { fMin: v })} label={t("requirements.fMinOf", { n })} error={e("f_min_hz")} testId={`segment-${k}-fmin`} readOnly={readOnly} />
                    <Cell value={s.fMax} onChange={(v) => onChange(k, { fMax: v })} label={t("requirements.fMaxOf", { n })} error={e("f_max_hz")} testId={`segment-${k}-fmax`} readOnly={readOnly} />
                  </>
                ) : (
                  <>
                    <Cell
                      value={s.freqs}
                      onChange={(v) => onChange(k, { freqs: v })}
                      label={t("requirements.freqsOf", { n })}
                      error={e("freq_hz")}
                      colSpan={2}
                      testId={`segment-${k}-freqs`}
                      readOnly={readOnly}
                    />
                    <Cell
                      value={s.limits}
                      onChange={(v) => onChange(k, { limits: v })}
                      label={t("requirements.limitsOf", { n, unit: limitUnit })}
                      error={e("limit_values")}
                      colSpan={2}
                      testId={`segment-${k}-limits`}
                      readOnly={readOnly}
                    />
                  </>
                )}
                <td className="cell-check">
                  <input
                    type="checkbox"
                    checked={s.includeMin}
                    aria-label={t("requirements.includeMinOf", { n })}
                    onChange={(ev) => onChange(k, { includeMin: ev.target.checked })}
                    disabled={readOnly}
                  />
                </td>
                <td className="cell-check">
                  <input
                    type="checkbox"
                    checked={s.includeMax}
                    aria-label={t("requirements.includeMaxOf", { n })}
                    onChange={(ev) => onChange(k, { includeMax: ev.target.checked })}
                    disabled={readOnly}
                  />
                </td>
                {!readOnly && (
                  <td>
                    <button
                      type="button"
                      className="button-danger remove-segment"
                      onClick={() => onRemove(k)}
                      disabled={axis.segments.length < 2}
                      aria-label={t("requirements.removeSegmentOf", { n })}
                      title={t("requirements.removeSegmentOf", { n })}
                    >
                      ✕
                    </button>
                  </td>
                )}
              </tr>,
              <tr key={`${s.key}-reads`}>
                <td colSpan={columns} className="reads" data-testid={`segment-${k}-reads`}>
                  {rowError && <span className="cell-error">{rowError} </span>}
                  {summary
                    ? summary.kind === "power_law"
                      ? t("requirements.readsPowerLaw", { n, law: summary.law, unit: prettyUnit(summary.unit), interval: summary.interval })
                      : t("requirements.readsTable", { n, points: summary.points, unit: prettyUnit(summary.unit), interval: summary.interval })
                    : t("requirements.readsIncomplete", { n })}
                </td>
              </tr>,
            ];
          })}
        </tbody>
      </table>
    </div>
  );
}
