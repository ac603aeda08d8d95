/** The fieldsets shared by the analysis forms, and the panel of what the server will use. */
import { useId, type ReactNode } from "react";
import {
  windowsOf,
  accuracyFromSegments,
  resolvePreprocessing,
  resolveSpectral,
  segmentCount,
  type Issue,
  type ProcessingDefaults,
} from "./defaults";
import { toParams, type AnalysisForm, type FormContext, type FormProblems, type SegmentBy } from "./params";
import { formatNumber, formatQuantity, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { isMessageKey } from "../../i18n/i18n";
import { NumberField, Properties, SelectField } from "../../ui/common";

export type SetForm = (patch: Partial<AnalysisForm>) => void;

/** The message of a field: the form's own check first, then the server's 422. */
export function useFieldText(problems: FormProblems, server: Record<string, string>) {
  const { t } = useI18n();
  return (...fields: string[]): string | undefined => {
    for (const f of fields) {
      const p = problems[f];
      if (p) return t(p.key, p.params);
    }
    for (const f of fields) if (server[f]) return server[f];
    return undefined;
  };
}

export function Checkbox({
  label,
  checked,
  onChange,
  hint,
  testId,
  disabled,
}: {
  label: ReactNode;
  checked: boolean;
  onChange: (v: boolean) => void;
  hint?: string;
  testId?: string;
  disabled?: boolean;
}) {
  const id = useId();
  return (
    <div className="field field-check">
      <label htmlFor={id} className="check">
        <input id={id} type="checkbox" checked={checked} disabled={disabled} onChange={(e) => onChange(e.target.checked)} data-testid={testId} />
        {label}
      </label>
      {hint && <p className="hint">{hint}</p>}
    </div>
  );
}

export interface ChannelOption {
  name: string;
  unit: string;
}

export function ChannelsFieldset({
  channels,
  value,
  onChange,
  error,
}: {
  channels: ChannelOption[];
  value: string[];
  onChange: (v: string[]) => void;
  error?: string;
}) {
  const { t } = useI18n();
  const id = useId();
  const toggle = (name: string, on: boolean) =>
    onChange(on ? channels.map((c) => c.name).filter((n) => n === name || value.includes(n)) : value.filter((n) => n !== name));
  return (
    <fieldset className={error ? "field-invalid" : undefined} aria-describedby={error ? `${id}-error` : undefined}>
      <legend>{t("analysis.channels")}</legend>
      <div className="channel-picker">
        {channels.map((c) => (
          <label key={c.name} className="check">
            <input type="checkbox" checked={value.includes(c.name)} onChange={(e) => toggle(c.name, e.target.checked)} />
            {c.name} [{prettyUnit(c.unit)}]
          </label>
        ))}
      </div>
      {error && (
        <p className="field-error" id={`${id}-error`} role="alert">
          {error}
        </p>
      )}
    </fieldset>
  );
}

export function SpectralFieldset({
  form,
  set,
  defaults,
  text,
}: {
  form: AnalysisForm;
  set: SetForm;
  defaults: ProcessingDefaults;
  text: (...f: string[]) => string | undefined;
}) {
  const { t, label } = useI18n();
  const segUnit: Record<SegmentBy, string> = { resolution_hz: "Hz", segment_s: "s", segment_samples: t("unit.samples") };
  const def = (v: string) => t("analysis.defaultValue", { value: v });
  return (
    <fieldset data-testid="spectral-fields">
      <legend>{t("analysis.spectral")}</legend>
      <div className="grid grid-3">
        <SelectField
          label={t("analysis.window")}
          value={form.window}
          onChange={(v) => set({ window: v })}
          options={windowsOf(defaults).map((w) => ({ value: w, label: w === defaults.window ? `${label("window", w)} ${t("analysis.isDefault")}` : label("window", w) }))}
          error={text("window")}
        />
        <SelectField
          label={t("analysis.segmentBy")}
          value={form.segmentBy}
          onChange={(v) => set({ segmentBy: v as SegmentBy, segment: "" })}
          options={(["resolution_hz", "segment_s", "segment_samples"] as SegmentBy[]).map((s) => ({ value: s, label: t(`analysis.segmentBy.${s}`) }))}
        />
        <NumberField
          label={t(`analysis.segment.${form.segmentBy}`)}
          unit={segUnit[form.segmentBy]}
          value={form.segment}
          onChange={(v) => set({ segment: v })}
          error={text("resolution_hz", "segment_s", "segment_samples")}
          hint={t("analysis.segmentHint")}
        />
        <NumberField
          label={t("analysis.overlap")}
          unit="%"
          value={form.overlapPct}
          onChange={(v) => set({ overlapPct: v })}
          error={text("overlap")}
          hint={def(`${formatNumber(defaults.overlap * 100, "en")} %`)}
        />
        <NumberField label={t("analysis.nfft")} unit={t("unit.samples")} value={form.nfft} onChange={(v) => set({ nfft: v })} error={text("nfft")} hint={t("analysis.nfftHint")} />
        <SelectField
          label={t("analysis.zeroPad")}
          value={form.zeroPad}
          onChange={(v) => set({ zeroPad: v as "yes" | "no" })}
          options={[
            { value: "no", label: t("common.no") },
            { value: "yes", label: t("analysis.zeroPadYes") },
          ]}
          error={text("zero_pad_pow2")}
        />
        <SelectField
          label={t("analysis.average")}
          value={form.average}
          onChange={(v) => set({ average: v })}
          options={defaults.averages.map((a) => ({ value: a, label: label("average", a) }))}
          error={text("average")}
        />
      </div>
    </fieldset>
  );
}

export function PreprocessingFieldset({
  form,
  set,
  defaults,
  text,
  statistics,
}: {
  form: AnalysisForm;
  set: SetForm;
  defaults: ProcessingDefaults;
  text: (...f: string[]) => string | undefined;
  statistics: boolean;
}) {
  const { t } = useI18n();
  const defaultDetrend = statistics ? null : defaults.detrend_order;
  const orders = ["0", "1", "2", "3", "4", "5"];
  return (
    <fieldset data-testid="preprocessing-fields">
      <legend>{t("analysis.preprocessing")}</legend>
      {statistics && <p className="hint">{t("analysis.statisticsNoPre")}</p>}
      <div className="grid grid-3">
        <SelectField
          label={t("analysis.removeMean")}
          value={form.removeMean}
          onChange={(v) => set({ removeMean: v as "yes" | "no" })}
          options={[
            { value: "yes", label: t("common.yes") },
            { value: "no", label: t("common.no") },
          ]}
          error={text("remove_mean")}
        />
        <SelectField
          label={t("analysis.detrend")}
          value={form.detrendOrder}
          onChange={(v) => set({ detrendOrder: v })}
          options={[
            ...(defaultDetrend === null ? [{ value: "", label: t("analysis.detrendNone") }] : []),
            ...orders.map((o) => ({ value: o, label: t(`analysis.detrend.${o}` as "analysis.detrend.0") })),
          ]}
          error={text("detrend_order")}
        />
        <NumberField label={t("analysis.filterOrder")} value={form.filterOrder} onChange={(v) => set({ filterOrder: v })} error={text("filter_order")} hint={t("analysis.filterOrderHint")} />
        <NumberField label={t("analysis.highpass")} unit="Hz" value={form.highpassHz} onChange={(v) => set({ highpassHz: v })} error={text("highpass_hz")} hint={t("analysis.filterHint")} />
        <NumberField label={t("analysis.lowpass")} unit="Hz" value={form.lowpassHz} onChange={(v) => set({ lowpassHz: v })} error={text("lowpass_hz")} hint={t("analysis.filterHint")} />
      </div>
    </fieldset>
  );
}

function IssueText({ issue }: { issue: Issue }) {
  const { t, locale } = useI18n();
  const params: Record<string, string | number> = {};
  for (const [k, v] of Object.entries(issue.params ?? {})) params[k] = typeof v === "number" ? formatNumber(v, locale) : v;
  return <>{t(issue.key, params)}</>;
}

/**
 * What the server will use for this form, resolved here the way the server resolves it (its
 * ``resolved`` parameters on the result are the truth): the device's case, the segment grid and the
 * preprocessing, the notes and what it would refuse.
 */
export function ResolvedPanel({
  form,
  ctx,
  fsHz,
  nSamples,
}: {
  form: AnalysisForm;
  ctx: FormContext;
  fsHz: number | null;
  nSamples: number | null;
}) {
  const { t, label, locale } = useI18n();
  const d = ctx.defaults;
  const caseKey = `defaults.case.${d.key}`;
  const { params } = toParams(form, ctx);
  const items: [string, ReactNode][] = [[t("analysis.case"), isMessageKey(caseKey) ? t(caseKey) : d.case]];
  const notes: Issue[] = [];
  const refusals: Issue[] = [];
  if (fsHz && nSamples) {
    if (form.kind !== "statistics") {
      const spec = resolveSpectral(params, d, fsHz, nSamples);
      notes.push(...spec.notes);
      refusals.push(...spec.errors);
      if (spec.value) {
        const s = spec.value;
        const k = segmentCount(nSamples, s.segment_samples, s.overlap);
        items.push(
          [t("analysis.window"), label("window", s.window)],
          [t("analysis.segmentLength"), `${formatNumber(s.segment_samples, locale, { digits: 21 })} (${formatQuantity(s.segment_s, "s", locale)})`],
          [t("analysis.nfft"), formatNumber(s.nfft, locale, { digits: 21 })],
          [t("analysis.df"), formatQuantity(s.df_hz, "Hz", locale)],
          [t("analysis.overlap"), formatQuantity(s.overlap * 100, "%", locale)],
          [t("analysis.average"), label("average", s.average)],
        );
        if (form.kind !== "spectrogram") {
          items.push([t("analysis.segments"), formatNumber(k, locale)]);
          if (s.average === "mean" && k > 0)
            items.push([t("analysis.accuracy"), formatQuantity(100 * accuracyFromSegments(k, s.segment_samples, s.overlap, s.window, d.windows), "%", locale, { digits: 3 })]);
        }
      }
    }
    const pre = resolvePreprocessing(params, form.kind === "statistics" ? null : d, fsHz);
    notes.push(...pre.notes);
    refusals.push(...pre.errors);
    if (pre.value) {
      const p = pre.value;
      items.push(
        [t("analysis.removeMean"), p.remove_mean ? t("common.yes") : t("common.no")],
        [t("analysis.detrend"), p.detrend_order === null ? t("analysis.detrendNone") : t(`analysis.detrend.${p.detrend_order}` as "analysis.detrend.0")],
        [t("analysis.highpass"), p.highpass_hz === null ? t("analysis.noFilter") : formatQuantity(p.highpass_hz, "Hz", locale)],
        [t("analysis.lowpass"), p.lowpass_hz === null ? t("analysis.noFilter") : formatQuantity(p.lowpass_hz, "Hz", locale)],
      );
    }
  }
  return (
    <section className="card resolved" aria-labelledby="resolved-title" data-testid="resolved-panel">
      <h2 id="resolved-title">{t("analysis.serverWillUse")}</h2>
      <p className="hint">{t("analysis.serverWillUseHint", { fs: formatQuantity(fsHz, "Hz", locale), n: formatNumber(nSamples, locale, { digits: 21 }) })}</p>
      <Properties items={items} testId="resolved" />
      {notes.length > 0 && (
        <ul className="notes" data-testid="resolved-notes">
          {notes.map((n, i) => (
            <li key={i} className="notice">
              <IssueText issue={n} />
            </li>
          ))}
        </ul>
      )}
      {refusals.length > 0 && (
        <ul className="notes" data-testid="resolved-refusals">
          {refusals.map((n, i) => (
            <li key={i} className="bad">
              <code>{n.field}</code>: <IssueText issue={n} />
            </li>
          ))}
        </ul>
      )}
    </section>
  );
}
