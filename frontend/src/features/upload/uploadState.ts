/**
 * The uploader's state and its reducer (the channel mapping has its own, ``mappingReducer`` in mapping.ts):
 * which file, the phase of the upload (idle → uploading → ingesting → done, or mapping / failed), the bytes
 * sent, the server's last problem, the stored recording, the upload waiting on the server, the sample-rate
 * field, and whether the mapping's issues are shown. ``uploadReducer`` is a pure function of (state, action),
 * tested in uploadState.test.ts; the requests stay in Uploader.tsx and report their outcome as actions.
 */
import type { RecordingRead } from "../../api/types";

export type Phase = "idle" | "uploading" | "ingesting" | "mapping" | "done" | "failed";

export interface UploadState {
  /** The file chosen here (null for an upload continued from the list: its bytes are on the server). */
  file: File | null;
  filename: string;
  phase: Phase;
  /** Bytes the server has received. */
  sent: number;
  /** The last failure (an ApiError for the server's problem), shown where it applies. */
  problem: unknown;
  recording: RecordingRead | null;
  /** The upload on the server this uploader works on (highlighted in the list of unfinished uploads). */
  activeId: string | null;
  /** The sample rate as typed [Hz]. */
  fsText: string;
  /** A file is dragged over the drop zone. */
  dragging: boolean;
  /** Submit was pressed in the mapping step: its issues are shown. */
  showIssues: boolean;
}

export type UploadAction =
  | { type: "choose"; file: File }
  | { type: "resume"; filename: string; uploadId: string; problem: unknown }
  | { type: "attempt" }
  | { type: "sending" }
  | { type: "progress"; sent: number }
  | { type: "active"; uploadId: string | null }
  | { type: "ingesting" }
  | { type: "stored"; recording: RecordingRead }
  | { type: "aborted" }
  /** The mapping step opens; ``freshMapping``: its rows are new (their issues hidden again); ``runFs``: the
   * run's sample rate offered in an empty field. */
  | { type: "openMapping"; freshMapping: boolean; runFs: string | null }
  | { type: "failed"; problem: unknown; phase: "failed" | "mapping" | null }
  | { type: "abandoned" }
  | { type: "setFs"; text: string }
  | { type: "drag"; over: boolean }
  | { type: "showIssues" };

export const INITIAL_UPLOAD: UploadState = {
  file: null,
  filename: "",
  phase: "idle",
  sent: 0,
  problem: null,
  recording: null,
  activeId: null,
  fsText: "",
  dragging: false,
  showIssues: false,
};

export function uploadReducer(state: UploadState, action: UploadAction): UploadState {
  switch (action.type) {
    case "choose":
      return { ...state, file: action.file, filename: action.file.name, recording: null, activeId: null };
    case "resume":
      return { ...state, file: null, filename: action.filename, recording: null, activeId: action.uploadId, problem: action.problem };
    case "attempt":
      return { ...state, problem: null };
    case "sending":
      return { ...state, phase: "uploading", sent: 0 };
    case "progress":
      return { ...state, sent: action.sent };
    case "active":
      return { ...state, activeId: action.uploadId };
    case "ingesting":
      return { ...state, phase: "ingesting" };
    case "stored":
      return { ...state, activeId: null, recording: action.recording, phase: "done" };
    case "aborted":
      return { ...state, phase: "idle" };
    case "openMapping":
      return {
        ...state,
        phase: "mapping",
        showIssues: action.freshMapping ? false : state.showIssues,
        fsText: action.runFs !== null && !state.fsText.trim() ? action.runFs : state.fsText,
      };
    case "failed":
      return { ...state, problem: action.problem, phase: action.phase ?? state.phase };
    case "abandoned":
      return { ...state, phase: "idle", problem: null, file: null, filename: "" };
    case "setFs":
      return { ...state, fsText: action.text };
    case "drag":
      return { ...state, dragging: action.over };
    case "showIssues":
      return { ...state, showIssues: true };
  }
}
