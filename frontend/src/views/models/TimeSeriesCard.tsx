/** The version as a time series (``GET …/time-series``): sample rate, length, random phases, speed. */
import { useMemo, useState } from "react";
import { api } from "../../api/http";
import { exportName } from "../../analysis/figures";
import { formatQuantity, parseNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { defaultSpeed, speedDependence, type Rep } from "../../models/representation";
import { timeSeriesFigure } from "../../models/timeseries";
import type { VersionRead } from "../../models/types";
import { FigureView } from "../../plots/FigureView";
import { Loading, NumberField, ProblemMessage } from "../common";
import { Card } from "./parts";

export function TimeSeriesCard({ projectId, version, modelName }: { projectId: string; version: VersionRead; modelName: string }) {
  const { t, locale } = useI18n();
  const speed = speedDependence(version.representations as Rep[]);
  const [fs, setFs] = useState("2000");
  const [duration, setDuration] = useState("1");
  const [seed, setSeed] = useState("");
  const [rpm, setRpm] = useState(speed.needed ? String(defaultSpeed(speed)) : "");
  const [result, setResult] = useState<Awaited<ReturnType<typeof evaluate>> | null>(null);
  const [error, setError] = useState<unknown>(null);
  const [busy, setBusy] = useState(false);

  async function evaluate() {
    const n = (s: string) => {
      const v = parseNumber(s);
      return typeof v === "number" ? v : undefined;
    };
    return api("get", "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/time-series", {
      path: { project_id: projectId, model_id: version.model_id, version_id: version.id },
      query: { fs_hz: n(fs) ?? 0, duration_s: n(duration) ?? 0, phase_seed: n(seed), speed_rpm: speed.needed ? n(rpm) : undefined },
    });
  }
  const figure = useMemo(
    () => (result ? timeSeriesFigure(result.axes, `${modelName} v${version.number} — ${t("timeSeries.title")}`) : null),
    [result, modelName, version.number, t],
  );
  return (
    <Card id="timeseries-title" title={t("timeSeries.title")} testId="time-series">
      <details>
        <summary>{t("timeSeries.open")}</summary>
        <form
          className="plot-controls"
          onSubmit={(e) => {
            e.preventDefault();
            setBusy(true);
            setError(null);
            evaluate()
              .then(setResult)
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
        {result && (
          <p className="hint">
            {result.axes
              .map((a) => `${a.axis}: ${a.n_samples} ${t("unit.samples")}, ${t(a.phase_source === "random" ? "timeSeries.phasesRandom" : a.phase_source === "given" ? "timeSeries.phasesGiven" : "timeSeries.phasesNone", { seed: a.phase_seed ?? "" })}`)
              .join(" · ")}{" "}
            {formatQuantity(result.fs_hz, "Hz", locale)}
          </p>
        )}
        {figure && <FigureView figure={figure} testId="version-timeseries-plot" label={t("timeSeries.aria")} />}
      </details>
      {figure && <p className="sr-only">{exportName(modelName)}</p>}
    </Card>
  );
}
