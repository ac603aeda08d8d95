/**
 * The editor of a draft's description document: the title, the four Markdown sections with the §9.1
 * guidance beside them (the template's ``<!-- … -->`` guidance is taken out of the text: it is shown as
 * the hint) and a live preview of each, the directives that fill in tables and figures, the
 * field-definition table (every field of the electronic data: definition and unit), Save (PUT). A live
 * list in plain words says what is still missing as the person types ("Overview: not written yet"); what
 * the server finds missing is also shown at the field it concerns — as a warning while editing, as an
 * error after a refused submit (``strict``).
 */
import { useEffect, useId, useMemo, useRef, useState } from "react";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { putDocument, type VersionIds } from "../models/api";
import { SECTION_MARKS } from "./anchors";
import { draftOf, fieldRowError, missingToFieldErrors, sameDocument, unplacedErrors, withField, withSection } from "./document";
import { MarkdownPreview } from "./markdown";
import { liveMissing, withoutGuidance } from "./missing";
import { PlainMissingList } from "./MissingList";
import { SECTIONS, type DocumentRead, type ProblemLoc, type SectionName } from "../models/types";
import { fieldErrors } from "../../api/problem";
import { ProblemMessage, problemOf } from "../../ui/common";

const DIRECTIVES = ["{{parameters}}", "{{conditions}}", "{{fields}}", "{{provenance}}", "{{compliance}}", "{{figure:spectrum}}", "{{figure:lines}}"];

