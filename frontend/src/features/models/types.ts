/**
 * Shapes of the review workflow and the description documents (issue 9), as the contract
 * (/tmp/dmhub/review_contract.md) states them. The disturbance-model shapes that already exist on the server
 * come from the generated client (src/client/schema.d.ts); these are the ones the views read from the
 * review and document routes, and they are checked against the generated types once those routes exist
 * (``contractCheck.ts``).
 */
import type { components } from "../../client/schema";

type S = components["schemas"];

export type ModelRead = S["ModelRead"] & { approved_version_number?: number | null; latest_state?: string | null };
export type VersionSummary = S["VersionSummary"] & { state_changed_at?: string | null; allowed_actions?: string[] };
export type VersionRead = S["VersionRead"] & { state_changed_at?: string | null; allowed_actions?: string[] };
export type Conditions = S["Conditions"];
export type RequirementItem = S["ModelCreate"]["item"];

export type VersionState =
  | "draft"
  | "submitted"
  | "in_review"
  | "approved"
  | "changes_requested"
  | "withdrawn"
  | "superseded";

export type Action = "submit" | "start_review" | "approve" | "request_changes" | "withdraw";

export interface Actor {
  id: string;
  display_name: string;
}

export interface TransitionRead {
  id: string;
  action: string;
  from_state: string | null;
  to_state: string;
  reason: string;
  details: Record<string, unknown> | null;
  actor: Actor | null;
  created_at: string;
}

export interface HistoryEvent {
  at: string;
  event: string;
  version_number: number | null;
  actor: Actor | null;
  details: Record<string, unknown> | null;
}

export type AnchorKind = "axis" | "frequency_range" | "line" | "section";
export type SectionName = "overview" | "requirements" | "representation" | "usage";
export const SECTIONS: SectionName[] = ["overview", "requirements", "representation", "usage"];

export interface Anchor {
  kind: AnchorKind;
  axis?: string | null;
  f_min_hz?: number | null;
  f_max_hz?: number | null;
  freq_hz?: number | null;
  /** one of SECTIONS when it is a section anchor */
  section?: SectionName | string | null;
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

export interface InboxItem {
  model_id: string;
  model_name: string;
  item: string;
  equipment_id: string;
  equipment_name: string;
  version_id: string;
  number: number;
  state: string;
  state_changed_at: string | null;
  open_threads: number;
}

export interface Inbox {
  awaiting_review: InboxItem[];
  sent_back: InboxItem[];
  submitted: InboxItem[];
}

export interface FieldDefinition {
  name: string;
  definition: string;
  unit: string;
}

export type Sections = Record<SectionName, string>;

export interface ProblemLoc {
  loc: (string | number)[];
  msg: string;
}

export interface DocumentRead {
  version_id: string;
  title: string;
  sections: Sections;
  fields: FieldDefinition[];
  complete: boolean;
  missing: ProblemLoc[];
  editable: boolean;
  stored: boolean;
  /** stored, or before the first save previous_version (a copy) or template */
  source?: string;
  based_on_version?: number | null;
  updated_at?: string | null;
}

export interface DocumentWrite {
  title: string;
  sections: Sections;
  fields: FieldDefinition[];
}

export interface RenderedDocument {
  html: string;
  /** plotly figure dicts ({data, layout}) by placeholder id */
  figures: Record<string, Record<string, unknown>>;
}

export type AttachmentKind = "certificate" | "report" | "drawing" | "other";
export const ATTACHMENT_KINDS: AttachmentKind[] = ["certificate", "report", "drawing", "other"];

export interface AttachmentRead {
  id: string;
  version_id?: string;
  filename: string;
  media_type: string;
  kind: AttachmentKind | string;
  description: string;
  size_bytes: number;
  sha256: string;
  uploaded_by?: Actor | null;
  uploaded_by_id?: string | null;
  created_at: string;
}

export interface FieldChange {
  field: string;
  old?: unknown;
  new?: unknown;
}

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

export interface VersionDiff {
  from: { version_id: string; number: number };
  to: { version_id: string; number: number };
  conditions: FieldChange[];
  axes: AxisDiff[];
  document: { section: string; diff: string }[];
}
