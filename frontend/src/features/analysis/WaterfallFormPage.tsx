import { useMemo, useState } from "react";
import { api, apiList } from "../../api/http";
import type { CampaignRead, EquipmentRead, ProjectRead, RecordingRead, RunRead } from "../../api/types";
import { loadDefaults, type ProcessingDefaults } from "./defaults";
import {
  formFromParams,
  initialForm,
  numberText,
  rpmToRadS,
  type AnalysisForm,
  type FormContext,
} from "./params";
import { formatNumber, formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { canRunAnalysis } from "../../permissions";
import { Link, routePath, useSearchParams } from "../../router";
import { useSession } from "../../session";
import { ProjectBreadcrumbs, Loading, NumberField, ProblemMessage, useLoad } from "../../ui/common";
import { defaultChannels } from "./AnalysePage";
import { StartActions, useAnalysisStart } from "./AnalysisStart";
import { DesignCalculator } from "./DesignCalculator";
import { ChannelsFieldset, Checkbox, PreprocessingFieldset, ResolvedPanel, SpectralFieldset, type SetForm } from "./FormFields";

export interface RunWithRecording {
  run: RunRead;
  recording: RecordingRead | null;
}

/** Runs a waterfall can stack: operating runs with a speed in their condition and a recording. */
export function stackableRuns(runs: RunWithRecording[]): RunWithRecording[] {
  return runs.filter((r) => r.run.role !== "background" && r.run.condition?.speed_rpm != null && r.recording !== null);
}

/**
 * The runs selected at first: the constant-speed ones, of the sampling rate most of them share (runs
 * sampled differently cannot be stacked on one frequency grid).
 */
export function preselectRuns(runs: RunWithRecording[]): string[] {
  const candidates = stackableRuns(runs).filter((r) => (r.run.condition?.mode ?? "operating") === "constant_speed");
  const counts = new Map<number, number>();
  for (const r of candidates) counts.set(r.recording!.fs_hz, (counts.get(r.recording!.fs_hz) ?? 0) + 1);
  let fs: number | null = null;
  for (const [f, n] of counts) if (fs === null || n > counts.get(fs)!) fs = f;
  return candidates.filter((r) => r.recording!.fs_hz === fs).map((r) => r.run.id);
}

/** "Waterfall": spectra of a campaign's constant-speed runs stacked against speed, with order lines. */
export function WaterfallFormPage({ projectId, campaignId }: { projectId: string; campaignId: string }) {
  const search = useSearchParams();
  const fromId = search.get("from");
  const loaded = useLoad(
    async (signal) => {
      const campaign = await api("get", "/api/v1/projects/{project_id}/campaigns/{campaign_id}", {
        path: { project_id: projectId, campaign_id: campaignId },
        signal,
      });
      const [equipment, project, runs, from] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: campaign.equipment_id }, signal }),
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/campaigns/{campaign_id}/runs", { path: { project_id: projectId, campaign_id: campaignId }, signal }),
        fromId
          ? api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", { path: { project_id: projectId, analysis_id: fromId }, signal })
          : Promise.resolve(null),
      ]);
      const withRecordings: RunWithRecording[] = await Promise.all(
        runs
          .filter((r) => r.role !== "background")
          .map(async (run) => {
            const recs = await apiList("/api/v1/projects/{project_id}/runs/{run_id}/recordings", { path: { project_id: projectId, run_id: run.id }, signal });
            // The server stacks each run's latest recording (the list is oldest first).
            return { run, recording: recs[recs.length - 1] ?? null };
          }),
      );
      const defaults = await loadDefaults(projectId, equipment.kind, campaign.method, signal);
      return { campaign, equipment, project, runs: withRecordings, from, defaults };
    },
    [campaignId, fromId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  return <WaterfallForm key={`${campaignId}-${fromId ?? ""}`} projectId={projectId} {...loaded.data} />;
}

