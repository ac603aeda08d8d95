import { describe, expect, it } from "vitest";
import type { RecordingRead } from "../../api/types";
import { INITIAL_UPLOAD, uploadReducer, type UploadAction, type UploadState } from "./uploadState";

const run = (state: UploadState, ...actions: UploadAction[]) => actions.reduce(uploadReducer, state);
const FILE = new File(["t,x\n0,1\n"], "wheel.csv", { type: "text/csv" });
const RECORDING = { id: "rec-1", original_filename: "wheel.csv", channels: [] } as unknown as RecordingRead;

describe("uploadReducer", () => {
  it("goes idle → uploading (with progress) → ingesting → done for a file that ingests", () => {
    let s = run(INITIAL_UPLOAD, { type: "choose", file: FILE }, { type: "attempt" }, { type: "sending" });
    expect(s).toMatchObject({ file: FILE, filename: "wheel.csv", phase: "uploading", sent: 0, problem: null });
    s = run(s, { type: "progress", sent: 4 }, { type: "active", uploadId: "up-1" }, { type: "ingesting" });
    expect(s).toMatchObject({ sent: 4, activeId: "up-1", phase: "ingesting" });
    s = uploadReducer(s, { type: "stored", recording: RECORDING });
    expect(s).toMatchObject({ phase: "done", recording: RECORDING, activeId: null });
  });

  it("a new file forgets the last recording and upload; a new attempt clears the last problem", () => {
    const before: UploadState = { ...INITIAL_UPLOAD, recording: RECORDING, activeId: "up-0", problem: "old", phase: "failed" };
    const s = uploadReducer(before, { type: "choose", file: FILE });
    expect(s).toMatchObject({ recording: null, activeId: null, problem: "old" });
    expect(uploadReducer(s, { type: "attempt" }).problem).toBeNull();
  });

  it("opens the mapping step: fresh rows hide the issues again; the run's rate fills an empty field only", () => {
    const shown: UploadState = { ...INITIAL_UPLOAD, showIssues: true };
    expect(uploadReducer(shown, { type: "openMapping", freshMapping: true, runFs: null })).toMatchObject({ phase: "mapping", showIssues: false, fsText: "" });
    expect(uploadReducer(shown, { type: "openMapping", freshMapping: false, runFs: "1000" })).toMatchObject({ showIssues: true, fsText: "1000" });
    const typed: UploadState = { ...INITIAL_UPLOAD, fsText: "2048" };
    expect(uploadReducer(typed, { type: "openMapping", freshMapping: true, runFs: "1000" }).fsText).toBe("2048");
    const blank: UploadState = { ...INITIAL_UPLOAD, fsText: "  " };
    expect(uploadReducer(blank, { type: "openMapping", freshMapping: true, runFs: "1000" }).fsText).toBe("1000");
  });

  it("a failure keeps the phase when told to (the mapping step just opened) or moves to failed / mapping", () => {
    const mapping: UploadState = { ...INITIAL_UPLOAD, phase: "mapping" };
    expect(uploadReducer(mapping, { type: "failed", problem: "p", phase: null })).toMatchObject({ phase: "mapping", problem: "p" });
    expect(uploadReducer(mapping, { type: "failed", problem: "q", phase: "failed" })).toMatchObject({ phase: "failed", problem: "q" });
  });

  it("continues an upload from the list without a file, and abandoning returns to idle", () => {
    let s = run({ ...INITIAL_UPLOAD, file: FILE, recording: RECORDING }, { type: "resume", filename: "old.tdms", uploadId: "up-9", problem: "needs mapping" });
    expect(s).toMatchObject({ file: null, filename: "old.tdms", activeId: "up-9", recording: null, problem: "needs mapping" });
    s = run(s, { type: "openMapping", freshMapping: true, runFs: null }, { type: "active", uploadId: null }, { type: "abandoned" });
    expect(s).toMatchObject({ phase: "idle", problem: null, file: null, filename: "", activeId: null });
  });

  it("a cancelled upload is idle again; the drop zone and the fields follow their actions", () => {
    expect(run(INITIAL_UPLOAD, { type: "sending" }, { type: "aborted" }).phase).toBe("idle");
    expect(run(INITIAL_UPLOAD, { type: "drag", over: true }).dragging).toBe(true);
    expect(run(INITIAL_UPLOAD, { type: "drag", over: true }, { type: "drag", over: false }).dragging).toBe(false);
    expect(run(INITIAL_UPLOAD, { type: "setFs", text: "1e3" }, { type: "showIssues" })).toMatchObject({ fsText: "1e3", showIssues: true });
  });
});
