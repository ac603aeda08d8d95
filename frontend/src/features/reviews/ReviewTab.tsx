/**
 * The review tab of a version: the description document (rendered, with its figures drawn by FigureView
 * into the server's placeholders; the editor for a draft), the compliance summary, the comment thread,
 * the attachments and the history of transitions. Two columns at 1280 px: the document on the left, the
 * discussion on the right.
 */
import type { Refusal } from "../models/actions";
import type { VersionIds } from "../models/api";
import type { ModelRead, VersionRead } from "../models/types";
import { ComplianceCard } from "../models/ComplianceCard";
import { AttachmentsCard } from "./Attachments";
import { CommentsCard } from "./Comments";
import { DocumentCard } from "./DocumentCard";
import { TransitionsCard } from "./TransitionsCard";

export function ReviewTab({
  refresh,
  ids,
  version,
  model,
  refusal,
  editorOpen,
  onEditorOpen,
  onDocumentSaved,
}: {
  /** changes after each transition: the history and the comments are read again */
  refresh: number;
  ids: VersionIds;
  version: VersionRead;
  model: ModelRead;
  refusal: Refusal | null;
  editorOpen: boolean;
  onEditorOpen: (open: boolean) => void;
  onDocumentSaved: () => void;
}) {
  return (
    <div className="review-layout" data-testid="review-tab">
      <div className="review-main">
        <DocumentCard
          refresh={refresh}
          ids={ids}
          version={version}
          model={model}
          refusal={refusal}
          editorOpen={editorOpen}
          onEditorOpen={onEditorOpen}
          onSaved={onDocumentSaved}
        />
      </div>
      <div className="review-aside">
        <ComplianceCard projectId={ids.project_id} versionId={version.id} compact />
        <CommentsCard ids={ids} version={version} refresh={refresh} />
        <AttachmentsCard ids={ids} version={version} model={model} />
        <TransitionsCard ids={ids} refresh={refresh} />
      </div>
    </div>
  );
}
