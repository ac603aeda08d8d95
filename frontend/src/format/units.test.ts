import { describe, expect, it } from "vitest";
import { formatBytes, formatNumber, formatQuantity, formatRange, formatVector, parseNumber, prettyUnit } from "./units";

const NB = "\u00a0";

describe("prettyUnit", () => {
  it("writes powers as superscripts and micro as µ", () => {
    expect(prettyUnit("kg m^2")).toBe("kg m²");
    expect(prettyUnit("m/s^2")).toBe("m/s²");
    expect(prettyUnit("um")).toBe("µm");
    expect(prettyUnit("uN m")).toBe("µN m");
    expect(prettyUnit("um/s^2")).toBe("µm/s²");
    expect(prettyUnit("N m")).toBe("N m");
    expect(prettyUnit("rpm")).toBe("rpm");
  });
});

describe("formatNumber / formatQuantity", () => {
  it("groups digits in the interface's locale and keeps the unit", () => {
    expect(formatQuantity(3000, "rpm", "en-GB")).toBe(`3,000${NB}rpm`);
    expect(formatQuantity(-6000, "rpm", "ja-JP")).toBe(`\u22126,000${NB}rpm`);
    expect(formatQuantity(0.007144, "m", "en-GB")).toBe(`0.007144${NB}m`);
    expect(formatQuantity(0.032, "kg m^2", "en-GB")).toBe(`0.032${NB}kg m²`);
    expect(formatQuantity(20, "N m s", "en-GB")).toBe(`20${NB}N m s`);
  });

  it("uses scientific notation for tiny and huge values", () => {
    expect(formatNumber(1.5e-9, "en-GB")).toBe("1.5E\u22129");
    expect(formatNumber(2.5e12, "en-GB")).toBe("2.5E12");
  });

  it("shows a missing value as a dash, without a unit", () => {
    expect(formatQuantity(null, "Hz", "en-GB")).toBe("—");
    expect(formatQuantity(undefined, "Hz", "en-GB")).toBe("—");
    expect(formatNumber(Number.NaN, "en-GB")).toBe("—");
  });

  it("limits significant digits", () => {
    expect(formatNumber(1 / 3, "en-GB", { digits: 3 })).toBe("0.333");
  });
});

describe("ranges, vectors and bytes", () => {
  it("formats them with one unit", () => {
    expect(formatRange(-6000, 6000, "rpm", "en-GB")).toBe(`\u22126,000 … 6,000${NB}rpm`);
    expect(formatVector([0, 0, 0.06], "m", "en-GB")).toBe(`(0, 0, 0.06)${NB}m`);
    expect(formatBytes(1161912, "en-GB")).toBe(`1.16${NB}MB`);
    expect(formatBytes(512, "en-GB")).toBe(`512${NB}B`);
    expect(formatBytes(91766, "en-GB")).toBe(`91.8${NB}kB`);
  });
});

describe("parseNumber", () => {
  it("reads what people type, and tells empty from invalid", () => {
    expect(parseNumber(" 3000 ")).toBe(3000);
    expect(parseNumber("1e-3")).toBe(0.001);
    expect(parseNumber("−5")).toBe(-5);
    expect(parseNumber(".5")).toBe(0.5);
    expect(parseNumber("")).toBeNull();
    expect(parseNumber("1,5")).toBeUndefined();
    expect(parseNumber("abc")).toBeUndefined();
  });
});

describe("the one number format (issue #19 item 5)", () => {
  it("writes the real minus sign, never the hyphen-minus", () => {
    expect(formatNumber(-0.506, "en-GB", { digits: 3 })).toBe("\u22120.506");
    expect(formatNumber(-3000, "en-GB")).toBe("\u22123,000");
    expect(formatNumber(-3000, "ja-JP")).toBe("\u22123,000");
    expect(formatNumber(-Infinity, "en-GB")).toBe("\u2212∞");
    expect(formatNumber(-2.5e-7, "en-GB")).toBe("\u22122.5E\u22127");
    for (const v of [-1e-12, -0.5, -12345.678, -9.99e12]) expect(formatNumber(v, "en-GB")).not.toMatch(/-/);
  });
  it("rounds to significant digits or fixed decimals, in the locale", () => {
    expect(formatNumber(0.123456789, "en-GB", { digits: 3 })).toBe("0.123");
    expect(formatNumber(1234.5, "de-DE", { digits: 5 })).toBe("1.234,5");
    expect(formatNumber(-0.506, "en-GB", { decimals: 2 })).toBe("\u22120.51");
    expect(formatNumber(2, "en-GB", { decimals: 2, signed: true })).toBe("+2.00");
  });
  it("gives a value that rounds to zero no sign", () => {
    expect(formatNumber(-0.001, "en-GB", { decimals: 2, signed: true })).toBe("0.00");
    expect(formatNumber(-0, "en-GB")).toBe("0");
  });
});
