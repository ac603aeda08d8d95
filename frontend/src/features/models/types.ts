/**
 * Shapes of the review workflow and the description documents (issue 9) under the names the views use:
 * the generated types of the API (src/client/schema.d.ts) wherever the API has the shape; the few that
 * stay hand-written are shapes the views build themselves (anchors, drafts, comment forms, diff lines,
 * the document draft), checked against the generated types in ``contractCheck.ts``.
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

export type Sections = Record<SectionName, string>;

export interface ProblemLoc {
  loc: (string | number)[];
  msg: string;
}

export type DocumentRead = S["DocumentRead"];

export interface DocumentWrite {
  title: string;
  sections: Sections;
  fields: FieldDefinition[];
}

export type RenderedDocument = S["RenderedDocument"];

export type AttachmentKind = "certificate" | "report" | "drawing" | "other";
export const ATTACHMENT_KINDS: AttachmentKind[] = ["certificate", "report", "drawing", "other"];

export type AttachmentRead = S["AttachmentRead"];

export type FieldChange = S["FieldChange"];

export interface DiffLine {
  freq_hz: number;
  amplitude: number;
  label?: string | null;
}

export interface ChangedLine {
  freq_hz_old: number;
  freq_hz_new: number;
  amplitude_old: number;
  amplitude_new: number;
  /** the new label */
  label?: string | null;
  label_old?: string | null;
  label_new?: string | null;
}

export interface AxisDiff {
  axis: string;
  status: "added" | "removed" | "changed" | "unchanged";
  kind_old: string | null;
  kind_new: string | null;
  fields: FieldChange[];
  /** list or object fields that differ, other than the line table */
  changed_arrays?: string[];
  lines: { added: DiffLine[]; removed: DiffLine[]; changed: ChangedLine[]; n_unchanged?: number } | null;
  unit?: string | null;
}

export type VersionDiff = S["VersionDiff"];
