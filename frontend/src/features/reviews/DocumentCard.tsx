/**
 * The model description document of a version (§9.1 B): the server's rendering (``…/document/render?
 * format=json``: an HTML fragment and its figures; each ``div.dmhub-figure[data-figure]`` placeholder gets
 * the figure drawn by FigureView), links to the standalone HTML and the PDF, what is still missing before
 * a submit, and — for a draft the caller may edit — the editor.
 */
import { useEffect, useLayoutEffect, useMemo, useRef, useState } from "react";
import { createPortal } from "react-dom";
import { forBrowser, type Figure } from "../../plots/figures";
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
import { fromServer } from "./missing";
import { PlainMissingList } from "./MissingList";
import { useAnchorPicker } from "./anchorContext";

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
          <a
            href={documentUrl(ids, "pdf")}
            target="_blank"
            rel="noreferrer"
            data-testid="document-pdf"
            onClick={(e) => openPreparedPdf(e, documentUrl(ids, "pdf"), t("document.pdfPreparing"), (detail) => t("document.pdfFailed", { detail }))}
          >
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
  if (missing.length === 0) return null;
  return <PlainMissingList items={fromServer(missing)} testId="document-missing" />;
}

/** The server's HTML with its figures drawn into the placeholders (portals: the figures stay React's). */
export function RenderedView({ rendered }: { rendered: RenderedDocument }) {
  const { t } = useI18n();
  const ref = useRef<HTMLDivElement | null>(null);
  const [slots, setSlots] = useState<{ el: HTMLElement; id: string }[]>([]);
  const [sectionSlots, setSectionSlots] = useState<{ el: HTMLElement; section: string }[]>([]);
  const picker = useAnchorPicker();
  const figures = useMemo(
    () => Object.fromEntries(Object.entries(rendered.figures).map(([k, f]) => [k, forBrowser(f as unknown as Figure)])) as Record<string, Figure>,
    [rendered],
  );
  useLayoutEffect(() => {
    const root = ref.current;
    if (!root) return;
    setSlots([...root.querySelectorAll<HTMLElement>("div.dmhub-figure[data-figure]")].map((el) => ({ el, id: el.dataset.figure ?? "" })));
    setSectionSlots(
      [...root.querySelectorAll<HTMLElement>("section[data-section] > h2")].map((h) => {
        const slot = document.createElement("span");
        slot.className = "section-comment";
        h.appendChild(slot);
        return { el: slot, section: (h.parentElement as HTMLElement).dataset.section ?? "" };
      }),
    );
  }, [rendered.html]);
  useEffect(
    () => () => {
      setSlots([]);
      setSectionSlots([]);
    },
    [],
  );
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
      {picker.enabled &&
        sectionSlots.map(({ el, section }) =>
          createPortal(
            <button type="button" className="button-link" onClick={() => picker.pick({ kind: "section", section })} data-testid={`comment-section-${section}`}>
              {t("anchor.commentSection")}
            </button>,
            el,
            `section-${section}`,
          ),
        )}
    </>
  );
}

/**
 * The PDF in a new tab that says "preparing the PDF…" while the server renders it (a few seconds: its
 * figures are drawn by a headless browser), then shows it. A modified click (new window, download) and a
 * blocked pop-up keep the link's own behaviour.
 */
export function openPreparedPdf(
  e: { preventDefault: () => void; button: number; ctrlKey: boolean; metaKey: boolean; shiftKey: boolean; altKey: boolean },
  url: string,
  preparing: string,
  failed: (detail: string) => string,
): void {
  if (e.button !== 0 || e.ctrlKey || e.metaKey || e.shiftKey || e.altKey) return;
  const tab = window.open("", "_blank");
  if (!tab) return; // pop-up blocked: the link opens the PDF itself
  e.preventDefault();
  tab.document.title = preparing;
  const note = tab.document.createElement("p");
  note.textContent = preparing;
  note.setAttribute("data-testid", "pdf-preparing");
  note.style.font = "16px system-ui, sans-serif";
  note.style.margin = "2em";
  tab.document.body.replaceChildren(note);
  fetch(url, { credentials: "same-origin" })
    .then(async (r) => {
      if (!r.ok) {
        const body = (await r.json().catch(() => null)) as { detail?: string } | null;
        throw new Error(body?.detail ?? `${r.status} ${r.statusText}`);
      }
      return r.blob();
    })
    .then((blob) => {
      tab.location.href = URL.createObjectURL(blob);
    })
    .catch((err: unknown) => {
      note.textContent = failed(err instanceof Error ? err.message : String(err));
    });
}
