/**
 * The envelopes of the set: the line and axis pickers (with add, remove and "copy to the axes in the same
 * unit"), the line's and the axis's fields, and the axis's segments table.
 */
import type { Dispatch } from "react";
import { prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { NumberField, SelectField, TextField } from "../../ui/common";
import { Checkbox } from "../analysis/FormFields";
import type { EditorAction } from "./editorState";
import { QUANTITY_KINDS, axisLevelErrors, displayUnit, errorsUnder, type QuantityKind, type RequirementForm } from "./envelopeForm";
import { Picker } from "./Picker";
import { SegmentsTable } from "./SegmentsTable";

export function EnvelopeFields({
  form,
  li,
  ai,
  errors,
  copiedTo,
  canWrite,
  dispatch,
}: {
  form: RequirementForm;
  /** The line and axis shown. */
  li: number;
  ai: number;
  errors: Record<string, string>;
  copiedTo: string[] | null;
  canWrite: boolean;
  dispatch: Dispatch<EditorAction>;
}) {
  const { t } = useI18n();
  const line = form.lines[li];
  const axis = line.axes[ai];
  const unitShown = displayUnit(axis.kind, axis.unit || "?");
  const axisErrors = axisLevelErrors(errors, li, ai);
  return (
    <section className="card" aria-labelledby="lines-title">
      <h2 id="lines-title">{t("requirements.envelopes")}</h2>
      <Picker
        legend={t("requirements.line")}
        name="line"
        items={form.lines.map((l, i) => ({ key: l.key, label: l.name || t("requirements.unnamed"), invalid: errorsUnder(errors, `lines.${i}`).length > 0 }))}
        selected={li}
        onSelect={(index) => dispatch({ type: "selectLine", index })}
        testId="line-picker"
        actions={
          canWrite && (
            <>
              <button type="button" onClick={() => dispatch({ type: "addLine", name: t("requirements.newLineName", { n: form.lines.length + 1 }) })}>
                {t("requirements.addLine")}
              </button>
              <button type="button" onClick={() => dispatch({ type: "removeLine" })} disabled={form.lines.length < 2}>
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
            <TextField label={t("requirements.lineName")} value={line.name} onChange={(v) => dispatch({ type: "updateLine", patch: { name: v } })} error={errors[`lines.${li}.name`]} />
            <TextField label={t("requirements.lineDescription")} value={line.description} onChange={(v) => dispatch({ type: "updateLine", patch: { description: v } })} error={errors[`lines.${li}.description`]} />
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
        onSelect={(index) => dispatch({ type: "selectAxis", index })}
        testId="axis-picker"
        actions={
          canWrite && (
            <>
              <button type="button" onClick={() => dispatch({ type: "addAxis" })}>
                {t("requirements.addAxis")}
              </button>
              <button type="button" onClick={() => dispatch({ type: "removeAxis" })} disabled={line.axes.length < 2}>
                {t("requirements.removeAxis")}
              </button>
              <button type="button" onClick={() => dispatch({ type: "copyToSameUnit" })} disabled={line.axes.length < 2} title={t("requirements.copyToSameUnitHint")}>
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
          <TextField label={t("requirements.axisName")} value={axis.axis} onChange={(v) => dispatch({ type: "updateAxis", patch: { axis: v } })} error={errors[`lines.${li}.axes.${ai}.axis`]} />
          <SelectField
            label={t("requirements.quantity")}
            value={axis.kind}
            onChange={(v) => dispatch({ type: "updateAxis", patch: { kind: v as QuantityKind } })}
            options={QUANTITY_KINDS.map((k) => ({ value: k, label: t(`compliance.quantity.${k}` as MessageKey) }))}
            error={errors[`lines.${li}.axes.${ai}.quantity.kind`] ?? errors[`lines.${li}.axes.${ai}.quantity`]}
          />
          <TextField
            label={t("requirements.unit")}
            value={axis.unit}
            onChange={(v) => dispatch({ type: "updateAxis", patch: { unit: v } })}
            hint={t("requirements.unitHint", { shown: prettyUnit(unitShown) })}
            className="unit-field"
            error={errors[`lines.${li}.axes.${ai}.quantity.unit`]}
          />
          {axis.kind === "narrowband_rms" && (
            <NumberField
              label={t("requirements.deltaF")}
              unit="Hz"
              value={axis.deltaF}
              onChange={(v) => dispatch({ type: "updateAxis", patch: { deltaF: v } })}
              error={errors[`lines.${li}.axes.${ai}.quantity.delta_f_hz`]}
            />
          )}
          {axis.kind === "band_rms" && (
            <TextField
              label={t("requirements.bandDefinition")}
              value={axis.band}
              onChange={(v) => dispatch({ type: "updateAxis", patch: { band: v } })}
              placeholder="1/3-octave, base 10"
              error={errors[`lines.${li}.axes.${ai}.quantity.band`]}
            />
          )}
        </div>
        <div className="check-row">
          <Checkbox label={t("requirements.allowGaps")} checked={axis.allowGaps} onChange={(v) => dispatch({ type: "updateAxis", patch: { allowGaps: v } })} disabled={!canWrite} />
          <Checkbox label={t("requirements.allowOverlaps")} checked={axis.allowOverlaps} onChange={(v) => dispatch({ type: "updateAxis", patch: { allowOverlaps: v } })} disabled={!canWrite} />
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
        dispatch={dispatch}
      />
      {canWrite && (
        <div className="actions">
          <button type="button" onClick={() => dispatch({ type: "addSegment", kind: "power_law" })} data-testid="add-power-law">
            {t("requirements.addPowerLaw")}
          </button>
          <button type="button" onClick={() => dispatch({ type: "addSegment", kind: "table" })}>
            {t("requirements.addTable")}
          </button>
        </div>
      )}
    </section>
  );
}
