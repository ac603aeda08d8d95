import { useMemo, useState, type ReactNode } from "react";
import { api, apiList } from "../../api/http";
import type { RecordingRead, RunRead } from "../../api/types";
import type { components } from "../../client/schema";
import { loadDefaults, type ProcessingDefaults } from "./defaults";
import {
  jigCorrectionModes,
  RECORDING_KINDS,
  formFromParams,
  initialForm,
  numberText,
  switchKind,
  type AnalysisForm,
  type FormContext,
  type JigCorrectionMode,
  type RecordingKind,
} from "./params";
import { formatQuantity, formatRange } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { canRunAnalysis } from "../../permissions";
import { Link, navigate, routePath, useSearchParams, withQuery } from "../../router";
import { useSession } from "../../session";
import { ProjectBreadcrumbs, Loading, NumberField, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { DesignCalculator } from "./DesignCalculator";
import { ChannelsFieldset, Checkbox, PreprocessingFieldset, ResolvedPanel, SpectralFieldset, type SetForm } from "./FormFields";
import { StartActions, useAnalysisStart } from "./AnalysisStart";

const AUXILIARY = new Set(["speed", "tach_pulse", "angle"]);

type JigCorrectionRead = components["schemas"]["JigCorrectionRead"];

/** The channels the server analyses when none are named (``RecordingInfo.default_channels``). */
export function defaultChannels(rec: RecordingRead): string[] {
  const chosen = rec.channels.filter((c) => !AUXILIARY.has(c.quantity)).map((c) => c.name);
  return chosen.length ? chosen : rec.channels.map((c) => c.name);
}

/** "Analyse": the parameter form of a recording's analyses, with the defaults of the device. */
export function AnalysePage({ projectId, runId }: { projectId: string; runId: string }) {
  const { t } = useI18n();
  const search = useSearchParams();
  const fromId = search.get("from");
  const loaded = useLoad(
    async (signal) => {
      const run = await api("get", "/api/v1/projects/{project_id}/runs/{run_id}", { path: { project_id: projectId, run_id: runId }, signal });
      const campaign = await api("get", "/api/v1/projects/{project_id}/campaigns/{campaign_id}", {
        path: { project_id: projectId, campaign_id: run.campaign_id },
        signal,
      });
      const [equipment, project, siblings, recordings, jigCorrections, from] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: campaign.equipment_id }, signal }),
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/campaigns/{campaign_id}/runs", { path: { project_id: projectId, campaign_id: campaign.id }, signal }),
        apiList("/api/v1/projects/{project_id}/runs/{run_id}/recordings", { path: { project_id: projectId, run_id: runId }, signal }),
        // The campaign's stored jig corrections Q(ω) (spectrum: jig_correction_id).
        apiList("/api/v1/projects/{project_id}/campaigns/{campaign_id}/jig-corrections", {
          path: { project_id: projectId, campaign_id: campaign.id },
          signal,
        }),
        fromId
          ? api("get", "/api/v1/projects/{project_id}/analyses/{analysis_id}", { path: { project_id: projectId, analysis_id: fromId }, signal })
          : Promise.resolve(null),
      ]);
      // The run's own backgrounds may be in another campaign of the equipment.
      const linked = [run.background_before_id, run.background_after_id].filter((id): id is string => Boolean(id));
      const extra = await Promise.all(
        linked
          .filter((id) => !siblings.some((r) => r.id === id))
          .map((id) => api("get", "/api/v1/projects/{project_id}/runs/{run_id}", { path: { project_id: projectId, run_id: id }, signal })),
      );
      const backgrounds = [...siblings.filter((r) => r.role === "background" && r.id !== run.id), ...extra];
      const defaults = await loadDefaults(projectId, equipment.kind, campaign.method, signal);
      return { run, campaign, equipment, project, recordings, backgrounds, linked, jigCorrections, from, defaults };
    },
    [runId, fromId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const d = loaded.data;
  if (d.recordings.length === 0) {
    return (
      <section>
        <h1>{t("analysis.title", { run: d.run.name })}</h1>
        <p>{t("analysis.noRecording")}</p>
        <Link to={routePath({ name: "run", projectId, runId })}>{d.run.name}</Link>
      </section>
    );
  }
  return <AnalyseForm key={`${runId}-${fromId ?? ""}`} projectId={projectId} {...d} />;
}

