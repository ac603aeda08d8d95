/** The version's workflow history: every transition with its actor, time and reason (the decision record). */
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { transitions, type VersionIds } from "../models/api";
import { Loading, ProblemMessage, useLoad } from "../../ui/common";
import { Card, StateBadge } from "../models/parts";

export function TransitionsCard({ ids, refresh = 0 }: { ids: VersionIds; refresh?: number }) {
  const { t, locale } = useI18n();
  const list = useLoad((signal) => transitions(ids, signal), [ids.version_id, refresh]);
  return (
    <Card id="transitions-title" title={t("history.version")} testId="transitions">
      <ProblemMessage error={list.error} compact />
      {list.loading && !list.data && <Loading />}
      {list.data && list.data.length === 0 && <p className="muted">{t("history.noTransitions")}</p>}
      {list.data && list.data.length > 0 && (
        <ol className="timeline" data-testid="transitions-list">
          {list.data.map((tr) => (
            <li key={tr.id} data-action={tr.action}>
              <time dateTime={tr.created_at}>{formatDateTime(tr.created_at, locale)}</time> <strong>{t(`action.${tr.action}.done` as MessageKey)}</strong>{" "}
              {tr.from_state ? <StateBadge state={tr.from_state} /> : null} → <StateBadge state={tr.to_state} />
              {tr.actor && <span className="muted"> · {tr.actor.display_name}</span>}
              {tr.reason && <blockquote className="reason">{tr.reason}</blockquote>}
            </li>
          ))}
        </ol>
      )}
    </Card>
  );
}
