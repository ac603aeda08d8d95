/**
 * "Build a model" from analysis results (``/projects/:p/equipment/:e/build-model?analysis=&model=``): the
 * source (a line table → a line spectrum, spectra → a continuous spectrum, statistics, a waterfall → a
 * speed-dependent harmonic model per order, or a spectrum per measured speed), the analyses, the model (an existing one of this equipment, or a new
 * one: name and requirement item), the channels and their axis names, the source's options and how
 * several analyses are combined (table 6.3.5-1). It creates the model if needed (``POST
 * …/equipment/{e}/models``), then the draft version (``POST …/models/{m}/build-version``), and opens it.
 */
import { maxLengthOf } from "../../api/limits";
import { useEffect, useMemo, useState } from "react";
import { api, apiList } from "../../api/http";
import { fieldErrors } from "../../api/problem";
import type { AnalysisRead } from "../../api/types";
import { parseNumber } from "../../format/units";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { buildRequest, BUILD_SOURCES, REQUIREMENT_ITEMS, VARIATION_METHODS, type BuildForm, type BuildSource } from "./build";
import { canWriteModel } from "./permissions";
import type { ModelRead } from "./types";
import { navigate, routePath, useSearchParams } from "../../router";
import { useSession } from "../../session";
import { ProjectBreadcrumbs, Loading, NumberField, ProblemMessage, SelectField, TextAreaField, TextField, problemOf, useLoad } from "../../ui/common";
import { Card, itemLabel } from "./parts";

