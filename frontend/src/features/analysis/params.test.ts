import { describe, expect, it } from "vitest";
import { paramFields } from "./defaults";
import { DRIVE, WHEEL_KISTLER } from "./testing/defaults";
import {
  RECORDING_KINDS,
  fieldDefaults,
  formFromParams,
  initialForm,
  jigCorrectionModes,
  radSToRpm,
  rpmToRadS,
  serverProblems,
  speedToRpm,
  switchKind,
  toParams,
  type FormContext,
  type FormKind,
} from "./params";

const ctx: FormContext = {
  defaults: WHEEL_KISTLER,
  defaultChannels: ["Fx", "Fy", "Fz", "Mx", "My", "Mz"],
  runSpeedRpm: 2000,
  linkedBackgroundIds: ["bg-before", "bg-after"],
};

describe("units at the edge", () => {
  it("convert rpm and rad/s", () => {
    expect(rpmToRadS(60)).toBeCloseTo(2 * Math.PI, 12);
    expect(radSToRpm(2 * Math.PI)).toBeCloseTo(60, 12);
    expect(speedToRpm(209.43951023931956, "rad/s")).toBeCloseTo(2000, 9);
    expect(speedToRpm(2000, "rpm")).toBe(2000);
  });
});

describe("the form pre-filled with the device's defaults", () => {
  it("shows the defaults in the interface's units", () => {
    const f = initialForm("spectrum", ctx, "rec-1");
    expect(f).toMatchObject({
      recordingId: "rec-1",
      window: "hanning",
      segmentBy: "resolution_hz",
      segment: "1",
      overlapPct: "50",
      zeroPad: "no",
      removeMean: "yes",
      detrendOrder: "",
      backgroundRunIds: ["bg-before", "bg-after"],
      snrThresholdDb: "6",
      speed: "2000",
    });
    expect(initialForm("statistics", ctx).removeMean).toBe("no"); // statistics remove nothing by default
    const drive = initialForm("spectrum", { ...ctx, defaults: DRIVE });
    expect(drive).toMatchObject({ segmentBy: "segment_s", segment: "2", zeroPad: "yes", lowpassHz: "250" });
  });

  it("sends only what differs from the defaults (the server fills the same defaults in)", () => {
    const f = initialForm("spectrum", ctx, "rec-1");
    expect(toParams(f, ctx)).toEqual({
      params: { recording_id: "rec-1", background_run_ids: ["bg-before", "bg-after"], snr_threshold_db: 6 },
      errors: {},
    });
    expect(toParams({ ...f, backgroundRunIds: [] }, ctx).params).toEqual({ recording_id: "rec-1" });
    const drive = { ...ctx, defaults: DRIVE };
    expect(toParams(initialForm("spectrogram", drive, "r"), drive).params).toEqual({ recording_id: "r" });
  });

  it("turns the interface's units into the API's: % → ratio, rad/s → rpm", () => {
    const f = {
      ...initialForm("lines", ctx, "rec-1"),
      overlapPct: "75",
      segmentBy: "segment_s" as const,
      segment: "0.5",
      window: "flattop",
      speed: "314.1592653589793",
      speedUnit: "rad/s" as const,
      tolerancePct: "2",
      channels: ["Fx", "Mz"],
    };
    const { params, errors } = toParams(f, ctx);
    expect(errors).toEqual({});
    expect(params.overlap).toBeCloseTo(0.75, 12);
    expect(params.segment_s).toBe(0.5);
    expect(params.window).toBe("flattop");
    expect(params.speed_rpm).toBeCloseTo(3000, 9);
    expect(params.tolerance_rel).toBeCloseTo(0.02, 12);
    expect(params.channels).toEqual(["Fx", "Mz"]);
    // The run's own speed, typed in rad/s, is the default: not sent.
    expect(toParams({ ...f, speed: String(rpmToRadS(2000)) }, ctx).params.speed_rpm).toBeUndefined();
  });

  it("names the field of each problem with the API's name", () => {
    const f = initialForm("spectrum", ctx, "rec-1");
    expect(toParams({ ...f, overlapPct: "100" }, ctx).errors).toEqual({ overlap: { key: "form.below", params: { max: 100 } } });
    expect(toParams({ ...f, snrThresholdDb: "" }, ctx).errors).toEqual({ snr_threshold_db: { key: "form.required" } });
    expect(toParams({ ...f, segment: "abc" }, ctx).errors).toEqual({ resolution_hz: { key: "form.notNumber" } });
    expect(toParams({ ...f, segmentBy: "segment_samples", segment: "1.5" }, ctx).errors).toEqual({
      segment_samples: { key: "form.notInteger" },
    });
    expect(toParams({ ...f, channels: [] }, ctx).errors.channels).toEqual({ key: "analysis.needChannels" });
    expect(toParams({ ...initialForm("waterfall", ctx) }, ctx).errors.run_ids).toEqual({ key: "analysis.needRuns" });
    expect(toParams({ ...initialForm("lines", ctx, "r"), fMinHz: "200", fMaxHz: "100" }, ctx).errors.f_min_hz).toEqual({
      key: "analysis.minBelowMax",
    });
  });

  it("maps the statistics options (σ, 99.7 %, moving window)", () => {
    const f = initialForm("statistics", ctx, "rec-1");
    expect(toParams(f, ctx).params).toEqual({ recording_id: "rec-1" });
    expect(toParams({ ...f, movingWindow: false }, ctx).params).toEqual({ recording_id: "rec-1", moving_window_s: null });
    const p = toParams({ ...f, timeRatePct: "99", sigmaForm: "set", spikeMethod: "hampel", spikeWindowS: "0.1", removeMean: "yes" }, ctx).params;
    expect(p).toMatchObject({ sigma_form: "set", spike_method: "hampel", spike_window_s: 0.1, remove_mean: true });
    expect(p.time_rate_fraction).toBeCloseTo(0.99, 12);
    expect(toParams({ ...f, spikeMethod: "hampel" }, ctx).errors.spike_window_s).toEqual({ key: "form.required" });
  });

  it("maps the waterfall's runs and order lines", () => {
    const f = { ...initialForm("waterfall", ctx), runIds: ["r1", "r2"], extraOrders: "0.5, 1.5", bearingOrders: false, orderHarmonics: "8" };
    expect(toParams(f, ctx).params).toEqual({ run_ids: ["r1", "r2"], extra_orders: [0.5, 1.5], bearing_orders: false, n_harmonics: 8 });
    expect(toParams({ ...f, extraOrders: "0.5, x" }, ctx).errors.extra_orders).toEqual({ key: "form.positiveList" });
  });

  it("never sends a field the kind's parameter model does not have", () => {
    const kinds: FormKind[] = [...RECORDING_KINDS, "waterfall"];
    for (const kind of kinds) {
      const f = {
        ...initialForm(kind, ctx, "rec-1"),
        runIds: ["r1"],
        overlapPct: "60",
        window: "hamming",
        nfft: "4096",
        highpassHz: "5",
        referenceHz: "33",
        phase: false,
        prominenceDb: "12",
        extraOrders: "1.5",
        timeRatePct: "99",
        channels: ["Fx"],
        jigCorrectionId: "jig-1",
        jigCorrection: "per-axis-gain" as const,
      };
      const { params, errors } = toParams(f, ctx);
      expect(errors, kind).toEqual({});
      for (const key of Object.keys(params)) expect(paramFields(WHEEL_KISTLER, kind), `${kind}.${key}`).toContain(key);
    }
    // statistics has no spectral grid, lines no phase, spectrogram no background
    const stats = toParams({ ...initialForm("statistics", ctx, "r"), overlapPct: "60" }, ctx).params;
    expect(stats.overlap).toBeUndefined();
  });

  it("gives back the form of an analysis's params (run again with changes)", () => {
    const cases: [FormKind, Record<string, unknown>][] = [
      ["spectrum", { recording_id: "r", overlap: 0.25, segment_samples: 4096, window: "flattop", background_run_ids: ["bg-after"], snr_threshold_db: 10, phase: false, lowpass_hz: 400 }],
      ["lines", { recording_id: "r", speed_rpm: 3000, prominence_db: 6, n_harmonics: 20, tolerance_rel: 0.01, subtract_floor: false, refine: "parabolic-log" }],
      ["statistics", { recording_id: "r", moving_window_s: null, sigma_form: "set", time_rate_fraction: 0.99 }],
      ["statistics", { recording_id: "r", moving_window_s: 2, moving_step_s: 0.5 }],
      ["waterfall", { run_ids: ["a", "b"], n_harmonics: 4, extra_orders: [0.5], resolution_hz: 0.5, detrend_order: 1 }],
      ["spectrogram", { recording_id: "r", nfft: 8192, zero_pad_pow2: true, channels: ["Fz"] }],
      ["lines", { recording_id: "r", background_run_ids: ["bg-after"], snr_threshold_db: 3, n_harmonics: 5 }],
      ["spectrum", { recording_id: "r", jig_correction_id: "jig-1", jig_correction: "per-axis-gain", average: "median" }],
      ["spectrum", { recording_id: "r", jig_correction_id: "jig-1", jig_correction: "matrix" }],
    ];
    for (const [kind, params] of cases) {
      const round = toParams(formFromParams(kind, params, ctx), ctx);
      expect(round.errors, kind).toEqual({});
      if (typeof params.overlap === "number") expect(round.params.overlap as number, kind).toBeCloseTo(params.overlap, 12);
      else expect(round.params.overlap, kind).toBeUndefined();
      expect({ ...round.params, overlap: undefined }, kind).toEqual({ ...params, overlap: undefined });
    }
  });

  it("keeps what the kinds share when the kind changes", () => {
    const f = { ...initialForm("spectrum", ctx, "r"), overlapPct: "75", channels: ["Fx"] };
    const stats = switchKind(f, "statistics", ctx);
    expect(stats).toMatchObject({ kind: "statistics", overlapPct: "75", channels: ["Fx"], removeMean: "no" });
    expect(switchKind(stats, "lines", ctx).removeMean).toBe("yes");
    expect(switchKind(f, "spectrogram", ctx).removeMean).toBe("yes");
  });

  it("carries the background runs between spectrum and lines, the jig correction only for the spectrum", () => {
    const f = { ...initialForm("spectrum", ctx, "r"), backgroundRunIds: ["bg-after"], snrThresholdDb: "10", jigCorrectionId: "jig-1" };
    const lines = switchKind(f, "lines", ctx);
    expect(lines).toMatchObject({ kind: "lines", backgroundRunIds: ["bg-after"], snrThresholdDb: "10" });
    const p = toParams(lines, ctx).params;
    expect(p).toMatchObject({ background_run_ids: ["bg-after"], snr_threshold_db: 10 });
    expect(p).not.toHaveProperty("jig_correction_id");
    expect(p).not.toHaveProperty("jig_correction");
    const back = switchKind({ ...lines, backgroundRunIds: [] }, "spectrum", ctx);
    expect(back).toMatchObject({ backgroundRunIds: [], jigCorrectionId: "jig-1" });
    expect(toParams(back, ctx).params).toEqual({ recording_id: "r", jig_correction_id: "jig-1", jig_correction: "matrix" });
  });
});

