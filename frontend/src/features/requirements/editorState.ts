/**
 * The requirements editor's state and its reducer: every change the editor makes — an edit of the set, a
 * line, an axis or a segment, the line and axis shown, the live preview's answer, the steps of saving, the
 * plot's axis scales — is a typed action, and ``editorReducer`` is a pure function of (state, action), so
 * what the editor does is tested in Node (editorState.test.ts) without a DOM. The view dispatches actions;
 * the requests (preview, save) stay in the view and report their outcome as actions.
 */
import type { Scale } from "../../plots/figures";
import {
  copyAxis,
  copyLine,
  copySegmentsToSameUnit,
  convertSegment,
  newPowerLaw,
  newTable,
  nextAxisName,
  parseEngineering,
  type AxisForm,
  type LineForm,
  type RequirementForm,
  type SegmentRow,
} from "./envelopeForm";

/** What ``POST …/envelopes/evaluate`` answers: per line and axis the band, continuity and joins; the figure. */
export type Evaluation = {
  lines: {
    name: string;
    axes: {
      axis: string;
      unit: string;
      band_hz: number[];
      continuous: boolean;
      description: string;
      joins: { freq_hz: number; gap_hz: number; left_limit: number; right_limit: number; relative_jump: number; owner: string }[];
    }[];
  }[];
  figure?: Record<string, unknown> | null;
};

export type PreviewStatus = "pending" | "ok" | "invalid" | "error";

export interface EditorState {
  form: RequirementForm;
  /** The line and axis picked; clamped to the form's lines and axes when read (``currentIndices``). */
  lineIndex: number;
  axisIndex: number;
  /** Edited since the last save (or since the set was loaded). */
  dirty: boolean;
  /** The set's name as saved (the page's title). */
  title: string;
  savedAt: string | null;
  /** Save was pressed at least once: from then on a missing name is shown. */
  submitted: boolean;
  saving: boolean;
  /** The last save's failure, and its problems keyed by API field (cleared by the next edit). */
  saveError: unknown;
  saveErrors: Record<string, string>;
  /** The live preview: its status, the last good evaluation, a 422's problems by field, another failure. */
  status: PreviewStatus;
  evaluation: Evaluation | null;
  evalErrors: Record<string, string>;
  evalProblem: unknown;
  /** The axes that "copy to the axes in the same unit" copied to (null: no message shown). */
  copiedTo: string[] | null;
  /** The plot's axis scales the person chose (null: the figure's own). */
  scales: Record<"x" | "y", Scale | null>;
}

type Patch<T> = Partial<T> | ((old: T) => T);

export type EditorAction =
  // edits of the form (each marks the form dirty and clears the last save's field problems)
  | { type: "setFields"; patch: Partial<Pick<RequirementForm, "name" | "item" | "source" | "description">> }
  | { type: "updateLine"; patch: Partial<Pick<LineForm, "name" | "description">> }
  | { type: "updateAxis"; patch: Partial<Omit<AxisForm, "key" | "segments">> }
  | { type: "updateSegment"; index: number; patch: Partial<SegmentRow> }
  | { type: "convertSegment"; index: number; kind: SegmentRow["kind"] }
  | { type: "removeSegment"; index: number }
  | { type: "addSegment"; kind: SegmentRow["kind"] }
  | { type: "addLine"; name: string }
  | { type: "removeLine" }
  | { type: "addAxis" }
  | { type: "removeAxis" }
  | { type: "copyToSameUnit" }
  // what is shown
  | { type: "selectLine"; index: number }
  | { type: "selectAxis"; index: number }
  | { type: "setScale"; axis: "x" | "y"; scale: Scale }
  // the live preview
  | { type: "previewInvalid" }
  | { type: "previewPending" }
  | { type: "previewOk"; evaluation: Evaluation }
  | { type: "previewRejected"; errors: Record<string, string> }
  | { type: "previewFailed"; problem: unknown }
  // saving
  | { type: "submit" }
  | { type: "saveBlocked"; nameError: string | null }
  | { type: "saveStart" }
  | { type: "created" }
  | { type: "saved"; form: RequirementForm; title: string; savedAt: string }
  | { type: "saveFailed"; error: unknown; errors: Record<string, string> | null };

