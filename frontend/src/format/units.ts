/**
 * Numbers with their units, as people read them: "3,000 rpm", "0.007144 m", "5 kg", "1.16 MB".
 * Units are shown with superscripts (kg m², m/s²) and µ for micro; a missing value is "—".
 */

const NBSP = "\u00a0";

const SUPERSCRIPTS: Record<string, string> = { "2": "²", "3": "³", "-1": "⁻¹", "-2": "⁻²" };

/** The display spelling of a unit symbol: ``kg m^2`` → ``kg m²``, ``um`` → ``µm``, ``N m`` stays. */
export function prettyUnit(unit: string): string {
  return unit
    .replace(/\^(-?\d)/g, (_, p: string) => SUPERSCRIPTS[p] ?? `^${p}`)
    .replace(/(^|[\s/(])u(?=(?:N|m|g|V|s|rad)(?![a-z]))/g, "$1µ");
}

export interface NumberFormatOptions {
  /** Significant digits (default 6, enough for what people type). */
  digits?: number;
  /** Exactly this many decimals instead of significant digits (a margin in dB: 2). */
  decimals?: number;
  /** A "+" before positive values (margins, differences). */
  signed?: boolean;
}

/** The minus sign of typeset numbers (U+2212), never the hyphen-minus. */
export const MINUS = "\u2212";

/**
 * The one number format of the interface: the locale's grouping and decimal mark, the real minus sign
 * (U+2212, also in exponents), ``digits`` significant digits (or ``decimals`` fixed ones), tiny and huge
 * values in scientific notation, "−0" shown as "0", and "—" for a missing value.
 */
export function formatNumber(value: number | null | undefined, locale: string, options: NumberFormatOptions = {}): string {
  if (value === null || value === undefined || Number.isNaN(value)) return "—";
  if (!Number.isFinite(value)) return value > 0 ? (options.signed ? "+∞" : "∞") : `${MINUS}∞`;
  const digits = options.digits ?? 6;
  const abs = Math.abs(value);
  const fixed = options.decimals !== undefined;
  const scientific = !fixed && abs !== 0 && (abs < 1e-4 || abs >= 1e9);
  const format = new Intl.NumberFormat(locale, {
    ...(fixed
      ? { minimumFractionDigits: options.decimals, maximumFractionDigits: options.decimals }
      : { maximumSignificantDigits: digits }),
    notation: scientific ? "scientific" : "standard",
  });
  const text = format.format(abs);
  // the sign of what is shown: a value that rounds to zero has none
  const zero = Number(format.formatToParts(abs).filter((p) => p.type === "integer" || p.type === "fraction").map((p) => p.value).join("")) === 0;
  const sign = zero ? "" : value < 0 ? MINUS : options.signed ? "+" : "";
  return `${sign}${text.replace(/-/g, MINUS)}`;
}

/** "3,000 rpm"; a missing value is "—" (no unit). */
export function formatQuantity(
  value: number | null | undefined,
  unit: string,
  locale: string,
  options: NumberFormatOptions = {},
): string {
  const n = formatNumber(value, locale, options);
  if (n === "—" || !unit) return n;
  return `${n}${NBSP}${prettyUnit(unit)}`;
}

/** "(0, 0, 0.06) m" */
export function formatVector(values: readonly number[] | null | undefined, unit: string, locale: string): string {
  if (!values) return "—";
  return `(${values.map((v) => formatNumber(v, locale)).join(", ")})${NBSP}${prettyUnit(unit)}`;
}

/** A range "-6,000 … 6,000 rpm". */
export function formatRange(lo: number | null | undefined, hi: number | null | undefined, unit: string, locale: string): string {
  if (lo === null || lo === undefined || hi === null || hi === undefined) return "—";
  return `${formatNumber(lo, locale)} … ${formatNumber(hi, locale)}${NBSP}${prettyUnit(unit)}`;
}

const BYTE_UNITS = ["B", "kB", "MB", "GB", "TB"];

/** Decimal SI prefixes: 1 161 912 bytes → "1.16 MB". */
export function formatBytes(bytes: number | null | undefined, locale: string): string {
  if (bytes === null || bytes === undefined) return "—";
  let v = bytes;
  let i = 0;
  while (Math.abs(v) >= 1000 && i < BYTE_UNITS.length - 1) {
    v /= 1000;
    i += 1;
  }
  return `${new Intl.NumberFormat(locale, { maximumSignificantDigits: i === 0 ? 21 : 3 }).format(v)}${NBSP}${BYTE_UNITS[i]}`;
}

/** A date-time in the interface's locale, e.g. "13 Dec 2026, 22:25". */
export function formatDateTime(iso: string | null | undefined, locale: string): string {
  if (!iso) return "—";
  const d = new Date(iso);
  if (Number.isNaN(d.getTime())) return iso;
  return new Intl.DateTimeFormat(locale, { dateStyle: "medium", timeStyle: "short" }).format(d);
}

export function formatDate(iso: string | null | undefined, locale: string): string {
  if (!iso) return "—";
  const d = new Date(`${iso.length === 10 ? `${iso}T00:00:00` : iso}`);
  if (Number.isNaN(d.getTime())) return iso;
  return new Intl.DateTimeFormat(locale, { dateStyle: "medium" }).format(d);
}

/**
 * Read a number typed into a form field: "" → null; "1,5" is not accepted (ambiguous), "1e-3" is.
 * Returns undefined for text that is not a number.
 */
export function parseNumber(text: string): number | null | undefined {
  const s = text.trim().replace(/\u2212/g, "-");
  if (s === "") return null;
  if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(s)) return undefined;
  return Number(s);
}
