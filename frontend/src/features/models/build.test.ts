import { describe, expect, it } from "vitest";
import { buildRequest, type BuildForm } from "./build";

const form: BuildForm = {
  source: "lines",
  analysisIds: ["a1"],
  modelId: "",
  name: "RW lines",
  item: "disturbance_vibration",
  description: "",
  channels: null,
  axisNames: {},
  fMin: "",
  fMax: "",
  toleranceHz: "0.5",
  quantity: "psd",
  variation: "worst-case",
  kSigma: "3",
  factor: "",
  percent: "",
  notes: "",
};

describe("the build request", () => {
  it("sends only what was set, leaving the server's defaults to the server", () => {
    expect(buildRequest(form, ["Fx", "Mx"])).toEqual({ source: "lines", analysis_ids: ["a1"] });
  });

  it("sends the channels, renamed axes, band and tolerance when given", () => {
    const body = buildRequest({ ...form, channels: ["Mx"], axisNames: { Mx: "Tx", Fx: "ignored" }, fMin: "5", fMax: "500", toleranceHz: "1", notes: "from run 3" }, ["Fx", "Mx"]);
    expect(body).toEqual({ source: "lines", analysis_ids: ["a1"], channels: ["Mx"], axis_names: { Mx: "Tx" }, f_min_hz: 5, f_max_hz: 500, tolerance_hz: 1, notes: "from run 3" });
  });

  it("says how several analyses are combined (table 6.3.5-1)", () => {
    expect(buildRequest({ ...form, analysisIds: ["a1", "a2"] }, []).variation).toEqual({ method: "worst-case" });
    expect(buildRequest({ ...form, analysisIds: ["a1", "a2"], variation: "mean+k-sigma", kSigma: "1" }, []).variation).toEqual({ method: "mean+k-sigma", k_sigma: 1 });
    expect(buildRequest({ ...form, analysisIds: ["a1", "a2"], variation: "margin", factor: "2" }, []).variation).toEqual({ method: "margin", factor: 2 });
  });

  it("makes a spectrum or a waterfall request of their own shape", () => {
    expect(buildRequest({ ...form, source: "spectrum", quantity: "narrowband_rms" }, [])).toEqual({ source: "spectrum", analysis_ids: ["a1"], quantity: "narrowband_rms" });
    expect(buildRequest({ ...form, source: "waterfall", fMin: "3" }, [])).toEqual({ source: "waterfall", analysis_ids: ["a1"] });
  });
});