export function initialEditorState(form: RequirementForm, title: string, savedAt: string | null): EditorState {
  return {
    form,
    lineIndex: 0,
    axisIndex: 0,
    dirty: false,
    title,
    savedAt,
    submitted: false,
    saving: false,
    saveError: null,
    saveErrors: {},
    status: "pending",
    evaluation: null,
    evalErrors: {},
    evalProblem: null,
    copiedTo: null,
    scales: { x: null, y: null },
  };
}

/** The line and axis shown: the picked ones, or the last ones when the pick is past the end. */
export function currentIndices(state: Pick<EditorState, "form" | "lineIndex" | "axisIndex">): { li: number; ai: number } {
  const li = Math.min(state.lineIndex, state.form.lines.length - 1);
  const ai = Math.min(state.axisIndex, state.form.lines[li].axes.length - 1);
  return { li, ai };
}

const patched = <T>(old: T, patch: Patch<T>): T => (typeof patch === "function" ? patch(old) : { ...old, ...patch });

function mapLine(form: RequirementForm, li: number, patch: Patch<LineForm>): RequirementForm {
  return { ...form, lines: form.lines.map((l, i) => (i === li ? patched(l, patch) : l)) };
}

function mapAxis(form: RequirementForm, li: number, ai: number, patch: Patch<AxisForm>): RequirementForm {
  return mapLine(form, li, (l) => ({ ...l, axes: l.axes.map((a, j) => (j === ai ? patched(a, patch) : a)) }));
}

function mapSegment(form: RequirementForm, li: number, ai: number, k: number, patch: Patch<SegmentRow>): RequirementForm {
  return mapAxis(form, li, ai, (a) => ({ ...a, segments: a.segments.map((s, j) => (j === k ? patched(s, patch) : s)) }));
}

/** The highest band end of the axis's power laws (a new row continues after it), or null. */
function lastBandEnd(a: AxisForm): number | null {
  const ends = a.segments.map((s) => (s.kind === "power_law" ? parseEngineering(s.fMax) : null)).filter((v): v is number => typeof v === "number");
  return ends.length ? Math.max(...ends) : null;
}

/** A new row continuing after the axis's last band end (from 10 Hz, closed at its start, on an empty axis). */
export function nextSegment(a: AxisForm, kind: SegmentRow["kind"]): SegmentRow {
  const end = lastBandEnd(a);
  const start = end ?? 10;
  return kind === "power_law"
    ? newPowerLaw({ fMin: String(start), fMax: String(start * 2), includeMin: end === null })
    : newTable({ freqs: `${start}, ${start * 10}`, includeMin: end === null });
}

/** The unit a new axis gets: N m for a torque name (M…, T…), N for a force (F…), else the copied axis's. */
function unitOfNewAxis(name: string, copied: AxisForm): string {
  return /^[MT]/i.test(name) ? "N m" : /^F/i.test(name) ? "N" : copied.unit;
}

