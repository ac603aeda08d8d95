/**
 * Resumable uploads: ``POST …/runs/{run_id}/uploads`` starts one, ``PUT …/uploads/{id}/content`` sends
 * the bytes in parts (each part says where it starts with ``Upload-Offset``; XHR reports the progress of
 * each part), ``POST …/uploads/{id}/ingest`` turns the received file into a recording.
 *
 * The chunking and resume logic is written against a small transport interface so that it can be tested
 * without a network: after a dropped connection it asks the server how many bytes arrived
 * (``received_bytes``) and continues from there; a 409 from a part sent at the wrong offset carries the
 * right one.
 */
import { ApiError, NetworkError, problemFromBody } from "../../api/problem";
import { api, buildUrl, csrfHeaders, reportUnauthenticated } from "../../api/http";
import type { IngestOptions, RecordingRead, UploadRead } from "../../api/types";

export const DEFAULT_CHUNK_BYTES = 8 * 1024 * 1024;

export interface UploadTransport {
  create(filename: string, sizeBytes: number): Promise<UploadRead>;
  status(uploadId: string): Promise<UploadRead>;
  put(
    uploadId: string,
    part: Blob,
    offset: number,
    onPartProgress: (loadedBytes: number) => void,
    signal?: AbortSignal,
  ): Promise<UploadRead>;
}

export interface SendOptions {
  chunkBytes?: number;
  /** Failed attempts in a row (dropped connections, 5xx) before giving up. */
  maxRetries?: number;
  retryDelayMs?: number;
  onProgress?: (sentBytes: number, totalBytes: number) => void;
  /** An upload started earlier for the same file: continue it if the server still has it. */
  resumeId?: string | null;
  /** Called as soon as the upload exists (to remember its id for a later resume). */
  onCreated?: (upload: UploadRead) => void;
  signal?: AbortSignal;
}

/** The byte ranges [start, end) of the parts from ``start`` to the end of a file of ``size`` bytes. */
export function chunkRanges(size: number, chunkBytes: number, start = 0): [number, number][] {
  if (!(chunkBytes > 0)) throw new Error(`chunkBytes must be positive, got ${chunkBytes}`);
  const ranges: [number, number][] = [];
  for (let s = Math.max(0, start); s < size; s += chunkBytes) ranges.push([s, Math.min(size, s + chunkBytes)]);
  return ranges;
}

/** Percentage (0–100, one decimal) of a transfer; an empty file is complete at once. */
export function progressPercent(sentBytes: number, totalBytes: number): number {
  if (totalBytes <= 0) return 100;
  return Math.round((Math.min(sentBytes, totalBytes) / totalBytes) * 1000) / 10;
}

function isAbort(e: unknown): boolean {
  return e instanceof DOMException && e.name === "AbortError";
}

function isRetryable(e: unknown): boolean {
  return e instanceof NetworkError || (e instanceof ApiError && e.problem.status >= 500);
}

const sleep = (ms: number) => new Promise<void>((resolve) => setTimeout(resolve, ms));

/** Send a file through the transport, resuming where the server stopped; resolves to the upload. */
export async function sendFile(file: Blob & { name: string }, transport: UploadTransport, options: SendOptions = {}): Promise<UploadRead> {
  const chunkBytes = options.chunkBytes ?? DEFAULT_CHUNK_BYTES;
  const maxRetries = options.maxRetries ?? 3;
  const retryDelayMs = options.retryDelayMs ?? 500;
  const size = file.size;
  const report = (sent: number) => options.onProgress?.(Math.min(sent, size), size);

  let upload: UploadRead | null = null;
  if (options.resumeId) {
    try {
      const found = await transport.status(options.resumeId);
      if (found.state === "receiving" && found.size_bytes === size && found.received_bytes <= size) upload = found;
    } catch (e) {
      if (isAbort(e)) throw e;
      if (!(e instanceof ApiError && e.problem.status === 404)) throw e;
    }
  }
  if (upload === null) {
    upload = await transport.create(file.name, size);
    options.onCreated?.(upload);
  }

  let offset = upload.received_bytes;
  let failures = 0;
  report(offset);
  while (offset < size) {
    if (options.signal?.aborted) throw new DOMException("upload cancelled", "AbortError");
    const end = Math.min(size, offset + chunkBytes);
    const start = offset;
    try {
      upload = await transport.put(upload.id, file.slice(start, end), start, (loaded) => report(start + loaded), options.signal);
      offset = upload.received_bytes;
      failures = 0;
    } catch (e) {
      if (isAbort(e)) throw e;
      if (e instanceof ApiError && e.problem.status === 409 && typeof e.problem.received_bytes === "number") {
        // The server has a different amount than we thought (an earlier part did arrive): go on from there.
        failures += 1;
        if (failures > maxRetries) throw e;
        offset = e.problem.received_bytes;
        continue;
      }
      if (!isRetryable(e)) throw e;
      failures += 1;
      if (failures > maxRetries) throw e;
      await sleep(retryDelayMs * failures);
      try {
        const found = await transport.status(upload.id);
        offset = found.received_bytes;
      } catch (statusError) {
        if (isAbort(statusError) || !isRetryable(statusError)) throw statusError;
      }
    }
    report(offset);
  }
  report(size);
  return upload;
}

