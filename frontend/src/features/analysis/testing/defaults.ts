/** The server's defaults of three cases, for the unit tests (see defaults.fixture.json). */
import type { ProcessingDefaults } from "../defaults";
import fixture from "./defaults.fixture.json";

export const WHEEL_KISTLER = fixture.wheel_kistler as unknown as ProcessingDefaults;
export const WHEEL_AIR = fixture.wheel_air as unknown as ProcessingDefaults;
export const DRIVE = fixture.drive as unknown as ProcessingDefaults;
