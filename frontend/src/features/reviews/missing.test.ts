import { describe, expect, it } from "vitest";
import { fromServer, liveMissing, missingLine, ownText, withoutGuidance } from "./missing";
import type { DocumentWrite } from "../models/types";

const empty: DocumentWrite = {
  title: "RW-1",
  sections: { overview: "", requirements: "", representation: "", usage: "" },
  fields: [
    { name: "conditions.speed_max_rpm", definition: "", unit: "" },
    { name: "representations[Fx].freq_hz", definition: "line frequencies", unit: "" },
    { name: "my_own_note", definition: "", unit: "" },
  ],
};

describe("the live missing list", () => {
  it("says in plain words what a fresh template lacks, never an API path", () => {
    const lines = liveMissing(empty, { stored: false, dirty: false }).map((m) => missingLine(m));
    expect(lines).toEqual([
      "The document is not saved yet",
      "Overview: not written yet",
      "Requirement items: not written yet",
      "Representation: not written yet",
      "How to use: not written yet",
      "Field “conditions.speed_max_rpm”: its definition and unit are not written yet",
      "Field “representations[Fx].freq_hz”: its unit is not given yet (— for text, 1 for a pure number)",
    ]);
    for (const l of lines) expect(l).not.toMatch(/sections\.|^: /);
  });

  it("updates as the sections are typed: guidance and directives alone do not count", () => {
    const guided = { ...empty, sections: { ...empty.sections, overview: "<!-- describe the device -->\n\n{{parameters}}\n" } };
    expect(liveMissing(guided, { stored: true, dirty: false }).map((m) => missingLine(m))[0]).toBe("Overview: only the guidance so far — write it in your own words");
    const written = { ...guided, sections: { ...guided.sections, overview: "A 6 N m s wheel. {{parameters}}" } };
    const items = liveMissing(written, { stored: true, dirty: false });
    expect(items.some((m) => m.kind === "section" && m.section === "overview")).toBe(false);
    expect(items).toHaveLength(5); // three sections and two data fields; the supplier's own field is not required
  });

  it("is empty for a complete, saved document", () => {
    const full: DocumentWrite = {
      title: "RW-1",
      sections: { overview: "a", requirements: "b", representation: "c", usage: "d" },
      fields: [{ name: "conditions.speed_max_rpm", definition: "top speed", unit: "rpm" }],
    };
    expect(liveMissing(full, { stored: true, dirty: false })).toEqual([]);
    expect(liveMissing(full, { stored: true, dirty: true })).toEqual([{ kind: "unsaved" }]);
  });

  it("reads the server's list (a refused submit) into the same words", () => {
    const server = [
      { loc: ["document"], msg: "not saved yet: this is the template proposal; complete it and save it" },
      { loc: ["document", "sections", "overview"], msg: "section ① Device overview has nothing: write it" },
      { loc: ["document", "sections", "usage"], msg: "section ④ How to use has only the template's guidance and directives: write it" },
      { loc: ["document", "fields", "conditions.speed_max_rpm"], msg: "not defined: add its definition and unit" },
      { loc: ["document", "fields", "variation.k_sigma"], msg: "unit is blank (— for text, 1 for a pure number)" },
    ];
    expect(fromServer(server).map((m) => (m.kind === "other" ? m.msg : missingLine(m)))).toEqual([
      "The document is not saved yet",
      "Overview: not written yet",
      "How to use: only the guidance so far — write it in your own words",
      "Field “conditions.speed_max_rpm”: its definition and unit are not written yet",
      "Field “variation.k_sigma”: its unit is not given yet (— for text, 1 for a pure number)",
    ]);
  });

  it("mirrors the server's own-text rule and drops the guidance from the editor's text", () => {
    expect(ownText("<!-- guide -->\n{{figure:lines}}\n  ")).toBe("");
    expect(ownText("<!-- unterminated guide")).toBe("");
    expect(withoutGuidance({ ...empty, sections: { ...empty.sections, usage: "<!-- how to use -->\n\n{{conditions}}\n" } }).sections.usage).toBe("{{conditions}}\n");
  });
});
