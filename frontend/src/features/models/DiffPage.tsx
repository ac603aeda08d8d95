/**
 * Two versions of a model compared (``/projects/:p/models/:m/diff?from=&to=``): conditions, per axis the
 * kind and scalar changes and the line table's added / removed / changed lines, the overlay figure of both
 * (``…/diff/figure``), and the description document's text as a unified diff (+ green, − red).
 */
import { useMemo } from "react";
import { api, apiList } from "../../api/http";
import { forBrowser } from "../../plots/figures";
import { formatNumber } from "../../format/units";
import { isMessageKey, useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { diff as fetchDiff, diffFigure } from "./api";
import { SECTION_MARKS } from "../reviews/anchors";
import { changeRows, diffStats, hasChanges, lineCounts, lineRows, parseUnifiedDiff } from "./diff";
import type { AxisDiff, SectionName } from "./types";
import { FigureView } from "../../plots/FigureView";
import { navigate, routePath, useSearchParams, withQuery } from "../../router";
import { ProjectBreadcrumbs, Loading, ProblemMessage, SelectField, useLoad } from "../../ui/common";
import { Card } from "./parts";

export function DiffPage({ projectId, modelId }: { projectId: string; modelId: string }) {
  const { t, label } = useI18n();
  const search = useSearchParams();
  const base = useLoad(
    async (signal) => {
      const [model, versions, project] = await Promise.all([
        api("get", "/api/v1/projects/{project_id}/models/{model_id}", { path: { project_id: projectId, model_id: modelId }, signal }),
        apiList("/api/v1/projects/{project_id}/models/{model_id}/versions", { path: { project_id: projectId, model_id: modelId }, signal }),
        api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }),
      ]);
      return { model, versions: [...versions].sort((a, b) => b.number - a.number), project };
    },
    [modelId],
  );
  const versions = base.data?.versions ?? [];
  const to = search.get("to") ?? versions[0]?.id ?? "";
  const toNumber = versions.find((v) => v.id === to)?.number;
  const from = search.get("from") ?? versions.find((v) => toNumber !== undefined && v.number < toNumber)?.id ?? "";
  const ids = { project_id: projectId, model_id: modelId, version_id: to };
  const ready = Boolean(from && to && from !== to);
  const result = useLoad((signal) => (ready ? fetchDiff(ids, from, signal) : Promise.resolve(null)), [from, to, ready]);
  const figure = useLoad((signal) => (ready ? diffFigure(ids, from, signal) : Promise.resolve(null)), [from, to, ready]);
  const shownFigure = useMemo(() => (figure.data ? forBrowser(figure.data) : null), [figure.data]);

  if (base.error) return <ProblemMessage error={base.error} />;
  if (!base.data) return <Loading />;
  const { model, project } = base.data;
  const options = versions.map((v) => ({ value: v.id, label: `v${v.number} (${label("versionState", v.state)})` }));
  const go = (next: { from?: string; to?: string }) => navigate(withQuery(routePath({ name: "modelDiff", projectId, modelId }), { from, to, ...next }), { replace: true });
  const d = result.data;
  return (
    <section aria-labelledby="diff-title" data-testid="diff-page">
      <ProjectBreadcrumbs
        projectId={projectId}
        projectName={project.name}
        items={[
          { label: model.name, to: routePath({ name: "model", projectId, modelId }) },
          { label: t("diff.title") },
        ]}
      />
      <div className="page-head">
        <h1 id="diff-title">{d ? t("diff.heading", { model: model.name, from: d.from.number, to: d.to.number }) : t("diff.title")}</h1>
      </div>
      <div className="plot-controls" role="group" aria-label={t("diff.pick")}>
        <SelectField label={t("diff.from")} value={from} onChange={(v) => go({ from: v })} options={options} />
        <SelectField label={t("diff.to")} value={to} onChange={(v) => go({ to: v })} options={options} />
      </div>
      {!ready && <p className="muted">{t("diff.pickTwo")}</p>}
      <ProblemMessage error={result.error} />
      {result.loading && !d && ready && <Loading />}
      {d && !hasChanges(d) && (
        <p className="notice" data-testid="no-differences">
          {t("diff.none")}
        </p>
      )}
      {d && (
        <>
          <Card id="diff-conditions-title" title={t("version.conditions")} testId="diff-conditions">
            <ChangeTable changes={changeRows(d.conditions)} />
          </Card>
          {d.axes
            .filter((a) => !isUnchanged(a))
            .map((a) => (
              <AxisCard key={a.axis} axis={a} />
            ))}
          {d.axes.some(isUnchanged) && (
            <p className="muted" data-testid="diff-unchanged-axes">
              {t("diff.unchangedAxes", { axes: d.axes.filter(isUnchanged).map((a) => a.axis).join(", ") })}
            </p>
          )}
          <Card id="diff-figure-title" title={t("diff.overlay")} testId="diff-overlay">
            <ProblemMessage error={figure.error} compact />
            {figure.loading && !figure.data && <Loading />}
            <FigureView figure={shownFigure} testId="diff-plot" label={t("diff.overlayAria", { from: d.from.number, to: d.to.number })} />
          </Card>
          <Card id="diff-document-title" title={t("diff.document")} testId="diff-document">
            {d.document.length === 0 && <p className="muted">{t("diff.noDocument")}</p>}
            {d.document.map((s) => (
              <DocumentDiff key={s.section} section={s.section} text={s.diff} />
            ))}
          </Card>
        </>
      )}
    </section>
  );
}

function isUnchanged(a: AxisDiff): boolean {
  return a.status === "unchanged" && a.fields.length === 0 && !(a.changed_arrays ?? []).length && lineRows(a.lines).length === 0;
}

