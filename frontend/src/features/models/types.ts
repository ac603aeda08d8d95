/**
 * Shapes of the review workflow and the description documents (issue 9) under the names the views use:
 * the generated types of the API (src/client/schema.d.ts) wherever the API has the shape (the document
 * the editor sends and the version diff included); the few that stay hand-written are shapes the views
 * build themselves (anchors, comment forms), checked against the generated types in ``contractCheck.ts``.
 */
import type { components } from "../../client/schema";

type S = components["schemas"];

export type ModelRead = S["ModelRead"];
export type VersionSummary = S["VersionSummary"];
export type VersionRead = S["VersionRead"];
export type Conditions = S["Conditions"];
export type RequirementItem = S["ModelCreate"]["item"];

export type VersionState = S["VersionSummary"]["state"];

export type Action = "submit" | "start_review" | "approve" | "request_changes" | "withdraw";

export type Actor = S["UserRef"];

export type TransitionRead = S["TransitionRead"];

export type HistoryEvent = S["HistoryEventRead"];

export type AnchorKind = "axis" | "frequency_range" | "line" | "section" | "figure";
/** The figures of the version page a comment can point into (the server's ``FigureName``). */
export type FigureName = "lines" | "spectrum" | "speed" | "speed_map";
export const FIGURE_NAMES: FigureName[] = ["lines", "spectrum", "speed", "speed_map"];
export type SectionName = "overview" | "requirements" | "representation" | "usage";
export const SECTIONS: SectionName[] = ["overview", "requirements", "representation", "usage"];

export interface Anchor {
  kind: AnchorKind;
  /** a FigureName when it is a figure anchor (a point clicked in that figure) */
  figure?: string | null;
  axis?: string | null;
  f_min_hz?: number | null;
  f_max_hz?: number | null;
  freq_hz?: number | null;
  /** a SectionName (one of SECTIONS) when it is a section anchor */
  section?: string | null;
}

export interface CommentBase {
  id: string;
  body: string;
  anchor: Anchor | null;
  author: Actor | null;
  created_at: string;
  updated_at: string | null;
  resolved_at?: string | null;
  resolved_by?: Actor | string | null;
  parent_id?: string | null;
}

export interface CommentThread extends CommentBase {
  replies: CommentBase[];
}

export interface CommentCreate {
  body: string;
  anchor?: Anchor | null;
  parent_id?: string | null;
}

export type InboxItem = S["InboxItem"];

export type Inbox = S["InboxRead"];

export type FieldDefinition = S["FieldDefinition"];

export interface ProblemLoc {
  loc: (string | number)[];
  msg: string;
}

export type DocumentRead = S["DocumentRead"];

/** What the document editor sends (``PUT …/document``): the generated request body, with the keys the
 * server defaults (``title``, ``fields``) always held by the editor's draft. */
export type DocumentWrite = Required<S["DocumentWrite"]>;

export type RenderedDocument = S["RenderedDocument"];

export type AttachmentKind = "certificate" | "report" | "drawing" | "other";
export const ATTACHMENT_KINDS: AttachmentKind[] = ["certificate", "report", "drawing", "other"];

export type AttachmentRead = S["AttachmentRead"];

export type FieldChange = S["FieldChange"];

export type DiffLine = S["DiffLineRead"];

/** A matched line whose amplitude or label changed (``label`` is the new label, ``label_old`` the old). */
export type ChangedLine = S["LineChange"];

export type AxisDiff = S["AxisDiff"];

export type VersionDiff = S["VersionDiff"];
