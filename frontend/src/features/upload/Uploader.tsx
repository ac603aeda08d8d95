import { useEffect, useReducer, useRef, useState, type DragEvent } from "react";
import { ApiError, type Problem } from "../../api/problem";
import type { IngestOptions, RecordingRead } from "../../api/types";
import {
  apiTransport,
  forgetUpload,
  ingestUpload,
  progressPercent,
  rememberUpload,
  rememberedUpload,
  resumeKey,
  sendFile,
} from "./api";
import { api, apiList } from "../../api/http";
import { formatBytes, formatQuantity, parseNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, routePath } from "../../router";
import { NumberField, ProblemMessage, useLoad } from "../../ui/common";
import { MappingStep } from "./MappingStep";
import { clearDraft, loadDraft, restoredRows, saveDraft, type MappingDraft } from "./draft";
import {
  EMPTY_MAPPING,
  SAMPLE_RATE_CODES,
  hasIssues,
  initialMapping,
  mappingBody,
  mappingReducer,
  placeProblem,
  placeValidationErrors,
  reasonKey,
  validateMapping,
  type MappingState,
} from "./mapping";
import { openingFromProblem, openingFromUpload, problemOfOpening, type MappingOpening } from "./pending";
import { PendingUploads } from "./PendingUploads";
import { INITIAL_UPLOAD, uploadReducer } from "./uploadState";

const ACCEPT = ".csv,.tsv,.txt,.h5,.hdf5,.uff,.unv,.mat,.tdms,.npz";

/** A refusal after which the upload is gone on the server (the file must be sent again). */
function uploadGone(p: Problem | null): boolean {
  return p !== null && p.status !== 401 && p.status < 500 && !(p.status === 422 && p.errors?.length && !p.code);
}

/**
 * Upload a file to a run: drag and drop or a file button, a progress bar (the resumable flow, in parts),
 * then the ingest; when the server refuses the file for a reason a mapping or a sample rate can fix, the
 * mapping step (the upload waits on the server meanwhile, and the run's unfinished uploads are listed so
 * that a reloaded page continues them); problems are shown where they apply (the sample rate field, the
 * channel's row and field).
 */
