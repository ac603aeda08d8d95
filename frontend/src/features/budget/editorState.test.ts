import { describe, expect, it } from "vitest";
import {
  NEW_INSTALLATION,
  checkInstallation,
  checkPoint,
  checkScenario,
  installationBody,
  installationReducer,
  newEntry,
  pointBody,
  pointReducer,
  scenarioBody,
  scenarioReducer,
  type PointForm,
  type ScenarioForm,
} from "./editorState";

describe("installation form", () => {
  it("names each bad field like the server's 422 (position_m.i, euler_deg.*)", () => {
    const f = { ...NEW_INSTALLATION, label: "RW 1", position: ["0", "x", "2000"] as [string, string, string], yaw: "400" };
    expect(checkInstallation(f)).toEqual({
      label: "ident",
      model_id: "required",
      "position_m.1": "number",
      "position_m.2": "range",
      "euler_deg.yaw_deg": "range",
    });
  });

  it("a different model drops the chosen version; the body has numbers and null for the approved one", () => {
    let f = installationReducer({ ...NEW_INSTALLATION, model_id: "m1", model_version_id: "v1" }, { type: "set", field: "model_id", value: "m2" });
    expect(f.model_version_id).toBe("");
    f = installationReducer(f, { type: "position", index: 2, value: "0.6" });
    f = installationReducer(f, { type: "set", field: "label", value: "CC1" });
    expect(checkInstallation(f)).toEqual({});
    expect(installationBody(f)).toMatchObject({
      label: "CC1",
      model_id: "m2",
      model_version_id: null,
      position_m: [0, 0, 0.6],
      euler_deg: { roll_deg: 0, pitch_deg: 0, yaw_deg: 0, order: "ZYX" },
    });
  });
});

describe("scenario form", () => {
  const base: ScenarioForm = { name: "sweep", description: "", entries: [newEntry("a"), newEntry("b")] };

  it("checks a range's ends and step and the duty, keyed entries.i.*", () => {
    let f = scenarioReducer(base, { type: "entry", index: 0, patch: { mode: "range", low: "4000", high: "1000", step: "0" } });
    f = scenarioReducer(f, { type: "entry", index: 1, patch: { mode: "constant", speed: "", duty: "1.5" } });
    expect(checkScenario(f)).toEqual({
      "entries.0.speed_range_rpm": "lowHigh",
      "entries.0.speed_step_rpm": "positive",
      "entries.1.speed_rpm": "required",
      "entries.1.duty": "duty",
    });
  });

  it("builds the body the API takes; an installation is added once", () => {
    let f = scenarioReducer(base, { type: "entry", index: 0, patch: { mode: "range", low: "1000", high: "4000", step: "250" } });
    f = scenarioReducer(f, { type: "entry", index: 1, patch: { on: false } });
    f = scenarioReducer(f, { type: "addEntry", installation_id: "a" });
    expect(f.entries).toHaveLength(2);
    expect(checkScenario(f)).toEqual({});
    expect(scenarioBody(f)).toEqual({
      name: "sweep",
      description: "",
      entries: [
        { installation_id: "a", on: true, duty: 1, speed_range_rpm: [1000, 4000], speed_step_rpm: 250 },
        { installation_id: "b", on: false, duty: 1 },
      ],
    });
    expect(checkScenario(scenarioReducer(f, { type: "name", value: " " })).name).toBe("required");
  });
});

describe("evaluation point form", () => {
  const empty: PointForm = { name: "camera", description: "", outputs: [] };

  it("adds outputs and requirements; a metric change clears the fields it does not take", () => {
    let f = pointReducer(empty, { type: "addOutput" });
    f = pointReducer(f, { type: "output", index: 0, patch: { name: "los_x" } });
    f = pointReducer(f, { type: "addRequirement", output: 0 });
    f = pointReducer(f, { type: "requirement", output: 0, index: 0, patch: { metric: "windowed_stability", window: "10", averaging: "1", limit: "1e-6" } });
    expect(checkPoint(f)).toEqual({});
    expect(pointBody(f).outputs[0]).toEqual({
      name: "los_x",
      quantity: "los_angle",
      unit: "rad",
      requirements: [{ metric: "windowed_stability", window_s: 10, averaging_window_s: 1, limit: 1e-6 }],
    });
    f = pointReducer(f, { type: "requirement", output: 0, index: 0, patch: { metric: "rms" } });
    expect(f.outputs[0].requirements[0]).toMatchObject({ metric: "rms", window: "", averaging: "" });
    expect(pointBody(f).outputs[0].requirements[0]).toEqual({ metric: "rms", window_s: null, averaging_window_s: null, limit: 1e-6 });
  });

  it("names bad fields outputs.i.requirements.j.* and duplicate output names", () => {
    let f = pointReducer(empty, { type: "addOutput" });
    f = pointReducer(f, { type: "addOutput" });
    f = pointReducer(f, { type: "output", index: 0, patch: { name: "los_x" } });
    f = pointReducer(f, { type: "output", index: 1, patch: { name: "los_x", quantity: "acceleration" } });
    f = pointReducer(f, { type: "addRequirement", output: 1 });
    f = pointReducer(f, { type: "requirement", output: 1, index: 0, patch: { window: "", limit: "-1" } });
    expect(checkPoint(f)).toEqual({
      "outputs.1.name": "unique",
      "outputs.1.requirements.0.window_s": "required",
      "outputs.1.requirements.0.limit": "positive",
    });
    expect(pointBody(f).outputs[1].unit).toBe("m/s^2");
    expect(checkPoint({ ...empty, name: "a.b" })).toEqual({ name: "ident", outputs: "required" });
  });
});