function AnalyseForm({
  projectId,
  run,
  campaign,
  equipment,
  project,
  recordings,
  backgrounds,
  linked,
  jigCorrections,
  from,
  defaults,
}: {
  projectId: string;
  run: RunRead;
  campaign: { id: string; name: string; method: string };
  equipment: { id: string; name: string; kind: string; organisation_id: string };
  project: { name: string };
  recordings: RecordingRead[];
  backgrounds: RunRead[];
  linked: string[];
  jigCorrections: JigCorrectionRead[];
  from: { kind: string; params: Record<string, unknown> } | null;
  defaults: ProcessingDefaults;
}) {
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const search = useSearchParams();
  const firstRecording = recordings.find((r) => r.id === (from?.params.recording_id ?? search.get("recording"))) ?? recordings[0];
  const [recordingId, setRecordingId] = useState(firstRecording.id);
  const recording = recordings.find((r) => r.id === recordingId) ?? firstRecording;
  const ctx: FormContext = useMemo(
    () => ({
      defaults,
      defaultChannels: defaultChannels(recording),
      runSpeedRpm: run.condition?.speed_rpm ?? null,
      linkedBackgroundIds: linked.filter((id) => backgrounds.some((b) => b.id === id)),
    }),
    [defaults, recording, run, linked, backgrounds],
  );
  const kindParam = (from?.kind ?? search.get("kind")) as RecordingKind | null;
  const startKind: RecordingKind = kindParam && RECORDING_KINDS.includes(kindParam) ? kindParam : "spectrum";
  const [form, setFormState] = useState<AnalysisForm>(() =>
    from ? formFromParams(startKind, from.params, ctx) : initialForm(startKind, ctx, firstRecording.id),
  );
  const start = useAnalysisStart(projectId, ctx);
  const { formRef, text, running } = start;
  const set: SetForm = (patch) => setFormState((f) => ({ ...f, ...patch }));
  const canRun = canRunAnalysis(me, projectId, equipment.organisation_id);

  const chooseKind = (k: RecordingKind) => {
    setFormState((f) => switchKind(f, k, ctx));
    navigate(withQuery(routePath({ name: "analyse", projectId, runId: run.id }), { kind: k, recording: recordingId }), { replace: true });
  };
  const chooseRecording = (id: string) => {
    setRecordingId(id);
    const rec = recordings.find((r) => r.id === id)!;
    set({ recordingId: id, channels: defaultChannels(rec) });
  };

  const reset = () => {
    setFormState(initialForm(form.kind, ctx, recordingId));
    start.reset();
  };

  const duration = recording.duration_s;
  const lowpass = run.acquisition?.lowpass_hz ?? campaign_lowpass(campaign) ?? recording.fs_hz / 2.5;
  const designInitial = {
    fHighHz: numberText(lowpass),
    accuracyPct: "10",
    bandwidthHz: numberText(form.segmentBy === "resolution_hz" ? Number(form.segment) || 1 : 1),
    fsHz: numberText(recording.fs_hz),
    margin: "",
  };
  const record = {
    fsHz: numberText(recording.fs_hz),
    recordS: numberText(duration),
    bandwidthHz: form.segmentBy === "resolution_hz" && form.segment ? form.segment : numberText(defaults.resolution_hz ?? 1),
  };
  const kindLabel = (k: string) => t(`analysisKind.${k}` as MessageKey);

  return (
    <section aria-labelledby="analyse-title">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: run.name, to: routePath({ name: "run", projectId, runId: run.id }) },
          { label: t("analysis.analyse") },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="analyse-title">{t("analysis.title", { run: run.name })}</h1>
          <p className="muted">
            {equipment.name} · {label("method", campaign.method)} · {formatQuantity(run.condition?.speed_rpm, "rpm", locale)}
          </p>
        </div>
      </div>
      {!canRun && <p className="notice">{t("analysis.readOnly")}</p>}
      <div className="analysis-layout">
        <form ref={formRef} className="form card analysis-form" onSubmit={(e) => void start.submit(e, form)} noValidate aria-labelledby="analyse-title" data-testid="analysis-form">
          <fieldset className="kind-picker">
            <legend>{t("analysis.kind")}</legend>
            {RECORDING_KINDS.map((k) => (
              <label key={k} className="check">
                <input type="radio" name="kind" value={k} checked={form.kind === k} onChange={() => chooseKind(k)} />
                {kindLabel(k)}
              </label>
            ))}
            <p className="hint">{t(`analysisKind.${form.kind}.hint` as MessageKey)}</p>
          </fieldset>
          <div className="grid grid-2">
            <SelectField
              label={t("analysis.recording")}
              value={recordingId}
              onChange={chooseRecording}
              options={recordings.map((r) => ({
                value: r.id,
                label: `${r.original_filename} (${formatQuantity(r.fs_hz, "Hz", locale)}, ${formatQuantity(r.duration_s, "s", locale)})`,
              }))}
              error={text("recording_id")}
            />
          </div>
          <ChannelsFieldset
            channels={recording.channels}
            value={form.channels}
            onChange={(v) => set({ channels: v })}
            error={text("channels", ...form.channels.map((_, i) => `channels.${i}`))}
          />
          {(form.kind === "spectrum" || form.kind === "lines") && (
            <BackgroundFields form={form} set={set} backgrounds={backgrounds} linked={ctx.linkedBackgroundIds} text={text} lines={form.kind === "lines"} />
          )}
          {form.kind !== "statistics" && <SpectralFieldset form={form} set={set} defaults={defaults} text={text} />}
          <PreprocessingFieldset form={form} set={set} defaults={defaults} text={text} statistics={form.kind === "statistics"} />
          {form.kind === "spectrum" && <SpectrumFields form={form} set={set} text={text} />}
          {form.kind === "spectrum" && <JigCorrectionFields form={form} set={set} text={text} jigCorrections={jigCorrections} modes={jigCorrectionModes(defaults)} />}
          {form.kind === "lines" && <LinesFields form={form} set={set} text={text} runSpeed={ctx.runSpeedRpm} />}
          {form.kind === "statistics" && <StatisticsFields form={form} set={set} text={text} />}
          {text("_") && (
            <p className="field-error" role="alert">
              {text("_")}
            </p>
          )}
          <StartActions projectId={projectId} start={start} canRun={canRun} startLabel={t("analysis.start", { kind: kindLabel(form.kind) })}>
            <button type="button" onClick={reset} disabled={running}>
              {t("analysis.resetDefaults")}
            </button>
          </StartActions>
        </form>
        <aside className="analysis-aside" aria-label={t("analysis.aside")}>
          <ResolvedPanel form={form} ctx={ctx} fsHz={recording.fs_hz} nSamples={recording.n_samples} />
          <DesignCalculator
            projectId={projectId}
            initial={designInitial}
            record={record}
            onUseBandwidth={
              form.kind === "statistics" ? undefined : (be) => set({ segmentBy: "resolution_hz", segment: numberText(be) })
            }
          />
        </aside>
      </div>
    </section>
  );
}

