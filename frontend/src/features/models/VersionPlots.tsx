/**
 * The plots of a version: the server's figure (``GET …/versions/{v}/figure``) for each group of axes —
 * stems for line-like representations, spectra for continuous ones — in the quantity chosen, at a speed
 * for speed-dependent models, optionally with a requirement set's envelopes; log/linear and PNG/SVG.
 * Speed spectra (a spectrum per measured speed) get their own group, drawn at a speed, and the heatmap of
 * their measured rows (``GET …/versions/{v}/speed-figure``).
 */
import { useMemo, useRef, useState } from "react";
import { api, apiList } from "../../api/http";
import { axisScale, exportName, forBrowser, withAxisScale, type Figure, type Scale } from "../../plots/figures";
import { parseNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { defaultSpeed, plotGroups, speedDependence, type PlotGroup, type Quantity, type Rep } from "./representation";
import type { VersionRead } from "./types";
import { ExportImageButtons, FigureView, type FigureEvents } from "../../plots/FigureView";
import { InteractivePlot } from "../../plots/InteractivePlot";
import { Loading, NumberField, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { ScaleToggle } from "../analysis/controls";
import { Card } from "./parts";
import { anchorChip, anchorFromClick, targetFromQuery, type ClickedPoint } from "../reviews/anchors";
import { useAnchorPicker } from "../reviews/anchorContext";
import { withMarker } from "../reviews/marker";
import { useSearchParams } from "../../router";
import type { FigureName } from "./types";
import { defaultMeasuredSpeed, mergeSpeed, speedSpectrumDependence, speedSpectrumGroup, type SpeedDependence } from "./speedSpectrum";

export function VersionPlots({ projectId, version, modelName }: { projectId: string; version: VersionRead; modelName: string }) {
  const { t } = useI18n();
  const reps = version.representations;
  const groups = plotGroups(reps);
  const speedGroup = speedSpectrumGroup(reps);
  const requirementSets = useLoad(
    (signal) => apiList("/api/v1/projects/{project_id}/requirement-sets", { path: { project_id: projectId }, signal }).catch(() => []),
    [projectId],
  );
  if (groups.length === 0 && !speedGroup) {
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
          onlyGroup={groups.length === 1 && !speedGroup}
          requirementSets={(requirementSets.data ?? []).map((r) => ({ id: r.id, name: r.name }))}
        />
      ))}
      {speedGroup && (
        <>
          <GroupPlot
            projectId={projectId}
            version={version}
            modelName={modelName}
            group={speedGroup}
            name="speed"
            onlyGroup={groups.length === 0}
            speedOf={(axes) => speedSpectrumDependence(axes)}
            firstSpeed={defaultMeasuredSpeed(reps.filter((r) => speedGroup.axes.includes(r.axis)))}
            requirementSets={(requirementSets.data ?? []).map((r) => ({ id: r.id, name: r.name }))}
          />
          <SpeedMapPlot projectId={projectId} version={version} modelName={modelName} axes={speedGroup.axes} />
        </>
      )}
    </>
  );
}

/** The rows a speed spectrum stores, one per measured speed, as the server's waterfall heatmap. */
function SpeedMapPlot({ projectId, version, modelName, axes }: { projectId: string; version: VersionRead; modelName: string; axes: string[] }) {
  const { t } = useI18n();
  const [axis, setAxis] = useState(axes[0]);
  const ref = useRef<HTMLDivElement | null>(null);
  const figure = useLoad(
    async (signal) =>
      (await api("get", "/api/v1/projects/{project_id}/models/{model_id}/versions/{version_id}/speed-figure", {
        path: { project_id: projectId, model_id: version.model_id, version_id: version.id },
        query: { axis },
        signal,
      })) as unknown as Figure,
    [version.id, axis],
  );
  const shown = useMemo(() => (figure.data ? forBrowser(figure.data) : null), [figure.data]);
  const title = t("version.speedMap");
  return (
    <Card
      id="plot-speed-map-title"
      title={title}
      testId="plot-speed-map"
      actions={<ExportImageButtons target={ref} filename={exportName(modelName, `v${version.number}`, `${axis}-per-speed`)} testId="export-speed-map" />}
    >
      <p className="hint">{t("version.speedMapHint")}</p>
      {axes.length > 1 && (
        <form className="plot-controls" aria-label={t("plot.display")} onSubmit={(e) => e.preventDefault()}>
          <SelectField label={t("version.axis")} value={axis} onChange={setAxis} options={axes.map((a) => ({ value: a, label: a }))} />
        </form>
      )}
      <ProblemMessage error={figure.error} compact />
      {figure.loading && !figure.data && <Loading />}
      <FigureView figure={shown} testId="version-speed-map" label={t("version.plotAria", { title, axes: axis, quantity: t("version.speedMapQuantity") })} elementRef={ref} />
    </Card>
  );
}

