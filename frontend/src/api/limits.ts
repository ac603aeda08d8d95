/**
 * The server's length limits of the text fields (``maxLength`` of the request schemas), copied from the
 * generated OpenAPI document so the forms can give their inputs ``maxLength`` without bundling the
 * 1 MB document. ``limits.test.ts`` fails when it no longer matches ``client/openapi.json`` (after
 * ``make client``): regenerate it with ``python3 scripts/write_limits.py``.
 */
export const MAX_LENGTH = {
  AnchorIn: { axis: 32, section: 32 },
  CampaignCreate: { facility: 200, name: 200, notes: 10000 },
  CampaignRead: { facility: 200, name: 200, notes: 10000 },
  CampaignSetup: { dynamometer_type: 100, jig: 400, mounting: 100 },
  CampaignUpdate: { facility: 200, name: 200, notes: 10000 },
  CampbellRequest: { wheel_fit_component: 128 },
  ChannelMappingIn: { name: 128, sensor: 50 },
  CommentCreate: { body: 20000 },
  CommentUpdate: { body: 20000 },
  Conditions: { mode: 200, notes: 4000 },
  CryocoolerRequest: { axis: 128 },
  DisturbanceModelDocument: { schema_url: 2000 },
  DocumentSections: { overview: 200000, representation: 200000, requirements: 200000, usage: 200000 },
  DocumentWrite: { title: 300 },
  EquipmentCreate: { name: 200, serial: 100, type_designation: 200 },
  EquipmentRead: { name: 200, serial: 100, type_designation: 200 },
  EquipmentUpdate: { name: 200, serial: 100, type_designation: 200 },
  EvaluationOutput: { name: 64 },
  EvaluationPointCreate: { description: 20000, name: 64 },
  EvaluationPointUpdate: { description: 20000, name: 64 },
  ExportedConditions: { mode: 200, notes: 4000 },
  FieldDefinition: { definition: 4000, name: 300, unit: 200 },
  InstallationCreate: { description: 20000, group: 64, label: 64 },
  InstallationUpdate: { description: 20000, group: 64, label: 64 },
  InterfaceFrame: { axes: 400, mechanical_frame: 400, reference_point: 200 },
  JigExcitation: { channel: 128 },
  LinesBuild: { notes: 20000 },
  LossTorqueRequest: { tach_channel: 128 },
  MeUpdate: { display_name: 200 },
  MembershipCreate: { email: 254 },
  ModelCreate: { description: 20000, name: 200 },
  ModelUpdate: { description: 20000, name: 200 },
  OrganisationCreate: { name: 200 },
  OrganisationUpdate: { name: 200 },
  OtherProperties: { description: 2000 },
  PasswordChange: { current_password: 1024, new_password: 1024 },
  ProjectCreate: { description: 10000, name: 200 },
  ProjectUpdate: { description: 10000, name: 200 },
  RequirementSetCreate: { description: 20000, name: 200, source: 2000 },
  RequirementSetUpdate: { description: 20000, name: 200, source: 2000 },
  RunCreate: { name: 200, notes: 10000 },
  RunRead: { name: 200, notes: 10000 },
  RunUpdate: { name: 200, notes: 10000 },
  ScenarioCreate: { description: 20000, name: 200 },
  ScenarioUpdate: { description: 20000, name: 200 },
  Sensitivity: { sensor: 50 },
  SignInRequest: { email: 254, password: 1024 },
  SpectrumBuild: { notes: 20000 },
  StatisticsBuild: { notes: 20000 },
  StepperRequest: { axis: 128 },
  TokenCreate: { name: 100 },
  TransitionRequest: { reason: 10000 },
  UploadCreate: { filename: 1000 },
  UserCreate: { display_name: 200, email: 254, password: 1024 },
  UserUpdate: { display_name: 200, password: 1024 },
  VariationInput: { name: 200 },
  VariationRequest: { axis: 32, unit: 32 },
  VersionCreate: { notes: 20000 },
  WaterfallBuild: { notes: 20000 },
  WaterfallParams: { speed_channel: 128, tach_channel: 128 },
  ZeroCrossingRequest: { speed_channel: 128, torque_channel: 128 },
} as const satisfies Record<string, Record<string, number>>;

export type LimitedSchema = keyof typeof MAX_LENGTH;

/** The server's ``maxLength`` of ``field`` in ``schema`` (undefined when it has none). */
export function maxLengthOf<S extends LimitedSchema>(schema: S, field: keyof (typeof MAX_LENGTH)[S]): number {
  return MAX_LENGTH[schema][field] as number;
}
