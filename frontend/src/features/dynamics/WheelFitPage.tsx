/**
 * A wheel-fit result (``/projects/:p/dynamics/results/:id``; ``wheel_fit`` job, App. V and issue #20): per
 * component the server's figure — the amplitudes against speed with the fitted C·Ω²·Π|G| (``view=amplitude``)
 * or the structural amplification A/(C·Ω²) against the line frequency with the fitted |G(f)|
 * (``view=amplification``) — the fitted modes with their standard uncertainties, and the harmonic table
 * with C ± u, the relative residual, the speed exponent and the flags in words.
 */
import { useMemo, useRef, useState } from "react";
import { api } from "../../api/http";
import { forBrowser, type Figure } from "../analysis/figures";
import { formatNumber, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { routePath } from "../../router";
import { Breadcrumbs, Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { fittedComponents, flagKinds, relativeUncertainty, type FittedComponent } from "./wheelFit";

type View = "amplitude" | "amplification";

export function WheelFitPage({ projectId, resultId }: { projectId: string; resultId: string }) {
  const { t } = useI18n();
  const loaded = useLoad(
    async (signal) => {
      const [project, result] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        api("get", "/api/v1/projects/{project_id}/dynamics/results/{dynamics_result_id}", {
          path: { project_id: projectId, dynamics_result_id: resultId },
          signal,
        }),
      ]);
      const equipment = result.equipment_id
        ? await api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", {
            path: { project_id: projectId, equipment_id: result.equipment_id },
            signal,
          })
        : null;
      return { project, result, equipment };
    },
    [projectId, resultId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { project, result, equipment } = loaded.data;
  if (result.kind !== "wheel_fit") return <p className="muted">{t("wheelFit.notAFit")}</p>;
  return (
    <section aria-labelledby="wheel-fit-title">
      <Breadcrumbs
        items={[
          { label: t("nav.projects"), to: "/" },
          { label: project.name, to: routePath({ name: "project", projectId }) },
          ...(equipment ? [{ label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) }] : []),
          { label: t("wheelFit.title") },
        ]}
      />
      <h1 id="wheel-fit-title">{equipment ? t("wheelFit.titleOf", { equipment: equipment.name }) : t("wheelFit.title")}</h1>
      <p className="lead">{t("wheelFit.lead")}</p>
      <WheelFit projectId={projectId} resultId={resultId} components={fittedComponents(result.summary)} />
    </section>
  );
}

function WheelFit({ projectId, resultId, components }: { projectId: string; resultId: string; components: FittedComponent[] }) {
  const { t } = useI18n();
  const [name, setName] = useState(components[0]?.name ?? "");
  const [view, setView] = useState<View>(() => ((components[0]?.modes ?? []).length ? "amplification" : "amplitude"));
  const plotRef = useRef<HTMLDivElement | null>(null);
  const component = components.find((c) => c.name === name) ?? components[0];
  const figure = useLoad(
    (signal) =>
      api("get", "/api/v1/projects/{project_id}/dynamics/results/{dynamics_result_id}/figure", {
        path: { project_id: projectId, dynamics_result_id: resultId },
        query: { component: name || undefined, view },
        signal,
      }) as unknown as Promise<Figure>,
    [resultId, name, view],
  );
  const shown = useMemo(() => (figure.data ? forBrowser(figure.data) : null), [figure.data]);
  if (!component) return <p className="muted">{t("wheelFit.noComponents")}</p>;
  return (
    <>
      <section className="card" aria-labelledby="wheel-fit-plot-title">
        <div className="page-head">
          <h2 id="wheel-fit-plot-title">{t(`wheelFit.view.${view}` as MessageKey)}</h2>
          <ExportImageButtons target={plotRef} filename={`wheel-fit-${name}-${view}`} testId="export-wheel-fit" />
        </div>
        <div className="plot-controls" role="group" aria-label={t("plot.display")}>
          <SelectField
            label={t("wheelFit.component")}
            value={name}
            onChange={setName}
            options={components.map((c) => ({ value: c.name, label: `${c.name} [${prettyUnit(c.unit)}]` }))}
            data-testid="wheel-fit-component"
          />
          <SelectField
            label={t("wheelFit.viewLabel")}
            value={view}
            onChange={(v) => setView(v as View)}
            options={(["amplification", "amplitude"] as View[]).map((v) => ({ value: v, label: t(`wheelFit.view.${v}` as MessageKey) }))}
            data-testid="wheel-fit-view"
          />
        </div>
        <ProblemMessage error={figure.error} compact />
        {!figure.data && figure.loading && <Loading />}
        <FigureView
          figure={shown}
          testId="wheel-fit-plot"
          label={t("wheelFit.plotAria", { component: name, view: t(`wheelFit.view.${view}` as MessageKey) })}
          elementRef={plotRef}
        />
        <p className="hint">{t(`wheelFit.hint.${view}` as MessageKey)}</p>
      </section>
      <ModesCard component={component} />
      <HarmonicsCard component={component} />
    </>
  );
}

