// @vitest-environment jsdom
import { describe, expect, it, vi } from "vitest";
import { ApiError, NetworkError } from "../../api/problem";
import type { UploadRead } from "../../api/types";
import { chunkRanges, forgetUpload, progressPercent, rememberUpload, rememberedUpload, resumeKey, sendFile, type UploadTransport } from "./api";

function upload(received: number, size: number | null, state: UploadRead["state"] = "receiving", id = "u1"): UploadRead {
  return { id, run_id: "r", filename: "f.csv", size_bytes: size, received_bytes: received, state, resumable: true, inspection: null, recording_id: null, created_at: "" };
}

/** A server holding one upload, with hooks to fail some PUTs. */
function fakeServer(opts: { received?: number; failPut?: (n: number, offset: number) => Error | null } = {}) {
  let received = opts.received ?? 0;
  let size = 0;
  let puts = 0;
  const parts: { offset: number; bytes: number }[] = [];
  const transport: UploadTransport = {
    create: vi.fn(async (_name: string, s: number) => {
      size = s;
      received = 0;
      return upload(0, s, "receiving", "new");
    }),
    status: vi.fn(async (id: string) => {
      if (id === "gone") throw new ApiError({ type: "x", title: "Not found", status: 404 });
      if (size === 0) size = 10;
      return upload(received, size, "receiving", id);
    }),
    put: vi.fn(async (id: string, part: Blob, offset: number, onPart: (n: number) => void) => {
      puts += 1;
      const fail = opts.failPut?.(puts, offset);
      if (fail) throw fail;
      if (offset !== received) {
        throw new ApiError({ type: "x", title: "Conflict", status: 409, received_bytes: received });
      }
      onPart(part.size / 2);
      onPart(part.size);
      parts.push({ offset, bytes: part.size });
      received = offset + part.size;
      return upload(received, size, "receiving", id);
    }),
  };
  return { transport, parts, get received() { return received; } };
}

const file = (n: number) => Object.assign(new Blob([new Uint8Array(n)]), { name: "f.csv" });

describe("chunkRanges", () => {
  it("covers the file in parts of at most chunkBytes", () => {
    expect(chunkRanges(10, 4)).toEqual([
      [0, 4],
      [4, 8],
      [8, 10],
    ]);
    expect(chunkRanges(10, 4, 6)).toEqual([
      [6, 10],
    ]);
    expect(chunkRanges(0, 4)).toEqual([]);
    expect(() => chunkRanges(10, 0)).toThrow();
  });
});

describe("progressPercent", () => {
  it("is a percentage with one decimal, capped at 100", () => {
    expect(progressPercent(1, 3)).toBe(33.3);
    expect(progressPercent(5, 3)).toBe(100);
    expect(progressPercent(0, 0)).toBe(100);
  });
});

