/** The segments of the axis being edited: one row of cells per segment and the row as it reads. */
import { useMemo, type Dispatch } from "react";
import { prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { EditorAction } from "./editorState";
import { coefficientUnit, displayUnit, newKey, parseEngineering, segmentSummary, type AxisForm, type SegmentRow } from "./envelopeForm";

/** A text cell of the table, with the problem of its field below it. */
function Cell({
  value,
  onChange,
  label,
  error,
  colSpan,
  testId,
  readOnly,
}: {
  value: string;
  onChange: (v: string) => void;
  label: string;
  error?: string;
  colSpan?: number;
  testId?: string;
  readOnly: boolean;
}) {
  const id = useMemo(() => `cell-${newKey()}`, []);
  return (
    <td className={error ? "cell-invalid" : undefined} colSpan={colSpan}>
      <input
        type="text"
        inputMode="decimal"
        value={value}
        aria-label={label}
        aria-invalid={error ? true : undefined}
        aria-describedby={error ? `${id}-error` : undefined}
        onChange={(e) => onChange(e.target.value)}
        data-testid={testId}
        readOnly={readOnly}
      />
      {error && (
        <p className="cell-error" id={`${id}-error`}>
          {error}
        </p>
      )}
    </td>
  );
}

export function SegmentsTable({
  axis,
  at,
  errors,
  readOnly,
  dispatch,
}: {
  axis: AxisForm;
  at: string;
  errors: Record<string, string>;
  readOnly: boolean;
  dispatch: Dispatch<EditorAction>;
}) {
  const { t } = useI18n();
  const edit = (index: number, patch: Partial<SegmentRow>) => dispatch({ type: "updateSegment", index, patch });
  const limitUnit = prettyUnit(displayUnit(axis.kind, axis.unit || "?"));
  const columns = readOnly ? 7 : 8;
  return (
    <div className="table-wrap">
      <table className="segments-table" data-testid="segments-table">
        <caption className="sr-only">{t("requirements.segmentsOf", { axis: axis.axis })}</caption>
        <colgroup>
          <col className="col-kind" />
          <col className="col-num" />
          <col className="col-p" />
          <col className="col-num" />
          <col className="col-num" />
          <col className="col-check" />
          <col className="col-check" />
          {!readOnly && <col className="col-action" />}
        </colgroup>
        <thead>
          <tr>
            <th scope="col">{t("requirements.segmentKind")}</th>
            <th scope="col">
              c <span className="unit">[{limitUnit}/Hz^p]</span>
            </th>
            <th scope="col">p</th>
            <th scope="col">
              f<sub>min</sub> <span className="unit">[Hz]</span>
            </th>
            <th scope="col">
              f<sub>max</sub> <span className="unit">[Hz]</span>
            </th>
            <th scope="col" className="check-head" title={t("requirements.includeMinHint")}>
              {t("requirements.includeMin")}
            </th>
            <th scope="col" className="check-head" title={t("requirements.includeMaxHint")}>
              {t("requirements.includeMax")}
            </th>
            {!readOnly && (
              <th scope="col">
                <span className="sr-only">{t("requirements.actions")}</span>
              </th>
            )}
          </tr>
        </thead>
        <tbody>
          {axis.segments.map((s, k) => {
            const e = (field: string) => errors[`${at}.segments.${k}.${field}`];
            const n = k + 1;
            const p = s.kind === "power_law" ? parseEngineering(s.p) : null;
            const summary = segmentSummary(s, axis.kind, axis.unit || "?");
            const rowError = errors[`${at}.segments.${k}`] ?? errors[`${at}.segments.${k}.kind`];
            return [
              <tr key={s.key} className="segment-row" data-testid="segment-row">
                <td>
                  <select
                    value={s.kind}
                    aria-label={t("requirements.segmentKindOf", { n })}
                    onChange={(ev) => dispatch({ type: "convertSegment", index: k, kind: ev.target.value as SegmentRow["kind"] })}
                    disabled={readOnly}
                  >
                    <option value="power_law">{t("requirements.kind.power_law")}</option>
                    <option value="table">{t("requirements.kind.table")}</option>
                  </select>
                </td>
                {s.kind === "power_law" ? (
                  <>
                    <Cell
                      value={s.c}
                      onChange={(v) => edit(k, { c: v })}
                      label={t("requirements.cOf", { n, unit: prettyUnit(coefficientUnit(axis.kind, axis.unit || "?", p)) })}
                      error={e("c")}
                      testId={`segment-${k}-c`}
                      readOnly={readOnly}
                    />
                    <Cell value={s.p} onChange={(v) => edit(k, { p: v })} label={t("requirements.pOf", { n })} error={e("p")} testId={`segment-${k}-p`} readOnly={readOnly} />
                    <Cell value={s.fMin} onChange={(v) => edit(k, { fMin: v })} label={t("requirements.fMinOf", { n })} error={e("f_min_hz")} testId={`segment-${k}-fmin`} readOnly={readOnly} />
                    <Cell value={s.fMax} onChange={(v) => edit(k, { fMax: v })} label={t("requirements.fMaxOf", { n })} error={e("f_max_hz")} testId={`segment-${k}-fmax`} readOnly={readOnly} />
                  </>
                ) : (
                  <>
                    <Cell
                      value={s.freqs}
                      onChange={(v) => edit(k, { freqs: v })}
                      label={t("requirements.freqsOf", { n })}
                      error={e("freq_hz")}
                      colSpan={2}
                      testId={`segment-${k}-freqs`}
                      readOnly={readOnly}
                    />
                    <Cell
                      value={s.limits}
                      onChange={(v) => edit(k, { limits: v })}
                      label={t("requirements.limitsOf", { n, unit: limitUnit })}
                      error={e("limit_values")}
                      colSpan={2}
                      testId={`segment-${k}-limits`}
                      readOnly={readOnly}
                    />
                  </>
                )}
                <td className="cell-check">
                  <input
                    type="checkbox"
                    checked={s.includeMin}
                    aria-label={t("requirements.includeMinOf", { n })}
                    onChange={(ev) => edit(k, { includeMin: ev.target.checked })}
                    disabled={readOnly}
                  />
                </td>
                <td className="cell-check">
                  <input
                    type="checkbox"
                    checked={s.includeMax}
                    aria-label={t("requirements.includeMaxOf", { n })}
                    onChange={(ev) => edit(k, { includeMax: ev.target.checked })}
                    disabled={readOnly}
                  />
                </td>
                {!readOnly && (
                  <td>
                    <button
                      type="button"
                      className="button-danger remove-segment"
                      onClick={() => dispatch({ type: "removeSegment", index: k })}
                      disabled={axis.segments.length < 2}
                      aria-label={t("requirements.removeSegmentOf", { n })}
                      title={t("requirements.removeSegmentOf", { n })}
                    >
                      ✕
                    </button>
                  </td>
                )}
              </tr>,
              <tr key={`${s.key}-reads`}>
                <td colSpan={columns} className="reads" data-testid={`segment-${k}-reads`}>
                  {rowError && <span className="cell-error">{rowError} </span>}
                  {summary
                    ? summary.kind === "power_law"
                      ? t("requirements.readsPowerLaw", { n, law: summary.law, unit: prettyUnit(summary.unit), interval: summary.interval })
                      : t("requirements.readsTable", { n, points: summary.points, unit: prettyUnit(summary.unit), interval: summary.interval })
                    : t("requirements.readsIncomplete", { n })}
                </td>
              </tr>,
            ];
          })}
        </tbody>
      </table>
    </div>
  );
}
