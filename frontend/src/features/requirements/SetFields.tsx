/** The requirement set's own fields (name, item, source, description), folded once the set exists. */
import { maxLengthOf } from "../../api/limits";
import type { Dispatch } from "react";
import { useI18n } from "../../i18n/i18n";
import { SelectField, TextAreaField, TextField } from "../../ui/common";
import type { EditorAction } from "./editorState";
import { REQUIREMENT_ITEMS, type RequirementForm, type RequirementItem } from "./envelopeForm";

export function SetFields({
  form,
  errors,
  isNew,
  canWrite,
  dispatch,
}: {
  form: RequirementForm;
  errors: Record<string, string>;
  isNew: boolean;
  canWrite: boolean;
  dispatch: Dispatch<EditorAction>;
}) {
  const { t, label } = useI18n();
  return (
    <details className="card set-details" open={isNew || Boolean(errors.name || errors.source || errors.description || errors.item)}>
      <summary>
        {t("requirements.setTitle")}: <span className="muted">{[form.name || "…", label("reqItem", form.item), form.source].filter(Boolean).join(" · ")}</span>
      </summary>
      <fieldset className="plain-fieldset" disabled={!canWrite}>
        <legend className="sr-only">{t("requirements.setTitle")}</legend>
        <div className="grid grid-2">
          <TextField label={t("requirements.name")} value={form.name} maxLength={maxLengthOf("RequirementSetCreate", "name")} onChange={(v) => dispatch({ type: "setFields", patch: { name: v } })} required error={errors.name} name="name" />
          <SelectField
            label={t("requirements.item")}
            value={form.item}
            onChange={(v) => dispatch({ type: "setFields", patch: { item: v as RequirementItem } })}
            options={REQUIREMENT_ITEMS.map((i) => ({ value: i, label: label("reqItem", i) }))}
            disabled={!isNew}
            hint={isNew ? undefined : t("requirements.itemFixed")}
            error={errors.item}
          />
        </div>
        <TextField label={t("requirements.source")} value={form.source} maxLength={maxLengthOf("RequirementSetCreate", "source")} onChange={(v) => dispatch({ type: "setFields", patch: { source: v } })} error={errors.source} />
        <TextAreaField label={t("requirements.description")} value={form.description} maxLength={maxLengthOf("RequirementSetCreate", "description")} onChange={(v) => dispatch({ type: "setFields", patch: { description: v } })} rows={2} error={errors.description} />
      </fieldset>
    </details>
  );
}