function campaign_lowpass(c: unknown): number | null {
  const setup = (c as { setup?: { lowpass_hz?: number | null } | null }).setup;
  return setup?.lowpass_hz ?? null;
}

type Text = (...f: string[]) => string | undefined;

function BackgroundFields({
  form,
  set,
  backgrounds,
  linked,
  text,
  lines = false,
}: {
  form: AnalysisForm;
  set: SetForm;
  backgrounds: RunRead[];
  linked: string[];
  text: Text;
  /** The line table's: each line's S/N rather than each bin's. */
  lines?: boolean;
}) {
  const { t } = useI18n();
  const toggle = (id: string, on: boolean) =>
    set({
      backgroundRunIds: on ? backgrounds.map((b) => b.id).filter((x) => x === id || form.backgroundRunIds.includes(x)) : form.backgroundRunIds.filter((x) => x !== id),
    });
  const rowError = (id: string) => text(`background_run_ids.${form.backgroundRunIds.indexOf(id)}`);
  const linkedWhich = (id: string): ReactNode =>
    linked.includes(id) ? <span className="badge">{t("analysis.linkedBackground")}</span> : null;
  const generalError = text("background_run_ids", "use_linked_backgrounds");
  return (
    <fieldset data-testid="background-fields" className={generalError ? "field-invalid" : undefined}>
      <legend>{t("analysis.backgrounds")}</legend>
      <p className="hint">{t(lines ? "analysis.backgroundsHintLines" : "analysis.backgroundsHint")}</p>
      {backgrounds.length === 0 && <p className="muted">{t("analysis.noBackgrounds")}</p>}
      <ul className="plain-list">
        {backgrounds.map((b) => (
          <li key={b.id}>
            <Checkbox
              label={
                <>
                  {b.name} {linkedWhich(b.id)}
                </>
              }
              checked={form.backgroundRunIds.includes(b.id)}
              onChange={(on) => toggle(b.id, on)}
            />
            {form.backgroundRunIds.includes(b.id) && rowError(b.id) && (
              <p className="field-error" role="alert">
                {rowError(b.id)}
              </p>
            )}
          </li>
        ))}
      </ul>
      {generalError && (
        <p className="field-error" role="alert">
          {generalError}
        </p>
      )}
      <div className="grid grid-3">
        <NumberField
          label={t("analysis.snrThreshold")}
          unit="dB"
          value={form.snrThresholdDb}
          onChange={(v) => set({ snrThresholdDb: v })}
          error={text("snr_threshold_db")}
          hint={t("analysis.snrHint", { ratio: snrRatio(form.snrThresholdDb) })}
        />
      </div>
    </fieldset>
  );
}

