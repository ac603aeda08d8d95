/**
 * "Check compliance" (``/projects/:p/compliance/new?analysis=&version=&requirement_set=``): a requirement
 * set and a subject — a measured spectrum or line table, or a model version (at a speed) — started as the
 * ``compliance`` job (``POST …/jobs``, 202) with its live progress; the result opens when it is done.
 * A refused start (the quantities do not match, the analysis is not a spectrum …) is shown at its field.
 */
import "./compliance.css";
import { useEffect, useMemo, useRef, useState, type FormEvent } from "react";
import { api, apiList } from "../../api/http";
import { ApiError } from "../../api/problem";
import type { AnalysisRead, EquipmentRead } from "../../api/types";
import {
  MEASURED_QUANTITIES,
  complianceIdOf,
  complianceParams,
  initialComplianceForm,
  startProblems,
  type ComplianceForm,
  type StartProblem,
} from "./startForm";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { canRunAnalysis } from "../../permissions";
import { Link, navigate, routePath, useSearchParams } from "../../router";
import { useSession } from "../../session";
import { Checkbox } from "../analysis/FormFields";
import { JobProgressView, useJob } from "../analysis/JobProgress";
import { ProjectBreadcrumbs, Loading, NumberField, ProblemMessage, SelectField, useLoad } from "../../ui/common";

/** After success, the result opens after this pause (the finished bar stays visible for a moment). */
const OPEN_DELAY_MS = 900;

export function ComplianceStartPage({ projectId }: { projectId: string }) {
  const { t } = useI18n();
  const search = useSearchParams();
  const query = { analysis: search.get("analysis"), version: search.get("version"), model: search.get("model"), requirementSet: search.get("requirement_set") };
  const loaded = useLoad(
    async (signal) => {
      const [project, equipment, sets, from] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/equipment", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/requirement-sets", { path: { project_id: projectId }, signal }),
        query.analysis
          ? api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", { path: { project_id: projectId, analysis_id: query.analysis }, signal })
          : Promise.resolve(null),
      ]);
      return { project, equipment, sets, from };
    },
    [projectId, query.analysis],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  return (
    <section aria-labelledby="check-title">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={loaded.data.project.name}
        items={[
          { label: t("compliance.results"), to: routePath({ name: "complianceList", projectId }) },
          { label: t("compliance.check") },
        ]}
      />
      <h1 id="check-title">{t("compliance.check")}</h1>
      <p className="lead">{t("compliance.checkLead")}</p>
      <StartForm projectId={projectId} {...loaded.data} query={query} />
    </section>
  );
}

type SetRead = { id: string; name: string; item: string; summary: { name: string; axes: string[]; quantities: Record<string, string> }[] };

