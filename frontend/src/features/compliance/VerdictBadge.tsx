/** A verdict in words (and a symbol), never in colour alone: PASS, FAIL, NOT ASSESSABLE. */
import "./compliance.css";
import { asVerdict, type Verdict } from "./verdict";
import { useI18n } from "../../i18n/i18n";
import type { MessageKey } from "../../i18n/messages";

export function VerdictBadge({ verdict, large = false, testId }: { verdict: string | Verdict; large?: boolean; testId?: string }) {
  const { t } = useI18n();
  const v = asVerdict(verdict);
  return (
    <span className={`verdict verdict-${v}${large ? " verdict-large" : ""}`} data-verdict={v} data-testid={testId}>
      {t(`compliance.verdict.${v}` as MessageKey)}
    </span>
  );
}
