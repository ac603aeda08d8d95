/**
 * The system disturbance budget of a project (``/projects/:p/budget``, ``?result=<id>``): start a
 * ``budget.analyse`` job for a scenario with its parameters and follow its progress; the results with
 * their stale and draft flags; the chosen result's pass / fail per output and metric, the server's
 * figures (stacked contributions, cumulative RMS, the speed-sweep heatmap), the ranked contribution
 * table, the allocation table (scale k_i per source) and the exports (HDF5 / CSV).
 */
import "./budget.css";
import { useEffect, useMemo, useState } from "react";
import { api, apiList, downloadUrl } from "../../api/http";
import { fieldErrors } from "../../api/problem";
import { forBrowser, type Figure } from "../../plots/figures";
import { FigureView } from "../../plots/FigureView";
import { formatDateTime, formatNumber, formatQuantity, parseNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { Link, navigate, routePath, useSearchParams, withQuery } from "../../router";
import { useSession } from "../../session";
import { Loading, NumberField, ProblemMessage, ProjectBreadcrumbs, SelectField, problemOf, useLoad } from "../../ui/common";
import { JobProgressView, useJob } from "../analysis/JobProgress";
import { VerdictBadge } from "../compliance/VerdictBadge";
import { canEditBudget } from "./access";
import { allocationTable, marginRatio, rankedContributions, readSummary, unitOf, verdictRows, type BudgetSummary } from "./summary";

type ResultRead = Awaited<ReturnType<typeof apiList<"/api/v1/projects/{project_id}/budget/results">>>[number];

export function BudgetPage({ projectId }: { projectId: string }) {
  const { t, locale } = useI18n();
  const { me } = useSession();
  const search = useSearchParams();
  const chosen = search.get("result");
  const loaded = useLoad(
    async (signal) => {
      const [project, scenarios, tfs, results] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/budget/scenarios", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/budget/transfer-functions", { path: { project_id: projectId }, signal }),
        apiList("/api/v1/projects/{project_id}/budget/results", { path: { project_id: projectId }, signal }),
      ]);
      return { project, scenarios, tfs, results };
    },
    [projectId],
  );
  const job = useJob(projectId);
  const { reload } = loaded;
  useEffect(() => {
    if (job.state.phase === "succeeded") reload();
  }, [job.state.phase, reload]);
  const finishedJob = job.state.phase === "succeeded" ? job.state.jobId : null;
  useEffect(() => {
    if (!finishedJob || !loaded.data) return;
    const done = loaded.data.results.find((r) => r.job_id === finishedJob);
    if (done && done.id !== chosen) navigate(withQuery(routePath({ name: "budget", projectId }), { result: done.id }), { replace: true });
  }, [finishedJob, loaded.data, chosen, projectId]);

  if (loaded.error) return <ProblemMessage error={loaded.error} />;
  if (!loaded.data) return <Loading />;
  const { project, scenarios, tfs, results } = loaded.data;
  const scenarioName = (id: string | null) => scenarios.find((s) => s.id === id)?.name ?? "—";
  const shown = results.find((r) => r.id === chosen) ?? results[results.length - 1] ?? null;
  const canRun = canEditBudget(me, projectId);

  return (
    <section aria-labelledby="budget-title" data-testid="budget-page">
      <ProjectBreadcrumbs projectId={projectId} projectName={project.name} items={[{ label: t("budget.title") }]} />
      <div className="page-head">
        <h1 id="budget-title">{t("budget.title")}</h1>
        <div className="page-actions">
          <Link to={routePath({ name: "budgetConfig", projectId })} data-testid="budget-config-link">
            {t("budget.config")}
          </Link>
        </div>
      </div>
      {canRun && (
        <RunForm
          scenarios={scenarios.map((s) => ({ value: s.id, label: s.name, sweep: s.sweep_points }))}
          tfs={tfs.map((x) => ({ value: x.id, label: x.name }))}
          onStart={(params) => job.start("budget.analyse", params)}
          busy={job.state.phase === "starting" || job.state.phase === "queued" || job.state.phase === "running"}
        />
      )}
      <JobProgressView state={job.state} onCancel={() => void job.cancel()} doneText={t("budget.done")} />
      <h2>{t("budget.results")}</h2>
      {results.length === 0 ? (
        <p className="muted">{t("budget.none")}</p>
      ) : (
        <table className="table budget-results" data-testid="budget-results">
          <thead>
            <tr>
              <th>{t("budget.verdict")}</th>
              <th>{t("budget.scenario")}</th>
              <th>{t("budget.result")}</th>
              <th />
            </tr>
          </thead>
          <tbody>
            {results
              .slice()
              .reverse()
              .map((r) => (
                <tr key={r.id} className={shown?.id === r.id ? "selected" : undefined}>
                  <td>
                    <VerdictBadge verdict={r.verdict} />
                    <Flags result={r} />
                  </td>
                  <td>{scenarioName(r.scenario_id)}</td>
                  <td>{formatDateTime(r.created_at, locale)}</td>
                  <td>
                    {shown?.id !== r.id && (
                      <Link to={withQuery(routePath({ name: "budget", projectId }), { result: r.id })}>{t("budget.open")}</Link>
                    )}
                  </td>
                </tr>
              ))}
          </tbody>
        </table>
      )}
      {shown && <BudgetResultView key={shown.id} projectId={projectId} result={shown} scenario={scenarioName(shown.scenario_id)} />}
    </section>
  );
}