function GroupPlot({
  projectId,
  version,
  modelName,
  group,
  name = group.basis,
  onlyGroup,
  speedOf,
  firstSpeed = null,
  requirementSets,
}: {
  projectId: string;
  version: VersionRead;
  modelName: string;
  group: PlotGroup;
  /** What the ids and test ids are named after (default the basis). */
  name?: string;
  onlyGroup: boolean;
  /** The speed dependence of kinds the generic ``speedDependence`` does not know (speed spectra). */
  speedOf?: (reps: Rep[]) => SpeedDependence;
  /** The speed to show first (default the middle of the range). */
  firstSpeed?: number | null;
  requirementSets: { id: string; name: string }[];
}) {
  const { t } = useI18n();
  const reps = version.representations;
  const mine = reps.filter((r) => group.axes.includes(r.axis));
  const speed = speedOf ? mergeSpeed(speedDependence(mine), speedOf(mine)) : speedDependence(mine);
  const [quantity, setQuantity] = useState<Quantity>(group.quantity);
  const [speedText, setSpeedText] = useState(speed.needed ? String(firstSpeed ?? defaultSpeed(speed)) : "");
  const [fMaxText, setFMaxText] = useState("1000");
  const [dfText, setDfText] = useState("1");
  const [requirement, setRequirement] = useState("");
  const [applied, setApplied] = useState({ speed: speedText, fMax: fMaxText, df: dfText });
  const [scales, setScales] = useState<Record<"x" | "y", Scale | null>>({ x: null, y: null });
  const ref = useRef<HTMLDivElement | null>(null);
  const lines = quantity === "line_0p" || quantity === "line_rms";
  const figureName: FigureName = name === "speed" ? "speed" : group.basis === "lines" ? "lines" : "spectrum";
  const picker = useAnchorPicker();
  const [commenting, setCommenting] = useState(false);
  const query = useSearchParams();
  const target = targetFromQuery(query);
  const isTarget = target !== null && (target.figure ? target.figure === figureName : target.axis !== null && group.axes.includes(target.axis));
  const targetKey = isTarget ? query.toString() : "";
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
    if (isTarget && target) fig = withMarker(fig, target);
    return fig;
    // eslint-disable-next-line react-hooks/exhaustive-deps -- the target is read from targetKey (the query)
  }, [figure.data, scales, targetKey]);
  const testId = name === "speed" ? "version-speed-plot" : group.basis === "lines" ? "version-lines-plot" : "version-spectrum-plot";
  const title = name === "speed" ? t("version.speedSpectrumPlot") : group.basis === "lines" ? t("version.linesPlot") : t("version.spectrumPlot");
  const qLabel = (q: Quantity) => t(`modelQuantity.${q}` as MessageKey);
  const plotLabel = t("version.plotAria", { title, axes: group.axes.join(", "), quantity: qLabel(quantity) });
  // in comment mode a click anchors a comment at the clicked point (the plot tools' own clicks still run)
  const commentEvents: FigureEvents = {
    onClick: (e) => {
      if (!commenting || !picker.enabled) return;
      const points = (e.points as ClickedPoint[] | undefined) ?? [];
      const anchor = points.length ? anchorFromClick(figureName, points[0], group.axes) : null;
      if (anchor) {
        setCommenting(false);
        picker.pick(anchor);
      }
    },
  };
  return (
    <Card
      id={`plot-${name}-title`}
      title={title}
      testId={`plot-${name}`}
      actions={<ExportImageButtons target={ref} filename={exportName(modelName, `v${version.number}`, quantity)} testId={`export-${name}`} />}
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
          // a spectrum's value axis (linear, log, dB) is InteractivePlot's; a line table's stems stay lin/log
          (lines ? (["x", "y"] as const) : (["x"] as const)).map((letter) => (
            <ScaleToggle
              key={letter}
              label={letter === "x" ? t("plot.frequencyAxis") : t("plot.valueAxis")}
              value={scales[letter] ?? axisScale(figure.data!, letter)}
              onChange={(s) => setScales((x) => ({ ...x, [letter]: s }))}
              testId={`${name}-${letter}-scale`}
            />
          ))}
      </form>
      {picker.enabled && (
        <p className="plot-comment-mode">
          <button type="button" aria-pressed={commenting} onClick={() => setCommenting((c) => !c)} data-testid={`comment-mode-${name}`}>
            {t("anchor.commentMode")}
          </button>{" "}
          {commenting && <span className="hint">{t("anchor.commentModeOn")}</span>}
        </p>
      )}
      {isTarget && target && (
        <p className="hint anchor-mark" data-anchor-target="true" data-testid={`anchor-mark-${name}`}>
          {t("anchor.marked", {
            where: anchorChip(
              target.fHz !== null
                ? { kind: "line", axis: target.axis, freq_hz: target.fHz }
                : target.fMinHz !== null
                  ? { kind: "frequency_range", axis: target.axis, f_min_hz: target.fMinHz, f_max_hz: target.fMaxHz }
                  : { kind: "axis", axis: target.axis },
              { line: t("anchor.line"), section: t("anchor.section") },
            ) ?? "",
          })}
        </p>
      )}
      <ProblemMessage error={figure.error} compact />
      {figure.loading && !figure.data && <Loading />}
      {lines ? (
        <FigureView figure={shown} testId={testId} label={plotLabel} elementRef={ref} events={commentEvents} />
      ) : (
        <InteractivePlot figure={shown} testId={testId} label={plotLabel} elementRef={ref} events={commentEvents} />
      )}
    </Card>
  );
}
