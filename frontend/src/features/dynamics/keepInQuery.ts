import { modeChoiceQuery, type ModeChoice } from "./wheelFit";

/** The page's address with the fitted-modes choice in its query (the other parameters kept), replacing the
 * history entry: a reload or a shared link shows the same modes. The page keeps the choice in its own state,
 * so the router is not told (no re-render, no scroll to the top). */
export function keepInQuery(choice: ModeChoice): void {
  const query = new URLSearchParams(window.location.search);
  for (const [k, v] of Object.entries(modeChoiceQuery(choice))) {
    if (v === null) query.delete(k);
    else query.set(k, v);
  }
  const q = query.toString();
  window.history.replaceState(window.history.state, "", `${window.location.pathname}${q ? `?${q}` : ""}`);
}
