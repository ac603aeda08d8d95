/**
 * The create forms of equipment, campaigns and runs: their text fields, and the request bodies built
 * from them. Numbers are typed as text and read with ``parseNumber``; a field that is not a number gets
 * the message key ``form.notNumber``. Units are those of the API (rpm, deg, ms, kg, m, Hz, s).
 */
import type { CampaignCreate, EquipmentCreate, EquipmentKind, Method, RunCreate, RunMode } from "../../api/types";
import { parseNumber } from "../../format/units";

export const EQUIPMENT_KINDS: EquipmentKind[] = [
  "reaction_wheel",
  "momentum_wheel",
  "iru_gyro",
  "cryocooler",
  "paddle_drive",
  "antenna_drive",
  "other",
];
export const BUILDS = ["EM", "QM", "FM", "PFM"] as const;
export const METHODS: Method[] = [
  "dynamometer_6axis",
  "force_links",
  "spring_table",
  "air_bearing_1d",
  "air_bearing_2d",
  "cross_spring_table",
  "tach_period",
  "torque_ripple_meter",
];
export const MODES: RunMode[] = ["constant_speed", "slew", "clock", "hold", "coast_down", "run_up", "operating", "off"];

export type PropertiesKind = "wheel" | "gyro" | "cryocooler" | "drive" | "other";

export const PROPERTIES_FOR_KIND: Record<EquipmentKind, PropertiesKind> = {
  reaction_wheel: "wheel",
  momentum_wheel: "wheel",
  iru_gyro: "gyro",
  cryocooler: "cryocooler",
  paddle_drive: "drive",
  antenna_drive: "drive",
  other: "other",
};

/** Message keys of the form checks. */
export type FormIssue = "form.required" | "form.notNumber" | "form.notInteger" | "form.positive";
export type FormIssues = Record<string, FormIssue>;

class Reader {
  issues: FormIssues = {};
  constructor(private readonly form: Record<string, string>) {}

  text(field: string, required = false): string {
    const v = (this.form[field] ?? "").trim();
    if (required && !v) this.issues[field] = "form.required";
    return v;
  }

  number(field: string, opts: { required?: boolean; positive?: boolean; integer?: boolean } = {}): number | null {
    const v = parseNumber(this.form[field] ?? "");
    if (v === undefined) {
      this.issues[field] = "form.notNumber";
      return null;
    }
    if (v === null) {
      if (opts.required) this.issues[field] = "form.required";
      return null;
    }
    if (opts.integer && !Number.isInteger(v)) this.issues[field] = "form.notInteger";
    else if (opts.positive && !(v > 0)) this.issues[field] = "form.positive";
    return v;
  }

  any(fields: string[]): boolean {
    return fields.some((f) => (this.form[f] ?? "").trim() !== "");
  }
}

export const MASS_FIELDS = ["mass_kg", "cg_x", "cg_y", "cg_z", "ixx", "iyy", "izz", "ixy", "ixz", "iyz"];

export function emptyEquipmentForm(): Record<string, string> {
  return { kind: "reaction_wheel", name: "", type_designation: "", serial: "", build: "EM", inertia_about: "cg", rotating_ring: "inner", drive_axis: "z", cooler_unit: "both" };
}

/**
 * The ``EquipmentCreate`` body of the form, or the issues by field name (the same names the server's
 * validation errors get through ``fieldErrors``: ``name``, ``mass_properties.mass_kg``,
 * ``properties.speed_max_rpm`` …).
 */
