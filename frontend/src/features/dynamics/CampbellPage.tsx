/**
 * The Campbell diagram of a wheel (``/projects/:p/equipment/:e/campbell``): the App. V structure
 * (rotor mass, radial and rocking stiffness and damping, I_rr, I_zz — the inertias pre-filled from the
 * equipment), the speed range and the harmonic rays h, sent to ``POST …/dynamics/campbell``; the server's
 * figure (whirl branches, radial mode, rays, crossings) and the crossing speeds (closed forms of
 * eqs. V-21 / V-2 and the roots on the grid), with PNG/SVG and CSV export. The form lives in the query.
 */
import "../compliance/compliance.css";
import { useEffect, useMemo, useRef, useState, type FormEvent } from "react";
import { api } from "../../api/http";
import { ApiError, fieldErrors } from "../../api/problem";
import type { EquipmentRead, WheelProperties } from "../../api/types";
import { axisScale, forBrowser, withAxisScale, type Figure, type Scale } from "../analysis/figures";
import { formatNumber, formatQuantity } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { navigate, routePath, useSearchParams, withQuery } from "../../router";
import { ScaleToggle } from "../analysis/controls";
import { Breadcrumbs, Loading, NumberField, ProblemMessage, SelectField, TextField, useLoad } from "../../ui/common";
import {
  SPEED_UNITS,
  STRUCTURE_FIELDS,
  campbellBody,
  campbellQuery,
  crossingsCsv,
  initialCampbellForm,
  type CampbellForm,
  type CampbellProblem,
  type Crossing,
  type SpeedUnit,
} from "./campbell";
import { FittedModesPicker } from "./FittedModesPicker";
import { keepInQuery } from "./keepInQuery";
import { fittedModeCount, modeBody, modeChoiceFromQuery, modeChoiceQuery, type ModeChoice } from "./wheelFit";

export function CampbellPage({ projectId, equipmentId }: { projectId: string; equipmentId: string }) {
  const loaded = useLoad(
    async (signal) => {
      const [project, equipment] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: equipmentId }, signal }),
      ]);
      return { project, equipment };
    },
    [equipmentId],
  );
  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  return <Campbell projectId={projectId} projectName={loaded.data.project.name} equipment={loaded.data.equipment} />;
}

type Result = { crossings: (Crossing & { closed_form: string })[]; figure: Record<string, unknown> | null; radial_hz: number };

