/** Small controls of the result views: axis scale, a channel picker, data export links. */
import { useId } from "react";
import { downloadUrl } from "../../api/http";
import type { Scale } from "./figures";
import { useI18n } from "../../i18n/i18n";

/** Log / linear for one axis: two radio buttons in a labelled group (arrow keys move between them). */
export function ScaleToggle({
  label,
  value,
  onChange,
  testId,
}: {
  label: string;
  value: Scale;
  onChange: (s: Scale) => void;
  testId?: string;
}) {
  const { t } = useI18n();
  const name = useId();
  return (
    <fieldset className="toggle" data-testid={testId}>
      <legend>{label}</legend>
      {(["log", "linear"] as Scale[]).map((s) => (
        <label key={s} className="check">
          <input type="radio" name={name} value={s} checked={value === s} onChange={() => onChange(s)} />
          {t(s === "log" ? "plot.log" : "plot.linear")}
        </label>
      ))}
    </fieldset>
  );
}

export function ChannelChecks({
  channels,
  value,
  onChange,
  legend,
}: {
  channels: { name: string; unit?: string }[];
  value: string[];
  onChange: (v: string[]) => void;
  legend: string;
}) {
  const toggle = (name: string, on: boolean) => {
    const next = on ? channels.map((c) => c.name).filter((n) => n === name || value.includes(n)) : value.filter((n) => n !== name);
    if (next.length > 0) onChange(next); // at least one panel stays
  };
  return (
    <fieldset className="channel-picker" data-testid="channel-picker">
      <legend>{legend}</legend>
      {channels.map((c) => (
        <label key={c.name} className="check">
          <input type="checkbox" checked={value.includes(c.name)} onChange={(e) => toggle(c.name, e.target.checked)} />
          {c.name}
        </label>
      ))}
    </fieldset>
  );
}

/** ``…/data?format=csv&table=…``: one table of the result as CSV, units in the header. */
export function csvUrl(projectId: string, analysisId: string, table: string, channel?: string): string {
  const base = downloadUrl("/api/v1/projects/{project_id}/analyses/{analysis_id}/data", { project_id: projectId, analysis_id: analysisId });
  const q = new URLSearchParams({ format: "csv", table });
  if (channel) q.set("channel", channel);
  return `${base}?${q.toString()}`;
}

export function CsvLink({ projectId, analysisId, table, label }: { projectId: string; analysisId: string; table: string; label?: string }) {
  const { t } = useI18n();
  return (
    <a className="button" href={csvUrl(projectId, analysisId, table)} download data-testid={`csv-${table}`}>
      {label ?? t("export.csvTable", { table })}
    </a>
  );
}
