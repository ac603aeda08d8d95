// @vitest-environment jsdom
import type { ReactElement } from "react";
import { renderToStaticMarkup } from "react-dom/server";
import { describe, expect, it } from "vitest";
import { I18nProvider, STORAGE_KEY } from "../../i18n/i18n";
import { AllocationTable, ContributionTable } from "./BudgetPage";
import { readSummary } from "./summary";

const summary = readSummary({
  outputs: [{ name: "camera.los_x", unit: "rad", rms: 5e-6 }],
  metrics: [],
  contributions: [
    { source: "RW1", output: "camera.los_x", metric: "jitter", sigma: 1e-7, share: 0.0005 },
    { source: "CC1", output: "camera.los_x", metric: "jitter", sigma: 4.6e-6, share: 0.9995 },
  ],
  allocation: [
    { source: "RW1", output: "camera.los_x", metric: "jitter", scale: null },
    { source: "CC1", output: "camera.los_x", metric: "jitter", scale: 0.2174 },
  ],
});

function rows(html: string): string[][] {
  const doc = new DOMParser().parseFromString(`<div>${html}</div>`, "text/html");
  return [...doc.querySelectorAll("tbody tr")].map((tr) => [...tr.querySelectorAll("td")].map((td) => td.textContent ?? ""));
}

function render(node: ReactElement, lang: "en" | "ja"): string {
  localStorage.setItem(STORAGE_KEY, lang);
  return renderToStaticMarkup(<I18nProvider>{node}</I18nProvider>);
}

describe("the budget's tables", () => {
  it("ranks the contributions with σ in the output's unit and the share in %", () => {
    const r = rows(render(<ContributionTable summary={summary} />, "en"));
    expect(r.map((x) => [x[0], x[1]])).toEqual([
      ["1", "CC1"],
      ["2", "RW1"],
    ]);
    expect(r[0][4]).toBe("4.6E−6\u00a0rad");
    expect(r[0][5]).toBe("99.95 %");
  });

  it("lists the allocation tightest first, ∞ for an unlimited source, the action in the language", () => {
    const en = rows(render(<AllocationTable summary={summary} />, "en"));
    expect(en.map((x) => [x[0], x[3], x[6]])).toEqual([
      ["CC1", "0.217", "tighten"],
      ["RW1", "∞", "not limited (σ = 0)"],
    ]);
    expect(en[0][5]).toBe("1E−6\u00a0rad");
    const ja = rows(render(<AllocationTable summary={summary} />, "ja"));
    expect(ja[0][6]).toBe("低減が必要");
  });
});
