import { describe, expect, it } from "vitest";
import type { MeRead } from "./api/types";
import { canReadAudit, canRunAnalysis, canWriteMeasurements, membershipIn } from "./permissions";

const me = (role: MeRead["memberships"][number]["role"], extra: Partial<MeRead> = {}): MeRead => ({
  id: "u",
  email: "a@b",
  display_name: "A",
  is_site_admin: false,
  is_active: true,
  created_at: "",
  memberships: [{ project_id: "p", project_name: "P", role, organisation_id: "org-a", organisation_name: "Aster" }],
  ...extra,
});

describe("what the interface offers", () => {
  it("lets suppliers write, for their own organisation only", () => {
    expect(canWriteMeasurements(me("supplier"), "p")).toBe(true);
    expect(canWriteMeasurements(me("supplier"), "p", "org-a")).toBe(true);
    expect(canWriteMeasurements(me("supplier"), "p", "org-b")).toBe(false);
    expect(canWriteMeasurements(me("supplier"), "other-project")).toBe(false);
    for (const role of ["reviewer", "viewer", "admin"] as const) expect(canWriteMeasurements(me(role), "p")).toBe(false);
  });

  it("lets suppliers (own organisation) and reviewers start analyses", () => {
    expect(canRunAnalysis(me("supplier"), "p", "org-a")).toBe(true);
    expect(canRunAnalysis(me("supplier"), "p", "org-b")).toBe(false);
    expect(canRunAnalysis(me("reviewer"), "p", "org-b")).toBe(true);
    expect(canRunAnalysis(me("viewer"), "p")).toBe(false);
    expect(canRunAnalysis(me("admin"), "p")).toBe(false);
    expect(canRunAnalysis(me("reviewer"), "other-project")).toBe(false);
  });

  it("shows the audit log to reviewers, admins and site administrators", () => {
    expect(canReadAudit(me("reviewer"), "p")).toBe(true);
    expect(canReadAudit(me("admin"), "p")).toBe(true);
    expect(canReadAudit(me("supplier"), "p")).toBe(false);
    expect(canReadAudit(me("viewer"), "p")).toBe(false);
    expect(canReadAudit({ ...me("viewer"), memberships: [], is_site_admin: true }, "p")).toBe(true);
  });

  it("finds the membership of a project", () => {
    expect(membershipIn(me("viewer"), "p")?.role).toBe("viewer");
    expect(membershipIn(me("viewer"), null)).toBeNull();
    expect(membershipIn(null, "p")).toBeNull();
  });
});
