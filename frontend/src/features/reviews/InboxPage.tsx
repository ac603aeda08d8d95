/**
 * The inbox of a project (``/projects/:p/inbox``): for a reviewer the versions awaiting review (submitted
 * and in review), for a supplier what was sent back (changes requested) and its own versions still
 * waiting; each row opens the version's review page.
 */
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { api } from "../../api/http";
import { inbox } from "../models/api";
import type { InboxItem } from "../models/types";
import { membershipIn } from "../../permissions";
import { Link, routePath } from "../../router";
import { useSession } from "../../session";
import { Breadcrumbs, Loading, ProblemMessage, useLoad } from "../../ui/common";
import { Card, StateBadge, itemLabel } from "../models/parts";

const GROUPS = ["awaiting_review", "sent_back", "submitted"] as const;

/** The boxes a role acts on (a box with something in it is shown whatever the role). */
function boxesFor(role: string | undefined): readonly (typeof GROUPS)[number][] {
  if (role === "reviewer") return ["awaiting_review"];
  if (role === "supplier") return ["sent_back", "submitted"];
  return GROUPS;
}

export function InboxPage({ projectId }: { projectId: string }) {
  const { t } = useI18n();
  const { me } = useSession();
  const role = membershipIn(me, projectId)?.role;
  const project = useLoad((signal) => api("get", "/api/v1/projects/{project_id}", { path: { project_id: projectId }, signal }), [projectId]);
  const box = useLoad((signal) => inbox(projectId, signal), [projectId]);
  return (
    <section aria-labelledby="inbox-title" data-testid="inbox">
      <Breadcrumbs
        items={[
          { label: t("nav.projects"), to: "/" },
          { label: project.data?.name ?? "…", to: routePath({ name: "project", projectId }) },
          { label: t("inbox.title") },
        ]}
      />
      <div className="page-head">
        <div>
          <h1 id="inbox-title">{t("inbox.title")}</h1>
          <p className="lead">{t("inbox.lead")}</p>
        </div>
        <div className="page-actions">
          <Link to={routePath({ name: "models", projectId })}>{t("models.all")}</Link>
        </div>
      </div>
      <ProblemMessage error={box.error} />
      {box.loading && !box.data && <Loading />}
      {box.data && role !== "reviewer" && role !== "supplier" && <p className="muted">{t("inbox.nothingForRole")}</p>}
      {box.data &&
        GROUPS.filter((g) => boxesFor(role).includes(g) || box.data![g].length > 0).map((g) => (
          <Card key={g} id={`inbox-${g}`} title={`${t(`inbox.${g}` as MessageKey)} (${box.data![g].length})`} testId={`inbox-${g}`}>
            <p className="hint">{t(`inbox.${g}.hint` as MessageKey)}</p>
            {box.data![g].length === 0 ? <p className="muted">{t("inbox.empty")}</p> : <InboxTable projectId={projectId} items={box.data![g]} />}
          </Card>
        ))}
    </section>
  );
}

function InboxTable({ projectId, items }: { projectId: string; items: InboxItem[] }) {
  const { t, locale } = useI18n();
  return (
    <div className="table-wrap">
      <table>
        <thead>
          <tr>
            <th scope="col">{t("models.name")}</th>
            <th scope="col">{t("version.number")}</th>
            <th scope="col">{t("version.state")}</th>
            <th scope="col">{t("models.equipment")}</th>
            <th scope="col">{t("models.item")}</th>
            <th scope="col">{t("inbox.since")}</th>
            <th scope="col" className="num">{t("inbox.openThreads")}</th>
          </tr>
        </thead>
        <tbody>
          {items.map((i) => (
            <tr key={i.version_id} data-version={i.version_id}>
              <th scope="row">
                <Link to={routePath({ name: "versionReview", projectId, modelId: i.model_id, versionId: i.version_id })}>{i.model_name}</Link>
              </th>
              <td>v{i.number}</td>
              <td>
                <StateBadge state={i.state} />
              </td>
              <td>
                <Link to={routePath({ name: "equipment", projectId, equipmentId: i.equipment_id })}>{i.equipment_name}</Link>
              </td>
              <td>{itemLabel(t, i.item)}</td>
              <td className="nowrap">{formatDateTime(i.state_changed_at, locale)}</td>
              <td className="num">{i.open_threads}</td>
            </tr>
          ))}
        </tbody>
      </table>
    </div>
  );
}
