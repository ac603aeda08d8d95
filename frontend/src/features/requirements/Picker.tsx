import type { ReactNode } from "react";
import { useI18n } from "../../i18n/i18n";

/** Radio buttons styled as tabs: arrow keys move between them, as in any radio group. */
export function Picker({
  legend,
  name,
  items,
  selected,
  onSelect,
  actions,
  testId,
}: {
  legend: string;
  name: string;
  items: { key: string; label: string; invalid: boolean }[];
  selected: number;
  onSelect: (i: number) => void;
  actions?: ReactNode;
  testId?: string;
}) {
  const { t } = useI18n();
  return (
    <fieldset className="picker" data-testid={testId}>
      <legend>
        <span className="picker-legend">{legend}</span>
      </legend>
      {items.map((it, i) => (
        <label key={it.key} className={`pick${it.invalid ? " has-error" : ""}`} title={it.invalid ? t("requirements.hasErrors") : undefined}>
          <input type="radio" name={name} checked={i === selected} onChange={() => onSelect(i)} aria-invalid={it.invalid || undefined} />
          {it.label}
          {it.invalid && <span className="sr-only"> ({t("requirements.hasErrors")})</span>}
        </label>
      ))}
      {actions && <span className="picker-actions">{actions}</span>}
    </fieldset>
  );
}