/** The form after an edit, or null when the action is not an edit of the form (or changes nothing). */
function edited(state: EditorState, action: EditorAction): Pick<EditorState, "form" | "lineIndex" | "axisIndex" | "copiedTo"> | null {
  const { form } = state;
  const { li, ai } = currentIndices(state);
  const line = form.lines[li];
  const axis = line.axes[ai];
  const same = { lineIndex: state.lineIndex, axisIndex: state.axisIndex, copiedTo: state.copiedTo };
  switch (action.type) {
    case "setFields":
      return { ...same, form: { ...form, ...action.patch } };
    case "updateLine":
      return { ...same, form: mapLine(form, li, action.patch) };
    case "updateAxis":
      return { ...same, form: mapAxis(form, li, ai, action.patch) };
    case "updateSegment":
      return { ...same, form: mapSegment(form, li, ai, action.index, action.patch) };
    case "convertSegment":
      return { ...same, form: mapSegment(form, li, ai, action.index, (s) => convertSegment(s, action.kind)) };
    case "removeSegment":
      return { ...same, form: mapAxis(form, li, ai, (a) => ({ ...a, segments: a.segments.filter((_, j) => j !== action.index) })) };
    case "addSegment":
      return { ...same, form: mapAxis(form, li, ai, (a) => ({ ...a, segments: [...a.segments, nextSegment(a, action.kind)] })) };
    case "addLine":
      return { ...same, form: { ...form, lines: [...form.lines, copyLine(line, action.name)] }, lineIndex: form.lines.length };
    case "removeLine":
      if (form.lines.length < 2) return null;
      return { ...same, form: { ...form, lines: form.lines.filter((_, i) => i !== li) }, lineIndex: Math.max(0, li - 1) };
    case "addAxis": {
      const name = nextAxisName(line.axes.map((a) => a.axis));
      const added = { ...copyAxis(axis, name), unit: unitOfNewAxis(name, axis) };
      return { ...same, form: mapLine(form, li, (l) => ({ ...l, axes: [...l.axes, added] })), axisIndex: line.axes.length };
    }
    case "removeAxis":
      if (line.axes.length < 2) return null;
      return { ...same, form: mapLine(form, li, (l) => ({ ...l, axes: l.axes.filter((_, j) => j !== ai) })), axisIndex: Math.max(0, ai - 1) };
    case "copyToSameUnit": {
      const { line: next, copied } = copySegmentsToSameUnit(line, ai);
      return { ...same, form: mapLine(form, li, () => next), copiedTo: copied };
    }
    default:
      return null;
  }
}

function step(state: EditorState, action: EditorAction): EditorState {
  const edit = edited(state, action);
  if (edit) return { ...state, ...edit, dirty: true, saveErrors: {} };
  switch (action.type) {
    case "selectLine":
      return { ...state, lineIndex: action.index };
    case "selectAxis":
      return { ...state, axisIndex: action.index };
    case "setScale":
      return { ...state, scales: { ...state.scales, [action.axis]: action.scale } };
    case "previewInvalid":
      return { ...state, status: "invalid" };
    case "previewPending":
      return { ...state, status: "pending" };
    case "previewOk":
      return { ...state, status: "ok", evaluation: action.evaluation, evalErrors: {}, evalProblem: null };
    case "previewRejected":
      return { ...state, status: "invalid", evalErrors: action.errors, evalProblem: null };
    case "previewFailed":
      return { ...state, status: "error", evalProblem: action.problem };
    case "submit":
      return { ...state, submitted: true, saveError: null };
    case "saveBlocked":
      return action.nameError === null ? state : { ...state, saveErrors: { name: action.nameError } };
    case "saveStart":
      return { ...state, saving: true };
    case "created":
      return { ...state, saving: false, dirty: false };
    case "saved":
      return { ...state, saving: false, dirty: false, form: action.form, title: action.title, savedAt: action.savedAt };
    case "saveFailed":
      return { ...state, saving: false, saveError: action.error, saveErrors: action.errors ?? state.saveErrors };
    default:
      return state;
  }
}

/** The editor's reducer. Showing another line or axis hides the "copied to …" message. */
export function editorReducer(state: EditorState, action: EditorAction): EditorState {
  const next = step(state, action);
  if (next === state || next.copiedTo === null) return next;
  const before = currentIndices(state);
  const after = currentIndices(next);
  return before.li === after.li && before.ai === after.ai ? next : { ...next, copiedTo: null };
}

/**
 * The problems shown at the fields: the preview's and the last save's from the server, and the client's own
 * checks translated by ``message`` — a missing name only once save was pressed.
 */
export function visibleErrors(
  state: Pick<EditorState, "evalErrors" | "saveErrors" | "submitted">,
  clientProblems: Record<string, string>,
  message: (problem: string) => string,
): Record<string, string> {
  const out: Record<string, string> = { ...state.evalErrors, ...state.saveErrors };
  for (const [k, v] of Object.entries(clientProblems)) {
    if (k === "name" && !state.submitted) continue;
    out[k] = message(v);
  }
  return out;
}
