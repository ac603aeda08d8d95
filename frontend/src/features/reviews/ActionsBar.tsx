/**
 * The workflow actions the caller may take on a version (the server's ``allowed_actions``): a button each,
 * a dialog for the reason (required for approve, request changes and withdraw; a note otherwise), and what
 * a refusal says — a submit refused because the description document is incomplete hands its list of
 * what is missing to the page, which shows it at the document's fields.
 */
import { useEffect, useId, useRef, useState } from "react";
import { actionButtons, readRefusal, reasonProblem, REASON_MAX, REASON_REQUIRED, type Refusal } from "../models/actions";
import { approvalPreflight, newDraft, transition, type ApprovalPreflight, type VersionIds } from "../models/api";
import type { Action, VersionRead } from "../models/types";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { ProblemMessage, problemOf } from "../../ui/common";
import { fromServer } from "./missing";
import { PlainMissingList } from "./MissingList";

export function ActionsBar({
  ids,
  version,
  onChanged,
  onRefused,
}: {
  ids: VersionIds;
  version: VersionRead;
  onChanged: (v: VersionRead) => void;
  onRefused: (r: Refusal) => void;
}) {
  const { t } = useI18n();
  const buttons = actionButtons(version.allowed_actions);
  const [open, setOpen] = useState<Action | null>(null);
  const [error, setError] = useState<unknown>(null);
  if (buttons.length === 0) return null;
  return (
    <div className="workflow-actions" role="group" aria-label={t("workflow.actions")} data-testid="workflow-actions">
      {buttons.map((b) => (
        <button
          key={b.action}
          type="button"
          className={b.tone === "primary" ? "button-primary" : b.tone === "danger" ? "button-danger" : undefined}
          onClick={() => {
            setError(null);
            setOpen(b.action);
          }}
          data-action={b.action}
        >
          {t(`action.${b.action}` as MessageKey)}
        </button>
      ))}
      {open && (
        <ReasonDialog
          action={open}
          onCancel={() => setOpen(null)}
          ids={ids}
          onConfirm={async (reason, acknowledge) => {
            try {
              const v = await transition(ids, open, reason, acknowledge);
              setOpen(null);
              onChanged(v);
              return null;
            } catch (e) {
              const refusal = readRefusal(problemOf(e));
              if (refusal && refusal.status === 409 && refusal.missing.length > 0) {
                setOpen(null);
                onRefused(refusal);
                return null;
              }
              return e;
            }
          }}
        />
      )}
      <ProblemMessage error={error} compact />
    </div>
  );
}

/** Approving: the version's latest compliance verdict, and the confirmation a fail or not assessable needs. */
function VerdictWarning({ preflight, acknowledged, onAcknowledge, showError }: { preflight: ApprovalPreflight | null; acknowledged: boolean; onAcknowledge: (v: boolean) => void; showError: boolean }) {
  const { t } = useI18n();
  if (!preflight) return <p className="hint">{t("approve.checking")}</p>;
  if (preflight.verdict === null) return <p className="hint" data-testid="approve-verdict" data-verdict="none">{t("approve.verdictNone")}</p>;
  if (!preflight.needs_acknowledgement)
    return (
      <p className="ok" data-testid="approve-verdict" data-verdict={preflight.verdict}>
        {t("approve.verdictPass")}
      </p>
    );
  return (
    <div className="problem" role="alert" data-testid="approve-verdict" data-verdict={preflight.verdict}>
      <p className="problem-title">{preflight.verdict === "fail" ? t("approve.verdictFail") : t("approve.verdictNotAssessable")}</p>
      <ul>
        {preflight.results
          .filter((r) => r.verdict !== "pass")
          .map((r) => (
            <li key={r.compliance_id}>{t("approve.result", { name: r.requirement_name || t("approve.deletedSet"), verdict: t(`verdict.${r.verdict}` as MessageKey) })}</li>
          ))}
      </ul>
      <label className="inline-check">
        <input type="checkbox" checked={acknowledged} onChange={(e) => onAcknowledge(e.target.checked)} data-testid="acknowledge-verdict" /> {t("approve.acknowledge")}
      </label>
      {showError && !acknowledged && <p className="field-error">{t("approve.acknowledgeRequired")}</p>}
    </div>
  );
}

