/**
 * The description document's editor logic (§9.1 B): the ``missing`` list the server gives (GET
 * …/document, and a refused submit) turned into messages at the fields they concern — the four sections,
 * the title, one row of the field-definition table — plus the edits a person makes to the draft.
 */
import { SECTIONS, type DocumentRead, type DocumentWrite, type FieldDefinition, type ProblemLoc, type SectionName } from "../models/types";

/**
 * Field keys of the editor: ``title``, ``sections.overview`` …, ``fields.<name>`` (the row),
 * ``fields.<name>.definition`` / ``.unit``, ``fields`` (the table as a whole), ``document`` (the whole).
 * A loc ``["document", "fields", "freq_hz"]`` (or ``["body", "fields", 3, "unit"]`` of a 422 on PUT, with
 * the row's index) becomes ``fields.freq_hz`` (``fields.freq_hz.unit``).
 */
export function missingKey(loc: readonly (string | number)[], fields: readonly FieldDefinition[] = []): string {
  const parts = [...loc];
  if (parts[0] === "body" || parts[0] === "document") parts.shift();
  if (parts.length === 0) return "document";
  if (parts[0] === "fields" && typeof parts[1] === "number") {
    const name = fields[parts[1]]?.name;
    parts[1] = name ?? String(parts[1]);
  }
  return parts.map(String).join(".");
}

/** Messages by editor field; several for one field joined with "; ". */
export function missingToFieldErrors(missing: readonly ProblemLoc[] | null | undefined, fields: readonly FieldDefinition[] = []): Record<string, string> {
  const out: Record<string, string> = {};
  for (const m of missing ?? []) {
    const key = missingKey(m.loc, fields);
    const msg = m.msg.replace(/^Value error, /, "");
    out[key] = out[key] ? `${out[key]}; ${msg}` : msg;
  }
  return out;
}

/** The message of a row of the field table: the row's own and its cells', together. */
export function fieldRowError(errors: Record<string, string>, name: string): { row?: string; definition?: string; unit?: string } {
  const key = `fields.${name}`;
  return { row: errors[key], definition: errors[`${key}.definition`], unit: errors[`${key}.unit`] };
}

/** The errors of keys no field of the editor shows (so they are listed above it, not lost). */
export function unplacedErrors(errors: Record<string, string>, fields: readonly FieldDefinition[]): [string, string][] {
  const names = new Set(fields.map((f) => f.name));
  return Object.entries(errors).filter(([k]) => {
    if (k === "title") return false;
    if (k.startsWith("sections.") && (SECTIONS as string[]).includes(k.slice(9))) return false;
    const m = /^fields\.(.+?)(?:\.(definition|unit))?$/.exec(k);
    if (m && names.has(m[1])) return false;
    return true;
  });
}

/** The document as the editor holds it. */
export function draftOf(doc: DocumentRead): DocumentWrite {
  return {
    title: doc.title,
    sections: { ...doc.sections },
    fields: doc.fields.map((f) => ({ name: f.name, definition: f.definition ?? "", unit: f.unit ?? "" })),
  };
}

export function withSection(draft: DocumentWrite, section: SectionName, text: string): DocumentWrite {
  return { ...draft, sections: { ...draft.sections, [section]: text } };
}

export function withField(draft: DocumentWrite, index: number, change: Partial<FieldDefinition>): DocumentWrite {
  return { ...draft, fields: draft.fields.map((f, i) => (i === index ? { ...f, ...change } : f)) };
}

export function sameDocument(a: DocumentWrite, b: DocumentWrite): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}

/** How many of the things the server checks are still missing, for the editor's summary line. */
export function missingCount(missing: readonly ProblemLoc[] | null | undefined): number {
  return (missing ?? []).length;
}