function WaterfallForm({
  projectId,
  campaign,
  equipment,
  project,
  runs,
  from,
  defaults,
}: {
  projectId: string;
  campaign: CampaignRead;
  equipment: EquipmentRead;
  project: ProjectRead;
  runs: RunWithRecording[];
  from: { params: Record<string, unknown> } | null;
  defaults: ProcessingDefaults;
}) {
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const stackable = useMemo(() => stackableRuns(runs).sort((a, b) => Math.abs(a.run.condition!.speed_rpm!) - Math.abs(b.run.condition!.speed_rpm!)), [runs]);
  const firstRecording = stackable[0]?.recording ?? null;
  const ctx: FormContext = useMemo(
    () => ({ defaults, defaultChannels: firstRecording ? defaultChannels(firstRecording) : [], runSpeedRpm: null, linkedBackgroundIds: [] }),
    [defaults, firstRecording],
  );
  const [form, setFormState] = useState<AnalysisForm>(() => {
    if (from) return formFromParams("waterfall", from.params, ctx);
    return { ...initialForm("waterfall", ctx), runIds: preselectRuns(runs) };
  });
  const start = useAnalysisStart(projectId, ctx);
  const { formRef, text } = start;
  const set: SetForm = (patch) => setFormState((f) => ({ ...f, ...patch }));
  const canRun = canRunAnalysis(me, projectId, equipment.organisation_id);
  const selected = stackable.filter((r) => form.runIds.includes(r.run.id));
  const shortest = selected.length ? Math.min(...selected.map((r) => r.recording!.n_samples)) : null;
  const fs = selected[0]?.recording?.fs_hz ?? firstRecording?.fs_hz ?? null;
  const channelSource = selected[0]?.recording ?? firstRecording;

  const toggleRun = (id: string, on: boolean) =>
    set({ runIds: on ? stackable.map((r) => r.run.id).filter((x) => x === id || form.runIds.includes(x)) : form.runIds.filter((x) => x !== id) });

  const runError = (id: string) => text(`run_ids.${form.runIds.indexOf(id)}`);
  const resolution = form.segmentBy === "resolution_hz" && form.segment ? form.segment : numberText(defaults.resolution_hz ?? 1);
  return (
    <section aria-labelledby="waterfall-title">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: campaign.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: t("analysisKind.waterfall") },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="waterfall-title">{t("waterfall.title", { campaign: campaign.name })}</h1>
          <p className="muted">
            {equipment.name} · {label("method", campaign.method)}
          </p>
        </div>
      </div>
      {!canRun && <p className="notice">{t("analysis.readOnly")}</p>}
      <div className="analysis-layout">
        <form ref={formRef} className="form card analysis-form" onSubmit={(e) => void start.submit(e, form)} noValidate aria-labelledby="waterfall-title" data-testid="waterfall-form">
          <fieldset data-testid="waterfall-runs" className={text("run_ids") ? "field-invalid" : undefined}>
            <legend>{t("waterfall.runs")}</legend>
            <p className="hint">{t("waterfall.runsHint")}</p>
            {stackable.length === 0 ? (
              <p className="muted">{t("waterfall.noRuns")}</p>
            ) : (
              <div className="table-wrap">
                <table className="runs-pick">
                  <caption className="sr-only">{t("waterfall.runs")}</caption>
                  <thead>
                    <tr>
                      <th scope="col">{t("waterfall.use")}</th>
                      <th scope="col">{t("run.name")}</th>
                      <th scope="col" className="num">
                        {t("run.speed")} [rpm]
                      </th>
                      <th scope="col" className="num">
                        Ω [rad/s]
                      </th>
                      <th scope="col">{t("run.mode")}</th>
                      <th scope="col" className="num">
                        {t("run.fs")} [Hz]
                      </th>
                      <th scope="col" className="num">
                        {t("run.duration")} [s]
                      </th>
                    </tr>
                  </thead>
                  <tbody>
                    {stackable.map(({ run, recording }) => {
                      const err = form.runIds.includes(run.id) ? runError(run.id) : undefined;
                      const rpm = run.condition!.speed_rpm!;
                      return (
                        <tr key={run.id} className={err ? "row-invalid" : undefined}>
                          <td>
                            <input
                              type="checkbox"
                              aria-label={t("waterfall.useRun", { run: run.name })}
                              checked={form.runIds.includes(run.id)}
                              onChange={(e) => toggleRun(run.id, e.target.checked)}
                              aria-invalid={err ? true : undefined}
                            />
                          </td>
                          <th scope="row">
                            <Link to={routePath({ name: "run", projectId, runId: run.id })}>{run.name}</Link>
                            {err && (
                              <p className="field-error" role="alert">
                                {err}
                              </p>
                            )}
                          </th>
                          <td className="num">{formatNumber(rpm, locale)}</td>
                          <td className="num">{formatNumber(rpmToRadS(rpm), locale, { digits: 5 })}</td>
                          <td>{label("mode", run.condition?.mode ?? "operating")}</td>
                          <td className="num">{formatNumber(recording!.fs_hz, locale)}</td>
                          <td className="num">{formatNumber(recording!.duration_s, locale)}</td>
                        </tr>
                      );
                    })}
                  </tbody>
                </table>
              </div>
            )}
            {text("run_ids", "_") && (
              <p className="field-error" role="alert">
                {text("run_ids", "_")}
              </p>
            )}
          </fieldset>
          {channelSource && (
            <ChannelsFieldset
              channels={channelSource.channels}
              value={form.channels}
              onChange={(v) => set({ channels: v })}
              error={text("channels", ...form.channels.map((_, i) => `channels.${i}`))}
            />
          )}
          <SpectralFieldset form={form} set={set} defaults={defaults} text={text} />
          <PreprocessingFieldset form={form} set={set} defaults={defaults} text={text} statistics={false} />
          <fieldset data-testid="order-fields">
            <legend>{t("waterfall.orders")}</legend>
            <div className="grid grid-3">
              <NumberField label={t("waterfall.harmonics")} value={form.orderHarmonics} onChange={(v) => set({ orderHarmonics: v })} error={text("n_harmonics")} />
              <NumberField
                label={t("waterfall.extraOrders")}
                value={form.extraOrders}
                onChange={(v) => set({ extraOrders: v })}
                error={text("extra_orders")}
                hint={t("waterfall.extraOrdersHint")}
              />
              <Checkbox label={t("waterfall.bearingOrders")} checked={form.bearingOrders} onChange={(v) => set({ bearingOrders: v })} hint={t("waterfall.bearingHint")} />
            </div>
          </fieldset>
          <StartActions projectId={projectId} start={start} canRun={canRun} startLabel={t("analysis.start", { kind: t("analysisKind.waterfall") })} />
        </form>
        <aside className="analysis-aside" aria-label={t("analysis.aside")}>
          <ResolvedPanel form={form} ctx={ctx} fsHz={fs} nSamples={shortest} />
          {fs && (
            <DesignCalculator
              projectId={projectId}
              initial={{ fHighHz: numberText(campaign.setup?.lowpass_hz ?? fs / 2.5), accuracyPct: "10", bandwidthHz: resolution, fsHz: numberText(fs), margin: "" }}
              record={{ fsHz: numberText(fs), recordS: numberText(shortest ? shortest / fs : 0), bandwidthHz: resolution }}
              onUseBandwidth={(be) => set({ segmentBy: "resolution_hz", segment: numberText(be) })}
            />
          )}
          <p className="hint">{formatQuantity(selected.length, "", locale)} / {formatQuantity(stackable.length, "", locale)} {t("waterfall.runsSelected")}</p>
        </aside>
      </div>
    </section>
  );
}
