/**
 * The model description document of a version (§9.1 B): the server's rendering (``…/document/render?
 * format=json``: an HTML fragment and its figures; each ``div.dmhub-figure[data-figure]`` placeholder gets
 * the figure drawn by FigureView), links to the standalone HTML and the PDF, what is still missing before
 * a submit, and — for a draft the caller may edit — the editor.
 */
import { useEffect, useLayoutEffect, useMemo, useRef, useState } from "react";
import { createPortal } from "react-dom";
import { forBrowser, type Figure } from "../analysis/figures";
import { formatDateTime } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import type { Refusal } from "../models/actions";
import { documentUrl, getDocument, renderDocument, type VersionIds } from "../models/api";
import { canWriteModel } from "../models/permissions";
import type { DocumentRead, ModelRead, RenderedDocument, VersionRead } from "../models/types";
import { FigureView } from "../../plots/FigureView";
import { useSession } from "../../session";
import { Loading, ProblemMessage, useLoad } from "../../ui/common";
import { Card } from "../models/parts";
import { DocumentEditor } from "./DocumentEditor";

export function DocumentCard({
  refresh = 0,
  ids,
  version,
  model,
  refusal,
  editorOpen,
  onEditorOpen,
  onSaved,
}: {
  refresh?: number;
  ids: VersionIds;
  version: VersionRead;
  model: ModelRead;
  refusal: Refusal | null;
  editorOpen: boolean;
  onEditorOpen: (open: boolean) => void;
  onSaved: () => void;
}) {
  const { t, locale } = useI18n();
  const { me } = useSession();
  const [tick, setTick] = useState(0);
  // the state is part of the rendering (title block) and of what may be edited: reload when it changes
  const doc = useLoad((signal) => getDocument(ids, signal), [ids.version_id, tick, refresh, version.state]);
  const rendered = useLoad((signal) => renderDocument(ids, signal), [ids.version_id, tick, refresh, version.state]);
  const canEdit = canWriteModel(me, ids.project_id, model.organisation_id) && version.state === "draft" && (doc.data?.editable ?? true);
  const editing = canEdit && editorOpen;
  const missing = doc.data?.missing ?? [];
  return (
    <Card
      id="document-title"
      title={t("document.title")}
      testId="document"
      actions={
        <>
          <a href={documentUrl(ids, "html")} target="_blank" rel="noreferrer" data-testid="document-html">
            {t("document.html")}
          </a>
          <a href={documentUrl(ids, "pdf")} data-testid="document-pdf">
            {t("document.pdf")}
          </a>
          {canEdit && !editing && (
            <button type="button" className="button-primary" onClick={() => onEditorOpen(true)} data-testid="edit-document">
              {t("document.edit")}
            </button>
          )}
        </>
      }
    >
      {doc.data && (
        <p className="muted document-meta" data-testid="document-status" data-complete={doc.data.complete ? "true" : "false"}>
          {doc.data.stored
            ? t("document.savedAt", { when: formatDateTime(doc.data.updated_at, locale) })
            : doc.data.based_on_version
              ? t("document.copied", { n: doc.data.based_on_version })
              : t("document.notStored")}{" "}
          {doc.data.complete ? <span className="ok">{version.state === "draft" ? t("document.complete") : t("document.completeShort")}</span> : <span className="warn">{t("document.incomplete", { n: missing.length })}</span>}
        </p>
      )}
      {doc.data && !doc.data.complete && !editing && version.state === "draft" && <MissingList missing={missing} />}
      <ProblemMessage error={doc.error} compact />
      {editing && doc.data ? (
        <DocumentEditor
          ids={ids}
          doc={doc.data}
          strict={refusal !== null}
          refused={refusal?.missing ?? []}
          onCancel={() => onEditorOpen(false)}
          onSaved={(d: DocumentRead) => {
            onSaved();
            setTick((n) => n + 1);
            if (d.complete) onEditorOpen(false);
          }}
        />
      ) : (
        <>
          <ProblemMessage error={rendered.error} compact />
          {rendered.loading && !rendered.data && <Loading />}
          {rendered.data && <RenderedView rendered={rendered.data} />}
        </>
      )}
    </Card>
  );
}

export function MissingList({ missing }: { missing: { loc: (string | number)[]; msg: string }[] }) {
  const { t } = useI18n();
  if (missing.length === 0) return null;
  return (
    <details className="notice missing" data-testid="document-missing">
      <summary>{t("document.missingSummary", { n: missing.length })}</summary>
      <ul>
        {missing.map((m, i) => (
          <li key={i}>
            <code>{m.loc.filter((x) => x !== "document").join(".")}</code>: {m.msg}
          </li>
        ))}
      </ul>
    </details>
  );
}

/** The server's HTML with its figures drawn into the placeholders (portals: the figures stay React's). */
export function RenderedView({ rendered }: { rendered: RenderedDocument }) {
  const { t } = useI18n();
  const ref = useRef<HTMLDivElement | null>(null);
  const [slots, setSlots] = useState<{ el: HTMLElement; id: string }[]>([]);
  const figures = useMemo(
    () => Object.fromEntries(Object.entries(rendered.figures).map(([k, f]) => [k, forBrowser(f as unknown as Figure)])) as Record<string, Figure>,
    [rendered],
  );
  useLayoutEffect(() => {
    const root = ref.current;
    if (!root) return;
    setSlots([...root.querySelectorAll<HTMLElement>("div.dmhub-figure[data-figure]")].map((el) => ({ el, id: el.dataset.figure ?? "" })));
  }, [rendered.html]);
  useEffect(() => () => setSlots([]), []);
  return (
    <>
      <div ref={ref} className="rendered-document" data-testid="document-rendered" dangerouslySetInnerHTML={{ __html: rendered.html }} />
      {slots.map(({ el, id }) => {
        const fig = figures[id];
        return createPortal(
          fig ? <FigureView figure={fig} testId={`document-figure-${id}`} label={t("document.figure", { id })} /> : <p className="muted">{t("document.figureMissing", { id })}</p>,
          el,
          id,
        );
      })}
    </>
  );
}
