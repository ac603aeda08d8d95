import { maxLengthOf } from "../../api/limits";
import { useState, type FormEvent } from "react";
import { api } from "../../api/http";
import { fieldErrors } from "../../api/problem";
import type { EquipmentRead } from "../../api/types";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { NumberField, ProblemMessage, SelectField, TextAreaField, TextField, problemOf } from "../../ui/common";
import {
  BUILDS,
  EQUIPMENT_KINDS,
  PROPERTIES_FOR_KIND,
  emptyEquipmentForm,
  equipmentBody,
  formFieldOfServerField,
  type FormIssues,
} from "./forms";

/** Register a device (suppliers): identity, mass properties and the kind's properties, with units. */
export function EquipmentForm({ projectId, onCreated, onCancel }: { projectId: string; onCreated: (e: EquipmentRead) => void; onCancel: () => void }) {
  const { t, label } = useI18n();
  const [form, setForm] = useState<Record<string, string>>(emptyEquipmentForm);
  const [issues, setIssues] = useState<FormIssues>({});
  const [serverErrors, setServerErrors] = useState<Record<string, string>>({});
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const set = (field: string) => (value: string) => setForm((f) => ({ ...f, [field]: value }));
  const err = (field: string) => (issues[field] ? t(issues[field]) : serverErrors[field]);
  const num = (field: string, labelKey: MessageKey, unit?: string, hint?: string) => (
    <NumberField label={t(labelKey)} unit={unit} value={form[field] ?? ""} onChange={set(field)} error={err(field)} hint={hint} />
  );
  const pk = PROPERTIES_FOR_KIND[form.kind as keyof typeof PROPERTIES_FOR_KIND] ?? "other";

  const submit = async (e: FormEvent) => {
    e.preventDefault();
    const { body, issues: found } = equipmentBody(form);
    setIssues(found);
    setServerErrors({});
    setError(null);
    if (!body) return;
    setBusy(true);
    try {
      const created = await api("post", "/api/v1/projects/{project_id}/equipment", { path: { project_id: projectId }, body });
      onCreated(created);
    } catch (ex) {
      setError(ex);
      const byField: Record<string, string> = {};
      for (const [k, v] of Object.entries(fieldErrors(problemOf(ex)))) byField[formFieldOfServerField(k)] = v;
      setServerErrors(byField);
    } finally {
      setBusy(false);
    }
  };

  return (
    <form className="card form" onSubmit={(e) => void submit(e)} aria-labelledby="equipment-form-title" noValidate>
      <h2 id="equipment-form-title">{t("equipment.new")}</h2>
      <fieldset>
        <legend>{t("equipment.identity")}</legend>
        <div className="grid grid-3">
          <SelectField
            label={t("equipment.kind")}
            value={form.kind}
            onChange={set("kind")}
            options={EQUIPMENT_KINDS.map((k) => ({ value: k, label: label("kind", k) }))}
          />
          <TextField label={t("equipment.name")} value={form.name} maxLength={maxLengthOf("EquipmentCreate", "name")} onChange={set("name")} required error={err("name")} />
          <TextField label={t("equipment.type")} value={form.type_designation} maxLength={maxLengthOf("EquipmentCreate", "type_designation")} onChange={set("type_designation")} error={err("type_designation")} />
          <TextField label={t("equipment.serial")} value={form.serial} maxLength={maxLengthOf("EquipmentCreate", "serial")} onChange={set("serial")} error={err("serial")} />
          <SelectField label={t("equipment.build")} value={form.build} onChange={set("build")} options={BUILDS.map((b) => ({ value: b, label: label("build", b) }))} />
        </div>
      </fieldset>
      <fieldset>
        <legend>{t("equipment.massProperties")}</legend>
        <p className="hint">{t("equipment.massHint")}</p>
        <div className="grid grid-4">
          {num("mass_kg", "equipment.mass", "kg")}
          {num("cg_x", "equipment.cgX", "m")}
          {num("cg_y", "equipment.cgY", "m")}
          {num("cg_z", "equipment.cgZ", "m")}
          {num("ixx", "equipment.ixx", "kg m^2")}
          {num("iyy", "equipment.iyy", "kg m^2")}
          {num("izz", "equipment.izz", "kg m^2")}
          <SelectField
            label={t("equipment.inertiaAbout")}
            value={form.inertia_about}
            onChange={set("inertia_about")}
            options={[
              { value: "cg", label: t("equipment.aboutCg") },
              { value: "reference_point", label: t("equipment.aboutRef") },
            ]}
          />
          {num("ixy", "equipment.ixy", "kg m^2")}
          {num("ixz", "equipment.ixz", "kg m^2")}
          {num("iyz", "equipment.iyz", "kg m^2")}
        </div>
        {serverErrors["mass_properties"] && <p className="field-error">{serverErrors["mass_properties"]}</p>}
        {serverErrors["inertia_kgm2"] && <p className="field-error">{serverErrors["inertia_kgm2"]}</p>}
      </fieldset>
      <fieldset>
        <legend>{t(`equipment.props.${pk}` as MessageKey)}</legend>
        {pk === "wheel" && (
          <>
            <div className="grid grid-4">
              {num("p_speed_min_rpm", "wheel.speedMin", "rpm")}
              {num("p_speed_max_rpm", "wheel.speedMax", "rpm")}
              {num("p_rotor_izz_kgm2", "wheel.rotorIzz", "kg m^2")}
              {num("p_rotor_irr_kgm2", "wheel.rotorIrr", "kg m^2")}
              {num("p_angular_momentum_nms", "wheel.momentum", "N m s")}
            </div>
            <h3 className="subhead">{t("wheel.bearing")}</h3>
            <div className="grid grid-4">
              {num("p_ball_diameter_m", "bearing.ballDiameter", "m")}
              {num("p_pitch_diameter_m", "bearing.pitchDiameter", "m")}
              {num("p_contact_angle_deg", "bearing.contactAngle", "deg")}
              {num("p_ball_count", "bearing.ballCount")}
              <SelectField
                label={t("bearing.rotatingRing")}
                value={form.rotating_ring}
                onChange={set("rotating_ring")}
                options={[
                  { value: "inner", label: t("bearing.inner") },
                  { value: "outer", label: t("bearing.outer") },
                ]}
              />
            </div>
          </>
        )}
        {pk === "gyro" && (
          <div className="grid grid-4">
            {num("p_gyro_count", "gyro.count")}
            {num("p_spin_rate_hz", "gyro.spinRate", "Hz")}
          </div>
        )}
        {pk === "cryocooler" && (
          <div className="grid grid-4">
            {num("p_drive_frequency_hz", "cryo.driveFrequency", "Hz")}
            <SelectField label={t("cryo.driveAxis")} value={form.drive_axis} onChange={set("drive_axis")} options={["x", "y", "z"].map((a) => ({ value: a, label: a.toUpperCase() }))} />
            <SelectField
              label={t("cryo.unit")}
              value={form.cooler_unit}
              onChange={set("cooler_unit")}
              options={["compressor", "expander", "both"].map((u) => ({ value: u, label: label("cryoUnit", u) }))}
            />
          </div>
        )}
        {pk === "drive" && (
          <div className="grid grid-4">
            {num("p_step_angle_deg", "drive.stepAngle", "deg")}
            {num("p_pulse_width_ms", "drive.pulseWidth", "ms")}
            {num("p_gear_ratio", "drive.gearRatio")}
          </div>
        )}
        {pk === "other" && <TextAreaField label={t("other.description")} value={form.p_description ?? ""} onChange={set("p_description")} />}
        {serverErrors["properties"] && <p className="field-error">{serverErrors["properties"]}</p>}
      </fieldset>
      <ProblemMessage error={error} compact />
      <div className="actions">
        <button type="submit" className="button-primary" disabled={busy}>
          {t("equipment.create")}
        </button>
        <button type="button" onClick={onCancel}>
          {t("common.cancel")}
        </button>
      </div>
    </form>
  );
}