// --- the browser transport ---------------------------------------------------------------------------

/** PUT a part with XMLHttpRequest (fetch cannot report upload progress). */
export function xhrPut(
  url: string,
  body: Blob,
  headers: Record<string, string>,
  onProgress: (loadedBytes: number) => void,
  signal?: AbortSignal,
): Promise<UploadRead> {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open("PUT", url);
    xhr.withCredentials = true;
    for (const [k, v] of Object.entries(headers)) xhr.setRequestHeader(k, v);
    xhr.upload.onprogress = (ev) => onProgress(ev.loaded);
    xhr.onload = () => {
      const type = xhr.getResponseHeader("content-type") ?? "";
      let parsed: unknown = null;
      if (type.includes("json")) {
        try {
          parsed = JSON.parse(xhr.responseText);
        } catch {
          parsed = null;
        }
      }
      if (xhr.status >= 200 && xhr.status < 300) {
        resolve(parsed as UploadRead);
        return;
      }
      if (xhr.status === 401) reportUnauthenticated(url);
      reject(new ApiError(problemFromBody(parsed, xhr.status, xhr.statusText, xhr.getResponseHeader("x-request-id"))));
    };
    xhr.onerror = () => reject(new NetworkError());
    xhr.ontimeout = () => reject(new NetworkError("the upload timed out"));
    xhr.onabort = () => reject(new DOMException("upload cancelled", "AbortError"));
    if (signal) {
      if (signal.aborted) {
        reject(new DOMException("upload cancelled", "AbortError"));
        return;
      }
      signal.addEventListener("abort", () => xhr.abort(), { once: true });
    }
    xhr.send(body);
  });
}

/** The transport of a run's uploads in a project, over the API. */
export function apiTransport(projectId: string, runId: string): UploadTransport {
  return {
    create: (filename, sizeBytes) =>
      api("post", "/api/v1/projects/{project_id}/runs/{run_id}/uploads", {
        path: { project_id: projectId, run_id: runId },
        body: { filename, size_bytes: sizeBytes },
      }),
    status: (uploadId) =>
      api("get", "/api/v1/projects/{project_id}/uploads/{upload_id}", {
        path: { project_id: projectId, upload_id: uploadId },
      }),
    put: (uploadId, part, offset, onPartProgress, signal) =>
      xhrPut(
        buildUrl("/api/v1/projects/{project_id}/uploads/{upload_id}/content", { project_id: projectId, upload_id: uploadId }),
        part,
        { "Content-Type": "application/octet-stream", "Upload-Offset": String(offset), Accept: "application/json", ...csrfHeaders("PUT") },
        onPartProgress,
        signal,
      ),
  };
}

/** Validate the received file and store it as a recording (ApiError with the problem otherwise). */
export function ingestUpload(projectId: string, uploadId: string, options: IngestOptions): Promise<RecordingRead> {
  return api("post", "/api/v1/projects/{project_id}/uploads/{upload_id}/ingest", {
    path: { project_id: projectId, upload_id: uploadId },
    body: options,
  });
}

// --- remembering an unfinished upload (resume after a reload) -----------------------------------------

export function resumeKey(runId: string, file: { name: string; size: number; lastModified?: number }): string {
  return `dmhub.upload.${runId}.${file.name}.${file.size}.${file.lastModified ?? 0}`;
}

function storage(): Storage | null {
  try {
    return typeof localStorage === "undefined" ? null : localStorage;
  } catch {
    return null;
  }
}

export function rememberUpload(key: string, uploadId: string): void {
  storage()?.setItem(key, uploadId);
}

export function rememberedUpload(key: string): string | null {
  return storage()?.getItem(key) ?? null;
}

export function forgetUpload(key: string): void {
  storage()?.removeItem(key);
}
