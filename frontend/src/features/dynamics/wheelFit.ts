/**
 * The ``wheel_fit`` result (backend/dmhub/dynamics/kinds.py, issue #20 item 1) as the pages read it: the
 * per-component summary (harmonics with C ± u, relative residual, speed exponent and flags; the fitted
 * structural modes with f_n ± u, ζ ± u), the flags turned into labels a person can read in either
 * language, and the "show fitted modes from …" choice that the waterfall and Campbell pages send back to the
 * server (``wheel_fit_id`` / ``wheel_fit_component``) so it redraws its figure with the modes.
 */

export interface Valued {
  value: number | null;
  unit: string;
}

export interface FittedHarmonic {
  label: string;
  h: number;
  h_standard_error?: number | null;
  coefficient: Valued;
  coefficient_standard_error?: Valued;
  coefficient_per_hz2?: Valued;
  relative_residual?: number | null;
  speed_exponent?: number | null;
  flagged?: boolean;
  flag_reason?: string | null;
  fit_speeds_rpm?: number[];
  excluded_speeds_rpm?: number[];
}

export interface FittedModeSummary {
  kind: string;
  freq_hz: number;
  freq_standard_uncertainty_hz?: number | null;
  damping_ratio: number;
  damping_standard_uncertainty?: number | null;
  inertia_ratio?: number | null;
  inertia_ratio_standard_uncertainty?: number | null;
  gain?: string;
  detected?: boolean;
}

export interface FittedComponent {
  name: string;
  unit: string;
  coefficient_unit: string;
  harmonics: FittedHarmonic[];
  mode_model?: string;
  modes?: FittedModeSummary[];
  relative_residual?: number | null;
  n_flagged?: number;
}

export interface WheelFitSummary {
  components?: FittedComponent[];
}

/** The components of a summary (an older or foreign summary gives none). */
export function fittedComponents(summary: unknown): FittedComponent[] {
  const s = summary as WheelFitSummary | null | undefined;
  return Array.isArray(s?.components) ? s.components.filter((c) => c && typeof c.name === "string") : [];
}

/** What a flag says, as message keys: the residual is too large, and/or the amplitude does not grow as Ω². */
export type FlagKind = "residual" | "exponent" | "other";

export function flagKinds(h: FittedHarmonic): FlagKind[] {
  if (!h.flagged) return [];
  const reason = h.flag_reason ?? "";
  const out: FlagKind[] = [];
  if (/residual/i.test(reason)) out.push("residual");
  if (/Ω\^|grows as|exponent/i.test(reason)) out.push("exponent");
  return out.length ? out : ["other"];
}

/** Relative standard uncertainty u/|x| (null when either is missing or x is 0). */
export function relativeUncertainty(value: number | null | undefined, u: number | null | undefined): number | null {
  if (typeof value !== "number" || typeof u !== "number" || !Number.isFinite(u) || value === 0) return null;
  return Math.abs(u / value);
}

/** The component whose modes a page shows by default: the one named ``preferred`` (a waterfall's channel)
 * if fitted, else the first with a fitted mode, else the first. */
export function defaultComponent(components: FittedComponent[], preferred?: string | null): string | null {
  if (preferred && components.some((c) => c.name === preferred)) return preferred;
  return components.find((c) => (c.modes ?? []).length > 0)?.name ?? components[0]?.name ?? null;
}

export interface ModeChoice {
  /** the wheel_fit result, or null: no fitted modes drawn */
  fitId: string | null;
  /** the component, or null: the server's default */
  component: string | null;
}

export const NO_MODES: ModeChoice = { fitId: null, component: null };

/** The query parameters (figure GET) of a choice; nothing at all without one. */
export function modeQuery(choice: ModeChoice): { wheel_fit_id?: string; wheel_fit_component?: string } {
  if (!choice.fitId) return {};
  return choice.component ? { wheel_fit_id: choice.fitId, wheel_fit_component: choice.component } : { wheel_fit_id: choice.fitId };
}

/** The fields of the Campbell request body of a choice (the same names as the query). */
export const modeBody = modeQuery;

/** The choice kept in a page's query (``?modes_from=<id>&modes_component=Fx``), so a link keeps it. */
export function modeChoiceFromQuery(query: URLSearchParams): ModeChoice {
  const fitId = query.get("modes_from");
  return fitId ? { fitId, component: query.get("modes_component") || null } : NO_MODES;
}

export function modeChoiceQuery(choice: ModeChoice): Record<string, string | null> {
  return { modes_from: choice.fitId, modes_component: choice.fitId ? choice.component : null };
}

export interface FitListItem {
  id: string;
  kind: string;
  equipment_id: string | null;
  created_at: string;
}

/** The wheel fits a picker offers, newest first, labelled by their date (and the short id that tells two
 * fits of one day apart). */
export function fitOptions(items: FitListItem[], formatDate: (iso: string) => string): { value: string; label: string }[] {
  return items
    .filter((i) => i.kind === "wheel_fit")
    .slice()
    .sort((a, b) => (a.created_at < b.created_at ? 1 : a.created_at > b.created_at ? -1 : 0))
    .map((i) => ({ value: i.id, label: `${formatDate(i.created_at)} · ${i.id.slice(0, 8)}` }));
}

/** The fitted-mode traces of a server figure (``meta.role = "fitted-mode"``). */
export function fittedModeCount(fig: { data: { meta?: unknown }[] } | null | undefined): number {
  return (fig?.data ?? []).filter((t) => (t.meta as { role?: unknown } | undefined)?.role === "fitted-mode").length;
}
