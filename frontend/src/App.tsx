import { useEffect, useState } from "react";
import { fetchReadiness, readinessSummary, type Readiness } from "./api/health";
import { ApiError, describeProblem } from "./api/problem";

export function App() {
  const [readiness, setReadiness] = useState<Readiness | null>(null);
  const [error, setError] = useState<string | null>(null);

  useEffect(() => {
    fetchReadiness()
      .then(setReadiness)
      .catch((e: unknown) => setError(e instanceof ApiError ? describeProblem(e.problem) : String(e)));
  }, []);

  const summary = readiness ? readinessSummary(readiness) : null;
  return (
    <div className="shell">
      <header className="topbar">
        <span className="brand">Disturbance Model Hub</span>
        <nav aria-label="Main">
          <a href="/api/docs">API documentation</a>
        </nav>
      </header>
      <main>
        <h1>Micro-vibration disturbance models</h1>
        <p className="lead">
          Upload force-plate test data of reaction wheels, gyros, cryocoolers and array drives, turn it into
          disturbance models with the manual's standard analyses, and check them against requirement envelopes.
        </p>
        <section aria-label="System status" className="status">
          {summary && (
            <p data-testid="readiness" className={summary.ok ? "ok" : "bad"}>
              {summary.text}
            </p>
          )}
          {error && (
            <p data-testid="readiness" className="bad">
              {error}
            </p>
          )}
          {!summary && !error && <p data-testid="readiness">Checking the server…</p>}
          {readiness && (
            <ul>
              {readiness.checks.map((c) => (
                <li key={c.name}>
                  <span className={c.ok ? "ok" : "bad"}>{c.ok ? "●" : "✕"}</span> {c.name}: {c.detail}
                </li>
              ))}
            </ul>
          )}
        </section>
      </main>
    </div>
  );
}
