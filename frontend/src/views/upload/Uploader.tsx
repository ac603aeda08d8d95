import { useReducer, useRef, useState, type DragEvent } from "react";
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
} from "../../api/upload";
import { api } from "../../api/http";
import { formatBytes, parseNumber } from "../../format/units";
import { useI18n } from "../../i18n/i18n";
import { Link, routePath } from "../../router";
import { NumberField, ProblemMessage } from "../common";
import { MappingStep } from "./MappingStep";
import { hasIssues, initialMapping, mappingBody, mappingReducer, placeProblem, validateMapping, type MappingState } from "./mapping";

type Phase = "idle" | "uploading" | "ingesting" | "mapping" | "done" | "failed";

const ACCEPT = ".csv,.tsv,.txt,.h5,.hdf5,.uff,.unv,.mat,.tdms,.npz";
const FS_CODES = new Set(["missing_sample_rate", "contradictory_sample_rate"]);

/**
 * Upload a file to a run: drag and drop or a file button, a progress bar (the resumable flow, in parts),
 * then the ingest; when the file does not describe its channels, the mapping step; problems are shown
 * where they apply (the sample rate field, the channel's row).
 */
export function Uploader({
  projectId,
  runId,
  onRecording,
  chunkBytes,
}: {
  projectId: string;
  runId: string;
  onRecording: (r: RecordingRead) => void;
  chunkBytes?: number;
}) {
  const { t, locale } = useI18n();
  const [file, setFile] = useState<File | null>(null);
  const [phase, setPhase] = useState<Phase>("idle");
  const [sent, setSent] = useState(0);
  const [problem, setProblem] = useState<unknown>(null);
  const [fsText, setFsText] = useState("");
  const [dragging, setDragging] = useState(false);
  const [recording, setRecording] = useState<RecordingRead | null>(null);
  const [mapping, dispatch] = useReducer(mappingReducer, { rows: [], timeKeys: [] } as MappingState);
  const [mappingDetail, setMappingDetail] = useState<string | undefined>();
  const [showIssues, setShowIssues] = useState(false);
  const uploadId = useRef<string | null>(null);
  const abort = useRef<AbortController | null>(null);
  const inputRef = useRef<HTMLInputElement>(null);
  const transport = apiTransport(projectId, runId);

  const fsValue = parseNumber(fsText);
  const fsError = fsValue === undefined || (typeof fsValue === "number" && !(fsValue > 0)) ? t("form.positive") : undefined;

  /** Make sure the server holds the whole file (upload or resume), then ingest it with ``options``. */
  const process = async (f: File, options: IngestOptions, inMapping: boolean) => {
    const key = resumeKey(runId, f);
    setProblem(null);
    abort.current = new AbortController();
    try {
      let id = uploadId.current;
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
        setPhase("uploading");
        setSent(0);
        const up = await sendFile(f, transport, {
          chunkBytes,
          resumeId: uploadId.current ?? rememberedUpload(key),
          onCreated: (u) => rememberUpload(key, u.id),
          onProgress: (s) => setSent(s),
          signal: abort.current.signal,
        });
        id = up.id;
      }
      uploadId.current = id;
      setPhase("ingesting");
      const rec = await ingestUpload(projectId, id, options);
      forgetUpload(key);
      uploadId.current = null;
      setRecording(rec);
      setPhase("done");
      onRecording(rec);
    } catch (e) {
      if (e instanceof DOMException && e.name === "AbortError") {
        setPhase("idle");
        return;
      }
      const p: Problem | null = e instanceof ApiError ? e.problem : null;
      if (p?.code === "needs_mapping" && p.raw_channels) {
        // The upload waits on the server for its mapping.
        const fresh = initialMapping(p.raw_channels, p.unresolved ?? []);
        if (!inMapping || mapping.rows.map((r) => r.key).join("\n") !== fresh.rows.map((r) => r.key).join("\n")) {
          dispatch({ type: "reset", state: fresh });
          setShowIssues(false);
        } else {
          const open = new Set(p.unresolved ?? []);
          dispatch({ type: "reset", state: { ...mapping, rows: mapping.rows.map((r) => ({ ...r, unresolved: open.has(r.key) })) } });
        }
        setMappingDetail(p.detail);
        if (inMapping) setProblem(e);
        setPhase("mapping");
        return;
      }
      // Any other refusal deletes the upload on the server: a new attempt sends the file again.
      if (p && p.status !== 401) {
        uploadId.current = null;
        forgetUpload(key);
      }
      setProblem(e);
      setPhase(inMapping ? "mapping" : "failed");
    }
  };

  const options = (): IngestOptions => ({ fs_hz: typeof fsValue === "number" ? fsValue : null });

  const start = (f: File) => {
    setFile(f);
    setRecording(null);
    uploadId.current = null;
    dispatch({ type: "reset", state: { rows: [], timeKeys: [] } });
    void process(f, options(), false);
  };

  const submitMapping = () => {
    if (!file) return;
    const issues = validateMapping(mapping);
    setShowIssues(true);
    if (hasIssues(issues)) return;
    void process(file, { ...options(), mapping: mappingBody(mapping) }, true);
  };

  const abandon = async () => {
    abort.current?.abort();
    const id = uploadId.current;
    uploadId.current = null;
    if (file) forgetUpload(resumeKey(runId, file));
    if (id) {
      try {
        await api("delete", "/api/v1/projects/{project_id}/uploads/{upload_id}", { path: { project_id: projectId, upload_id: id } });
      } catch {
        /* already gone */
      }
    }
    setPhase("idle");
    setProblem(null);
    setFile(null);
  };

  const onDrop = (e: DragEvent<HTMLDivElement>) => {
    e.preventDefault();
    setDragging(false);
    const f = e.dataTransfer.files?.[0];
    if (f && phase !== "uploading" && phase !== "ingesting") start(f);
  };

  const busy = phase === "uploading" || phase === "ingesting";
  const p = problem instanceof ApiError ? problem.problem : null;
  const fsProblem = p?.code && FS_CODES.has(p.code) ? (p.detail ?? p.title) : undefined;
  const placed = p && phase === "mapping" ? placeProblem(mapping, p) : null;
  const pct = progressPercent(sent, file?.size ?? 0);

  return (
    <section className="card uploader" aria-labelledby="upload-title" data-testid="uploader">
      <h2 id="upload-title">{t("upload.title")}</h2>
      <div
        className={`dropzone ${dragging ? "dropzone-active" : ""}`}
        data-testid="dropzone"
        onDragOver={(e) => {
          e.preventDefault();
          setDragging(true);
        }}
        onDragLeave={() => setDragging(false)}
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
      <div className="grid grid-3">
        <NumberField
          label={t("upload.fs")}
          unit="Hz"
          value={fsText}
          onChange={setFsText}
          hint={t("upload.fsHint")}
          error={fsError ?? fsProblem}
        />
      </div>

      {file && (
        <p className="upload-file">
          <strong>{file.name}</strong> · {formatBytes(file.size, locale)}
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

      {phase === "mapping" && file && (
        <>
          {p && !placed?.rowKey && <ProblemMessage error={problem} compact />}
          <MappingStep
            file={file.name}
            detail={mappingDetail}
            state={mapping}
            dispatch={dispatch}
            issues={validateMapping(mapping)}
            problem={placed?.rowKey ? p : null}
            showIssues={showIssues}
          />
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
          {!fsProblem && <ProblemMessage error={problem} />}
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
