/**
 * The files attached to a version (the supplier's own PDFs, calibration certificates, drawings): the list
 * with links to their content, and for a draft of the caller's organisation an upload (multipart: file,
 * kind, description) and delete. The server checks the type (by content) and the size.
 */
import { useId, useRef, useState } from "react";
import { formatBytes, formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { attachments as fetchAttachments, attachmentUrl, deleteAttachment, uploadAttachment, type VersionIds } from "../models/api";
import { canWriteModel } from "../models/permissions";
import { ATTACHMENT_KINDS, type AttachmentKind, type ModelRead, type VersionRead } from "../models/types";
import { useSession } from "../../session";
import { Loading, ProblemMessage, SelectField, TextField, useLoad } from "../../ui/common";
import { Card, ShortHash } from "../models/parts";

export function AttachmentsCard({ ids, version, model }: { ids: VersionIds; version: VersionRead; model: ModelRead }) {
  const { t, label, locale } = useI18n();
  const { me } = useSession();
  const list = useLoad((signal) => fetchAttachments(ids, signal), [ids.version_id]);
  const editable = version.state === "draft" && canWriteModel(me, ids.project_id, model.organisation_id);
  const [error, setError] = useState<unknown>(null);
  return (
    <Card id="attachments-title" title={t("attachments.title")} testId="attachments">
      <ProblemMessage error={list.error} compact />
      {list.loading && !list.data && <Loading />}
      {list.data && list.data.length === 0 && <p className="muted">{t("attachments.none")}</p>}
      {list.data && list.data.length > 0 && (
        <div className="table-wrap">
          <table data-testid="attachments-table">
            <thead>
              <tr>
                <th scope="col">{t("attachments.file")}</th>
                <th scope="col">{t("attachments.kind")}</th>
                <th scope="col">{t("attachments.description")}</th>
                <th scope="col" className="num">{t("recording.size")}</th>
                <th scope="col">{t("common.created")}</th>
                {editable && <th scope="col"><span className="sr-only">{t("attachments.delete")}</span></th>}
              </tr>
            </thead>
            <tbody>
              {list.data.map((a) => (
                <tr key={a.id}>
                  <th scope="row">
                    <a href={attachmentUrl(ids, a.id)} target="_blank" rel="noreferrer">
                      {a.filename}
                    </a>
                    <div className="muted small">
                      {a.media_type} · <ShortHash sha={a.sha256} />
                    </div>
                  </th>
                  <td>{label("attachmentKind", a.kind)}</td>
                  <td>{a.description || "—"}</td>
                  <td className="num nowrap">{formatBytes(a.size_bytes, locale)}</td>
                  <td className="nowrap">{formatDateTime(a.created_at, locale)}</td>
                  {editable && (
                    <td>
                      <button
                        type="button"
                        className="button-danger"
                        aria-label={t("attachments.deleteOne", { name: a.filename })}
                        onClick={() => {
                          if (!window.confirm(t("attachments.confirmDelete", { name: a.filename }))) return;
                          deleteAttachment(ids, a.id).then(list.reload).catch(setError);
                        }}
                      >
                        {t("attachments.delete")}
                      </button>
                    </td>
                  )}
                </tr>
              ))}
            </tbody>
          </table>
        </div>
      )}
      <ProblemMessage error={error} compact />
      {editable && <UploadForm ids={ids} onUploaded={list.reload} />}
    </Card>
  );
}

function UploadForm({ ids, onUploaded }: { ids: VersionIds; onUploaded: () => void }) {
  const { t, label } = useI18n();
  const id = useId();
  const input = useRef<HTMLInputElement | null>(null);
  const [file, setFile] = useState<File | null>(null);
  const [kind, setKind] = useState<AttachmentKind>("report");
  const [description, setDescription] = useState("");
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);
  return (
    <form
      className="attachment-upload"
      aria-labelledby={`${id}-title`}
      onSubmit={async (e) => {
        e.preventDefault();
        if (!file) return;
        setBusy(true);
        setError(null);
        try {
          await uploadAttachment(ids, file, kind, description);
          setFile(null);
          setDescription("");
          if (input.current) input.current.value = "";
          onUploaded();
        } catch (err) {
          setError(err);
        } finally {
          setBusy(false);
        }
      }}
    >
      <h3 id={`${id}-title`}>{t("attachments.add")}</h3>
      <div className="grid grid-3">
        <div className="field">
          <label htmlFor={`${id}-file`}>{t("attachments.file")}</label>
          <input id={`${id}-file`} ref={input} type="file" accept=".pdf,.png,.jpg,.jpeg,.txt,.csv,application/pdf,image/png,image/jpeg,text/plain,text/csv" onChange={(e) => setFile(e.target.files?.[0] ?? null)} />
          <p className="hint">{t("attachments.types")}</p>
        </div>
        <SelectField label={t("attachments.kind")} value={kind} onChange={(v) => setKind(v as AttachmentKind)} options={ATTACHMENT_KINDS.map((k) => ({ value: k, label: label("attachmentKind", k) }))} />
        <TextField label={t("attachments.description")} value={description} onChange={setDescription} maxLength={2000} />
      </div>
      <ProblemMessage error={error} compact />
      <div className="actions">
        <button type="submit" className="button-primary" disabled={!file || busy} data-testid="upload-attachment">
          {t("attachments.upload")}
        </button>
      </div>
    </form>
  );
}
