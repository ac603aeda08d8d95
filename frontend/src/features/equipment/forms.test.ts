import { describe, expect, it } from "vitest";
import { campaignBody, emptyCampaignForm, emptyEquipmentForm, emptyRunForm, equipmentBody, formFieldOfServerField, runBody, runFormField } from "./forms";

describe("equipmentBody", () => {
  it("builds a wheel with mass properties, speeds in rpm and a bearing", () => {
    const { body, issues } = equipmentBody({
      ...emptyEquipmentForm(),
      name: "RW-1",
      type_designation: "TYPE-M",
      mass_kg: "5",
      cg_x: "0",
      cg_y: "0",
      cg_z: "0.06",
      ixx: "0.045",
      iyy: "0.045",
      izz: "0.07",
      ixy: "0",
      ixz: "0",
      iyz: "0",
      p_speed_min_rpm: "-6000",
      p_speed_max_rpm: "6000",
      p_ball_diameter_m: "0.007144",
      p_pitch_diameter_m: "0.035",
      p_contact_angle_deg: "15",
      p_ball_count: "11",
    });
    expect(issues).toEqual({});
    expect(body).toMatchObject({
      kind: "reaction_wheel",
      name: "RW-1",
      mass_properties: { mass_kg: 5, cg_m: [0, 0, 0.06], inertia_kgm2: [[0.045, 0, 0], [0, 0.045, 0], [0, 0, 0.07]] },
      properties: {
        kind: "wheel",
        speed_min_rpm: -6000,
        speed_max_rpm: 6000,
        rotor_izz_kgm2: null,
        bearing: { ball_diameter_m: 0.007144, pitch_diameter_m: 0.035, contact_angle_deg: 15, ball_count: 11, rotating_ring: "inner" },
      },
    });
  });

  it("leaves out what was not filled in", () => {
    const { body } = equipmentBody({ ...emptyEquipmentForm(), kind: "cryocooler", name: "CC" });
    expect(body).toEqual({ kind: "cryocooler", name: "CC", type_designation: "", serial: "", build: "EM" });
  });

  it("names the fields that are missing or not numbers", () => {
    const { body, issues } = equipmentBody({ ...emptyEquipmentForm(), mass_kg: "heavy", p_speed_min_rpm: "100", p_ball_count: "11.5" });
    expect(body).toBeNull();
    expect(issues).toMatchObject({
      name: "form.required",
      mass_kg: "form.notNumber",
      cg_x: "form.required",
      p_speed_max_rpm: "form.required",
      p_ball_count: "form.notInteger",
      p_ball_diameter_m: "form.required",
    });
  });

  it("maps the server's field names onto the form's", () => {
    expect(formFieldOfServerField("properties.speed_max_rpm")).toBe("p_speed_max_rpm");
    expect(formFieldOfServerField("properties.bearing.ball_diameter_m")).toBe("p_ball_diameter_m");
    expect(formFieldOfServerField("mass_properties.mass_kg")).toBe("mass_kg");
    expect(formFieldOfServerField("name")).toBe("name");
  });
});

describe("campaignBody and runBody", () => {
  it("build a campaign", () => {
    const { body } = campaignBody({ ...emptyCampaignForm("2026-12-01"), name: "EM test", lowpass_hz: "1000" });
    expect(body).toMatchObject({ name: "EM test", date: "2026-12-01", method: "dynamometer_6axis", setup: { lowpass_hz: 1000 } });
  });

  it("build an operating run with its speed in rpm and background links", () => {
    const { body, issues } = runBody({ ...emptyRunForm(), name: "2222 rpm", speed_rpm: "2222", direction: "cw", fs_hz: "3000", background_before_id: "bg1" });
    expect(issues).toEqual({});
    expect(body).toMatchObject({
      name: "2222 rpm",
      role: "operating",
      condition: { speed_rpm: 2222, direction: "cw", mode: "constant_speed" },
      acquisition: { fs_hz: 3000, duration_s: null },
      background_before_id: "bg1",
      background_after_id: null,
    });
  });

  it("drop background links of a background run and check numbers", () => {
    expect(runBody({ ...emptyRunForm(), name: "bg", role: "background", background_before_id: "x" }).body?.background_before_id).toBeNull();
    expect(runBody({ ...emptyRunForm(), name: "r", fs_hz: "-3" }).issues).toEqual({ fs_hz: "form.positive" });
    expect(runBody(emptyRunForm()).issues).toEqual({ name: "form.required" });
    expect(runFormField("condition.speed_rpm")).toBe("speed_rpm");
  });
});