function StartForm({
  projectId,
  equipment,
  sets,
  from,
  query,
}: {
  projectId: string;
  equipment: EquipmentRead[];
  sets: SetRead[];
  from: AnalysisRead | null;
  query: { analysis: string | null; version: string | null; model: string | null; requirementSet: string | null };
}) {
  const { t, locale, label } = useI18n();
  const { me } = useSession();
  const [form, setForm] = useState<ComplianceForm>(() => {
    const f = initialComplianceForm(query);
    if (!f.requirementSetId && sets.length === 1) f.requirementSetId = sets[0].id;
    return f;
  });
  const set = (patch: Partial<ComplianceForm>) => setForm((f) => ({ ...f, ...patch }));
  const [equipmentId, setEquipmentId] = useState(from?.equipment_id ?? (query.model ? "" : (equipment[0]?.id ?? "")));
  const [modelId, setModelId] = useState(query.model ?? "");
  // A model version to check again: its model's equipment.
  useEffect(() => {
    if (!query.model) return;
    const ctl = new AbortController();
    api("get", "/api/v1/projects/{project_id}/models/{model_id}", { path: { project_id: projectId, model_id: query.model }, signal: ctl.signal })
      .then((m) => setEquipmentId(m.equipment_id))
      .catch(() => undefined);
    return () => ctl.abort();
  }, [projectId, query.model]);
  const [problems, setProblems] = useState<Record<string, StartProblem>>({});
  const [server, setServer] = useState<Record<string, string>>({});
  const [startError, setStartError] = useState<unknown>(null);
  const [resultId, setResultId] = useState<string | null>(null);
  const job = useJob(projectId);
  const formRef = useRef<HTMLFormElement>(null);
  const chosenEquipment = equipment.find((e) => e.id === equipmentId) ?? null;
  const canRun = canRunAnalysis(me, projectId, chosenEquipment?.organisation_id);
  const running = job.state.phase === "starting" || job.state.phase === "queued" || job.state.phase === "running";

  const analyses = useLoad(
    async (signal) => {
      if (!equipmentId) return [];
      const lists = await Promise.all(
        (["spectrum", "lines"] as const).map((kind) =>
          apiList("/api/v1/projects/{project_id}/analyses", { path: { project_id: projectId }, query: { equipment_id: equipmentId, kind, limit: 30 }, signal }),
        ),
      );
      const items = lists.flat().sort((a, b) => Date.parse(b.created_at) - Date.parse(a.created_at)).slice(0, 30);
      // The list has no run names: read each (a handful) to label them by their run.
      return Promise.all(
        items.map((a) =>
          api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", { path: { project_id: projectId, analysis_id: a.id }, signal }),
        ),
      );
    },
    [equipmentId],
  );
  const models = useLoad(
    (signal) =>
      equipmentId
        ? apiList("/api/v1/projects/{project_id}/models", { path: { project_id: projectId }, query: { equipment_id: equipmentId }, signal })
        : Promise.resolve([]),
    [equipmentId],
  );
  const versions = useLoad(
    (signal) =>
      modelId ? apiList("/api/v1/projects/{project_id}/models/{model_id}/versions", { path: { project_id: projectId, model_id: modelId }, signal }) : Promise.resolve([]),
    [modelId],
  );

  // The first analysis or version of the equipment when none is chosen yet (or the chosen one is gone).
  useEffect(() => {
    const list = analyses.data;
    if (equipmentId && list && !list.some((a) => a.id === form.analysisId)) set({ analysisId: list[0]?.id ?? "" });
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [analyses.data]);
  useEffect(() => {
    const list = models.data;
    if (equipmentId && list && !list.some((m) => m.id === modelId)) setModelId(list[0]?.id ?? "");
  }, [models.data, modelId, equipmentId]);
  useEffect(() => {
    const list = versions.data;
    if (modelId && list && !list.some((v) => v.id === form.modelVersionId)) set({ modelVersionId: list[list.length - 1]?.id ?? "" });
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [versions.data]);

  // When the job has succeeded, read its result (the compliance id) and open it.
  useEffect(() => {
    if (job.state.phase !== "succeeded" || !job.state.jobId) return;
    let cancelled = false;
    let timer = 0;
    void api("get", "/api/v1/projects/{project_id}/jobs/{job_id}", { path: { project_id: projectId, job_id: job.state.jobId } }).then((j) => {
      if (cancelled) return;
      const id = complianceIdOf(j.result);
      setResultId(id);
      if (id) timer = window.setTimeout(() => navigate(routePath({ name: "compliance", projectId, complianceId: id })), OPEN_DELAY_MS);
    });
    return () => {
      cancelled = true;
      window.clearTimeout(timer);
    };
  }, [job.state.phase, job.state.jobId, projectId]);

  const chosenSet = sets.find((s) => s.id === form.requirementSetId) ?? null;
  const lineNames = useMemo(() => (chosenSet?.summary ?? []).map((l) => l.name), [chosenSet]);
  const text = (key: string): string | undefined => (problems[key] ? t(`compliance.problem.${problems[key]}` as MessageKey) : server[key]);

  const submit = async (e: FormEvent) => {
    e.preventDefault();
    const { params, problems: found } = complianceParams(form);
    setProblems(found);
    setServer({});
    setStartError(null);
    if (Object.keys(found).length > 0) {
      formRef.current?.querySelector<HTMLElement>("[aria-invalid=true]")?.focus();
      return;
    }
    const err = await job.start("compliance", params);
    if (err) {
      setStartError(err);
      if (err instanceof ApiError) setServer(startProblems(err.problem));
      window.setTimeout(() => formRef.current?.querySelector<HTMLElement>("[aria-invalid=true]")?.focus(), 0);
    }
  };

  const analysisLabel = (a: AnalysisRead) => {
    const run = (a.summary as { run?: string }).run;
    return `${t(`analysisKind.${a.kind}` as MessageKey)}${run ? ` · ${run}` : ""} · ${formatDateTime(a.created_at, locale)}`;
  };

  return (
    <form ref={formRef} className="form card form-medium" onSubmit={(e) => void submit(e)} noValidate data-testid="compliance-form">
      {sets.length === 0 && <p className="notice">{t("compliance.noSets")}</p>}
      <div className="grid grid-2">
        <SelectField
          label={t("compliance.requirementSet")}
          value={form.requirementSetId}
          onChange={(v) => set({ requirementSetId: v, lines: [] })}
          options={[{ value: "", label: t("compliance.choose") }, ...sets.map((s) => ({ value: s.id, label: `${s.name} (${label("reqItem", s.item)})` }))]}
          error={text("requirement_set_id")}
          name="requirement_set_id"
        />
        <SelectField
          label={t("equipment.title")}
          value={equipmentId}
          onChange={(v) => {
            setEquipmentId(v);
            set({ analysisId: "", modelVersionId: "" });
          }}
          options={equipment.map((e) => ({ value: e.id, label: e.name }))}
          name="equipment"
        />
      </div>
      {lineNames.length > 1 && (
        <fieldset>
          <legend>{t("compliance.linesToJudge")}</legend>
          {lineNames.map((n) => (
            <Checkbox
              key={n}
              label={n}
              checked={form.lines.length === 0 || form.lines.includes(n)}
              onChange={(on) => {
                const current = form.lines.length === 0 ? lineNames : form.lines;
                const next = on ? lineNames.filter((x) => x === n || current.includes(x)) : current.filter((x) => x !== n);
                if (next.length > 0) set({ lines: next.length === lineNames.length ? [] : next });
              }}
            />
          ))}
          {text("lines") && <p className="field-error">{text("lines")}</p>}
        </fieldset>
      )}
      {chosenSet && (
        <p className="hint" data-testid="set-summary">
          {chosenSet.summary.map((l) => `${l.name}: ${l.axes.join(", ")} — ${[...new Set(Object.values(l.quantities))].join("; ")}`).join(" · ")}
        </p>
      )}
      <fieldset className="kind-picker">
        <legend>{t("compliance.subject")}</legend>
        {(["analysis", "model_version"] as const).map((k) => (
          <label key={k} className="check">
            <input type="radio" name="subject" value={k} checked={form.subject === k} onChange={() => set({ subject: k })} />
            {t(`compliance.subjectKind.${k}` as MessageKey)}
          </label>
        ))}
      </fieldset>
      {form.subject === "analysis" ? (
        <fieldset>
          <legend>{t("compliance.subjectKind.analysis")}</legend>
          {analyses.loading && !analyses.data && <Loading />}
          <ProblemMessage error={analyses.error} compact />
          {analyses.data && analyses.data.length === 0 && <p className="muted">{t("compliance.noAnalyses")}</p>}
          <div className="grid grid-2">
            <SelectField
              label={t("compliance.analysis")}
              value={form.analysisId}
              onChange={(v) => set({ analysisId: v })}
              options={[{ value: "", label: t("compliance.choose") }, ...(analyses.data ?? []).map((a) => ({ value: a.id, label: analysisLabel(a) }))]}
              error={text("analysis_id")}
              name="analysis_id"
              data-testid="analysis-select"
            />
            <SelectField
              label={t("compliance.measuredQuantity")}
              value={form.measuredQuantity}
              onChange={(v) => set({ measuredQuantity: v as ComplianceForm["measuredQuantity"] })}
              options={MEASURED_QUANTITIES.map((q) => ({ value: q, label: t(`compliance.measured.${q}` as MessageKey) }))}
              error={text("measured_quantity")}
            />
          </div>
          <Checkbox label={t("compliance.useBackground")} checked={form.useBackground} onChange={(v) => set({ useBackground: v })} />
          <p className="hint">{t("compliance.useBackgroundHint")}</p>
        </fieldset>
      ) : (
        <fieldset>
          <legend>{t("compliance.subjectKind.model_version")}</legend>
          <ProblemMessage error={models.error ?? versions.error} compact />
          {models.data && models.data.length === 0 && <p className="muted">{t("compliance.noModels")}</p>}
          <div className="grid grid-3">
            <SelectField label={t("compliance.model")} value={modelId} onChange={setModelId} options={(models.data ?? []).map((m) => ({ value: m.id, label: m.name }))} />
            <SelectField
              label={t("compliance.version")}
              value={form.modelVersionId}
              onChange={(v) => set({ modelVersionId: v })}
              options={[{ value: "", label: t("compliance.choose") }, ...(versions.data ?? []).map((v) => ({ value: v.id, label: `v${v.number} · ${label("versionState", v.state)}` }))]}
              error={text("model_version_id")}
            />
            <NumberField label={t("compliance.speedRpm")} unit="rpm" value={form.speedRpm} onChange={(v) => set({ speedRpm: v })} error={text("speed_rpm")} hint={t("compliance.speedHint")} />
          </div>
        </fieldset>
      )}
      <Checkbox label={t("compliance.convert")} checked={form.convert} onChange={(v) => set({ convert: v })} />
      <p className="hint">{t("compliance.convertHint")}</p>
      {text("_") && (
        <p className="field-error" role="alert">
          {text("_")}
        </p>
      )}
      <ProblemMessage error={startError} compact />
      {!canRun && <p className="notice">{t("compliance.readOnly")}</p>}
      <div className="actions">
        <button type="submit" className="button-primary" disabled={!canRun || running} data-testid="start-compliance">
          {t("compliance.start")}
        </button>
      </div>
      <JobProgressView state={job.state} onCancel={() => void job.cancel()} doneText={t("compliance.opening")} />
      {resultId && (
        <p>
          <Link to={routePath({ name: "compliance", projectId, complianceId: resultId })} data-testid="open-compliance">
            {t("compliance.openResult")}
          </Link>
        </p>
      )}
    </form>
  );
}
