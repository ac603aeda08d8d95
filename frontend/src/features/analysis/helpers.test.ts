import { describe, expect, it } from "vitest";
import type { RecordingRead, RunRead } from "../../api/types";
import { defaultChannels, jigCorrectionLabel, snrRatio } from "./AnalysePage";
import { flattenParams, paramUnit } from "./AnalysisPage";
import { linesParamsFrom } from "./LinesTable";
import { paramFields } from "./defaults";
import { WHEEL_KISTLER } from "./testing/defaults";
import { preselectRuns, stackableRuns, type RunWithRecording } from "./WaterfallFormPage";

const run = (id: string, speed: number | null, mode: string | null, role: "operating" | "background" = "operating"): RunRead =>
  ({
    id,
    name: id,
    role,
    campaign_id: "c",
    notes: "",
    created_at: "",
    condition: { speed_rpm: speed, mode, environment_phase: "initial" },
  }) as unknown as RunRead;

const rec = (fs: number, channels: [string, string][] = [["Fx", "force"]]): RecordingRead =>
  ({ id: `rec-${fs}`, fs_hz: fs, n_samples: 1000, channels: channels.map(([name, quantity]) => ({ name, quantity, unit: "N" })) }) as unknown as RecordingRead;

describe("the waterfall's runs", () => {
  const runs: RunWithRecording[] = [
    { run: run("bg", null, "operating", "background"), recording: rec(3000) },
    { run: run("500", 500, "constant_speed"), recording: rec(3000) },
    { run: run("1000", 1000, "constant_speed"), recording: rec(3000) },
    { run: run("e2e", 2222, "constant_speed"), recording: rec(1000) },
    { run: run("slew", 1500, "slew"), recording: rec(3000) },
    { run: run("empty", 2000, "constant_speed"), recording: null },
  ];

  it("stack operating runs with a speed and a recording", () => {
    expect(stackableRuns(runs).map((r) => r.run.id)).toEqual(["500", "1000", "e2e", "slew"]);
  });

  it("start with the constant-speed runs of the sampling rate most share", () => {
    expect(preselectRuns(runs)).toEqual(["500", "1000"]);
    expect(preselectRuns([])).toEqual([]);
  });
});

describe("the form's helpers", () => {
  it("choose the channels the server analyses by default (not speed, tach or angle)", () => {
    expect(defaultChannels(rec(3000, [["Fx", "force"], ["tach", "tach_pulse"], ["Mz", "torque"]]))).toEqual(["Fx", "Mz"]);
    expect(defaultChannels(rec(3000, [["tach", "tach_pulse"]]))).toEqual(["tach"]);
  });

  it("state the power ratio of an S/N threshold", () => {
    expect(snrRatio("6")).toBe("3.98");
    expect(snrRatio("10")).toBe("10.0");
    expect(snrRatio("")).toBe("—");
  });

  it("name a stored jig correction with Q's frequency range", () => {
    expect(jigCorrectionLabel({ name: "hammer 2024-05", f_min_hz: 10, f_max_hz: 2000 }, "en")).toBe("hammer 2024-05 (10 … 2,000\u00a0Hz)");
  });

  it("take the line extraction's params from a spectrum's (its backgrounds too: each line's S/N)", () => {
    expect(
      linesParamsFrom(
        { recording_id: "r", channels: ["Fx"], overlap: 0.25, background_run_ids: ["b"], snr_threshold_db: 6, phase: false, reference_hz: 5, window: null },
        paramFields(WHEEL_KISTLER, "lines"),
      ),
    ).toEqual({ recording_id: "r", channels: ["Fx"], overlap: 0.25, background_run_ids: ["b"], snr_threshold_db: 6 });
  });
});

describe("the parameters table", () => {
  it("flattens the resolved parameters and reads units from the names", () => {
    expect(flattenParams({ fs_hz: 3000, spectral: { window: "hanning", df_hz: 1 }, channels: ["Fx"] })).toEqual([
      ["fs_hz", 3000],
      ["spectral.window", "hanning"],
      ["spectral.df_hz", 1],
      ["channels", ["Fx"]],
    ]);
    expect(paramUnit("spectral.segment_s")).toBe("s");
    expect(paramUnit("speed_rad_s")).toBe("rad/s");
    expect(paramUnit("snr_threshold_db")).toBe("dB");
    expect(paramUnit("speed_bin_width_rpm")).toBe("rpm");
    expect(paramUnit("spectral.segment_samples")).toBe("samples");
    expect(paramUnit("spectral.overlap")).toBe("");
  });
});
