// @vitest-environment jsdom
import { act, useReducer } from "react";
import { createRoot, type Root } from "react-dom/client";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import type { Problem, RawChannel } from "../../api/problem";
import { formatNumber } from "../../format/units";
import { I18nProvider } from "../../i18n/i18n";
import { MappingStep } from "./MappingStep";
import { initialMapping, mappingReducer, validateMapping, type FormErrors, type MappingState } from "./mapping";

(globalThis as { IS_REACT_ACT_ENVIRONMENT?: boolean }).IS_REACT_ACT_ENVIRONMENT = true;

const raw = (key: string, extra: Partial<RawChannel> = {}): RawChannel => ({
  key,
  name: key,
  unit: null,
  quantity: null,
  axis: null,
  sensor: null,
  n_samples: null,
  dtype: "float64",
  is_time: false,
  fs_hz: null,
  ...extra,
});

let root: Root;
let host: HTMLDivElement;
let latest: MappingState;

function Harness({ problem, showIssues, formErrors }: { problem: Problem | null; showIssues: boolean; formErrors?: FormErrors }) {
  const [state, dispatch] = useReducer(mappingReducer, initialMapping([raw("time", { is_time: true, unit: "s" }), raw("ch1"), raw("ch2")], ["ch1", "ch2"], { time: [0, 0.001], ch1: [1.5, -2.25, null, 1000, 0.5], ch2: [] }));
  latest = state;
  return (
    <I18nProvider>
      <MappingStep file="raw.csv" reason="2 channel(s) have no name or unit" state={state} dispatch={dispatch} issues={validateMapping(state)} problem={problem} formErrors={formErrors} showIssues={showIssues} />
    </I18nProvider>
  );
}

function render(problem: Problem | null, showIssues = false, formErrors?: FormErrors) {
  act(() => root.render(<Harness problem={problem} formErrors={formErrors} showIssues={showIssues} />));
}

function type(input: HTMLInputElement, value: string) {
  const setter = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, "value")!.set!;
  act(() => {
    setter.call(input, value);
    input.dispatchEvent(new Event("input", { bubbles: true }));
  });
}

beforeEach(() => {
  localStorage.setItem("dmhub.lang", "en");
  host = document.createElement("div");
  document.body.appendChild(host);
  root = createRoot(host);
});

afterEach(() => {
  act(() => root.unmount());
  host.remove();
});

describe("MappingStep", () => {
  it("shows one labelled row per channel, the time column as time", () => {
    render(null);
    expect(host.querySelectorAll("tbody tr")).toHaveLength(3);
    expect((host.querySelector('select[aria-label="Quantity of time"]') as HTMLSelectElement).value).toBe("time");
    expect((host.querySelector('input[aria-label="Name of time"]') as HTMLInputElement).disabled).toBe(true);
    expect(host.textContent).toContain("Time column: time");
    for (const key of ["ch1", "ch2"]) {
      expect(host.querySelector(`input[aria-label="Unit of ${key}"]`)).not.toBeNull();
      expect(host.querySelector(`select[aria-label="Quantity of ${key}"]`)).not.toBeNull();
      expect(host.querySelector(`select[aria-label="Axis of ${key}"]`)).not.toBeNull();
    }
    expect(host.querySelectorAll(".badge-warn")).toHaveLength(2); // both need a description
  });

  it("edits the state through the inputs", () => {
    render(null);
    type(host.querySelector('input[aria-label="Unit of ch1"]')!, "mN");
    expect(latest.rows[1].unit).toBe("mN");
  });

  it("shows the first values of each column and applies a preset with one click", () => {
    render(null);
    const n = (v: number) => formatNumber(v, "en");
    expect(host.querySelector('[data-testid="mapping-preview-ch1"]')?.textContent).toBe(`1.5; ${n(-2.25)}; —; 1,000 …`);
    expect(host.querySelector('[data-testid="mapping-preview-ch1"]')?.getAttribute("title")).toContain(`1.5; ${n(-2.25)}; —; 1,000; 0.5`);
    expect(host.querySelector('[data-testid="mapping-preview-ch2"]')?.textContent).toBe("no values");
    expect(host.querySelector('[data-testid="mapping-presets"]')?.textContent).toContain("after the time column, in the file's order: ch1, ch2");
    act(() => (host.querySelector('[data-testid="preset-accel3"]') as HTMLButtonElement).click());
    expect(latest.rows.map((r) => [r.key, r.name, r.quantity, r.unit, r.axis])).toEqual([
      ["time", "time", "time", "s", ""],
      ["ch1", "ax", "acceleration", "m/s^2", "x"],
      ["ch2", "ay", "acceleration", "m/s^2", "y"],
    ]);
  });

  it("shows its own checks once asked to", () => {
    render(null, true);
    expect(host.querySelector('[data-testid="mapping-error-ch1"]')?.textContent).toBe("Give the unit the values are in.");
  });

  it("puts the server's problem on the channel's unit", () => {
    render({ type: "x", title: "A unit does not measure the channel's quantity", status: 422, code: "unit_mismatch", channel: "ch2", detail: "channel 'ch2' is a force but its unit 'N m' measures torque" });
    const err = host.querySelector('[data-testid="mapping-error-ch2"]');
    expect(err?.textContent).toBe("This unit does not measure the chosen quantity.");
    expect(host.querySelector('[data-testid="mapping-row-ch2"]')?.className).toContain("row-invalid");
    expect(host.querySelector('input[aria-label="Unit of ch2"]')?.getAttribute("aria-invalid")).toBe("true");
    expect(host.querySelector('[data-testid="mapping-error-ch1"]')).toBeNull();
  });

  it("shows why the step is open above the table, and the server's sentence folded when translated", () => {
    render(null);
    expect(host.querySelector('[data-testid="mapping-reason"]')?.textContent).toBe("2 channel(s) have no name or unit");
    expect(host.querySelector("details")).toBeNull();
  });

  it("puts a refused field of the request on its row and field, in plain words", () => {
    render(null, false, { rows: { ch2: { axis: "mapping.invalid.axis" } }, fs: null, other: [] });
    const err = host.querySelector('[data-testid="mapping-error-ch2"]');
    expect(err?.textContent).toBe("Choose one of the axes offered.");
    expect(host.querySelector('select[aria-label="Axis of ch2"]')?.getAttribute("aria-invalid")).toBe("true");
    expect(host.textContent).not.toContain("body.");
    expect(host.textContent).not.toContain("mapping.0");
  });

  it("speaks Japanese", () => {
    localStorage.setItem("dmhub.lang", "ja");
    render({ type: "x", title: "t", status: 422, code: "unknown_unit", channel: "ch1", detail: "channel 'ch1' has unit 'furlong'" });
    expect(host.querySelector('[data-testid="mapping-error-ch1"]')?.textContent).toBe("認識できない単位です。候補から選んでください。");
    expect(host.querySelector('input[aria-label="ch1 の単位"]')?.getAttribute("aria-invalid")).toBe("true");
  });
});
