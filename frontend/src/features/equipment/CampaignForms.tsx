import { maxLengthOf } from "../../api/limits";
import { useState, type FormEvent } from "react";
import { api } from "../../api/http";
import { fieldErrors } from "../../api/problem";
import type { CampaignRead, RunRead } from "../../api/types";
import { useI18n } from "../../i18n/i18n";
import { NumberField, ProblemMessage, SelectField, TextAreaField, TextField, problemOf } from "../../ui/common";
import { METHODS, MODES, campaignBody, emptyCampaignForm, emptyRunForm, runBody, runFormField, type FormIssues } from "./forms";

function useFormState(initial: () => Record<string, string>) {
  const [form, setForm] = useState<Record<string, string>>(initial);
  const [issues, setIssues] = useState<FormIssues>({});
  const [serverErrors, setServerErrors] = useState<Record<string, string>>({});
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const set = (field: string) => (value: string) => setForm((f) => ({ ...f, [field]: value }));
  return { form, setForm, issues, setIssues, serverErrors, setServerErrors, error, setError, busy, setBusy, set };
}

const today = () => new Date().toISOString().slice(0, 10);

/** A new test campaign of a device (suppliers). */
export function CampaignForm({
  projectId,
  equipmentId,
  onCreated,
  onCancel,
}: {
  projectId: string;
  equipmentId: string;
  onCreated: (c: CampaignRead) => void;
  onCancel: () => void;
}) {
  const { t, label } = useI18n();
  const s = useFormState(() => emptyCampaignForm(today()));
  const err = (f: string) => (s.issues[f] ? t(s.issues[f]) : s.serverErrors[f]);
  const submit = async (e: FormEvent) => {
    e.preventDefault();
    const { body, issues } = campaignBody(s.form);
    s.setIssues(issues);
    s.setError(null);
    s.setServerErrors({});
    if (!body) return;
    s.setBusy(true);
    try {
      onCreated(
        await api("post", "/api/v1/projects/{project_id}/equipment/{equipment_id}/campaigns", {
          path: { project_id: projectId, equipment_id: equipmentId },
          body,
        }),
      );
    } catch (ex) {
      s.setError(ex);
      const byField: Record<string, string> = {};
      for (const [k, v] of Object.entries(fieldErrors(problemOf(ex)))) byField[runFormField(k)] = v;
      s.setServerErrors(byField);
    } finally {
      s.setBusy(false);
    }
  };
  return (
    <form className="card form" onSubmit={(e) => void submit(e)} aria-labelledby="campaign-form-title" noValidate>
      <h3 id="campaign-form-title">{t("campaign.new")}</h3>
      <div className="grid grid-3">
        <TextField label={t("campaign.name")} value={s.form.name} maxLength={maxLengthOf("CampaignCreate", "name")} onChange={s.set("name")} required error={err("name")} />
        <TextField label={t("campaign.date")} type="date" value={s.form.date} onChange={s.set("date")} required error={err("date")} />
        <TextField label={t("campaign.facility")} value={s.form.facility} maxLength={maxLengthOf("CampaignCreate", "facility")} onChange={s.set("facility")} error={err("facility")} />
        <SelectField label={t("campaign.method")} value={s.form.method} onChange={s.set("method")} options={METHODS.map((m) => ({ value: m, label: label("method", m) }))} />
        <TextField label={t("campaign.dynamometer")} value={s.form.dynamometer_type} onChange={s.set("dynamometer_type")} placeholder="Kistler 9253B" />
        <NumberField label={t("campaign.lowpass")} unit="Hz" value={s.form.lowpass_hz} onChange={s.set("lowpass_hz")} error={err("lowpass_hz")} />
      </div>
      <TextAreaField label={t("common.notes")} value={s.form.notes} onChange={s.set("notes")} maxLength={maxLengthOf("RunCreate", "notes")} />
      <ProblemMessage error={s.error} compact />
      <div className="actions">
        <button type="submit" className="button-primary" disabled={s.busy}>
          {t("campaign.create")}
        </button>
        <button type="button" onClick={onCancel}>
          {t("common.cancel")}
        </button>
      </div>
    </form>
  );
}

