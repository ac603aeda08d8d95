/**
 * The version as a time series: sample rate, length, random phases, speed. The figure is the server's
 * (``GET …/time-series/figure``: the standard time-series figure, one row per unit, min/max envelopes
 * decimated on the server to two points per pixel column); the page draws it with FigureView and states
 * the evaluation's samples and phases from its ``layout.meta``.
 */
import { useMemo, useRef, useState } from "react";
import { api } from "../../api/http";
import { exportName, forBrowser, type Figure } from "../../plots/figures";
import { formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { defaultSpeed, speedDependence } from "./representation";
import { timeSeriesQuery, timeSeriesSummary } from "./timeseries";
import type { VersionRead } from "./types";
import { FigureView } from "../../plots/FigureView";
import { maxPointsFor } from "../../plots/timeseries";
import { Loading, NumberField, ProblemMessage } from "../../ui/common";
import { Card } from "./parts";
import { defaultMeasuredSpeed, mergeSpeed, speedSpectrumDependence } from "./speedSpectrum";

export function TimeSeriesCard({ projectId, version, modelName }: { projectId: string; version: VersionRead; modelName: string }) {
  const { t, locale } = useI18n();
  const reps = version.representations;
  const speed = mergeSpeed(speedDependence(reps), speedSpectrumDependence(reps));
  const [fs, setFs] = useState("2000");
  const [duration, setDuration] = useState("1");
  const [seed, setSeed] = useState("");
  const [rpm, setRpm] = useState(speed.needed ? String(defaultMeasuredSpeed(reps) ?? defaultSpeed(speed)) : "");
  const [figure, setFigure] = useState<Figure | null>(null);
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);
  const formRef = useRef<HTMLFormElement | null>(null);

  async function evaluate(): Promise<Figure> {
    const figure = await api("get", "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/time-series/figure", {
      path: { project_id: projectId, model_id: version.model_id, version_id: version.id },
      // two points (a bucket's min and max) per pixel column of the plot, which is as wide as the form
      query: timeSeriesQuery({ fs, duration, seed, rpm }, speed.needed, maxPointsFor(formRef.current?.clientWidth ?? 0)),
    });
    return forBrowser(figure as unknown as Figure);
  }
  const summary = useMemo(() => (figure ? timeSeriesSummary(figure) : null), [figure]);
  return (
    <Card id="timeseries-title" title={t("timeSeries.title")} testId="time-series">
      <details>
        <summary>{t("timeSeries.open")}</summary>
        <form
          ref={formRef}
          className="plot-controls"
          onSubmit={(e) => {
            e.preventDefault();
            setBusy(true);
            setError(null);
            evaluate()
              .then(setFigure)
              .catch(setError)
              .finally(() => setBusy(false));
          }}
        >
          <NumberField label={t("timeSeries.fs")} unit="Hz" value={fs} onChange={setFs} />
          <NumberField label={t("timeSeries.duration")} unit="s" value={duration} onChange={setDuration} />
          <NumberField label={t("timeSeries.seed")} value={seed} onChange={setSeed} hint={t("timeSeries.seedHint")} />
          {speed.needed && <NumberField label={t("version.speed")} unit="rpm" value={rpm} onChange={setRpm} />}
          <button type="submit" className="button-primary" disabled={busy}>
            {t("timeSeries.evaluate")}
          </button>
        </form>
        <ProblemMessage error={error} compact />
        {busy && <Loading />}
        {summary && (
          <p className="hint" data-testid="time-series-summary">
            {summary.axes
              .map((a) => `${a.axis}: ${a.n_samples} ${t("unit.samples")}, ${t(a.phase_source === "random" ? "timeSeries.phasesRandom" : a.phase_source === "given" ? "timeSeries.phasesGiven" : "timeSeries.phasesNone", { seed: a.phase_seed ?? "" })}`)
              .join(" · ")}{" "}
            {summary.fsHz !== null && formatQuantity(summary.fsHz, "Hz", locale)}
          </p>
        )}
        {figure && <FigureView figure={figure} testId="version-timeseries-plot" label={t("timeSeries.aria")} />}
      </details>
      {figure && <p className="sr-only">{exportName(modelName)}</p>}
    </Card>
  );
}