/** 6 dB → "3.98" (the power ratio a bin needs over the background). */
export function snrRatio(db: string): string {
  const v = Number(db);
  return Number.isFinite(v) && db.trim() !== "" ? (10 ** (v / 10)).toPrecision(3) : "—";
}

function SpectrumFields({ form, set, text }: { form: AnalysisForm; set: SetForm; text: Text }) {
  const { t } = useI18n();
  return (
    <fieldset>
      <legend>{t("analysis.phaseSpectrum")}</legend>
      <div className="grid grid-3">
        <Checkbox label={t("analysis.phase")} checked={form.phase} onChange={(v) => set({ phase: v })} />
        <NumberField
          label={t("analysis.referenceHz")}
          unit="Hz"
          value={form.referenceHz}
          onChange={(v) => set({ referenceHz: v })}
          error={text("reference_hz")}
          hint={t("analysis.referenceHint")}
        />
      </div>
    </fieldset>
  );
}

/** The label of a stored jig correction: its name and Q's frequency range. */
export function jigCorrectionLabel(j: Pick<JigCorrectionRead, "name" | "f_min_hz" | "f_max_hz">, locale: string): string {
  return `${j.name} (${formatRange(j.f_min_hz, j.f_max_hz, "Hz", locale)})`;
}

/** The spectrum's stored jig correction Q(ω) (§7.2.1.1(2)): none by default; when one is chosen, how it applies. */
function JigCorrectionFields({
  form,
  set,
  text,
  jigCorrections,
  modes,
}: {
  form: AnalysisForm;
  set: SetForm;
  text: Text;
  jigCorrections: JigCorrectionRead[];
  /** the server's ways of applying a correction (``param_choices``) */
  modes: JigCorrectionMode[];
}) {
  const { t, locale } = useI18n();
  const chosen = form.jigCorrectionId;
  // A correction of another campaign of the equipment (an analysis run again) stays selectable.
  const unknown = chosen && !jigCorrections.some((j) => j.id === chosen);
  const modeError = text("jig_correction");
  const modeLabel: Record<JigCorrectionMode, string> = {
    matrix: t("analysis.jigMode.matrix"),
    "per-axis-gain": t("analysis.jigMode.perAxisGain"),
  };
  return (
    <fieldset data-testid="jig-fields">
      <legend>{t("analysis.jigFieldset")}</legend>
      {jigCorrections.length === 0 && !unknown && <p className="muted">{t("analysis.noJigCorrections")}</p>}
      <div className="grid grid-2">
        <SelectField
          label={t("analysis.jigCorrection")}
          value={chosen}
          onChange={(v) => set({ jigCorrectionId: v })}
          options={[
            { value: "", label: t("analysis.jigNone") },
            ...jigCorrections.map((j) => ({ value: j.id, label: jigCorrectionLabel(j, locale) })),
            ...(unknown ? [{ value: chosen, label: t("analysis.jigUnknown", { id: chosen }) }] : []),
          ]}
          error={text("jig_correction_id")}
          hint={t("analysis.jigHint")}
          name="jig_correction_id"
          data-testid="jig-correction-select"
        />
      </div>
      {chosen && (
        <fieldset className={`kind-picker${modeError ? " field-invalid" : ""}`} data-testid="jig-mode">
          <legend>{t("analysis.jigMode")}</legend>
          {modes.map((m) => (
            <label key={m} className="check">
              <input
                type="radio"
                name="jig_correction"
                value={m}
                checked={form.jigCorrection === m}
                onChange={() => set({ jigCorrection: m })}
                aria-invalid={modeError ? true : undefined}
              />
              {modeLabel[m]}
            </label>
          ))}
          <p className="hint">{t("analysis.jigModeHint")}</p>
          {modeError && (
            <p className="field-error" role="alert">
              {modeError}
            </p>
          )}
        </fieldset>
      )}
    </fieldset>
  );
}

