import { describe, expect, it } from "vitest";
import { campbellBody, campbellQuery, crossingsCsv, initialCampbellForm } from "./campbell";

const DEMO_WHEEL = { speed_min_rpm: -6000, speed_max_rpm: 6000, rotor_izz_kgm2: 0.032, rotor_irr_kgm2: 0.018 };

describe("the Campbell form", () => {
  it("starts from the wheel's inertias and speed range", () => {
    const form = initialCampbellForm(DEMO_WHEEL, new URLSearchParams());
    expect(form.structure.i_zz_kg_m2).toBe("0.032");
    expect(form.structure.i_rr_kg_m2).toBe("0.018");
    expect(form.structure.rotor_mass_kg).toBe("");
    expect(form.speedMaxRpm).toBe("6000");
    expect(form.harmonics).toBe("1, 2, 3, 4");
    expect(campbellBody(form).problems).toEqual({
      "structure.rotor_mass_kg": "required",
      "structure.radial_stiffness_n_m": "required",
      "structure.rocking_stiffness_n_m_rad": "required",
    });
  });

  it("builds the request, leaving the server's defaults out", () => {
    const form = initialCampbellForm(DEMO_WHEEL, new URLSearchParams());
    Object.assign(form.structure, { rotor_mass_kg: "3.2", radial_stiffness_n_m: "2e7", rocking_stiffness_n_m_rad: "9000" });
    form.harmonics = "0.5, 1; 2 3.3";
    const { body, problems } = campbellBody(form);
    expect(problems).toEqual({});
    expect(body).toEqual({
      structure: { rotor_mass_kg: 3.2, radial_stiffness_n_m: 2e7, i_rr_kg_m2: 0.018, i_zz_kg_m2: 0.032, rocking_stiffness_n_m_rad: 9000 },
      speed_max_rpm: 6000,
      harmonics: [0.5, 1, 2, 3.3],
      figure: true,
    });
    form.speedUnit = "Hz";
    form.nSpeeds = "1.5";
    form.harmonics = "1, x";
    expect(campbellBody(form).problems).toEqual({ n_speeds: "notInteger", harmonics: "notList" });
  });

  it("keeps its values in the query and reads them back", () => {
    const form = initialCampbellForm(DEMO_WHEEL, new URLSearchParams());
    form.structure.rotor_mass_kg = "3.2";
    form.speedUnit = "rad/s";
    const q = campbellQuery(form);
    expect(q.rotor_mass_kg).toBe("3.2");
    expect(q.radial_stiffness_n_m).toBeNull();
    expect(q.speed_unit).toBe("rad/s");
    const params = new URLSearchParams(Object.entries(q).filter((e): e is [string, string] => e[1] !== null));
    const back = initialCampbellForm(null, params);
    expect(back.structure.rotor_mass_kg).toBe("3.2");
    expect(back.structure.i_zz_kg_m2).toBe("0.032");
    expect(back.speedUnit).toBe("rad/s");
    expect(back.speedMaxRpm).toBe("6000");
  });
});

describe("crossings as CSV", () => {
  it("has units in the header and one row per crossing", () => {
    const csv = crossingsCsv([
      { h: 1, branch: "backward", speed_rpm: 5000, speed_rad_s: 523.6, speed_numerical_rpm: 5000.0001, freq_hz: 83.33, in_range: true },
      { h: 2, branch: "forward", speed_rpm: 9000, speed_rad_s: 942.5, speed_numerical_rpm: null, freq_hz: 300, in_range: false },
    ]);
    expect(csv.split("\n")).toEqual([
      "h,branch,speed_closed_form [rpm],speed_closed_form [rad/s],speed_numerical [rpm],frequency [Hz],in_range",
      "1,backward,5000,523.6,5000.0001,83.33,true",
      "2,forward,9000,942.5,,300,false",
      "",
    ]);
  });
});
