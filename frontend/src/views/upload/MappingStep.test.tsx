// @vitest-environment jsdom
import { act, useReducer } from "react";
import { createRoot, type Root } from "react-dom/client";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import type { Problem, RawChannel } from "../../api/problem";
import { I18nProvider } from "../../i18n/i18n";
import { MappingStep } from "./MappingStep";
import { initialMapping, mappingReducer, validateMapping, type MappingState } from "./mapping";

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

function Harness({ problem, showIssues }: { problem: Problem | null; showIssues: boolean }) {
  const [state, dispatch] = useReducer(mappingReducer, initialMapping([raw("time", { is_time: true, unit: "s" }), raw("ch1"), raw("ch2")], ["ch1", "ch2"]));
  latest = state;
  return (
    <I18nProvider>
      <MappingStep file="raw.csv" detail="2 channel(s) have no name or unit" state={state} dispatch={dispatch} issues={validateMapping(state)} problem={problem} showIssues={showIssues} />
    </I18nProvider>
  );
}

function render(problem: Problem | null, showIssues = false) {
  act(() => root.render(<Harness problem={problem} showIssues={showIssues} />));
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
  it("shows one labelled row per data channel and the time column apart", () => {
    render(null);
    expect(host.querySelectorAll("tbody tr")).toHaveLength(2);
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
    expect(latest.rows[0].unit).toBe("mN");
  });

  it("shows its own checks once asked to", () => {
    render(null, true);
    expect(host.querySelector('[data-testid="mapping-error-ch1"]')?.textContent).toBe("Give the unit the values are in.");
  });

  it("puts the server's problem on the channel's unit", () => {
    render({ type: "x", title: "A unit does not measure the channel's quantity", status: 422, code: "unit_mismatch", channel: "ch2", detail: "channel 'ch2' is a force but its unit 'N m' measures torque" });
    const err = host.querySelector('[data-testid="mapping-error-ch2"]');
    expect(err?.textContent).toContain("measures torque");
    expect(host.querySelector('[data-testid="mapping-row-ch2"]')?.className).toContain("row-invalid");
    expect(host.querySelector('input[aria-label="Unit of ch2"]')?.getAttribute("aria-invalid")).toBe("true");
    expect(host.querySelector('[data-testid="mapping-error-ch1"]')).toBeNull();
  });
});
