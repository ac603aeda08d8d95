/** Beside the form: the live plot of the envelopes (the server's requirement figure) and the axis's joins. */
import type { RefObject } from "react";
import { formatNumber, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { ProblemMessage } from "../../ui/common";
import { ScaleToggle } from "../analysis/controls";
import { axisScale, type Figure } from "../../plots/figures";
import type { EditorAction, EditorState, Evaluation } from "./editorState";

export function EnvelopePlot({
  figure,
  status,
  evalProblem,
  scales,
  currentEval,
  setName,
  lineName,
  axisName,
  plotRef,
  dispatch,
}: {
  figure: Figure | null;
  status: EditorState["status"];
  evalProblem: unknown;
  scales: EditorState["scales"];
  /** The evaluation of the axis shown, if the server has answered. */
  currentEval: Evaluation["lines"][number]["axes"][number] | undefined;
  setName: string;
  lineName: string;
  axisName: string;
  plotRef: RefObject<HTMLDivElement | null>;
  dispatch: (action: EditorAction) => void;
}) {
  const { t, locale } = useI18n();
  return (
    <aside className="editor-plot" aria-label={t("requirements.plotTitle")}>
      <section className="card" aria-labelledby="plot-title">
        <h2 id="plot-title">{t("requirements.plotTitle")}</h2>
        <div className="plot-controls">
          {figure && (
            <>
              <ScaleToggle label={t("plot.frequencyAxis")} value={scales.x ?? axisScale(figure, "x")} onChange={(scale) => dispatch({ type: "setScale", axis: "x", scale })} testId="x-scale" />
              <ScaleToggle label={t("plot.valueAxis")} value={scales.y ?? axisScale(figure, "y")} onChange={(scale) => dispatch({ type: "setScale", axis: "y", scale })} testId="y-scale" />
            </>
          )}
          <ExportImageButtons target={plotRef} filename={`requirement-${(setName || "new").replace(/\s+/g, "-")}`} />
        </div>
        <p className={`plot-status ${status === "invalid" || status === "error" ? "stale" : ""}`} role="status" data-testid="plot-status" data-status={status}>
          {status === "pending" ? t("requirements.plotPending") : status === "ok" ? t("requirements.plotOk") : t("requirements.plotStale")}
        </p>
        <ProblemMessage error={evalProblem} compact />
        <FigureView figure={figure} testId="envelope-plot" label={t("requirements.plotAria", { line: lineName, axis: axisName })} elementRef={plotRef} />
        {currentEval && (
          <div className="joins" data-testid="envelope-facts">
            <p className="hint">
              {t("requirements.band", {})}: {formatNumber(currentEval.band_hz[0], locale)}–{formatNumber(currentEval.band_hz[1], locale)} Hz ·{" "}
              {currentEval.continuous ? t("requirements.continuous") : t("requirements.discontinuous")}
            </p>
            {currentEval.joins.length > 0 && (
              <table>
                <caption className="sr-only">{t("requirements.joins")}</caption>
                <thead>
                  <tr>
                    <th scope="col">{t("requirements.joinAt")} [Hz]</th>
                    <th scope="col">
                      {t("requirements.joinLimits")} [{prettyUnit(currentEval.unit)}]
                    </th>
                    <th scope="col">{t("requirements.joinOwner")}</th>
                  </tr>
                </thead>
                <tbody>
                  {currentEval.joins.map((j, i) => (
                    <tr key={i}>
                      <td className="num">
                        {formatNumber(j.freq_hz, locale)}
                        {j.gap_hz !== 0 ? ` (${t(j.gap_hz > 0 ? "requirements.gap" : "requirements.overlap", { hz: formatNumber(Math.abs(j.gap_hz), locale) })})` : ""}
                      </td>
                      <td className="num">
                        {formatNumber(j.left_limit, locale)} → {formatNumber(j.right_limit, locale)}
                      </td>
                      <td>{t(`requirements.owner.${j.owner}` as MessageKey)}</td>
                    </tr>
                  ))}
                </tbody>
              </table>
            )}
          </div>
        )}
      </section>
    </aside>
  );
}
