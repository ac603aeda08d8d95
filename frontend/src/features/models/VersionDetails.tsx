/**
 * What a version states: its conditions of use (§9.1 ④), per axis the representation's parameters with
 * units and its table (line table, spectrum values …), the variation record, where it came from
 * (provenance), and the exports of the electronic data (JSON / CSV per axis / MAT / HDF5).
 */
import { formatNumber, formatQuantity, prettyUnit } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { fieldLabel, valueLabel } from "../../i18n/labels";
import { exportUrl, type VersionIds } from "./api";
import { provenanceMethod, scalarParams, tableOf, type Rep } from "./representation";
import type { VersionRead } from "./types";
import { Link, routePath } from "../../router";
import { Properties } from "../../ui/common";
import { Card, ShortHash } from "./parts";
import { asText } from "../../format/text";

const TABLE_ROWS_SHOWN = 25;

function Value({ value, unit }: { value: unknown; unit: string }) {
  const { locale } = useI18n();
  if (value === null || value === undefined || value === "") return <span className="muted">—</span>;
  if (typeof value === "number") return <>{formatQuantity(value, unit === "1" ? "" : unit, locale, { digits: 7 })}</>;
  if (typeof value === "boolean") return <>{String(value)}</>;
  if (Array.isArray(value)) {
    if (value.length <= 12 && value.every((v) => typeof v === "number" || typeof v === "string"))
      return (
        <>
          {value.map((v) => (typeof v === "number" ? formatNumber(v, locale, { digits: 6 }) : v)).join(", ")}
          {unit ? ` ${prettyUnit(unit)}` : ""}
        </>
      );
    return <code className="wrap">{JSON.stringify(value).slice(0, 300)}</code>;
  }
  if (typeof value === "object") return <code className="wrap">{JSON.stringify(value)}</code>;
  return <>{asText(value)}</>;
}

export function ConditionsCard({ version }: { version: VersionRead }) {
  const { t, locale, lang } = useI18n();
  const c = version.conditions;
  const range = (lo: number | null | undefined, hi: number | null | undefined, unit: string) =>
    lo === null && hi === null ? "—" : `${formatQuantity(lo ?? null, "", locale)} … ${formatQuantity(hi ?? null, unit, locale)}`;
  return (
    <Card id="conditions-title" title={t("version.conditions")} testId="conditions">
      <Properties
        items={[
          [t("version.speedRange2"), range(c.speed_min_rpm, c.speed_max_rpm, "rpm")],
          [t("version.mode"), valueLabel(lang, c.mode)],
          [t("version.temperature"), range(c.temperature_min_c, c.temperature_max_c, "°C")],
          ...(c.notes ? ([[t("common.notes"), c.notes]] as [string, string][]) : []),
          ...(version.notes ? ([[t("version.notes"), version.notes]] as [string, string][]) : []),
        ]}
      />
    </Card>
  );
}

export function ParametersCard({ version }: { version: VersionRead }) {
  const { t, label, lang } = useI18n();
  const reps = version.representations;
  return (
    <Card id="parameters-title" title={t("version.parameters")} testId="parameters">
      <p className="hint">{t("version.parametersHint")}</p>
      {reps.map((rep) => (
        <section key={rep.axis} className="axis-params" aria-labelledby={`axis-${rep.axis}`} data-axis={rep.axis}>
          <h3 id={`axis-${rep.axis}`}>
            {rep.axis} <span className="badge">{label("repKind", rep.kind)}</span> <span className="muted unit">[{prettyUnit(rep.unit)}]</span>
          </h3>
          <div className="table-wrap">
            <table className="params" data-testid={`params-${rep.axis}`}>
              <thead>
                <tr>
                  <th scope="col">{t("version.parameter")}</th>
                  <th scope="col">{t("version.value")}</th>
                </tr>
              </thead>
              <tbody>
                {scalarParams(rep).map((p) => (
                  <tr key={p.field}>
                    <th scope="row" title={p.field}>
                      {fieldLabel(lang, p.field)}
                      {p.unit && p.unit !== "1" ? <span className="unit muted"> [{prettyUnit(p.unit)}]</span> : null}
                    </th>
                    <td>
                      <Value value={p.value} unit={p.unit} />
                    </td>
                  </tr>
                ))}
              </tbody>
            </table>
          </div>
          <RepTable rep={rep} />
        </section>
      ))}
    </Card>
  );
}

