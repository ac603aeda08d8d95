/**
 * A compliance result (``/projects/:p/compliance/:id``): the overall verdict, a badge per axis of the
 * chosen envelope line (pass / fail / not assessable), the server's compliance figure (measured against
 * the envelope, exceeding ranges red, not-assessable bins grey) with log/linear toggles and PNG/SVG
 * export, the margin table with the worst frequencies, and its CSV (``…/compliance/{id}/table``).
 */
import "./compliance.css";
import { useMemo, useRef, useState } from "react";
import { api, downloadUrl } from "../../api/http";
import { axisScale, forBrowser, withAxisScale, type Figure, type Scale } from "../analysis/figures";
import {
  axisBadges,
  combinedVerdict,
  exceedanceParts,
  formatHz,
  formatMarginDb,
  lineNames,
  lineOf,
  quantityUnit,
  sweepOf,
  type AxisSummary,
  type LineSummary,
  type Quantity,
  type ReportSummary,
} from "./verdict";
import { formatDateTime, formatNumber, formatQuantity, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { canRunAnalysis } from "../../permissions";
import { ExportImageButtons, FigureView } from "../../plots/FigureView";
import { Link, routePath, withQuery } from "../../router";
import { useSession } from "../../session";
import { ScaleToggle } from "../analysis/controls";
import { Breadcrumbs, Loading, ProblemMessage, useLoad } from "../../ui/common";
import { VerdictBadge } from "./VerdictBadge";

/** ``narrowband RMS (Δf = 1 Hz) [N m rms]`` in the interface's language. */
export function useQuantityText(): (q: Quantity) => string {
  const { t, locale } = useI18n();
  return (q: Quantity) => {
    const name = t(`compliance.quantity.${q.kind}` as MessageKey);
    const extra = q.delta_f_hz ? ` (Δf = ${formatQuantity(q.delta_f_hz, "Hz", locale)})` : q.band ? ` (${q.band})` : "";
    return `${name}${extra} [${prettyUnit(quantityUnit(q))}]`;
  };
}

export function CompliancePage({ projectId, complianceId }: { projectId: string; complianceId: string }) {
  const { t, locale } = useI18n();
  const { me } = useSession();
  const loaded = useLoad(
    async (signal) => {
      const report = await api("get", "/api/v1/projects/{project_id}/compliance/{compliance_id}", {
        path: { project_id: projectId, compliance_id: complianceId },
        signal,
      });
      const [project, equipment] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        api("get", "/api/v1/projects/{project_id}/equipment/{equipment_id}", { path: { project_id: projectId, equipment_id: report.equipment_id }, signal }),
      ]);
      return { report, project, equipment };
    },
    [complianceId],
  );
  const [line, setLine] = useState<string | null>(null);

  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { report, project, equipment } = loaded.data;
  const summary = report.summary as ReportSummary;
  const names = lineNames(summary);
  const chosen = lineOf(summary, line);
  const subject = summary.subject ?? {};
  const subjectText =
    subject.kind === "analysis"
      ? t("compliance.subjectAnalysis", { kind: t(`analysisKind.${subject.analysis_kind ?? "spectrum"}` as MessageKey), run: subject.run ?? "" })
      : t("compliance.subjectModel", { model: subject.model_name ?? "", version: subject.version_number ?? "" });
  const requirementName = summary.requirement?.name ?? "";
  const canRun = canRunAnalysis(me, projectId, report.organisation_id);
  const again = !canRun
    ? null
    : report.subject_kind === "analysis"
      ? withQuery(routePath({ name: "complianceNew", projectId }), { analysis: report.subject_id, requirement_set: report.requirement_set_id ?? null })
      : withQuery(routePath({ name: "complianceNew", projectId }), {
          version: report.subject_id,
          model: subject.model_id ?? null,
          requirement_set: report.requirement_set_id ?? null,
        });
  const subjectLink =
    subject.kind === "analysis"
      ? routePath({ name: "analysis", projectId, analysisId: report.subject_id })
      : subject.model_id
        ? routePath({ name: "modelVersion", projectId, modelId: subject.model_id, versionId: report.subject_id })
        : null;

  return (
    <section aria-labelledby="compliance-title" data-testid="compliance-result">
      <Breadcrumbs
        items={[
          { label: t("nav.projects"), to: "/" },
          { label: project.name, to: routePath({ name: "project", projectId }) },
          { label: equipment.name, to: routePath({ name: "equipment", projectId, equipmentId: equipment.id }) },
          { label: t("compliance.results"), to: withQuery(routePath({ name: "complianceList", projectId }), { equipment: equipment.id }) },
          { label: subjectText },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="compliance-title">{t("compliance.title", { subject: subjectText, requirement: requirementName })}</h1>
          <div className="head-verdict">
            <VerdictBadge verdict={report.verdict} large testId="overall-verdict" />
            <ul className="compliance-meta">
              <li>
                <span className="label">{t("compliance.subject")}</span>
                {subjectLink ? (
                  <Link to={subjectLink} data-testid="subject-link">
                    {subjectText}
                  </Link>
                ) : (
                  subjectText
                )}
              </li>
              <li>
                <span className="label">{t("compliance.requirement")}</span>
                {report.requirement_set_id ? (
                  <Link to={routePath({ name: "requirement", projectId, requirementSetId: report.requirement_set_id })}>{requirementName}</Link>
                ) : (
                  requirementName
                )}
              </li>
              {summary.speed_rpm != null && (
                <li>
                  <span className="label">{t("compliance.speed")}</span>
                  {formatQuantity(summary.speed_rpm, "rpm", locale, { digits: 6 })}
                </li>
              )}
              {summary.speed_range_rpm && (
                <li data-testid="speed-range">
                  <span className="label">{t("compliance.speedRange")}</span>
                  {formatNumber(summary.speed_range_rpm[0], locale)}–{formatQuantity(summary.speed_range_rpm[1], "rpm", locale, { digits: 6 })}
                </li>
              )}
              {subject.kind === "analysis" && (
                <li>
                  <span className="label">{t("compliance.background")}</span>
                  {summary.background_used ? t("compliance.backgroundUsed") : t("compliance.backgroundNotUsed")}
                </li>
              )}
              <li className="muted">{t("compliance.created", { at: formatDateTime(report.created_at, locale), version: report.software_version })}</li>
            </ul>
          </div>
        </div>
        <div className="page-actions">
          {again && (
            <Link className="button" to={again} data-testid="check-again">
              {t("compliance.checkAgain")}
            </Link>
          )}
          <a
            className="button"
            href={`${downloadUrl("/api/v1/projects/{project_id}/compliance/{compliance_id}/table", { project_id: projectId, compliance_id: report.id })}?format=csv`}
            download
            data-testid="compliance-csv"
          >
            {t("compliance.csv")}
          </a>
        </div>
      </div>

      {names.length > 1 && (
        <fieldset className="toggle line-choice">
          <legend>{t("compliance.line")}</legend>
          {(summary.lines ?? []).map((l) => (
            <label key={l.line_name} className="check">
              <input type="radio" name="compliance-line" checked={chosen?.line_name === l.line_name} onChange={() => setLine(l.line_name)} />
              {l.line_name} <VerdictBadge verdict={l.verdict} />
            </label>
          ))}
        </fieldset>
      )}
      {chosen && <AxisBadges line={chosen} />}
      {chosen && summary.speed_sweep && <SpeedSweep projectId={projectId} complianceId={report.id} summary={summary} line={chosen.line_name} />}
      {chosen && <ComplianceFigure projectId={projectId} complianceId={report.id} line={chosen} filename={`compliance-${subject.run ?? report.id}-${chosen.line_name}`} />}
      <MarginTable summary={summary} />
      {(summary.notes?.length ?? 0) > 0 && (
        <section className="card" aria-labelledby="notes-title">
          <h2 id="notes-title">{t("compliance.notes")}</h2>
          <ul className="notes">
            {summary.notes!.map((n, i) => (
              <li key={i}>{n}</li>
            ))}
          </ul>
        </section>
      )}
    </section>
  );
}

function AxisBadges({ line }: { line: LineSummary }) {
  const { t, locale } = useI18n();
  const badges = axisBadges(line);
  return (
    <section className="card" aria-labelledby="axes-title">
      <div className="page-head">
        <h2 id="axes-title">{t("compliance.axesTitle", { line: line.line_name })}</h2>
        <span>
          {t("compliance.lineVerdict")} <VerdictBadge verdict={combinedVerdict(badges)} testId="line-verdict" />
        </span>
      </div>
      <ul className="axis-badges" data-testid="axis-badges">
        {badges.map((b) => (
          <li key={b.axis} className="axis-badge" data-testid="axis-badge" data-axis={b.axis} data-verdict={b.verdict}>
            <div className="axis-badge-head">
              <span className="axis-badge-name">{b.axis}</span>
              <VerdictBadge verdict={b.verdict} />
            </div>
            {b.missing ? (
              <p className="muted">{t("compliance.notMeasured")}</p>
            ) : (
              <>
                <p>
                  {t("compliance.worstShort", { margin: formatMarginDb(b.worstMarginDb, locale), freq: formatHz(b.worstFreqHz, locale) })}
                </p>
                <p className="muted">
                  {t("compliance.countsShort", {
                    pass: formatNumber(b.counts.pass, locale),
                    fail: formatNumber(b.counts.fail, locale),
                    na: formatNumber(b.counts.not_assessable, locale),
                  })}
                </p>
              </>
            )}
          </li>
        ))}
      </ul>
    </section>
  );
}

/** Margin against speed (the server's figure) and one line of text for the worst case. */
function SpeedSweep({ projectId, complianceId, summary, line }: { projectId: string; complianceId: string; summary: ReportSummary; line: string }) {
  const { t, locale } = useI18n();
  const sweep = sweepOf(summary, line);
  const figure = useLoad(
    async (signal) =>
      (await api("get", "/api/v1/projects/{project_id}/compliance/{compliance_id}/speed-figure", {
        path: { project_id: projectId, compliance_id: complianceId },
        query: { line },
        signal,
      })) as unknown as Figure,
    [complianceId, line],
  );
  const shown = useMemo(() => (figure.data ? forBrowser(figure.data) : null), [figure.data]);
  const csv = `${downloadUrl("/api/v1/projects/{project_id}/compliance/{compliance_id}/speed-sweep", { project_id: projectId, compliance_id: complianceId })}?format=csv`;
  return (
    <section className="card" aria-labelledby="speed-sweep-title" data-testid="speed-sweep">
      <div className="page-head">
        <h2 id="speed-sweep-title">{t("compliance.speedSweepTitle", { line })}</h2>
        <a className="button" href={csv} download data-testid="speed-sweep-csv">
          {t("compliance.speedSweepCsv")}
        </a>
      </div>
      <p className="hint">{t("compliance.speedSweepHint")}</p>
      <p data-testid="speed-sweep-worst">
        {sweep && sweep.worst_margin_db != null && sweep.worst_speed_rpm != null
          ? t("compliance.speedSweepWorst", {
              margin: formatMarginDb(sweep.worst_margin_db, locale),
              speed: formatQuantity(sweep.worst_speed_rpm, "rpm", locale, { digits: 5 }),
              freq: formatHz(sweep.worst_freq_hz, locale),
              axis: sweep.worst_axis ?? "",
            })
          : t("compliance.speedSweepNone")}
      </p>
      {figure.loading && !figure.data && <Loading />}
      <ProblemMessage error={figure.error} compact />
      <FigureView figure={shown} testId="speed-sweep-plot" label={t("compliance.speedSweepAria", { line })} />
    </section>
  );
}

function ComplianceFigure({ projectId, complianceId, line, filename }: { projectId: string; complianceId: string; line: LineSummary; filename: string }) {
  const { t, locale } = useI18n();
  const band = useMemo(() => {
    const bands = line.axes.map((a) => a.band_hz ?? []).filter((b) => b.length === 2);
    if (bands.length === 0) return null;
    return [Math.min(...bands.map((b) => b[0])), Math.max(...bands.map((b) => b[1]))] as [number, number];
  }, [line]);
  const [bandOnly, setBandOnly] = useState(false);
  const span = bandOnly && band ? { f_min_hz: Math.max(band[0] / 1.25, 1e-3), f_max_hz: band[1] * 1.25 } : {};
  const figure = useLoad(
    async (signal) =>
      (await api("get", "/api/v1/projects/{project_id}/compliance/{compliance_id}/figure", {
        path: { project_id: projectId, compliance_id: complianceId },
        query: { line: line.line_name, ...span },
        signal,
      })) as unknown as Figure,
    [complianceId, line.line_name, bandOnly],
  );
  const [scales, setScales] = useState<Record<"x" | "y", Scale | null>>({ x: null, y: null });
  const ref = useRef<HTMLDivElement | null>(null);
  const shown = useMemo(() => {
    if (!figure.data) return null;
    let fig = forBrowser(figure.data);
    if (scales.x) fig = withAxisScale(fig, "x", scales.x);
    if (scales.y) fig = withAxisScale(fig, "y", scales.y);
    return fig;
  }, [figure.data, scales]);
  return (
    <section className="card" aria-labelledby="figure-title">
      <h2 id="figure-title">{t("compliance.figureTitle")}</h2>
      <p className="hint">{t("compliance.figureHint")}</p>
      <div className="plot-controls">
        {figure.data && (
          <>
            <ScaleToggle label={t("plot.frequencyAxis")} value={scales.x ?? axisScale(figure.data, "x")} onChange={(s) => setScales((v) => ({ ...v, x: s }))} testId="x-scale" />
            <ScaleToggle label={t("plot.valueAxis")} value={scales.y ?? axisScale(figure.data, "y")} onChange={(s) => setScales((v) => ({ ...v, y: s }))} testId="y-scale" />
          </>
        )}
        {band && (
          <label className="check">
            <input type="checkbox" checked={bandOnly} onChange={(e) => setBandOnly(e.target.checked)} data-testid="band-only" />
            {t("compliance.bandOnly", { band: `${formatNumber(band[0], locale)}–${formatQuantity(band[1], "Hz", locale)}` })}
          </label>
        )}
        <ExportImageButtons target={ref} filename={filename} />
      </div>
      {figure.loading && !figure.data && <Loading />}
      <ProblemMessage error={figure.error} compact />
      <FigureView figure={shown} testId="compliance-plot" label={t("compliance.figureAria", { line: line.line_name })} elementRef={ref} />
    </section>
  );
}

function MarginTable({ summary }: { summary: ReportSummary }) {
  const { t, locale } = useI18n();
  const quantityText = useQuantityText();
  const lines = summary.lines ?? [];
  const several = lines.length > 1;
  const rows: { line: string; axis: AxisSummary | null; name: string }[] = lines.flatMap((l) => [
    ...l.axes.map((a) => ({ line: l.line_name, axis: a, name: a.axis })),
    ...l.missing_axes.map((name) => ({ line: l.line_name, axis: null, name })),
  ]);
  return (
    <section className="card" aria-labelledby="margins-title">
      <h2 id="margins-title">{t("compliance.marginsTitle")}</h2>
      <p className="hint">{t("compliance.marginsHint")}</p>
      <div className="table-wrap">
        <table className="margin-table" data-testid="margin-table">
          <caption className="sr-only">{t("compliance.marginsTitle")}</caption>
          <thead>
            <tr>
              {several && <th scope="col">{t("compliance.line")}</th>}
              <th scope="col">{t("compliance.axis")}</th>
              <th scope="col">{t("compliance.verdict")}</th>
              <th scope="col" className="num">
                {t("compliance.worstMargin")} [dB]
              </th>
              <th scope="col" className="num">
                {t("compliance.worstFreq")} [Hz]
              </th>
              <th scope="col">{t("compliance.quantity")}</th>
              <th scope="col" className="num">
                {t("compliance.nPass")}
              </th>
              <th scope="col" className="num">
                {t("compliance.nFail")}
              </th>
              <th scope="col" className="num">
                {t("compliance.nNotAssessable")}
              </th>
              <th scope="col">{t("compliance.exceedances")}</th>
            </tr>
          </thead>
          <tbody>
            {rows.map(({ line, axis: a, name }) => (
              <tr key={`${line}:${name}`} data-axis={name}>
                {several && <td>{line}</td>}
                <th scope="row">{name}</th>
                <td>
                  <VerdictBadge verdict={a ? a.verdict : "not_assessable"} />
                </td>
                <td className={`num ${a && (a.worst_margin_db ?? 0) < 0 ? "margin-negative" : ""}`}>{a ? formatMarginDb(a.worst_margin_db, locale) : "—"}</td>
                <td className="num">{a ? formatHz(a.worst_freq_hz, locale) : "—"}</td>
                <td className="quantity">{a ? quantityText(a.quantity) : <span className="muted">{t("compliance.notMeasured")}</span>}</td>
                <td className="num">{a ? formatNumber(a.counts.pass, locale) : "—"}</td>
                <td className="num">{a ? formatNumber(a.counts.fail, locale) : "—"}</td>
                <td className="num">{a ? formatNumber(a.counts.not_assessable, locale) : "—"}</td>
                <td>
                  {a && a.exceedances.length > 0 ? (
                    <ul className="plain-list">
                      {a.exceedances.map((e, i) => {
                        const p = exceedanceParts(e, locale);
                        return <li key={i}>{t("compliance.exceedance", { range: p.range, margin: p.worst, freq: p.at, n: e.n_points })}</li>;
                      })}
                    </ul>
                  ) : (
                    <span className="muted">{a ? t("compliance.noExceedance") : ""}</span>
                  )}
                </td>
              </tr>
            ))}
          </tbody>
        </table>
      </div>
    </section>
  );
}
