import { describe, expect, it } from "vitest";
import { parseRoute, routePath, routeProject, scrollOf, withQuery, type Route } from "./router";

describe("routes", () => {
  const cases: [string, Route][] = [
    ["/", { name: "projects" }],
    ["/projects/p1", { name: "project", projectId: "p1" }],
    ["/projects/p1/equipment/e1", { name: "equipment", projectId: "p1", equipmentId: "e1" }],
    ["/projects/p1/runs/r1", { name: "run", projectId: "p1", runId: "r1" }],
    ["/projects/p1/recordings/x1", { name: "recording", projectId: "p1", recordingId: "x1" }],
    ["/projects/p1/audit", { name: "audit", projectId: "p1" }],
    ["/projects/p1/runs/r1/analyse", { name: "analyse", projectId: "p1", runId: "r1" }],
    ["/projects/p1/campaigns/c1/waterfall", { name: "waterfallForm", projectId: "p1", campaignId: "c1" }],
    ["/projects/p1/analyses/a1", { name: "analysis", projectId: "p1", analysisId: "a1" }],
    ["/projects/p1/compliance", { name: "complianceList", projectId: "p1" }],
    ["/projects/p1/compliance/new", { name: "complianceNew", projectId: "p1" }],
    ["/projects/p1/compliance/c1", { name: "compliance", projectId: "p1", complianceId: "c1" }],
    ["/projects/p1/requirements", { name: "requirements", projectId: "p1" }],
    ["/projects/p1/budget", { name: "budget", projectId: "p1" }],
    ["/projects/p1/budget/config", { name: "budgetConfig", projectId: "p1" }],
    ["/projects/p1/requirements/new", { name: "requirementNew", projectId: "p1" }],
    ["/projects/p1/requirements/s1", { name: "requirement", projectId: "p1", requirementSetId: "s1" }],
    ["/projects/p1/equipment/e1/campbell", { name: "campbell", projectId: "p1", equipmentId: "e1" }],
    ["/projects/p1/dynamics/results/r1", { name: "wheelFit", projectId: "p1", resultId: "r1" }],
    ["/tokens", { name: "tokens" }],
    ["/sign-in", { name: "signin" }],
  ];
  it("parse and print each other", () => {
    for (const [path, route] of cases) {
      expect(parseRoute(path)).toEqual(route);
      expect(routePath(route)).toBe(path);
    }
  });

  it("accept a trailing slash and decode ids", () => {
    expect(parseRoute("/projects/a%20b/")).toEqual({ name: "project", projectId: "a b" });
    expect(routePath({ name: "project", projectId: "a b" })).toBe("/projects/a%20b");
  });

  it("add a query, leaving out empty values", () => {
    expect(withQuery("/projects/p/runs/r/analyse", { kind: "lines", recording: null, from: "" })).toBe("/projects/p/runs/r/analyse?kind=lines");
    expect(withQuery("/a", {})).toBe("/a");
    expect(withQuery("/a", { lines: "x y" })).toBe("/a?lines=x+y");
  });

  it("name unknown paths", () => {
    expect(parseRoute("/nope/x")).toEqual({ name: "notFound", path: "/nope/x" });
  });

  it("tell the project of a route", () => {
    expect(routeProject({ name: "run", projectId: "p", runId: "r" })).toBe("p");
    expect(routeProject({ name: "tokens" })).toBeNull();
  });
});

describe("the scroll position kept in a history entry", () => {
  it("reads a kept position and nothing else", () => {
    expect(scrollOf({ dmhubScrollY: 1234 })).toBe(1234);
    expect(scrollOf({ dmhubScrollY: 0 })).toBe(0);
    expect(scrollOf(null)).toBeNull();
    expect(scrollOf({ dmhubScrollY: -5 })).toBeNull();
    expect(scrollOf({ dmhubScrollY: "12" })).toBeNull();
    expect(scrollOf({ other: 1 })).toBeNull();
  });
});