function ModesCard({ component }: { component: FittedComponent }) {
  const { t, locale } = useI18n();
  const modes = component.modes ?? [];
  return (
    <section className="card" aria-labelledby="wheel-fit-modes-title">
      <h2 id="wheel-fit-modes-title">{t("wheelFit.modes", { component: component.name })}</h2>
      <p className="muted">
        {t(`wheelFit.modeModel.${component.mode_model ?? "auto"}` as MessageKey)}
        {typeof component.relative_residual === "number" &&
          ` · ${t("wheelFit.overallResidual", { value: formatNumber(component.relative_residual * 100, locale, { digits: 3 }) })}`}
      </p>
      {modes.length === 0 ? (
        <p className="muted" data-testid="wheel-fit-no-modes">{t("wheelFit.noModes")}</p>
      ) : (
        <div className="table-wrap">
          <table data-testid="wheel-fit-modes" className="table-nowrap-num">
            <thead>
              <tr>
                <th scope="col">{t("wheelFit.modeKind")}</th>
                <th scope="col" className="num">f_n [Hz]</th>
                <th scope="col" className="num">ζ</th>
                <th scope="col" className="num">I_zz/I_rr</th>
                <th scope="col">{t("wheelFit.gain")}</th>
              </tr>
            </thead>
            <tbody>
              {modes.map((m, i) => (
                <tr key={i}>
                  <th scope="row">{t(`wheelFit.modeKind.${m.kind}` as MessageKey)}</th>
                  <td className="num">{plusMinus(m.freq_hz, m.freq_standard_uncertainty_hz, locale, 5)}</td>
                  <td className="num">{plusMinus(m.damping_ratio, m.damping_standard_uncertainty, locale, 3)}</td>
                  <td className="num">{m.inertia_ratio == null ? "—" : plusMinus(m.inertia_ratio, m.inertia_ratio_standard_uncertainty, locale, 3)}</td>
                  <td>{t(`wheelFit.gain.${m.gain ?? "compliance"}` as MessageKey)}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
      <p className="hint">{t("wheelFit.uncertaintyNote")}</p>
    </section>
  );
}

function HarmonicsCard({ component }: { component: FittedComponent }) {
  const { t, locale } = useI18n();
  return (
    <section className="card" aria-labelledby="wheel-fit-harmonics-title">
      <h2 id="wheel-fit-harmonics-title">{t("wheelFit.harmonics", { component: component.name })}</h2>
      {(component.n_flagged ?? 0) > 0 && (
        <p className="notice" role="note" data-testid="wheel-fit-flag-note">
          {t("wheelFit.flaggedNote", { n: formatNumber(component.n_flagged, locale) })}
        </p>
      )}
      <div className="table-wrap">
        <table data-testid="wheel-fit-harmonics" className="table-nowrap-num">
          <thead>
            <tr>
              <th scope="col">{t("wheelFit.harmonic")}</th>
              <th scope="col" className="num">h</th>
              <th scope="col" className="num">C [{prettyUnit(component.coefficient_unit)}]</th>
              <th scope="col" className="num">{t("wheelFit.relativeU")}</th>
              <th scope="col" className="num">{t("wheelFit.residual")}</th>
              <th scope="col" className="num">{t("wheelFit.exponent")}</th>
              <th scope="col">{t("wheelFit.flag")}</th>
            </tr>
          </thead>
          <tbody>
            {component.harmonics.map((h) => {
              const kinds = flagKinds(h);
              const rel = relativeUncertainty(h.coefficient.value, h.coefficient_standard_error?.value);
              return (
                <tr key={h.label} className={h.flagged ? "row-flagged" : undefined} data-flagged={h.flagged ? "true" : "false"}>
                  <th scope="row">{h.label}</th>
                  <td className="num">{plusMinus(h.h, h.h_standard_error, locale, 5)}</td>
                  <td className="num">{plusMinus(h.coefficient.value, h.coefficient_standard_error?.value, locale, 4)}</td>
                  <td className="num">{rel === null ? "—" : `${formatNumber(rel * 100, locale, { digits: 2 })} %`}</td>
                  <td className="num">{typeof h.relative_residual === "number" ? `${formatNumber(h.relative_residual * 100, locale, { digits: 3 })} %` : "—"}</td>
                  <td className="num">{formatNumber(h.speed_exponent, locale, { digits: 3 })}</td>
                  <td title={h.flag_reason ?? undefined}>
                    {kinds.length === 0 ? t("wheelFit.flag.none") : kinds.map((k) => t(`wheelFit.flag.${k}` as MessageKey)).join("; ")}
                  </td>
                </tr>
              );
            })}
          </tbody>
        </table>
      </div>
      <p className="hint">{t("wheelFit.flagHint")}</p>
    </section>
  );
}

function plusMinus(value: number | null | undefined, u: number | null | undefined, locale: string, digits: number): string {
  const v = formatNumber(value, locale, { digits });
  return typeof u === "number" && Number.isFinite(u) ? `${v} ± ${formatNumber(u, locale, { digits: 2 })}` : v;
}
