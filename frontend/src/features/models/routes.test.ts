import { describe, expect, it } from "vitest";
import { parseRoute, routePath, routeProject, type Route } from "../../router";

describe("the model and review routes", () => {
  const cases: [string, Route][] = [
    ["/projects/p1/models", { name: "models", projectId: "p1" }],
    ["/projects/p1/models/m1", { name: "model", projectId: "p1", modelId: "m1" }],
    ["/projects/p1/models/m1/versions/v1", { name: "modelVersion", projectId: "p1", modelId: "m1", versionId: "v1" }],
    ["/projects/p1/models/m1/versions/v1/review", { name: "versionReview", projectId: "p1", modelId: "m1", versionId: "v1" }],
    ["/projects/p1/models/m1/diff", { name: "modelDiff", projectId: "p1", modelId: "m1" }],
    ["/projects/p1/equipment/e1/build-model", { name: "buildModel", projectId: "p1", equipmentId: "e1" }],
    ["/projects/p1/inbox", { name: "inbox", projectId: "p1" }],
  ];
  it("parse and print each other, and know their project", () => {
    for (const [path, route] of cases) {
      expect(parseRoute(path)).toEqual(route);
      expect(parseRoute(`${path}/`)).toEqual(route);
      expect(routePath(route)).toBe(path);
      expect(routeProject(route)).toBe("p1");
    }
  });
});