function LinesFields({ form, set, text, runSpeed }: { form: AnalysisForm; set: SetForm; text: Text; runSpeed: number | null }) {
  const { t, locale } = useI18n();
  return (
    <fieldset data-testid="lines-fields">
      <legend>{t("analysis.lines")}</legend>
      <div className="grid grid-3">
        <NumberField label={t("analysis.prominence")} unit="dB" value={form.prominenceDb} onChange={(v) => set({ prominenceDb: v })} error={text("prominence_db")} />
        <NumberField label={t("analysis.fMin")} unit="Hz" value={form.fMinHz} onChange={(v) => set({ fMinHz: v })} error={text("f_min_hz")} />
        <NumberField label={t("analysis.fMax")} unit="Hz" value={form.fMaxHz} onChange={(v) => set({ fMaxHz: v })} error={text("f_max_hz")} />
        <NumberField
          label={t("analysis.shaftSpeed")}
          unit={form.speedUnit}
          value={form.speed}
          onChange={(v) => set({ speed: v })}
          error={text("speed_rpm")}
          hint={t("analysis.shaftSpeedHint", { speed: formatQuantity(runSpeed, "rpm", locale) })}
        />
        <SelectField
          label={t("analysis.speedUnit")}
          value={form.speedUnit}
          onChange={(v) => {
            const unit = v as "rpm" | "rad/s";
            const value = Number(form.speed);
            const converted =
              form.speed.trim() === "" || !Number.isFinite(value)
                ? form.speed
                : numberText(unit === form.speedUnit ? value : unit === "rpm" ? (value * 60) / (2 * Math.PI) : (value * 2 * Math.PI) / 60);
            set({ speedUnit: unit, speed: converted });
          }}
          options={[
            { value: "rpm", label: "rpm" },
            { value: "rad/s", label: "rad/s" },
          ]}
        />
        <NumberField label={t("analysis.harmonics")} value={form.nHarmonics} onChange={(v) => set({ nHarmonics: v })} error={text("n_harmonics")} />
        <NumberField label={t("analysis.toleranceHz")} unit="Hz" value={form.toleranceHz} onChange={(v) => set({ toleranceHz: v })} error={text("tolerance_hz")} />
        <NumberField label={t("analysis.tolerancePct")} unit="%" value={form.tolerancePct} onChange={(v) => set({ tolerancePct: v })} error={text("tolerance_rel")} />
        <SelectField
          label={t("analysis.refine")}
          value={form.refine}
          onChange={(v) => set({ refine: v })}
          options={[
            { value: "centroid", label: t("analysis.refine.centroid") },
            { value: "parabolic-log", label: t("analysis.refine.parabolic") },
          ]}
        />
        <Checkbox label={t("analysis.subtractFloor")} checked={form.subtractFloor} onChange={(v) => set({ subtractFloor: v })} />
        <Checkbox label={t("analysis.sumDifference")} checked={form.sumDifference} onChange={(v) => set({ sumDifference: v })} />
      </div>
    </fieldset>
  );
}

