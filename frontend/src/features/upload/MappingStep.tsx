import type { Dispatch, ReactNode } from "react";
import type { Problem } from "../../api/problem";
import { formatNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import {
  AXES,
  MAPPING_QUANTITIES,
  PRESETS,
  UNIT_SUGGESTIONS,
  fieldReasonKey,
  isTimeRow,
  placeProblem,
  presetTargets,
  type PresetName,
  type FormErrors,
  type MappingAction,
  type MappingIssues,
  type MappingState,
} from "./mapping";

const NO_FORM_ERRORS: FormErrors = { rows: {}, fs: null, other: [] };

/** Values shown in a row's preview cell (all of them in its tooltip). */
const SHOWN_VALUES = 4;

/**
 * The table of the file's raw channels: name, quantity, unit and axis per channel, pre-filled with what
 * the server inferred. Why the server asks (``reason``, in the interface's language) stands above the
 * table; a problem of the server about one channel, and a refused field of the request, are shown in
 * that channel's row, at the field concerned.
 */
export function MappingStep({
  file,
  reason,
  serverDetail,
  code,
  state,
  dispatch,
  issues,
  problem,
  formErrors = NO_FORM_ERRORS,
  showIssues,
  children,
}: {
  file: string;
  /** Why the mapping is asked for, in plain words (the refusal's detail or its translation). */
  reason: string | undefined;
  /** The server's own sentence when ``reason`` is a translation of it (shown folded). */
  serverDetail?: string;
  /** The code of the server's answer the step shows (for tests and styles). */
  code?: string | null;
  state: MappingState;
  dispatch: Dispatch<MappingAction>;
  issues: MappingIssues;
  problem: Problem | null;
  formErrors?: FormErrors;
  showIssues: boolean;
  /** Fields of the step besides the table (the sample rate). */
  children?: ReactNode;
}) {
  const { t, label, locale } = useI18n();
  const targets = presetTargets(state);
  const fmt = (values: (number | null)[]) => values.map((v) => (v === null ? "—" : formatNumber(v, locale))).join("; ");
  const placed = problem ? placeProblem(state, problem) : { rowKey: null, field: null };
  const allUnits = [...new Set(Object.values(UNIT_SUGGESTIONS).flat())];
  return (
    <div className="mapping" data-testid="mapping-step">
      <h3>{t("mapping.title", { file })}</h3>
      {reason && (
        <div className="mapping-reason" role="alert" data-testid="mapping-reason" data-code={code ?? problem?.code ?? ""}>
          <p>{reason}</p>
          {serverDetail && serverDetail !== reason && (
            <details>
              <summary>{t("reason.serverSays")}</summary>
              <p className="muted">{serverDetail}</p>
            </details>
          )}
        </div>
      )}
      {children}
      {state.timeKeys.length > 0 && (
        <p className="hint" data-testid="fs-from-time">
          {t("mapping.timeColumn", { keys: state.timeKeys.join(", ") })}
        </p>
      )}
      <div className="mapping-presets" data-testid="mapping-presets">
        <span>{t("mapping.presets")}</span>
        {(Object.keys(PRESETS) as PresetName[]).map((name) => (
          <button key={name} type="button" data-testid={`preset-${name}`} disabled={targets.length === 0} onClick={() => dispatch({ type: "preset", preset: name })}>
            {t(`mapping.preset.${name}`)}
          </button>
        ))}
        {targets.length > 0 && (
          <p className="hint">
            {t("mapping.presetHint", { keys: targets.map((r) => r.key).join(", ") })}
            {targets.length < 6 && targets.length !== 3 ? ` ${t("mapping.presetShort", { n: targets.length })}` : ""}
          </p>
        )}
      </div>
      <datalist id="unit-suggestions">
        {allUnits.map((u) => (
          <option key={u} value={u} />
        ))}
      </datalist>
      <div className="table-wrap">
        <table className="mapping-table">
          <colgroup>
            <col className="col-raw" />
            <col className="col-preview" />
            <col className="col-name" />
            <col className="col-quantity" />
            <col className="col-unit" />
            <col className="col-axis" />
            <col className="col-sensor" />
            <col className="col-skip" />
          </colgroup>
          <caption className="sr-only">{t("mapping.title", { file })}</caption>
          <thead>
            <tr>
              <th scope="col">{t("mapping.raw")}</th>
              <th scope="col">{t("mapping.preview")}</th>
              <th scope="col">{t("mapping.name")}</th>
              <th scope="col">{t("mapping.quantity")}</th>
              <th scope="col">{t("mapping.unit")}</th>
              <th scope="col">{t("mapping.axis")}</th>
              <th scope="col">{t("mapping.sensor")}</th>
              <th scope="col">{t("mapping.skip")}</th>
            </tr>
          </thead>
          <tbody>
            {state.rows.map((r) => {
              const own = showIssues ? (issues[r.key] ?? {}) : {};
              const refused = formErrors.rows[r.key] ?? {};
              const server = placed.rowKey === r.key ? placed.field : null;
              const msg = (field: "name" | "unit" | "quantity" | "axis" | "sensor" | "row") =>
                own[field]
                  ? t(own[field])
                  : refused[field]
                    ? t(refused[field])
                    : server === field && problem
                      ? t(fieldReasonKey(field === "row" ? null : problem.code))
                      : null;
              const rowMsg = msg("row");
              const invalid = Object.keys(own).length > 0 || Object.keys(refused).length > 0 || server !== null;
              const errId = (f: string) => `map-${r.key}-${f}-error`;
              const cell = (field: "name" | "unit" | "quantity" | "axis" | "sensor", input: ReactNode) => {
                const m = msg(field);
                return (
                  <td className={m ? "cell-invalid" : undefined}>
                    {input}
                    {m && (
                      <p className="field-error" id={errId(field)} role="alert" data-testid={`mapping-error-${r.key}`}>
                        {m}
                      </p>
                    )}
                  </td>
                );
              };
              const unitList = r.quantity && UNIT_SUGGESTIONS[r.quantity] ? `unit-suggestions-${r.quantity}` : "unit-suggestions";
              const time = isTimeRow(r);
              const values = state.preview[r.key];
              return (
                <tr key={r.key} className={`${invalid ? "row-invalid" : ""} ${r.skip ? "row-skipped" : ""} ${time ? "row-time" : ""}`} data-testid={`mapping-row-${r.key}`}>
                  <th scope="row">
                    <code>{r.key}</code>
                    {r.unresolved && !r.skip && !r.unit.trim() && <span className="badge badge-warn">{t("mapping.needsDescription")}</span>}
                    {rowMsg && (
                      <p className="field-error" role="alert" data-testid={`mapping-error-${r.key}`}>
                        {rowMsg}
                      </p>
                    )}
                  </th>
                  <td className="preview-cell" data-testid={`mapping-preview-${r.key}`} title={values ? `${t("mapping.previewOf", { key: r.key })}: ${fmt(values)}` : undefined}>
                    {values === undefined ? "" : values.length === 0 ? <span className="muted">{t("mapping.noValues")}</span> : (
                      <span className="preview-values">
                        {fmt(values.slice(0, SHOWN_VALUES))}
                        {values.length > SHOWN_VALUES ? " …" : ""}
                      </span>
                    )}
                  </td>
                  {cell(
                    "name",
                    <input
                      aria-label={t("mapping.nameOf", { key: r.key })}
                      value={r.name}
                      disabled={r.skip || time}
                      aria-invalid={msg("name") ? true : undefined}
                      aria-describedby={msg("name") ? errId("name") : undefined}
                      onChange={(e) => dispatch({ type: "set", key: r.key, field: "name", value: e.target.value })}
                    />,
                  )}
                  {cell(
                    "quantity",
                    <select
                      aria-label={t("mapping.quantityOf", { key: r.key })}
                      value={r.quantity}
                      disabled={r.skip}
                      aria-invalid={msg("quantity") ? true : undefined}
                      aria-describedby={msg("quantity") ? errId("quantity") : undefined}
                      onChange={(e) => dispatch({ type: "set", key: r.key, field: "quantity", value: e.target.value })}
                    >
                      <option value="">{t("mapping.fromUnit")}</option>
                      {MAPPING_QUANTITIES.map((q) => (
                        <option key={q} value={q}>
                          {label("quantity", q)}
                        </option>
                      ))}
                    </select>,
                  )}
                  {cell(
                    "unit",
                    <>
                      <input
                        className="input-unit"
                        aria-label={t("mapping.unitOf", { key: r.key })}
                        value={r.unit}
                        list={unitList}
                        disabled={r.skip}
                        placeholder={t("mapping.unitPlaceholder")}
                        aria-invalid={msg("unit") ? true : undefined}
                        aria-describedby={msg("unit") ? errId("unit") : undefined}
                        onChange={(e) => dispatch({ type: "set", key: r.key, field: "unit", value: e.target.value })}
                      />
                      {r.quantity && UNIT_SUGGESTIONS[r.quantity] && (
                        <datalist id={unitList}>
                          {UNIT_SUGGESTIONS[r.quantity].map((u) => (
                            <option key={u} value={u} />
                          ))}
                        </datalist>
                      )}
                    </>,
                  )}
                  {cell(
                    "axis",
                    <select
                      aria-label={t("mapping.axisOf", { key: r.key })}
                      value={r.axis}
                      disabled={r.skip || time}
                      aria-invalid={msg("axis") ? true : undefined}
                      aria-describedby={msg("axis") ? errId("axis") : undefined}
                      onChange={(e) => dispatch({ type: "set", key: r.key, field: "axis", value: e.target.value })}
                    >
                      <option value="">—</option>
                      {AXES.map((a) => (
                        <option key={a} value={a}>
                          {label("axis", a)}
                        </option>
                      ))}
                    </select>,
                  )}
                  {cell(
                    "sensor",
                    <input
                      className="input-sensor"
                      aria-label={t("mapping.sensorOf", { key: r.key })}
                      value={r.sensor}
                      disabled={r.skip || time}
                      aria-invalid={msg("sensor") ? true : undefined}
                      aria-describedby={msg("sensor") ? errId("sensor") : undefined}
                      onChange={(e) => dispatch({ type: "set", key: r.key, field: "sensor", value: e.target.value })}
                    />,
                  )}
                  <td>
                    <input
                      type="checkbox"
                      aria-label={t("mapping.skipOf", { key: r.key })}
                      checked={r.skip}
                      onChange={(e) => dispatch({ type: "skip", key: r.key, skip: e.target.checked })}
                    />
                  </td>
                </tr>
              );
            })}
          </tbody>
        </table>
      </div>
    </div>
  );
}