function ReasonDialog({ action, ids, onCancel, onConfirm }: { action: Action; ids: VersionIds; onCancel: () => void; onConfirm: (reason: string, acknowledge: boolean) => Promise<unknown> }) {
  const { t } = useI18n();
  const { project_id: projectId, model_id: modelId, version_id: versionId } = ids;
  const [preflight, setPreflight] = useState<ApprovalPreflight | null>(null);
  const [acknowledged, setAcknowledged] = useState(false);
  useEffect(() => {
    if (action !== "approve") return;
    const ctl = new AbortController();
    approvalPreflight({ project_id: projectId, model_id: modelId, version_id: versionId }, ctl.signal)
      .then(setPreflight)
      .catch(() => setPreflight({ verdict: null, needs_acknowledgement: false, results: [] }));
    return () => ctl.abort();
  }, [action, projectId, modelId, versionId]);
  const needsAck = action === "approve" && (preflight?.needs_acknowledgement ?? false);
  const ref = useRef<HTMLDialogElement | null>(null);
  const id = useId();
  const [reason, setReason] = useState("");
  const [touched, setTouched] = useState(false);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const required = REASON_REQUIRED.has(action);
  const problem = reasonProblem(action, reason);
  useEffect(() => {
    const d = ref.current;
    if (d && !d.open) d.showModal?.();
    return () => d?.close?.();
  }, []);
  return (
    <dialog
      ref={ref}
      className="reason-dialog"
      aria-labelledby={`${id}-title`}
      onCancel={(e) => {
        e.preventDefault();
        onCancel();
      }}
      data-testid="reason-dialog"
    >
      <form
        method="dialog"
        noValidate
        onSubmit={(e) => void (async () => {
          e.preventDefault();
          setTouched(true);
          if (problem) return;
          if (action === "approve" && (!preflight || (needsAck && !acknowledged))) return;
          setBusy(true);
          const err = await onConfirm(reason, needsAck && acknowledged);
          setBusy(false);
          if (err) setError(err);
        })()}
      >
        <h2 id={`${id}-title`}>{t(`action.${action}.title` as MessageKey)}</h2>
        <p className="hint">{t(`action.${action}.hint` as MessageKey)}</p>
        {action === "approve" && <VerdictWarning preflight={preflight} acknowledged={acknowledged} onAcknowledge={setAcknowledged} showError={touched} />}
        <div className={`field ${touched && problem ? "field-invalid" : ""}`}>
          <label htmlFor={`${id}-reason`}>{required ? t("workflow.reason") : t("workflow.note")}</label>
          <textarea
            id={`${id}-reason`}
            rows={5}
            value={reason}
            maxLength={REASON_MAX + 1}
            required={required}
            aria-invalid={touched && problem ? true : undefined}
            aria-describedby={touched && problem ? `${id}-error` : undefined}
            onChange={(e) => setReason(e.target.value)}
            autoFocus
          />
          {touched && problem && (
            <p className="field-error" id={`${id}-error`} role="alert">
              {t(`workflow.${problem}` as MessageKey, { max: REASON_MAX })}
            </p>
          )}
        </div>
        <ProblemMessage error={error} compact />
        <div className="actions">
          <button type="submit" className={action === "request_changes" ? "button-danger" : "button-primary"} disabled={busy} data-testid="confirm-action">
            {t(`action.${action}` as MessageKey)}
          </button>
          <button type="button" onClick={onCancel}>
            {t("common.cancel")}
          </button>
        </div>
      </form>
    </dialog>
  );
}

/** "Start a new draft from this version" (a version whose review is over; the supplier): the new draft opens. */
export function NewDraftButton({ ids, onCreated }: { ids: VersionIds; onCreated: (v: VersionRead) => void }) {
  const { t } = useI18n();
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);
  return (
    <div className="new-draft">
      <button
        type="button"
        className="button-primary"
        disabled={busy}
        title={t("workflow.newDraftHint")}
        data-testid="new-draft"
        onClick={() => {
          setBusy(true);
          setError(null);
          newDraft(ids)
            .then(onCreated)
            .catch(setError)
            .finally(() => setBusy(false));
        }}
      >
        {busy ? t("workflow.newDraftBusy") : t("workflow.newDraft")}
      </button>
      <ProblemMessage error={error} compact />
    </div>
  );
}

/** A refused submit: what the document still lacks (the same list is shown at the document's fields). */
export function RefusalNotice({ refusal, onOpenEditor }: { refusal: Refusal; onOpenEditor?: () => void }) {
  const { t } = useI18n();
  return (
    <div className="problem" role="alert" data-testid="submit-refused">
      <p className="problem-title">{t("workflow.submitRefused", { n: refusal.missing.length })}</p>
      <PlainMissingList items={fromServer(refusal.missing)} testId="submit-refused-missing" />
      {onOpenEditor && (
        <button type="button" onClick={onOpenEditor}>
          {t("workflow.fixDocument")}
        </button>
      )}
    </div>
  );
}