describe("sendFile", () => {
  it("sends the file in parts, each from the offset the server has", async () => {
    const s = fakeServer();
    const progress: number[] = [];
    const done = await sendFile(file(10), s.transport, { chunkBytes: 4, onProgress: (sent) => progress.push(sent) });
    expect(s.parts).toEqual([
      { offset: 0, bytes: 4 },
      { offset: 4, bytes: 4 },
      { offset: 8, bytes: 2 },
    ]);
    expect(done.received_bytes).toBe(10);
    expect(s.transport.create).toHaveBeenCalledWith("f.csv", 10);
    // Progress never goes back and ends at the size.
    expect(progress.every((v, i) => i === 0 || v >= progress[i - 1])).toBe(true);
    expect(progress[progress.length - 1]).toBe(10);
    expect(progress).toContain(6); // inside the second part (4 + 4/2)
  });

  it("resumes an earlier upload from the server's received_bytes", async () => {
    const s = fakeServer({ received: 6 });
    const done = await sendFile(file(10), s.transport, { chunkBytes: 4, resumeId: "u1" });
    expect(s.transport.create).not.toHaveBeenCalled();
    expect(s.parts).toEqual([{ offset: 6, bytes: 4 }]);
    expect(done.id).toBe("u1");
  });

  it("starts afresh when the earlier upload is gone", async () => {
    const s = fakeServer();
    const created = vi.fn();
    await sendFile(file(5), s.transport, { chunkBytes: 4, resumeId: "gone", onCreated: created });
    expect(s.transport.create).toHaveBeenCalledTimes(1);
    expect(created).toHaveBeenCalledWith(expect.objectContaining({ id: "new" }));
    expect(s.parts.map((p) => p.offset)).toEqual([0, 4]);
  });

  it("after a dropped connection asks where to continue and goes on from there", async () => {
    // The second part is lost on the way: the server did not get it.
    const s = fakeServer({ failPut: (n) => (n === 2 ? new NetworkError() : null) });
    const done = await sendFile(file(10), s.transport, { chunkBytes: 4, retryDelayMs: 0 });
    expect(s.transport.status).toHaveBeenCalledTimes(1);
    expect(s.parts.map((p) => p.offset)).toEqual([0, 4, 8]);
    expect(done.received_bytes).toBe(10);
  });

  it("follows the offset of a 409 (a part arrived although its answer was lost)", async () => {
    const s = fakeServer();
    const transport: UploadTransport = {
      ...s.transport,
      put: vi.fn(async (id, part, offset, onPart, signal) => {
        const r = await s.transport.put(id, part, offset, onPart, signal);
        if (offset === 0) throw new NetworkError(); // the answer of the first part is lost
        return r;
      }),
      status: vi.fn(async () => {
        throw new NetworkError(); // and so is the status request
      }),
    };
    const done = await sendFile(file(10), transport, { chunkBytes: 4, retryDelayMs: 0 });
    // offset 0 again → 409 received_bytes=4 → continue at 4.
    expect(s.parts.map((p) => p.offset)).toEqual([0, 4, 8]);
    expect(done.received_bytes).toBe(10);
  });

  it("gives up after maxRetries failures in a row", async () => {
    const s = fakeServer({ failPut: () => new NetworkError() });
    await expect(sendFile(file(10), s.transport, { chunkBytes: 4, maxRetries: 2, retryDelayMs: 0 })).rejects.toBeInstanceOf(NetworkError);
    expect(s.transport.put).toHaveBeenCalledTimes(3);
  });

  it("does not retry a refusal", async () => {
    const tooLarge = new ApiError({ type: "x", title: "Payload too large", status: 413 });
    const s = fakeServer({ failPut: () => tooLarge });
    await expect(sendFile(file(10), s.transport, { chunkBytes: 4, retryDelayMs: 0 })).rejects.toBe(tooLarge);
    expect(s.transport.put).toHaveBeenCalledTimes(1);
  });

  it("stops when cancelled", async () => {
    const s = fakeServer();
    const ctl = new AbortController();
    ctl.abort();
    await expect(sendFile(file(10), s.transport, { chunkBytes: 4, signal: ctl.signal })).rejects.toMatchObject({ name: "AbortError" });
    expect(s.transport.put).not.toHaveBeenCalled();
  });

  it("needs no part for an empty file", async () => {
    const s = fakeServer();
    await sendFile(file(0), s.transport, { chunkBytes: 4 });
    expect(s.transport.put).not.toHaveBeenCalled();
  });
});

describe("remembered uploads", () => {
  it("are keyed by run and file, and forgotten", () => {
    const key = resumeKey("run1", { name: "a.csv", size: 10, lastModified: 5 });
    expect(key).toBe("dmhub.upload.run1.a.csv.10.5");
    rememberUpload(key, "u9");
    expect(rememberedUpload(key)).toBe("u9");
    forgetUpload(key);
    expect(rememberedUpload(key)).toBeNull();
  });
});