function Flags({ result }: { result: Pick<ResultRead, "stale" | "draft"> }) {
  const { t } = useI18n();
  return (
    <>
      {result.stale && (
        <span className="flag flag-stale" title={t("budget.staleHint")} data-testid="flag-stale">
          {t("budget.stale")}
        </span>
      )}
      {result.draft && (
        <span className="flag flag-draft" title={t("budget.draftHint")} data-testid="flag-draft">
          {t("budget.draft")}
        </span>
      )}
    </>
  );
}

interface RunParams {
  scenario_id: string;
  transfer_function_id: string;
  summation: string;
  coupling: string;
  f_min_hz?: number;
  f_max_hz?: number;
}

function RunForm({
  scenarios,
  tfs,
  onStart,
  busy,
}: {
  scenarios: { value: string; label: string; sweep: number }[];
  tfs: { value: string; label: string }[];
  onStart: (p: Record<string, unknown>) => Promise<unknown>;
  busy: boolean;
}) {
  const { t } = useI18n();
  const [scenario, setScenario] = useState(scenarios[0]?.value ?? "");
  const [tf, setTf] = useState(tfs[0]?.value ?? "");
  const [summation, setSummation] = useState("power");
  const [coupling, setCoupling] = useState("none");
  const [fMin, setFMin] = useState("");
  const [fMax, setFMax] = useState("");
  const [error, setError] = useState<unknown>(null);
  if (scenarios.length === 0 || tfs.length === 0) return <p className="muted">{t("budget.needConfig")}</p>;
  const server = fieldErrors(problemOf(error));
  const bad = (text: string) => parseNumber(text) === undefined;
  const submit = async () => {
    const params: RunParams = { scenario_id: scenario, transfer_function_id: tf, summation, coupling };
    const lo = parseNumber(fMin);
    const hi = parseNumber(fMax);
    if (typeof lo === "number") params.f_min_hz = lo;
    if (typeof hi === "number") params.f_max_hz = hi;
    setError(await onStart(params as unknown as Record<string, unknown>));
  };
  const err = (k: string) => server[`params.${k}`] ?? server[k];
  return (
    <form
      className="card budget-run"
      data-testid="budget-run"
      onSubmit={(e) => {
        e.preventDefault();
        void submit();
      }}
    >
      <h2>{t("budget.run")}</h2>
      <p className="hint">{t("budget.runHint")}</p>
      <div className="form-grid">
        <SelectField
          label={t("budget.scenario")}
          name="scenario"
          value={scenario}
          onChange={setScenario}
          options={scenarios.map((s) => ({ value: s.value, label: s.sweep > 1 ? `${s.label} (${t("budget.sweepPoints", { n: s.sweep })})` : s.label }))}
          error={err("scenario_id")}
        />
        <SelectField label={t("budget.transferFunction")} name="transfer_function" value={tf} onChange={setTf} options={tfs} error={err("transfer_function_id")} />
        <SelectField
          label={t("budget.summation")}
          name="summation"
          value={summation}
          onChange={setSummation}
          options={["power", "coherent_worst"].map((v) => ({ value: v, label: t(`budget.summation.${v}` as MessageKey) }))}
          error={err("summation")}
        />
        <SelectField
          label={t("budget.coupling")}
          name="coupling"
          value={coupling}
          onChange={setCoupling}
          options={["none", "dynamic_mass"].map((v) => ({ value: v, label: t(`budget.coupling.${v}` as MessageKey) }))}
          error={err("coupling")}
        />
        <NumberField label={t("budget.fMin")} unit="Hz" name="f_min_hz" value={fMin} onChange={setFMin} hint={t("budget.bandHint")} error={bad(fMin) ? t("budget.err.number") : err("f_min_hz")} />
        <NumberField label={t("budget.fMax")} unit="Hz" name="f_max_hz" value={fMax} onChange={setFMax} error={bad(fMax) ? t("budget.err.number") : err("f_max_hz")} />
      </div>
      {error && Object.keys(server).length === 0 ? <ProblemMessage error={error} compact /> : null}
      <button type="submit" className="button-primary" disabled={busy || bad(fMin) || bad(fMax)} data-testid="budget-start">
        {t("budget.start")}
      </button>
    </form>
  );
}

