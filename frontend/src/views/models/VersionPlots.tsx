/**
 * The plots of a version: the server's figure (``GET …/versions/{v}/figure``) for each group of axes —
 * stems for line-like representations, spectra for continuous ones — in the quantity chosen, at a speed
 * for speed-dependent models, optionally with a requirement set's envelopes; log/linear and PNG/SVG.
 */
import { useMemo, useRef, useState } from "react";
import { api } from "../../api/http";
import { axisScale, exportName, forBrowser, withAxisScale, type Figure, type Scale } from "../../analysis/figures";
import { parseNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { defaultSpeed, plotGroups, speedDependence, type PlotGroup, type Quantity, type Rep } from "../../models/representation";
import type { VersionRead } from "../../models/types";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { Loading, NumberField, ProblemMessage, SelectField, useLoad } from "../common";
import { ScaleToggle } from "../analysis/controls";
import { Card } from "./parts";

export function VersionPlots({ projectId, version, modelName }: { projectId: string; version: VersionRead; modelName: string }) {
  const { t } = useI18n();
  const reps = version.representations as Rep[];
  const groups = plotGroups(reps);
  const requirementSets = useLoad(
    (signal) => api("get", "/api/v1/projects/{project_id}/requirement-sets", { path: { project_id: projectId }, signal }).catch(() => []),
    [projectId],
  );
  if (groups.length === 0) {
    return (
      <Card id="plots-title" title={t("version.plots")}>
        <p className="muted">{t("version.noPlot")}</p>
      </Card>
    );
  }
  return (
    <>
      {groups.map((g) => (
        <GroupPlot
          key={g.basis}
          projectId={projectId}
          version={version}
          modelName={modelName}
          group={g}
          onlyGroup={groups.length === 1}
          requirementSets={(requirementSets.data ?? []).map((r) => ({ id: r.id, name: r.name }))}
        />
      ))}
    </>
  );
}

function GroupPlot({
  projectId,
  version,
  modelName,
  group,
  onlyGroup,
  requirementSets,
}: {
  projectId: string;
  version: VersionRead;
  modelName: string;
  group: PlotGroup;
  onlyGroup: boolean;
  requirementSets: { id: string; name: string }[];
}) {
  const { t } = useI18n();
  const reps = version.representations as Rep[];
  const speed = speedDependence(reps.filter((r) => group.axes.includes(r.axis)));
  const [quantity, setQuantity] = useState<Quantity>(group.quantity);
  const [speedText, setSpeedText] = useState(speed.needed ? String(defaultSpeed(speed)) : "");
  const [fMaxText, setFMaxText] = useState("1000");
  const [dfText, setDfText] = useState("1");
  const [requirement, setRequirement] = useState("");
  const [applied, setApplied] = useState({ speed: speedText, fMax: fMaxText, df: dfText });
  const [scales, setScales] = useState<Record<"x" | "y", Scale | null>>({ x: null, y: null });
  const ref = useRef<HTMLDivElement | null>(null);
  const lines = quantity === "line_0p" || quantity === "line_rms";
  const speedValue = parseNumber(applied.speed);
  const fMax = parseNumber(applied.fMax);
  const df = parseNumber(applied.df);

  const figure = useLoad(
    async (signal) =>
      (await api("get", "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/figure", {
        path: { project_id: projectId, model_id: version.model_id, version_id: version.id },
        query: {
          quantity,
          axis: onlyGroup ? undefined : group.axes,
          speed_rpm: speed.needed && typeof speedValue === "number" ? speedValue : undefined,
          f_max_hz: typeof fMax === "number" ? fMax : undefined,
          delta_f_hz: !lines && typeof df === "number" ? df : undefined,
          requirement_set_id: !lines && requirement ? requirement : undefined,
        },
        signal,
      })) as unknown as Figure,
    [version.id, quantity, applied.speed, applied.fMax, applied.df, requirement],
  );
  const shown = useMemo(() => {
    if (!figure.data) return null;
    let fig = forBrowser(figure.data);
    for (const letter of ["x", "y"] as const) {
      const s = scales[letter];
      if (s) fig = withAxisScale(fig, letter, s);
    }
    return fig;
  }, [figure.data, scales]);
  const testId = group.basis === "lines" ? "version-lines-plot" : "version-spectrum-plot";
  const title = group.basis === "lines" ? t("version.linesPlot") : t("version.spectrumPlot");
  const qLabel = (q: Quantity) => t(`modelQuantity.${q}` as MessageKey);
  return (
    <Card
      id={`plot-${group.basis}-title`}
      title={title}
      testId={`plot-${group.basis}`}
      actions={<ExportImageButtons target={ref} filename={exportName(modelName, `v${version.number}`, quantity)} testId={`export-${group.basis}`} />}
    >
      <form
        className="plot-controls"
        aria-label={t("plot.display")}
        onSubmit={(e) => {
          e.preventDefault();
          setApplied({ speed: speedText, fMax: fMaxText, df: dfText });
        }}
      >
        <SelectField label={t("plot.quantity")} value={quantity} onChange={(v) => setQuantity(v as Quantity)} options={group.quantities.map((q) => ({ value: q, label: qLabel(q) }))} />
        {speed.needed && (
          <NumberField
            label={t("version.speed")}
            unit="rpm"
            value={speedText}
            onChange={setSpeedText}
            hint={speed.minRpm !== null || speed.maxRpm !== null ? t("version.speedRange", { min: Math.round(speed.minRpm ?? 0), max: Math.round(speed.maxRpm ?? 0) }) : undefined}
          />
        )}
        <NumberField label={t("version.fMax")} unit="Hz" value={fMaxText} onChange={setFMaxText} />
        {!lines && <NumberField label={t("version.deltaF")} unit="Hz" value={dfText} onChange={setDfText} />}
        <button type="submit">{t("version.apply")}</button>
        {!lines && (
          <SelectField
            label={t("version.envelopes")}
            value={requirement}
            onChange={setRequirement}
            options={[{ value: "", label: t("version.noEnvelopes") }, ...requirementSets.map((r) => ({ value: r.id, label: r.name }))]}
            data-testid="envelope-select"
          />
        )}
        {figure.data &&
          (["x", "y"] as const).map((letter) => (
            <ScaleToggle
              key={letter}
              label={letter === "x" ? t("plot.frequencyAxis") : t("plot.valueAxis")}
              value={scales[letter] ?? axisScale(figure.data!, letter)}
              onChange={(s) => setScales((x) => ({ ...x, [letter]: s }))}
              testId={`${group.basis}-${letter}-scale`}
            />
          ))}
      </form>
      <ProblemMessage error={figure.error} compact />
      {figure.loading && !figure.data && <Loading />}
      <FigureView figure={shown} testId={testId} label={t("version.plotAria", { title, axes: group.axes.join(", "), quantity: qLabel(quantity) })} elementRef={ref} />
    </Card>
  );
}
