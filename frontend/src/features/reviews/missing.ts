/**
 * The description document's live missing list, in plain words ("Overview: not written yet"), computed
 * from the editor's draft as the person types — the same rules as the server's check before a submit
 * (backend ``model_documents/completeness.py``): each of the four sections needs text of its own once the
 * guidance comments ``<!-- … -->`` and the directives ``{{…}}`` are taken out; every field of the electronic
 * data (``conditions.…``, ``representations[…]…``, ``variation.…``) needs a definition and a unit; a
 * proposal nobody saved yet must be saved. No API field path is ever shown.
 */
import { SECTIONS, type DocumentWrite, type SectionName } from "../models/types";

const GUIDANCE = /<!--[\s\S]*?(?:-->|$)/g;
const DIRECTIVE = /\{\{\s*[a-z]+(?::[a-z_]+)?\s*\}\}/g;
/** the fields the server requires (those of the electronic data); others are the supplier's own */
const DATA_PREFIXES = ["conditions.", "representations[", "variation."];

/** A section's own text: without guidance comments, directives and blank space. */
export function ownText(markdown: string): string {
  return (markdown ?? "").replace(GUIDANCE, "").replace(DIRECTIVE, "").trim();
}

export type MissingItem =
  | { kind: "section"; section: SectionName; problem: "empty" | "onlyGuidance" }
  | { kind: "field"; field: string; problem: "definition" | "unit" | "both" }
  | { kind: "unsaved" };

export function isDataField(name: string): boolean {
  return DATA_PREFIXES.some((p) => name.startsWith(p));
}

/** What the draft still lacks, in the document's order: unsaved first, then sections ①–④, then fields. */
export function liveMissing(draft: DocumentWrite, { stored, dirty }: { stored: boolean; dirty: boolean }): MissingItem[] {
  const out: MissingItem[] = [];
  if (!stored || dirty) out.push({ kind: "unsaved" });
  for (const s of SECTIONS) {
    const text = draft.sections[s] ?? "";
    if (!ownText(text)) out.push({ kind: "section", section: s, problem: text.trim() ? "onlyGuidance" : "empty" });
  }
  for (const f of draft.fields) {
    if (!isDataField(f.name)) continue;
    const noDef = !f.definition.trim();
    const noUnit = !f.unit.trim();
    if (noDef || noUnit) out.push({ kind: "field", field: f.name, problem: noDef && noUnit ? "both" : noDef ? "definition" : "unit" });
  }
  return out;
}

/** The words of the list (the interface language's). */
export interface MissingWords {
  section: (s: SectionName) => string;
  empty: string;
  onlyGuidance: string;
  field: (name: string) => string;
  definition: string;
  unit: string;
  both: string;
  unsaved: string;
}

export const ENGLISH_MISSING_WORDS: MissingWords = {
  section: (s) => ({ overview: "Overview", requirements: "Requirement items", representation: "Representation", usage: "How to use" })[s],
  empty: "not written yet",
  onlyGuidance: "only the guidance so far — write it in your own words",
  field: (name) => `Field “${name}”`,
  definition: "its definition is not written yet",
  unit: "its unit is not given yet (— for text, 1 for a pure number)",
  both: "its definition and unit are not written yet",
  unsaved: "The document is not saved yet",
};

/** One line of the list: "Overview: not written yet". */
export function missingLine(item: MissingItem, words: MissingWords = ENGLISH_MISSING_WORDS): string {
  switch (item.kind) {
    case "unsaved":
      return words.unsaved;
    case "section":
      return `${words.section(item.section)}: ${words[item.problem]}`;
    case "field":
      return `${words.field(item.field)}: ${words[item.problem]}`;
  }
}

/**
 * The server's ``missing`` list (GET …/document, a refused submit) as the same plain items; an item this
 * module does not know is kept as its message (``{kind: "other"}``), never as its API path.
 */
export function fromServer(missing: readonly { loc: readonly (string | number)[]; msg: string }[] | null | undefined): (MissingItem | { kind: "other"; msg: string })[] {
  return (missing ?? []).map((m) => {
    const loc = m.loc[0] === "document" || m.loc[0] === "body" ? m.loc.slice(1) : m.loc;
    if (loc.length === 0) return { kind: "unsaved" as const };
    if (loc[0] === "sections" && (SECTIONS as string[]).includes(String(loc[1])))
      return { kind: "section" as const, section: loc[1] as SectionName, problem: /guidance/.test(m.msg) ? ("onlyGuidance" as const) : ("empty" as const) };
    if (loc[0] === "fields" && loc.length >= 2) {
      const both = /not defined|definition and unit/.test(m.msg);
      const problem = both ? ("both" as const) : /^definition/.test(m.msg) ? ("definition" as const) : ("unit" as const);
      return { kind: "field" as const, field: String(loc[1]), problem };
    }
    return { kind: "other" as const, msg: m.msg.replace(/^Value error, /, "") };
  });
}

/** The draft without the template's guidance comments (the editor shows the guidance as hints). */
export function withoutGuidance(draft: DocumentWrite): DocumentWrite {
  const sections = Object.fromEntries(
    Object.entries(draft.sections).map(([k, v]) => [k, (v ?? "").replace(GUIDANCE, "").replace(/^\s*\n/, "").replace(/\n{3,}/g, "\n\n")]),
  ) as DocumentWrite["sections"];
  return { ...draft, sections };
}