function BudgetFigure({ url, title, hint, testId }: { url: string; title: string; hint: string; testId: string }) {
  const { t, lang } = useI18n();
  const figure = useLoad(
    async (signal) => {
      const res = await fetch(url, { credentials: "same-origin", signal, headers: { Accept: "application/json" } });
      if (!res.ok) throw new Error(`${res.status}`);
      return (await res.json()) as Figure;
    },
    [url, lang],
  );
  const shown = useMemo(() => (figure.data ? forBrowser(figure.data) : null), [figure.data]);
  return (
    <div className="budget-figure">
      <h3>{title}</h3>
      <p className="hint">{hint}</p>
      {figure.loading && !figure.data && <Loading />}
      <ProblemMessage error={figure.error} compact />
      <FigureView figure={shown} testId={testId} label={t("budget.figureAria", { title })} />
    </div>
  );
}

const metricText = (t: (k: MessageKey, p?: Record<string, string | number>) => string, locale: string, m: { metric: string; window_s: number | null }) =>
  `${t(`budget.metric.${m.metric}` as MessageKey)}${m.window_s != null ? ` (${formatQuantity(m.window_s, "s", locale)})` : ""}`;

export function BudgetResultView({ projectId, result, scenario }: { projectId: string; result: ResultRead; scenario: string }) {
  const { t, locale } = useI18n();
  const summary: BudgetSummary = readSummary(result.summary);
  const path = { project_id: projectId, budget_result_id: result.id };
  const figureUrl = (name: "contributions" | "cumulative" | "sweep") =>
    downloadUrl(`/api/v1/projects/{project_id}/budget/results/{budget_result_id}/figures/${name}`, path);
  const sweepGroups = summary.sweep ? Object.keys(summary.sweep.speeds_rpm[0] ?? {}) : [];
  return (
    <article className="budget-result" data-testid="budget-result" aria-labelledby="budget-result-title">
      <h2 id="budget-result-title">{t("budget.resultOf", { scenario, at: formatDateTime(result.created_at, locale) })}</h2>
      <div className="head-verdict">
        <VerdictBadge verdict={result.verdict} large testId="budget-verdict" />
        <Flags result={result} />
        <span className="muted">
          {t("budget.params", {
            summation: t(`budget.summation.${summary.summation}` as MessageKey),
            coupling: t(`budget.coupling.${summary.coupling}` as MessageKey),
          })}
        </span>
      </div>
      {result.stale && <p className="warning">{t("budget.staleHint")}</p>}
      {result.draft && <p className="warning">{t("budget.draftHint")}</p>}

      <h3>{t("budget.verdictsTitle")}</h3>
      <table className="table" data-testid="budget-verdicts">
        <thead>
          <tr>
            <th>{t("budget.output")}</th>
            <th>{t("budget.metric")}</th>
            <th className="num">{t("budget.value")}</th>
            <th className="num">{t("budget.limit")}</th>
            <th className="num">{t("budget.margin")}</th>
            <th>{t("budget.verdict")}</th>
            {summary.sweep && <th>{t("budget.worstSpeeds")}</th>}
            {summary.sweep && <th>{t("budget.everySpeed")}</th>}
          </tr>
        </thead>
        <tbody>
          {verdictRows(summary).map((m) => {
            const unit = unitOf(summary, m.output);
            return (
              <tr key={`${m.output}-${m.metric}-${m.window_s}`} data-verdict={m.verdict}>
                <td>{m.output}</td>
                <td>{metricText(t, locale, m)}</td>
                <td className="num">{formatQuantity(m.value, unit, locale, { digits: 4 })}</td>
                <td className="num">{formatQuantity(m.limit, unit, locale, { digits: 4 })}</td>
                <td className="num">{formatNumber(marginRatio(m), locale, { digits: 3 })}</td>
                <td>
                  <VerdictBadge verdict={m.verdict} />
                </td>
                {summary.sweep && (
                  <td>
                    {m.worst_speeds_rpm
                      ? Object.entries(m.worst_speeds_rpm)
                          .map(([g, v]) => `${g} ${formatQuantity(v, "rpm", locale)}`)
                          .join(", ")
                      : "—"}
                  </td>
                )}
                {summary.sweep && <td>{m.pass_at_every_speed ? t("budget.yes") : t("budget.no")}</td>}
              </tr>
            );
          })}
        </tbody>
      </table>

      <div className="budget-figures">
        <BudgetFigure url={figureUrl("contributions")} title={t("budget.contributionsTitle")} hint={t("budget.contributionsHint")} testId="budget-contributions-plot" />
        <BudgetFigure url={figureUrl("cumulative")} title={t("budget.cumulativeTitle")} hint={t("budget.cumulativeHint")} testId="budget-cumulative-plot" />
        {summary.sweep && sweepGroups.length > 0 && (
          <BudgetFigure url={figureUrl("sweep")} title={t("budget.sweepTitle")} hint={t("budget.sweepHint")} testId="budget-sweep-plot" />
        )}
      </div>

      <h3>{t("budget.rankedTitle")}</h3>
      <ContributionTable summary={summary} />
      <h3>{t("budget.allocationTitle")}</h3>
      <p className="hint">{t("budget.allocationHint")}</p>
      <AllocationTable summary={summary} />

      <h3>{t("budget.exports")}</h3>
      <ul className="budget-exports">
        <li>
          <a href={withQuery(downloadUrl("/api/v1/projects/{project_id}/budget/results/{budget_result_id}/data", path), { format: "hdf5" })} data-testid="export-hdf5" download>
            {t("budget.exportHdf5")}
          </a>
        </li>
        <li>
          <a href={withQuery(downloadUrl("/api/v1/projects/{project_id}/budget/results/{budget_result_id}/data", path), { format: "csv" })} data-testid="export-csv" download>
            {t("budget.exportCsv")}
          </a>
        </li>
      </ul>
      {summary.notes.length > 0 && (
        <>
          <h3>{t("budget.notes")}</h3>
          <ul className="muted">
            {summary.notes.map((n) => (
              <li key={n}>{n}</li>
            ))}
          </ul>
        </>
      )}
    </article>
  );
}