describe("background runs of a line table (BackgroundParams, as for a spectrum)", () => {
  it("pre-selects the run's own backgrounds with the 6 dB threshold, and maps them as for a spectrum", () => {
    const f = initialForm("lines", ctx, "rec-1");
    expect(f).toMatchObject({ backgroundRunIds: ["bg-before", "bg-after"], snrThresholdDb: "6" });
    expect(toParams(f, ctx)).toEqual({
      params: { recording_id: "rec-1", background_run_ids: ["bg-before", "bg-after"], snr_threshold_db: 6 },
      errors: {},
    });
    const chosen = { ...f, backgroundRunIds: ["bg-after"], snrThresholdDb: "3" };
    const spectrum = { ...initialForm("spectrum", ctx, "rec-1"), backgroundRunIds: ["bg-after"], snrThresholdDb: "3" };
    const pick = (p: Record<string, unknown>) => ({ a: p.background_run_ids, b: p.use_linked_backgrounds, c: p.snr_threshold_db });
    expect(pick(toParams(chosen, ctx).params)).toEqual(pick(toParams(spectrum, ctx).params));
    expect(pick(toParams(chosen, ctx).params)).toEqual({ a: ["bg-after"], b: undefined, c: 3 });
  });

  it("sends none of the background fields without a background run", () => {
    const p = toParams({ ...initialForm("lines", ctx, "rec-1"), backgroundRunIds: [] }, ctx).params;
    expect(p).toEqual({ recording_id: "rec-1" });
    for (const k of ["background_run_ids", "use_linked_backgrounds", "snr_threshold_db"]) expect(p).not.toHaveProperty(k);
  });

  it("checks the S/N threshold under the API's name", () => {
    const f = initialForm("lines", ctx, "rec-1");
    expect(toParams({ ...f, snrThresholdDb: "" }, ctx).errors).toEqual({ snr_threshold_db: { key: "form.required" } });
    expect(toParams({ ...f, snrThresholdDb: "300" }, ctx).errors).toEqual({ snr_threshold_db: { key: "form.atMost", params: { max: 200 } } });
  });

  it("gives back a line table's backgrounds when it is run again (linked ones, or none)", () => {
    expect(formFromParams("lines", { recording_id: "r", use_linked_backgrounds: true }, ctx).backgroundRunIds).toEqual(["bg-before", "bg-after"]);
    expect(formFromParams("lines", { recording_id: "r" }, ctx).backgroundRunIds).toEqual([]);
    expect(toParams(formFromParams("lines", { recording_id: "r" }, ctx), ctx).params).toEqual({ recording_id: "r" });
  });
});

