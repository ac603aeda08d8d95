import { describe, expect, it } from "vitest";
import { draftOf, fieldRowError, missingKey, missingToFieldErrors, sameDocument, unplacedErrors, withField, withSection } from "./document";
import type { DocumentRead } from "../models/types";

const FIELDS = [
  { name: "freq_hz", definition: "line frequency", unit: "Hz" },
  { name: "amplitude", definition: "", unit: "" },
  { name: "conditions.speed_max_rpm", definition: "", unit: "rpm" },
];

describe("the missing list → the editor's fields", () => {
  it("keys each item by the field it concerns", () => {
    expect(missingKey(["document", "sections", "overview"])).toBe("sections.overview");
    expect(missingKey(["document", "fields", "amplitude"])).toBe("fields.amplitude");
    expect(missingKey(["document", "fields", "conditions.speed_max_rpm"])).toBe("fields.conditions.speed_max_rpm");
    expect(missingKey(["document"])).toBe("document");
    // A 422 of the PUT names the row by its index.
    expect(missingKey(["body", "fields", 1, "unit"], FIELDS)).toBe("fields.amplitude.unit");
    expect(missingKey(["body", "title"])).toBe("title");
  });

  it("joins several messages of one field", () => {
    const errors = missingToFieldErrors([
      { loc: ["document", "sections", "usage"], msg: "this section is empty" },
      { loc: ["document", "fields", "amplitude"], msg: "no definition" },
      { loc: ["document", "fields", "amplitude"], msg: "no unit" },
      { loc: ["body", "sections", "usage"], msg: "Value error, unknown directive {{paramters}}" },
    ]);
    expect(errors).toEqual({
      "sections.usage": "this section is empty; unknown directive {{paramters}}",
      "fields.amplitude": "no definition; no unit",
    });
    expect(missingToFieldErrors(null)).toEqual({});
  });

  it("finds a row's messages and lists the ones no field shows", () => {
    const errors = missingToFieldErrors(
      [
        { loc: ["document", "fields", "amplitude"], msg: "no definition" },
        { loc: ["body", "fields", 2, "unit"], msg: "too long" },
        { loc: ["document", "fields", "phase_rad"], msg: "not defined: add its definition and unit" },
        { loc: ["document"], msg: "the version has no description document yet" },
        { loc: ["document", "sections", "overview"], msg: "empty" },
      ],
      FIELDS,
    );
    expect(fieldRowError(errors, "amplitude")).toEqual({ row: "no definition", definition: undefined, unit: undefined });
    expect(fieldRowError(errors, "conditions.speed_max_rpm").unit).toBe("too long");
    // phase_rad is not a row of the table (a field the electronic data has but the document lacks).
    expect(unplacedErrors(errors, FIELDS)).toEqual([
      ["fields.phase_rad", "not defined: add its definition and unit"],
      ["document", "the version has no description document yet"],
    ]);
  });
});

describe("editing", () => {
  const doc: DocumentRead = {
    version_id: "v",
    title: "RW-A",
    sections: { overview: "a", requirements: "b", representation: "c", usage: "" },
    fields: FIELDS,
    complete: false,
    missing: [],
    editable: true,
    stored: false,
    source: "template",
    updated_at: null,
  };
  it("changes a section or a field without touching the rest", () => {
    const d = draftOf(doc);
    const e = withField(withSection(d, "usage", "how"), 1, { unit: "N rms" });
    expect(e.sections.usage).toBe("how");
    expect(e.sections.overview).toBe("a");
    expect(e.fields[1]).toEqual({ name: "amplitude", definition: "", unit: "N rms" });
    expect(d.fields[1].unit).toBe("");
    expect(sameDocument(d, draftOf(doc))).toBe(true);
    expect(sameDocument(d, e)).toBe(false);
  });
});