export function Uploader({
  projectId,
  runId,
  runFsHz,
  onRecording,
  chunkBytes,
}: {
  projectId: string;
  runId: string;
  /** The run's acquisition sample rate, offered when the file states none. */
  runFsHz?: number | null;
  onRecording: (r: RecordingRead) => void;
  chunkBytes?: number;
}) {
  const { t, lang, locale } = useI18n();
  const [upload, update] = useReducer(uploadReducer, INITIAL_UPLOAD);
  const { file, filename, phase, sent, problem, recording, activeId, fsText, dragging, showIssues } = upload;
  const [mapping, dispatch] = useReducer(mappingReducer, EMPTY_MAPPING);
  /** The mapping step was reopened from this tab's draft after a reload. */
  const [restored, setRestored] = useState(false);
  const triedDraft = useRef(false);
  /** The file states no sample rate of its own (so the run's can be offered without contradicting it). */
  const [fileStatesNoRate, setFileStatesNoRate] = useState(false);
  const uploadId = useRef<string | null>(null);
  const abort = useRef<AbortController | null>(null);
  const inputRef = useRef<HTMLInputElement>(null);
  const transport = apiTransport(projectId, runId);
  const pending = useLoad(
    (signal) => apiList("/api/v1/projects/{project_id}/runs/{run_id}/uploads", { path: { project_id: projectId, run_id: runId }, signal }),
    [projectId, runId],
  );

  const setUpload = (id: string | null) => {
    uploadId.current = id;
    update({ type: "active", uploadId: id });
  };

  const fsValue = parseNumber(fsText);
  const fsError = fsValue === undefined || (typeof fsValue === "number" && !(fsValue > 0)) ? t("form.positive") : undefined;
  const runFs = typeof runFsHz === "number" && runFsHz > 0 ? runFsHz : null;

  /** Open (or refresh) the mapping step for an upload waiting on the server (with a reloaded tab's
   * ``draft``: its edits). The run's sample rate fills an empty field when no column is the time. */
  const openMapping = (o: MappingOpening, keepEdits: boolean, draft: MappingDraft | null = null) => {
    const fresh = initialMapping(o.rawChannels, o.unresolved, o.preview);
    const freshMapping = !keepEdits || mapping.rows.map((r) => r.key).join("\n") !== fresh.rows.map((r) => r.key).join("\n");
    let next: MappingState;
    if (freshMapping) {
      next = { ...fresh, rows: restoredRows(fresh.rows, draft) };
    } else {
      const open = new Set(o.unresolved);
      const preview = Object.keys(fresh.preview).length ? fresh.preview : mapping.preview;
      next = { ...mapping, preview, rows: mapping.rows.map((r) => ({ ...r, unresolved: open.has(r.key) })) };
    }
    dispatch({ type: "reset", state: next });
    const hasTime = next.rows.some((r) => r.quantity === "time" && !r.skip);
    const noRate = o.fileFsHz === null;
    setFileStatesNoRate(noRate);
    if (draft?.fsText) update({ type: "setFs", text: draft.fsText });
    const offer = !hasTime && runFs !== null && !draft?.fsText && (noRate || SAMPLE_RATE_CODES.has(o.code));
    update({ type: "openMapping", freshMapping, runFs: offer ? String(runFs) : null });
  };

  /** Make sure the server holds the whole file (upload or resume; not for an upload continued from the
   * list, whose file is on the server already), then ingest it with ``options``. */
  const process = async (f: File | null, options: IngestOptions, inMapping: boolean) => {
    const key = f ? resumeKey(runId, f) : null;
    update({ type: "attempt" });
    abort.current = new AbortController();
    try {
      let id = uploadId.current;
      if (f && key) {
        if (id) {
          try {
            const st = await transport.status(id);
            if (st.state === "receiving" && st.received_bytes < f.size) id = null;
            else if (st.state !== "receiving" && st.state !== "needs_mapping") id = null;
          } catch {
            id = null;
          }
        }
        if (!id) {
          update({ type: "sending" });
          const up = await sendFile(f, transport, {
            chunkBytes,
            resumeId: uploadId.current ?? rememberedUpload(key),
            onCreated: (u) => rememberUpload(key, u.id),
            onProgress: (s) => update({ type: "progress", sent: s }),
            signal: abort.current.signal,
          });
          id = up.id;
        }
      }
      if (!id) return;
      setUpload(id);
      update({ type: "ingesting" });
      const rec = await ingestUpload(projectId, id, options);
      if (key) forgetUpload(key);
      clearDraft(runId);
      setUpload(null);
      update({ type: "stored", recording: rec });
      onRecording(rec);
      pending.reload();
    } catch (e) {
      if (e instanceof DOMException && e.name === "AbortError") {
        update({ type: "aborted" });
        return;
      }
      const p: Problem | null = e instanceof ApiError ? e.problem : null;
      const opening = openingFromProblem(p, f?.name ?? filename);
      if (opening) {
        // The upload waits on the server for its mapping (or its sample rate).
        setUpload(opening.uploadId);
        openMapping(opening, inMapping);
        update({ type: "failed", problem: e, phase: null });
        pending.reload();
        return;
      }
      if (uploadGone(p)) {
        // Any other refusal deletes the upload on the server: a new attempt sends the file again.
        setUpload(null);
        if (key) forgetUpload(key);
        clearDraft(runId);
        update({ type: "failed", problem: e, phase: "failed" });
        pending.reload();
        return;
      }
      update({ type: "failed", problem: e, phase: inMapping ? "mapping" : "failed" });
    }
  };

  const options = (): IngestOptions => ({ fs_hz: typeof fsValue === "number" ? fsValue : null });

  const start = (f: File) => {
    uploadId.current = null;
    setRestored(false);
    clearDraft(runId);
    update({ type: "choose", file: f });
    dispatch({ type: "reset", state: EMPTY_MAPPING });
    void process(f, options(), false);
  };

  /** Continue the mapping of an upload listed as waiting (after a reload, or from another visit). */
  const resume = (o: MappingOpening, draft: MappingDraft | null = null) => {
    abort.current?.abort();
    uploadId.current = o.uploadId;
    setRestored(draft !== null);
    update({ type: "resume", filename: o.filename, uploadId: o.uploadId, problem: new ApiError(problemOfOpening(o)) });
    openMapping(o, false, draft);
  };

  // A reloaded tab continues the mapping it was in (the upload waits on the server; the file is not sent again).
  useEffect(() => {
    if (triedDraft.current || pending.data === undefined || pending.data === null || phase !== "idle") return;
    triedDraft.current = true;
    const draft = loadDraft(runId);
    if (!draft) return;
    const waiting = pending.data.find((u) => u.id === draft.uploadId);
    const opening = waiting ? openingFromUpload(waiting) : null;
    if (opening) resume(opening, draft);
    else clearDraft(runId);
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [pending.data, phase, runId]);

  // The time column skipped (or given another quantity) in a file that states no rate: offer the run's.
  const hasTimeRow = mapping.timeKeys.length > 0;
  useEffect(() => {
    if (phase === "mapping" && !hasTimeRow && fileStatesNoRate && runFs !== null && !fsText.trim()) update({ type: "setFs", text: String(runFs) });
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [hasTimeRow]);

  // Keep the mapping in progress for a reload of this tab.
  useEffect(() => {
    if (phase === "mapping" && activeId) saveDraft(runId, { uploadId: activeId, filename, rows: mapping.rows, fsText });
  }, [phase, activeId, filename, mapping.rows, fsText, runId]);

  const p = problem instanceof ApiError ? problem.problem : null;
  const code = p?.code ?? null;
  const formErrors = phase === "mapping" ? placeValidationErrors(mapping, p) : { rows: {}, fs: null, other: [] };
  const timeKey = mapping.timeKeys[0] ?? null;
  const fsNeeded = phase === "mapping" && code !== null && SAMPLE_RATE_CODES.has(code) && timeKey === null;

  const submitMapping = () => {
    if (!uploadId.current && !file) return;
    const issues = validateMapping(mapping);
    update({ type: "showIssues" });
    if (hasIssues(issues) || (timeKey === null && fsError) || (fsNeeded && fsValue === null)) return;
    // With a time column the sample rate is derived from it (a rate typed as well would only be checked
    // against it); without one, the rate typed (or the run's) is sent.
    const fs = timeKey === null && typeof fsValue === "number" ? fsValue : null;
    void process(file, { fs_hz: fs, mapping: mappingBody(mapping) }, true);
  };

  const abandon = async () => {
    abort.current?.abort();
    const id = uploadId.current;
    setUpload(null);
    if (file) forgetUpload(resumeKey(runId, file));
    if (id) {
      try {
        await api("delete", "/api/v1/projects/{project_id}/uploads/{upload_id}", { path: { project_id: projectId, upload_id: id } });
      } catch {
        /* already gone */
      }
    }
    clearDraft(runId);
    setRestored(false);
    update({ type: "abandoned" });
    pending.reload();
  };

  const onDrop = (e: DragEvent<HTMLDivElement>) => {
    e.preventDefault();
    update({ type: "drag", over: false });
    const f = e.dataTransfer.files?.[0];
    if (f && phase !== "uploading" && phase !== "ingesting") start(f);
  };

  const busy = phase === "uploading" || phase === "ingesting";
  const fsProblem =
    code && SAMPLE_RATE_CODES.has(code)
      ? lang !== "en" && code === "missing_sample_rate"
        ? t("upload.fsNeeded")
        : (p?.detail ?? p?.title)
      : undefined;
  const placed = p && phase === "mapping" ? placeProblem(mapping, p) : null;
  const pct = progressPercent(sent, file?.size ?? 0);
  const validation = p !== null && !p.code && (p.errors?.length ?? 0) > 0;

  // Why the step is open, in plain words: the server's sentence in English, its translation otherwise.
  let reason: string | undefined;
  let serverDetail: string | undefined;
  if (phase === "mapping" && p) {
    if (p.code) {
      const translated = t(reasonKey(p.code), { channel: p.channel ?? "" });
      reason = lang === "en" ? (p.detail ?? translated) : translated;
      serverDetail = lang === "en" ? undefined : p.detail;
    } else if (validation) {
      reason = [t("reason.fields"), ...formErrors.other.map((k) => t(k))].join(" ");
    }
  }
  const showProblemBox = phase === "mapping" && problem !== null && reason === undefined;

  const fsField = (inMapping: boolean) => (
    <NumberField
      label={t("upload.fs")}
      unit="Hz"
      value={fsText}
      onChange={(text) => update({ type: "setFs", text })}
      hint={inMapping && runFs !== null ? t("upload.fsFromRun", { fs: formatQuantity(runFs, "", locale) }) : t("upload.fsHint")}
      error={
        fsError ??
        (inMapping && formErrors.fs ? t(formErrors.fs) : undefined) ??
        (inMapping && fsNeeded && showIssues && fsValue === null ? t("upload.fsNeeded") : undefined) ??
        (inMapping ? undefined : fsProblem)
      }
    />
  );

  return (
    <section className="card uploader" aria-labelledby="upload-title" data-testid="uploader">
      <h2 id="upload-title">{t("upload.title")}</h2>
      <PendingUploads
        projectId={projectId}
        uploads={pending.data ?? []}
        activeId={activeId}
        busy={busy}
        onContinue={resume}
        onDiscarded={() => pending.reload()}
      />
      <div
        className={`dropzone ${dragging ? "dropzone-active" : ""}`}
        data-testid="dropzone"
        onDragOver={(e) => {
          e.preventDefault();
          update({ type: "drag", over: true });
        }}
        onDragLeave={() => update({ type: "drag", over: false })}
        onDrop={onDrop}
      >
        <p>{t("upload.drop")}</p>
        <button type="button" onClick={() => inputRef.current?.click()} disabled={busy}>
          {t("upload.choose")}
        </button>
        <input
          ref={inputRef}
          type="file"
          accept={ACCEPT}
          className="sr-only"
          tabIndex={-1}
          aria-label={t("upload.choose")}
          data-testid="file-input"
          onChange={(e) => {
            const f = e.target.files?.[0];
            if (f) start(f);
            e.target.value = "";
          }}
        />
        <p className="hint">{t("upload.formats")}</p>
      </div>
      {phase !== "mapping" && <div className="grid grid-3">{fsField(false)}</div>}

      {filename && phase !== "mapping" && (
        <p className="upload-file">
          <strong>{filename}</strong>
          {file && <> · {formatBytes(file.size, locale)}</>}
        </p>
      )}
      {(phase === "uploading" || phase === "ingesting") && (
        <div className="progress" data-testid="upload-progress">
          <progress max={100} value={phase === "ingesting" ? 100 : pct} aria-label={t("upload.progress")} />
          <span role="status">
            {phase === "uploading"
              ? t("upload.sending", { pct: pct.toLocaleString(locale), sent: formatBytes(sent, locale), total: formatBytes(file?.size ?? 0, locale) })
              : t("upload.validating")}
          </span>
          {phase === "uploading" && (
            <button type="button" onClick={() => abort.current?.abort()}>
              {t("common.cancel")}
            </button>
          )}
        </div>
      )}

      {phase === "mapping" && (
        <>
          {restored && (
            <p className="hint" role="status" data-testid="mapping-restored">
              {t("mapping.resumed", { file: filename })}
            </p>
          )}
          {showProblemBox && <ProblemMessage error={problem} compact />}
          <MappingStep
            file={filename}
            reason={reason}
            serverDetail={serverDetail}
            code={code}
            state={mapping}
            dispatch={dispatch}
            issues={validateMapping(mapping)}
            problem={placed?.rowKey ? p : null}
            formErrors={formErrors}
            showIssues={showIssues}
          >
            {timeKey === null && (fsNeeded || formErrors.fs !== null || fsText.trim() !== "" || (runFs !== null && fileStatesNoRate)) && (
              <div className="grid grid-3 mapping-fs">{fsField(true)}</div>
            )}
          </MappingStep>
          <div className="actions">
            <button type="button" className="button-primary" onClick={submitMapping} disabled={busy}>
              {t("mapping.submit")}
            </button>
            <button type="button" onClick={() => void abandon()} disabled={busy}>
              {t("mapping.abandon")}
            </button>
          </div>
        </>
      )}

      {phase === "failed" && (
        <div data-testid="upload-failed">
          {!file && p?.status === 404 ? (
            <p className="problem" role="alert">
              {t("upload.gone")}
            </p>
          ) : validation ? (
            <p className="problem" role="alert">
              {t("mapping.invalid.other")}
            </p>
          ) : (
            !fsProblem && <ProblemMessage error={problem} />
          )}
          {p?.code === "duplicate" && p.recording_id && (
            <p>
              <Link to={routePath({ name: "recording", projectId, recordingId: p.recording_id })}>{t("upload.openExisting")}</Link>
            </p>
          )}
          <div className="actions">
            {file && (
              <button type="button" className="button-primary" onClick={() => void process(file, options(), false)}>
                {t("upload.retry")}
              </button>
            )}
          </div>
        </div>
      )}

      {phase === "done" && recording && (
        <p className="ok" role="status" data-testid="upload-done">
          {t("upload.stored", { file: recording.original_filename, n: recording.channels.length })}{" "}
          <Link to={routePath({ name: "recording", projectId, recordingId: recording.id })}>{t("recording.open")}</Link>
        </p>
      )}
    </section>
  );
}