/** A new run of a campaign (suppliers): condition (speed in rpm, mode), acquisition, background links. */
export function RunForm({
  projectId,
  campaign,
  backgroundRuns,
  onCreated,
  onCancel,
}: {
  projectId: string;
  campaign: CampaignRead;
  backgroundRuns: RunRead[];
  onCreated: (r: RunRead) => void;
  onCancel: () => void;
}) {
  const { t, label } = useI18n();
  const s = useFormState(emptyRunForm);
  const err = (f: string) => (s.issues[f] ? t(s.issues[f]) : s.serverErrors[f]);
  const background = s.form.role === "background";
  const bgOptions = [{ value: "", label: t("run.noBackground") }, ...backgroundRuns.map((r) => ({ value: r.id, label: r.name }))];
  const submit = async (e: FormEvent) => {
    e.preventDefault();
    const { body, issues } = runBody(s.form);
    s.setIssues(issues);
    s.setError(null);
    s.setServerErrors({});
    if (!body) return;
    s.setBusy(true);
    try {
      onCreated(
        await api("post", "/api/v1/projects/{project_id}/campaigns/{campaign_id}/runs", {
          path: { project_id: projectId, campaign_id: campaign.id },
          body,
        }),
      );
    } catch (ex) {
      s.setError(ex);
      const byField: Record<string, string> = {};
      for (const [k, v] of Object.entries(fieldErrors(problemOf(ex)))) byField[runFormField(k)] = v;
      s.setServerErrors(byField);
    } finally {
      s.setBusy(false);
    }
  };
  const titleId = `run-form-${campaign.id}`;
  return (
    <form className="card form" onSubmit={(e) => void submit(e)} aria-labelledby={titleId} noValidate data-testid="run-form">
      <h3 id={titleId}>{t("run.newIn", { campaign: campaign.name })}</h3>
      <div className="grid grid-4">
        <TextField label={t("run.name")} value={s.form.name} maxLength={maxLengthOf("RunCreate", "name")} onChange={s.set("name")} required error={err("name")} />
        <SelectField
          label={t("run.role")}
          value={s.form.role}
          onChange={s.set("role")}
          options={["operating", "background"].map((r) => ({ value: r, label: label("runRole", r) }))}
        />
        <SelectField label={t("run.mode")} value={s.form.mode} onChange={s.set("mode")} options={MODES.map((m) => ({ value: m, label: label("mode", m) }))} />
        <NumberField label={t("run.speed")} unit="rpm" value={s.form.speed_rpm} onChange={s.set("speed_rpm")} error={err("speed_rpm")} hint={t("run.speedHint")} />
        <SelectField
          label={t("run.direction")}
          value={s.form.direction}
          onChange={s.set("direction")}
          options={[
            { value: "", label: "—" },
            { value: "cw", label: label("direction", "cw") },
            { value: "ccw", label: label("direction", "ccw") },
          ]}
        />
        <NumberField label={t("run.temperature")} unit="°C" value={s.form.temperature_c} onChange={s.set("temperature_c")} error={err("temperature_c")} />
        <NumberField label={t("run.fs")} unit="Hz" value={s.form.fs_hz} onChange={s.set("fs_hz")} error={err("fs_hz")} />
        <NumberField label={t("run.duration")} unit="s" value={s.form.duration_s} onChange={s.set("duration_s")} error={err("duration_s")} />
        {!background && (
          <>
            <SelectField label={t("run.backgroundBefore")} value={s.form.background_before_id} onChange={s.set("background_before_id")} options={bgOptions} error={err("background_before_id")} />
            <SelectField label={t("run.backgroundAfter")} value={s.form.background_after_id} onChange={s.set("background_after_id")} options={bgOptions} error={err("background_after_id")} />
          </>
        )}
      </div>
      <TextAreaField label={t("common.notes")} value={s.form.notes} onChange={s.set("notes")} maxLength={maxLengthOf("RunCreate", "notes")} />
      <ProblemMessage error={s.error} compact />
      <div className="actions">
        <button type="submit" className="button-primary" disabled={s.busy}>
          {t("run.create")}
        </button>
        <button type="button" onClick={onCancel}>
          {t("common.cancel")}
        </button>
      </div>
    </form>
  );
}
