/**
 * A value of unknown type (a field of server JSON typed ``unknown``) as text: a string as it is, a number,
 * boolean, null or undefined as ``String()`` writes it, an object or array as its JSON rather than
 * "[object Object]".
 */
export function asText(value: unknown): string {
  if (typeof value === "string") return value;
  if (typeof value === "number" || typeof value === "boolean" || typeof value === "bigint") return String(value);
  if (value === null) return "null";
  if (value === undefined) return "undefined";
  if (typeof value === "symbol") return value.toString();
  if (typeof value === "function") return "";
  return JSON.stringify(value);
}