function ChangeTable({ changes }: { changes: { field: string; old: string; new: string }[] }) {
  const { t } = useI18n();
  if (changes.length === 0) return <p className="muted">{t("diff.unchanged")}</p>;
  return (
    <div className="table-wrap">
      <table className="change-table">
        <thead>
          <tr>
            <th scope="col">{t("diff.field")}</th>
            <th scope="col">{t("diff.old")}</th>
            <th scope="col">{t("diff.new")}</th>
          </tr>
        </thead>
        <tbody>
          {changes.map((c) => (
            <tr key={c.field}>
              <th scope="row">
                <code>{c.field}</code>
              </th>
              <td className="diff-old">{c.old}</td>
              <td className="diff-new">{c.new}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}

function AxisCard({ axis: a }: { axis: AxisDiff }) {
  const { t, label, locale } = useI18n();
  const rows = lineRows(a.lines);
  const counts = lineCounts(a.lines);
  const n = (v: number | null, digits = 7) => formatNumber(v, locale, { digits });
  return (
    <Card
      id={`diff-axis-${a.axis}`}
      title={
        <>
          {a.axis} <span className={`diff-status diff-status-${a.status}`}>{t(`diff.status.${a.status}` as MessageKey)}</span>
        </>
      }
      testId={`diff-axis-${a.axis}`}
    >
      <p className="muted">
        {a.kind_old === a.kind_new ? label("repKind", a.kind_new ?? "") : `${label("repKind", a.kind_old ?? "")} → ${label("repKind", a.kind_new ?? "")}`}
        {a.lines && ` · ${t("diff.lineCounts", counts)}`}
      </p>
      {a.fields.length > 0 && <ChangeTable changes={changeRows(a.fields)} />}
      {a.changed_arrays && a.changed_arrays.length > 0 && (
        <p className="muted">
          {t("diff.changedArrays")} {a.changed_arrays.map((f) => <code key={f} className="directive">{f}</code>)}
        </p>
      )}
      {a.lines && rows.length > 0 && (
        <div className="table-wrap">
          <table className="line-diff" data-testid={`line-diff-${a.axis}`}>
            <caption className="sr-only">{t("diff.linesOf", { axis: a.axis })}</caption>
            <thead>
              <tr>
                <th scope="col">{t("diff.change")}</th>
                <th scope="col" className="num">{t("diff.freqOld")} [Hz]</th>
                <th scope="col" className="num">{t("diff.freqNew")} [Hz]</th>
                <th scope="col" className="num">{t("diff.ampOld")}{a.unit ? ` [${a.unit}]` : ""}</th>
                <th scope="col" className="num">{t("diff.ampNew")}{a.unit ? ` [${a.unit}]` : ""}</th>
                <th scope="col" className="num">Δ [dB]</th>
                <th scope="col">{t("lines.label")}</th>
              </tr>
            </thead>
            <tbody>
              {rows.map((r, i) => (
                <tr key={i} className={`line-${r.status}`} data-status={r.status}>
                  <td>
                    <span className={`diff-status diff-status-${r.status}`}>
                      <span aria-hidden="true">{r.status === "added" ? "+ " : r.status === "removed" ? "− " : "~ "}</span>
                      {t(`diff.status.${r.status}` as MessageKey)}
                    </span>
                  </td>
                  <td className="num">{n(r.freqOld)}</td>
                  <td className="num">{n(r.freqNew)}</td>
                  <td className="num">{n(r.ampOld, 5)}</td>
                  <td className="num">{n(r.ampNew, 5)}</td>
                  <td className="num">{r.deltaDb === null ? "—" : `${r.deltaDb > 0 ? "+" : ""}${formatNumber(r.deltaDb, locale, { digits: 3 })}`}</td>
                  <td>{r.labelOld === r.labelNew ? (r.labelNew ?? "—") : `${r.labelOld ?? "—"} → ${r.labelNew ?? "—"}`}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
      {a.status === "unchanged" && a.fields.length === 0 && rows.length === 0 && !(a.changed_arrays ?? []).length && <p className="muted">{t("diff.unchanged")}</p>}
    </Card>
  );
}

function DocumentDiff({ section, text }: { section: string; text: string }) {
  const { t } = useI18n();
  const rows = parseUnifiedDiff(text);
  const stats = diffStats(rows);
  const mark = SECTION_MARKS[section as SectionName] ?? "";
  const name = section === "title" ? t("document.docTitle") : section === "fields" ? t("document.fields") : isMessageKey(`section.${section}`) ? t(`section.${section}` as MessageKey) : section;
  return (
    <section className="document-diff" aria-label={`${mark} ${name}`} data-section={section}>
      <h3>
        {mark} {name}{" "}
        <span className="muted">
          <span className="diff-add-count">+{stats.added}</span> <span className="diff-del-count">−{stats.removed}</span>
        </span>
      </h3>
      {rows.length === 0 ? (
        <p className="muted">{t("diff.unchanged")}</p>
      ) : (
        <div className="table-wrap">
          <table className="unified-diff">
            <tbody>
              {rows.map((r, i) => (
                <tr key={i} className={`ud-${r.kind}`}>
                  <td className="ud-no">{r.oldNo ?? ""}</td>
                  <td className="ud-no">{r.newNo ?? ""}</td>
                  <td className="ud-sign" aria-hidden="true">
                    {r.kind === "add" ? "+" : r.kind === "del" ? "−" : ""}
                  </td>
                  <td className="ud-text">
                    {r.kind === "add" && <span className="sr-only">{t("diff.added")}: </span>}
                    {r.kind === "del" && <span className="sr-only">{t("diff.removed")}: </span>}
                    {r.text}
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
    </section>
  );
}

