// @vitest-environment jsdom
import { act } from "react";
import { createRoot, type Root } from "react-dom/client";
import { afterEach, beforeEach, describe, expect, it, vi } from "vitest";
import type { UploadRead } from "../../api/types";
import { I18nProvider } from "../../i18n/i18n";
import { PendingUploads } from "./PendingUploads";
import type { MappingOpening } from "./pending";

(globalThis as { IS_REACT_ACT_ENVIRONMENT?: boolean }).IS_REACT_ACT_ENVIRONMENT = true;

const upload = (id: string, state: UploadRead["state"], extra: Partial<UploadRead> = {}): UploadRead => ({
  id,
  run_id: "r",
  filename: `${id}.csv`,
  size_bytes: 2048,
  received_bytes: 2048,
  state,
  resumable: true,
  inspection: null,
  recording_id: null,
  created_at: "2026-12-25T06:00:00Z",
  ...extra,
});

let root: Root;
let host: HTMLDivElement;

beforeEach(() => {
  host = document.createElement("div");
  document.body.appendChild(host);
  root = createRoot(host);
});

afterEach(() => {
  act(() => root.unmount());
  host.remove();
  localStorage.clear();
});

function render(uploads: UploadRead[], onContinue: (o: MappingOpening) => void, activeId: string | null = null) {
  act(() =>
    root.render(
      <I18nProvider>
        <PendingUploads projectId="p" uploads={uploads} activeId={activeId} busy={false} onContinue={onContinue} onDiscarded={() => undefined} />
      </I18nProvider>,
    ),
  );
}

describe("PendingUploads", () => {
  const list = [
    upload("twice", "needs_mapping", { inspection: { raw_channels: [], code: "duplicate_channel", detail: "two channels are named 'Fx'", last_error: { channel: "Fx" } } }),
    upload("half", "receiving", { received_bytes: 1024 }),
  ];

  it("lists a waiting upload with Continue and Discard, an incomplete one with Discard only", () => {
    localStorage.setItem("dmhub.lang", "en");
    const onContinue = vi.fn();
    render(list, onContinue);
    const items = host.querySelectorAll('[data-testid="pending-upload"]');
    expect(items).toHaveLength(2);
    expect(items[0].textContent).toContain("twice.csv");
    expect(items[0].textContent).toContain("Reason: two channels of the same name");
    expect(items[1].textContent).toContain("incomplete upload — send the file again to resume");
    expect(items[1].textContent).toContain("1.02\u00a0kB of 2.05\u00a0kB received");
    expect([...items[0].querySelectorAll("button")].map((b) => b.textContent)).toEqual(["Continue mapping", "Discard"]);
    expect([...items[1].querySelectorAll("button")].map((b) => b.textContent)).toEqual(["Discard"]);
    act(() => (items[0].querySelector("button") as HTMLButtonElement).click());
    expect(onContinue).toHaveBeenCalledWith(expect.objectContaining({ uploadId: "twice", code: "duplicate_channel", channel: "Fx" }));
  });

  it("shows nothing when nothing waits (or only the open one), and speaks Japanese", () => {
    render([list[0]], vi.fn(), "twice");
    expect(host.querySelector('[data-testid="pending-uploads"]')).toBeNull();
    localStorage.setItem("dmhub.lang", "ja");
    act(() => root.unmount());
    root = createRoot(host);
    render(list, vi.fn());
    expect(host.textContent).toContain("未完了のアップロード");
    expect(host.textContent).toContain("理由: 同じ名称のチャンネル");
    expect(host.textContent).not.toMatch(/pending\.|reasonShort\./);
  });
});