describe("a stored jig correction of a spectrum", () => {
  const f = { ...initialForm("spectrum", ctx, "rec-1"), backgroundRunIds: [] };

  it("is none by default: the params stay exactly as before (neither field)", () => {
    expect(f).toMatchObject({ jigCorrectionId: "", jigCorrection: "matrix" });
    const p = toParams(f, ctx).params;
    expect(p).toEqual({ recording_id: "rec-1" });
    expect(p).not.toHaveProperty("jig_correction_id");
    expect(p).not.toHaveProperty("jig_correction");
    // the mode alone, with no correction chosen, is not sent (the server would refuse it)
    expect(toParams({ ...f, jigCorrection: "per-axis-gain" }, ctx).params).toEqual({ recording_id: "rec-1" });
  });

  it("sends the correction and its mode when one is chosen", () => {
    expect(toParams({ ...f, jigCorrectionId: "jig-1" }, ctx)).toEqual({
      params: { recording_id: "rec-1", jig_correction_id: "jig-1", jig_correction: "matrix" },
      errors: {},
    });
    expect(toParams({ ...f, jigCorrectionId: "jig-1", jigCorrection: "per-axis-gain" }, ctx).params).toEqual({
      recording_id: "rec-1",
      jig_correction_id: "jig-1",
      jig_correction: "per-axis-gain",
    });
  });

  it("needs mean averaging for the matrix form (the server's check, on the same field)", () => {
    expect(toParams({ ...f, jigCorrectionId: "jig-1", average: "median" }, ctx).errors).toEqual({ average: { key: "analysis.jigNeedsMean" } });
    expect(toParams({ ...f, jigCorrectionId: "jig-1", jigCorrection: "per-axis-gain", average: "median" }, ctx).errors).toEqual({});
    expect(toParams({ ...f, average: "median" }, ctx).errors).toEqual({});
  });

  it("is never sent for another kind", () => {
    for (const kind of ["lines", "spectrogram", "statistics", "waterfall"] as FormKind[]) {
      const p = toParams({ ...initialForm(kind, ctx, "rec-1"), runIds: ["r1"], jigCorrectionId: "jig-1" }, ctx).params;
      expect(p, kind).not.toHaveProperty("jig_correction_id");
      expect(p, kind).not.toHaveProperty("jig_correction");
    }
  });

  it("takes the 422 of these fields at their own names", () => {
    const problem = {
      type: "about:blank",
      title: "Invalid request",
      status: 422,
      errors: [
        { loc: ["body", "params", "jig_correction_id"], msg: "no jig correction of this equipment" },
        { loc: ["body", "params", "jig_correction"], msg: "Value error, jig_correction applies only with jig_correction_id" },
      ],
    };
    expect(serverProblems(problem)).toMatchObject({
      jig_correction_id: "no jig correction of this equipment",
      jig_correction: "jig_correction applies only with jig_correction_id",
    });
  });
});

