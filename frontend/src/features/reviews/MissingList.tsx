/**
 * What the description document still lacks, in plain words ("Overview: not written yet") — live from
 * the editor's draft, or from the server's list (a refused submit, the document read back).
 */
import { useMemo } from "react";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";
import { missingLine, type MissingItem, type MissingWords } from "./missing";

export function useMissingWords(): MissingWords {
  const { t } = useI18n();
  return useMemo(
    () => ({
      section: (s) => t(`missing.section.${s}` as MessageKey),
      empty: t("missing.empty"),
      onlyGuidance: t("missing.onlyGuidance"),
      field: (name) => t("missing.field", { name }),
      definition: t("missing.definition"),
      unit: t("missing.unit"),
      both: t("missing.both"),
      unsaved: t("missing.unsaved"),
    }),
    [t],
  );
}

export type ListedItem = MissingItem | { kind: "other"; msg: string };

export function PlainMissingList({ items, testId, live = false }: { items: ListedItem[]; testId: string; live?: boolean }) {
  const { t } = useI18n();
  const words = useMissingWords();
  return (
    <div className={items.length ? "notice missing" : "notice ok"} data-testid={testId} data-count={items.length} aria-live={live ? "polite" : undefined}>
      <p>{items.length ? t("document.missingLive", { n: items.length }) : t("document.nothingMissing")}</p>
      {items.length > 0 && (
        <ul>
          {items.map((m, i) => (
            <li key={i} data-missing={m.kind === "section" ? `section:${m.section}` : m.kind === "field" ? `field:${m.field}` : m.kind}>
              {m.kind === "other" ? m.msg : missingLine(m, words)}
            </li>
          ))}
        </ul>
      )}
    </div>
  );
}
