/**
 * The summary of a budget result (``GET …/budget/results/{id}``, docs/budget.md "Results") as the page
 * reads it, and the rows of its tables: the verdict per output and metric, the ranked contributions and
 * the allocation ("scale k_i": the largest factor on that source alone that still meets the limit).
 */

export interface MetricRow {
  output: string;
  metric: string;
  window_s: number | null;
  averaging_window_s: number | null;
  value: number;
  limit: number;
  verdict: "pass" | "fail";
  worst_speeds_rpm: Record<string, number> | null;
  pass_at_every_speed: boolean;
}

export interface ContributionRow {
  source: string;
  output: string;
  metric: string;
  sigma: number;
  share: number;
}

export interface AllocationRow {
  source: string;
  output: string;
  metric: string;
  scale: number | null;
}

export interface BudgetSummary {
  verdict: "pass" | "fail";
  draft: boolean;
  summation: string;
  coupling: string;
  band_hz: [number | null, number | null];
  outputs: { name: string; unit: string; rms: number }[];
  metrics: MetricRow[];
  contributions: ContributionRow[];
  allocation: AllocationRow[];
  sweep: { speeds_rpm: Record<string, number>[]; values: number[][]; requirements: string[]; worst: number } | null;
  notes: string[];
}

/** The summary's fields, with empty lists where a field is missing (an older or a partial result). */
export function readSummary(raw: Record<string, unknown>): BudgetSummary {
  const s = raw as Partial<BudgetSummary>;
  return {
    verdict: s.verdict === "pass" ? "pass" : "fail",
    draft: Boolean(s.draft),
    summation: s.summation ?? "power",
    coupling: s.coupling ?? "none",
    band_hz: s.band_hz ?? [null, null],
    outputs: s.outputs ?? [],
    metrics: s.metrics ?? [],
    contributions: s.contributions ?? [],
    allocation: s.allocation ?? [],
    sweep: s.sweep ?? null,
    notes: s.notes ?? [],
  };
}

export function unitOf(summary: BudgetSummary, output: string): string {
  return summary.outputs.find((o) => o.name === output)?.unit ?? "";
}

/** Margin of a metric: limit / value (≥ 1 meets it); ∞ for a zero value. */
export function marginRatio(m: Pick<MetricRow, "value" | "limit">): number {
  return m.value > 0 ? m.limit / m.value : Infinity;
}

/** The contributions ranked by share (largest first), ties by source name; ``output``/``metric`` filter. */
export function rankedContributions(summary: BudgetSummary, filter: { output?: string; metric?: string } = {}): (ContributionRow & { rank: number })[] {
  return summary.contributions
    .filter((c) => (filter.output ? c.output === filter.output : true) && (filter.metric ? c.metric === filter.metric : true))
    .slice()
    .sort((a, b) => b.share - a.share || a.source.localeCompare(b.source))
    .map((c, i) => ({ ...c, rank: i + 1 }));
}

export type AllocationAdvice = "tighten" | "zero" | "ok" | "unlimited";

/**
 * What a scale k_i says: below 1 the source must be tightened; 0 the other sources alone already exceed
 * the limit; ≥ 1 the source may even grow; null (∞) the source contributes nothing.
 */
export function allocationAdvice(scale: number | null): AllocationAdvice {
  if (scale === null) return "unlimited";
  if (scale <= 0) return "zero";
  return scale < 1 ? "tighten" : "ok";
}

export interface AllocationTableRow extends AllocationRow {
  sigma: number | null;
  allowedSigma: number | null;
  advice: AllocationAdvice;
}

/**
 * The allocation per source for each output and metric, sources that must be tightened first (smallest
 * scale), with the source's σ and the σ it may have (k_i·σ_i, the revised requirement to hand back).
 */
export function allocationTable(summary: BudgetSummary): AllocationTableRow[] {
  const sigmaOf = (a: AllocationRow) =>
    summary.contributions.find((c) => c.source === a.source && c.output === a.output && c.metric === a.metric)?.sigma ?? null;
  return summary.allocation
    .map((a) => {
      const sigma = sigmaOf(a);
      return {
        ...a,
        sigma,
        allowedSigma: a.scale === null || sigma === null ? null : a.scale * sigma,
        advice: allocationAdvice(a.scale),
      };
    })
    .sort((x, y) => (x.scale ?? Infinity) - (y.scale ?? Infinity) || x.source.localeCompare(y.source));
}

/** The failing metrics first, then by how close they come to their limit. */
export function verdictRows(summary: BudgetSummary): MetricRow[] {
  return summary.metrics.slice().sort((a, b) => marginRatio(a) - marginRatio(b));
}