function StatisticsFields({ form, set, text }: { form: AnalysisForm; set: SetForm; text: Text }) {
  const { t } = useI18n();
  return (
    <fieldset data-testid="statistics-fields">
      <legend>{t("analysis.statistics")}</legend>
      <div className="grid grid-3">
        <SelectField
          label={t("analysis.sigmaForm")}
          value={form.sigmaForm}
          onChange={(v) => set({ sigmaForm: v })}
          options={[
            { value: "time-series", label: t("analysis.sigma.timeSeries") },
            { value: "set", label: t("analysis.sigma.set") },
          ]}
        />
        <NumberField label={t("analysis.timeRate")} unit="%" value={form.timeRatePct} onChange={(v) => set({ timeRatePct: v })} error={text("time_rate_fraction")} />
        <SelectField
          label={t("analysis.spikeMethod")}
          value={form.spikeMethod}
          onChange={(v) => set({ spikeMethod: v })}
          options={[
            { value: "none", label: t("analysis.spike.none") },
            { value: "hampel", label: t("analysis.spike.hampel") },
            { value: "mad", label: t("analysis.spike.mad") },
          ]}
        />
        <NumberField label={t("analysis.spikeWindow")} unit="s" value={form.spikeWindowS} onChange={(v) => set({ spikeWindowS: v })} error={text("spike_window_s")} />
        <NumberField label={t("analysis.spikeThreshold")} unit="σ" value={form.spikeThresholdSigma} onChange={(v) => set({ spikeThresholdSigma: v })} error={text("spike_threshold_sigma")} />
        <SelectField
          label={t("analysis.spikeScope")}
          value={form.spikeScope}
          onChange={(v) => set({ spikeScope: v })}
          options={[
            { value: "peaks", label: t("analysis.spikeScope.peaks") },
            { value: "all", label: t("analysis.spikeScope.all") },
          ]}
        />
        <Checkbox label={t("analysis.movingWindowOn")} checked={form.movingWindow} onChange={(v) => set({ movingWindow: v })} />
        {form.movingWindow && (
          <>
            <NumberField label={t("analysis.movingWindow")} unit="s" value={form.movingWindowS} onChange={(v) => set({ movingWindowS: v })} error={text("moving_window_s")} />
            <NumberField
              label={t("analysis.movingStep")}
              unit="s"
              value={form.movingStepS}
              onChange={(v) => set({ movingStepS: v })}
              error={text("moving_step_s")}
              hint={t("analysis.movingStepHint")}
            />
          </>
        )}
      </div>
    </fieldset>
  );
}
