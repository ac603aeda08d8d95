import { describe, expect, it } from "vitest";
import type { Problem, RawChannel } from "../../api/problem";
import type { UploadRead } from "../../api/types";
import { isMessageKey } from "../../i18n/i18n";
import { REASON_CODES } from "./mapping";
import { openingFromProblem, openingFromUpload, pendingItems, problemOfOpening } from "./pending";

const raw = (key: string, extra: Partial<RawChannel> = {}): RawChannel => ({
  key,
  name: key,
  unit: null,
  quantity: null,
  axis: null,
  sensor: null,
  n_samples: null,
  dtype: "float64",
  is_time: false,
  fs_hz: null,
  ...extra,
});

const CHANNELS = [raw("t", { unit: "s", quantity: "time", is_time: true }), raw("Fx", { unit: "furlong", quantity: "force", axis: "x" })];

const refusal = (extra: Partial<Problem>): Problem => ({
  type: "https://dmhub.dev/problems/ingest/unknown-unit",
  title: "A unit is not in the unit table",
  status: 422,
  detail: "unknown_unit.csv: channel 'Fx' has unit 'furlong', which is not in the unit table",
  code: "unknown_unit",
  file: "unknown_unit.csv",
  channel: "Fx",
  raw_channels: CHANNELS,
  unresolved: [],
  upload_id: "u1",
  upload_state: "needs_mapping",
  ...extra,
});

const upload = (id: string, state: UploadRead["state"], extra: Partial<UploadRead> = {}): UploadRead => ({
  id,
  run_id: "r",
  filename: `${id}.csv`,
  size_bytes: 100,
  received_bytes: 100,
  state,
  resumable: true,
  inspection: null,
  recording_id: null,
  created_at: "2026-12-25T06:00:00Z",
  ...extra,
});

describe("openingFromProblem: which answers open the mapping step", () => {
  it("opens for every refusal that keeps the upload, whatever its code", () => {
    for (const code of ["needs_mapping", "bad_mapping", "unit_mismatch", "unknown_unit", "duplicate_channel", "bad_channel_name", "no_channels", "missing_sample_rate", "contradictory_sample_rate", "unequal_lengths", "empty_channel"]) {
      const o = openingFromProblem(refusal({ code }), "x.csv");
      expect(o?.code, code).toBe(code);
      expect(o?.uploadId).toBe("u1");
    }
    const o = openingFromProblem(refusal({}), "x.csv")!;
    expect(o).toEqual({
      uploadId: "u1",
      filename: "unknown_unit.csv",
      code: "unknown_unit",
      detail: refusal({}).detail,
      channel: "Fx",
      rawChannels: CHANNELS,
      unresolved: [],
      preview: {},
    });
  });

  it("opens even without raw channels (the form then shows the reason and the sample rate)", () => {
    const o = openingFromProblem(refusal({ code: "missing_sample_rate", channel: null, raw_channels: undefined, file: undefined }), "raw.csv");
    expect(o).toMatchObject({ filename: "raw.csv", rawChannels: [], channel: null });
  });

  it("does not open for refusals that deleted the upload, duplicates, validation errors or other errors", () => {
    expect(openingFromProblem(refusal({ upload_id: undefined, code: "nan_values" }), "x.csv")).toBeNull();
    expect(openingFromProblem(refusal({ upload_state: "deleted" }), "x.csv")).toBeNull();
    expect(openingFromProblem({ type: "x", title: "Duplicate", status: 409, code: "duplicate", recording_id: "r1" }, "x.csv")).toBeNull();
    expect(openingFromProblem({ type: "x", title: "Invalid request", status: 422, errors: [{ loc: ["body", "fs_hz"], msg: "…" }] }, "x.csv")).toBeNull();
    expect(openingFromProblem(null, "x.csv")).toBeNull();
  });

  it("round-trips through the problem an opening stands for", () => {
    const o = openingFromProblem(refusal({ code: "duplicate_channel" }), "x.csv")!;
    expect(openingFromProblem(problemOfOpening(o), "x.csv")).toEqual(o);
  });
});

describe("openingFromUpload: continuing an upload listed as pending", () => {
  it("reads the stored inspection (code, detail, channel of the last refusal, raw channels)", () => {
    const u = upload("u2", "needs_mapping", {
      filename: "twice.csv",
      inspection: {
        raw_channels: CHANNELS,
        preview: { t: [0, 0.001], Fx: [1.5, null] },
        unresolved: ["Fx"],
        detail: "two channels are named 'Fx'",
        code: "duplicate_channel",
        last_error: { code: "duplicate_channel", title: "…", detail: "two channels are named 'Fx'", file: "twice.csv", channel: "Fx" },
      },
    });
    expect(openingFromUpload(u)).toEqual({
      uploadId: "u2",
      filename: "twice.csv",
      code: "duplicate_channel",
      detail: "two channels are named 'Fx'",
      channel: "Fx",
      rawChannels: CHANNELS,
      unresolved: ["Fx"],
      preview: { t: [0, 0.001], Fx: [1.5, null] },
    });
  });

  it("says whether the file states a sample rate of its own (null: none, so the run's may be offered)", () => {
    expect(openingFromProblem(refusal({ file_fs_hz: null }), "x.csv")?.fileFsHz).toBeNull();
    expect(openingFromProblem(refusal({ file_fs_hz: 1000 }), "x.csv")?.fileFsHz).toBe(1000);
    expect(openingFromUpload(upload("u5", "needs_mapping", { inspection: { file_fs_hz: null } }))?.fileFsHz).toBeNull();
    expect(openingFromUpload(upload("u6", "needs_mapping"))?.fileFsHz).toBeUndefined();
  });

  it("copes with an inspection that lacks parts, and refuses an upload still receiving", () => {
    expect(openingFromUpload(upload("u3", "needs_mapping"))).toMatchObject({ code: "needs_mapping", rawChannels: [], channel: null, detail: undefined });
    expect(openingFromUpload(upload("u4", "receiving"))).toBeNull();
  });
});

describe("pendingItems", () => {
  it("lists waiting uploads to continue and incomplete ones to send again, in the server's order, without the open one", () => {
    const list = [
      upload("a", "needs_mapping", { inspection: { raw_channels: CHANNELS, code: "unknown_unit", detail: "d" } }),
      upload("b", "receiving", { received_bytes: 40 }),
      upload("c", "needs_mapping"),
      upload("d", "ingested"),
    ];
    const items = pendingItems(list, "c");
    expect(items.map((i) => [i.id, i.kind, i.code, i.receivedBytes, i.sizeBytes])).toEqual([
      ["a", "mapping", "unknown_unit", 100, 100],
      ["b", "incomplete", null, 40, 100],
    ]);
    expect(items[0].opening?.rawChannels).toEqual(CHANNELS);
    expect(items[1].opening).toBeNull();
    expect(pendingItems([])).toEqual([]);
  });

  it("has a short label for every code in both languages", () => {
    for (const c of REASON_CODES) expect(isMessageKey(`reasonShort.${c}`), c).toBe(true);
  });
});
