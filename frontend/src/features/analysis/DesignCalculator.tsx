import { useEffect, useMemo, useState, type FormEvent } from "react";
import { api } from "../../api/http";
import type { DesignRead } from "../../api/types";
import { designRequest, reverseDesign, type DesignForm, type ReverseForm } from "./design";
import type { FormProblems } from "./params";
import { formatNumber, formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { NumberField, ProblemMessage, Properties } from "../../ui/common";
import { serverProblems } from "./params";
import { ApiError } from "../../api/problem";

/**
 * The processing-design calculator of §8.2 [1]: forward on the server (f_h, σ/m, B_e → Δt, T, N, L, n),
 * and the reverse for a record (fs, T, B_e → the σ/m it gives), pre-filled with the recording's.
 */
export function DesignCalculator({
  projectId,
  initial,
  record,
  onUseBandwidth,
}: {
  projectId: string;
  initial: DesignForm;
  record: ReverseForm;
  onUseBandwidth?: (bandwidthHz: number) => void;
}) {
  const { t, locale } = useI18n();
  const [form, setForm] = useState<DesignForm>(initial);
  const [rev, setRev] = useState<ReverseForm>(record);
  const [result, setResult] = useState<DesignRead | null>(null);
  const [problems, setProblems] = useState<FormProblems>({});
  const [server, setServer] = useState<Record<string, string>>({});
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);

  useEffect(() => setRev(record), [record.fsHz, record.recordS, record.bandwidthHz]); // eslint-disable-line react-hooks/exhaustive-deps

  const calculate = async (f: DesignForm) => {
    const { body, errors } = designRequest(f);
    setProblems(errors);
    setServer({});
    if (!body) return;
    setBusy(true);
    try {
      setResult(await api("post", "/api/v1/projects/{project_id}/design", { path: { project_id: projectId }, body }));
      setError(null);
    } catch (e) {
      setResult(null);
      setError(e);
      if (e instanceof ApiError) setServer(serverProblems(e.problem));
    } finally {
      setBusy(false);
    }
  };

  useEffect(() => {
    void calculate(initial);
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);

  const submit = (e: FormEvent) => {
    e.preventDefault();
    void calculate(form);
  };
  const reverse = useMemo(() => reverseDesign(rev), [rev]);
  const msg = (field: string, p: FormProblems) => (p[field] ? t(p[field].key, p[field].params) : server[field]);
  const set = (k: keyof DesignForm) => (v: string) => setForm((f) => ({ ...f, [k]: v }));
  const setR = (k: keyof ReverseForm) => (v: string) => setRev((f) => ({ ...f, [k]: v }));
  const pct = (x: number) => formatQuantity(x * 100, "%", locale, { digits: 4 });
  const rv = reverse.value;

  return (
    <section className="card design" aria-labelledby="design-title" data-testid="design-calculator">
      <h2 id="design-title">{t("design.title")}</h2>
      <p className="hint">{t("design.lead")}</p>
      <form className="form" onSubmit={submit} aria-label={t("design.forward")} noValidate>
        <fieldset>
          <legend>{t("design.forward")}</legend>
          <div className="grid grid-3">
            <NumberField label={t("design.fHigh")} unit="Hz" value={form.fHighHz} onChange={set("fHighHz")} error={msg("f_high_hz", problems)} />
            <NumberField label={t("design.accuracy")} unit="%" value={form.accuracyPct} onChange={set("accuracyPct")} error={msg("accuracy", problems)} />
            <NumberField label={t("design.bandwidth")} unit="Hz" value={form.bandwidthHz} onChange={set("bandwidthHz")} error={msg("effective_bandwidth_hz", problems)} />
            <NumberField label={t("design.fs")} unit="Hz" value={form.fsHz} onChange={set("fsHz")} hint={t("design.fsHint")} error={msg("fs_hz", problems)} />
            <NumberField label={t("design.margin")} value={form.margin} onChange={set("margin")} hint={t("design.marginHint")} error={msg("sampling_margin", problems)} />
          </div>
          <div className="actions">
            <button type="submit" disabled={busy}>
              {t("design.calculate")}
            </button>
          </div>
        </fieldset>
      </form>
      <ProblemMessage error={Object.keys(server).length ? null : error} compact />
      {result && (
        <div data-testid="design-result">
          <Properties
            items={[
              [t("design.dt"), formatQuantity(result.dt_s, "s", locale)],
              [t("design.fsUsed"), formatQuantity(result.fs_hz, "Hz", locale)],
              [t("design.record"), formatQuantity(result.record_s, "s", locale)],
              [t("design.n"), formatNumber(result.n_samples, locale, { digits: 21 })],
              [t("design.l"), formatNumber(result.n_zeros, locale, { digits: 21 })],
              [t("design.nfft"), formatNumber(result.nfft, locale, { digits: 21 })],
              [t("design.smoothing"), `n = ${formatNumber(result.smoothing_n, locale)} (2n+1 = ${formatNumber(result.smoothing_count, locale)})`],
              [t("design.binWidth"), formatQuantity(result.bin_width_hz, "Hz", locale)],
              [t("design.achievedBandwidth"), formatQuantity(result.achieved_bandwidth_hz, "Hz", locale)],
              [t("design.achievedAccuracy"), pct(result.achieved_accuracy)],
            ]}
          />
          <details>
            <summary>{t("design.equations")}</summary>
            <ul className="equations">
              {result.equations.map((eq) => (
                <li key={eq}>{eq}</li>
              ))}
            </ul>
          </details>
        </div>
      )}
      <form className="form" onSubmit={(e) => e.preventDefault()} aria-label={t("design.reverse")} noValidate>
        <fieldset>
          <legend>{t("design.reverse")}</legend>
          <div className="grid grid-3">
            <NumberField label={t("design.fs")} unit="Hz" value={rev.fsHz} onChange={setR("fsHz")} error={msg("fs_hz", reverse.errors)} />
            <NumberField label={t("design.recordLength")} unit="s" value={rev.recordS} onChange={setR("recordS")} error={msg("record_s", reverse.errors)} />
            <NumberField
              label={t("design.bandwidth")}
              unit="Hz"
              value={rev.bandwidthHz}
              onChange={setR("bandwidthHz")}
              error={msg("effective_bandwidth_hz", reverse.errors)}
            />
          </div>
        </fieldset>
      </form>
      {rv && (
        <div data-testid="design-reverse">
          <Properties
            items={[
              [t("design.reverseAccuracy"), pct(rv.accuracy)],
              [t("design.nyquist"), formatQuantity(rv.nyquist_hz, "Hz", locale)],
              [t("design.dt"), formatQuantity(rv.dt_s, "s", locale)],
              [t("design.n"), formatNumber(rv.n_samples, locale, { digits: 21 })],
              [t("design.l"), formatNumber(rv.n_zeros, locale, { digits: 21 })],
              [t("design.smoothing"), `n = ${formatNumber(rv.smoothing_n, locale)} (2n+1 = ${formatNumber(rv.smoothing_count, locale)})`],
              [t("design.achievedAccuracy"), pct(rv.achieved_accuracy)],
              [t("design.welchSegments"), formatNumber(rv.welch_segments, locale)],
            ]}
          />
          {onUseBandwidth && (
            <div className="actions">
              <button type="button" onClick={() => onUseBandwidth(rv.effective_bandwidth_hz)}>
                {t("design.useBandwidth", { value: formatQuantity(rv.effective_bandwidth_hz, "Hz", locale) })}
              </button>
            </div>
          )}
        </div>
      )}
    </section>
  );
}