function RepTable({ rep }: { rep: Rep }) {
  const { t, label, locale } = useI18n();
  const table = tableOf(rep);
  if (!table) return null;
  const head = (
    <thead>
      <tr>
        <th scope="col" className="num">#</th>
        {table.columns.map((c) => (
          <th key={c.field} scope="col" className={c.field === "labels" ? undefined : "num"}>
            {label("repColumn", c.label)}
            {c.unit ? ` [${prettyUnit(c.unit)}]` : ""}
          </th>
        ))}
      </tr>
    </thead>
  );
  const row = (r: unknown[], i: number) => (
    <tr key={i}>
      <td className="num muted">{i + 1}</td>
      {r.map((v, j) => (
        <td key={j} className={table.columns[j].field === "labels" ? undefined : "num"}>
          {typeof v === "number" ? formatNumber(v, locale, { digits: 7 }) : v === null ? "—" : <span className="line-label">{asText(v)}</span>}
        </td>
      ))}
    </tr>
  );
  const first = table.rows.slice(0, TABLE_ROWS_SHOWN);
  const rest = table.rows.slice(TABLE_ROWS_SHOWN);
  return (
    <div className="table-wrap rep-table">
      <table data-testid={`table-${rep.axis}`}>
        <caption className="sr-only">{t("version.tableOf", { axis: rep.axis })}</caption>
        {head}
        <tbody>{first.map(row)}</tbody>
      </table>
      {rest.length > 0 && (
        <details>
          <summary>{t("version.moreRows", { n: rest.length })}</summary>
          <table>
            {head}
            <tbody>{rest.map((r, i) => row(r, i + TABLE_ROWS_SHOWN))}</tbody>
          </table>
        </details>
      )}
    </div>
  );
}

export function ProvenanceCard({ projectId, version }: { projectId: string; version: VersionRead }) {
  const { t, label, locale } = useI18n();
  const p = version.provenance as { method?: string; sources?: { kind: string; id: string; sha256: string; analysis_kind?: string | null }[]; parameters?: Record<string, unknown> };
  const variation = version.variation as { record?: Record<string, unknown> | null; inputs?: unknown[] } | null;
  return (
    <Card id="provenance-title" title={t("version.provenance")} testId="provenance">
      <Properties
        items={[
          [t("version.method"), label("provenance", provenanceMethod(version.provenance))],
          [t("version.hash"), <ShortHash key="h" sha={version.content_sha256} />],
          [t("version.software"), version.software_version],
          ...(variation?.record
            ? ([[t("version.variation"), `${asText(variation.record.method ?? "")} (${formatNumber(Number(variation.record.n_inputs ?? variation.inputs?.length ?? 0), locale)} ${t("version.inputs")})`]] as [string, string][])
            : []),
        ]}
      />
      {p.sources && p.sources.length > 0 && (
        <>
          <h3>{t("version.sources")}</h3>
          <ul className="plain-list" data-testid="sources">
            {p.sources.map((s) => (
              <li key={s.id}>
                {s.kind === "analysis" ? (
                  <Link to={routePath({ name: "analysis", projectId, analysisId: s.id })}>{label("analysisKind", s.analysis_kind ?? "analysis")}</Link>
                ) : (
                  s.kind
                )}{" "}
                · SHA-256 <ShortHash sha={s.sha256} />
              </li>
            ))}
          </ul>
        </>
      )}
      {p.parameters && Object.keys(p.parameters).length > 0 && (
        <details>
          <summary>{t("version.buildParameters")}</summary>
          <pre className="json">{JSON.stringify(p.parameters, null, 2)}</pre>
        </details>
      )}
    </Card>
  );
}

export function ExportsCard({ ids, version }: { ids: VersionIds; version: VersionRead }) {
  const { t } = useI18n();
  return (
    <Card id="exports-title" title={t("version.exports")} testId="exports">
      <p className="hint">{t("version.exportsHint")}</p>
      <div className="actions">
        <a className="button" href={exportUrl(ids, "json")} download data-testid="export-json">
          JSON
        </a>
        <a className="button" href={exportUrl(ids, "csv")} download data-testid="export-csv">
          CSV
        </a>
        {version.axes.map((axis) => (
          <a key={axis} className="button" href={exportUrl(ids, "csv", axis)} download data-testid={`export-csv-${axis}`}>
            CSV {axis}
          </a>
        ))}
        <a className="button" href={exportUrl(ids, "mat")} download data-testid="export-mat">
          MAT
        </a>
        <a className="button" href={exportUrl(ids, "h5")} download data-testid="export-h5">
          HDF5
        </a>
      </div>
    </Card>
  );
}