export function DocumentEditor({
  ids,
  doc,
  strict,
  refused = [],
  onCancel,
  onSaved,
}: {
  ids: VersionIds;
  doc: DocumentRead;
  strict: boolean;
  /** the list of a refused submit (shown at the fields with the document's own ``missing``) */
  refused?: ProblemLoc[];
  onCancel: () => void;
  onSaved: (d: DocumentRead) => void;
}) {
  const { t } = useI18n();
  const id = useId();
  const [saved, setSaved] = useState(() => draftOf(doc));
  const [draft, setDraft] = useState(() => withoutGuidance(draftOf(doc)));
  const [preview, setPreview] = useState(true);
  const [current, setCurrent] = useState<DocumentRead>(doc);
  const [busy, setBusy] = useState(false);
  const [error, setError] = useState<unknown>(null);
  const [justSaved, setJustSaved] = useState(false);
  const firstError = useRef<HTMLElement | null>(null);
  const dirty = !sameDocument(draft, saved);

  const [refusedNow, setRefusedNow] = useState(refused);
  const missingErrors = useMemo(() => {
    const seen = new Set(current.missing.map((m) => JSON.stringify(m)));
    return missingToFieldErrors([...current.missing, ...refusedNow.filter((m) => !seen.has(JSON.stringify(m)))], draft.fields);
  }, [current.missing, refusedNow, draft.fields]);
  const putErrors = useMemo(() => {
    const p = problemOf(error);
    return p ? fieldErrors(p) : {};
  }, [error]);
  const errors = { ...missingErrors, ...putErrors };
  const asError = (key: string) => Boolean(putErrors[key]) || (strict && Boolean(missingErrors[key]));

  useEffect(() => {
    if (strict) firstError.current?.focus();
  }, [strict]);
  useEffect(() => {
    if (!dirty) return;
    const warn = (e: BeforeUnloadEvent) => e.preventDefault();
    window.addEventListener("beforeunload", warn);
    return () => window.removeEventListener("beforeunload", warn);
  }, [dirty]);

  let focusAssigned = false;
  const focusRef = (key: string) => (el: HTMLElement | null) => {
    if (el && errors[key] && !focusAssigned) {
      focusAssigned = true;
      firstError.current = el;
    }
  };

  const save = async () => {
    setBusy(true);
    setError(null);
    try {
      const d = await putDocument(ids, draft);
      const next = draftOf(d);
      setCurrent(d);
      setRefusedNow([]); // the saved document's own list is the truth now
      setSaved(next);
      setDraft(next);
      setJustSaved(true);
      onSaved(d);
    } catch (e) {
      setError(e);
    } finally {
      setBusy(false);
    }
  };

  const unplaced = unplacedErrors(errors, draft.fields);
  const live = liveMissing(draft, { stored: current.stored, dirty });
  return (
    <form
      className="document-editor"
      aria-label={t("document.editor")}
      data-testid="document-editor"
      onSubmit={(e) => {
        e.preventDefault();
        void save();
      }}
    >
      <p className="hint">{t("document.editorLead")}</p>
      <p className="hint">
        {t("document.directives")} {DIRECTIVES.map((d) => <code key={d} className="directive">{d}</code>)}
      </p>
      <PlainMissingList items={live} testId="live-missing" live />
      {unplaced.filter(([k]) => k !== "document").length > 0 && (
        <ul className="problem-errors" data-testid="document-errors">
          {unplaced
            .filter(([k]) => k !== "document")
            .map(([k, m]) => (
              <li key={k}>{m}</li>
            ))}
        </ul>
      )}
      <label className="inline-check">
        <input type="checkbox" checked={preview} onChange={(e) => setPreview(e.target.checked)} data-testid="toggle-preview" /> {t("document.preview")}
      </label>
      <EditorField id={`${id}-title`} label={t("document.docTitle")} message={errors.title} error={asError("title")} inputRef={focusRef("title")}>
        {(props) => <input {...props} type="text" value={draft.title} maxLength={300} onChange={(e) => setDraft({ ...draft, title: e.target.value })} />}
      </EditorField>
      {SECTIONS.map((s: SectionName) => {
        const key = `sections.${s}`;
        return (
          <EditorField
            key={s}
            id={`${id}-${s}`}
            label={`${SECTION_MARKS[s]} ${t(`section.${s}` as MessageKey)}`}
            hint={t(`section.${s}.guide` as MessageKey)}
            message={errors[key]}
            error={asError(key)}
            inputRef={focusRef(key)}
            testId={`section-${s}`}
          >
            {(props) => (
              <div className={preview ? "md-split" : undefined}>
                <textarea {...props} rows={9} maxLength={200000} value={draft.sections[s] ?? ""} onChange={(e) => setDraft(withSection(draft, s, e.target.value))} />
                {preview && (
                  <section className="md-preview" aria-label={t("document.previewOf", { section: t(`section.${s}` as MessageKey) })}>
                    <MarkdownPreview text={draft.sections[s] ?? ""} directiveLabel={(name) => t("document.directiveInserted", { name })} testId={`preview-${s}`} />
                  </section>
                )}
              </div>
            )}
          </EditorField>
        );
      })}
      <fieldset className="field-definitions">
        <legend>{t("document.fields")}</legend>
        <p className="hint">{t("document.fieldsHint")}</p>
        <div className="table-wrap">
          <table data-testid="field-table">
            <thead>
              <tr>
                <th scope="col">{t("document.fieldName")}</th>
                <th scope="col">{t("document.fieldDefinition")}</th>
                <th scope="col">{t("document.fieldUnit")}</th>
              </tr>
            </thead>
            <tbody>
              {draft.fields.map((f, i) => {
                const e = fieldRowError(errors, f.name);
                const rowKey = `fields.${f.name}`;
                const bad = asError(rowKey) || asError(`${rowKey}.definition`) || asError(`${rowKey}.unit`);
                const msg = [e.row, e.definition, e.unit].filter(Boolean).join("; ");
                const msgId = `${id}-field-${i}-msg`;
                return (
                  <tr key={f.name} className={msg ? (bad ? "row-invalid" : "row-warn") : undefined} data-field={f.name}>
                    <th scope="row">
                      <code>{f.name}</code>
                      {msg && (
                        <p className={bad ? "field-error" : "field-warning"} id={msgId} role={bad ? "alert" : undefined}>
                          {msg}
                        </p>
                      )}
                    </th>
                    <td>
                      <textarea
                        rows={2}
                        aria-label={t("document.definitionOf", { name: f.name })}
                        value={f.definition}
                        aria-invalid={bad && !f.definition.trim() ? true : undefined}
                        aria-describedby={msg ? msgId : undefined}
                        ref={focusRef(rowKey) as (el: HTMLTextAreaElement | null) => void}
                        onChange={(ev) => setDraft(withField(draft, i, { definition: ev.target.value }))}
                      />
                    </td>
                    <td>
                      <input
                        type="text"
                        className="input-unit"
                        aria-label={t("document.unitOf", { name: f.name })}
                        value={f.unit}
                        aria-invalid={bad && !f.unit.trim() ? true : undefined}
                        aria-describedby={msg ? msgId : undefined}
                        onChange={(ev) => setDraft(withField(draft, i, { unit: ev.target.value }))}
                      />
                    </td>
                  </tr>
                );
              })}
            </tbody>
          </table>
        </div>
      </fieldset>
      <ProblemMessage error={error} compact />
      <div className="actions">
        <button type="submit" className="button-primary" disabled={busy || !dirty} data-testid="save-document">
          {t("document.save")}
        </button>
        <button type="button" onClick={onCancel}>
          {dirty ? t("document.discard") : t("document.close")}
        </button>
        <span className="muted" role="status">
          {dirty ? t("document.unsaved") : justSaved ? t("document.saved") : ""}
        </span>
      </div>
    </form>
  );
}

interface ControlProps {
  id: string;
  "aria-invalid"?: boolean;
  "aria-describedby"?: string;
  ref: (el: HTMLElement | null) => void;
}

function EditorField({
  id,
  label,
  hint,
  message,
  error,
  inputRef,
  testId,
  children,
}: {
  id: string;
  label: string;
  hint?: string;
  message?: string;
  error: boolean;
  inputRef: (el: HTMLElement | null) => void;
  testId?: string;
  children: (props: ControlProps) => React.ReactNode;
}) {
  const describedBy = [message ? `${id}-msg` : null, hint ? `${id}-hint` : null].filter(Boolean).join(" ") || undefined;
  return (
    <div className={`field ${error ? "field-invalid" : message ? "field-warn" : ""}`} data-testid={testId}>
      <label htmlFor={id}>{label}</label>
      {hint && (
        <p className="hint" id={`${id}-hint`}>
          {hint}
        </p>
      )}
      {children({ id, "aria-invalid": error ? true : undefined, "aria-describedby": describedBy, ref: inputRef })}
      {message && (
        <p className={error ? "field-error" : "field-warning"} id={`${id}-msg`} role={error ? "alert" : undefined}>
          {message}
        </p>
      )}
    </div>
  );
}
