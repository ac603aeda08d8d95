import { useState } from "react";
import { api } from "../../api/http";
import type { UploadRead } from "../../api/types";
import { formatBytes, formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { ProblemMessage } from "../../ui/common";
import { pendingItems, type MappingOpening } from "./pending";

/**
 * The run's unfinished uploads (``GET …/runs/{id}/uploads``): one waiting for a channel mapping can be
 * continued here (its file is on the server) or discarded; an incomplete one (bytes missing) is resumed by
 * sending the same file again, or discarded.
 */
export function PendingUploads({
  projectId,
  uploads,
  activeId,
  busy,
  onContinue,
  onDiscarded,
}: {
  projectId: string;
  uploads: UploadRead[];
  /** The upload open in the uploader (not listed). */
  activeId: string | null;
  busy: boolean;
  onContinue: (o: MappingOpening) => void;
  onDiscarded: () => void;
}) {
  const { t, label, locale } = useI18n();
  const [error, setError] = useState<unknown>(null);
  const [discarding, setDiscarding] = useState<string | null>(null);
  const items = pendingItems(uploads, activeId);
  if (items.length === 0) return null;

  const discard = async (id: string) => {
    setError(null);
    setDiscarding(id);
    try {
      await api("delete", "/api/v1/projects/{project_id}/uploads/{upload_id}", { path: { project_id: projectId, upload_id: id } });
    } catch (e) {
      setError(e);
    } finally {
      setDiscarding(null);
      onDiscarded();
    }
  };

  return (
    <section className="pending-uploads" aria-labelledby="pending-title" data-testid="pending-uploads">
      <h3 id="pending-title">{t("pending.title")}</h3>
      <p className="hint">{t("pending.lead")}</p>
      <ProblemMessage error={error} compact />
      <ul className="pending-list">
        {items.map((it) => (
          <li key={it.id} className="pending-item" data-testid="pending-upload" data-upload-id={it.id} data-kind={it.kind}>
            <div className="pending-what">
              <strong className="pending-file">{it.filename}</strong>
              <span className={`badge ${it.kind === "mapping" ? "badge-warn" : ""}`}>
                {it.kind === "mapping" ? t("pending.needsMapping") : t("pending.incomplete")}
              </span>
              <span className="muted pending-meta">
                {it.kind === "incomplete" && it.sizeBytes !== null
                  ? `${t("pending.received", { received: formatBytes(it.receivedBytes, locale), total: formatBytes(it.sizeBytes, locale) })} · `
                  : ""}
                {formatDateTime(it.createdAt, locale)}
              </span>
              {it.opening && it.code && <span className="pending-reason">{t("pending.reason", { reason: label("reasonShort", it.code) })}</span>}
            </div>
            <div className="actions pending-actions">
              {it.opening && (
                <button
                  type="button"
                  className="button-primary"
                  disabled={busy}
                  aria-label={t("pending.continueOf", { file: it.filename })}
                  onClick={() => onContinue(it.opening!)}
                >
                  {t("pending.continue")}
                </button>
              )}
              <button
                type="button"
                disabled={busy || discarding === it.id}
                aria-label={t("pending.discardOf", { file: it.filename })}
                onClick={() => void discard(it.id)}
              >
                {t("pending.discard")}
              </button>
            </div>
          </li>
        ))}
      </ul>
    </section>
  );
}
