import { describe, expect, it } from "vitest";
import plotlySource from "plotly.js-dist-min/plotly.min.js?raw";
import { CLOUD_BUTTONS, PLOT_CONFIG } from "./config";

// The plotly.js the app actually bundles: its mode bar buttons and config defaults are read from it, so
// an upgrade that adds a cloud button or a new outside URL fails here.

describe("PLOT_CONFIG", () => {
  it("turns off every way plotly offers to send a figure elsewhere", () => {
    expect(PLOT_CONFIG.displaylogo).toBe(false);
    expect(PLOT_CONFIG.showLink).toBe(false);
    expect(PLOT_CONFIG.showSendToCloud).toBe(false);
    expect(PLOT_CONFIG.showEditInChartStudio).toBe(false);
    expect(PLOT_CONFIG.plotlyServerURL).toBe("");
  });

  it("removes every cloud or Chart Studio button of the bundled plotly.js", () => {
    const buttons = new Set([...plotlySource.matchAll(/name:"(\w*(?:Cloud|ChartStudio)\w*)"/g)].map((m) => m[1]));
    // plotly.js 4 has one: "Share chart…" (sendChartToCloud); the test would be vacuous without it.
    expect(buttons).toContain("sendChartToCloud");
    const removed = PLOT_CONFIG.modeBarButtonsToRemove as string[];
    for (const name of buttons) expect(removed).toContain(name);
    for (const name of CLOUD_BUTTONS) expect(removed).toContain(name);
  });

  it("overrides every config default of plotly.js that names an outside URL", () => {
    const urlDefaults = [...plotlySource.matchAll(/(\w+):\{valType:"string",(?:noBlank:!0,)?dflt:"https?:\/\/[^"]+"/g)].map(
      (m) => m[1],
    );
    expect(urlDefaults).toEqual(expect.arrayContaining(["plotlyServerURL", "topojsonURL"]));
    for (const key of urlDefaults) {
      const value = PLOT_CONFIG[key];
      // empty, or a path of this origin (never "//host")
      expect(typeof value === "string" && (value === "" || /^\/(?!\/)/.test(value)), `plotly's ${key} points elsewhere`).toBe(true);
    }
  });
});
