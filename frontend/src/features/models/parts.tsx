/** Small pieces shared by the model and review views: the state badge, the models table, hashes. */
import type { ReactNode } from "react";
import { stateTone } from "./actions";
import type { ModelRead } from "./types";
import { formatDateTime } from "../../format/units";
import { isMessageKey, useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { Link, routePath } from "../../router";
import "./models.css";

export function StateBadge({ state, testId }: { state: string | null | undefined; testId?: string }) {
  const { label } = useI18n();
  if (!state) return <span className="muted">—</span>;
  return (
    <span className={`state-badge state-${stateTone(state)}`} data-state={state} data-testid={testId}>
      {label("versionState", state)}
    </span>
  );
}

/** The first 12 hex digits of a SHA-256, the whole in the tooltip (and selectable). */
export function ShortHash({ sha }: { sha: string | null | undefined }) {
  if (!sha) return <span className="muted">—</span>;
  return (
    <code className="hash" title={sha}>
      {sha.slice(0, 12)}…
    </code>
  );
}

/** The requirement item's name (§9.1 ②), or the value itself. */
export function itemLabel(t: (k: MessageKey) => string, item: string): string {
  const key = `modelItem.${item}`;
  return isMessageKey(key) ? t(key) : item;
}

/** The models of a project or one equipment: name, equipment, item, versions, latest state, approved. */
export function ModelsTable({
  projectId,
  models,
  equipmentNames,
  testId = "models-table",
}: {
  projectId: string;
  models: ModelRead[];
  equipmentNames?: Record<string, string>;
  testId?: string;
}) {
  const { t, locale } = useI18n();
  return (
    <div className="table-wrap">
      <table data-testid={testId}>
        <caption className="sr-only">{t("models.title")}</caption>
        <thead>
          <tr>
            <th scope="col">{t("models.name")}</th>
            {equipmentNames && <th scope="col">{t("models.equipment")}</th>}
            <th scope="col">{t("models.item")}</th>
            <th scope="col" className="num">{t("models.versions")}</th>
            <th scope="col">{t("models.latest")}</th>
            <th scope="col">{t("models.approved")}</th>
            <th scope="col">{t("models.updated")}</th>
          </tr>
        </thead>
        <tbody>
          {models.map((m) => (
            <tr key={m.id}>
              <th scope="row">
                <Link to={routePath({ name: "model", projectId, modelId: m.id })}>{m.name}</Link>
              </th>
              {equipmentNames && (
                <td>
                  <Link to={routePath({ name: "equipment", projectId, equipmentId: m.equipment_id })}>{equipmentNames[m.equipment_id] ?? "…"}</Link>
                </td>
              )}
              <td>{itemLabel(t, m.item)}</td>
              <td className="num">{m.n_versions}</td>
              <td className="nowrap">
                {m.latest_version ? <>v{m.latest_version} </> : <span className="muted">{t("models.noVersion")}</span>}
                {m.latest_version ? <StateBadge state={m.latest_state ?? null} /> : null}
              </td>
              <td>{m.approved_version_number ? `v${m.approved_version_number}` : <span className="muted">—</span>}</td>
              <td className="nowrap">{formatDateTime(m.updated_at, locale)}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}

/** A card with a heading (id for aria-labelledby) and optional actions at its right. */
export function Card({ id, title, actions, children, testId, className }: { id: string; title: ReactNode; actions?: ReactNode; children: ReactNode; testId?: string; className?: string }) {
  return (
    <section className={`card ${className ?? ""}`} aria-labelledby={id} data-testid={testId}>
      <div className="page-head card-head">
        <h2 id={id}>{title}</h2>
        {actions && <div className="page-actions">{actions}</div>}
      </div>
      {children}
    </section>
  );
}