export function equipmentBody(form: Record<string, string>): { body: EquipmentCreate | null; issues: FormIssues } {
  const r = new Reader(form);
  const kind = (form.kind || "other") as EquipmentKind;
  const body: EquipmentCreate = {
    kind,
    name: r.text("name", true),
    type_designation: r.text("type_designation"),
    serial: r.text("serial"),
    build: (form.build || "EM") as EquipmentCreate["build"],
  };
  if (r.any(MASS_FIELDS)) {
    const n = (f: string) => r.number(f, { required: true }) ?? 0;
    const mass = r.number("mass_kg", { required: true, positive: true }) ?? 0;
    const [ixy, ixz, iyz] = [n("ixy"), n("ixz"), n("iyz")];
    body.mass_properties = {
      mass_kg: mass,
      cg_m: [n("cg_x"), n("cg_y"), n("cg_z")],
      inertia_kgm2: [
        [n("ixx"), ixy, ixz],
        [ixy, n("iyy"), iyz],
        [ixz, iyz, n("izz")],
      ],
      inertia_about: form.inertia_about === "reference_point" ? "reference_point" : "cg",
    };
  }
  const pk = PROPERTIES_FOR_KIND[kind];
  const p = (f: string) => `p_${f}`;
  if (pk === "wheel" && r.any([p("speed_min_rpm"), p("speed_max_rpm")])) {
    const bearingFields = ["ball_diameter_m", "pitch_diameter_m", "contact_angle_deg", "ball_count"].map(p);
    body.properties = {
      kind: "wheel",
      speed_min_rpm: r.number(p("speed_min_rpm"), { required: true }) ?? 0,
      speed_max_rpm: r.number(p("speed_max_rpm"), { required: true }) ?? 0,
      rotor_izz_kgm2: r.number(p("rotor_izz_kgm2"), { positive: true }),
      rotor_irr_kgm2: r.number(p("rotor_irr_kgm2"), { positive: true }),
      angular_momentum_nms: r.number(p("angular_momentum_nms"), { positive: true }),
      bearing: r.any(bearingFields)
        ? {
            ball_diameter_m: r.number(p("ball_diameter_m"), { required: true, positive: true }) ?? 0,
            pitch_diameter_m: r.number(p("pitch_diameter_m"), { required: true, positive: true }) ?? 0,
            contact_angle_deg: r.number(p("contact_angle_deg"), { required: true }) ?? 0,
            ball_count: r.number(p("ball_count"), { required: true, integer: true }) ?? 0,
            rotating_ring: form.rotating_ring === "outer" ? "outer" : "inner",
          }
        : null,
    };
  } else if (pk === "gyro" && r.any([p("gyro_count"), p("spin_rate_hz")])) {
    body.properties = {
      kind: "gyro",
      gyro_count: r.number(p("gyro_count"), { required: true, integer: true }) ?? 0,
      spin_rate_hz: r.number(p("spin_rate_hz"), { required: true, positive: true }) ?? 0,
    };
  } else if (pk === "cryocooler" && r.any([p("drive_frequency_hz")])) {
    body.properties = {
      kind: "cryocooler",
      drive_frequency_hz: r.number(p("drive_frequency_hz"), { required: true, positive: true }) ?? 0,
      drive_axis: (form.drive_axis || "z") as "x" | "y" | "z",
      unit: (form.cooler_unit || "both") as "compressor" | "expander" | "both",
    };
  } else if (pk === "drive" && r.any([p("step_angle_deg"), p("pulse_width_ms"), p("gear_ratio")])) {
    body.properties = {
      kind: "drive",
      step_angle_deg: r.number(p("step_angle_deg"), { required: true, positive: true }) ?? 0,
      pulse_width_ms: r.number(p("pulse_width_ms"), { required: true, positive: true }) ?? 0,
      gear_ratio: r.number(p("gear_ratio"), { required: true, positive: true }) ?? 0,
    };
  } else if (pk === "other" && r.any([p("description")])) {
    body.properties = { kind: "other", description: r.text(p("description")) };
  }
  return Object.keys(r.issues).length ? { body: null, issues: r.issues } : { body, issues: {} };
}

/** The server's field names (``properties.speed_max_rpm``) → the form's (``p_speed_max_rpm``). */
export function formFieldOfServerField(serverField: string): string {
  if (serverField.startsWith("properties.bearing.")) return `p_${serverField.slice("properties.bearing.".length)}`;
  if (serverField.startsWith("properties.")) return `p_${serverField.slice("properties.".length)}`;
  if (serverField.startsWith("mass_properties.")) return serverField.slice("mass_properties.".length);
  return serverField;
}

export function emptyCampaignForm(today: string): Record<string, string> {
  return { name: "", date: today, facility: "", method: "dynamometer_6axis", dynamometer_type: "", lowpass_hz: "", notes: "" };
}

export function campaignBody(form: Record<string, string>): { body: CampaignCreate | null; issues: FormIssues } {
  const r = new Reader(form);
  const body: CampaignCreate = {
    name: r.text("name", true),
    date: r.text("date", true),
    facility: r.text("facility"),
    method: (form.method || "dynamometer_6axis") as Method,
    setup: {
      dynamometer_type: r.text("dynamometer_type"),
      lowpass_hz: r.number("lowpass_hz", { positive: true }),
      mounting: "",
      jig: "",
      sensitivities: [],
    },
    notes: r.text("notes"),
  };
  return Object.keys(r.issues).length ? { body: null, issues: r.issues } : { body, issues: {} };
}

export function emptyRunForm(): Record<string, string> {
  return {
    name: "",
    role: "operating",
    speed_rpm: "",
    direction: "",
    mode: "constant_speed",
    temperature_c: "",
    fs_hz: "",
    duration_s: "",
    background_before_id: "",
    background_after_id: "",
    notes: "",
  };
}

export function runBody(form: Record<string, string>): { body: RunCreate | null; issues: FormIssues } {
  const r = new Reader(form);
  const background = form.role === "background";
  const body: RunCreate = {
    name: r.text("name", true),
    role: background ? "background" : "operating",
    condition: {
      speed_rpm: r.number("speed_rpm"),
      direction: form.direction === "cw" || form.direction === "ccw" ? form.direction : null,
      mode: (form.mode || "operating") as RunMode,
      temperature_c: r.number("temperature_c"),
      environment_phase: form.environment_phase === "after_environmental_test" ? "after_environmental_test" : "initial",
    },
    acquisition: {
      fs_hz: r.number("fs_hz", { positive: true }),
      duration_s: r.number("duration_s", { positive: true }),
    },
    background_before_id: background ? null : form.background_before_id || null,
    background_after_id: background ? null : form.background_after_id || null,
    notes: r.text("notes"),
  };
  return Object.keys(r.issues).length ? { body: null, issues: r.issues } : { body, issues: {} };
}

/** Map the server's field names to a form's: ``condition.speed_rpm`` → ``speed_rpm``. */
export function runFormField(serverField: string): string {
  return serverField.replace(/^(condition|acquisition|setup)\./, "");
}