export function BuildModelPage({ projectId, equipmentId }: { projectId: string; equipmentId: string }) {
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const search = useSearchParams();
  const fromAnalysis = search.get("analysis");
  const fromModel = search.get("model");
  const base = useLoad(
    async (signal) => {
      const [project, equipment, models, first] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: equipmentId }, signal }),
        apiList("/api/v1/projects/{project_id}/models", { path: { project_id: projectId }, query: { equipment_id: equipmentId }, signal }),
        fromAnalysis
          ? api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", { path: { project_id: projectId, analysis_id: fromAnalysis }, signal })
          : Promise.resolve(null),
      ]);
      return { project, equipment, models, first };
    },
    [equipmentId, fromAnalysis],
  );
  const initialSource: BuildSource = (BUILD_SOURCES as readonly string[]).includes(base.data?.first?.kind ?? "") ? (base.data!.first!.kind as BuildSource) : "lines";
  const [form, setForm] = useState<BuildForm | null>(null);
  useEffect(() => {
    if (!base.data || form) return;
    const existing = base.data.models.find((m) => m.id === fromModel) ?? null;
    setForm({
      source: initialSource,
      analysisIds: base.data.first ? [base.data.first.id] : [],
      modelId: existing ? existing.id : "",
      name: "",
      item: "disturbance_vibration",
      description: "",
      channels: null,
      axisNames: {},
      fMin: "",
      fMax: "",
      toleranceHz: "0.5",
      quantity: "psd",
      variation: "worst-case",
      kSigma: "3",
      factor: "",
      percent: "",
      notes: "",
    });
  }, [base.data, form, fromModel, initialSource]);

  const source = form?.source ?? initialSource;
  const analyses = useLoad(
    async (signal) => {
      const list = await apiList("/api/v1/projects/{project_id}/analyses", { path: { project_id: projectId }, query: { equipment_id: equipmentId, kind: source, limit: 30 }, signal });
      return Promise.all(list.map((a) => api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", { path: { project_id: projectId, analysis_id: a.id }, signal })));
    },
    [equipmentId, source],
  );
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const [createdModel, setCreatedModel] = useState<ModelRead | null>(null);
  const [waterfallMode, setWaterfallMode] = useState<"per_order" | "per_speed">("per_order");

  const selected = useMemo(() => (analyses.data ?? []).filter((a) => form?.analysisIds.includes(a.id)), [analyses.data, form?.analysisIds]);
  const channelNames = useMemo(() => channelsOf(selected[0] ?? null), [selected]);

  if (base.error) return <ProblemMessage error={base.error} />;
  if (!base.data || !form) return <Loading />;
  const { project, equipment, models } = base.data;
  const canBuild = canWriteModel(me, projectId, equipment.organisation_id);
  const set = (change: Partial<BuildForm>) => setForm({ ...form, ...change });
  const errors = fieldErrors(problemOf(error));
  const perSpeed = source === "waterfall" && waterfallMode === "per_speed";
  const single = source === "statistics" || (source === "waterfall" && !perSpeed);
  const chosenChannels = form.channels ?? channelNames;

  const submit = async () => {
    setBusy(true);
    setError(null);
    try {
      let modelId = form.modelId || createdModel?.id || "";
      if (!modelId) {
        const m = (await api("post", "/api/v1/projects/{project_id}/equipment/{equipment_id}/models", {
          path: { project_id: projectId, equipment_id: equipmentId },
          body: { name: form.name.trim(), item: form.item as ModelRead["item"], description: form.description },
        }));
        setCreatedModel(m);
        setForm({ ...form, modelId: m.id });
        modelId = m.id;
      }
      // a spectrum per speed takes the spectrum options (quantity, band, variation) with mode per_speed
      const body = perSpeed
        ? { ...buildRequest({ ...form, source: "spectrum", channels: form.channels }, channelNames), source: "waterfall", mode: "per_speed", quantity: form.quantity }
        : buildRequest({ ...form, channels: form.channels }, channelNames);
      const v = (await api("post", "/api/v1/projects/{project_id}/models/{model_id}/build-version", {
        path: { project_id: projectId, model_id: modelId },
        body: body as never,
      }));
      navigate(routePath({ name: "modelVersion", projectId, modelId, versionId: v.id }));
    } catch (e) {
      setError(e);
    } finally {
      setBusy(false);
    }
  };

  const modelOptions = [
    ...(createdModel && !models.some((m) => m.id === createdModel.id) ? [createdModel] : []),
    ...models,
  ].map((m) => ({ value: m.id, label: `${m.name} (${itemLabel(t, m.item)}, ${t("buildModel.versionsN", { n: m.n_versions })})` }));

  return (
    <section aria-labelledby="build-title" data-testid="build-model">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId }) },
          { label: t("buildModel.title") },
        ]}
      />
      <h1 id="build-title">{t("buildModel.heading", { equipment: equipment.name })}</h1>
      <p className="lead">{t("buildModel.lead")}</p>
      {!canBuild && <p className="notice">{t("buildModel.readOnly")}</p>}
      <form
        className="form build-form"
        data-testid="build-form"
        onSubmit={(e) => {
          e.preventDefault();
          void submit();
        }}
      >
        <fieldset>
          <legend>{t("buildModel.source")}</legend>
          <div className="kind-picker" role="radiogroup" aria-label={t("buildModel.source")}>
            {BUILD_SOURCES.map((s) => (
              <label key={s} className="check">
                <input type="radio" name="source" value={s} checked={source === s} onChange={() => set({ source: s, analysisIds: [], channels: null, axisNames: {} })} />
                {t(`buildModel.source.${s}` as MessageKey)}
              </label>
            ))}
            <p className="hint">{t(`buildModel.source.${source}.hint` as MessageKey)}</p>
          </div>
          {source === "waterfall" && (
            <div className="grid grid-3" data-testid="build-waterfall-mode">
              <SelectField
                className="field-wide"
                label={t("buildModel.waterfallMode")}
                value={waterfallMode}
                onChange={(v) => {
                  const mode = v as "per_order" | "per_speed";
                  setWaterfallMode(mode);
                  set({ quantity: mode === "per_speed" ? "narrowband_rms" : form.quantity, analysisIds: mode === "per_order" ? form.analysisIds.slice(0, 1) : form.analysisIds });
                }}
                error={errors.mode}
                hint={perSpeed ? t("buildModel.waterfallMode.per_speed.hint") : undefined}
                options={(["per_order", "per_speed"] as const).map((m) => ({ value: m, label: t(`buildModel.waterfallMode.${m}` as MessageKey) }))}
              />
            </div>
          )}
        </fieldset>

        <fieldset>
          <legend>{t("buildModel.analyses")}</legend>
          {analyses.loading && !analyses.data && <Loading />}
          <ProblemMessage error={analyses.error} compact />
          {analyses.data && analyses.data.length === 0 && <p className="muted">{t("buildModel.noAnalyses", { kind: label("analysisKind", source) })}</p>}
          <ul className="plain-list analysis-picks" data-testid="build-analyses">
            {(analyses.data ?? []).map((a) => {
              const checked = form.analysisIds.includes(a.id);
              return (
                <li key={a.id}>
                  <label className="check">
                    <input
                      type={single ? "radio" : "checkbox"}
                      name="analysis"
                      checked={checked}
                      onChange={(e) =>
                        set({
                          analysisIds: single ? [a.id] : e.target.checked ? [...form.analysisIds, a.id] : form.analysisIds.filter((x) => x !== a.id),
                          channels: null,
                        })
                      }
                    />
                    {analysisLabel(a, label)} · {formatDateTime(a.created_at, locale)}
                  </label>
                  {errors[`analysis_ids.${form.analysisIds.indexOf(a.id)}`] && checked && <p className="field-error">{errors[`analysis_ids.${form.analysisIds.indexOf(a.id)}`]}</p>}
                </li>
              );
            })}
          </ul>
          {errors.analysis_ids && <p className="field-error">{errors.analysis_ids}</p>}
        </fieldset>

        <fieldset>
          <legend>{t("buildModel.model")}</legend>
          <div className="grid grid-3">
            <SelectField
              className="field-wide"
              label={t("buildModel.modelChoice")}
              value={form.modelId}
              onChange={(v) => set({ modelId: v })}
              options={[{ value: "", label: t("buildModel.newModel") }, ...modelOptions]}
            />
            {!form.modelId && (
              <>
                <TextField label={t("models.name")} value={form.name} maxLength={maxLengthOf("ModelCreate", "name")} onChange={(v) => set({ name: v })} error={errors.name} required />
                <SelectField label={t("models.item")} value={form.item} onChange={(v) => set({ item: v })} error={errors.item} options={REQUIREMENT_ITEMS.map((i) => ({ value: i, label: itemLabel(t, i) }))} />
              </>
            )}
          </div>
          {!form.modelId && <TextAreaField label={t("buildModel.description")} value={form.description} maxLength={maxLengthOf("ModelCreate", "description")} onChange={(v) => set({ description: v })} rows={2} />}
        </fieldset>

        {channelNames.length > 0 && (
          <fieldset data-testid="build-channels">
            <legend>{t("buildModel.channels")}</legend>
            <p className="hint">{t("buildModel.channelsHint")}</p>
            <div className="table-wrap">
              <table className="channel-axes">
                <thead>
                  <tr>
                    <th scope="col">{t("buildModel.use")}</th>
                    <th scope="col">{t("analysis.channel")}</th>
                    <th scope="col">{t("buildModel.axisName")}</th>
                  </tr>
                </thead>
                <tbody>
                  {channelNames.map((c) => (
                    <tr key={c}>
                      <td>
                        <input
                          type="checkbox"
                          aria-label={t("buildModel.useChannel", { channel: c })}
                          checked={chosenChannels.includes(c)}
                          onChange={(e) => {
                            const next = e.target.checked ? channelNames.filter((x) => x === c || chosenChannels.includes(x)) : chosenChannels.filter((x) => x !== c);
                            set({ channels: next.length === channelNames.length ? null : next });
                          }}
                        />
                      </td>
                      <th scope="row">{c}</th>
                      <td>
                        <input
                          type="text"
                          aria-label={t("buildModel.axisOf", { channel: c })}
                          value={form.axisNames[c] ?? c}
                          maxLength={32}
                          onChange={(e) => set({ axisNames: { ...form.axisNames, [c]: e.target.value } })}
                        />
                      </td>
                    </tr>
                  ))}
                </tbody>
              </table>
            </div>
            {(errors.channels || errors.axis_names) && <p className="field-error">{[errors.channels, errors.axis_names].filter(Boolean).join("; ")}</p>}
          </fieldset>
        )}

        {(source === "lines" || source === "spectrum" || perSpeed) && (
          <fieldset>
            <legend>{t("buildModel.options")}</legend>
            <div className="grid grid-4">
              {(source === "spectrum" || perSpeed) && (
                <SelectField
                  label={t("plot.quantity")}
                  value={form.quantity}
                  onChange={(v) => set({ quantity: v as BuildForm["quantity"] })}
                  options={(["psd", "narrowband_rms"] as const).map((q) => ({ value: q, label: t(`modelQuantity.${q}` as MessageKey) }))}
                />
              )}
              <NumberField label={t("buildModel.fMin")} unit="Hz" value={form.fMin} onChange={(v) => set({ fMin: v })} error={errors.f_min_hz ?? (parseNumber(form.fMin) === undefined ? t("form.notNumber") : undefined)} />
              <NumberField label={t("buildModel.fMax")} unit="Hz" value={form.fMax} onChange={(v) => set({ fMax: v })} error={errors.f_max_hz ?? (parseNumber(form.fMax) === undefined ? t("form.notNumber") : undefined)} />
              {source === "lines" && (
                <NumberField label={t("buildModel.tolerance")} unit="Hz" value={form.toleranceHz} onChange={(v) => set({ toleranceHz: v })} error={errors.tolerance_hz} hint={t("buildModel.toleranceHint")} />
              )}
            </div>
            {form.analysisIds.length > 1 && (
              <div className="grid grid-4" data-testid="build-variation">
                <SelectField
                  label={t("buildModel.variation")}
                  value={form.variation}
                  onChange={(v) => set({ variation: v as BuildForm["variation"] })}
                  error={errors.variation}
                  hint={t("buildModel.variationHint")}
                  options={VARIATION_METHODS.map((m) => ({ value: m, label: t(`variation.${m}` as MessageKey) }))}
                />
                {form.variation === "mean+k-sigma" && <NumberField label="k" value={form.kSigma} onChange={(v) => set({ kSigma: v })} error={errors["variation.k_sigma"]} />}
                {form.variation === "margin" && (
                  <>
                    <NumberField label={t("buildModel.factor")} value={form.factor} onChange={(v) => set({ factor: v })} error={errors["variation.factor"]} />
                    <NumberField label={t("buildModel.percent")} unit="%" value={form.percent} onChange={(v) => set({ percent: v })} error={errors["variation.percent"]} />
                  </>
                )}
              </div>
            )}
          </fieldset>
        )}
        <TextAreaField label={t("version.notes")} value={form.notes} onChange={(v) => set({ notes: v })} rows={2} />
        <ProblemMessage error={error} />
        <div className="actions">
          <button type="submit" className="button-primary" disabled={!canBuild || busy || form.analysisIds.length === 0 || (!form.modelId && !form.name.trim())} data-testid="build-submit">
            {form.modelId ? t("buildModel.buildVersion") : t("buildModel.createAndBuild")}
          </button>
          <span className="muted" role="status">
            {busy ? t("buildModel.building") : ""}
          </span>
        </div>
      </form>
      {selected.length > 0 && (
        <Card id="build-selected-title" title={t("buildModel.selected")}>
          <ul className="plain-list">
            {selected.map((a) => (
              <li key={a.id}>
                {analysisLabel(a, label)} · {channelsOf(a).join(", ")}
              </li>
            ))}
          </ul>
        </Card>
      )}
    </section>
  );
}

function channelsOf(a: AnalysisRead | null): string[] {
  const s = a?.summary as { channels?: { name: string }[] } | undefined;
  return (s?.channels ?? []).map((c) => c.name);
}

function analysisLabel(a: AnalysisRead, label: (prefix: string, v: string) => string): string {
  const s = a.summary as { run?: string; runs?: unknown[] };
  const run = s.run ?? (Array.isArray(s.runs) ? `${s.runs.length} runs` : "");
  return `${label("analysisKind", a.kind)}${run ? ` — ${run}` : ""}`;
}