describe("the server's 422", () => {
  it("is keyed by the API field", () => {
    const problem = {
      type: "about:blank",
      title: "Invalid request",
      status: 422,
      errors: [
        { loc: ["body", "params", "overlap"], msg: "Input should be less than 1" },
        { loc: ["body", "params", "run_ids", 2], msg: "run '4000 rpm' was sampled at 1000 Hz" },
        { loc: ["body", "params"], msg: "Value error, give run_ids or run_id" },
      ],
    };
    expect(serverProblems(problem)).toEqual({
      overlap: "Input should be less than 1",
      "run_ids.2": "run '4000 rpm' was sampled at 1000 Hz",
      _: "give run_ids or run_id",
    });
  });
});

describe("what the server knows comes from the server", () => {
  // A server whose parameter models say otherwise (another default, other bounds, other choices).
  const other = structuredClone(WHEEL_KISTLER);
  other.param_defaults.lines = { ...other.param_defaults.lines, prominence_db: 12, subtract_floor: false };
  other.param_bounds.lines = { ...other.param_bounds.lines, n_harmonics: { ge: 1, gt: null, le: 20, lt: null } };
  other.param_choices.spectrum = { ...other.param_choices.spectrum, jig_correction: ["per-axis-gain"] };
  const otherCtx: FormContext = { ...ctx, defaults: other };

  it("fills the form with the parameter models' defaults and leaves them out", () => {
    expect(fieldDefaults(WHEEL_KISTLER).prominenceDb).toBe(WHEEL_KISTLER.param_defaults.lines.prominence_db);
    const f = initialForm("lines", otherCtx, "rec-1");
    expect([f.prominenceDb, f.subtractFloor]).toEqual(["12", false]);
    expect(toParams(f, otherCtx).params).not.toHaveProperty("prominence_db");
    expect(toParams({ ...f, prominenceDb: "10" }, otherCtx).params.prominence_db).toBe(10);
    expect(toParams({ ...f, subtractFloor: true }, otherCtx).params.subtract_floor).toBe(true);
  });

  it("checks the server's bounds and offers its choices", () => {
    const f = { ...initialForm("lines", otherCtx, "rec-1"), nHarmonics: "50" };
    expect(toParams(f, otherCtx).errors.n_harmonics).toEqual({ key: "form.atMost", params: { max: 20 } });
    expect(toParams(f, ctx).errors.n_harmonics).toBeUndefined();
    expect(jigCorrectionModes(WHEEL_KISTLER)).toEqual(["matrix", "per-axis-gain"]);
    expect(jigCorrectionModes(other)).toEqual(["per-axis-gain"]);
  });
});