export function ContributionTable({ summary }: { summary: BudgetSummary }) {
  const { t, locale } = useI18n();
  return (
    <table className="table" data-testid="budget-contributions">
      <thead>
        <tr>
          <th className="num">{t("budget.rank")}</th>
          <th>{t("budget.source")}</th>
          <th>{t("budget.output")}</th>
          <th>{t("budget.metric")}</th>
          <th className="num">{t("budget.sigma")}</th>
          <th className="num">{t("budget.share")}</th>
        </tr>
      </thead>
      <tbody>
        {rankedContributions(summary).map((c) => (
          <tr key={`${c.source}-${c.output}-${c.metric}-${c.rank}`}>
            <td className="num">{c.rank}</td>
            <td>{c.source}</td>
            <td>{c.output}</td>
            <td>{t(`budget.metric.${c.metric}` as MessageKey)}</td>
            <td className="num">{formatQuantity(c.sigma, unitOf(summary, c.output), locale, { digits: 4 })}</td>
            <td className="num">{formatNumber(100 * c.share, locale, { digits: 4 })} %</td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}

export function AllocationTable({ summary }: { summary: BudgetSummary }) {
  const { t, locale } = useI18n();
  return (
    <table className="table" data-testid="budget-allocation">
      <thead>
        <tr>
          <th>{t("budget.source")}</th>
          <th>{t("budget.output")}</th>
          <th>{t("budget.metric")}</th>
          <th className="num">{t("budget.scale")}</th>
          <th className="num">{t("budget.sigma")}</th>
          <th className="num">{t("budget.allowed")}</th>
          <th>{t("budget.advice")}</th>
        </tr>
      </thead>
      <tbody>
        {allocationTable(summary).map((a) => {
          const unit = unitOf(summary, a.output);
          return (
            <tr key={`${a.source}-${a.output}-${a.metric}`} data-advice={a.advice}>
              <td>{a.source}</td>
              <td>{a.output}</td>
              <td>{t(`budget.metric.${a.metric}` as MessageKey)}</td>
              <td className="num" data-testid="allocation-scale">
                {a.scale === null ? "∞" : formatNumber(a.scale, locale, { digits: 3 })}
              </td>
              <td className="num">{formatQuantity(a.sigma, unit, locale, { digits: 4 })}</td>
              <td className="num">{formatQuantity(a.allowedSigma, unit, locale, { digits: 4 })}</td>
              <td className={`advice advice-${a.advice}`}>{t(`budget.advice.${a.advice}` as MessageKey)}</td>
            </tr>
          );
        })}
      </tbody>
    </table>
  );
}