function Campbell({ projectId, projectName, equipment }: { projectId: string; projectName: string; equipment: EquipmentRead }) {
  const { t, locale } = useI18n();
  const search = useSearchParams();
  const wheel = equipment.properties && (equipment.properties as { kind?: string }).kind === "wheel" ? (equipment.properties as WheelProperties) : null;
  const [form, setForm] = useState<CampbellForm>(() => initialCampbellForm(wheel, search));
  const [problems, setProblems] = useState<Record<string, CampbellProblem>>({});
  const [server, setServer] = useState<Record<string, string>>({});
  const [error, setError] = useState<unknown>(null);
  const [result, setResult] = useState<Result | null>(null);
  const [busy, setBusy] = useState(false);
  const [scales, setScales] = useState<Record<"x" | "y", Scale | null>>({ x: null, y: null });
  const [modes, setModes] = useState<ModeChoice>(() => modeChoiceFromQuery(search));
  const formRef = useRef<HTMLFormElement>(null);
  const plotRef = useRef<HTMLDivElement | null>(null);
  const path = routePath({ name: "campbell", projectId, equipmentId: equipment.id });

  const draw = async (f: CampbellForm, m: ModeChoice = modes) => {
    const { body, problems: found } = campbellBody(f);
    setProblems(found);
    setServer({});
    setError(null);
    if (!body) {
      window.setTimeout(() => formRef.current?.querySelector<HTMLElement>("[aria-invalid=true]")?.focus(), 0);
      return;
    }
    setBusy(true);
    try {
      const r = await api("post", "/api/v1/projects/{project_id}/dynamics/campbell", {
        path: { project_id: projectId },
        // the generated type marks the server's defaults as required; they are left out on purpose
        body: { ...body, ...modeBody(m) } as never,
      });
      setResult(r as Result);
    } catch (e) {
      setError(e);
      if (e instanceof ApiError) setServer(fieldErrors(e.problem));
      window.setTimeout(() => formRef.current?.querySelector<HTMLElement>("[aria-invalid=true]")?.focus(), 0);
    } finally {
      setBusy(false);
    }
  };

  // A linked diagram (all fields in the query) is drawn on arrival.
  useEffect(() => {
    if (campbellBody(form).body && search.get("rotor_mass_kg")) void draw(form);
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);

  const submit = (e: FormEvent) => {
    e.preventDefault();
    navigate(withQuery(path, { ...campbellQuery(form), ...modeChoiceQuery(modes) }), { replace: true });
    void draw(form);
  };
  // "show fitted modes from …": the server draws the diagram again with that fit's modes
  const pickModes = (choice: ModeChoice) => {
    setModes(choice);
    keepInQuery(choice);
    if (result) void draw(form, choice);
  };

  const text = (key: string) => (problems[key] ? t(`campbell.problem.${problems[key]}` as MessageKey) : server[key]);
  const figure = useMemo(() => {
    const raw = result?.figure as unknown as Figure | null | undefined;
    if (!raw) return null;
    let fig = forBrowser(raw);
    if (scales.x) fig = withAxisScale(fig, "x", scales.x);
    if (scales.y) fig = withAxisScale(fig, "y", scales.y);
    return fig;
  }, [result, scales]);
  const csvHref = useMemo(
    () => (result ? `data:text/csv;charset=utf-8,${encodeURIComponent(crossingsCsv(result.crossings))}` : null),
    [result],
  );
  const setStructure = (name: string, v: string) => setForm((f) => ({ ...f, structure: { ...f.structure, [name]: v } }));

  return (
    <section aria-labelledby="campbell-title">
      <Breadcrumbs
        items={[
          { label: t("nav.projects"), to: "/" },
          { label: projectName, to: routePath({ name: "project", projectId }) },
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: t("campbell.title") },
        ]}
      />
      <h1 id="campbell-title">{t("campbell.titleOf", { equipment: equipment.name })}</h1>
      <p className="lead">{t("campbell.lead")}</p>
      <div className="campbell-layout">
        <form ref={formRef} className="form card campbell-form" onSubmit={submit} noValidate data-testid="campbell-form">
          <fieldset>
            <legend>{t("campbell.structure")}</legend>
            {STRUCTURE_FIELDS.map((f) => (
              <NumberField
                key={f.name}
                label={t(`campbell.field.${f.name}` as MessageKey)}
                unit={f.unit}
                value={form.structure[f.name]}
                onChange={(v) => setStructure(f.name, v)}
                error={text(`structure.${f.name}`)}
                hint={f.optional ? t("campbell.optional") : undefined}
              />
            ))}
            {wheel && <p className="hint">{t("campbell.fromEquipment")}</p>}
          </fieldset>
          <fieldset>
            <legend>{t("campbell.speeds")}</legend>
            <div className="grid grid-2">
              <NumberField label={t("campbell.speedMin")} unit="rpm" value={form.speedMinRpm} onChange={(v) => setForm((f) => ({ ...f, speedMinRpm: v }))} error={text("speed_min_rpm") ?? text("_")} />
              <NumberField label={t("campbell.speedMax")} unit="rpm" value={form.speedMaxRpm} onChange={(v) => setForm((f) => ({ ...f, speedMaxRpm: v }))} error={text("speed_max_rpm")} />
              <NumberField label={t("campbell.nSpeeds")} value={form.nSpeeds} onChange={(v) => setForm((f) => ({ ...f, nSpeeds: v }))} error={text("n_speeds")} />
              <SelectField
                label={t("campbell.speedUnit")}
                value={form.speedUnit}
                onChange={(v) => setForm((f) => ({ ...f, speedUnit: v as SpeedUnit }))}
                options={SPEED_UNITS.map((u) => ({ value: u, label: u }))}
              />
            </div>
            <TextField label={t("campbell.harmonics")} value={form.harmonics} onChange={(v) => setForm((f) => ({ ...f, harmonics: v }))} hint={t("campbell.harmonicsHint")} error={text("harmonics")} />
          </fieldset>
          <ProblemMessage error={error} compact />
          <div className="actions">
            <button type="submit" className="button-primary" disabled={busy} data-testid="draw-campbell">
              {t("campbell.draw")}
            </button>
          </div>
        </form>
        <div>
          <section className="card" aria-labelledby="campbell-plot-title">
            <h2 id="campbell-plot-title">{t("campbell.plotTitle")}</h2>
            {!result && <p className="muted">{t("campbell.empty")}</p>}
            {figure && (
              <div className="plot-controls">
                <ScaleToggle label={t("campbell.speedAxis")} value={scales.x ?? axisScale(figure, "x")} onChange={(s) => setScales((v) => ({ ...v, x: s }))} testId="x-scale" />
                <ScaleToggle label={t("plot.frequencyAxis")} value={scales.y ?? axisScale(figure, "y")} onChange={(s) => setScales((v) => ({ ...v, y: s }))} testId="y-scale" />
                <ExportImageButtons target={plotRef} filename={`campbell-${equipment.name.replace(/\s+/g, "-")}`} />
              </div>
            )}
            <FittedModesPicker projectId={projectId} equipmentId={equipment.id} value={modes} onChange={pickModes} />
            {modes.fitId && figure && (
              <p className="hint" data-testid="fitted-modes-shown">
                {t("modes.drawn", { n: formatNumber(fittedModeCount(figure), locale) })}
              </p>
            )}
            <FigureView figure={figure} testId="campbell-plot" label={t("campbell.plotAria", { equipment: equipment.name })} elementRef={plotRef} />
          </section>
          {result && (
            <section className="card" aria-labelledby="crossings-title">
              <div className="page-head">
                <h2 id="crossings-title">{t("campbell.crossings")}</h2>
                {csvHref && (
                  <a className="button" href={csvHref} download={`campbell-crossings-${equipment.name.replace(/\s+/g, "-")}.csv`} data-testid="crossings-csv">
                    {t("export.csv")}
                  </a>
                )}
              </div>
              <p className="hint">{t("campbell.crossingsHint", { radial: formatQuantity(result.radial_hz, "Hz", locale) })}</p>
              <div className="table-wrap">
                <table data-testid="crossings-table">
                  <thead>
                    <tr>
                      <th scope="col" className="num">h</th>
                      <th scope="col">{t("campbell.branch")}</th>
                      <th scope="col" className="num">{t("campbell.speedClosed")} [rpm]</th>
                      <th scope="col" className="num">{t("campbell.speedNumerical")} [rpm]</th>
                      <th scope="col" className="num">{t("campbell.frequency")} [Hz]</th>
                      <th scope="col">{t("campbell.inRange")}</th>
                    </tr>
                  </thead>
                  <tbody>
                    {result.crossings.map((c, i) => (
                      <tr key={i} className={c.in_range ? undefined : "row-muted"}>
                        <td className="num">{formatNumber(c.h, locale)}N</td>
                        <td title={c.closed_form}>{t(`campbell.branch.${c.branch}` as MessageKey)}</td>
                        <td className="num">{formatNumber(c.speed_rpm, locale, { digits: 6 })}</td>
                        <td className="num">{formatNumber(c.speed_numerical_rpm, locale, { digits: 6 })}</td>
                        <td className="num">{formatNumber(c.freq_hz, locale, { digits: 5 })}</td>
                        <td>{c.in_range ? t("common.yes") : t("common.no")}</td>
                      </tr>
                    ))}
                  </tbody>
                </table>
              </div>
            </section>
          )}
        </div>
      </div>
    </section>
  );
}
