import { describe, expect, it } from "vitest";
import {
  IDLE,
  jobReducer,
  percent,
  watchJob,
  type EventSourceLike,
  type JobAction,
  type JobSnapshot,
  type JobState,
  type WatchDeps,
} from "./jobProgress";

const snap = (over: Partial<JobSnapshot> = {}): JobSnapshot => ({
  id: "j1",
  status: "running",
  progress: 0.3,
  message: "PSD",
  attempts: 1,
  max_attempts: 3,
  cancel_requested: false,
  error: null,
  result: null,
  ...over,
});

const run = (actions: JobAction[], from: JobState = IDLE) => actions.reduce(jobReducer, from);

describe("jobReducer", () => {
  it("goes starting → queued → running → succeeded with the analysis id", () => {
    const s = run([
      { type: "start" },
      { type: "accepted", job: snap({ status: "queued", progress: 0, message: "queued" }) },
      { type: "update", job: snap({ progress: 0.3 }), transport: "sse" },
      { type: "update", job: snap({ status: "succeeded", progress: 1, message: "done", result: { analysis_id: "a1" } }), transport: "sse" },
    ]);
    expect(s).toMatchObject({ phase: "succeeded", progress: 1, analysisId: "a1", transport: "sse", updates: 2, jobId: "j1" });
  });

  it("never moves the bar back within an attempt, and starts again on a new attempt", () => {
    let s = run([{ type: "start" }, { type: "accepted", job: snap({ progress: 0.6 }) }]);
    s = jobReducer(s, { type: "update", job: snap({ progress: 0.4 }), transport: "sse" });
    expect(s.progress).toBe(0.6);
    s = jobReducer(s, { type: "update", job: snap({ progress: 0.05, attempts: 2, status: "running" }), transport: "sse" });
    expect(s).toMatchObject({ progress: 0.05, attempts: 2 });
  });

  it("keeps a finished state: late or stray events change nothing", () => {
    const done = run([{ type: "start" }, { type: "accepted", job: snap({ status: "failed", error: "PSD: segment too long" }) }]);
    expect(done).toMatchObject({ phase: "failed", error: "PSD: segment too long" });
    expect(jobReducer(done, { type: "update", job: snap(), transport: "poll" })).toBe(done);
    expect(jobReducer(done, { type: "cancelRequested" })).toBe(done);
    const running = run([{ type: "start" }, { type: "accepted", job: snap() }]);
    expect(jobReducer(running, { type: "update", job: snap({ id: "other" }), transport: "sse" })).toBe(running);
  });

  it("marks a cancel request and reports a refused start", () => {
    const s = run([{ type: "start" }, { type: "accepted", job: snap() }, { type: "cancelRequested" }]);
    expect(s.cancelRequested).toBe(true);
    expect(jobReducer(s, { type: "update", job: snap({ status: "cancelled", cancel_requested: true }), transport: "sse" }).phase).toBe("cancelled");
    expect(run([{ type: "start" }, { type: "failedToStart", error: "422" }])).toMatchObject({ phase: "idle", error: "422" });
  });

  it("shows whole percents, 100 only when done", () => {
    expect(percent(0.999)).toBe(99);
    expect(percent(1)).toBe(100);
    expect(percent(0.3)).toBe(30);
    expect(percent(-1)).toBe(0);
    expect(percent(Number.NaN)).toBe(0);
  });
});

class FakeSource implements EventSourceLike {
  listeners: Record<string, ((e: MessageEvent) => void)[]> = {};
  onerror: ((e: Event) => void) | null = null;
  closed = false;
  constructor(readonly url: string) {}
  addEventListener(type: string, listener: (e: MessageEvent) => void) {
    (this.listeners[type] ??= []).push(listener);
  }
  close() {
    this.closed = true;
  }
  emit(type: string, data: unknown) {
    for (const l of this.listeners[type] ?? []) l({ data: JSON.stringify(data) } as MessageEvent);
  }
  fail() {
    this.onerror?.(new Event("error"));
  }
}

