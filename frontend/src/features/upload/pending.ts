/**
 * Which answers of the server open the mapping step, and the run's pending uploads.
 *
 * Any refusal that a mapping (or a stated sample rate) can fix keeps the staged upload on the server in
 * state ``needs_mapping``; its 422 answer carries the ``upload_id``, the ``code`` and the file's
 * ``raw_channels``. The same is kept in the upload's ``inspection``, so that ``GET …/runs/{id}/uploads``
 * lets a reloaded page continue the mapping without sending the file again.
 */
import type { Problem, RawChannel } from "../../api/problem";
import type { UploadRead } from "../../api/types";

/** What the mapping step needs to open: the upload, the refusal and the file's raw channels. */
export interface MappingOpening {
  uploadId: string;
  filename: string;
  code: string;
  detail: string | undefined;
  channel: string | null;
  rawChannels: RawChannel[];
  unresolved: string[];
  /** The first values of each raw channel (the mapping table's preview column). */
  preview: Record<string, (number | null)[]>;
  /** The sample rate the file states: null when it states none, undefined when the server did not say. */
  fileFsHz?: number | null;
}

const rate = (v: unknown): number | null | undefined => (typeof v === "number" ? v : v === null ? null : undefined);

function previewOf(v: unknown): Record<string, (number | null)[]> {
  if (!v || typeof v !== "object" || Array.isArray(v)) return {};
  const out: Record<string, (number | null)[]> = {};
  for (const [k, values] of Object.entries(v as Record<string, unknown>)) {
    if (Array.isArray(values)) out[k] = values.map((x) => (typeof x === "number" && Number.isFinite(x) ? x : null));
  }
  return out;
}

/** The mapping step for this answer, or null when the answer does not leave an upload waiting. */
export function openingFromProblem(p: Problem | null | undefined, filename: string): MappingOpening | null {
  if (!p || typeof p.upload_id !== "string" || !p.upload_id) return null;
  if (p.upload_state !== undefined && p.upload_state !== "needs_mapping") return null;
  return {
    uploadId: p.upload_id,
    filename: p.file ?? filename,
    code: p.code ?? "needs_mapping",
    detail: p.detail,
    channel: p.channel ?? null,
    rawChannels: Array.isArray(p.raw_channels) ? p.raw_channels : [],
    unresolved: Array.isArray(p.unresolved) ? p.unresolved : [],
    preview: previewOf(p.preview),
    fileFsHz: rate(p.file_fs_hz),
  };
}

const str = (v: unknown): string | undefined => (typeof v === "string" ? v : undefined);

/** The mapping step of an upload waiting on the server (from its stored inspection). */
export function openingFromUpload(u: UploadRead): MappingOpening | null {
  if (u.state !== "needs_mapping") return null;
  const ins = (u.inspection ?? {}) as Record<string, unknown>;
  const last = (ins.last_error ?? {}) as Record<string, unknown>;
  return {
    uploadId: u.id,
    filename: u.filename,
    code: str(ins.code) ?? str(last.code) ?? "needs_mapping",
    detail: str(ins.detail) ?? str(last.detail),
    channel: str(last.channel) ?? null,
    rawChannels: Array.isArray(ins.raw_channels) ? (ins.raw_channels as RawChannel[]) : [],
    unresolved: Array.isArray(ins.unresolved) ? (ins.unresolved as string[]) : [],
    preview: previewOf(ins.preview),
    fileFsHz: rate(ins.file_fs_hz),
  };
}

/** The problem an opening stands for (what the form places on its rows, as if just answered). */
export function problemOfOpening(o: MappingOpening): Problem {
  return {
    type: "about:blank",
    title: o.code,
    status: 422,
    code: o.code,
    detail: o.detail,
    channel: o.channel,
    file: o.filename,
    raw_channels: o.rawChannels,
    unresolved: o.unresolved,
    preview: o.preview,
    file_fs_hz: o.fileFsHz,
    upload_id: o.uploadId,
    upload_state: "needs_mapping",
  };
}

export interface PendingItem {
  id: string;
  filename: string;
  /** ``mapping``: can be continued here; ``incomplete``: bytes are missing (send the file again). */
  kind: "mapping" | "incomplete";
  code: string | null;
  receivedBytes: number;
  sizeBytes: number | null;
  createdAt: string;
  opening: MappingOpening | null;
}

/** The run's pending uploads as listed (newest first), without the one open in the uploader. */
export function pendingItems(uploads: UploadRead[], activeId: string | null = null): PendingItem[] {
  return uploads
    .filter((u) => u.id !== activeId && (u.state === "needs_mapping" || u.state === "receiving"))
    .map((u) => {
      const opening = openingFromUpload(u);
      return {
        id: u.id,
        filename: u.filename,
        kind: opening ? "mapping" : "incomplete",
        code: opening?.code ?? null,
        receivedBytes: u.received_bytes,
        sizeBytes: u.size_bytes,
        createdAt: u.created_at,
        opening,
      };
    });
}