function harness(options: { eventSource?: boolean; answers?: JobSnapshot[] } = {}) {
  const actions: JobAction[] = [];
  const sources: FakeSource[] = [];
  const timers: { fn: () => void; ms: number; cleared: boolean }[] = [];
  const answers = [...(options.answers ?? [])];
  let polls = 0;
  const deps: WatchDeps = {
    openEvents: (url) => {
      if (options.eventSource === false) return null;
      const s = new FakeSource(url);
      sources.push(s);
      return s;
    },
    fetchJob: async () => {
      polls += 1;
      const a = answers.shift();
      if (!a) throw new Error("offline");
      return a;
    },
    setTimer: (fn, ms) => {
      const t = { fn, ms, cleared: false };
      timers.push(t);
      return t;
    },
    clearTimer: (h) => {
      (h as { cleared: boolean }).cleared = true;
    },
    pollMs: 500,
  };
  const flush = () => new Promise((r) => setTimeout(r, 0));
  const tick = async () => {
    const t = timers.find((x) => !x.cleared);
    if (!t) return false;
    t.cleared = true;
    t.fn();
    await flush();
    return true;
  };
  return { actions, sources, timers, deps, flush, tick, polls: () => polls, state: () => run(actions, run([{ type: "start" }])) };
}

describe("watchJob", () => {
  it("follows the Server-Sent Events and closes the stream on end", () => {
    const h = harness();
    watchJob("/api/v1/projects/p/jobs/j1", h.deps, (a) => h.actions.push(a));
    const src = h.sources[0];
    expect(src.url).toBe("/api/v1/projects/p/jobs/j1/events");
    src.emit("progress", snap({ progress: 0.05, message: "reading" }));
    src.emit("progress", snap({ progress: 0.3, message: "PSD" }));
    expect(h.state()).toMatchObject({ phase: "running", progress: 0.3, message: "PSD", transport: "sse" });
    src.emit("end", snap({ status: "succeeded", progress: 1, result: { analysis_id: "a9" } }));
    expect(src.closed).toBe(true);
    expect(h.state()).toMatchObject({ phase: "succeeded", analysisId: "a9", updates: 3 });
    // The server closes the stream after "end": the browser's error then is not a reason to poll.
    src.fail();
    expect(h.polls()).toBe(0);
    expect(h.timers).toEqual([]);
  });

  it("falls back to polling when the stream breaks, until the job has finished", async () => {
    const h = harness({
      answers: [snap({ progress: 0.5 }), snap({ progress: 0.8 }), snap({ status: "succeeded", progress: 1, result: { analysis_id: "a2" } })],
    });
    watchJob("/jobs/j1", h.deps, (a) => h.actions.push(a));
    h.sources[0].emit("progress", snap({ progress: 0.2 }));
    h.sources[0].fail();
    expect(h.sources[0].closed).toBe(true);
    await h.flush();
    expect(h.state()).toMatchObject({ transport: "poll", progress: 0.5 });
    expect(await h.tick()).toBe(true);
    expect(h.state().progress).toBe(0.8);
    expect(h.timers.at(-1)?.ms).toBe(500);
    expect(await h.tick()).toBe(true);
    expect(h.state()).toMatchObject({ phase: "succeeded", analysisId: "a2" });
    expect(await h.tick()).toBe(false); // no timer after the end
    expect(h.polls()).toBe(3);
  });

  it("polls at once without EventSource, and retries a failed poll", async () => {
    const h = harness({ eventSource: false, answers: [] });
    watchJob("/jobs/j1", h.deps, (a) => h.actions.push(a));
    await h.flush();
    expect(h.polls()).toBe(1); // failed (offline): retried at the next tick
    expect(h.state().transport).toBe("poll");
    expect(h.timers.filter((t) => !t.cleared)).toHaveLength(1);
  });

  it("stops: the stream is closed and no timer is left", async () => {
    const h = harness({ answers: [snap()] });
    const stop = watchJob("/jobs/j1", h.deps, (a) => h.actions.push(a));
    h.sources[0].fail();
    await h.flush();
    stop();
    expect(h.timers.every((t) => t.cleared)).toBe(true);
    const before = h.actions.length;
    h.sources[0].emit("progress", snap({ progress: 0.9 }));
    expect(h.actions.length).toBe(before);
  });
});
